"""rosbag2 of video frames (mcap and sqlite3), the bag_replay node's timing and content, and bag record."""
import argparse
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from face_perception import bag_command
from face_perception.bags import BagError, bag_info, read_frames

START_NS = 1_700_000_000_000_000_000
FPS = 30.0
FRAMES = 72


def _bag_cli(*argv):
    parser = argparse.ArgumentParser()
    bag_command.add_arguments(parser)
    return bag_command.run(parser.parse_args([str(a) for a in argv]))


@pytest.fixture(scope='module')
def video_frames(asset):
    import cv2
    capture = cv2.VideoCapture(str(asset('single_face.mp4')))
    frames = []
    while True:
        ok, bgr = capture.read()
        if not ok:
            break
        frames.append(np.ascontiguousarray(bgr[:, :, ::-1]))
    capture.release()
    assert len(frames) == FRAMES
    return frames


@pytest.fixture(scope='module')
def bags(tmp_path_factory, asset):
    """storage -> bag directory written by `neuroface bag from-video` (stamps start at START_NS)."""
    from face_perception.bags import write_video_bag
    root = tmp_path_factory.mktemp('bags')
    written = {}
    for storage in ('mcap', 'sqlite3'):
        if storage == 'mcap':  # through the subcommand (start = now), then the fixed-start one for stamps
            assert _bag_cli('from-video', asset('single_face.mp4'), root / 'cli', '--storage', 'mcap') == 0
        written[storage] = root / storage
        write_video_bag(asset('single_face.mp4'), written[storage], storage=storage, start_ns=START_NS)
    written['cli'] = root / 'cli'
    return written


