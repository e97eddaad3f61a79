"""Training-data sampling and generation, the FACS -> muscle network, the live controller, evaluation."""
import json

import numpy as np
import pytest

from face_controller.controller import ExpressionController
from face_controller.evaluation import mse_table, skill_table
from face_controller.expressions import EXPRESSIONS, ExpressionSampler
from face_controller.network import AUXILIARY, ExpressionNetwork
from face_perception.action_units import AU_NAMES
from face_sim.muscles import ACTUATOR_NAMES, MUSCLE_NAMES


def _sampler_with(**shares):
    from neuroface.paths import load_config
    config = load_config('face_controller/expressions.yaml')
    config.update(shares)
    return ExpressionSampler(ACTUATOR_NAMES, MUSCLE_NAMES, config)


JAW = [ACTUATOR_NAMES.index(n) for n in ('jaw_rotation', 'jaw_slide', 'jaw_twist')]


def test_single_expression_samples_follow_the_weight_sets():
    sampler = _sampler_with(mixture_share=0.0, random_share=0.0)
    rng = np.random.default_rng(1)
    for expression in EXPRESSIONS:
        w = np.delete(sampler.weights[expression], JAW)
        for _ in range(50):
            a, s, label = sampler.sample(rng, expression)
            assert label in (expression, 'neutral') and 0.0 <= s <= 1.0
            muscles = np.delete(a, JAW)
            assert np.all(muscles[w == 0] == 0), 'only the weight set\'s muscles may fire'
            assert np.all((a >= 0) & (a <= 1))
            assert a[JAW[1]] == 0.5 and a[JAW[2]] == 0.5
            ratio = muscles[w > 0] / (w[w > 0] * max(s, 1e-9))
            assert np.all((ratio > 1 - sampler.variation - 1e-9) | (muscles[w > 0] == 1.0))


def test_mixture_samples_blend_two_weight_sets():
    sampler = _sampler_with(mixture_share=1.0, random_share=0.0, neutral_share=0.0)
    rng = np.random.default_rng(2)
    partners = set()
    for _ in range(60):
        a, s, label = sampler.sample(rng, 'joy')
        first, partner = label.split('+')
        assert first == 'joy' and partner in EXPRESSIONS and partner != 'joy'
        partners.add(partner)
        muscles = np.delete(a, JAW)
        used = (np.delete(sampler.weights['joy'], JAW) > 0) | (np.delete(sampler.weights[partner], JAW) > 0)
        assert np.all(muscles[~used] == 0), 'only the two weight sets\' muscles may fire'
        assert np.all((a >= 0) & (a <= 1)) and 0.0 <= s <= 1.0 and a[JAW[1]] == 0.5
    assert partners == set(EXPRESSIONS) - {'joy'}


def test_random_samples_activate_pairs_symmetrically():
    sampler = _sampler_with(random_share=1.0, neutral_share=0.0, random_pair_probability=0.3)
    rng = np.random.default_rng(3)
    left = [i for i, n in enumerate(ACTUATOR_NAMES) if n.endswith('_L')]
    right = [ACTUATOR_NAMES.index(ACTUATOR_NAMES[i][:-2] + '_R') for i in left]
    on = []
    for _ in range(100):
        a, s, label = sampler.sample(rng, 'anger')
        assert label == 'random' and s == pytest.approx(np.delete(a, JAW).max())
        np.testing.assert_array_equal(a[left], a[right])
        on.append(np.mean(a[left] > 0))
    assert 0.2 < np.mean(on) < 0.4, f'share of pairs on {np.mean(on):.2f}, expected about 0.3'


def test_sampler_rejects_share_out_of_range():
    with pytest.raises(ValueError, match='mixture_share'):
        _sampler_with(mixture_share=1.5)


def test_sampler_rejects_unknown_muscle():
    config = {'variation': 0.1, 'expressions': {e: {} for e in EXPRESSIONS}}
    config['expressions']['joy'] = {'zygomaticus_gigantic': 1.0}
    with pytest.raises(ValueError, match='zygomaticus_gigantic'):
        ExpressionSampler(ACTUATOR_NAMES, MUSCLE_NAMES, config)


