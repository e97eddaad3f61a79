"""voluntary_controller and reflex_controller nodes: the head follows a /head/target through the
nodes, with the reflex node composed into a (hand-written) physics loop. Runs under tools/ros-isolated."""
import os

import numpy as np
import pytest

os.environ.setdefault('NUMBA_NUM_THREADS', '1')
rclpy = pytest.importorskip('rclpy')


@pytest.mark.ros
def test_nodes_turn_the_head_at_25_hz_of_sim_time():
    from diagnostic_msgs.msg import DiagnosticArray
    from geometry_msgs.msg import QuaternionStamped
    from rclpy.executors import SingleThreadedExecutor
    from sensor_msgs.msg import JointState
    from neck_controller.nodes.reflex_controller import ReflexControllerNode
    from neck_controller.nodes.voluntary_controller import VoluntaryControllerNode
    from neck_controller.simulation import NeckSimulation
    rclpy.init()
    try:
        sim = NeckSimulation(voluntary=False)
        vol = VoluntaryControllerNode(); ref = ReflexControllerNode(controller=sim.reflex)
        probe = rclpy.create_node('probe')
        js_pub = probe.create_publisher(JointState, '/neck/joint_states', 10)
        tg_pub = probe.create_publisher(QuaternionStamped, '/head/target', 10)
        diags = []; probe.create_subscription(DiagnosticArray, '/neck/reflex/diagnostics', diags.append, 10)
        ex = SingleThreadedExecutor()
        for n in (vol, ref, probe): ex.add_node(n)
        for _ in range(20): ex.spin_once(timeout_sec=0.05)
        q = QuaternionStamped(); yaw = np.deg2rad(30); q.quaternion.w = np.cos(yaw/2); q.quaternion.z = np.sin(yaw/2)
        tg_pub.publish(q)
        for _ in range(5): ex.spin_once(timeout_sec=0.02)
        for tick in range(40):   # 1 s of sim time, joint states at 100 Hz
            names, qp, qd = sim.joint_state()
            msg = JointState(name=names, position=qp.tolist(), velocity=qd.tolist())
            msg.header.stamp.sec = int(sim.time); msg.header.stamp.nanosec = int((sim.time % 1) * 1e9)
            js_pub.publish(msg)
            for _ in range(4): ex.spin_once(timeout_sec=0.01)
            for _ in range(100):   # physics loop calls the composed reflex node
                sim._mj.mj_step1(sim.model, sim.data); sim.muscles.sense(sim.data)
                a = ref.update(sim.time, sim.dt); sim.muscles.actuate(sim.data, a); sim._mj.mj_step2(sim.model, sim.data)
        for _ in range(10): ex.spin_once(timeout_sec=0.02)
        assert 20 <= ref.commands <= 26           # 25 Hz of simulation time, not wall time
        assert abs(sim.head_euler()[0] - 30.0) < 2.0
        assert diags and diags[-1].status[0].name == 'neck/reflex_controller'
    finally:
        rclpy.shutdown()
