"""Start and stop of every node executable: rclpy without its own signal handlers, so Ctrl-C or
SIGTERM only ask the spin loop to end and the node winds down in order. (rclpy's handler shuts
the context down at once, under a node still being built or a publish in flight.)"""
import functools
import signal
import threading

import rclpy
from rclpy.signals import SignalHandlerOptions

from neuroface import dds_profile, node_start


class StartUpInterrupted(BaseException):
    """Raised in the main thread by SIGINT/SIGTERM while `build` constructs the node (a BaseException, so
    that a constructor's `except Exception` does not swallow it)."""


_building = threading.Event()
_interrupted = threading.Event()   # a signal arrived while building (its exception may come back wrapped)


def init(args=None):
    """rclpy.init; returns the event that SIGINT/SIGTERM set."""
    stop = threading.Event()

    def on_signal(signum, frame):
        stop.set()
        if _building.is_set():      # the constructor (MediaPipe, the face model, a GL context) can take
            _building.clear()       # seconds on a loaded machine: abandon it rather than finish it
            _interrupted.set()
            raise StartUpInterrupted()
    for signum in (signal.SIGINT, signal.SIGTERM):
        signal.signal(signum, on_signal)
    dds_profile.use_project_profile()
    one_blas_thread()
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    return stop


def one_blas_thread():
    """One OpenBLAS thread per node process, unless OPENBLAS_NUM_THREADS says otherwise. The graph's five
    processes share the cores; a BLAS call split over a second thread that the busy machine does not
    schedule at once spins in wait (the simulator's 96 x 5,370 product took 15 ms a frame instead of
    .13, and the graph rendered 15-20 faces/s instead of 27-30; benchmarks/graph.py, docs/graph.md)."""
    import os
    if os.environ.get('OPENBLAS_NUM_THREADS'):
        return
    os.environ['OPENBLAS_NUM_THREADS'] = '1'   # for the libraries loaded later (scipy's own OpenBLAS)
    from threadpoolctl import threadpool_limits
    threadpool_limits(limits=1, user_api='blas')   # for those loaded already (numpy's)


def build(name, node_class, errors=(ValueError,)):
    """The node, or exit 2 with the constructor's message (a bad parameter, a missing file); a signal
    during construction ends the process with status 0."""
    _building.set()
    try:
        node = node_class()
        node_start.report_ready(name)
        return node
    except BaseException as error:
        # raised inside a C extension's module init (mujoco's pybind11 turned it into 'ImportError:
        # initialization failed', in a stress run) the interruption comes back as another exception
        if _interrupted.is_set():
            print(f'{name}: stopped while starting', flush=True)
            rclpy.try_shutdown()
            # not SystemExit: a thread the constructor started (the simulator's face thread, building the face
            # and its GL renderer) would still run under the interpreter's teardown (exit 120, 'Exception
            # ignored in: <stdout>' in a test at load 7)
            exit_now(0)
        if isinstance(error, errors):
            print(f'{name}: {error}', flush=True)
            rclpy.try_shutdown()
            raise SystemExit(2) from None
        raise
    finally:
        _building.clear()


@functools.lru_cache(maxsize=None)
def parameter_defaults(node_name):
    """(config/ros file, {parameter: default}) of a node: its section of the file that node_graph.yaml names for
    it (a composed node's section is in its host's file)."""
    from neuroface import node_registry
    from neuroface.paths import config_dir, load_config
    registry = node_registry.load()
    hosts = [n for n in registry.nodes if node_name in n.composes]
    file_name = hosts[0].parameters if hosts else registry.node(node_name).parameters
    section = (load_config(f'ros/{file_name}') or {}).get(node_name) or {}
    return config_dir() / 'ros' / file_name, dict(section.get('ros__parameters') or {})


def declare_defaults(node, *names):
    """Declare the parameters `names` of `node` with their defaults from config/ros, the one place they are
    written (the node's __init__ still names every parameter it takes)."""
    path, defaults = parameter_defaults(node.get_name())
    missing = [name for name in names if name not in defaults]
    if missing:
        raise KeyError(f'{node.get_name()}: no default for {", ".join(missing)} in {path}')
    for name in names:
        node.declare_parameter(name, defaults[name])


def executor(*nodes):
    """rclpy's EventsExecutor (C++) holding `nodes`. The Python executors rebuild their wait set in Python at
    every wake-up, with the GIL held: in the composed graph that was 62 % of the samples holding the GIL
    (py-spy), and the graph rendered 15.8 faces/s against 30.1 with this one (docs/graph.md)."""
    from rclpy.experimental import EventsExecutor
    events = EventsExecutor()
    for node in nodes:
        events.add_node(node)
    return events


def spin(node_or_executor, stop, finished=lambda: False, timeout_sec=0.1):
    """spin_once until a signal arrives or `finished()` says the node is done; a node gets an `executor()`."""
    own = not hasattr(node_or_executor, 'spin_once')   # an rclpy Executor, or the EventsExecutor (not a subclass)
    running = executor(node_or_executor) if own else node_or_executor
    try:
        while not stop.is_set() and not finished():
            running.spin_once(timeout_sec=timeout_sec)
    finally:
        if own:
            running.remove_node(node_or_executor)
            running.shutdown(timeout_sec=1.0)


def close(*nodes):
    for node in nodes:
        node.destroy_node()
    rclpy.try_shutdown()


def exit_now(status=0):
    """End a node process whose nodes are closed without the interpreter's teardown: the face model, MuJoCo,
    numba/LLVM and the EGL context took 1.4-2 s to tear down after the simulator had stopped (measured:
    SIGINT -> exit 1.6-2.3 s, of which 0.14 s the node's own stop), which on a loaded machine pushed it past
    launch's 5 s before SIGTERM. Only after a normal end: an exception still unwinds and is printed."""
    import contextlib
    import os
    import sys
    for stream in (sys.stdout, sys.stderr):
        with contextlib.suppress(Exception):
            stream.flush()
    os._exit(status)
