"""Thin rclpy adapters around the face_sim core modules."""
