"""simulator: face tissue + neck multibody + renderer in one process, the reflex controller composed in.

Two threads. The physics thread advances the neck by `chunk_s` of simulation time per tick at 4 kHz,
the composed reflex_controller node being updated every step, paced to the wall clock, and publishes
`/clock` and `/neck/joint_states` every tick. The face thread, on each new `face/muscle_activations`
(`render_on_activation`) and otherwise at `frame_rate_hz` of simulation time, moves the skin to the latest
activations (the full tissue solve or its fitted equilibrium, `face_model`), renders it posed by the neck and publishes
`face/image` (stamped with the source frame the activations came from) and, at `mesh_rate_hz`, the
skin as a TRIANGLE_LIST marker. At `skeleton_rate_hz` the physics thread also publishes `/neck/markers`,
a MarkerArray with C7..C1 and the skull posed by the joint state it has just published (same stamp,
frame `frame_id`; the geometry is neck_controller.skeleton). Both markers are built only while something
subscribes to them. The face solve's numba kernels release the GIL (its sparse solve does not), so the two
threads use more than one core; when the face thread falls behind, it skips frame slots (its next frame gets
the solver iterations of up to `catch_up_slots` of them) and the physics stays in real time.
"""
import threading
import time

import numpy as np
import rclpy
from geometry_msgs.msg import Point
from neuroface_msgs.msg import MuscleActivations
from rclpy.node import Node
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Image, JointState
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from neuroface_system.head_simulation import HeadSimulation
from neuroface import ros_lifecycle, stamps
from neuroface.ros_messages import named_vector, rgb_to_image, vector_values


