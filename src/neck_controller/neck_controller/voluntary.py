"""The 25 Hz voluntary controller (Heads Up!'s high level), ros2_control style.

From the current posture and the desired head orientation it plans a minimum-jerk head motion,
and for each 25 Hz tick sends the reflex level (1) feedforward activations predicted by a small
network trained offline on the model's own static-equilibrium solutions (`neuroface neck-train`),
and (2) the muscle strain and strain-rate set-points of the planned posture, from the kinematics.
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


def min_jerk(s):
    s = min(max(s, 0.0), 1.0)
    return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s)


class VoluntaryController:
    """Plans toward the head target and issues (strain set-point, strain-rate set-point, feedforward)."""

    def __init__(self):
        self.state = 'unconfigured'

    def configure(self, model, muscles, rotation_share, params, network=None, feedforward_fn=None):
        """`network`: an MLP (or None to load params['network']); `feedforward_fn(ypr, qpos)` overrides it."""
        import mujoco
        self.model = model
        self.scratch = mujoco.MjData(model)
        self.muscles = muscles
        self.posture_map = PostureMap(rotation_share)
        self.period = 1.0 / float(params['rate_hz'])
        self.duration_base = float(params['move_duration_base_s'])
        self.duration_per_rad = float(params['move_duration_per_rad_s'])
        self.ki = float(params.get('integral_gain', 0.0))
        self.integral_limit = np.deg2rad(float(params.get('integral_limit_deg', 0.0)))
        lim = params['limits_deg']
        self.limits = np.deg2rad([lim['yaw'], lim['pitch'], lim['roll']])
        if feedforward_fn is None:
            if network is None:
                path = Path(params['network'])
                network = MLP.load(path if path.is_absolute() else DATA_DIR / path)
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
        s = (time - self.move_start_time) / self.move_duration
        return self.start + (self.target - self.start) * min_jerk(s) + self.correction

    def strains_for(self, ypr):
        q, self._amount_guess = self.posture_map.solve(ypr, guess=self._amount_guess)
        return q, self.muscles.strains_at(self.model, self.scratch, q)

    def update(self, time, period, qpos, qvel=None):
        """One 25 Hz tick from the measured posture; returns (e_set, edot_set, a_ff) arrays."""
        actual = matrix_to_euler(skull_matrix(qpos))
        if self._new_target:
            self._new_target = False
            self.start = actual - self.correction
            self.move_start_time = time
            angle = np.linalg.norm(self.target - self.start)
            self.move_duration = self.duration_base + self.duration_per_rad * angle
        if time >= self.move_start_time + self.move_duration and self.ki > 0.0:
            # the plan has arrived: integrate what is left of the head error
            self.correction += self.ki * period * (self.target - actual)
            self.correction = np.clip(self.correction, -self.integral_limit, self.integral_limit)
        now = self.planned(time)
        ahead = self.planned(time + period)
        q_now, e_now = self.strains_for(now)
        _, e_ahead = self.strains_for(ahead)
        edot = (e_ahead - e_now) / period
        feedforward = np.clip(self.feedforward_fn(self.planned(time + 0.5 * period), q_now), 0.0, 1.0)
        self.posture_setpoint = q_now
        return e_now, edot, feedforward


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
