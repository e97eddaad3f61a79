"""Train the FACS -> muscle network on a generated data set; writes the weights (.npz, with the
per-AU normalization range) and a convergence plot (PNG)."""


def add_arguments(parser):
    parser.add_argument('dataset', nargs='*', default=['out/dataset'],
                        help='data set folder(s) from `neuroface generate`; several are trained on together')
    parser.add_argument('-o', '--output', default='out/network/expression_network.npz')
    parser.add_argument('--plot', default=None, help='convergence plot PNG (default: next to the weights)')
    parser.add_argument('--epochs', type=int, default=None, help='override config/face_controller/network.yaml')
    parser.add_argument('--seed', type=int, default=None)
    parser.add_argument('--reproduction-weight', type=float, default=None,
                        help='weight of the AU-reproduction loss through the forward model (0: activations only)')
    parser.add_argument('--members', type=int, default=None,
                        help='train this many networks (seeds seed, seed + 1, ...) and ship their mean '
                             '(override config/face_controller/network.yaml ensemble_members)')
    parser.add_argument('--au-low', choices=('min', 'neutral'), default=None,
                        help="the AU reading the network's 0 stands for: the data set's minimum or its near-neutral "
                             'samples (override config/face_controller/network.yaml au_low)')
    parser.add_argument('--label-mapping', choices=('people', 'renders', 'mixed'), default=None,
                        help='label the samples again from their stored features with this AU mapping '
                             '(default: the labels they were generated with)')


def run(args):
    import json
    import sys
    from pathlib import Path
    from face_controller.dataset import concatenated, load, relabel
    from face_controller.network import ExpressionNetwork
    from face_controller.training import plot_convergence, train
    from face_perception.action_units import AUMapping
    from neuroface.paths import load_config
    parts, metas, labels = [], [], set()
    for folder in args.dataset:
        part = load(folder)
        meta = json.loads((Path(folder) / 'metadata.json').read_text())
        label = meta.get('label_mapping')   # None: an older data set, labelled with the config of its day
        if args.label_mapping is not None:
            try:
                part = relabel(part, AUMapping.for_domain(args.label_mapping), meta['au_names'], folder)
            except ValueError as error:
                raise SystemExit(f'neuroface train: {error}') from None
            label = args.label_mapping
        if metas and (meta['actuator_names'], meta['au_names']) != (metas[0]['actuator_names'], metas[0]['au_names']):
            raise SystemExit(f'neuroface train: {folder} has other actuators or AUs than {args.dataset[0]}')
        parts.append(part)
        metas.append(meta)
        if label is not None:
            labels.add(label)
    if len(labels) > 1:
        raise SystemExit(f'neuroface train: the data sets were labelled by different AU mappings '
                         f'({", ".join(sorted(labels))}); give --label-mapping to label them alike')
    data = concatenated(parts)
    labels = next(iter(labels), None)
    meta = metas[0]
    config = load_config('face_controller/network.yaml')
    if args.epochs is not None:
        config['epochs'] = args.epochs
    if args.seed is not None:
        config['seed'] = args.seed
    if args.au_low is not None:
        config['au_low'] = args.au_low
    if args.reproduction_weight is not None:
        config['reproduction_weight'] = args.reproduction_weight
    members = int(args.members if args.members is not None else config.get('ensemble_members', 1))
    if members < 1:
        raise SystemExit(f'neuroface train: --members / ensemble_members must be >= 1, got {members}')
    trained = []
    for k in range(members):
        network, run_history = train(data, meta['actuator_names'], meta['au_names'],
                                     {**config, 'seed': int(config['seed']) + k}, progress=sys.stderr.isatty())
        trained.append(network)
        if k == 0:
            history = run_history     # the plot shows the first member's convergence
    network = ExpressionNetwork.ensemble(trained) if members > 1 else trained[0]
    if labels is not None:   # transfer and evaluate read the avatar back with the same mapping
        network.metadata['label_mapping'] = labels
    network.metadata['dataset'] = [{'path': str(folder), 'samples': int(len(part['index'])),
                                    'not_detected': int((~part['success']).sum()),
                                    'folded': int((part['inverted'] > 0).sum()), 'seed': m['seed']}
                                   for folder, part, m in zip(args.dataset, parts, metas)]
    network.save(args.output)
    plot = Path(args.plot or Path(args.output).with_suffix('.png'))
    plot.parent.mkdir(parents=True, exist_ok=True)
    plot_convergence(history, plot)
    print(json.dumps({'weights': str(args.output), 'plot': str(plot),
                      **{k: network.metadata[k] for k in ('train_samples', 'validation_samples', 'final_train_mse',
                                                           'final_validation_mse', 'final_validation_reproduction_mse',
                                                           'train_seconds')}}))
