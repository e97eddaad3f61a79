# voluntary_controller (neck_controller): /head/target (QuaternionStamped, neck frame) or the observed
# face/head_pose (camera frame) + /neck/joint_states -> /neck/muscle_commands at 25 Hz of simulation time.
voluntary_controller:
  ros__parameters:
    use_sim_time: false   # overridden by the launch argument of the same name
    # rate_hz: defaults to config/neck/controller.yaml's (voluntary: rate_hz, 25 Hz), which the offline
    # simulation reads too; set it here to override it for the node