def test_generation_resumes_without_duplicates(tmp_path, ray_loopback):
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
    assert after['inverted'].dtype.kind == 'i' and np.all(after['inverted'] >= 0)
    assert meta['summary']['folded'] == int((after['inverted'] > 0).sum())
    from neuroface.paths import load_config
    cap = max(20, int(load_config('face_controller/generation.yaml')['settle_iterations']))
    assert np.all(after['iterations'] % 20 == 0) and np.all((after['iterations'] >= 20) & (after['iterations'] <= cap))
    with pytest.raises(ValueError, match='seed'):
        generate(folder, count=6, seed=4, workers=1, width=192, height=192, progress=False, chunk=3)
    # the stored features label the samples again: with the mapping they were made with, the same AUs
    from face_controller.dataset import relabel
    from face_perception.action_units import AUMapping
    assert meta['label_mapping'] in ('people', 'renders') and after['features'].shape[0] == 6
    assert np.isnan(after['features'][~after['success']]).all() and np.isfinite(after['features'][after['success']]).all()
    same = relabel(after, AUMapping.for_domain(meta['label_mapping']), meta['au_names'])
    np.testing.assert_array_equal(same['aus'], after['aus'])
    other = relabel(after, AUMapping.for_domain({'people': 'renders', 'renders': 'people'}[meta['label_mapping']]),
                    meta['au_names'])
    assert np.abs(other['aus'] - after['aus']).max() > 0.05


def test_generation_adds_network_draws_in_chunks_of_their_own(tmp_path, ray_loopback):
    """`generate --network-count`: after the sampler's samples, the network's activations for random inputs, in
    their own chunks, resumable; another network or count is refused on resume."""
    from face_controller.dataset import generate, load
    from face_controller.network import AUXILIARY, ExpressionNetwork, default_weights_path, random_network_input
    folder = tmp_path / 'ds'
    first = generate(folder, count=3, seed=5, workers=1, width=192, height=192, progress=False, chunk=2,
                     network_count=3)
    assert first['samples'] == 6 and first['chunks_generated_now'] == 4    # 2 + 1 sampler, 2 + 1 network
    data = load(folder)
    assert data['index'].tolist() == list(range(6))
    assert 'network' not in data['label'][:3].tolist() and data['label'][3:].tolist() == ['network'] * 3
    network = ExpressionNetwork.load(default_weights_path())
    inputs = random_network_input(len(network.au_names), np.random.default_rng([5, 4, 1]))
    np.testing.assert_allclose(data['activations'][4], network.activations(inputs))
    auxiliary = network.forward(inputs)[network.output_names.index(AUXILIARY)]
    assert data['intensity'][4] == pytest.approx(np.clip(auxiliary, 0, 1))
    # the network's mixes are denser than the sampler's
    assert (data['activations'][3:] > 0.1).sum(axis=1).mean() > (data['activations'][:3] > 0.1).sum(axis=1).mean()
    (folder / 'chunks' / 'chunk_00003.npz').unlink()             # a network chunk lost: redone alike
    again = generate(folder, count=3, seed=5, workers=1, width=192, height=192, progress=False, chunk=2,
                     network_count=3)
    assert again['chunks_generated_now'] == 1
    np.testing.assert_array_equal(load(folder)['activations'], data['activations'])
    with pytest.raises(ValueError, match='network_count=3, asked for 4'):
        generate(folder, count=3, seed=5, workers=1, width=192, height=192, progress=False, chunk=2, network_count=4)
    other = tmp_path / 'other.npz'
    network.ensemble([ExpressionNetwork(network.members[0], network.au_low, network.au_high, network.output_names,
                                        network.au_names)]).save(other)
    with pytest.raises(ValueError, match='network_sha256'):
        generate(folder, count=3, seed=5, workers=1, width=192, height=192, progress=False, chunk=2,
                 network_count=3, network=other)
    with pytest.raises(FileNotFoundError, match='no-such.npz'):
        generate(tmp_path / 'ds2', count=3, network_count=3, network=tmp_path / 'no-such.npz', progress=False)


def test_relabel_refuses_a_data_set_without_features():
    from face_controller.dataset import relabel
    from face_perception.action_units import AUMapping
    with pytest.raises(ValueError, match='old_ds stores no extractor features'):
        relabel(_synthetic_data(20), AUMapping.for_domain('people'), list(AU_NAMES), 'old_ds')


