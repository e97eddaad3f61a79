"""The face at rest. MediaPipe's canonical mesh is an average face that reads startled: its brows sit 2.2 cm
above the eye line, its lips are parted 0.55 cm over the teeth (OpenFace reads it AU02 1.7, AU25 1.0) and its
chin is long (stomion to menton 2.4 times subnasale to stomion). Before the tissue is built, the brows come down,
the chin comes up and the lips close (config/face/tissue.yaml `rest_face`); the lid margins, the mouth corners
and everything outside the fall-offs stay where they are."""
import numpy as np

from .mesh import LOWER_INNER_LIP, N_LANDMARKS, RIGHT_BROW, LEFT_BROW, UPPER_INNER_LIP


def relax(vertices, cfg):
    """A copy of the canonical `vertices` (the first N_LANDMARKS are moved) with `cfg`'s brow drop, chin lift
    and lip closure applied."""
    v = np.array(vertices, dtype=np.float64)
    base = v[:N_LANDMARKS].copy()
    drop = float(cfg['brow_drop_cm'])
    if drop:
        # the brows' whole region moves down, fading with distance from the brow line (in the face plane) and
        # to nothing `brow_lid_clearance_cm` above the upper lid margins
        brow = base[RIGHT_BROW + LEFT_BROW, :2]
        distance = np.linalg.norm(base[:, None, :2] - brow[None], axis=2).min(axis=1)
        weight = np.exp(-(distance / float(cfg['brow_falloff_cm'])) ** 2)
        lids = base[[159, 386], 1].mean()
        weight *= np.clip((base[:, 1] - lids - float(cfg['brow_lid_clearance_cm'])) / float(cfg['brow_fade_cm']), 0, 1)
        v[:N_LANDMARKS, 1] -= drop * weight
    lift = float(cfg['chin_lift_cm'])
    if lift:
        # the lower face shortened: below the lower lip every node rises in proportion to its depth under the
        # lip, the chin's lowest point (landmark 152) by `chin_lift_cm`
        top, bottom = base[17, 1], base[152, 1]
        v[:N_LANDMARKS, 1] += lift * np.clip((top - base[:, 1]) / (top - bottom), 0.0, 1.0)
    if cfg['close_lips']:
        v[:N_LANDMARKS] = _close_lips(base, v[:N_LANDMARKS], cfg)
    return v


def _close_lips(base, v, cfg):
    """Each lip moves half the gap between the inner contours at its x (less `lip_gap_cm`) toward the other,
    fading over `lip_falloff_cm` from the inner contour and over `lip_corner_fade_cm` toward the corners."""
    upper, lower = base[UPPER_INNER_LIP], base[LOWER_INNER_LIP]
    x = base[:, 0]
    upper_y = np.interp(x, *_sorted_by_x(upper))
    lower_y = np.interp(x, *_sorted_by_x(lower))
    half_gap = 0.5 * np.maximum(upper_y - lower_y - float(cfg['lip_gap_cm']), 0.0)
    inner = np.r_[upper, lower]
    distance = np.linalg.norm(base[:, None, :] - inner[None], axis=2).min(axis=1)
    weight = np.clip(1.0 - distance / float(cfg['lip_falloff_cm']), 0.0, 1.0) ** 2
    # and to nothing at the corners: there the lips already meet, and their thin triangles, which the jaw's
    # split crosses, would turn over as the jaw opens
    corner = np.abs(inner[:, 0]).max()
    weight *= np.clip((corner - np.abs(x)) / float(cfg['lip_corner_fade_cm']), 0.0, 1.0)
    side = np.sign(base[:, 1] - 0.5 * (upper_y + lower_y))   # +1 upper lip (moves down), -1 lower lip (up)
    out = v.copy()
    out[:, 1] -= side * half_gap * weight
    return out


def _sorted_by_x(points):
    order = np.argsort(points[:, 0])
    return points[order, 0], points[order, 1]
