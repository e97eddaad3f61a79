"""Fit the reduced face (face_sim.reduced_face) to the full tissue solve over the training sampler's
distribution, and measure how far it strays from it.

    python -m face_controller.reduced_face_fit sample DIR --count 4000 --network-count 4000   # settled faces, resumable
    python -m face_controller.reduced_face_fit fit DIR [-o PATH]            # PCA + MLP; prints the held-out distance

`sample` draws activation vectors as `neuroface generate` does (ExpressionSampler, rng([seed, i])) for
`--count` samples, then `--network-count` more as the live graph makes them: the shipped expression network's
output for random AU vectors (each AU 0-5 on the network's scale, present with a probability drawn per
sample). The network's outputs are dense (about 30 of the 52 muscles over .1, where the sampler's draws have
about 11), and a fit of the sampler's draws alone strayed three times as far from the full solve on a real
transfer's activations. Each draw is settled with the full FaceModel (`--iterations`, warm-started in order
of total activation within a chunk, each chunk from rest) and the shown epidermis kept. A chunk file is
written whole or not at all, so a killed run resumes where it stopped. `fit` keeps every `holdout`-th sample
out of the fit and reports the distance of the reduced surface from the full one on them, per sample (the
median and the maximum over the nodes, in mm), for all of them and for the network's draws alone.
"""
import argparse
import json
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from face_controller.network import network_draw

CHUNK = 50
_model = None


def _chunk_path(folder, chunk):
    return Path(folder) / f'chunk_{chunk:05d}.npz'


def _draw(i, seed, count, sampler, network):
    if i < count:
        return sampler.sample(np.random.default_rng([seed, i]), sampler.label_of(i, CHUNK))[0]
    return network_draw(network, np.random.default_rng([seed, i, 1]))


def _settle_chunk(job):
    folder, chunk, start, stop, seed, count, iterations, network_path = job
    global _model
    from face_controller.expressions import ExpressionSampler
    from face_controller.network import ExpressionNetwork
    from face_sim.muscles import ACTUATOR_NAMES, MUSCLE_NAMES
    from face_sim.tissue import FaceModel
    if _model is None:
        _model = FaceModel()
    sampler = ExpressionSampler(ACTUATOR_NAMES, MUSCLE_NAMES)
    network = ExpressionNetwork.load(network_path) if stop > count else None
    drawn = {i: _draw(i, seed, count, sampler, network) for i in range(start, stop)}
    skins = {}
    _model.reset()
    for i in sorted(drawn, key=lambda k: drawn[k].sum()):
        skins[i] = _model.settle(drawn[i], max_iterations=iterations).astype(np.float32)
    order = range(start, stop)
    path = _chunk_path(folder, chunk)
    part = path.with_name(path.stem + '.part.npz')
    np.savez(part, index=np.array(list(order)), activations=np.array([drawn[i] for i in order]),
             skin=np.array([skins[i] for i in order]))
    part.replace(path)
    return stop - start


def sample(folder, count=4000, seed=0, iterations=60, workers=2, progress=True, network_count=4000, network=None):
    """Settle `count` sampler draws and `network_count` network draws (indices from `count` on) into
    chunk files in `folder`; `network`: the weight file (default the shipped one)."""
    from tqdm import tqdm
    from face_controller.dataset import chunk_bounds
    from face_controller.network import default_weights_path, weights_sha256
    from face_sim.reduced_face import face_config_digests
    folder = Path(folder)
    network = Path(network or default_weights_path())
    folder.mkdir(parents=True, exist_ok=True)
    meta = {'count': count, 'seed': seed, 'iterations': iterations, 'chunk': CHUNK,
            'config_sha256': face_config_digests(), 'network_count': network_count,
            'network_sha256': weights_sha256(network) if network_count else None}
    total = count + network_count
    meta_path = folder / 'metadata.json'
    if meta_path.is_file():
        old = json.loads(meta_path.read_text())
        if any(old.get(k) != meta[k] for k in meta):
            raise ValueError(f'{folder} holds samples made with other settings or another face '
                             f'({old}); use another folder')
    meta_path.write_text(json.dumps(meta, indent=1))
    todo = [(c, a, b) for c, (a, b) in enumerate(chunk_bounds(count, network_count, CHUNK))
            if not _chunk_path(folder, c).is_file()]
    bar = tqdm(total=total, initial=total - sum(b - a for _, a, b in todo), unit='face',
               desc='settle', disable=not progress)
    jobs = [(str(folder), c, a, b, seed, count, iterations, str(network)) for c, a, b in todo]
    with ProcessPoolExecutor(workers) as pool:
        for done in pool.map(_settle_chunk, jobs):
            bar.update(done)
    bar.close()


