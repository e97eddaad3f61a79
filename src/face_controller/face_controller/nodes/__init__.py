"""Thin rclpy adapters around the face_controller core modules."""
