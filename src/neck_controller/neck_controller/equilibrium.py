"""Static-equilibrium muscle activations for a posture: the training targets of the voluntary
controller's network (Heads Up!: the networks learn from data the model itself generates).

At rest (qdot = 0) the joint torques must balance: gravity = joint springs (A.2) + P(q) f_m(a),
with f_m = a F_l(l) F_v(0) + f_P(e) (A.3, A.4). Solved as bounded least squares over a in [0, 1]
with a small pull toward a baseline tone, which keeps some co-contraction for the reflex to use.
"""
import numpy as np


def equilibrium_activations(model, data, muscles, qpos, tone=0.05, regularisation=3e-3, qvel=None):
    """(activations, torque residual in N m, strains) holding `qpos` against gravity.

    With `qvel` the balance is taken at that joint velocity (qacc = 0): Coriolis and joint damping
    enter through MuJoCo's bias and passive forces, the muscles' force-velocity factor F_v and their
    passive damping through the lengthening rates -P^T qvel. Without it, qvel = 0 (static)."""
    import mujoco
    from scipy.optimize import lsq_linear
    arms = muscles.moment_arms(model, data, qpos)
    data.qpos[:] = qpos
    data.qvel[:] = 0.0 if qvel is None else qvel
    data.xfrc_applied[:] = 0.0
    data.qfrc_applied[:] = 0.0
    mujoco.mj_forward(model, data)
    length = muscles.lengths_at(model, data, qpos)
    strain = (length - muscles.l0) / muscles.l0
    f_l = np.maximum(0.0, muscles.k_max * (length - muscles.l_m))
    if qvel is None:
        f_p = np.maximum(0.0, muscles.ks * (np.exp(muscles.kc * strain) - 1.0))
    else:
        rate = -arms.T @ np.asarray(qvel, dtype=float)           # dl/dt = -P^T qdot
        f_p = np.maximum(0.0, muscles.ks * (np.exp(muscles.kc * strain) - 1.0) + muscles.kd * rate / muscles.l0)
        f_l = f_l * np.maximum(0.0, 1.0 + np.minimum(rate, 0.0) / muscles.v_m)
    need = data.qfrc_bias - data.qfrc_passive - arms @ f_p     # torque the contractile part must supply
    a_mat = arms * f_l[None, :]
    n = len(f_l)
    w = np.sqrt(regularisation)
    lhs = np.vstack([a_mat, w * np.eye(n)])
    rhs = np.concatenate([need, w * np.full(n, tone)])
    sol = lsq_linear(lhs, rhs, bounds=(0.0, 1.0), method='bvls')
    activation = np.clip(sol.x, 0.0, 1.0)
    residual = a_mat @ activation - need
    return activation, residual, strain
