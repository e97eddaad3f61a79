"""The 17 OpenFace intensity Action Units from MediaPipe blendshapes and landmark geometry.

Each AU is a linear combination of named features, clipped to OpenFace's 0-5 scale:
AU = clip(offset + sum_k weight_k * feature_k, 0, 5). Features are blendshape scores (left/right
averaged) and landmark distances normalized by the inter-ocular distance, measured in the
head's own frame so that head rotation does not read as expression. The weights live in
config/perception/au_mapping.yaml and are fitted to OpenFace 2.x outputs by
`python -m face_perception.calibrate`.
"""
import numpy as np

from neuroface.paths import load_config

AU_NAMES = ('AU01', 'AU02', 'AU04', 'AU05', 'AU06', 'AU07', 'AU09', 'AU10', 'AU12', 'AU14',
            'AU15', 'AU17', 'AU20', 'AU23', 'AU25', 'AU26', 'AU45')

AU_DESCRIPTIONS = {
    'AU01': 'inner brow raiser', 'AU02': 'outer brow raiser', 'AU04': 'brow lowerer',
    'AU05': 'upper lid raiser', 'AU06': 'cheek raiser', 'AU07': 'lid tightener', 'AU09': 'nose wrinkler',
    'AU10': 'upper lip raiser', 'AU12': 'lip corner puller', 'AU14': 'dimpler', 'AU15': 'lip corner depressor',
    'AU17': 'chin raiser', 'AU20': 'lip stretcher', 'AU23': 'lip tightener', 'AU25': 'lips part',
    'AU26': 'jaw drop', 'AU45': 'blink',
}

# MediaPipe face-mesh landmark indices (subject's right = image left in a frontal photo)
EYE_OUTER_R, EYE_INNER_R, LID_UPPER_R, LID_LOWER_R = 33, 133, 159, 145
EYE_OUTER_L, EYE_INNER_L, LID_UPPER_L, LID_LOWER_L = 263, 362, 386, 374
BROW_INNER_R, BROW_OUTER_R, BROW_INNER_L, BROW_OUTER_L = 107, 70, 336, 300
ALA_R, ALA_L, NOSE_TIP = 129, 358, 1
LIP_INNER_UPPER, LIP_INNER_LOWER, LIP_OUTER_UPPER, LIP_OUTER_LOWER = 13, 14, 0, 17
MOUTH_CORNER_R, MOUTH_CORNER_L, CHIN = 61, 291, 152
CHEEK_R, CHEEK_L = 205, 425

PAIRED_BLENDSHAPES = ('browDown', 'browOuterUp', 'cheekSquint', 'eyeBlink', 'eyeSquint', 'eyeWide',
                      'mouthDimple', 'mouthFrown', 'mouthLowerDown', 'mouthPress', 'mouthSmile',
                      'mouthStretch', 'mouthUpperUp', 'noseSneer')
SINGLE_BLENDSHAPES = ('browInnerUp', 'jawOpen', 'mouthShrugLower', 'mouthShrugUpper', 'mouthRollLower',
                      'mouthRollUpper', 'mouthPucker', 'mouthFunnel', 'mouthClose')


def face_frame_points(observation, head_rotation):
    """Landmarks in pixels (OpenCV axes), rotated back into the head's frame."""
    w, h = observation.image_size
    points = observation.landmarks * np.array([w, h, w])
    centred = points - points.mean(axis=0)
    return centred @ head_rotation  # row-vector form of R^T p


