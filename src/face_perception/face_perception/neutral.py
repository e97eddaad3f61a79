"""A subject's neutral face, for the features read relative to it (config/perception/neutral.yaml).

Some landmark geometry differs more between people at rest than one person's muscles change it: the
lower lip to chin distance is the example (AU17). OpenFace's dynamic models handle this by
subtracting each person's neutral; here each such feature gets a '<name>_rel' twin, the feature
minus the subject's neutral value, which the AU mapping may weigh like any other feature.
"""
import numpy as np

from neuroface.paths import load_config


class NeutralBaseline:
    """The neutral value of each relative feature: fixed (from a neutral image), running (a low
    percentile of a stream's frames so far) or unknown (every '_rel' feature reads 0)."""

    def __init__(self, neutral=None, running=False, config=None):
        config = config if config is not None else load_config('perception/neutral.yaml')
        self.names = tuple(config['relative_features'])
        self.percentile = float(config['running_percentile'])
        window = int(config['window_frames'])
        # the percentile over a full window costs ~1.8 ms a frame on a loaded core; after `window` frames
        # it moves by a frame's worth only every few frames, so it is recomputed every `update_every` frames
        self.update_every = int(config.get('update_every_frames', 1))
        if not 0.0 <= self.percentile <= 100.0:
            raise ValueError(f'perception/neutral.yaml: running_percentile must be in [0, 100], got {self.percentile}')
        if window < 1:
            raise ValueError(f'perception/neutral.yaml: window_frames must be >= 1, got {window}')
        if self.update_every < 1:
            raise ValueError(f'perception/neutral.yaml: update_every_frames must be >= 1, got {self.update_every}')
        self.fixed = None
        self.running = running
        # the last `window` frames' values, one row per frame (a ring), read by one percentile call per refresh
        self.history = np.zeros((window, len(self.names)))
        self.seen = 0
        self._running_value = None               # the running neutral last computed, and at which `seen`
        self._computed_at = 0
        if neutral is not None:
            self.set(neutral)

    def set(self, neutral_features):
        """Fix the neutral to these feature values (a dict holding at least the relative features)."""
        missing = [name for name in self.names if name not in neutral_features]
        if missing:
            raise ValueError(f'neutral features lack {missing}; expected the features of a neutral face')
        values = {name: float(neutral_features[name]) for name in self.names}
        bad = [name for name, v in values.items() if not np.isfinite(v)]
        if bad:
            raise ValueError(f'neutral features {bad} are not finite')
        self.fixed = values

    def add_relative(self, features):
        """Add '<name>_rel' to `features` (in place) and return it."""
        values = np.array([features[name] for name in self.names], dtype=float)
        if self.fixed is None and self.running and np.all(np.isfinite(values)):
            self.history[self.seen % len(self.history)] = values
            self.seen += 1
        base = self._neutral_values()
        for k, name in enumerate(self.names):
            features[name + '_rel'] = 0.0 if base is None else float(values[k] - base[k])
        return features

    def _neutral_values(self):
        if self.fixed is not None:
            return [self.fixed[name] for name in self.names]
        if self.running and self.seen:
            # every frame over the first 10 x `update_every` frames (the neutral of a short clip moves
            # fast, and a percentile of a few rows is cheap), then every `update_every` frames
            if (self._running_value is None or self.seen <= 10 * self.update_every or
                    self.seen - self._computed_at >= self.update_every):
                self._running_value = np.percentile(self.history[:min(self.seen, len(self.history))],
                                                    self.percentile, axis=0)
                self._computed_at = self.seen
            return self._running_value
        return None
