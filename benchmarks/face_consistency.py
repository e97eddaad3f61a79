"""Self-consistency of the face: renders go through the project's AU extractor (face_perception) and
(1) the face must be detected over the training distribution (face_controller's ExpressionSampler),
(2) the muscles serving each AU must raise it monotonically over activation 0..1, (3) each expression
preset must show its FACS signature.  AUs are measured relative to a neutral render at the same pose,
with that render as the extractor's neutral face (face_perception.neutral).
Prints JSON, writes Markdown tables."""
import argparse
import json
import os

os.environ.setdefault('NUMBA_NUM_THREADS', '1')
import numpy as np

LEVELS = (0.0, 0.25, 0.5, 0.75, 1.0)
# FACS signatures of the six basic expressions (issue 4)
SIGNATURES = {'joy': ['AU06', 'AU12'], 'surprise': ['AU01', 'AU02', 'AU05', 'AU26'],
              'anger': ['AU04', 'AU07', 'AU23'], 'sadness': ['AU01', 'AU04', 'AU15'],
              'disgust': ['AU09', 'AU10', 'AU15'], 'fear': ['AU01', 'AU02', 'AU04', 'AU05', 'AU20', 'AU26']}
CLEAR_RISE = 0.1     # an AU "clearly above neutral" (0-5 scale)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--samples', type=int, default=300, help='ExpressionSampler draws for the detection rate')
    parser.add_argument('--sample-iterations', type=int, default=60, help='solver iterations per random sample')
    parser.add_argument('--table', default='out/face/au_response.md')
    parser.add_argument('--size', type=int, default=256)
    parser.add_argument('--skip', nargs='*', default=[], choices=['aus', 'expressions', 'detection'])
    args = parser.parse_args()
    from face_controller.face_pipeline import rendered_neutral_features
    from face_perception.extractor import PIXEL_SHIFTS, AUExtractor
    from face_sim.expressions import BASIC_EXPRESSIONS, expression_activation
    from face_sim.muscles import ACTUATOR_NAMES, MUSCLE_NAMES, activation_from_dict, load_muscle_config, neutral_activation
    from face_sim.renderer import FaceRenderer
    from face_sim.tissue import FaceModel
    model = FaceModel()
    renderer = FaceRenderer(args.size, args.size, model=model)

    def render(a, iterations=None):
        model.reset()
        model.settle(a, max_iterations=iterations)
        return renderer.render()

    extractor = AUExtractor(running_mode='image', neutral=rendered_neutral_features(model, renderer))

    def mean_aus(a):
        """Mean and standard deviation over pixel-shifted copies (the detector's jitter, see extract_mean)."""
        found = extractor.extract_mean(render(a))
        return (True, *found) if found else (False, None, None)

    ok, neutral, _ = mean_aus(neutral_activation())
    if not ok:
        raise SystemExit('neutral render not detected')
    result = {'reading': f'mean over {len(PIXEL_SHIFTS)} renders shifted by up to 2 px, minus the same for neutral'}
    rows = []
    if 'aus' not in args.skip:
        for au, muscles in load_muscle_config()['au_muscles'].items():
            values, sds = [], []
            for level in LEVELS:
                found, r, sd = mean_aus(activation_from_dict({m: level for m in muscles}))
                values.append(round(float(r[au] - neutral[au]), 3) if found else None)
                sds.append(round(float(sd[au]), 3) if found else None)
            monotonic = None not in values and all(b >= a for a, b in zip(values, values[1:])) and values[-1] > values[0]
            # the largest fall from one level to the next, against the standard error of a mean of the shifts
            dip = max([0.0] + [a - b for a, b in zip(values, values[1:]) if None not in (a, b)])
            rows.append({'au': au, 'muscles': muscles, 'values': values, 'sd_over_shifts': sds,
                         'monotonic': monotonic, 'largest_dip': round(dip, 3),
                         'standard_error': round(max(s for s in sds if s is not None) / np.sqrt(len(PIXEL_SHIFTS)), 3)})
        result['monotonic_aus'] = sum(r['monotonic'] for r in rows)
        result['aus'] = rows
    expressions = []
    if 'expressions' not in args.skip:
        for name in BASIC_EXPRESSIONS:
            found, r, _ = mean_aus(expression_activation(name, 1.0))
            rise = {au: (round(float(r[au] - neutral[au]), 3) if found else None) for au in SIGNATURES[name]}
            shown = found and all(v > CLEAR_RISE for v in rise.values())
            expressions.append({'expression': name, 'detected': found, 'signature': rise, 'shown': bool(shown)})
        result['expressions'] = expressions
    if 'detection' not in args.skip:
        from face_controller.expressions import EXPRESSIONS, ExpressionSampler
        sampler = ExpressionSampler(ACTUATOR_NAMES, MUSCLE_NAMES)
        rng = np.random.default_rng(1)
        detected = 0
        for k in range(args.samples):
            a, _, _ = sampler.sample(rng, EXPRESSIONS[k % len(EXPRESSIONS)])
            detected += extractor.extract(render(a, args.sample_iterations)).success
        result['detection_rate'] = detected / max(args.samples, 1)
        result['samples'] = args.samples
    os.makedirs(os.path.dirname(os.path.abspath(args.table)), exist_ok=True)
    with open(args.table, 'w') as f:
        if rows:
            f.write(f"AU rise over neutral, {result['reading']}; largest dip between levels against the standard "
                    'error of such a mean.\n\n')
            f.write('| AU | muscle(s) | ' + ' | '.join(f'a={v}' for v in LEVELS) + ' | monotonic | largest dip | s.e. |\n')
            f.write('|---|---|' + '---|' * len(LEVELS) + '---|---|---|\n')
            for r in rows:
                f.write(f"| {r['au']} | {', '.join(r['muscles'])} | " + ' | '.join(str(v) for v in r['values'])
                        + f" | {r['monotonic']} | {r['largest_dip']} | {r['standard_error']} |\n")
        if expressions:
            f.write('\n| expression | signature AU rise over neutral | shown |\n|---|---|---|\n')
            for e in expressions:
                f.write(f"| {e['expression']} | " + ', '.join(f'{k} {v}' for k, v in e['signature'].items())
                        + f" | {e['shown']} |\n")
    print(json.dumps(result))


if __name__ == '__main__':
    main()
