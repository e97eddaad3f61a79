"""Our own face read by two readers: renders over the training sampler's distribution, each read by our
extractor (its raw features, against the rendered neutral, as `neuroface generate` reads them) and by
OpenFace 2.x (static AU models, each render a still). The pairs calibrate our extractor to read our
renders the way a real-face reader does (face_perception.calibrate, which reads them back with
`collect_renders`), and measure how far the two agree.

OpenFace is a measuring instrument built outside the project (../shared/tools/build-openface.sh); only
its numbers are kept: `features.csv` (sample, label, our features; a sample's activations are drawn again
from the sampler with `rng([seed, sample])`) and `openface.csv` (its rows).
`face_checks.csv` holds our features of the renders the face tests read (neutral, presets, each AU's
muscles), so that the people mapping's fit can keep reading our face's muscles (calibrate).

    python -m face_controller.render_readings --openface PATH/FeatureExtraction --count 600 -o DIR
"""
import argparse
import csv
import json
import tempfile
from pathlib import Path

import numpy as np

FEATURES_FILE, OPENFACE_FILE, META_FILE = 'features.csv', 'openface.csv', 'metadata.json'
FACE_CHECKS_FILE = 'face_checks.csv'


def render_samples(count, seed, size, settle_iterations, folder, progress=True):
    """Render `count` sampler draws into `folder` as PNGs; returns one dict per sample
    (index, label, our features or None where our extractor found no face)."""
    import cv2
    from tqdm import tqdm
    from face_controller.expressions import ExpressionSampler
    from face_controller.face_pipeline import FacePipeline
    pipeline = FacePipeline(size, size)
    sampler = ExpressionSampler(pipeline.actuator_names, pipeline.muscle_names)
    block = max(1, count // 60)
    drawn = [sampler.sample(np.random.default_rng([seed, i]), sampler.label_of(i, block)) for i in range(count)]
    rows = [None] * count
    pipeline.model.reset()
    for i in tqdm(sorted(range(count), key=lambda k: drawn[k][0].sum()), desc='render', disable=not progress):
        activation, _, label = drawn[i]
        image = pipeline.render(activation, settle_iterations=settle_iterations)
        cv2.imwrite(str(Path(folder) / f'{i:05d}.png'), cv2.cvtColor(image, cv2.COLOR_RGB2BGR))
        result = pipeline.extractor.extract(image)
        rows[i] = {'index': i, 'label': label, 'features': dict(result.features) if result.success else None}
    pipeline.close()
    return rows


def write_face_checks(out, size=256):
    """Our features of the renders the face tests read (config/perception/face_checks.yaml): the neutral,
    each preset at 1 and each AU's own muscles at .25 and 1, as the mean over pixel-shifted copies."""
    from face_controller.face_pipeline import FacePipeline
    from face_sim.expressions import BASIC_EXPRESSIONS, expression_activation
    from face_sim.muscles import activation_from_dict, load_muscle_config, neutral_activation
    items = [('neutral', '', 0.0, neutral_activation())]
    items += [(f'preset:{e}', '', 1.0, expression_activation(e, 1.0)) for e in BASIC_EXPRESSIONS]
    for au, muscles in load_muscle_config()['au_muscles'].items():
        items += [('muscles', au, level, activation_from_dict({m: level for m in muscles})) for level in (0.25, 1.0)]
    pipeline = FacePipeline(size, size)
    rows = []
    for item, au, level, activation in items:
        pipeline.model.reset()
        found = [r.features for r in pipeline.extractor.extract_shifted(pipeline.render(activation))]
        if not found:
            raise RuntimeError(f'face check render {item} {au} {level}: no face detected')
        rows.append((item, au, level, {n: float(np.mean([f[n] for f in found])) for n in found[0]}))
    pipeline.close()
    names = sorted(rows[0][3])
    with open(Path(out) / FACE_CHECKS_FILE, 'w', newline='') as f:
        writer = csv.writer(f)
        writer.writerow(['item', 'au', 'level', *names])
        for item, au, level, features in rows:
            writer.writerow([item, au, level, *(f'{features[n]:.6f}' for n in names)])


def make(out, openface, count=600, seed=1000, size=256, settle_iterations=None, progress=True):
    """Render, read with both readers and write `features.csv`, `openface.csv`, `metadata.json` in `out`."""
    from face_perception.openface_reader import check_binary, read_images_with_openface
    from neuroface.paths import load_config
    binary = check_binary(openface)
    if settle_iterations is None:
        settle_iterations = int(load_config('face_controller/generation.yaml')['settle_iterations'])
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix='neuroface_renders_') as folder:
        rows = render_samples(count, seed, size, settle_iterations, folder, progress)
        images = [Path(folder) / f'{i:05d}.png' for i in range(count)]
        openface_rows = read_images_with_openface(binary, images, timeout_s=60 + 2 * count)
    names = sorted(next(r['features'] for r in rows if r['features'] is not None))
    with open(out / FEATURES_FILE, 'w', newline='') as f:
        writer = csv.writer(f)
        writer.writerow(['sample', 'label', 'success', *names])   # activations: re-drawn from seed and sample
        for r in rows:
            ok = r['features'] is not None
            writer.writerow([r['index'], r['label'], int(ok),
                             *((f"{r['features'][n]:.6f}" for n in names) if ok else [''] * len(names))])
    columns = ['sample', 'success', 'confidence', 'pose_Rx', 'pose_Ry', 'pose_Rz'] + \
        [k for k in openface_rows[0] if k.startswith('AU') and k.endswith('_r')]
    with open(out / OPENFACE_FILE, 'w', newline='') as f:
        writer = csv.writer(f)
        writer.writerow(columns)
        for i, row in enumerate(openface_rows):
            writer.writerow([i, int(bool(row['success']))] + [row.get(c, '') for c in columns[2:]])
    (out / META_FILE).write_text(json.dumps({
        'count': count, 'seed': seed, 'size': size, 'settle_iterations': settle_iterations,
        'reader': 'OpenFace 2.x FeatureExtraction, static AU models, CLNF, each render a still',
        'ours_detected': sum(r['features'] is not None for r in rows),
        'openface_detected': sum(bool(r['success']) for r in openface_rows)}, indent=1))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--openface', help='path of OpenFace 2.x FeatureExtraction (needed unless --face-checks-only)')
    parser.add_argument('-o', '--out', required=True, type=Path, help='folder for features.csv / openface.csv')
    parser.add_argument('--count', type=int, default=600)
    parser.add_argument('--seed', type=int, default=1000, help='sampler seed (the data set uses 0)')
    parser.add_argument('--size', type=int, default=256, help='render size, px (the data set uses 256)')
    parser.add_argument('--face-checks-only', action='store_true',
                        help=f'only (re)write {FACE_CHECKS_FILE}, the renders the face tests read')
    args = parser.parse_args()
    if args.face_checks_only:
        args.out.mkdir(parents=True, exist_ok=True)
        write_face_checks(args.out, args.size)
        return
    if not args.openface:
        parser.error('--openface PATH is needed (or --face-checks-only)')
    if args.count < 1:
        parser.error(f'--count must be >= 1, got {args.count}')
    try:
        out = make(args.out, args.openface, args.count, args.seed, args.size)
    except ValueError as error:
        raise SystemExit(f'render_readings: {error}') from None
    write_face_checks(out, args.size)
    print(json.loads((out / META_FILE).read_text()))


if __name__ == '__main__':
    main()
