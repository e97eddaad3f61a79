"""FACS Action Units to facial muscle activations: training data, network, evaluation."""
