"""The processing part of the neuroface node graph, included by video/camera/bag.launch.py.

au_extractor (camera/image_raw -> face/action_units, face/head_pose), expression_controller,
voluntary_controller and the simulator (which composes the 4 kHz reflex controller and owns /clock).
Parameters come from config/ros/<node>.yaml; `use_sim_time` goes to every node. `nodes:=` picks a
subset (space-separated executable names), e.g. nodes:=au_extractor while the other nodes are being built.
"""
import os

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, OpaqueFunction
from launch.substitutions import LaunchConfiguration, PathJoinSubstitution
from launch_ros.actions import Node
from launch_ros.parameter_descriptions import ParameterValue

from neuroface import node_registry

CONFIG_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'config', 'ros')
# the node list of config/node_graph.yaml, which `neuroface graph` reads too
REGISTRY = node_registry.load(os.path.join(os.path.dirname(CONFIG_DIR), node_registry.REGISTRY_FILE))


def graph_node(entry):
    # No `name=`: launch_ros turns it into `-r __node:=<name>`, which renames every node in the process.
    # The simulator composes reflex_controller into its own process, so a name would make the reflex
    # controller a second /simulator that reads none of its own parameters. Each executable names its
    # node(s) itself (node name = executable name).
    return Node(
        package=entry.package, executable=entry.executable, output='screen',
        parameters=[PathJoinSubstitution([LaunchConfiguration('config_dir'), entry.parameters]),
                    {'use_sim_time': ParameterValue(LaunchConfiguration('use_sim_time'), value_type=bool)}])


def start_nodes(context):
    wanted = context.launch_configurations['nodes'].split()
    unknown = sorted(set(wanted) - set(REGISTRY.names()))
    if unknown:
        raise ValueError(f"nodes:= names unknown node(s) {', '.join(unknown)}; known: {' '.join(REGISTRY.names())}")
    return [graph_node(entry) for entry in REGISTRY.nodes if entry.executable in wanted]


def generate_launch_description():
    return LaunchDescription([
        DeclareLaunchArgument('use_sim_time', default_value='false',
                              description='run every node on the /clock the simulator publishes'),
        DeclareLaunchArgument('config_dir', default_value=os.path.normpath(CONFIG_DIR),
                              description='folder of the <node>.yaml parameter files'),
        DeclareLaunchArgument('nodes', default_value=' '.join(REGISTRY.names()),
                              description='which graph nodes to start (space-separated executable names)'),
        OpaqueFunction(function=start_nodes),
    ])
