"""The neuroface node graph on a rosbag2 of frames: bag_replay -> au_extractor -> ... -> simulator.

    ros2 launch launch/bag.launch.py bag:=/path/to/bag [rate:=1.0] [loop:=true] [publish_clock:=false]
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
SOURCE = REGISTRY.sources['bag']
GRAPH_NODES = ' '.join(n.executable for n in REGISTRY.graph_for(SOURCE))


def generate_launch_description():
    use_sim_time = LaunchConfiguration('use_sim_time')
    config_dir = LaunchConfiguration('config_dir')
    return LaunchDescription([
        DeclareLaunchArgument('bag', description='rosbag2 directory (neuroface bag from-video / record)'),
        DeclareLaunchArgument('rate', default_value='1.0', description='playback speed factor'),
        DeclareLaunchArgument('loop', default_value='false', description='start over at the end'),
        DeclareLaunchArgument('publish_clock', default_value='false',
                              description="publish /clock from the bag (only without the simulator's clock)"),
        DeclareLaunchArgument('use_sim_time', default_value='false',
                              description='run every node on /clock'),
        DeclareLaunchArgument('wait_for_subscribers', default_value='1',
                              description='start once the image topic has this many subscribers '
                                          '(au_extractor; one more per extra listener)'),
        DeclareLaunchArgument('nodes', default_value=GRAPH_NODES,
                              description='graph nodes to start besides the source (space-separated)'),
        DeclareLaunchArgument('config_dir', default_value=CONFIG_DIR,
                              description='folder of the <node>.yaml parameter files'),
        Node(package=SOURCE.package, executable=SOURCE.executable, name=SOURCE.name, output='screen',
             parameters=[PathJoinSubstitution([config_dir, SOURCE.parameters]),
                         {'bag': LaunchConfiguration('bag'),
                          'rate': ParameterValue(LaunchConfiguration('rate'), value_type=float),
                          'loop': ParameterValue(LaunchConfiguration('loop'), value_type=bool),
                          'publish_clock': ParameterValue(LaunchConfiguration('publish_clock'), value_type=bool),
                          'wait_for_subscribers': ParameterValue(LaunchConfiguration('wait_for_subscribers'),
                                                                 value_type=int),
                          'use_sim_time': ParameterValue(use_sim_time, value_type=bool)}]),
        IncludeLaunchDescription(PythonLaunchDescriptionSource(os.path.join(HERE, 'graph.launch.py')),
                                 launch_arguments={'use_sim_time': use_sim_time, 'config_dir': config_dir,
                                                   'nodes': LaunchConfiguration('nodes')}.items()),
    ])
