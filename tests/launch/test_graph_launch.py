"""The node graph end to end as a launch_testing test: the scenario of tests/test_graph.py (real face
video with a 2 s no-face stretch, au_extractor killed mid-run and restarted, nothing left behind),
started by ROS 2's launch, judged by the same checks (tests/graph_checks.py).

    ./test.sh -k graph_launch     or     tests/launch/run_launch_tests.sh tests/launch/test_graph_launch.py
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import launch_helpers  # noqa: E402

launch_helpers.require_launch()

import atexit  # noqa: E402
import os  # noqa: E402
import pytest  # noqa: E402
import shutil  # noqa: E402
import signal  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
import unittest  # noqa: E402

import launch  # noqa: E402
import launch_testing  # noqa: E402
import launch_testing.actions  # noqa: E402
import launch_testing.asserts  # noqa: E402
from launch.actions import IncludeLaunchDescription, RegisterEventHandler  # noqa: E402
from launch.event import Event  # noqa: E402
from launch.event_handler import EventHandler  # noqa: E402
from launch.events.process import ProcessExited, ProcessStarted  # noqa: E402
from launch.launch_description_sources import PythonLaunchDescriptionSource  # noqa: E402
from launch_ros.actions import Node  # noqa: E402

TESTS = Path(__file__).resolve().parents[1]
REPO = TESTS.parent
sys.path.insert(0, str(TESTS))
import graph_checks as checks  # noqa: E402

RESTARTED = ('expression_controller', 'voluntary_controller', 'simulator')  # started by launch/graph.launch.py


class StartSource(Event):
    """Emitted by the active test once the graph listens: starts video_source (as test_graph.py does)."""
    name = 'neuroface.StartSource'


@pytest.mark.launch_test
def generate_test_description():
    if os.environ.get('ROS_AUTOMATIC_DISCOVERY_RANGE') != 'LOCALHOST':
        raise RuntimeError('launch tests must run under tools/ros-isolated: ROS_AUTOMATIC_DISCOVERY_RANGE is not '
                           'LOCALHOST (use tests/launch/run_launch_tests.sh)')
    from neuroface.assets import asset_path
    from neuroface_system.commands.graph import parameters_file, source_node
    folder = Path(tempfile.mkdtemp(prefix='neuroface-launch-test-'))
    atexit.register(shutil.rmtree, folder, True)
    video = folder / 'input.mp4'
    frames = checks.build_input_video(video, asset_path('WolfgangLanger_Pexels.mp4'), asset_path('landscape.jpg'))
    source = source_node(str(video), loop=False)
    source[4]['shutdown_on_end'] = True
    params = parameters_file(source, use_sim_time=False)
    atexit.register(os.unlink, params)

    # au_extractor and video_source are our own Node actions on the merged parameter file (like
    # test_graph.py): the test kills au_extractor and launch restarts it (respawn), and video_source
    # starts only when the test says the graph is listening. The other nodes come from graph.launch.py.
    au_extractor = Node(package='face_perception', executable='au_extractor', name='au_extractor', output='screen',
                        parameters=[params], respawn=True, respawn_delay=0.5, respawn_max_retries=1)
    video_source = Node(package='face_perception', executable='video_source', name='video_source', output='screen',
                        parameters=[params])
    graph = IncludeLaunchDescription(
        PythonLaunchDescriptionSource(str(REPO / 'launch' / 'graph.launch.py')),
        launch_arguments={'use_sim_time': 'false', 'nodes': ' '.join(RESTARTED)}.items())
    scenario = {'frames': frames}
    return launch.LaunchDescription([
        graph,
        au_extractor,
        RegisterEventHandler(EventHandler(matcher=lambda event: isinstance(event, StartSource),
                                          entities=[video_source])),
        launch_testing.actions.ReadyToTest(),
    ]), {'au_extractor': au_extractor, 'video_source': video_source, 'scenario': scenario}


def _event(proc_info, name_or_action):
    try:
        return proc_info[name_or_action]
    except Exception:  # not started yet (KeyError), or a name with no process
        return None


class TestGraphScenario(unittest.TestCase):
    """Active tests: one run of the scenario (test_00), then the checks of test_graph.py on what it recorded."""

    def test_00_run_scenario(self, proc_info, launch_service, au_extractor, video_source, scenario):
        import rclpy
        from rclpy.context import Context
        from rclpy.executors import SingleThreadedExecutor
        context = Context()
        rclpy.init(context=context)
        node = rclpy.create_node('graph_launch_probe', context=context)
        executor = SingleThreadedExecutor(context=context)
        executor.add_node(node)
        recorder = checks.GraphRecorder(node)

        def spin_for(seconds, until=None):
            end = time.monotonic() + seconds
            while time.monotonic() < end:
                executor.spin_once(timeout_sec=0.05)
                if until is not None and until():
                    return True
            return until() if until is not None else True

        pids = scenario.setdefault('pids', set())
        try:
            up = spin_for(90, lambda: recorder.joint_states > 0 and
                          node.count_subscribers('camera/image_raw') > 0 and
                          node.count_subscribers('face/muscle_activations') > 0)
            self.assertTrue(up, 'graph did not come up in 90 s')
            spin_for(2.0)
            launch_service.emit_event(StartSource())
            self.assertTrue(spin_for(20, lambda: isinstance(_event(proc_info, video_source), ProcessStarted)),
                            'video_source did not start')
            spin_for(5.0)
            # kill the extractor mid-run; launch starts it again (respawn)
            first = _event(proc_info, au_extractor)
            self.assertIsInstance(first, ProcessStarted)
            pids.add(first.pid)
            os.kill(first.pid, signal.SIGKILL)
            restarted = spin_for(30, lambda: isinstance(_event(proc_info, au_extractor), ProcessStarted) and
                                 _event(proc_info, au_extractor).pid != first.pid)
            scenario['restarted'] = restarted
            spin_for(scenario['frames'] / checks.INPUT_FPS + 30,
                     lambda: isinstance(_event(proc_info, video_source), ProcessExited))
            spin_for(3.0)
            for process in proc_info.processes():
                pids.add(_event(proc_info, process).pid)
            scenario['alive'] = {name: isinstance(_event(proc_info, name), ProcessStarted) for name in RESTARTED}
            scenario['alive']['au_extractor_restarted'] = restarted and isinstance(
                _event(proc_info, au_extractor), ProcessStarted)
            scenario['alive']['video_source'] = not isinstance(_event(proc_info, video_source), ProcessExited)
            scenario['rendered'] = checks.rendered_measurements(recorder)
            scenario['recorder'] = recorder
        finally:
            executor.shutdown()
            node.destroy_node()
            rclpy.shutdown(context=context)

    def _scenario(self, scenario):
        if 'rendered' not in scenario:
            self.fail('the scenario (test_00_run_scenario) did not complete')
        return scenario

    def test_10_every_node_survives(self, scenario):
        alive = self._scenario(scenario)['alive']
        self.assertTrue(scenario['restarted'], 'launch did not restart the killed au_extractor')
        for name in RESTARTED + ('au_extractor_restarted',):
            self.assertTrue(alive[name], f'{name} died')
        self.assertFalse(alive['video_source'], 'video_source should end with its input (shutdown_on_end)')

    def test_20_frames_flow_through_the_graph(self, scenario):
        scenario = self._scenario(scenario)
        self.assertEqual(checks.flow_problems(scenario['recorder'], scenario['rendered'], scenario['frames']), [])

    def test_30_no_face_stretch_reports_success_zero(self, scenario):
        self.assertEqual(checks.no_face_problems(self._scenario(scenario)['recorder']), [])

    def test_40_rendered_aus_follow_the_source(self, scenario):
        scenario = self._scenario(scenario)
        for au in checks.CORRELATED_AUS:
            with self.subTest(au=au):
                self.assertEqual(checks.au_following_problems(scenario['recorder'], scenario['rendered'], au), [])

    def test_50_head_follows_source_yaw(self, scenario):
        scenario = self._scenario(scenario)
        self.assertEqual(checks.yaw_problems(scenario['recorder'], scenario['rendered']), [])


@launch_testing.post_shutdown_test()
class TestGraphShutdown(unittest.TestCase):
    """After launch has stopped everything with SIGINT: clean exits and no process left behind."""

    def test_exit_codes(self, proc_info):
        # the SIGKILLed au_extractor's -9 is replaced by its restarted process's exit in proc_info
        launch_testing.asserts.assertExitCodes(proc_info, allowable_exit_codes=[launch_testing.asserts.EXIT_OK])

    def test_no_leftovers(self, scenario):
        import psutil
        children = [f'{p.pid} {" ".join(p.cmdline()[:2])}' for p in psutil.Process().children(recursive=True)
                    if p.status() != psutil.STATUS_ZOMBIE]
        self.assertEqual(children, [], 'processes left behind by launch')
        alive = sorted(pid for pid in scenario.get('pids', ()) if psutil.pid_exists(pid) and
                       psutil.Process(pid).status() != psutil.STATUS_ZOMBIE)
        self.assertEqual(alive, [], 'graph processes still running after shutdown')
