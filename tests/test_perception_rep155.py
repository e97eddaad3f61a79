"""REP-155 (ROS4HRI) output of the au_extractor node over DDS: every face of an image folder under
/humans/faces/..., face/action_units still following one face, the node without hri_msgs, and a bag of
REP-155 output recorded with `neuroface bag record` that replays to the same messages."""
import os
import shutil
import signal
import subprocess
import sys
import time

import pytest

pytestmark = pytest.mark.ros


def _require_hri_msgs():
    try:
        import hri_msgs.msg  # noqa: F401
    except ImportError as error:
        if os.environ.get('NEUROFACE_REQUIRE_LAUNCH') == '1':
            raise
        pytest.skip(f'hri_msgs not importable ({error}): ../shared/ros2/install-launch.sh .venv builds it')


@pytest.fixture
def multi_face_folder(tmp_path, asset):
    folder = tmp_path / 'multi'
    folder.mkdir()
    shutil.copy(asset('multi_face.jpg'), folder / 'multi_face.jpg')
    return folder


def _stamp(msg):
    return (msg.header.stamp.sec, msg.header.stamp.nanosec)


def test_every_face_on_humans_faces(node_processes, ros_node, multi_face_folder):
    _require_hri_msgs()
    from hri_msgs.msg import Expression, FacialActionUnits, IdsList, NormalizedRegionOfInterest2D
    from sensor_msgs.msg import JointState
    tracked, per_face, aus = [], {}, {}
    ros_node.create_subscription(IdsList, '/humans/faces/tracked', tracked.append, 10)
    ros_node.create_subscription(JointState, 'face/action_units', lambda m: aus.__setitem__(_stamp(m), m), 10)
    extractor = node_processes.start('au_extractor', params={'max_faces': 10})
    source = node_processes.start('video_source', params={'source': multi_face_folder, 'fps': 4.0, 'loop': True})
    assert ros_node.spin_until(lambda: any(len(m.ids) == 2 for m in tracked), timeout=60), \
        node_processes.log(extractor) + node_processes.log(source)
    ids = next(m.ids for m in tracked if len(m.ids) == 2)
    assert len(set(ids)) == 2 and all(i.startswith('f') for i in ids)
    for face_id in ids:
        per_face[face_id] = {'facs': [], 'roi': [], 'expression': []}
        for name, cls in (('facs', FacialActionUnits), ('roi', NormalizedRegionOfInterest2D), ('expression', Expression)):
            ros_node.create_subscription(cls, f'/humans/faces/{face_id}/{name}', per_face[face_id][name].append, 10)
    assert ros_node.spin_until(lambda: all(len(t) >= 3 for f in per_face.values() for t in f.values()), timeout=30)
    # ids stay while the (same) faces stay in view: every later tracked list is the same pair
    later = tracked[-3:]
    assert all(list(m.ids) == list(ids) for m in later), [list(m.ids) for m in later]
    log = node_processes.log(extractor)
    assert log.count('REP-155 output on') == 1
    for face_id, topics in per_face.items():
        facs = topics['facs'][-1]
        assert len(facs.intensity) == len(facs.confidence) == 99
        assert facs.header.frame_id == 'camera'
        assert 0.0 <= facs.intensity[12] <= 5.0 and facs.confidence[12] > 0.5
        assert facs.confidence[3] == 0.0 and facs.intensity[3] == 0.0        # AU3 is not a FACS code we read
        roi = topics['roi'][-1]
        assert 0.0 <= roi.xmin < roi.xmax <= 1.0 and 0.0 <= roi.ymin < roi.ymax <= 1.0 and roi.c > 0.5
        expression = topics['expression'][-1]
        assert expression.expression in ('neutral', 'happy', 'sad', 'surprised', 'scared', 'angry', 'disgusted')
        assert -1.0 <= expression.valence <= 1.0 and 0.0 <= expression.confidence <= 1.0
    # the two faces are read separately (py-feat's smiling face: AU12 2.9 vs 0.7)
    au12 = sorted(per_face[f]['facs'][-1].intensity[12] for f in ids)
    assert au12[1] - au12[0] > 1.0, au12
    # face/action_units follows one face: its AU12 is that face's facs slot 12 at the same stamp
    assert ros_node.spin_until(lambda: any(_stamp(m) in aus for f in ids for m in per_face[f]['facs']), timeout=10)
    followed = set()
    for face_id in ids:
        for facs in per_face[face_id]['facs']:
            vector = aus.get(_stamp(facs))
            if vector is not None and abs(dict(zip(vector.name, vector.position))['AU12'] - facs.intensity[12]) < 1e-4:
                followed.add(face_id)
    assert len(followed) == 1, f'face/action_units should follow exactly one face, matched {followed}'
    # ros2 topic echo, as a user would check it (--no-daemon: a daemon would outlive the test)
    if shutil.which('ros2'):
        echo = subprocess.run(['ros2', 'topic', 'echo', '--once', '--no-daemon', '--spin-time', '5',
                               f'/humans/faces/{ids[0]}/facs', 'hri_msgs/msg/FacialActionUnits'],
                              capture_output=True, text=True, timeout=60, start_new_session=True)
        assert echo.returncode == 0 and 'intensity:' in echo.stdout and 'confidence:' in echo.stdout, echo.stderr


