"""Start and stop of every node executable: rclpy without its own signal handlers, so Ctrl-C or
SIGTERM only ask the spin loop to end and the node winds down in order. (rclpy's handler shuts
the context down at once, under a node still being built or a publish in flight.)"""
import signal
import threading

import rclpy
from rclpy.signals import SignalHandlerOptions


def init(args=None):
    """rclpy.init; returns the event that SIGINT/SIGTERM set."""
    stop = threading.Event()
    for signum in (signal.SIGINT, signal.SIGTERM):
        signal.signal(signum, lambda *_: stop.set())
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    return stop


def build(name, node_class, errors=(ValueError,)):
    """The node, or exit 2 with the constructor's message (a bad parameter, a missing file)."""
    try:
        return node_class()
    except errors as error:
        print(f'{name}: {error}', flush=True)
        rclpy.try_shutdown()
        raise SystemExit(2)


def spin(node_or_executor, stop, finished=lambda: False, timeout_sec=0.1):
    """spin_once until a signal arrives or `finished()` says the node is done."""
    while not stop.is_set() and not finished():
        if isinstance(node_or_executor, rclpy.executors.Executor):
            node_or_executor.spin_once(timeout_sec=timeout_sec)
        else:
            rclpy.spin_once(node_or_executor, timeout_sec=timeout_sec)


def close(*nodes):
    for node in nodes:
        node.destroy_node()
    rclpy.try_shutdown()
