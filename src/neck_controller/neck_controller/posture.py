"""Head orientation <-> neck posture: yaw/pitch/roll (intrinsic z-y-x, REP-103 axes) and how a head
rotation is shared among the eight joints (config `rotation_share`).

All joints sit at their body origins with axes aligned at the zero posture, so the skull's
orientation depends only on the 24 joint angles and is computed here without MuJoCo.
"""
import numpy as np
from numba import njit


def rot_z(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rot_y(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_x(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def euler_to_matrix(ypr):
    yaw, pitch, roll = ypr
    return rot_z(yaw) @ rot_y(pitch) @ rot_x(roll)


def matrix_to_euler(r):
    yaw = np.arctan2(r[1, 0], r[0, 0])
    pitch = np.arcsin(np.clip(-r[2, 0], -1.0, 1.0))
    roll = np.arctan2(r[2, 1], r[2, 2])
    return np.array([yaw, pitch, roll])


def quat_to_matrix(q):
    """(w, x, y, z) unit quaternion -> rotation matrix."""
    w, x, y, z = np.asarray(q, dtype=float) / np.linalg.norm(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def matrix_to_quat(r):
    """Rotation matrix -> (w, x, y, z)."""
    tr = np.trace(r)
    if tr > 0:
        s = 2.0 * np.sqrt(tr + 1.0)
        q = [0.25 * s, (r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s]
    else:
        i = int(np.argmax(np.diag(r)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * np.sqrt(1.0 + r[i, i] - r[j, j] - r[k, k])
        q = [0.0, 0.0, 0.0, 0.0]
        q[0] = (r[k, j] - r[j, k]) / s
        q[1 + i] = 0.25 * s
        q[1 + j] = (r[j, i] + r[i, j]) / s
        q[1 + k] = (r[k, i] + r[i, k]) / s
    q = np.array(q)
    return q if q[0] >= 0 else -q


def rotation_error(r_target, r):
    """Rotation vector taking r to r_target, in the world frame (radians)."""
    e = r_target @ r.T
    angle = np.arccos(np.clip((np.trace(e) - 1.0) / 2.0, -1.0, 1.0))
    axis = np.array([e[2, 1] - e[1, 2], e[0, 2] - e[2, 0], e[1, 0] - e[0, 1]])
    s = np.sin(angle)
    if s < 1e-9:
        return 0.5 * axis
    return axis * (angle / (2.0 * s))


def skull_matrix(q):
    """Skull orientation for a 24-vector of joint angles (3 hinges z, y, x per link, base upward)."""
    return _compose_links(np.ascontiguousarray(q, dtype=np.float64))


@njit(cache=True)
def _compose_links(q):
    # r = prod over links of Rz(yaw) Ry(pitch) Rx(roll); the posture solver calls this ~30 times per
    # voluntary-controller tick, where 24 small numpy products per call cost more than the physics
    r = np.eye(3)
    link = np.empty((3, 3))
    out = np.empty((3, 3))
    for k in range(q.shape[0] // 3):
        cz, sz = np.cos(q[3 * k]), np.sin(q[3 * k])
        cy, sy = np.cos(q[3 * k + 1]), np.sin(q[3 * k + 1])
        cx, sx = np.cos(q[3 * k + 2]), np.sin(q[3 * k + 2])
        link[0, 0] = cz * cy
        link[0, 1] = cz * sy * sx - sz * cx
        link[0, 2] = cz * sy * cx + sz * sx
        link[1, 0] = sz * cy
        link[1, 1] = sz * sy * sx + cz * cx
        link[1, 2] = sz * sy * cx - cz * sx
        link[2, 0] = -sy
        link[2, 1] = cy * sx
        link[2, 2] = cy * cx
        for i in range(3):
            for j in range(3):
                out[i, j] = r[i, 0] * link[0, j] + r[i, 1] * link[1, j] + r[i, 2] * link[2, j]
        r[:, :] = out
    return r


class PostureMap:
    """Desired head orientation -> 24 joint angles that share it by `rotation_share`."""

    def __init__(self, rotation_share):
        self.share = np.asarray(rotation_share, dtype=float)   # (links, 3)

    def posture(self, amounts):
        """Joint angles when the head's (yaw, pitch, roll) amounts are shared out."""
        return (self.share * np.asarray(amounts)[None, :]).reshape(-1)

    def solve(self, ypr, guess=None, iterations=8, tol=1e-9):
        """Joint angles whose composed skull orientation equals euler `ypr` (Newton on the 3 amounts)."""
        target = euler_to_matrix(ypr)
        s = np.array(ypr if guess is None else guess, dtype=float)
        for _ in range(iterations):
            err = rotation_error(target, skull_matrix(self.posture(s)))
            if err @ err < tol * tol:
                break
            jac = np.zeros((3, 3))
            for k in range(3):
                ds = s.copy()
                ds[k] += 1e-6
                jac[:, k] = (rotation_error(target, skull_matrix(self.posture(ds))) - err) / 1e-6
            s = s - np.linalg.solve(jac, err)
        return self.posture(s), s
