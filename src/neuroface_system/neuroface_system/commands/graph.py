"""Run the whole node graph without a ROS distribution: source (video, camera or bag) ->
au_extractor -> expression_controller; face/head_pose -> voluntary_controller; simulator with the
reflex controller composed in; an OpenFace CSV (openface:FILE.csv) is replayed on face/action_units
and face/head_pose in place of the source and au_extractor. Each node runs as its own process (the
default, and the one that keeps real time on two cores), or with --one-process all are composed in
one process under a multi-threaded executor (one GIL: the physics keeps real time, the face renders
about half its frames); same topics as the launch files."""
import functools
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

from neuroface import node_registry


@functools.lru_cache(maxsize=None)
def registry():
    """config/node_graph.yaml, which the launch files read too (read on first use: --help needs no config)."""
    return node_registry.load()


def _row(entry):
    return (entry.package, entry.executable, entry.name, entry.parameters)


def __getattr__(name):
    if name == 'NODES':   # (package, executable, node name, params file in config/ros) of the processing graph
        return [_row(n) for n in registry().nodes]
    raise AttributeError(name)


def add_arguments(parser):
    parser.add_argument('--source', required=True,
                        help='video file, image folder, image, camera:N (or N), bag:DIR, or openface:FILE.csv '
                             '(an OpenFace CSV replayed at its timestamps instead of a camera and au_extractor)')
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument('--processes', action='store_true', help='one process per node (the default)')
    mode.add_argument('--one-process', action='store_true',
                      help='compose every node in this process (multi-threaded executor; one GIL, fewer face frames)')
    parser.add_argument('--duration', type=float, default=0.0, help='stop after this many seconds (0: until Ctrl-C)')
    parser.add_argument('--loop', action='store_true', help='loop the video/bag')
    parser.add_argument('--use-sim-time', action='store_true', help='all nodes but the simulator follow /clock')


def source_node(spec, loop):
    """(package, executable, node name, params file, overrides) of the frame source for `spec`."""
    if spec.startswith('openface:'):
        from face_perception.openface_csv import read_openface_track
        path = Path(spec[len('openface:'):])
        read_openface_track(path, increasing_timestamps=True)  # the node's own check, before anything starts
        return _row(registry().sources['openface']) + ({'csv': str(path), 'loop': loop},)
    if spec.startswith('bag:'):
        path = Path(spec[4:])
        if not path.exists():
            raise FileNotFoundError(f'--source {spec}: no bag at {path}')
        return _row(registry().sources['bag']) + ({'bag': str(path), 'loop': loop},)
    camera = spec.startswith('camera:') or spec.isdigit()
    if not camera:  # what video_source would open: a video, an image folder or one image
        from face_perception.frame_sources import FrameSourceError, open_source
        try:
            open_source(spec)
        except FrameSourceError as error:
            raise FileNotFoundError(f'--source {spec}: {error} (expected a video file, image folder, image, '
                                    'camera:N or bag:DIR)') from error
    return _row(registry().sources['camera' if camera else 'video']) + ({'source': spec, 'loop': loop},)


def graph_nodes(source):
    """NODES for this source (an OpenFace replay publishes the AUs itself: au_extractor is left out)."""
    return [_row(n) for n in registry().graph_for(registry().node(source[1]))]


def parameters_file(source, use_sim_time):
    """One ROS 2 parameter file for every node: config/ros/*.yaml plus the source and use_sim_time."""
    import yaml
    from neuroface.paths import config_dir
    merged = {}
    entries = [source[:4] + (source[4],)] + [n + ({},) for n in graph_nodes(source)]
    for _, _, name, file_name, overrides in entries:
        data = yaml.safe_load((config_dir() / 'ros' / file_name).read_text()) or {}
        for node_name, entry in data.items():  # a file may also hold nodes composed into `name`
            params = dict((entry or {}).get('ros__parameters') or {})
            if node_name == name:
                params.update(overrides)
            params['use_sim_time'] = bool(use_sim_time) and name != 'simulator'
            merged[node_name] = {'ros__parameters': params}
    handle = tempfile.NamedTemporaryFile('w', suffix='.yaml', prefix='neuroface-graph-', delete=False)
    yaml.safe_dump(merged, handle)
    handle.close()
    return handle.name


