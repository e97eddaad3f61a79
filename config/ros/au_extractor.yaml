# au_extractor (face_perception): camera/image_raw -> face/action_units (JointState), face/head_pose,
# and REP-155 /humans/faces/tracked, /humans/faces/<id>/roi, facs, expression for every face in view.
au_extractor:
  ros__parameters:
    face_selection: largest         # largest | central | first | id (the face chosen is followed while in view)
    face_id: ''                     # with face_selection id: the tracked face to follow, e.g. f0002
    max_faces: 4                    # faces read per frame (MediaPipe num_faces); each costs ~10 ms
    face_retention_frames: 4        # frames a face may go undetected and keep its id
    rep155: true                    # /humans/faces/... (REP-155) when hri_msgs is importable
    normalize: false                # online per-AU normalization (thesis 5.2.2)
    normalize_warmup_frames: 30
    neutral_image: ''               # a neutral photo of the subject for the chin (AU17); '' = the stream's own
    image_queue_depth: 2            # camera frames held while one is read (best effort, keep last): the newest
                                    # two. Deeper (the sensor-data QoS keeps 5), a busy extractor reads old frames
                                    # late; 1 drops a frame at any hiccup (tests/launch: one AU vector per frame)
