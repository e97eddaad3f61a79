"""How often does the face fold, over random activation vectors?  Each actuator is on with
probability 0.3 at a level drawn from U[0, 1] (as in tests/test_face_sim.py's randomized test).

- video mode: `--steps` frames of FaceModel.step (2 iterations a frame), a new random vector every
  frame, checked every 10th frame;
- stills: `--settles` random vectors, each settled from rest.

For each: the share of checked faces with an inverted element (FaceModel.inverted_elements: a flipped
epidermis triangle or an inside-out prism), the largest count, the largest displacement from the
jaw-carried rest shape (cm) and how far the fascia of the surface shown sinks below the skull (cm).
The failing draws are listed by index, to be replayed with the same --seed.  Prints JSON."""
import argparse
import json
import os

os.environ.setdefault('NUMBA_NUM_THREADS', '1')
import numpy as np


def random_activation(rng, size):
    return rng.uniform(0, 1, size) * (rng.uniform(size=size) < 0.3)


def measure(model):
    """(inverted elements, displacement from the carried rest shape, fascia depth below the skull)."""
    n = model.n_surface
    carried = model.rest + np.tile(model.skull - model.rest_skull, (3, 1))
    height = np.einsum('ij,ij->i', model.shown[2 * n:] - model.skull, model.skull_normal_now)
    return model.inverted_elements(), float(np.abs(model.x - carried).max()), float(max(0.0, -height.min()))


def summarize(checks):
    counts = [c[1] for c in checks]
    return {'checked': len(checks), 'with_inverted_elements': sum(c > 0 for c in counts),
            'share_with_inverted_elements': round(sum(c > 0 for c in counts) / max(len(checks), 1), 4),
            'most_inverted_elements': max(counts, default=0),
            'max_displacement_cm': round(max((c[2] for c in checks), default=0.0), 3),
            'max_fascia_below_skull_cm': round(max((c[3] for c in checks), default=0.0), 3),
            'failing_draws': [c[0] for c in checks if c[1] > 0]}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--steps', type=int, default=1500, help='video-mode frames (checked every 10th)')
    parser.add_argument('--settles', type=int, default=100, help='random vectors settled from rest')
    parser.add_argument('--seed', type=int, default=1)
    args = parser.parse_args()
    from face_sim.muscles import ACTUATOR_NAMES
    from face_sim.tissue import FaceModel
    model = FaceModel()
    rng = np.random.default_rng(args.seed)
    steps = []
    model.reset()
    for k in range(args.steps):
        model.step(random_activation(rng, len(ACTUATOR_NAMES)), iterations=2)
        if k % 10 == 0:
            steps.append((k, *measure(model)))
    settles = []
    for k in range(args.settles):
        model.reset()
        model.settle(random_activation(rng, len(ACTUATOR_NAMES)))
        settles.append((k, *measure(model)))
    print(json.dumps({'seed': args.seed, 'video_mode': summarize(steps), 'stills': summarize(settles)}))


if __name__ == '__main__':
    main()
