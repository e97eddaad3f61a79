"""Frames between the camera, the face and the neck, and the neck target for an observed head pose.

camera (OpenCV: x right, y down, z forward) --diag(1,-1,-1)--> face/render frame (x subject's left,
y up, z towards the viewer) --NECK_TO_FACE^T--> neck frame (REP-103: x forward, y left, z up).
A face looking into the camera has identity rotation in all three.
"""
import numpy as np

from neck_controller.posture import matrix_to_euler, quat_to_matrix

NECK_TO_FACE = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]])
CV_TO_FACE = np.diag([1.0, -1.0, -1.0])
NECK_LIMITS_DEG = np.array([60.0, 40.0, 30.0])  # yaw, pitch, roll the neck is built to reach


def face_rotation_from_neck(head_matrix):
    return NECK_TO_FACE @ np.asarray(head_matrix) @ NECK_TO_FACE.T


def neck_euler_from_camera_rotation(rotation_cv):
    """Camera-frame head rotation (3x3) -> (yaw, pitch, roll) in rad in the neck's convention, unclamped."""
    r_face = CV_TO_FACE @ np.asarray(rotation_cv) @ CV_TO_FACE
    return matrix_to_euler(NECK_TO_FACE.T @ r_face @ NECK_TO_FACE)


def neck_target_from_camera_rotation(rotation_cv):
    """Camera-frame head rotation (3x3) -> neck (yaw, pitch, roll) in rad, clamped to the neck's range."""
    limits = np.deg2rad(NECK_LIMITS_DEG)
    return np.clip(neck_euler_from_camera_rotation(rotation_cv), -limits, limits)


def neck_target_from_camera_quaternion(x, y, z, w):
    """Same, from a geometry_msgs-order quaternion (x, y, z, w) such as face/head_pose carries."""
    return neck_target_from_camera_rotation(quat_to_matrix((w, x, y, z)))


class RenderPoseCalibration:
    """Affine map between the head pose the neck is commanded (yaw, pitch, roll) and the pose an extractor
    reads from the render, read = G commanded + c, fitted by least squares; `command_for` inverts it."""

    def __init__(self, gain=None, offset=None, residual_deg=0.0):
        self.gain = np.eye(3) if gain is None else np.asarray(gain, dtype=float)
        self.offset = np.zeros(3) if offset is None else np.asarray(offset, dtype=float)
        self.residual_deg = float(residual_deg)

    @classmethod
    def fit(cls, commanded, read):
        """From (n, 3) commanded and read poses (rad), n >= 4 not all on a plane."""
        commanded, read = np.asarray(commanded, dtype=float), np.asarray(read, dtype=float)
        design = np.hstack([commanded, np.ones((len(commanded), 1))])
        solution = np.linalg.lstsq(design, read, rcond=None)[0]       # (4, 3)
        residual = np.abs(design @ solution - read).max()
        return cls(solution[:3].T, solution[3], np.rad2deg(residual))

    def command_for(self, desired):
        """The neck pose (rad) whose render reads as `desired` (rad), clamped to the neck's range."""
        limits = np.deg2rad(NECK_LIMITS_DEG)
        return np.clip(np.linalg.solve(self.gain, np.asarray(desired, dtype=float) - self.offset), -limits, limits)

    def summary(self):
        return {'gain': np.round(self.gain, 3).tolist(), 'offset_deg': np.round(np.rad2deg(self.offset), 2).tolist(),
                'fit_residual_max_deg': round(self.residual_deg, 2)}
