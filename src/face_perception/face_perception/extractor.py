"""AU extraction for one frame: detect faces, pick one, map blendshapes + geometry to 17 AUs and head pose."""
from dataclasses import dataclass, field

import numpy as np

from face_perception.action_units import AU_NAMES, AUMapping, au_features
from face_perception.head_pose import euler_xyz, quaternion_from_rotation, rotation_from_transform, translation_mm
from face_perception.landmarker import FaceLandmarker
from face_perception.neutral import NeutralBaseline

FACE_SELECTIONS = ('largest', 'central', 'first')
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

    `neutral`: the subject's neutral-face features (`neutral_features`), against which the relative
    features are read (face_perception.neutral). Without one, a video's neutral is a running low
    percentile of its frames and a still has none."""

    def __init__(self, running_mode='image', face_selection='largest', max_faces=4, mapping=None, model_path=None,
                 neutral=None):
        if face_selection not in FACE_SELECTIONS:
            raise ValueError(f'face_selection must be one of {FACE_SELECTIONS}, got {face_selection!r}')
        self.face_selection = face_selection
        self.landmarker = FaceLandmarker(running_mode, max_faces=max_faces, model_path=model_path)
        self.mapping = mapping if mapping is not None else AUMapping()
        self.neutral = NeutralBaseline(neutral, running=running_mode == 'video')

    def _pick(self, faces, width, height):
        if self.face_selection == 'first' or len(faces) == 1:
            return faces[0]
        if self.face_selection == 'largest':
            return max(faces, key=lambda f: (f.box()[2] - f.box()[0]) * (f.box()[3] - f.box()[1]))
        centre = np.array([width / 2, height / 2])
        return min(faces, key=lambda f: np.linalg.norm(f.pixel_landmarks().mean(axis=0) - centre))

    def extract(self, rgb, timestamp_ms=None):
        problem = check_frame(rgb)
        if problem:
            return FaceResult(False, reason=problem)
        faces = self.landmarker.detect(rgb, timestamp_ms)
        if not faces:
            return FaceResult(False, reason='no face detected')
        face = self._pick(faces, rgb.shape[1], rgb.shape[0])
        rotation = rotation_from_transform(face.transform)
        features = self.neutral.add_relative(au_features(face, rotation))
        aus = self.mapping(features) if self.mapping else {au: 0.0 for au in AU_NAMES}
        # MediaPipe gives no per-face score after tracking; a face whose landmarks leave the frame is less certain.
        inside = np.mean((face.landmarks[:, 0] >= 0) & (face.landmarks[:, 0] <= 1) &
                         (face.landmarks[:, 1] >= 0) & (face.landmarks[:, 1] <= 1))
        return FaceResult(True, confidence=round(float(inside), 3), aus=aus,
                          pose_euler=tuple(euler_xyz(rotation)),
                          pose_quaternion=tuple(quaternion_from_rotation(rotation)),
                          translation_mm=tuple(translation_mm(face.transform)),
                          landmarks=face.pixel_landmarks(), features=features, faces_found=len(faces))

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
