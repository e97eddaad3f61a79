"""Thin rclpy adapters around the face_sim core modules."""
from neuroface import node_start

node_start.exit_quietly_until_started('face_sim')   # before a node module's heavy imports (see node_start)
