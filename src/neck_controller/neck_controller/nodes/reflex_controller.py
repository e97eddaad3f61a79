"""reflex_controller node: composed into the simulator's process; the physics loop calls
`update(time, period)` every 4 kHz step. Muscle commands in, diagnostics out. The controller
itself is reflex.py."""
import numpy as np
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from neuroface_msgs.msg import MuscleCommands
from rclpy.node import Node

from neck_controller.reflex import ReflexController
from neuroface import ros_lifecycle, stamps


class ReflexControllerNode(Node):
    def __init__(self, controller=None, muscle_names=None):
        """`controller`: the simulation's configured ReflexController; None builds one from config."""
        super().__init__('reflex_controller')
        from neuroface.paths import load_config
        cfg = load_config('neck/controller.yaml')['reflex']
        if controller is None:
            from neck_controller.model import build_neck
            muscles = build_neck().muscles
            controller = ReflexController()
            controller.configure(muscles.names, muscles.strain, muscles.strain_rate, cfg)
            controller.activate()
        self.controller = controller
        self.muscle_names = list(muscle_names or controller.muscle_names)
        # the gains' defaults are the model's own (config/neck/controller.yaml, which the offline simulation
        # reads too); config/ros/simulator.yaml may override them
        self.declare_parameter('kp', float(cfg['kp']))
        self.declare_parameter('kd', float(cfg['kd']))
        ros_lifecycle.declare_defaults(self, 'diagnostics_rate_hz')   # config/ros/simulator.yaml
        self.controller.set_gains(kp=self.get_parameter('kp').value, kd=self.get_parameter('kd').value)
        self.diagnostics_period = 1.0 / float(self.get_parameter('diagnostics_rate_hz').value)
        self.add_on_set_parameters_callback(self.parameters_callback)
        self.next_diagnostics = 0.0
        self.updates = 0
        self.commands = 0
        self.diagnostics_publisher = self.create_publisher(DiagnosticArray, '/neck/reflex/diagnostics', 10)
        self.create_subscription(MuscleCommands, '/neck/muscle_commands', self.command_callback, 10)

    def parameters_callback(self, params):
        from rcl_interfaces.msg import SetParametersResult
        for p in params:
            if p.name == 'kp':
                self.controller.set_gains(kp=float(p.value))
            elif p.name == 'kd':
                self.controller.set_gains(kd=float(p.value))
            elif p.name == 'diagnostics_rate_hz':
                self.diagnostics_period = 1.0 / float(p.value)
        return SetParametersResult(successful=True)

    def command_callback(self, msg):
        index = {name: i for i, name in enumerate(msg.name)}
        try:
            order = [index[name] for name in self.muscle_names]
        except KeyError as missing:
            self.get_logger().warn(f'muscle command lacks {missing}', throttle_duration_sec=5.0)
            return
        stamp = stamps.to_seconds(msg.header.stamp)
        self.controller.set_command(stamp, np.asarray(msg.strain_setpoint)[order],
                                    np.asarray(msg.strain_rate_setpoint)[order],
                                    np.asarray(msg.feedforward_activation)[order])
        self.commands += 1

    def update(self, time, period):
        """Called by the simulator's physics loop; returns the activation vector."""
        activation = self.controller.update(time, period)
        self.updates += 1
        if time >= self.next_diagnostics:
            self.next_diagnostics = time + self.diagnostics_period
            self.publish_diagnostics(time)
        return activation

    def publish_diagnostics(self, time):
        info = self.controller.diagnostics()
        status = DiagnosticStatus(name='neck/reflex_controller', hardware_id='neck')
        status.level = DiagnosticStatus.OK if self.commands else DiagnosticStatus.WARN
        status.message = 'running' if self.commands else 'no muscle commands yet'
        info.update(updates=self.updates, commands=self.commands, sim_time=time,
                    kp=float(self.controller.kp[0]), kd=float(self.controller.kd[0]))
        status.values = [KeyValue(key=k, value=str(v)) for k, v in info.items()]
        msg = DiagnosticArray()
        msg.header.stamp = self.get_clock().now().to_msg()
        msg.status = [status]
        self.diagnostics_publisher.publish(msg)


def main(args=None):
    """Standalone: serves parameters and commands for inspection; in use the simulator composes it."""
    stop = ros_lifecycle.init(args)
    node = ros_lifecycle.build('reflex_controller', ReflexControllerNode)
    try:
        ros_lifecycle.spin(node, stop)
    finally:
        ros_lifecycle.close(node)


if __name__ == '__main__':
    main()
