"""Shared by the launch_testing tests in tests/launch: the guard that keeps them on loopback, a probe
node that counts topics (wall-clock rates and the stamps' own spacing), reads nodes' parameters over
ROS and lists the graph's node names, and the post-shutdown checks (exit codes, no leftovers).
No test functions here."""
import os
import shutil
import tempfile
import threading
import time
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
LAUNCH_DIR = REPO / 'launch'
CONFIG_DIR = REPO / 'config' / 'ros'


def require_launch():
    """Skip the calling module where ROS 2 launch is absent, unless NEUROFACE_REQUIRE_LAUNCH=1 (CI): then
    fail, so that CI never passes on skipped launch tests."""
    required = os.environ.get('NEUROFACE_REQUIRE_LAUNCH') == '1'
    for module, why in (('launch_testing', 'launch_testing (ROS 2) not installed'),
                        ('launch_ros.actions', 'launch_ros not importable (it needs composition_interfaces)')):
        try:
            __import__(module)
        except ImportError as error:
            message = (f'{why}: {error}. The launch tests need ROS 2 launch: ../shared/ros2/install-launch.sh .venv '
                       '(or a ROS 2 distribution), then ./test.sh')
            if required:
                raise RuntimeError(f'NEUROFACE_REQUIRE_LAUNCH=1 but {message}') from error
            pytest.skip(message, allow_module_level=True)


def require_isolation():
    if os.environ.get('ROS_AUTOMATIC_DISCOVERY_RANGE') != 'LOCALHOST':
        raise RuntimeError('launch tests must run under tools/ros-isolated (./test.sh does): '
                           'ROS_AUTOMATIC_DISCOVERY_RANGE is not LOCALHOST')


def config_copy(changes):
    """A temporary copy of config/ros with `changes` ({file: {node: {param: value}}}) written into it;
    returns (folder, {node: {param: value}} of every parameter the copy sets)."""
    import yaml
    folder = Path(tempfile.mkdtemp(prefix='neuroface-launch-config-'))
    expected = {}
    for path in sorted(CONFIG_DIR.glob('*.yaml')):
        data = yaml.safe_load(path.read_text()) or {}
        for node, params in changes.get(path.name, {}).items():
            data[node]['ros__parameters'].update(params)
        (folder / path.name).write_text(yaml.safe_dump(data))
        if path.name not in ('camera.yaml', 'video_source.yaml', 'bag_replay.yaml'):
            for node, entry in data.items():
                expected[node] = dict(entry['ros__parameters'])
    return folder, expected


def remove_folder(folder):
    shutil.rmtree(folder, ignore_errors=True)


class TopicProbe:
    """An rclpy node in its own context, spun on a thread: counts messages per topic with their arrival
    times and header stamps, and answers questions about the graph."""

    def __init__(self, name='launch_probe'):
        import rclpy
        from rclpy.context import Context
        from rclpy.executors import SingleThreadedExecutor
        self.context = Context()
        rclpy.init(context=self.context)
        self.node = rclpy.create_node(name, context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.lock = threading.Lock()
        self.arrivals, self.stamps, self.last, self.kept = {}, {}, {}, {}
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._spin, daemon=True)
        self._thread.start()

    def _spin(self):
        while not self._stop.is_set():
            self.executor.spin_once(timeout_sec=0.05)

    def subscribe(self, msg_type, topic, qos=10, keep=False):
        """Count `topic`; keep=True also keeps every message (self.kept[topic])."""
        self.arrivals[topic], self.stamps[topic] = [], []
        if keep:
            self.kept[topic] = []

        def callback(msg):
            now = time.monotonic()
            with self.lock:
                self.arrivals[topic].append(now)
                header = getattr(msg, 'header', None)
                stamp = getattr(msg, 'clock', None) if header is None else header.stamp
                if stamp is not None:
                    self.stamps[topic].append(stamp.sec + stamp.nanosec * 1e-9)
                self.last[topic] = msg
                if keep:
                    self.kept[topic].append(msg)
        self.node.create_subscription(msg_type, topic, callback, qos)

    def count(self, topic):
        with self.lock:
            return len(self.arrivals[topic])

    def reset(self):
        with self.lock:
            for topic in self.arrivals:
                self.arrivals[topic].clear()
                self.stamps[topic].clear()
            for messages in self.kept.values():
                messages.clear()

    def wall_rate(self, topic):
        """Messages per wall-clock second between the first and the last arrival since reset()."""
        with self.lock:
            times = list(self.arrivals[topic])
        return (len(times) - 1) / (times[-1] - times[0]) if len(times) > 2 and times[-1] > times[0] else 0.0

    def stamp_period(self, topic):
        """Median spacing of the header stamps (s), the rate in the publisher's own time."""
        import numpy as np
        with self.lock:
            stamps = np.array(self.stamps[topic])
        steps = np.diff(stamps)
        steps = steps[steps > 0]
        return float(np.median(steps)) if len(steps) else 0.0

    def wait_for(self, condition, timeout):
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if condition():
                return True
            time.sleep(0.1)
        return condition()

    def node_names(self):
        return sorted(ns.rstrip('/') + '/' + name for name, ns in self.node.get_node_names_and_namespaces())

    def parameters(self, node_name, names, timeout=10.0):
        """{name: value} of `names` read from the running node `node_name` over its parameter service."""
        from rclpy.parameter import parameter_value_to_python
        from rclpy.parameter_client import AsyncParameterClient
        client = AsyncParameterClient(self.node, node_name)  # its service clients go with the probe node
        if not client.wait_for_services(timeout_sec=timeout):
            raise AssertionError(f'{node_name}: parameter services not up in {timeout} s')
        future = client.get_parameters(list(names))
        end = time.monotonic() + timeout
        while not future.done() and time.monotonic() < end:
            time.sleep(0.05)
        if not future.done():
            raise AssertionError(f'{node_name}: get_parameters timed out')
        return {name: parameter_value_to_python(value) for name, value in zip(names, future.result().values)}

    def close(self):
        import rclpy
        self._stop.set()
        self._thread.join(5.0)
        self.executor.shutdown()
        self.node.destroy_node()
        rclpy.shutdown(context=self.context)


def leftover_processes():
    """Live (non-zombie) descendants of this process: what launch left behind."""
    import psutil
    return [f'{p.pid} {" ".join(p.cmdline()[:2])}' for p in psutil.Process().children(recursive=True)
            if p.status() != psutil.STATUS_ZOMBIE]
