"""Perception benchmark: AU extraction ms/frame at 640x480 (VIDEO mode, one thread) and agreement
with OpenFace 2.x on the reference inputs (per-AU Pearson r and MAE, 0-5 scale).

Agreement is reported twice: with the shipped mapping (fitted on these same inputs, so in-sample)
and leave-one-input-out (refit without each input, scored on it), the honest figure.
Usage: python benchmarks/perception.py [--json] [--frames N]
"""
import argparse
import json
import os
import time

os.environ.setdefault('GLOG_minloglevel', '2')

import cv2  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402


def speed(frames):
    from face_perception.extractor import AUExtractor
    from face_perception.frame_sources import open_source
    from neuroface.assets import asset_path
    source = [cv2.resize(f.rgb, (640, 480)) for _, f in zip(range(frames), open_source(str(asset_path('WolfgangLanger_Pexels.mp4'))))]
    times = []
    with AUExtractor(running_mode='video') as extractor:
        for index, rgb in enumerate(source):
            start = time.perf_counter()
            extractor.extract(rgb, timestamp_ms=index * 33.3)
            times.append((time.perf_counter() - start) * 1000.0)
    times = np.array(times[5:])  # first frames include graph warm-up
    return {'frames': len(times), 'ms_per_frame_median': round(float(np.median(times)), 2),
            'ms_per_frame_p90': round(float(np.percentile(times, 90)), 2)}


def agreement_tables():
    from face_perception import calibrate
    from face_perception.action_units import AUMapping
    from neuroface.paths import config_dir
    samples = calibrate.collect(calibrate.REFERENCE_DIR)
    shipped = yaml.safe_load((config_dir() / 'perception' / 'au_mapping.yaml').read_text())
    candidates = yaml.safe_load((config_dir() / 'perception' / 'au_candidates.yaml').read_text())
    in_sample = calibrate.agreement(samples, shipped)
    predictions = [None] * len(samples)
    for held_out in sorted({s['input'] for s in samples}):
        train = [s for s in samples if s['input'] != held_out]
        mapping = AUMapping({'aus': calibrate.fit(train, candidates)})
        for i, s in enumerate(samples):
            if s['input'] == held_out:
                predictions[i] = mapping(s['features'])
    return len(samples), in_sample, calibrate.agreement_of(predictions, samples)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--json', action='store_true', help='print one JSON object (default: also a table)')
    parser.add_argument('--frames', type=int, default=200)
    args = parser.parse_args()
    cv2.setNumThreads(1)
    result = {'extraction_640x480_video_mode': speed(args.frames)}
    frames, in_sample, cross = agreement_tables()
    result['openface_agreement'] = {'frames': frames, 'inputs': '8 stills + 2 videos (py-feat, scikit-image)',
                                    'in_sample': in_sample, 'leave_one_input_out': cross}
    for name, table in (('in_sample', in_sample), ('leave_one_input_out', cross)):
        rs = [v['pearson_r'] for v in table.values() if not np.isnan(v['pearson_r'])]
        result['openface_agreement'][f'{name}_mean_r'] = round(float(np.mean(rs)), 3)
        result['openface_agreement'][f'{name}_mean_mae'] = round(float(np.mean([v['mae'] for v in table.values()])), 3)
    if not args.json:
        print(f"{'AU':5s} {'r (in)':>7s} {'MAE (in)':>8s} {'r (LOO)':>8s} {'MAE (LOO)':>9s}")
        for au in in_sample:
            print(f"{au:5s} {in_sample[au]['pearson_r']:7.3f} {in_sample[au]['mae']:8.3f} "
                  f"{cross[au]['pearson_r']:8.3f} {cross[au]['mae']:9.3f}")
    print(json.dumps(result))


if __name__ == '__main__':
    main()
