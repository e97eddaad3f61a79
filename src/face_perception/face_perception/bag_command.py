"""rosbag2 tools without a ROS distribution: write a video's frames to a bag (mcap or sqlite3), record
chosen topics of a running node graph, and show what a bag holds (like `ros2 bag info`)."""
import sys
import time


def add_arguments(parser):
    sub = parser.add_subparsers(dest='bag_command', metavar='BAG_COMMAND', required=True)
    video = sub.add_parser('from-video', help='write the frames of a video as sensor_msgs/Image to a new bag',
                           description='Write every frame of VIDEO as a sensor_msgs/Image (rgb8) stamped with '
                                       'its time in the video, to the new rosbag2 directory OUTDIR.')
    video.add_argument('video', help='video file (or image folder / image)')
    video.add_argument('outdir', help='bag directory to create (must not exist)')
    video.add_argument('--storage', choices=('mcap', 'sqlite3'), default='mcap', help='storage (default: mcap)')
    video.add_argument('--topic', default='/camera/image_raw', help='image topic (default: /camera/image_raw)')
    video.add_argument('--fps', type=float, default=None,
                       help="resample to this rate (default: the video's own)")
    video.add_argument('--frame-id', default='camera', help='header.frame_id (default: camera)')
    record = sub.add_parser('record', help='record topics of a running node graph to a new bag',
                            description='Subscribe to TOPICS of the running graph (any message type, kept '
                                        'serialized) and write them, stamped with their receive time, to '
                                        'OUTDIR. Topics that appear later are picked up when they appear.')
    record.add_argument('outdir', help='bag directory to create (must not exist)')
    record.add_argument('--topics', nargs='+', required=True, metavar='TOPIC', help='topics to record')
    record.add_argument('--duration', type=float, default=None, help='stop after S seconds (default: Ctrl-C)')
    record.add_argument('--storage', choices=('mcap', 'sqlite3'), default='mcap', help='storage (default: mcap)')
    info = sub.add_parser('info', help='show storage, duration and topics of a bag')
    info.add_argument('bag', help='bag directory')


def run(args):
    return {'from-video': from_video, 'record': record, 'info': info}[args.bag_command](args)


def from_video(args):
    from face_perception.bags import write_video_bag
    info = write_video_bag(args.video, args.outdir, storage=args.storage, topic=args.topic, fps=args.fps,
                           frame_id=args.frame_id, progress=sys.stderr.isatty())
    print(f'{info.path}: {info.message_count} frames on {args.topic}, {info.duration_s:.2f} s, {info.storage}')
    return 0 if info.message_count else 1


def info(args):
    print(format_info(args.bag))
    return 0


def format_info(path):
    from datetime import datetime, timezone
    from face_perception.bags import bag_info
    info = bag_info(path)
    size = sum(f.stat().st_size for f in info.path.rglob('*') if f.is_file()) if info.path.is_dir() \
        else info.path.stat().st_size

    def when(ns):
        return f'{datetime.fromtimestamp(ns * 1e-9, timezone.utc).isoformat()} ({ns // 10**9}.{ns % 10**9:09d})'
    lines = [f'Files:             {", ".join(info.files) or info.path.name}',
             f'Bag size:          {size / 2**20:.1f} MiB',
             f'Storage id:        {info.storage or "?"}   (rosbag2 version {info.version or "?"})',
             f'Duration:          {info.duration_s:.9f} s',
             f'Start:             {when(info.start_ns)}',
             f'End:               {when(info.end_ns)}',
             f'Messages:          {info.message_count}',
             'Topic information:']
    for topic, summary in info.topics.items():
        qos = '/'.join(sorted(set(summary.offered_qos_reliability))) or '-'
        lines.append(f'  Topic: {topic} | Type: {summary.msgtype} | Count: {summary.message_count} | '
                     f'Offered reliability: {qos}')
    return '\n'.join(lines)


