"""`neuroface graph` from the pip install: the same node graph, as processes or composed in one."""
import os
import signal
import subprocess
import sys

import pytest
from neuroface_msgs.msg import MuscleActivations, MuscleCommands
from sensor_msgs.msg import Image

from graph_runs import graph_children, record_faces_and_renders, run_graph_until

pytestmark = [pytest.mark.ros, pytest.mark.slow]


@pytest.mark.parametrize('mode', ['--processes', '--one-process'])
def test_graph_command_renders_the_face(ros_node, asset, mode):
    """... and the neck's voluntary controller, which --processes starts once the simulator is built
    (node_graph.yaml `starts_after`), sends its muscle commands."""
    renders, activations, commands = [], [], []
    ros_node.create_subscription(Image, 'face/image', renders.append, 10)
    ros_node.create_subscription(MuscleActivations, 'face/muscle_activations', activations.append, 10)
    ros_node.create_subscription(MuscleCommands, '/neck/muscle_commands', commands.append, 10)
    returncode, output, pid = run_graph_until(
        ros_node, asset('single_face.mp4'), lambda: len(renders) >= 3 and len(activations) >= 3 and len(commands) >= 3,
        lambda: f'{mode}: {len(renders)} renders, {len(activations)} activation messages, {len(commands)} neck commands',
        options=(mode,))
    assert returncode == 0, output[-2000:]
    with pytest.raises(ProcessLookupError):
        os.killpg(pid, 0)   # the whole process group is gone
    assert not graph_children(), 'node processes left behind by neuroface graph'


@pytest.mark.parametrize('signum', [signal.SIGINT, signal.SIGTERM], ids=['SIGINT', 'SIGTERM'])
def test_graph_command_stops_on_a_signal_though_started_with_sigint_ignored(ros_isolated, asset, signum):
    """A shell starts background jobs (`cmd &`, nohup) with SIGINT ignored. `neuroface graph` must still stop
    on SIGINT, and on SIGTERM, and take its node processes with it."""
    import time
    graph = subprocess.Popen([sys.executable, '-m', 'neuroface_system.cli', 'graph', '--source', str(asset('single_face.mp4')),
                              '--loop', '--duration', '120'], start_new_session=True,
                             preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN),
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    output = ''
    try:
        time.sleep(8)
        os.kill(graph.pid, signum)
        output, _ = graph.communicate(timeout=30)
    finally:
        if graph.poll() is None:
            os.killpg(graph.pid, signal.SIGKILL)
        left_behind = graph_children()
        for pid in left_behind:          # never leave them running, whatever the outcome
            os.kill(pid, signal.SIGKILL)
        if not output:
            output, _ = graph.communicate()
    assert graph.returncode == 0, output[-2000:]
    assert not left_behind, 'node processes left behind by neuroface graph'


def test_graph_source_takes_what_video_source_takes(tmp_path, asset):
    """--source: a video, an image folder or one image, as video_source; a clear error otherwise
    (it refused a folder: 'no such video file')."""
    import shutil
    from neuroface_system.commands.graph import source_node
    folder = tmp_path / 'stills'
    folder.mkdir()
    shutil.copy(asset('happy.jpg'), folder / 'a.jpg')
    for spec in (folder, asset('happy.jpg'), asset('single_face.mp4')):
        package, executable, _, params_file, overrides = source_node(str(spec), loop=True)
        assert (executable, params_file, overrides) == ('video_source', 'video_source.yaml',
                                                        {'source': str(spec), 'loop': True})
    assert source_node('camera:0', loop=False)[3] == 'camera.yaml'
    (tmp_path / 'empty').mkdir()
    with pytest.raises(FileNotFoundError, match='folder holds no images'):
        source_node(str(tmp_path / 'empty'), loop=False)
    with pytest.raises(FileNotFoundError, match='no such file or folder'):
        source_node(str(tmp_path / 'nowhere.mp4'), loop=False)


def test_graph_command_on_an_image_folder(ros_node, tmp_path, asset):
    import shutil
    folder = tmp_path / 'stills'
    folder.mkdir()
    for name in ('happy.jpg', 'surprise.jpg'):
        shutil.copy(asset(name), folder / name)
    found, renders = record_faces_and_renders(ros_node)
    returncode, output, _ = run_graph_until(
        ros_node, folder, lambda: sum(found) >= 3 and len(renders) >= 3,
        lambda: f'{sum(found)} frames with a face, {len(renders)} renders')
    assert returncode == 0, output[-2000:]
    assert not graph_children(), 'node processes left behind by neuroface graph'


@pytest.mark.parametrize('mode', ['--processes', '--one-process'])
def test_graph_command_replays_a_bag(ros_node, tmp_path, asset, mode):
    """`--source bag:DIR` in both modes: composed in one process, bag_replay plays from its timer like any
    node (it once played only from its own main loop, so composed it published nothing)."""
    bag = tmp_path / 'bag'
    made = subprocess.run([sys.executable, '-m', 'neuroface_system.cli', 'bag', 'from-video', str(asset('single_face.mp4')),
                           str(bag)], capture_output=True, text=True)
    assert made.returncode == 0, made.stderr[-2000:]
    found, renders = record_faces_and_renders(ros_node)
    returncode, output, _ = run_graph_until(
        ros_node, f'bag:{bag}', lambda: sum(found) >= 3 and len(renders) >= 3,
        lambda: f'{mode}: {sum(found)} frames with a face, {len(renders)} renders', options=(mode,))
    assert returncode == 0, output[-2000:]
    assert not graph_children(), 'node processes left behind by neuroface graph'
