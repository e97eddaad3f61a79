# Expression presets (muscle pair -> activation at intensity 1) for `neuroface render --expression` and the
# contact sheet; each targets its FACS signature (checked by benchmarks/face_consistency.py and the tests):
# joy AU06+AU12, sadness AU01+AU04+AU15, anger AU04+AU07+AU23, fear AU01+AU02+AU04+AU05+AU20+AU26,
# disgust AU09+AU10+AU15, surprise AU01+AU02+AU05+AU26.
# Sadness's corrugator .5 (was .7; session 23): on the converged settle our extractor read its AU01 rise at .002 with .7
# (.30 at .5; frontalis medialis alone .77), while OpenFace reads AU01 2.37, AU04 2.04, AU15 1.51 at .5.
# Fear's corrugator 1 and procerus .5 (were .8 and 1; session 24, with the brow lowerers and the frontalis medialis
# stronger, config/face/muscles.yaml): our extractor's fear AU01 / AU04 rise .16 / .14 (.15 / .07 at .8 and 1);
# OpenFace's 2.49 / 2.24.
# Session 25 (the chin shortened, config/face/tissue.yaml rest_face.chin_lift_cm): MediaPipe's browInnerUp, which our
# AU01 reads, fell for the same brows, and our extractor's sadness AU01 rise read .015 and fear's -.012 (OpenFace 2.07 and
# 2.58). Sadness's corrugator .3 (was .5) and fear's .8 (was 1): on the sheet (512 px) ours read sadness AU01 / AU04
# .41 / .45, fear .30 / .14 (the test's 256 px renders: fear .22 / .13), OpenFace sadness 1.58 / 1.72, fear 2.53 / 1.94.
# Session 26 (OpenFace now reads every still as a sequence of its own, face_perception/openface_reader.py): anger's
# brow lowerers .5 (were .8), its lid tightener .6 (1), its levator palpebrae 1 (.4), with the marginal orbicularis .5
# (.7 once the lips' contact became a term of the solve, tissue.yaml solver.constrained.lip_contact_weight; anger
# AU23 1.07 there) and the mentalis .6 pressing the lips: OpenFace's anger AU23 rise 1.04 (.87), AU05 -.28 (-.74; the lowered brow still
# pushes the lid down), AU04 / AU07 2.7 / 1.6. Fear's risorius .7 (1), platysma .5 (.8), jaw .6 (.35), depressor
# labii inferioris .5: its mouth opens instead of stretching shut: AU26 1.14 (.57), AU20 2.43 (2.18). Joy's levator
# anguli oris 1 (.5), orbital orbicularis 1 (.6), with zygomaticus minor .6 and levator labii superioris .3 (the upper
# lip rises over the teeth, as in a broad smile) and the jaw .2 (.15): OpenFace's AU06 / AU12 rise 1.03 / 1.74 (.54 / 1.28).
# Session 27 (the constrained solve's proximal term, tissue.yaml solver.constrained.proximal_weight): anger's settle
# had stopped 3 mm short of its equilibrium (1.5 mm now), and its AU23 read .90 at marginal orbicularis .7 with the
# mentalis .6; marginal orbicularis 1 with the mentalis .4: AU23 1.04 (1 / .6: .99, 1 / .8: .82), AU05 -1.03 (-.66).
# Session 28 (volume preservation implicit, tissue.yaml solver.constrained.implicit_volume: anger's settle converges):
# with the mentalis .4 its AU23 read .97, at .5 1.03, at .6 1.07 (AU05 -.35, AU07 1.68): the mentalis .6.
joy:      {zygomaticus_major: 1.0, levator_anguli_oris: 1.0, orbicularis_oculi_orbitalis: 1.0, zygomaticus_minor: 0.6, levator_labii_superioris: 0.3, jaw_rotation: 0.2}
sadness:  {frontalis_medialis: 1.0, corrugator_supercilii: 0.3, depressor_anguli_oris: 1.0, mentalis: 0.4}
anger:    {corrugator_supercilii: 1.0, depressor_supercilii: 0.5, procerus: 0.5, orbicularis_oculi_palpebralis: 0.6, orbicularis_oris_peripheralis: 1.0, orbicularis_oris_marginalis: 1.0, mentalis: 0.6, levator_palpebrae_superioris: 1.0}
fear:     {frontalis_medialis: 1.0, frontalis_lateralis: 1.0, procerus: 0.5, corrugator_supercilii: 0.8, levator_palpebrae_superioris: 1.0, risorius: 0.7, platysma: 0.5, jaw_rotation: 0.6, depressor_labii_inferioris: 0.5}
disgust:  {levator_labii_superioris: 1.0, zygomaticus_minor: 0.5, levator_labii_superioris_alaeque_nasi: 1.0, depressor_anguli_oris: 1.0}
surprise: {frontalis_medialis: 1.0, frontalis_lateralis: 1.0, levator_palpebrae_superioris: 1.0, jaw_rotation: 0.6, depressor_labii_inferioris: 0.3}
