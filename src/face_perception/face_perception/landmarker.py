"""MediaPipe FaceLandmarker behind one small class: RGB frame in, per-face landmarks, blendshapes, pose out."""
from dataclasses import dataclass

import numpy as np

from neuroface import mediapipe_start, quiet
from neuroface.assets import face_landmarker_model


@dataclass
class FaceObservation:
    landmarks: np.ndarray          # (478, 3) normalized image coords x, y in [0, 1], z relative depth
    blendshapes: dict              # ARKit-style name -> score 0..1
    transform: np.ndarray          # (4, 4) canonical face -> camera (OpenGL axes, cm)
    image_size: tuple              # (width, height) in pixels

    def pixel_landmarks(self):
        w, h = self.image_size
        return self.landmarks[:, :2] * np.array([w, h])

    def box(self):
        """(x0, y0, x1, y1) pixel bounding box of the landmarks."""
        pts = self.pixel_landmarks()
        return (*pts.min(axis=0), *pts.max(axis=0))


class FaceLandmarker:
    """One FaceLandmarker in IMAGE or VIDEO mode; VIDEO mode needs increasing timestamps."""

    def __init__(self, running_mode='image', max_faces=4, model_path=None, min_detection_confidence=0.5):
        if running_mode not in ('image', 'video'):
            raise ValueError(f"running_mode must be 'image' or 'video', got {running_mode!r}")
        with quiet.native_start_up():   # absl / TF Lite start-up lines on fd 2 (NEUROFACE_VERBOSE=1 shows them)
            mp = mediapipe_start.import_mediapipe()   # without matplotlib.pyplot (mp.solutions' drawing helpers)
            from mediapipe.tasks.python import BaseOptions, vision
        self._mp = mp
        self.running_mode = running_mode
        options = vision.FaceLandmarkerOptions(
            base_options=BaseOptions(model_asset_path=model_path or face_landmarker_model()),
            running_mode=vision.RunningMode.IMAGE if running_mode == 'image' else vision.RunningMode.VIDEO,
            num_faces=max_faces,
            min_face_detection_confidence=min_detection_confidence,
            output_face_blendshapes=True,
            output_facial_transformation_matrixes=True,
        )
        with quiet.native_start_up():
            self._landmarker = vision.FaceLandmarker.create_from_options(options)
        self._last_timestamp_ms = -1

    def detect(self, rgb, timestamp_ms=None):
        """All faces in an HxWx3 uint8 RGB frame, as FaceObservation."""
        rgb = np.ascontiguousarray(rgb)
        image = self._mp.Image(image_format=self._mp.ImageFormat.SRGB, data=rgb)
        if self.running_mode == 'video':
            if timestamp_ms is None:
                timestamp_ms = self._last_timestamp_ms + 33
            # MediaPipe rejects non-increasing timestamps; nudge instead of failing on a repeated stamp.
            timestamp_ms = max(int(timestamp_ms), self._last_timestamp_ms + 1)
            self._last_timestamp_ms = timestamp_ms
            result = self._landmarker.detect_for_video(image, timestamp_ms)
        else:
            result = self._landmarker.detect(image)
        size = (rgb.shape[1], rgb.shape[0])
        faces = []
        for i, landmarks in enumerate(result.face_landmarks):
            points = np.array([(p.x, p.y, p.z) for p in landmarks], dtype=np.float64)
            scores = {c.category_name: float(c.score) for c in result.face_blendshapes[i]}
            transform = np.array(result.facial_transformation_matrixes[i], dtype=np.float64).reshape(4, 4)
            faces.append(FaceObservation(points, scores, transform, size))
        return faces

    def close(self):
        self._landmarker.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
