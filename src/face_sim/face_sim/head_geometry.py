"""The head around the face mask, built procedurally from config/face/head.yaml: a cranium shell whose
front opening is the face's outer boundary loop (the shell's first ring *is* that loop, so there is no
seam), a hair cap, ears, a neck tube skinned to the neck model's bodies, and a shirt over the shoulders.
Rest geometry only (cm, head frame at rest); the renderer poses and shades it every frame.
"""
from dataclasses import dataclass

import numpy as np


@dataclass
class Part:
    vertices: np.ndarray    # V x 3 rest positions
    triangles: np.ndarray   # T x 3, counter-clockwise seen from outside
    albedo: np.ndarray      # V x 3 in 0..1


@dataclass
class Shell(Part):
    loop: np.ndarray        # face vertex indices of the outer boundary, in order (ring 0)
    column: np.ndarray      # V: the loop position each shell vertex's path starts from
    follow: np.ndarray      # V: share of its loop vertex's motion a shell vertex takes (1 near the face, 0 beyond)
    # `triangles` index the face's vertices (0..n_face-1, ring 0) and then the shell's own (n_face + k)


@dataclass
class Neck(Part):
    weights: np.ndarray     # V x bodies: skinning weights over base, C7 ... C1, skull
    hair: np.ndarray        # V: hair share at the nape


