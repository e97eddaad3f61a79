# Expression presets (muscle pair -> activation at intensity 1) for `neuroface render --expression` and the
# contact sheet; each targets its FACS signature.
joy:      {zygomaticus_major: 1.0, levator_anguli_oris: 0.5, orbicularis_oculi_orbitalis: 0.7, jaw_rotation: 0.15}
sadness:  {frontalis_medialis: 0.9, corrugator_supercilii: 0.6, depressor_supercilii: 0.4, depressor_anguli_oris: 1.0, mentalis: 0.4}
anger:    {corrugator_supercilii: 1.0, depressor_supercilii: 0.8, procerus: 0.8, orbicularis_oculi_palpebralis: 0.8, orbicularis_oris_peripheralis: 0.8, levator_palpebrae_superioris: 0.4}
fear:     {frontalis_medialis: 1.0, frontalis_lateralis: 0.8, corrugator_supercilii: 0.5, levator_palpebrae_superioris: 1.0, risorius: 0.9, platysma: 0.6, jaw_rotation: 0.35}
disgust:  {levator_labii_superioris_alaeque_nasi: 1.0, levator_labii_superioris: 0.8, procerus: 0.6, depressor_anguli_oris: 0.6, orbicularis_oculi_palpebralis: 0.4}
surprise: {frontalis_medialis: 1.0, frontalis_lateralis: 1.0, levator_palpebrae_superioris: 1.0, jaw_rotation: 0.6, depressor_labii_inferioris: 0.3}
