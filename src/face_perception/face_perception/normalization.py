"""Per-AU normalization (thesis 5.2.2): synthetic and real AU ranges differ, so each AU class is
rescaled over a data set or a whole video; a live stream uses a running version of the same.

Normalized intensity = 5 * (x - low) / (high - low), clipped to [0, 5], where low/high are the
per-AU minimum and maximum over the set (robust option: percentiles). An AU that never varies
(high - low < min_range) keeps its raw value, so a flat channel is not blown up to noise.
"""
import numpy as np


def fit_range(values, low_percentile=0.0, high_percentile=100.0):
    """(low, high) per column of an (N, n_aus) array, over finite rows only."""
    values = np.asarray(values, dtype=np.float64)
    if values.ndim != 2 or len(values) == 0:
        raise ValueError(f'expected an (N, n_aus) array with N >= 1, got shape {values.shape}')
    finite = values[np.all(np.isfinite(values), axis=1)]
    if len(finite) == 0:
        raise ValueError('no finite rows to normalize over')
    return np.percentile(finite, low_percentile, axis=0), np.percentile(finite, high_percentile, axis=0)


def apply_range(values, low, high, min_range=0.25):
    values = np.asarray(values, dtype=np.float64)
    span = high - low
    flat = span < min_range
    scaled = 5.0 * (values - low) / np.where(flat, 1.0, span)
    return np.clip(np.where(flat, values, scaled), 0.0, 5.0)


def normalize_set(values, low_percentile=0.0, high_percentile=100.0, min_range=0.25):
    """Normalize a whole data set / video at once."""
    low, high = fit_range(values, low_percentile, high_percentile)
    return apply_range(values, low, high, min_range)


class OnlineAUNormalizer:
    """Running per-AU min/max for live streams.

    Warm-up: for the first `warmup_frames` frames the range is gathered (the range of a few frames
    is not yet informative) and the values are scaled by `warmup_range` (low, high) where given,
    e.g. the network's training range, else passed through raw (clipped to 0-5). After that each
    AU's range expands instantly to new extremes and contracts slowly (`decay` per frame towards
    the current value), so one outlier does not freeze the scale for the rest of the stream.
    """

    def __init__(self, n_aus=17, warmup_frames=30, decay=0.001, min_range=0.25, warmup_range=None):
        if warmup_range is not None:
            warmup_range = tuple(np.asarray(bound, dtype=np.float64) for bound in warmup_range)
            if len(warmup_range) != 2 or any(bound.shape != (n_aus,) for bound in warmup_range):
                raise ValueError(f'warmup_range must be (low, high), each of {n_aus} values')
        self.warmup_range = warmup_range
        if warmup_frames < 0:
            raise ValueError(f'warmup_frames must be >= 0, got {warmup_frames}')
        if not 0.0 <= decay < 1.0:
            raise ValueError(f'decay must be in [0, 1), got {decay}')
        self.n_aus, self.warmup_frames, self.decay, self.min_range = n_aus, warmup_frames, decay, min_range
        self.reset()

    def reset(self):
        self.low = np.full(self.n_aus, np.inf)
        self.high = np.full(self.n_aus, -np.inf)
        self.frames = 0

    @property
    def warming_up(self):
        return self.frames < self.warmup_frames

    def __call__(self, values):
        values = np.asarray(values, dtype=np.float64)
        if values.shape != (self.n_aus,):
            raise ValueError(f'expected {self.n_aus} AU values, got shape {values.shape}')
        if not np.all(np.isfinite(values)):
            raise ValueError('AU values contain NaN or inf')
        if self.frames > 0:
            self.low += self.decay * (values - self.low)
            self.high += self.decay * (values - self.high)
        self.low = np.minimum(self.low, values)
        self.high = np.maximum(self.high, values)
        self.frames += 1
        if self.frames <= self.warmup_frames:
            if self.warmup_range is not None:
                return apply_range(values, *self.warmup_range, self.min_range)
            return np.clip(values, 0.0, 5.0)
        return apply_range(values, self.low, self.high, self.min_range)
