"""Hard constraints applied after each global solve of the face (numba): skull non-penetration per layer,
eyelids that do not cross their closing line, eyeball non-penetration."""
import numba
import numpy as np
import scipy.sparse as sp

from .tissue_forces import volume_projection_rhs


@numba.njit(cache=True, nogil=True)
def enforce_constraints(x, skull, skull_normal, min_gap, has_skull, eye_centre, eye_radius, eye_node, lid_side, eye_line,
               sphere_eye, n_surface):
    """Skull non-penetration for every layer; the lids do not cross their closing line; eyeball
    non-penetration for the nodes around each eye (`sphere_eye`), each kept outside its own radius
    (`eye_radius`, layer x node): a node below its minimum height is lifted back to it along the normal."""
    for layer in range(3):
        gap = min_gap[layer]
        for i in range(n_surface):
            v = layer * n_surface + i
            if has_skull[i]:
                h = ((x[v, 0] - skull[i, 0]) * skull_normal[i, 0] + (x[v, 1] - skull[i, 1]) * skull_normal[i, 1]
                     + (x[v, 2] - skull[i, 2]) * skull_normal[i, 2])
                if h < gap:
                    for d in range(3):
                        x[v, d] += (gap - h) * skull_normal[i, d]
            e = eye_node[i]
            if e >= 0:
                if lid_side[i] > 0 and x[v, 1] < eye_line[e]:
                    x[v, 1] = eye_line[e]
                elif lid_side[i] < 0 and x[v, 1] > eye_line[e]:
                    x[v, 1] = eye_line[e]
            e = sphere_eye[i]
            if e >= 0:
                r = eye_radius[layer, i]
                dx = x[v, 0] - eye_centre[e, 0]
                dy = x[v, 1] - eye_centre[e, 1]
                dz = x[v, 2] - eye_centre[e, 2]
                dist = np.sqrt(dx * dx + dy * dy + dz * dz)
                if dist < r and dz > -0.5 * r:
                    s = r / max(dist, 1e-9)
                    x[v, 0] = eye_centre[e, 0] + dx * s
                    x[v, 1] = eye_centre[e, 1] + dy * s
                    x[v, 2] = eye_centre[e, 2] + dz * s


def _pair_matrix(first, second, weight, size):
    """The matrix of the pair terms sum weight * |x_first - x_second - d|^2 (size x size, csc)."""
    return sp.coo_matrix((np.concatenate([weight, weight, -weight, -weight]),
                          (np.concatenate([first, second, first, second]), np.concatenate([first, second, second, first]))),
                         shape=(size, size)).tocsc()


