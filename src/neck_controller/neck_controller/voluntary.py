"""The 25 Hz voluntary controller (Heads Up!'s high level), ros2_control style.

From the measured posture and the head target it plans a minimum-jerk head motion; each 25 Hz tick
sends the reflex level feedforward activations and muscle strain / strain-rate set-points. Two
set-point generators, chosen by config `voluntary.controller`:

- `state_network` (thesis 3.2): one network takes the current posture (24 joint angles), velocity
  (24) and the desired change of head orientation (planned now and one tick ahead, minus actual:
  6) and outputs the feedforward activations, the strain set-points (as a change from the strains
  of the current posture) and the strain-rate set-points. Trained on data the model generates
  itself (`neuroface neck-train --controller state_network`).
- `posture_map` (the first version): the set-points come from the kinematics of a posture solved
  with fixed per-joint shares, the feedforward from a network of the planned orientation alone.
"""
from pathlib import Path

import numpy as np

from .posture import PostureMap, matrix_to_euler, quat_to_matrix, skull_matrix

DATA_DIR = Path(__file__).resolve().parent / 'data'


class MLP:
    """Numpy inference of the network trained by `train.py`: tanh hidden layers, sigmoid output."""

    def __init__(self, weights, biases, in_mean, in_std, meta=None):
        self.weights = [np.asarray(w, dtype=float) for w in weights]
        self.biases = [np.asarray(b, dtype=float) for b in biases]
        self.in_mean = np.asarray(in_mean, dtype=float)
        self.in_std = np.asarray(in_std, dtype=float)
        self.meta = meta or {}

    @classmethod
    def load(cls, path):
        with np.load(path, allow_pickle=False) as z:
            n = int(z['n_layers'])
            meta = {k: z[k] for k in z.files if k.startswith('meta_')}
            return cls([z[f'w{i}'] for i in range(n)], [z[f'b{i}'] for i in range(n)], z['in_mean'], z['in_std'], meta)

    def __call__(self, x):
        h = (np.asarray(x, dtype=float) - self.in_mean) / self.in_std
        for i, (w, b) in enumerate(zip(self.weights, self.biases)):
            h = h @ w + b
            h = np.tanh(h) if i < len(self.weights) - 1 else 1.0 / (1.0 + np.exp(-h))
        return h


class StateNetwork:
    """Numpy inference of the thesis-structured network (train.fit_state_network): tanh hidden layers;
    outputs [feedforward (sigmoid) | strain change | strain rate] per muscle, the last two de-standardised."""

    def __init__(self, weights, biases, in_mean, in_std, out_mean, out_std, n_muscles, meta=None,
                 strain_output='change'):
        self.weights = [np.asarray(w, dtype=float) for w in weights]
        self.biases = [np.asarray(b, dtype=float) for b in biases]
        self.in_mean, self.in_std = np.asarray(in_mean, dtype=float), np.asarray(in_std, dtype=float)
        self.out_mean, self.out_std = np.asarray(out_mean, dtype=float), np.asarray(out_std, dtype=float)
        self.n = int(n_muscles)
        self.meta = meta or {}
        # 'change': the strain output is the set-point minus the current posture's strains; 'absolute': the set-point
        self.strain_output = str(strain_output)

    @classmethod
    def load(cls, path):
        with np.load(path, allow_pickle=False) as z:
            n = int(z['n_layers'])
            meta = {k: z[k] for k in z.files if k.startswith('meta_')}
            return cls([z[f'w{i}'] for i in range(n)], [z[f'b{i}'] for i in range(n)], z['in_mean'], z['in_std'],
                       z['out_mean'], z['out_std'], int(z['n_muscles']), meta,
                       str(z['strain_output']) if 'strain_output' in z.files else 'change')

    def __call__(self, x):
        """(feedforward, strain output (see strain_output), strain rate) for inputs [qpos, qvel, change now,
        change ahead]."""
        h = (np.asarray(x, dtype=float) - self.in_mean) / self.in_std
        last = len(self.weights) - 1
        for i, (w, b) in enumerate(zip(self.weights, self.biases)):
            h = h @ w + b
            if i < last:
                h = np.tanh(h)
        n = self.n
        feedforward = 1.0 / (1.0 + np.exp(-h[..., :n]))
        rest = h[..., n:] * self.out_std + self.out_mean
        return feedforward, rest[..., :n], rest[..., n:]


