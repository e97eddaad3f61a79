# How an observed head pose becomes the neck's target in `neuroface transfer` (neuroface.transfer).
# At the start of a transfer the neutral face is rendered at these neck poses (yaw, pitch, roll; degrees)
# and read back with the extractor that reads the renders; an affine map read = G commanded + c is fitted
# and reported in summary.json (head_pose.render_pose_calibration). With `apply`, each source pose is
# commanded as G^-1 (source - c), so that the extractor reads the neutral render as it reads the source.
# Measured (issue 18; median |source - re-extracted| yaw / pitch / roll, deg):
#   WolfgangLanger  apply false 1.21 / 1.72 / 0.38   apply true 0.62 / 2.08 / 0.55
#   single_face     apply false 0.29 / 2.35 / 0.14   apply true 0.36 / 2.08 / 0.17
# The pitch that remains is the extractor reading our rendered expressions (brow, lid and mouth muscles)
# as 1-2 deg nose-up, not the neck (it tracks its command to 0.3-0.6 deg) nor the map, so it stays off:
# compensating the reader is not transferring the pose.
render_pose_calibration:
  measure: true
  apply: false
  poses_deg:
    - [0, 0, 0]
    - [15, 0, 0]
    - [-15, 0, 0]
    - [0, 12, 0]
    - [0, -12, 0]
    - [0, 0, 12]
    - [0, 0, -12]
    - [10, -8, 6]
    - [-10, 8, -6]
