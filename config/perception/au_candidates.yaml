# Features each AU may use, with the sign its weight must have (+ raises the AU); '+N' also
# keeps the weight >= N, '-N' keeps it <= -N. The first feature is the AU's primary (weight >= 1.5 unless stated).
# `python -m face_perception.calibrate` fits the weights to OpenFace 2.x outputs on the
# reference inputs and writes config/perception/au_mapping.yaml.
AU01: {browInnerUp: +, brow_raise: +}
AU02: {browOuterUp: +, brow_outer_raise: +}
AU04: {browDown: +, brow_gap: '-10'}
AU05: {eyeWide: +, eye_aperture: +}
AU06: {cheekSquint: +, eyeSquint: +, cheek_raise: +}
AU07: {eyeSquint: +, eye_aperture: '-'}
AU09: {nose_shortening: '+10', noseSneer: +, mouthUpperUp: '+1', browDown: +}
AU10: {mouthUpperUp: +, upper_lip_raise: +}
AU12: {mouthSmile: +, corner_lift: +}
AU14: {mouthDimple: +, mouthPress: '+1', mouth_width: +}
AU15: {mouthFrown: +, corner_lift: '-'}
AU17: {mouthShrugLower: +, chin_raise: +, chin_raise_rel: +}
AU20: {mouthStretch: +, mouth_width: +}
AU23: {mouthPress: +, mouthRollLower: +, mouthRollUpper: +}
AU25: {lip_gap: +, jawOpen: +}
AU26: {jawOpen: +, jaw_drop: +}
AU45: {eyeBlink: +, eye_aperture: '-'}
