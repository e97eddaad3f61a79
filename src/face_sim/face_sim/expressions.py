"""Named expression presets (config/face/expressions.yaml) as activation vectors."""
import numpy as np

from .muscles import N_MUSCLES, activation_from_dict, neutral_activation

BASIC_EXPRESSIONS = ['joy', 'sadness', 'anger', 'fear', 'disgust', 'surprise']


def load_presets():
    from neuroface.paths import load_config
    return load_config('face/expressions.yaml')


def expression_activation(name, intensity=1.0):
    presets = load_presets()
    if name not in presets:
        raise ValueError(f'unknown expression {name!r}; known: {", ".join(sorted(presets))}')
    intensity = float(intensity)
    if not 0.0 <= intensity <= 1.0:
        raise ValueError(f'--intensity {intensity} is outside [0, 1]')
    a = activation_from_dict(presets[name])
    neutral = neutral_activation()
    return neutral + intensity * (a - neutral)
