"""Self-generated training data: sample activations -> simulate -> render -> extract AUs -> store.

Format (a folder):
  metadata.json          seed, count, chunk size, versions, actuator and AU names, neutral AUs,
                         sha256 of the config files the samples depend on (SAMPLE_CONFIG)
  chunks/chunk_NNNNN.npz one file per CHUNK samples, one expression per chunk in turn (so any
                         prefix is balanced), written atomically (temp file + rename):
      index (n,) int       global sample index; sample i always uses rng([seed, i])
      label (n,) str       expression, 'first+second' for a blend, 'random', 'neutral', or 'network'
      intensity (n,)       the sample's s (a network draw: the network's own auxiliary output for its input)
      activations (n, 55)  52 muscles + jaw_rotation, jaw_slide, jaw_twist (ACTUATOR_NAMES order)
      aus (n, 17)          AU intensities (0-5) extracted from the render; 0 where success is 0
      features (n, F)      our extractor's raw features of the render (NaN where success is 0), so that
                           a data set can be labelled again with another AU mapping (`relabel`)
      feature_names (F,)   their names, the same in every chunk
      pose (n, 3)          extracted head pose (rad)
      success (n,) bool    a face was detected in the render
      inverted (n,) int    inverted elements of the settled face (FaceModel.inverted_elements);
                           training keeps these samples (leaving them out measured no better)
      iterations (n,) int  tissue iterations the sample's settle ran (rounds of 20 up to generation.yaml's
                           settle_iterations, fewer where a round moved no node more than the tolerance)
With `network_count` (`neuroface generate --network-count N`), N more samples follow the sampler's `count`
(indices from `count` on, in chunks of their own): the activations a network (default the shipped one) makes for
random inputs (face_controller.network.random_network_input), which are denser than the sampler's (about 30
of the 52 muscles over .1 against 11). They put training pairs where the network works in a transfer.
Resuming skips complete chunks, so an interrupted run neither duplicates nor corrupts samples; it
is refused when the settings or any of those config files differ from the ones recorded.
"""
import json
import platform
from pathlib import Path

import numpy as np

CHUNK = 50
# The config files a sample depends on: the face, its renderer, the AU read-out, the sampler and the
# settle budget. Their sha256 go into metadata.json; a resume with any of them changed would mix two
# data sets.
SAMPLE_CONFIG = ('face/muscles.yaml', 'face/tissue.yaml', 'face/render.yaml', 'perception/au_mapping.yaml',
                 'perception/neutral.yaml',
                 'face_controller/expressions.yaml', 'face_controller/generation.yaml')


def _chunk_path(folder, chunk):
    return Path(folder) / 'chunks' / f'chunk_{chunk:05d}.npz'


def _chunk_files(folder):
    """The complete chunks (temporary .part files excluded)."""
    return sorted((Path(folder) / 'chunks').glob('chunk_*[0-9].npz'))


class _Worker:
    """One per worker process (a Ray actor): its own face model, GL context and extractor (one GL context per process)."""
    pipeline = None
    settle_iterations = None

    @classmethod
    def init(cls, width, height):
        from face_controller.face_pipeline import FacePipeline
        from neuroface.paths import load_config
        cls.settle_iterations = int(load_config('face_controller/generation.yaml')['settle_iterations'])
        cls.pipeline = FacePipeline(width, height)

    @classmethod
    def make_chunk(cls, job):
        """The arrays of chunk `job` = (folder, chunk, start, stop, seed, count, size, network), made from rest:
        samples start..stop-1, the sampler's below `count`, the network's (weight file `network`) from it."""
        folder, chunk, start, stop, seed, count, size, network = job
        pipeline = cls.pipeline
        if start < count:
            from face_controller.expressions import ExpressionSampler
            sampler = ExpressionSampler(pipeline.actuator_names, pipeline.muscle_names)
            drawn = {i: sampler.sample(np.random.default_rng([seed, i]), sampler.label_of(i, size))
                     for i in range(start, stop)}
        else:
            drawn = _network_draws(network, pipeline.actuator_names, seed, start, stop)
        results, inverted, iterations = {}, {}, {}
        feature_names = pipeline.feature_names
        pipeline.model.reset()  # every chunk starts from rest: a resumed chunk equals an uninterrupted one
        # solving similar activations one after another makes each warm start close to its equilibrium
        for i in sorted(drawn, key=lambda k: drawn[k][0].sum()):
            results[i] = pipeline.render_and_extract(drawn[i][0], settle_iterations=cls.settle_iterations)
            inverted[i] = pipeline.model.inverted_elements()
            iterations[i] = pipeline.model.settle_iterations_used
        rows = {k: [] for k in ('index', 'label', 'intensity', 'activations', 'aus', 'pose', 'success', 'inverted',
                                'iterations')}
        for i in range(start, stop):
            activation, s, label = drawn[i]
            result = results[i]
            for key, value in (('index', i), ('label', label), ('intensity', s), ('activations', activation),
                               ('aus', result.au_vector()), ('pose', result.pose_euler),
                               ('success', result.success), ('inverted', inverted[i]),
                               ('iterations', iterations[i])):
                rows[key].append(value)
        features = np.full((stop - start, len(feature_names)), np.nan)
        for row, i in enumerate(range(start, stop)):
            if results[i].success:
                features[row] = [results[i].features[n] for n in feature_names]
        return {**{k: np.array(v) for k, v in rows.items()}, 'features': features,
                'feature_names': np.array(feature_names)}


