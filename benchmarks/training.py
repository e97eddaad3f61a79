"""Training benchmark: wall time of `neuroface generate` for N (AUs, activations) pairs and of
`neuroface train` on that set, both in a temporary folder (nothing under out/ is touched).

The design card's figure is 6,000 pairs; the default N=300 gives a quick figure and the time for
6,000 is extrapolated linearly from it (and said to be). Generation runs once per worker count of
--workers (default 1 and 2, on the embedded Ray), each into a fresh folder, and their pairs/s ratio is
reported; with --address it runs on that Ray cluster instead. Training uses the last data set. Usage:
    python benchmarks/training.py [--json] [--count N] [--workers W [W ...]] [--address HOST:PORT] [--epochs E]
                                  [--settle-iterations CAP [CAP ...]]
Each run also reports the tissue iterations per sample (the data set records them); --settle-iterations
times other caps (200: samples settled to the tissue tolerance) against generation.yaml's.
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


def iteration_figures(dataset):
    """Tissue iterations per sample of a generated data set, and how many samples stopped early."""
    import numpy as np
    from face_controller.dataset import load
    iterations = load(dataset)['iterations']
    return {'settle_iterations_median': float(np.median(iterations)),
            'settle_iterations_p90': float(np.percentile(iterations, 90)),
            'settle_iterations_max': int(iterations.max())}


def capped_run(neuroface, folder, cap, count, address):
    """Generate `count` pairs with 2 workers and at most `cap` tissue iterations per sample, from a copy of
    config/ with that cap (NEUROFACE_CONFIG); pairs/s, iterations, and the mean |AU| change against the
    generation.yaml data set of the same samples (2 workers)."""
    import numpy as np
    import yaml
    from face_controller.dataset import load
    from neuroface.paths import config_dir
    config = folder / f'config_cap_{cap}'
    shutil.copytree(config_dir(), config)
    generation = config / 'face_controller' / 'generation.yaml'
    settings = yaml.safe_load(generation.read_text())
    settings['settle_iterations'] = cap
    generation.write_text(yaml.safe_dump(settings))
    dataset = folder / f'dataset_cap_{cap}'
    command = [neuroface, 'generate', str(dataset), '--count', str(count), '--workers', '2']
    if address:
        command += ['--address', address]
    start = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True, env={**os.environ, 'NEUROFACE_CONFIG': str(config)})
    seconds = time.perf_counter() - start
    if done.returncode != 0:
        return {'settle_iterations_cap': cap, 'error': done.stderr[-1500:]}
    figures = {'settle_iterations_cap': cap, 'pairs': count, 'wall_s': round(seconds, 1),
               'pairs_per_s': round(count / seconds, 2), **iteration_figures(dataset)}
    reference = folder / 'dataset_2_workers'
    if reference.is_dir():
        ours, theirs = load(dataset)['aus'], load(reference)['aus']
        figures['mean_abs_au_change_vs_default'] = round(float(np.abs(ours - theirs).mean()), 4)
    return figures


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--json', action='store_true', help='print one JSON object only')
    parser.add_argument('--count', type=int, default=300, help=f'pairs to generate (default 300; {FULL_COUNT} = full)')
    parser.add_argument('--workers', type=int, nargs='+', default=[1, 2],
                        help='generate worker counts to time, one run each (default: 1 2)')
    parser.add_argument('--address', default=None, help='generate on this Ray cluster (HOST:PORT or auto)')
    parser.add_argument('--epochs', type=int, default=None, help='override config/face_controller/network.yaml')
    parser.add_argument('--keep', default=None, help='keep the data set and weights in this folder')
    parser.add_argument('--settle-iterations', type=int, nargs='+', default=None,
                        help="also time these per-sample iteration caps with 2 workers (e.g. 200: settled to "
                             "the tissue tolerance), against generation.yaml's, one run each")
    args = parser.parse_args()

    neuroface = str(Path(sys.executable).parent / 'neuroface')
    folder = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix='neuroface-bench-training-'))
    try:
        runs = []
        for workers in args.workers:
            dataset = folder / f'dataset_{workers}_workers'
            generate = [neuroface, 'generate', str(dataset), '--count', str(args.count), '--workers', str(workers)]
            if args.address:
                generate += ['--address', args.address]
            try:
                seconds, _ = timed(generate)
            except RuntimeError as error:
                print(json.dumps({'generate': {'pairs': args.count, 'workers': workers, 'error': str(error)[-1500:]}}))
                return 1
            runs.append({'workers': workers, 'pairs': args.count, 'wall_s': round(seconds, 1),
                         'pairs_per_s': round(args.count / seconds, 2)})
        for run in runs:
            run.update(iteration_figures(folder / f"dataset_{run['workers']}_workers"))
        generate_s = runs[-1]['wall_s']
        caps = []
        for cap in args.settle_iterations or []:
            caps.append(capped_run(neuroface, folder, cap, args.count, args.address))
        weights = folder / 'network' / 'expression_network.npz'
        train = [neuroface, 'train', str(dataset), '-o', str(weights)]
        if args.epochs:
            train += ['--epochs', str(args.epochs)]
        try:
            train_s, train_log = timed(train)
        except RuntimeError as error:
            print(json.dumps({'generate': runs, 'train': {'error': str(error)[-1500:]}}))
            return 1
        result = {
            'cpu_cores': os.cpu_count(),
            'engine': f'ray cluster {args.address}' if args.address else 'embedded local ray',
            'generate': runs,
            'generate_speedup_last_to_first': round(runs[-1]['pairs_per_s'] / runs[0]['pairs_per_s'], 2),
            'settle_caps': caps,
            'train': {'pairs': args.count, 'epochs': args.epochs or 'config/face_controller/network.yaml',
                      'wall_s': round(train_s, 1), **train_summary(train_log)},
        }
        if args.count != FULL_COUNT:
            result[f'generate_{FULL_COUNT}_pairs_wall_s_extrapolated'] = round(generate_s * FULL_COUNT / args.count, 0)
            result['note'] = (f'generate time for {FULL_COUNT} pairs is extrapolated linearly from {args.count} '
                              f'(measured, the last worker count, start-up included); training time was measured on {args.count} pairs only and grows with '
                              'the set size, so it is not extrapolated')
        print(json.dumps(result) if args.json else json.dumps(result, indent=2))
    finally:
        if not args.keep:
            shutil.rmtree(folder, ignore_errors=True)


if __name__ == '__main__':
    sys.exit(main())
