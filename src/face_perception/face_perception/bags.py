"""rosbag2 bags of camera frames without a ROS distribution, through the pure-Python `rosbags` library.

Writes a video's frames as sensor_msgs/Image (rgb8) in mcap or sqlite3 storage with the metadata.yaml
rosbag2 writes, and reads frames or raw serialized messages back with their original timestamps.
"""
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from neuroface import stamps

STORAGES = ('mcap', 'sqlite3')
DEFAULT_TOPIC = '/camera/image_raw'
IMAGE_TYPE = 'sensor_msgs/msg/Image'
BAG_VERSION = 9              # what rosbag2 of Jazzy/Kilted writes
_INFINITE = (9223372036, 854775807)  # rmw's "infinite" duration, as rosbag2 stores it


class BagError(RuntimeError):
    """A bag that cannot be written or read; the message names its path."""


@dataclass
class BagFrame:
    index: int          # 0-based, in bag order
    log_time_ns: int    # the bag's timestamp of the message (receive time when recorded)
    stamp_ns: int       # header.stamp of the image
    frame_id: str
    rgb: np.ndarray     # HxWx3 uint8


@dataclass
class TopicSummary:
    msgtype: str
    message_count: int
    offered_qos_reliability: list = field(default_factory=list)  # 'reliable' / 'best_effort' per publisher


@dataclass
class BagInfo:
    path: Path
    storage: str
    version: int
    message_count: int
    start_ns: int
    end_ns: int        # timestamp of the last message
    topics: dict       # topic -> TopicSummary
    files: list        # relative paths of the storage files

    @property
    def duration_s(self):
        return max(0, self.end_ns - self.start_ns) * 1e-9


def typestore():
    """Message types of the ROS distribution we run (Kilted), for (de)serialising CDR."""
    from rosbags.typesys import Stores, get_typestore
    return get_typestore(Stores.ROS2_KILTED)


def register_installed_package(store, msgtype):
    """Add every message of `msgtype`'s package to `store` from its .msg files under an AMENT_PREFIX_PATH
    prefix (share/<package>/msg, as colcon and a ROS distribution install them). True if msgtype is then known."""
    import os
    from pathlib import Path
    from rosbags.typesys import get_types_from_msg
    package = msgtype.split('/')[0]
    for prefix in filter(None, os.environ.get('AMENT_PREFIX_PATH', '').split(os.pathsep)):
        folder = Path(prefix) / 'share' / package / 'msg'
        if not folder.is_dir():
            continue
        types = {}
        for path in sorted(folder.glob('*.msg')):
            types.update(get_types_from_msg(path.read_text(), f'{package}/msg/{path.stem}'))
        store.register(types)
        if msgtype in store.types:
            return True
    return False


def sensor_data_qos():
    """The QoS a camera driver offers (rclpy's qos_profile_sensor_data), in rosbags' terms."""
    from rosbags.interfaces import Qos, QosDurability, QosHistory, QosLiveliness, QosReliability, QosTime
    infinite = QosTime(*_INFINITE)
    return Qos(QosHistory.KEEP_LAST, 5, QosReliability.BEST_EFFORT, QosDurability.VOLATILE,
               infinite, infinite, QosLiveliness.AUTOMATIC, infinite, False)


def _storage_plugin(storage):
    from rosbags.rosbag2 import StoragePlugin
    if storage not in STORAGES:
        raise ValueError(f'storage must be one of {", ".join(STORAGES)}, got {storage!r}')
    return StoragePlugin.MCAP if storage == 'mcap' else StoragePlugin.SQLITE3


def image_message(store, rgb, stamp_ns, frame_id='camera'):
    """HxWx3 uint8 RGB -> rosbags sensor_msgs/msg/Image (rgb8)."""
    types = store.types
    rgb = np.ascontiguousarray(rgb, dtype=np.uint8)
    height, width = rgb.shape[:2]
    stamp = stamps.from_nanoseconds(stamp_ns, types['builtin_interfaces/msg/Time'])
    header = types['std_msgs/msg/Header'](stamp=stamp, frame_id=frame_id)
    return types[IMAGE_TYPE](header=header, height=height, width=width, encoding='rgb8', is_bigendian=0,
                             step=width * 3, data=rgb.reshape(-1))


