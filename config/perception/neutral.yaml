# The subject's own neutral face, against which some landmark geometry is read.
# For each feature named here the extractor adds '<feature>_rel' = feature - the neutral's value
# (0 where no neutral is known); au_candidates.yaml may use it like any other feature.
# chin_raise: the lower lip to chin distance differs by ~0.15 inter-ocular distances between
# neutral faces, three times what the mentalis changes in one face (docs/face.md, AU17).
# Every landmark distance and every blendshape has a twin: people differ at rest in all of them (brow
# height, eye aperture, mouth width, resting smile), and within a video the change from the person's
# own neutral is what an action is. Leave one subject out over 23 subjects (808 frames, OpenFace 2.0.6
# static), each AU's form chosen by held-out r: mean r .477 with the chin twin alone, .507 with all twins.
relative_features: [chin_raise, lip_gap, eye_aperture, brow_raise, brow_outer_raise, brow_gap, nose_shortening,
                    upper_lip_raise, mouth_width, corner_lift, cheek_raise, jaw_drop,
                    browDown, browOuterUp, cheekSquint, eyeBlink, eyeSquint, eyeWide, mouthDimple, mouthFrown,
                    mouthLowerDown, mouthPress, mouthSmile, mouthStretch, mouthUpperUp, noseSneer, browInnerUp,
                    jawOpen, mouthShrugLower, mouthShrugUpper, mouthRollLower, mouthRollUpper, mouthPucker,
                    mouthFunnel, mouthClose]
# Where the neutral comes from:
# - a neutral image of the subject (`neuroface extract --neutral`; the rendered neutral face for our
#   own renders): its values;
# - a video or stream without one: this percentile of the frames seen so far (the least raised chin),
#   over the last `window_frames` frames;
# - a still without one: none, so every '_rel' feature is 0.
running_percentile: 10
window_frames: 3000
# the running percentile is recomputed every frame over a stream's first 10 x update_every_frames frames,
# then every update_every_frames frames (a full 3000-frame window costs ~1.8 ms a frame on a loaded core)
update_every_frames: 10
