# FACS -> muscle network (thesis ch. 4): 17 AUs -> 4 x 100 ReLU -> 52 muscles + jaw rotation, slide,
# twist + auxiliary (the sample's expression intensity s). MSE, Adam, CPU.
hidden_layers: [100, 100, 100, 100]
learning_rate: 0.01
batch_size: 32
epochs: 100
validation_share: 0.1
seed: 1
# AU reproduction: a forward model (activations -> the AUs read from the render) is fitted first;
# the network's loss adds reproduction_weight x MSE(forward(network(AUs)), AUs), so that among the
# muscle mixes that make an expression it prefers the ones whose render reads back as the input.
reproduction_weight: 10.0
forward_hidden_layers: [100, 100]
# What a network input of 0 stands for: 'min', the data set's lowest reading of each AU (the thesis), or
# 'neutral', the median reading of its near-neutral samples (0 = the face at rest, as a source's per-video
# minimum is its person at rest). Measured on WolfgangLanger (docs/face.md, session 17): 'neutral' helped on
# the lip_slide face (OpenFace median .49/.39/.43 -> .60/.43/.50 over seeds 1-3) and not on this face (.40 -> .27).
au_low: min
# Networks trained with seeds seed, seed + 1, ... whose mean output is shipped (`neuroface train --members`).
# Shipped: 3 members (session 18), `neuroface train out/dataset_s14 out/ds_zyg10` (session 14's and
# session 17's faces' data sets together). WolfgangLanger by OpenFace on both halves, median / mean per-AU r:
# seeds 1-3 .494 / .455 (shipped), 4-6 .428 / .435; session 14's data set alone .539 / .437 and .386 / .424
# (docs/face.md, session 18).
ensemble_members: 3
