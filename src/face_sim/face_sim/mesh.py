"""The face surface: MediaPipe's canonical face mesh decoded from the model bundle, opened at the eyes
and mouth and subdivided; units are centimetres (the bundle's own), head frame x right, y up, z forward.

The first 468 vertices of every mesh built here are the canonical landmarks, in landmark order, so a
detector's landmark i can be compared with vertex i directly.
"""
import os
import zipfile
from dataclasses import dataclass

import numpy as np

# Landmark contours (MediaPipe FaceMesh topology); LEFT/RIGHT are the subject's (left = +x).  The triangles whose three corners all lie on one
# of these closed contours are the 14 + 14 eye triangles and the 18 mouth triangles.
RIGHT_EYE = [33, 7, 163, 144, 145, 153, 154, 155, 133, 173, 157, 158, 159, 160, 161, 246]
LEFT_EYE = [263, 249, 390, 373, 374, 380, 381, 382, 362, 398, 384, 385, 386, 387, 388, 466]
INNER_LIPS = [78, 95, 88, 178, 87, 14, 317, 402, 318, 324, 308, 415, 310, 311, 312, 13, 82, 81, 80, 191]
UPPER_INNER_LIP = [191, 80, 81, 82, 13, 312, 311, 310, 415]
LOWER_INNER_LIP = [95, 88, 178, 87, 14, 317, 402, 318, 324]
MOUTH_CORNERS = [61, 291]     # the commissures on the outer lip contour (right, left)
OUTER_LIPS = [61, 146, 91, 181, 84, 17, 314, 405, 321, 375, 291, 409, 270, 269, 267, 0, 37, 39, 40, 185]
RIGHT_BROW = [46, 53, 52, 65, 55, 107, 66, 105, 63, 70]
LEFT_BROW = [276, 283, 282, 295, 285, 336, 296, 334, 293, 300]
FACE_OVAL = [10, 338, 297, 332, 284, 251, 389, 356, 454, 323, 361, 288, 397, 365, 379, 378, 400, 377,
             152, 148, 176, 149, 150, 136, 172, 58, 132, 93, 234, 127, 162, 21, 54, 103, 67, 109]
N_LANDMARKS = 468


def load_canonical_mesh(bundle_path=None):
    """(vertices 468x3 cm, uv 468x2 with v downward as in the UV layout image, triangles 898x3).

    Decoded from the bundle once and kept in the cache, keyed by the sha256 of the proto inside it:
    decoding needs mediapipe's protos, and importing them runs mediapipe/__init__.py (mp.solutions,
    matplotlib.pyplot), 1.9 s of the simulator's 4.7 s start-up on a loaded 2-core machine."""
    if bundle_path is None:
        from neuroface.assets import face_landmarker_model
        bundle_path = face_landmarker_model()
    with zipfile.ZipFile(bundle_path) as bundle:
        blob = bundle.read('geometry_pipeline_metadata_landmarks.binarypb')
    import hashlib
    from neuroface.paths import cache_dir
    cached = cache_dir() / f'canonical_mesh_{hashlib.sha256(blob).hexdigest()[:16]}.npz'
    if cached.is_file():
        with np.load(cached) as data:
            return data['vertices'], data['uv'], data['triangles']
    vertices, uv, triangles = _decode_canonical_mesh(blob)
    partial = cached.with_name(cached.stem + f'.{os.getpid()}.part.npz')
    np.savez(partial, vertices=vertices, uv=uv, triangles=triangles)
    os.replace(partial, cached)       # whole or not at all, for processes starting side by side
    return vertices, uv, triangles


def _decode_canonical_mesh(blob):
    from mediapipe.modules.face_geometry.protos import geometry_pipeline_metadata_pb2
    metadata = geometry_pipeline_metadata_pb2.GeometryPipelineMetadata()
    metadata.ParseFromString(blob)
    mesh = metadata.canonical_mesh
    buffer = np.asarray(mesh.vertex_buffer, dtype=np.float64).reshape(-1, 5)
    triangles = np.asarray(mesh.index_buffer, dtype=np.int64).reshape(-1, 3)
    return buffer[:, :3].copy(), buffer[:, 3:5].copy(), triangles


