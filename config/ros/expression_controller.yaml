# expression_controller (face_controller): face/action_units -> face/muscle_activations (52 muscles + jaw).
expression_controller:
  ros__parameters:
    use_sim_time: false          # overridden by the launch argument of the same name
    weights: ''                  # '' = the shipped network (face_controller/data/expression_network.npz)
    normalize: true              # online per-AU normalization (running range, thesis 5.2.2)
    normalize_warmup_frames: 30  # frames scaled by the training range while the running range is gathered
    hold_time: 0.5               # s a frame without a face keeps the last activations
    relax_time: 0.5              # s then taken to blend to neutral
