"""Replay of an OpenFace CSV at its own timestamps, ROS-free: which rows are due after how many seconds,
and the AU vector of each as au_extractor publishes it. The openface_replay node is its ROS adapter."""
import numpy as np

from face_perception.action_units import AU_NAMES

VECTOR_NAMES = tuple(AU_NAMES) + ('success', 'confidence')  # face/action_units, as au_extractor names it


def action_unit_values(result):
    """face/action_units positions of a FaceResult: 17 AUs (0-5), success 1/0, confidence; a frame without
    a face gives all zeros, as au_extractor does."""
    if not result.success:
        return [0.0] * len(VECTOR_NAMES)
    return [float(v) for v in result.au_vector()] + [1.0, float(result.confidence)]


class OpenFaceReplay:
    """Schedules the rows of an OpenFaceTrack (face_perception.openface_csv.read_openface_track).

    Row k is due `(timestamp_k - timestamp_0) / rate` seconds after the start, or `k / fps / rate` with
    `fps` > 0 (for CSVs of stills, whose timestamps are all 0). With `loop`, each pass starts one frame gap
    (the median gap, or 1 / fps) after the last row of the one before, so the times keep increasing."""

    def __init__(self, track, rate=1.0, loop=False, fps=0.0):
        if not rate > 0:
            raise ValueError(f'rate must be > 0, got {rate}')
        if fps < 0:
            raise ValueError(f'fps must be >= 0 (0 = the CSV\'s timestamps), got {fps}')
        self.track, self.loop = track, loop
        count = len(track.results)
        if fps > 0:
            times, gap = np.arange(count) / fps, 1.0 / fps
        else:
            times = np.asarray(track.timestamps, dtype=float) - track.timestamps[0]
            if np.any(np.diff(times) <= 0):
                raise ValueError(f'{track.path}: timestamps must increase to be replayed at them (or give fps)')
            gap = float(np.median(np.diff(times))) if count >= 2 else 0.0
            if loop and count < 2:
                raise ValueError(f'{track.path}: one row cannot be looped at its timestamps; give fps')
        self.times = times / rate
        self.pass_duration = (times[-1] + gap) / rate
        self.duration = times[-1] / rate
        self.next_row = 0
        self.pass_index = 0

    @property
    def finished(self):
        return not self.loop and self.next_row >= len(self.times)

    def due(self, elapsed):
        """[(row index, seconds from the start, FaceResult)] of every row due by `elapsed` seconds (monotonic,
        from the start), each returned once, in order; late rows are all returned, none dropped."""
        rows = []
        while not self.finished:
            at = self.pass_index * self.pass_duration + self.times[self.next_row]
            if at > elapsed:
                break
            rows.append((self.next_row, at, self.track.results[self.next_row]))
            self.next_row += 1
            if self.loop and self.next_row == len(self.times):
                self.next_row, self.pass_index = 0, self.pass_index + 1
        return rows
