"""Fitting the feature -> AU mappings to OpenFace: the fitting forms, held-out choice, the render
readings and the shipped mappings' agreement with OpenFace on renders they were not fitted on."""
import numpy as np
import pytest

from face_perception import au_fitting, calibrate
from face_perception.action_units import AU_NAMES, FITTED_MAPPINGS, MAPPING_FILES, AUMapping, composed_mapping


def synthetic(n=240, subjects=6, seed=0):
    """Samples whose AU01 is 2 x feature a + subject noise, and whose other AUs are 0."""
    rng = np.random.default_rng(seed)
    samples = []
    for i in range(n):
        a, b = rng.uniform(0, 1), rng.uniform(0, 1)
        subject = f's{i % subjects}'
        openface = {f'{au}_r': 0.0 for au in AU_NAMES}
        openface['AU01_r'] = 2.0 * a + 0.05 * rng.normal()
        samples.append({'input': subject, 'subject': subject, 'features': {'a': a, 'b': b, 'still': 0.3},
                        'openface': openface})
    return samples


def test_ridge_recovers_a_linear_reader_and_ignores_a_constant_feature():
    entry = au_fitting.fit_ridge(synthetic(), 'AU01', 0.0001)
    assert entry['features']['a'] == pytest.approx(2.0, abs=0.05)
    assert abs(entry['features'].get('b', 0.0)) < 0.05
    assert 'still' not in entry['features']       # a feature that never moves gets no weight


def test_the_form_is_chosen_by_held_out_subjects():
    samples = synthetic()
    # candidates that only see the wrong feature: the held-out choice must prefer ridge over every feature
    def wrong_candidates(train, au):
        return calibrate.fit(train, {au: {'b': '+'}}, primary_floor=0.0)[au]
    mapping, report = au_fitting.choose_mapping(samples, au_fitting.folds_by_subject(samples), wrong_candidates)
    assert report['AU01']['form'] == 'ridge' and report['AU01']['r'] > 0.95
    assert report['AU01']['r_candidates'] < 0.3
    assert AUMapping(mapping)({'a': 1.0, 'b': 0.0, 'still': 0.3})['AU01'] == pytest.approx(2.0, abs=0.1)


def test_held_out_predictions_never_see_their_own_subject():
    samples = synthetic()
    for s in samples:                              # one subject reads 3 higher than the feature says
        if s['subject'] == 's0':
            s['openface']['AU01_r'] += 3.0
    folds = au_fitting.folds_by_subject(samples)
    held = au_fitting.held_out_predictions(samples, folds, lambda train: au_fitting.fit_ridge(train, 'AU01', 0.0001))
    own = np.array([s['subject'] == 's0' for s in samples])
    truth = np.array([s['openface']['AU01_r'] for s in samples])
    assert np.mean(truth[own] - held[own]) > 2.5   # its offset could only be learnt from itself


def test_render_readings_missing_or_mismatched_name_the_file(tmp_path):
    with pytest.raises(FileNotFoundError, match='features.csv'):
        calibrate.collect_renders(tmp_path)
    (tmp_path / 'features.csv').write_text('sample,label,success,a:jaw_rotation,lip_gap\n0,joy,1,0.1,0.2\n')
    (tmp_path / 'openface.csv').write_text('sample,success\n')
    with pytest.raises(ValueError, match='features.csv has 1 rows, openface.csv 0'):
        calibrate.collect_renders(tmp_path)


def test_unknown_mapping_domain_is_refused():
    with pytest.raises(ValueError, match="domain must be one of"):
        AUMapping.for_domain('cartoons')


def test_the_mixed_mapping_reads_each_au_with_the_fitted_mapping_it_names():
    from neuroface.paths import load_config
    mixed = AUMapping.for_domain('mixed')
    chosen = load_config(MAPPING_FILES['mixed'])['aus_from']
    assert set(chosen.values()) == set(FITTED_MAPPINGS)          # the shipped file uses both
    for au in AU_NAMES:
        assert mixed.terms[au] == AUMapping.for_domain(chosen[au]).terms[au], au


def test_a_composed_mapping_names_what_is_wrong_with_it():
    every = {au: 'people' for au in AU_NAMES}
    with pytest.raises(ValueError, match='mix.yaml: aus_from names no mapping for AU45'):
        composed_mapping({au: d for au, d in every.items() if au != 'AU45'}, 'mix.yaml')
    with pytest.raises(ValueError, match="aus_from AU12: 'mixed' is not one of the fitted mappings"):
        composed_mapping({**every, 'AU12': 'mixed'}, 'mix.yaml')


@pytest.mark.parametrize('domain', FITTED_MAPPINGS)
def test_shipped_mappings_record_their_held_out_agreement(domain):
    from neuroface.paths import load_config
    config = load_config(MAPPING_FILES[domain])
    assert set(config['aus']) == set(AU_NAMES)
    assert set(config['cross_validation']) == set(AU_NAMES)
    for au, row in config['cross_validation'].items():
        assert row['form'] in ('candidates', 'ridge', 'previous'), au
        assert -1.0 <= row['r'] <= 1.0 and row['mae'] >= 0.0, au


def test_render_mapping_reads_unseen_renders_like_openface():
    """The render mapping on renders of another sampler seed than it was fitted on (committed numbers:
    our features and OpenFace's reading of each render): the per-AU r median of issue 16's table."""
    samples = calibrate.collect_renders(calibrate.RENDER_READINGS_DIR.with_name('renders_test'))
    assert len(samples) >= 300
    reader = AUMapping.for_domain('renders')
    ours = np.array([[reader(s['features'])[au] for au in AU_NAMES] for s in samples])
    theirs = np.array([[s['openface'][f'{au}_r'] for au in AU_NAMES] for s in samples])
    r = [au_fitting.pearson(ours[:, k], theirs[:, k]) for k in range(len(AU_NAMES))]
    assert np.nanmedian(r) >= 0.55, dict(zip(AU_NAMES, np.round(r, 2)))
    assert sum(value >= 0.6 for value in r) >= 9


def test_predict_and_the_cached_feature_rows_follow_the_entry():
    """predict is offset + sum of weight x feature, clipped to 0-5, whatever order the entry names its
    features in and however many fits read the same samples before (feature_matrix keeps their rows)."""
    samples = synthetic(n=30)
    au_fitting.fit_ridge(samples, 'AU01', 0.01)               # caches the rows of every feature, sorted
    entry = {'offset': -0.5, 'features': {'b': 4.0, 'a': 2.0}}
    expected = np.clip([-0.5 + 4.0 * s['features']['b'] + 2.0 * s['features']['a'] for s in samples], 0.0, 5.0)
    assert au_fitting.predict(entry, samples) == pytest.approx(expected)
    assert au_fitting.predict({'offset': 7.0, 'features': {}}, samples) == pytest.approx([5.0] * len(samples))
    assert au_fitting.feature_matrix(samples[:2], ['b', 'a'])[0] == pytest.approx(
        [samples[0]['features']['b'], samples[0]['features']['a']])
