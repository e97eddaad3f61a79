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
    """Network inputs (0-5): normalized over the input's frames (thesis) or the training range."""
    if normalize:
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


def evaluate_set(source_aus, network, pipeline, variants=VARIANTS, settle_iterations=None):
    """Render the transfer of every source AU vector under each variant and score it.

    `settle_iterations` should match the training data's (config/face_controller/generation.yaml),
    so that the network is judged on renders like those it learnt from."""
    report, renders = {}, {}
    # what no transfer at all scores: the neutral face against every source frame; each variant's skill
    # is measured against it
    pipeline.model.reset()
    still = pipeline.render_and_extract(neutral_activation())
    for name, (normalize, use_jaw) in variants.items():
        activations = transfer_activations(source_aus, network, normalize, use_jaw)
        pipeline.model.reset()
        results = [pipeline.render_and_extract(a, settle_iterations=settle_iterations) for a in activations]
        detected = np.array([r.success for r in results])
        transferred = np.array([r.au_vector() for r in results])
        scored = detected
        entry = mse_table(source_aus[scored], transferred[scored]) if scored.any() else {'mean_mse': None}
        if scored.any() and still.success:
            entry.update(skill_table(source_aus[scored], transferred[scored], still.au_vector()))
        entry['frames'] = int(len(results))
        entry['transfer_detected'] = int(detected.sum())
        report[name] = entry
        renders[name] = activations
    if still.success:
        report['neutral_face_baseline'] = mse_table(source_aus, np.tile(still.au_vector(), (len(source_aus), 1)))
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
