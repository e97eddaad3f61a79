"""Right-hand sides of the face's local/global solve (numba): uni-axial springs (A.5), the epidermis
membrane term, muscle forces (A.6) and volume preservation, each accumulated into `rhs` in place."""
import numba
import numpy as np


@numba.njit(cache=True, nogil=True)
def spring_rhs(x_all, spring_i, spring_j, stiffness, rest, n_free, rhs):
    """Local step: project every spring onto its rest length, accumulate k * d into the right-hand side
    (and k * x_j for springs to fixed skull nodes)."""
    for s in range(len(spring_i)):
        i = spring_i[s]
        j = spring_j[s]
        dx = x_all[i, 0] - x_all[j, 0]
        dy = x_all[i, 1] - x_all[j, 1]
        dz = x_all[i, 2] - x_all[j, 2]
        length = np.sqrt(dx * dx + dy * dy + dz * dz)
        f = stiffness[s] * rest[s] / max(length, 1e-9)
        rhs[i, 0] += f * dx
        rhs[i, 1] += f * dy
        rhs[i, 2] += f * dz
        if j < n_free:
            rhs[j, 0] -= f * dx
            rhs[j, 1] -= f * dy
            rhs[j, 2] -= f * dz
        else:
            k = stiffness[s]
            rhs[i, 0] += k * x_all[j, 0]
            rhs[i, 1] += k * x_all[j, 1]
            rhs[i, 2] += k * x_all[j, 2]


@numba.njit(cache=True, nogil=True, inline='always')
def tangent_frame(n0, n1, n2):
    """Unit tangents (t1, t2) perpendicular to the unit normal n, t1 from the axis least along n."""
    if abs(n0) < 0.9:
        t1x, t1y, t1z = 1.0 - n0 * n0, -n0 * n1, -n0 * n2
    else:
        t1x, t1y, t1z = -n1 * n0, 1.0 - n1 * n1, -n1 * n2
    norm = np.sqrt(t1x * t1x + t1y * t1y + t1z * t1z)
    t1x /= norm; t1y /= norm; t1z /= norm
    return t1x, t1y, t1z, n1 * t1z - n2 * t1y, n2 * t1x - n0 * t1z, n0 * t1y - n1 * t1x


@numba.njit(cache=True, nogil=True)
def membrane_rhs(x, triangles, rest_2d_inv, rest_2d, reference_normal, weight, rhs):
    """Epidermis membrane term (projective dynamics triangle strain, Bouaziz et al. 2014): each
    triangle's edges are projected onto the closest rotation of their rest shape in the plane normal to a
    reference direction; the rotation is proper, so the target is never an inverted triangle."""
    for t in range(len(triangles)):
        a, b, c = triangles[t, 0], triangles[t, 1], triangles[t, 2]
        n0, n1, n2 = reference_normal[t, 0], reference_normal[t, 1], reference_normal[t, 2]
        t1x, t1y, t1z, t2x, t2y, t2z = tangent_frame(n0, n1, n2)
        e1x, e1y, e1z = x[b, 0] - x[a, 0], x[b, 1] - x[a, 1], x[b, 2] - x[a, 2]
        e2x, e2y, e2z = x[c, 0] - x[a, 0], x[c, 1] - x[a, 1], x[c, 2] - x[a, 2]
        # current edges in the tangent frame: 2 x 2 matrix [[u1, u2], [v1, v2]]
        u1 = e1x * t1x + e1y * t1y + e1z * t1z
        v1 = e1x * t2x + e1y * t2y + e1z * t2z
        u2 = e2x * t1x + e2y * t1y + e2z * t1z
        v2 = e2x * t2x + e2y * t2y + e2z * t2z
        m = rest_2d_inv[t]
        f00 = u1 * m[0, 0] + u2 * m[1, 0]
        f01 = u1 * m[0, 1] + u2 * m[1, 1]
        f10 = v1 * m[0, 0] + v2 * m[1, 0]
        f11 = v1 * m[0, 1] + v2 * m[1, 1]
        # closest proper 2D rotation to F: the unit vector along (f00 + f11, f10 - f01)
        rc, rs = f00 + f11, f10 - f01
        rn = np.sqrt(rc * rc + rs * rs)
        if rn > 1e-300:
            co, si = rc / rn, rs / rn
        else:
            co, si = 1.0, 0.0
        w = weight[t]
        for k in range(3):
            if k == 0:
                i, j, ru, rv = a, b, rest_2d[t, 0, 0], rest_2d[t, 0, 1]
            elif k == 1:
                i, j, ru, rv = b, c, rest_2d[t, 1, 0], rest_2d[t, 1, 1]
            else:
                i, j, ru, rv = c, a, rest_2d[t, 2, 0], rest_2d[t, 2, 1]
            du = co * ru - si * rv
            dv = si * ru + co * rv
            # edge target (x_j - x_i) = du * t1 + dv * t2 plus the current normal component
            ex = x[j, 0] - x[i, 0]
            ey = x[j, 1] - x[i, 1]
            ez = x[j, 2] - x[i, 2]
            hn = ex * n0 + ey * n1 + ez * n2
            dx = du * t1x + dv * t2x + hn * n0
            dy = du * t1y + dv * t2y + hn * n1
            dz = du * t1z + dv * t2z + hn * n2
            rhs[j, 0] += w * dx
            rhs[j, 1] += w * dy
            rhs[j, 2] += w * dz
            rhs[i, 0] -= w * dx
            rhs[i, 1] -= w * dy
            rhs[i, 2] -= w * dz