@pytest.mark.parametrize('storage', ['mcap', 'sqlite3'])
def test_from_video_bag_reads_back_with_rosbags(bags, storage, video_frames):
    import yaml
    from rosbags.rosbag2 import Reader
    from rosbags.typesys import Stores, get_typestore
    path = bags[storage]
    store = get_typestore(Stores.ROS2_KILTED)
    with Reader(path) as reader:  # rosbags itself, not our reader
        assert [(c.topic, c.msgtype) for c in reader.connections] == [('/camera/image_raw', 'sensor_msgs/msg/Image')]
        messages = [(t, store.deserialize_cdr(raw, c.msgtype)) for c, t, raw in reader.messages()]
    assert len(messages) == FRAMES
    for index, (timestamp, message) in enumerate(messages):
        expected = START_NS + round(index / FPS * 1e9)
        assert timestamp == expected
        assert message.header.stamp.sec * 10**9 + message.header.stamp.nanosec == expected
        assert (message.encoding, message.height, message.width, message.step) == ('rgb8', 360, 640, 640 * 3)
        assert np.array_equal(message.data.reshape(360, 640, 3), video_frames[index]), f'frame {index}'
    information = yaml.safe_load((path / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    assert information['storage_identifier'] == storage and information['version'] == 9
    assert information['message_count'] == FRAMES
    assert information['duration']['nanoseconds'] == round((FRAMES - 1) / FPS * 1e9)
    (topic,) = information['topics_with_message_count']
    assert topic['message_count'] == FRAMES and topic['topic_metadata']['serialization_format'] == 'cdr'
    assert topic['topic_metadata']['type_description_hash'].startswith('RIHS01_')
    files = information['relative_file_paths']
    assert len(files) == 1 and (path / files[0]).is_file() and files[0].endswith('.mcap' if storage == 'mcap' else '.db3')


def test_read_frames_and_info(bags, video_frames, capsys):
    frames = list(read_frames(bags['sqlite3']))
    assert [f.stamp_ns for f in frames] == [f.log_time_ns for f in frames]
    assert all(np.array_equal(f.rgb, v) for f, v in zip(frames, video_frames)) and len(frames) == FRAMES
    cli_info = bag_info(bags['cli'])
    assert cli_info.message_count == FRAMES and abs(cli_info.start_ns - time.time_ns()) < 600e9
    assert _bag_cli('info', bags['mcap']) == 0
    shown = capsys.readouterr().out
    assert 'Storage id:        mcap' in shown and 'Messages:          72' in shown
    assert 'Topic: /camera/image_raw | Type: sensor_msgs/msg/Image | Count: 72' in shown


def test_missing_or_bad_bag_is_a_clear_error(tmp_path):
    with pytest.raises(BagError, match='no-such-bag'):
        bag_info(tmp_path / 'no-such-bag')
    (tmp_path / 'broken').mkdir()
    (tmp_path / 'broken' / 'metadata.yaml').write_text('rosbag2_bagfile_information: {version: 9}\n')
    with pytest.raises(BagError, match='broken: not a readable rosbag2 bag'):
        bag_info(tmp_path / 'broken')


def _stamp_ns(msg):
    from neuroface.stamps import to_nanoseconds
    return to_nanoseconds(msg.header.stamp)


@pytest.mark.ros
def test_replay_keeps_original_timing_and_pixels(bags, video_frames, node_processes, ros_node):
    from rclpy.qos import qos_profile_sensor_data
    from sensor_msgs.msg import Image
    from neuroface.ros_messages import image_to_rgb
    received = []
    ros_node.create_subscription(Image, 'camera/image_raw', lambda m: received.append((time.monotonic(), m)),
                                 qos_profile_sensor_data)
    process = node_processes.start('bag_replay', params={'bag': bags['mcap'], 'wait_for_subscribers': 1,
                                                          'start_delay': 0.5, 'shutdown_on_end': True})
    assert ros_node.spin_until(lambda: process.poll() is not None, timeout=30), node_processes.log(process)
    ros_node.spin_until(lambda: False, timeout=0.3)  # the last frames in flight
    log = node_processes.log(process)
    assert process.returncode == 0, log
    assert f'end of bag {bags["mcap"]} after 72 messages' in log
    # best effort like a camera: allow a couple of drops, but each frame that came is the bag's, exactly
    assert len(received) >= FRAMES - 3, f'{len(received)} of {FRAMES} frames: {log}'
    for _, message in received:
        index = round((_stamp_ns(message) - START_NS) * 1e-9 * FPS)
        assert _stamp_ns(message) == START_NS + round(index / FPS * 1e9)
        assert np.array_equal(image_to_rgb(message), video_frames[index]), f'frame {index}'
    arrival = np.array([t for t, _ in received])
    stamps = np.array([(_stamp_ns(m) - START_NS) * 1e-9 for _, m in received])
    slope, offset = np.polyfit(stamps, arrival, 1)
    lateness = arrival - (slope * stamps + offset)
    assert abs(slope - 1.0) < 0.03, f'replay runs at {slope:.3f}x the recorded time'
    assert np.median(np.abs(lateness)) < 0.010 and np.abs(lateness).max() < 0.100, lateness


def _replay_raw(bags, node_processes, ros_node, storage, **params):
    """Raw CDR of every message of one replay, through a reliable subscription, and /clock values."""
    from rclpy.qos import QoSProfile
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import Image
    raw, clock = [], []
    subscription = ros_node.create_subscription(Image, 'camera/image_raw', raw.append, QoSProfile(depth=100),
                                                raw=True)
    clock_subscription = ros_node.create_subscription(
        Clock, '/clock', lambda m: clock.append(m.clock.sec * 10**9 + m.clock.nanosec), QoSProfile(depth=100))
    process = node_processes.start('bag_replay', params={'bag': bags[storage], 'reliability': 'reliable',
                                                          'wait_for_subscribers': 1, 'start_delay': 0.3,
                                                          'shutdown_on_end': True, **params})
    assert ros_node.spin_until(lambda: process.poll() is not None, timeout=30), node_processes.log(process)
    ros_node.spin_until(lambda: len(raw) >= FRAMES, timeout=2.0)
    assert process.returncode == 0, node_processes.log(process)
    ros_node.destroy_subscription(subscription)
    ros_node.destroy_subscription(clock_subscription)
    return raw, clock


@pytest.mark.ros
def test_replaying_twice_gives_identical_messages_and_clock(bags, node_processes, ros_node):
    from face_perception.bags import raw_messages
    in_bag = [raw for _, _, _, raw in raw_messages(bags['sqlite3'])]
    # /clock at 40 Hz of bag time: at rate 3 that is a 120 Hz wall-clock timer, which a slow machine does not keep
    # (clean-clone CI, 20 Dec: 102 of the 129 ticks); at rate 1 it is 40 Hz
    first, clock = _replay_raw(bags, node_processes, ros_node, 'sqlite3', rate=1.0, publish_clock=True)
    second, _ = _replay_raw(bags, node_processes, ros_node, 'sqlite3', rate=3.0)
    assert len(first) == FRAMES and first == second == in_bag
    # /clock: the bag's time, increasing, from the first to the last frame's stamp
    assert clock and clock[0] == START_NS and clock[-1] == START_NS + round((FRAMES - 1) / FPS * 1e9)
    assert all(b > a for a, b in zip(clock, clock[1:]))
    # one per frame, and at 40 Hz of bag time after each frame: one more in most 33 ms gaps
    assert len(clock) >= FRAMES + 0.8 * (FRAMES - 1)


@pytest.mark.ros
def test_replay_of_missing_bag_names_the_path(node_processes, tmp_path):
    process = node_processes.start('bag_replay', params={'bag': tmp_path / 'nowhere-bag'})
    assert process.wait(timeout=30) == 2
    assert f'{tmp_path / "nowhere-bag"}: no such bag' in node_processes.log(process)


@pytest.mark.ros
def test_record_what_a_replay_publishes(bags, video_frames, node_processes, tmp_path):
    out = tmp_path / 'recorded'
    recorder = subprocess.Popen([sys.executable, '-m', 'face_perception.bag_command', 'record', str(out),
                                 '--topics', '/camera/image_raw', '--duration', '12'],
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, start_new_session=True)
    try:
        replay = node_processes.start('bag_replay', params={'bag': bags['mcap'], 'reliability': 'reliable',
                                                             'wait_for_subscribers': 1, 'start_delay': 0.5,
                                                             'shutdown_on_end': True})
        assert replay.wait(timeout=30) == 0, node_processes.log(replay)
        time.sleep(0.5)
        os.killpg(recorder.pid, signal.SIGINT)  # Ctrl-C ends a recording cleanly
        output, _ = recorder.communicate(timeout=20)
    finally:
        if recorder.poll() is None:
            os.killpg(recorder.pid, signal.SIGKILL)
            recorder.wait()
    assert recorder.returncode == 0, output
    assert 'recording /camera/image_raw (sensor_msgs/msg/Image, reliable)' in output
    frames = list(read_frames(out))
    assert len(frames) == FRAMES, output
    assert [f.stamp_ns for f in frames] == [START_NS + round(i / FPS * 1e9) for i in range(FRAMES)]
    assert all(np.array_equal(f.rgb, v) for f, v in zip(frames, video_frames))
    receive = np.array([f.log_time_ns for f in frames]) * 1e-9
    assert abs((receive[-1] - receive[0]) - (FRAMES - 1) / FPS) < 0.2  # receive times follow the replay
    assert bag_info(out).topics['/camera/image_raw'].offered_qos_reliability == ['reliable']
