# Training-data generation (`neuroface generate`).
render_size: 256          # px, square renders fed to the extractor
# Tissue iterations per sample (FaceModel.settle checks convergence every 20, so 30 runs 40).
# Samples of a chunk are solved in order of total activation, each warm-started from the previous
# one. Measured on 24 mixed samples against 200 iterations: 30 -> mean |dAU| 0.038 (max 0.56) at
# 0.28 s/sample, 60 -> 0.026 (max 0.41) at 0.42 s/sample, 200 -> 1.25 s/sample.
settle_iterations: 30
