"""The FACS -> muscle network: 17 AUs -> 4 x 100 ReLU -> 52 muscles + jaw (3) + auxiliary.

Training uses PyTorch; inference uses the saved weights in numpy (~30 us per sample, no torch
import in the nodes). The weight file (.npz) holds the layers, the per-AU normalization range of
the training set, the output names and the training metadata. A network may be an ensemble of
members trained alike with other seeds (`ensemble`): its output is their mean (networks of one recipe
and data set differ by seed more than two readings of one transfer do; docs/face.md, session 17); member 0's
layers keep the single network's keys, the others' are m{j}_w{i}, m{j}_b{i}.
"""
import json
from pathlib import Path

import numpy as np

from face_perception.normalization import apply_range

AUXILIARY = 'auxiliary'


def weights_sha256(path):
    """sha256 of a weight file, which must exist (what a data set drawn from a network records)."""
    import hashlib
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f'{path}: no such network weight file (--network)')
    return hashlib.sha256(path.read_bytes()).hexdigest()


def random_network_input(au_count, rng):
    """A random network input: each AU present with a probability drawn from [.2, .8], at a level uniform
    on the network's normalized 0-5 scale."""
    return rng.uniform(0.0, 5.0, au_count) * (rng.random(au_count) < rng.uniform(0.2, 0.8))


def network_draw(network, rng):
    """The network's activations for a random input (`random_network_input`): muscle mixes as the live
    graph makes them, denser than the expression sampler's."""
    return network.activations(random_network_input(len(network.au_names), rng))


class ExpressionNetwork:
    def __init__(self, layers, au_low, au_high, output_names, au_names, metadata=None, more_members=()):
        self.members = [[(np.asarray(w, np.float64), np.asarray(b, np.float64)) for w, b in member]
                        for member in (layers, *more_members)]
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
            members = int(data['n_members']) if 'n_members' in data else 1
            prefixes = [''] + [f'm{j}_' for j in range(1, members)]
            layers = [[(data[f'{p}w{i}'], data[f'{p}b{i}']) for i in range(count)] for p in prefixes]
            return cls(layers[0], data['au_low'], data['au_high'], [str(n) for n in data['output_names']],
                       [str(n) for n in data['au_names']], json.loads(str(data['metadata'])), layers[1:])

    @classmethod
    def ensemble(cls, networks):
        """One network whose output is the mean of `networks`' (trained on the same data set)."""
        first = networks[0]
        for other in networks[1:]:
            if not (np.array_equal(other.au_low, first.au_low) and np.array_equal(other.au_high, first.au_high)
                    and other.output_names == first.output_names and other.au_names == first.au_names):
                raise ValueError('ensemble members must share their AU range and their input and output names')
        metadata = {**first.metadata, 'ensemble_seeds': [n.metadata.get('seed') for n in networks],
                    'final_validation_mse_members': [n.metadata.get('final_validation_mse') for n in networks]}
        members = [m for n in networks for m in n.members]
        return cls(members[0], first.au_low, first.au_high, first.output_names, first.au_names, metadata, members[1:])

    def save(self, path):
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        arrays = {}
        for j, member in enumerate(self.members):
            prefix = f'm{j}_' if j else ''
            arrays.update({f'{prefix}w{i}': w for i, (w, _) in enumerate(member)})
            arrays.update({f'{prefix}b{i}': b for i, (_, b) in enumerate(member)})
        partial = path.with_name(path.name + '.part.npz')
        np.savez(partial, n_layers=len(self.members[0]), n_members=len(self.members),
                 au_low=self.au_low, au_high=self.au_high,
                 output_names=np.array(self.output_names), au_names=np.array(self.au_names),
                 metadata=json.dumps(self.metadata), **arrays)
        partial.replace(path)

    def normalize(self, aus):
        """Training-set normalization of raw AUs (0-5): the range the network was trained on."""
        return apply_range(aus, self.au_low, self.au_high)

    def forward(self, normalized_aus):
        """(17,) or (N, 17) normalized AUs -> raw network outputs (same leading shape), the members' mean."""
        inputs = np.asarray(normalized_aus, np.float64) / 5.0
        total = 0.0
        for member in self.members:
            x = inputs
            for i, (w, b) in enumerate(member):
                x = x @ w.T + b
                if i < len(member) - 1:
                    x = np.maximum(x, 0.0)
            total = total + x
        return total / len(self.members)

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