def test_without_hri_msgs_rep155_is_off_and_said_once(node_processes, ros_node, rgb_of):
    from rclpy.qos import qos_profile_sensor_data
    from sensor_msgs.msg import Image, JointState
    from neuroface.ros_messages import rgb_to_image
    env = dict(os.environ)
    env['PYTHONPATH'] = os.pathsep.join(p for p in env.get('PYTHONPATH', '').split(os.pathsep)
                                        if p and not os.path.isdir(os.path.join(p, 'hri_msgs')))
    check = subprocess.run([sys.executable, '-c', 'import hri_msgs.msg'], env=env, capture_output=True)
    if check.returncode == 0:
        pytest.skip('hri_msgs is importable without PYTHONPATH here (a ROS distribution): cannot take it away')
    outputs = []
    ros_node.create_subscription(JointState, 'face/action_units', outputs.append, 10)
    publisher = ros_node.create_publisher(Image, 'camera/image_raw', qos_profile_sensor_data)
    process = node_processes.start('au_extractor', env=env)
    assert ros_node.spin_until(lambda: publisher.get_subscription_count() > 0, timeout=30), node_processes.log(process)
    happy = rgb_of('happy.jpg')
    for _ in range(40):
        publisher.publish(rgb_to_image(happy, ros_node.get_clock().now().to_msg()))
        if ros_node.spin_until(lambda: len(outputs) >= 3, timeout=0.3):
            break
    assert len(outputs) >= 3, node_processes.log(process)
    topics = [name for name, _ in ros_node.get_topic_names_and_types()]
    assert not [t for t in topics if t.startswith('/humans/')], topics
    assert node_processes.stop(process) == 0
    log = node_processes.log(process)
    assert log.count('REP-155 output off: hri_msgs not importable') == 1, log


def test_rosbag_of_rep155_output_replays_to_the_same_messages(node_processes, ros_node, tmp_path, asset):
    _require_hri_msgs()
    from rclpy.qos import QoSProfile
    from hri_msgs.msg import FacialActionUnits, IdsList
    from face_perception.bags import bag_info, raw_messages, write_video_bag
    video_bag = tmp_path / 'video_bag'
    write_video_bag(asset('single_face.mp4'), video_bag, storage='mcap')
    out = tmp_path / 'rep155_bag'
    topics = ['/humans/faces/tracked', '/humans/faces/f0001/facs', '/humans/faces/f0001/roi',
              '/humans/faces/f0001/expression']
    extractor = node_processes.start('au_extractor')
    def default_sigint():
        # in the full suite the recorder came up deaf to SIGINT (it ran to --duration; alone it stops at
        # once): a disposition or mask inherited from this process, which earlier tests load with libraries
        signal.signal(signal.SIGINT, signal.SIG_DFL)
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})

    recorder = subprocess.Popen([sys.executable, '-m', 'face_perception.bag_command', 'record', str(out),
                                 '--topics', *topics, '--duration', '40'], preexec_fn=default_sigint,
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, start_new_session=True)
    try:
        # the replay waits for the extractor; the video starts once the recorder hears the tracked list too
        # (on a loaded machine the recorder came up 3 s after the extractor: CI recorded 31 of 72 frames)
        assert ros_node.spin_until(lambda: ros_node.count_subscribers('/humans/faces/tracked') >= 1, timeout=60), \
            'the recorder did not subscribe to /humans/faces/tracked'
        # it subscribes to f0001's topics once they exist, a few frames into the video: the replay at half
        # speed keeps that loss small
        replay = node_processes.start('bag_replay', params={'bag': video_bag, 'reliability': 'reliable',
                                                             'wait_for_subscribers': 1, 'start_delay': 0.5,
                                                             'rate': 0.5, 'shutdown_on_end': True})
        assert replay.wait(timeout=60) == 0, node_processes.log(replay)
        time.sleep(1.0)
        os.killpg(recorder.pid, signal.SIGINT)
        output, _ = recorder.communicate(timeout=45)   # at the latest --duration ends it
    finally:
        if recorder.poll() is None:
            os.killpg(recorder.pid, signal.SIGKILL)
            recorder.wait()
    assert recorder.returncode == 0, output
    for topic in topics:
        assert f'recording {topic} (hri_msgs/msg/' in output, output
    info = bag_info(out)
    recorded = {topic: [raw for _, _, _, raw in raw_messages(out, [topic])] for topic in topics}
    # 72 frames, each a tracked list; f0001 found in nearly all of them, its topics from when the recorder saw them
    assert len(recorded['/humans/faces/tracked']) >= 60, {t: len(r) for t, r in recorded.items()}
    assert len(recorded['/humans/faces/f0001/facs']) >= 40, {t: len(r) for t, r in recorded.items()}
    assert info.topics['/humans/faces/f0001/facs'].msgtype == 'hri_msgs/msg/FacialActionUnits'
    node_processes.stop(extractor)
    # replay the REP-155 bag: a reliable subscriber gets exactly the recorded bytes, in order
    from hri_msgs.msg import Expression, NormalizedRegionOfInterest2D
    classes = dict(zip(topics, (IdsList, FacialActionUnits, NormalizedRegionOfInterest2D, Expression)))
    received = {topic: [] for topic in topics}
    for topic in topics:
        ros_node.create_subscription(classes[topic], topic, received[topic].append, QoSProfile(depth=200), raw=True)
    replay = node_processes.start('bag_replay', params={'bag': out, 'reliability': 'reliable', 'rate': 2.0,
                                                         'wait_for_subscribers': 1, 'start_delay': 0.5,
                                                         'shutdown_on_end': True})
    assert ros_node.spin_until(lambda: replay.poll() is not None, timeout=60), node_processes.log(replay)
    ros_node.spin_until(lambda: all(len(received[t]) >= len(recorded[t]) for t in topics), timeout=3.0)
    assert replay.returncode == 0, node_processes.log(replay)
    for topic in topics:
        assert received[topic] == recorded[topic], f'{topic}: {len(received[topic])} of {len(recorded[topic])}'
    from rclpy.serialization import deserialize_message
    facs = deserialize_message(received['/humans/faces/f0001/facs'][0], FacialActionUnits)
    assert len(facs.intensity) == 99 and facs.confidence[12] > 0
