"""Train the FACS -> muscle network on a generated data set; writes the weights (.npz, with the
per-AU normalization range) and a convergence plot (PNG)."""


def add_arguments(parser):
    parser.add_argument('dataset', nargs='?', default='out/dataset', help='data set folder from `neuroface generate`')
    parser.add_argument('-o', '--output', default='out/network/expression_network.npz')
    parser.add_argument('--plot', default=None, help='convergence plot PNG (default: next to the weights)')
    parser.add_argument('--epochs', type=int, default=None, help='override config/face_controller/network.yaml')
    parser.add_argument('--seed', type=int, default=None)
    parser.add_argument('--reproduction-weight', type=float, default=None,
                        help='weight of the AU-reproduction loss through the forward model (0: activations only)')


def run(args):
    import json
    import sys
    from pathlib import Path
    from face_controller.dataset import load
    from face_controller.training import plot_convergence, train
    from neuroface.paths import load_config
    data = load(args.dataset)
    meta = json.loads((Path(args.dataset) / 'metadata.json').read_text())
    config = load_config('face_controller/network.yaml')
    if args.epochs is not None:
        config['epochs'] = args.epochs
    if args.seed is not None:
        config['seed'] = args.seed
    if args.reproduction_weight is not None:
        config['reproduction_weight'] = args.reproduction_weight
    network, history = train(data, meta['actuator_names'], meta['au_names'], config, progress=sys.stderr.isatty())
    network.metadata['dataset'] = {'path': str(args.dataset), 'samples': int(len(data['index'])),
                                   'not_detected': int((~data['success']).sum()),
                                   'folded': int((data['inverted'] > 0).sum()), 'seed': meta['seed']}
    network.save(args.output)
    plot = Path(args.plot or Path(args.output).with_suffix('.png'))
    plot.parent.mkdir(parents=True, exist_ok=True)
    plot_convergence(history, plot)
    print(json.dumps({'weights': str(args.output), 'plot': str(plot),
                      **{k: network.metadata[k] for k in ('train_samples', 'validation_samples', 'final_train_mse',
                                                           'final_validation_mse', 'final_validation_reproduction_mse',
                                                           'train_seconds')}}))
