"""Offline training of the voluntary controller's network on data the model generates itself.

Data: random head orientations in the target box -> the 24-joint posture that shares them
(`rotation_share`) -> static-equilibrium activations (equilibrium.py) and muscle strains.
Network: head orientation (yaw, pitch, roll, rad) -> 72 feedforward activations, tanh MLP with a
sigmoid output, trained with torch (one thread, fixed seed, so the shipped weights reproduce).
"""
import numpy as np


def generate(n_samples, seed, range_deg, tone, regularisation, progress=None):
    """(inputs (n, 3) rad, activations (n, m), strains (n, m), residual torque max (n,))."""
    import mujoco
    from .model import build_neck
    from .posture import PostureMap
    from .equilibrium import equilibrium_activations
    neck = build_neck()
    spec, model, muscles = neck.spec, neck.model, neck.muscles
    data = mujoco.MjData(model)
    posture_map = PostureMap(spec.rotation_share)
    rng = np.random.default_rng(seed)
    box = np.deg2rad([range_deg['yaw'], range_deg['pitch'], range_deg['roll']])
    # a quarter of the samples on single axes, where the targets of the spec live
    targets = rng.uniform(-box, box, size=(n_samples, 3))
    single = rng.integers(0, 3, size=n_samples // 4)
    for k, axis in enumerate(single):
        keep = targets[k, axis]
        targets[k] = 0.0
        targets[k, axis] = keep
    targets[0] = 0.0
    acts, strains, residuals = [], [], []
    for i, ypr in enumerate(targets):
        q, _ = posture_map.solve(ypr)
        a, res, e = equilibrium_activations(model, data, muscles, q, tone=tone, regularisation=regularisation)
        acts.append(a)
        strains.append(e)
        residuals.append(np.abs(res).max())
        if progress is not None:
            progress(i + 1, n_samples)
    return targets, np.array(acts), np.array(strains), np.array(residuals), spec.muscle_names


def fit(inputs, outputs, seed, hidden, epochs, learning_rate, batch_size, progress=None):
    """Train the MLP; returns the numpy weight dict for `voluntary.MLP` and the loss history."""
    import torch
    torch.set_num_threads(1)
    torch.manual_seed(seed)
    torch.use_deterministic_algorithms(True)
    in_mean = inputs.mean(0)
    in_std = inputs.std(0) + 1e-8
    x = torch.tensor((inputs - in_mean) / in_std, dtype=torch.float64)
    y = torch.tensor(np.clip(outputs, 1e-4, 1 - 1e-4), dtype=torch.float64)
    layers = []
    width = inputs.shape[1]
    for h in hidden:
        layers += [torch.nn.Linear(width, h), torch.nn.Tanh()]
        width = h
    layers += [torch.nn.Linear(width, outputs.shape[1])]
    net = torch.nn.Sequential(*layers).double()
    opt = torch.optim.Adam(net.parameters(), lr=learning_rate)
    sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, epochs)
    gen = torch.Generator().manual_seed(seed)
    history = []
    n = x.shape[0]
    for epoch in range(epochs):
        perm = torch.randperm(n, generator=gen)
        total = 0.0
        for start in range(0, n, batch_size):
            idx = perm[start:start + batch_size]
            pred = torch.sigmoid(net(x[idx]))
            loss = torch.mean((pred - y[idx]) ** 2)
            opt.zero_grad()
            loss.backward()
            opt.step()
            total += loss.item() * len(idx)
        sched.step()
        history.append(total / n)
        if progress is not None:
            progress(epoch + 1, epochs, history[-1])
    linears = [m for m in net if isinstance(m, torch.nn.Linear)]
    weights = {'n_layers': np.array(len(linears)), 'in_mean': in_mean, 'in_std': in_std}
    for i, lin in enumerate(linears):
        weights[f'w{i}'] = lin.weight.detach().numpy().T.copy()
        weights[f'b{i}'] = lin.bias.detach().numpy().copy()
    return weights, np.array(history)
