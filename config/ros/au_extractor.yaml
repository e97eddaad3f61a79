# au_extractor (face_perception): camera/image_raw -> face/action_units (JointState), face/head_pose.
au_extractor:
  ros__parameters:
    face_selection: largest         # largest | central | first
    normalize: false                # online per-AU normalization (thesis 5.2.2)
    normalize_warmup_frames: 30
    neutral_image: ''               # a neutral photo of the subject for the chin (AU17); '' = the stream's own
