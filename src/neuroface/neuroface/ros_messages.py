"""numpy <-> ROS message conversions shared by every node (imports message packages, not rclpy)."""
import array

import numpy as np
from neuroface_msgs.msg import MuscleActivations, MuscleCommands
from sensor_msgs.msg import Image, JointState

ENCODINGS = {'rgb8': 3, 'bgr8': 3, 'mono8': 1}


class BadImage(ValueError):
    """An Image message whose header fields do not describe its data."""


def rgb_to_image(rgb, stamp, frame_id='camera'):
    """HxWx3 uint8 RGB -> sensor_msgs/Image (data built from bytes: assigning a memoryview costs ~100 ms)."""
    rgb = np.ascontiguousarray(rgb, dtype=np.uint8)
    msg = Image()
    msg.header.stamp = stamp
    msg.header.frame_id = frame_id
    msg.height, msg.width = rgb.shape[:2]
    msg.encoding = 'rgb8'
    msg.is_bigendian = 0
    msg.step = msg.width * 3
    msg.data = array.array('B', rgb.tobytes())
    return msg


def image_to_rgb(msg):
    """sensor_msgs/Image (rgb8, bgr8, mono8) -> HxWx3 uint8 RGB; BadImage if inconsistent."""
    channels = ENCODINGS.get(msg.encoding)
    if channels is None:
        raise BadImage(f'encoding {msg.encoding!r} not supported (expected one of {", ".join(ENCODINGS)})')
    if msg.width == 0 or msg.height == 0:
        raise BadImage(f'empty image {msg.width}x{msg.height}')
    row = msg.width * channels
    if msg.step < row:
        raise BadImage(f'step {msg.step} < width*channels {row}')
    data = np.frombuffer(msg.data, dtype=np.uint8)
    if data.size != msg.step * msg.height:
        raise BadImage(f'data has {data.size} bytes, step*height is {msg.step * msg.height}')
    pixels = data.reshape(msg.height, msg.step)[:, :row].reshape(msg.height, msg.width, channels)
    if msg.encoding == 'bgr8':
        pixels = pixels[:, :, ::-1]
    elif msg.encoding == 'mono8':
        pixels = np.repeat(pixels, 3, axis=2)
    return np.ascontiguousarray(pixels)


def named_vector(names, position, stamp, velocity=(), effort=(), frame_id=''):
    """A JointState: joint positions and velocities (the neck), or a stamped named vector (AUs)."""
    msg = JointState()
    msg.header.stamp = stamp
    msg.header.frame_id = frame_id
    msg.name = list(names)
    msg.position = [float(v) for v in position]
    msg.velocity = [float(v) for v in velocity]
    msg.effort = [float(v) for v in effort]
    return msg


def muscle_activations(names, activation, stamp):
    """neuroface_msgs/MuscleActivations: one 0-1 activation per name."""
    msg = MuscleActivations()
    msg.header.stamp = stamp
    msg.name = list(names)
    msg.activation = [float(v) for v in activation]
    return msg


def muscle_commands(names, strain_setpoint, strain_rate_setpoint, feedforward_activation, stamp):
    """neuroface_msgs/MuscleCommands: the voluntary controller's set-points and feedforward, per muscle."""
    msg = MuscleCommands()
    msg.header.stamp = stamp
    msg.name = list(names)
    msg.strain_setpoint = [float(v) for v in strain_setpoint]
    msg.strain_rate_setpoint = [float(v) for v in strain_rate_setpoint]
    msg.feedforward_activation = [float(v) for v in feedforward_activation]
    return msg


def vector_values(msg, names, field='position'):
    """Values of `names` from a message with `name` and a parallel array `field` (a JointState's position,
    MuscleActivations' activation, ...), by name, any order; KeyError names what is missing."""
    values = dict(zip(msg.name, getattr(msg, field)))
    missing = [n for n in names if n not in values]
    if missing:
        raise KeyError(f'message lacks {", ".join(missing[:5])}{"..." if len(missing) > 5 else ""}')
    return np.array([values[n] for n in names], dtype=np.float64)