class Simulator(Node):

    def __init__(self):
        super().__init__('simulator')
        # defaults: config/ros/simulator.yaml (face solve + render rate and physics chunk in simulation time,
        # wall-clock pacing, render size, RViz marker rates, marker frame, stop time, subscribers to wait for)
        ros_lifecycle.declare_defaults(self, 'frame_rate_hz', 'chunk_s', 'real_time_factor', 'render_size',
                                       'mesh_rate_hz', 'skeleton_rate_hz', 'frame_id', 'max_sim_time',
                                       'wait_for_subscribers', 'catch_up_slots', 'face_model', 'render_on_activation')
        self.frame_rate = self._positive('frame_rate_hz')
        self.chunk = self._positive('chunk_s')
        self.real_time_factor = self.get_parameter('real_time_factor').value
        if self.real_time_factor < 0:
            raise ValueError(f'parameter real_time_factor must be >= 0, got {self.real_time_factor}')
        size = int(self.get_parameter('render_size').value)
        if not 16 <= size <= 2048:
            raise ValueError(f'parameter render_size must be in [16, 2048], got {size}')
        self.mesh_rate = self.get_parameter('mesh_rate_hz').value
        self.skeleton_rate = float(self.get_parameter('skeleton_rate_hz').value)
        if not np.isfinite(self.skeleton_rate) or self.skeleton_rate < 0:
            raise ValueError(f'parameter skeleton_rate_hz must be >= 0, got {self.skeleton_rate}')
        self.frame_id = self.get_parameter('frame_id').value
        self.max_sim_time = self.get_parameter('max_sim_time').value
        self.wait_for_subscribers = int(self.get_parameter('wait_for_subscribers').value)
        self.catch_up_slots = int(self.get_parameter('catch_up_slots').value)
        self.render_on_activation = bool(self.get_parameter('render_on_activation').value)
        self.activations_received = 0
        self.activation_time = -np.inf   # simulation time of the latest activation
        self.frames_on_activation = 0   # of frames_rendered, those made on a new activation before their slot
        if self.catch_up_slots < 1:
            raise ValueError(f'parameter catch_up_slots must be >= 1, got {self.catch_up_slots}')
        if self.wait_for_subscribers < 0:
            raise ValueError(f'parameter wait_for_subscribers must be >= 0, got {self.wait_for_subscribers}')

        # The GL context belongs to the thread that creates it: the face thread builds the face model and its
        # renderer (while this thread builds the neck: the GL driver's and MuJoCo's compiles overlap), then
        # both threads wait for `start()`.
        self.sim = HeadSimulation(build=False, face_model=self.get_parameter('face_model').value)
        self._go = threading.Event()
        self._renderer_built = threading.Event()
        self._build_error = None
        self.face_thread = threading.Thread(target=self._face_main, args=(size,), name='face', daemon=True)
        self.face_thread.start()
        self.sim.build_neck()
        from neck_controller.skeleton import NeckSkeleton
        self.skeleton = NeckSkeleton()
        from neck_controller.nodes.reflex_controller import ReflexControllerNode
        self.reflex = ReflexControllerNode(controller=self.sim.neck.reflex)  # composed: same process, same loop
        # guards the activation, the source stamp and the physics snapshot; notified every physics tick
        self.tick = threading.Condition()
        self.source_stamp = None
        self.sim_time = 0.0
        self.next_frame = 0.0                   # simulation time of the face thread's next frame slot
        self.head_rotation = self.sim.head_rotation()
        self.frames_rendered = 0
        self.frames_skipped = 0
        self.bad_activations = 0
        self.running = True
        self.finished = False

        self.clock_publisher = self.create_publisher(Clock, '/clock', 10)
        self.joint_publisher = self.create_publisher(JointState, '/neck/joint_states', 10)
        self.image_publisher = self.create_publisher(Image, 'face/image', 10)
        self.marker_publisher = self.create_publisher(Marker, 'face/mesh', 1)
        self.skeleton_publisher = self.create_publisher(MarkerArray, '/neck/markers', 10)
        self.create_subscription(MuscleActivations, 'face/muscle_activations', self.activation_callback, 10)

        self.physics_thread = threading.Thread(target=self._run, args=(self.physics_loop,), name='physics',
                                               daemon=True)
        self._renderer_built.wait()
        if self._build_error is not None:
            raise self._build_error
        self.physics_thread.start()

    def _face_main(self, size):
        try:
            self.sim.build_renderer(size, size)
            # one render before the clock starts: the first one compiles the GL driver's shaders (with the full
            # head, a second or more on a loaded machine), which would otherwise fall in the first frame slots
            self.sim.renderer.render(jaw_pose=(np.eye(3), np.zeros(3)))
        except Exception as error:  # handed to the constructor, which raises it
            self._build_error = error
            self._renderer_built.set()
            return
        self._renderer_built.set()
        self._run(self.face_loop)

    def _run(self, loop):
        self._go.wait()
        try:
            if self.running:
                loop()
        except Exception:
            if rclpy.ok() and self.running:
                raise
            # shutting down: the context went away under a publish; nothing to report

    def start(self):
        self._go.set()

    def stop(self):
        self.running = False
        self._go.set()
        with self.tick:
            self.tick.notify_all()
        self.physics_thread.join(timeout=5.0)
        self.face_thread.join(timeout=5.0)

    def _positive(self, name):
        value = float(self.get_parameter(name).value)
        if not np.isfinite(value) or value <= 0:
            raise ValueError(f'parameter {name} must be > 0, got {value}')
        return value

    def activation_callback(self, msg):
        try:
            values = vector_values(msg, self.sim.actuator_names, 'activation')
            with self.tick:
                self.sim.set_face_activation(values)
                self.source_stamp = msg.header.stamp
                self.activations_received += 1
                self.activation_time = self.sim_time
                self.tick.notify_all()   # render_on_activation: the face thread need not wait for the slot
        except (KeyError, ValueError) as error:
            self.bad_activations += 1
            self.get_logger().warn(f'face/muscle_activations rejected: {error}', throttle_duration_sec=2.0)

    def physics_loop(self):
        # simulation time starts once face/image has its listeners: frames made before DDS has matched them
        # would be lost (a lockstep run makes 20 of them in the second that discovery can take)
        while self.running and self.image_publisher.get_subscription_count() < self.wait_for_subscribers:
            time.sleep(0.02)
        start_wall = time.monotonic()
        next_skeleton = 0.0
        while self.running and rclpy.ok():
            sim_time = self.sim.time
            if self.max_sim_time and sim_time >= self.max_sim_time:
                self.finished = True
                return
            if self.real_time_factor > 0:
                ahead = sim_time / self.real_time_factor - (time.monotonic() - start_wall)
                if ahead > 0:
                    time.sleep(ahead)
            else:  # as fast as possible, but no frame slot passes unrendered
                with self.tick:
                    self.tick.wait_for(lambda: sim_time < self.next_frame + 1e-9 or not self.running)
            self.sim.advance(self.chunk, self.reflex.update)
            stamp = stamps.from_seconds(self.sim.time)
            self.clock_publisher.publish(Clock(clock=stamp))
            names, position, velocity = self.sim.joint_state()
            self.joint_publisher.publish(named_vector(names, position, stamp, velocity))
            if self.skeleton_rate > 0 and self.sim.time + 1e-9 >= next_skeleton:
                next_skeleton = self.sim.time + 1.0 / self.skeleton_rate
                if self.skeleton_publisher.get_subscription_count() > 0:   # built only for a listener (RViz)
                    self.skeleton_publisher.publish(self.skeleton_markers(stamp, names, position))
            with self.tick:
                self.sim_time = self.sim.time
                self.head_rotation = self.sim.head_rotation()
                self.tick.notify_all()

    def face_loop(self):
        period = 1.0 / self.frame_rate
        next_mesh = 0.0
        shown = 0   # activations_received when the last frame was made
        while self.running and rclpy.ok() and not self.finished:
            with self.tick:
                fresh = lambda: self.render_on_activation and self.activations_received != shown
                self.tick.wait_for(lambda: self.sim_time + 1e-9 >= self.next_frame or fresh() or not self.running,
                                   timeout=0.5)
                sim_time = self.sim_time
                due = sim_time + 1e-9 >= self.next_frame
                if due:
                    # slots that passed while the last frame was made (1e-9: sim time is a sum of steps)
                    behind = max(0, int((sim_time + 1e-9 - self.next_frame) // period))
                    self.frames_skipped += behind
                    self.next_frame += (behind + 1) * period
                new = fresh()
                if new and not due:
                    # a new activation before its slot: shown now, and the next slot a period from now
                    behind = 0
                    self.next_frame = sim_time + period
                    self.frames_on_activation += 1
                # while activations stream in, their own frames show the face (and the head); the slots fill
                # in only where the stream pauses for two of them
                streaming = self.render_on_activation and sim_time - self.activation_time < 2 * period
                if not (new or (due and not streaming)):
                    continue
                shown = self.activations_received
                activation = self.sim.face_activation
                source_stamp = self.source_stamp
                head_rotation = self.head_rotation
                self.tick.notify_all()
            stamp = stamps.from_seconds(sim_time)
            self.sim.face_step(activation, frames=min(1 + behind, self.catch_up_slots))
            image = self.sim.render(head_rotation)
            self.image_publisher.publish(rgb_to_image(image, source_stamp or stamp, self.frame_id))
            self.frames_rendered += 1
            if self.mesh_rate > 0 and sim_time + 1e-9 >= next_mesh:
                next_mesh = sim_time + 1.0 / self.mesh_rate
                # 10k triangle points take ~13 ms of the face thread (GIL held) to build: only for a listener
                if self.marker_publisher.get_subscription_count() > 0:
                    self.marker_publisher.publish(self.mesh_marker(stamp, head_rotation))

    def skeleton_markers(self, stamp, names, position):
        """C7..C1 (cylinders) and the skull (an ellipsoid), one marker each (ns 'neck', id in base-up order)."""
        array = MarkerArray()
        for k, (shape, centre, quat, size) in enumerate(self.skeleton.shapes_in_head_frame(names, position)):
            marker = Marker()
            marker.header.stamp = stamp
            marker.header.frame_id = self.frame_id
            marker.ns, marker.id = 'neck', k
            marker.type = Marker.SPHERE if shape.kind == 'ellipsoid' else Marker.CYLINDER
            marker.action = Marker.ADD
            marker.pose.position.x, marker.pose.position.y, marker.pose.position.z = centre.tolist()
            o = marker.pose.orientation
            o.w, o.x, o.y, o.z = quat.tolist()
            marker.scale.x, marker.scale.y, marker.scale.z = size.tolist()
            marker.color = (ColorRGBA(r=0.85, g=0.8, b=0.7, a=0.35) if shape.kind == 'ellipsoid'
                            else ColorRGBA(r=0.95, g=0.93, b=0.85, a=1.0))
            marker.text = shape.name
            array.markers.append(marker)
        return array

    def mesh_marker(self, stamp, head_rotation):
        vertices, triangles = self.sim.mesh_triangles(head_rotation)
        marker = Marker()
        marker.header.stamp = stamp
        marker.header.frame_id = self.frame_id
        marker.ns, marker.id = 'face', 0
        marker.type, marker.action = Marker.TRIANGLE_LIST, Marker.ADD
        marker.pose.orientation.w = 1.0
        marker.scale.x = marker.scale.y = marker.scale.z = 1.0
        marker.color = ColorRGBA(r=0.93, g=0.75, b=0.65, a=1.0)
        points = []
        for x, y, z in vertices[np.asarray(triangles).reshape(-1)].tolist():
            point = Point()  # attribute assignment: ~2.5x faster than keyword construction for 10k points
            point.x, point.y, point.z = x, y, z
            points.append(point)
        marker.points = points
        return marker


def main(args=None):
    stop = ros_lifecycle.init(args)
    node = ros_lifecycle.build('simulator', Simulator, (ValueError, FileNotFoundError))
    executor = ros_lifecycle.executor(node, node.reflex)   # callbacks only copy messages in; physics and face
                                                            # have their own threads
    node.start()
    try:
        ros_lifecycle.spin(executor, stop, finished=lambda: node.finished)
    finally:
        node.stop()
        node.get_logger().info(f'{node.frames_rendered} face frames rendered ({node.frames_on_activation} on a new '
                               f'activation before their slot), {node.frames_skipped} frame slots skipped '
                               f'(face thread behind); simulated {node.sim.time:.2f} s')
        executor.shutdown()
        ros_lifecycle.close(node.reflex, node)
    ros_lifecycle.exit_now(0)   # skip the 1.4-2 s interpreter teardown (see ros_lifecycle.exit_now)


if __name__ == '__main__':
    main()
