"""Neck benchmark: real-time factor of physics + Hill muscles + reflex at 4 kHz on one core, and
step-response tracking over a fixed set of head targets, a push and a gravity hold, for each voluntary
controller (config voluntary.controller: state_network, posture_map) side by side; prints one JSON
object (top-level figures: the configured default), writes PNG plots per controller.

    python benchmarks/neck.py --json [--plots out/neck/] [--controllers state_network,posture_map]
"""
import argparse
import json
import os
import statistics
import sys
import time

os.environ.setdefault('NUMBA_NUM_THREADS', '1')
os.environ.setdefault('OMP_NUM_THREADS', '1')

TARGETS = {                      # name -> (yaw, pitch, roll) degrees
    'yaw_+60': (60, 0, 0), 'yaw_-60': (-60, 0, 0),
    'pitch_+40': (0, 40, 0), 'pitch_-40': (0, -40, 0),
    'roll_+30': (0, 0, 30), 'roll_-30': (0, 0, -30),
    'combo_30_-20_15': (30, -20, 15), 'combo_-45_25_-20': (-45, 25, -20),
}


def controller_config(kind):
    import copy
    from neuroface.paths import load_config
    cfg = copy.deepcopy(load_config('neck/controller.yaml'))
    cfg['voluntary']['controller'] = kind
    return cfg


def real_time_factor(runs, seconds, controllers):
    """Median RTF of the 4 kHz loop without the 25 Hz voluntary controller, and with each controller;
    the runs alternate between them so that a change in machine load falls on all alike."""
    import numpy as np
    from neck_controller.simulation import NeckSimulation
    sims = {'reflex_loop': NeckSimulation(voluntary=False)}
    n_muscles = len(sims['reflex_loop'].muscles)
    sims['reflex_loop'].reflex.set_command(0.0, np.zeros(n_muscles), np.zeros(n_muscles), np.full(n_muscles, 0.05))
    for kind in controllers:
        sims[kind] = NeckSimulation(controller_cfg=controller_config(kind))
        sims[kind].set_target(30.0, -10.0, 10.0)   # the voluntary controller plans and moves while timed
    factors = {label: [] for label in sims}
    for sim in sims.values():
        sim.step(400)                 # warm up (numba dispatch, caches)
    n = int(round(seconds / sims['reflex_loop'].dt))
    for _ in range(runs):
        for label, sim in sims.items():
            t0 = time.perf_counter()
            sim.step(n)
            factors[label].append(seconds / (time.perf_counter() - t0))
    return {label: (statistics.median(f), f) for label, f in factors.items()}


def plot_step(name, res, path):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    import numpy as np
    fig, axes = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True, gridspec_kw=dict(height_ratios=[1.2, 1]))
    t = res['time']
    for i, (axis, color) in enumerate(zip(('yaw', 'pitch', 'roll'), ('C0', 'C1', 'C2'))):
        axes[0].plot(t, res['actual'][:, i], color=color, label=f'{axis} actual')
        axes[0].plot([0, t[-1]], [res['target'][i]] * 2, color=color, ls='--', lw=1, label=f'{axis} target')
    axes[0].set_ylabel('head angle (deg)')
    axes[0].set_title(f'{name}: ss error {res["steady_state_error_deg"]:.2f} deg, settle {res["settling_time_s"]:.3f} s, '
                      f'overshoot {res["overshoot_deg"]:.2f} deg')
    axes[0].legend(ncol=3, fontsize=7)
    acts = res['activation']
    top = np.argsort(-acts.max(0))[:10]
    for j in top:
        axes[1].plot(t, acts[:, j], lw=1, label=res['muscle_names'][j])
    axes[1].plot(t, acts.mean(1), color='k', lw=2, label='mean (72)')
    axes[1].set_ylim(0, 1.02)
    axes[1].set_ylabel('activation')
    axes[1].set_xlabel('time since step (s, simulation)')
    axes[1].legend(ncol=2, fontsize=6)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def stream_tracking(cfg, seconds=4.0, fps=30.0):
    """A head target every 1/30 s, as a video gives (yaw 25 deg at .4 Hz, pitch 12 at .55 Hz, roll 10 at .3 Hz):
    the angle between the head and its latest target, median and 90th percentile over the last 3 s (deg)."""
    import numpy as np
    from neck_controller.simulation import NeckSimulation
    sim = NeckSimulation(controller_cfg=cfg)
    sim.set_target(0.0, 0.0, 0.0)
    sim.run_for(0.3)
    errors = []
    for k in range(int(seconds * fps)):
        t = k / fps
        sim.set_target(25.0 * np.sin(2 * np.pi * 0.4 * t), 12.0 * np.sin(2 * np.pi * 0.55 * t + 1.0),
                       10.0 * np.sin(2 * np.pi * 0.3 * t + 2.0))
        sim.run_for(1.0 / fps)
        if t >= 1.0:
            errors.append(sim.head_error_deg())
    return {'median_error_deg': round(float(np.median(errors)), 3),
            'p90_error_deg': round(float(np.percentile(errors, 90)), 3)}


