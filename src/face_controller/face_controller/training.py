"""Train the FACS -> muscle network on a generated data set (thesis ch. 4): MSE, Adam, batch 32, CPU."""
import time

import numpy as np

from face_controller.network import AUXILIARY, ExpressionNetwork
from face_perception.normalization import apply_range, fit_range
from neuroface.paths import load_config


def training_arrays(data):
    """(raw AUs, targets) of the detected samples; targets = activations + auxiliary (intensity)."""
    keep = data['success']
    aus = data['aus'][keep]
    targets = np.hstack([data['activations'][keep], data['intensity'][keep, None]])
    return aus, targets


def train(data, actuator_names, au_names, config=None, progress=True, threads=1):
    import torch
    from tqdm import tqdm
    config = config if config is not None else load_config('face_controller/network.yaml')
    torch.set_num_threads(threads)
    seed = int(config['seed'])
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)

    raw_aus, targets = training_arrays(data)
    if len(raw_aus) < 10:
        raise ValueError(f'only {len(raw_aus)} detected samples: too few to train')
    au_low, au_high = fit_range(raw_aus)
    inputs = apply_range(raw_aus, au_low, au_high) / 5.0
    order = rng.permutation(len(inputs))
    n_val = max(1, int(round(len(inputs) * float(config['validation_share']))))
    val, tr = order[:n_val], order[n_val:]
    x_tr, y_tr = torch.tensor(inputs[tr], dtype=torch.float32), torch.tensor(targets[tr], dtype=torch.float32)
    x_val, y_val = torch.tensor(inputs[val], dtype=torch.float32), torch.tensor(targets[val], dtype=torch.float32)

    sizes = [inputs.shape[1]] + list(config['hidden_layers']) + [targets.shape[1]]
    modules = []
    for i in range(len(sizes) - 1):
        modules.append(torch.nn.Linear(sizes[i], sizes[i + 1]))
        if i < len(sizes) - 2:
            modules.append(torch.nn.ReLU())
    model = torch.nn.Sequential(*modules)
    optimizer = torch.optim.Adam(model.parameters(), lr=float(config['learning_rate']))
    loss_fn = torch.nn.MSELoss()
    batch = int(config['batch_size'])
    history = {'epoch': [], 'train_mse': [], 'validation_mse': []}
    start = time.perf_counter()
    generator = torch.Generator().manual_seed(seed)
    for epoch in tqdm(range(int(config['epochs'])), desc='train', unit='epoch', disable=not progress):
        model.train()
        permutation = torch.randperm(len(x_tr), generator=generator)
        total = 0.0
        for i in range(0, len(x_tr), batch):
            idx = permutation[i:i + batch]
            optimizer.zero_grad()
            loss = loss_fn(model(x_tr[idx]), y_tr[idx])
            loss.backward()
            optimizer.step()
            total += loss.item() * len(idx)
        model.eval()
        with torch.no_grad():
            val_loss = loss_fn(model(x_val), y_val).item()
        history['epoch'].append(epoch + 1)
        history['train_mse'].append(total / len(x_tr))
        history['validation_mse'].append(val_loss)
    seconds = time.perf_counter() - start
    linear = [m for m in modules if isinstance(m, torch.nn.Linear)]
    layers = [(m.weight.detach().numpy().astype(np.float64), m.bias.detach().numpy().astype(np.float64))
              for m in linear]
    metadata = {'seed': seed, 'train_samples': int(len(tr)), 'validation_samples': int(len(val)),
                'final_train_mse': history['train_mse'][-1], 'final_validation_mse': history['validation_mse'][-1],
                'train_seconds': round(seconds, 2), 'config': config}
    network = ExpressionNetwork(layers, au_low, au_high, list(actuator_names) + [AUXILIARY], au_names, metadata)
    return network, history


def plot_convergence(history, path):
    """Training and validation MSE per epoch (like thesis Fig. 4.2)."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(history['epoch'], history['train_mse'], label='training')
    ax.plot(history['epoch'], history['validation_mse'], label='validation')
    ax.set_xlabel('epoch')
    ax.set_ylabel('MSE (activations)')
    ax.set_yscale('log')
    ax.set_title('FACS -> muscle network convergence')
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
