# voluntary_controller (neck_controller): 25 Hz head-pose -> strain set-points for the reflex level.
# Placeholder until the node exists; the controller's numbers live in config/neck/controller.yaml.
voluntary_controller:
  ros__parameters:
    use_sim_time: false   # overridden by the launch argument of the same name
