"""AU extraction for one frame: detect every face, track their ids, map blendshapes + geometry to 17 AUs
and head pose per face, and pick the one face the avatar follows."""
from dataclasses import dataclass, field

import numpy as np

from face_perception.action_units import AU_NAMES, AUMapping, au_features
from face_perception.head_pose import euler_xyz, quaternion_from_rotation, rotation_from_transform, translation_mm
from face_perception.face_tracker import FaceTracker
from face_perception.landmarker import FaceLandmarker
from face_perception.neutral import NeutralBaseline

FACE_SELECTIONS = ('largest', 'central', 'first', 'id')
PIXEL_SHIFTS = ((0, 0), (1, 0), (0, 1), (-1, 0), (0, -1), (2, 1), (-1, 2))


@dataclass
class FaceResult:
    success: bool
    confidence: float = 0.0
    aus: dict = field(default_factory=lambda: {au: 0.0 for au in AU_NAMES})
    pose_euler: tuple = (0.0, 0.0, 0.0)          # OpenFace pose_Rx, pose_Ry, pose_Rz (rad)
    pose_quaternion: tuple = (0.0, 0.0, 0.0, 1.0)  # x, y, z, w (camera frame, OpenCV axes)
    translation_mm: tuple = (0.0, 0.0, 0.0)
    landmarks: np.ndarray = None                 # (478, 2) pixels
    features: dict = None
    faces_found: int = 0
    reason: str = ''
    face_id: str = ''                            # the tracker's id of this face (face_tracker)
    box: tuple = None                            # (x0, y0, x1, y1) pixel box of the landmarks

    def au_vector(self):
        return np.array([self.aus[a] for a in AU_NAMES])


def check_frame(rgb):
    """Reject what MediaPipe would crash on, with a message that says what was expected."""
    if not isinstance(rgb, np.ndarray):
        return f'frame is {type(rgb).__name__}, expected a numpy array'
    if rgb.ndim != 3 or rgb.shape[2] != 3:
        return f'frame shape {rgb.shape}, expected HxWx3'
    if rgb.dtype != np.uint8:
        return f'frame dtype {rgb.dtype}, expected uint8'
    if rgb.shape[0] < 32 or rgb.shape[1] < 32:
        return f'frame {rgb.shape[1]}x{rgb.shape[0]} is smaller than 32x32'
    return ''


