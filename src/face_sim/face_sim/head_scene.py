"""The head, neck, shoulders and wall in the renderer's pyrender scene, posed and shaded each frame.

The cranium shell shares the face's outer boundary vertices: its first ring is drawn at exactly the face's
current boundary positions and both sides of the seam get one normal, computed over the face's and the
shell's triangles together, so the join has neither a gap nor a shading edge.  Shell rings near the face
follow the boundary's motion (the jaw, the brows); the neck is skinned to the neck model's bodies; the
shirt and the wall stay put.
"""
import numpy as np
import scipy.sparse as sp

from .head_geometry import (build_backdrop, build_ear, build_neck, build_shell, build_torso, cranium_radius, smoothstep,
                            uv_sphere)
from .neck_pose import NeckKinematics


def load_head_config():
    from neuroface.paths import load_config
    return load_config('face/head.yaml')


def _incidence(triangles, n_vertices):
    rows = triangles.T.ravel()
    return sp.csr_matrix((np.ones(len(rows)), (rows, np.tile(np.arange(len(triangles)), 3))),
                         shape=(n_vertices, len(triangles)))


def _cross(vertices, triangles):
    return np.cross(vertices[triangles[:, 1]] - vertices[triangles[:, 0]], vertices[triangles[:, 2]] - vertices[triangles[:, 0]])


def _normalize(v):
    return v / np.maximum(np.linalg.norm(v, axis=1, keepdims=True), 1e-12)


def _seam_albedo(texture_image, uv):
    """The face texture's colour (0..1) at the seam's UVs, averaged over a few texels."""
    import cv2
    size = texture_image.shape[0]
    blurred = cv2.GaussianBlur(texture_image.astype(np.float32), (0, 0), 2.0)
    px = np.clip(np.round(uv * (size - 1)).astype(int), 0, size - 1)
    return blurred[px[:, 1], px[:, 0]] / 255.0


class _Dynamic:
    """A pyrender primitive (positions + vertex colours) whose buffer is rewritten every frame."""

    def __init__(self, vertices, triangles, double_sided=False):
        import pyrender
        material = pyrender.MetallicRoughnessMaterial(baseColorFactor=[1.0, 1.0, 1.0, 1.0], metallicFactor=0.0,
                                                      roughnessFactor=1.0, doubleSided=double_sided)
        self.buffer = np.zeros((len(vertices), 7), np.float32)
        self.buffer[:, 0:3] = vertices
        self.buffer[:, 3:7] = 1.0
        self.primitive = pyrender.Primitive(positions=self.buffer[:, 0:3].copy(), color_0=self.buffer[:, 3:7].copy(),
                                            indices=np.asarray(triangles, np.uint32), material=material)
        self.mesh = pyrender.Mesh([self.primitive])

    def upload(self, vertices=None, colours=None):
        from OpenGL import GL
        if vertices is not None:
            self.buffer[:, 0:3] = vertices
        if colours is not None:
            self.buffer[:, 3:6] = colours
        primitive = self.primitive
        if primitive._in_context():
            GL.glBindBuffer(GL.GL_ARRAY_BUFFER, primitive._buffers[0])
            GL.glBufferSubData(GL.GL_ARRAY_BUFFER, 0, self.buffer.nbytes, self.buffer)
            GL.glBindBuffer(GL.GL_ARRAY_BUFFER, 0)
        else:
            primitive.positions = self.buffer[:, 0:3].copy()
            primitive.color_0 = self.buffer[:, 3:7].copy()


