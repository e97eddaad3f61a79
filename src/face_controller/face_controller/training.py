"""Train the FACS -> muscle network on a generated data set (thesis ch. 4): MSE, Adam, batch 32, CPU.

Beyond the thesis, an optional second loss term (config reproduction_weight) asks that the
network's activations reproduce the input AUs through a forward model fitted to the same data."""
import time

import numpy as np

from face_controller.network import AUXILIARY, ExpressionNetwork
from face_perception.normalization import apply_range, fit_range
from neuroface.paths import load_config


def training_arrays(data):
    """(raw AUs, targets, labels) of the detected samples; targets = activations + auxiliary (intensity)."""
    keep = data['success']
    aus = data['aus'][keep]
    targets = np.hstack([data['activations'][keep], data['intensity'][keep, None]])
    labels = data['label'][keep] if 'label' in data else np.full(len(aus), '')
    return aus, targets, labels


def au_range(raw_aus, labels, low='min'):
    """Per-AU (low, high) the network's inputs are scaled by. low 'min': the set's minimum (the thesis);
    'neutral': the median reading of its near-neutral samples, so that 0 means the face at rest, as the
    per-video minimum of a source means its person at rest (a reader whose neutral render reads AU05 2.3
    would otherwise put rest half-way up the range)."""
    au_low, au_high = fit_range(raw_aus)
    if low == 'neutral':
        neutral = raw_aus[labels == 'neutral']
        if len(neutral) < 5:
            raise ValueError(f'au_low neutral: the data set has {len(neutral)} near-neutral samples, needs 5 '
                             '(face_controller/expressions.yaml neutral_share)')
        au_low = np.median(neutral, axis=0)
    elif low != 'min':
        raise ValueError(f"au_low (face_controller/network.yaml) must be 'min' or 'neutral', got {low!r}")
    return au_low, au_high


def train(data, actuator_names, au_names, config=None, progress=True, threads=1):
    import torch
    config = config if config is not None else load_config('face_controller/network.yaml')
    torch.set_num_threads(threads)
    seed = int(config['seed'])
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)

    raw_aus, targets, labels = training_arrays(data)
    if len(raw_aus) < 10:
        raise ValueError(f'only {len(raw_aus)} detected samples: too few to train')
    au_low, au_high = au_range(raw_aus, labels, config.get('au_low', 'min'))
    inputs = apply_range(raw_aus, au_low, au_high) / 5.0
    order = rng.permutation(len(inputs))
    n_val = max(1, int(round(len(inputs) * float(config['validation_share']))))
    val, tr = order[:n_val], order[n_val:]
    x_tr, y_tr = torch.tensor(inputs[tr], dtype=torch.float32), torch.tensor(targets[tr], dtype=torch.float32)
    x_val, y_val = torch.tensor(inputs[val], dtype=torch.float32), torch.tensor(targets[val], dtype=torch.float32)

    n_act = targets.shape[1] - 1  # the last target is the auxiliary intensity
    batch = int(config['batch_size'])
    epochs = int(config['epochs'])
    generator = torch.Generator().manual_seed(seed)
    loss_fn = torch.nn.MSELoss()
    start = time.perf_counter()

    weight = float(config.get('reproduction_weight', 0.0))
    if not np.isfinite(weight) or weight < 0:
        raise ValueError(f'reproduction_weight (face_controller/network.yaml or --reproduction-weight) must be a '
                         f'finite number >= 0, got {weight}')
    forward = None
    if weight > 0:
        forward = _fit_forward_model(torch, y_tr[:, :n_act], x_tr, config, generator, progress)

    def reproduction(out, x):
        """How far the AUs that the forward model reads from the (clipped) activations are from x."""
        return loss_fn(forward(out[:, :n_act].clamp(0.0, 1.0)), x)

    def loss_of(model, x, y):
        out = model(x)
        loss = loss_fn(out, y)
        if forward is not None:
            loss = loss + weight * reproduction(out, x)
        return loss

    model = _mlp(torch, [inputs.shape[1]] + list(config['hidden_layers']) + [targets.shape[1]])
    history = {'epoch': [], 'train_mse': [], 'validation_mse': [], 'validation_reproduction_mse': []}

    def after_epoch(epoch, train_loss):
        with torch.no_grad():
            out = model(x_val)
            history['epoch'].append(epoch + 1)
            history['train_mse'].append(train_loss)
            history['validation_mse'].append(loss_fn(out, y_val).item())
            if forward is not None:
                history['validation_reproduction_mse'].append(reproduction(out, x_val).item())
    _fit(torch, model, lambda m, idx: loss_of(m, x_tr[idx], y_tr[idx]), len(x_tr), epochs,
         float(config['learning_rate']), batch, generator, 'train', progress, after_epoch)
    seconds = time.perf_counter() - start
    linear = [m for m in model if isinstance(m, torch.nn.Linear)]
    layers = [(m.weight.detach().numpy().astype(np.float64), m.bias.detach().numpy().astype(np.float64))
              for m in linear]
    metadata = {'seed': seed, 'train_samples': int(len(tr)), 'validation_samples': int(len(val)),
                'final_train_mse': history['train_mse'][-1], 'final_validation_mse': history['validation_mse'][-1],
                'final_validation_reproduction_mse': (history['validation_reproduction_mse'] or [None])[-1],
                'train_seconds': round(seconds, 2), 'config': config}
    network = ExpressionNetwork(layers, au_low, au_high, list(actuator_names) + [AUXILIARY], au_names, metadata)
    return network, history


