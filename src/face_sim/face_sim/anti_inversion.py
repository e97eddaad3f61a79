"""Anti-inversion projections of the face (numba, position-based strain limiting): epidermis and deeper
triangles kept from folding, prisms (epidermis over fascia) kept from turning inside out, and the per-node
limit ratios that the pass of the surface shown reads (see FaceModel._show)."""
import numba
import numpy as np

from .tissue_forces import tangent_frame


FULL_SWEEP_EVERY = 10


@numba.njit(cache=True, nogil=True)
def anti_invert(x, triangles, reference_normal, rest_2d, rest_area, min_ratio, release, sweeps, node_normal,
                 rest_thickness, min_thickness, max_shear, n_surface):
    """Anti-inversion projection (position-based strain limiting): (1) a triangle whose signed area about
    its reference normal drops below `min_ratio` x rest is moved, in its tangent plane, toward the closest
    proper rotation of its rest shape about its centroid (normal components kept) until its area is
    `release` x that limit; Gauss-Seidel sweeps settle neighbours; (0, first) each epidermis node is kept
    `min_thickness` x its rest depth above its fascia node along the surface normal and slides over it by
    at most `max_shear` x that depth, so no prism turns inside out (min_thickness <= -1 skips this part).
    Returns fixes made."""
    fixes = 0
    fo = 2 * n_surface
    for i in range(n_surface):
        nx, ny, nz = node_normal[i, 0], node_normal[i, 1], node_normal[i, 2]
        h = (x[i, 0] - x[fo + i, 0]) * nx + (x[i, 1] - x[fo + i, 1]) * ny + (x[i, 2] - x[fo + i, 2]) * nz
        need = min_thickness * rest_thickness[i]
        if h < need:
            d = 0.5 * (need - h)
            x[i, 0] += d * nx; x[i, 1] += d * ny; x[i, 2] += d * nz
            x[fo + i, 0] -= d * nx; x[fo + i, 1] -= d * ny; x[fo + i, 2] -= d * nz
            h = need
            fixes += 1
        # shear limit: the skin slides over the fascia by at most max_shear x its rest depth
        tx = x[i, 0] - x[fo + i, 0] - h * nx
        ty = x[i, 1] - x[fo + i, 1] - h * ny
        tz = x[i, 2] - x[fo + i, 2] - h * nz
        shear = np.sqrt(tx * tx + ty * ty + tz * tz)
        limit = max_shear * rest_thickness[i]
        if shear > limit and min_thickness > -1.0:
            f = 0.5 * (shear - limit) / shear
            x[i, 0] -= f * tx; x[i, 1] -= f * ty; x[i, 2] -= f * tz
            x[fo + i, 0] += f * tx; x[fo + i, 1] += f * ty; x[fo + i, 2] += f * tz
            fixes += 1
    # Gauss-Seidel sweeps: a sweep over every triangle, then sweeps over the ones found folded so far,
    # with another full sweep every FULL_SWEEP_EVERY sweeps or when the folded ones all pass
    n_tri = len(triangles)
    seen = np.zeros(n_tri, dtype=np.bool_)
    active = np.empty(n_tri, dtype=np.int64)
    n_active = 0
    full = True
    p = np.empty((3, 2))        # per-triangle scratch: rest corners, current corners, corner moves
    q = np.empty((3, 2))
    g = np.empty((3, 2))
    release_ratio = min(release * min_ratio, 1.0)
    for sweep in range(sweeps):
        changed = 0
        full = full or sweep % FULL_SWEEP_EVERY == 0
        for k in range(n_tri if full else n_active):
            t = k if full else active[k]
            a, b, c = triangles[t, 0], triangles[t, 1], triangles[t, 2]
            n0, n1, n2 = reference_normal[t, 0], reference_normal[t, 1], reference_normal[t, 2]
            e1x = x[b, 0] - x[a, 0]; e1y = x[b, 1] - x[a, 1]; e1z = x[b, 2] - x[a, 2]
            e2x = x[c, 0] - x[a, 0]; e2y = x[c, 1] - x[a, 1]; e2z = x[c, 2] - x[a, 2]
            area = 0.5 * ((e1y * e2z - e1z * e2y) * n0 + (e1z * e2x - e1x * e2z) * n1 + (e1x * e2y - e1y * e2x) * n2)
            if area >= min_ratio * rest_area[t]:
                continue
            changed += 1
            if not seen[t]:
                seen[t] = True
                active[n_active] = t
                n_active += 1
            t1x, t1y, t1z, t2x, t2y, t2z = tangent_frame(n0, n1, n2)
            # rest vertex positions in 2D relative to vertex a: 0, e1, -e3 (rest_2d rows are edges ab, bc, ca)
            p[0, 0] = 0.0; p[0, 1] = 0.0
            p[1, 0] = rest_2d[t, 0, 0]; p[1, 1] = rest_2d[t, 0, 1]
            p[2, 0] = -rest_2d[t, 2, 0]; p[2, 1] = -rest_2d[t, 2, 1]
            pcu = (p[0, 0] + p[1, 0] + p[2, 0]) / 3.0
            pcv = (p[0, 1] + p[1, 1] + p[2, 1]) / 3.0
            cx = (x[a, 0] + x[b, 0] + x[c, 0]) / 3.0
            cy = (x[a, 1] + x[b, 1] + x[c, 1]) / 3.0
            cz = (x[a, 2] + x[b, 2] + x[c, 2]) / 3.0
            # current positions in 2D about the centroid; best rotation (2D Procrustes)
            s00 = 0.0; s01 = 0.0
            vs = (a, b, c)
            for k in range(3):
                v = vs[k]
                dx = x[v, 0] - cx; dy = x[v, 1] - cy; dz = x[v, 2] - cz
                q[k, 0] = dx * t1x + dy * t1y + dz * t1z
                q[k, 1] = dx * t2x + dy * t2y + dz * t2z
                ru = p[k, 0] - pcu; rv = p[k, 1] - pcv
                s00 += ru * q[k, 0] + rv * q[k, 1]
                s01 += ru * q[k, 1] - rv * q[k, 0]
            ang = np.arctan2(s01, s00)
            co, si = np.cos(ang), np.sin(ang)
            # move toward that target only as far as the area needs (to `release` x the limit): a full
            # reset is a jump that the next global solve undoes, and the two never settle
            for k in range(3):
                ru = p[k, 0] - pcu; rv = p[k, 1] - pcv
                g[k, 0] = co * ru - si * rv - q[k, 0]
                g[k, 1] = si * ru + co * rv - q[k, 1]
            e1u, e1v = q[1, 0] - q[0, 0], q[1, 1] - q[0, 1]
            e2u, e2v = q[2, 0] - q[0, 0], q[2, 1] - q[0, 1]
            d1u, d1v = g[1, 0] - g[0, 0], g[1, 1] - g[0, 1]
            d2u, d2v = g[2, 0] - g[0, 0], g[2, 1] - g[0, 1]
            # 2 x area along the blend: c0 + c1 s + c2 s^2, s in [0, 1]
            c0 = e1u * e2v - e1v * e2u - 2.0 * release_ratio * rest_area[t]
            c1 = e1u * d2v - e1v * d2u + d1u * e2v - d1v * e2u
            c2 = d1u * d2v - d1v * d2u
            s = 1.0
            if abs(c2) > 1e-14:
                disc = c1 * c1 - 4.0 * c2 * c0
                if disc >= 0.0:
                    root = np.sqrt(disc)
                    for cand in ((-c1 - root) / (2.0 * c2), (-c1 + root) / (2.0 * c2)):
                        if 0.0 < cand < s:
                            s = cand
            elif abs(c1) > 1e-14 and 0.0 < -c0 / c1 < 1.0:
                s = -c0 / c1
            for k in range(3):
                v = vs[k]
                du = s * g[k, 0]
                dv = s * g[k, 1]
                x[v, 0] += du * t1x + dv * t2x
                x[v, 1] += du * t1y + dv * t2y
                x[v, 2] += du * t1z + dv * t2z
        fixes += changed
        if changed == 0:
            if full:
                break
            full = True
        else:
            full = False
    return fixes