def state_network_inputs(qpos, qvel, change_now, change_ahead):
    """The state network's input vector: posture (rad), velocity (rad/s), desired change now and one
    tick ahead (head euler, rad)."""
    return np.concatenate([qpos, qvel, change_now, change_ahead])


def min_jerk(s):
    s = min(max(s, 0.0), 1.0)
    return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s)


def _data_path(name):
    path = Path(name)
    return path if path.is_absolute() else DATA_DIR / path


class VoluntaryController:
    """Plans toward the head target and issues (strain set-point, strain-rate set-point, feedforward)."""

    def __init__(self):
        self.state = 'unconfigured'

    def configure(self, model, muscles, rotation_share, params, network=None, feedforward_fn=None):
        """`params['controller']` picks the set-point generator (default posture_map). `network`: its
        network (MLP or StateNetwork; None loads params['network'] / params['state_network']);
        `feedforward_fn(ypr, qpos)` overrides posture_map's feedforward network."""
        import mujoco
        self.kind = params.get('controller', 'posture_map')
        if self.kind not in ('posture_map', 'state_network'):
            raise ValueError(f"voluntary.controller must be posture_map or state_network, got {self.kind!r}")
        self.model = model
        self.scratch = mujoco.MjData(model)
        self.muscles = muscles
        self.posture_map = PostureMap(rotation_share)
        self.period = 1.0 / float(params['rate_hz'])
        self.duration_base = float(params['move_duration_base_s'])
        self.duration_per_rad = float(params['move_duration_per_rad_s'])
        self.ki = float(params.get('integral_gain', 0.0))
        self.integral_limit = np.deg2rad(float(params.get('integral_limit_deg', 0.0)))
        # a target that arrives mid-move: replan from the head (position, at rest) or from the plan (its
        # position, velocity and acceleration, so a stream of targets gives one smooth motion)
        self.replan = params.get('replan', 'from_head')
        if self.replan not in ('from_head', 'from_plan'):
            raise ValueError(f"voluntary.replan must be from_head or from_plan, got {self.replan!r}")
        self.start_rate = np.zeros(3)
        self.start_acceleration = np.zeros(3)
        lim = params['limits_deg']
        self.limits = np.deg2rad([lim['yaw'], lim['pitch'], lim['roll']])
        if self.kind == 'state_network':
            self.network = network or StateNetwork.load(_data_path(params['state_network']))
            if self.network.n != len(muscles):
                raise ValueError(f'state network has {self.network.n} muscles, the model {len(muscles)}')
        elif feedforward_fn is None:
            if network is None:
                network = MLP.load(_data_path(params['network']))
            self.network = network
            feedforward_fn = lambda ypr, qpos: network(ypr)  # noqa: E731
        self.feedforward_fn = feedforward_fn
        self.target = np.zeros(3)
        self.start = np.zeros(3)
        self.move_start_time = 0.0
        self.move_duration = self.duration_base
        self.correction = np.zeros(3)
        self._amount_guess = np.zeros(3)
        self._new_target = True
        self.state = 'inactive'
        return True

    def activate(self):
        self.state = 'active'
        return True

    def set_target(self, yaw_pitch_roll=None, quaternion=None):
        """Desired head orientation: euler (rad, intrinsic z-y-x) or quaternion (w, x, y, z)."""
        if quaternion is not None:
            yaw_pitch_roll = matrix_to_euler(quat_to_matrix(quaternion))
        ypr = np.clip(np.asarray(yaw_pitch_roll, dtype=float), -self.limits, self.limits)
        if not np.allclose(ypr, self.target) or self.state != 'active':
            self.target = ypr
            self._new_target = True

    def planned(self, time):
        """Head orientation (euler) of the planned motion at `time`, plus the current correction."""
        return self._plan(time)[0] + self.correction

    def _plan(self, time):
        """(orientation, rate, acceleration) of the plan at `time`, without the correction: minimum jerk from
        rest, or the quintic that starts at the plan's previous rate and acceleration and ends at rest."""
        T = self.move_duration
        s = min(max((time - self.move_start_time) / T, 0.0), 1.0)
        delta = self.target - self.start
        if not (self.start_rate.any() or self.start_acceleration.any()):
            rate = delta * (30.0 * s * s * (1.0 - s) ** 2) / T
            acc = delta * (60.0 * s * (1.0 - s) * (1.0 - 2.0 * s)) / (T * T)
            return self.start + delta * min_jerk(s), rate, acc
        v, a = self.start_rate * T, self.start_acceleration * T * T
        c3 = 10.0 * delta - 6.0 * v - 1.5 * a
        c4 = -15.0 * delta + 8.0 * v + 1.5 * a
        c5 = 6.0 * delta - 3.0 * v - 0.5 * a
        position = self.start + v * s + 0.5 * a * s * s + c3 * s ** 3 + c4 * s ** 4 + c5 * s ** 5
        rate = (v + a * s + 3.0 * c3 * s * s + 4.0 * c4 * s ** 3 + 5.0 * c5 * s ** 4) / T
        acc = (a + 6.0 * c3 * s + 12.0 * c4 * s * s + 20.0 * c5 * s ** 3) / (T * T)
        return position, rate, acc

    def strains_for(self, ypr):
        q, self._amount_guess = self.posture_map.solve(ypr, guess=self._amount_guess)
        return q, self.muscles.strains_at(self.model, self.scratch, q)

    def update(self, time, period, qpos, qvel=None):
        """One 25 Hz tick from the measured posture; returns (e_set, edot_set, a_ff) arrays."""
        actual = matrix_to_euler(skull_matrix(qpos))
        if self._new_target:
            self._new_target = False
            moving = time < self.move_start_time + self.move_duration
            if self.replan == 'from_plan' and moving:
                self.start, self.start_rate, self.start_acceleration = self._plan(time)
            else:
                self.start = actual - self.correction
                self.start_rate, self.start_acceleration = np.zeros(3), np.zeros(3)
            self.move_start_time = time
            angle = np.linalg.norm(self.target - self.start)
            self.move_duration = self.duration_base + self.duration_per_rad * angle
        if time >= self.move_start_time + self.move_duration and self.ki > 0.0:
            # the plan has arrived: integrate what is left of the head error
            self.correction += self.ki * period * (self.target - actual)
            self.correction = np.clip(self.correction, -self.integral_limit, self.integral_limit)
        now = self.planned(time)
        ahead = self.planned(time + period)
        if self.kind == 'state_network':
            return self._state_network_commands(qpos, qvel, now - actual, ahead - actual)
        q_now, e_now = self.strains_for(now)
        _, e_ahead = self.strains_for(ahead)
        edot = (e_ahead - e_now) / period
        feedforward = np.clip(self.feedforward_fn(self.planned(time + 0.5 * period), q_now), 0.0, 1.0)
        self.posture_setpoint = q_now
        return e_now, edot, feedforward

    def _state_network_commands(self, qpos, qvel, change_now, change_ahead):
        qpos = np.asarray(qpos, dtype=float)
        qvel = np.zeros_like(qpos) if qvel is None else np.asarray(qvel, dtype=float)
        feedforward, strain, strain_rate = self.network(state_network_inputs(qpos, qvel, change_now, change_ahead))
        if self.network.strain_output == 'change':
            # the set-point is the network's change added to the strains of the measured posture
            strain = self.muscles.strains_at(self.model, self.scratch, qpos) + strain
        return strain, strain_rate, np.clip(feedforward, 0.0, 1.0)


def build_voluntary_controller(controller_cfg=None, network=None):
    """A configured, active VoluntaryController with its own copy of the model (for the node)."""
    from neuroface.paths import load_config
    from .model import build_neck
    cfg = controller_cfg or load_config('neck/controller.yaml')
    neck = build_neck()
    controller = VoluntaryController()
    controller.configure(neck.model, neck.muscles, neck.spec.rotation_share, cfg['voluntary'], network=network)
    controller.activate()
    return controller, neck.spec
