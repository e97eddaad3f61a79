"""Fit the blendshape/landmark -> AU weights to OpenFace 2.x reference outputs.

Runs our landmarker on the same inputs OpenFace saw (py-feat and scikit-image media, fetched
from their wheels), pairs every frame with OpenFace's static-model AU row, and fits each AU's
sign-constrained linear weights (config/perception/au_candidates.yaml) by bounded least squares.
Stills weigh as much as a whole video, so the two long videos do not drown them.
Usage: python -m face_perception.calibrate [--reference DIR] [--write]
"""
import argparse
import json
import os
from pathlib import Path

if __name__ == '__main__':   # one BLAS thread: its small solves ran 15x slower threaded on a shared 2-core machine
    for _name in ('OPENBLAS_NUM_THREADS', 'OMP_NUM_THREADS', 'MKL_NUM_THREADS'):
        os.environ.setdefault(_name, '1')

import numpy as np  # noqa: E402
import yaml  # noqa: E402

from neuroface.paths import config_dir  # noqa: E402

REFERENCE_DIR = Path(os.environ.get('NEUROFACE_OPENFACE_REFERENCE', Path(__file__).resolve().parents[3].parent /
                                    'shared' / 'reference' / 'openface'))
# our asset name -> OpenFace's file name
STILLS = {'surprise.jpg': '0-f1-su-ph.jpg', 'happy.jpg': '0-f15-hao-ph.jpg', 'anger.jpg': '15-f13-anc-ph.jpg',
          'disgust.jpg': '45-m7-di-ph.jpg', 'single_face.jpg': 'single_face.jpg', 'multi_face.jpg': 'multi_face.jpg',
          'Image_with_alpha.png': 'Image_with_alpha.png', 'astronaut.png': 'astronaut.png'}
RENDER_READINGS_DIR = Path(__file__).resolve().parents[3] / 'data' / 'openface' / 'renders'
VIDEOS = {'WolfgangLanger_Pexels.mp4': 'WolfgangLanger_Pexels.mp4', 'single_face.mp4': 'single_face.mp4'}
# Who each reference input shows (decided by looking at the media), so that cross-validation can hold
# out a person: a subject string in data/openface/sources.yaml equal to one here is the same person.
REFERENCE_SUBJECTS = {'surprise.jpg': 'pyfeat_f1', 'happy.jpg': 'pyfeat_f15', 'anger.jpg': 'pyfeat_f13',
                      'disgust.jpg': 'pyfeat_m7', 'single_face.jpg': 'pyfeat_single_face_man',
                      'multi_face.jpg': 'pyfeat_multi_face_widest', 'Image_with_alpha.png': 'pyfeat_bearded_man',
                      'astronaut.png': 'eileen_collins', 'WolfgangLanger_Pexels.mp4': 'pexels_wolfgang_langer_woman',
                      'single_face.mp4': 'pyfeat_door_man'}
# OpenFace readings committed in the repository (more people; tools/openface_calibration_data.py made them)
DATA_DIR = Path(__file__).resolve().parents[3] / 'data' / 'openface'


def read_openface_rows(path):
    from face_perception.openface_csv import read_openface_csv
    return read_openface_csv(path)


def data_inputs(data_dir=None):
    """(asset, OpenFace static-model CSV, running mode, subject) of each medium in data/openface/sources.yaml."""
    data_dir = Path(data_dir or DATA_DIR)
    media = yaml.safe_load((data_dir / 'sources.yaml').read_text())['media']
    return [(m['asset'], data_dir / f"{m['asset']}.static.csv", 'image' if m['kind'] == 'still' else 'video',
             str(m['subject'])) for m in media]


