"""Frame sources, AU and head-pose extraction from faces (MediaPipe FaceLandmarker)."""
