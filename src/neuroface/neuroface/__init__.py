"""The ground of the house: helpers every neuroface package imports (paths, assets, ROS message conversion,
stamps, node start and stop, the node registry, quiet start-up); it imports none of them."""
