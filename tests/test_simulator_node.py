"""The simulator node on its own: one face frame per frame slot of simulation time, no more (real
time) and no fewer (real_time_factor 0: the physics waits for every face frame), and the face
follows the activations it is sent."""
import time

import numpy as np
import pytest
from sensor_msgs.msg import Image, JointState

pytestmark = [pytest.mark.ros]


from neuroface.stamps import to_seconds as stamp_seconds  # noqa: E402


@pytest.mark.parametrize('real_time_factor', [0.0, 1.0])
def test_one_frame_per_slot(node_processes, ros_node, real_time_factor):
    frames = []
    ros_node.create_subscription(Image, 'face/image', frames.append, 100)
    process = node_processes.start('simulator', params={'real_time_factor': real_time_factor, 'max_sim_time': 4.0,
                                                        'frame_rate_hz': 25.0, 'mesh_rate_hz': 0.0,
                                                        'wait_for_subscribers': 1})
    assert ros_node.spin_until(lambda: process.poll() is not None, timeout=90), 'simulator did not stop at max_sim_time'
    ros_node.spin_until(lambda: False, timeout=1.0)  # the last frames in flight
    assert process.returncode == 0, node_processes.log(process)[-2000:]
    stamps = np.array([stamp_seconds(f.header.stamp) for f in frames])
    assert np.all(np.diff(stamps) > 0), 'frame stamps (simulation time) must increase: a slot rendered twice?'
    assert len(frames) <= 4.0 * 25 + 1
    if real_time_factor == 0.0:
        assert len(frames) >= 4.0 * 25 - 1, f'{len(frames)} frames for 100 slots in lockstep'
        assert np.allclose(np.diff(stamps), 0.04, atol=0.011)
    else:
        assert len(frames) >= 0.5 * 4.0 * 25, f'only {len(frames)} of 100 slots rendered in real time'


@pytest.mark.parametrize('face_model', ['full', 'reduced'])
def test_face_follows_the_activations(node_processes, ros_node, face_model):
    from face_sim.muscles import ACTUATOR_NAMES, neutral_activation
    from neuroface_msgs.msg import MuscleActivations
    from neuroface.ros_messages import image_to_rgb, muscle_activations
    frames = []
    ros_node.create_subscription(Image, 'face/image', frames.append, 10)
    publisher = ros_node.create_publisher(MuscleActivations, 'face/muscle_activations', 10)
    node_processes.start('simulator', params={'mesh_rate_hz': 0.0, 'face_model': face_model})
    assert ros_node.spin_until(lambda: len(frames) >= 5, timeout=60)
    neutral = image_to_rgb(frames[-1]).astype(float)
    jaw_open = neutral_activation()
    jaw_open[list(ACTUATOR_NAMES).index('jaw_rotation')] = 1.0
    sent = time.time()
    stamp = ros_node.get_clock().now().to_msg()
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline:
        publisher.publish(muscle_activations(ACTUATOR_NAMES, jaw_open, stamp))
        count = len(frames)
        ros_node.spin_until(lambda: len(frames) > count, timeout=1.0)
        if stamp_seconds(frames[-1].header.stamp) >= sent - 1.0 and len(frames) > count + 10:
            break
    assert stamp_seconds(frames[-1].header.stamp) == pytest.approx(stamp_seconds(stamp)), \
        'face/image carries the stamp of the activations it shows'
    changed = np.abs(image_to_rgb(frames[-1]).astype(float) - neutral).mean()
    assert changed > 1.0, f'opening the jaw changed the render by only {changed:.2f} grey levels on average'


def test_face_mesh_marker_for_rviz(node_processes, ros_node):
    from visualization_msgs.msg import Marker
    markers = []
    ros_node.create_subscription(Marker, 'face/mesh', markers.append, 10)
    node_processes.start('simulator', params={'mesh_rate_hz': 2.0})
    assert ros_node.spin_until(lambda: len(markers) >= 2, timeout=60), 'no face/mesh marker'
    marker = markers[-1]
    assert marker.type == Marker.TRIANGLE_LIST and marker.header.frame_id == 'head'
    points = np.array([(p.x, p.y, p.z) for p in marker.points])
    assert len(points) > 0 and len(points) % 3 == 0
    extent = points.max(axis=0) - points.min(axis=0)
    assert np.all(np.isfinite(points)) and 0.08 < extent.max() < 0.4, f'face extent {extent} m'
    assert stamp_seconds(markers[-1].header.stamp) > stamp_seconds(markers[0].header.stamp)


