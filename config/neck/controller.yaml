# Two-level neuromuscular neck control (thesis 3.2; Lee & Terzopoulos 2006).
reflex:                        # stepped by the physics loop at every step (4 kHz)
  # a = clip(a_ff + kp (e - e_set) + kd (edot - edot_set), 0, 1); e = strain, edot = strain rate (1/s)
  kp: 60.0                     # activation per unit strain
  kd: 2.5                      # activation per unit strain rate (s)
  # between voluntary commands the strain set-point moves on along its commanded rate
  # (e_set + edot_set (t - t_cmd), for at most one voluntary period) instead of holding a staircase
  extrapolate_setpoint: true

voluntary:                     # stepped at 25 Hz of simulation time
  rate_hz: 25.0
  # set-point generator: state_network = the thesis's (posture, velocity, desired change) -> feedforward,
  # strain and strain-rate set-points network; posture_map = the first version (set-points from a posture
  # solved with rotation_share, feedforward from a network of the planned orientation alone)
  controller: posture_map
  # planned head motion toward a new target: minimum-jerk, duration = base + per_rad * angle
  move_duration_base_s: 0.10
  move_duration_per_rad_s: 0.22
  # a new target during a move: from_head replans from the measured head at rest; from_plan continues from
  # the plan's orientation, rate and acceleration (a quintic), so a stream of targets (a video) is one motion
  replan: from_plan
  # slow correction of the residual head orientation error once a move has ended (1/s); it
  # offsets the orientation the network is asked for, so steady state does not rest on the net alone
  integral_gain: 3.0
  integral_limit_deg: 6.0
  network: voluntary_mlp.npz   # posture_map's feedforward network, in neck_controller/data/ unless absolute
  state_network: voluntary_state_mlp.npz   # state_network's network, same place
  limits_deg: {yaw: 60.0, pitch: 40.0, roll: 30.0}   # targets are clipped to this box

training:                      # `neuroface neck-train`
  seed: 0
  samples: 3000
  range_deg: {yaw: 66.0, pitch: 44.0, roll: 33.0}   # a little beyond the limits
  tone: 0.05                   # baseline co-contraction the equilibrium solve pulls toward
  regularisation: 0.003
  hidden: [64, 64]
  epochs: 1500
  learning_rate: 0.003
  batch_size: 256
  state_network:               # `neuroface neck-train --controller state_network`
    seed: 0
    samples: 24000
    sampling:                  # the states the data set covers (see train.generate_state_samples)
      posture_noise_deg: 1.0   # per-joint scatter around the share map's posture (in closed loop the largest
      posture_noise_far_deg: 3.0   # joint's departure is ~0.8 deg median, 3 p95, 6 under a 100 N push) ...
      posture_noise_far_share: 0.2 # ... and this wider scatter in a fifth of the samples
      plan_rate_deg_s: 340.0   # largest planned head rate per axis (a 60 deg minimum-jerk move peaks ~330)
      lag_deg: 2.0             # desired change now: the plan's lag behind the head, 70 % of samples ...
      far_change_deg: 15.0     # ... and up to this far (a push) in the other 30 %
      push_rate_deg_s: 170.0   # head rate of the samples whose velocity is not the plan's
      velocity_noise_deg_s: 5.0
    strain_output: change      # the strain head learns set-point - current strains (change) or the set-point (absolute)
    hidden: [256, 256]
    epochs: 400
    learning_rate: 0.002
    batch_size: 512
