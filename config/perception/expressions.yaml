# Basic expression and valence/arousal from the 17 AUs (face_perception.expressions), published on
# REP-155's /humans/faces/<id>/expression. Prototypes: the AU combinations of Ekman & Friesen's
# EMFACS for the six basic emotions, restricted to the AUs we measure. Names are hri_msgs/Expression's.
full_intensity: 3.0        # AU intensity (OpenFace 0-5) that counts as fully present (FACS "marked")
neutral_below: 0.25        # best prototype score under this: neutral
prototypes:
  happy: [AU06, AU12]
  sad: [AU01, AU04, AU15]
  surprised: [AU01, AU02, AU05, AU26]
  scared: [AU01, AU02, AU04, AU05, AU07, AU20, AU26]
  angry: [AU04, AU05, AU07, AU23]
  disgusted: [AU09, AU10, AU15, AU17]
# AUs that speak against an expression: their mean level is subtracted from its score (a lowered brow
# is no smile, whatever the cheeks do)
against:
  happy: [AU04, AU15]
  sad: [AU12]
  surprised: [AU04]
valence_sharpness: 4.0     # valence/arousal weights = score ** this, so the leading expression dominates
# approximate places of the six on Russell's circumplex of affect: [valence, arousal], each -1..1
circumplex:
  happy: [0.8, 0.4]
  sad: [-0.7, -0.4]
  surprised: [0.3, 0.8]
  scared: [-0.6, 0.8]
  angry: [-0.6, 0.7]
  disgusted: [-0.7, 0.2]
