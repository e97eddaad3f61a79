"""The head-neck skeleton and muscle routing as data: config/neck/*.yaml -> MJCF -> MuJoCo model.

Nine links (immobile base, C1..C7, skull), three hinges per joint (24 DOF), joint springs with
rest angles (thesis A.2). Muscle via points become sites on the bodies they ride on.
"""
from dataclasses import dataclass, field

import numpy as np

HINGES = ('axial_rotation', 'flexion', 'lateral_bending')
AXIS_INDEX = {'axial_rotation': 0, 'flexion': 1, 'lateral_bending': 2}


@dataclass
class MuscleSpec:
    name: str
    layer: str
    f_max: float
    points: list           # [(body, np.array(3))], origin -> via -> insertion
    hill: dict = field(default_factory=dict)


@dataclass
class NeckSpec:
    model_cfg: dict
    muscle_cfg: dict
    links: list            # link names, base upward (C7..skull)
    joint_names: list      # 24 names '<link>_<hinge>' in qpos order
    muscles: list          # MuscleSpec, _L and _R interleaved per definition
    rotation_share: np.ndarray  # (8, 3): per link, share of (yaw, pitch, roll)

    @property
    def muscle_names(self):
        return [m.name for m in self.muscles]


def _point(ref, landmarks, side):
    """Resolve "body.landmark" or [body, x, y, z]; side -1 mirrors y for the right side."""
    if isinstance(ref, str):
        body, mark = ref.split('.')
        table = landmarks.get(body, {})
        if mark not in table:
            if body.startswith('C') and body not in ('C1',) and mark in landmarks['vertebra']:
                table = landmarks['vertebra']
            else:
                raise ValueError(f'unknown landmark {ref!r}')
        xyz = np.array(table[mark], dtype=float)
    else:
        body, xyz = ref[0], np.array(ref[1:4], dtype=float)
    xyz = xyz.copy()
    xyz[1] *= side
    return body, xyz


def load_spec(model_cfg=None, muscle_cfg=None):
    from neuroface.paths import load_config
    model_cfg = model_cfg or load_config('neck/model.yaml')
    muscle_cfg = muscle_cfg or load_config('neck/muscles.yaml')
    links = [link['name'] for link in model_cfg['links']]
    joint_names = [f'{name}_{hinge}' for name in links for hinge in HINGES]
    landmarks = model_cfg['landmarks']
    muscles = []
    for entry in muscle_cfg['muscles']:
        for suffix, side in (('_L', 1.0), ('_R', -1.0)):
            points = [_point(ref, landmarks, side) for ref in entry['path']]
            hill = dict(muscle_cfg['hill'])
            hill.update(entry.get('hill', {}))
            muscles.append(MuscleSpec(entry['name'] + suffix, entry['layer'], float(entry['f_max']), points, hill))
    share = np.array([model_cfg['rotation_share'][name] for name in links], dtype=float)
    return NeckSpec(model_cfg, muscle_cfg, links, joint_names, muscles, share)


def _fmt(values):
    return ' '.join(f'{v:.6g}' for v in values)


def build_mjcf(spec):
    """MJCF text for the skeleton with one site per muscle path point."""
    cfg = spec.model_cfg
    phys = cfg['physics']
    joints = cfg['joints']
    sites = {}
    for muscle in spec.muscles:
        for k, (body, xyz) in enumerate(muscle.points):
            sites.setdefault(body, []).append(f'<site name="{muscle.name}_{k}" pos="{_fmt(xyz)}" size="0.002"/>')

    def hinge_xml(link):
        out = []
        rest = joints.get('rest_angles_deg', {}).get(link, {}) or {}
        for hinge in HINGES:
            k = joints['stiffness'].get(link, joints['stiffness']['default'])[hinge]
            c = joints['damping'].get(link, joints['damping']['default'])[hinge]
            q0 = np.deg2rad(rest.get(hinge, 0.0))
            out.append(f'<joint name="{link}_{hinge}" type="hinge" axis="{_fmt(joints["axes"][hinge])}" '
                       f'stiffness="{k:.6g}" damping="{c:.6g}" springref="{q0:.6g}" armature="{joints["armature"]:.6g}"/>')
        return out

    body_xml = []
    z_offset = 0.0
    closing = []
    for i, link in enumerate(cfg['links']):
        name = link['name']
        geom = (f'<geom type="ellipsoid" size="0.09 0.075 0.1" pos="{_fmt(link["com"])}" contype="0" conaffinity="0" rgba="0.9 0.8 0.7 0.5"/>'
                if name == 'skull' else
                f'<geom type="cylinder" size="0.018 {link["height"] / 2:.4g}" pos="0 0 {link["height"] / 2:.4g}" contype="0" conaffinity="0" rgba="0.95 0.95 0.9 1"/>')
        body_xml.append(f'<body name="{name}" pos="0 0 {z_offset:.6g}">')
        body_xml.append(f'<inertial pos="{_fmt(link["com"])}" mass="{link["mass"]:.6g}" diaginertia="{_fmt(link["inertia"])}"/>')
        body_xml += hinge_xml(name)
        body_xml.append(geom)
        body_xml += sites.get(name, [])
        closing.append('</body>')
        z_offset = link['height']
    base = cfg['base']
    xml = [
        '<mujoco model="neuroface_neck">',
        '<compiler angle="radian"/>',
        f'<option timestep="{phys["timestep"]}" integrator="{phys["integrator"]}" gravity="{_fmt(phys["gravity"])}"/>',
        '<worldbody>',
        f'<body name="{base["name"]}" pos="{_fmt(base["pos"])}">',
        '<geom type="box" size="0.06 0.15 0.05" pos="0 0 -0.06" contype="0" conaffinity="0" rgba="0.6 0.6 0.7 1"/>',
        *sites.get(base['name'], []),
        *body_xml, *closing,
        '</body>',
        '</worldbody>',
        '</mujoco>',
    ]
    return '\n'.join(xml)


def build_model(spec=None):
    """(spec, mujoco.MjModel) built from config at load time (the skeleton alone; see build_neck)."""
    import mujoco
    spec = spec or load_spec()
    model = mujoco.MjModel.from_xml_string(build_mjcf(spec))
    return spec, model


@dataclass
class NeckModel:
    """One assembled neck: the spec read from config, its MuJoCo model and its muscle routing."""
    spec: NeckSpec
    model: object          # mujoco.MjModel
    muscles: object        # muscles.HillMuscles bound to `model`


def build_neck(model_cfg=None, muscle_cfg=None):
    """The one place the neck is assembled: config/neck/*.yaml -> spec -> MJCF -> MjModel -> muscles.
    The simulation, the voluntary controller, training and the standalone reflex node all call it."""
    from .muscles import HillMuscles
    spec, model = build_model(load_spec(model_cfg, muscle_cfg))
    return NeckModel(spec, model, HillMuscles(spec, model))
