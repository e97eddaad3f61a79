"""The subject's neutral face: relative features fixed from a neutral image, running over a video, or absent."""
import numpy as np
import pytest

from face_perception.neutral import NeutralBaseline

CONFIG = {'relative_features': ['chin_raise'], 'running_percentile': 10, 'window_frames': 100}


def test_fixed_neutral_is_subtracted():
    baseline = NeutralBaseline({'chin_raise': -0.4, 'lip_gap': 0.1}, config=CONFIG)
    assert baseline.add_relative({'chin_raise': -0.35})['chin_raise_rel'] == pytest.approx(0.05)


def test_still_without_neutral_reads_zero():
    assert NeutralBaseline(config=CONFIG).add_relative({'chin_raise': -0.2})['chin_raise_rel'] == 0.0


def test_running_neutral_is_a_low_percentile_of_the_frames_so_far():
    baseline = NeutralBaseline(running=True, config=CONFIG)
    assert baseline.add_relative({'chin_raise': -0.3})['chin_raise_rel'] == 0.0   # first frame is its own neutral
    values = np.linspace(-0.5, -0.3, 21)
    for v in values:
        last = baseline.add_relative({'chin_raise': float(v)})
    history = np.concatenate([[-0.3], values])
    assert last['chin_raise_rel'] == pytest.approx(-0.3 - np.percentile(history, 10))
    # a NaN frame neither poisons the neutral nor raises
    assert np.isnan(baseline.add_relative({'chin_raise': float('nan')})['chin_raise_rel'])
    after = np.concatenate([history, [-0.3]])
    assert baseline.add_relative({'chin_raise': -0.3})['chin_raise_rel'] == pytest.approx(-0.3 - np.percentile(after, 10))


def test_window_forgets_old_frames():
    baseline = NeutralBaseline(running=True, config=dict(CONFIG, window_frames=5))
    for v in [-1.0] * 5 + [-0.2] * 5:
        rel = baseline.add_relative({'chin_raise': v})['chin_raise_rel']
    assert rel == pytest.approx(0.0)


def test_bad_neutral_and_config_are_named():
    with pytest.raises(ValueError, match=r"lack \['chin_raise'\]"):
        NeutralBaseline({'lip_gap': 0.1}, config=CONFIG)
    with pytest.raises(ValueError, match='not finite'):
        NeutralBaseline({'chin_raise': float('nan')}, config=CONFIG)
    with pytest.raises(ValueError, match='running_percentile'):
        NeutralBaseline(config=dict(CONFIG, running_percentile=120))
    with pytest.raises(ValueError, match='window_frames'):
        NeutralBaseline(config=dict(CONFIG, window_frames=0))


def test_neutral_photo_of_the_same_face(rgb_of, tmp_path):
    """A photo as its own neutral reads chin_raise_rel ~0; a photo without a face is refused by name."""
    import cv2
    from face_perception.extractor import AUExtractor, neutral_features, neutral_from_image
    rgb = rgb_of('single_face.jpg')
    with AUExtractor(running_mode='image', neutral=neutral_features(rgb)) as extractor:
        result = extractor.extract(rgb)
    assert result.success and abs(result.features['chin_raise_rel']) < 0.01
    blank = tmp_path / 'wall.png'
    cv2.imwrite(str(blank), np.full((128, 128, 3), 128, np.uint8))
    with pytest.raises(ValueError, match='wall.png: no face detected'):
        neutral_from_image(blank)
    with pytest.raises(ValueError, match='expected one image file'):
        neutral_from_image(tmp_path)
    with pytest.raises(ValueError, match='gone.jpg'):
        neutral_from_image(tmp_path / 'gone.jpg')


def test_running_neutral_is_refreshed_every_few_frames_after_the_first():
    """update_every_frames N: the percentile follows every frame over the first 10 N frames, then is
    recomputed every N frames (and holds in between)."""
    baseline = NeutralBaseline(running=True, config=dict(CONFIG, update_every_frames=5))
    values = list(np.linspace(-0.3, -0.5, 50))          # falling: each new frame lowers the 10th percentile
    for k, v in enumerate(values):
        rel = baseline.add_relative({'chin_raise': float(v)})['chin_raise_rel']
        assert rel == pytest.approx(v - np.percentile(values[:k + 1], 10))
    later = [-0.6, -0.7, -0.8, -0.9, -1.0]
    neutral = [v - baseline.add_relative({'chin_raise': v})['chin_raise_rel'] for v in later]
    # frames 51-54 keep the neutral of frame 50; frame 55 recomputes it over all 55
    assert neutral[:4] == pytest.approx([np.percentile(values, 10)] * 4)
    assert neutral[4] == pytest.approx(np.percentile(values + later, 10))
    assert neutral[4] < neutral[0] - 0.01
    with pytest.raises(ValueError, match='update_every_frames'):
        NeutralBaseline(config=dict(CONFIG, update_every_frames=0))
