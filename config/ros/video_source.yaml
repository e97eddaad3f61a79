# video_source (face_perception): its defaults (the node declares them from here) and the parameters of
# launch/video.launch.py, which sets `source` from its `video` argument (`neuroface graph` from --source).
# fps 0 = the input's own rate.
video_source:
  ros__parameters:
    source: '0'               # camera index, camera:N, video file, image folder or image
    fps: 0.0
    loop: false
    frame_id: camera
    shutdown_on_end: false
