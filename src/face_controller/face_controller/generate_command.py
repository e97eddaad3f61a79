"""Generate (AUs, activations) training pairs from the face model itself: sample activations of the
six basic expressions, simulate, render, and read the AUs back with our own extractor. Resumable."""


def add_arguments(parser):
    parser.add_argument('output', nargs='?', default='out/dataset', help='data set folder (default: out/dataset)')
    parser.add_argument('--count', type=int, default=6000, help='number of samples (default 6000)')
    parser.add_argument('--seed', type=int, default=0)
    parser.add_argument('--workers', type=int, default=None, help='processes (default: every core)')
    parser.add_argument('--size', type=int, default=None,
                        help='render width = height in pixels (default: config/face_controller/generation.yaml)')


def run(args):
    import json
    import sys
    from face_controller.dataset import generate
    from neuroface.paths import load_config
    size = args.size or int(load_config('face_controller/generation.yaml')['render_size'])
    if args.count < 1:
        raise ValueError(f'--count must be >= 1, got {args.count}')
    summary = generate(args.output, args.count, args.seed, args.workers, size, size,
                       progress=sys.stderr.isatty())
    print(json.dumps(summary))