@numba.njit(cache=True, nogil=True)
def prism_fix(x, prisms, checked, reference_normal, rest_volume, rest_rate, min_ratio, sweeps, max_step, n_surface,
               along_area):
    """A checked prism (epidermis triangle over its fascia triangle) whose volume fell below `min_ratio` x
    rest is re-inflated: its epidermis corners move out and its fascia corners in along the triangle's
    reference normal (rigid translations, so neither triangle changes shape), at most `max_step`.  A prism
    turned too far from that normal for this to help is skipped, or, with `along_area`, moved the same way
    along the sum of its two triangles' area vectors, the direction in which its volume grows fastest."""
    fo = 2 * n_surface
    fixes = 0
    for sweep in range(sweeps):
        changed = 0
        for t in range(len(prisms)):
            if not checked[t]:
                continue
            a, b, c = prisms[t, 0], prisms[t, 1], prisms[t, 2]
            e1x, e1y, e1z = x[b, 0] - x[a, 0], x[b, 1] - x[a, 1], x[b, 2] - x[a, 2]
            e2x, e2y, e2z = x[c, 0] - x[a, 0], x[c, 1] - x[a, 1], x[c, 2] - x[a, 2]
            f1x, f1y, f1z = x[fo + b, 0] - x[fo + a, 0], x[fo + b, 1] - x[fo + a, 1], x[fo + b, 2] - x[fo + a, 2]
            f2x, f2y, f2z = x[fo + c, 0] - x[fo + a, 0], x[fo + c, 1] - x[fo + a, 1], x[fo + c, 2] - x[fo + a, 2]
            # volume = (s . h) / 4, s the sum of the two triangles' doubled area vectors, h the centroid offset
            sx = e1y * e2z - e1z * e2y + f1y * f2z - f1z * f2y
            sy = e1z * e2x - e1x * e2z + f1z * f2x - f1x * f2z
            sz = e1x * e2y - e1y * e2x + f1x * f2y - f1y * f2x
            hx = (x[a, 0] + x[b, 0] + x[c, 0] - x[fo + a, 0] - x[fo + b, 0] - x[fo + c, 0]) / 3.0
            hy = (x[a, 1] + x[b, 1] + x[c, 1] - x[fo + a, 1] - x[fo + b, 1] - x[fo + c, 1]) / 3.0
            hz = (x[a, 2] + x[b, 2] + x[c, 2] - x[fo + a, 2] - x[fo + b, 2] - x[fo + c, 2]) / 3.0
            volume = 0.25 * (sx * hx + sy * hy + sz * hz)
            target = min_ratio * rest_volume[t]
            if volume >= target:
                continue
            if along_area:
                norm = np.sqrt(sx * sx + sy * sy + sz * sz)
                if norm < 1e-12:
                    continue
                ux, uy, uz, rate = sx / norm, sy / norm, sz / norm, 0.5 * norm
            else:
                ux, uy, uz = reference_normal[t, 0], reference_normal[t, 1], reference_normal[t, 2]
                rate = 0.5 * (sx * ux + sy * uy + sz * uz)     # volume gained per unit of (two-sided) move
                if rate < 0.25 * rest_rate[t]:                  # too tilted for a move along the normal to help
                    continue
            d = min((target - volume) / rate * 1.05, max_step)    # bounded: a nearly flat prism cannot explode
            for v in (a, b, c):
                x[v, 0] += d * ux; x[v, 1] += d * uy; x[v, 2] += d * uz
                x[fo + v, 0] -= d * ux; x[fo + v, 1] -= d * uy; x[fo + v, 2] -= d * uz
            changed += 1
        fixes += changed
        if changed == 0:
            break
    return fixes


