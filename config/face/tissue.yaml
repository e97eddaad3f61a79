# Layered skin (Lee, Terzopoulos & Waters 1995) over the canonical face mesh; lengths in cm.
mesh:
  subdivisions: 1          # 468 -> 1790 surface nodes; 3 layers -> 5370 free nodes (16110 DOF)
rest_face:                 # the canonical mesh relaxed before the tissue is built (face_sim/rest_face.py)
  brow_drop_cm: 0.3          # brows down (OpenFace, neutral render: AU02 1.71 -> .60, session 13)
  brow_falloff_cm: 1.2       # Gaussian width of the drop around the brow line
  brow_lid_clearance_cm: 0.35  # no drop up to this far above the upper lid margins ...
  brow_fade_cm: 0.8          # ... full drop this much higher
  chin_lift_cm: 0.5          # the lower face shortened: below the lower lip the nodes rise with their depth under it,
                             # the chin's lowest point by this. The canonical mesh's stomion-menton is 5.15 cm against
                             # 2.16 subnasale-stomion (1 : 2.4; adults about 1 : 2). OpenFace read the neutral render's
                             # AU26 1.35 (.99 at .5, .70 at .9): a long chin reads as a dropped jaw (session 25)
  close_lips: true           # the inner lip contours meet (neutral AU25 1.04 -> .41; the canonical gap is .55 cm)
  lip_gap_cm: 0.04           # what is left between them
  lip_falloff_cm: 0.9        # the lips move as a whole within this distance of the inner contour ...
  lip_contact_gap_cm: 0.02   # the closed lips are kept this far apart (mentalis 1 pushed the lower lip .25 cm
                             # past the upper, orbicularis oris peripheralis .49 cm, with no contact)
  lip_corner_fade_cm: 0.4    # ... and less within this of the corners (at .3 the fully open jaw's blend turns 2 triangles over)
layers:                    # depth of each layer below the epidermis, measured along the rest normal
  dermal_fatty_depth: 0.15
  fascia_depth: 0.45
  skull_depth: 0.65
  thin_near_holes_cm: 1.0  # within this distance of the eye / mouth openings the tissue thins ...
  thin_min_factor: 0.35    # ... down to this fraction of its thickness (lids, lips)
springs:                   # uni-axial spring constants c_j (A.5), force units per cm of stretch
  epidermis: 6.0
  epidermis_membrane: 6.0     # in-plane triangle strain term (projective dynamics) that resists inversion
  dermal_fatty: 1.5
  fascia: 3.0
  epidermis_dermal: 4.0        # between layers, same node
  epidermis_dermal_shear: 1.0  # between layers, node to neighbours' nodes
  dermal_fascia: 3.0
  dermal_fascia_shear: 0.8
  fascia_skull: 1.6            # fascia to skull (SMAS attachment), same node
  fascia_skull_shear: 0.4
  lip_skull_factor: 0.35       # the upper lip is held to the teeth loosely ...
  lower_lip_skull_factor: 1.0  # ... the lower lip (jaw weight over .5) as firmly as the skin around it: at .35 a
                               # smile pulled it up with the corners (zygomaticus 1: +.6 cm) and an open jaw barely
                               # opened a laughing mouth (jaw .5 + zygomaticus: .3 cm between the lips, 1.3 without)
  lip_membrane_gain: 2.0       # membrane weight x (1 + gain) over the lips and mouth corners (anti-folding); at 4
                               # (sessions 9-15) the stiff lip ring pulled the corners in and thickened the lips
                               # when the jaw opened (the "pout" of laughing transfers)
muscle_layer_share: [0.3, 0.3, 0.4]   # muscle force on epidermis, dermal-fatty, fascia (insertion in the dermis)
anti_inversion:                # projection after each iteration of a settle, the last of a frame (position-based)
  min_area_ratio: 0.15         # an epidermis triangle whose area (signed, about its rest normal) falls below
                               # this fraction of rest is moved toward the closest rotation of its rest shape ...
  release_ratio: 1.2           # ... until its area is this many times that fraction (a full reset never settles)
  shown_min_area_ratio: 0.25   # the surface shown gets one full pass with this limit (not fed back)
  rounds: 4                    # rounds of prism and skin-triangle fixes after the deeper layers' (stop when clean)
  shown_rounds: 32             # the same for the surface shown: edge-on mouth-corner triangles need more than 4
  shown_carry: 0.95            # video frames: the shown pass starts from the state + this x the last frame's
                               # correction (where the state is near the limit); 0 starts from the bare state
  shown_carry_band: 0.5        # ... kept in full where an element is at the limit, faded out by (1 + band) x it
  sweeps: 60
  min_thickness_ratio: 0.6     # epidermis stays this fraction of its rest depth above the fascia ...
  max_shear_ratio: 0.8         # ... and slides over it by at most this many rest depths
volume:
  stiffness: 0.6               # volume-preservation force per unit relative volume change
skull:
  min_gap_fascia: 0.05         # non-penetration: nodes stay this far above the skull surface
  min_gap_dermal: 0.12
  min_gap_epidermis: 0.2
  lip_slide: 0.0               # 0: every node's plane along its rest normal; 1: the lips' planes face forward and
                               # they slide over the teeth (smiles then bare the teeth; not on yet: docs/face.md, session 16)
