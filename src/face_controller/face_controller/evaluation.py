"""Transfer evaluation (thesis Table 4.1): AUs of the source vs AUs re-extracted from the rendered
transfer, per-AU and mean MSE on intensities divided by 5. The variants differ in how the
transfer is made (network input normalized per AU over the input set or not, jaw driven or
held neutral); the score always compares the raw extracted intensities, as the thesis does."""
import numpy as np

from face_perception.action_units import AU_NAMES
from face_perception.normalization import normalize_set
from face_sim.muscles import JAW_NEUTRAL, neutral_activation

VARIANTS = {  # name -> (normalize AUs over the input set, drive the jaw)
    'normalized_with_jaw': (True, True),
    'normalized_without_jaw': (True, False),
    'unnormalized_with_jaw': (False, True),
    'unnormalized_without_jaw': (False, False),
}


def network_inputs(source_aus, network, normalize):
    """Network inputs (0-5): normalized over the input's frames (thesis) or the training range. One frame
    cannot be normalized against itself (every AU would be flat and go in raw): it takes the training range,
    as `neuroface transfer` does for a still."""
    if normalize and len(source_aus) >= 2:
        return normalize_set(source_aus)
    return network.normalize(source_aus)


def transfer_activations(source_aus, network, normalize, use_jaw):
    activations = network.activations(network_inputs(source_aus, network, normalize))
    if not use_jaw:
        for name, value in JAW_NEUTRAL.items():
            activations[:, network.actuator_names.index(name)] = value
    return activations


def mse_table(source_aus, transferred_aus):
    """Per-AU and mean MSE of intensities / 5."""
    a, b = np.asarray(source_aus), np.asarray(transferred_aus)
    per_au = ((a - b) / 5.0) ** 2
    table = {au: round(float(v), 4) for au, v in zip(AU_NAMES, per_au.mean(axis=0))}
    return {'mean_mse': round(float(per_au.mean()), 4), 'per_au_mse': table}


def skill_table(source_aus, transferred_aus, neutral_aus):
    """Skill against doing nothing (DESIGN.md 7): 1 - MSE(transfer) / MSE(the neutral face held still), per
    AU and for the input (its mean MSEs), on intensities / 5 as in `mse_table`. 1 is a perfect transfer, 0
    no better than a neutral face that never moves, below 0 worse; None where the neutral face's MSE is 0.
    `neutral_aus`: the neutral face's AUs (one vector, or one per frame) read by the same reader."""
    a = np.asarray(source_aus, float)
    transfer = (((a - np.asarray(transferred_aus, float)) / 5.0) ** 2).mean(axis=0)
    still = (((a - np.broadcast_to(np.asarray(neutral_aus, float), a.shape)) / 5.0) ** 2).mean(axis=0)

    def skill(transfer_mse, still_mse):
        return round(float(1.0 - transfer_mse / still_mse), 4) if still_mse > 0 else None
    return {'skill': skill(transfer.mean(), still.mean()),
            'per_au_skill': {au: skill(t, n) for au, t, n in zip(AU_NAMES, transfer, still)}}


class ExtractorReader:
    """Our own extractor as the reader of evaluation images (one IMAGE-mode AUExtractor)."""
    name = 'ours'

    def __init__(self, extractor):
        self.extractor = extractor

    def read(self, images, progress=False):
        """(AUs (n, 17), success (n,)) of RGB images."""
        from tqdm import tqdm
        results = [self.extractor.extract(image)
                   for image in tqdm(images, desc='read renders', unit='image', disable=not progress, leave=False)]
        return (np.array([r.au_vector() for r in results]).reshape(len(results), len(AU_NAMES)),
                np.array([r.success for r in results], bool))


class OpenFaceReader:
    """OpenFace 2.x FeatureExtraction (a binary built outside the project) as the reader: every image is
    read as a still with the static AU models (face_perception.openface_reader)."""

    def __init__(self, binary):
        from face_perception.openface_reader import check_binary
        self.binary = check_binary(binary)
        self.name = f'openface:{binary}'

    def read(self, images, progress=False):   # one OpenFace call: nothing to count
        from face_perception.openface_reader import au_matrix, read_frames_with_openface
        return au_matrix(read_frames_with_openface(self.binary, images))


