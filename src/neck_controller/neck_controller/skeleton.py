"""Where the vertebrae and the skull are for a neck joint state, for drawing them (the simulator's RViz
markers): forward kinematics of config/neck/model.yaml without MuJoCo, placed in the face's `head` frame.

Body frames compose as in the MJCF (model.py): each link sits `height` of the link below above it and
turns by Rz(axial) Ry(flexion) Rx(lateral). The `head` frame is the face mesh's (x the subject's left,
y up, z towards the viewer, metres here); config `head_frame.skull_joint_cm` puts the rest skull joint in it.
"""
from dataclasses import dataclass

import numpy as np

from .model import HINGES
from .posture import matrix_to_quat, rot_x, rot_y, rot_z

NECK_TO_HEAD = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]])  # = head_target.NECK_TO_FACE


@dataclass
class BodyShape:
    name: str
    kind: str               # 'cylinder' (vertebra) or 'ellipsoid' (skull)
    centre: np.ndarray      # in the body's frame (neck axes, m)
    size: np.ndarray        # full extents along the body's x, y, z (m)


class NeckSkeleton:
    """Joint state -> pose of every link (C7..C1, skull) in the head frame."""

    def __init__(self, model_cfg=None):
        from neuroface.paths import load_config
        cfg = model_cfg or load_config('neck/model.yaml')
        self.links = [link['name'] for link in cfg['links']]
        self.heights = np.array([float(link['height']) for link in cfg['links']])
        self.joint_names = [f'{name}_{hinge}' for name in self.links for hinge in HINGES]
        # the base-frame position of each link's origin at the all-zero posture, to place the skull joint
        offsets = np.concatenate([[0.0], np.cumsum(self.heights[:-1])])
        skull_joint_rest = np.array([0.0, 0.0, offsets[-1]])
        self.origin = np.asarray(cfg['head_frame']['skull_joint_cm'], dtype=float) / 100.0 - NECK_TO_HEAD @ skull_joint_rest
        self.shapes = []
        for link in cfg['links']:
            if link['name'] == 'skull':
                self.shapes.append(BodyShape('skull', 'ellipsoid', np.asarray(link['com'], dtype=float),
                                             np.array([0.18, 0.15, 0.20])))
            else:
                h = float(link['height'])
                self.shapes.append(BodyShape(link['name'], 'cylinder', np.array([0.0, 0.0, h / 2]),
                                             np.array([0.036, 0.036, h])))

    def link_frames(self, names, positions):
        """World (neck base) frames of the links: (positions (8, 3) m, rotations (8, 3, 3)), from joint
        `names` / `positions` in any order (a JointState's)."""
        index = {name: i for i, name in enumerate(names)}
        try:
            q = np.array([positions[index[name]] for name in self.joint_names], dtype=float)
        except KeyError as missing:
            raise KeyError(f'joint state lacks {missing}') from None
        pos, rot = np.zeros((len(self.links), 3)), np.zeros((len(self.links), 3, 3))
        p, r = np.zeros(3), np.eye(3)
        for k in range(len(self.links)):
            if k:
                p = p + r @ np.array([0.0, 0.0, self.heights[k - 1]])
            r = r @ rot_z(q[3 * k]) @ rot_y(q[3 * k + 1]) @ rot_x(q[3 * k + 2])
            pos[k], rot[k] = p, r
        return pos, rot

    def shapes_in_head_frame(self, names, positions):
        """Per link: (shape, centre in the head frame (m), orientation quaternion (w, x, y, z) in the head
        frame, size (m) along the marker's own axes = the body's x, y, z)."""
        pos, rot = self.link_frames(names, positions)
        out = []
        for shape, p, r in zip(self.shapes, pos, rot):
            centre = NECK_TO_HEAD @ (p + r @ shape.centre) + self.origin
            # the marker's axes are the body's axes expressed in the head frame
            out.append((shape, centre, matrix_to_quat(NECK_TO_HEAD @ r), shape.size))
        return out
