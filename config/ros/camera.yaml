# video_source (face_perception) reading a webcam (launch/camera.launch.py): camera index or camera:N.
video_source:
  ros__parameters:
    source: '0'
    fps: 0.0          # 0: the camera's own rate
    loop: false
    frame_id: camera
    shutdown_on_end: false
