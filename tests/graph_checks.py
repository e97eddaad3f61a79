"""Scenario and checks shared by the pytest graph test (tests/test_graph.py) and the launch_testing
version (tests/launch/test_graph_launch.py): build the input, record the graph's topics, and judge
what was recorded. No test functions here."""
import threading

import numpy as np

GRAPH_NODES = ('au_extractor', 'expression_controller', 'voluntary_controller', 'simulator')
INPUT_FPS = 10.0
NO_FACE_AT, NO_FACE_FRAMES = 100, 20  # 2 s without a face in the middle of the input


def build_input_video(path, face_video, no_face_image, step=3):
    """WolfgangLanger (crying, then laughing, head turning) every `step`-th frame at 10 fps,
    with a 2 s stretch of a landscape (no face) spliced in. Returns the frame count."""
    import cv2
    capture = cv2.VideoCapture(str(face_video))
    frames = []
    index = 0
    while True:
        ok, bgr = capture.read()
        if not ok:
            break
        if index % step == 0:
            frames.append(bgr)
        index += 1
    capture.release()
    height, width = frames[0].shape[:2]
    landscape = cv2.resize(cv2.imread(str(no_face_image)), (width, height))
    frames[NO_FACE_AT:NO_FACE_AT] = [landscape] * NO_FACE_FRAMES
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*'mp4v'), INPUT_FPS, (width, height))
    for frame in frames:
        writer.write(frame)
    writer.release()
    return len(frames)


def stamp_key(stamp):
    return stamp.sec * 1000000000 + stamp.nanosec


class GraphRecorder:
    """Subscribes to the graph's outputs on `node` and keeps what arrives (thread-safe)."""

    def __init__(self, node):
        from geometry_msgs.msg import PoseStamped
        from rclpy.qos import qos_profile_sensor_data
        from sensor_msgs.msg import Image, JointState
        self.lock = threading.Lock()
        self.aus, self.poses, self.activations, self.renders, self.joint_states = {}, {}, {}, {}, 0
        self.camera_frames = 0
        node.create_subscription(JointState, 'face/action_units', self._store(self.aus), 50)
        node.create_subscription(PoseStamped, 'face/head_pose', self._store(self.poses), 50)
        node.create_subscription(JointState, 'face/muscle_activations', self._store(self.activations), 50)
        node.create_subscription(Image, 'face/image', self._store(self.renders), 50)
        node.create_subscription(JointState, '/neck/joint_states', self._count_joint_state, 10)
        node.create_subscription(Image, 'camera/image_raw', self._count_camera, qos_profile_sensor_data)

    def _store(self, table):
        def callback(msg):
            with self.lock:
                table[stamp_key(msg.header.stamp)] = msg
        return callback

    def _count_joint_state(self, _):
        self.joint_states += 1

    def _count_camera(self, _):
        self.camera_frames += 1


def source_series(recorder, au_names):
    """stamp -> (success, AU vector) of the source, from face/action_units."""
    from neuroface.ros_messages import vector_values
    series = {}
    for key, msg in sorted(recorder.aus.items()):
        series[key] = (vector_values(msg, ['success'])[0] > 0.5, vector_values(msg, au_names))
    return series


def rendered_measurements(recorder):
    """Re-extract AUs and head yaw from every rendered face (our own extractor, IMAGE mode)."""
    from face_perception.extractor import AUExtractor
    from neuroface.ros_messages import image_to_rgb
    measured = {}
    with AUExtractor(running_mode='image') as extractor:
        for key, msg in sorted(recorder.renders.items()):
            measured[key] = extractor.extract(image_to_rgb(msg))
    return measured


def paired(recorder, rendered, au_name):
    """(source, rendered) values of one AU for frames that have both a face and a render."""
    from face_perception.action_units import AU_NAMES
    source = source_series(recorder, AU_NAMES)
    k = AU_NAMES.index(au_name)
    pairs = [(source[key][1][k], rendered[key].aus[au_name]) for key in rendered
             if key in source and source[key][0] and rendered[key].success]
    return np.array(pairs)


def correlation(pairs):
    if len(pairs) < 10 or pairs[:, 0].std() == 0 or pairs[:, 1].std() == 0:
        return float('nan')
    return float(np.corrcoef(pairs[:, 0], pairs[:, 1])[0, 1])


def yaw_pairs(recorder, rendered):
    """(source yaw, rendered-head yaw) in rad for frames with a pose and a detected render."""
    from face_perception.head_pose import euler_xyz
    from neck_controller.posture import quat_to_matrix
    pairs = []
    for key, result in rendered.items():
        pose = recorder.poses.get(key)
        if pose is None or not result.success:
            continue
        q = pose.pose.orientation
        source_yaw = euler_xyz(quat_to_matrix((q.w, q.x, q.y, q.z)))[1]
        pairs.append((source_yaw, result.pose_euler[1]))
    return np.array(pairs)
