"""Perception benchmark: AU extraction ms/frame at 640x480 (VIDEO mode, one thread; run it under
`taskset -c 0` for one core), and agreement with
OpenFace 2.x (per-AU Pearson r and MAE, 0-5 scale):

- people: leave one subject out. Each subject's frames are read by a mapping fitted without that
  subject, of the form (per AU) the shipped mapping chose (an AU that kept earlier weights, form
  'previous', is read with them as they are). The form was chosen on the same folds, so
  this figure carries that one choice's optimism (the candidates are 5 per AU); `--nested` also
  chooses the form inside each fold, without the held-out subject (slow).
  r is pooled over every held-out frame (the video subjects give 736 of the 808 frames); `within_subject`
  also gives each AU's r inside each subject of 5 frames or more, averaged over those subjects (it
  ignores how well the levels of different people agree), and `by_kind` the pooled r over stills and
  over video frames apart.
- our renders: the shipped renders mapping on a second set of renders it was not fitted on
  (data/openface/renders_test, another sampler seed), read by OpenFace and by ours.
Usage: python benchmarks/perception.py [--json] [--frames N] [--nested]
"""
import argparse
import json
import os
import time

os.environ.setdefault('GLOG_minloglevel', '2')
# one BLAS thread: the fits' small solves ran 15x slower with OpenBLAS's threads on a shared 2-core machine
for _name in ('OPENBLAS_NUM_THREADS', 'OMP_NUM_THREADS', 'MKL_NUM_THREADS'):
    os.environ.setdefault(_name, '1')

import cv2  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402


def speed(frames):
    from face_perception.extractor import AUExtractor
    from face_perception.frame_sources import open_source
    from neuroface.assets import asset_path
    source = [cv2.resize(f.rgb, (640, 480)) for _, f in zip(range(frames), open_source(str(asset_path('WolfgangLanger_Pexels.mp4'))))]
    times, cpu = [], []
    with AUExtractor(running_mode='video') as extractor:
        for index, rgb in enumerate(source):
            start, start_cpu = time.perf_counter(), time.process_time()
            extractor.extract(rgb, timestamp_ms=index * 33.3)
            times.append((time.perf_counter() - start) * 1000.0)
            cpu.append((time.process_time() - start_cpu) * 1000.0)
    times, cpu = np.array(times[5:]), np.array(cpu[5:])  # first frames include graph warm-up
    # wall clock, and this process's CPU time (all its threads): on a shared machine the wall clock also
    # counts the time other processes held the core
    return {'frames': len(times), 'ms_per_frame_median': round(float(np.median(times)), 2),
            'ms_per_frame_p90': round(float(np.percentile(times, 90)), 2),
            'cpu_ms_per_frame_median': round(float(np.median(cpu)), 2), 'load_average_1min': round(os.getloadavg()[0], 2)}


def table_of(predictions, samples):
    from face_perception.action_units import AU_NAMES
    from face_perception.au_fitting import pearson
    table = {}
    for au in AU_NAMES:
        ours = np.array([p[au] for p in predictions])
        theirs = np.array([s['openface'][f'{au}_r'] for s in samples])
        table[au] = {'r': round(pearson(ours, theirs), 3), 'mae': round(float(np.abs(ours - theirs).mean()), 3)}
    return table


def summary_of(table):
    rs = np.array([v['r'] for v in table.values()], float)
    return {'mean_r': round(float(np.nanmean(rs)), 3), 'median_r': round(float(np.nanmedian(rs)), 3),
            'min_r': round(float(np.nanmin(rs)), 3), 'aus_below_0.3': int(np.sum(~(rs >= 0.3))),
            'mean_mae': round(float(np.mean([v['mae'] for v in table.values()])), 3)}


def within_subject(predictions, samples, min_frames=5):
    """Per AU, the mean over subjects with >= `min_frames` frames of r inside that subject (subjects where
    either reader is constant are left out of that AU's mean), and how many subjects went into it."""
    from face_perception.action_units import AU_NAMES
    from face_perception.au_fitting import pearson
    subject = np.array([s.get('subject', s['input']) for s in samples])
    groups = [np.flatnonzero(subject == name) for name in sorted(set(subject))]
    groups = [g for g in groups if len(g) >= min_frames]
    table = {}
    for au in AU_NAMES:
        ours = np.array([p[au] for p in predictions])
        theirs = np.array([s['openface'][f'{au}_r'] for s in samples])
        rs = np.array([pearson(ours[g], theirs[g]) for g in groups])
        table[au] = {'r': round(float(np.nanmean(rs)), 3) if np.any(np.isfinite(rs)) else float('nan'),
                     'subjects': int(np.sum(np.isfinite(rs)))}
    return {'subjects': len(groups), 'min_frames': min_frames, 'per_au': table,
            'mean_r': round(float(np.nanmean([v['r'] for v in table.values()])), 3)}


