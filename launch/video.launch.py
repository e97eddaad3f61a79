"""The neuroface node graph on a video file: video_source -> au_extractor -> ... -> simulator.

    ros2 launch launch/video.launch.py video:=/path/to/face.mp4 [fps:=25.0] [loop:=true] [use_sim_time:=true]
"""
import os

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, IncludeLaunchDescription
from launch.launch_description_sources import PythonLaunchDescriptionSource
from launch.substitutions import LaunchConfiguration, PathJoinSubstitution
from launch_ros.actions import Node
from launch_ros.parameter_descriptions import ParameterValue

HERE = os.path.dirname(os.path.abspath(__file__))
CONFIG_DIR = os.path.normpath(os.path.join(HERE, '..', 'config', 'ros'))
GRAPH_NODES = 'au_extractor expression_controller voluntary_controller simulator'


def generate_launch_description():
    use_sim_time = LaunchConfiguration('use_sim_time')
    config_dir = LaunchConfiguration('config_dir')
    return LaunchDescription([
        DeclareLaunchArgument('video', description='video file to play as camera/image_raw'),
        DeclareLaunchArgument('fps', default_value='0.0', description="frame rate (0: the file's own)"),
        DeclareLaunchArgument('loop', default_value='false', description='start over at the end'),
        DeclareLaunchArgument('use_sim_time', default_value='false',
                              description='run every node on the /clock the simulator publishes'),
        DeclareLaunchArgument('nodes', default_value=GRAPH_NODES,
                              description='graph nodes to start besides the source (space-separated)'),
        DeclareLaunchArgument('config_dir', default_value=CONFIG_DIR,
                              description='folder of the <node>.yaml parameter files'),
        Node(package='face_perception', executable='video_source', name='video_source', output='screen',
             parameters=[PathJoinSubstitution([config_dir, 'video_source.yaml']),
                         {'source': LaunchConfiguration('video'),
                          'fps': ParameterValue(LaunchConfiguration('fps'), value_type=float),
                          'loop': ParameterValue(LaunchConfiguration('loop'), value_type=bool),
                          'use_sim_time': ParameterValue(use_sim_time, value_type=bool)}]),
        IncludeLaunchDescription(PythonLaunchDescriptionSource(os.path.join(HERE, 'graph.launch.py')),
                                 launch_arguments={'use_sim_time': use_sim_time, 'config_dir': config_dir,
                                                   'nodes': LaunchConfiguration('nodes')}.items()),
    ])