@numba.njit(cache=True, nogil=True)
def muscle_rhs(x, activation, kind, force, point, pull, scale, rows, nodes, weights, layer_share, n_surface, rhs):
    """Muscle forces: mimetic muscles insert into the dermis, so each zone node's force is shared over
    its three layers (`layer_share`, epidermis..fascia); this keeps the thin lip tissue from shearing
    its layers past each other (inside-out prisms) under strong lip muscles."""
    for e in range(len(rows) * 3):
        layer = e % 3
        e3 = e // 3
        m = rows[e3]
        a = activation[m]
        if a <= 0.0 or layer_share[layer] <= 0.0:
            continue
        i = layer * n_surface + nodes[e3]
        g = a * force[m] * weights[e3] * layer_share[layer]
        dx = point[m, 0] - x[i, 0]
        dy = point[m, 1] - x[i, 1]
        dz = point[m, 2] - x[i, 2]
        if kind[m] == 0:
            norm = np.sqrt(dx * dx + dy * dy + dz * dz)
            g /= max(norm, 1e-9)
            rhs[i, 0] += g * dx
            rhs[i, 1] += g * dy
            rhs[i, 2] += g * dz
        else:
            # toward the centre (weighted per axis), saturating within `scale` of it so the
            # explicit force stays Lipschitz and the fixed-point iteration stable
            px = pull[m, 0] * dx
            py = pull[m, 1] * dy
            pz = pull[m, 2] * dz
            g /= np.sqrt(px * px + py * py + pz * pz + scale[m] * scale[m])
            rhs[i, 0] += g * px
            rhs[i, 1] += g * py
            rhs[i, 2] += g * pz


@numba.njit(cache=True, nogil=True, inline='always')
def push_apart(rhs, top, bottom, fx, fy, fz):
    """rhs[top] += f, rhs[bottom] -= f: a push along a prism's vertical edge, epidermis node up, fascia node down."""
    rhs[top, 0] += fx
    rhs[top, 1] += fy
    rhs[top, 2] += fz
    rhs[bottom, 0] -= fx
    rhs[bottom, 1] -= fy
    rhs[bottom, 2] -= fz


