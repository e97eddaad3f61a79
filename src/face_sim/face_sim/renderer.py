"""Offscreen renderer of the face: pyrender on EGL, one GL context per process, static geometry (eyes,
mouth cavity, teeth) resident on the GPU and only the skin vertices re-uploaded each frame.

Fast path (DESIGN.md section 6): pyrender's FLAT (unlit) shader, Lambert lighting from the config's
lights baked into per-vertex colours on the CPU (texture x colour in the shader), single-sample
framebuffer (pyrender hard-codes 4x MSAA) and a colour-only read-back.

Folds: a mesh of ~1,800 nodes is too coarse to carry wrinkles as geometry, so the colours are darkened
where the epidermis is compressed (vertex area below rest) or creased (more concave than at rest),
smoothed over the mesh (config `folds`): nasolabial folds, crow's feet, glabella lines, a wrinkled nose.

    renderer = FaceRenderer(256, 256)
    rgb = renderer.render(skin_vertices, head_rotation=R, jaw_pose=(R_jaw, t_jaw))   # H x W x 3 uint8
"""
import ctypes
import os

import numpy as np

from .head_geometry import uv_sphere

os.environ.setdefault('PYOPENGL_PLATFORM', 'egl')
if not hasattr(np, 'infty'):      # numpy 2 removed np.infty, which pyrender uses for scene bounds
    np.infty = np.inf

_SHARED = {}   # one offscreen GL context (pyrender OffscreenRenderer) per process, resized on demand


def load_render_config():
    from neuroface.paths import load_config
    return load_config('face/render.yaml')


def _as_rotation(head_rotation):
    if head_rotation is None:
        return np.eye(3)
    r = np.asarray(head_rotation, dtype=np.float64)
    if r.shape == (3, 3):
        return r
    if r.shape == (4,):          # quaternion w, x, y, z
        w, x, y, z = r / np.linalg.norm(r)
        return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                         [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                         [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    raise ValueError(f'head_rotation must be a 3x3 matrix or a (w, x, y, z) quaternion, got shape {r.shape}')


def _baked_lights(lighting):
    """(ambient rgb, unit directions toward each light L x 3, colour x intensity L x 3) for CPU Lambert
    shading; `gain` scales the lights to the brightness of pyrender's lit shader."""
    gain = float(lighting.get('gain', 0.25))
    directions, colours = [], []
    for key in ('key', 'fill'):
        light = lighting[key]
        d = -np.asarray(light['direction'], float)
        directions.append(d / np.linalg.norm(d))
        colours.append(gain * float(light['intensity']) * np.asarray(light['color'], float))
    return np.asarray(lighting['ambient'], float), np.array(directions), np.array(colours)


class BakedLighting:
    """Per-vertex light (rgb, 0..1) for world-frame normals: ambient + Lambert key and fill lights, the
    key optionally dimmed per vertex (a shadow) and the ambient and fill scaled (occlusion)."""

    def __init__(self, lighting):
        self.ambient, self.directions, self.colours = _baked_lights(lighting)
        self.key_direction = self.directions[0]

    def __call__(self, normals, key_visibility=None, ambient_scale=None):
        lambert = np.maximum(normals @ self.directions.T, 0.0)
        if key_visibility is None and ambient_scale is None:
            return np.clip(self.ambient[None, :] + lambert @ self.colours, 0.0, 1.0)
        key = lambert[:, :1] * self.colours[:1] * (1.0 if key_visibility is None else key_visibility[:, None])
        rest = self.ambient[None, :] + lambert[:, 1:] @ self.colours[1:]
        if ambient_scale is not None:
            rest = rest * ambient_scale[:, None]
        return np.clip(key + rest, 0.0, 1.0)


def _install_single_sample_framebuffer(renderer):
    """pyrender renders into a 4x multisample framebuffer and blits it, then reads depth too; one
    single-sample framebuffer read back colour-only costs a fraction of that on llvmpipe."""
    from OpenGL import GL

    def configure(self=renderer):
        if self._main_fb_dims != (self.viewport_width, self.viewport_height):
            self._delete_main_framebuffer()
        if self._main_fb is None:
            self._main_cb, self._main_db = GL.glGenRenderbuffers(2)
            GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, self._main_cb)
            GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_RGBA, self.viewport_width, self.viewport_height)
            GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, self._main_db)
            GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_DEPTH_COMPONENT24, self.viewport_width, self.viewport_height)
            self._main_fb = GL.glGenFramebuffers(1)
            GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, self._main_fb)
            GL.glFramebufferRenderbuffer(GL.GL_DRAW_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_RENDERBUFFER, self._main_cb)
            GL.glFramebufferRenderbuffer(GL.GL_DRAW_FRAMEBUFFER, GL.GL_DEPTH_ATTACHMENT, GL.GL_RENDERBUFFER, self._main_db)
            self._main_fb_ms = self._main_fb
            self._main_cb_ms = self._main_db_ms = None
            self._main_fb_dims = (self.viewport_width, self.viewport_height)

    def delete(self=renderer):
        if self._main_fb is not None:
            GL.glDeleteFramebuffers(1, [self._main_fb])
            GL.glDeleteRenderbuffers(2, [self._main_cb, self._main_db])
        self._main_fb = self._main_cb = self._main_db = None
        self._main_fb_ms = self._main_cb_ms = self._main_db_ms = None
        self._main_fb_dims = (None, None)

    def read(scene, flags, self=renderer):
        width, height = self._main_fb_dims
        GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, self._main_fb)
        buf = GL.glReadPixels(0, 0, width, height, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)
        color = np.frombuffer(buf, dtype=np.uint8).reshape(height, width, 3)[::-1]
        return color, None

    renderer._delete_main_framebuffer()
    renderer._configure_main_framebuffer = configure
    renderer._delete_main_framebuffer = delete
    renderer._read_main_framebuffer = read


