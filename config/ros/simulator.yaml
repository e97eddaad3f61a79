# simulator (face_sim): face tissue + neck multibody + renderer, reflex controller composed in,
# publishes /clock. Placeholder until the node exists; its owner adds the parameters here.
simulator:
  ros__parameters:
    use_sim_time: false   # overridden by the launch argument of the same name