def test_generation_refuses_to_resume_under_other_config(tmp_path, monkeypatch, ray_loopback):
    import shutil
    from face_controller.dataset import generate
    from neuroface.paths import config_dir
    folder = tmp_path / 'ds'
    generate(folder, count=6, seed=3, workers=1, width=192, height=192, progress=False, chunk=3)
    (folder / 'chunks' / 'chunk_00001.npz').unlink()           # as if interrupted
    changed = tmp_path / 'config'
    shutil.copytree(config_dir(), changed)
    sampler = changed / 'face_controller' / 'expressions.yaml'
    sampler.write_text(sampler.read_text().replace('mixture_share: 0.5', 'mixture_share: 0.4'))
    monkeypatch.setenv('NEUROFACE_CONFIG', str(changed))
    with pytest.raises(ValueError, match='face_controller/expressions.yaml'):
        generate(folder, count=6, seed=3, workers=1, width=192, height=192, progress=False, chunk=3)
    meta = json.loads((folder / 'metadata.json').read_text())
    del meta['config_sha256']                                  # a data set from before the digests
    (folder / 'metadata.json').write_text(json.dumps(meta))
    with pytest.raises(ValueError, match='does not record the config'):
        generate(folder, count=6, seed=3, workers=1, width=192, height=192, progress=False, chunk=3)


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
    # an ensemble's output is its members' mean, and it saves and loads as one weight file
    other, _ = train(data, ACTUATOR_NAMES, AU_NAMES, {**config, 'seed': 1}, progress=False)
    ensemble = ExpressionNetwork.ensemble([network, other])
    np.testing.assert_allclose(ensemble.forward(x), (network.forward(x) + other.forward(x)) / 2)
    assert ensemble.metadata['ensemble_seeds'] == [0, 1]
    ensemble.save(tmp_path / 'ensemble.npz')
    np.testing.assert_allclose(ExpressionNetwork.load(tmp_path / 'ensemble.npz').forward(x), ensemble.forward(x))
    narrower = ExpressionNetwork(other.members[0], other.au_low + 0.1, other.au_high, other.output_names, AU_NAMES)
    with pytest.raises(ValueError, match='share their AU range'):
        ExpressionNetwork.ensemble([network, narrower])


def _max_squared_aus(activations):
    """A forward map that the activations alone cannot invert: AU j = 5 max(a_2j, a_2j+1)^2."""
    pairs = activations[:, :2 * len(AU_NAMES)].reshape(len(activations), len(AU_NAMES), 2)
    return 5.0 * pairs.max(axis=2) ** 2


def test_reproduction_loss_makes_outputs_reproduce_the_input_aus():
    from face_controller.training import train
    rng = np.random.default_rng(0)
    activations = rng.uniform(0, 1, (600, len(ACTUATOR_NAMES)))
    data = {'aus': _max_squared_aus(activations), 'activations': activations, 'intensity': rng.uniform(0, 1, 600),
            'success': np.ones(600, bool), 'index': np.arange(600)}
    wanted = _max_squared_aus(np.random.default_rng(5).uniform(0, 1, (200, len(ACTUATOR_NAMES))))
    errors = {}
    for weight in (0.0, 3.0):
        config = {'hidden_layers': [64, 64], 'learning_rate': 0.01, 'batch_size': 32, 'epochs': 15,
                  'validation_share': 0.1, 'seed': 0, 'reproduction_weight': weight, 'forward_hidden_layers': [64, 64]}
        network, history = train(data, ACTUATOR_NAMES, AU_NAMES, config, progress=False)
        assert bool(history['validation_reproduction_mse']) == (weight > 0)
        out = network.activations(network.normalize(wanted))
        errors[weight] = float(np.mean((_max_squared_aus(out) - wanted) ** 2))
    # the activation loss alone averages the ambiguous pairs and undershoots the AUs (measured 1.54 vs 0.74)
    assert errors[3.0] < 0.7 * errors[0.0], errors
    with pytest.raises(ValueError, match='reproduction_weight'):
        train(data, ACTUATOR_NAMES, AU_NAMES, dict(config, reproduction_weight=-1.0), progress=False)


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


def test_skill_table_is_one_minus_the_mse_ratio_to_a_still_neutral_face():
    rng = np.random.default_rng(0)
    source = rng.uniform(0, 5, (10, 17))
    neutral = np.full(17, 0.5)
    perfect = skill_table(source, source, neutral)
    assert perfect['skill'] == 1.0 and set(perfect['per_au_skill'].values()) == {1.0}
    assert skill_table(source, np.tile(neutral, (10, 1)), neutral)['skill'] == 0.0   # doing nothing
    halfway = source + 0.5 * (neutral - source)                    # half the neutral face's error
    assert skill_table(source, halfway, neutral)['skill'] == pytest.approx(0.75, abs=1e-4)
    worse = skill_table(source, source + 5.0, neutral)
    assert worse['skill'] < 0
    source[:, 3] = 0.5                                             # the neutral face is already right
    assert skill_table(source, source, neutral)['per_au_skill'][AU_NAMES[3]] is None
    assert skill_table(source, source, neutral)['skill'] == 1.0


