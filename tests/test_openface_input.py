"""OpenFace as an input: a CSV of OpenFace 2.x FeatureExtraction (or ours) drives `neuroface transfer --aus`
and `neuroface evaluate --aus`, and the openface_replay node replays one on face/action_units and
face/head_pose; every bad CSV is refused by read_openface_track with the file, the row and the column."""
import csv
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from face_perception.action_units import AU_NAMES
from face_perception.head_pose import euler_xyz
from face_perception.openface_csv import OpenFaceCSVError, read_openface_csv, read_openface_track
from face_perception.openface_replay import VECTOR_NAMES, OpenFaceReplay

REPO = Path(__file__).resolve().parents[1]
REFERENCE = REPO.parent / 'shared' / 'reference' / 'openface'
needs_reference = pytest.mark.skipif(not REFERENCE.is_dir(),
                                     reason=f'OpenFace reference outputs not present at {REFERENCE} '
                                            '(CI clones the repository beside ../shared)')
# OpenFace's own layout (', ' separator, gaze and AU*_c columns we do not read), cut short
HEADER = (['frame', 'face_id', 'timestamp', 'confidence', 'success', 'gaze_0_x', 'pose_Tx', 'pose_Ty', 'pose_Tz',
           'pose_Rx', 'pose_Ry', 'pose_Rz'] + [f'{au}_r' for au in AU_NAMES] + ['AU12_c'])


def openface_rows(count, fps=30.0, no_face=()):
    """Rows (dicts of strings) of a plausible OpenFace CSV: AUs and pose that change from frame to frame."""
    rows = []
    for i in range(count):
        row = {'frame': str(i + 1), 'face_id': '0', 'timestamp': f'{i / fps:.3f}', 'confidence': '0.98',
               'success': '0' if i + 1 in no_face else '1', 'gaze_0_x': '0.1', 'pose_Tx': '12.5', 'pose_Ty': '30.0',
               'pose_Tz': '400.0', 'pose_Rx': f'{0.1 * np.sin(i / 5):.3f}', 'pose_Ry': f'{0.3 * np.cos(i / 7):.3f}',
               'pose_Rz': '-0.020', 'AU12_c': '1.00'}
        for k, au in enumerate(AU_NAMES):
            row[f'{au}_r'] = f'{2.5 + 2.4 * np.sin(i / 4 + k):.2f}'
        rows.append(row)
    return rows


def write_csv(path, rows, header=HEADER):
    path.write_text(', '.join(header) + '\n' + ''.join(', '.join(r[c] for c in header) + '\n' for r in rows))
    return path


def neuroface(*args):
    return subprocess.run([sys.executable, '-m', 'neuroface_system.cli', *map(str, args)], capture_output=True, text=True)


# --- read_openface_track: what a good CSV gives ---

def test_track_of_a_good_csv(tmp_path):
    path = write_csv(tmp_path / 'good.csv', openface_rows(6, no_face=(3,)))
    track = read_openface_track(path, frame_count=6, fps=30.0, media='clip.mp4')
    assert [r.success for r in track.results] == [True, True, False, True, True, True]
    assert track.rows.tolist() == [2, 3, 4, 5, 6, 7]
    np.testing.assert_allclose(track.timestamps, [0.0, 0.033, 0.067, 0.1, 0.133, 0.167])
    first = track.results[0]
    assert first.aus['AU01'] == pytest.approx(2.5) and first.confidence == pytest.approx(0.98)
    assert first.translation_mm == (12.5, 30.0, 400.0)
    # the quaternion is the rotation of OpenFace's pose_Rx/Ry/Rz (R = Rx Ry Rz), as our extractor gives it
    from scipy.spatial.transform import Rotation
    for result in (track.results[0], track.results[5]):
        rotation = Rotation.from_quat(result.pose_quaternion).as_matrix()
        np.testing.assert_allclose(euler_xyz(rotation), result.pose_euler, atol=1e-9)
    # success=0: what our extractor gives for a frame without a face (OpenFace's AUs there are its neighbours')
    assert track.results[2].au_vector().tolist() == [0.0] * 17 and track.results[2].pose_euler == (0.0, 0.0, 0.0)
    assert 'good.csv row 4' in track.results[2].reason