class _LeanForwardPass:
    """pyrender's forward pass over this renderer's scene (FLAT, offscreen), with what pyrender looks up again on
    every frame looked up once: the shader program of each primitive (pyrender queries the GL limits to choose it,
    per primitive and frame), the uniform locations (one glGetUniformLocation per uniform and primitive) and the
    scene graph's poses. The same GL calls with the same values in the same order, so the image is the same, bit
    for bit (tests/test_face_sim.py); about 5 ms less Python per 256 px frame. Valid while the shared GL
    context holds this scene's meshes: another scene drawn in between (pyrender then unloads these) sends the
    next frame through pyrender's own pass, which loads them again."""

    UNIFORMS = ('V', 'P', 'cam_pos', 'M', 'material.emissive_factor', 'material.base_color_factor',
                'material.metallic_factor', 'material.roughness_factor', 'material.base_color_texture')

    def __init__(self, renderer, scene, flags):
        """`renderer`: the pyrender Renderer that has just drawn `scene` with `flags` (OFFSCREEN included)."""
        from OpenGL import GL
        from pyrender.constants import ProgramFlags
        self.scene = scene
        self.flags = flags
        self.items = []
        # by name: pyrender keeps its nodes in a set (an order that changes from process to process), and where two
        # surfaces meet at one depth the one drawn first shows, so the same face could render two ways
        for node in sorted(scene.mesh_nodes, key=lambda node: node.name or ''):
            for primitive in node.mesh.primitives:
                program = renderer._get_primitive_program(primitive, flags, ProgramFlags.USE_MATERIAL)
                locations = {name: GL.glGetUniformLocation(program._program_id, name) for name in self.UNIFORMS}
                self.items.append((node, primitive, program, locations))
        self.meshes = set(scene.meshes)

    def valid_for(self, renderer):
        return renderer._meshes == self.meshes

    def draw(self, renderer):
        from OpenGL import GL
        scene = self.scene
        renderer._configure_forward_pass_viewport(self.flags)
        GL.glClearColor(*scene.bg_color)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        GL.glEnable(GL.GL_MULTISAMPLE)
        camera_node = scene.main_camera_node
        camera_pose = scene.get_pose(camera_node)
        P = camera_node.camera.get_projection_matrix(width=renderer.viewport_width, height=renderer.viewport_height)
        V = np.linalg.inv(camera_pose)
        cam_pos = camera_pose[:3, 3].astype(np.float32)
        poses = {node: scene.get_pose(node) for node, _, _, _ in self.items}
        # pyrender's order: solid nodes before transparent ones, each farthest from the camera first (a stable sort
        # of the scene's mesh nodes, as pyrender's)
        order = sorted(range(len(self.items)), key=lambda k: (self.items[k][0].mesh.is_transparent,
                                                             -np.linalg.norm(poses[self.items[k][0]][:3, 3] - camera_pose[:3, 3])))
        program = None
        for k in order:
            node, primitive, program, loc = self.items[k]
            material = primitive.material
            program._bind()
            if loc['V'] != -1:
                GL.glUniformMatrix4fv(loc['V'], 1, GL.GL_TRUE, V)
            if loc['P'] != -1:
                GL.glUniformMatrix4fv(loc['P'], 1, GL.GL_TRUE, P)
            if loc['cam_pos'] != -1:
                GL.glUniform3fv(loc['cam_pos'], 1, cam_pos)
            if loc['M'] != -1:
                GL.glUniformMatrix4fv(loc['M'], 1, GL.GL_TRUE, poses[node])
            primitive._bind()
            if material.baseColorTexture is not None:
                GL.glActiveTexture(GL.GL_TEXTURE0)
                material.baseColorTexture._bind()
                if loc['material.base_color_texture'] != -1:
                    GL.glUniform1i(loc['material.base_color_texture'], 0)
            if loc['material.emissive_factor'] != -1:
                GL.glUniform3fv(loc['material.emissive_factor'], 1, np.asarray(material.emissiveFactor, np.float32))
            if loc['material.base_color_factor'] != -1:
                GL.glUniform4fv(loc['material.base_color_factor'], 1, np.asarray(material.baseColorFactor, np.float32))
            if loc['material.metallic_factor'] != -1:
                GL.glUniform1f(loc['material.metallic_factor'], float(material.metallicFactor))
            if loc['material.roughness_factor'] != -1:
                GL.glUniform1f(loc['material.roughness_factor'], float(material.roughnessFactor))
            GL.glEnable(GL.GL_BLEND)
            if material.alphaMode == 'BLEND':
                GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
            else:
                GL.glBlendFunc(GL.GL_ONE, GL.GL_ZERO)
            GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE if material.wireframe else GL.GL_FILL)
            if material.doubleSided:
                GL.glDisable(GL.GL_CULL_FACE)
            else:
                GL.glEnable(GL.GL_CULL_FACE)
                GL.glCullFace(GL.GL_BACK)
            GL.glDisable(GL.GL_PROGRAM_POINT_SIZE)
            if primitive.indices is not None:
                GL.glDrawElementsInstanced(primitive.mode, primitive.indices.size, GL.GL_UNSIGNED_INT, ctypes.c_void_p(0), 1)
            else:
                GL.glDrawArraysInstanced(primitive.mode, 0, len(primitive.positions), 1)
            primitive._unbind()
        if program is not None:
            program._unbind()
        GL.glFlush()
        return renderer._read_main_framebuffer(scene, self.flags)


