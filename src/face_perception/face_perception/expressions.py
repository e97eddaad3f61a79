"""A basic expression and valence/arousal from the 17 AU intensities, no ROS (config/perception/expressions.yaml).

Each basic expression has a prototype, the AUs that make it (EMFACS); its score is the mean over those
AUs of intensity / full_intensity, capped at 1, less the mean level of the AUs listed `against` it,
floored at 0, so 0..1. The expression is the best-scoring one, or
'neutral' when no score reaches `neutral_below`. Confidence: for an expression, how clearly it beats the
runner-up, (best - second) / best; for neutral, 1 - best / neutral_below. Valence and arousal are the
expressions' circumplex places weighted by score ** valence_sharpness, with neutral's (0, 0) weighted by
neutral_below ** valence_sharpness, so the leading expression dominates and weak AUs stay near the centre.
"""
from dataclasses import dataclass

import numpy as np

from face_perception.action_units import AU_NAMES
from neuroface.paths import load_config

NEUTRAL = 'neutral'


@dataclass
class ExpressionEstimate:
    expression: str     # hri_msgs/Expression name: neutral, happy, sad, surprised, scared, angry, disgusted
    valence: float      # -1..1
    arousal: float      # -1..1
    confidence: float   # 0..1
    scores: dict        # expression -> prototype score 0..1


class ExpressionReader:
    """aus (dict AU name -> 0-5 intensity, or a vector in AU_NAMES order) -> ExpressionEstimate."""

    def __init__(self, config=None):
        config = config if config is not None else load_config('perception/expressions.yaml')
        self.full_intensity = float(config['full_intensity'])
        self.neutral_below = float(config['neutral_below'])
        if not self.full_intensity > 0:
            raise ValueError(f'perception/expressions.yaml: full_intensity must be > 0, got {self.full_intensity}')
        if not 0 < self.neutral_below < 1:
            raise ValueError(f'perception/expressions.yaml: neutral_below must be in (0, 1), got {self.neutral_below}')
        self.prototypes = {name: tuple(aus) for name, aus in config['prototypes'].items()}
        for name, aus in self.prototypes.items():
            unknown = [au for au in aus if au not in AU_NAMES]
            if unknown or not aus:
                raise ValueError(f'perception/expressions.yaml: prototype {name} names {unknown or "no AUs"}; '
                                 f'known: {" ".join(AU_NAMES)}')
        self.against = {name: tuple(aus) for name, aus in (config.get('against') or {}).items()}
        for name, aus in self.against.items():
            unknown = [au for au in aus if au not in AU_NAMES]
            if name not in self.prototypes or unknown:
                raise ValueError(f'perception/expressions.yaml: against {name}: {unknown or "no such prototype"}')
        self.sharpness = float(config.get('valence_sharpness', 1.0))
        if not self.sharpness > 0:
            raise ValueError(f'perception/expressions.yaml: valence_sharpness must be > 0, got {self.sharpness}')
        self.circumplex = {name: np.asarray(config['circumplex'][name], dtype=float) for name in self.prototypes}

    def __call__(self, aus):
        if not isinstance(aus, dict):
            values = np.asarray(aus, dtype=float)
            if values.shape != (len(AU_NAMES),):
                raise ValueError(f'AU vector of shape {values.shape}, expected ({len(AU_NAMES)},) in AU_NAMES order')
            aus = dict(zip(AU_NAMES, values))
        level = {au: float(np.clip(aus[au] / self.full_intensity, 0.0, 1.0)) if np.isfinite(aus[au]) else 0.0
                 for au in AU_NAMES}
        scores = {name: max(0.0, float(np.mean([level[au] for au in prototype])) -
                            (float(np.mean([level[au] for au in self.against[name]])) if name in self.against else 0.0))
                  for name, prototype in self.prototypes.items()}
        ranked = sorted(scores.items(), key=lambda item: -item[1])
        (best_name, best), second = ranked[0], ranked[1][1] if len(ranked) > 1 else 0.0
        if best < self.neutral_below:
            expression, confidence = NEUTRAL, 1.0 - best / self.neutral_below
        else:
            expression, confidence = best_name, (best - second) / best
        weights = np.array([scores[name] for name in self.prototypes]) ** self.sharpness
        places = np.array([self.circumplex[name] for name in self.prototypes])
        valence, arousal = np.clip(weights @ places / (weights.sum() + self.neutral_below ** self.sharpness), -1.0, 1.0)
        return ExpressionEstimate(expression, float(valence), float(arousal), float(confidence), scores)
