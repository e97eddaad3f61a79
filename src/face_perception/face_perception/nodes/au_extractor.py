"""au_extractor: sensor_msgs/Image in; AUs (JointState as a stamped named vector) and head pose out for
the face the avatar follows, and REP-155 (ROS4HRI) output for every face in view.

`face/action_units` carries the 17 AU intensities (0-5) followed by `success` (1/0) and
`confidence`; a frame without a face, or a frame that is not a valid image, gives success=0
with all AUs 0 and no pose message. Both outputs carry the frame's own stamp.

Where hri_msgs is importable: /humans/faces/tracked (IdsList) every frame, and per face in view
/humans/faces/<id>/roi, /facs and /expression, stamped and framed as the image (face_perception.rep155).
Per-face publishers appear with a face and go when the tracker drops it.
"""
import numpy as np
from geometry_msgs.msg import PoseStamped
from rclpy.node import Node
from rclpy.qos import QoSProfile, qos_profile_sensor_data
from sensor_msgs.msg import Image, JointState

from face_perception import rep155
from face_perception.action_units import AU_NAMES
from face_perception.expressions import ExpressionReader
from face_perception.extractor import FACE_SELECTIONS, AUExtractor, FaceResult, neutral_from_image
from face_perception.face_tracker import FaceTracker
from face_perception.normalization import OnlineAUNormalizer
from neuroface import ros_lifecycle, stamps
from neuroface.ros_messages import BadImage, image_to_rgb, named_vector

VECTOR_NAMES = list(AU_NAMES) + ['success', 'confidence']


class AUExtractorNode(Node):

    def __init__(self):
        super().__init__('au_extractor')
        # defaults and their meaning: config/ros/au_extractor.yaml (face_selection largest | central | first | id,
        # face_id with id, max_faces per frame, face_retention_frames unseen keeping the id, rep155 output,
        # online normalize, neutral_image: a neutral photo for the chin (AU17), '' = the stream's own)
        ros_lifecycle.declare_defaults(self, 'face_selection', 'face_id', 'max_faces', 'face_retention_frames',
                                       'rep155', 'normalize', 'normalize_warmup_frames', 'neutral_image',
                                       'image_queue_depth')
        selection = self.get_parameter('face_selection').value
        if selection not in FACE_SELECTIONS:
            raise ValueError(f'parameter face_selection must be one of {FACE_SELECTIONS}, got {selection!r}')
        neutral_image = self.get_parameter('neutral_image').value
        neutral = neutral_from_image(neutral_image, 'parameter neutral_image')
        retention = self.get_parameter('face_retention_frames').value
        self.extractor = AUExtractor(running_mode='video', face_selection=selection, neutral=neutral,
                                     face_id=self.get_parameter('face_id').value,
                                     max_faces=self.get_parameter('max_faces').value,
                                     tracker=FaceTracker(retention_frames=retention))
        self.normalizer = (OnlineAUNormalizer(len(AU_NAMES), self.get_parameter('normalize_warmup_frames').value)
                           if self.get_parameter('normalize').value else None)
        self.au_publisher = self.create_publisher(JointState, 'face/action_units', 10)
        self.pose_publisher = self.create_publisher(PoseStamped, 'face/head_pose', 10)
        depth = int(self.get_parameter('image_queue_depth').value)
        if depth < 1:
            raise ValueError(f'parameter image_queue_depth must be >= 1, got {depth}')
        camera_qos = QoSProfile(depth=depth, reliability=qos_profile_sensor_data.reliability,
                                durability=qos_profile_sensor_data.durability, history=qos_profile_sensor_data.history)
        self.subscription = self.create_subscription(Image, 'camera/image_raw', self.image_callback, camera_qos)
        self.frames = self.faces = 0
        self.hri = None
        if self.get_parameter('rep155').value:
            try:
                import hri_msgs.msg as hri
            except ImportError as error:
                self.get_logger().info(f'REP-155 output off: hri_msgs not importable ({error}); '
                                       'face/action_units and face/head_pose only')
            else:
                self.hri = hri
                self.expressions = ExpressionReader()
                self.tracked_publisher = self.create_publisher(hri.IdsList, f'{rep155.FACES_NS}/tracked', 1)
                self.face_publishers = {}  # face id -> {'roi': publisher, 'facs': ..., 'expression': ...}
                self.get_logger().info(f'REP-155 output on: {rep155.FACES_NS}/tracked and '
                                       f'{rep155.FACES_NS}/<id>/roi, facs, expression')
        else:
            self.get_logger().info('REP-155 output off (parameter rep155 false)')

    def image_callback(self, msg):
        self.frames += 1
        stamp_ms = stamps.to_milliseconds(msg.header.stamp)
        faces = None
        try:
            rgb = image_to_rgb(msg)
            faces, result = self.extractor.extract_faces(rgb, timestamp_ms=stamp_ms)
        except BadImage as error:
            result = FaceResult(False, reason=f'bad image: {error}')
        if self.hri is not None and faces is not None:
            self.publish_rep155(msg.header, faces, rgb.shape[1], rgb.shape[0])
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

    def publish_rep155(self, header, faces, width, height):
        hri = self.hri
        tracked = [track.id for track in self.extractor.tracker.tracks]
        for gone in set(self.face_publishers) - set(tracked):
            for publisher in self.face_publishers.pop(gone).values():
                self.destroy_publisher(publisher)
        for face in faces:
            publishers = self.face_publishers.get(face.face_id)
            if publishers is None:
                publishers = self.face_publishers[face.face_id] = {
                    'roi': self.create_publisher(hri.NormalizedRegionOfInterest2D,
                                                 rep155.face_topic(face.face_id, 'roi'), 1),
                    'facs': self.create_publisher(hri.FacialActionUnits, rep155.face_topic(face.face_id, 'facs'), 1),
                    'expression': self.create_publisher(hri.Expression,
                                                        rep155.face_topic(face.face_id, 'expression'), 1)}
            roi = hri.NormalizedRegionOfInterest2D(header=header, c=float(face.confidence))
            roi.xmin, roi.ymin, roi.xmax, roi.ymax = rep155.normalized_roi(face.box, width, height)
            intensity, confidence = rep155.facs_slots(face.aus, face.confidence)
            facs = hri.FacialActionUnits(header=header, intensity=intensity, confidence=confidence)
            estimate = self.expressions(face.aus)
            expression = hri.Expression(header=header, expression=estimate.expression, valence=estimate.valence,
                                        arousal=estimate.arousal,
                                        confidence=float(estimate.confidence * face.confidence))
            publishers['roi'].publish(roi)
            publishers['facs'].publish(facs)
            publishers['expression'].publish(expression)
        self.tracked_publisher.publish(hri.IdsList(header=header, ids=tracked))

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