class FaceRenderer:
    """Renders the skin of a `FaceModel` (or any N x 3 vertex array in its topology) with eyes and mouth."""

    def __init__(self, width=256, height=256, model=None, config=None, head_config=None):
        import pyrender
        import trimesh
        from .texture import paint_skin_texture
        self.width, self.height = int(width), int(height)
        if self.width < 16 or self.height < 16:
            raise ValueError(f'image size {width}x{height} is too small (at least 16x16)')
        self.config = config or load_render_config()
        cfg = self.config
        if model is None:
            from .tissue import FaceModel
            model = FaceModel()
        self.model = model
        surface = model.surface
        self.triangles = surface.triangles.astype(np.int64)
        self._unique_tri = self.triangles
        texture_image = paint_skin_texture(surface.uv[:468], cfg['texture'])
        self.texture_image = texture_image
        uv_gl = np.column_stack([surface.uv[:, 0], 1.0 - surface.uv[:, 1]])   # pyrender flips the image
        self._uv = uv_gl.astype(np.float32)
        from .head_scene import HeadScene, load_head_config
        head_cfg = head_config or load_head_config()
        with_head = bool(head_cfg.get('enabled', True))
        # with a head around it, the skin is drawn from both sides: through the mouth corners and canthi one
        # sees the inside of the cheeks and lids, which would otherwise show the wall behind the head
        material = pyrender.MetallicRoughnessMaterial(
            baseColorTexture=pyrender.Texture(source=texture_image, source_channels='RGB'),
            metallicFactor=0.0, roughnessFactor=0.75, baseColorFactor=[1.0, 1.0, 1.0, 1.0], doubleSided=with_head)
        n_vertices = len(surface.vertices)
        self._lights = _baked_lights(cfg['lighting'])
        self.lighting = BakedLighting(cfg['lighting'])
        # triangle -> vertex incidence, so vertex normals are one sparse product per frame
        import scipy.sparse as sp
        rows = self.triangles.T.ravel()
        self._incidence = sp.csr_matrix((np.ones(len(rows)), (rows, np.tile(np.arange(len(self.triangles)), 3))),
                                        shape=(n_vertices, len(self.triangles)))
        self._build_folds(cfg['folds'])
        self._face_primitive = pyrender.Primitive(
            positions=surface.vertices.astype(np.float32), texcoord_0=self._uv,
            color_0=self._vertex_colours(surface.normals).astype(np.float32),
            indices=self.triangles.astype(np.uint32), material=material)
        face_mesh = pyrender.Mesh([self._face_primitive])

        scene = pyrender.Scene(bg_color=np.r_[np.asarray(cfg['background']), 1.0],
                               ambient_light=np.asarray(cfg['lighting']['ambient']))
        self.head = pyrender.Node(name='head', matrix=np.eye(4))
        scene.add_node(self.head)
        scene.add_node(pyrender.Node(name='skin', mesh=face_mesh), parent_node=self.head)
        # eyeballs: sclera, iris and pupil painted as vertex colours on a sphere looking along +z
        ecfg = cfg['eyes']
        r = model.eye_radius
        pts, unit, faces = uv_sphere(r, 24, 32)   # pole along +z, the gaze
        ang = np.degrees(np.arccos(np.clip(unit[:, 2], -1, 1)))
        iris_ang = np.degrees(np.arcsin(min(model.config['eyes']['iris_radius'] / r, 1)))
        pupil_ang = np.degrees(np.arcsin(min(model.config['eyes']['pupil_radius'] / r, 1)))
        colors = np.where((ang < pupil_ang)[:, None], ecfg['pupil'], np.where((ang < iris_ang)[:, None], ecfg['iris'], ecfg['sclera']))
        shade = self._shade(unit)[:, None]       # eyeballs turn with the head only: lighting baked at rest
        # uint8: trimesh reads float vertex colours as 0..1 and would clip every shade of 0..255 to white
        colors = np.clip(colors * shade, 0, 255).astype(np.uint8)
        eye_mesh = pyrender.Mesh.from_trimesh(trimesh.Trimesh(pts, faces, vertex_colors=np.c_[colors, np.full(len(colors), 255, np.uint8)], process=False), smooth=True)
        for centre, side in zip(model.eye_centres, ('right', 'left')):
            pose = np.eye(4)
            pose[:3, 3] = centre
            scene.add_node(pyrender.Node(name=f'eye_{side}', mesh=eye_mesh, matrix=pose), parent_node=self.head)
        # mouth: a dark cavity behind the lips, upper teeth on the skull, lower teeth on the jaw
        mouth = model.rest_skin[[13, 14, 78, 308]]
        centre = mouth[:2].mean(axis=0)
        cavity = trimesh.creation.icosphere(subdivisions=2, radius=1.0)
        cavity.apply_scale(cfg['mouth']['cavity_semi_axes_cm'])
        cavity.apply_translation(centre + np.asarray(cfg['mouth']['cavity_offset_cm'], float))
        cavity.visual.vertex_colors = np.r_[cfg['mouth']['cavity'], 255]
        scene.add_node(pyrender.Node(name='mouth_cavity', mesh=pyrender.Mesh.from_trimesh(cavity, smooth=True)),
                       parent_node=self.head)
        teeth_color = np.r_[cfg['mouth']['teeth'], 255]

        def teeth_arc(y_top, y_bottom, z_front):
            # a curved strip of teeth following the dental arch
            angles = np.linspace(-1.0, 1.0, 13)
            xs, zs = 2.0 * np.sin(angles), z_front - 1.6 * (1 - np.cos(angles))
            verts, faces = [], []
            for k, (xv, zv) in enumerate(zip(xs, zs)):
                verts += [[xv, y_top, zv], [xv, y_bottom, zv]]
                if k:
                    a = 2 * (k - 1)
                    faces += [[a, a + 1, a + 2], [a + 2, a + 1, a + 3]]
            mesh = trimesh.Trimesh(np.array(verts), np.array(faces), process=False)
            mesh.visual.vertex_colors = teeth_color
            return pyrender.Mesh.from_trimesh(mesh, smooth=False)

        mcfg = cfg['mouth']
        z_teeth = centre[2] - mcfg['teeth_depth_cm']
        upper, lower = centre[1] + np.asarray(mcfg['upper_teeth_cm'], float), centre[1] + np.asarray(mcfg['lower_teeth_cm'], float)
        scene.add_node(pyrender.Node(name='upper_teeth', mesh=teeth_arc(upper[0], upper[1], z_teeth)),
                       parent_node=self.head)
        self.lower_teeth = pyrender.Node(name='lower_teeth', mesh=teeth_arc(lower[0], lower[1], z_teeth - 0.05))
        scene.add_node(self.lower_teeth, parent_node=self.head)
        # the cranium, hair, ears, neck, shirt and wall around the face (config/face/head.yaml)
        self.head_scene = None
        cam = dict(cfg['camera'])
        if with_head:
            cam.update(head_cfg.get('camera') or {})     # head-and-shoulders framing
            self.head_scene = HeadScene(scene, self.head, model, {**cfg, 'camera': cam}, texture_image,
                                        self.lighting, head_cfg)
        # camera and lights (fixed in the world; the head turns)
        camera_pose = np.eye(4)
        camera_pose[:3, 3] = np.asarray(cam['target']) + np.array([0, 0, cam['distance_cm']])
        far = cam['distance_cm'] * 2
        if self.head_scene is not None:
            far = max(far, cam['distance_cm'] + self.head_scene.backdrop_distance + 20.0)
        self.camera = pyrender.PerspectiveCamera(yfov=np.radians(cam['yfov_deg']), aspectRatio=self.width / self.height,
                                                 znear=cam['distance_cm'] * 0.5, zfar=far)
        self._main_camera_node = scene.add(self.camera, pose=camera_pose)
        # a closer view for people to look at (`portrait_camera`): `render` draws the main view that the
        # extractor and the training data were read in, `portrait` the same frame again through this one
        self._portrait_node = None
        if cfg.get('portrait_camera'):
            portrait = cfg['portrait_camera']
            pose = np.eye(4)
            pose[:3, 3] = np.asarray(portrait['target']) + np.array([0, 0, portrait['distance_cm']])
            camera = pyrender.PerspectiveCamera(yfov=np.radians(portrait['yfov_deg']), aspectRatio=self.width / self.height,
                                                znear=portrait['distance_cm'] * 0.5, zfar=far)
            self._portrait_node = scene.add(camera, pose=pose)
            scene.main_camera_node = self._main_camera_node
        for key in ('key', 'fill'):
            light = cfg['lighting'][key]
            direction = np.asarray(light['direction'], float)
            direction /= np.linalg.norm(direction)
            pose = np.eye(4)
            z = -direction
            x = np.cross([0, 1, 0], z)
            x /= np.linalg.norm(x)
            pose[:3, :3] = np.column_stack([x, np.cross(z, x), z])
            scene.add(pyrender.DirectionalLight(color=light['color'], intensity=light['intensity']), pose=pose)
        self.scene = scene
        self._flags = pyrender.RenderFlags.FLAT
        self._renderer = self._context()
        self.lean = True        # later frames through _LeanForwardPass (False: pyrender's pass every frame)
        self._lean = None
        self._interleaved = np.empty((n_vertices, 9), np.float32)   # position, uv, colour (pyrender's order)
        self._interleaved[:, 3:5] = self._uv
        self._interleaved[:, 8] = 1.0

    def _build_folds(self, cfg):
        """Rest vertex areas and rest concavity, and the edge adjacency the fold darkening is smoothed over."""
        import scipy.sparse as sp
        edges = self.model.edges
        n = len(self._uv)
        self._fold = {key: float(cfg[key]) for key in ('compression_gain', 'compression_dead_zone', 'crease_gain',
                                                       'crease_dead_zone_cm', 'max_darkening')}
        self._fold_passes = int(cfg['smoothing_passes'])
        if self._fold['max_darkening'] < 0 or self._fold['max_darkening'] >= 1 or self._fold_passes < 0:
            raise ValueError('face/render.yaml: folds.max_darkening must be in [0, 1) and smoothing_passes >= 0')
        ones = np.ones(2 * len(edges))
        adjacency = sp.csr_matrix((ones, (np.r_[edges[:, 0], edges[:, 1]], np.r_[edges[:, 1], edges[:, 0]])), shape=(n, n))
        self._neighbour_mean = sp.diags(1.0 / np.maximum(np.asarray(adjacency.sum(axis=1)).ravel(), 1)) @ adjacency
        rest = self.model.rest_skin
        cross = self._triangle_cross(rest)
        self._rest_area = self._vertex_area(cross)
        self._rest_concavity = self._concavity(rest, self._normals(cross))

    def _triangle_cross(self, vertices):
        """Each triangle's edge cross product (its normal times twice its area), shared by normals and areas."""
        t = self.triangles
        return np.cross(vertices[t[:, 1]] - vertices[t[:, 0]], vertices[t[:, 2]] - vertices[t[:, 0]])

    def _normals(self, cross):
        normals = self._incidence @ cross
        return normals / np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-12)

    def _vertex_area(self, cross):
        return self._incidence @ np.linalg.norm(cross, axis=1)

    def _concavity(self, vertices, normals):
        """Height of the neighbours' mean above each vertex along its normal (cm): > 0 in a crease."""
        return np.einsum('ij,ij->i', self._neighbour_mean @ vertices - vertices, normals)

    def fold_darkening(self, vertices, normals, cross):
        """Per-vertex darkening in [0, max_darkening) from compression and creasing against the rest face
        (`cross`: `_triangle_cross(vertices)`)."""
        f = self._fold
        compressed = np.maximum(1.0 - self._vertex_area(cross) / self._rest_area - f['compression_dead_zone'], 0.0)
        creased = np.maximum(self._concavity(vertices, normals) - self._rest_concavity - f['crease_dead_zone_cm'], 0.0)
        dark = f['compression_gain'] * compressed + f['crease_gain'] * creased
        for _ in range(self._fold_passes):
            dark = 0.5 * dark + 0.5 * (self._neighbour_mean @ dark)
        if f['max_darkening'] <= 0:
            return np.zeros_like(dark)
        return f['max_darkening'] * np.tanh(dark / f['max_darkening'])

    def _shade(self, normals):
        """Lambert shading factor per vertex: ambient + sum of directional lights (head-frame normals
        already turned into the world)."""
        ambient, directions, colours = self._lights
        lambert = np.maximum(normals @ directions.T, 0.0)          # N x lights
        return np.clip(ambient.mean() + lambert @ colours.mean(axis=1), 0.0, 1.0)

    def _vertex_colours(self, normals):
        ambient, directions, colours = self._lights
        lambert = np.maximum(normals @ directions.T, 0.0)
        rgb = np.clip(ambient[None, :] + lambert @ colours, 0.0, 1.0)
        return np.c_[rgb, np.ones(len(rgb))]

    def _context(self):
        import pyrender
        renderer = _SHARED.get('renderer')
        if renderer is None:
            # read when Mesa creates its screen, so before the first context of the process
            os.environ.setdefault('LP_NUM_THREADS', str(int(self.config.get('raster_threads', 0))))
            renderer = pyrender.OffscreenRenderer(self.width, self.height)
            renderer._platform.make_current()
            _install_single_sample_framebuffer(renderer._renderer)
            _SHARED['renderer'] = renderer
        return renderer

    def render(self, vertices=None, head_rotation=None, jaw_pose=None, neck_angles=None):
        """vertices: N x 3 skin (cm, head frame), default the model's current skin; head_rotation: 3x3 or
        quaternion (w, x, y, z) from the neck; jaw_pose: (R, t), default the model's; neck_angles: the neck
        model's 24 joint angles (qpos order) that pose the neck's skin, default the head rotation shared
        among the vertebrae.  Returns H x W x 3 uint8."""
        from OpenGL import GL
        if vertices is None:
            vertices = self.model.skin
        vertices = np.asarray(vertices, dtype=np.float64)
        if vertices.shape != (len(self._uv), 3):
            raise ValueError(f'vertices must be {len(self._uv)} x 3, got {vertices.shape}')
        if not np.all(np.isfinite(vertices)):
            raise ValueError('vertices contain NaN or inf')
        head = np.eye(4)
        head[:3, :3] = _as_rotation(head_rotation)
        if self.head_scene is not None:
            head, body_rotations, body_positions = self.head_scene.head_pose(head[:3, :3], neck_angles)
        self.scene.set_pose(self.head, head)
        R, t = jaw_pose if jaw_pose is not None else self.model.jaw_pose
        jaw = np.eye(4)
        jaw[:3, :3], jaw[:3, 3] = R, t
        self.scene.set_pose(self.lower_teeth, jaw)
        self._interleaved[:, 0:3] = vertices
        cross = self._triangle_cross(vertices)
        normals = self._normals(cross)
        shade = 1.0 - self.fold_darkening(vertices, normals, cross)
        if self.head_scene is not None:   # the seam's normals are shared with the cranium shell
            normals = self.head_scene.face_normals(vertices, cross)
            self.head_scene.update(vertices, normals, shade, head, body_rotations, body_positions)
        self._interleaved[:, 5:8] = self.lighting(normals @ head[:3, :3].T) * shade[:, None]
        primitive = self._face_primitive
        if primitive._in_context():
            GL.glBindBuffer(GL.GL_ARRAY_BUFFER, primitive._buffers[0])
            GL.glBufferSubData(GL.GL_ARRAY_BUFFER, 0, self._interleaved.nbytes, self._interleaved)
            GL.glBindBuffer(GL.GL_ARRAY_BUFFER, 0)
        else:
            primitive.positions = self._interleaved[:, 0:3].copy()
            primitive.color_0 = self._interleaved[:, 5:9].copy()
        return self._draw(self._main_camera_node)

    def portrait(self):
        """The frame last drawn by `render`, seen through `portrait_camera` (render.yaml): the face fills about
        73 % of the image height instead of the main view's 58 %.  H x W x 3 uint8."""
        if self._portrait_node is None:
            raise ValueError('face/render.yaml has no portrait_camera')
        self.scene.main_camera_node = self._portrait_node
        try:
            return self._draw(self._portrait_node)
        finally:
            self.scene.main_camera_node = self._main_camera_node

    def _draw(self, camera_node):
        """The scene as it stands, through `camera_node` (the scene's main camera), at this renderer's size."""
        renderer = self._renderer
        if renderer.viewport_width != self.width or renderer.viewport_height != self.height:
            renderer.viewport_width, renderer.viewport_height = self.width, self.height
        camera_node.camera.aspectRatio = self.width / self.height
        inner = renderer._renderer
        if self._lean is not None and self._lean.valid_for(inner):
            renderer._platform.make_current()
            inner.viewport_width, inner.viewport_height = self.width, self.height
            color, _ = self._lean.draw(inner)
        else:   # the first frame, or another scene drew in this process's context since: pyrender's own pass
            from pyrender.constants import RenderFlags
            color, _ = renderer.render(self.scene, flags=self._flags)
            self._lean = _LeanForwardPass(inner, self.scene, self._flags | RenderFlags.OFFSCREEN) if self.lean else None
            if self._lean is not None:    # drawn again in the lean pass's fixed order (see _LeanForwardPass)
                color, _ = self._lean.draw(inner)
        return np.ascontiguousarray(color[..., :3])
