"""Head pose in OpenFace's convention from MediaPipe's facial transformation matrix.

MediaPipe gives canonical-face -> camera in OpenGL axes (y up, z towards the viewer, cm).
OpenFace reports the rotation in the camera frame with x right, y down, z forward, as Euler
angles of R = Rx(pose_Rx) @ Ry(pose_Ry) @ Rz(pose_Rz), in radians, and translation in mm.
"""
import numpy as np

_GL_TO_CV = np.diag([1.0, -1.0, -1.0])


def rotation_from_transform(transform):
    """Camera-frame (OpenCV axes) head rotation matrix from a 4x4 MediaPipe transform."""
    rotation = np.asarray(transform, dtype=np.float64)[:3, :3]
    # strip any scale MediaPipe's Procrustes fit left in the matrix
    u, _, vt = np.linalg.svd(rotation)
    rotation = u @ vt
    return _GL_TO_CV @ rotation @ _GL_TO_CV


def euler_xyz(rotation):
    """(rx, ry, rz) with R = Rx @ Ry @ Rz, the decomposition OpenFace writes as pose_Rx/Ry/Rz."""
    r = np.asarray(rotation)
    ry = np.arcsin(np.clip(r[0, 2], -1.0, 1.0))
    rx = np.arctan2(-r[1, 2], r[2, 2])
    rz = np.arctan2(-r[0, 1], r[0, 0])
    return np.array([rx, ry, rz])


def rotation_from_euler_xyz(rx, ry, rz):
    cx, sx, cy, sy, cz, sz = np.cos(rx), np.sin(rx), np.cos(ry), np.sin(ry), np.cos(rz), np.sin(rz)
    x = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    y = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    z = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return x @ y @ z


def quaternion_from_rotation(rotation):
    """(x, y, z, w) unit quaternion, w >= 0, as geometry_msgs expects."""
    r = np.asarray(rotation)
    trace = np.trace(r)
    if trace > 0:
        s = 2.0 * np.sqrt(trace + 1.0)
        q = [(r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s, 0.25 * s]
    else:
        i = int(np.argmax(np.diag(r)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * np.sqrt(1.0 + r[i, i] - r[j, j] - r[k, k])
        q = [0.0, 0.0, 0.0, (r[k, j] - r[j, k]) / s]
        q[i] = 0.25 * s
        q[j] = (r[j, i] + r[i, j]) / s
        q[k] = (r[k, i] + r[i, k]) / s
    q = np.array(q)
    q /= np.linalg.norm(q)
    return q if q[3] >= 0 else -q


def translation_mm(transform):
    """Head position in the camera frame (OpenCV axes), mm."""
    t = np.asarray(transform, dtype=np.float64)[:3, 3] * 10.0
    return _GL_TO_CV @ t
