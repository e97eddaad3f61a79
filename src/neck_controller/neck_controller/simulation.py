"""A ROS-free head-neck simulation: MuJoCo skeleton + numba Hill muscles + reflex (every 4 kHz
physics step) + voluntary controller (every 1/25 s of simulation time).

The simulator node will own one of these; tests and the benchmark use it directly.
"""
import numpy as np
from numba import njit

from .model import build_neck
from .muscles import apply_muscle_forces, muscle_state
from .posture import euler_to_matrix, matrix_to_euler, matrix_to_quat
from .reflex import ReflexController, reflex_activation
from .voluntary import VoluntaryController


@njit(cache=True)
def sense_reflex_actuate(site_xpos, xipos, xfrc, first, inv_dt, lead, site_ids, site_body, start, hill, state,
                         command, gains, activation):
    """One 4 kHz step after `mj_step1`: muscle state, reflex activation, Hill tensions into `xfrc`. The
    arrays are `HillMuscles.hill` / `.state` and `ReflexController.command` / `.gains` (one call instead of
    three: at 4 kHz the dispatch of each numba call is a fair part of the loop)."""
    muscle_state(site_xpos, site_ids, start, hill[0], inv_dt, first, state[0], state[1], state[2], state[3])
    reflex_activation(command[0], state[2], state[3], command[1], command[2], gains[0], gains[1], lead, activation)
    apply_muscle_forces(activation, state[0], state[1], state[2], state[3], hill[1], hill[2], hill[3], hill[4],
                        hill[5], hill[6], site_xpos, site_ids, site_body, start, xipos, xfrc, state[4])


class NeckSimulation:
    def __init__(self, controller_cfg=None, model_cfg=None, muscle_cfg=None, network=None, feedforward_fn=None,
                 voluntary=True):
        import mujoco
        from neuroface.paths import load_config
        self._mj = mujoco
        neck = build_neck(model_cfg, muscle_cfg)
        self.spec, self.model, self.muscles = neck.spec, neck.model, neck.muscles
        self.data = mujoco.MjData(self.model)
        self.cfg = controller_cfg or load_config('neck/controller.yaml')
        self.reflex = ReflexController()
        self.reflex.configure(self.muscles.names, self.muscles.strain, self.muscles.strain_rate, self.cfg['reflex'])
        self.reflex.activate()
        self.voluntary = None
        if voluntary:
            self.voluntary = VoluntaryController()
            self.voluntary.configure(self.model, self.muscles, self.spec.rotation_share, self.cfg['voluntary'],
                                     network=network, feedforward_fn=feedforward_fn)
            self.voluntary.activate()
        self.dt = self.model.opt.timestep
        self.skull_id = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, 'skull')
        self.step_count = 0
        self._vol_every = int(round(1.0 / (self.cfg['voluntary']['rate_hz'] * self.dt)))
        self._external = np.zeros(6)
        self._external_until = -1.0
        mujoco.mj_forward(self.model, self.data)

    # ---- commands ----
    def set_target(self, yaw=0.0, pitch=0.0, roll=0.0, quaternion=None, degrees=True):
        """Desired head orientation: yaw/pitch/roll (intrinsic z-y-x; pitch + = nose down, roll + = right ear down)."""
        if quaternion is not None:
            self.voluntary.set_target(quaternion=quaternion)
        else:
            ypr = np.array([yaw, pitch, roll], dtype=float)
            self.voluntary.set_target(np.deg2rad(ypr) if degrees else ypr)

    def apply_external_force(self, force, torque=(0.0, 0.0, 0.0), duration=0.1):
        """Push the skull (world-frame force at its COM, N; torque N m) for `duration` seconds."""
        self._external[:3] = force
        self._external[3:] = torque
        self._external_until = self.data.time + duration

    # ---- loop ----
    def step(self, n=1, reflex_update=None):
        """`n` physics steps. `reflex_update(time, period)` -> activations is called every step; by
        default this simulation's reflex controller, fused with the muscles into one kernel call."""
        mj, m, d = self._mj, self.model, self.data
        muscles, reflex, vol = self.muscles, self.reflex, self.voluntary
        if reflex_update is None and reflex.state != 'active':
            reflex_update = reflex.update          # an inactive reflex gives zero activation: the slow path does that
        dt = self.dt
        # MjData's arrays are fixed buffers for its lifetime: take the views once, not at every step
        site_xpos, xipos, xfrc = d.site_xpos, d.xipos, d.xfrc_applied
        done = 0
        while done < n:
            if vol is not None and self.step_count % self._vol_every == 0:
                e_set, edot_set, a_ff = vol.update(d.time, vol.period, d.qpos, d.qvel)
                reflex.set_command(d.time, e_set, edot_set, a_ff, vol.period)
            # steps up to the next voluntary tick (or to n)
            chunk = min(n - done, self._vol_every - self.step_count % self._vol_every) if vol is not None else n - done
            pushed = d.time < self._external_until
            for _ in range(chunk):
                mj.mj_step1(m, d)
                if reflex_update is None:
                    sense_reflex_actuate(site_xpos, xipos, xfrc, muscles._first, muscles._inv_dt, reflex.lead(d.time),
                                         muscles.site_ids, muscles.site_body, muscles.start, muscles.hill,
                                         muscles.state, reflex.command, reflex.gains, reflex.activation)
                    muscles._first = False
                else:
                    muscles.sense(d)
                    muscles.actuate(d, reflex_update(d.time, dt))
                if pushed and d.time < self._external_until:
                    xfrc[self.skull_id] += self._external
                mj.mj_step2(m, d)
            self.step_count += chunk
            done += chunk

    def run_for(self, seconds):
        self.step(int(round(seconds / self.dt)))

    # ---- state ----
    @property
    def time(self):
        return self.data.time

    @property
    def activation(self):
        return self.reflex.activation

    def head_matrix(self):
        return self.data.xmat[self.skull_id].reshape(3, 3).copy()

    def head_orientation(self):
        """Skull orientation quaternion (w, x, y, z) relative to the upright neutral head."""
        return matrix_to_quat(self.head_matrix())

    def head_euler(self, degrees=True):
        ypr = matrix_to_euler(self.head_matrix())
        return np.rad2deg(ypr) if degrees else ypr

    def joint_state(self):
        """(names, position rad, velocity rad/s) of the 24 neck joints."""
        return list(self.spec.joint_names), self.data.qpos.copy(), self.data.qvel.copy()

    def head_error_deg(self):
        """Angle (deg) between the actual and the commanded head orientation."""
        r_t = euler_to_matrix(self.voluntary.target)
        e = r_t @ self.head_matrix().T
        return float(np.rad2deg(np.arccos(np.clip((np.trace(e) - 1.0) / 2.0, -1.0, 1.0))))
