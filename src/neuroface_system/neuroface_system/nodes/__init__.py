"""Thin rclpy adapters around the neuroface_system core modules (the simulator composes face_sim and neck_controller)."""
from neuroface import node_start

node_start.exit_quietly_until_started('neuroface_system')   # before a node module's heavy imports (see node_start)