class BagWriter:
    """A new rosbag2 directory; `add_topic` then `write(topic, timestamp_ns, raw_cdr)`; closes metadata.yaml."""

    def __init__(self, outdir, storage='mcap'):
        from rosbags.rosbag2 import Writer, WriterError
        self.path = Path(outdir)
        self.store = typestore()
        try:
            self._writer = Writer(self.path, version=BAG_VERSION, storage_plugin=_storage_plugin(storage))
            self._writer.open()
        except (WriterError, OSError) as error:
            raise BagError(f'{self.path}: cannot create bag: {error}') from error
        self._connections = {}

    def add_topic(self, topic, msgtype, offered_qos=(), msgdef=None, rihs01=None):
        """Register a topic; the definition comes from the Kilted typestore, else from the message package's
        installed .msg files (e.g. hri_msgs), unless msgdef+rihs01 are given."""
        if msgdef is None and msgtype not in self.store.types and not register_installed_package(self.store, msgtype):
            raise BagError(f'{self.path}: message type {msgtype} of {topic} is neither in the Kilted typestore '
                           'nor installed (share/<package>/msg on AMENT_PREFIX_PATH)')
        self._connections[topic] = self._writer.add_connection(
            topic, msgtype, typestore=self.store, msgdef=msgdef, rihs01=rihs01,
            offered_qos_profiles=list(offered_qos))
        return self._connections[topic]

    def write(self, topic, timestamp_ns, raw):
        self._writer.write(self._connections[topic], int(timestamp_ns), raw)

    def serialize(self, message, msgtype):
        return self.store.serialize_cdr(message, msgtype)

    def close(self):
        self._writer.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def write_video_bag(video, outdir, storage='mcap', topic=DEFAULT_TOPIC, fps=None, frame_id='camera',
                    start_ns=None, progress=False):
    """Write every frame of `video` (anything frame_sources.open_source reads) as an Image message.

    Stamps (header and bag timestamp alike) are start_ns + the frame's time in the input, so the bag
    keeps the video's timing; start_ns defaults to now. `fps` resamples like the video_source node.
    Returns the BagInfo of the written bag.
    """
    from face_perception.frame_sources import open_source
    source = open_source(str(video), fps=fps or None)
    start_ns = time.time_ns() if start_ns is None else int(start_ns)
    frames = iter(source)
    if progress:
        from tqdm import tqdm
        frames = tqdm(frames, total=getattr(source, 'frame_count', None), unit='frame', desc='bag')
    with BagWriter(outdir, storage) as writer:
        writer.add_topic(topic, IMAGE_TYPE, offered_qos=[sensor_data_qos()])
        for frame in frames:
            stamp_ns = start_ns + round(frame.timestamp * 1e9)
            message = image_message(writer.store, frame.rgb, stamp_ns, frame_id)
            writer.write(topic, stamp_ns, writer.serialize(message, IMAGE_TYPE))
    return bag_info(outdir)


def _open_reader(path):
    from rosbags.rosbag2 import Reader
    from rosbags.rosbag2.errors import ReaderError
    path = Path(path)
    if not path.exists():
        raise BagError(f'{path}: no such bag (expected a rosbag2 directory with metadata.yaml)')
    try:
        reader = Reader(path)
        reader.open()
    except (ReaderError, FileNotFoundError, OSError, KeyError, ValueError) as error:
        raise BagError(f'{path}: not a readable rosbag2 bag: {error}') from error
    return reader


def _reliability(qos):
    name = getattr(getattr(qos, 'reliability', None), 'name', '')
    return {'RELIABLE': 'reliable', 'BEST_EFFORT': 'best_effort'}.get(name, name.lower())


def bag_info(path):
    """What `ros2 bag info` shows: storage, version, counts, time span, topics with types."""
    import yaml
    path = Path(path)
    reader = _open_reader(path)
    try:
        topics = {}
        for connection in reader.connections:
            summary = topics.setdefault(connection.topic, TopicSummary(connection.msgtype, 0))
            summary.message_count += connection.msgcount
            summary.offered_qos_reliability += [_reliability(q) for q in
                                                getattr(connection.ext, 'offered_qos_profiles', [])]
        count = reader.message_count
        # rosbags' end_time is one past the last timestamp; keep the last timestamp, as metadata.yaml does
        start, end = (reader.start_time, reader.end_time - 1) if count else (0, 0)
    finally:
        reader.close()
    storage, version, files = '', 0, []
    metadata_path = path / 'metadata.yaml' if path.is_dir() else None
    if metadata_path and metadata_path.is_file():
        information = yaml.safe_load(metadata_path.read_text())['rosbag2_bagfile_information']
        storage = information.get('storage_identifier', '')
        version = int(information.get('version', 0))
        files = list(information.get('relative_file_paths', []))
    return BagInfo(path, storage, version, count, start, end, topics, files)


def raw_messages(path, topics=None):
    """Yield (topic, msgtype, timestamp_ns, raw CDR bytes) in bag order; BagError if unreadable."""
    reader = _open_reader(path)
    try:
        connections = [c for c in reader.connections if not topics or c.topic in topics]
        if topics and not connections:
            raise BagError(f'{path}: none of the topics {", ".join(topics)} is in the bag')
        for connection, timestamp, raw in reader.messages(connections=connections):
            yield connection.topic, connection.msgtype, timestamp, bytes(raw)
    finally:
        reader.close()


def read_frames(path, topic=None):
    """Yield the BagFrame of every sensor_msgs/Image on `topic` (default: the bag's only image topic)."""
    from neuroface.ros_messages import image_to_rgb  # duck-typed: works on rosbags' Image dataclass
    info = bag_info(path)
    image_topics = [t for t, s in info.topics.items() if s.msgtype == IMAGE_TYPE]
    if topic is None:
        if len(image_topics) != 1:
            raise BagError(f'{path}: {len(image_topics)} image topics ({", ".join(image_topics) or "none"}); '
                           'name one')
        topic = image_topics[0]
    elif topic not in image_topics:
        raise BagError(f'{path}: no sensor_msgs/msg/Image topic {topic} (image topics: '
                       f'{", ".join(image_topics) or "none"})')
    store = typestore()
    for index, (_, msgtype, timestamp, raw) in enumerate(raw_messages(path, [topic])):
        message = store.deserialize_cdr(raw, msgtype)
        yield BagFrame(index, timestamp, stamps.to_nanoseconds(message.header.stamp), message.header.frame_id,
                       image_to_rgb(message))
