"""Generate (AUs, activations) training pairs from the face model itself: sample activations of the
six basic expressions, simulate, render, and read the AUs back with our own extractor. Resumable. The
chunks are made on Ray: an embedded local Ray (every core) or an existing cluster (--address)."""


def add_arguments(parser):
    parser.add_argument('output', nargs='?', default='out/dataset', help='data set folder (default: out/dataset)')
    parser.add_argument('--count', type=int, default=6000, help='number of samples (default 6000)')
    parser.add_argument('--network-count', type=int, default=0,
                        help='this many more samples drawn from a network: its activations for random AU inputs '
                             '(denser muscle mixes, as a transfer makes them; default 0)')
    parser.add_argument('--network', default=None, metavar='WEIGHTS',
                        help='the network of --network-count (default: the shipped one)')
    parser.add_argument('--seed', type=int, default=0)
    parser.add_argument('--workers', type=int, default=None,
                        help="worker processes (default: every core, or with --address every CPU of the cluster)")
    parser.add_argument('--address', default=None, metavar='HOST:PORT|auto',
                        help="an existing Ray cluster to generate on ('auto': the one started on this machine with "
                             "`ray start`); default: an embedded local Ray bound to 127.0.0.1")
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
    if args.network_count < 0:
        raise ValueError(f'--network-count must be >= 0, got {args.network_count}')
    if args.workers is not None and args.workers < 1:
        raise ValueError(f'--workers must be >= 1, got {args.workers}')
    summary = generate(args.output, args.count, args.seed, args.workers, size, size,
                       progress=sys.stderr.isatty(), address=args.address,
                       network_count=args.network_count, network=args.network)
    print(json.dumps(summary))