def test_neck_markers_move_with_the_joint_states(node_processes, ros_node):
    """/neck/markers: C7..C1 and the skull where the joint state of the same stamp puts them (checked
    against MuJoCo's own kinematics of that joint state), turning with the head when a target is sent."""
    import mujoco
    from geometry_msgs.msg import QuaternionStamped
    from visualization_msgs.msg import Marker, MarkerArray
    from neck_controller.model import build_neck
    from neck_controller.skeleton import NECK_TO_HEAD, NeckSkeleton
    from neck_controller.posture import quat_to_matrix
    joint_states, arrays = {}, []
    ros_node.create_subscription(JointState, '/neck/joint_states',
                                 lambda m: joint_states.__setitem__(stamp_seconds(m.header.stamp), m), 200)
    ros_node.create_subscription(MarkerArray, '/neck/markers', arrays.append, 50)
    target = ros_node.create_publisher(QuaternionStamped, '/head/target', 10)
    node_processes.start('simulator', params={'mesh_rate_hz': 0.0, 'skeleton_rate_hz': 10.0})
    node_processes.start('voluntary_controller')
    assert ros_node.spin_until(lambda: len(arrays) >= 5, timeout=60), 'no /neck/markers'
    first = arrays[-1]
    assert [m.text for m in first.markers] == ['C7', 'C6', 'C5', 'C4', 'C3', 'C2', 'C1', 'skull']
    assert all(m.header.frame_id == 'head' and m.ns == 'neck' for m in first.markers)
    assert first.markers[-1].type == Marker.SPHERE and first.markers[0].type == Marker.CYLINDER
    yaw = np.deg2rad(30.0)
    message = QuaternionStamped()
    message.quaternion.w, message.quaternion.z = np.cos(yaw / 2), np.sin(yaw / 2)
    count = len(arrays)
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline and len(arrays) < count + 20:   # 2 s of simulation
        target.publish(message)
        ros_node.spin_until(lambda: False, timeout=0.2)
    assert len(arrays) >= count + 10, 'markers stopped'
    neck = build_neck()
    data = mujoco.MjData(neck.model)
    skeleton = NeckSkeleton()
    shapes = {shape.name: shape for shape in skeleton.shapes}
    checked = 0
    for array in arrays[-10:]:
        state = joint_states.get(stamp_seconds(array.markers[0].header.stamp))
        if state is None:
            continue
        index = {n: i for i, n in enumerate(state.name)}
        data.qpos[:] = [state.position[index[n]] for n in neck.spec.joint_names]
        mujoco.mj_kinematics(neck.model, data)
        for marker in array.markers:
            body = neck.model.body(marker.text).id
            p = marker.pose.position
            q = marker.pose.orientation
            rotation = NECK_TO_HEAD.T @ quat_to_matrix((q.w, q.x, q.y, q.z))
            np.testing.assert_allclose(rotation, data.xmat[body].reshape(3, 3), atol=1e-6)
            # the marker's centre is the body's origin moved along its own axes (cylinder: half its height)
            centre = NECK_TO_HEAD.T @ (np.array([p.x, p.y, p.z]) - skeleton.origin)
            np.testing.assert_allclose(rotation.T @ (centre - data.xpos[body]), shapes[marker.text].centre, atol=1e-6)
        checked += 1
    assert checked >= 5, 'markers carry the stamp of a published joint state'
    skull_then = quat_to_matrix([getattr(first.markers[-1].pose.orientation, a) for a in 'wxyz'])
    skull_now = quat_to_matrix([getattr(arrays[-1].markers[-1].pose.orientation, a) for a in 'wxyz'])
    turned = np.rad2deg(np.arccos(np.clip((np.trace(skull_now @ skull_then.T) - 1) / 2, -1, 1)))
    assert 20.0 < turned < 40.0, f'the skull marker turned {turned:.1f} deg for a 30 deg yaw target'
    c1_then = np.array([[m.pose.position.x, m.pose.position.y, m.pose.position.z] for m in first.markers])
    c1_now = np.array([[m.pose.position.x, m.pose.position.y, m.pose.position.z] for m in arrays[-1].markers])
    assert np.abs(c1_now - c1_then).max() > 0.002, 'the markers must move with the neck'


def test_an_unknown_face_model_stops_the_simulator_with_its_name(node_processes):
    process = node_processes.start('simulator', params={'face_model': 'tissue'})
    assert process.wait(60) == 2
    log = node_processes.log(process)
    assert "face_model must be 'full'" in log and "'tissue'" in log, log[-2000:]


def test_every_activation_gets_its_frame(node_processes, ros_node):
    """render_on_activation: 30 activations a second, each with its own stamp, reach face/image each in a frame
    of its own, though the slots run at 10 Hz (slots alone could show at most a third of them)."""
    from face_sim.muscles import ACTUATOR_NAMES, neutral_activation
    from neuroface_msgs.msg import MuscleActivations
    from neuroface.ros_messages import muscle_activations
    frames = []
    ros_node.create_subscription(Image, 'face/image', frames.append, 100)
    publisher = ros_node.create_publisher(MuscleActivations, 'face/muscle_activations', 100)
    node_processes.start('simulator', params={'mesh_rate_hz': 0.0, 'frame_rate_hz': 10.0, 'skeleton_rate_hz': 0.0})
    assert ros_node.spin_until(lambda: len(frames) >= 3, timeout=60)
    sent = []
    activation = neutral_activation()
    for k in range(90):
        activation[list(ACTUATOR_NAMES).index('jaw_rotation')] = 0.5 * (1 + np.sin(k / 5))
        stamp = ros_node.get_clock().now().to_msg()
        sent.append(stamp_seconds(stamp))
        publisher.publish(muscle_activations(ACTUATOR_NAMES, activation, stamp))
        ros_node.spin_until(lambda: False, timeout=1 / 30)
    ros_node.spin_until(lambda: False, timeout=1.0)
    shown = {stamp_seconds(f.header.stamp) for f in frames}
    reached = sum(1 for s in sent if s in shown)
    assert reached >= 0.75 * len(sent), f'{reached} of {len(sent)} activations shown in a frame of their own'
