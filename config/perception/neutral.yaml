# The subject's own neutral face, against which some landmark geometry is read.
# For each feature named here the extractor adds '<feature>_rel' = feature - the neutral's value
# (0 where no neutral is known); au_candidates.yaml may use it like any other feature.
# chin_raise: the lower lip to chin distance differs by ~0.15 inter-ocular distances between
# neutral faces, three times what the mentalis changes in one face (docs/face.md, AU17).
relative_features: [chin_raise]
# Where the neutral comes from:
# - a neutral image of the subject (`neuroface extract --neutral`; the rendered neutral face for our
#   own renders): its values;
# - a video or stream without one: this percentile of the frames seen so far (the least raised chin),
#   over the last `window_frames` frames;
# - a still without one: none, so every '_rel' feature is 0.
running_percentile: 10
window_frames: 3000