class ConstraintTerms:
    """The constraints of `enforce_constraints` as projective-dynamics terms of the global step (Bouaziz et
    al. 2014), for the constrained solver (tissue.yaml `solver.step_solver` / `settle_solver`): each
    constrained node is pulled, with `weight`, toward its projection onto the allowed set (the skull's
    half-space at its minimum gap, the outside of its eyeball, its side of the lid line), and the same
    weight sits on the diagonal of the system matrix.  Where a node is inside the allowed set its projection
    is itself, so the term only slows the step there and leaves the equilibrium unchanged.  The projections after the solve move a node
    without the elastic terms seeing it, and a settle could cycle between the solve and them for ever."""

    def __init__(self, model, weight, lip_weight, proximal_weight, implicit_volume):
        n = model.n_surface
        by_layer = lambda mask: np.concatenate([layer * n + np.nonzero(mask)[0] for layer in range(3)])
        self.weight = float(weight)
        self.skull_rows = by_layer(model.has_skull)
        self.eye_rows = by_layer(model.sphere_eye >= 0)
        self.lid_rows = by_layer(model.eye_node >= 0)
        self._skull_node, self._eye_node, self._lid_node = self.skull_rows % n, self.eye_rows % n, self.lid_rows % n
        self._gap = np.asarray(model.min_gap_now, float)[self.skull_rows // n]
        self._eye_radius = model.eye_constraint_radius[self.eye_rows // n, self._eye_node]
        self._eye_centre = model.eye_centres[model.sphere_eye[self._eye_node]]
        self._lid_side = model.lid_side[self._lid_node]
        self._lid_line = model.eye_line[model.eye_node[self._lid_node]]
        self.diagonal = np.zeros(model.n_free)
        for rows in (self.skull_rows, self.eye_rows, self.lid_rows):
            np.add.at(self.diagonal, rows, self.weight)
        # A proximal term, proximal_weight * |x - x_k|^2 on the epidermis and fascia nodes (x_k the iterate the
        # step starts from): at a fixed point it vanishes, so the equilibrium is the same.  The volume force
        # (tissue_forces.volume_rhs) is explicit in the global step; where it is stiffer than the soft fascia's
        # springs each step overshot, and 2 of 100 random settles cycled for ever (period about 300 iterations,
        # 1.5 mm, under the nose).  The term damps that overshoot.
        self.proximal_weight = float(proximal_weight)
        self.proximal_rows = np.r_[np.arange(n), 2 * n + np.arange(n)]
        self.diagonal[self.proximal_rows] += self.proximal_weight
        # Lip contact as pair terms, lip_weight * |x_upper - x_lower - d|^2 in every layer, d the pair's present
        # difference with the epidermis's vertical overlap (under lip_contact_gap) taken out.  As a projection
        # after the solve (the projected solver's `_apply_lip_contact`) it made the mouth's corners cycle by
        # 1-2 mm a round for ever in 2 of 100 random settles.
        self._upper, self._lower = model.lip_pairs[:, 0], model.lip_pairs[:, 1]
        self._lip_gap = model.lip_contact_gap
        self.pair_upper_rows = np.concatenate([layer * n + self._upper for layer in range(3)])
        self.pair_lower_rows = np.concatenate([layer * n + self._lower for layer in range(3)])
        self.lip_weight = float(lip_weight)
        self.pair_matrix = _pair_matrix(self.pair_upper_rows, self.pair_lower_rows,
                                        np.full(len(self.pair_upper_rows), self.lip_weight), model.n_free)
        # Volume preservation as a projective-dynamics term (tissue_forces.volume_projection_rhs) instead of the
        # explicit force (volume_rhs): with the force explicit the soft fascia under the nose overshot, and 1 of 100
        # random settles still went round a cycle for ever with the proximal term.  Each prism's vertical edges are
        # pulled toward the edges that restore its volume, the weight in the matrix; the weight gives the explicit
        # force's push (stiffness x relative change / 3 on each node): weight x the edges' change, 4 dV / |n_rest|.
        self.implicit_volume = bool(implicit_volume)
        self._prisms, self._rest_volume, self._volume_scale, self._n = model.prisms, model.rest_volume, model.volume_scale, n
        if self.implicit_volume:
            self.volume_rest_norm = model.rest_prism_norm
            self.volume_weight = model.volume_stiffness * self.volume_rest_norm / (12.0 * model.volume_scale)
            edge_weight = np.zeros(n)
            for k in range(3):
                np.add.at(edge_weight, model.prisms[:, k], self.volume_weight)
            self.pair_matrix = self.pair_matrix + _pair_matrix(np.arange(n), 2 * n + np.arange(n), edge_weight,
                                                               model.n_free)

    def add_rhs(self, x, skull, skull_normal, rhs):
        """rhs += weight x each constrained node's projection (x: the free nodes, skull and skull_normal now), and
        the pair, proximal and (implicit_volume) volume terms' right sides."""
        node, normal = self._skull_node, skull_normal[self._skull_node]
        target = x[self.skull_rows]
        height = np.einsum('ij,ij->i', target - skull[node], normal)
        target += np.maximum(self._gap - height, 0.0)[:, None] * normal
        rhs[self.skull_rows] += self.weight * target

        target = x[self.eye_rows].copy()
        offset = target - self._eye_centre
        dist = np.linalg.norm(offset, axis=1)
        inside = (dist < self._eye_radius) & (offset[:, 2] > -0.5 * self._eye_radius)
        scale = self._eye_radius[inside] / np.maximum(dist[inside], 1e-9)
        target[inside] = self._eye_centre[inside] + offset[inside] * scale[:, None]
        rhs[self.eye_rows] += self.weight * target

        target = x[self.lid_rows].copy()
        crossed = (((self._lid_side > 0) & (target[:, 1] < self._lid_line))
                   | ((self._lid_side < 0) & (target[:, 1] > self._lid_line)))
        target[crossed, 1] = self._lid_line[crossed]
        rhs[self.lid_rows] += self.weight * target

        rhs[self.proximal_rows] += self.proximal_weight * x[self.proximal_rows]
        if self.implicit_volume:
            volume_projection_rhs(x, self._prisms, self._rest_volume, self._volume_scale, self.volume_rest_norm,
                                  self.volume_weight, self._n, rhs)

        difference = x[self.pair_upper_rows] - x[self.pair_lower_rows]
        overlap = np.maximum(self._lip_gap - (x[self._upper, 1] - x[self._lower, 1]), 0.0)
        difference[:, 1] += np.tile(overlap, 3)
        np.add.at(rhs, self.pair_upper_rows, self.lip_weight * difference)
        np.add.at(rhs, self.pair_lower_rows, -self.lip_weight * difference)
