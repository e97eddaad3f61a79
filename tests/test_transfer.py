"""The main job end to end: `neuroface transfer` on a real video and on stills, and `neuroface render`."""
import csv
import json
import subprocess
import sys

import cv2
import numpy as np
import pytest

from face_perception.openface_csv import read_openface_csv
from neck_controller.head_target import neck_target_from_camera_rotation
from face_perception.head_pose import rotation_from_euler_xyz


def neuroface(*args):
    return subprocess.run([sys.executable, '-m', 'neuroface_system.cli', *map(str, args)], capture_output=True, text=True)


@pytest.mark.slow
def test_transfer_video_writes_every_output(tmp_path, asset):
    out = tmp_path / 'out'
    result = neuroface('transfer', asset('single_face.mp4'), '-o', out, '--max-frames', 24)
    assert result.returncode == 0, result.stderr[-2000:]
    summary = json.loads((out / 'summary.json').read_text())
    assert summary['frames'] == 24 and summary['source_faces'] == 24
    assert summary['transfer_faces'] >= 23, 'the transferred face must be detectable'
    assert 0.0 <= summary['au_mse']['mean_mse'] < 0.1
    video = cv2.VideoCapture(str(out / 'side_by_side.mp4'))
    assert int(video.get(cv2.CAP_PROP_FRAME_COUNT)) == 24
    ok, frame = video.read()
    assert ok and frame.shape[1] > frame.shape[0]        # source | transfer side by side
    for name in ('source_aus.csv', 'transferred_aus.csv'):
        assert len(read_openface_csv(out / name)) == 24
    header = (out / 'activations.csv').read_text().splitlines()[0].split(',')
    assert 'zygomaticus_major_L' in header and 'jaw_rotation' in header and 'head_yaw' in header
    assert (out / 'au_curves.png').stat().st_size > 1000
    # head pose on all three angles, per frame: the source's against the render's, re-extracted
    pose = summary['head_pose']
    assert pose['frames'] >= 23
    for angle in ('yaw', 'pitch', 'roll'):
        assert 0.0 <= pose[angle]['median_abs_error_deg'] < 5.0, (angle, pose[angle])
        assert summary['head_tracking_error_deg_median'][angle] < 3.0
    calibration = pose['render_pose_calibration']
    assert np.allclose(np.diag(calibration['gain']), 1.0, atol=0.3) and not calibration['applied']
    with open(out / 'head_pose.csv', newline='') as handle:
        table = list(csv.DictReader(handle))
    assert len(table) == 24 and {'source_pitch', 'neck_command_roll', 'neck_yaw', 'render_pitch'} <= set(table[0])
    source = read_openface_csv(out / 'source_aus.csv')
    expected = np.rad2deg(neck_target_from_camera_rotation(rotation_from_euler_xyz(
        *[source[5][c] for c in ('pose_Rx', 'pose_Ry', 'pose_Rz')])))
    np.testing.assert_allclose([float(table[5][f'source_{a}']) for a in ('yaw', 'pitch', 'roll')], expected, atol=0.1)
    # the render alone at its full resolution
    assert summary['avatar'] == str(out / 'avatar.mp4') and not (out / 'avatar.part.mp4').exists()
    avatar = cv2.VideoCapture(str(out / 'avatar.mp4'))
    assert int(avatar.get(cv2.CAP_PROP_FRAME_COUNT)) == 24
    ok, frame = avatar.read()
    assert ok and frame.shape[:2] == (256, 256)
    assert face_height_fraction(frame[:, :, ::-1]) >= 0.7, 'the portrait view: the face fills 70 % of the height'


def face_height_fraction(rgb):
    """The face's height (forehead to chin: landmarks 10 to 152, by our extractor) over the image's."""
    from face_perception.extractor import AUExtractor
    with AUExtractor(running_mode='image') as extractor:
        result = extractor.extract(rgb)
    assert result.success, result.reason
    return (result.landmarks[152, 1] - result.landmarks[10, 1]) / rgb.shape[0]


