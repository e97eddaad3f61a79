"""The skin texture, painted procedurally in the canonical UV layout: skin with noise and blush, darker
brows, red lips, a lash line and nostrils (DESIGN.md: the painted texture gave the best detector response)."""
import numpy as np

from .mesh import LEFT_BROW, LEFT_EYE, OUTER_LIPS, RIGHT_BROW, RIGHT_EYE


def paint_skin_texture(uv, config):
    """uv: 468 x 2 canonical landmark UVs (v downward).  Returns size x size x 3 uint8 (row 0 = v 0)."""
    import cv2
    size = int(config['size'])
    rng = np.random.default_rng(int(config['seed']))
    image = np.empty((size, size, 3), np.float32)
    image[:] = config['skin']
    noise = cv2.GaussianBlur(rng.normal(0, 1, (size, size)).astype(np.float32), (0, 0), 3) * 18
    fine = rng.normal(0, 4, (size, size)).astype(np.float32)
    image += (noise + fine)[..., None]
    px = lambda idx: np.round(uv[idx] * size).astype(np.int32)
    # blush on the cheeks, shadow at the sides of the nose
    blush = np.zeros((size, size), np.float32)
    for cheek in (50, 280):
        cv2.circle(blush, tuple(px(cheek)), size // 14, 1.0, -1)
    blush = cv2.GaussianBlur(blush, (0, 0), size / 30)
    image += blush[..., None] * np.array([18, -12, -10], np.float32)
    layer = np.zeros((size, size), np.float32)

    def paint(polygon_idx, color, blur, strength=1.0, thickness=None):
        mask = np.zeros((size, size), np.float32)
        pts = px(polygon_idx).reshape(-1, 1, 2)
        if thickness is None:
            cv2.fillPoly(mask, [pts], 1.0)
        else:
            cv2.polylines(mask, [pts], True, 1.0, thickness)
        if blur:
            mask = cv2.GaussianBlur(mask, (0, 0), blur)
        mask *= strength
        image[:] = image * (1 - mask[..., None]) + np.asarray(color, np.float32) * mask[..., None]

    for brow in (LEFT_BROW, RIGHT_BROW):
        paint(brow, config['brows'], size / 300, 0.85)
    paint(OUTER_LIPS, config['lips'], size / 400, 0.9)
    for eye in (LEFT_EYE, RIGHT_EYE):
        paint(eye, config['lash'], size / 500, 0.9, thickness=max(2, round(size * float(config['lash_thickness']))))
    for a, b in ((79, 238), (309, 458)):   # nostrils
        centre = (px(a) + px(b)) // 2
        cv2.ellipse(layer, tuple(int(c) for c in centre), (size // 90, size // 160), 0, 0, 360, 1.0, -1)
    layer = cv2.GaussianBlur(layer, (0, 0), size / 500)
    image[:] = image * (1 - 0.75 * layer[..., None]) + np.array([60, 30, 30], np.float32) * 0.75 * layer[..., None]
    return np.clip(image, 0, 255).astype(np.uint8)
