"""The whole simulated head: neck multibody with Hill muscles (4 kHz, reflex controller in the loop),
face tissue driven by muscle activations, and the renderer posed by the neck. ROS-free; the
simulator node steps the neck in its physics thread and the face in its face thread."""
import numpy as np

from neck_controller.head_target import face_rotation_from_neck


class HeadSimulation:
    """advance(seconds, reflex_update) steps physics; face_step() moves the skin; render() draws it.

    The renderer's GL context belongs to the thread that builds it: call `build_renderer` from the
    thread that will call `render`. With `build=False` the neck and the face are built later, by
    `build_neck` and `build_face` (or `build_renderer`), so that two threads can build them at once: the
    simulator node builds the face and its renderer on its face thread while the neck is built beside it."""

    def __init__(self, face_iterations=None, build=True, face_model='full'):
        from face_sim.muscles import ACTUATOR_NAMES, neutral_activation
        if face_model not in ('full', 'reduced'):
            raise ValueError(f"face_model must be 'full' (the tissue solve) or 'reduced' (face_sim.reduced_face), "
                             f'got {face_model!r}')
        self.face_model = face_model
        self.neck = self.face = self.renderer = None
        self.actuator_names = list(ACTUATOR_NAMES)
        self.face_activation = neutral_activation()
        self.face_iterations = face_iterations
        if build:
            self.build_neck()
            self.build_face()

    def build_neck(self):
        from neck_controller.simulation import NeckSimulation
        self.neck = NeckSimulation(voluntary=False)
        return self.neck

    def build_face(self):
        from face_sim.tissue import FaceModel
        self.face = FaceModel()
        if self.face_model == 'reduced':
            from face_sim.reduced_face import ReducedFace
            self.face = ReducedFace(self.face)
        return self.face

    def build_renderer(self, width=256, height=256):
        from face_sim.renderer import FaceRenderer
        if self.face is None:
            self.build_face()
        self.renderer = FaceRenderer(width, height, model=self.face)
        return self.renderer

    @property
    def time(self):
        return self.neck.time

    def advance(self, seconds, reflex_update):
        """Physics for `seconds` of simulation time; `reflex_update(time, period)` -> activations, every step."""
        self.neck.step(int(round(seconds / self.neck.dt)), reflex_update=reflex_update)
        if not np.all(np.isfinite(self.neck.data.qpos)):
            raise FloatingPointError(f'neck state became non-finite at t={self.neck.time:.4f} s')

    def set_face_activation(self, activation):
        activation = np.asarray(activation, dtype=np.float64)
        if activation.shape != (len(self.actuator_names),) or not np.all(np.isfinite(activation)):
            raise ValueError(f'face activation must be {len(self.actuator_names)} finite values')
        self.face_activation = np.clip(activation, 0.0, 1.0)

    def face_step(self, activation=None, frames=1):
        """Move the skin by `frames` frame slots' worth of solver iterations (a late frame that
        stands for skipped slots gets their iterations too, so the tissue relaxes at the same rate
        in simulation time however many frames are rendered)."""
        iterations = (self.face_iterations or self.face.frame_iterations) * frames
        return self.face.step(self.face_activation if activation is None else activation, iterations=iterations)

    def head_rotation(self):
        return face_rotation_from_neck(self.neck.head_matrix())

    def render(self, head_rotation=None, neck_angles=None):
        """The face on the simulated neck: the head turned by `head_rotation` (default the skull's now) and the
        neck's skin posed by `neck_angles` (24 joint angles; default the neck's now)."""
        if neck_angles is None:
            neck_angles = self.neck.data.qpos.copy()
        return self.renderer.render(head_rotation=self.head_rotation() if head_rotation is None else head_rotation,
                                    neck_angles=neck_angles)

    def joint_state(self):
        return self.neck.joint_state()

    def mesh_triangles(self, head_rotation=None):
        """(vertices in the head frame rotated by the neck, m; triangles) for a visualization marker, at
        the canonical mesh's resolution: subdivision keeps the original vertices' indices, so the
        canonical triangles index the simulated skin directly (4x fewer than the render's; a marker
        is one Python object per corner, and the full mesh's 10,740 corners stalled the face thread)."""
        rotation = self.head_rotation() if head_rotation is None else head_rotation
        vertices = (self.face.skin @ rotation.T) / 100.0  # cm -> m
        return vertices, self.face.surface.coarse_triangles
