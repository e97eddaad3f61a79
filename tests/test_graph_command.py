"""`neuroface graph` from the pip install: the same node graph, as processes or composed in one."""
import os
import signal
import subprocess
import sys

import pytest
from sensor_msgs.msg import Image, JointState

pytestmark = [pytest.mark.ros, pytest.mark.slow]


@pytest.mark.parametrize('mode', ['--processes', '--one-process'])
def test_graph_command_renders_the_face(ros_node, asset, mode):
    renders, activations = [], []
    ros_node.create_subscription(Image, 'face/image', renders.append, 10)
    ros_node.create_subscription(JointState, 'face/muscle_activations', activations.append, 10)
    graph = subprocess.Popen([sys.executable, '-m', 'neuroface.cli', 'graph', '--source', str(asset('single_face.mp4')),
                              '--loop', mode, '--duration', '60'], start_new_session=True,
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        assert ros_node.spin_until(lambda: len(renders) >= 3 and len(activations) >= 3, timeout=50), \
            f'{mode}: {len(renders)} renders, {len(activations)} activation messages'
    finally:
        os.killpg(graph.pid, signal.SIGINT)
        try:
            output, _ = graph.communicate(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(graph.pid, signal.SIGKILL)
            for pid in graph_children():    # their inherited stdout would keep communicate() waiting
                os.kill(pid, signal.SIGKILL)
            output, _ = graph.communicate()
    assert graph.returncode == 0, output[-2000:]
    with pytest.raises(ProcessLookupError):
        os.killpg(graph.pid, 0)   # the whole process group is gone
    assert not graph_children(), 'node processes left behind by neuroface graph'


@pytest.mark.parametrize('signum', [signal.SIGINT, signal.SIGTERM], ids=['SIGINT', 'SIGTERM'])
def test_graph_command_stops_on_a_signal_though_started_with_sigint_ignored(ros_isolated, asset, signum):
    """A shell starts background jobs (`cmd &`, nohup) with SIGINT ignored. `neuroface graph` must still stop
    on SIGINT, and on SIGTERM, and take its node processes with it."""
    import time
    graph = subprocess.Popen([sys.executable, '-m', 'neuroface.cli', 'graph', '--source', str(asset('single_face.mp4')),
                              '--loop', '--duration', '120'], start_new_session=True,
                             preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN),
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    output = ''
    try:
        time.sleep(8)
        os.kill(graph.pid, signum)
        output, _ = graph.communicate(timeout=30)
    finally:
        if graph.poll() is None:
            os.killpg(graph.pid, signal.SIGKILL)
        left_behind = graph_children()
        for pid in left_behind:          # never leave them running, whatever the outcome
            os.kill(pid, signal.SIGKILL)
        if not output:
            output, _ = graph.communicate()
    assert graph.returncode == 0, output[-2000:]
    assert not left_behind, 'node processes left behind by neuroface graph'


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
