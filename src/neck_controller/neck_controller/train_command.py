"""Generate equilibrium data by simulating the neck model and train the voluntary controller's
network (`neuroface neck-train`); writes weights (.npz) reproducible from --seed, and a loss plot."""
import argparse  # noqa: F401  (parser type)


def add_arguments(parser):
    parser.add_argument('--output', default=None,
                        help='weights file (default: the shipped neck_controller/data/voluntary_mlp.npz)')
    parser.add_argument('--seed', type=int, default=None, help='random seed (default: config training.seed)')
    parser.add_argument('--samples', type=int, default=None, help='equilibrium samples (default: config)')
    parser.add_argument('--epochs', type=int, default=None, help='training epochs (default: config)')
    parser.add_argument('--plot', default=None, help='PNG of the training loss (default: out/neck/training_loss.png)')


def run(args):
    import sys
    import time
    from pathlib import Path

    import numpy as np

    from neuroface.paths import load_config, repo_root
    from .train import fit, generate
    from .voluntary import DATA_DIR

    cfg = load_config('neck/controller.yaml')['training']
    seed = cfg['seed'] if args.seed is None else args.seed
    samples = cfg['samples'] if args.samples is None else args.samples
    epochs = cfg['epochs'] if args.epochs is None else args.epochs
    output = Path(args.output) if args.output else DATA_DIR / 'voluntary_mlp.npz'
    started = time.time()

    def bar(label):
        def show(i, n, loss=None):
            if i == n or i % max(1, n // 50) == 0:
                extra = f' loss {loss:.2e}' if loss is not None else ''
                sys.stderr.write(f'\r{label} {i}/{n} [{"#" * (30 * i // n):<30}]{extra}')
                if i == n:
                    sys.stderr.write('\n')
        return show

    inputs, acts, strains, residuals, names = generate(samples, seed, cfg['range_deg'], cfg['tone'],
                                                        cfg['regularisation'], progress=bar('equilibria'))
    weights, history = fit(inputs, acts, seed, cfg['hidden'], epochs, cfg['learning_rate'], cfg['batch_size'],
                           progress=bar('training'))
    weights['meta_seed'] = np.array(seed)
    weights['meta_samples'] = np.array(samples)
    weights['meta_epochs'] = np.array(epochs)
    weights['meta_muscles'] = np.array(names)
    weights['meta_final_mse'] = np.array(history[-1])
    output.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(output, **weights)
    plot = Path(args.plot) if args.plot else (repo_root() or Path('.')) / 'out' / 'neck' / 'training_loss.png'
    plot.parent.mkdir(parents=True, exist_ok=True)
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.semilogy(history)
    ax.set_xlabel('epoch')
    ax.set_ylabel('activation MSE')
    ax.set_title(f'voluntary controller network (seed {seed}, {samples} equilibria)')
    fig.tight_layout()
    fig.savefig(plot, dpi=100)
    plt.close(fig)
    print(f'weights: {output}\nloss plot: {plot}\nsamples: {samples}, unreachable (residual > 0.05 N m): '
          f'{int((residuals > 0.05).sum())}, final MSE {history[-1]:.3e}, {time.time() - started:.0f} s')
    return 0
