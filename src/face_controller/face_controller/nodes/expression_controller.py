"""expression_controller: AUs (face/action_units) in, 52 muscle + jaw activations (face/muscle_activations) out."""
from neuroface_msgs.msg import MuscleActivations
from rclpy.node import Node
from sensor_msgs.msg import JointState

from face_controller.controller import ExpressionController
from face_controller.network import ExpressionNetwork, default_weights_path
from neuroface import ros_lifecycle, stamps
from neuroface.ros_messages import muscle_activations, vector_values


class ExpressionControllerNode(Node):

    def __init__(self):
        super().__init__('expression_controller')
        # defaults: config/ros/expression_controller.yaml (weights '' = the shipped network; hold_time s of
        # success=0 before relaxing, relax_time s to blend to neutral)
        ros_lifecycle.declare_defaults(self, 'weights', 'normalize', 'normalize_warmup_frames', 'hold_time',
                                       'relax_time')
        network = ExpressionNetwork.load(self.get_parameter('weights').value or default_weights_path())
        self.controller = ExpressionController(
            network, self.get_parameter('normalize').value, self.get_parameter('normalize_warmup_frames').value,
            self.get_parameter('hold_time').value, self.get_parameter('relax_time').value)
        self.au_names = network.au_names
        self.publisher = self.create_publisher(MuscleActivations, 'face/muscle_activations', 10)
        self.subscription = self.create_subscription(JointState, 'face/action_units', self.aus_callback, 10)

    def aus_callback(self, msg):
        time_s = stamps.to_seconds(msg.header.stamp)
        try:
            success = vector_values(msg, ['success'])[0] > 0.5
            aus = vector_values(msg, self.au_names) if success else None
        except KeyError as error:
            self.get_logger().warn(f'face/action_units: {error}; treating as no face', throttle_duration_sec=2.0)
            aus = None
        activations = self.controller.update(aus, time_s)
        self.publisher.publish(muscle_activations(self.controller.names, activations, msg.header.stamp))


def main(args=None):
    stop = ros_lifecycle.init(args)
    node = ros_lifecycle.build('expression_controller', ExpressionControllerNode, (FileNotFoundError, ValueError))
    try:
        ros_lifecycle.spin(node, stop)
    finally:
        ros_lifecycle.close(node)


if __name__ == '__main__':
    main()
