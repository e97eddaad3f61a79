"""The feature -> AU mapping fitted to a reference reader (OpenFace 2.x), its form chosen per AU by
cross-validation.

Both forms are linear in the extractor's features (the AUMapping config format, clipped to 0-5):
- 'candidates': the AU's few named features, with the signs and floors of au_candidates.yaml
  (bounded least squares, face_perception.calibrate.fit);
- 'ridge': every feature, ridge-regularized on standardized features, at a `ridge` strength.
Each AU takes the form (and strength) whose held-out predictions correlate best with the reference
(ridge only by a margin).
Held out means: one subject at a time for faces of people (a person the fit has never seen), one
fold of samples at a time for renders of our own face (there is one face, so folds of its samples).

A sample is a dict with 'features' (name -> value), 'openface' ('AU01_r' -> value), 'input' (the
image or video it came from) and 'subject'. Every input weighs the same in a fit, so long videos do
not drown single stills.
"""
import numpy as np

from face_perception.action_units import AU_NAMES

RIDGE_STRENGTHS = (0.003, 0.03, 0.3, 3.0)
RIDGE_MARGIN = 0.1          # held-out r ridge must gain over the candidates to be taken


def input_weights(samples):
    """Per-sample weights, summing to the sample count, that give every input the same total."""
    counts = {}
    for s in samples:
        counts[s['input']] = counts.get(s['input'], 0) + 1
    w = np.array([1.0 / counts[s['input']] for s in samples])
    return w * len(w) / w.sum()


def feature_matrix(samples, names):
    """(len(samples), len(names)) array of the samples' features. Each sample keeps its row for these
    names (under '_rows'), so the many fits of a cross-validation build each row once; a sample's
    features must not change after its first fit."""
    key = tuple(names)
    rows = []
    for s in samples:
        cache = s.setdefault('_rows', {})
        row = cache.get(key)
        if row is None:
            row = cache[key] = np.array([s['features'][n] for n in names], dtype=float)
        rows.append(row)
    return np.array(rows).reshape(len(samples), len(key))


def fit_ridge(samples, au, strength, names=None):
    """{'offset', 'features'} of a weighted ridge fit of `au` on every feature (or `names`)."""
    names = sorted(samples[0]['features']) if names is None else list(names)
    x = feature_matrix(samples, names)
    y = np.array([s['openface'][f'{au}_r'] for s in samples])
    w = input_weights(samples)
    mean = w @ x / w.sum()
    std = np.sqrt(w @ (x - mean) ** 2 / w.sum())
    usable = std > 1e-4                       # features that never move (MediaPipe's cheekSquint) get 0
    z = (x[:, usable] - mean[usable]) / std[usable]
    y_mean = w @ y / w.sum()
    a = z.T @ (w[:, None] * z) + strength * len(z) * np.eye(z.shape[1])
    coef = np.zeros(len(names))
    coef[usable] = np.linalg.solve(a, z.T @ (w * (y - y_mean))) / std[usable]
    offset = y_mean - float(coef @ mean)
    return {'offset': round(float(offset), 5), 'features': {n: round(float(c), 5) for n, c in zip(names, coef) if c != 0.0}}


def predict(entry, samples):
    """The clipped AU values of one mapping entry for `samples`."""
    names = list(entry['features'])
    weights = np.array([entry['features'][n] for n in names], dtype=float)
    value = entry['offset'] + (feature_matrix(samples, names) @ weights if names else np.zeros(len(samples)))
    return np.clip(value, 0.0, 5.0)


def pearson(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return float(np.corrcoef(a, b)[0, 1]) if a.std() > 0 and b.std() > 0 else float('nan')


def folds_by_subject(samples):
    """Fold index per sample: one fold per subject."""
    subject = [s.get('subject', s['input']) for s in samples]
    names = sorted(set(subject))
    return np.array([names.index(name) for name in subject])


def folds_by_sample(samples, k=5):
    return np.arange(len(samples)) % k


def held_out_predictions(samples, folds, fit_one, extra=()):
    """Predictions for each sample from a fit without its fold (plus the always-included `extra`)."""
    out = np.zeros(len(samples))
    for fold in np.unique(folds):
        train = [s for s, f in zip(samples, folds) if f != fold] + list(extra)
        test = [s for s, f in zip(samples, folds) if f == fold]
        out[folds == fold] = predict(fit_one(train), test)
    return out


def choose_mapping(samples, folds, fit_candidates, strengths=RIDGE_STRENGTHS, admissible=None, previous=None,
                   ridge_margin=RIDGE_MARGIN):
    """(mapping config {'aus': ...}, report {au: {form, strength, r, mae, r_candidates, refused}}), each AU's form
    chosen by held-out r over `folds`. `fit_candidates(train, au)` returns the candidates form's entry for
    `au`. Ridge, the more complex form, is taken only if its r beats the candidates' by `ridge_margin`.
    `admissible(au, entry)`, if given, says whether a form fitted on every sample may be used; where none
    may, the AU keeps its entry in `previous` (the mapping being refitted), so a refit never loses a
    reading the old weights had."""
    targets = {au: np.array([s['openface'][f'{au}_r'] for s in samples]) for au in AU_NAMES}
    aus, report = {}, {}
    for au in AU_NAMES:
        options = [('candidates', None, lambda train, au=au: fit_candidates(train, au))]
        options += [('ridge', k, lambda train, au=au, k=k: fit_ridge(train, au, k)) for k in strengths]
        scored, refused = [], []
        r_candidates = float('nan')
        for form, strength, fit_one in options:
            entry = fit_one(samples)
            held = held_out_predictions(samples, folds, fit_one)
            r = pearson(held, targets[au])
            if form == 'candidates':
                r_candidates = r
            if admissible is not None and not admissible(au, entry):
                refused.append(form if strength is None else f'{form} {strength}')
                continue
            bar = (-1.0 if np.isnan(r) else r) - (ridge_margin if form == 'ridge' else 0.0)
            scored.append((bar, form, strength, entry, held, r))
        if scored:
            _, form, strength, entry, held, r = max(scored, key=lambda item: item[0])
        elif previous is not None:
            form, strength, entry = 'previous', None, previous['aus'][au]
            held = predict(entry, samples)          # not held out: it was fitted on part of these samples
            r = pearson(held, targets[au])
        else:
            raise ValueError(f'{au}: no form of the mapping is admissible and there is no previous one to keep')
        aus[au] = entry
        report[au] = {'form': form, 'strength': strength, 'r': round(r, 3),
                      'mae': round(float(np.abs(held - targets[au]).mean()), 3),
                      'r_candidates': round(r_candidates, 3), 'refused': refused}
    return {'aus': aus}, report
