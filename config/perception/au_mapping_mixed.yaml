# The training labels' reader (generation.yaml label_mapping: mixed): each AU read with the weights of one
# of the two fitted mappings. 'renders' where the people mapping does not read our renders as OpenFace does
# (800 held-out renders, per-AU r people / renders): AU17 .03 / .32, AU20 .38 / .90, AU23 -.10 / .70,
# AU25 .07 / .63, AU26 .06 / .68, AU45 .03 / .82.
aus_from:
  AU01: people
  AU02: people
  AU04: people
  AU05: people
  AU06: people
  AU07: people
  AU09: people
  AU10: people
  AU12: people
  AU14: people
  AU15: people
  AU17: renders
  AU20: renders
  AU23: renders
  AU25: renders
  AU26: renders
  AU45: renders