def test_evaluate_reports_mse_skill_and_the_neutral_baseline(tmp_path, asset):
    import shutil
    import subprocess
    import sys
    folder = tmp_path / 'stills'
    folder.mkdir()
    for name in ('happy.jpg', 'surprise.jpg'):
        shutil.copy(asset(name), folder / name)
    done = subprocess.run([sys.executable, '-m', 'neuroface_system.cli', 'evaluate', str(folder), '-o', str(tmp_path / 'ev'),
                           '--json'], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-2000:]
    report = json.loads(done.stdout.strip().splitlines()[-1])
    entry = report['inputs'][str(folder)]
    baseline = entry['neutral_face_baseline']['mean_mse']
    for variant in ('normalized_with_jaw', 'unnormalized_without_jaw'):
        scored = entry[variant]
        assert scored['transfer_detected'] == 2 and set(scored['per_au_skill']) == set(AU_NAMES)
        # both frames were detected, so the skill is exactly 1 - MSE / the baseline's MSE (up to rounding)
        assert scored['skill'] == pytest.approx(1 - scored['mean_mse'] / baseline, abs=0.01)
    assert report['overall_mean_skill_normalized_with_jaw'] == entry['normalized_with_jaw']['skill']


def test_renders_are_read_back_with_the_mapping_the_network_was_trained_on():
    from face_controller.face_pipeline import label_mapping
    from face_perception.action_units import AUMapping
    from neuroface.paths import load_config
    configured = load_config('face_controller/generation.yaml')['label_mapping']
    other = {'people': 'renders', 'renders': 'people'}[configured]
    net = ExpressionNetwork([(np.zeros((17, 2)), np.zeros(2))], np.zeros(17), np.ones(17), ['a', 'b'], list(AU_NAMES),
                            metadata={'label_mapping': other})
    assert label_mapping(net).terms == AUMapping.for_domain(other).terms
    assert label_mapping(ExpressionNetwork([(np.zeros((17, 2)), np.zeros(2))], np.zeros(17), np.ones(17), ['a', 'b'],
                                           list(AU_NAMES))).terms == AUMapping.for_domain(configured).terms


def test_au_range_can_anchor_zero_at_the_neutral_samples():
    from face_controller.training import au_range
    rng = np.random.default_rng(0)
    aus = rng.uniform(0, 4, (200, 3))
    labels = np.array(['neutral'] * 20 + ['joy'] * 180)
    aus[:20] = [1.0, 2.0, 0.5] + rng.normal(0, 0.01, (20, 3))   # a reader whose neutral render is not at 0
    low, high = au_range(aus, labels, 'min')
    np.testing.assert_allclose(low, aus.min(axis=0))
    low, high = au_range(aus, labels, 'neutral')
    np.testing.assert_allclose(low, [1.0, 2.0, 0.5], atol=0.01)
    np.testing.assert_allclose(high, aus.max(axis=0))
    with pytest.raises(ValueError, match='2 near-neutral samples'):
        au_range(aus[18:], labels[18:], 'neutral')
    with pytest.raises(ValueError, match="au_low .* 'min' or 'neutral'"):
        au_range(aus, labels, 'median')


def test_train_command_ensembles_and_refuses_to_relabel_without_features(tmp_path, capsys):
    import argparse
    from face_controller import train_command
    folder = tmp_path / 'ds'
    (folder / 'chunks').mkdir(parents=True)
    data = _synthetic_data(60)
    np.savez(folder / 'chunks' / 'chunk_00000.npz', label=np.array(['joy'] * 60), inverted=np.zeros(60, int),
             pose=np.zeros((60, 3)), iterations=np.full(60, 20), **data)
    (folder / 'metadata.json').write_text(json.dumps({'seed': 0, 'actuator_names': list(ACTUATOR_NAMES),
                                                      'au_names': list(AU_NAMES), 'label_mapping': 'people'}))
    parser = argparse.ArgumentParser()
    train_command.add_arguments(parser)
    out = tmp_path / 'net' / 'n.npz'
    train_command.run(parser.parse_args([str(folder), '-o', str(out), '--members', '2', '--epochs', '2']))
    network = ExpressionNetwork.load(out)
    assert len(network.members) == 2 and network.metadata['ensemble_seeds'] == [1, 2]
    assert network.metadata['label_mapping'] == 'people'
    with pytest.raises(SystemExit, match='stores no extractor features'):
        train_command.run(parser.parse_args([str(folder), '-o', str(out), '--label-mapping', 'renders']))