@numba.njit(cache=True, nogil=True, inline='always')
def prism_normal_and_volume(x, a, b, c, fo):
    """The prism over surface triangle (a, b, c), epidermis node v to fascia node fo + v: its two triangles'
    area vectors (twice their areas) summed, n, and its volume n . (mean vertical edge) / 4."""
    e1x, e1y, e1z = x[b, 0] - x[a, 0], x[b, 1] - x[a, 1], x[b, 2] - x[a, 2]
    e2x, e2y, e2z = x[c, 0] - x[a, 0], x[c, 1] - x[a, 1], x[c, 2] - x[a, 2]
    nx = e1y * e2z - e1z * e2y
    ny = e1z * e2x - e1x * e2z
    nz = e1x * e2y - e1y * e2x
    f1x, f1y, f1z = x[fo + b, 0] - x[fo + a, 0], x[fo + b, 1] - x[fo + a, 1], x[fo + b, 2] - x[fo + a, 2]
    f2x, f2y, f2z = x[fo + c, 0] - x[fo + a, 0], x[fo + c, 1] - x[fo + a, 1], x[fo + c, 2] - x[fo + a, 2]
    nx += f1y * f2z - f1z * f2y
    ny += f1z * f2x - f1x * f2z
    nz += f1x * f2y - f1y * f2x
    hx = (x[a, 0] + x[b, 0] + x[c, 0] - x[fo + a, 0] - x[fo + b, 0] - x[fo + c, 0]) / 3.0
    hy = (x[a, 1] + x[b, 1] + x[c, 1] - x[fo + a, 1] - x[fo + b, 1] - x[fo + c, 1]) / 3.0
    hz = (x[a, 2] + x[b, 2] + x[c, 2] - x[fo + a, 2] - x[fo + b, 2] - x[fo + c, 2]) / 3.0
    return nx, ny, nz, 0.25 * (nx * hx + ny * hy + nz * hz)


@numba.njit(cache=True, nogil=True)
def volume_rhs(x, prisms, rest_volume, volume_scale, stiffness, n_surface, rhs):
    """Volume preservation: each prism (a surface triangle from epidermis down to fascia) whose volume
    changed is pushed back along its normal, epidermis nodes one way and fascia nodes the other."""
    fo = 2 * n_surface
    for t in range(len(prisms)):
        a, b, c = prisms[t, 0], prisms[t, 1], prisms[t, 2]
        nx, ny, nz, volume = prism_normal_and_volume(x, a, b, c, fo)
        norm = np.sqrt(nx * nx + ny * ny + nz * nz)
        # relative volume change, bounded so a badly distorted prism cannot blow up
        g = stiffness * min(max((rest_volume[t] - volume) / volume_scale[t], -1.0), 1.0) / max(norm, 1e-12) / 3.0
        for v in (a, b, c):
            push_apart(rhs, v, fo + v, g * nx, g * ny, g * nz)


@numba.njit(cache=True, nogil=True)
def volume_projection_rhs(x, prisms, rest_volume, volume_scale, rest_norm, weight, n_surface, rhs):
    """Volume preservation as a projective-dynamics term, the implicit form of `volume_rhs`: each prism's
    three vertical edges (epidermis node minus fascia node) are projected onto edges lengthened by the same s
    along the prism's present normal, s the thickness that restores its volume at its rest area, and
    weight x the projected edge goes into the right-hand side; the weight sits in the matrix on each edge's
    two nodes (ConstraintTerms).  At a fixed point it pushes as `volume_rhs` does; the volume change is bounded
    as there."""
    fo = 2 * n_surface
    for t in range(len(prisms)):
        a, b, c = prisms[t, 0], prisms[t, 1], prisms[t, 2]
        nx, ny, nz, volume = prism_normal_and_volume(x, a, b, c, fo)
        norm = max(np.sqrt(nx * nx + ny * ny + nz * nz), 1e-12)
        # volume = |n| / 4 x the mean edge along n, so lengthening every edge by s adds |n| s / 4; s is taken at
        # the rest |n| (with the present |n| a settle's target moved with the area, and 3 of 100 settles cycled)
        change = min(max(rest_volume[t] - volume, -volume_scale[t]), volume_scale[t])
        s = 4.0 * change / rest_norm[t] / norm
        w = weight[t]
        for v in (a, b, c):
            push_apart(rhs, v, fo + v, w * (x[v, 0] - x[fo + v, 0] + s * nx), w * (x[v, 1] - x[fo + v, 1] + s * ny),
                       w * (x[v, 2] - x[fo + v, 2] + s * nz))
