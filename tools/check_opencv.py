"""Exit 1 unless this environment holds exactly one OpenCV distribution, the headless contrib build,
and its cv2 imports with no GUI backend (setup.sh runs this; tests/test_install.py asserts the same)."""
import sys
from importlib.metadata import distributions

WANTED = 'opencv-contrib-python-headless'


def opencv_distributions():
    return sorted({(d.metadata['Name'] or '').lower().replace('_', '-') for d in distributions()
                   if (d.metadata['Name'] or '').lower().startswith('opencv')})


def problems():
    found = opencv_distributions()
    if found != [WANTED]:
        return [f'OpenCV distributions installed: {", ".join(found) or "none"}; expected {WANTED} alone']
    import cv2
    gui = [line.split(':', 1)[1].strip() for line in cv2.getBuildInformation().splitlines()
           if line.strip().startswith('GUI:')]
    if gui != ['NONE']:
        return [f'cv2 {cv2.__version__} from {cv2.__file__} has a GUI backend ({gui}): not the headless build']
    return []


if __name__ == '__main__':
    errors = problems()
    for error in errors:
        print(f'check_opencv: {error}', file=sys.stderr)
    sys.exit(1 if errors else 0)