@needs_reference
@pytest.mark.parametrize('name, rows, faces', [('WolfgangLanger_Pexels.mp4.dynamic.csv', 472, 471),
                                               ('single_face.mp4.static.csv', 72, 72),
                                               ('0-f15-hao-ph.jpg.static.csv', 1, 1)])
def test_reads_openface_own_csvs(name, rows, faces):
    fps = {'WolfgangLanger_Pexels.mp4.dynamic.csv': 23.976023976, 'single_face.mp4.static.csv': 30.0}.get(name)
    track = read_openface_track(REFERENCE / name, frame_count=rows, fps=fps)
    assert len(track.results) == rows and sum(r.success for r in track.results) == faces
    raw = read_openface_csv(REFERENCE / name)
    good = [i for i, r in enumerate(raw) if r['success']]
    assert all(track.results[i].aus[au] == raw[i][f'{au}_r'] for i in good for au in AU_NAMES)
    assert all(track.results[i].pose_euler == tuple(raw[i][c] for c in ('pose_Rx', 'pose_Ry', 'pose_Rz')) for i in good)


# --- read_openface_track: every bad CSV names the file, the row and the column ---

def _drop_column(column):
    def change(rows, header):
        return rows, [c for c in header if c != column]
    return change


def _set(row, column, value):
    def change(rows, header):
        rows[row - 2][column] = value
        return rows, header
    return change


def _frame_rate(fps):
    def change(rows, header):
        return [dict(r, timestamp=f'{i / fps:.3f}') for i, r in enumerate(rows)], header
    return change


def _delete_row(row):
    def change(rows, header):
        del rows[row - 2]
        return rows, header
    return change


def _duplicate_row(row):
    def change(rows, header):
        rows.insert(row - 1, dict(rows[row - 2], face_id='1'))
        return rows, header
    return change


BAD_CSVS = {  # name -> (change to a 10-row CSV, expected message after 'FILE: ')
    'missing AU12_r': (_drop_column('AU12_r'), r'row 1, column AU12_r: missing from the header '
                                               r'\(missing: AU12_r; FeatureExtraction writes them with -aus\)'),
    'missing pose': (_drop_column('pose_Ry'), r'row 1, column pose_Ry: missing .*-pose'),
    'missing success': (_drop_column('success'), r'row 1, column success: missing .*FaceLandmarkImg'),
    'non-numeric cell': (_set(5, 'AU06_r', 'abc'), r"row 5, column AU06_r: 'abc' is not a number"),
    'empty cell': (_set(4, 'confidence', ''), r"row 4, column confidence: '' is not a number"),
    'NaN': (_set(3, 'pose_Ry', 'nan'), r'row 3, column pose_Ry: nan is not a finite number'),
    'infinity': (_set(7, 'AU45_r', 'inf'), r'row 7, column AU45_r: inf is not a finite number'),
    'AU above 5': (_set(6, 'AU25_r', '7.30'), r'row 6, column AU25_r: 7.3 is outside the 0-5 intensity scale'),
    'negative AU': (_set(6, 'AU01_r', '-0.5'), r'row 6, column AU01_r: -0.5 is outside the 0-5'),
    'success not 0/1': (_set(8, 'success', '0.5'), r'row 8, column success: 0.5, expected 0 or 1'),
    'confidence above 1': (_set(2, 'confidence', '1.5'), r'row 2, column confidence: 1.5 is outside 0-1'),
    'a frame skipped': (_delete_row(5), r'row 5, column frame: frame 5, expected 4 \(one row per frame'),
    'two faces per frame': (_duplicate_row(4), r'row 5, column frame: frame 3, expected 4 .*one face_id'),
    'not starting at frame 1': (_set(2, 'frame', '0'), r'row 2, column frame: frame 0, expected 1'),
    'timestamp going back': (_set(6, 'timestamp', '0.050'), r'row 6, column timestamp: 0.050 s after 0.100 s: '
                                                            r'timestamps must not go back'),
    'negative timestamp': (_set(2, 'timestamp', '-1'), r'row 2, column timestamp: -1 s is negative'),
    'timestamps of another frame rate': (_frame_rate(25.0), r'row 5, column timestamp: 0.120 s, but frame 4 of '
                                                            r'clip.mp4 is at 0.100 s \(30.000 fps\): the CSV is of another'),
}


