# Camera, lighting and materials of the face renderer (cm, head frame: x subject's left, y up, z forward).
# Mesa's software rasterizer (llvmpipe) threads for the process's GL context (LP_NUM_THREADS, unless the
# environment sets it): 0 = rasterize in the drawing thread. The same image bit for bit; a 256 px frame's draw
# took 6.7-6.9 ms of CPU with 0 against 7.5-8.3 ms with 2 (session 15): on 2 cores the graph is CPU-bound.
raster_threads: 0
camera:
  yfov_deg: 30.0
  distance_cm: 60.0          # face ~55-60% of the image height
  target: [0.0, -0.5, 0.0]
portrait_camera:             # FaceRenderer.portrait(): avatar.mp4 and the transfer's side-by-side panel. The face
  distance_cm: 59.0          # (forehead to chin, 17.7 cm, 4.4 cm in front of the head frame's origin) fills
  yfov_deg: 24.0             # 17.7 / (2 x 54.6 x tan 12 deg) = 76 % of the height; the top of the hair is cut.
  target: [0.0, -0.6, 0.0]   # the face's middle (landmarks 10 and 152). Our extractor's landmarks 10-152 on the
                             # neutral portrait at 256 px: .690 of the height at 61 cm (sessions 17-21), .710 at 59
lighting:                    # baked per vertex (Lambert) into the colours of pyrender's FLAT shader
  gain: 0.25                 # light intensity -> colour scale
  ambient: [0.35, 0.35, 0.35]
  key:  {direction: [-0.3, -0.35, -1.0], intensity: 2.6, color: [1.0, 0.97, 0.92]}
  fill: {direction: [0.6, 0.1, -0.8], intensity: 1.0, color: [0.9, 0.95, 1.0]}
folds:                       # darkening where the skin folds (the mesh is too coarse for wrinkle geometry):
  compression_gain: 2.0      # per unit of vertex-area loss beyond the dead zone (0.05 = 5 % smaller than rest)
  compression_dead_zone: 0.05
  crease_gain: 8.0           # per cm of concavity beyond rest (neighbours' mean above the vertex) ...
  crease_dead_zone_cm: 0.005 # ... beyond this
  smoothing_passes: 2        # neighbour averaging of the darkening (the raw field shows the mesh's triangles)
  max_darkening: 0.25        # soft limit (tanh) of the fraction of light taken away. At .45 (sessions 10-19) broad dark
                             # patches: stills read more AU12 (joy 1.44 vs 1.22), but OpenFace on the WolfgangLanger
                             # transfer .494 / .455 median / mean r against .585 / .493 (docs/face.md, session 20)
background: [0.55, 0.6, 0.65]
texture:
  size: 512
  seed: 7
  skin: [205, 160, 135]
  lips: [170, 75, 80]
  brows: [75, 55, 45]
  lash: [40, 28, 25]
  lash_thickness: 0.01       # the lid margins' line, a fraction of the texture's size (5 px of 512). At .004 (2 px,
                             # sessions 1-20) the eyes looked wide open at rest: OpenFace read the neutral render's AU05
                             # as 1.85 (1.48 at .01), and the WolfgangLanger transfer .569 / .488 median / mean r
                             # against .606 / .504 (docs/face.md, session 21)
eyes:
  sclera: [235, 232, 225]
  iris: [85, 60, 40]
  pupil: [12, 10, 10]
mouth:
  cavity: [45, 15, 18]
  # the cavity: an ellipsoid about the mouth centre, its front 2 cm behind the lips. At 0.9 cm (sessions 1-15) a
  # jaw opened past about 8 degrees pulled the lower lip back through it and the dark cavity covered the lower
  # lip's upper half and the mouth corners, and hid the lower teeth.
  cavity_semi_axes_cm: [3.0, 2.6, 2.2]
  cavity_offset_cm: [0.0, -0.6, -4.2]
  teeth: [235, 230, 210]
  teeth_depth_cm: 0.35       # the front of the dental arch behind the lips' seam (landmarks 13 and 14 at rest)
  upper_teeth_cm: [0.55, -0.05]  # top and bottom edge of the upper teeth, above (+) the seam
  lower_teeth_cm: [-0.05, -0.6]  # the lower teeth's, on the jaw
