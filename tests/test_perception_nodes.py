"""face_perception nodes as their own processes, talking to this test over DDS (loopback only)."""
import array

import numpy as np
import pytest
from rclpy.qos import qos_profile_sensor_data
from sensor_msgs.msg import Image, JointState

from face_perception.action_units import AU_NAMES
from neuroface.ros_messages import image_to_rgb, rgb_to_image, vector_values

pytestmark = pytest.mark.ros


def test_video_source_publishes_frames(node_processes, ros_node, asset):
    received = []
    ros_node.create_subscription(Image, 'camera/image_raw', received.append, qos_profile_sensor_data)
    # looped: the stream is best-effort and volatile, so frames sent before discovery matches us are gone for good
    # (72 frames are 2.4 s; discovery on a loaded machine took longer once)
    process = node_processes.start('video_source', params={'source': asset('single_face.mp4'), 'fps': 30.0,
                                                            'loop': True})
    assert ros_node.spin_until(lambda: len(received) >= 10, timeout=30), node_processes.log(process)
    first = image_to_rgb(received[0])
    assert first.shape == (360, 640, 3) and first.dtype == np.uint8 and first.std() > 10
    stamps = [m.header.stamp.sec + m.header.stamp.nanosec * 1e-9 for m in received]
    assert all(b > a for a, b in zip(stamps, stamps[1:])), 'stamps must increase'
    assert node_processes.stop(process) is not None


def test_video_source_ends_cleanly(node_processes, asset):
    process = node_processes.start('video_source', params={'source': asset('happy.jpg'), 'fps': 20.0,
                                                            'shutdown_on_end': True})
    assert process.wait(timeout=30) == 0
    assert 'end of input after 1 frames' in node_processes.log(process)


def test_video_source_rejects_corrupt_file(node_processes, tmp_path):
    bad = tmp_path / 'corrupt.mp4'
    bad.write_bytes(b'not a video' * 50)
    process = node_processes.start('video_source', params={'source': str(bad)})
    assert process.wait(timeout=30) == 2
    assert 'corrupt.mp4' in node_processes.log(process)


def test_au_extractor_rejects_a_neutral_image_without_a_face(node_processes, tmp_path):
    import cv2
    wall = tmp_path / 'wall.png'
    cv2.imwrite(str(wall), np.full((128, 128, 3), 128, np.uint8))
    process = node_processes.start('au_extractor', params={'neutral_image': str(wall)})
    assert process.wait(timeout=30) == 2
    assert 'parameter neutral_image' in node_processes.log(process) and 'wall.png: no face detected' in node_processes.log(process)


def _garbage_image(stamp):
    msg = Image()
    msg.header.stamp = stamp
    msg.height, msg.width, msg.encoding, msg.step = 480, 640, 'rgb8', 640 * 3
    msg.data = array.array('B', bytes(1000))  # far too short for 640x480
    return msg


def test_au_extractor_survives_bad_frames(node_processes, ros_node, rgb_of):
    outputs = []
    ros_node.create_subscription(JointState, 'face/action_units', outputs.append, 10)
    publisher = ros_node.create_publisher(Image, 'camera/image_raw', qos_profile_sensor_data)
    process = node_processes.start('au_extractor')
    assert ros_node.spin_until(lambda: publisher.get_subscription_count() > 0, timeout=30), node_processes.log(process)
    happy, landscape = rgb_of('happy.jpg'), rgb_of('landscape.jpg')
    frames = [('face', happy), ('noface', landscape), ('garbage', None), ('mono', None), ('face', happy)]
    sent = []
    for index, (kind, rgb) in enumerate(frames):
        stamp = ros_node.get_clock().now().to_msg()
        if kind == 'garbage':
            msg = _garbage_image(stamp)
        elif kind == 'mono':
            msg = rgb_to_image(np.zeros((64, 64, 3), np.uint8), stamp)
            msg.encoding = 'yuv422'
        else:
            msg = rgb_to_image(rgb, stamp)
        sent.append((kind, stamp))
        key = (stamp.sec, stamp.nanosec)
        answered = lambda: any((m.header.stamp.sec, m.header.stamp.nanosec) == key for m in outputs)  # noqa: E731
        # sensor-data QoS is best effort, like a camera: resend until the extractor has answered this frame
        for _ in range(20):
            publisher.publish(msg)
            if ros_node.spin_until(answered, timeout=1.0):
                break
        assert answered(), f'no output for frame {index} ({kind}): ' + node_processes.log(process)
    assert process.poll() is None, 'au_extractor died: ' + node_processes.log(process)
    by_stamp = {(m.header.stamp.sec, m.header.stamp.nanosec): m for m in outputs}
    for kind, stamp in sent:
        message = by_stamp[(stamp.sec, stamp.nanosec)]
        success = vector_values(message, ['success'])[0]
        assert success == (1.0 if kind == 'face' else 0.0), kind
        aus = vector_values(message, AU_NAMES)
        if kind == 'face':
            assert aus[AU_NAMES.index('AU12')] > 1.0
        else:
            assert not aus.any()
