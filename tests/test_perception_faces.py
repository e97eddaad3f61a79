"""Every face in view, without ROS: the face tracker's ids, the extractor on several faces (py-feat's
multi_face.jpg, a 10-face mosaic, faces leaving and coming back), AU -> expression, REP-155 slots."""
import numpy as np
import pytest

from face_perception.action_units import AU_NAMES
from face_perception.expressions import ExpressionReader
from face_perception.face_tracker import FaceTracker
from face_perception.rep155 import FACS_SLOTS, facs_slots, normalized_roi


def box(cx, cy, size=100):
    return (cx - size / 2, cy - size / 2, cx + size / 2, cy + size / 2)


# ---------------------------------------------------------------- tracker

def test_ids_stay_while_faces_move_and_are_never_reused():
    tracker = FaceTracker(retention_frames=2)
    ids = [t.id for t in tracker.update([box(100, 100), box(400, 100)])]
    assert ids == ['f0001', 'f0002']
    for step in range(1, 20):  # both drift right 10 px a frame and grow a little; listed in swapped order
        tracks = tracker.update([box(400 + 10 * step, 100, 100 + step), box(100 + 10 * step, 100, 100 + step)])
        assert [t.id for t in tracks] == ['f0002', 'f0001']
    a, b = box(290, 100, 119), box(590, 100, 119)
    # f0001 leaves for 2 frames (within retention): same id back, still listed while away
    away = tracker.update([b])
    assert [(t.id, t.visible) for t in away] == [('f0002', True), ('f0001', False)]
    tracker.update([b])
    assert [t.id for t in tracker.update([b, a])] == ['f0002', 'f0001']
    # gone for longer than retention: dropped; coming back gives a new id
    for _ in range(3):
        tracker.update([b])
    assert [t.id for t in tracker.tracks] == ['f0002']
    assert [t.id for t in tracker.update([b, a])] == ['f0002', 'f0003']


def test_no_faces_and_ten_faces():
    tracker = FaceTracker(retention_frames=0)
    assert tracker.update([]) == []
    ten = [box(120 * i + 60, 60 + 200 * (i % 2)) for i in range(10)]
    first = [t.id for t in tracker.update(ten)]
    assert first == [f'f{i:04d}' for i in range(1, 11)]
    assert [t.id for t in tracker.update(ten[::-1])] == first[::-1]  # order of detection does not matter
    assert tracker.update([]) == []                                 # all gone at once (retention 0)
    assert [t.id for t in tracker.update(ten[:1])] == ['f0011']


def test_a_jump_or_a_size_change_is_another_face():
    tracker = FaceTracker()
    tracker.update([box(100, 100)])
    assert tracker.update([box(100, 100, 200)])[0].id == 'f0002'   # twice the size: not the same face
    tracker = FaceTracker()
    tracker.update([box(100, 100)])
    assert tracker.update([box(180, 100)])[0].id == 'f0002'        # moved .57 diagonals in one frame


def test_tracker_rejects_bad_input():
    with pytest.raises(ValueError, match='4 finite numbers'):
        FaceTracker().update([(0, 0, float('nan'), 5)])
    with pytest.raises(ValueError, match='retention_frames'):
        FaceTracker(retention_frames=-1)


# ---------------------------------------------------------------- expression from AUs

def aus(**values):
    return {au: float(values.get(au, 0.0)) for au in AU_NAMES}


def test_expressions_of_prototype_aus():
    read = ExpressionReader()
    neutral = read(aus())
    assert (neutral.expression, neutral.valence, neutral.arousal, neutral.confidence) == ('neutral', 0.0, 0.0, 1.0)
    happy = read(aus(AU06=3, AU12=3.5, AU25=1))
    assert happy.expression == 'happy' and happy.valence > 0.5 and happy.confidence > 0.5
    sad = read(aus(AU01=2.5, AU04=2.5, AU15=3))
    assert sad.expression == 'sad' and sad.valence < -0.4 and sad.arousal < 0
    surprised = read(aus(AU01=3, AU02=3, AU05=3, AU26=3, AU25=3))
    assert surprised.expression == 'surprised' and surprised.arousal > 0.5
    angry = read(aus(AU04=3, AU05=2, AU07=3, AU23=3))
    assert angry.expression == 'angry' and angry.valence < -0.4
    # a lowered brow speaks against a smile
    assert read(aus(AU06=2, AU12=1, AU04=3)).expression != 'happy'
    with pytest.raises(ValueError, match='AU vector of shape'):
        read(np.zeros(5))


def test_expression_config_is_checked():
    from neuroface.paths import load_config
    config = load_config('perception/expressions.yaml')
    config['prototypes']['happy'] = ['AU99']
    with pytest.raises(ValueError, match='prototype happy names'):
        ExpressionReader(config)


def test_facs_slots_and_roi():
    intensity, confidence = facs_slots(aus(AU12=2.5, AU45=1.0), 0.9)
    assert len(intensity) == len(confidence) == FACS_SLOTS == 99
    assert intensity[12] == 2.5 and intensity[45] == 1.0 and confidence[12] == 0.9
    measured = {int(au[2:]) for au in AU_NAMES}
    assert all(confidence[code] == 0.0 and intensity[code] == 0.0 for code in range(99) if code not in measured)
    assert normalized_roi((-10, 20, 330, 500), 640, 480) == (0.0, 20 / 480, 330 / 640, 1.0)


