# Expression weight sets W_e over facial muscle pairs (both sides get the same weight), thesis ch. 4.
# A training sample of expression e: w_i' = w_i * (1 + U[-variation, variation]) for the non-zero
# weights (clipped to [0, 1]), a_i = w_i' * s with s ~ U[0, 1]; jaw_rotation ~ U[0, 1];
# jaw_slide = jaw_twist = 0.5 (neutral).
variation: 0.15
# `neuroface generate` makes 6000 samples by default: 1000 per expression, in turns of one chunk each.
# A share of near-neutral samples (s ~ U[0, 0.1], jaw ~ U[0, 0.1]) anchors the bottom of every AU's
# range, which the per-AU normalization maps to 0: without it the lowest AU values of the set are
# whatever the weakest expression happened to give.
neutral_share: 0.05
# Real faces mix expressions (crying while laughing: AU04 + AU06 + AU12 + AU25), which a set of
# single expressions never shows the network; within one expression every muscle scales with the
# same s, so the network cannot tell them apart. A mixture_share of the non-neutral samples blend
# in a second expression (uniform over the other five) with its own s2 ~ U[0, 1]: a_i = max of the
# two (a muscle both use takes the stronger), intensity = max(s, s2), label "first+second".
mixture_share: 0.5
random_share: 0.3
random_pair_probability: 0.3
expressions:
  joy:
    zygomaticus_major: 1.0
    orbicularis_oculi_orbitalis: 0.7
    levator_anguli_oris: 0.4
    zygomaticus_minor: 0.2
  sadness:
    frontalis_medialis: 0.9
    corrugator_supercilii: 0.6
    depressor_anguli_oris: 0.9
    mentalis: 0.4
  anger:
    corrugator_supercilii: 1.0
    depressor_supercilii: 0.7
    procerus: 0.6
    orbicularis_oculi_palpebralis: 0.8
    orbicularis_oris_marginalis: 0.8
    orbicularis_oris_peripheralis: 0.4
  fear:
    frontalis_medialis: 0.9
    frontalis_lateralis: 0.7
    corrugator_supercilii: 0.5
    levator_palpebrae_superioris: 0.9
    risorius: 0.8
    platysma: 0.5
  disgust:
    levator_labii_superioris_alaeque_nasi: 1.0
    levator_labii_superioris: 0.7
    nasalis: 0.6
    depressor_anguli_oris: 0.5
    procerus: 0.4
  surprise:
    frontalis_medialis: 1.0
    frontalis_lateralis: 1.0
    levator_palpebrae_superioris: 0.9
