"""Thin rclpy adapters around the neck_controller core modules."""
