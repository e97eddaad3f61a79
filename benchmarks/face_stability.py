"""How often does the face fold, over random activation vectors?  Each actuator is on with
probability 0.3 at a level drawn from U[0, 1] (as in tests/test_face_sim.py's randomized test).

- video mode: `--steps` frames of FaceModel.step (2 iterations a frame), a new random vector every
  frame, each frame checked (`--check-every N`: every Nth);
- stills: `--settles` random vectors, each settled from rest; and each settled again until a round of 20
  iterations moves no node more than `--converge-cm` (at most `--converge-cap` iterations): how many it took.

With `--sampler`, the draws are the training distribution instead (face_controller's ExpressionSampler:
the six basic expressions in turn, blends of two and random symmetric pairs).  For each: the share of checked faces with an inverted element (FaceModel.inverted_elements: a flipped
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
    height = np.einsum('ij,ij->i', model.shown[2 * n:] - model.skull, model.skull_normal_now)
    return (model.inverted_elements(), float(np.abs(model.x - model.carried_rest()).max()),
            float(max(0.0, -height.min())))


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
    parser.add_argument('--steps', type=int, default=1500, help='video-mode frames')
    parser.add_argument('--check-every', type=int, default=1, help='check every Nth video-mode frame')
    parser.add_argument('--settles', type=int, default=100, help='random vectors settled from rest')
    parser.add_argument('--seed', type=int, default=1)
    parser.add_argument('--sampler', action='store_true', help='draw from the training distribution')
    parser.add_argument('--converge-cm', type=float, default=0.01,
                        help='stills are also settled until a round of 20 iterations moves no node more than this '
                             '(default .01 cm = 0.1 mm); their iterations are reported')
    parser.add_argument('--converge-cap', type=int, default=2000, help='iteration cap of that settle')
    args = parser.parse_args()
    from face_sim.muscles import ACTUATOR_NAMES, MUSCLE_NAMES
    from face_sim.tissue import FaceModel
    model = FaceModel()
    rng = np.random.default_rng(args.seed)
    if args.sampler:
        from face_controller.expressions import EXPRESSIONS, ExpressionSampler
        sampler = ExpressionSampler(ACTUATOR_NAMES, MUSCLE_NAMES)
        draw = lambda k: sampler.sample(rng, EXPRESSIONS[k % len(EXPRESSIONS)])[0]
    else:
        draw = lambda k: random_activation(rng, len(ACTUATOR_NAMES))
    steps = []
    model.reset()
    for k in range(args.steps):
        model.step(draw(k), iterations=2)
        if k % args.check_every == 0:
            steps.append((k, *measure(model)))
    settles, iterations = [], []
    for k in range(args.settles):
        activation = draw(k)
        model.reset()
        model.settle(activation)
        settles.append((k, *measure(model)))
        model.reset()
        model.settle(activation, max_iterations=args.converge_cap, tolerance=args.converge_cm)
        iterations.append(model.settle_iterations_used)
    iterations = np.array(iterations)
    convergence = {'tolerance_cm': args.converge_cm, 'cap': args.converge_cap,
                   'iterations_median': float(np.median(iterations)), 'iterations_p90': float(np.percentile(iterations, 90)),
                   'iterations_max': int(iterations.max()), 'stills_at_cap': int((iterations >= args.converge_cap).sum())}
    print(json.dumps({'seed': args.seed, 'draws': 'ExpressionSampler' if args.sampler else 'random',
                      'video_mode': summarize(steps), 'stills': dict(summarize(settles), convergence=convergence)}))


if __name__ == '__main__':
    main()
