"""OpenFace 2.x as the independent reader of `neuroface evaluate --reader openface:PATH` (and
face_perception.openface_reader): clear errors without OpenFace; with it (NEUROFACE_OPENFACE=PATH of a
FeatureExtraction built by ../shared/tools/build-openface.sh) stills, frames and a video read back."""
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from face_perception.action_units import AU_NAMES

OPENFACE = os.environ.get('NEUROFACE_OPENFACE', '')
needs_openface = pytest.mark.skipif(
    not (OPENFACE and Path(OPENFACE).is_file()),
    reason='OpenFace 2.x is not a dependency: set NEUROFACE_OPENFACE to its FeatureExtraction binary '
           '(built with ../shared/tools/build-openface.sh) to run this test')


def neuroface(*args):
    return subprocess.run([sys.executable, '-m', 'neuroface_system.cli', *map(str, args)], capture_output=True, text=True)


def test_evaluate_refuses_a_missing_openface_binary_before_any_work(tmp_path, asset):
    missing = tmp_path / 'nowhere' / 'FeatureExtraction'
    done = neuroface('evaluate', asset('happy.jpg'), '-o', tmp_path / 'ev', '--reader', f'openface:{missing}')
    assert done.returncode == 2
    assert f'OpenFace FeatureExtraction {missing}: no such file' in done.stderr
    assert 'build-openface.sh' in done.stderr and not (tmp_path / 'ev' / 'report.json').exists()
    bad = neuroface('evaluate', asset('happy.jpg'), '-o', tmp_path / 'ev', '--reader', 'openfac3')
    assert bad.returncode == 2 and "expected 'ours' or 'openface:PATH'" in bad.stderr


def test_a_failing_binary_gets_its_exit_status_and_output(tmp_path):
    from face_perception.openface_reader import CLNF_MODEL, read_frames_with_openface, read_video_with_openface
    binary = tmp_path / 'bin' / 'FeatureExtraction'
    (binary.parent / CLNF_MODEL).parent.mkdir(parents=True)
    (binary.parent / CLNF_MODEL).write_text('')
    binary.write_text('#!/bin/sh\necho "could not load the landmark model" >&2\nexit 3\n')
    binary.chmod(0o755)
    with pytest.raises(RuntimeError, match=r'failed \(exit 3\) on 1 images:\n.*could not load the landmark model'):
        read_frames_with_openface(binary, [np.zeros((64, 64, 3), np.uint8)])
    with pytest.raises(ValueError, match='no such video'):
        read_video_with_openface(binary, tmp_path / 'none.mp4')
    binary.chmod(0o644)
    with pytest.raises(ValueError, match='not executable'):
        read_frames_with_openface(binary, [])


@needs_openface
def test_openface_reads_frames_as_its_stills_and_a_video_frame_by_frame(asset):
    import cv2
    from face_perception.openface_reader import au_matrix, read_frames_with_openface, read_images_with_openface
    from face_perception.openface_reader import read_video_with_openface
    images = [asset('happy.jpg'), asset('surprise.jpg')]
    frames = [cv2.imread(str(p))[:, :, ::-1] for p in images]
    from_frames, from_files = read_frames_with_openface(OPENFACE, frames), read_images_with_openface(OPENFACE, images)
    aus, success = au_matrix(from_frames)
    assert aus.shape == (2, len(AU_NAMES)) and success.all()
    np.testing.assert_allclose(aus, au_matrix(from_files)[0], atol=0.3)   # PNG of the decoded JPEG vs the JPEG
    assert aus[0, AU_NAMES.index('AU12')] > aus[1, AU_NAMES.index('AU12')] + 1    # the smile
    rows = read_video_with_openface(OPENFACE, asset('single_face.mp4'))
    assert len(rows) == 72 and np.mean([r['success'] for r in rows]) > 0.9