def _network_draws(path, actuator_names, seed, start, stop):
    """(activations, intensity, 'network') of samples start..stop-1 drawn from the network at `path`: its
    output for random_network_input(rng([seed, i, 1])), the intensity its auxiliary output."""
    from face_controller.network import AUXILIARY, ExpressionNetwork, random_network_input
    network = ExpressionNetwork.load(path)
    if network.actuator_names != list(actuator_names):
        raise ValueError(f'{path}: the network drives other actuators than the face ({len(network.actuator_names)} '
                         f'outputs, the face has {len(actuator_names)})')
    drawn = {}
    for i in range(start, stop):
        inputs = random_network_input(len(network.au_names), np.random.default_rng([seed, i, 1]))
        intensity = float(np.clip(network.forward(inputs)[network.output_names.index(AUXILIARY)], 0.0, 1.0))
        drawn[i] = (network.activations(inputs), intensity, 'network')
    return drawn


def chunk_bounds(count, network_count, chunk):
    """(start, stop) of every chunk: the sampler's samples, then the network's; no chunk holds both."""
    total = count + network_count
    return ([(a, min(a + chunk, count)) for a in range(0, count, chunk)]
            + [(a, min(a + chunk, total)) for a in range(count, total, chunk)])


def _write_chunk(job, rows):
    """Write one chunk under a temporary name and rename it: a chunk file is complete or absent."""
    folder, chunk = job[0], job[1]
    path = _chunk_path(folder, chunk)
    partial = path.with_name(path.stem + '.part.npz')
    np.savez(partial, **rows)
    partial.replace(path)


def _config_digests():
    import hashlib
    from neuroface.paths import config_file
    return {name: hashlib.sha256(config_file(name).read_bytes()).hexdigest() for name in SAMPLE_CONFIG}


RESUME_DEFAULTS = {'network_count': 0, 'network_sha256': None}   # what data sets made before network draws mean


def _check_resumable(folder, old, metadata):
    for key in ('seed', 'count', 'chunk', 'width', 'height', 'network_count', 'network_sha256'):
        if old.get(key, RESUME_DEFAULTS.get(key)) != metadata[key]:
            raise ValueError(f'{folder} holds a data set with {key}={old.get(key)}, asked for {metadata[key]}; '
                             'use another folder or the same settings to resume')
    if not _chunk_files(folder):
        return  # nothing generated yet: nothing to mix with
    recorded = old.get('config_sha256')
    if recorded is None:
        raise ValueError(f'{folder}: its metadata.json does not record the config its samples were made with '
                         '(made by an older neuroface); use another folder')
    changed = sorted(name for name in SAMPLE_CONFIG if recorded.get(name) != metadata['config_sha256'][name])
    if changed:
        raise ValueError(f'{folder} was generated with other config/{", config/".join(changed)}; resuming would '
                         'mix two data sets: use another folder or restore those files')


def _versions():
    import importlib.metadata as md
    versions = {'python': platform.python_version()}
    for name in ('mediapipe', 'numpy', 'neuroface', 'face_sim', 'face_perception', 'face_controller'):
        try:
            versions[name] = md.version(name)
        except md.PackageNotFoundError:
            versions[name] = None
    return versions


