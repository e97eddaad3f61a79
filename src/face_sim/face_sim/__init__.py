"""Muscle-driven layered-skin face model, jaw and eyes, and its offscreen renderer."""
