"""voluntary_controller node: head target + neck joint states in, muscle commands out (25 Hz of
simulation time, triggered by the joint-state stamps). The controller itself is voluntary.py."""
import numpy as np
from geometry_msgs.msg import PoseStamped, QuaternionStamped
from neuroface_msgs.msg import MuscleCommands
from rclpy.node import Node
from sensor_msgs.msg import JointState

from neck_controller.head_target import neck_target_from_camera_quaternion
from neck_controller.voluntary import build_voluntary_controller
from neuroface import ros_lifecycle
from neuroface.ros_messages import muscle_commands
from neuroface.stamps import to_seconds as stamp_seconds


class VoluntaryControllerNode(Node):
    def __init__(self):
        super().__init__('voluntary_controller')
        self.controller, spec = build_voluntary_controller()
        self.joint_names = list(spec.joint_names)
        self.muscle_names = list(spec.muscle_names)
        self.declare_parameter('rate_hz', 1.0 / self.controller.period)
        self.period = 1.0 / float(self.get_parameter('rate_hz').value)
        self.controller.period = self.period
        self.next_tick = None
        self.publisher = self.create_publisher(MuscleCommands, '/neck/muscle_commands', 10)
        self.create_subscription(QuaternionStamped, '/head/target', self.target_callback, 10)
        # the observed head pose (camera frame, from au_extractor) becomes the neck target
        self.create_subscription(PoseStamped, 'face/head_pose', self.head_pose_callback, 10)
        self.create_subscription(JointState, '/neck/joint_states', self.joint_state_callback, 10)

    def target_callback(self, msg):
        q = msg.quaternion
        self.controller.set_target(quaternion=(q.w, q.x, q.y, q.z))

    def head_pose_callback(self, msg):
        q = msg.pose.orientation
        if not np.all(np.isfinite([q.x, q.y, q.z, q.w])) or abs(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w - 1) > 0.1:
            self.get_logger().warn('face/head_pose: not a unit quaternion; ignored', throttle_duration_sec=5.0)
            return
        self.controller.set_target(neck_target_from_camera_quaternion(q.x, q.y, q.z, q.w))

    def joint_state_callback(self, msg):
        now = stamp_seconds(msg.header.stamp)
        if self.next_tick is not None and now + 1e-9 < self.next_tick:
            return
        self.next_tick = now + self.period if self.next_tick is None else max(self.next_tick + self.period, now)
        index = {name: i for i, name in enumerate(msg.name)}
        try:
            order = [index[name] for name in self.joint_names]
        except KeyError as missing:
            self.get_logger().warn(f'joint state lacks {missing}', throttle_duration_sec=5.0)
            return
        qpos = np.asarray(msg.position, dtype=float)[order]
        qvel = np.asarray(msg.velocity, dtype=float)[order] if len(msg.velocity) == len(msg.name) else None
        e_set, edot_set, a_ff = self.controller.update(now, self.period, qpos, qvel)
        self.publisher.publish(muscle_commands(self.muscle_names, e_set, edot_set, a_ff, msg.header.stamp))


def main(args=None):
    stop = ros_lifecycle.init(args)
    node = ros_lifecycle.build('voluntary_controller', VoluntaryControllerNode)
    try:
        ros_lifecycle.spin(node, stop)
    finally:
        ros_lifecycle.close(node)


if __name__ == '__main__':
    main()
