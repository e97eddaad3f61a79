# What our own face must show to a reader of people (the people mapping), checked when the mapping is
# fitted (face_perception.calibrate) and by tests/test_face_sim.py: each AU rises by more than `min_rise`
# (0-5 scale, over the face's neutral render) when its own muscles (config/face/muscles.yaml au_muscles)
# contract fully, and more than at a quarter; each preset raises its FACS signature AUs.
# A form of the mapping that fails this on our renders is not chosen, however well it reads people.
min_rise: 0.1
fit_margin: 0.05          # the fit asks min_rise + fit_margin, so the tests' reading has room
signatures:
  joy: [AU06, AU12]
  surprise: [AU01, AU02, AU05, AU26]
  anger: [AU04, AU07, AU23]
  sadness: [AU01, AU04, AU15]
  disgust: [AU09, AU10, AU15]
  fear: [AU01, AU02, AU04, AU05, AU20, AU26]
