# openface_replay (face_perception): an OpenFace CSV replayed on face/action_units and face/head_pose at
# its timestamps, in place of a camera and au_extractor; `csv` comes from `neuroface graph --source openface:FILE`.
openface_replay:
  ros__parameters:
    csv: ''
    rate: 1.0                 # playback speed factor
    fps: 0.0                  # 0 = the CSV's timestamps; > 0 = this rate (CSVs of stills, whose timestamps are all 0)
    loop: false
    frame_id: camera          # header.frame_id of both topics (the pose is in the camera frame)
    wait_for_subscribers: 1   # start once expression_controller and voluntary_controller listen
    start_delay: 0.5
    shutdown_on_end: false