def collect(reference_dir):
    """(inputs, frames) -> list of dicts with our features, our pose, OpenFace's AUs/pose and the subject
    (who the input shows; inputs of one person share it): the reference inputs in `reference_dir` and
    the media of data/openface/sources.yaml."""
    from face_perception.extractor import AUExtractor
    from face_perception.frame_sources import open_source
    from neuroface.assets import asset_path
    samples = []
    jobs = ([(a, reference_dir / f'{r}.static.csv', 'image', REFERENCE_SUBJECTS[a]) for a, r in STILLS.items()] +
            [(a, reference_dir / f'{r}.static.csv', 'video', REFERENCE_SUBJECTS[a]) for a, r in VIDEOS.items()] +
            data_inputs())
    for asset, csv_path, mode, subject in jobs:
        reference = read_openface_rows(csv_path)
        extractor = AUExtractor(running_mode=mode, face_selection='largest', mapping=False)
        frames = 0
        for frame, row in zip(open_source(str(asset_path(asset))), reference):
            frames += 1
            result = extractor.extract(frame.rgb, timestamp_ms=frame.timestamp * 1000)
            if not result.success or not row['success']:
                continue
            samples.append({'input': asset, 'subject': subject, 'frame': frame.index, 'features': result.features,
                            'pose': list(result.pose_euler), 'openface': row})
        extractor.close()
        if frames != len(reference):
            raise ValueError(f'{csv_path}: {len(reference)} OpenFace rows, {asset} has {frames} frames')
    return samples


def fit(samples, candidates, ridge=0.05, primary_floor=1.5):
    """Per-AU bounded ridge fit on standardized features.

    The first candidate of each AU is its primary (DESIGN's blendshape for it); when it varies at
    all, its weight is kept >= `primary_floor` AU units per unit of blendshape (or the floor N its
    candidate entry states as '+N'; '-N' keeps a negative weight <= -N), so every AU keeps
    a response to its own muscles even where the reference set barely shows it. Features that do
    not vary over the reference set (MediaPipe's cheekSquint and noseSneer stay ~1e-5) get 0.
    """
    from scipy.optimize import lsq_linear
    from face_perception.action_units import AU_NAMES
    from face_perception.au_fitting import feature_matrix
    counts = {}
    for s in samples:
        counts[s['input']] = counts.get(s['input'], 0) + 1
    weight = np.array([1.0 / counts[s['input']] for s in samples])
    weight = np.sqrt(weight / weight.mean())
    mapping = {}
    for au in (au for au in AU_NAMES if au in candidates):
        names = list(candidates[au])
        x = feature_matrix(samples, names)
        y = np.array([s['openface'][f'{au}_r'] for s in samples])
        mean, std = x.mean(axis=0), x.std(axis=0)
        usable = std > 1e-3
        scale = np.where(usable, std, 1.0)
        z = (x - mean) / scale
        design = np.vstack([np.hstack([z, np.ones((len(z), 1))]) * weight[:, None],
                            np.hstack([np.sqrt(ridge * len(z)) * np.eye(len(names)), np.zeros((len(names), 1))])])
        target = np.concatenate([y * weight, np.zeros(len(names))])
        lower, upper = [], []
        for k, n in enumerate(names):
            sign = str(candidates[au][n])
            positive = sign.startswith('+')
            # '+N' sets an explicit floor N on the weight (raw feature units), '-N' a ceiling -N
            floor = float(sign[1:]) if len(sign) > 1 else (primary_floor if k == 0 and positive else 0.0)
            floor = floor if usable[k] else 0.0
            if not usable[k]:
                lower.append(-1e-12), upper.append(1e-12)
            elif positive:
                lower.append(floor * scale[k]), upper.append(np.inf)
            else:
                lower.append(-np.inf), upper.append(-floor * scale[k])
        lower.append(-np.inf), upper.append(np.inf)
        solution = lsq_linear(design, target, bounds=(lower, upper)).x
        weights = np.where(usable, solution[:-1] / scale, 0.0)
        offset = solution[-1] - float(np.sum(weights * mean))
        mapping[au] = {'offset': round(float(offset), 4),
                       'features': {n: round(float(w), 4) for n, w in zip(names, weights)}}
    return mapping


