"""REP-155 (ROS4HRI) conventions for faces, as plain values: no ROS, no message packages.

The au_extractor node fills hri_msgs messages from these: /humans/faces/tracked (the ids of the faces
tracked, face_tracker), and per face /humans/faces/<id>/roi (the box normalized to the image),
/facs (FacialActionUnits: 99 intensity and 99 confidence slots indexed by FACS code) and /expression.
"""
import numpy as np

from face_perception.action_units import AU_NAMES

FACS_SLOTS = 99                                   # hri_msgs/FacialActionUnits: float32[99], index = FACS code
AU_CODES = {au: int(au[2:]) for au in AU_NAMES}   # 'AU01' -> 1 ... 'AU45' -> 45
FACES_NS = '/humans/faces'


def facs_slots(aus, confidence):
    """(intensity, confidence) lists of FACS_SLOTS floats: our 17 AUs (OpenFace 0-5 scale) in the slots
    of their FACS codes with the face's confidence; every code we do not measure 0 with confidence 0."""
    intensity, certainty = [0.0] * FACS_SLOTS, [0.0] * FACS_SLOTS
    for au, code in AU_CODES.items():
        value = float(aus[au])
        intensity[code] = value if np.isfinite(value) else 0.0
        certainty[code] = float(confidence) if np.isfinite(value) else 0.0
    return intensity, certainty


def normalized_roi(box, width, height):
    """(xmin, ymin, xmax, ymax) of a pixel box as fractions of the image, clipped to [0, 1]."""
    x0, y0, x1, y1 = box
    return (float(np.clip(x0 / width, 0, 1)), float(np.clip(y0 / height, 0, 1)),
            float(np.clip(x1 / width, 0, 1)), float(np.clip(y1 / height, 0, 1)))


def face_topic(face_id, name):
    """/humans/faces/<id>/<name>."""
    return f'{FACES_NS}/{face_id}/{name}'
