"""Frame sources, OpenFace CSV round trip, the extract CLI and AU normalization."""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from face_perception.action_units import AU_NAMES
from face_perception.frame_sources import FrameSourceError, open_source
from face_perception.normalization import OnlineAUNormalizer, normalize_set
from face_perception.openface_csv import COLUMNS, read_openface_csv

REFERENCE = Path(__file__).resolve().parents[2] / 'shared' / 'reference' / 'openface'


def test_corrupt_video_names_the_file(tmp_path):
    bad = tmp_path / 'broken.mp4'
    bad.write_bytes(b'\x00\x00\x00\x18ftypmp42' + b'garbage' * 100)
    with pytest.raises(FrameSourceError, match='broken.mp4'):
        open_source(str(bad))


def test_missing_input_names_the_path(tmp_path):
    with pytest.raises(FrameSourceError, match='nothing-here'):
        open_source(str(tmp_path / 'nothing-here.mp4'))


def test_video_frames_rate_and_timestamps(asset):
    source = open_source(str(asset('single_face.mp4')))
    frames = list(source)
    assert len(frames) == 72 and frames[0].rgb.shape == (360, 640, 3)
    assert frames[-1].timestamp == pytest.approx(71 / source.fps)
    halved = list(open_source(str(asset('single_face.mp4')), fps=15))
    assert len(halved) == 36


def test_folder_source_and_loop(tmp_path, asset):
    import shutil
    for name in ('happy.jpg', 'anger.jpg'):
        shutil.copy(asset(name), tmp_path / name)
    frames = [f for _, f in zip(range(5), open_source(str(tmp_path), loop=True))]
    assert [f.name for f in frames] == ['anger.jpg', 'happy.jpg', 'anger.jpg', 'happy.jpg', 'anger.jpg']


