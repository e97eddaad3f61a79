"""Transfer the expressions and head pose of an image, folder, video or rosbag onto the
biomechanical face: writes a side-by-side video/grid (source | transferred), the source and
transferred AUs as OpenFace CSVs, the activations CSV and an evaluation summary.

With --aus, the source's AUs and head pose come from an OpenFace CSV of the same input (OpenFace 2.x
FeatureExtraction's own, or ours) instead of our extractor's reading, as in the thesis; the renders
are still read back by our extractor."""


def add_arguments(parser):
    parser.add_argument('input', help='image, image folder, video file, or bag:DIR (a rosbag2 of images)')
    parser.add_argument('-o', '--output', required=True, help='output folder')
    parser.add_argument('--weights', default=None, help='expression network weights (default: shipped model)')
    parser.add_argument('--size', type=int, default=256, help='render size in pixels')
    parser.add_argument('--max-frames', type=int, default=None, help='stop after this many frames')
    parser.add_argument('--no-neck', action='store_true', help='keep the head still (skip the neck simulation)')
    parser.add_argument('--neutral', default=None, metavar='IMAGE',
                        help="a neutral photo of the source's subject, against which its chin (AU17) is read "
                             "(default: a video's own least raised chin so far; none for stills)")
    parser.add_argument('--aus', default=None, metavar='FILE.csv',
                        help="drive the network with the AUs and head pose (pose_Rx/Ry/Rz) of this OpenFace CSV of "
                             "the input, one row per frame, instead of our extractor's reading of the source")
    parser.add_argument('--reader', default=None, metavar='openface:PATH',
                        help='also read both halves with OpenFace 2.x FeatureExtraction at PATH (built outside the '
                             'project with ../shared/tools/build-openface.sh): the source and avatar.mp4 of a video '
                             'in video mode, stills and bag frames as stills; per-AU r and MSE in summary.json under '
                             'independent_reader')


def is_bag(spec):
    from pathlib import Path
    path = Path(spec[4:] if spec.startswith('bag:') else spec)
    return spec.startswith('bag:') or (path.is_dir() and (path / 'metadata.yaml').is_file())


def open_frames(spec, max_frames=None):
    """(frames, fps, still) of any supported input; `frames()` opens the input anew each call and
    yields RGB frames, so the input is read twice (AUs first, normalized over the whole input, then
    the transfer) and never held in memory whole."""
    from itertools import islice
    from pathlib import Path
    from face_perception.frame_sources import is_still_input, open_source
    limit = max_frames or None
    path = Path(spec[4:] if spec.startswith('bag:') else spec)
    if is_bag(spec):
        from face_perception.bags import read_frames
        stamps = [f.stamp_ns for f in islice(read_frames(str(path)), limit)]
        span = (stamps[-1] - stamps[0]) / 1e9 if len(stamps) >= 2 else 0.0
        fps = (len(stamps) - 1) / span if span > 0 else 30.0
        return (lambda: (f.rgb for f in islice(read_frames(str(path)), limit))), fps, False
    source = open_source(spec)  # raises a clear error for a missing or unreadable input
    return (lambda: (f.rgb for f in islice(open_source(spec), limit))), source.fps, is_still_input(spec)


def frame_count(spec, max_frames=None):
    """Frames the input will give (None where its container does not say: a bag, a camera)."""
    from face_perception.frame_sources import open_source
    if is_bag(spec):
        return None
    source = open_source(spec)
    total = getattr(source, 'frame_count', None) or len(getattr(source, 'paths', [])) or None
    return min(total, max_frames) if total and max_frames else total


def source_results_from_csv(csv_path, spec, fps, still, max_frames=None):
    """FaceResults of the source from an OpenFace CSV, checked against every frame of the input (a
    video's timestamps against its frame rate; a bag's rate is estimated, so its timestamps are not)."""
    from face_perception.openface_csv import read_openface_track
    every_frame, _, _ = open_frames(spec)
    count = sum(1 for _ in every_frame())
    track = read_openface_track(csv_path, frame_count=count, fps=None if still or is_bag(spec) else fps, media=spec)
    return track.results[:max_frames or None]


def run(args):
    import json
    import sys
    import time
    from face_perception.extractor import AUExtractor, neutral_from_image
    from neuroface_system.transfer import SideBySideWriter, Transfer, write_outputs
    seconds = {}
    started = time.perf_counter()
    if args.aus and args.neutral:
        raise ValueError('--neutral is for our extractor reading the source; with --aus the source AUs come from the CSV')
    neutral = neutral_from_image(args.neutral, '--neutral')
    from face_controller.evaluation import parse_reader
    reader = parse_reader(args.reader)   # a missing or broken binary is refused before any work
    frames, fps, still = open_frames(args.input, args.max_frames)
    progress = sys.stderr.isatty()   # bars on a terminal only: logs and pipes get the summary alone
    if args.aus:
        source_results = source_results_from_csv(args.aus, args.input, fps, still, args.max_frames)
    else:
        from tqdm import tqdm
        with AUExtractor(running_mode='image' if still else 'video', neutral=neutral) as extractor:
            source_results = [extractor.extract(f, timestamp_ms=i * 1000.0 / fps)
                              for i, f in enumerate(tqdm(frames(), total=frame_count(args.input, args.max_frames),
                                                         desc='source AUs', unit='frame', disable=not progress))]
    if not source_results:
        raise ValueError(f'{args.input}: no frames')
    seconds['read_and_source_aus'] = time.perf_counter() - started
    started = time.perf_counter()
    from face_controller.network import ExpressionNetwork, default_weights_path
    network = ExpressionNetwork.load(args.weights or default_weights_path())
    transfer = Transfer(network, size=args.size, use_neck=not args.no_neck)
    seconds['set_up'] = time.perf_counter() - started
    started = time.perf_counter()
    side_by_side = SideBySideWriter(args.output, fps, still)
    result = transfer.run(frames(), source_results, fps, still=still, progress=progress,
                          on_pair=side_by_side.add)
    side_by_side.close()
    seconds['read_simulate_render_read_back'] = time.perf_counter() - started
    started = time.perf_counter()
    summary = write_outputs(args.output, result, transfer.network.actuator_names, still, side_by_side.path,
                            side_by_side.avatar_path, source_aus_from=args.aus or 'neuroface extractor')
    seconds['write'] = time.perf_counter() - started
    if reader is not None:
        from pathlib import Path
        from neuroface_system.transfer import read_both_halves
        started = time.perf_counter()
        video = None if still or is_bag(args.input) else args.input
        summary['independent_reader'] = read_both_halves(reader.binary, frames, video, side_by_side.avatar_path,
                                                         side_by_side.renders if still else None)
        (Path(args.output) / 'summary.json').write_text(json.dumps(summary, indent=1))
        seconds['independent_reader'] = time.perf_counter() - started
    summary['seconds'] = {stage: round(value, 2) for stage, value in seconds.items()}
    print(json.dumps({k: v for k, v in summary.items() if not isinstance(v, dict) or k == 'seconds'}))
