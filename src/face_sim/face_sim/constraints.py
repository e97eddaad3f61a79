"""Hard constraints applied after each global solve of the face (numba): skull non-penetration per layer,
eyelids that do not cross their closing line, eyeball non-penetration."""
import numba
import numpy as np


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
