"""OpenFace 2.x `FeatureExtraction` as an independent AU reader of images: a measuring instrument the
user builds outside the project (../shared/tools/build-openface.sh), never a dependency.

    rows = read_images_with_openface('/path/FeatureExtraction', ['a.png', 'b.png'])   # one dict per image
"""
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

from face_perception.openface_csv import read_openface_csv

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


def read_images_with_openface(binary, images, static=True, timeout_s=600):
    """AU rows (dicts as `read_openface_csv` gives, `success` False where no face was found) for each
    image in `images`, in their order.  Stills go through `-fdir` (OpenFace's `-f` decodes through FFmpeg
    and shifts AUs); `static` selects the static AU models (no person-specific neutral calibration).

    `-fdir` reads a folder as one video, and OpenFace's post-processing smooths every AU with a moving
    average over 3 frames, so a still read beside others takes a third of each neighbour's reading.  Each
    image is therefore given three times in a row and the middle copy's row is its reading (the average
    of three equal readings; its landmarks are also tracked from a fit to the same image)."""
    binary = check_binary(binary)
    images = [Path(p) for p in images]
    for image in images:
        if not image.is_file():
            raise ValueError(f'{image}: no such image')
    with tempfile.TemporaryDirectory(prefix='neuroface_openface_') as work:
        folder = Path(work) / 'images'
        folder.mkdir()
        for k, image in enumerate(images):      # numbered copies: -fdir reads in name order
            for copy in range(COPIES):
                shutil.copyfile(image, folder / f'{k:05d}_{copy}{image.suffix.lower()}')
        command = [str(binary), '-fdir', str(folder), '-mloc', CLNF_MODEL, '-aus', '-pose', '-out_dir',
                   str(Path(work) / 'out')]
        if static:
            command.insert(3, '-au_static')
        done = subprocess.run(command, cwd=binary.parent, capture_output=True, text=True, timeout=timeout_s)
        csv_path = Path(work) / 'out' / 'images.csv'
        if done.returncode != 0 or not csv_path.is_file():
            tail = (done.stdout + done.stderr)[-800:]
            raise RuntimeError(f'OpenFace {binary} failed (exit {done.returncode}) on {len(images)} images:\n{tail}')
        rows = read_openface_csv(csv_path)
    if len(rows) != COPIES * len(images):
        raise RuntimeError(f'OpenFace wrote {len(rows)} rows for {COPIES} x {len(images)} images')
    return rows[COPIES // 2::COPIES]
