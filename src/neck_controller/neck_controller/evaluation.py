"""Step-response measurements of the neck in simulation time, shared by the tests and the benchmark."""
import numpy as np

from .simulation import NeckSimulation

SETTLE_BAND_DEG = 2.0


def step_response(target_deg, duration=1.2, sample_dt=0.0025, rest=0.2, sim=None, **sim_kwargs):
    """From rest at the neutral target, step to `target_deg` (yaw, pitch, roll); record and measure.

    Returns a dict with time, target, actual euler (deg), error (deg), activations, and
    steady_state_error_deg (mean error over the last 0.1 s), settling_time_s (last time the error
    leaves the 2-degree band, measured from the step), overshoot_deg (largest excursion past the
    target along any moving axis), max/min activation and whether anything went non-finite.
    """
    sim = sim or NeckSimulation(**sim_kwargs)
    sim.set_target(0.0, 0.0, 0.0)
    sim.run_for(rest)
    start = sim.head_euler()
    target = np.asarray(target_deg, dtype=float)
    sim.set_target(*target)
    steps = int(round(sample_dt / sim.dt))
    n = int(round(duration / sample_dt))
    t, actual, error, acts = np.zeros(n), np.zeros((n, 3)), np.zeros(n), np.zeros((n, len(sim.muscles)))
    for k in range(n):
        sim.step(steps)
        t[k] = (k + 1) * sample_dt
        actual[k] = sim.head_euler()
        error[k] = sim.head_error_deg()
        acts[k] = sim.activation
    return dict(time=t, target=target, start=start, actual=actual, error=error, activation=acts,
                muscle_names=list(sim.muscles.names), **measure(t, target, start, actual, error, acts))


def measure(t, target, start, actual, error, acts):
    tail = t >= t[-1] - 0.1
    outside = np.where(error > SETTLE_BAND_DEG)[0]
    if len(outside) == 0:
        settle = 0.0
    elif outside[-1] + 1 < len(t):
        settle = float(t[outside[-1] + 1])
    else:
        settle = float('inf')
    delta = target - start
    over = [np.max(np.sign(delta[i]) * (actual[:, i] - target[i])) for i in range(3) if abs(delta[i]) > 1.0]
    return dict(steady_state_error_deg=float(error[tail].mean()), settling_time_s=settle,
                overshoot_deg=float(max([0.0] + over)), max_activation=float(acts.max()),
                min_activation=float(acts.min()), finite=bool(np.isfinite(actual).all() and np.isfinite(acts).all()))


def push_response(force=(0.0, 100.0, 0.0), push_duration=0.1, settle_time=1.5, sample_dt=0.0025, sim=None):
    """Hold neutral, push the skull, and measure the largest deviation and the time back within 2 deg."""
    sim = sim or NeckSimulation()
    sim.set_target(0.0, 0.0, 0.0)
    sim.run_for(0.3)
    sim.apply_external_force(force, duration=push_duration)
    steps = int(round(sample_dt / sim.dt))
    n = int(round(settle_time / sample_dt))
    t, err, actual = np.zeros(n), np.zeros(n), np.zeros((n, 3))
    for k in range(n):
        sim.step(steps)
        t[k] = (k + 1) * sample_dt
        err[k] = sim.head_error_deg()
        actual[k] = sim.head_euler()
    outside = np.where(err > SETTLE_BAND_DEG)[0]
    recover = float(t[outside[-1] + 1]) if len(outside) and outside[-1] + 1 < n else (0.0 if not len(outside) else float('inf'))
    return dict(time=t, error=err, actual=actual, max_deviation_deg=float(err.max()), recovery_time_s=recover,
                final_error_deg=float(err[-40:].mean()), force_n=list(force), push_duration_s=push_duration)


def gravity_hold(duration=2.0, sim=None):
    """Neutral target from the all-zero posture: the largest head error after the first 0.25 s."""
    sim = sim or NeckSimulation()
    sim.set_target(0.0, 0.0, 0.0)
    sim.run_for(0.25)
    worst = 0.0
    for _ in range(int(duration / 0.05)):
        sim.run_for(0.05)
        worst = max(worst, sim.head_error_deg())
    return dict(max_error_deg=worst, final_euler_deg=sim.head_euler().tolist())
