"""Does the face solver settle?  For each muscle pair alone at full activation, each expression preset
and the AU04 / AU09 muscles at 0.75:

- drift: how far the solver state (epidermis) still moves from iteration 200 to 300 of a still's settle;
- jitter: at constant activation in video mode (FaceModel.step, 4 iterations a frame), after 100 frames,
  the largest landmark move from one frame to the next (median over 50 frames) and the landmarks'
  spread over those frames.

Both should be ~0 at an equilibrium.  Prints JSON (cm)."""
import argparse
import json
import os

os.environ.setdefault('NUMBA_NUM_THREADS', '1')
import numpy as np


def vectors():
    from face_sim.expressions import BASIC_EXPRESSIONS, expression_activation
    from face_sim.muscles import activation_from_dict, load_muscle_config, pair_names
    au_muscles = load_muscle_config()['au_muscles']
    out = [(pair, activation_from_dict({pair: 1.0})) for pair in pair_names()]
    out += [(name, expression_activation(name, 1.0)) for name in BASIC_EXPRESSIONS]
    out += [(f'{au}@0.75', activation_from_dict({m: 0.75 for m in au_muscles[au]})) for au in ('AU04', 'AU09')]
    return out


def drift(model, activation):
    a = model._check(activation)
    model.reset()
    model._set_skull(a)
    n = model.n_surface
    for _ in range(10):              # as FaceModel.settle iterates: in rounds of 20
        model._iterate(a, 20)
    before = model.x[:n].copy()
    for _ in range(5):
        model._iterate(a, 20)
    return float(np.abs(model.x[:n] - before).max())


def jitter(model, activation, warmup=100, frames=50):
    model.reset()
    for _ in range(warmup):
        model.step(activation)
    seen = []
    for _ in range(frames):
        model.step(activation)
        seen.append(model.landmarks().copy())
    seen = np.array(seen)
    moves = np.linalg.norm(np.diff(seen, axis=0), axis=2).max(axis=1)
    spread = np.linalg.norm(seen - seen.mean(axis=0), axis=2).max()
    return float(np.median(moves)), float(spread)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--skip-jitter', action='store_true', help='only the settle drift (faster)')
    args = parser.parse_args()
    from face_sim.tissue import FaceModel
    model = FaceModel()
    rows = []
    for name, a in vectors():
        row = {'vector': name, 'drift_200_to_300_cm': round(drift(model, a), 4)}
        if not args.skip_jitter:
            move, spread = jitter(model, a)
            row['frame_to_frame_landmark_move_cm_median'] = round(move, 4)
            row['landmark_spread_cm'] = round(spread, 4)
        rows.append(row)
    drifts = [r['drift_200_to_300_cm'] for r in rows]
    summary = {'vectors': len(rows), 'drift_sum_cm': round(sum(drifts), 3), 'drift_max_cm': max(drifts),
               'vectors_drifting_over_0.05_cm': sum(d > 0.05 for d in drifts)}
    if not args.skip_jitter:
        moves = [r['frame_to_frame_landmark_move_cm_median'] for r in rows]
        summary.update({'jitter_median_cm': round(float(np.median(moves)), 4), 'jitter_max_cm': max(moves),
                        'vectors_jittering_over_0.05_cm': sum(m > 0.05 for m in moves)})
    print(json.dumps({'summary': summary, 'rows': rows}))


if __name__ == '__main__':
    main()
