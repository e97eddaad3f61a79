"""The 4 kHz reflex controller (Heads Up!'s low level), ros2_control style: configure once from
YAML, activate, then `update(time, period)` from the physics loop, every step.

a = clip(a_ff + kp (e - e_set) + kd (edot - edot_set), 0, 1) per muscle, with the strain
set-points and feedforward activations coming from the 25 Hz voluntary controller.
"""
import numpy as np
from numba import njit


@njit(cache=True)
def reflex_activation(feedforward, strain, strain_rate, strain_setpoint, strain_rate_setpoint,
                      kp, kd, lead, out):
    for m in range(out.shape[0]):
        target = strain_setpoint[m] + strain_rate_setpoint[m] * lead
        a = feedforward[m] + kp[m] * (strain[m] - target) + kd[m] * (strain_rate[m] - strain_rate_setpoint[m])
        if a < 0.0:
            a = 0.0
        elif a > 1.0:
            a = 1.0
        out[m] = a


class ReflexController:
    """Stretch-reflex feedback around the voluntary set-points; owns the activation vector."""

    def __init__(self):
        self.state = 'unconfigured'

    def configure(self, muscle_names, strain, strain_rate, params):
        """Bind the muscles' state arrays (read every update) and read gains from `params`."""
        n = len(muscle_names)
        self.muscle_names = list(muscle_names)
        self.strain = strain
        self.strain_rate = strain_rate
        # gains and the latest command are rows of two arrays (the named attributes are views of them), as
        # the neck simulation's fused step kernel takes them
        self.gains = np.zeros((2, n))
        self.kp, self.kd = self.gains
        self.kp[:] = np.broadcast_to(np.asarray(params['kp'], dtype=float), (n,))
        self.kd[:] = np.broadcast_to(np.asarray(params['kd'], dtype=float), (n,))
        self.extrapolate = bool(params.get('extrapolate_setpoint', True))
        self.max_lead = 0.0
        self.command = np.zeros((3, n))
        self.feedforward, self.strain_setpoint, self.strain_rate_setpoint = self.command
        self.activation = np.zeros(n)
        self.command_time = 0.0
        self.saturated_low = 0
        self.saturated_high = 0
        self.state = 'inactive'
        return True

    def set_gains(self, kp=None, kd=None):
        if kp is not None:
            self.kp[:] = kp
        if kd is not None:
            self.kd[:] = kd

    def activate(self):
        self.state = 'active'
        return True

    def deactivate(self):
        self.activation[:] = 0.0
        self.state = 'inactive'
        return True

    def set_command(self, time, strain_setpoint, strain_rate_setpoint, feedforward, period=0.04):
        """Latest voluntary command (arrays in muscle order); `period` bounds the extrapolation."""
        self.strain_setpoint[:] = strain_setpoint
        self.strain_rate_setpoint[:] = strain_rate_setpoint
        self.feedforward[:] = feedforward
        self.command_time = time
        self.max_lead = period if self.extrapolate else 0.0

    def lead(self, time):
        """How far past the latest command the set-points are extrapolated at `time` (s, at most one period)."""
        return min(max(time - self.command_time, 0.0), self.max_lead)

    def update(self, time, period):
        """One reflex step; returns the activation vector (a view, updated in place)."""
        if self.state != 'active':
            self.activation[:] = 0.0
            return self.activation
        lead = self.lead(time)
        reflex_activation(self.feedforward, self.strain, self.strain_rate, self.strain_setpoint,
                          self.strain_rate_setpoint, self.kp, self.kd, lead, self.activation)
        return self.activation

    def diagnostics(self):
        """Summary numbers for a diagnostics topic."""
        err = self.strain - self.strain_setpoint
        return {
            'state': self.state,
            'mean_activation': float(self.activation.mean()),
            'max_activation': float(self.activation.max()),
            'saturated_high': int((self.activation >= 1.0).sum()),
            'saturated_low': int((self.activation <= 0.0).sum()),
            'max_abs_strain_error': float(np.abs(err).max()),
            'command_age_s': None,
        }