def test_a_single_frame_takes_the_training_range_not_its_own():
    from face_controller.evaluation import network_inputs
    net = ExpressionNetwork([(np.zeros((17, 2)), np.zeros(2))], np.full(17, 0.5), np.full(17, 2.5), ['a', 'b'],
                            list(AU_NAMES))
    still = np.full((1, 17), 1.5)
    np.testing.assert_allclose(network_inputs(still, net, normalize=True), np.full((1, 17), 2.5))
    frames = np.vstack([still, np.full((1, 17), 3.5)])
    np.testing.assert_allclose(network_inputs(frames, net, normalize=True), [[0.0] * 17, [5.0] * 17])


def test_train_command_trains_on_several_data_sets_together_and_refuses_mixed_labels(tmp_path):
    import argparse
    from face_controller import train_command
    from face_controller.dataset import concatenated, load

    def data_set(name, count, label_mapping):
        folder = tmp_path / name
        (folder / 'chunks').mkdir(parents=True)
        np.savez(folder / 'chunks' / 'chunk_00000.npz', label=np.array(['joy'] * count), inverted=np.zeros(count, int),
                 pose=np.zeros((count, 3)), iterations=np.full(count, 20), **_synthetic_data(count))
        meta = {'seed': 0, 'actuator_names': list(ACTUATOR_NAMES), 'au_names': list(AU_NAMES)}
        if label_mapping is not None:
            meta['label_mapping'] = label_mapping
        (folder / 'metadata.json').write_text(json.dumps(meta))
        return str(folder)
    old, new, other = data_set('old', 40, None), data_set('new', 60, 'people'), data_set('other', 30, 'renders')
    both = concatenated([load(old), load(new)])
    assert len(both['index']) == 100 and both['aus'].shape == (100, 17)
    parser = argparse.ArgumentParser()
    train_command.add_arguments(parser)
    out = tmp_path / 'net' / 'n.npz'
    train_command.run(parser.parse_args([old, new, '-o', str(out), '--members', '1', '--epochs', '2']))
    network = ExpressionNetwork.load(out)
    assert network.metadata['train_samples'] + network.metadata['validation_samples'] == 100
    assert [d['samples'] for d in network.metadata['dataset']] == [40, 60]
    assert network.metadata['label_mapping'] == 'people'     # the older set's labels are taken as its day's
    with pytest.raises(SystemExit, match=r'labelled by different AU mappings \(people, renders\)'):
        train_command.run(parser.parse_args([new, other, '-o', str(out), '--epochs', '2']))


def test_reduced_face_fit_samples_resumably_and_fits_a_face_that_loads(tmp_path):
    """`python -m face_controller.reduced_face_fit`: a killed sampling run resumes by chunk without redoing
    the chunks it kept, a folder made with other settings is refused, the network's draws are the shipped
    network's outputs, and `fit` writes a reduced face that loads with its held-out distance from the full
    solve, reported for the network's draws too."""
    from face_controller import reduced_face_fit as fitting
    from face_controller.network import ExpressionNetwork, default_weights_path
    from face_sim.muscles import neutral_activation
    from face_sim.reduced_face import ReducedFace
    from face_sim.tissue import FaceModel
    folder = tmp_path / 'faces'
    settings = dict(count=60, network_count=20, iterations=20, workers=1, progress=False)
    fitting.sample(folder, **settings)                     # chunks of 50 and 10 sampler draws, 20 network draws
    kept = (folder / 'chunk_00000.npz').stat().st_mtime_ns
    (folder / 'chunk_00001.npz').unlink()                  # as if killed in it
    fitting.sample(folder, **settings)
    assert (folder / 'chunk_00000.npz').stat().st_mtime_ns == kept
    samples = fitting.load_samples(folder)
    assert sorted(samples['index']) == list(range(80))
    network = ExpressionNetwork.load(default_weights_path())
    by_network = samples['activations'][samples['index'] >= 60]
    assert np.array_equal(by_network[0], fitting.network_draw(network, np.random.default_rng([0, 60, 1])))
    # dense, as the live graph's activations are: far more muscles on at once than the sampler turns on
    dense = lambda a: (a[:, :52] > 0.1).sum(axis=1).mean()
    assert dense(by_network) > 1.5 * dense(samples['activations'][samples['index'] < 60])
    with pytest.raises(ValueError, match='other settings'):
        fitting.sample(folder, **{**settings, 'iterations': 40})
    info = fitting.fit(folder, tmp_path / 'reduced.npz', components=8, hidden=16, epochs=30, progress=False)
    assert info['held_out']['samples'] == 8 and info['held_out']['node_median_mm'] > 0
    assert info['held_out']['network_draws']['samples'] == 2 and info['network_draws'] == 20
    reduced = ReducedFace(FaceModel(), tmp_path / 'reduced.npz')
    assert reduced.info['held_out'] == info['held_out']
    assert np.all(np.isfinite(reduced.step(neutral_activation())))
