"""Training-data sampling and generation, the FACS -> muscle network, the live controller, evaluation."""
import json

import numpy as np
import pytest

from face_controller.controller import ExpressionController
from face_controller.evaluation import mse_table
from face_controller.expressions import EXPRESSIONS, ExpressionSampler
from face_controller.network import AUXILIARY, ExpressionNetwork
from face_perception.action_units import AU_NAMES
from face_sim.muscles import ACTUATOR_NAMES, MUSCLE_NAMES


@pytest.fixture(scope='module')
def sampler():
    return ExpressionSampler(ACTUATOR_NAMES, MUSCLE_NAMES)


def test_samples_follow_the_weight_sets(sampler):
    rng = np.random.default_rng(1)
    jaw = [ACTUATOR_NAMES.index(n) for n in ('jaw_rotation', 'jaw_slide', 'jaw_twist')]
    for expression in EXPRESSIONS:
        w = sampler.weights[expression]
        for _ in range(50):
            a, s, label = sampler.sample(rng, expression)
            assert label in (expression, 'neutral') and 0.0 <= s <= 1.0
            muscles = np.delete(a, jaw)
            assert np.all(muscles[np.delete(w, jaw) == 0] == 0), 'only the weight set\'s muscles may fire'
            assert np.all((a >= 0) & (a <= 1))
            assert a[jaw[1]] == 0.5 and a[jaw[2]] == 0.5
            ratio = muscles[np.delete(w, jaw) > 0] / (np.delete(w, jaw)[np.delete(w, jaw) > 0] * max(s, 1e-9))
            assert np.all((ratio > 1 - sampler.variation - 1e-9) | (muscles[np.delete(w, jaw) > 0] == 1.0))


def test_sampler_rejects_unknown_muscle():
    config = {'variation': 0.1, 'expressions': {e: {} for e in EXPRESSIONS}}
    config['expressions']['joy'] = {'zygomaticus_gigantic': 1.0}
    with pytest.raises(ValueError, match='zygomaticus_gigantic'):
        ExpressionSampler(ACTUATOR_NAMES, MUSCLE_NAMES, config)


def test_generation_resumes_without_duplicates(tmp_path):
    from face_controller.dataset import generate, load
    folder = tmp_path / 'ds'
    first = generate(folder, count=6, seed=3, workers=1, width=192, height=192, progress=False, chunk=3)
    assert first['samples'] == 6 and first['chunks_generated_now'] == 2
    before = load(folder)
    (folder / 'chunks' / 'chunk_00001.npz').unlink()          # as if interrupted before chunk 1 was written
    (folder / 'chunks' / 'chunk_00001.part.npz').write_bytes(b'half-written')  # a torn temp file is ignored
    again = generate(folder, count=6, seed=3, workers=1, width=192, height=192, progress=False, chunk=3)
    assert again['chunks_generated_now'] == 1
    after = load(folder)
    assert after['index'].tolist() == list(range(6))
    np.testing.assert_array_equal(before['activations'], after['activations'])
    np.testing.assert_allclose(before['aus'], after['aus'], atol=0.05)
    meta = json.loads((folder / 'metadata.json').read_text())
    assert meta['summary']['samples'] == 6 and meta['actuator_names'] == list(ACTUATOR_NAMES)
    assert meta['summary']['detected'] + meta['summary']['not_detected'] == 6
    with pytest.raises(ValueError, match='seed'):
        generate(folder, count=6, seed=4, workers=1, width=192, height=192, progress=False, chunk=3)


def _synthetic_data(n=400, seed=0):
    rng = np.random.default_rng(seed)
    activations = rng.uniform(0, 1, (n, len(ACTUATOR_NAMES)))
    aus = np.clip(activations[:, :len(AU_NAMES)] * 4 + rng.normal(0, 0.05, (n, len(AU_NAMES))), 0, 5)
    return {'aus': aus, 'activations': activations, 'intensity': rng.uniform(0, 1, n),
            'success': np.ones(n, bool), 'index': np.arange(n)}


def test_training_learns_and_saves_reproducibly(tmp_path):
    from face_controller.training import plot_convergence, train
    config = {'hidden_layers': [100, 100, 100, 100], 'learning_rate': 0.01, 'batch_size': 32, 'epochs': 8,
              'validation_share': 0.1, 'seed': 0}
    data = _synthetic_data()
    network, history = train(data, ACTUATOR_NAMES, AU_NAMES, config, progress=False)
    assert history['validation_mse'][-1] < history['validation_mse'][0]
    assert network.output_names == list(ACTUATOR_NAMES) + [AUXILIARY] and len(network.output_names) == 56
    path = tmp_path / 'net.npz'
    network.save(path)
    loaded = ExpressionNetwork.load(path)
    x = np.random.default_rng(2).uniform(0, 5, (5, 17))
    np.testing.assert_allclose(loaded.forward(x), network.forward(x))
    twin, _ = train(data, ACTUATOR_NAMES, AU_NAMES, config, progress=False)
    np.testing.assert_allclose(twin.forward(x), network.forward(x), atol=1e-6)  # same seed, same weights
    plot_convergence(history, tmp_path / 'c.png')
    assert (tmp_path / 'c.png').stat().st_size > 1000


def test_missing_weights_name_the_file(tmp_path):
    with pytest.raises(FileNotFoundError, match='nope.npz'):
        ExpressionNetwork.load(tmp_path / 'nope.npz')


def _tiny_network():
    rng = np.random.default_rng(0)
    layers = [(rng.normal(0, 0.3, (8, 17)), np.zeros(8)), (rng.normal(0, 0.3, (56, 8)), np.full(56, 0.3))]
    return ExpressionNetwork(layers, np.zeros(17), np.full(17, 5.0), list(ACTUATOR_NAMES) + [AUXILIARY], AU_NAMES)


def test_controller_holds_then_relaxes_to_neutral():
    controller = ExpressionController(_tiny_network(), normalize=False, hold_time=0.5, relax_time=0.5)
    face = controller.update(np.full(17, 2.0), time_s=0.0)
    assert np.all((face >= 0) & (face <= 1))
    np.testing.assert_allclose(controller.update(None, 0.3), face)            # held
    half = controller.update(None, 0.75)                                       # half-way relaxed
    np.testing.assert_allclose(half, 0.5 * face + 0.5 * controller.neutral)
    np.testing.assert_allclose(controller.update(None, 2.0), controller.neutral)
    np.testing.assert_allclose(controller.update(np.full(17, np.nan), 2.1), controller.neutral)  # NaN = no face


def test_controller_rejects_bad_parameters():
    with pytest.raises(ValueError, match='hold_time'):
        ExpressionController(_tiny_network(), hold_time=-1)


def test_mse_table_scale():
    source = np.zeros((2, 17))
    transferred = np.full((2, 17), 5.0)
    assert mse_table(source, transferred)['mean_mse'] == 1.0
    assert mse_table(source, source)['mean_mse'] == 0.0