def _bag_qos(profile):
    """rclpy QoSProfile -> rosbags Qos (for offered_qos_profiles in metadata.yaml)."""
    from rosbags.interfaces import Qos, QosDurability, QosHistory, QosLiveliness, QosReliability, QosTime
    from face_perception.bags import _INFINITE
    infinite = QosTime(*_INFINITE)
    return Qos(QosHistory[profile.history.name] if profile.history.name in QosHistory.__members__
               else QosHistory.UNKNOWN, int(profile.depth),
               QosReliability[profile.reliability.name] if profile.reliability.name in QosReliability.__members__
               else QosReliability.UNKNOWN,
               QosDurability[profile.durability.name] if profile.durability.name in QosDurability.__members__
               else QosDurability.UNKNOWN,
               infinite, infinite, QosLiveliness.AUTOMATIC, infinite, False)


def record(args, stop=None):
    """Record args.topics until args.duration or Ctrl-C (or `stop()` turns true); returns 0."""
    import rclpy
    from rclpy.context import Context
    from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from face_perception.bags import BagError, BagWriter
    from face_perception.nodes.bag_replay import message_class

    writer = BagWriter(args.outdir, args.storage)  # first: a bad OUTDIR fails before ROS starts
    from neuroface import dds_profile
    dds_profile.use_project_profile()
    context = Context()
    rclpy.init(context=context)
    node = rclpy.create_node('bag_recorder', context=context)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    wanted = [t if t.startswith('/') else '/' + t for t in args.topics]
    subscriptions, counts, skipped = {}, {t: 0 for t in wanted}, set()

    def subscribe_new_topics():
        types = dict(node.get_topic_names_and_types())
        for topic in wanted:
            if topic in subscriptions or topic in skipped or topic not in types:
                continue
            msgtype = types[topic][0]
            if len(types[topic]) > 1:
                print(f'bag record: {topic} has several types {types[topic]}; recording {msgtype}', file=sys.stderr)
            publishers = node.get_publishers_info_by_topic(topic)
            # a best-effort reader hears every publisher; a reliable one loses nothing from reliable ones
            reliable = bool(publishers) and all(p.qos_profile.reliability == ReliabilityPolicy.RELIABLE
                                                for p in publishers)
            try:
                writer.add_topic(topic, msgtype, offered_qos=[_bag_qos(p.qos_profile) for p in publishers])
                cls = message_class(msgtype)
            except BagError as error:
                print(f'bag record: skipping {topic}: {error}', file=sys.stderr)
                skipped.add(topic)
                continue
            qos = QoSProfile(depth=100, durability=DurabilityPolicy.VOLATILE,
                             reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT)
            subscriptions[topic] = node.create_subscription(
                cls, topic, lambda raw, topic=topic: message_callback(topic, raw), qos, raw=True)
            print(f'bag record: recording {topic} ({msgtype}, {"reliable" if reliable else "best effort"})',
                  file=sys.stderr)

    def message_callback(topic, raw):
        writer.write(topic, node.get_clock().now().nanoseconds, raw)
        counts[topic] += 1

    started = time.monotonic()
    next_discovery = started
    try:
        while context.ok():
            now = time.monotonic()
            if args.duration is not None and now - started >= args.duration or (stop and stop()):
                break
            if now >= next_discovery and len(subscriptions) + len(skipped) < len(wanted):
                subscribe_new_topics()
                next_discovery = now + 0.2
            executor.spin_once(timeout_sec=0.05)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        executor.shutdown()
        node.destroy_node()
        rclpy.try_shutdown(context=context)
        writer.close()
    never = [t for t in wanted if t not in subscriptions and t not in skipped]
    summary = ', '.join(f'{t}: {counts[t]}' for t in wanted)
    print(f'{args.outdir}: recorded {sum(counts.values())} messages in {time.monotonic() - started:.1f} s ({summary})')
    if never:
        print(f'bag record: never saw {", ".join(never)}', file=sys.stderr)
    return 0


def main(argv=None):
    """Run as `python -m face_perception.bag_command ...` where the neuroface CLI is not at hand."""
    import argparse
    parser = argparse.ArgumentParser(prog='neuroface bag', description=__doc__)
    add_arguments(parser)
    args = parser.parse_args(argv)
    try:
        return run(args)
    except (RuntimeError, FileNotFoundError, ValueError) as error:  # BagError is a RuntimeError
        print(f'neuroface bag: error: {error}', file=sys.stderr)
        return 2


if __name__ == '__main__':
    sys.exit(main())
