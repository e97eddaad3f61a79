"""The 26 facial muscle pairs read from config/face/muscles.yaml, turned into per-node zones
(Waters linear muscles with length and width scaling, A.6, and elliptic sphincters).

MUSCLE_NAMES / ACTUATOR_NAMES fix the order of the activation vector the FACS network outputs.
"""
import numpy as np

JAW_NAMES = ['jaw_rotation', 'jaw_slide', 'jaw_twist']
JAW_NEUTRAL = {'jaw_rotation': 0.0, 'jaw_slide': 0.5, 'jaw_twist': 0.5}
SIDES = ('L', 'R')   # L = subject's left = +x in the canonical mesh


def load_muscle_config():
    from neuroface.paths import load_config
    return load_config('face/muscles.yaml')


def muscle_names(config=None):
    config = config or load_muscle_config()
    return [f"{m['name']}_{side}" for m in config['muscles'] for side in SIDES]


def pair_names(config=None):
    config = config or load_muscle_config()
    return [m['name'] for m in config['muscles']]


MUSCLE_NAMES = muscle_names()
ACTUATOR_NAMES = MUSCLE_NAMES + JAW_NAMES
N_MUSCLES = len(MUSCLE_NAMES)
N_ACTUATORS = len(ACTUATOR_NAMES)


def neutral_activation():
    a = np.zeros(N_ACTUATORS)
    for name, value in JAW_NEUTRAL.items():
        a[ACTUATOR_NAMES.index(name)] = value
    return a


def activation_from_dict(values):
    """Activation vector from {name: value}; a pair name (no _L/_R) sets both sides.  Unknown names raise."""
    a = neutral_activation()
    pairs = set(pair_names())
    for name, value in values.items():
        value = float(value)
        if not 0.0 <= value <= 1.0:
            raise ValueError(f'activation {name}={value} is outside [0, 1]')
        if name in ACTUATOR_NAMES:
            a[ACTUATOR_NAMES.index(name)] = value
        elif name in pairs:
            for side in SIDES:
                a[ACTUATOR_NAMES.index(f'{name}_{side}')] = value
        else:
            raise ValueError(f'unknown muscle or jaw actuator {name!r}')
    return a


def _mirror(point, side):
    point = np.array(point, dtype=np.float64)
    if side == 'L':
        point[0] = -point[0]
    return point


def _mirrored_landmark(vertices, landmark):
    """Index of the landmark mirrored across x = 0."""
    target = vertices[landmark] * np.array([-1.0, 1.0, 1.0])
    return int(np.argmin(np.linalg.norm(vertices[:468] - target, axis=1)))


class MuscleSet:
    """Muscle zones on the fascia nodes: for each muscle a sparse list of (node, weight) and its geometry.

    Linear muscle force on node i: a * force * Theta1(eps_i) * Theta2(omega_i) * unit(attachment - x_i);
    sphincter force: a * force * w_i * pull * (centre - x_i) / semi_axis_y (vanishes at the centre).
    """

    def __init__(self, config, rest_fascia, rest_skin, skin_normals, lid_weight=None):
        self.config = config
        lid_weight = np.zeros(len(rest_fascia)) if lid_weight is None else lid_weight
        self.names = muscle_names(config)
        n = len(self.names)
        self.kind = np.zeros(n, dtype=np.int64)          # 0 linear, 1 sphincter
        self.force = np.zeros(n)
        self.point = np.zeros((n, 3))                    # attachment (linear) or centre (sphincter)
        self.pull = np.zeros((n, 3))
        self.scale = np.ones(n)
        self.insertion = np.zeros((n, 3))
        rows, cols, weights = [], [], []
        k = 0
        for spec in config['muscles']:
            for side in SIDES:
                if spec['type'] == 'linear':
                    att, ins = spec['attachment'], spec['insertion']
                    lm_a = att['landmark'] if side == 'R' else _mirrored_landmark(rest_skin, att['landmark'])
                    lm_i = ins['landmark'] if side == 'R' else _mirrored_landmark(rest_skin, ins['landmark'])
                    offset_a = _mirror(att['offset'], side)
                    offset_i = _mirror(ins['offset'], side)
                    attachment = rest_skin[lm_a] + offset_a - skin_normals[lm_a] * float(att.get('depth', 0.0))
                    insertion = rest_skin[lm_i] + offset_i - skin_normals[lm_i] * 0.45
                    axis = insertion - attachment
                    length = np.linalg.norm(axis)
                    axis /= length
                    rel = rest_fascia - attachment
                    eps = rel @ axis / length
                    omega = np.linalg.norm(rel - np.outer(rel @ axis, axis), axis=1)
                    theta1 = _length_scaling(eps, float(spec.get('reach', 0.2)))
                    theta2 = np.where(omega < spec['width'], np.cos(0.5 * np.pi * omega / spec['width']), 0.0)
                    w = theta1 * theta2
                    self.kind[k] = 0
                    self.point[k] = attachment
                    self.insertion[k] = insertion
                else:
                    centre_spec = spec['centre']
                    lms = centre_spec['landmarks']
                    if side == 'L':
                        lms = [_mirrored_landmark(rest_skin, lm) for lm in lms]
                    centre = rest_skin[lms].mean(axis=0) + _mirror(centre_spec['offset'], side)
                    ax, ay = spec['semi_axes']
                    d = np.sqrt(((rest_fascia[:, 0] - centre[0]) / ax) ** 2 + ((rest_fascia[:, 1] - centre[1]) / ay) ** 2)
                    lo, hi = spec['ring']
                    # ring profile: rises from 0 at d=0 to 1 at `lo`, falls to 0 at `hi`
                    w = np.where(d < lo, np.sin(0.5 * np.pi * d / max(lo, 1e-6)) if lo > 0 else 1.0,
                                 np.where(d < hi, np.cos(0.5 * np.pi * (d - lo) / (hi - lo)), 0.0))
                    w = np.where(rest_fascia[:, 2] > centre[2] - 2.5, w, 0.0)   # front of the face only
                    w = np.where(rest_fascia[:, 1] > centre[1], w * float(spec.get('upper_weight', 1.0)), w)
                    if abs(centre[0]) < 0.5:     # a midline sphincter: each side owns its half
                        s = 1.0 if side == 'L' else -1.0
                        w = w * np.clip(0.5 + s * rest_fascia[:, 0] / 0.6, 0.0, 1.0)
                    self.kind[k] = 1
                    self.point[k] = centre
                    self.pull[k] = spec['pull']
                    self.scale[k] = float(spec.get('saturation_cm', ay))
                    self.insertion[k] = centre
                if spec.get('spare_lids', False):    # a muscle of the brow or the orbital ring moves the skin
                    w = w * (1.0 - lid_weight)        # around the lids, not the lids
                self.force[k] = spec['force']
                nz = np.nonzero(w > 1e-3)[0]
                rows.append(np.full(len(nz), k))
                cols.append(nz)
                weights.append(w[nz])
                k += 1
        self.rows = np.concatenate(rows)
        self.nodes = np.concatenate(cols).astype(np.int64)
        self.weights = np.concatenate(weights)


def _length_scaling(eps, reach, eps_start=0.35):
    """Theta1: zero near the bony attachment, rising to 1 at the insertion (eps = 1), falling to 0 at 1 + reach."""
    rise = np.sin(0.5 * np.pi * np.clip((eps - eps_start) / (1.0 - eps_start), 0.0, 1.0))
    fall = np.cos(0.5 * np.pi * np.clip((eps - 1.0) / reach, 0.0, 1.0))
    return np.where(eps <= 1.0, rise, fall)