def run_composed(source, params_file, duration):
    from rclpy.executors import MultiThreadedExecutor
    from neuroface import ros_lifecycle
    # Every node shares one GIL here, and the simulator's 4 kHz physics loop waits for it behind the
    # other threads: with the default 5 ms switch interval the physics fell to a real-time factor of
    # 0.16 (0.8 frames/s); at 0.2 ms it keeps real time (6.9 frames/s; benchmarks/graph.py --mode one-process).
    sys.setswitchinterval(0.0002)
    stop = ros_lifecycle.init(['--ros-args', '--params-file', params_file])
    nodes = []
    executor = None
    try:
        for name in [n[2] for n in graph_nodes(source)] + [source[2]]:  # the source last: everything listens when frames flow
            if stop.is_set():
                return 0
            nodes.append(registry().node(name).load_class()())
        simulator = next(n for n in nodes if n.get_name() == 'simulator')
        executor = MultiThreadedExecutor(num_threads=4)
        for node in nodes + [simulator.reflex]:
            executor.add_node(node)
        simulator.start()
        print(f'graph: {len(nodes) + 1} nodes in one process; Ctrl-C to stop', flush=True)
        end = time.monotonic() + duration if duration else None
        ros_lifecycle.spin(executor, stop, finished=lambda: end is not None and time.monotonic() >= end)
    finally:
        for node in reversed(nodes):  # the source first: no new frames while the rest winds down
            if hasattr(node, 'stop'):
                node.stop()
            if executor is not None:
                executor.remove_node(node)
        if executor is not None:
            executor.shutdown(timeout_sec=5.0)
        for node in nodes:
            if hasattr(node, 'extractor'):
                node.extractor.close()
        ros_lifecycle.close(*[node.reflex for node in nodes if hasattr(node, 'reflex')], *nodes)
    return 0


def run_processes(source, params_file, duration, stop_timeout=10.0):
    bin_dir = Path(sys.executable).parent
    processes = []
    # Explicit handlers, not Python's KeyboardInterrupt: a shell starts background jobs with SIGINT
    # ignored, and Python then installs no SIGINT handler at all (so Ctrl-C / `kill -INT` did nothing
    # and the nodes outlived a SIGKILL of this process). SIGTERM (systemd, docker stop) stops it too.
    stopping = threading.Event()
    for signum in (signal.SIGINT, signal.SIGTERM):
        signal.signal(signum, lambda *_: stopping.set())
    try:
        for package, executable, _, _ in graph_nodes(source) + [source[:4]]:
            processes.append(subprocess.Popen([str(bin_dir / executable), '--ros-args', '--params-file', params_file],
                                              start_new_session=True))
            if stopping.is_set():
                return 0
        print(f'graph: {len(processes)} processes; Ctrl-C to stop', flush=True)
        end = time.monotonic() + duration if duration else None
        while not stopping.is_set() and (end is None or time.monotonic() < end):
            time.sleep(0.2)
            dead = [p for p in processes if p.poll() is not None and p.returncode not in (0,)]
            if dead:
                print(f'graph: a node exited with {dead[0].returncode}: {dead[0].args[0]}', file=sys.stderr)
                return 1
    finally:
        stop_processes(processes, stop_timeout)
    return 0


def stop_processes(processes, timeout):
    """SIGTERM to every node's process group, then SIGKILL to those still running after `timeout` s in all.

    SIGTERM, not SIGINT: the nodes stop the same way on either (ros_lifecycle, node_start), but a node whose
    interpreter is still starting (site, before any of our code runs) has Python's SIGINT handler, which
    raised KeyboardInterrupt there (exit 1, a traceback: 1 run in 5 of benchmarks/stop_stress.py), while
    SIGTERM's default action ends it at once and quietly."""
    for p in processes:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGTERM)
    deadline = time.monotonic() + timeout
    for p in processes:
        try:
            p.wait(max(0.0, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            print(f'graph: {Path(p.args[0]).name} did not exit within {timeout:g} s of SIGTERM: SIGKILL',
                  file=sys.stderr, flush=True)
            try:
                os.killpg(p.pid, signal.SIGKILL)
            except ProcessLookupError:      # it exited just now
                pass
            p.wait()


def run(args):
    source = source_node(args.source, args.loop)
    params_file = parameters_file(source, args.use_sim_time)
    try:
        if args.one_process:
            return run_composed(source, params_file, args.duration)
        return run_processes(source, params_file, args.duration)
    finally:
        os.unlink(params_file)
