"""Evaluate expression transfer (thesis Table 4.1) on images, folders or videos: per-AU and mean MSE
between source AUs and AUs re-extracted from the rendered transfer (intensities / 5), with and
without AU normalization and jaw, and the skill against a neutral face held still (1 - MSE / MSE of
the neutral face); writes a source | transfer image grid per input set."""


def add_arguments(parser):
    parser.add_argument('inputs', nargs='+', help='images, folders or videos; each is one input set')
    parser.add_argument('--weights', default=None, help='network weights (default: the shipped model)')
    parser.add_argument('--json', action='store_true', help='print the report as one JSON object')
    parser.add_argument('-o', '--output', default='out/evaluate', help='folder for the grids and report.json')
    parser.add_argument('--max-frames', type=int, default=60, help='frames per video, evenly spaced (default 60)')
    parser.add_argument('--reader', default='ours', metavar='ours|openface:PATH',
                        help="who reads the AUs that are scored, in the source and in the renders: 'ours' (our "
                             "extractor, default) or 'openface:PATH' (OpenFace 2.x FeatureExtraction at PATH, every "
                             'frame as a still with its static AU models); the transfer is driven as without it')
    parser.add_argument('--aus', action='append', default=None, metavar='FILE.csv',
                        help="the source's AUs from this OpenFace CSV (one row per frame) instead of our extractor; "
                             'give one --aus per input, in the order of the inputs')


def openface_sources(inputs, csv_paths):
    """{input: its OpenFace CSV's OpenFaceTrack}, every CSV checked against its input before any rendering."""
    from face_perception.frame_sources import is_still_input, open_source
    from face_perception.openface_csv import read_openface_track
    if len(csv_paths) != len(inputs):
        raise ValueError(f'--aus given {len(csv_paths)} times for {len(inputs)} inputs: give one OpenFace CSV per input, '
                         'in the order of the inputs')
    sources = {}
    for spec, csv_path in zip(inputs, csv_paths):
        source = open_source(spec)
        count = sum(1 for _ in open_source(spec))
        fps = None if is_still_input(spec) else source.fps
        sources[spec] = read_openface_track(csv_path, frame_count=count, fps=fps, media=spec)
    return sources


def run(args):
    import json
    import sys
    from pathlib import Path

    import cv2
    import numpy as np
    from tqdm import tqdm

    from face_controller.evaluation import evaluate_set, parse_reader, side_by_side
    from face_controller.face_pipeline import FacePipeline, label_mapping
    from face_controller.network import ExpressionNetwork, default_weights_path
    from face_perception.extract_command import extract_rows
    from face_perception.frame_sources import open_source

    from neuroface.paths import load_config
    settle_iterations = int(load_config('face_controller/generation.yaml')['settle_iterations'])
    reader = parse_reader(args.reader)   # a missing OpenFace binary is refused before any rendering
    network = ExpressionNetwork.load(args.weights or default_weights_path())
    pipeline = FacePipeline(256, 256, mapping=label_mapping(network))   # read back as its training data was
    out = Path(args.output)
    out.mkdir(parents=True, exist_ok=True)
    openface = openface_sources(args.inputs, args.aus) if args.aus else {}
    report = {}
    progress = sys.stderr.isatty()   # bars on a terminal only: logs and pipes get the report alone
    for spec in tqdm(args.inputs, desc='evaluate', unit='input', disable=not progress or len(args.inputs) < 2):
        frames = [f.rgb for f in open_source(spec)]
        results = openface[spec].results if spec in openface else extract_rows(spec, progress=progress)[1]
        keep = [i for i, r in enumerate(results) if r.success]
        if args.max_frames and len(keep) > args.max_frames:
            keep = [keep[int(i)] for i in np.linspace(0, len(keep) - 1, args.max_frames).round()]
        if not keep:
            report[spec] = {'error': 'no face found in any frame'}
            continue
        source_aus = np.array([results[i].au_vector() for i in keep])
        entry, activations = evaluate_set(source_aus, network, pipeline, settle_iterations=settle_iterations,
                                          reader=reader, source_images=[frames[i] for i in keep], progress=progress)
        entry['source_frames'], entry['frames_with_face'] = len(results), sum(r.success for r in results)
        entry['source_aus_from'] = str(openface[spec].path) if spec in openface else 'neuroface extractor'
        renders = [pipeline.render(a, settle_iterations=settle_iterations)
                   for a in tqdm(activations['normalized_with_jaw'], desc='render grid', unit='render',
                                 disable=not progress, leave=False)]
        grid = side_by_side([frames[i] for i in keep], renders)
        grid_path = out / f'{Path(spec).name}_grid.png'
        cv2.imwrite(str(grid_path), grid[:, :, ::-1])
        entry['grid'] = str(grid_path)
        report[spec] = entry
    means = [e['normalized_with_jaw']['mean_mse'] for e in report.values() if 'normalized_with_jaw' in e]
    skills = [e['normalized_with_jaw']['skill'] for e in report.values()
              if e.get('normalized_with_jaw', {}).get('skill') is not None]
    summary = {'reader': reader.name if reader else 'ours', 'inputs': report, 'overall_mean_mse_normalized_with_jaw':
               round(float(np.mean(means)), 4) if means else None,
               'overall_mean_skill_normalized_with_jaw': round(float(np.mean(skills)), 4) if skills else None}
    (out / 'report.json').write_text(json.dumps(summary, indent=1))
    if args.json:
        print(json.dumps(summary))
    else:
        for spec, entry in report.items():
            line = ', '.join(f"{k}={v['mean_mse']}" + (f" (skill {v['skill']})" if v.get('skill') is not None else '')
                             for k, v in entry.items() if isinstance(v, dict) and 'mean_mse' in v)
            print(f'{spec}: {line}', file=sys.stdout)
        print(f'report: {out / "report.json"}')
