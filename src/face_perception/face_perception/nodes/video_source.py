"""video_source: publishes frames of a webcam, video, image folder or image as sensor_msgs/Image."""
from rclpy.node import Node
from rclpy.qos import qos_profile_sensor_data
from sensor_msgs.msg import Image

from face_perception.frame_sources import FrameSourceError, open_source
from neuroface import node_start, ros_lifecycle
from neuroface.ros_messages import rgb_to_image


class VideoSource(Node):

    def __init__(self):
        super().__init__('video_source')
        # defaults: config/ros/video_source.yaml (source: camera index, camera:N, video, folder or image; fps 0 =
        # the input's native rate; shutdown_on_end: end the process when the input ends)
        ros_lifecycle.declare_defaults(self, 'source', 'fps', 'loop', 'frame_id', 'shutdown_on_end')
        self.publisher = self.create_publisher(Image, 'camera/image_raw', qos_profile_sensor_data)

        source = self.get_parameter('source').value
        fps = self.get_parameter('fps').value
        if fps < 0:
            raise ValueError(f'parameter fps must be >= 0 (0 = native rate), got {fps}')
        self.source = open_source(source, fps=fps or None, loop=self.get_parameter('loop').value)
        self.frames = iter(self.source)
        self.frame_id = self.get_parameter('frame_id').value
        self.published = 0
        self.finished = False
        self.start_signal = node_start.StartSignal()   # `neuroface graph` holds the first frame until it is built
        self.timer = self.create_timer(1.0 / self.source.fps, self.timer_callback)
        self.get_logger().info(f'publishing {source} at {self.source.fps:.2f} fps on {self.publisher.topic_name}')

    def timer_callback(self):
        if not self.start_signal.given():
            return
        try:
            frame = next(self.frames)
        except StopIteration:
            self.timer.cancel()
            self.finished = True
            self.get_logger().info(f'end of input after {self.published} frames')
            return
        except FrameSourceError as error:
            self.timer.cancel()
            self.finished = True
            self.get_logger().error(str(error))
            return
        self.publisher.publish(rgb_to_image(frame.rgb, self.get_clock().now().to_msg(), self.frame_id))
        self.published += 1


def main(args=None):
    stop = ros_lifecycle.init(args)
    node = ros_lifecycle.build('video_source', VideoSource, (FrameSourceError, ValueError))
    try:
        ros_lifecycle.spin(node, stop, finished=lambda: node.finished and node.get_parameter('shutdown_on_end').value)
    finally:
        ros_lifecycle.close(node)


if __name__ == '__main__':
    main()
