"""bag_replay: publishes the messages of a rosbag2 with their original relative timing, as raw bytes.

Optionally publishes /clock (rosgraph_msgs/Clock) from the bag's timestamps for nodes on use_sim_time.
"""
import importlib
import time

from rclpy.clock import Clock as RosClock, ClockType
from rclpy.exceptions import ParameterUninitializedException
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import QoSProfile, ReliabilityPolicy
from rclpy.serialization import deserialize_message
from rosgraph_msgs.msg import Clock

from face_perception.bags import BagError, bag_info, raw_messages
from neuroface import node_start, ros_lifecycle, stamps

RELIABILITY = {'reliable': ReliabilityPolicy.RELIABLE, 'best_effort': ReliabilityPolicy.BEST_EFFORT}


def message_class(msgtype):
    """'sensor_msgs/msg/Image' -> sensor_msgs.msg.Image; BagError naming the type if not installed."""
    try:
        package, kind, name = msgtype.split('/')
        return getattr(importlib.import_module(f'{package}.{kind}'), name)
    except (ValueError, ImportError, AttributeError) as error:
        raise BagError(f'message type {msgtype} is not installed ({error})') from error


LINGER_S = 0.2


class BagReplay(Node):

    def __init__(self):
        super().__init__('bag_replay')
        # defaults: config/ros/bag_replay.yaml (bag: the rosbag2 folder or its .mcap / .db3; rate: playback speed;
        # reliability '' = as offered in the bag; publish_clock: /clock from the bag's time, clock_frequency Hz
        # between messages (0: per message only); start once every topic has wait_for_subscribers subscribers,
        # start_delay s later; shutdown_on_end: end the process with the bag)
        ros_lifecycle.declare_defaults(self, 'bag', 'rate', 'loop', 'reliability', 'publish_clock', 'clock_frequency',
                                       'wait_for_subscribers', 'start_delay', 'shutdown_on_end')
        self.declare_parameter('topics', Parameter.Type.STRING_ARRAY)  # unset: every topic of the bag (no default)

        self.bag = self.get_parameter('bag').value
        if not self.bag:
            raise BagError('parameter bag is empty: give the rosbag2 directory to replay')
        self.rate = self.get_parameter('rate').value
        if self.rate <= 0:
            raise ValueError(f'parameter rate must be > 0, got {self.rate}')
        self.loop = self.get_parameter('loop').value
        try:
            self.topics = list(self.get_parameter('topics').value)
        except ParameterUninitializedException:
            self.topics = []
        self.info = bag_info(self.bag)
        if not self.info.message_count:
            raise BagError(f'{self.bag}: the bag holds no messages')
        missing = [t for t in self.topics if t not in self.info.topics]
        if missing:
            raise BagError(f'{self.bag}: no topic {", ".join(missing)} (the bag has {", ".join(self.info.topics)})')

        self.publishers_by_topic, self.classes = {}, {}
        for topic, summary in self.info.topics.items():
            if self.topics and topic not in self.topics:
                continue
            self.classes[topic] = message_class(summary.msgtype)
            self.publishers_by_topic[topic] = self.create_publisher(
                self.classes[topic], topic, self._qos(summary.offered_qos_reliability))
        self.clock_publisher = None
        if self.get_parameter('publish_clock').value:
            self.clock_publisher = self.create_publisher(Clock, '/clock', QoSProfile(depth=10))
        clock_frequency = self.get_parameter('clock_frequency').value
        self.clock_period_ns = int(1e9 / clock_frequency) if clock_frequency > 0 else 0

        # a loop pass lasts the bag's span plus one mean message gap, so /clock keeps increasing
        span = self.info.end_ns - self.info.start_ns
        self.pass_ns = span + (span // max(1, self.info.message_count - 1) if self.info.message_count > 1 else 0)
        self.publish_raw = True
        self.messages = None
        self.pending = None
        self.pass_index = 0
        self.published = 0
        self.started_at = None        # time.monotonic() of bag start_ns in the current schedule
        self.start_signal = node_start.StartSignal()   # `neuroface graph` holds the bag until it is built
        self.next_clock_ns = None
        self.finished = False
        self.ended_at = None          # time.monotonic() when the timer stopped at the bag's end
        self.get_logger().info(
            f'replaying {self.bag} ({self.info.storage}, {self.info.message_count} messages, '
            f'{self.info.duration_s:.2f} s) at rate {self.rate:g} on {", ".join(self.publishers_by_topic)}'
            + (' with /clock' if self.clock_publisher else ''))
        # playback runs from a steady-clock timer re-armed for the next message, so the node plays in any
        # executor: its own process, or composed with the others by `neuroface graph --one-process`
        self.timer = self.create_timer(0.001, self.timer_callback, clock=RosClock(clock_type=ClockType.STEADY_TIME))

    def timer_callback(self):
        wait = self.play_due()
        if wait is None:        # the bag has ended (or could not be read)
            self.timer.cancel()
            self.ended_at = time.monotonic()
            return
        self.timer.timer_period_ns = max(int(wait * 1e9), 200_000)
        self.timer.reset()

    def _qos(self, offered):
        wanted = self.get_parameter('reliability').value
        if wanted and wanted not in RELIABILITY:
            raise ValueError(f'parameter reliability must be reliable, best_effort or empty, got {wanted!r}')
        if not wanted:  # a reliable publisher would also serve best-effort readers; keep what was recorded
            wanted = 'reliable' if offered and all(r == 'reliable' for r in offered) else 'best_effort'
        return QoSProfile(depth=10, reliability=RELIABILITY[wanted])

    def ready(self):
        """True once the subscribers asked for are there and the start delay has passed."""
        if self.started_at is not None:
            return True
        wanted = self.get_parameter('wait_for_subscribers').value
        if any(p.get_subscription_count() < wanted for p in self.publishers_by_topic.values()):
            return False
        if not self.start_signal.given():
            return False
        self.started_at = time.monotonic() + self.get_parameter('start_delay').value
        self._open_pass()
        return True

    def _open_pass(self):
        self.messages = raw_messages(self.bag, list(self.publishers_by_topic))
        self.pending = next(self.messages, None)

    def _bag_time_ns(self, timestamp_ns):
        """Playback time of a message timestamp in the current pass (increases across loop passes)."""
        return timestamp_ns + self.pass_index * self.pass_ns

    def _due(self, bag_time_ns):
        return self.started_at + (bag_time_ns - self.info.start_ns) * 1e-9 / self.rate

    def play_due(self):
        """Publish everything that is due; seconds until the next message or clock tick (None when done)."""
        if self.finished:
            return None
        if not self.ready():
            return 0.05
        now = time.monotonic()
        try:
            while self.pending is not None and self._due(self._bag_time_ns(self.pending[2])) <= now:
                self.publish_message(*self.pending)
                self.pending = next(self.messages, None)
                if self.pending is None:
                    self.end_of_pass()
        except BagError as error:
            self.get_logger().error(f'{self.bag}: {error}')
            self.finished = True
            return None
        if self.pending is None:
            return None
        next_due = self._due(self._bag_time_ns(self.pending[2]))
        if self.clock_publisher and self.clock_period_ns:
            self.clock_ticks(now)
            next_due = min(next_due, self._due(self.next_clock_ns))
        return max(0.0, next_due - time.monotonic())

    def publish_message(self, topic, msgtype, timestamp_ns, raw):
        bag_time_ns = self._bag_time_ns(timestamp_ns)
        if self.clock_publisher:
            self.clock_publisher.publish(Clock(clock=stamps.from_nanoseconds(bag_time_ns)))
            self.next_clock_ns = bag_time_ns + self.clock_period_ns
        publisher = self.publishers_by_topic[topic]
        if self.publish_raw:
            try:
                publisher.publish(raw)
            except TypeError:  # an rclpy without serialized publishing
                self.publish_raw = False
        if not self.publish_raw:
            publisher.publish(deserialize_message(raw, self.classes[topic]))
        self.published += 1

    def clock_ticks(self, now):
        """/clock between messages, at clock_frequency of bag time."""
        if self.next_clock_ns is None:
            self.next_clock_ns = self._bag_time_ns(self.info.start_ns)
        while self._due(self.next_clock_ns) <= now and self.next_clock_ns < self._bag_time_ns(self.pending[2]):
            self.clock_publisher.publish(Clock(clock=stamps.from_nanoseconds(self.next_clock_ns)))
            self.next_clock_ns += self.clock_period_ns

    def end_of_pass(self):
        elapsed = time.monotonic() - self.started_at
        if self.loop:
            self.pass_index += 1
            self.get_logger().info(f'end of bag {self.bag} (pass {self.pass_index}); looping')
            self._open_pass()
            return
        self.finished = True
        self.get_logger().info(f'end of bag {self.bag} after {self.published} messages in {elapsed:.2f} s')


def main(args=None):
    stop = ros_lifecycle.init(args)
    node = ros_lifecycle.build('bag_replay', BagReplay, (BagError, ValueError))
    try:
        # with shutdown_on_end, spin on for LINGER_S after the last message so that DDS delivers it before
        # the publishers are destroyed
        ros_lifecycle.spin(node, stop, finished=lambda: node.get_parameter('shutdown_on_end').value and
                           node.ended_at is not None and time.monotonic() - node.ended_at > LINGER_S)
    finally:
        ros_lifecycle.close(node)


if __name__ == '__main__':
    main()
