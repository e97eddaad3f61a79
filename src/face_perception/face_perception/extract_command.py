"""Extract the 17 AUs and head pose of every frame of an image, image folder, video or webcam to an
OpenFace-style CSV (one row per frame; success=0 rows where no face was found)."""
import sys


def add_arguments(parser):
    parser.add_argument('input', help='image, folder of images, video file, or camera:N')
    parser.add_argument('-o', '--output', required=True, help='CSV file to write')
    parser.add_argument('--face', choices=('largest', 'central', 'first'), default='largest',
                        help='which face to report when there are several (default: largest)')
    parser.add_argument('--normalize', action='store_true',
                        help='also normalize each AU over the whole input (thesis 5.2.2)')
    parser.add_argument('--max-frames', type=int, default=None, help='stop after this many frames')
    parser.add_argument('--neutral', default=None, metavar='IMAGE',
                        help="a neutral photo of the same person, against which the chin (AU17) is read "
                             "(default: a video's own least raised chin so far; none for stills)")


def extract_rows(input_spec, face='largest', max_frames=None, progress=True, neutral_image=None):
    """(rows, results) for every frame of `input_spec`."""
    from tqdm import tqdm
    from face_perception.extractor import AUExtractor, neutral_from_image
    from face_perception.frame_sources import is_still_input, open_source
    from face_perception.openface_csv import result_row
    neutral = neutral_from_image(neutral_image, '--neutral')
    source = open_source(input_spec)
    total = getattr(source, 'frame_count', None) or len(getattr(source, 'paths', [])) or None
    mode = 'image' if is_still_input(input_spec) else 'video'
    rows, results = [], []
    with AUExtractor(running_mode=mode, face_selection=face, neutral=neutral) as extractor:
        for frame in tqdm(source, total=total, unit='frame', disable=not progress, desc='extract'):
            if max_frames is not None and frame.index >= max_frames:
                break
            result = extractor.extract(frame.rgb, timestamp_ms=frame.timestamp * 1000.0)
            results.append(result)
            rows.append(result_row(frame.index + 1, 0.0 if mode == 'image' else frame.timestamp, result))
    return rows, results


def run(args):
    import numpy as np
    from face_perception.action_units import AU_NAMES
    from face_perception.normalization import normalize_set
    from face_perception.openface_csv import write_openface_csv
    rows, results = extract_rows(args.input, args.face, args.max_frames, progress=sys.stderr.isatty(),
                                 neutral_image=args.neutral)
    if args.normalize:
        good = [i for i, r in enumerate(results) if r.success]
        if good:
            normalized = normalize_set(np.array([results[i].au_vector() for i in good]))
            for i, values in zip(good, normalized):
                for au, v in zip(AU_NAMES, values):
                    rows[i][f'{au}_r'] = f'{v:.2f}'
    write_openface_csv(args.output, rows)
    found = sum(r.success for r in results)
    print(f'{args.output}: {len(rows)} frames, face found in {found}')
    return 0 if rows else 1
