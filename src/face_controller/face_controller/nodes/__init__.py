"""Thin rclpy adapters around the face_controller core modules."""
from neuroface import node_start

node_start.exit_quietly_until_started('face_controller')   # before a node module's heavy imports (see node_start)
