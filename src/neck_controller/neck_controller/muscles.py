"""Hill-type neck muscles (thesis A.3, A.4) routed through via-point sites, in numba.

Lengths and velocities come from the site positions each physics step; tensions are applied as
equal and opposite forces at the ends of every path segment through `MjData.xfrc_applied`, so the
generalised force is exactly -(dl/dq)^T f, the moment-arm map P(q) of A.1.
"""
import numpy as np
from numba import njit

from .model import MuscleSpec  # noqa: F401  (documentation: the specs these arrays come from)


@njit(cache=True, fastmath=False)
def path_lengths(site_xpos, site_ids, start, out):
    for m in range(start.shape[0] - 1):
        total = 0.0
        for k in range(start[m], start[m + 1] - 1):
            a = site_ids[k]
            b = site_ids[k + 1]
            dx = site_xpos[b, 0] - site_xpos[a, 0]
            dy = site_xpos[b, 1] - site_xpos[a, 1]
            dz = site_xpos[b, 2] - site_xpos[a, 2]
            total += np.sqrt(dx * dx + dy * dy + dz * dz)
        out[m] = total


@njit(cache=True)
def muscle_state(site_xpos, site_ids, start, l0, inv_dt, first, length, length_rate, strain, strain_rate):
    """Length, velocity (backward difference over one physics step), strain and strain rate."""
    n = start.shape[0] - 1
    for m in range(n):
        total = 0.0
        for k in range(start[m], start[m + 1] - 1):
            a = site_ids[k]
            b = site_ids[k + 1]
            dx = site_xpos[b, 0] - site_xpos[a, 0]
            dy = site_xpos[b, 1] - site_xpos[a, 1]
            dz = site_xpos[b, 2] - site_xpos[a, 2]
            total += np.sqrt(dx * dx + dy * dy + dz * dz)
        rate = 0.0 if first else (total - length[m]) * inv_dt
        length[m] = total
        length_rate[m] = rate
        strain[m] = (total - l0[m]) / l0[m]
        strain_rate[m] = rate / l0[m]


@njit(cache=True, inline='always')
def hill_tension(a, l, ldot, e, edot, k_max, l_m, v_m, ks, kc, kd):
    f_l = k_max * (l - l_m)
    if f_l < 0.0:
        f_l = 0.0
    f_v = 1.0 + min(ldot, 0.0) / v_m
    if f_v < 0.0:
        f_v = 0.0
    f_p = ks * (np.exp(kc * e) - 1.0) + kd * edot
    if f_p < 0.0:
        f_p = 0.0
    return a * f_l * f_v + f_p


@njit(cache=True)
def apply_muscle_forces(activation, length, length_rate, strain, strain_rate,
                        k_max, l_m, v_m, ks, kc, kd,
                        site_xpos, site_ids, site_body, start, xipos, xfrc, tension):
    """Tension per muscle, accumulated as body wrenches (at each body's COM) into xfrc."""
    xfrc[:, :] = 0.0
    for m in range(start.shape[0] - 1):
        f = hill_tension(activation[m], length[m], length_rate[m], strain[m], strain_rate[m],
                         k_max[m], l_m[m], v_m[m], ks[m], kc[m], kd[m])
        tension[m] = f
        for k in range(start[m], start[m + 1] - 1):
            ba = site_body[k]
            bb = site_body[k + 1]
            if ba == bb:
                continue
            a = site_ids[k]
            b = site_ids[k + 1]
            dx = site_xpos[b, 0] - site_xpos[a, 0]
            dy = site_xpos[b, 1] - site_xpos[a, 1]
            dz = site_xpos[b, 2] - site_xpos[a, 2]
            inv = f / max(np.sqrt(dx * dx + dy * dy + dz * dz), 1e-9)
            fx = dx * inv
            fy = dy * inv
            fz = dz * inv
            # point a is pulled toward b (+f u), point b toward a (-f u)
            for body, site, sgn in ((ba, a, 1.0), (bb, b, -1.0)):
                rx = site_xpos[site, 0] - xipos[body, 0]
                ry = site_xpos[site, 1] - xipos[body, 1]
                rz = site_xpos[site, 2] - xipos[body, 2]
                gx = sgn * fx
                gy = sgn * fy
                gz = sgn * fz
                xfrc[body, 0] += gx
                xfrc[body, 1] += gy
                xfrc[body, 2] += gz
                xfrc[body, 3] += ry * gz - rz * gy
                xfrc[body, 4] += rz * gx - rx * gz
                xfrc[body, 5] += rx * gy - ry * gx



