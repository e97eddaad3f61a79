# The node graph, written once: launch/*.launch.py and `neuroface graph` start what is listed here.
# Each node: the ament package and executable that run it (node name = executable name), its parameter
# file in config/ros/ (the one place its defaults live), and the class `neuroface graph --one-process`
# composes. Read by neuroface.node_registry.

# One source feeds the graph, picked by the kind of input. `first_frame_after`: `neuroface graph` starts the
# source's process with the others (its imports overlap theirs) but holds its first frame until these nodes
# are built: frames sent earlier are lost to the face and load the 2 cores the graph is starting on.
sources:
  video:
    package: face_perception
    executable: video_source
    parameters: video_source.yaml
    class: face_perception.nodes.video_source:VideoSource
    first_frame_after: [au_extractor, expression_controller, simulator]
  camera:
    package: face_perception
    executable: video_source
    parameters: camera.yaml
    class: face_perception.nodes.video_source:VideoSource
    first_frame_after: [au_extractor, expression_controller, simulator]
  bag:
    package: face_perception
    executable: bag_replay
    parameters: bag_replay.yaml
    class: face_perception.nodes.bag_replay:BagReplay
    first_frame_after: [au_extractor, expression_controller, simulator]
  openface:           # an OpenFace CSV: publishes the AUs and head pose itself, in place of au_extractor
    package: face_perception
    executable: openface_replay
    parameters: openface_replay.yaml
    class: face_perception.nodes.openface_replay:OpenFaceReplayNode
    replaces: [au_extractor]
    first_frame_after: [expression_controller, simulator]

# The processing graph, in start order.
nodes:
  - package: face_perception
    executable: au_extractor
    parameters: au_extractor.yaml
    class: face_perception.nodes.au_extractor:AUExtractorNode
  - package: face_controller
    executable: expression_controller
    parameters: expression_controller.yaml
    class: face_controller.nodes.expression_controller:ExpressionControllerNode
  - package: neck_controller
    executable: voluntary_controller
    parameters: voluntary_controller.yaml
    class: neck_controller.nodes.voluntary_controller:VoluntaryControllerNode
    # `neuroface graph` starts it once the simulator is built: on 2 cores its start-up (neck model, numba)
    # would slow the nodes the first face waits for; the reflex holds the neck meanwhile. Launch files start
    # every node at once.
    starts_after: [simulator]
  - package: neuroface_system   # the whole head: face_sim and neck_controller composed
    executable: simulator
    parameters: simulator.yaml          # also holds reflex_controller's parameters
    class: neuroface_system.nodes.simulator:Simulator
    composes: [reflex_controller]       # stepped by the simulator's 4 kHz physics loop, in its process