class AUExtractor:
    """Frame in, FaceResult out. running_mode 'video' for streams, 'image' for stills.

    Every face in view is read (up to `max_faces`, MediaPipe's num_faces) and given an id by a
    FaceTracker (video mode: ids stay while a face stays in view; image mode: each still on its own).
    `extract` returns the face chosen by `face_selection`: 'largest' (box area), 'central' (nearest the
    image centre), 'first' (the face tracked longest) or 'id' (the face `face_id`). In video mode the
    choice sticks: the chosen face is followed while it stays in view, and a new one is chosen only
    when it has gone. `extract_faces` returns every face.

    `neutral`: the subject's neutral-face features (`neutral_features`), against which the relative
    features are read (face_perception.neutral). Without one, a video's neutral is a running low
    percentile of its frames (the chosen face's frames; every other face keeps its own) and a still has none."""

    def __init__(self, running_mode='image', face_selection='largest', max_faces=4, mapping=None, model_path=None,
                 neutral=None, face_id='', tracker=None):
        if face_selection not in FACE_SELECTIONS:
            raise ValueError(f'face_selection must be one of {FACE_SELECTIONS}, got {face_selection!r}')
        if face_selection == 'id' and not face_id:
            raise ValueError("face_selection 'id' needs a face_id (e.g. 'f0001')")
        if int(max_faces) != max_faces or max_faces < 1:
            raise ValueError(f'max_faces must be a whole number >= 1, got {max_faces}')
        self.face_selection = face_selection
        self.face_id = face_id
        self.running_mode = running_mode
        self.landmarker = FaceLandmarker(running_mode, max_faces=int(max_faces), model_path=model_path)
        self.mapping = mapping if mapping is not None else AUMapping()
        self._neutral_features = neutral
        self.neutral = NeutralBaseline(neutral, running=running_mode == 'video')
        self._other_neutrals = {}                # face id -> NeutralBaseline of faces not chosen
        self.tracker = tracker if tracker is not None else FaceTracker()
        self._followed = None                    # id of the face `extract` follows (video mode)

    def _choose(self, candidates, width, height):
        """The index into `candidates` ((face id, FaceObservation) detected now) of the face to follow, or None."""
        ids = [face_id for face_id, _ in candidates]
        if self.face_selection == 'id':
            return ids.index(self.face_id) if self.face_id in ids else None
        if self.running_mode == 'video' and self._followed in ids:
            return ids.index(self._followed)
        if self.face_selection == 'first':
            ages = {t.id: t.first_frame for t in self.tracker.tracks}
            chosen = min(range(len(ids)), key=lambda i: ages.get(ids[i], 0))
        elif self.face_selection == 'largest':
            def area(i):
                x0, y0, x1, y1 = candidates[i][1].box()
                return (x1 - x0) * (y1 - y0)
            chosen = max(range(len(ids)), key=area)
        else:
            centre = np.array([width / 2, height / 2])
            chosen = min(range(len(ids)),
                         key=lambda i: np.linalg.norm(candidates[i][1].pixel_landmarks().mean(axis=0) - centre))
        self._followed = ids[chosen] if self.running_mode == 'video' else None
        return chosen

    def extract_faces(self, rgb, timestamp_ms=None):
        """(every face in view as FaceResult with face_id and box, in detection order; the chosen one, or
        a success=False FaceResult saying why there is none)."""
        problem = check_frame(rgb)
        if problem:
            return [], FaceResult(False, reason=problem)
        faces = self.landmarker.detect(rgb, timestamp_ms)
        if self.running_mode == 'image':  # stills are unrelated: ids per still
            self.tracker = FaceTracker(self.tracker.max_centre_distance, self.tracker.max_scale_change,
                                       self.tracker.retention_frames, self.tracker.id_prefix)
        tracks = [t for t in self.tracker.update([face.box() for face in faces]) if t.visible]
        ids = {t.detection: t.id for t in tracks}
        candidates = [(ids[i], face) for i, face in enumerate(faces)]
        live = {t.id for t in self.tracker.tracks}
        for gone in set(self._other_neutrals) - live:
            del self._other_neutrals[gone]
        if not candidates:
            return [], FaceResult(False, reason='no face detected')
        chosen = self._choose(candidates, rgb.shape[1], rgb.shape[0])
        # every face read against a neutral of its own; the chosen face's is self.neutral (as with one face)
        results = [self._result(face_id, face, self.neutral if i == chosen else self._other_neutral(face_id),
                                len(faces)) for i, (face_id, face) in enumerate(candidates)]
        if chosen is None:
            return results, FaceResult(False, reason=f'face {self.face_id} not in view', faces_found=len(faces))
        return results, results[chosen]

    def _other_neutral(self, face_id):
        if face_id not in self._other_neutrals:
            self._other_neutrals[face_id] = NeutralBaseline(self._neutral_features, running=self.running_mode == 'video')
        return self._other_neutrals[face_id]

    def _result(self, face_id, face, neutral, faces_found):
        rotation = rotation_from_transform(face.transform)
        features = neutral.add_relative(au_features(face, rotation))
        aus = self.mapping(features) if self.mapping else {au: 0.0 for au in AU_NAMES}
        # MediaPipe gives no per-face score after tracking; a face whose landmarks leave the frame is less certain.
        inside = np.mean((face.landmarks[:, 0] >= 0) & (face.landmarks[:, 0] <= 1) &
                         (face.landmarks[:, 1] >= 0) & (face.landmarks[:, 1] <= 1))
        return FaceResult(True, confidence=round(float(inside), 3), aus=aus,
                          pose_euler=tuple(euler_xyz(rotation)),
                          pose_quaternion=tuple(quaternion_from_rotation(rotation)),
                          translation_mm=tuple(translation_mm(face.transform)),
                          landmarks=face.pixel_landmarks(), features=features, faces_found=faces_found,
                          face_id=face_id, box=tuple(float(v) for v in face.box()))

    def extract(self, rgb, timestamp_ms=None):
        """The chosen face's FaceResult (success=False with a reason when there is none)."""
        return self.extract_faces(rgb, timestamp_ms)[1]

    def extract_mean(self, rgb, shifts=PIXEL_SHIFTS):
        """AUs of a still as the mean over copies shifted by a pixel or two (`shifts`, (dy, dx)).

        MediaPipe's reading of one rendered face moves with a one-pixel shift by about 0.03 (AU04,
        AU09) to 0.1 (AU06) on the 0-5 scale; averaging brings a small rise above that.  Returns
        (mean, standard deviation) dicts over the shifts that found a face, or None if none did."""
        readings = [result.au_vector() for result in self.extract_shifted(rgb, shifts)]
        if not readings:
            return None
        readings = np.array(readings)
        mean, sd = readings.mean(axis=0), readings.std(axis=0)
        return dict(zip(AU_NAMES, mean.tolist())), dict(zip(AU_NAMES, sd.tolist()))

    def extract_shifted(self, rgb, shifts=PIXEL_SHIFTS):
        """The successful results for copies of a still shifted by `shifts` ((dy, dx) pixels)."""
        results = (self.extract(np.ascontiguousarray(np.roll(rgb, (dy, dx), axis=(0, 1)))) for dy, dx in shifts)
        return [result for result in results if result.success]

    def close(self):
        self.landmarker.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def neutral_features(rgb, source='the neutral image', model_path=None):
    """Features of a neutral face (mean over pixel-shifted copies, as `extract_mean`), for `neutral=`."""
    problem = check_frame(rgb)
    if problem:
        raise ValueError(f'{source}: {problem}')
    with AUExtractor(running_mode='image', model_path=model_path) as extractor:
        readings = [result.features for result in extractor.extract_shifted(rgb)]
    if not readings:
        raise ValueError(f'{source}: no face detected, so it cannot serve as the neutral face')
    return {name: float(np.mean([r[name] for r in readings])) for name in readings[0] if not name.endswith('_rel')}


def neutral_from_image(image_path, what='neutral image'):
    """`neutral_features` of a neutral photo file (None for no path: '' or None); errors name `what` and
    the file."""
    from pathlib import Path
    if not image_path:
        return None
    from face_perception.frame_sources import IMAGE_SUFFIXES, FrameSourceError, open_source
    path = Path(image_path)
    if path.is_dir() or path.suffix.lower() not in IMAGE_SUFFIXES:
        raise ValueError(f'{what} {path}: expected one image file ({", ".join(sorted(IMAGE_SUFFIXES))})')
    try:
        frame = next(iter(open_source(str(path))))
    except FrameSourceError as error:       # missing or unreadable: a ValueError like every other bad input here
        raise ValueError(f'{what}: {error}') from error
    return neutral_features(frame.rgb, f'{what} {path}')
