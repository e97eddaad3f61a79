"""OpenFace 2.x `FeatureExtraction` as an independent AU reader of images, frames and videos: a measuring
instrument the user builds outside the project (../shared/tools/build-openface.sh), never a dependency.

    rows = read_images_with_openface('/path/FeatureExtraction', ['a.png', 'b.png'])   # one dict per image
    rows = read_frames_with_openface('/path/FeatureExtraction', [rgb, rgb])           # RGB arrays, as stills
    rows = read_video_with_openface('/path/FeatureExtraction', 'clip.mp4')           # one dict per frame
    aus, success = au_matrix(rows)                                                   # (n, 17), (n,)
"""
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

from face_perception.openface_csv import AU_COLUMNS, read_openface_csv

CLNF_MODEL = 'model/main_clnf_general.txt'     # the CLNF landmark model; the snapshot has no CE-CLM
COPIES = 3                                       # OpenFace's AU smoothing window over a sequence


def check_binary(binary):
    """The FeatureExtraction path as a Path, or a ValueError that says what is wrong with it."""
    path = Path(binary)
    if not path.is_file():
        raise ValueError(f'OpenFace FeatureExtraction {binary}: no such file (build it with '
                         '../shared/tools/build-openface.sh GIT_DIR)')
    if not os.access(path, os.X_OK):
        raise ValueError(f'OpenFace FeatureExtraction {binary}: not executable')
    if not (path.parent / CLNF_MODEL).is_file():
        raise ValueError(f'OpenFace FeatureExtraction {binary}: {CLNF_MODEL} missing beside it')
    return path


def _run(binary, input_args, name, work, static, timeout_s, what):
    """Run FeatureExtraction on `input_args` (`-fdir DIR` or `-f FILE`, possibly several) and return the
    rows of the CSV it writes as `name`.csv (None: the caller reads the CSVs), or a RuntimeError with the
    tail of its output."""
    command = [str(binary), *input_args, '-mloc', CLNF_MODEL, '-aus', '-pose', '-out_dir', str(Path(work) / 'out')]
    if static:
        command.append('-au_static')
    try:
        done = subprocess.run(command, cwd=binary.parent, capture_output=True, text=True, timeout=timeout_s)
    except subprocess.TimeoutExpired:
        raise RuntimeError(f'OpenFace {binary} took over {timeout_s} s on {what}') from None
    except OSError as error:
        raise RuntimeError(f'OpenFace {binary} could not be started: {error}') from None
    if done.returncode != 0:
        tail = (done.stdout + done.stderr)[-800:]
        raise RuntimeError(f'OpenFace {binary} failed (exit {done.returncode}) on {what}:\n{tail}')
    if name is None:
        return None
    return _read_csv(Path(work) / 'out' / f'{name}.csv', binary, what, done.stdout + done.stderr)


def _read_csv(csv_path, binary, what, output=''):
    if not csv_path.is_file():
        raise RuntimeError(f'OpenFace {binary} wrote no {csv_path.name} for {what}:\n{output[-800:]}')
    return read_openface_csv(csv_path)


def read_images_with_openface(binary, images, static=True, timeout_s=600):
    """AU rows (dicts as `read_openface_csv` gives, `success` False where no face was found) for each
    image in `images`, in their order.  Stills go through `-fdir` (OpenFace's `-f` decodes through FFmpeg
    and shifts AUs); `static` selects the static AU models (no person-specific neutral calibration).

    `-fdir` reads a folder as one video: landmarks are tracked from the previous frame's fit and every AU
    is smoothed with a moving average over 3 frames.  Read as one folder, a still's reading therefore
    depended on the image before it (identical renders read up to .15 apart in different batches).  Each
    image gets its own folder, a sequence of its own (FeatureExtraction resets its models between the
    `-fdir` arguments of one run), holding it three times; the middle copy's row is its reading."""
    binary = check_binary(binary)
    images = [Path(p) for p in images]
    for image in images:
        if not image.is_file():
            raise ValueError(f'{image}: no such image')
    if not images:
        return []
    with tempfile.TemporaryDirectory(prefix='neuroface_openface_') as work:
        arguments = []
        for k, image in enumerate(images):
            folder = Path(work) / f'image{k:06d}'
            folder.mkdir()
            for copy in range(COPIES):      # -fdir reads in name order
                shutil.copyfile(image, folder / f'{copy}{image.suffix.lower()}')
            arguments += ['-fdir', str(folder)]
        _run(binary, arguments, None, work, static, timeout_s, f'{len(images)} images')
        rows = []
        for k, image in enumerate(images):
            sequence = _read_csv(Path(work) / 'out' / f'image{k:06d}.csv', binary, f'{image}')
            if len(sequence) != COPIES:
                raise RuntimeError(f'OpenFace wrote {len(sequence)} rows for {COPIES} copies of {image}')
            rows.append(sequence[COPIES // 2])
    return rows


def read_frames_with_openface(binary, frames, static=True, timeout_s=600):
    """`read_images_with_openface` of RGB frames (HxWx3 uint8 arrays), written losslessly as PNGs first."""
    import cv2
    binary = check_binary(binary)
    with tempfile.TemporaryDirectory(prefix='neuroface_frames_') as folder:
        paths = []
        for k, rgb in enumerate(frames):
            paths.append(Path(folder) / f'{k:06d}.png')
            if not cv2.imwrite(str(paths[-1]), rgb[:, :, ::-1]):
                raise RuntimeError(f'could not write frame {k} ({getattr(rgb, "shape", None)}) for OpenFace')
        return read_images_with_openface(binary, paths, static, timeout_s)


def read_video_with_openface(binary, video, static=False, timeout_s=1800):
    """AU rows for every frame of a video file, read with `-f` as one sequence: landmarks tracked from
    frame to frame and, unless `static`, OpenFace's dynamic AU models with its person-specific neutral
    calibration over the whole video.  OpenFace decodes the file itself (through FFmpeg)."""
    binary = check_binary(binary)
    video = Path(video)
    if not video.is_file():
        raise ValueError(f'{video}: no such video')
    with tempfile.TemporaryDirectory(prefix='neuroface_openface_') as work:
        return _run(binary, ['-f', str(video.resolve())], video.stem, work, static, timeout_s, str(video))


def au_matrix(rows):
    """(AU intensities (n, 17) in AU_NAMES order, success (n,) bool) of OpenFace rows."""
    import numpy as np
    aus = np.array([[row[column] for column in AU_COLUMNS] for row in rows], float).reshape(len(rows), len(AU_COLUMNS))
    return aus, np.array([row['success'] for row in rows], bool)
