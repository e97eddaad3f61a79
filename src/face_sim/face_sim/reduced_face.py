"""The reduced face: the full tissue solve's settled epidermis, as a function fitted to it.

The surface is the rest surface carried by the jaw (the same rigid blend the full model gives its skull)
plus a residual that a small MLP (tanh) maps from the activation vector to the coefficients of a PCA basis
of the residuals
(fitted by `python -m face_controller.reduced_face_fit`; the held-out distance from the full solve is in
the file's `info`). One frame costs a fraction of a millisecond instead of the tissue's four iterations,
which is what lets the live graph keep a camera's rate (config/ros/simulator.yaml `face_model`).

It has no dynamics: each frame shows the equilibrium of its activation. Stills, training data and
`neuroface transfer` keep the full model."""
import hashlib
import json
from pathlib import Path

import numpy as np

from face_sim.mesh import N_LANDMARKS
from face_sim.muscles import N_MUSCLES

DEFAULT_PATH = Path(__file__).resolve().parent / 'data' / 'reduced_face.npz'
# the files the settled face depends on; a fit made on other ones is refused
FACE_CONFIG = ('face/tissue.yaml', 'face/muscles.yaml', 'face/head.yaml')


def face_config_digests():
    from neuroface.paths import config_file
    return {name: hashlib.sha256(config_file(name).read_bytes()).hexdigest() for name in FACE_CONFIG}


def jaw_pose_of(model, activation):
    """(R, t) of the jaw for this activation vector (its last three entries), as the full model poses it."""
    return model.jaw_transform(*activation[N_MUSCLES:N_MUSCLES + 3])


def carried_rest_surface(model, jaw_pose):
    """The rest epidermis moved as the full model moves its skull for the jaw at `jaw_pose` (R, t)."""
    R, t = jaw_pose
    rest_skull = model.rest_skull[:model.n_surface]
    w = model.jaw_weight[:model.n_surface, None]
    return model.rest_skin + w * (rest_skull @ R.T + t - rest_skull)


class ReducedFace:
    """Stands in for a FaceModel where only the shown surface is needed (rendering, landmarks): `step` and
    `settle` give the fitted equilibrium; everything else (geometry, eyes, config) is the full model's."""

    def __init__(self, model, path=DEFAULT_PATH):
        path = Path(path)
        if not path.is_file():
            raise FileNotFoundError(f'{path}: no reduced-face fit (python -m face_controller.reduced_face_fit)')
        with np.load(path) as f:
            self.info = json.loads(str(f['info']))
            self._layers = [(f[f'w{k}'], f[f'b{k}']) for k in range(sum(1 for n in f.files if n[0] == 'w'))]
            self._basis, self._mean = f['basis'].astype(np.float32), f['mean']
        digests = face_config_digests()
        changed = sorted(k for k, v in digests.items() if self.info['config_sha256'].get(k) != v)
        if changed:
            raise ValueError(f'{path} was fitted to another face: config/{", config/".join(changed)} changed since; '
                             'refit it (python -m face_controller.reduced_face_fit) or use face_model: full')
        if self._mean.shape != (3 * model.n_surface,):
            raise ValueError(f'{path}: fitted to {self._mean.shape[0] // 3} surface nodes, this face has '
                             f'{model.n_surface}')
        self.model = model
        self.last_activation = None
        self.settle_iterations_used = 0
        self.reset()

    def __getattr__(self, name):   # geometry, eyes, config, jaw_transform, ...: the full model's
        return getattr(self.__dict__['model'], name)

    def surface_for(self, activation):
        activation = self.model._check(activation)
        return self._surface(activation, jaw_pose_of(self.model, activation))

    def _surface(self, activation, jaw_pose):
        h = activation.astype(np.float32)
        for w, b in self._layers[:-1]:
            h = np.tanh(h @ w + b)
        w, b = self._layers[-1]
        residual = ((h @ w + b) @ self._basis + self._mean).reshape(-1, 3)
        return carried_rest_surface(self.model, jaw_pose) + residual

    def step(self, activation, iterations=None):
        activation = self.model._check(activation)
        self._jaw = jaw_pose_of(self.model, activation)
        self._skin = self._surface(activation, self._jaw)
        self.last_activation = activation
        return self._skin

    settle = step

    def reset(self):
        self._skin = self.model.rest_skin.copy()
        self._jaw = (np.eye(3), np.zeros(3))

    @property
    def skin(self):
        return self._skin

    @property
    def jaw_pose(self):
        return self._jaw

    @property
    def rest_skin(self):
        return self.model.rest_skin

    def landmarks(self):
        return self._skin[:N_LANDMARKS]
