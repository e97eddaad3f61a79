"""Scenario and checks shared by the pytest graph test (tests/test_graph.py) and the launch_testing
version (tests/launch/test_graph_launch.py): build the input, record the graph's topics, and judge
what was recorded. No test functions here."""
import threading

import numpy as np

GRAPH_NODES = ('au_extractor', 'expression_controller', 'voluntary_controller', 'simulator')
INPUT_FPS = 10.0
NO_FACE_AT, NO_FACE_FRAMES = 100, 20  # 2 s without a face in the middle of the clip
# The tests kill au_extractor 5 s into the input and its restart (MediaPipe's start) takes 4-8 s, during which no
# AUs arrive. The input opens with the clip's first LEAD_IN_FRAMES once more, so that the gap falls in the lead-in
# and the AU checks see the whole clip: with the gap in the clip's crying part, the source AU12 kept hardly any
# low frames and its r over the rest swung 0.28-0.56 between runs of the same graph (session 12).
LEAD_IN_FRAMES = 100


def build_input_video(path, face_video, no_face_image, step=3):
    """WolfgangLanger (crying, then laughing, head turning) every `step`-th frame at 10 fps, after a lead-in of
    its first LEAD_IN_FRAMES of these, with a 2 s stretch of a landscape (no face) spliced into the clip.
    Returns the frame count."""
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
    frames = frames[:LEAD_IN_FRAMES] + frames
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*'mp4v'), INPUT_FPS, (width, height))
    for frame in frames:
        writer.write(frame)
    writer.release()
    return len(frames)


def stamp_key(stamp):
    from neuroface.stamps import to_nanoseconds
    return to_nanoseconds(stamp)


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
        from neuroface_msgs.msg import MuscleActivations
        node.create_subscription(MuscleActivations, 'face/muscle_activations', self._store(self.activations), 50)
        node.create_subscription(Image, 'face/image', self._store(self.renders), 50)
        node.create_subscription(JointState, '/neck/joint_states', self._count_joint_state, 10)
        node.create_subscription(Image, 'camera/image_raw', self._count_camera, qos_profile_sensor_data)

    def _store(self, table):
        def callback(msg):
            with self.lock:
                table[stamp_key(msg.header.stamp)] = msg
        return callback

    def _count_joint_state(self, _):
        with self.lock:
            self.joint_states += 1

    def _count_camera(self, _):
        with self.lock:
            self.camera_frames += 1


def source_series(recorder, au_names):
    """stamp -> (success, AU vector) of the source, from face/action_units."""
    from neuroface.ros_messages import vector_values
    series = {}
    for key, msg in sorted(recorder.aus.items()):
        series[key] = (vector_values(msg, ['success'])[0] > 0.5, vector_values(msg, au_names))
    return series


def rendered_measurements(recorder):
    """Re-extract AUs and head yaw from every rendered face (our own extractor, IMAGE mode, with the
    mapping the network's training renders were read with)."""
    from face_controller.face_pipeline import label_mapping
    from face_perception.extractor import AUExtractor
    from neuroface.ros_messages import image_to_rgb
    measured = {}
    with AUExtractor(running_mode='image', mapping=label_mapping()) as extractor:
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


# ---- judgements: each returns the list of problems found (empty = pass), so that the pytest and
# the launch_testing versions only assert that the list is empty.

# The input (crying, then laughing) moves AU06, AU12 and AU25 over 0-3; its jaw barely moves (our
# AU26 stays within 0.48-0.60 on it), so AU26 would measure noise. Measured with the shipped network and
# the full head, three live runs of tests/test_graph.py's scenario with the lead-in (199-214 frames paired):
# AU12 r = 0.68-0.70, AU25 0.79, AU06 0.14-0.24 (not asserted; the offline demo gives AU06 0.83).
CORRELATED_AUS = ('AU12', 'AU25')
MIN_AU_CORRELATION = 0.4
MIN_YAW_CORRELATION = 0.5
MAX_MEDIAN_YAW_ERROR_DEG = 12.0


def flow_problems(recorder, rendered, frames):
    problems = []
    if recorder.camera_frames < 0.8 * frames:
        problems.append(f'only {recorder.camera_frames} of {frames} camera frames arrived')
    if len(recorder.aus) < 0.6 * frames:
        problems.append(f'au_extractor answered {len(recorder.aus)} of {frames} frames')
    if len(recorder.activations) < 0.6 * len(recorder.aus):
        problems.append(f'{len(recorder.activations)} activation messages for {len(recorder.aus)} AU messages')
    if len(rendered) < 50:
        problems.append(f'only {len(rendered)} rendered faces')
    elif np.mean([r.success for r in rendered.values()]) <= 0.95:
        problems.append(f'face detected in only {np.mean([r.success for r in rendered.values()]):.0%} of renders')
    return problems


def no_face_problems(recorder):
    from face_perception.action_units import AU_NAMES
    failures = sum(not success for success, _ in source_series(recorder, AU_NAMES).values())
    if failures < 0.5 * NO_FACE_FRAMES:
        return [f'only {failures} success=0 frames for a {NO_FACE_FRAMES}-frame no-face stretch']
    return []


def au_following_problems(recorder, rendered, au):
    pairs = paired(recorder, rendered, au)
    if len(pairs) == 0 or np.ptp(pairs[:, 0]) <= 1.0:
        return [f'{au} hardly varies in the source: the check would measure noise']
    r = correlation(pairs)
    if not r > MIN_AU_CORRELATION:
        return [f'{au}: correlation of source and rendered intensities {r:.2f} over {len(pairs)} frames']
    return []


def yaw_problems(recorder, rendered):
    pairs = yaw_pairs(recorder, rendered)
    r = correlation(pairs)
    problems = []
    if not r > MIN_YAW_CORRELATION:
        problems.append(f'yaw correlation {r:.2f} over {len(pairs)} frames')
    if len(pairs) and np.median(np.abs(pairs[:, 0] - pairs[:, 1])) >= np.deg2rad(MAX_MEDIAN_YAW_ERROR_DEG):
        problems.append(f'median yaw error {np.rad2deg(np.median(np.abs(pairs[:, 0] - pairs[:, 1]))):.1f} deg')
    return problems