def au_features(observation, head_rotation):
    """Named scalar features of one face: blendshapes plus normalized landmark geometry."""
    scores = observation.blendshapes
    features = {}
    for name in PAIRED_BLENDSHAPES:
        features[name] = 0.5 * (scores.get(name + 'Left', 0.0) + scores.get(name + 'Right', 0.0))
    for name in SINGLE_BLENDSHAPES:
        features[name] = scores.get(name, 0.0)

    p = face_frame_points(observation, head_rotation)

    def dist(i, j):
        return float(np.linalg.norm(p[i, :2] - p[j, :2]))

    iod = max(dist(EYE_OUTER_R, EYE_OUTER_L), 1e-6)
    eye_width = 0.5 * (dist(EYE_OUTER_R, EYE_INNER_R) + dist(EYE_OUTER_L, EYE_INNER_L))
    features['lip_gap'] = dist(LIP_INNER_UPPER, LIP_INNER_LOWER) / iod
    features['eye_aperture'] = 0.5 * (dist(LID_UPPER_R, LID_LOWER_R) + dist(LID_UPPER_L, LID_LOWER_L)) / eye_width
    features['brow_raise'] = 0.5 * (dist(BROW_INNER_R, EYE_INNER_R) + dist(BROW_INNER_L, EYE_INNER_L)) / iod
    features['brow_outer_raise'] = 0.5 * (dist(BROW_OUTER_R, EYE_OUTER_R) + dist(BROW_OUTER_L, EYE_OUTER_L)) / iod
    features['brow_gap'] = dist(BROW_INNER_R, BROW_INNER_L) / iod
    features['nose_shortening'] = -0.5 * (dist(ALA_R, EYE_INNER_R) + dist(ALA_L, EYE_INNER_L)) / iod
    features['upper_lip_raise'] = -dist(LIP_OUTER_UPPER, NOSE_TIP) / iod
    features['mouth_width'] = dist(MOUTH_CORNER_R, MOUTH_CORNER_L) / iod
    # lip corners above the lip centre line are positive (image y grows downwards)
    centre_y = 0.5 * (p[LIP_INNER_UPPER, 1] + p[LIP_INNER_LOWER, 1])
    features['corner_lift'] = (centre_y - 0.5 * (p[MOUTH_CORNER_R, 1] + p[MOUTH_CORNER_L, 1])) / iod
    features['chin_raise'] = -dist(LIP_OUTER_LOWER, CHIN) / iod
    features['cheek_raise'] = -0.5 * (dist(CHEEK_R, LID_LOWER_R) + dist(CHEEK_L, LID_LOWER_L)) / iod
    features['jaw_drop'] = dist(NOSE_TIP, CHIN) / iod
    return features


# Which mapping reads which faces: both are fitted to OpenFace 2.x (face_perception.calibrate), one on
# photos and videos of people, one on renders of our own face (MediaPipe reads a rendered face unlike a
# photographed one, so one set of weights cannot read both the way OpenFace does). 'mixed' takes each AU's
# weights from one of the two (perception/au_mapping_mixed.yaml `aus_from`): a reader for the training labels.
MAPPING_FILES = {'people': 'perception/au_mapping.yaml', 'renders': 'perception/au_mapping_renders.yaml',
                 'mixed': 'perception/au_mapping_mixed.yaml'}
FITTED_MAPPINGS = ('people', 'renders')     # the two face_perception.calibrate writes


def composed_mapping(aus_from, where):
    """A mapping config whose AU entries are copied from the fitted mappings `aus_from` names ({AU: domain})."""
    missing = [au for au in AU_NAMES if au not in aus_from]
    if missing:
        raise ValueError(f'{where}: aus_from names no mapping for {", ".join(missing)}')
    sources = {}
    for au in AU_NAMES:
        domain = aus_from[au]
        if domain not in FITTED_MAPPINGS:
            raise ValueError(f'{where}: aus_from {au}: {domain!r} is not one of the fitted mappings {FITTED_MAPPINGS}')
        sources.setdefault(domain, load_config(MAPPING_FILES[domain]))
    return {'aus': {au: sources[aus_from[au]]['aus'][au] for au in AU_NAMES}}


class AUMapping:
    """Feature dict -> 17 AU intensities on 0-5, from the weights in config (default: the people mapping)."""

    @classmethod
    def for_domain(cls, domain):
        if domain not in MAPPING_FILES:
            raise ValueError(f'AU mapping domain must be one of {sorted(MAPPING_FILES)}, got {domain!r}')
        config = load_config(MAPPING_FILES[domain])
        if 'aus_from' in config:
            config = composed_mapping(config['aus_from'], MAPPING_FILES[domain])
        return cls(config)

    def __init__(self, config=None):
        config = config if config is not None else load_config(MAPPING_FILES['people'])
        self.terms = {}
        for au in AU_NAMES:
            if au not in config['aus']:
                raise ValueError(f'perception/au_mapping.yaml: no entry for {au}')
            entry = config['aus'][au]
            self.terms[au] = (float(entry.get('offset', 0.0)), dict(entry['features']))

    def feature_names(self):
        """The features any of its AUs reads."""
        return {name for _, weights in self.terms.values() for name in weights}

    def __call__(self, features):
        aus = {}
        for au, (offset, weights) in self.terms.items():
            value = offset + sum(w * features[name] for name, w in weights.items())
            aus[au] = float(np.clip(value, 0.0, 5.0))
        return aus
