"""Head-neck musculoskeletal system (issue 5): model, muscles, reflex law, controllers, training."""
import os

os.environ.setdefault('NUMBA_NUM_THREADS', '1')

import numpy as np
import pytest

from neck_controller.evaluation import gravity_hold, push_response, step_response
from neck_controller.model import build_neck
from neck_controller.reflex import ReflexController
from neck_controller.simulation import NeckSimulation


@pytest.fixture(scope='module')
def built():
    neck = build_neck()
    return neck.spec, neck.model, neck.muscles


def test_model_has_24_dof_9_links_and_72_layered_muscles(built):
    spec, model, muscles = built
    assert model.nq == 24 and model.nv == 24
    assert [model.body(i).name for i in range(1, model.nbody)] == ['base', 'C7', 'C6', 'C5', 'C4', 'C3', 'C2', 'C1', 'skull']
    assert 'C4_flexion' in spec.joint_names and 'skull_axial_rotation' in spec.joint_names
    assert len(muscles) == 72
    assert {'sternocleidomastoid_sternal_L', 'splenius_capitis_R'} <= set(muscles.names)
    assert set(muscles.layers) == {'deep', 'intermediate', 'superficial'}
    assert model.opt.timestep == pytest.approx(0.00025)
    assert np.all(model.jnt_stiffness > 0) and np.all(model.dof_damping > 0)
    assert np.any(model.qpos_spring != 0)          # natural resting angles (A.2)


def test_applied_muscle_forces_equal_moment_arms_times_tension(built):
    import mujoco
    spec, model, muscles = built
    data = mujoco.MjData(model)
    data.qpos[:] = np.random.default_rng(1).uniform(-0.1, 0.1, model.nq)
    arms = muscles.moment_arms(model, data, data.qpos.copy())
    mujoco.mj_forward(model, data)
    muscles.reset()
    muscles.sense(data)
    muscles.actuate(data, np.random.default_rng(2).uniform(0, 1, len(muscles)))
    qfrc = np.zeros(model.nv)
    for b in range(model.nbody):
        mujoco.mj_applyFT(model, data, data.xfrc_applied[b, :3].copy(), data.xfrc_applied[b, 3:].copy(),
                          data.xipos[b].copy(), b, qfrc)
    np.testing.assert_allclose(qfrc, arms @ muscles.tension, atol=1e-4 * np.abs(qfrc).max())


def test_reflex_law_and_clipping():
    n = 3
    strain, rate = np.array([0.1, -0.1, 0.0]), np.array([0.0, 0.0, 1.0])
    reflex = ReflexController()
    reflex.configure(['a', 'b', 'c'], strain, rate, {'kp': 2.0, 'kd': 0.5, 'extrapolate_setpoint': False})
    reflex.activate()
    reflex.set_command(0.0, np.zeros(n), np.zeros(n), np.full(n, 0.2))
    a = reflex.update(0.0, 0.00025).copy()
    np.testing.assert_allclose(a, [0.2 + 0.2, 0.0, 0.2 + 0.5])
    strain[:] = 5.0
    assert np.all(reflex.update(0.001, 0.00025) == 1.0)


def controller_cfg(kind):
    import copy
    from neuroface.paths import load_config
    cfg = copy.deepcopy(load_config('neck/controller.yaml'))
    cfg['voluntary']['controller'] = kind
    return cfg


@pytest.mark.parametrize('kind', ['posture_map', 'state_network'])
@pytest.mark.parametrize('target', [(60, 0, 0), (0, -40, 0), (0, 0, 30), (30, -20, 15)])
def test_step_response_meets_tracking_targets(target, kind):
    res = step_response(target, duration=1.0, controller_cfg=controller_cfg(kind))
    assert res['finite']
    assert res['steady_state_error_deg'] < 2.0
    assert res['settling_time_s'] < 0.5
    assert res['overshoot_deg'] < 5.0
    assert 0.0 <= res['min_activation'] and res['max_activation'] <= 1.0


def test_neutral_target_holds_against_gravity():
    assert gravity_hold(duration=1.5)['max_error_deg'] < 2.0


@pytest.mark.parametrize('kind', ['posture_map', 'state_network'])
def test_push_on_skull_is_rejected(kind):
    res = push_response(force=(0.0, 100.0, 0.0), push_duration=0.1, settle_time=1.2,
                        sim=NeckSimulation(controller_cfg=controller_cfg(kind)))
    assert res['max_deviation_deg'] > 2.0          # the push does move the head
    assert res['recovery_time_s'] < 1.0
    assert res['final_error_deg'] < 2.0


def test_random_target_sequences_stay_bounded_and_finite():
    rng = np.random.default_rng(5)
    sim = NeckSimulation()
    for _ in range(12):
        sim.set_target(*rng.uniform([-70, -50, -40], [70, 50, 40]))
        for _ in range(10):
            sim.run_for(0.025)
            a = sim.activation
            assert np.all(np.isfinite(a)) and a.min() >= 0.0 and a.max() <= 1.0
            assert np.all(np.isfinite(sim.data.qpos))
    names, q, qd = sim.joint_state()
    assert len(names) == 24 and np.isfinite(q).all() and np.isfinite(qd).all()
    assert np.isclose(np.linalg.norm(sim.head_orientation()), 1.0)


