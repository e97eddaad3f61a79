# FACS -> muscle network (thesis ch. 4): 17 AUs -> 4 x 100 ReLU -> 52 muscles + jaw rotation, slide,
# twist + auxiliary (the sample's expression intensity s). MSE, Adam, CPU.
hidden_layers: [100, 100, 100, 100]
learning_rate: 0.01
batch_size: 32
epochs: 100
validation_share: 0.1
seed: 0
