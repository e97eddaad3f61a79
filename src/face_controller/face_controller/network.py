"""The FACS -> muscle network: 17 AUs -> 4 x 100 ReLU -> 52 muscles + jaw (3) + auxiliary.

Training uses PyTorch; inference uses the saved weights in numpy (~30 us per sample, no torch
import in the nodes). The weight file (.npz) holds the layers, the per-AU normalization range of
the training set, the output names and the training metadata.
"""
import json
from pathlib import Path

import numpy as np

from face_perception.normalization import apply_range

AUXILIARY = 'auxiliary'


class ExpressionNetwork:
    def __init__(self, layers, au_low, au_high, output_names, au_names, metadata=None):
        self.layers = [(np.asarray(w, np.float64), np.asarray(b, np.float64)) for w, b in layers]
        self.au_low, self.au_high = np.asarray(au_low), np.asarray(au_high)
        self.output_names = list(output_names)
        self.au_names = list(au_names)
        self.metadata = metadata or {}

    @classmethod
    def load(cls, path):
        path = Path(path)
        if not path.is_file():
            raise FileNotFoundError(f'{path}: no such network weight file (train one with `neuroface train`)')
        with np.load(path, allow_pickle=False) as data:
            count = int(data['n_layers'])
            layers = [(data[f'w{i}'], data[f'b{i}']) for i in range(count)]
            return cls(layers, data['au_low'], data['au_high'], [str(n) for n in data['output_names']],
                       [str(n) for n in data['au_names']], json.loads(str(data['metadata'])))

    def save(self, path):
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        arrays = {f'w{i}': w for i, (w, _) in enumerate(self.layers)}
        arrays.update({f'b{i}': b for i, (_, b) in enumerate(self.layers)})
        partial = path.with_name(path.name + '.part.npz')
        np.savez(partial, n_layers=len(self.layers), au_low=self.au_low, au_high=self.au_high,
                 output_names=np.array(self.output_names), au_names=np.array(self.au_names),
                 metadata=json.dumps(self.metadata), **arrays)
        partial.replace(path)

    def normalize(self, aus):
        """Training-set normalization of raw AUs (0-5): the range the network was trained on."""
        return apply_range(aus, self.au_low, self.au_high)

    def forward(self, normalized_aus):
        """(17,) or (N, 17) normalized AUs -> raw network outputs (same leading shape)."""
        x = np.asarray(normalized_aus, np.float64) / 5.0
        for i, (w, b) in enumerate(self.layers):
            x = x @ w.T + b
            if i < len(self.layers) - 1:
                x = np.maximum(x, 0.0)
        return x

    def activations(self, normalized_aus):
        """Actuator activations clipped to [0, 1], without the auxiliary output."""
        out = np.clip(self.forward(normalized_aus), 0.0, 1.0)
        keep = [i for i, n in enumerate(self.output_names) if n != AUXILIARY]
        return out[..., keep]

    @property
    def actuator_names(self):
        return [n for n in self.output_names if n != AUXILIARY]


def default_weights_path():
    return Path(__file__).resolve().parent / 'data' / 'expression_network.npz'
