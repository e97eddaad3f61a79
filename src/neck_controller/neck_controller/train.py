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


def _single_axis(targets, rng, fraction=0.25):
    single = rng.integers(0, 3, size=int(len(targets) * fraction))
    for k, axis in enumerate(single):
        keep = targets[k, axis]
        targets[k] = 0.0
        targets[k, axis] = keep
    return targets


def generate_state_samples(n_samples, seed, range_deg, tone, regularisation, period, sampling, progress=None):
    """Training data of the thesis-structured voluntary network, from the model itself.

    Each sample is a state the controller meets: a head orientation in the box, the posture that shares
    it perturbed joint by joint (dynamics and pushes leave the share map), a joint velocity (along a
    planned motion or not), and a desired change of head orientation now (the plan's lag behind the
    head) and one tick ahead (plus the plan's rate times the period). Labels, as the posture_map
    controller computes them: strains of the postures for the two desired orientations (set-point =
    change from the current posture's strains; rate = their difference over the period), and the
    equilibrium activations of the mid-tick posture at the current velocity. Returns (inputs (n, 54),
    feedforward (n, m), strain change (n, m), strain rate (n, m), residual torque max (n,), names)."""
    import mujoco
    from .model import build_neck
    from .posture import PostureMap, matrix_to_euler, skull_matrix
    from .equilibrium import equilibrium_activations
    neck = build_neck()
    model, muscles = neck.model, neck.muscles
    data = mujoco.MjData(model)
    posture_map = PostureMap(neck.spec.rotation_share)
    rng = np.random.default_rng(seed)
    box = np.deg2rad([range_deg['yaw'], range_deg['pitch'], range_deg['roll']])
    heads = _single_axis(rng.uniform(-box, box, size=(n_samples, 3)), rng)
    heads[0] = 0.0
    noise = np.deg2rad(sampling['posture_noise_deg'])
    noise_far, far_share = np.deg2rad(sampling['posture_noise_far_deg']), float(sampling['posture_noise_far_share'])
    max_rate = np.deg2rad(sampling['plan_rate_deg_s'])
    lag, far = np.deg2rad(sampling['lag_deg']), np.deg2rad(sampling['far_change_deg'])
    push_rate, vel_noise = np.deg2rad(sampling['push_rate_deg_s']), np.deg2rad(sampling['velocity_noise_deg_s'])
    inputs, ffs, changes, rates, residuals = [], [], [], [], []
    for i, head in enumerate(heads):
        scatter = noise_far if rng.random() < far_share else noise
        q = posture_map.solve(head)[0] + (rng.normal(0.0, scatter, model.nq) if i else 0.0)
        actual = matrix_to_euler(skull_matrix(q))
        plan_rate = np.zeros(3) if (i == 0 or rng.random() < 0.25) else \
            rng.uniform(-1, 1, 3) * max_rate * rng.random() ** 1.5
        if i == 0:
            qvel = np.zeros(model.nv)
        elif rng.random() < 0.6:      # moving along the plan, roughly at its rate
            qvel = posture_map.posture(plan_rate * rng.uniform(0.5, 1.1)) + rng.normal(0.0, vel_noise, model.nv)
        else:                         # pushed or lagging: a velocity of its own
            qvel = posture_map.posture(rng.uniform(-1, 1, 3) * push_rate) + rng.normal(0.0, vel_noise, model.nv)
        change_now = np.zeros(3) if i == 0 else (rng.normal(0.0, lag, 3) if rng.random() < 0.7
                                                 else rng.uniform(-far, far, 3))
        change_now = np.clip(actual + change_now, -box, box) - actual
        change_ahead = np.clip(actual + change_now + plan_rate * period, -box, box) - actual
        q_now, guess = posture_map.solve(actual + change_now)
        q_ahead, _ = posture_map.solve(actual + change_ahead, guess=guess)
        q_mid, _ = posture_map.solve(actual + 0.5 * (change_now + change_ahead), guess=guess)
        e_q = muscles.strains_at(model, data, q)
        e_now = muscles.strains_at(model, data, q_now)
        e_ahead = muscles.strains_at(model, data, q_ahead)
        a, res, _ = equilibrium_activations(model, data, muscles, q_mid, tone=tone, regularisation=regularisation,
                                            qvel=qvel)
        inputs.append(np.concatenate([q, qvel, change_now, change_ahead]))
        ffs.append(a)
        changes.append(e_now - e_q)
        rates.append((e_ahead - e_now) / period)
        residuals.append(np.abs(res).max())
        if progress is not None:
            progress(i + 1, n_samples)
    return (np.array(inputs), np.array(ffs), np.array(changes), np.array(rates), np.array(residuals),
            neck.spec.muscle_names)


