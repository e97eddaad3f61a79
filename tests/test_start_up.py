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
