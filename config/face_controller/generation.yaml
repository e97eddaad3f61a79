# Training-data generation (`neuroface generate`).
render_size: 256          # px, square renders fed to the extractor
# Tissue iterations per sample. Samples of a chunk are solved in order of total activation, each
# warm-started from the previous one; 60 iterations left < 1 mm from full equilibrium (measured on
# joy samples: 40 -> 0.93 mm, 80 -> 0.63 mm max node error) at a third of the time.
settle_iterations: 60
