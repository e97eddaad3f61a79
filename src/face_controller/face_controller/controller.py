"""Live AU stream -> muscle + jaw activations, with online normalization and a hold-then-relax
policy for frames without a face."""
import numpy as np

from face_controller.network import ExpressionNetwork, default_weights_path
from face_perception.normalization import OnlineAUNormalizer
from face_sim.muscles import neutral_activation


class ExpressionController:
    """update(aus or None, time_s) -> activation vector in network.actuator_names order, in [0, 1].

    With `normalize`, AUs are rescaled by a running per-AU range (the live counterpart of the
    thesis's per-video normalization); during its warm-up, by the network's training range. A frame
    with success=0 (aus=None) keeps the last good activations for `hold_time` seconds, then blends
    linearly to neutral over `relax_time`.
    """

    def __init__(self, network=None, normalize=True, warmup_frames=30, hold_time=0.5, relax_time=0.5):
        for name, value in (('hold_time', hold_time), ('relax_time', relax_time)):
            if not np.isfinite(value) or value < 0:
                raise ValueError(f'{name} must be a finite number >= 0 s, got {value}')
        self.network = network or ExpressionNetwork.load(default_weights_path())
        self.names = self.network.actuator_names
        self.neutral = neutral_activation()
        # while the running range warms up, the training set's range scales the AUs
        self.normalizer = (OnlineAUNormalizer(len(self.network.au_names), warmup_frames,
                                              warmup_range=(self.network.au_low, self.network.au_high))
                           if normalize else None)
        self.hold_time, self.relax_time = hold_time, relax_time
        self.last_good = self.neutral.copy()
        self.last_good_time = None

    def update(self, aus, time_s):
        if aus is not None:
            aus = np.asarray(aus, dtype=np.float64)
            if aus.shape != (len(self.network.au_names),) or not np.all(np.isfinite(aus)):
                aus = None  # a malformed vector counts as a frame without a face
        if aus is None:
            return self._without_face(time_s)
        aus = np.clip(aus, 0.0, 5.0)
        normalized = self.normalizer(aus) if self.normalizer is not None else self.network.normalize(aus)
        self.last_good = self.network.activations(normalized)
        self.last_good_time = time_s
        return self.last_good.copy()

    def _without_face(self, time_s):
        if self.last_good_time is None:
            return self.neutral.copy()
        waited = time_s - self.last_good_time - self.hold_time
        if waited <= 0:
            return self.last_good.copy()
        blend = 1.0 if self.relax_time == 0 else min(1.0, waited / self.relax_time)
        return (1.0 - blend) * self.last_good + blend * self.neutral