@pytest.mark.slow
def test_demo_transfers_the_default_video(tmp_path):
    """The README's second command (`neuroface demo`), cut short."""
    out = tmp_path / 'demo'
    result = neuroface('demo', '-o', out, '--max-frames', 6)
    assert result.returncode == 0, result.stderr[-2000:]
    summary = json.loads((out / 'summary.json').read_text())
    assert summary['frames'] == 6 and summary['source_faces'] == 6
    assert (out / 'side_by_side.mp4').stat().st_size > 1000


@pytest.mark.slow
def test_transfer_of_a_bag_streams_its_frames(tmp_path, asset):
    """A bag input is read twice (AUs, then the transfer), never held whole: same frame count out."""
    bag = tmp_path / 'bag'
    made = neuroface('bag', 'from-video', asset('single_face.mp4'), bag)
    assert made.returncode == 0, made.stderr[-2000:]
    out = tmp_path / 'out'
    result = neuroface('transfer', f'bag:{bag}', '-o', out, '--max-frames', 12)
    assert result.returncode == 0, result.stderr[-2000:]
    summary = json.loads((out / 'summary.json').read_text())
    assert summary['frames'] == 12 and summary['source_faces'] == 12 and summary['transfer_faces'] >= 11
    assert int(cv2.VideoCapture(str(out / 'side_by_side.mp4')).get(cv2.CAP_PROP_FRAME_COUNT)) == 12
    assert not (out / 'side_by_side.part.mp4').exists()

def test_transfer_stills_writes_a_grid(tmp_path, asset):
    import shutil
    folder = tmp_path / 'stills'
    folder.mkdir()
    for name in ('happy.jpg', 'surprise.jpg'):
        shutil.copy(asset(name), folder / name)
    result = neuroface('transfer', folder, '-o', tmp_path / 'out')
    assert result.returncode == 0, result.stderr[-2000:]
    grid = cv2.imread(str(tmp_path / 'out' / 'side_by_side.png'))
    assert grid is not None and grid.shape[0] >= 2 * 300
    avatars = cv2.imread(str(tmp_path / 'out' / 'avatar.png'))
    assert avatars is not None and avatars.shape[:2] == (256, 2 * 256)
    rows = read_openface_csv(tmp_path / 'out' / 'transferred_aus.csv')
    assert [r['success'] for r in rows] == [True, True]
    summary = json.loads((tmp_path / 'out' / 'summary.json').read_text())
    assert summary['au_skill']['skill'] < 1 and len(summary['au_skill']['per_au_skill']) == 17


def test_transfer_rejects_a_missing_input(tmp_path):
    result = neuroface('transfer', tmp_path / 'nothing.mp4', '-o', tmp_path / 'out')
    assert result.returncode == 2 and 'nothing.mp4' in result.stderr


def test_transfer_rejects_a_neutral_photo_without_a_face(tmp_path, asset):
    wall = tmp_path / 'wall.png'
    cv2.imwrite(str(wall), np.full((128, 128, 3), 128, np.uint8))
    result = neuroface('transfer', asset('happy.jpg'), '-o', tmp_path / 'out', '--neutral', wall)
    assert result.returncode == 2 and 'wall.png: no face detected' in result.stderr


def test_render_cli_writes_png(tmp_path):
    png = tmp_path / 'joy.png'
    result = neuroface('render', '--expression', 'joy', '--intensity', 0.8, '--output', png)
    assert result.returncode == 0, result.stderr[-2000:]
    image = cv2.imread(str(png))
    assert image is not None and image.std() > 10
    bad = neuroface('render', '--expression', 'joy', '--intensity', 3, '--output', png)
    assert bad.returncode != 0 and 'intensity' in bad.stderr


@pytest.mark.parametrize('pose, expected_deg', [
    ((0.0, 0.3, 0.0), (-17.19, 0.0, 0.0)),    # OpenFace +Ry: subject turned to their right = neck yaw -
    ((0.2, 0.0, 0.0), (0.0, 11.46, 0.0)),     # +Rx: looking down = neck pitch + (nose down)
    ((0.0, 1.5, 0.0), (-60.0, 0.0, 0.0)),     # beyond the neck's reach: clamped
])
def test_source_pose_becomes_neck_target(pose, expected_deg):
    target = np.rad2deg(neck_target_from_camera_rotation(rotation_from_euler_xyz(*pose)))
    np.testing.assert_allclose(target, expected_deg, atol=0.05)
