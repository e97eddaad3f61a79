# 26 facial muscle pairs (52 muscles), Waters-style.  Points are given for the subject's right side
# (x < 0 in the canonical mesh) and mirrored for the left; lengths in cm.
#   linear:    attachment on bone = landmark + offset, pushed `depth` below the skin along its normal;
#              insertion in the fascia = landmark + offset.  Node force = force * Theta1(eps) * Theta2(omega)
#              toward the attachment (A.6): eps = length ratio along the muscle, omega = distance from
#              its axis, `width` = zone half-width, `reach` = fall-off beyond the insertion (x length).
#   sphincter: centre = landmark(s) mean + offset, semi-axes (x, y) of the elliptic zone; nodes are pulled
#              toward the centre, weighted by the component factors `pull` (x, y, z); `upper_weight`: the
#              weight of the ring's part above the centre (the orbital orbicularis lifts the cheek in AU06;
#              pulling the brow down as well, it shut the eye at .5).
#   either:    `spare_lids`: no pull on the lid region (tissue.yaml eyes.lid_ellipse).
# Upper-lip elevators (session 16): levator labii superioris 7.5 (was 2.4) and zygomaticus minor 5.4 (was 1.8). With
# the jaw open the weaker pair hardly lifted the lip (levator labii .4 at jaw .5: +.05 cm), and OpenFace read no AU10
# in any transferred smile (WolfgangLanger, both halves: AU10 r -.26, now .66).
# Zygomaticus major 10 (session 17; was 6.5): the corner moves (-.89, +1.26) cm at 1 (was -.63, +.95), OpenFace reads
# the joy preset's AU12 1.44 over neutral (1.08) and AU06 .87 (.51); at 14 the lips stretch sideways (AU20, AU25 rise).
# Zygomaticus major 15 (session 23, with the settles converged on the constrained solver): OpenFace's joy AU12 over
# neutral at 10 / 15 / 20 / 25 / 30: .94 / 1.42 / 1.77 / 1.76 / 1.68 (benchmarks/face_reader.py); at 20 the mouth
# curves up at the corners with nasolabial folds, at 30 it stretches into a grin. 15, not 20: the shipped network was
# trained on the face of force 10, and on WolfgangLanger (OpenFace, median / mean r) 20 read .531 / .468 and our skill
# .759, 15 .599 / .462 and .793 (main .664 / .451, .810). Other muscles' forces x1.4-2 moved OpenFace's readings by
# less than its own noise (docs/face.md, session 23).
# Zygomaticus major 17.5 (session 25, with the chin shortened, tissue.yaml rest_face.chin_lift_cm .5): the shorter chin
# lowered OpenFace's joy AU12 rise at 15 from 1.42 to 1.19; at 17.5 it reads 1.38 (20: 1.60, but WolfgangLanger .584).
# Brow lowerers (session 24): the corrugator spares the lids (43 % of its pull fell on the lid region: the three
# lowerers at 1 dragged the upper lid's margin 2.4 cm toward the nose, past the inner eye corner; sparing the lids at
# force 9, .74 cm) and is 18 (was 9), the depressor supercilii and procerus 6 (were 3; the margin now slides 1.6 cm,
# the inner brow drops 1.0 cm): OpenFace's corrugator AU04 over neutral 2.89 (2.67 before; sparing the lids at 9
# alone: 1.96), anger AU04 2.33 (2.20), fear AU04 2.09 (1.85). The frontalis medialis 4 (was 2.4): with the stronger
# lowerers our extractor read fear's inner-brow raise at .06-.15 (fear then takes corrugator 1, procerus .5,
# config/face/expressions.yaml); alone it now raises OpenFace's AU01 1.32 (.86), ours 1.01 (.73).
# The activation vector is these muscles in file order, each pair as _L then _R, then jaw_rotation,
# jaw_slide, jaw_twist.
muscles:
  - {name: frontalis_medialis, type: linear, aus: [AU01], attachment: {landmark: 109, offset: [0.3, 3.0, -1.5], depth: 0.6},
     insertion: {landmark: 107, offset: [0.0, 0.0, 0.0]}, width: 1.3, reach: 0.15, force: 4.0}
  - {name: frontalis_lateralis, type: linear, aus: [AU02], attachment: {landmark: 67, offset: [-0.6, 3.0, -1.8], depth: 0.6},
     insertion: {landmark: 105, offset: [-0.6, 0.0, -0.2]}, width: 1.4, reach: 0.15, force: 7.0}
  - {name: corrugator_supercilii, type: linear, aus: [AU04], attachment: {landmark: 168, offset: [-0.5, 0.6, -0.6], depth: 0.6},
     insertion: {landmark: 105, offset: [0.3, -0.3, 0.0]}, width: 1.5, reach: 0.25, force: 18.0, spare_lids: true}
  - {name: depressor_supercilii, type: linear, aus: [AU04], attachment: {landmark: 6, offset: [-0.7, -1.0, -0.5], depth: 0.5},
     insertion: {landmark: 107, offset: [0.1, -0.2, 0.0]}, width: 0.9, reach: 0.2, force: 6.0}
  - {name: procerus, type: linear, aus: [AU04, AU09], attachment: {landmark: 197, offset: [-0.35, 0.0, 0.0], depth: 0.5},
     insertion: {landmark: 9, offset: [-0.45, -0.2, 0.0]}, width: 0.8, reach: 0.3, force: 6.0}
  - {name: levator_palpebrae_superioris, type: linear, aus: [AU05], attachment: {landmark: 159, offset: [0.0, 0.8, -3.0], depth: 0.0},
     insertion: {landmark: 159, offset: [0.0, 0.0, 0.0]}, width: 1.1, reach: 0.05, force: 1.2}
  - {name: orbicularis_oculi_orbitalis, type: sphincter, aus: [AU06], centre: {landmarks: [33, 133], offset: [0.0, 0.5, 0.0]},
     semi_axes: [2.6, 2.6], ring: [0.55, 1.3], pull: [0.1, 1.0, 0.3], force: 2.0, spare_lids: true, upper_weight: 0.0}
  - {name: orbicularis_oculi_palpebralis, type: sphincter, aus: [AU07], centre: {landmarks: [33, 133], offset: [0.0, 0.4, 0.0]},
     semi_axes: [1.8, 1.4], ring: [0.2, 0.75], pull: [0.2, 1.0, 0.0], force: 0.6}
  - {name: orbicularis_oculi_pretarsalis, type: sphincter, aus: [AU45], centre: {landmarks: [159, 145], offset: [0.0, -0.06, 0.0]},
     semi_axes: [1.5, 0.75], ring: [0.0, 0.7], pull: [0.0, 1.0, 0.0], force: 2.5}
  - {name: levator_labii_superioris_alaeque_nasi, type: linear, aus: [AU09], attachment: {landmark: 133, offset: [0.7, -0.3, 0.0], depth: 0.5},
     insertion: {landmark: 37, offset: [0.0, 0.3, 0.0]}, width: 1.0, reach: 0.3, force: 6.0}
  - {name: levator_labii_superioris, type: linear, aus: [AU10], attachment: {landmark: 119, offset: [0.2, 0.0, 0.0], depth: 0.6},
     insertion: {landmark: 39, offset: [0.0, 0.0, 0.0]}, width: 1.0, reach: 0.25, force: 7.5}
  - {name: zygomaticus_minor, type: linear, aus: [AU10, AU11], attachment: {landmark: 117, offset: [0.0, -0.3, 0.0], depth: 0.6},
     insertion: {landmark: 40, offset: [0.0, 0.0, 0.0]}, width: 0.9, reach: 0.25, force: 5.4}
  - {name: zygomaticus_major, type: linear, aus: [AU12, AU06], attachment: {landmark: 227, offset: [0.6, 0.0, 0.8], depth: 0.6},
     insertion: {landmark: 61, offset: [0.0, 0.0, 0.0]}, width: 1.0, reach: 0.2, force: 17.5}
  - {name: levator_anguli_oris, type: linear, aus: [AU12, AU13], attachment: {landmark: 203, offset: [0.0, 0.4, 0.0], depth: 0.6},
     insertion: {landmark: 61, offset: [0.0, 0.0, 0.0]}, width: 0.8, reach: 0.2, force: 1.8}
  - {name: buccinator, type: linear, aus: [AU14], attachment: {landmark: 177, offset: [0.8, -1.6, 1.0], depth: 0.8},
     insertion: {landmark: 61, offset: [0.0, 0.0, 0.0]}, width: 0.9, reach: 0.15, force: 1.5}
  - {name: risorius, type: linear, aus: [AU20], attachment: {landmark: 132, offset: [0.8, -1.8, 1.5], depth: 0.4},
     insertion: {landmark: 61, offset: [0.0, 0.0, 0.0]}, width: 0.8, reach: 0.15, force: 10.0}
  - {name: depressor_anguli_oris, type: linear, aus: [AU15], attachment: {landmark: 149, offset: [-0.8, 0.0, 0.0], depth: 0.6},
     insertion: {landmark: 61, offset: [0.0, 0.0, 0.0]}, width: 0.6, reach: 0.1, force: 22.0}
  - {name: depressor_labii_inferioris, type: linear, aus: [AU16, AU25], attachment: {landmark: 176, offset: [0.3, 0.0, 0.0], depth: 0.6},
     insertion: {landmark: 181, offset: [0.2, 0.0, 0.0]}, width: 0.9, reach: 0.3, force: 2.8}
  - {name: mentalis, type: linear, aus: [AU17], attachment: {landmark: 18, offset: [-0.3, 0.7, -0.6], depth: 0.6},
     insertion: {landmark: 199, offset: [-0.4, 0.0, 0.0]}, width: 1.0, reach: 0.4, force: 8.0}
  - {name: platysma, type: linear, aus: [AU20, AU25], attachment: {landmark: 136, offset: [-0.5, -4.0, -0.5], depth: 0.3},
     insertion: {landmark: 146, offset: [0.0, -0.4, 0.0]}, width: 1.4, reach: 0.15, force: 8.0}
  - {name: orbicularis_oris_peripheralis, type: sphincter, aus: [AU23, AU18], centre: {landmarks: [13, 14], offset: [0.0, 0.0, 0.0]},
     semi_axes: [3.2, 2.2], ring: [0.3, 1.0], pull: [0.0, 1.0, 0.0], force: 2.5, saturation_cm: 0.5}
  - {name: orbicularis_oris_marginalis, type: sphincter, aus: [AU24, AU23], centre: {landmarks: [13, 14], offset: [0.0, 0.0, 0.0]},
     semi_axes: [2.8, 1.3], ring: [0.15, 0.8], pull: [0.2, 1.0, 0.0], force: 2.4}
  - {name: incisivus_labii_superioris, type: linear, aus: [AU18], attachment: {landmark: 37, offset: [0.0, 0.3, -0.5], depth: 0.6},
     insertion: {landmark: 61, offset: [0.0, 0.0, 0.0]}, width: 0.7, reach: 0.1, force: 1.2}
  - {name: incisivus_labii_inferioris, type: linear, aus: [AU18], attachment: {landmark: 84, offset: [0.0, -0.3, -0.5], depth: 0.6},
     insertion: {landmark: 61, offset: [0.0, 0.0, 0.0]}, width: 0.7, reach: 0.1, force: 1.2}
  - {name: nasalis, type: linear, aus: [AU09, AU38], attachment: {landmark: 203, offset: [0.2, 0.0, 0.0], depth: 0.5},
     insertion: {landmark: 48, offset: [0.0, 0.3, 0.0]}, width: 0.7, reach: 0.3, force: 1.2}
  - {name: depressor_septi_nasi, type: linear, aus: [AU09], attachment: {landmark: 0, offset: [-0.3, 0.2, -0.4], depth: 0.5},
     insertion: {landmark: 2, offset: [-0.25, 0.0, 0.0]}, width: 0.6, reach: 0.3, force: 0.8}
# AU -> muscles that serve it (DESIGN.md section 3); used by the AU-response check and the docs.
au_muscles:
  AU01: [frontalis_medialis]
  AU02: [frontalis_lateralis]
  AU04: [corrugator_supercilii, depressor_supercilii, procerus]
  AU05: [levator_palpebrae_superioris]
  AU06: [orbicularis_oculi_orbitalis]
  AU07: [orbicularis_oculi_palpebralis]
  AU09: [levator_labii_superioris_alaeque_nasi]
  AU10: [levator_labii_superioris]
  AU12: [zygomaticus_major]
  AU14: [buccinator]
  AU15: [depressor_anguli_oris]
  AU17: [mentalis]
  AU20: [risorius, platysma]
  AU23: [orbicularis_oris_peripheralis]
  AU25: [depressor_labii_inferioris]
  AU26: [jaw_rotation]
  AU45: [orbicularis_oculi_pretarsalis]
