"""Poses of the neck's bodies (base, C7 ... C1, skull) in the render's head frame (x subject's left, y up,
z forward, cm), from the 24 joint angles of the neck model or, without a neck simulation, from the head
rotation alone (shared among the joints as config/neck/model.yaml's `rotation_share` says).

The kinematics and the neck's place in the head frame (`head_frame.skull_joint_cm`: the skull joint at
the all-zero posture) are neck_controller.skeleton's, the same that poses the simulator's RViz markers.
"""
import numpy as np

from neck_controller.head_target import NECK_TO_FACE


class NeckKinematics:
    """`poses(q)` -> (rotations B x 3 x 3, positions B x 3 cm) of the bodies base, C7 ... C1, skull."""

    def __init__(self, model_cfg=None):
        from neck_controller.skeleton import NeckSkeleton
        from neuroface.paths import load_config
        cfg = model_cfg or load_config('neck/model.yaml')
        self.skeleton = NeckSkeleton(cfg)
        self.links = self.skeleton.links
        self.body_names = ['base'] + self.links
        self.share = np.array([cfg['rotation_share'][name] for name in self.links], dtype=float)
        self.skull_joint_cm = np.asarray(cfg['head_frame']['skull_joint_cm'], dtype=float)
        self.rest_q = np.zeros(3 * len(self.links))
        self.rest_rotations, self.rest_positions = self.poses(self.rest_q)

    def poses(self, q):
        """Joint angles (24, qpos order) -> rotations and positions (cm) of the 9 bodies in the head frame."""
        positions, rotations = self.skeleton.link_frames(self.skeleton.joint_names, np.asarray(q, dtype=np.float64))
        rotations = np.concatenate([np.eye(3)[None], rotations])
        positions = np.concatenate([np.zeros((1, 3)), positions])
        rotations = NECK_TO_FACE @ rotations @ NECK_TO_FACE.T
        positions = (positions @ NECK_TO_FACE.T + self.skeleton.origin) * 100.0
        return rotations, positions

    def posture_for_head(self, face_rotation):
        """Joint angles for a head rotation given in the head frame: each link's share of the head's yaw,
        pitch and roll (the skull's exact orientation is set by `poses_for_head`)."""
        from neck_controller.posture import matrix_to_euler
        ypr = matrix_to_euler(NECK_TO_FACE.T @ np.asarray(face_rotation) @ NECK_TO_FACE)
        return (self.share * ypr[None, :]).reshape(-1)

    def poses_for_head(self, face_rotation, q=None):
        """Body poses whose skull has exactly `face_rotation` (the upright head = identity): the vertebrae
        from the joint angles `q` (24) when given (a neck simulation), otherwise from `posture_for_head`."""
        face_rotation = np.asarray(face_rotation, dtype=np.float64)
        rotations, positions = self.poses(self.posture_for_head(face_rotation) if q is None else q)
        rotations[-1] = face_rotation
        return rotations, positions

    def skinning_transforms(self, rotations, positions):
        """Per body (R, t) taking a point of the all-zero posture to its posed place: x' = R x + t."""
        rel = rotations @ np.transpose(self.rest_rotations, (0, 2, 1))
        t = positions - np.einsum('bij,bj->bi', rel, self.rest_positions)
        return rel, t
