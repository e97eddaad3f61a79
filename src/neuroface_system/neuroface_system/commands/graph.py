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

from neuroface import node_registry, node_start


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


def source_node(spec, loop, check=True):
    """(package, executable, node name, params file, overrides) of the frame source for `spec`; `check`:
    open a video, folder or image as video_source would, and raise FileNotFoundError if it cannot
    (`check_source`, which `run_processes` calls while the graph's nodes start)."""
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
    if check:
        check_source(spec)
    return _row(registry().sources['camera' if camera else 'video']) + ({'source': spec, 'loop': loop},)


def check_source(spec):
    """What video_source would open (a video, an image folder or one image) opens; FileNotFoundError if not.
    A camera, a bag or an OpenFace CSV is checked by `source_node` itself."""
    if spec.startswith(('camera:', 'bag:', 'openface:')) or spec.isdigit():
        return
    from face_perception.frame_sources import FrameSourceError, open_source   # cv2: ~0.5 s of a loaded start
    try:
        open_source(spec)
    except FrameSourceError as error:
        raise FileNotFoundError(f'--source {spec}: {error} (expected a video file, image folder, image, '
                                'camera:N or bag:DIR)') from error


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
        # one EventsExecutor thread for every callback (MultiThreadedExecutor before: 15.8 faces/s against 30.1)
        executor = ros_lifecycle.executor(*nodes, simulator.reflex)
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


def run_processes(source, params_file, duration, stop_timeout=10.0, check=None, hold_timeout=20.0):
    """One process per node. The source starts last, and its first frame waits until the nodes of its registry
    entry's `first_frame_after` are built (node_start.StartSignal, through a pipe); a node whose entry `starts_after`
    others starts once they report themselves built (node_start.report_ready, through a pipe). Either waits at
    most `hold_timeout` s. `check()` runs while the first nodes start (the source's check: its imports no longer
    delay them); an error there stops them and is raised."""
    bin_dir = Path(sys.executable).parent
    processes = []
    ready_read, ready_write = os.pipe()
    os.set_blocking(ready_read, False)
    ready, ready_text = set(), b''
    env = dict(os.environ, **{node_start.READY_FD: str(ready_write)})
    go_read, go_write = os.pipe()

    def start(executable, go=False):
        node_env, fds = (dict(env, **{node_start.GO_FD: str(go_read)}), (ready_write, go_read)) if go else (env, (ready_write,))
        processes.append(subprocess.Popen([str(bin_dir / executable), '--ros-args', '--params-file', params_file],
                                          start_new_session=True, env=node_env, pass_fds=fds))

    def poll_ready():
        nonlocal ready_text
        try:
            ready_text += os.read(ready_read, 4096)
        except BlockingIOError:
            pass
        ready.update(line.decode() for line in ready_text.split(b'\n')[:-1])

    # Explicit handlers, not Python's KeyboardInterrupt: a shell starts background jobs with SIGINT
    # ignored, and Python then installs no SIGINT handler at all (so Ctrl-C / `kill -INT` did nothing
    # and the nodes outlived a SIGKILL of this process). SIGTERM (systemd, docker stop) stops it too.
    stopping = threading.Event()
    for signum in (signal.SIGINT, signal.SIGTERM):
        signal.signal(signum, lambda *_: stopping.set())
    held = [row[1] for row in graph_nodes(source) if registry().node(row[1]).starts_after]
    frames_wait_for = set(registry().node(source[1]).first_frame_after)
    try:
        for package, executable, _, _ in graph_nodes(source):
            if executable not in held:
                start(executable)
            if stopping.is_set():
                return 0
        if check is not None:
            check()
        start(source[1], go=True)
        os.close(go_read)
        go_read = None
        started = time.monotonic()
        print(f'graph: {len(processes) + len(held)} processes; Ctrl-C to stop', flush=True)
        end = time.monotonic() + duration if duration else None
        while not stopping.is_set() and (end is None or time.monotonic() < end):
            time.sleep(0.02 if go_write is not None else 0.05 if held else 0.2)
            if held or go_write is not None:
                poll_ready()
            if go_write is not None and (frames_wait_for <= ready or time.monotonic() - started > hold_timeout):
                os.close(go_write)      # the source's StartSignal reads the end of the pipe: its first frame goes
                go_write = None
            if held:
                for executable in list(held):
                    if set(registry().node(executable).starts_after) <= ready or \
                            time.monotonic() - started > hold_timeout:
                        held.remove(executable)
                        start(executable)
            dead = [p for p in processes if p.poll() is not None and p.returncode not in (0,)]
            if dead:
                print(f'graph: a node exited with {dead[0].returncode}: {dead[0].args[0]}', file=sys.stderr)
                return 1
    finally:
        for fd in (ready_write, ready_read, go_read, go_write):
            if fd is not None:
                os.close(fd)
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
    source = source_node(args.source, args.loop, check=args.one_process)
    params_file = parameters_file(source, args.use_sim_time)
    try:
        if args.one_process:
            return run_composed(source, params_file, args.duration)
        return run_processes(source, params_file, args.duration, check=lambda: check_source(args.source))
    finally:
        os.unlink(params_file)
