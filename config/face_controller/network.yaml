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
