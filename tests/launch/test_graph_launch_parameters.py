"""launch/graph.launch.py with all four graph nodes on a copy of config/ros in which one parameter per
node differs from its default: every node (the composed reflex_controller included) is up under its own
name, holds the values of the parameter files, its topics flow at the rates those values set, and a
Ctrl-C (SIGINT) ends every process cleanly, none escalated to SIGTERM or SIGKILL.

On the graph.launch.py of main at 182efe7 this fails: Node(name='simulator') renamed every node in the
simulator's process, so the reflex controller was a second /simulator and kept its built-in gains.

    tools/ros-isolated launch_test tests/launch/test_graph_launch_parameters.py   (./test.sh runs it too)
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import launch_helpers as helpers  # noqa: E402

helpers.require_launch()

import atexit  # noqa: E402
import time  # noqa: E402
import unittest  # noqa: E402

import launch  # noqa: E402
import launch_testing  # noqa: E402
import launch_testing.actions  # noqa: E402
import launch_testing.asserts  # noqa: E402
import pytest  # noqa: E402
from launch.actions import IncludeLaunchDescription  # noqa: E402
from launch.launch_description_sources import PythonLaunchDescriptionSource  # noqa: E402

# one value per node that differs from the shipped default, so a node on its defaults is caught
CHANGES = {
    'au_extractor.yaml': {'au_extractor': {'face_selection': 'central', 'normalize_warmup_frames': 12}},
    'expression_controller.yaml': {'expression_controller': {'hold_time': 0.7}},
    'voluntary_controller.yaml': {'voluntary_controller': {'rate_hz': 20.0}},
    'simulator.yaml': {'simulator': {'mesh_rate_hz': 5.0},
                       'reflex_controller': {'kp': 33.0, 'kd': 1.5, 'diagnostics_rate_hz': 2.0}},
}
NODES = ('au_extractor', 'expression_controller', 'voluntary_controller', 'simulator', 'reflex_controller')


@pytest.mark.launch_test
def generate_test_description():
    helpers.require_isolation()
    folder, expected = helpers.config_copy(CHANGES)
    atexit.register(helpers.remove_folder, folder)
    graph = IncludeLaunchDescription(
        PythonLaunchDescriptionSource(str(helpers.LAUNCH_DIR / 'graph.launch.py')),
        launch_arguments={'config_dir': str(folder), 'use_sim_time': 'false'}.items())
    return launch.LaunchDescription([graph, launch_testing.actions.ReadyToTest()]), {'expected': expected}


class TestGraphLaunch(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        from diagnostic_msgs.msg import DiagnosticArray
        from rosgraph_msgs.msg import Clock
        from sensor_msgs.msg import Image, JointState
        from visualization_msgs.msg import Marker
        cls.probe = helpers.TopicProbe('graph_launch_probe')
        cls.probe.subscribe(Clock, '/clock')
        cls.probe.subscribe(JointState, '/neck/joint_states')
        from neuroface_msgs.msg import MuscleCommands
        cls.probe.subscribe(MuscleCommands, '/neck/muscle_commands')
        cls.probe.subscribe(DiagnosticArray, '/neck/reflex/diagnostics', keep=True)
        cls.probe.subscribe(Marker, 'face/mesh', qos=1)
        cls.probe.subscribe(Image, 'face/image')
        up = cls.probe.wait_for(lambda: cls.probe.count('/neck/muscle_commands') > 10 and
                                cls.probe.count('/neck/reflex/diagnostics') > 1, 120)
        cls.up = up
        if up:
            cls.probe.reset()
            time.sleep(10.0)

    @classmethod
    def tearDownClass(cls):
        cls.probe.close()

    def setUp(self):
        self.assertTrue(self.up, 'the graph did not publish /neck/muscle_commands and reflex diagnostics in 120 s')

    def test_every_node_up_once_under_its_own_name(self):
        names = [n for n in self.probe.node_names() if not n.startswith('/launch_ros_')]
        for node in NODES:
            self.assertEqual(names.count(f'/{node}'), 1, f'/{node} in the graph {names.count(f"/{node}")} times '
                             f'(nodes: {names})')
        self.assertEqual(len(names), len(set(names)), f'nodes share a name: {names}')

    def test_parameters_from_the_files(self, expected):
        for node in NODES:
            with self.subTest(node=node):
                self.assertEqual(self.probe.parameters(node, sorted(expected[node])), expected[node])

    def test_reflex_gains_reach_the_controller(self):
        # the diagnostics report the gains the controller runs with, not the parameter values
        diagnostics = self.probe.kept['/neck/reflex/diagnostics']
        self.assertGreater(len(diagnostics), 2)
        values = {kv.key: kv.value for kv in diagnostics[-1].status[0].values}
        self.assertEqual((float(values['kp']), float(values['kd'])), (33.0, 1.5))
        sim_times = [float({kv.key: kv.value for kv in msg.status[0].values}['sim_time']) for msg in diagnostics]
        period = sorted(b - a for a, b in zip(sim_times, sim_times[1:]))[len(sim_times) // 2 - 1]
        self.assertAlmostEqual(period, 0.5, delta=0.02, msg='diagnostics_rate_hz 2.0: every 0.5 s of simulation')

    def test_topics_at_their_rates(self):
        probe = self.probe
        # in simulation time (the stamps): what the parameters set
        self.assertAlmostEqual(probe.stamp_period('/clock'), 0.01, delta=0.001)
        self.assertAlmostEqual(probe.stamp_period('/neck/joint_states'), 0.01, delta=0.001)
        self.assertAlmostEqual(probe.stamp_period('/neck/muscle_commands'), 1 / 20.0, delta=0.002,
                               msg='voluntary_controller rate_hz 20.0')
        mesh = probe.stamp_period('face/mesh')
        self.assertTrue(0.19 <= mesh <= 0.45, f'face/mesh every {mesh:.3f} s of simulation; mesh_rate_hz 5.0 '
                        '(0.2 s; more when the face thread merges slots); the default 2.0 would be 0.52')
        # in wall-clock time: flowing, the physics near real time (two shared cores: loose bounds)
        self.assertGreater(probe.wall_rate('/neck/joint_states'), 50.0)
        self.assertGreater(probe.wall_rate('face/image'), 3.0)
        self.assertGreater(probe.wall_rate('/neck/muscle_commands'), 10.0)


@launch_testing.post_shutdown_test()
class TestGraphLaunchShutdown(unittest.TestCase):

    def test_clean_exit_on_sigint(self, proc_info):
        # launch sends SIGINT, then SIGTERM and SIGKILL to what is still running 5 s later: those would
        # exit -15 / -9, so exit code 0 for all means SIGINT alone ended them
        launch_testing.asserts.assertExitCodes(proc_info, allowable_exit_codes=[launch_testing.asserts.EXIT_OK])
        self.assertEqual(len(proc_info.process_names()), 4)

    def test_no_leftovers(self):
        self.assertEqual(helpers.leftover_processes(), [], 'processes left behind by launch')
