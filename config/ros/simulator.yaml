# simulator (neuroface_system): face tissue + neck multibody + renderer, reflex_controller composed into its
# 4 kHz physics loop; publishes /clock, /neck/joint_states, /neck/markers, face/image, face/mesh.
simulator:
  ros__parameters:
    use_sim_time: false      # the simulator owns /clock; it never follows it
    frame_rate_hz: 25.0      # face solve + render rate, simulation time (the least: see render_on_activation)
    render_on_activation: true  # also render as soon as new muscle activations arrive, not at the next slot:
                             # each camera frame reaches the face, a slot's wait (up to 1/frame_rate_hz) off the latency
    face_model: reduced      # reduced: the tissue's equilibrium as fitted to it (face_sim.reduced_face, .13 ms a
                             # frame, no tissue dynamics); full: the tissue solve, 4 iterations a frame (14 ms)
    chunk_s: 0.01            # physics per loop tick = /neck/joint_states period (s)
    real_time_factor: 1.0    # pace simulation to the wall clock; 0 = as fast as possible
    render_size: 256         # px, square
    mesh_rate_hz: 2.0        # face/mesh marker rate (built only while something subscribes); 0 = off
    skeleton_rate_hz: 10.0   # /neck/markers (C7..C1 + skull), simulation time (only while subscribed); 0 = off
    frame_id: head
    max_sim_time: 0.0        # stop after this much simulation time (s); 0 = never
    wait_for_subscribers: 0  # start simulation time once face/image has this many subscribers; 0 = at once
    catch_up_slots: 1        # a frame made late (the face thread behind the clock) gets the solver iterations of up
                             # to this many frame slots, so that the skin relaxes at its rate in simulation time.
                             # 1: one slot's. With 3 a face thread that fell behind spent its time catching up and
                             # rendered less (benchmarks/graph.py, 2 cores: 7.8 faces/s with 3, 13.9 with 1)
reflex_controller:
  ros__parameters:
    # kp, kd: the reflex gains default to config/neck/controller.yaml's (reflex: kp, kd), which the offline
    # simulation reads too; set them here to override them for the node
    diagnostics_rate_hz: 1.0 # /neck/reflex/diagnostics rate (simulation time)
