"""Thin rclpy adapters around the face_perception core modules."""
