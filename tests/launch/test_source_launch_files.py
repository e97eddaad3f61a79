"""launch/video.launch.py, bag.launch.py and camera.launch.py, each with its source node and au_extractor
(nodes:=au_extractor; the rest of the graph is launch/graph.launch.py's, tested in
test_graph_launch_parameters.py): nodes up, frames at the input's rate, one AU vector per frame, the
parameters of config/ros applied, REP-155 ids where hri_msgs is there, clean Ctrl-C, nothing left.

    tools/ros-isolated launch_test tests/launch/test_source_launch_files.py   (./test.sh runs it too)
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import launch_helpers as helpers  # noqa: E402

helpers.require_launch()

import atexit  # noqa: E402
import os  # noqa: E402
import tempfile  # noqa: E402
import unittest  # noqa: E402

import launch  # noqa: E402
import launch_testing  # noqa: E402
import launch_testing.actions  # noqa: E402
import launch_testing.asserts  # noqa: E402
import pytest  # noqa: E402
import yaml  # noqa: E402
from launch.actions import IncludeLaunchDescription  # noqa: E402
from launch.launch_description_sources import PythonLaunchDescriptionSource  # noqa: E402

WEBCAM = os.path.exists('/dev/video0')


def _arguments(launch_file):
    from neuroface.assets import asset_path
    video = str(asset_path('single_face.mp4'))
    if launch_file == 'video.launch.py':
        return {'video': video, 'loop': 'true'}
    if launch_file == 'bag.launch.py':
        from face_perception.bags import write_video_bag
        folder = tempfile.mkdtemp(prefix='neuroface-launch-bag-')
        atexit.register(helpers.remove_folder, folder)
        bag = os.path.join(folder, 'bag')
        write_video_bag(video, bag, storage='mcap')
        return {'bag': bag, 'loop': 'true'}
    return {'camera': '0'}


@pytest.mark.launch_test
@launch_testing.parametrize('launch_file', ['video.launch.py', 'bag.launch.py', 'camera.launch.py'])
def generate_test_description(launch_file):
    helpers.require_isolation()
    arguments = dict(_arguments(launch_file), nodes='au_extractor')
    source = IncludeLaunchDescription(PythonLaunchDescriptionSource(str(helpers.LAUNCH_DIR / launch_file)),
                                      launch_arguments=arguments.items())
    return launch.LaunchDescription([source, launch_testing.actions.ReadyToTest()]), {'arguments': arguments}


def _config(name):
    return yaml.safe_load((helpers.CONFIG_DIR / name).read_text())


class TestSourceLaunch(unittest.TestCase):

    def test_source_and_extractor(self, launch_file, arguments, proc_info):
        from rclpy.qos import qos_profile_sensor_data
        from sensor_msgs.msg import Image, JointState
        probe = helpers.TopicProbe('source_launch_probe')
        try:
            probe.subscribe(Image, 'camera/image_raw', qos=qos_profile_sensor_data)
            probe.subscribe(JointState, 'face/action_units', keep=True)
            try:
                from hri_msgs.msg import IdsList
                probe.subscribe(IdsList, '/humans/faces/tracked', keep=True)
            except ImportError:
                IdsList = None
            expected = _config('au_extractor.yaml')['au_extractor']['ros__parameters']
            self.assertTrue(probe.wait_for(lambda: '/au_extractor' in probe.node_names(), 60), probe.node_names())
            self.assertEqual(probe.parameters('au_extractor', sorted(expected)), expected)
            if launch_file == 'camera.launch.py' and not WEBCAM:
                # no webcam here: video_source ends (what it says is checked after shutdown)
                proc_info.assertWaitForShutdown(process='video_source', timeout=30)
                return
            self.assertTrue(probe.wait_for(lambda: probe.count('face/action_units') >= 40, 90),
                            f"{probe.count('face/action_units')} AU vectors")
            file = {'video.launch.py': 'video_source.yaml', 'camera.launch.py': 'camera.yaml'}.get(launch_file)
            node = 'bag_replay' if launch_file == 'bag.launch.py' else 'video_source'
            expected = _config(file or 'bag_replay.yaml')[node]['ros__parameters']
            expected.update({key: value for key, value in arguments.items() if key in expected})
            if launch_file == 'video.launch.py':
                expected.update(source=arguments['video'], loop=True)
            if launch_file == 'bag.launch.py':
                expected.update(loop=True, wait_for_subscribers=1)
            self.assertEqual(probe.parameters(node, sorted(expected)), expected)
            probe.reset()
            probe.wait_for(lambda: probe.count('face/action_units') >= 60, 20)
            # single_face.mp4 is 30 fps: frames stamped 1/30 s apart, one AU vector per frame received
            if launch_file != 'camera.launch.py':
                self.assertAlmostEqual(probe.stamp_period('camera/image_raw'), 1 / 30, delta=0.002)
                self.assertAlmostEqual(probe.stamp_period('face/action_units'), 1 / 30, delta=0.002)
            self.assertGreater(probe.wall_rate('face/action_units'), 10.0)
            faces = [dict(zip(m.name, m.position))['success'] for m in probe.kept['face/action_units']]
            self.assertGreater(sum(faces), 0.9 * len(faces), 'single_face.mp4 has a face in every frame')
            if IdsList is not None:
                ids = {tuple(m.ids) for m in probe.kept['/humans/faces/tracked']}
                self.assertTrue(all(len(i) <= 1 for i in ids) and ('f0001',) in ids, ids)
        finally:
            probe.close()


@launch_testing.post_shutdown_test()
class TestSourceLaunchShutdown(unittest.TestCase):

    def test_clean_exit_on_sigint(self, proc_info, proc_output, launch_file):
        if launch_file == 'camera.launch.py' and not WEBCAM:
            # video_source ended by itself with exit 2 and the device named; au_extractor by SIGINT with 0
            launch_testing.asserts.assertExitCodes(proc_info, allowable_exit_codes=[2], process='video_source')
            launch_testing.asserts.assertExitCodes(proc_info, process='au_extractor')
            launch_testing.asserts.assertInStdout(proc_output, 'camera 0: cannot open /dev/video0', 'video_source')
            return
        launch_testing.asserts.assertExitCodes(proc_info, allowable_exit_codes=[launch_testing.asserts.EXIT_OK])

    def test_no_leftovers(self):
        self.assertEqual(helpers.leftover_processes(), [], 'processes left behind by launch')
