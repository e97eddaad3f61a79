"""The environment setup.sh builds: one OpenCV, the headless contrib build (mediapipe declares the GUI
build; setup.sh installs it with --no-deps), and the mediapipe pieces the project uses import without
the dependencies left out (jax, jaxlib, sounddevice)."""
import subprocess
import sys
from pathlib import Path

TOOLS = Path(__file__).resolve().parents[1] / 'tools'


def test_exactly_one_opencv_and_it_is_headless():
    completed = subprocess.run([sys.executable, str(TOOLS / 'check_opencv.py')], capture_output=True, text=True)
    assert completed.returncode == 0, completed.stderr + ' (run ./setup.sh)'


def test_mediapipe_parts_we_use_import():
    from mediapipe.modules.face_geometry.protos import geometry_pipeline_metadata_pb2  # noqa: F401
    from mediapipe.tasks.python import vision
    assert hasattr(vision, 'FaceLandmarker')
