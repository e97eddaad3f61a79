# Training-data generation (`neuroface generate`).
render_size: 256          # px, square renders fed to the extractor
# Tissue iterations per sample (FaceModel.settle checks convergence every 20 iterations).
# Samples of a chunk are solved in order of total activation, each warm-started from the previous
# one. Measured against 200 iterations, one process: on 24 mixed samples 30 -> mean |dAU| 0.038
# (max 0.56) at 0.28 s/sample, 60 -> 0.026 (max 0.41) at 0.42 s/sample; on 20 joy samples
# 20 -> 0.030 (max 0.29) at 0.165 s/sample, 30 -> 0.022 (max 0.22) at 0.26 s/sample.
# 20 keeps 6000 samples inside 10 minutes on two cores.
settle_iterations: 20
# Which AU mapping labels the renders (face_perception.action_units.MAPPING_FILES), and reads them back in
# transfer and the graph tests: 'people' (the thesis: the same reader as the source) or 'renders' (fitted
# to OpenFace's reading of our renders). Measured on WolfgangLanger read by OpenFace on both halves
# (median per-AU r, session 10): labels from 'renders' -.012 (AU12 -.17), from the earlier people
# mapping .168 (AU12 .63). OpenFace sees almost none of AU06/09/10/12/14/17 over the sampler's range on
# this face (sd under .1 on 0-5), so 'renders' labels carry no signal for them yet (docs/face.md).
label_mapping: people