def hole_triangles(triangles):
    """Boolean mask of the triangles that close the two eyes and the mouth."""
    mask = np.zeros(len(triangles), dtype=bool)
    for contour in (LEFT_EYE, RIGHT_EYE, INNER_LIPS):
        mask |= np.isin(triangles, contour).all(axis=1)
    return mask


def subdivide(vertices, uv, triangles):
    """One level of midpoint subdivision (each triangle -> 4); original vertices keep their indices."""
    edges = np.sort(np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1)
    unique, inverse = np.unique(edges, axis=0, return_inverse=True)
    inverse = inverse.reshape(3, -1).T + len(vertices)
    new_vertices = np.vstack([vertices, vertices[unique].mean(axis=1)])
    new_uv = np.vstack([uv, uv[unique].mean(axis=1)])
    a, b, c = triangles.T
    ab, bc, ca = inverse.T
    new_triangles = np.concatenate([np.stack([a, ab, ca], 1), np.stack([ab, b, bc], 1),
                                    np.stack([ca, bc, c], 1), np.stack([ab, bc, ca], 1)])
    return new_vertices, new_uv, new_triangles, unique


def vertex_normals(vertices, triangles):
    """Area-weighted unit vertex normals."""
    face_normals = np.cross(vertices[triangles[:, 1]] - vertices[triangles[:, 0]],
                            vertices[triangles[:, 2]] - vertices[triangles[:, 0]])
    normals = np.zeros_like(vertices)
    for k in range(3):
        np.add.at(normals, triangles[:, k], face_normals)
    return normals / np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-12)


def smooth_subdivided(vertices, triangles, n_original, iterations=2):
    """Relax the new midpoint vertices toward the average of their neighbours (originals stay put),
    so the subdivided surface is smooth instead of faceted at the old triangles.  Midpoints on the
    boundary (the lid margins, the inner lips, the face's outline) stay on their edge: pulled toward
    their inner neighbours they opened a lens-shaped gap between lips that meet at the original nodes."""
    edges = np.sort(np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1)
    edges, counts = np.unique(edges, axis=0, return_counts=True)
    movable = np.zeros(len(vertices), dtype=bool)
    movable[n_original:] = True
    movable[edges[counts == 1].ravel()] = False
    result = vertices.copy()
    degree = np.bincount(edges.ravel(), minlength=len(vertices)).astype(np.float64)[:, None]
    for _ in range(iterations):
        total = np.zeros_like(result)
        np.add.at(total, edges[:, 0], result[edges[:, 1]])
        np.add.at(total, edges[:, 1], result[edges[:, 0]])
        average = total / np.maximum(degree, 1)
        result[movable] = 0.5 * result[movable] + 0.5 * average[movable]
    return result


@dataclass
class FaceSurface:
    vertices: np.ndarray    # N x 3, cm, head frame
    uv: np.ndarray          # N x 2, v downward (UV layout image convention)
    triangles: np.ndarray   # T x 3, eyes and mouth open
    normals: np.ndarray     # N x 3 outward
    boundary: np.ndarray    # indices of vertices on the eye, mouth and face-oval boundaries
    coarse_triangles: np.ndarray  # the canonical mesh's open triangles: subdivision keeps vertex indices
    canonical: np.ndarray = None  # N x 3, the same surface before the rest face was relaxed (lips apart)


def build_surface(subdivisions=1, bundle_path=None, rest_face=None):
    """The subdivided, opened surface; `rest_face` (config `rest_face`) relaxes the canonical face first."""
    canonical, uv, triangles = load_canonical_mesh(bundle_path)
    vertices = canonical
    if rest_face is not None:
        from .rest_face import relax
        vertices = relax(canonical, rest_face)
    triangles = triangles[~hole_triangles(triangles)]
    coarse = triangles
    for _ in range(subdivisions):
        n = len(vertices)
        vertices, new_uv, new_triangles, _ = subdivide(vertices, uv, triangles)
        vertices = smooth_subdivided(vertices, new_triangles, n)
        canonical, _, _, _ = subdivide(canonical, uv, triangles)
        canonical = smooth_subdivided(canonical, new_triangles, n)
        uv, triangles = new_uv, new_triangles
    edges = np.sort(np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1)
    unique, counts = np.unique(edges, axis=0, return_counts=True)
    boundary = np.unique(unique[counts == 1])
    return FaceSurface(vertices, uv, triangles, vertex_normals(vertices, triangles), boundary, coarse, canonical)
