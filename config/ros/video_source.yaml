# video_source (face_perception) reading a video file; launch/video.launch.py sets `source` from its
# `video` argument. fps 0 = the file's own rate.
video_source:
  ros__parameters:
    source: ''
    fps: 0.0
    loop: false
    frame_id: camera
    shutdown_on_end: false
