"""The top of the house: the whole head composed (face tissue + neck multibody + renderer, the simulator
node with the reflex controller in its loop) and the `neuroface` command line."""
