"""Face benchmark: tissue solve ms/frame (warm-started, per video frame), render ms/frame at 256x256 and
640x480, solve+render frames/s (median of 3 rounds of 30 frames; by wall clock and by the process's CPU
time), node count, for the full head and for the face mask alone in the same run; the reduced face's step,
step + render and distance from the full solve (`reduced`).  Prints one JSON object
(--json); run it on one core (`taskset -c 0`)."""
import argparse
import json
import os
import time

os.environ.setdefault('NUMBA_NUM_THREADS', '1')
os.environ.setdefault('OMP_NUM_THREADS', '1')
os.environ.setdefault('OPENBLAS_NUM_THREADS', '1')

import numpy as np


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--json', action='store_true', help='print only the JSON object')
    parser.add_argument('--frames', type=int, default=60)
    parser.add_argument('--distance-samples', type=int, default=12,
                        help='sampler draws on which the reduced face is compared with a 200-iteration settle')
    args = parser.parse_args()
    from face_sim.muscles import N_ACTUATORS, neutral_activation
    from face_sim.renderer import FaceRenderer
    from face_sim.tissue import FaceModel
    model = FaceModel()
    rng = np.random.default_rng(0)
    # a smooth random activation trajectory at video rate
    keys = rng.uniform(0, 1, (args.frames // 10 + 2, N_ACTUATORS)) * (rng.uniform(size=(args.frames // 10 + 2, N_ACTUATORS)) < 0.3)
    keys[:, -2:] = 0.5
    t = np.arange(args.frames) / 10.0
    trajectory = np.stack([np.interp(t, np.arange(len(keys)), keys[:, j]) for j in range(N_ACTUATORS)], 1)
    model.step(neutral_activation())
    solve = []
    for a in trajectory:
        t0 = time.perf_counter()
        model.step(a)
        solve.append(time.perf_counter() - t0)
    result = {'surface_nodes': model.n_surface, 'tissue_nodes': model.n_free, 'dof': 3 * model.n_free,
              'springs': int(len(model.spring_i)), 'step_solver': model.step_solver,
              'iterations_per_frame': model.frame_iterations,
              'solve_ms_median': round(1e3 * float(np.median(solve)), 2),
              'solve_ms_p90': round(1e3 * float(np.percentile(solve, 90)), 2)}
    # the full head (config/face/head.yaml) and the face mask alone, timed in the same run
    from face_sim.head_scene import load_head_config
    variants = {'': dict(load_head_config(), enabled=True), '_face_only': dict(load_head_config(), enabled=False)}
    for suffix, head in variants.items():
        for w, h in ((256, 256), (640, 480)):
            renderer = FaceRenderer(w, h, model=model, head_config=head)
            renderer.render()
            times = []
            for _ in range(20):
                t0 = time.perf_counter()
                renderer.render()
                times.append(time.perf_counter() - t0)
            result[f'render_ms_{w}x{h}{suffix}_median'] = round(1e3 * float(np.median(times)), 2)
    # solve + render, alternating the two variants in rounds so that load on a shared machine hits both alike
    renderers = {suffix: FaceRenderer(256, 256, model=model, head_config=head) for suffix, head in variants.items()}
    # also by this process's CPU time (GL's llvmpipe threads included): on a machine shared with other
    # work, what one core of its own would give
    rates = {suffix: [] for suffix in variants}
    cpu_rates = {suffix: [] for suffix in variants}
    for _ in range(3):
        for suffix, renderer in renderers.items():
            t0, c0 = time.perf_counter(), time.process_time()
            for a in trajectory[:30]:
                model.step(a)
                renderer.render()
            rates[suffix].append(30 / (time.perf_counter() - t0))
            cpu_rates[suffix].append(30 / (time.process_time() - c0))
    for suffix in variants:
        result[f'solve_render_fps_256{suffix}'] = round(float(np.median(rates[suffix])), 1)
        result[f'solve_render_fps_256{suffix}_cpu_time'] = round(float(np.median(cpu_rates[suffix])), 1)
    result['full_head_over_face_only_fps'] = round(result['solve_render_fps_256'] / result['solve_render_fps_256_face_only'], 3)
    result['reduced'] = reduced_figures(model, trajectory, args.distance_samples)
    print(json.dumps(result))


def reduced_figures(model, trajectory, samples):
    """The reduced face (the live graph's default, face_sim.reduced_face): step ms and step + render frames/s
    on the same trajectory, its fit's held-out distance from the full solve (from the file), and the distance
    here on `samples` draws of the training sampler (seed 4242), each settled 200 iterations from rest."""
    from face_controller.expressions import ExpressionSampler
    from face_controller.reduced_face_fit import distance_report
    from face_sim.muscles import ACTUATOR_NAMES, MUSCLE_NAMES
    from face_sim.reduced_face import ReducedFace
    from face_sim.renderer import FaceRenderer
    reduced = ReducedFace(model)
    renderer = FaceRenderer(256, 256, model=reduced)
    steps, rates = [], []
    for _ in range(3):
        t0 = time.perf_counter()
        for a in trajectory[:30]:
            t1 = time.perf_counter()
            reduced.step(a)
            steps.append(time.perf_counter() - t1)
            renderer.render()
        rates.append(30 / (time.perf_counter() - t0))
    sampler = ExpressionSampler(ACTUATOR_NAMES, MUSCLE_NAMES)
    draws = [sampler.sample(np.random.default_rng([4242, i]), sampler.label_of(i, 1))[0] for i in range(samples)]
    skins = []
    for a in draws:
        model.reset()
        skins.append(model.settle(a, max_iterations=200).copy())
    model.reset()
    d = distance_report(reduced, draws, skins)
    return {'step_ms_median': round(1e3 * float(np.median(steps)), 3),
            'step_render_fps_256': round(float(np.median(rates)), 1),
            'fit_held_out_mm': reduced.info.get('held_out'),
            'distance_to_200_iteration_settle_mm': {'samples': samples, 'node_median': round(d['node_median_mm'], 3),
                                                    'node_p99_median': round(d['node_p99_mm_median'], 3),
                                                    'node_max_median': round(d['node_max_mm_median'], 3),
                                                    'node_max_max': round(d['node_max_mm_max'], 3)}}


if __name__ == '__main__':
    main()
