"""Sampling muscle + jaw activations for the six basic expressions (thesis ch. 4 training data)."""
import numpy as np

from neuroface.paths import load_config

EXPRESSIONS = ('joy', 'sadness', 'anger', 'fear', 'disgust', 'surprise')
NEUTRAL = 'neutral'


class ExpressionSampler:
    """Draws activation vectors in face_sim's ACTUATOR_NAMES order (52 muscles, then the jaw)."""

    def __init__(self, actuator_names, muscle_names, config=None):
        self.config = config if config is not None else load_config('face_controller/expressions.yaml')
        self.actuator_names = list(actuator_names)
        self.index = {name: i for i, name in enumerate(self.actuator_names)}
        self.variation = float(self.config['variation'])
        self.neutral_share = float(self.config.get('neutral_share', 0.0))
        self.weights = {}
        for expression in EXPRESSIONS:
            if expression not in self.config['expressions']:
                raise ValueError(f'face_controller/expressions.yaml: no weight set for {expression}')
            w = np.zeros(len(self.actuator_names))
            for pair, weight in self.config['expressions'][expression].items():
                sides = [m for m in muscle_names if m.rsplit('_', 1)[0] == pair]
                if not sides:
                    raise ValueError(f'face_controller/expressions.yaml: {expression}: unknown muscle pair {pair!r}')
                if not 0.0 <= weight <= 1.0:
                    raise ValueError(f'face_controller/expressions.yaml: {expression}.{pair}: weight {weight} not in [0, 1]')
                for name in sides:
                    w[self.index[name]] = weight
            self.weights[expression] = w

    def label_of(self, sample_index, block):
        """Expressions take turns in blocks of `block` samples, so any prefix of a data set is balanced."""
        return EXPRESSIONS[(sample_index // block) % len(EXPRESSIONS)]

    def sample(self, rng, expression):
        """(activation vector, intensity s, label); a neutral_share of draws are near-neutral."""
        neutral = rng.random() < self.neutral_share
        w = self.weights[expression].copy()
        nonzero = w > 0
        w[nonzero] = np.clip(w[nonzero] * (1.0 + rng.uniform(-self.variation, self.variation, nonzero.sum())), 0, 1)
        s = rng.uniform(0.0, 0.1) if neutral else rng.uniform(0.0, 1.0)
        activation = w * s
        activation[self.index['jaw_rotation']] = rng.uniform(0.0, 0.1) if neutral else rng.uniform(0.0, 1.0)
        activation[self.index['jaw_slide']] = 0.5
        activation[self.index['jaw_twist']] = 0.5
        return activation, s, (NEUTRAL if neutral else expression)