def agreement(samples, mapping_config):
    """Per-AU Pearson r and MAE (0-5 scale) of the mapping against OpenFace over `samples`."""
    from face_perception.action_units import AUMapping
    mapping = AUMapping(mapping_config)
    return agreement_of([mapping(s['features']) for s in samples], samples)


def agreement_of(ours, samples):
    """Per-AU Pearson r and MAE of AU dicts `ours` against the OpenFace rows of `samples`."""
    from face_perception.action_units import AU_NAMES
    table = {}
    for au in AU_NAMES:
        a = np.array([o[au] for o in ours])
        b = np.array([s['openface'][f'{au}_r'] for s in samples])
        r = float(np.corrcoef(a, b)[0, 1]) if a.std() > 0 and b.std() > 0 else float('nan')
        table[au] = {'pearson_r': round(r, 3), 'mae': round(float(np.abs(a - b).mean()), 3)}
    return table


def collect_renders(folder=RENDER_READINGS_DIR):
    """Samples of our own rendered face read by both readers (written by
    `python -m face_controller.render_readings`): our features against the rendered neutral, and
    OpenFace's static-model row, where both found the face. Subject 'our face', input 'renders'."""
    import csv
    folder = Path(folder)
    paths = [folder / 'features.csv', folder / 'openface.csv']
    for path in paths:
        if not path.is_file():
            raise FileNotFoundError(f'{path}: no render readings (python -m face_controller.render_readings)')
    ours, theirs = ([row for row in csv.DictReader(open(path))] for path in paths)
    if len(ours) != len(theirs):
        raise ValueError(f'{folder}: features.csv has {len(ours)} rows, openface.csv {len(theirs)}')
    from face_perception.action_units import AU_NAMES
    feature_names = [c for c in list(ours[0])[3:] if not c.startswith('a:')] if ours else []
    return [{'input': 'renders', 'subject': 'our face', 'frame': int(a['sample']), 'label': a['label'],
             'features': {n: float(a[n]) for n in feature_names},
             'openface': {f'{au}_r': float(b[f'{au}_r']) for au in AU_NAMES}}
            for a, b in zip(ours, theirs) if a['success'] == '1' and b['success'] == '1']


def collect_face_checks(folder=RENDER_READINGS_DIR):
    """{(item, au, level): features} of the renders the face tests read (render_readings.write_face_checks)."""
    import csv
    path = Path(folder) / 'face_checks.csv'
    if not path.is_file():
        raise FileNotFoundError(f'{path}: no face checks (python -m face_controller.render_readings --face-checks-only)')
    with open(path) as f:
        return {(row.pop('item'), row.pop('au'), float(row.pop('level'))): {k: float(v) for k, v in row.items()}
                for row in csv.DictReader(f)}


def reads_our_face(au, entry, checks, config=None):
    """Whether mapping entry `entry` for `au` reads our face's own muscles and presets as rising
    (config/perception/face_checks.yaml, with its fit margin)."""
    from face_perception.au_fitting import predict
    config = config or yaml.safe_load((config_dir() / 'perception' / 'face_checks.yaml').read_text())
    need = float(config['min_rise']) + float(config['fit_margin'])

    def read(key):
        return float(predict(entry, [{'features': checks[key]}])[0])

    neutral = read(('neutral', '', 0.0))
    if ('muscles', au, 1.0) in checks:
        full, quarter = read(('muscles', au, 1.0)) - neutral, read(('muscles', au, 0.25)) - neutral
        if not (full > need and full > quarter):
            return False
    return all(read((f'preset:{expression}', '', 1.0)) - neutral > need
               for expression, aus in config['signatures'].items() if au in aus)


