# bag_replay (face_perception) for launch/bag.launch.py; `bag` comes from the launch argument.
bag_replay:
  ros__parameters:
    bag: ''
    rate: 1.0                 # playback speed factor
    loop: false
    reliability: ''           # '' = as offered in the bag | reliable | best_effort
    publish_clock: false      # the simulator owns /clock in the full graph
    clock_frequency: 40.0
    wait_for_subscribers: 1   # start once au_extractor listens, so no frame is lost to discovery
    start_delay: 0.5
    shutdown_on_end: false
