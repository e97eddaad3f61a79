# Training-data generation (`neuroface generate`).
render_size: 256          # px, square renders fed to the extractor
# Tissue iterations per sample, at most (FaceModel.settle stops sooner when a round of 20 moves no node more than
# tissue.yaml's settle_tolerance_cm). Samples of a chunk are solved in order of total activation, each warm-started
# from the previous one. On the constrained settle (session 23; no acceleration), 40 sampler draws against each
# settled from rest to a .1 mm round (median 180 iterations), one process, render and extraction included:
# 20 -> mean |dAU| .086 (max 1.33), surface .40 cm off (median of the largest node distance) at .080 s/sample;
# 40 -> .063 (max .97), .29 cm, .144 s; 80 -> .039 (max .54), .17 cm, .219 s. (The projected settle with its
# Chebyshev acceleration, session 12: 20 -> .030-.038 at .165 s/sample.)
settle_iterations: 80
# Which AU mapping labels the renders (face_perception.action_units.MAPPING_FILES), and reads them back in
# transfer and the graph tests: 'people' (the thesis: the same reader as the source) or 'renders' (fitted
# to OpenFace's reading of our renders). Measured on WolfgangLanger read by OpenFace on both halves
# (median per-AU r, session 10): labels from 'renders' -.012 (AU12 -.17), from the earlier people
# mapping .168 (AU12 .63). OpenFace sees almost none of AU06/09/10/12/14/17 over the sampler's range on
# this face (sd under .1 on 0-5), so 'renders' labels carry no signal for them yet (docs/face.md).
label_mapping: people