@pytest.mark.parametrize('name', BAD_CSVS)
def test_bad_csv_names_file_row_and_column(tmp_path, name):
    change, message = BAD_CSVS[name]
    rows, header = change(openface_rows(10), list(HEADER))
    path = write_csv(tmp_path / 'bad.csv', rows, header)
    with pytest.raises(OpenFaceCSVError, match=f'^{path}: {message}'):
        read_openface_track(path, frame_count=len(rows), fps=30.0, media='clip.mp4')


def test_csv_rows_must_match_the_frames(tmp_path):
    path = write_csv(tmp_path / 'short.csv', openface_rows(100, fps=23.976))
    with pytest.raises(OpenFaceCSVError, match=f'^{path}: row 101, column frame: the CSV ends at frame 100, '
                                               'but WolfgangLanger_Pexels.mp4 has 472 frames$'):
        read_openface_track(path, frame_count=472, media='WolfgangLanger_Pexels.mp4')
    with pytest.raises(OpenFaceCSVError, match=f'^{path}: row 74, column frame: frame 73, but single_face.mp4 '
                                               'has only 72 frames$'):
        read_openface_track(path, frame_count=72, media='single_face.mp4')
    with pytest.raises(OpenFaceCSVError, match='row 3, column frame: frame 2, but happy.jpg has only 1 frame$'):
        read_openface_track(path, frame_count=1, media='happy.jpg')


def test_unreadable_csvs(tmp_path):
    with pytest.raises(FileNotFoundError, match='nowhere.csv: no such OpenFace CSV'):
        read_openface_track(tmp_path / 'nowhere.csv')
    empty = tmp_path / 'empty.csv'
    empty.write_text('')
    with pytest.raises(OpenFaceCSVError, match=f'^{empty}: row 1: empty file'):
        read_openface_track(empty)
    header_only = write_csv(tmp_path / 'header.csv', [])
    with pytest.raises(OpenFaceCSVError, match=f'^{header_only}: row 2: no data rows after the header'):
        read_openface_track(header_only)
    binary = tmp_path / 'binary.csv'
    binary.write_bytes(b'\xff\xfe\x00\x81' * 50)
    with pytest.raises(OpenFaceCSVError, match=f'^{binary}: not a text CSV'):
        read_openface_track(binary)
    rows = openface_rows(4)
    short = tmp_path / 'short_row.csv'
    short.write_text(', '.join(HEADER) + '\n' + ', '.join(rows[0][c] for c in HEADER[:-3]) + '\n')
    with pytest.raises(OpenFaceCSVError, match=f'^{short}: row 2, column AU26_r: missing: the row has'):
        read_openface_track(short)
    stills = write_csv(tmp_path / 'stills.csv', [dict(r, timestamp='0.000') for r in rows])
    assert len(read_openface_track(stills, frame_count=4).results) == 4   # a folder of stills: all at 0
    with pytest.raises(OpenFaceCSVError, match=f'^{stills}: row 3, column timestamp: 0.000 s after 0.000 s: '
                                               'timestamps must increase'):
        read_openface_track(stills, increasing_timestamps=True)             # but not replayed at its timestamps