def parse_reader(spec):
    """`--reader`: 'ours' (None: our extractor) or 'openface:PATH' (an OpenFaceReader; a missing or
    broken binary is a ValueError that says what is wrong)."""
    if spec in (None, '', 'ours'):
        return None
    if spec.startswith('openface:') and spec[len('openface:'):]:
        return OpenFaceReader(spec[len('openface:'):])
    raise ValueError(f"--reader {spec}: expected 'ours' or 'openface:PATH' (PATH: OpenFace's FeatureExtraction)")


def evaluate_set(source_aus, network, pipeline, variants=VARIANTS, settle_iterations=None, reader=None,
                 source_images=None, progress=False):
    """Render the transfer of every source AU vector under each variant and score it.

    The transfer is driven by `source_aus` whichever reader scores it. The scores compare
    what one reader sees in the source and in the renders: by default our extractor (the renders read
    by the pipeline's, the source given as `source_aus`); with `reader` (e.g. OpenFaceReader) that reader
    reads `source_images` (the frames of `source_aus`, in order) and every render, and only frames in which
    it finds a face on both sides are scored. `settle_iterations` should match the training data's
    (config/face_controller/generation.yaml), so that the network is judged on renders like those it learnt
    from."""
    from tqdm import tqdm
    report, renders, images = {}, {}, {}
    bar = tqdm(total=len(variants) * len(source_aus), desc='render transfers', unit='render', disable=not progress,
               leave=False)
    for name, (normalize, use_jaw) in variants.items():
        activations = transfer_activations(source_aus, network, normalize, use_jaw)
        pipeline.model.reset()
        images[name] = []
        for a in activations:
            images[name].append(pipeline.render(a, settle_iterations=settle_iterations))
            bar.update()
        renders[name] = activations
    bar.close()
    # what no transfer at all scores: the neutral face against every source frame; each variant's skill
    # is measured against it
    pipeline.model.reset()
    neutral_image = pipeline.render(neutral_activation())
    n = len(source_aus)
    reads_source = reader is not None
    if reads_source and (source_images is None or len(source_images) != n):
        raise ValueError('a reader of its own needs the source images of the source AUs')
    reader = reader or ExtractorReader(pipeline.extractor)
    batch = list(source_images) if reads_source else []
    for name in variants:
        batch += images[name]
    aus, found = reader.read(batch + [neutral_image], progress=progress)     # one call: OpenFace starts once
    if reads_source:
        source, source_found = aus[:n], found[:n]
        aus, found = aus[n:], found[n:]
    else:
        source, source_found = np.asarray(source_aus), np.ones(n, bool)
    neutral, neutral_found = aus[-1], bool(found[-1])
    for k, name in enumerate(variants):
        transferred, detected = aus[k * n:(k + 1) * n], found[k * n:(k + 1) * n]
        scored = detected & source_found
        entry = mse_table(source[scored], transferred[scored]) if scored.any() else {'mean_mse': None}
        if scored.any() and neutral_found:
            entry.update(skill_table(source[scored], transferred[scored], neutral))
        entry['frames'] = int(n)
        entry['transfer_detected'] = int(detected.sum())
        if reads_source:
            entry['scored_frames'] = int(scored.sum())
        report[name] = entry
    if neutral_found and source_found.any():
        report['neutral_face_baseline'] = mse_table(source[source_found], np.tile(neutral, (int(source_found.sum()), 1)))
    if reads_source:
        report['source_detected'] = int(source_found.sum())
    return report, renders


def side_by_side(sources, renders, height=256, max_columns=6):
    """An image grid: the top row shows source frames, the bottom row their transfers."""
    import cv2
    picks = np.linspace(0, len(sources) - 1, min(max_columns, len(sources))).round().astype(int)
    tiles = []
    for i in picks:
        src = sources[i]
        scale = height / src.shape[0]
        src = cv2.resize(src, (int(round(src.shape[1] * scale)), height))
        dst = cv2.resize(renders[i], (height, height))
        width = max(src.shape[1], dst.shape[1])
        column = np.zeros((2 * height, width, 3), np.uint8)
        column[:height, (width - src.shape[1]) // 2:(width - src.shape[1]) // 2 + src.shape[1]] = src
        column[height:, (width - height) // 2:(width - height) // 2 + height] = dst
        tiles.append(column)
    return np.hstack(tiles)
