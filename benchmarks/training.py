"""Training benchmark: wall time of `neuroface generate` for N (AUs, activations) pairs and of
`neuroface train` on that set, both in a temporary folder (nothing under out/ is touched).

The design card's figure is 6,000 pairs; the default N=300 gives a quick figure and the time for
6,000 is extrapolated linearly from it (and said to be). Usage:
    python benchmarks/training.py [--json] [--count N] [--workers W] [--epochs E]
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

FULL_COUNT = 6000


def timed(command):
    start = time.perf_counter()
    completed = subprocess.run(command, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if completed.returncode != 0:
        raise RuntimeError(f'{" ".join(command)} exited {completed.returncode}:\n{completed.stderr[-3000:]}')
    return seconds, completed.stdout


def train_summary(stdout):
    """The figures `neuroface train` prints as its last line (JSON), without the temporary paths."""
    try:
        summary = json.loads(stdout.strip().splitlines()[-1])
    except (IndexError, ValueError):
        return {}
    return {k: v for k, v in summary.items() if k not in ('weights', 'plot')}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--json', action='store_true', help='print one JSON object only')
    parser.add_argument('--count', type=int, default=300, help=f'pairs to generate (default 300; {FULL_COUNT} = full)')
    parser.add_argument('--workers', type=int, default=None, help='generate processes (default: every core)')
    parser.add_argument('--epochs', type=int, default=None, help='override config/face_controller/network.yaml')
    parser.add_argument('--keep', default=None, help='keep the data set and weights in this folder')
    args = parser.parse_args()

    neuroface = str(Path(sys.executable).parent / 'neuroface')
    folder = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix='neuroface-bench-training-'))
    try:
        dataset = folder / 'dataset'
        generate = [neuroface, 'generate', str(dataset), '--count', str(args.count)]
        if args.workers:
            generate += ['--workers', str(args.workers)]
        try:
            generate_s, _ = timed(generate)
        except RuntimeError as error:
            print(json.dumps({'generate': {'pairs': args.count, 'error': str(error)[-1500:]}}))
            return 1
        weights = folder / 'network' / 'expression_network.npz'
        train = [neuroface, 'train', str(dataset), '-o', str(weights)]
        if args.epochs:
            train += ['--epochs', str(args.epochs)]
        try:
            train_s, train_log = timed(train)
        except RuntimeError as error:
            print(json.dumps({'generate': {'pairs': args.count, 'wall_s': round(generate_s, 1)},
                              'train': {'error': str(error)[-1500:]}}))
            return 1
        result = {
            'cpu_cores': os.cpu_count(),
            'workers': args.workers or os.cpu_count(),
            'generate': {'pairs': args.count, 'wall_s': round(generate_s, 1),
                         'pairs_per_s': round(args.count / generate_s, 2)},
            'train': {'pairs': args.count, 'epochs': args.epochs or 'config/face_controller/network.yaml',
                      'wall_s': round(train_s, 1), **train_summary(train_log)},
        }
        if args.count != FULL_COUNT:
            result[f'generate_{FULL_COUNT}_pairs_wall_s_extrapolated'] = round(generate_s * FULL_COUNT / args.count, 0)
            result['note'] = (f'generate time for {FULL_COUNT} pairs is extrapolated linearly from {args.count} '
                              f'(measured); training time was measured on {args.count} pairs only and grows with '
                              'the set size, so it is not extrapolated')
        print(json.dumps(result) if args.json else json.dumps(result, indent=2))
    finally:
        if not args.keep:
            shutil.rmtree(folder, ignore_errors=True)


if __name__ == '__main__':
    sys.exit(main())
