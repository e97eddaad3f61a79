"""How two readers see the face: OpenFace 2.x (static AU models, CLNF landmarks; an independent reader
built outside the project) and our extractor, on renders of the neutral face, the six presets at full
intensity and each AU's first muscle pair alone at activation 1 (the jaw for AU26).

    python benchmarks/face_reader.py --openface ~/openface/build/bin/FeatureExtraction [--json]

Prints a JSON object (AU rise over the neutral render per item and reader, the issue's pass counts, and
per AU the correlation between the two readers over the items); writes the renders, a Markdown table
and a labelled contact sheet of the renders into --out."""
import argparse
import json
import os
from pathlib import Path

os.environ.setdefault('NUMBA_NUM_THREADS', '1')
import numpy as np

SIGNATURES = {'joy': ['AU06', 'AU12'], 'sadness': ['AU01', 'AU04', 'AU15'],
              'anger': ['AU04', 'AU05', 'AU07', 'AU23'], 'disgust': ['AU09', 'AU10'],
              'surprise': ['AU01', 'AU02', 'AU05', 'AU26'], 'fear': ['AU01', 'AU02', 'AU04', 'AU05', 'AU20', 'AU26']}
RISE = 1.0               # a signature / single-muscle AU must rise this much over neutral (0-5 scale)
JOY_AU12_RISE = 2.0
NEUTRAL_MAX = 0.6        # the neutral render must read every AU at most this


def items():
    """(label, activation vector, the AUs it should raise) in render order."""
    from face_sim.expressions import BASIC_EXPRESSIONS, expression_activation
    from face_sim.muscles import activation_from_dict, load_muscle_config, neutral_activation
    out = [('neutral', neutral_activation(), [])]
    out += [(name, expression_activation(name, 1.0), SIGNATURES[name]) for name in BASIC_EXPRESSIONS]
    for au, muscles in load_muscle_config()['au_muscles'].items():
        out.append((muscles[0], activation_from_dict({muscles[0]: 1.0}), [au]))
    return out