def test_extract_cli_writes_openface_csv(tmp_path, asset):
    import shutil
    for name in ('happy.jpg', 'landscape.jpg'):
        shutil.copy(asset(name), tmp_path / name)
    out = tmp_path / 'aus.csv'
    result = subprocess.run([sys.executable, '-m', 'neuroface_system.cli', 'extract', str(tmp_path), '-o', str(out)],
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    header = out.read_text().splitlines()[0].split(', ')
    assert tuple(header) == COLUMNS
    rows = read_openface_csv(out)
    assert [r['success'] for r in rows] == [True, False]   # happy.jpg, landscape.jpg
    assert rows[0]['AU12_r'] > 1.0 and rows[1]['AU12_r'] == 0.0


def test_extract_cli_reads_against_a_neutral_photo(tmp_path, asset):
    """--neutral: the features relative to the neutral face are read against the given photo (the AUs that
    weigh them change); a bad photo is refused by name."""
    def aus(*extra):
        out = tmp_path / 'aus.csv'
        result = subprocess.run([sys.executable, '-m', 'neuroface_system.cli', 'extract', asset('happy.jpg'), '-o', str(out),
                                 *extra], capture_output=True, text=True)
        assert result.returncode == 0, result.stderr
        row = read_openface_csv(out)[0]
        return np.array([row[f'{au}_r'] for au in AU_NAMES])
    alone, against_itself, against_other = aus(), aus('--neutral', asset('happy.jpg')), aus('--neutral', asset('single_face.jpg'))
    # read against another person's neutral, the relative features are that person's differences
    assert np.abs(against_other - alone).max() > 0.05
    assert np.abs(against_other - against_itself).max() > 0.05
    bad = tmp_path / 'blank.png'
    bad.write_text('no pixels here')
    result = subprocess.run([sys.executable, '-m', 'neuroface_system.cli', 'extract', asset('happy.jpg'), '-o',
                             str(tmp_path / 'o.csv'), '--neutral', str(bad)], capture_output=True, text=True)
    assert result.returncode == 2 and '--neutral' in result.stderr and 'blank.png' in result.stderr
    assert not (tmp_path / 'o.csv').exists()


def test_extract_cli_reports_unreadable_input(tmp_path):
    bad = tmp_path / 'x.png'
    bad.write_text('no pixels here')
    result = subprocess.run([sys.executable, '-m', 'neuroface_system.cli', 'extract', str(bad), '-o', str(tmp_path / 'o.csv')],
                            capture_output=True, text=True)
    assert result.returncode == 2 and 'x.png' in result.stderr
    assert not (tmp_path / 'o.csv').exists()


OPENFACE_HEADER = ('frame, face_id, timestamp, confidence, success, gaze_0_x, pose_Tx, pose_Ty, pose_Tz, '
                   'pose_Rx, pose_Ry, pose_Rz, ' + ', '.join(f'{a}_r' for a in AU_NAMES) + ', AU28_c')


def test_reads_openface_layout(tmp_path):
    # OpenFace's own layout: ', ' separator, columns we do not write (gaze, AU*_c) mixed in
    path = tmp_path / 'of.csv'
    values = ', '.join(['1.50'] * len(AU_NAMES))
    path.write_text(OPENFACE_HEADER + '\n' + f'1, 0, 0.000, 0.98, 1, 0.2, 3.9, 27.3, 233.5, -0.123, 0.0, -0.004, {values}, 0.00\n'
                    + f'2, 0, 0.033, 0.00, 0, 0.0, 0, 0, 0, 0, 0, 0, {values}, 0.00\n')
    rows = read_openface_csv(path)
    assert [r['success'] for r in rows] == [True, False]
    assert rows[0]['pose_Rx'] == -0.123 and rows[0]['AU45_r'] == 1.5


def test_rejects_csv_without_au_columns(tmp_path):
    path = tmp_path / 'other.csv'
    path.write_text('a, b\n1, 2\n')
    with pytest.raises(ValueError, match='other.csv'):
        read_openface_csv(path)


@pytest.mark.skipif(not REFERENCE.is_dir(), reason=f'OpenFace reference outputs not present at {REFERENCE}')
def test_reads_openface_own_csv():
    rows = read_openface_csv(REFERENCE / 'WolfgangLanger_Pexels.mp4.static.csv')
    assert len(rows) == 472 and sum(not r['success'] for r in rows) == 1
    assert all(f'{au}_r' in rows[0] for au in AU_NAMES)


def test_normalize_set_spans_zero_to_five():
    values = np.array([[1.0, 2.0], [2.0, 2.05], [3.0, 2.1]])
    normalized = normalize_set(values)
    assert normalized[:, 0].tolist() == [0.0, 2.5, 5.0]
    assert normalized[:, 1].tolist() == pytest.approx([2.0, 2.05, 2.1])  # flat channel kept raw


def test_online_normalizer_warms_up_then_scales():
    normalizer = OnlineAUNormalizer(n_aus=2, warmup_frames=3, decay=0.0)
    outputs = [normalizer(np.array([v, 1.0])) for v in (1.0, 3.0, 2.0, 2.0)]
    assert outputs[0][0] == 1.0 and outputs[2][0] == 2.0          # warm-up: raw
    assert outputs[3][0] == pytest.approx(2.5)                     # then rescaled over [1, 3]
    with pytest.raises(ValueError, match='NaN'):
        normalizer(np.array([np.nan, 1.0]))


def test_online_normalizer_warms_up_on_a_given_range():
    normalizer = OnlineAUNormalizer(n_aus=2, warmup_frames=2, decay=0.0, warmup_range=([0.5, 0.0], [1.5, 5.0]))
    outputs = [normalizer(np.array([v, 1.0])) for v in (1.0, 3.0, 2.0)]
    assert outputs[0][0] == pytest.approx(2.5) and outputs[1][0] == 5.0  # warm-up: scaled by [0.5, 1.5]
    assert outputs[2][0] == pytest.approx(2.5)                           # then by the running [1, 3]
    with pytest.raises(ValueError, match='warmup_range'):
        OnlineAUNormalizer(n_aus=2, warmup_range=([0.0], [1.0]))