@needs_reference
def test_facelandmarkimg_csv_is_refused():
    path = REFERENCE / 'multi_face.jpg.FaceLandmarkImg.csv'
    with pytest.raises(OpenFaceCSVError, match=r'row 1, column frame: missing .*use FeatureExtraction'):
        read_openface_track(path)


# --- neuroface transfer --aus ---

@needs_reference
@pytest.mark.slow
def test_transfer_driven_by_a_real_openface_csv(tmp_path, asset):
    """OpenFace's video-mode CSV of WolfgangLanger_Pexels.mp4 (frame 99 without a face) drives the network:
    the activations are the network's answer to OpenFace's AUs, the neck target its pose, frame 99 holds."""
    from face_controller.evaluation import network_inputs
    from face_controller.network import ExpressionNetwork, default_weights_path
    from neuroface_system.transfer import neck_target_from_source_pose
    csv_path = REFERENCE / 'WolfgangLanger_Pexels.mp4.dynamic.csv'
    out = tmp_path / 'out'
    frames = 110
    result = neuroface('transfer', asset('WolfgangLanger_Pexels.mp4'), '--aus', csv_path, '-o', out,
                       '--max-frames', frames)
    assert result.returncode == 0, result.stderr[-2000:]
    summary = json.loads((out / 'summary.json').read_text())
    assert summary['frames'] == frames and summary['source_faces'] == frames - 1
    assert summary['source_aus_from'] == str(csv_path) and summary['transferred_aus_from'] == 'neuroface extractor'
    assert summary['transfer_faces'] >= frames - 2, 'our extractor must read the renders back'
    openface = read_openface_csv(csv_path)[:frames]
    good = [i for i, r in enumerate(openface) if r['success']]
    assert 98 not in good and len(good) == frames - 1
    source = read_openface_csv(out / 'source_aus.csv')
    assert [r['success'] for r in source] == [r['success'] for r in openface]
    assert all(source[i][f'{au}_r'] == openface[i][f'{au}_r'] for i in good for au in AU_NAMES)
    with open(out / 'activations.csv', newline='') as handle:
        table = list(csv.DictReader(handle))
    network = ExpressionNetwork.load(default_weights_path())
    aus = np.array([[openface[i][f'{au}_r'] for au in AU_NAMES] for i in good])
    expected = network.activations(network_inputs(aus, network, normalize=True))
    written = np.array([[float(table[i][name]) for name in network.actuator_names] for i in good])
    np.testing.assert_allclose(written, expected, atol=6e-5)   # 4 decimals in the CSV
    targets = np.array([[float(table[i][f'head_target_{a}']) for a in ('yaw', 'pitch', 'roll')] for i in range(frames)])
    poses = [np.rad2deg(neck_target_from_source_pose([openface[i][c] for c in ('pose_Rx', 'pose_Ry', 'pose_Rz')]))
             for i in good]
    np.testing.assert_allclose(targets[good], poses, atol=6e-3)
    assert np.ptp(targets[good, 0]) > 5, 'the source turns its head: the targets must follow OpenFace pose_Ry'
    # frame 99 (index 98) has no face: the last expression and pose are held, as for our extractor
    np.testing.assert_array_equal(targets[98], targets[97])
    assert [table[98][n] for n in network.actuator_names] == [table[97][n] for n in network.actuator_names]


@needs_reference
def test_transfer_of_a_still_driven_by_its_openface_csv(tmp_path, asset):
    from neuroface.assets import REFERENCE_NAMES
    csv_path = REFERENCE / f'{REFERENCE_NAMES["happy.jpg"]}.static.csv'
    result = neuroface('transfer', asset('happy.jpg'), '--aus', csv_path, '-o', tmp_path / 'out')
    assert result.returncode == 0, result.stderr[-2000:]
    source = read_openface_csv(tmp_path / 'out' / 'source_aus.csv')
    assert len(source) == 1 and source[0]['AU12_r'] == read_openface_csv(csv_path)[0]['AU12_r'] > 2
    assert json.loads((tmp_path / 'out' / 'summary.json').read_text())['transfer_faces'] == 1