def contact_sheet(paths, labels, out_path, tile=256):
    from PIL import Image, ImageDraw
    cols = 6
    rows = -(-len(paths) // cols)
    sheet = Image.new('RGB', (cols * tile, rows * (tile + 18)), (255, 255, 255))
    draw = ImageDraw.Draw(sheet)
    for k, (path, label) in enumerate(zip(paths, labels)):
        x, y = (k % cols) * tile, (k // cols) * (tile + 18)
        sheet.paste(Image.open(path).convert('RGB').resize((tile, tile)), (x, y + 18))
        draw.text((x + 4, y + 3), label, fill=(0, 0, 0))
    sheet.save(out_path)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--openface', required=True, help='path of OpenFace FeatureExtraction')
    parser.add_argument('--size', type=int, default=512, help='square render size (default 512)')
    parser.add_argument('--out', default='out/face_reader', help='folder for renders, table and sheet')
    parser.add_argument('--head', choices=('config', 'on', 'off'), default='config',
                        help='draw the head, neck and shoulders (config/face/head.yaml enabled), force it on, or off')
    parser.add_argument('--face-model', choices=('full', 'reduced'), default='full',
                        help="the tissue solve (default) or the live graph's reduced face (face_sim.reduced_face)")
    parser.add_argument('--json', action='store_true', help='print only the JSON object')
    args = parser.parse_args()
    from face_controller.face_pipeline import rendered_neutral_features
    from face_perception.action_units import AU_NAMES
    from face_perception.extractor import AUExtractor
    from face_perception.openface_reader import check_binary, read_images_with_openface
    from face_sim.renderer import FaceRenderer
    from face_sim.tissue import FaceModel
    from PIL import Image
    check_binary(args.openface)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    model = FaceModel()
    if args.face_model == 'reduced':
        from face_sim.reduced_face import ReducedFace
        model = ReducedFace(model)
    from face_sim.head_scene import load_head_config
    head = load_head_config()
    if args.head != 'config':
        head = dict(head, enabled=args.head == 'on')
    renderer = FaceRenderer(args.size, args.size, model=model, head_config=head)
    extractor = AUExtractor(running_mode='image', neutral=rendered_neutral_features(model, renderer))
    listed = items()
    paths, ours = [], []
    for label, activation, _ in listed:
        model.reset()
        model.settle(activation)
        rgb = renderer.render()
        path = out / f'{len(paths):02d}_{label}.png'
        Image.fromarray(rgb).save(path)
        paths.append(path)
        found = extractor.extract_mean(rgb)
        ours.append(np.array([found[0][au] for au in AU_NAMES]) if found else np.full(len(AU_NAMES), np.nan))
    rows = read_images_with_openface(args.openface, paths)
    theirs = [np.array([row[f'{au}_r'] for au in AU_NAMES]) if row['success'] else np.full(len(AU_NAMES), np.nan)
              for row in rows]
    ours, theirs = np.array(ours), np.array(theirs)
    rise = {'openface': theirs - theirs[0], 'ours': ours - ours[0]}
    index = {au: k for k, au in enumerate(AU_NAMES)}
    result = {'size': args.size, 'head': bool(head.get('enabled', True)), 'renders': str(out), 'neutral': {
        reader: {au: round(float(v), 2) for au, v in zip(AU_NAMES, values[0])}
        for reader, values in (('openface', theirs), ('ours', ours))}}
    table = []
    for k, (label, _, targets) in enumerate(listed[1:], start=1):
        table.append({'item': label, 'targets': targets,
                      'openface': {au: round(float(rise['openface'][k, index[au]]), 2) for au in targets},
                      'ours': {au: round(float(rise['ours'][k, index[au]]), 2) for au in targets},
                      'openface_detected': bool(rows[k]['success'])})
    result['items'] = table
    presets = [t for t in table if t['item'] in SIGNATURES]
    singles = [t for t in table if t['item'] not in SIGNATURES]
    for reader in ('openface', 'ours'):
        signature = [v for t in presets for v in t[reader].values()]
        single = [v for t in singles for v in t[reader].values()]
        joy = next(t for t in presets if t['item'] == 'joy')[reader]['AU12']
        result[reader] = {
            'signature_aus_risen': f'{sum(v >= RISE for v in signature if np.isfinite(v))} of {len(signature)}',
            'joy_AU12_rise': joy,
            'single_pairs_risen': f'{sum(v >= RISE for v in single if np.isfinite(v))} of {len(single)}',
            'single_pair_median_rise': round(float(np.nanmedian(single)), 2),
            'neutral_max': round(float(np.nanmax((theirs if reader == 'openface' else ours)[0])), 2),
            'neutral_over_limit': [au for au, v in result['neutral'][reader].items() if v > NEUTRAL_MAX]}
    # per AU: how the two readers' rises agree over every rendered item (presets and single pairs)
    correlation = {}
    for au in AU_NAMES:
        a, b = rise['ours'][1:, index[au]], rise['openface'][1:, index[au]]
        ok = np.isfinite(a) & np.isfinite(b)
        spread = ok.sum() > 2 and a[ok].std() > 1e-9 and b[ok].std() > 1e-9
        correlation[au] = round(float(np.corrcoef(a[ok], b[ok])[0, 1]), 2) if spread else None
    result['reader_correlation'] = correlation
    with open(out / 'table.md', 'w') as f:
        f.write(f'Rise over the neutral render, {args.size}x{args.size}: OpenFace (static) / ours\n\n')
        f.write('| item | AU rise OpenFace / ours |\n|---|---|\n')
        for t in table:
            f.write(f"| {t['item']} | " + ', '.join(f"{au} {t['openface'][au]} / {t['ours'][au]}" for au in t['targets'])
                    + ' |\n')
        f.write('\n| neutral | ' + ', '.join(f"{au} {result['neutral']['openface'][au]}" for au in AU_NAMES) + ' |\n')
    contact_sheet(paths, [label for label, _, _ in listed], out / 'sheet.png')
    if not args.json:
        print((out / 'table.md').read_text())
    print(json.dumps(result))


if __name__ == '__main__':
    main()
