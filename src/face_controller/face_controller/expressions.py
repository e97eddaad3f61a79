"""Sampling muscle + jaw activations for the training data: the six basic expressions (thesis ch. 4),
blends of two of them, and random symmetric muscle pairs (config face_controller/expressions.yaml)."""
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
        self.mixture_share = float(self.config.get('mixture_share', 0.0))
        self.random_share = float(self.config.get('random_share', 0.0))
        self.random_pair_probability = float(self.config.get('random_pair_probability', 0.3))
        self.pairs = {}
        for name in muscle_names:
            self.pairs.setdefault(name.rsplit('_', 1)[0], []).append(self.index[name])
        for name, share in (('neutral_share', self.neutral_share), ('mixture_share', self.mixture_share),
                            ('random_share', self.random_share),
                            ('random_pair_probability', self.random_pair_probability)):
            if not 0.0 <= share <= 1.0:
                raise ValueError(f'face_controller/expressions.yaml: {name} {share} not in [0, 1]')
        self.weights = {}
        for expression in EXPRESSIONS:
            if expression not in self.config['expressions']:
                raise ValueError(f'face_controller/expressions.yaml: no weight set for {expression}')
            w = np.zeros(len(self.actuator_names))
            for pair, weight in self.config['expressions'][expression].items():
                sides = self.pairs.get(pair)
                if not sides:
                    raise ValueError(f'face_controller/expressions.yaml: {expression}: unknown muscle pair {pair!r}')
                if not 0.0 <= weight <= 1.0:
                    raise ValueError(f'face_controller/expressions.yaml: {expression}.{pair}: weight {weight} not in [0, 1]')
                w[sides] = weight
            self.weights[expression] = w

    def label_of(self, sample_index, block):
        """Expressions take turns in blocks of `block` samples, so any prefix of a data set is balanced."""
        return EXPRESSIONS[(sample_index // block) % len(EXPRESSIONS)]

    def sample(self, rng, expression):
        """(activation vector, intensity s, label). A neutral_share of draws are near-neutral; of the
        others, a random_share are random pairs (label 'random', s = the largest activation), and a
        mixture_share of the rest blend in a second expression with its own intensity."""
        neutral = rng.random() < self.neutral_share
        weights = self._varied_weights(rng, expression)
        s = rng.uniform(0.0, 0.1) if neutral else rng.uniform(0.0, 1.0)
        activation = weights * s
        label = NEUTRAL if neutral else expression
        if not neutral and self.random_share > 0 and rng.random() < self.random_share:
            activation = self._random_pairs(rng)
            s, label = float(activation.max()), 'random'
        elif not neutral and self.mixture_share > 0 and rng.random() < self.mixture_share:
            others = [e for e in EXPRESSIONS if e != expression]
            partner = others[rng.integers(len(others))]
            s_partner = rng.uniform(0.0, 1.0)
            # a muscle both expressions use takes the stronger of the two
            activation = np.maximum(activation, self._varied_weights(rng, partner) * s_partner)
            s, label = max(s, s_partner), f'{expression}+{partner}'
        activation[self.index['jaw_rotation']] = rng.uniform(0.0, 0.1) if neutral else rng.uniform(0.0, 1.0)
        activation[self.index['jaw_slide']] = 0.5
        activation[self.index['jaw_twist']] = 0.5
        return activation, s, label

    def _random_pairs(self, rng):
        """Each muscle pair on with random_pair_probability, both sides at one level ~ U[0, 1]."""
        activation = np.zeros(len(self.actuator_names))
        for indices in self.pairs.values():
            if rng.random() < self.random_pair_probability:
                activation[indices] = rng.uniform(0.0, 1.0)
        return activation

    def _varied_weights(self, rng, expression):
        w = self.weights[expression].copy()
        nonzero = w > 0
        w[nonzero] = np.clip(w[nonzero] * (1.0 + rng.uniform(-self.variation, self.variation, nonzero.sum())), 0, 1)
        return w