def test_transfer_refuses_a_csv_of_other_frames(tmp_path, asset):
    """The brief's example: a CSV of 100 rows for a 472-frame video; nothing is rendered."""
    video = asset('WolfgangLanger_Pexels.mp4')
    path = write_csv(tmp_path / 'hundred.csv', openface_rows(100, fps=23.976))
    result = neuroface('transfer', video, '--aus', path, '-o', tmp_path / 'out')
    assert result.returncode == 2
    assert (f'neuroface transfer: error: {path}: row 101, column frame: the CSV ends at frame 100, '
            f'but {video} has 472 frames') in result.stderr
    assert not (tmp_path / 'out').exists()
    bad = write_csv(tmp_path / 'nan.csv', [dict(r, AU12_r='nan') if i == 40 else r
                                           for i, r in enumerate(openface_rows(472, fps=23.976))])
    result = neuroface('transfer', video, '--aus', bad, '-o', tmp_path / 'out')
    assert result.returncode == 2 and f'{bad}: row 42, column AU12_r: nan is not a finite number' in result.stderr
    result = neuroface('transfer', video, '--aus', bad, '--neutral', asset('happy.jpg'), '-o', tmp_path / 'out')
    assert result.returncode == 2 and '--neutral' in result.stderr and '--aus' in result.stderr


# --- neuroface evaluate --aus ---

@needs_reference
@pytest.mark.slow
def test_evaluate_with_openface_csvs(tmp_path, asset):
    video = asset('single_face.mp4')
    csv_path = REFERENCE / 'single_face.mp4.dynamic.csv'
    result = neuroface('evaluate', video, '--aus', csv_path, '--max-frames', 3, '--json', '-o', tmp_path / 'ev')
    assert result.returncode == 0, result.stderr[-2000:]
    entry = json.loads(result.stdout.strip().splitlines()[-1])['inputs'][str(video)]
    assert entry['source_aus_from'] == str(csv_path)
    assert entry['source_frames'] == 72 and entry['frames_with_face'] == 72
    assert entry['normalized_with_jaw']['frames'] == 3 and entry['normalized_with_jaw']['mean_mse'] is not None


def test_evaluate_checks_every_csv_before_rendering(tmp_path, asset):
    from face_controller.evaluate_command import openface_sources
    video, still = str(asset('single_face.mp4')), str(asset('happy.jpg'))
    good = write_csv(tmp_path / 'good.csv', openface_rows(72))
    one = write_csv(tmp_path / 'one.csv', openface_rows(1))
    sources = openface_sources([video, still], [good, one])
    assert len(sources[video].results) == 72 and len(sources[still].results) == 1
    result = neuroface('evaluate', video, still, '--aus', good, '--aus', good, '-o', tmp_path / 'ev')
    assert result.returncode == 2
    assert f'{good}: row 3, column frame: frame 2, but {still} has only 1 frame' in result.stderr
    result = neuroface('evaluate', video, still, '--aus', good, '-o', tmp_path / 'ev')
    assert result.returncode == 2 and '--aus given 1 times for 2 inputs' in result.stderr
    at25 = write_csv(tmp_path / 'at25.csv', openface_rows(72, fps=25.0))
    with pytest.raises(OpenFaceCSVError, match=f'{at25}: row 5, column timestamp: 0.120 s, but frame 4 of '
                                               f'{video} is at 0.100 s'):
        openface_sources([video], [at25])


# --- the replay: schedule (ROS-free) and node (over DDS) ---