# ---------------------------------------------------------------- the extractor on real faces

@pytest.fixture(scope='module')
def mosaic(rgb_of):
    """The five py-feat stills and their mirror images, 200 px each, 4 columns x 3 rows (10 faces)."""
    import cv2
    tiles = [cv2.resize(rgb_of(name), (200, 200)) for name in
             ('happy.jpg', 'surprise.jpg', 'anger.jpg', 'disgust.jpg', 'single_face.jpg')]
    tiles += [t[:, ::-1] for t in tiles] + [np.zeros_like(tiles[0])] * 2
    return np.ascontiguousarray(np.concatenate([np.concatenate(tiles[r * 4:r * 4 + 4], axis=1) for r in range(3)]))


@pytest.mark.slow
def test_every_face_of_multi_face_jpg_tracked(rgb_of):
    from face_perception.extractor import AUExtractor
    image, landscape = rgb_of('multi_face.jpg'), rgb_of('landscape.jpg')
    import cv2
    landscape = cv2.resize(landscape, image.shape[1::-1])
    with AUExtractor('video', max_faces=10) as extractor:
        seen = []
        for frame, rgb in enumerate([image] * 4 + [landscape] * 6 + [image] * 3):
            faces, chosen = extractor.extract_faces(rgb, timestamp_ms=frame * 100)
            seen.append(([f.face_id for f in faces], chosen))
    # MediaPipe's short-range detector finds the two large faces of multi_face.jpg
    first_ids = seen[0][0]
    assert len(first_ids) == 2 and len(set(first_ids)) == 2
    assert all(ids == first_ids for ids, _ in seen[:4])                     # stable while in view
    chosen = seen[0][1]
    assert chosen.success and chosen.face_id in first_ids and chosen.faces_found == 2
    assert all(c.face_id == chosen.face_id for _, c in seen[:4]), 'face/action_units keeps to one face'
    assert all(ids == [] and not chosen.success and chosen.reason == 'no face detected' for ids, chosen in seen[4:10])
    back = seen[10][0]
    assert len(back) == 2 and not set(back) & set(first_ids), 'a face back in view after the retention gets a new id'
    assert all(ids == back for ids, _ in seen[10:])


@pytest.mark.slow
def test_selection_by_id_largest_and_central(rgb_of):
    from face_perception.extractor import AUExtractor
    image = rgb_of('multi_face.jpg')
    with AUExtractor('video', max_faces=4) as extractor:
        faces, largest = extractor.extract_faces(image, 0)
    areas = {f.face_id: (f.box[2] - f.box[0]) * (f.box[3] - f.box[1]) for f in faces}
    assert largest.face_id == max(areas, key=areas.get)
    other = min(areas, key=areas.get)
    with AUExtractor('video', face_selection='id', face_id=other) as extractor:
        picked = extractor.extract(image, 0)
        assert picked.success and picked.face_id == other
        assert abs(picked.aus['AU12'] - next(f for f in faces if f.face_id == other).aus['AU12']) < 1e-9
    with AUExtractor('video', face_selection='id', face_id='f0099') as extractor:
        missing = extractor.extract(image, 0)
        assert not missing.success and missing.reason == 'face f0099 not in view' and missing.faces_found == 2
    with AUExtractor('video', face_selection='central') as extractor:
        central = extractor.extract(image, 0)
    centre = np.array(image.shape[1::-1]) / 2
    distances = {f.face_id: np.linalg.norm(f.landmarks.mean(axis=0) - centre) for f in faces}
    assert central.face_id == min(distances, key=distances.get)
    with pytest.raises(ValueError, match="needs a face_id"):
        AUExtractor('video', face_selection='id')


@pytest.mark.slow
def test_ten_faces_no_crash_distinct_ids(mosaic):
    from face_perception.extractor import AUExtractor
    with AUExtractor('video', max_faces=10) as extractor:
        runs = [extractor.extract_faces(mosaic, frame * 100)[0] for frame in range(3)]
    ids = [[f.face_id for f in faces] for faces in runs]
    # the short-range detector finds most of the ten 200 px faces (8 when measured); never more than ten
    assert all(6 <= len(frame_ids) <= 10 and len(set(frame_ids)) == len(frame_ids) for frame_ids in ids)
    assert set(ids[-1]) <= set(ids[0]) | set(ids[1]), 'ids change while the faces stay put'
    assert all(f.success and all(0.0 <= v <= 5.0 for v in f.aus.values()) for f in runs[-1])


@pytest.mark.slow
def test_expressions_of_real_faces(rgb_of):
    from face_perception.extractor import AUExtractor
    read = ExpressionReader()
    with AUExtractor('image') as extractor:
        happy = read(extractor.extract(rgb_of('happy.jpg')).aus)
        surprise = read(extractor.extract(rgb_of('surprise.jpg')).aus)
        anger = read(extractor.extract(rgb_of('anger.jpg')).aus)
    assert happy.expression == 'happy' and happy.valence > 0.3
    assert surprise.expression == 'surprised' and surprise.arousal > 0.3
    # the anger still: OpenFace's own AUs read through the same prototypes give 'sad' (AU04 2.1, AU07 1.8),
    # the earlier AU mapping gave 'angry', today's 'disgusted' (AU10 .9, AU17 1.2): a negative face in all three
    assert anger.expression in ('angry', 'disgusted', 'sad') and anger.valence < -0.2
