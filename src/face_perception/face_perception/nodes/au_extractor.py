"""au_extractor: sensor_msgs/Image in; AUs (JointState as a stamped named vector) and head pose out.

`face/action_units` carries the 17 AU intensities (0-5) followed by `success` (1/0) and
`confidence`; a frame without a face, or a frame that is not a valid image, gives success=0
with all AUs 0 and no pose message. Both outputs carry the frame's own stamp.
"""
import numpy as np
from geometry_msgs.msg import PoseStamped
from rclpy.node import Node
from rclpy.qos import qos_profile_sensor_data
from sensor_msgs.msg import Image, JointState

from face_perception.action_units import AU_NAMES
from face_perception.extractor import FACE_SELECTIONS, AUExtractor, FaceResult, neutral_from_image
from face_perception.normalization import OnlineAUNormalizer
from neuroface import ros_lifecycle
from neuroface.ros_messages import BadImage, image_to_rgb, named_vector

VECTOR_NAMES = list(AU_NAMES) + ['success', 'confidence']


class AUExtractorNode(Node):

    def __init__(self):
        super().__init__('au_extractor')
        self.declare_parameter('face_selection', 'largest')  # largest | central | first
        self.declare_parameter('normalize', False)           # online per-AU normalization
        self.declare_parameter('normalize_warmup_frames', 30)
        # a neutral photo of the subject, against which the chin (AU17) is read; '' = the stream's own
        # least raised chin so far (face_perception.neutral)
        self.declare_parameter('neutral_image', '')
        selection = self.get_parameter('face_selection').value
        if selection not in FACE_SELECTIONS:
            raise ValueError(f'parameter face_selection must be one of {FACE_SELECTIONS}, got {selection!r}')
        neutral_image = self.get_parameter('neutral_image').value
        neutral = neutral_from_image(neutral_image, 'parameter neutral_image')
        self.extractor = AUExtractor(running_mode='video', face_selection=selection, neutral=neutral)
        self.normalizer = (OnlineAUNormalizer(len(AU_NAMES), self.get_parameter('normalize_warmup_frames').value)
                           if self.get_parameter('normalize').value else None)
        self.au_publisher = self.create_publisher(JointState, 'face/action_units', 10)
        self.pose_publisher = self.create_publisher(PoseStamped, 'face/head_pose', 10)
        self.subscription = self.create_subscription(Image, 'camera/image_raw', self.image_callback,
                                                     qos_profile_sensor_data)
        self.frames = self.faces = 0

    def image_callback(self, msg):
        self.frames += 1
        stamp_ms = msg.header.stamp.sec * 1000.0 + msg.header.stamp.nanosec / 1e6
        try:
            result = self.extractor.extract(image_to_rgb(msg), timestamp_ms=stamp_ms)
        except BadImage as error:
            result = FaceResult(False, reason=f'bad image: {error}')
        if not result.success:
            self.get_logger().warn(f'frame {self.frames}: success=0 ({result.reason})', throttle_duration_sec=2.0)
            values = [0.0] * len(AU_NAMES) + [0.0, 0.0]
        else:
            self.faces += 1
            aus = result.au_vector()
            if self.normalizer is not None:
                aus = self.normalizer(aus)
            values = list(aus) + [1.0, result.confidence]
            self.pose_publisher.publish(self.pose_message(msg.header, result))
        self.au_publisher.publish(named_vector(VECTOR_NAMES, values, msg.header.stamp, frame_id=msg.header.frame_id))

    @staticmethod
    def pose_message(header, result):
        pose = PoseStamped()
        pose.header = header
        x, y, z = np.asarray(result.translation_mm) / 1000.0
        pose.pose.position.x, pose.pose.position.y, pose.pose.position.z = float(x), float(y), float(z)
        qx, qy, qz, qw = result.pose_quaternion
        pose.pose.orientation.x, pose.pose.orientation.y = float(qx), float(qy)
        pose.pose.orientation.z, pose.pose.orientation.w = float(qz), float(qw)
        return pose


def main(args=None):
    stop = ros_lifecycle.init(args)
    node = ros_lifecycle.build('au_extractor', AUExtractorNode)
    try:
        ros_lifecycle.spin(node, stop)
    finally:
        node.extractor.close()
        ros_lifecycle.close(node)


if __name__ == '__main__':
    main()