def load_samples(folder):
    files = sorted(Path(folder).glob('chunk_*[0-9].npz'))
    if not files:
        raise ValueError(f'{folder}: no chunk_*.npz (run `sample` first)')
    parts = [np.load(f) for f in files]
    return {k: np.concatenate([p[k] for p in parts]) for k in ('index', 'activations', 'skin')}


def residuals(model, activations, skins):
    """Epidermis minus the rest surface carried by the jaw, flattened (n, 3N)."""
    from face_sim.reduced_face import carried_rest_surface, jaw_pose_of
    return np.stack([(s - carried_rest_surface(model, jaw_pose_of(model, a))).ravel()
                     for a, s in zip(activations, skins)])


def fit(folder, out, components=96, hidden=256, epochs=3000, holdout=10, seed=0, progress=True):
    """PCA of the residuals, then an MLP (tanh) from the activations to the PCA coefficients, full-batch
    Adam. Returns the held-out report (mm)."""
    import torch
    from tqdm import tqdm
    from face_sim.reduced_face import ReducedFace, face_config_digests
    from face_sim.tissue import FaceModel
    meta = json.loads((Path(folder) / 'metadata.json').read_text())
    if meta['config_sha256'] != face_config_digests():
        raise ValueError(f'{folder} was settled on another face (config/face/*.yaml changed); sample again')
    data = load_samples(folder)
    model = FaceModel()
    res = residuals(model, data['activations'], data['skin'])
    test = data['index'] % holdout == 0
    train = ~test
    mean = res[train].mean(axis=0)
    _, sv, vt = np.linalg.svd(res[train] - mean, full_matrices=False)
    basis = vt[:components]
    explained = float((sv[:components] ** 2).sum() / (sv ** 2).sum())
    coeff = (res - mean) @ basis.T
    scale = coeff[train].std(axis=0) + 1e-9
    torch.manual_seed(seed)
    torch.set_num_threads(1)   # the same weights from every run (two threads' reductions differ in the last bits)
    x = torch.tensor(data['activations'][train], dtype=torch.float32)
    y = torch.tensor(coeff[train] / scale, dtype=torch.float32)
    net = torch.nn.Sequential(torch.nn.Linear(x.shape[1], hidden), torch.nn.Tanh(),
                              torch.nn.Linear(hidden, hidden), torch.nn.Tanh(), torch.nn.Linear(hidden, components))
    opt = torch.optim.Adam(net.parameters(), lr=3e-3)
    sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, epochs)
    # the loss weights each component by its variance, i.e. the surface's squared error
    weight = torch.tensor(scale ** 2 / (scale ** 2).sum(), dtype=torch.float32)
    for _ in tqdm(range(epochs), desc='fit', disable=not progress):
        opt.zero_grad()
        loss = (((net(x) - y) ** 2) * weight).sum(dim=1).mean()
        loss.backward()
        opt.step()
        sched.step()
    layers = [m for m in net if isinstance(m, torch.nn.Linear)]
    arrays = {f'w{k}': l.weight.detach().numpy().T.copy() for k, l in enumerate(layers)}
    arrays.update({f'b{k}': l.bias.detach().numpy().copy() for k, l in enumerate(layers)})
    # the coefficient scale folds into the last layer; the basis is kept in float16 (its rounding moves the
    # surface by well under .01 mm), so that the file stays small enough to ship
    last = len(layers) - 1
    arrays[f'w{last}'] = arrays[f'w{last}'] * scale[None, :]
    arrays[f'b{last}'] = arrays[f'b{last}'] * scale
    arrays['basis'] = basis
    arrays['mean'] = mean
    arrays = {k: v.astype(np.float16 if k == 'basis' else np.float32) for k, v in arrays.items()}
    info = {'samples': int(len(res)), 'train': int(train.sum()), 'test': int(test.sum()),
            'components': components, 'hidden': hidden, 'epochs': epochs, 'pca_variance_kept': explained,
            'settle_iterations': meta['iterations'], 'network_draws': int(meta.get('network_count', 0)),
            'network_sha256': meta.get('network_sha256'), 'config_sha256': face_config_digests()}
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(out, **arrays, info=json.dumps(info))
    reduced = ReducedFace(model, out)
    report = distance_report(reduced, data['activations'][test], data['skin'][test])
    drawn_by_network = test & (data['index'] >= meta['count'])
    if drawn_by_network.any():
        report['network_draws'] = distance_report(reduced, data['activations'][drawn_by_network],
                                                  data['skin'][drawn_by_network])
    pca_only = np.linalg.norm(((coeff[test] @ basis + mean) - res[test]).reshape(test.sum(), -1, 3), axis=2) * 10
    report['pca_alone_max_mm_median'] = float(np.median(pca_only.max(axis=1)))
    info['held_out'] = report   # kept in the file: benchmarks/face.py prints it
    np.savez_compressed(out, **arrays, info=json.dumps(info))
    return info