solver:
  iterations_per_frame: 4      # local/global iterations per video frame, warm-started (step_solver projected)
  settle_iterations: 1000      # for still images, at most ...
  settle_tolerance_cm: 1.0e-2  # ... stopping when a round of 20 moves no node more than this (.1 mm; settle_solver
                               # constrained, 100 random draws: median 280 iterations, 3 still moving at 2,000)
  # Anti-inversion projection in a settle: after every iteration (true), or after each round's last
  # (false, as video frames do). Measured at 600 iterations (session 10), the largest node move over a
  # round: every iteration never converges, a few nodes cycle (sadness .13-.44 cm, fear .31-.52, joy
  # .02-.12); round end converges (sadness .000, fear .007 cm; 0 inverted elements). Only for settle_solver
  # projected (the constrained settle has no anti-inversion pass inside its loop).
  settle_project_every_iteration: true
  # How a settle and a video frame meet the constraints. projected: the projections after each solve above
  # (skull, eyeballs, lid lines; anti-inversion). constrained: the skull, eyeball and lid-line constraints as terms
  # of the global step (face_sim/constraints.py ConstraintTerms), no Chebyshev acceleration and no anti-inversion
  # inside the loop (the surface shown still gets its pass). Measured (docs/face.md, session 22): 30 random
  # settles to a .1 mm round, projected 24 at the 2,000-iteration cap, constrained 0 (median 280 iterations),
  # 0 inverted elements in either; the WolfgangLanger transfer by OpenFace, median / mean r .613 / .503 projected,
  # .664 / .451 constrained (its laughs show teeth between thin lips where the projected frames pouted), our
  # skill .775 / .810. Settles constrained since session 23, with the zygomaticus major retuned on the converged face
  # (muscles.yaml): OpenFace reads joy's AU12 1.42 over neutral (projected settle and the earlier force: 1.17),
  # 15 of 21 signature AUs risen (16 before); the reduced face refitted to it (docs/face.md, session 23).
  settle_solver: constrained
  step_solver: constrained     # video frames (FaceModel.step): the transfer, the simulator's tissue face
  constrained:
    constraint_weight: 5.0     # per constrained node, in the matrix and toward its projection (20: settles median
                               # 390 iterations, transfer .616 / .435; 60: replay .474 / .355)
    lip_contact_weight: 50.0   # the closed lips' pair terms (lip_contact_gap_cm; session 26): as a projection after each
                               # solve the mouth's corners cycled by 1-2 mm a round in 2 of 100 random settles; at 5
                               # orbicularis oris 1 pushed the lips 1.5 mm through each other, at 50 .13 mm
    proximal_weight: 3.0       # weight of |x - previous iterate|^2 on the epidermis and fascia nodes (same equilibrium;
                               # session 27): the explicit volume force overshot at the soft fascia under the nose and 2
                               # of 100 random settles cycled for ever (period ~300 iterations, 1.5 mm); 0 there: both
                               # at the 2,000 cap, 1: one, 3: 460 and 280 iterations (matrix diagonal: fascia ~30)
    implicit_volume: true      # volume preservation as a projective-dynamics term of the global step, its weight in the
                               # matrix (session 28; constraints.py): with the explicit force (volume_rhs) the soft fascia
                               # overshot and 1 of 100 random settles of the full stability run cycled for ever under the
                               # nose; implicit 0 of 200 (both runs), the same pushes at a fixed point
    chebyshev_rho: 0.0         # the acceleration kept the constrained settle from converging (.5: 1 of 30 at the cap)
    iterations_per_frame: 4    # video frames, warm-started (replay of the transfer's activations by OpenFace: 4, 6
                               # and 8 read .656, .648 and .653 median r; 13.8 against 27-30 ms a frame at 8)
  chebyshev_rho: 0.9           # spectral-radius estimate for the Chebyshev acceleration (settle: rounds of 20)
  chebyshev_rho_step: 0.5      # the same for the 4 iterations of a projected video frame: 0.9 there restarts a strong
                               # over-relaxation every frame, and strong activations jittered up to 0.3 cm a frame
eyes:
  radius: 1.15
  lid_ellipse: [1.9, 1.15]     # semi-axes (x, y) of the lid region around each eye opening
  lid_offset_y: 0.15           # the lid region is centred a little above the opening
  gap: 0.06                    # lids stay this far outside the eyeball
  guard_margin_cm: 0.6         # skin nodes within radius + this of an eye centre are kept out of the eyeball
  iris_radius: 0.55
  pupil_radius: 0.22
  behind_margin: 0.12          # eyeball surface this far behind the lid margins ...
  behind_every_margin: true    # ... every margin node (false: their mean distance from the opening's centre)
  lid_fold_cm: 0.35            # blink: upper-lid nodes up to this far above the margin turn fully ...
  lid_fade_cm: 0.6             # ... fading to no turn this much higher (the lid fold)
  blink_gain: 3.0              # blink blend = min(1, gain * a): the lid follows its closed path from low a
jaw:
  pivot: [0.0, 0.3, -3.5]      # temporomandibular axis (x) through this point
  max_rotation_deg: 20.0       # jaw_rotation 0..1 -> 0..20 degrees open
  max_slide_cm: 0.5            # jaw_slide 0..1 -> -0.5..+0.5 cm along z (0.5 neutral)
  max_twist_deg: 6.0           # jaw_twist 0..1 -> -6..+6 degrees about y (0.5 neutral)
  mouth_line_y: -4.3           # skull nodes below this line (rising laterally) ride on the jaw
  ramus_slope: 1.0
  ramus_start_x: 2.8
  band_cm: 0.6
  corner_weight: 0.0           # the mouth corners' skull layer stays with the skull (was .5-.6 from the split):
  corner_radius_cm: 1.0        # opening the jaw pulled them .7 cm down (jaw .5), and OpenFace read lip stretch
