"""AU extraction on real faces from the py-feat and scikit-image wheels."""
import numpy as np
import pytest

from face_perception.action_units import AU_NAMES
from face_perception.extractor import AUExtractor

EXPECTED = {  # expression still -> AUs that must stand out against the other stills
    'surprise.jpg': ['AU01', 'AU02', 'AU26'],
    'happy.jpg': ['AU12', 'AU06'],
    'anger.jpg': ['AU04', 'AU07'],
    'disgust.jpg': ['AU10'],
}
# An open-mouth smile raises the upper lip too (OpenFace: AU10 3.04 on happy vs 1.66 on disgust),
# so disgust's AU10 is contrasted with the stills whose expressions do not involve it.
NOT_CONTRASTED = {('disgust.jpg', 'AU10'): {'happy.jpg'}}


@pytest.fixture(scope='module')
def extractor():
    with AUExtractor(running_mode='image') as e:
        yield e


@pytest.fixture(scope='module')
def still_aus(extractor, rgb_of):
    results = {name: extractor.extract(rgb_of(name)) for name in EXPECTED}
    assert all(r.success for r in results.values())
    return {name: r.aus for name, r in results.items()}


@pytest.mark.parametrize('name', list(EXPECTED))
def test_expected_aus_dominate(still_aus, name):
    for au in EXPECTED[name]:
        others = [n for n in EXPECTED if n != name and n not in NOT_CONTRASTED.get((name, au), ())]
        mine = still_aus[name][au]
        rest = max(still_aus[o][au] for o in others)
        assert mine > rest, f'{name}: {au}={mine:.2f} not above the other stills (max {rest:.2f})'


def test_disgust_shows_nose_or_upper_lip(still_aus):
    disgust = still_aus['disgust.jpg']
    assert max(disgust['AU09'], disgust['AU10']) > 0.5


def test_all_aus_on_openface_scale(still_aus):
    for aus in still_aus.values():
        assert set(aus) == set(AU_NAMES)
        assert all(0.0 <= v <= 5.0 for v in aus.values())


@pytest.mark.parametrize('name', ['disgust.jpg', 'single_face.jpg', 'Image_with_alpha.png'])
def test_horizontal_flip_flips_yaw_and_roll(extractor, rgb_of, name):
    image = rgb_of(name)
    original = extractor.extract(image)
    flipped = extractor.extract(np.ascontiguousarray(image[:, ::-1]))
    assert original.success and flipped.success
    (rx, ry, rz), (fx, fy, fz) = original.pose_euler, flipped.pose_euler
    assert abs(ry) > 0.02, f'{name}: yaw {ry:.3f} too small to test a flip'
    assert np.sign(fy) == -np.sign(ry) and abs(fy + ry) < 0.1, (ry, fy)
    if abs(rz) > 0.05:
        assert np.sign(fz) == -np.sign(rz) and abs(fz + rz) < 0.1, (rz, fz)
    assert abs(fx - rx) < 0.1, 'pitch must survive a horizontal flip'


def test_head_turn_sign_matches_openface(extractor, rgb_of):
    # OpenFace: disgust still pose_Ry = +0.350 (head turned), Image_with_alpha pose_Rz = -0.486
    assert extractor.extract(rgb_of('disgust.jpg')).pose_euler[1] > 0.2
    assert extractor.extract(rgb_of('Image_with_alpha.png')).pose_euler[2] < -0.2


def test_no_face_gives_success_zero(extractor, rgb_of):
    result = extractor.extract(rgb_of('landscape.jpg'))
    assert not result.success and result.reason == 'no face detected'
    assert all(v == 0.0 for v in result.aus.values())


@pytest.mark.parametrize('frame, words', [
    (np.zeros((480, 640), np.uint8), 'HxWx3'),
    (np.zeros((480, 640, 3), np.float32), 'uint8'),
    (np.zeros((8, 8, 3), np.uint8), 'smaller'),
    ('not an image', 'numpy array'),
])
def test_garbage_frames_give_success_zero(extractor, frame, words):
    result = extractor.extract(frame)
    assert not result.success and words in result.reason


def test_largest_face_is_chosen(rgb_of):
    with AUExtractor(running_mode='image', face_selection='largest') as e:
        result = e.extract(rgb_of('multi_face.jpg'))
    assert result.success and result.faces_found >= 2
    width = np.ptp(result.landmarks[:, 0])
    with AUExtractor(running_mode='image', face_selection='first') as e:
        first = e.extract(rgb_of('multi_face.jpg'))
    assert width >= np.ptp(first.landmarks[:, 0]) - 1e-6


def test_bad_face_selection_is_rejected():
    with pytest.raises(ValueError, match='face_selection'):
        AUExtractor(face_selection='loudest')
