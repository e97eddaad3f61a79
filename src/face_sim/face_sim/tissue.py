"""The layered-skin face: epidermis, dermal-fatty and fascia node layers over a skull surface, uni-axial
springs (A.5), muscle forces (A.6), volume preservation and skull non-penetration (Lee et al. 1995),
a rigid jaw, and a quasi-static local/global solver with a factored matrix (Liu et al. 2013). The constraints
(skull, eyeballs, lid lines) are projections after each solve (`projected`) or terms of the solve itself
(`constrained`, with a second matrix); `solver.step_solver` and `settle_solver` choose (config/face/tissue.yaml).

Units: cm, head frame (x to the subject's left, y up, z forward).  `FaceModel.step(a)` advances one
video frame warm-started from the last; `FaceModel.settle(a)` iterates to equilibrium.
"""
import numpy as np
import scipy.sparse as sp
from cholespy import CholeskySolverD, MatrixType

from .anti_inversion import anti_invert, node_limit_ratio, prism_fix
from .constraints import ConstraintTerms, enforce_constraints
from .mesh import (LEFT_EYE, LOWER_INNER_LIP, MOUTH_CORNERS, N_LANDMARKS, RIGHT_EYE, UPPER_INNER_LIP, INNER_LIPS,
                   build_surface)
from .muscles import ACTUATOR_NAMES, N_MUSCLES, MuscleSet, load_muscle_config
from .tissue_forces import membrane_rhs, muscle_rhs, spring_rhs, volume_rhs


def load_tissue_config():
    from neuroface.paths import load_config
    return load_config('face/tissue.yaml')


class _CholeskySolve:
    """The global step's constant SPD system, factored once (CHOLMOD through cholespy). Solving the three
    right-hand sides takes .26-.57 the time of scipy's SuperLU on the same matrix (.8-2.0 against 3.1-3.5 ms
    on one core, session 12); with SuperLU the solve was half of the tissue step."""

    def __init__(self, matrix):
        coo = matrix.tocoo()
        self.n = matrix.shape[0]
        self._solver = CholeskySolverD(self.n, coo.row.astype(np.int32), coo.col.astype(np.int32),
                                       coo.data.astype(np.float64), MatrixType.COO)

    def solve(self, rhs):
        x = np.empty((self.n, 3))
        self._solver.solve(np.ascontiguousarray(rhs, dtype=np.float64), x)
        return x


def _behind_every_point(centre, forward, points, clearance):
    """`centre` moved back along `forward` until every point is at least `clearance` from it."""
    rel = points - centre
    along = rel @ forward
    across2 = np.einsum('ij,ij->i', rel, rel) - along ** 2
    # |rel + s * forward| >= clearance for each point, s >= 0 the distance moved back
    need = np.sqrt(np.maximum(clearance ** 2 - across2, 0.0)) - along
    return centre - forward * max(float(need.max()), 0.0)


def _smoothstep(t):
    t = np.clip(t, 0.0, 1.0)
    return t * t * (3 - 2 * t)


