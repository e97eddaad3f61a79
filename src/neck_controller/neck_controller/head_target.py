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


def neck_target_from_camera_rotation(rotation_cv):
    """Camera-frame head rotation (3x3) -> neck (yaw, pitch, roll) in rad, clamped to the neck's range."""
    r_face = CV_TO_FACE @ np.asarray(rotation_cv) @ CV_TO_FACE
    r_neck = NECK_TO_FACE.T @ r_face @ NECK_TO_FACE
    limits = np.deg2rad(NECK_LIMITS_DEG)
    return np.clip(matrix_to_euler(r_neck), -limits, limits)


def neck_target_from_camera_quaternion(x, y, z, w):
    """Same, from a geometry_msgs-order quaternion (x, y, z, w) such as face/head_pose carries."""
    return neck_target_from_camera_rotation(quat_to_matrix((w, x, y, z)))