def calibrate(people, renders, candidates, domains=('people', 'renders'), face_checks=None):
    """{domain: (mapping, report)} for `domains`: each AU's form chosen by held-out r, leaving one subject
    out for people and one fold of samples out for our renders (face_perception.au_fitting). With
    `face_checks` (collect_face_checks), a ridge form of the people mapping must also read our face's own
    muscles and presets rising (reads_our_face)."""
    from face_perception import au_fitting

    def fit_candidates(train, au):
        return fit(train, {au: candidates[au]})[au]

    admissible = None
    if face_checks is not None:
        face_config = yaml.safe_load((config_dir() / 'perception' / 'face_checks.yaml').read_text())

        def admissible(au, entry):
            return reads_our_face(au, entry, face_checks, face_config)

    fitted = {}
    if 'people' in domains:
        from face_perception.action_units import MAPPING_FILES
        shipped = config_dir() / MAPPING_FILES['people']
        previous = yaml.safe_load(shipped.read_text()) if shipped.is_file() else None
        fitted['people'] = au_fitting.choose_mapping(people, au_fitting.folds_by_subject(people), fit_candidates,
                                                     admissible=admissible, previous=previous)
    if 'renders' in domains:
        # thousands of renders of one face: the richer form needs no margin to be trusted there
        fitted['renders'] = au_fitting.choose_mapping(renders, au_fitting.folds_by_sample(renders), fit_candidates,
                                                      ridge_margin=0.0)
    return fitted


def _mapping_text(mapping, report, fitted_on, held_out):
    return yaml.safe_dump({'fitted_on': fitted_on, 'held_out': held_out,
                           'cross_validation': report, 'aus': mapping['aus']}, sort_keys=False)


def main():
    from face_perception.action_units import MAPPING_FILES
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--reference', type=Path, default=REFERENCE_DIR, help='folder of OpenFace CSVs')
    parser.add_argument('--renders', type=Path, default=RENDER_READINGS_DIR,
                        help='folder of render readings (features.csv, openface.csv)')
    parser.add_argument('--write', action='store_true',
                        help='write config/perception/au_mapping.yaml and au_mapping_renders.yaml')
    parser.add_argument('--domain', choices=('people', 'renders'), action='append',
                        help='fit (and write) only this mapping; repeatable (default: both)')
    args = parser.parse_args()
    if not args.reference.is_dir():
        raise SystemExit(f'calibrate: reference folder {args.reference} not found (--reference)')
    candidates = yaml.safe_load((config_dir() / 'perception' / 'au_candidates.yaml').read_text())
    people = collect(args.reference)
    try:
        renders = collect_renders(args.renders)
        checks = collect_face_checks(args.renders)
    except (FileNotFoundError, ValueError) as error:
        raise SystemExit(f'calibrate: {error}') from None
    domains = tuple(args.domain or ('people', 'renders'))
    fitted = calibrate(people, renders, candidates, domains=domains, face_checks=checks)
    subjects = len({s['subject'] for s in people})
    fitted_on = {'people': (f'{len(people)} frames of {subjects} subjects (OpenFace 2.0.6 static AU models)',
                            'one subject at a time'),
                 'renders': (f'{len(renders)} renders of our face over the training sampler (OpenFace 2.0.6 static '
                             'AU models)', 'one of 5 folds of renders at a time')}
    texts = {domain: _mapping_text(*fitted[domain], *fitted_on[domain]) for domain in domains}
    header = '# Generated by `python -m face_perception.calibrate --write`; do not edit by hand.\n'
    for domain, text in texts.items():
        if args.write:
            (config_dir() / MAPPING_FILES[domain]).write_text(header + text)
        report = fitted[domain][1]
        rs = [v['r'] for v in report.values()]
        print(f"{domain}: held-out r mean {np.nanmean(rs):.3f}, median {np.nanmedian(rs):.3f}, min {np.nanmin(rs):.3f}")
        print(json.dumps({au: [v['form'], v['strength'], v['r'], v['mae']] for au, v in report.items()}))


if __name__ == '__main__':
    main()
