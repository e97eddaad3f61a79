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
  # planned head motion toward a new target: minimum-jerk, duration = base + per_rad * angle
  move_duration_base_s: 0.10
  move_duration_per_rad_s: 0.22
  # slow correction of the residual head orientation error once a move has ended (1/s); it
  # offsets the orientation the network is asked for, so steady state does not rest on the net alone
  integral_gain: 3.0
  integral_limit_deg: 6.0
  network: voluntary_mlp.npz   # in neck_controller/data/ unless an absolute path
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