def _fit_forward_model(torch, activations, normalized_aus, config, generator, progress):
    """Activations -> normalized AUs of the render: the differentiable stand-in for simulate +
    render + extract that the reproduction loss differentiates through. Returned frozen."""
    loss_fn = torch.nn.MSELoss()
    forward = _mlp(torch, [activations.shape[1]] + list(config['forward_hidden_layers']) + [normalized_aus.shape[1]])
    _fit(torch, forward, lambda model, idx: loss_fn(model(activations[idx]), normalized_aus[idx]), len(activations),
         int(config['epochs']), float(config['learning_rate']), int(config['batch_size']), generator, 'forward model',
         progress)
    for p in forward.parameters():
        p.requires_grad_(False)
    return forward


def _mlp(torch, sizes):
    modules = []
    for i in range(len(sizes) - 1):
        modules.append(torch.nn.Linear(sizes[i], sizes[i + 1]))
        if i < len(sizes) - 2:
            modules.append(torch.nn.ReLU())
    return torch.nn.Sequential(*modules)


def _fit(torch, model, batch_loss, count, epochs, learning_rate, batch, generator, desc, progress, after_epoch=None):
    """Adam over shuffled mini-batches; batch_loss(model, indices) -> loss tensor."""
    from tqdm import tqdm
    optimizer = torch.optim.Adam([p for p in model.parameters() if p.requires_grad], lr=learning_rate)
    for epoch in tqdm(range(epochs), desc=desc, unit='epoch', disable=not progress):
        model.train()
        permutation = torch.randperm(count, generator=generator)
        total = 0.0
        for i in range(0, count, batch):
            idx = permutation[i:i + batch]
            optimizer.zero_grad()
            loss = batch_loss(model, idx)
            loss.backward()
            optimizer.step()
            total += loss.item() * len(idx)
        model.eval()
        if after_epoch is not None:
            after_epoch(epoch, total / count)


def plot_convergence(history, path):
    """Training and validation MSE per epoch (like thesis Fig. 4.2)."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    reproduction = bool(history.get('validation_reproduction_mse'))
    ax.plot(history['epoch'], history['train_mse'],
            label='training loss (activations + weighted reproduction)' if reproduction else 'training')
    ax.plot(history['epoch'], history['validation_mse'], label='validation (activations)')
    if reproduction:
        ax.plot(history['epoch'], history['validation_reproduction_mse'],
                label='validation AU reproduction (forward model, AUs / 5)')
    ax.set_xlabel('epoch')
    ax.set_ylabel('MSE')
    ax.set_yscale('log')
    ax.set_title('FACS -> muscle network convergence')
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
