"""Frames from a webcam, a video file, an image folder or a single image, with timestamps.

`open_source(spec)` picks the reader: an int or 'camera:N' is a webcam, a folder is an image
sequence (sorted by name), a file with an image suffix is a still, anything else a video.
"""
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

IMAGE_SUFFIXES = {'.jpg', '.jpeg', '.png', '.bmp', '.tif', '.tiff', '.webp'}


class FrameSourceError(RuntimeError):
    """An input that cannot be read; the message names it."""


@dataclass
class Frame:
    index: int          # 0-based
    timestamp: float    # seconds from the start of the input
    rgb: np.ndarray     # HxWx3 uint8
    name: str = ''      # file name for stills / folder images


def read_image(path):
    import cv2
    path = Path(path)
    if not path.is_file():
        raise FrameSourceError(f'{path}: no such image file')
    bgr = cv2.imread(str(path), cv2.IMREAD_COLOR)
    if bgr is None:
        raise FrameSourceError(f'{path}: not a readable image (corrupt or unsupported format)')
    return np.ascontiguousarray(bgr[:, :, ::-1])


class ImageSource:
    def __init__(self, paths, fps=1.0, loop=False):
        self.paths = list(paths)
        if not self.paths:
            raise FrameSourceError('image source: no images given')
        self.fps = fps
        self.loop = loop

    def __iter__(self):
        index = 0
        while True:
            for path in self.paths:
                yield Frame(index, index / self.fps, read_image(path), Path(path).name)
                index += 1
            if not self.loop:
                return


class VideoSource:
    def __init__(self, path, fps=None, loop=False):
        import cv2
        self.path = Path(path)
        if not self.path.is_file():
            raise FrameSourceError(f'{self.path}: no such video file')
        self._cv2 = cv2
        capture = cv2.VideoCapture(str(self.path))
        ok, _ = capture.read() if capture.isOpened() else (False, None)
        if not ok:
            capture.release()
            raise FrameSourceError(f'{self.path}: cannot decode video (corrupt, empty or unsupported codec)')
        self.native_fps = capture.get(cv2.CAP_PROP_FPS) or 30.0
        self.frame_count = int(capture.get(cv2.CAP_PROP_FRAME_COUNT))
        capture.release()
        self.fps = fps or self.native_fps
        self.loop = loop

    def __iter__(self):
        cv2 = self._cv2
        index = 0
        while True:
            capture = cv2.VideoCapture(str(self.path))
            step = self.native_fps / self.fps  # >1 drops frames, <1 repeats them
            source_index, next_pick = 0, 0.0
            while True:
                ok, bgr = capture.read()
                if not ok:
                    break
                while source_index >= next_pick - 1e-9:
                    yield Frame(index, index / self.fps, np.ascontiguousarray(bgr[:, :, ::-1]))
                    index += 1
                    next_pick += step
                source_index += 1
            capture.release()
            if not self.loop:
                return


class CameraSource:
    def __init__(self, device=0, fps=None, width=640, height=480):
        import cv2
        self._capture = cv2.VideoCapture(int(device))
        if not self._capture.isOpened():
            raise FrameSourceError(f'camera {device}: cannot open /dev/video{device}')
        self._capture.set(cv2.CAP_PROP_FRAME_WIDTH, width)
        self._capture.set(cv2.CAP_PROP_FRAME_HEIGHT, height)
        if fps:
            self._capture.set(cv2.CAP_PROP_FPS, fps)
        self.fps = fps or self._capture.get(cv2.CAP_PROP_FPS) or 30.0
        self.device = device

    def __iter__(self):
        start = time.monotonic()
        index = 0
        while True:
            ok, bgr = self._capture.read()
            if not ok:
                raise FrameSourceError(f'camera {self.device}: read failed')
            yield Frame(index, time.monotonic() - start, np.ascontiguousarray(bgr[:, :, ::-1]))
            index += 1


def open_source(spec, fps=None, loop=False):
    """A frame iterator for `spec` (see module docstring)."""
    if isinstance(spec, int) or str(spec).isdigit():
        return CameraSource(int(spec), fps=fps)
    spec = str(spec)
    if spec.startswith('camera:'):
        return CameraSource(int(spec.split(':', 1)[1]), fps=fps)
    path = Path(spec)
    if path.is_dir():
        images = sorted(p for p in path.iterdir() if p.suffix.lower() in IMAGE_SUFFIXES)
        if not images:
            raise FrameSourceError(f'{path}: folder holds no images ({", ".join(sorted(IMAGE_SUFFIXES))})')
        return ImageSource(images, fps=fps or 1.0, loop=loop)
    if not path.exists():
        raise FrameSourceError(f'{path}: no such file or folder')
    if path.suffix.lower() in IMAGE_SUFFIXES:
        return ImageSource([path], fps=fps or 1.0, loop=loop)
    return VideoSource(path, fps=fps, loop=loop)


def is_still_input(spec):
    """True for a single image or an image folder (IMAGE mode), False for video/camera (VIDEO mode)."""
    path = Path(str(spec))
    return path.is_dir() or path.suffix.lower() in IMAGE_SUFFIXES