def distance_report(reduced, activations, skins):
    """Per sample: the median and the maximum node distance (mm) of the reduced surface from the full one."""
    per_node = np.stack([np.linalg.norm(reduced.surface_for(a) - s, axis=1) * 10 for a, s in zip(activations, skins)])
    med, mx = np.median(per_node, axis=1), per_node.max(axis=1)
    return {'samples': int(len(per_node)), 'node_median_mm': float(np.median(med)),
            'node_max_mm_median': float(np.median(mx)), 'node_max_mm_p90': float(np.percentile(mx, 90)),
            'node_max_mm_max': float(mx.max()),
            'node_p99_mm_median': float(np.median(np.percentile(per_node, 99, axis=1))),
            'samples_within_1mm_everywhere': float((mx <= 1.0).mean())}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest='command', required=True)
    s = sub.add_parser('sample')
    s.add_argument('folder')
    s.add_argument('--count', type=int, default=4000)
    s.add_argument('--seed', type=int, default=0)
    s.add_argument('--iterations', type=int, default=60)
    s.add_argument('--workers', type=int, default=2)
    s.add_argument('--network-count', type=int, default=4000,
                   help="draws of the expression network's outputs, after the sampler's (0: none)")
    s.add_argument('--network', help='weight file of those draws (default: the shipped network)')
    f = sub.add_parser('fit')
    f.add_argument('folder')
    from face_sim.reduced_face import DEFAULT_PATH
    f.add_argument('-o', '--out', default=str(DEFAULT_PATH))
    f.add_argument('--components', type=int, default=96)
    f.add_argument('--hidden', type=int, default=256)
    f.add_argument('--epochs', type=int, default=3000)
    args = parser.parse_args(argv)
    if args.command == 'sample':
        sample(args.folder, args.count, args.seed, args.iterations, args.workers, network_count=args.network_count,
               network=args.network)
    else:
        print(json.dumps(fit(args.folder, args.out, args.components, args.hidden, args.epochs), indent=1))


if __name__ == '__main__':
    main()
