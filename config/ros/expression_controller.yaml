# expression_controller (face_controller): face/action_units -> facial muscle activations.
# Placeholder until the node exists: it gets use_sim_time from the launch file; its own parameters
# are added here by the node's owner (rclpy ignores entries a node does not declare; rclpy rejects an empty ros__parameters).
expression_controller:
  ros__parameters:
    use_sim_time: false   # overridden by the launch argument of the same name
