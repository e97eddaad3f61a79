"""openface_replay: an OpenFace CSV (OpenFace 2.x FeatureExtraction's own or ours) replayed at its
timestamps on `face/action_units` and `face/head_pose`, as au_extractor publishes them, in place of a
camera and au_extractor (the thesis drove the model from OpenFace).

Row k is stamped `start + (timestamp_k - timestamp_0) / rate` on the node's clock and published when
the steady clock reaches it; a row with success=0 gives success=0, all AUs 0 and no pose message.
The CSV is checked when the node starts (face_perception.openface_csv.read_openface_track): a bad one
ends it with exit 2 and a message naming the file, the row and the column.
"""
import time

from geometry_msgs.msg import PoseStamped
from rclpy.clock import Clock, ClockType
from rclpy.duration import Duration
from rclpy.node import Node
from sensor_msgs.msg import JointState
from std_msgs.msg import Header

from face_perception.nodes.au_extractor import AUExtractorNode
from face_perception.openface_csv import read_openface_track
from face_perception.openface_replay import VECTOR_NAMES, OpenFaceReplay, action_unit_values
from neuroface import node_start, ros_lifecycle
from neuroface.ros_messages import named_vector


class OpenFaceReplayNode(Node):

    def __init__(self):
        super().__init__('openface_replay')
        # defaults: config/ros/openface_replay.yaml (csv: the OpenFace CSV; rate: playback speed; fps 0 = the CSV's
        # timestamps, > 0 this rate (CSVs of stills); frame_id: the camera frame of the pose; start once both topics
        # have wait_for_subscribers subscribers, start_delay s later; shutdown_on_end: end after the last row)
        ros_lifecycle.declare_defaults(self, 'csv', 'rate', 'fps', 'loop', 'frame_id', 'wait_for_subscribers',
                                       'start_delay', 'shutdown_on_end')
        path = self.get_parameter('csv').value
        if not path:
            raise ValueError('parameter csv is empty: give the OpenFace CSV to replay')
        fps = self.get_parameter('fps').value
        track = read_openface_track(path, increasing_timestamps=fps == 0)
        self.replay = OpenFaceReplay(track, self.get_parameter('rate').value, self.get_parameter('loop').value, fps)
        self.frame_id = self.get_parameter('frame_id').value
        self.au_publisher = self.create_publisher(JointState, 'face/action_units', 10)
        self.pose_publisher = self.create_publisher(PoseStamped, 'face/head_pose', 10)
        # a steady-clock timer: it runs with use_sim_time before any /clock, and composed in one process
        self.timer = self.create_timer(0.005, self.timer_callback, clock=Clock(clock_type=ClockType.STEADY_TIME))
        self.started_at = None      # time.monotonic() of the first row
        self.start_signal = node_start.StartSignal()   # `neuroface graph` holds the rows until it is built
        self.start_stamp = None     # the node clock's time of the first row
        self.published = 0
        self.finished = False
        faces = sum(r.success for r in track.results)
        self.get_logger().info(f'replaying {path}: {len(track.results)} rows ({faces} with a face), '
                               f'{self.replay.duration:.2f} s on {self.au_publisher.topic_name} and '
                               f'{self.pose_publisher.topic_name}')

    def timer_callback(self):
        if self.started_at is None:
            wanted = self.get_parameter('wait_for_subscribers').value
            if min(self.au_publisher.get_subscription_count(), self.pose_publisher.get_subscription_count()) < wanted:
                return
            if not self.start_signal.given():
                return
            delay = self.get_parameter('start_delay').value
            self.started_at = time.monotonic() + delay
            self.start_stamp = self.get_clock().now() + Duration(nanoseconds=int(delay * 1e9))
        for _, offset, result in self.replay.due(time.monotonic() - self.started_at):
            header_stamp = (self.start_stamp + Duration(nanoseconds=int(round(offset * 1e9)))).to_msg()
            self.au_publisher.publish(named_vector(VECTOR_NAMES, action_unit_values(result), header_stamp,
                                                   frame_id=self.frame_id))
            if result.success:
                header = Header(stamp=header_stamp, frame_id=self.frame_id)
                self.pose_publisher.publish(AUExtractorNode.pose_message(header, result))  # as au_extractor builds it
            self.published += 1
        if self.replay.finished:
            self.timer.cancel()
            self.finished = True
            self.get_logger().info(f'end of {self.replay.track.path} after {self.published} rows')


def main(args=None):
    stop = ros_lifecycle.init(args)
    node = ros_lifecycle.build('openface_replay', OpenFaceReplayNode, (ValueError, FileNotFoundError))
    try:
        ros_lifecycle.spin(node, stop, finished=lambda: node.finished and node.get_parameter('shutdown_on_end').value)
    finally:
        ros_lifecycle.close(node)


if __name__ == '__main__':
    main()