@needs_openface
def test_a_still_reads_the_same_whatever_is_read_beside_it(asset):
    """Each still is a sequence of its own: its reading does not depend on the images before it (read as
    one folder, identical renders read up to .15 apart in different batches)."""
    from face_perception.openface_reader import au_matrix, read_images_with_openface
    happy, anger, surprise = asset('happy.jpg'), asset('anger.jpg'), asset('surprise.jpg')
    alone = au_matrix(read_images_with_openface(OPENFACE, [happy]))[0][0]
    after_others = au_matrix(read_images_with_openface(OPENFACE, [surprise, anger, happy]))[0][2]
    np.testing.assert_array_equal(alone, after_others)


@needs_openface
def test_evaluate_with_openface_scores_what_openface_sees(tmp_path, asset):
    folder = tmp_path / 'stills'
    folder.mkdir()
    for name in ('happy.jpg', 'surprise.jpg'):
        shutil.copy(asset(name), folder / name)
    done = neuroface('evaluate', folder, '-o', tmp_path / 'ev', '--json', '--reader', f'openface:{OPENFACE}')
    assert done.returncode == 0, done.stderr[-2000:]
    report = json.loads(done.stdout.strip().splitlines()[-1])
    assert report['reader'] == f'openface:{OPENFACE}'
    entry = report['inputs'][str(folder)]
    assert entry['source_detected'] == 2
    for variant in ('normalized_with_jaw', 'unnormalized_with_jaw'):
        scored = entry[variant]
        assert scored['scored_frames'] == scored['transfer_detected'] == 2
        assert scored['skill'] == pytest.approx(1 - scored['mean_mse'] / entry['neutral_face_baseline']['mean_mse'],
                                                abs=0.01)
    ours = neuroface('evaluate', folder, '-o', tmp_path / 'ev_ours', '--json')
    ours_entry = json.loads(ours.stdout.strip().splitlines()[-1])['inputs'][str(folder)]
    assert ours_entry['neutral_face_baseline'] != entry['neutral_face_baseline']   # another reader's figures


def test_transfer_refuses_a_missing_openface_binary_before_any_work(tmp_path, asset):
    missing = tmp_path / 'nowhere' / 'FeatureExtraction'
    done = neuroface('transfer', asset('happy.jpg'), '-o', tmp_path / 'out', '--reader', f'openface:{missing}')
    assert done.returncode == 2
    assert f'OpenFace FeatureExtraction {missing}: no such file' in done.stderr
    assert not (tmp_path / 'out').exists()


@needs_openface
@pytest.mark.slow
def test_transfer_reads_both_halves_of_a_video_with_openface(tmp_path, asset):
    out = tmp_path / 'out'
    done = neuroface('transfer', asset('single_face.mp4'), '-o', out, '--max-frames', 24, '--reader', f'openface:{OPENFACE}')
    assert done.returncode == 0, done.stderr[-2000:]
    reading = json.loads((out / 'summary.json').read_text())['independent_reader']
    assert reading['mode'].startswith('video') and reading['frames'] == 24
    assert reading['faces_on_both_sides'] >= 20, 'OpenFace finds the face in the source and in avatar.mp4'
    assert set(reading['au_correlation']) == set(AU_NAMES)
    assert 0.0 <= reading['au_mse']['mean_mse'] < 0.2


@needs_openface
def test_transfer_reads_both_halves_of_stills_with_openface(tmp_path, asset):
    folder = tmp_path / 'stills'
    folder.mkdir()
    for name in ('happy.jpg', 'surprise.jpg'):
        shutil.copy(asset(name), folder / name)
    done = neuroface('transfer', folder, '-o', tmp_path / 'out', '--reader', f'openface:{OPENFACE}')
    assert done.returncode == 0, done.stderr[-2000:]
    reading = json.loads((tmp_path / 'out' / 'summary.json').read_text())['independent_reader']
    assert reading['mode'].startswith('stills') and reading['frames'] == 2 and reading['faces_on_both_sides'] == 2
    assert 'AU12' in reading['au_mse']['per_au_mse']
