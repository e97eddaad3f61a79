"""What a node's start-up spends its seconds on, kept off: MediaPipe's FaceLandmarker without matplotlib.pyplot
(mp.solutions' drawing helpers import it; neuroface.mediapipe_start defers them to first use)."""
import subprocess
import sys

CHECK = '''
import sys
from face_perception.landmarker import FaceLandmarker
landmarker = FaceLandmarker('video')
print('pyplot after the landmarker:', 'matplotlib.pyplot' in sys.modules)
import mediapipe as mp
spec = mp.solutions.drawing_utils.DrawingSpec(color=(1, 2, 3))
style = mp.solutions.drawing_styles.get_default_face_mesh_contours_style()
print('drawing helpers work:', spec.color == (1, 2, 3) and len(style) > 0, 'matplotlib.pyplot' in sys.modules)
'''


def test_face_landmarker_starts_without_matplotlib_and_the_drawing_helpers_still_load():
    done = subprocess.run([sys.executable, '-c', CHECK], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr[-2000:]
    assert 'pyplot after the landmarker: False' in done.stdout, done.stdout
    assert 'drawing helpers work: True True' in done.stdout, done.stdout


MISSES = '''
import gc
from numba.core.registry import CPUDispatcher
from neck_controller.voluntary import build_voluntary_controller
from neuroface_system.head_simulation import HeadSimulation
sim = HeadSimulation()
sim.build_renderer(64, 64)
controller, _ = build_voluntary_controller()
for _ in range(3):
    sim.face_step()
    sim.render()
    sim.advance(0.01, sim.neck.reflex.update)
    controller.update(sim.time, controller.period, sim.neck.data.qpos.copy(), sim.neck.data.qvel.copy())
kernels = [obj for obj in gc.get_objects() if isinstance(obj, CPUDispatcher)]
print('kernels run:', sum(bool(k.stats.cache_hits) for k in kernels))
print('compiled here:', sorted(f'{k.py_func.__module__}.{k.py_func.__name__}' for k in kernels if k.stats.cache_misses))
'''


def test_after_the_warm_up_the_graph_compiles_no_numba_kernel():
    """setup.sh's `python -m neuroface_system.warm_up` leaves every kernel the simulator and the voluntary controller
    run in numba's cache: a fresh process building and stepping them loads each one and compiles none."""
    warm = subprocess.run([sys.executable, '-m', 'neuroface_system.warm_up'], capture_output=True, text=True, timeout=600)
    assert warm.returncode == 0, warm.stderr[-2000:]
    done = subprocess.run([sys.executable, '-c', MISSES], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    lines = dict(line.split(': ', 1) for line in done.stdout.splitlines() if ': ' in line)
    assert int(lines['kernels run']) >= 5, done.stdout
    assert lines['compiled here'] == '[]', done.stdout


def test_a_source_held_by_the_start_signal_goes_when_the_pipe_is_written_or_closed(monkeypatch):
    """node_start.StartSignal: given at once without $NEUROFACE_GO_FD (ros2 launch, a test); with it, not before
    `neuroface graph` writes to the pipe or closes it (its graph built, or the graph gone)."""
    import os
    from neuroface import node_start
    monkeypatch.delenv(node_start.GO_FD, raising=False)
    assert node_start.StartSignal().given()
    for release in ('write', 'close'):
        read, write = os.pipe()
        monkeypatch.setenv(node_start.GO_FD, str(read))
        signal = node_start.StartSignal()
        assert node_start.GO_FD not in os.environ, 'the variable is taken, so that no child process inherits it'
        assert not signal.given() and not signal.given()
        if release == 'write':
            os.write(write, b'go')
        os.close(write)
        assert signal.given() and signal.given(), release


def test_every_source_holds_its_first_frame_until_the_face_can_be_made():
    """config/node_graph.yaml: each source's first frame waits for the simulator and for whatever reads its frames
    before the simulator (`first_frame_after`), and those are nodes of the graph it feeds."""
    from neuroface import node_registry
    registry = node_registry.load()
    for kind, source in registry.sources.items():
        graph = {node.executable for node in registry.graph_for(source)}
        assert 'simulator' in source.first_frame_after, kind
        assert set(source.first_frame_after) <= graph, (kind, source.first_frame_after)
        readers = {'au_extractor', 'expression_controller'} & graph
        assert readers <= set(source.first_frame_after), (kind, readers)