def test_replay_schedule(tmp_path):
    track = read_openface_track(write_csv(tmp_path / 'a.csv', openface_rows(4, fps=10.0)), increasing_timestamps=True)
    replay = OpenFaceReplay(track)
    assert replay.due(-0.01) == [] and [r[0] for r in replay.due(0.0)] == [0]
    assert [(i, round(t, 3)) for i, t, _ in replay.due(0.25)] == [(1, 0.1), (2, 0.2)]  # late rows come all, in order
    assert [r[0] for r in replay.due(10.0)] == [3] and replay.finished and replay.due(20.0) == []
    looped = OpenFaceReplay(track, rate=2.0, loop=True)   # passes 4 frames (0.4 s) long, played in 0.2 s
    times = [round(t, 3) for _, t, _ in looped.due(0.42)]
    assert times == [0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4] and not looped.finished
    stills = read_openface_track(write_csv(tmp_path / 's.csv', [dict(r, timestamp='0.000') for r in openface_rows(3)]))
    with pytest.raises(ValueError, match='timestamps must increase'):
        OpenFaceReplay(stills)
    assert [round(t, 3) for _, t, _ in OpenFaceReplay(stills, fps=2.0).due(5.0)] == [0.0, 0.5, 1.0]
    one = read_openface_track(write_csv(tmp_path / 'o.csv', openface_rows(1)))
    with pytest.raises(ValueError, match='one row cannot be looped'):
        OpenFaceReplay(one, loop=True)


@pytest.mark.ros
def test_openface_replay_node_publishes_at_the_csv_timestamps(node_processes, ros_node, tmp_path):
    import time
    from geometry_msgs.msg import PoseStamped
    from sensor_msgs.msg import JointState
    rows = openface_rows(20, fps=20.0, no_face=(6,))
    path = write_csv(tmp_path / 'replay.csv', rows)
    aus, poses, arrivals = [], [], []
    ros_node.create_subscription(JointState, 'face/action_units', lambda m: (aus.append(m), arrivals.append(time.monotonic())), 30)
    ros_node.create_subscription(PoseStamped, 'face/head_pose', poses.append, 30)
    process = node_processes.start('openface_replay', params={'csv': str(path), 'wait_for_subscribers': 1,
                                                              'start_delay': 0.3, 'shutdown_on_end': True})
    assert ros_node.spin_until(lambda: len(aus) >= 20 and len(poses) >= 19, timeout=30), node_processes.log(process)
    assert process.wait(timeout=10) == 0, node_processes.log(process)
    assert len(aus) == 20 and len(poses) == 19
    assert all(list(m.name) == list(VECTOR_NAMES) for m in aus)
    assert VECTOR_NAMES[:17] == AU_NAMES and VECTOR_NAMES[17:] == ('success', 'confidence')
    stamp = lambda m: m.header.stamp.sec + m.header.stamp.nanosec * 1e-9   # noqa: E731
    np.testing.assert_allclose([stamp(m) - stamp(aus[0]) for m in aus], [float(r['timestamp']) for r in rows], atol=1e-6)
    assert 0.7 < arrivals[-1] - arrivals[0] < 1.4, 'published at the pace of the timestamps (0.95 s)'
    for message, row in zip(aus, rows):
        if row['success'] == '1':
            assert list(message.position) == pytest.approx([float(row[f'{au}_r']) for au in AU_NAMES] + [1.0, 0.98])
        else:   # row 7, frame 6: no face, as au_extractor publishes it
            assert list(message.position) == [0.0] * 19
    with_face = [m for m, r in zip(aus, rows) if r['success'] == '1']
    assert [stamp(p) for p in poses] == [stamp(m) for m in with_face]
    from scipy.spatial.transform import Rotation
    for pose, row in zip(poses, [r for r in rows if r['success'] == '1']):
        q = pose.pose.orientation
        euler = euler_xyz(Rotation.from_quat([q.x, q.y, q.z, q.w]).as_matrix())
        np.testing.assert_allclose(euler, [float(row[c]) for c in ('pose_Rx', 'pose_Ry', 'pose_Rz')], atol=1e-6)
        assert (pose.pose.position.x, pose.pose.position.z) == pytest.approx((0.0125, 0.4))
        assert pose.header.frame_id == 'camera'