def rotation_x(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def rotation_y(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


class FaceModel:
    """The physical face.  Build once (a second or two), then `step(activation)` per frame."""

    def __init__(self, tissue_config=None, muscle_config=None, bundle_path=None):
        cfg = tissue_config or load_tissue_config()
        self.config = cfg
        surface = build_surface(cfg['mesh']['subdivisions'], bundle_path, cfg['rest_face'])
        self.surface = surface
        self.triangles = surface.triangles
        n = len(surface.vertices)
        self.n_surface = n
        self.n_free = 3 * n
        rest_skin = surface.vertices
        normals = surface.normals
        self._build_regions(rest_skin)

        layers = cfg['layers']
        thin = np.clip(self.hole_distance / layers['thin_near_holes_cm'], layers['thin_min_factor'], 1.0)
        thin = np.minimum(thin, 1.0)
        depth = lambda d: rest_skin - normals * (d * thin)[:, None]
        self.rest = np.vstack([rest_skin, depth(layers['dermal_fatty_depth']), depth(layers['fascia_depth'])])
        self.rest_skull = depth(layers['skull_depth'])
        self.skull_normals = normals.copy()

        self._build_jaw(cfg['jaw'])
        self._build_springs(cfg['springs'])
        self.muscles = MuscleSet(muscle_config or load_muscle_config(), self.rest[2 * n:], rest_skin, normals, self.lid_weight)
        # eyeball non-penetration: every node near an eye stays outside the rendered eyeball (plus a gap
        # that shrinks with depth), or, if it starts closer (the canthi), outside its rest distance
        reach = self.eye_radius + float(cfg['eyes']['guard_margin_cm'])
        self.sphere_eye = np.full(n, -1, dtype=np.int64)
        for e, centre in enumerate(self.eye_centres):
            near = np.linalg.norm(rest_skin - centre, axis=1) < reach
            self.sphere_eye[near & (rest_skin[:, 2] > centre[2] - 0.5 * self.eye_radius)] = e
        self.eye_constraint_radius = np.zeros((3, n))
        for e, centre in enumerate(self.eye_centres):
            own = self.sphere_eye == e
            for layer in range(3):
                dist = np.linalg.norm(self.rest[layer * n:(layer + 1) * n][own] - centre, axis=1)
                wanted = self.eye_radius + self._eye_limits['gap'] * (3 - layer) / 3.0
                self.eye_constraint_radius[layer, own] = np.minimum(wanted, dist - 0.005)
        self._build_lid_closure(cfg['eyes'])
        self._build_lip_contact(cfg['rest_face'])
        self.prisms = self.triangles.astype(np.int64)
        self.rest_volume = self._prism_volumes(self.rest)
        typical = np.median(np.abs(self.rest_volume))
        self.volume_scale = np.maximum(np.abs(self.rest_volume), 0.25 * typical)
        self.checked_prisms = np.abs(self.rest_volume) > 0.25 * typical   # well-shaped at rest
        self.volume_stiffness = float(cfg['volume']['stiffness'])
        sk = cfg['skull']
        self.min_gap = np.array([sk['min_gap_epidermis'], sk['min_gap_dermal'], sk['min_gap_fascia']]) * \
            np.array([1.0, 1.0, 1.0])
        # the gaps scale with local thickness, like the layers
        self.min_gap_scale = thin
        ai = cfg['anti_inversion']
        self.anti_inversion = (float(ai['min_area_ratio']), float(ai['release_ratio']), int(ai['sweeps']),
                               float(ai['min_thickness_ratio']), float(ai['max_shear_ratio']))
        self.rest_triangle_area = 0.5 * np.linalg.norm(np.cross(rest_skin[self.triangles[:, 1]] - rest_skin[self.triangles[:, 0]],
                                                                rest_skin[self.triangles[:, 2]] - rest_skin[self.triangles[:, 0]]), axis=1)
        self.rest_thickness = np.linalg.norm(self.rest[:n] - self.rest[2 * n:], axis=1)
        t = self.triangles
        r = self.rest
        ne = np.cross(r[t[:, 1]] - r[t[:, 0]], r[t[:, 2]] - r[t[:, 0]])
        nf = np.cross(r[2 * n + t[:, 1]] - r[2 * n + t[:, 0]], r[2 * n + t[:, 2]] - r[2 * n + t[:, 0]])
        self.rest_prism_rate = 0.5 * np.einsum('td,td->t', ne + nf, self.rest_triangle_normals)
        self.rest_prism_norm = np.linalg.norm(ne + nf, axis=1)     # |summed area vectors| of each prism's triangles
        # each layer's triangles with their own rest shapes (same tangent frames as the epidermis)
        self.layer_triangles, self.layer_rest_2d, self.layer_rest_area = [], [], []
        tri = self.triangles
        nrm = self.rest_triangle_normals
        t1 = np.where(np.abs(nrm[:, :1]) < 0.9, np.array([1.0, 0, 0]) - nrm[:, :1] * nrm, np.array([0, 1.0, 0]) - nrm[:, 1:2] * nrm)
        t1 /= np.linalg.norm(t1, axis=1, keepdims=True)
        t2 = np.cross(nrm, t1)
        for layer in range(3):
            r = self.rest[layer * n:(layer + 1) * n]
            e3 = np.stack([r[tri[:, 1]] - r[tri[:, 0]], r[tri[:, 2]] - r[tri[:, 1]], r[tri[:, 0]] - r[tri[:, 2]]], axis=1)
            self.layer_triangles.append(np.ascontiguousarray(tri + layer * n))
            self.layer_rest_2d.append(np.ascontiguousarray(np.stack([np.einsum('tkd,td->tk', e3, t1), np.einsum('tkd,td->tk', e3, t2)], axis=2)))
            self.layer_rest_area.append(0.5 * np.einsum('td,td->t', np.cross(e3[:, 0], -e3[:, 2]), nrm))
        self.layer_rest_area = np.stack(self.layer_rest_area)     # layers x triangles
        share = np.asarray(cfg['muscle_layer_share'], dtype=np.float64)
        self.muscle_layer_share = share / share.sum()
        self.chebyshev_rho = float(cfg['solver']['chebyshev_rho'])
        self.chebyshev_rho_step = float(cfg['solver']['chebyshev_rho_step'])
        self.min_gap_now = self.min_gap * 0.5
        self.has_skull = self.lid_weight < 0.5      # the lids float over the eyeball, not over bone
        # `skull.lip_slide` 0..1: the lips' non-penetration plane turned from their rest normal (which curls into
        # the mouth at the free edges and holds a raised lip's edge down) toward the face's forward axis, so that
        # they slide up and down over the teeth (docs/face.md, session 16: measured, off)
        slide = float(sk['lip_slide']) * self.lip_weight[:, None]
        self.constraint_normals = self.skull_normals
        if slide.any():
            forward = (1 - slide) * self.skull_normals + slide * np.array([0.0, 0.0, 1.0])
            self.constraint_normals = forward / np.linalg.norm(forward, axis=1, keepdims=True)
        self.shown_min_area_ratio = float(ai['shown_min_area_ratio'])
        self.rounds, self.shown_rounds = int(ai['rounds']), int(ai['shown_rounds'])
        self.shown_carry, self.shown_carry_band = float(ai['shown_carry']), float(ai['shown_carry_band'])
        if not 0.0 <= self.shown_carry <= 1.0:
            raise ValueError(f'face/tissue.yaml: anti_inversion.shown_carry must be in [0, 1], got {self.shown_carry}')
        if not self.shown_carry_band > 0.0:
            raise ValueError(f'face/tissue.yaml: anti_inversion.shown_carry_band must be > 0, got {self.shown_carry_band}')
        self._shown_offset = None
        self._settle_solver, self._step_solver = cfg['solver']['settle_solver'], cfg['solver']['step_solver']
        for key, value in (('settle_solver', self._settle_solver), ('step_solver', self._step_solver)):
            if value not in ('projected', 'constrained'):
                raise ValueError(f"face/tissue.yaml: solver.{key} must be 'projected' or 'constrained', got {value!r}")
        self._terms = self._terms_system = None     # the constrained solver's, built at its first use
        self.x = self.rest.copy()
        self.shown = self.rest.copy()
        self.skull = self.rest_skull.copy()
        self._x_all = np.vstack([self.x, self.skull])
        self.last_activation = None

    # -- construction ---------------------------------------------------------------------------
    def _build_regions(self, rest):
        n = self.n_surface
        hole_points = rest[LEFT_EYE + RIGHT_EYE + INNER_LIPS]
        dist = np.linalg.norm(rest[:, None, :] - hole_points[None, :, :], axis=2).min(axis=1)
        self.hole_distance = dist
        eyes = self.config['eyes']
        self.eye_centres = np.zeros((2, 3))
        self.eye_node = np.full(n, -1, dtype=np.int64)
        self.lid_weight = np.zeros(n)
        ax, ay = eyes['lid_ellipse']
        for e, contour in enumerate((RIGHT_EYE, LEFT_EYE)):    # 0 = subject's right (x < 0)
            pts = rest[contour]
            centroid = pts.mean(axis=0)
            radial = np.linalg.norm(pts[:, :2] - centroid[:2], axis=1).mean()
            r = eyes['radius']
            forward = np.array([0.12 * np.sign(centroid[0]), 0.0, 1.0])
            forward /= np.linalg.norm(forward)
            # the sphere passes `behind_margin` behind the margins
            back = np.sqrt(max(r * r - radial * radial, 0.0)) - eyes['behind_margin']
            centre = pts.mean(axis=0) - forward * back - np.array([0, 0, pts[:, 2].max() - centroid[2]]) * 0.5
            if eyes.get('behind_every_margin', False):
                centre = _behind_every_point(centre, forward, pts, r + eyes['behind_margin'])
            self.eye_centres[e] = centre
            d = np.sqrt(((rest[:, 0] - centroid[0]) / ax) ** 2 + ((rest[:, 1] - centroid[1] - eyes['lid_offset_y']) / ay) ** 2)
            inside = (d < 1.0) & (rest[:, 2] > centroid[2] - 1.5)
            self.eye_node[inside] = e
            self.lid_weight = np.maximum(self.lid_weight, np.where(inside, 1.0 - _smoothstep((d - 0.55) / 0.45), 0.0))
        self.eye_radius = float(eyes['radius'])
        # where the lids meet when closed: the mid line between the upper and lower lid margins
        self.eye_line = np.array([rest[[159, 145]].mean(axis=0)[1], rest[[386, 374]].mean(axis=0)[1]]) - 0.06
        self.lid_side = np.where(self.eye_node >= 0, np.sign(rest[:, 1] - self.eye_line[np.maximum(self.eye_node, 0)]), 0).astype(np.int64)
        # non-penetration radius per eye and layer: the lids' outside of the eyeball, but never more than
        # the rest shape allows (so the rest state is feasible)
        self._eye_limits = eyes
        # lips: the region around the mouth opening, held loosely to the teeth
        mouth_centre = rest[[13, 14]].mean(axis=0)
        dm = np.sqrt(((rest[:, 0] - mouth_centre[0]) / 3.0) ** 2 + ((rest[:, 1] - mouth_centre[1]) / 1.4) ** 2)
        self.lip_weight = 1.0 - _smoothstep((dm - 0.5) / 0.5)

    def _build_lid_closure(self, eyes):
        """Blink (AU45): the pretarsal orbicularis closes the upper lid by sliding it down over the eyeball,
        a rotation about the eye's horizontal axis through its centre (the lid rides on the globe).  Each
        upper-lid node gets its closed position; the margin turns fully, the lid fold above it less."""
        n = self.n_surface
        rest = self.rest[:n]
        names = self.muscles.names
        self.blink_muscles = np.array([names.index('orbicularis_oculi_pretarsalis_R'),
                                       names.index('orbicularis_oculi_pretarsalis_L')])
        nodes, eyes_of, angles = [], [], []
        for e, margin in enumerate((159, 386)):
            c = self.eye_centres[e]
            upper = np.nonzero((self.eye_node == e) & (self.lid_side > 0))[0]
            rel = rest[upper] - c
            radius = np.hypot(rel[:, 1], rel[:, 2])
            theta = np.arctan2(rel[:, 1], rel[:, 2])
            target_y = self.eye_line[e] - c[1] + 0.01
            # angle that brings each node down to the closed-lid line (nodes below it: none)
            reach = theta - np.arcsin(np.clip(target_y / np.maximum(radius, 1e-6), -1, 1))
            m = rest[margin] - c
            full = np.arctan2(m[1], m[2]) - np.arcsin(np.clip(target_y / np.hypot(m[1], m[2]), -1, 1))
            # fold: full turn within `lid_fold_cm` of the margin height, fading to none at the region edge
            height = rest[upper, 1] - rest[margin, 1]
            fade = 1.0 - _smoothstep((height - eyes['lid_fold_cm']) / eyes['lid_fade_cm'])
            fade *= np.clip(self.lid_weight[upper] / 0.5, 0.0, 1.0)
            angle = np.clip(np.minimum(reach, full * fade), 0.0, None)
            keep = angle > 1e-4
            nodes.append(upper[keep]); eyes_of.append(np.full(keep.sum(), e)); angles.append(angle[keep])
        self.blink_nodes = np.concatenate(nodes)
        self.blink_eye = np.concatenate(eyes_of)
        self.blink_angle = np.concatenate(angles)
        self.blink_gain = float(eyes['blink_gain'])
        # each layer's lid nodes: their rest angle about the eye's horizontal axis, where the closing turn starts
        centres = self.eye_centres[self.blink_eye]
        rel = [self.rest[layer * n + self.blink_nodes] - centres for layer in range(3)]
        self.blink_rest_angle = np.stack([np.arctan2(r[:, 1], r[:, 2]) for r in rel])

    def _blink_targets(self, activation):
        """The upper-lid nodes' (all three layers) lid-closed angles about their eye's horizontal axis for the
        pretarsal activation a, their rest angle turned down by a * angle, and the blend min(1, gain * a):
        [(nodes, eye centres, blend, closed angles)], empty when no lid closes. The same for every iteration
        of a frame: made once per `_iterate`."""
        a = activation[self.blink_muscles][self.blink_eye]
        if not np.any(a > 0):
            return []
        n = self.n_surface
        blend = np.minimum(1.0, self.blink_gain * a)
        c = self.eye_centres[self.blink_eye]
        return [(layer * n + self.blink_nodes, c, blend, self.blink_rest_angle[layer] - a * self.blink_angle)
                for layer in range(3)]

    def _build_lip_contact(self, cfg):
        """Pairs of facing nodes on the upper and lower inner lip contours (the mouth's boundary, away from the
        corners): the closed lips must not pass through each other when the mentalis or the orbicularis oris
        press them together."""
        surface = self.surface
        canonical = surface.canonical
        lips = canonical[INNER_LIPS]
        near = np.linalg.norm(canonical[surface.boundary, None, :] - lips[None], axis=2).min(axis=1) < 0.45
        contour = surface.boundary[near & (np.abs(canonical[surface.boundary, 0]) < np.abs(lips[:, 0]).max() - 0.3)]
        mouth_y = canonical[[13, 14], 1].mean()
        upper = contour[canonical[contour, 1] > mouth_y]
        lower = contour[canonical[contour, 1] <= mouth_y]
        partner = upper[np.argmin(np.abs(canonical[lower, None, 0] - canonical[None, upper, 0]), axis=1)]
        self.lip_pairs = np.stack([partner, lower], axis=1)          # (upper, lower) surface indices
        self.lip_contact_gap = float(cfg['lip_contact_gap_cm'])

    def _apply_lip_contact(self, x):
        """Where a lower-lip node has risen within `lip_contact_gap` of its upper partner (or past it), both
        move apart vertically by half the overlap, through all three layers."""
        upper, lower = self.lip_pairs[:, 0], self.lip_pairs[:, 1]
        overlap = self.lip_contact_gap - (x[upper, 1] - x[lower, 1])
        hit = overlap > 0
        if not hit.any():
            return
        half = 0.5 * overlap[hit]
        for offset in (0, self.n_surface, 2 * self.n_surface):
            np.add.at(x[:, 1], offset + upper[hit], half)
            np.add.at(x[:, 1], offset + lower[hit], -half)

    @staticmethod
    def _apply_blink(x, targets):
        """Turn each upper-lid node down about its eye's axis toward its lid-closed angle (`_blink_targets`), at
        its present distance from the axis, by the blend. One-sided: a node already lower (the lid pushed
        down by a lowered brow, AU04 with AU07) stays where it is; the pretarsal orbicularis closes the lid, it
        does not hold it open."""
        for v, c, blend, closed in targets:
            rel = x[v] - c
            radius = np.hypot(rel[:, 1], rel[:, 2])
            angle = np.arctan2(rel[:, 1], rel[:, 2])
            angle += blend * np.minimum(closed - angle, 0.0)
            x[v, 1] = c[:, 1] + radius * np.sin(angle)
            x[v, 2] = c[:, 2] + radius * np.cos(angle)

    def _build_springs(self, k):
        n = self.n_surface
        tri = self.triangles
        edges = np.unique(np.sort(np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]]), axis=1), axis=0)
        self.edges = edges
        si, sj, ks = [], [], []

        def add(i, j, stiffness):
            si.append(np.asarray(i)); sj.append(np.asarray(j)); ks.append(np.broadcast_to(stiffness, np.shape(i)).astype(float))

        for layer, name in enumerate(('epidermis', 'dermal_fatty', 'fascia')):
            add(edges[:, 0] + layer * n, edges[:, 1] + layer * n, k[name])
        nodes = np.arange(n)
        skull_base = 3 * n
        lip = self.lip_weight
        lip_factor = np.where(self.jaw_weight > 0.5, k['lower_lip_skull_factor'], k['lip_skull_factor'])
        skull_k = 1.0 - (1.0 - lip_factor) * lip
        skull_k = skull_k * (1.0 - self.lid_weight)   # lids float over the eyeball
        for upper, lower, kv, kshear in ((0, n, k['epidermis_dermal'], k['epidermis_dermal_shear']),
                                         (n, 2 * n, k['dermal_fascia'], k['dermal_fascia_shear']),
                                         (2 * n, skull_base, k['fascia_skull'], k['fascia_skull_shear'])):
            scale = skull_k if lower == skull_base else 1.0
            add(nodes + upper, nodes + lower, kv * scale)
            add(edges[:, 0] + upper, edges[:, 1] + lower, kshear * (scale[edges[:, 0]] if lower == skull_base else 1.0))
            add(edges[:, 1] + upper, edges[:, 0] + lower, kshear * (scale[edges[:, 1]] if lower == skull_base else 1.0))
        spring_i = np.concatenate(si).astype(np.int64)
        spring_j = np.concatenate(sj).astype(np.int64)
        stiffness = np.concatenate(ks)
        keep = stiffness > 1e-9
        self.spring_i, self.spring_j, self.stiffness = spring_i[keep], spring_j[keep], stiffness[keep]
        rest_all = np.vstack([self.rest, self.rest_skull])
        self.rest_length = np.linalg.norm(rest_all[self.spring_i] - rest_all[self.spring_j], axis=1)
        # global matrix: sum_s k_s A_s^T A_s over free nodes (springs to the skull add to the diagonal)
        nf = self.n_free
        free_j = self.spring_j < nf
        i, j, kk = self.spring_i, self.spring_j, self.stiffness
        rows = np.concatenate([i, j[free_j], i[free_j], j[free_j]])
        cols = np.concatenate([i, j[free_j], j[free_j], i[free_j]])
        vals = np.concatenate([kk, kk[free_j], -kk[free_j], -kk[free_j]])
        # epidermis membrane term: the same edge structure, one term per triangle edge
        tri = self.triangles
        ei = np.concatenate([tri[:, 0], tri[:, 1], tri[:, 2]])
        ej = np.concatenate([tri[:, 1], tri[:, 2], tri[:, 0]])
        # the lips and mouth corners carry most muscle insertions: a stiffer membrane there resists folding
        lip_t = self.lip_weight[tri].mean(axis=1)
        self.membrane_weight = float(k['epidermis_membrane']) * (1.0 + float(k['lip_membrane_gain']) * lip_t)
        wm = np.tile(self.membrane_weight, 3)
        rows = np.concatenate([rows, ei, ej, ei, ej])
        cols = np.concatenate([cols, ei, ej, ej, ei])
        vals = np.concatenate([vals, wm, wm, -wm, -wm])
        rest = self.rest[:n]
        normals = np.cross(rest[tri[:, 1]] - rest[tri[:, 0]], rest[tri[:, 2]] - rest[tri[:, 0]])
        normals /= np.linalg.norm(normals, axis=1, keepdims=True)
        self.rest_triangle_normals = normals
        t1 = np.where(np.abs(normals[:, :1]) < 0.9, np.array([1.0, 0, 0]) - normals[:, :1] * normals,
                      np.array([0, 1.0, 0]) - normals[:, 1:2] * normals)
        t1 /= np.linalg.norm(t1, axis=1, keepdims=True)
        t2 = np.cross(normals, t1)
        edges3 = np.stack([rest[tri[:, 1]] - rest[tri[:, 0]], rest[tri[:, 2]] - rest[tri[:, 1]],
                           rest[tri[:, 0]] - rest[tri[:, 2]]], axis=1)
        self.rest_2d = np.stack([np.einsum('tkd,td->tk', edges3, t1), np.einsum('tkd,td->tk', edges3, t2)], axis=2)
        dm = np.stack([[self.rest_2d[:, 0, 0], -self.rest_2d[:, 2, 0]], [self.rest_2d[:, 0, 1], -self.rest_2d[:, 2, 1]]])
        dm = np.moveaxis(dm, [0, 1], [1, 2])     # T x 2 x 2, columns = rest edges e1, e2 in (t1, t2)
        self.rest_2d_inv = np.linalg.inv(dm)
        matrix = sp.csc_matrix((vals, (rows, cols)), shape=(nf, nf))
        self.matrix = matrix
        self.solver = _CholeskySolve(matrix)

    def _build_jaw(self, jaw):
        rest = self.surface.vertices
        x, y = rest[:, 0], rest[:, 1]
        line = jaw['mouth_line_y'] + jaw['ramus_slope'] * np.maximum(np.abs(x) - jaw['ramus_start_x'], 0.0)
        w = _smoothstep((line - y) / jaw['band_cm'] + 0.5)
        near_mouth = self.lip_weight > 0.5
        # lips: split at the mouth line, the split softening toward the corners where the lips join; on the
        # canonical face, whose lips are apart (at rest they meet, and the split would cross both of them)
        canonical_y = self.surface.canonical[:, 1]
        mouth_y = canonical_y[[13, 14]].mean()
        soft = 0.12 + 0.6 * np.clip(np.abs(x) / 2.5, 0, 1) ** 4
        w = np.where(near_mouth & (np.abs(x) < 2.6), _smoothstep((mouth_y - canonical_y) / soft + 0.5), w)
        w[LOWER_INNER_LIP] = 1.0
        w[UPPER_INNER_LIP] = 0.0
        # the modiolus: around each mouth corner the skull layer rides the jaw by `corner_weight`, blended in
        # over a Gaussian of `corner_radius_cm` cut at 3 of them (the corners are held by the muscles that meet there)
        for corner in MOUTH_CORNERS:
            distance = np.linalg.norm(rest - rest[corner], axis=1) / jaw['corner_radius_cm']
            near = np.where(distance < 3.0, np.exp(-0.5 * distance ** 2), 0.0)
            w = w + (jaw['corner_weight'] - w) * near
        self.jaw_weight = w
        self.jaw_pivot = np.asarray(jaw['pivot'], dtype=float)
        self.jaw_cfg = jaw

    def jaw_transform(self, rotation, slide, twist):
        """(R, t) of the rigid jaw for jaw actuators in [0, 1] (slide and twist neutral at 0.5)."""
        j = self.jaw_cfg
        R = rotation_y(np.radians(j['max_twist_deg']) * (2 * twist - 1)) @ rotation_x(np.radians(j['max_rotation_deg']) * rotation)
        t = self.jaw_pivot - R @ self.jaw_pivot + np.array([0.0, 0.0, j['max_slide_cm'] * (2 * slide - 1)])
        return R, t

    def _prism_volumes(self, x):
        n = self.n_surface
        t = self.prisms
        e = np.cross(x[t[:, 1]] - x[t[:, 0]], x[t[:, 2]] - x[t[:, 0]])
        f = np.cross(x[2 * n + t[:, 1]] - x[2 * n + t[:, 0]], x[2 * n + t[:, 2]] - x[2 * n + t[:, 0]])
        h = (x[t].sum(axis=1) - x[2 * n + t].sum(axis=1)) / 3.0
        return 0.25 * np.einsum('ij,ij->i', e + f, h)

    # -- simulation -----------------------------------------------------------------------------
    def _set_skull(self, activation):
        R, t = self.jaw_transform(*activation[N_MUSCLES:N_MUSCLES + 3])
        w = self.jaw_weight[:, None]
        moved = self.rest_skull @ R.T + t
        self.skull = (1 - w) * self.rest_skull + w * moved
        self.skull_normal_now = (1 - w) * self.skull_normals + w * (self.skull_normals @ R.T)
        self.constraint_normal_now = self.skull_normal_now
        if self.constraint_normals is not self.skull_normals:
            self.constraint_normal_now = (1 - w) * self.constraint_normals + w * (self.constraint_normals @ R.T)
        self._jaw = (R, t)
        wt = self.jaw_weight[self.triangles].mean(axis=1)[:, None]
        ref = (1 - wt) * self.rest_triangle_normals + wt * (self.rest_triangle_normals @ R.T)
        self.reference_normals = ref / np.linalg.norm(ref, axis=1, keepdims=True)

    def _iterate(self, activation, iterations, rho=None, project_every=True, constrained=False):
        """Local/global iterations with Chebyshev semi-iterative acceleration (Wang 2015); the schedule
        restarts at every call, so each frame starts as a plain warm-started Liu et al. iteration.

        `constrained` (the constrained solver): the constraints are terms of the global step (ConstraintTerms,
        solved with their own matrix) instead of projections after it, and no anti-inversion projection
        runs inside the loop (the shown pass, `_show`, still does)."""
        n = self.n_surface
        x_all = self._x_all
        x_all[self.n_free:] = self.skull
        rho = self.chebyshev_rho if rho is None else rho
        previous = self.x
        omega = 1.0
        change = 0.0
        blink = self._blink_targets(activation)
        for k in range(iterations):
            x_all[:self.n_free] = self.x
            rhs = np.zeros((self.n_free, 3))
            spring_rhs(x_all, self.spring_i, self.spring_j, self.stiffness, self.rest_length, self.n_free, rhs)
            membrane_rhs(self.x, self.triangles, self.rest_2d_inv, self.rest_2d, self.reference_normals,
                          self.membrane_weight, rhs)
            m = self.muscles
            muscle_rhs(self.x, activation[:N_MUSCLES], m.kind, m.force, m.point, m.pull, m.scale, m.rows,
                        m.nodes, m.weights, self.muscle_layer_share, n, rhs)
            if not (constrained and self._terms.implicit_volume):
                volume_rhs(self.x, self.prisms, self.rest_volume, self.volume_scale, self.volume_stiffness, n, rhs)
            if constrained:
                self._terms.add_rhs(self.x, self.skull, self.constraint_normal_now, rhs)
                x_new = self._terms_system.solve(rhs)
            else:
                x_new = self.solver.solve(rhs)
            if k >= 1 and rho > 0.0:
                omega = 2.0 / (2.0 - rho * rho) if k == 1 else 4.0 / (4.0 - rho * rho * omega)
                x_new = omega * (x_new - previous) + previous
            self._apply_blink(x_new, blink)
            if not constrained:     # constrained: the constraints and lip contact are terms of the global step,
                                    # and no anti-inversion runs inside the loop
                enforce_constraints(x_new, self.skull, self.constraint_normal_now, self.min_gap_now, self.has_skull,
                                    self.eye_centres, self.eye_constraint_radius, self.eye_node, self.lid_side,
                                    self.eye_line, self.sphere_eye, n)
                # the anti-inversion projection (see _show for the surface shown); in per-frame steps only the
                # frame's final iterate needs it (the next frame starts from it)
                if project_every or k == iterations - 1:
                    self._project_inversions(x_new)
                self._apply_lip_contact(x_new)
            change = np.abs(x_new - self.x).max()
            previous = self.x
            self.x = x_new
        return change

    def _project_inversions(self, x_new, shown=False):
        """Anti-inversion projection of one iterate (see anti_invert and prism_fix); `shown`: the stricter
        pass of the surface shown (see _show), with its own area limit and more rounds."""
        n = self.n_surface
        min_ratio, release, sweeps, thickness, max_shear = self.anti_inversion
        ratio = self.shown_min_area_ratio if shown else min_ratio
        for layer in (2, 1):        # thickness once (first call), then the deeper layers' triangles
            anti_invert(x_new, self.layer_triangles[layer], self.reference_normals, self.layer_rest_2d[layer],
                         self.layer_rest_area[layer], ratio, release, sweeps, self.skull_normal_now, self.rest_thickness,
                         thickness if layer == 2 else -1e9, max_shear, n)
        for _ in range(self.shown_rounds if shown else self.rounds):   # prisms and skin until neither needs a fix
            fixed = prism_fix(x_new, self.prisms, self.checked_prisms, self.reference_normals, self.rest_volume,
                               self.rest_prism_rate, ratio, 10, 0.05, n, shown)
            fixed += anti_invert(x_new, self.layer_triangles[0], self.reference_normals, self.layer_rest_2d[0],
                                  self.layer_rest_area[0], ratio, release, sweeps, self.skull_normal_now,
                                  self.rest_thickness, -1e9, max_shear, n)
            if fixed == 0:
                break

    def step(self, activation, iterations=None):
        """One video frame: a few local/global iterations from the previous state.  Returns epidermis N x 3."""
        activation = self._check(activation)
        self._set_skull(activation)
        if self._step_solver == 'constrained':
            self._iterate(activation, iterations or self.frame_iterations,
                          rho=float(self._constrained_config()['chebyshev_rho']), constrained=True)
        else:
            self._iterate(activation, iterations or self.frame_iterations, rho=self.chebyshev_rho_step,
                          project_every=False)
        self._show(carry=True)
        self.last_activation = activation
        return self.skin

    def settle(self, activation, max_iterations=None, tolerance=None):
        """Iterate to equilibrium (for still images): in rounds of 20 iterations until a round moves no node
        more than `tolerance` cm, at most `max_iterations` (`settle_iterations_used` says how many ran).
        Returns epidermis N x 3."""
        activation = self._check(activation)
        s = self.config['solver']
        max_iterations = max_iterations or s['settle_iterations']
        tolerance = tolerance or s['settle_tolerance_cm']
        self._set_skull(activation)
        self.settle_iterations_used = 0
        constrained = self._settle_solver == 'constrained'
        for _ in range(0, max_iterations, 20):
            self.settle_iterations_used += 20
            # a round's movement, not its last iterate's: projected every iteration, a few nodes alternate
            # by 1-4 mm between iterates (anger at 600 iterations: .4 cm) where the state a round apart
            # moves far less (.018 cm at 240)
            start = self.x.copy()
            if constrained:
                self._iterate(activation, 20, rho=float(self._constrained_config()['chebyshev_rho']), constrained=True)
            else:
                self._iterate(activation, 20, project_every=bool(s['settle_project_every_iteration']))
            if np.abs(self.x - start).max() < tolerance:
                break
        self._show()
        self.last_activation = activation
        return self.skin

    @property
    def step_solver(self):
        return self._step_solver

    @property
    def frame_iterations(self):
        """Local/global iterations of one video frame (`step`) on its solver."""
        s = self.config['solver']
        own = s['constrained'] if self._step_solver == 'constrained' else s
        return int(own['iterations_per_frame'])

    def _constrained_config(self):
        """The constrained solver's config (solver.constrained); its terms and matrix built at first use."""
        c = self.config['solver']['constrained']
        if self._terms is None:
            self._terms = ConstraintTerms(self, c['constraint_weight'], c['lip_contact_weight'], c['proximal_weight'],
                                          c['implicit_volume'])
            self._terms_system = _CholeskySolve(self.matrix + sp.diags(self._terms.diagonal, format='csc')
                                               + self._terms.pair_matrix)
        return c

    def _show(self, carry=False):
        """The surface shown (rendered, read for landmarks) is the solver state after one more
        anti-inversion pass with the stricter `shown_min_area_ratio`.  That pass is not fed back: inside
        the iteration the projection moves a folded triangle only just past the looser limit, so solve and
        projection can settle together, and it leaves a few elements folded that this pass clears.

        `carry` (video frames): the pass starts from the state plus `shown_carry` x the previous frame's
        correction, kept only at nodes whose elements the state itself brings within `shown_carry_band`
        of the limit.  Started from the bare state, the pass can settle a compressed region in either of
        two ways, so a state that moves by 0.1 mm made the shown nostrils jump by 3 mm from frame to frame;
        where the state no longer needs it the correction fades (to <0.01 cm within 60 frames)."""
        np.copyto(self.shown, self.x)
        if carry and self._shown_offset is not None:
            ratio = node_limit_ratio(self.x, self.prisms, self.reference_normals, self.layer_rest_area,
                                      self.checked_prisms, self.rest_volume, self.shown_min_area_ratio, self.n_surface)
            keep = 1.0 - _smoothstep((ratio - 1.0) / self.shown_carry_band)
            self.shown += (self.shown_carry * np.tile(keep, 3))[:, None] * self._shown_offset
        self._apply_lip_contact(self.shown)   # the state keeps the contact; here the projection has the last word
        self._project_inversions(self.shown, shown=True)
        self._shown_offset = self.shown - self.x

    def carried_rest(self):
        """The rest shape of all three layers moved as the skull (jaw included) has moved."""
        return self.rest + np.tile(self.skull - self.rest_skull, (3, 1))

    def reset(self):
        self.x = self.rest.copy()
        np.copyto(self.shown, self.rest)
        self._shown_offset = None
        self._set_skull(np.r_[np.zeros(N_MUSCLES), 0.0, 0.5, 0.5])

    def _check(self, activation):
        a = np.asarray(activation, dtype=np.float64)
        if a.shape != (len(ACTUATOR_NAMES),):
            raise ValueError(f'activation must have {len(ACTUATOR_NAMES)} entries (52 muscles + 3 jaw), got {a.shape}')
        if not np.all(np.isfinite(a)):
            raise ValueError('activation contains NaN or inf')
        return np.clip(a, 0.0, 1.0)

    @property
    def skin(self):
        """Epidermis positions as shown (see _show)."""
        return self.shown[:self.n_surface]

    @property
    def rest_skin(self):
        return self.rest[:self.n_surface]

    @property
    def jaw_pose(self):
        return self._jaw

    def landmarks(self):
        """The 468 canonical-landmark positions of the current skin."""
        return self.skin[:N_LANDMARKS]

    def inverted_elements(self):
        """Count of epidermis triangles flipped against their rest normal plus prisms turned inside out.

        A triangle's rest normal is carried by the jaw as far as its nodes ride on it (the frame the
        anti-inversion projection works in): the lower lip turned with a 20-degree jaw is not inverted."""
        t = self.triangles
        x = self.skin
        normals = np.cross(x[t[:, 1]] - x[t[:, 0]], x[t[:, 2]] - x[t[:, 0]])
        flipped = int(np.sum(np.einsum('ij,ij->i', normals, self.reference_normals) <= 0))
        volume = self._prism_volumes(self.shown)
        inside_out = int(np.sum((volume * np.sign(self.rest_volume) <= 0) & self.checked_prisms))
        return flipped + inside_out
