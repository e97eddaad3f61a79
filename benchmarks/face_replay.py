"""The face alone against an independent reader: a transfer's `activations.csv` drawn again on today's face
(the portrait camera, the head turned as the transfer's neck turned it), read by OpenFace 2.x in video mode
beside the transfer's source video, per-AU r between the two. The network is left out, so a change to the
face (run under NEUROFACE_CONFIG=DIR) or to the activations (--gain, --scale) is measured on the same
muscle commands.

    python benchmarks/face_replay.py OUT/activations.csv .cache/assets/WolfgangLanger_Pexels.mp4 \\
        --openface ~/openface/build/bin/FeatureExtraction [--scale levator_labii=0.5] [--gain 1.3] [--json]

Prints per-AU r, their median and mean, and writes the replayed avatar to --out (avatar.mp4)."""
import argparse
import csv
import json
import os
from pathlib import Path

os.environ.setdefault('NUMBA_NUM_THREADS', '1')
import numpy as np


def read_activations(path):
    """(activations N x 55 in ACTUATOR_NAMES order, the neck's head angles N x 3 in degrees) of a transfer."""
    from face_sim.muscles import ACTUATOR_NAMES
    with open(path) as handle:
        rows = list(csv.reader(handle))
    header = rows[0]
    missing = [n for n in (*ACTUATOR_NAMES, 'head_yaw', 'head_pitch', 'head_roll') if n not in header]
    if missing:
        raise SystemExit(f'{path}: not a transfer activations.csv (no column {missing[0]})')
    values = np.array([[float(v) for v in row] for row in rows[1:]])
    return (values[:, [header.index(n) for n in ACTUATOR_NAMES]],
            values[:, [header.index(n) for n in ('head_yaw', 'head_pitch', 'head_roll')]])


def changed(activations, gain=1.0, scales=()):
    """Activations moved `gain` times as far from neutral, then each muscle whose name starts with a
    `scales` prefix multiplied by its factor; clipped to [0, 1]."""
    from face_sim.muscles import ACTUATOR_NAMES, neutral_activation
    neutral = neutral_activation()
    out = neutral + (activations - neutral) * gain
    for prefix, factor in scales:
        columns = [j for j, name in enumerate(ACTUATOR_NAMES) if name.startswith(prefix)]
        if not columns:
            raise SystemExit(f'--scale {prefix}: no actuator starts with it')
        out[:, columns] *= factor
    return np.clip(out, 0.0, 1.0)


def replay(activations, head_deg, path, fps, face_model='full'):
    """Each frame stepped as a video frame (the tissue solve, or the live graph's reduced face), or settled
    (`settled`: up to 60 iterations warm-started from the frame before, as the reduced face's fit samples
    were), and drawn through the portrait camera into the mp4 `path`."""
    import cv2
    from face_sim.renderer import FaceRenderer
    from face_sim.tissue import FaceModel
    from neck_controller.head_target import face_rotation_from_neck
    from neck_controller.posture import euler_to_matrix
    model = FaceModel()
    if face_model == 'reduced':
        from face_sim.reduced_face import ReducedFace
        model = ReducedFace(model)
    renderer = FaceRenderer(256, 256, model=model)
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*'mp4v'), fps, (256, 256))
    for activation, angles in zip(activations, head_deg):
        if face_model == 'settled':
            model.settle(activation, max_iterations=60)
        else:
            model.step(activation)
        renderer.render(head_rotation=face_rotation_from_neck(euler_to_matrix(np.deg2rad(angles))))
        writer.write(np.ascontiguousarray(renderer.portrait()[:, :, ::-1]))
    writer.release()


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('activations', type=Path, help="a transfer's activations.csv")
    parser.add_argument('source', type=Path, help='the video that transfer read')
    parser.add_argument('--openface', required=True, help='path of OpenFace 2.x FeatureExtraction')
    parser.add_argument('--gain', type=float, default=1.0, help='move every activation this many times as far from neutral')
    parser.add_argument('--scale', action='append', default=[], metavar='PREFIX=FACTOR',
                        help='multiply the actuators whose names start with PREFIX (repeatable)')
    parser.add_argument('--face-model', choices=('full', 'reduced', 'settled'), default='full',
                        help="the tissue solve's video step (default), each frame settled, or the live graph's "
                             "reduced face (face_sim.reduced_face)")
    parser.add_argument('--out', type=Path, default=Path('out/face_replay'))
    parser.add_argument('--json', action='store_true')
    args = parser.parse_args()
    import cv2
    from neuroface_system.transfer import read_both_halves
    scales = []
    for text in args.scale:
        prefix, _, factor = text.partition('=')
        try:
            scales.append((prefix, float(factor)))
        except ValueError:
            raise SystemExit(f'--scale {text}: expected PREFIX=FACTOR, e.g. levator_labii=0.5') from None
    activations, head_deg = read_activations(args.activations)
    capture = cv2.VideoCapture(str(args.source))
    fps = capture.get(cv2.CAP_PROP_FPS) or 25.0
    capture.release()
    args.out.mkdir(parents=True, exist_ok=True)
    avatar = args.out / 'avatar.mp4'
    replay(changed(activations, args.gain, scales), head_deg, avatar, fps, args.face_model)
    result = {'activations': str(args.activations), 'source': str(args.source), 'face_model': args.face_model,
              'gain': args.gain,
              'scale': dict(scales), 'avatar': str(avatar),
              **read_both_halves(args.openface, None, args.source, avatar)}   # as `neuroface transfer --reader`
    r = result.get('au_correlation', {})
    values = [v for v in r.values() if v is not None]
    result['mean_au_correlation'] = round(float(np.mean(values)), 3) if values else None
    if args.json:
        print(json.dumps(result, indent=1))
    else:
        print(f"median r {result.get('median_au_correlation')}, mean {result['mean_au_correlation']} "
              f"over {result['faces_on_both_sides']} frames")
        print(' '.join(f'{au}:{v}' for au, v in r.items()))


if __name__ == '__main__':
    main()