@pytest.mark.ros
def test_openface_replay_node_refuses_a_bad_csv(node_processes, tmp_path):
    rows = openface_rows(5)
    rows[2]['AU12_r'] = 'x'
    path = write_csv(tmp_path / 'bad.csv', rows)
    process = node_processes.start('openface_replay', params={'csv': str(path)})
    assert process.wait(timeout=30) == 2
    assert f"{path}: row 4, column AU12_r: 'x' is not a number" in node_processes.log(process)
    empty = node_processes.start('openface_replay')
    assert empty.wait(timeout=30) == 2 and 'parameter csv is empty' in node_processes.log(empty)


def test_graph_source_openface(tmp_path):
    from neuroface_system.commands.graph import graph_nodes, source_node
    path = write_csv(tmp_path / 'a.csv', openface_rows(5))
    source = source_node(f'openface:{path}', loop=True)
    assert source == ('face_perception', 'openface_replay', 'openface_replay', 'openface_replay.yaml',
                      {'csv': str(path), 'loop': True})
    assert [n[1] for n in graph_nodes(source)] == ['expression_controller', 'voluntary_controller', 'simulator']
    assert 'au_extractor' in [n[1] for n in graph_nodes(source_node('camera:0', loop=False))]
    rows = openface_rows(5)
    rows[3]['success'] = '2'
    bad = write_csv(tmp_path / 'b.csv', rows)
    with pytest.raises(OpenFaceCSVError, match=f'{bad}: row 5, column success: 2, expected 0 or 1'):
        source_node(f'openface:{bad}', loop=False)
    with pytest.raises(FileNotFoundError, match='nothing.csv'):
        source_node(f'openface:{tmp_path / "nothing.csv"}', loop=False)


@pytest.mark.ros
@pytest.mark.slow
@pytest.mark.parametrize('mode, started', [('--processes', 'graph: 4 processes'),
                                           ('--one-process', 'graph: 5 nodes in one process')])
def test_graph_driven_by_an_openface_csv(ros_node, tmp_path, mode, started):
    """`neuroface graph --source openface:FILE.csv`: the replay stands in for the camera and au_extractor,
    and the expression controller and the simulator act on its AUs."""
    import os
    from sensor_msgs.msg import Image, JointState
    from graph_runs import run_graph_until
    rows = openface_rows(40, fps=20.0)
    path = write_csv(tmp_path / 'graph.csv', rows)
    aus, activations, renders = [], [], []
    ros_node.create_subscription(JointState, 'face/action_units', aus.append, 50)
    from neuroface_msgs.msg import MuscleActivations
    ros_node.create_subscription(MuscleActivations, 'face/muscle_activations', activations.append, 50)
    ros_node.create_subscription(Image, 'face/image', renders.append, 10)
    returncode, output, pid = run_graph_until(
        ros_node, f'openface:{path}', lambda: len(renders) >= 3 and len(activations) >= 3 and len(aus) >= 10,
        lambda: f'{len(aus)} AU messages, {len(activations)} activation messages, {len(renders)} renders',
        options=(mode,))
    assert returncode == 0, output[-2000:]
    assert started in output, output[-2000:]   # no au_extractor: the replay publishes the AUs (reflex counted composed)
    table = {tuple(float(r[f'{au}_r']) for au in AU_NAMES) for r in rows}
    assert all(tuple(m.position[:17]) in table for m in aus), 'face/action_units must be the CSV rows'
    stamps = {(m.header.stamp.sec, m.header.stamp.nanosec) for m in aus}
    answered = [m for m in activations if (m.header.stamp.sec, m.header.stamp.nanosec) in stamps]
    assert answered, 'the expression controller answers the replayed frames, with their stamps'
    with pytest.raises(ProcessLookupError):
        os.killpg(pid, 0)