def smoothstep(t):
    t = np.clip(t, 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def _unit(v):
    return v / np.maximum(np.linalg.norm(v, axis=-1, keepdims=True), 1e-12)


def outer_boundary_loop(triangles, start):
    """Ordered vertex loop of the mesh boundary through `start`, walked along the triangles' own edge
    direction (interior on the left seen from outside)."""
    directed = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    key = np.sort(directed, axis=1)
    _, inverse, counts = np.unique(key, axis=0, return_inverse=True, return_counts=True)
    boundary = directed[counts[inverse.ravel()] == 1]
    following = dict(zip(boundary[:, 0].tolist(), boundary[:, 1].tolist()))
    if start not in following:
        raise ValueError(f'vertex {start} is not on the mesh boundary')
    loop = [start]
    while True:
        nxt = following[loop[-1]]
        if nxt == start:
            return np.array(loop)
        if len(loop) > len(following):
            raise ValueError('the boundary through vertex {start} does not close')
        loop.append(nxt)


def _softmin(a, b, k):
    """Smooth minimum of a and b blended over about k."""
    h = np.clip(0.5 + 0.5 * (b - a) / k, 0.0, 1.0)
    return b * (1 - h) + a * h - k * h * (1 - h)


def cranium_radius(directions, cfg):
    """Distance from the shell centre to the head surface along unit `directions`: an ellipsoid with a
    semi-axis per half-axis and a rounded occiput, cut underneath by the floor of the jaw (a plane under
    the chin rising toward the back of the head)."""
    axes = cfg['cranium_semi_axes']
    d = np.atleast_2d(directions)
    ay = np.where(d[:, 1] > 0, axes['up'], axes['down'])
    az = np.where(d[:, 2] > 0, axes['front'], axes['back'])
    r = 1.0 / np.sqrt((d[:, 0] / axes['lateral']) ** 2 + (d[:, 1] / ay) ** 2 + (d[:, 2] / az) ** 2)
    occ = cfg['occiput']
    angle = np.arccos(np.clip(d @ _unit(np.asarray(occ['direction'], float)), -1.0, 1.0))
    r = r + float(occ['bulge_cm']) * np.exp(-(angle / float(occ['width'])) ** 2)
    floor = cfg['jaw_floor']
    # plane y = y0 + slope * (z0 - z) (rises toward the back); distance along d from the centre to it
    centre, (_, y0, z0), slope = np.asarray(cfg['centre'], float), floor['point'], float(floor['slope'])
    gap = centre[1] - (y0 + slope * (z0 - centre[2]))          # centre's height above the plane
    rate = -d[:, 1] - slope * d[:, 2]                          # approach speed toward the plane
    t = np.where(rate > 1e-6, gap / np.maximum(rate, 1e-6), 1e3)
    return _softmin(r, t, float(floor['softness_cm']))


def smooth_noise(points, wavelength_cm, seed, components=12):
    """Deterministic band-limited noise in about -1..1, continuous over space (sum of random plane waves)."""
    rng = np.random.default_rng(seed)
    k = _unit(rng.normal(size=(components, 3))) * (2 * np.pi / wavelength_cm) * rng.uniform(0.7, 1.4, (components, 1))
    phase = rng.uniform(0, 2 * np.pi, components)
    return np.sin(points @ k.T + phase).sum(axis=1) * np.sqrt(2.0 / components)


def hair_share(points, hair_cfg, centre_z, softness_scale=1.0, offset=0.5):
    """0..1 hair cover of rest points from the hairline (height against azimuth about the vertical axis);
    0.5 at the hairline by default (`offset` 1: 0 there, rising over `softness_scale` x the softness)."""
    azimuth = np.degrees(np.arctan2(np.abs(points[:, 0]), points[:, 2] - centre_z))
    line = np.interp(azimuth, hair_cfg['hairline_azimuth_deg'], hair_cfg['hairline_height_cm'])
    return smoothstep((points[:, 1] - line) / (softness_scale * float(hair_cfg['softness_cm'])) + 0.5 - (offset - 0.5))


def _hair_albedo(points, hair, skin, hair_cfg):
    colour = np.asarray(hair_cfg['colour'], float) / 255.0
    strands = 1.0 + float(hair_cfg['noise']) * np.clip(smooth_noise(points, float(hair_cfg['noise_wavelength_cm']), 5), -1.5, 1.5)
    return skin * (1.0 - hair[:, None]) + (colour * strands[:, None]) * hair[:, None]


def build_shell(face_vertices, face_triangles, face_normals, loop_start, seam_albedo, skin, cfg, hair_cfg, loop=None):
    """The cranium shell from the face's outer boundary loop (through `loop_start`; or `loop` itself) to the
    back of the head.  `seam_albedo` (per loop vertex) is the face texture's colour at the loop, into which
    the shell's skin blends."""
    loop = outer_boundary_loop(face_triangles, loop_start) if loop is None else np.asarray(loop)
    n_face, columns, rings = len(face_vertices), len(loop), int(cfg['rings'])
    centre = np.asarray(cfg['centre'], float)
    seam = face_vertices[loop]
    # the face's own slope across its edge: from the inner neighbours out through the loop vertex
    neighbours = [set() for _ in range(n_face)]
    for a, b, c in face_triangles:
        neighbours[a].update((b, c)); neighbours[b].update((a, c)); neighbours[c].update((a, b))
    on_loop = set(loop.tolist())
    outward = np.array([seam[i] - face_vertices[[j for j in neighbours[v] if j not in on_loop]].mean(axis=0)
                        for i, v in enumerate(loop)])
    normal = face_normals[loop]
    outward = _unit(outward - np.einsum('ij,ij->i', outward, normal)[:, None] * normal)
    outward = _unit(_smooth_loop(outward, int(cfg['smoothing_passes'])))   # the boundary zigzags; its slope should not
    u = _unit(seam - centre)
    pole = _unit(np.asarray(cfg['back_pole'], float))
    omega = np.arccos(np.clip(u @ pole, -1.0, 1.0))
    seam_radius = np.linalg.norm(seam - centre, axis=1)
    s = np.arange(1, rings + 1) / (rings + 1.0)                            # path fraction of each ring
    S, Om = s[:, None], omega[None, :]
    directions = (np.sin((1 - S) * Om)[..., None] * u[None] + np.sin(S * Om)[..., None] * pole[None, None]) \
        / np.sin(Om)[..., None]
    directions = _unit(directions)
    target = centre + directions * cranium_radius(directions.reshape(-1, 3), cfg).reshape(rings, columns, 1)
    extrapolated = seam[None] + (S * Om * seam_radius[None, :])[..., None] * outward[None]
    w = smoothstep(S / float(cfg['blend']))[..., None]
    points = (1 - w) * extrapolated + w * target
    # smooth each ring along the loop, more with distance from the face (ring 0 stays the face's own)
    passes = int(cfg['smoothing_passes'])
    for j in range(rings):
        points[j] = _smooth_loop(points[j], min(passes, 2 * (j + 1)))
    points = points.reshape(-1, 3)
    hair = hair_share(points, hair_cfg, centre[2])
    # the cap's thickness starts at the hairline and grows over a wider band than the colour (no ledge)
    thick = hair_share(points, hair_cfg, centre[2], softness_scale=3.0, offset=1.0)
    near = smoothstep(np.repeat(s, columns) / 0.06)                        # no hair thickness on the first rings
    points = points + directions.reshape(-1, 3) * (float(hair_cfg['thickness_cm']) * thick * near)[:, None]
    back = centre + pole * cranium_radius(pole[None], cfg)[0]
    # albedo: the face texture's colour at the seam, blending into plain skin over the first rings, hair
    blend_skin = smoothstep(np.repeat(s, columns) / (2.5 / (rings + 1.0)))[:, None]
    seam_colour = np.tile(seam_albedo, (rings, 1))
    skin_colour = seam_colour * (1 - blend_skin) + skin[None] * blend_skin
    albedo = _hair_albedo(points, hair, skin_colour, hair_cfg)
    # beyond the first `fine_rings` rings every other column is enough (the cranium is smooth; llvmpipe's
    # cost grows with the triangle count)
    fine = int(cfg['fine_rings'])
    if columns % 2:
        raise ValueError(f'the face boundary loop has {columns} vertices; the shell halves it, so it must be even')
    ring_index = np.repeat(np.arange(1, rings + 1), columns)
    col_index = np.tile(np.arange(columns), rings)
    keep = (ring_index <= fine) | (col_index % 2 == 0)
    new_index = np.cumsum(keep) - 1 + n_face
    n_kept = int(keep.sum())
    vertices = np.vstack([points[keep], back])
    albedo = np.vstack([albedo[keep], _hair_albedo(back[None], np.ones(1), skin[None], hair_cfg)])

    def ring(j):
        """Union indices of ring j (0 = the loop, face indices)."""
        if j == 0:
            return loop
        cols = np.arange(columns) if j <= fine else np.arange(0, columns, 2)
        return new_index[(j - 1) * columns + cols]

    tris = []
    for j in range(rings):
        a, d = ring(j), ring(j + 1)
        if len(a) == len(d):
            b, c = np.roll(a, -1), np.roll(d, -1)
            # the loop runs with the face's edges, so the shell takes each edge the other way round
            tris += [np.stack([b, a, d], 1), np.stack([b, d, c], 1)]
        else:                              # full ring a to half ring d
            a0, a1, a2 = a[0::2], a[1::2], np.roll(a[0::2], -1)
            d0, d1 = d, np.roll(d, -1)
            tris += [np.stack([a1, a0, d0], 1), np.stack([a2, a1, d1], 1), np.stack([a1, d0, d1], 1)]
    a = ring(rings)
    tris.append(np.stack([np.roll(a, -1), a, np.full(len(a), n_face + n_kept)], 1))
    follow = np.r_[(1.0 - smoothstep(np.repeat(s, columns) / float(cfg['follow'])))[keep], 0.0]
    column = np.r_[col_index[keep], 0]
    return Shell(vertices, np.concatenate(tris), albedo, loop, column, follow)


def _smooth_loop(values, passes):
    """`passes` of [1/4, 1/2, 1/4] averaging around a closed loop (rows)."""
    values = np.array(values, dtype=np.float64)
    for _ in range(passes):
        values = 0.5 * values + 0.25 * (np.roll(values, 1, axis=0) + np.roll(values, -1, axis=0))
    return values


def _outward_about_axis(vertices, triangles, axis_x, axis_z):
    """Triangles of a tube around a vertical axis, flipped if they face the axis on the whole."""
    a, b, c = (vertices[triangles[:, k]] for k in range(3))
    normal = np.cross(b - a, c - a)
    radial = (a + b + c) / 3.0 - np.array([axis_x, 0.0, axis_z])
    radial[:, 1] = 0.0
    return triangles if np.einsum('ij,ij->i', normal, radial).sum() > 0 else triangles[:, ::-1]


def _closed_surface_triangles(rings, segments, cap_first=None, cap_last=None, offset=0):
    """Quads between consecutive rings of `segments` vertices (ring r at offset + r * segments), wound so
    that a surface whose rings go upward and whose segments go counter-clockwise seen from above faces out."""
    tris = []
    for r in range(rings - 1):
        a = offset + r * segments + np.arange(segments)
        b = offset + r * segments + (np.arange(segments) + 1) % segments
        c, d = b + segments, a + segments
        tris += [np.stack([a, b, c], 1), np.stack([a, c, d], 1)]
    return np.concatenate(tris)


def build_neck(kinematics, cfg, skin, hair_cfg, shell_centre_z):
    """The neck tube around the rest spine of the neck model, with skinning weights over its bodies."""
    rings, segments = int(cfg['rings']), int(cfg['segments'])
    joints = kinematics.rest_positions              # base, C7 ... C1, skull joints (cm)
    base_y = joints[0, 1]
    top = joints[-1, 1] - base_y + float(cfg['top_cm'])
    heights = np.linspace(float(cfg['bottom_cm']), top, rings)
    spine_y = base_y + heights
    spine_z = np.interp(spine_y, joints[1:, 1], joints[1:, 2])
    prof = cfg['profile_height_cm']
    half_width = np.interp(heights, prof, cfg['half_width_cm'])
    front = np.interp(heights, prof, cfg['front_cm'])
    back = np.interp(heights, prof, cfg['back_cm'])
    phi = 2 * np.pi * np.arange(segments) / segments                       # 0 = front, + toward the left (+x)
    sin, cos = np.sin(phi)[None], np.cos(phi)[None]
    depth = np.where(cos > 0, front[:, None], back[:, None])
    points = np.stack([half_width[:, None] * sin + 0 * cos, np.repeat(spine_y[:, None], segments, 1),
                       spine_z[:, None] + depth * cos], -1).reshape(-1, 3)
    tris = _outward_about_axis(points, _closed_surface_triangles(rings, segments), 0.0, float(np.mean(spine_z)))
    # skinning: body k (1..7 = C7..C1) spans joint k to joint k+1; base below joint 1, skull above the last
    y = points[:, 1]
    bodies = len(joints)
    mids = np.empty(bodies)
    mids[1:-1] = 0.5 * (joints[1:-1, 1] + joints[2:, 1])
    blend = float(cfg['skin_blend_cm'])
    mids[0] = joints[1, 1] - blend
    mids[-1] = joints[-1, 1] + blend
    weights = np.zeros((len(points), bodies))
    for k in range(bodies):
        lo = mids[k - 1] if k else -np.inf
        hi = mids[k + 1] if k < bodies - 1 else np.inf
        rise = np.clip((y - lo) / max(mids[k] - lo, 1e-6), 0, 1) if k else np.ones_like(y)
        fall = np.clip((hi - y) / max(hi - mids[k], 1e-6), 0, 1) if k < bodies - 1 else np.ones_like(y)
        weights[:, k] = np.where(y < mids[k], rise, fall)
    weights /= weights.sum(axis=1, keepdims=True)
    hair = hair_share(points, hair_cfg, shell_centre_z)
    albedo = _hair_albedo(points, hair, np.tile(skin, (len(points), 1)), hair_cfg)
    return Neck(points, tris, albedo, weights, hair)


def build_torso(kinematics, cfg):
    """A shirt over the shoulders and the top of the chest, fixed to the neck model's base."""
    base = kinematics.rest_positions[0]
    segments = int(cfg['segments'])
    phi = 2 * np.pi * np.arange(segments) / segments
    sin, cos = np.sin(phi), np.cos(phi)
    rings = []

    def section(dy, w, f, b, n, dip=0.0):
        e = 2.0 / n
        x = w * np.sign(sin) * np.abs(sin) ** e
        z = np.where(cos > 0, f, b) * np.sign(cos) * np.abs(cos) ** e
        y = base[1] + dy - dip * np.maximum(cos, 0.0) ** 2
        return np.stack([x, np.full(segments, 0.0) + y, base[2] + float(cfg['centre_z_cm']) + z], 1)

    h, w, f, b, n = (np.asarray(cfg[k], float) for k in ('height_cm', 'half_width_cm', 'front_cm', 'back_cm', 'exponent'))
    t = float(cfg['collar_thickness_cm'])
    dip = float(cfg['neckline_dip_cm'])
    # inside of the collar (down into the shirt), its rim, then the outside from the collar downward
    rings.append(section(h[0] - 1.5, w[0] - t, f[0] - t, b[0] - t, n[0], dip))
    rings.append(section(h[0] + 0.05, w[0] - t, f[0] - t, b[0] - t, n[0], dip))
    for k in range(len(h)):
        rings.append(section(h[k], w[k], f[k], b[k], n[k], dip if k == 0 else 0.0))
    points = np.vstack(rings[::-1])                   # bottom to top
    tris = _outward_about_axis(points, _closed_surface_triangles(len(rings), segments), 0.0,
                               base[2] + float(cfg['centre_z_cm']))
    albedo = np.tile(np.asarray(cfg['colour'], float) / 255.0, (len(points), 1))
    return Part(points, tris, albedo)


def build_ear(cfg, side=1.0, radial=5, around=16):
    """A closed ear (helix rim, antihelix, concha bowl on the outer face; a flat back), left ear for side
    +1, mirrored for -1.  Returns the Part and a 0..1 cavity shade per vertex."""
    H, W, T = float(cfg['height_cm']) / 2, float(cfg['width_cm']) / 2, float(cfg['thickness_cm'])
    theta = 2 * np.pi * np.arange(around) / around
    rho = np.linspace(0.0, 1.0, radial + 1)[1:]
    R, TH = np.meshgrid(rho, theta, indexing='ij')
    lower = np.minimum(np.sin(TH), 0.0)
    v = R * W * np.cos(TH) * (1.0 - 0.3 * lower ** 2)     # backward; the lobe is narrower
    u = R * H * np.sin(TH)                               # upward
    front = (float(cfg['rim_height_cm']) * np.exp(-((R - 0.87) / 0.1) ** 2) + 0.12 * np.exp(-((R - 0.6) / 0.09) ** 2)
             - float(cfg['bowl_depth_cm']) * np.exp(-(R / 0.42) ** 2) + 0.5 * T)
    backside = -0.5 * T * (1.0 - R ** 4)
    rim = np.stack([1.04 * W * np.cos(theta) * (1.0 - 0.3 * np.minimum(np.sin(theta), 0) ** 2),
                    1.04 * H * np.sin(theta), np.full(around, 0.25 * T)], 1)
    f_pts = np.stack([v, u, front], -1).reshape(-1, 3)
    b_pts = np.stack([v, u, backside], -1).reshape(-1, 3)
    centre_f = np.array([[0.0, 0.0, 0.5 * T - float(cfg['bowl_depth_cm'])]])
    centre_b = np.array([[0.0, 0.0, -0.5 * T]])
    # layout: front centre, front rings, rim, back rings (outer to inner), back centre
    pts = np.vstack([centre_f, f_pts, rim, b_pts.reshape(radial, around, 3)[::-1].reshape(-1, 3), centre_b])
    shade = np.r_[0.6, (1.0 - 0.4 * np.exp(-(R / 0.5) ** 2)).ravel(), np.full(around, 0.95),
                  np.full(radial * around, 0.8), 0.8]
    rings_total = 2 * radial + 1
    # fans wound against the first ring's quads and with the last ring's, so the whole surface is consistent
    tris = [_fan(0, 1, around, outward=False)]
    tris.append(_closed_surface_triangles(rings_total, around, offset=1))
    tris.append(_fan(len(pts) - 1, 1 + (rings_total - 1) * around, around, outward=True))
    tris = np.concatenate(tris)
    # local (v back, u up, w out) -> head frame for the left ear, tilted back and flared
    tilt, flare = np.radians(float(cfg['tilt_deg'])), np.radians(float(cfg['flare_deg']))
    e_v, e_u, e_w = np.array([0, 0, -1.0]), np.array([0, 1.0, 0]), np.array([1.0, 0, 0])
    ct, st = np.cos(tilt), np.sin(tilt)
    e_u, e_v = ct * e_u + st * e_v, ct * e_v - st * e_u
    cf, sf = np.cos(flare), np.sin(flare)
    e_v, e_w = cf * e_v + sf * e_w, cf * e_w - sf * e_v
    local = pts @ np.stack([e_v, e_u, e_w])
    vertices = local + np.asarray(cfg['centre'], float)
    if _winding_inward(vertices, tris):
        tris = tris[:, ::-1]
    if side < 0:
        vertices = vertices * np.array([-1.0, 1.0, 1.0])
        tris = tris[:, ::-1]
    albedo = np.tile(np.asarray(cfg['colour'], float) / 255.0, (len(vertices), 1)) * shade[:, None]
    return Part(vertices, tris, albedo)


def _fan(centre, first, count, outward):
    ring = first + np.arange(count)
    nxt = first + (np.arange(count) + 1) % count
    tri = np.stack([np.full(count, centre), ring, nxt], 1)
    return tri if outward else tri[:, ::-1]


def _winding_inward(vertices, triangles):
    """True when the triangles' normals point into the closed surface on the whole (signed volume < 0)."""
    a, b, c = (vertices[triangles[:, k]] for k in range(3))
    return float(np.einsum('ij,ij->i', a, np.cross(b - a, c - a)).sum()) < 0


def build_backdrop(cfg, camera_distance, yfov_deg, aspect, target):
    """A wall behind the subject: a grid facing the camera, brighter at the top."""
    z = -float(cfg['distance_cm'])
    reach = (camera_distance - z) * np.tan(np.radians(yfov_deg) / 2) * 1.3
    ys = np.linspace(-reach, reach, 7) + target[1]
    xs = np.linspace(-reach * aspect, reach * aspect, 3) + target[0]
    X, Y = np.meshgrid(xs, ys)
    vertices = np.stack([X.ravel(), Y.ravel(), np.full(X.size, z)], 1)
    t = smoothstep((Y.ravel() - ys[0]) / (ys[-1] - ys[0]))[:, None]
    albedo = (np.asarray(cfg['bottom'], float) * (1 - t) + np.asarray(cfg['top'], float) * t) / 255.0
    cols = len(xs)
    tris = []
    for r in range(len(ys) - 1):
        for c in range(cols - 1):
            a = r * cols + c
            tris += [[a, a + 1, a + cols + 1], [a, a + cols + 1, a + cols]]
    return Part(vertices, np.array(tris), albedo)


def uv_sphere(radius, rings, segments):
    """(points, unit normals, outward triangles) of a UV sphere with its poles on the z axis."""
    theta = np.linspace(0, np.pi, rings + 1)
    phi = np.linspace(0, 2 * np.pi, segments + 1)
    t, p = np.meshgrid(theta, phi, indexing='ij')
    unit = np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], -1).reshape(-1, 3)
    faces = []
    for i in range(rings):
        for j in range(segments):
            a = i * (segments + 1) + j
            b = a + segments + 1
            faces += [[a, b, a + 1], [a + 1, b, b + 1]]
    return unit * radius, unit, np.array(faces)