class HillMuscles:
    """The muscle set of one model: routing arrays, Hill parameters and per-step state."""

    def __init__(self, spec, model):
        import mujoco
        self.names = spec.muscle_names
        self.layers = [m.layer for m in spec.muscles]
        n = len(spec.muscles)
        ids, bodies, start = [], [], [0]
        for muscle in spec.muscles:
            for k, (body, _) in enumerate(muscle.points):
                ids.append(mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, f'{muscle.name}_{k}'))
                bodies.append(mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, body))
            start.append(len(ids))
        self.site_ids = np.array(ids, dtype=np.int64)
        self.site_body = np.array(bodies, dtype=np.int64)
        self.start = np.array(start, dtype=np.int64)
        self.f_max = np.array([m.f_max for m in spec.muscles])
        # resting length: path length at the all-zero posture
        data = mujoco.MjData(model)
        data.qpos[:] = 0.0
        mujoco.mj_kinematics(model, data)
        rest = np.zeros(n)
        path_lengths(data.site_xpos, self.site_ids, self.start, rest)
        hill = [m.hill for m in spec.muscles]
        # parameters and state are rows of two arrays (the named attributes are views of them), so the
        # fused 4 kHz kernel (`sense_reflex_actuate`) takes a handful of arguments, not twenty
        self.hill = np.zeros((7, n))
        self.l0, self.k_max, self.l_m, self.v_m, self.ks, self.kc, self.kd = self.hill
        self.l0[:] = rest * np.array([h['resting_length_scale'] for h in hill])
        self.l_m[:] = self.l0 * np.array([h['l_m_ratio'] for h in hill])
        self.k_max[:] = self.f_max / (self.l0 - self.l_m)
        self.v_m[:] = self.l0 * np.array([h['v_m_per_l0'] for h in hill])
        self.ks[:] = self.f_max * np.array([h['passive_ks_per_fmax'] for h in hill])
        self.kc[:] = np.array([h['passive_kc'] for h in hill], dtype=float)
        self.kd[:] = self.f_max * np.array([h['passive_kd_per_fmax'] for h in hill])
        self.state = np.zeros((5, n))
        self.length, self.length_rate, self.strain, self.strain_rate, self.tension = self.state
        self._first = True
        self._inv_dt = 1.0 / model.opt.timestep

    def __len__(self):
        return len(self.names)

    def reset(self):
        self._first = True

    def sense(self, data):
        """Update length, velocity, strain, strain rate from `data.site_xpos`."""
        muscle_state(data.site_xpos, self.site_ids, self.start, self.l0, self._inv_dt, self._first,
                     self.length, self.length_rate, self.strain, self.strain_rate)
        self._first = False

    def actuate(self, data, activation):
        """Hill tensions for `activation` written to `data.xfrc_applied` (overwrites it)."""
        apply_muscle_forces(activation, self.length, self.length_rate, self.strain, self.strain_rate,
                            self.k_max, self.l_m, self.v_m, self.ks, self.kc, self.kd,
                            data.site_xpos, self.site_ids, self.site_body, self.start,
                            data.xipos, data.xfrc_applied, self.tension)

    def strains_at(self, model, data, qpos):
        """Strain of every muscle at posture `qpos` (uses `data` as scratch)."""
        import mujoco
        data.qpos[:] = qpos
        mujoco.mj_kinematics(model, data)
        out = np.zeros(len(self.names))
        path_lengths(data.site_xpos, self.site_ids, self.start, out)
        return (out - self.l0) / self.l0

    def lengths_at(self, model, data, qpos):
        import mujoco
        data.qpos[:] = qpos
        mujoco.mj_kinematics(model, data)
        out = np.zeros(len(self.names))
        path_lengths(data.site_xpos, self.site_ids, self.start, out)
        return out

    def moment_arms(self, model, data, qpos, step=1e-5):
        """P(q) = -dl/dq (n_dof x n_muscles), metres per radian, by central differences."""
        q = np.array(qpos, dtype=float)
        arms = np.zeros((model.nv, len(self.names)))
        for j in range(model.nv):
            q[j] += step
            up = self.lengths_at(model, data, q)
            q[j] -= 2 * step
            down = self.lengths_at(model, data, q)
            q[j] += step
            arms[j] = -(up - down) / (2 * step)
        return arms
