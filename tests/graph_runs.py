"""`neuroface graph` started by a test: run it until the test has seen what it waits for, stop it with
SIGINT and report how it ended; find node processes it left behind."""
import os
import signal
import subprocess
import sys


def graph_children():
    """Processes still running with a `neuroface graph` parameter file on their command line."""
    found = []
    for entry in os.listdir('/proc'):
        if entry.isdigit():
            try:
                with open(f'/proc/{entry}/cmdline', 'rb') as handle:
                    if b'neuroface-graph-' in handle.read():
                        found.append(int(entry))
            except OSError:
                pass
    return found


def run_graph_until(ros_node, source, seen, describe, options=(), timeout=50):
    """Start `neuroface graph --source SOURCE --loop OPTIONS --duration 60` in a session of its own, spin
    `ros_node` until `seen()` holds (an AssertionError with `describe()` if it does not within `timeout`
    s), then SIGINT the session.  Returns (exit status, output); a graph that does not stop within 20 s is
    killed with every node process it started."""
    graph = subprocess.Popen([sys.executable, '-m', 'neuroface_system.cli', 'graph', '--source', str(source), '--loop',
                              *options, '--duration', '60'], start_new_session=True,
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        assert ros_node.spin_until(seen, timeout=timeout), describe()
    finally:
        os.killpg(graph.pid, signal.SIGINT)
        try:
            output, _ = graph.communicate(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(graph.pid, signal.SIGKILL)
            for pid in graph_children():    # their inherited stdout would keep communicate() waiting
                os.kill(pid, signal.SIGKILL)
            output, _ = graph.communicate()
    return graph.returncode, output, graph.pid


def record_faces_and_renders(ros_node):
    """Subscribe `ros_node` to face/action_units and face/image: (a list of per-frame `success` flags, a list
    of rendered images), filled as messages arrive."""
    from sensor_msgs.msg import Image, JointState
    found, renders = [], []
    ros_node.create_subscription(
        JointState, 'face/action_units', lambda m: found.append(dict(zip(m.name, m.position))['success'] > 0.5), 10)
    ros_node.create_subscription(Image, 'face/image', renders.append, 10)
    return found, renders
