"""Generate equilibrium data by simulating the neck model and train the voluntary controller's
network (`neuroface neck-train`); writes weights (.npz) reproducible from --seed, and a loss plot.
--controller picks which network: posture_map's feedforward network or the thesis's state network."""
import argparse  # noqa: F401  (parser type)


def add_arguments(parser):
    parser.add_argument('--controller', choices=('posture_map', 'state_network'), default=None,
                        help="which controller's network to train (default: config voluntary.controller)")
    parser.add_argument('--output', default=None,
                        help='weights file (default: the shipped neck_controller/data/voluntary_mlp.npz, or '
                             'voluntary_state_mlp.npz for the state network)')
    parser.add_argument('--samples-cache', default=None, metavar='FILE.npz',
                        help='state network: load the generated samples from FILE if it exists, else write them there')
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

    full = load_config('neck/controller.yaml')
    controller = args.controller or full['voluntary'].get('controller', 'posture_map')
    if controller == 'state_network':
        return run_state_network(args, full)
    cfg = full['training']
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


def _bar(label):
    import sys

    def show(i, n, loss=None):
        if i == n or i % max(1, n // 50) == 0:
            extra = f' loss {loss:.2e}' if loss is not None else ''
            sys.stderr.write(f'\r{label} {i}/{n} [{"#" * (30 * i // n):<30}]{extra}')
            if i == n:
                sys.stderr.write('\n')
    return show


def run_state_network(args, full):
    import json
    import time
    from pathlib import Path

    import numpy as np

    from neuroface.paths import repo_root
    from .train import fit_state_network, generate_state_samples
    from .voluntary import DATA_DIR

    base = full['training']
    cfg = base['state_network']
    seed = cfg['seed'] if args.seed is None else args.seed
    samples = cfg['samples'] if args.samples is None else args.samples
    epochs = cfg['epochs'] if args.epochs is None else args.epochs
    period = 1.0 / float(full['voluntary']['rate_hz'])
    output = Path(args.output) if args.output else DATA_DIR / full['voluntary']['state_network']
    started = time.time()
    cache = Path(args.samples_cache) if args.samples_cache else None
    if cache is not None and cache.is_file():
        with np.load(cache, allow_pickle=False) as z:
            inputs, ff, change, rate, residuals, names = (z['inputs'], z['feedforward'], z['strain_change'],
                                                          z['strain_rate'], z['residuals'], list(z['names']))
    else:
        inputs, ff, change, rate, residuals, names = generate_state_samples(
            samples, seed, base['range_deg'], base['tone'], base['regularisation'], period, cfg['sampling'],
            progress=_bar('states'))
        if cache is not None:
            cache.parent.mkdir(parents=True, exist_ok=True)
            np.savez_compressed(cache, inputs=inputs, feedforward=ff, strain_change=change, strain_rate=rate,
                                residuals=residuals, names=np.array(names))
    generated = time.time() - started
    strain_output = cfg.get('strain_output', 'change')
    strain_target = change
    if strain_output == 'absolute':      # the set-point itself: the change plus the current posture's strains
        import mujoco
        from .model import build_neck
        neck = build_neck()
        scratch = mujoco.MjData(neck.model)
        strain_target = change + np.array([neck.muscles.strains_at(neck.model, scratch, x[:neck.model.nq])
                                           for x in inputs])
    weights, history, held_out = fit_state_network(inputs, ff, strain_target, rate, seed, cfg['hidden'], epochs,
                                                   cfg['learning_rate'], cfg['batch_size'], progress=_bar('training'),
                                                   strain_output=strain_output)
    weights['meta_seed'] = np.array(seed)
    weights['meta_samples'] = np.array(len(inputs))
    weights['meta_epochs'] = np.array(epochs)
    weights['meta_muscles'] = np.array(names)
    weights['meta_final_loss'] = np.array(history[-1])
    weights['meta_inputs'] = np.array(['qpos'] * 24 + ['qvel'] * 24 + ['change_now_yaw', 'change_now_pitch',
                                      'change_now_roll', 'change_ahead_yaw', 'change_ahead_pitch', 'change_ahead_roll'])
    output.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(output, **weights)
    plot = Path(args.plot) if args.plot else (repo_root() or Path('.')) / 'out' / 'neck' / 'state_network_loss.png'
    plot.parent.mkdir(parents=True, exist_ok=True)
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.semilogy(history)
    ax.set_xlabel('epoch')
    ax.set_ylabel('loss (activation MSE + standardised set-point MSE)')
    ax.set_title(f'voluntary state network (seed {seed}, {len(inputs)} states)')
    fig.tight_layout()
    fig.savefig(plot, dpi=100)
    plt.close(fig)
    print(json.dumps({'weights': str(output), 'loss_plot': str(plot), 'samples': int(len(inputs)),
                      'unreachable_residual_over_0.05_Nm': int((residuals > 0.05).sum()),
                      'final_loss': float(history[-1]), 'held_out': held_out,
                      'generate_s': round(generated, 1), 'total_s': round(time.time() - started, 1)}, indent=1))
    return 0
