"""The node graph end to end, every node its own process, fed a real face video over DDS (loopback only).

One run of the scenario (tests/graph_checks.py) is shared by the checks below: AU trajectories of
the rendered face follow the source, the head follows the source's yaw, a 2 s stretch without a
face and an au_extractor killed and restarted mid-run are survived, and nothing is left behind.
"""
import os
import signal
import time

import pytest

import graph_checks as checks
from conftest import NodeProcesses, _require_isolation

pytestmark = [pytest.mark.ros, pytest.mark.slow]


@pytest.fixture(scope='module')
def scenario(tmp_path_factory):
    _require_isolation()
    import rclpy
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from neuroface.assets import asset_path
    from neuroface_system.commands.graph import NODES, parameters_file, source_node
    folder = tmp_path_factory.mktemp('graph')
    video = folder / 'input.mp4'
    frames = checks.build_input_video(video, asset_path('WolfgangLanger_Pexels.mp4'), asset_path('landscape.jpg'))
    source = source_node(str(video), loop=False)
    source[4]['shutdown_on_end'] = True
    params = parameters_file(source, use_sim_time=False)
    processes = NodeProcesses(folder)
    context = Context()
    rclpy.init(context=context)
    node = rclpy.create_node('graph_probe', context=context)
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

    started = {}
    try:
        for _, executable, _, _ in NODES:
            started[executable] = processes.start(executable, '--params-file', params)
        assert spin_for(90, lambda: recorder.joint_states > 0 and
                        node.count_subscribers('camera/image_raw') > 0 and
                        node.count_subscribers('face/muscle_activations') > 0), \
            'graph did not come up: ' + processes.log(started['simulator'])[-2000:]
        spin_for(2.0)
        started['video_source'] = processes.start('video_source', '--params-file', params)
        spin_for(5.0)
        # kill the extractor mid-run and start it again
        os.killpg(started['au_extractor'].pid, signal.SIGKILL)
        started['au_extractor'].wait(10)
        killed_at = time.monotonic()
        started['au_extractor_restarted'] = processes.start('au_extractor', '--params-file', params)
        source_end = started['video_source']
        spin_for(frames / checks.INPUT_FPS + 30, lambda: source_end.poll() is not None)
        spin_for(3.0)
        alive = {name: p.poll() is None for name, p in started.items()}
        rendered = checks.rendered_measurements(recorder)
        yield {'recorder': recorder, 'rendered': rendered, 'alive': alive, 'frames': frames, 'killed_at': killed_at,
               'logs': {name: processes.log(p)[-1500:] for name, p in started.items()}}
    finally:
        leftovers = processes.stop_all()
        executor.shutdown()
        node.destroy_node()
        rclpy.shutdown(context=context)
        os.unlink(params)
        assert not leftovers, f'process groups left behind: {leftovers}'


def test_every_node_survives(scenario):
    alive = scenario['alive']
    for name in ('expression_controller', 'voluntary_controller', 'simulator', 'au_extractor_restarted'):
        assert alive[name], f'{name} died: {scenario["logs"][name]}'
    assert not alive['video_source'], 'video_source should end with its input (shutdown_on_end)'


def test_frames_flow_through_the_graph(scenario):
    problems = checks.flow_problems(scenario['recorder'], scenario['rendered'], scenario['frames'])
    assert not problems, problems


def test_no_face_stretch_reports_success_zero(scenario):
    problems = checks.no_face_problems(scenario['recorder'])
    assert not problems, problems


@pytest.mark.parametrize('au', checks.CORRELATED_AUS)
def test_rendered_aus_follow_the_source(scenario, au):
    problems = checks.au_following_problems(scenario['recorder'], scenario['rendered'], au)
    assert not problems, problems


def test_head_follows_source_yaw(scenario):
    problems = checks.yaw_problems(scenario['recorder'], scenario['rendered'])
    assert not problems, problems
