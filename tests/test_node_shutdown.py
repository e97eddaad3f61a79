"""Every node executable ends cleanly (exit 0, no traceback) on Ctrl-C, whether it arrives while
the node is still being built or while it runs."""
import time

import pytest

pytestmark = [pytest.mark.ros]

EXECUTABLES = ['au_extractor', 'expression_controller', 'voluntary_controller', 'reflex_controller', 'simulator',
               'video_source']


@pytest.mark.parametrize('delay_s', [2.5, 8.0], ids=['starting', 'running'])  # 2.5 s: past the imports, while
# the simulator builds its GL context and face model and the extractor loads MediaPipe
@pytest.mark.parametrize('executable', EXECUTABLES)
def test_ctrl_c_ends_the_node_cleanly(node_processes, asset, executable, delay_s):
    params = {'source': str(asset('single_face.mp4')), 'loop': 'true'} if executable == 'video_source' else {}
    process = node_processes.start(executable, params=params)
    time.sleep(delay_s)
    assert process.poll() is None, node_processes.log(process)[-2000:]
    returncode = node_processes.stop(process, timeout=20.0)
    log = node_processes.log(process)
    assert returncode == 0, log[-2000:]
    assert 'Traceback' not in log, log[-2000:]