def by_kind(predictions, samples):
    """Pooled per-AU r over the stills and over the video frames apart (an input of one frame is a still)."""
    counts = {}
    for s in samples:
        counts[s['input']] = counts.get(s['input'], 0) + 1
    out = {}
    for kind, keep in (('stills', lambda s: counts[s['input']] == 1), ('video_frames', lambda s: counts[s['input']] > 1)):
        index = [i for i, s in enumerate(samples) if keep(s)]
        table = table_of([predictions[i] for i in index], [samples[i] for i in index])
        out[kind] = {'frames': len(index), 'summary': summary_of(table),
                     'per_au_r': {au: v['r'] for au, v in table.items()}}
    return out


def people_agreement(nested):
    from face_perception import au_fitting, calibrate
    from face_perception.action_units import AU_NAMES, AUMapping
    from neuroface.paths import config_dir, load_config
    samples = calibrate.collect(calibrate.REFERENCE_DIR)
    candidates = yaml.safe_load((config_dir() / 'perception' / 'au_candidates.yaml').read_text())
    shipped = load_config('perception/au_mapping.yaml')
    folds = au_fitting.folds_by_subject(samples)
    predictions = [None] * len(samples)
    for fold in np.unique(folds):
        train = [s for s, f in zip(samples, folds) if f != fold]
        if nested:
            mapping = calibrate.calibrate(train, [], candidates, domains=('people',))['people'][0]
        else:
            mapping = {'aus': {}}
            for au in AU_NAMES:
                form = shipped['cross_validation'][au]
                if form['form'] == 'candidates':
                    mapping['aus'][au] = calibrate.fit(train, {au: candidates[au]})[au]
                elif form['form'] == 'ridge':
                    mapping['aus'][au] = au_fitting.fit_ridge(train, au, form['strength'])
                else:   # 'previous': weights kept from an earlier fit, not refitted (so not held out)
                    mapping['aus'][au] = shipped['aus'][au]
        reader = AUMapping(mapping)
        for i in np.flatnonzero(folds == fold):
            predictions[i] = reader(samples[i]['features'])
    subjects = sorted({s.get('subject', s['input']) for s in samples})
    return {'frames': len(samples), 'subjects': len(subjects), 'inputs': len({s['input'] for s in samples}),
            'held_out': 'one subject at a time' + (', form chosen inside each fold' if nested else ''),
            'per_au': table_of(predictions, samples), 'within_subject': within_subject(predictions, samples),
            'by_kind': by_kind(predictions, samples)}


def render_agreement():
    from face_perception import calibrate
    from face_perception.action_units import AUMapping
    samples = calibrate.collect_renders(calibrate.RENDER_READINGS_DIR.with_name('renders_test'))
    reader = AUMapping.for_domain('renders')
    return {'renders': len(samples), 'renders_mapping': table_of([reader(s['features']) for s in samples], samples)}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--json', action='store_true', help='print one JSON object (default: also tables)')
    parser.add_argument('--frames', type=int, default=200)
    parser.add_argument('--nested', action='store_true', help='choose each fold\'s forms inside it (slow)')
    args = parser.parse_args()
    cv2.setNumThreads(1)
    result = {'extraction_640x480_video_mode': speed(args.frames)}
    people = people_agreement(args.nested)
    people['summary'] = summary_of(people['per_au'])
    renders = render_agreement()
    renders['summary'] = summary_of(renders['renders_mapping'])
    result['openface_agreement'] = {'people_leave_one_subject_out': people, 'our_renders': renders}
    if not args.json:
        print(f"people: {people['frames']} frames, {people['subjects']} subjects, {people['held_out']}; "
              f"renders: {renders['renders']} held-out renders")
        print(f"{'AU':5s} {'r people':>9s} {'MAE':>6s} {'r renders':>10s} {'MAE':>6s}")
        for au, row in people['per_au'].items():
            theirs = renders['renders_mapping'][au]
            print(f"{au:5s} {row['r']:9.3f} {row['mae']:6.3f} {theirs['r']:10.3f} {theirs['mae']:6.3f}")
        print('people', people['summary'], '\nrenders', renders['summary'])
        within = people['within_subject']
        print(f"people, r inside each of {within['subjects']} subjects (>= {within['min_frames']} frames), "
              f"mean over AUs {within['mean_r']}:", {au: v['r'] for au, v in within['per_au'].items()})
        for kind, row in people['by_kind'].items():
            print(f"people, {kind} only ({row['frames']} frames):", row['summary'])
    print(json.dumps(result))


if __name__ == '__main__':
    main()