@numba.njit(cache=True, nogil=True)
def node_limit_ratio(x, triangles, reference_normal, layer_rest_area, checked, rest_volume, limit, n_surface):
    """Per surface node, the smallest ratio over the elements it belongs to (its triangle in each of the
    three layers, and the prism a checked triangle spans) of that element's signed area or volume to
    `limit` x rest: below 1, the shown pass must fix it."""
    ratio = np.full(n_surface, np.inf)
    fo = 2 * n_surface
    for t in range(len(triangles)):
        a, b, c = triangles[t, 0], triangles[t, 1], triangles[t, 2]
        nx, ny, nz = reference_normal[t, 0], reference_normal[t, 1], reference_normal[t, 2]
        for layer in range(3):
            o = layer * n_surface
            e1x, e1y, e1z = x[o + b, 0] - x[o + a, 0], x[o + b, 1] - x[o + a, 1], x[o + b, 2] - x[o + a, 2]
            e2x, e2y, e2z = x[o + c, 0] - x[o + a, 0], x[o + c, 1] - x[o + a, 1], x[o + c, 2] - x[o + a, 2]
            area = 0.5 * ((e1y * e2z - e1z * e2y) * nx + (e1z * e2x - e1x * e2z) * ny + (e1x * e2y - e1y * e2x) * nz)
            r = area / (limit * layer_rest_area[layer, t])
            for v in (a, b, c):
                if r < ratio[v]:
                    ratio[v] = r
        if checked[t]:      # the prism's volume, as in prism_fix
            volume = 0.0
            for d in range(3):
                d1, d2 = (d + 1) % 3, (d + 2) % 3
                s = ((x[b, d1] - x[a, d1]) * (x[c, d2] - x[a, d2]) - (x[b, d2] - x[a, d2]) * (x[c, d1] - x[a, d1])
                     + (x[fo + b, d1] - x[fo + a, d1]) * (x[fo + c, d2] - x[fo + a, d2])
                     - (x[fo + b, d2] - x[fo + a, d2]) * (x[fo + c, d1] - x[fo + a, d1]))
                h = (x[a, d] + x[b, d] + x[c, d] - x[fo + a, d] - x[fo + b, d] - x[fo + c, d]) / 3.0
                volume += s * h
            r = 0.25 * volume / (limit * rest_volume[t])
            for v in (a, b, c):
                if r < ratio[v]:
                    ratio[v] = r
    return ratio
