"""Self-consistency of the face: renders go through the project's AU extractor (face_perception) and
(1) the face must be detected, (2) the muscles serving each AU must raise it over activation 0, 0.5, 1.
AUs are measured relative to a neutral render at the same pose.  Prints JSON, writes a Markdown table."""
import argparse
import json
import os

os.environ.setdefault('NUMBA_NUM_THREADS', '1')
import numpy as np


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--random', type=int, default=100, help='random activation vectors for the detection rate')
    parser.add_argument('--table', default='out/face/au_response.md')
    parser.add_argument('--size', type=int, default=256)
    args = parser.parse_args()
    from face_perception.extractor import AUExtractor
    from face_sim.muscles import ACTUATOR_NAMES, N_MUSCLES, activation_from_dict, load_muscle_config, neutral_activation
    from face_sim.renderer import FaceRenderer
    from face_sim.tissue import FaceModel
    model = FaceModel()
    renderer = FaceRenderer(args.size, args.size, model=model)
    extractor = AUExtractor(running_mode='image')

    def aus(a):
        model.reset()
        model.settle(a)
        r = extractor.extract(renderer.render())
        return r.success, r.aus

    ok, neutral = aus(neutral_activation())
    if not ok:
        raise SystemExit('neutral render not detected')
    rows = []
    for au, muscles in load_muscle_config()['au_muscles'].items():
        values = []
        for level in (0.0, 0.5, 1.0):
            found, result = aus(activation_from_dict({m: level for m in muscles}))
            values.append(round(float(result[au] - neutral[au]), 3) if found else None)
        monotonic = None not in values and values[0] <= values[1] <= values[2] and values[2] > values[0]
        rows.append({'au': au, 'muscles': muscles, 'a0': values[0], 'a05': values[1], 'a1': values[2], 'monotonic': monotonic})
    rng = np.random.default_rng(1)
    detected = 0
    for _ in range(args.random):
        a = neutral_activation()
        a[:N_MUSCLES] = rng.uniform(0, 1, N_MUSCLES) * (rng.uniform(size=N_MUSCLES) < 0.25)
        a[ACTUATOR_NAMES.index('jaw_rotation')] = rng.uniform(0, 1) * (rng.uniform() < 0.5)
        detected += aus(a)[0]
    result = {'detection_rate': detected / max(args.random, 1), 'random_vectors': args.random,
              'monotonic_aus': sum(r['monotonic'] for r in rows), 'aus': rows}
    os.makedirs(os.path.dirname(os.path.abspath(args.table)), exist_ok=True)
    with open(args.table, 'w') as f:
        f.write('| AU | muscle(s) | a=0 | a=0.5 | a=1 | monotonic |\n|---|---|---|---|---|---|\n')
        for r in rows:
            f.write(f"| {r['au']} | {', '.join(r['muscles'])} | {r['a0']} | {r['a05']} | {r['a1']} | {r['monotonic']} |\n")
    print(json.dumps(result))


if __name__ == '__main__':
    main()
