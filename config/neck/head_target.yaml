# How an observed head pose becomes the neck's target in `neuroface transfer` (neuroface_system.transfer).
# At the start of a transfer the neutral face is rendered at these neck poses (yaw, pitch, roll; degrees)
# and read back with the extractor that reads the renders; an affine map read = G commanded + c is fitted
# and reported in summary.json (head_pose.render_pose_calibration). With `apply`, each source pose is
# commanded as G^-1 (source - c), so that the extractor reads the neutral render as it reads the source.
# Measured (issue 18; median |source - re-extracted| yaw / pitch / roll, deg), with the neck replanning
# from its head at rest (voluntary.replan from_head):
#   WolfgangLanger  apply false 1.21 / 1.71 / 0.38   apply true 0.62 / 2.08 / 0.55
#   single_face     apply false 0.31 / 2.38 / 0.14   apply true 0.36 / 2.08 / 0.17
# and with from_plan (the default since): WolfgangLanger 0.88 / 1.51 / 0.31, single_face 0.25 / 2.01 / 0.10
# (apply false; the neck then tracks its command to 0.25 / 0.25 / 0.14 and 0.08 / 0.19 / 0.05).
# With the full head drawn (config/face/head.yaml enabled, session 11): WolfgangLanger 0.51 / 1.16 / 0.31,
# single_face 0.51 / 1.36 / 0.41.
# The pitch that remains is the extractor reading our rendered expressions (brow, lid and mouth muscles)
# as 1-2 deg nose-up, not the neck nor the map, so `apply` stays off: compensating the reader is not
# transferring the pose.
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