def generate(folder, count=6000, seed=0, workers=None, width=256, height=256, progress=True, chunk=CHUNK,
             address=None, network_count=0, network=None):
    """Fill `folder` up to `count` sampler draws and `network_count` draws of the network at `network` (default
    the shipped one); returns a summary dict (counts, failures).  The chunks are made
    on Ray (face_controller.ray_engine): an embedded local Ray with `workers` workers (default: every core),
    or the cluster at `address` (HOST:PORT or 'auto'; default workers: its CPUs)."""
    from tqdm import tqdm
    from face_controller.expressions import EXPRESSIONS
    from face_controller.network import default_weights_path, weights_sha256
    folder = Path(folder)
    network = Path(network or default_weights_path())
    (folder / 'chunks').mkdir(parents=True, exist_ok=True)
    meta_path = folder / 'metadata.json'
    metadata = {'seed': seed, 'count': count, 'chunk': chunk, 'width': width, 'height': height,
                'expression_block': chunk, 'format': 'neuroface-dataset-1', 'config_sha256': _config_digests(),
                'network_count': network_count,
                'network_sha256': weights_sha256(network) if network_count else None}
    if meta_path.is_file():
        _check_resumable(folder, json.loads(meta_path.read_text()), metadata)
    todo = [(c, a, b) for c, (a, b) in enumerate(chunk_bounds(count, network_count, chunk))
            if not _chunk_path(folder, c).is_file()]
    from face_controller.face_pipeline import FacePipeline
    probe = FacePipeline.describe()
    from neuroface.paths import load_config
    metadata.update({'actuator_names': probe['actuator_names'], 'au_names': probe['au_names'],
                     'label_mapping': load_config('face_controller/generation.yaml')['label_mapping'],
                     'versions': _versions(), 'expressions': list(EXPRESSIONS)})
    meta_path.write_text(json.dumps(metadata, indent=1))
    jobs = [(str(folder), c, a, b, seed, count, chunk, str(network)) for c, a, b in todo]
    total = count + network_count
    bar = tqdm(total=total, initial=total - sum(b - a for _, a, b in todo), unit='sample',
               disable=not progress, desc='generate')
    used, lost = 0, 0
    if jobs:  # one bar across every worker of every node, moved as the driver writes each chunk
        from face_controller.ray_engine import run_chunks
        used, lost = run_chunks(jobs, (width, height), _write_chunk, workers, address,
                          on_chunk=lambda job, rows: bar.update(len(rows['index'])))
    bar.close()
    data = load(folder)
    summary = {'samples': int(len(data['index'])), 'detected': int(data['success'].sum()),
               'not_detected': int((~data['success']).sum()), 'folded': int((data['inverted'] > 0).sum()),
               'settle_iterations_median': float(np.median(data['iterations'])),
               'settle_iterations_p90': float(np.percentile(data['iterations'], 90)),
               'chunks_generated_now': len(todo), 'workers': used,
               'workers_lost': lost}
    metadata['summary'] = summary
    meta_path.write_text(json.dumps(metadata, indent=1))
    return summary


def load(folder):
    """All chunks concatenated, sorted by sample index."""
    folder = Path(folder)
    paths = _chunk_files(folder)
    if not paths:
        raise FileNotFoundError(f'{folder}: no data chunks (run `neuroface generate {folder}`)')
    parts = [dict(np.load(p, allow_pickle=False)) for p in paths]
    names = [tuple(p.pop('feature_names', ())) for p in parts]
    if len(set(names)) > 1:
        raise ValueError(f'{folder}: its chunks record different feature names (made by different extractors)')
    data = {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
    if names[0]:
        data['feature_names'] = np.array(names[0])
    order = np.argsort(data['index'])
    data = {k: (v if k == 'feature_names' else v[order]) for k, v in data.items()}
    if len(np.unique(data['index'])) != len(data['index']):
        raise ValueError(f'{folder}: duplicate sample indices in chunks')
    data['success'] = data['success'].astype(bool)
    if 'inverted' not in data:  # older data sets did not count inversions
        data['inverted'] = np.zeros(len(data['index']), dtype=np.int64)
    if 'iterations' not in data:  # ... nor the tissue iterations of each sample's settle
        data['iterations'] = np.zeros(len(data['index']), dtype=np.int64)
    return data


def concatenated(datas):
    """Several loaded data sets as one (the arrays every one of them has, in order), to train on together."""
    if len(datas) == 1:
        return datas[0]
    keys = [k for k in datas[0] if all(k in d for d in datas[1:])]
    return {k: np.concatenate([d[k] for d in datas]) for k in keys}


def relabel(data, mapping, au_names, folder='the data set'):
    """`data` with its `aus` read again from the stored features with another AU mapping (an AUMapping:
    e.g. after the mapping was refitted, without rendering the samples again)."""
    if 'features' not in data:
        raise ValueError(f'{folder} stores no extractor features (made by an older neuroface): '
                         'generate it again to label it with another mapping')
    names = [str(n) for n in data['feature_names']]
    missing = sorted(set(mapping.feature_names()) - set(names))
    if missing:
        raise ValueError(f'{folder}: the AU mapping reads features the data set lacks: {", ".join(missing[:5])}')
    aus = np.zeros_like(data['aus'])
    for row in np.flatnonzero(data['success']):
        read = mapping(dict(zip(names, data['features'][row])))
        aus[row] = [read[au] for au in au_names]
    return {**data, 'aus': aus}
