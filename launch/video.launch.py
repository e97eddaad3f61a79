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

from neuroface import node_registry

HERE = os.path.dirname(os.path.abspath(__file__))
CONFIG_DIR = os.path.normpath(os.path.join(HERE, '..', 'config', 'ros'))
# source and graph nodes from config/node_graph.yaml, which `neuroface graph` reads too
REGISTRY = node_registry.load(os.path.join(os.path.dirname(CONFIG_DIR), node_registry.REGISTRY_FILE))
SOURCE = REGISTRY.sources['video']
GRAPH_NODES = ' '.join(n.executable for n in REGISTRY.graph_for(SOURCE))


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
        Node(package=SOURCE.package, executable=SOURCE.executable, name=SOURCE.name, output='screen',
             parameters=[PathJoinSubstitution([config_dir, SOURCE.parameters]),
                         {'source': LaunchConfiguration('video'),
                          'fps': ParameterValue(LaunchConfiguration('fps'), value_type=float),
                          'loop': ParameterValue(LaunchConfiguration('loop'), value_type=bool),
                          'use_sim_time': ParameterValue(use_sim_time, value_type=bool)}]),
        IncludeLaunchDescription(PythonLaunchDescriptionSource(os.path.join(HERE, 'graph.launch.py')),
                                 launch_arguments={'use_sim_time': use_sim_time, 'config_dir': config_dir,
                                                   'nodes': LaunchConfiguration('nodes')}.items()),
    ])