def controller_figures(kind, plots_dir):
    from neck_controller.evaluation import gravity_hold, push_response, step_response
    from neck_controller.simulation import NeckSimulation
    cfg = controller_config(kind)
    os.makedirs(plots_dir, exist_ok=True)
    tracking, plots = {}, []
    for name, target in TARGETS.items():
        res = step_response(target, controller_cfg=cfg)
        path = os.path.join(plots_dir, f'step_{name}.png')
        plot_step(f'{kind} {name}', res, path)
        plots.append(path)
        tracking[name] = {'target_deg': list(target), 'steady_state_error_deg': round(res['steady_state_error_deg'], 3),
                          'settling_time_s': res['settling_time_s'], 'overshoot_deg': round(res['overshoot_deg'], 3),
                          'activation_range': [round(res['min_activation'], 3), round(res['max_activation'], 3)],
                          'finite': res['finite']}
    hold = gravity_hold(sim=NeckSimulation(controller_cfg=cfg))
    push = push_response(sim=NeckSimulation(controller_cfg=cfg))
    stream = stream_tracking(cfg)
    return {
        'target_stream_30fps': stream,
        'tracking': tracking,
        'worst': {
            'steady_state_error_deg': max(v['steady_state_error_deg'] for v in tracking.values()),
            'settling_time_s': max(v['settling_time_s'] for v in tracking.values()),
            'overshoot_deg': max(v['overshoot_deg'] for v in tracking.values()),
        },
        'gravity_hold_max_error_deg': round(hold['max_error_deg'], 3),
        'push': {k: (round(v, 3) if isinstance(v, float) else v) for k, v in push.items()
                 if k in ('force_n', 'push_duration_s', 'max_deviation_deg', 'recovery_time_s', 'final_error_deg')},
        'plots': plots,
    }


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--json', action='store_true', help='print one JSON object (the default output anyway)')
    parser.add_argument('--plots', default='out/neck/', help='folder for the step-response PNGs (one folder per controller)')
    parser.add_argument('--runs', type=int, default=5, help='timing runs for the median real-time factor')
    parser.add_argument('--seconds', type=float, default=1.0, help='simulated seconds per timing run')
    parser.add_argument('--controllers', default='state_network,posture_map',
                        help='comma-separated voluntary controllers to measure side by side')
    args = parser.parse_args(argv)
    try:
        import numba
        numba.set_num_threads(1)
    except Exception:
        pass
    from neuroface.paths import load_config
    default = load_config('neck/controller.yaml')['voluntary'].get('controller', 'posture_map')
    controllers = [c.strip() for c in args.controllers.split(',') if c.strip()]
    rtf = real_time_factor(args.runs, args.seconds, controllers)
    figures = {}
    for kind in controllers:
        figures[kind] = {'real_time_factor_with_voluntary_25hz': round(rtf[kind][0], 2),
                         'real_time_factor_runs': [round(f, 2) for f in rtf[kind][1]],
                         **controller_figures(kind, os.path.join(args.plots, kind))}
    side = {
        'worst_steady_state_error_deg': {k: v['worst']['steady_state_error_deg'] for k, v in figures.items()},
        'worst_settling_time_s': {k: v['worst']['settling_time_s'] for k, v in figures.items()},
        'worst_overshoot_deg': {k: v['worst']['overshoot_deg'] for k, v in figures.items()},
        'push_max_deviation_deg': {k: v['push']['max_deviation_deg'] for k, v in figures.items()},
        'push_recovery_time_s': {k: v['push']['recovery_time_s'] for k, v in figures.items()},
        'gravity_hold_max_error_deg': {k: v['gravity_hold_max_error_deg'] for k, v in figures.items()},
        'target_stream_30fps_median_error_deg': {k: v['target_stream_30fps']['median_error_deg']
                                                 for k, v in figures.items()},
        'target_stream_30fps_p90_error_deg': {k: v['target_stream_30fps']['p90_error_deg'] for k, v in figures.items()},
        'real_time_factor_with_voluntary_25hz': {k: v['real_time_factor_with_voluntary_25hz'] for k, v in figures.items()},
    }
    out = {
        'benchmark': 'neck',
        'physics_rate_hz': 4000,
        'muscles': len(step_response_muscles()),
        'dof': 24,
        'default_controller': default,
        'real_time_factor_physics_muscles_reflex': round(rtf['reflex_loop'][0], 2),
        'real_time_factor_runs': [round(f, 2) for f in rtf['reflex_loop'][1]],
        'side_by_side': side,
        'controllers': figures,
    }
    if default in figures:     # the figures earlier versions printed at the top level: the default's
        chosen = figures[default]
        out.update({k: chosen[k] for k in ('real_time_factor_with_voluntary_25hz', 'tracking', 'worst',
                                          'gravity_hold_max_error_deg', 'push', 'plots')})
    json.dump(out, sys.stdout)
    sys.stdout.write('\n')
    return 0


def step_response_muscles():
    from neck_controller.model import build_neck
    return build_neck().muscles.names


if __name__ == '__main__':
    sys.exit(main())