class HeadScene:
    """Adds the head parts to `scene` (the shell and ears under `head_node`, the neck, shirt and wall in
    the world) and, per frame, `update` poses and shades them; `face_normals` gives the face's normals
    with the seam's shared ones."""

    def __init__(self, scene, head_node, model, render_cfg, texture_image, light_fn, config=None):
        import pyrender
        cfg = config or load_head_config()
        self.config = cfg
        self.light = light_fn                              # (world normals, key visibility, ambient scale) -> rgb
        self.kinematics = NeckKinematics()
        self.joint_rest = self.kinematics.skull_joint_cm
        surface = model.surface
        rest = model.rest_skin
        self.n_face = len(rest)
        skin = np.asarray(render_cfg['texture']['skin'], float) / 255.0
        loop_start = 10                                    # forehead top, on the face oval
        from .head_geometry import outer_boundary_loop
        loop = outer_boundary_loop(surface.triangles, loop_start)
        self._loop_albedo = _seam_albedo(texture_image, surface.uv[loop])
        shell = build_shell(rest, surface.triangles, surface.normals, loop_start, self._loop_albedo, skin,
                            cfg['shell'], cfg['hair'], loop=loop)
        self.shell = shell
        self.loop = shell.loop
        n_loop, n_shell = len(self.loop), len(shell.vertices)
        # face + shell normals over both meshes' triangles (union indexing: face, then shell's own)
        self._union_incidence = _incidence(np.vstack([surface.triangles, shell.triangles]), self.n_face + n_shell)
        self._shell_triangles = shell.triangles
        # the shell primitive holds the loop (ring 0), the shell's own vertices and the two ears
        ears = [build_ear(cfg['ears'], side) for side in (1.0, -1.0)]
        remap = np.full(self.n_face + n_shell, -1)
        remap[self.loop] = np.arange(n_loop)
        remap[self.n_face:] = n_loop + np.arange(n_shell)
        triangles = [remap[shell.triangles]]
        offset = n_loop + n_shell
        ear_vertices, ear_normals, ear_albedo = [], [], []
        for ear in ears:
            triangles.append(ear.triangles + offset)
            offset += len(ear.vertices)
            ear_vertices.append(ear.vertices)
            ear_normals.append(_normalize(_incidence(ear.triangles, len(ear.vertices)) @ _cross(ear.vertices, ear.triangles)))
            ear_albedo.append(ear.albedo)
        # the head's interior: a dark copy of the cranium shape, shrunk to lie behind the face's skull layer,
        # so that what is seen through the eye and mouth openings (canthi, mouth corners) is the inside of
        # the head, not the wall behind it
        inside = cfg['interior']
        _, unit, faces = uv_sphere(1.0, 10, 16)
        centre = np.asarray(cfg['shell']['centre'], float)
        pts = centre + unit * (float(inside['scale']) * cranium_radius(unit, cfg['shell']))[:, None]
        triangles.append(faces + offset)
        offset += len(pts)
        ear_vertices.append(pts)
        ear_normals.append(unit)
        ear_albedo.append(np.tile(np.asarray(inside['colour'], float) / 255.0, (len(pts), 1)))
        self._ear_vertices = np.vstack(ear_vertices)
        self._ear_normals = np.vstack(ear_normals)
        self._ear_albedo = np.vstack(ear_albedo)
        self._shell_rest = shell.vertices
        self._loop_rest = rest[self.loop].copy()
        self._seam_albedo = shell.albedo                    # rows: shell's own vertices
        # neck, skinned
        self.neck = build_neck(self.kinematics, cfg['neck'], skin, cfg['hair'], float(cfg['shell']['centre'][2]))
        self._neck_incidence = _incidence(self.neck.triangles, len(self.neck.vertices))
        triangles.append(self.neck.triangles + offset)
        # one primitive in the world frame for everything that moves (pyrender's cost is per primitive):
        # loop, shell, ears (posed with the head on the CPU), neck (skinned)
        self._slices = np.cumsum([0, n_loop, n_shell, len(self._ear_vertices), len(self.neck.vertices)])
        # (both sides drawn, like the face: a ray through a canthus or a mouth corner meets the inside of the shell)
        self._moving = _Dynamic(np.vstack([rest[self.loop], shell.vertices, self._ear_vertices, self.neck.vertices]),
                                np.concatenate(triangles), double_sided=True)
        scene.add_node(pyrender.Node(name='head_and_neck', mesh=self._moving.mesh))
        shadow = cfg['lighting']['neck_shadow']
        self._occluder = (np.asarray(shadow['centre'], float), np.asarray(shadow['semi_axes'], float),
                          float(shadow['softness_cm']), float(shadow['strength']))
        self._under_jaw = (float(cfg['lighting']['under_jaw_ambient']), float(cfg['lighting']['under_jaw_cm']))
        # shirt and wall: static, the shirt shaded once with the head at rest
        torso = build_torso(self.kinematics, cfg['torso'])
        normals = _normalize(_incidence(torso.triangles, len(torso.vertices)) @ _cross(torso.vertices, torso.triangles))
        visibility, ambient = self._head_occlusion(torso.vertices, np.eye(3), np.zeros(3))
        self.torso = torso
        cam = render_cfg['camera']
        wall = build_backdrop(cfg['backdrop'], float(cam['distance_cm']), float(cam['yfov_deg']), 1.0,
                              np.asarray(cam['target'], float))
        static = _Dynamic(np.vstack([torso.vertices, wall.vertices]),
                          np.vstack([torso.triangles, wall.triangles + len(torso.vertices)]))
        static.upload(colours=np.vstack([torso.albedo * self.light(normals, visibility, ambient), wall.albedo]))
        scene.add_node(pyrender.Node(name='torso_and_wall', mesh=static.mesh))
        self.backdrop_distance = float(cfg['backdrop']['distance_cm'])
        self._face_normals = None

    def head_pose(self, head_rotation, neck_angles=None):
        """(4x4 head-node matrix, body rotations, body positions): the head turned about the neck, with
        the skull joint carried by the vertebrae."""
        rotations, positions = self.kinematics.poses_for_head(head_rotation, neck_angles)
        pose = np.eye(4)
        pose[:3, :3] = head_rotation
        pose[:3, 3] = positions[-1] - head_rotation @ self.joint_rest
        return pose, rotations, positions

    def _head_occlusion(self, points, rotation, translation):
        """Per world point: visibility of the key light past the head (0..1) and the ambient left under it."""
        centre, axes, softness, strength = self._occluder
        key = self.light.key_direction
        q = ((points - (rotation @ centre + translation)) @ rotation) / axes
        l = (key @ rotation) / axes
        t = np.maximum(-(q @ l) / (l @ l), 0.0)
        closest = np.linalg.norm(q + t[:, None] * l[None], axis=1)
        mean_axis = float(np.mean(axes))
        visibility = 1.0 - strength * smoothstep((1.0 - closest) * mean_axis / softness + 0.5)
        surface_distance = (np.linalg.norm(q, axis=1) - 1.0) * mean_axis
        low, reach = self._under_jaw
        ambient = low + (1.0 - low) * smoothstep(surface_distance / reach)
        return visibility, ambient

    def face_normals(self, face_vertices, face_cross):
        """Head-frame normals of the face (N x 3) with the seam vertices' normals shared with the shell;
        also poses the shell's vertices for `update`."""
        delta = face_vertices[self.loop] - self._loop_rest
        self._shell_now = self._shell_rest + self.shell.follow[:, None] * delta[self.shell.column]
        union = np.vstack([face_vertices, self._shell_now])
        cross = np.vstack([face_cross, _cross(union, self._shell_triangles)])
        normals = _normalize(self._union_incidence @ cross)
        self._shell_normals = normals[self.n_face:]
        return normals[:self.n_face]

    def update(self, face_vertices, face_normals, face_shade, pose, rotations, positions):
        """Upload this frame's seam, shell, ears and neck (`face_normals` head-frame, from `face_normals`;
        `face_shade` the face's fold shading per vertex; `pose` the head node's matrix)."""
        rotation, translation = pose[:3, :3], pose[:3, 3]
        cut = self._slices
        buffer = self._moving.buffer
        head_points = np.vstack([face_vertices[self.loop], self._shell_now, self._ear_vertices])
        buffer[:cut[3], 0:3] = head_points @ rotation.T + translation
        colours = buffer[:, 3:6]
        colours[:cut[1]] = self._loop_albedo * self.light(face_normals[self.loop] @ rotation.T) * face_shade[self.loop, None]
        colours[cut[1]:cut[2]] = self._seam_albedo * self.light(self._shell_normals @ rotation.T)
        colours[cut[2]:cut[3]] = self._ear_albedo * self.light(self._ear_normals @ rotation.T)
        rel, t = self.kinematics.skinning_transforms(rotations, positions)
        neck = self.neck
        blended = (neck.weights @ rel.reshape(len(rel), 9)).reshape(-1, 3, 3)   # weight-blended rotation per vertex
        posed = np.einsum('vij,vj->vi', blended, neck.vertices) + neck.weights @ t
        normals = _normalize(self._neck_incidence @ _cross(posed, neck.triangles))
        visibility, ambient = self._head_occlusion(posed, rotation, translation)
        buffer[cut[3]:, 0:3] = posed
        colours[cut[3]:] = neck.albedo * self.light(normals, visibility, ambient)
        self._moving.upload()
        self.neck_now = posed