def fit_state_network(inputs, feedforward, strain_change, strain_rate, seed, hidden, epochs, learning_rate,
                      batch_size, validation=0.1, progress=None, strain_output='change'):
    """Train the state network (tanh MLP; sigmoid feedforward head, standardised linear set-point heads).
    Loss: MSE of the activations plus MSE of the standardised set-points. `strain_change` is what the strain
    head learns (the set-point minus the current strains, or the set-point itself with strain_output
    'absolute'). Returns the numpy weight dict for `voluntary.StateNetwork`, the training loss history and
    the held-out errors in the outputs' units."""
    import torch
    torch.set_num_threads(1)
    torch.manual_seed(seed)
    torch.use_deterministic_algorithms(True)
    n_muscles = feedforward.shape[1]
    setpoints = np.hstack([strain_change, strain_rate])
    rng = np.random.default_rng(seed)
    order = rng.permutation(len(inputs))
    n_val = int(round(validation * len(inputs)))
    val, train = order[:n_val], order[n_val:]
    in_mean, in_std = inputs[train].mean(0), inputs[train].std(0) + 1e-8
    out_mean, out_std = setpoints[train].mean(0), setpoints[train].std(0) + 1e-8

    def tensors(idx):
        return (torch.tensor((inputs[idx] - in_mean) / in_std, dtype=torch.float64),
                torch.tensor(np.clip(feedforward[idx], 0.0, 1.0), dtype=torch.float64),
                torch.tensor((setpoints[idx] - out_mean) / out_std, dtype=torch.float64))

    x, y_ff, y_sp = tensors(train)
    layers, width = [], inputs.shape[1]
    for h in hidden:
        layers += [torch.nn.Linear(width, h), torch.nn.Tanh()]
        width = h
    layers += [torch.nn.Linear(width, 3 * n_muscles)]
    net = torch.nn.Sequential(*layers).double()
    opt = torch.optim.Adam(net.parameters(), lr=learning_rate)
    sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, epochs)
    gen = torch.Generator().manual_seed(seed)

    def loss_of(xb, ffb, spb):
        out = net(xb)
        return torch.mean((torch.sigmoid(out[:, :n_muscles]) - ffb) ** 2) + torch.mean((out[:, n_muscles:] - spb) ** 2)

    history = []
    n = x.shape[0]
    for epoch in range(epochs):
        perm = torch.randperm(n, generator=gen)
        total = 0.0
        for start in range(0, n, batch_size):
            idx = perm[start:start + batch_size]
            loss = loss_of(x[idx], y_ff[idx], y_sp[idx])
            opt.zero_grad()
            loss.backward()
            opt.step()
            total += loss.item() * len(idx)
        sched.step()
        history.append(total / n)
        if progress is not None:
            progress(epoch + 1, epochs, history[-1])
    linears = [m for m in net if isinstance(m, torch.nn.Linear)]
    weights = {'n_layers': np.array(len(linears)), 'in_mean': in_mean, 'in_std': in_std, 'out_mean': out_mean,
               'out_std': out_std, 'n_muscles': np.array(n_muscles), 'strain_output': np.array(strain_output)}
    for i, lin in enumerate(linears):
        weights[f'w{i}'] = lin.weight.detach().numpy().T.copy()
        weights[f'b{i}'] = lin.bias.detach().numpy().copy()
    held_out = {}
    if n_val:
        from .voluntary import StateNetwork
        check = StateNetwork([weights[f'w{i}'] for i in range(len(linears))],
                             [weights[f'b{i}'] for i in range(len(linears))], in_mean, in_std, out_mean, out_std,
                             n_muscles, strain_output=strain_output)
        ff, de, edot = check(inputs[val])
        held_out = {'feedforward_rmse': float(np.sqrt(np.mean((ff - feedforward[val]) ** 2))),
                    'strain_setpoint_rmse': float(np.sqrt(np.mean((de - strain_change[val]) ** 2))),
                    'strain_setpoint_std': float(strain_change[val].std()),
                    'strain_rate_setpoint_rmse_per_s': float(np.sqrt(np.mean((edot - strain_rate[val]) ** 2))),
                    'strain_rate_setpoint_std_per_s': float(strain_rate[val].std())}
    return weights, np.array(history), held_out