def test_shipped_weights_load_and_match_the_muscles(built):
    from neck_controller.voluntary import DATA_DIR, MLP
    net = MLP.load(DATA_DIR / 'voluntary_mlp.npz')
    out = net(np.zeros(3))
    assert out.shape == (72,) and np.all((out >= 0) & (out <= 1))
    assert list(net.meta['meta_muscles']) == built[2].names


def test_training_is_reproducible_from_the_seed():
    from neck_controller.train import fit, generate
    rng_box = {'yaw': 60.0, 'pitch': 40.0, 'roll': 30.0}
    x, a, e, res, names = generate(12, 3, rng_box, 0.05, 3e-3)
    x2, a2, *_ = generate(12, 3, rng_box, 0.05, 3e-3)
    np.testing.assert_array_equal(a, a2)
    w1, _ = fit(x, a, 3, [8], 5, 1e-2, 8)
    w2, _ = fit(x, a, 3, [8], 5, 1e-2, 8)
    for key in w1:
        np.testing.assert_array_equal(w1[key], w2[key])


def test_shipped_state_network_has_the_thesis_interface(built):
    """Inputs: posture (24), velocity (24), desired change now and one tick ahead (6); outputs per muscle:
    feedforward in [0, 1], strain set-point, strain-rate set-point."""
    from neck_controller.voluntary import DATA_DIR, StateNetwork
    from neuroface.paths import load_config
    net = StateNetwork.load(DATA_DIR / load_config('neck/controller.yaml')['voluntary']['state_network'])
    assert net.in_mean.shape == (54,) and net.n == 72
    assert list(net.meta['meta_muscles']) == built[2].names
    ff, strain, rate = net(np.zeros(54))
    assert ff.shape == strain.shape == rate.shape == (72,) and np.all((ff >= 0) & (ff <= 1))
    # a desired yaw to the left lengthens the right sternocleidomastoid and shortens the left one's
    # strain-rate set-point sign follows the change one tick ahead
    names = built[2].names
    left, right = names.index('sternocleidomastoid_sternal_L'), names.index('sternocleidomastoid_sternal_R')
    turn = np.zeros(54)
    turn[48 + 3] = np.deg2rad(5.0)         # the head should be 5 deg further left one tick from now
    _, _, rate_turn = net(turn)
    assert np.sign(rate_turn[left] - rate[left]) != np.sign(rate_turn[right] - rate[right])


def test_equilibrium_at_zero_velocity_is_the_static_one(built):
    import mujoco
    from neck_controller.equilibrium import equilibrium_activations
    spec, model, muscles = built
    data = mujoco.MjData(model)
    q = np.random.default_rng(4).uniform(-0.05, 0.05, model.nq)
    static = equilibrium_activations(model, data, muscles, q)
    moving = equilibrium_activations(model, data, muscles, q, qvel=np.zeros(model.nv))
    for a, b in zip(static, moving):
        np.testing.assert_array_equal(a, b)


def test_state_network_training_is_reproducible_from_the_seed():
    from neck_controller.train import fit_state_network, generate_state_samples
    from neuroface.paths import load_config
    cfg = load_config('neck/controller.yaml')['training']
    box = {'yaw': 60.0, 'pitch': 40.0, 'roll': 30.0}
    first = generate_state_samples(10, 3, box, 0.05, 3e-3, 0.04, cfg['state_network']['sampling'])
    second = generate_state_samples(10, 3, box, 0.05, 3e-3, 0.04, cfg['state_network']['sampling'])
    for a, b in zip(first[:5], second[:5]):
        np.testing.assert_array_equal(a, b)
    assert first[0].shape == (10, 54) and first[1].shape == (10, 72)
    w1, _, _ = fit_state_network(*first[:4], 3, [8], 4, 1e-2, 4)
    w2, _, _ = fit_state_network(*first[:4], 3, [8], 4, 1e-2, 4)
    for key in w1:
        np.testing.assert_array_equal(w1[key], w2[key])


def test_a_target_mid_move_continues_the_plan():
    """replan from_plan: the planned orientation and rate do not jump when a new target arrives mid-move,
    and the new plan ends at rest on the new target (from_head restarts from rest)."""
    sim = NeckSimulation()
    vol = sim.voluntary
    assert vol.replan == 'from_plan'
    sim.set_target(30.0, 0.0, 0.0)
    sim.run_for(0.1)                        # mid-move (the plan lasts 0.1 + 0.22 * 0.52 s)
    t = sim.time + 0.04 - (sim.time % 0.04)
    before, rate_before, _ = vol._plan(t)
    assert rate_before[0] > 0.5             # rad/s: moving
    sim.set_target(10.0, 10.0, 0.0)
    sim.run_for(0.045)                      # the next tick replans
    start, rate_start, _ = vol._plan(vol.move_start_time)
    np.testing.assert_allclose(start, vol.start)
    after, rate_after, _ = vol._plan(vol.move_start_time + 1e-9)
    assert np.allclose(rate_after, rate_start, atol=1e-6) and np.abs(rate_start).max() > 0.5
    end, rate_end, acc_end = vol._plan(vol.move_start_time + vol.move_duration)
    np.testing.assert_allclose(end, np.deg2rad([10.0, 10.0, 0.0]), atol=1e-12)
    np.testing.assert_allclose(rate_end, 0.0, atol=1e-9)
    np.testing.assert_allclose(acc_end, 0.0, atol=1e-6)
