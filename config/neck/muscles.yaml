# Neck muscles (Lee & Terzopoulos 2006 use 72 in three layers). Each entry is defined once for the
# left side and mirrored (y -> -y) into <name>_L and <name>_R. `path` runs origin -> via points ->
# insertion; a point is "<body>.<landmark>" (landmarks in model.yaml; C2..C7 share `vertebra`) or
# [<body>, x, y, z] in that body's frame. Via points ride on the vertebrae they pass, so the path,
# length, velocity and moment arms follow the posture. f_max in newtons.
hill:                       # thesis A.3 (passive) and A.4 (contractile); per-muscle overrides allowed
  l_m_ratio: 0.5            # F_l(l) = max(0, k_max (l - l_m)), l_m = l_m_ratio * l0, k_max = f_max / (l0 - l_m)
  v_m_per_l0: 8.0           # F_v: maximum contractile velocity v_m = v_m_per_l0 * l0 (1/s)
  passive_ks_per_fmax: 0.01 # f_P = max(0, k_s (exp(k_c e) - 1) + k_d edot)
  passive_kc: 6.0
  passive_kd_per_fmax: 0.002
  resting_length_scale: 1.0 # l0 = scale * length at the all-zero posture

muscles:
  # ---- superficial ----
  - {name: sternocleidomastoid_sternal, layer: superficial, f_max: 140,
     path: [base.manubrium, [C6, 0.036, 0.040, 0.008], [C3, 0.018, 0.050, 0.008], skull.mastoid]}
  - {name: sternocleidomastoid_clavicular, layer: superficial, f_max: 90,
     path: [base.clavicle_medial, [C5, 0.022, 0.056, 0.008], skull.superior_nuchal_lateral]}
  - {name: trapezius_descending, layer: superficial, f_max: 110,
     path: [base.clavicle_lateral, [C6, -0.050, 0.060, 0.008], [C3, -0.048, 0.035, 0.008], skull.superior_nuchal_medial]}
  - {name: trapezius_cervical, layer: superficial, f_max: 70,
     path: [base.acromion, [C6, -0.045, 0.050, 0.008], C5.spinous]}
  - {name: splenius_capitis, layer: superficial, f_max: 100,
     path: [base.T1_spinous, [C6, -0.042, 0.015, 0.008], [C3, -0.036, 0.032, 0.008], skull.superior_nuchal_lateral]}
  - {name: levator_scapulae, layer: superficial, f_max: 70,
     path: [base.scapula_superior_angle, [C4, -0.012, 0.045, 0.008], C1.transverse]}
  # ---- intermediate ----
  - {name: splenius_cervicis, layer: intermediate, f_max: 60,
     path: [base.T3_spinous, [C6, -0.040, 0.022, 0.008], C2.transverse_posterior]}
  - {name: semispinalis_capitis, layer: intermediate, f_max: 120,
     path: [base.T2_transverse, C5.articular, [C3, -0.030, 0.016, 0.008], skull.superior_nuchal_medial]}
  - {name: longissimus_capitis, layer: intermediate, f_max: 60,
     path: [base.T4_transverse, C5.articular, C3.articular, skull.mastoid]}
  - {name: longissimus_cervicis, layer: intermediate, f_max: 45,
     path: [base.T4_transverse, C6.articular, C3.transverse_posterior]}
  - {name: iliocostalis_cervicis, layer: intermediate, f_max: 45,
     path: [[base, -0.040, 0.060, -0.060], C5.transverse_posterior]}
  - {name: scalenus_anterior, layer: intermediate, f_max: 70,
     path: [base.rib1, C5.transverse_anterior]}
  - {name: scalenus_medius, layer: intermediate, f_max: 70,
     path: [[base, 0.020, 0.060, -0.030], C6.transverse_posterior, C3.transverse_posterior]}
  - {name: scalenus_posterior, layer: intermediate, f_max: 55,
     path: [base.rib2, C5.transverse_posterior]}
  - {name: longus_capitis, layer: intermediate, f_max: 180,
     path: [C5.transverse_anterior, C3.body_anterolateral, skull.basiocciput]}
  - {name: semispinalis_cervicis_upper, layer: intermediate, f_max: 70,
     path: [base.T2_transverse, C5.lamina, C2.spinous]}
  - {name: semispinalis_cervicis_middle, layer: intermediate, f_max: 55,
     path: [[base, -0.030, 0.030, -0.050], C6.lamina, C3.spinous]}
  - {name: semispinalis_cervicis_lower, layer: intermediate, f_max: 55,
     path: [base.T4_transverse, C4.spinous]}
  # ---- deep ----
  - {name: rectus_capitis_posterior_major, layer: deep, f_max: 80,
     path: [C2.spinous, skull.inferior_nuchal_lateral]}
  - {name: rectus_capitis_posterior_minor, layer: deep, f_max: 30,
     path: [C1.posterior_tubercle, skull.inferior_nuchal_medial]}
  - {name: obliquus_capitis_superior, layer: deep, f_max: 60,
     path: [C1.transverse, [skull, -0.030, 0.046, 0.015]]}
  - {name: obliquus_capitis_inferior, layer: deep, f_max: 130,
     path: [C2.spinous, C1.transverse]}
  - {name: rectus_capitis_anterior, layer: deep, f_max: 110,
     path: [[C1, 0.010, 0.025, 0.006], skull.basiocciput]}
  - {name: rectus_capitis_lateralis, layer: deep, f_max: 50,
     path: [C1.transverse, skull.jugular_process]}
  - {name: longus_colli_superior_oblique, layer: deep, f_max: 110,
     path: [C5.transverse_anterior, C3.body_anterolateral, C1.anterior_tubercle]}
  - {name: longus_colli_vertical, layer: deep, f_max: 90,
     path: [C7.body_anterolateral, C5.body_anterolateral, C3.body_anterolateral]}
  - {name: longus_colli_inferior_oblique, layer: deep, f_max: 60,
     path: [[base, 0.012, 0.008, -0.045], C6.transverse_anterior]}
  - {name: multifidus_C2, layer: deep, f_max: 35, path: [C4.articular, C2.spinous]}
  - {name: multifidus_C3, layer: deep, f_max: 35, path: [C5.articular, C3.spinous]}
  - {name: multifidus_C4, layer: deep, f_max: 35, path: [C6.articular, C4.spinous]}
  - {name: multifidus_C5, layer: deep, f_max: 35, path: [C7.articular, C5.spinous]}
  - {name: multifidus_C6, layer: deep, f_max: 35, path: [[base, -0.020, 0.020, -0.020], C6.spinous]}
  - {name: multifidus_C7, layer: deep, f_max: 35, path: [base.T2_transverse, C7.spinous]}
  - {name: intertransversarii_C2_C4, layer: deep, f_max: 25, path: [C4.transverse_posterior, C2.transverse_posterior]}
  - {name: intertransversarii_C4_C6, layer: deep, f_max: 25, path: [C6.transverse_posterior, C4.transverse_posterior]}
  - {name: intertransversarii_C6_T1, layer: deep, f_max: 25, path: [[base, -0.005, 0.030, -0.010], C6.transverse_posterior]}
