"""Texture lookups of the oracle, in float64: what the GPU's sampler is specified to return
(linear filter, clamp-to-edge, level 0, texel centres at half-integers; docs/design.md §3),
written from the specification, not from the numpy backend's sampler.

2D textures: (H, W, 4) texels with row 0 at v = 0.  Cube maps: (6, S, S, 4), layers
+X −X +Y −Y +Z −Z, row 0 of a face at t = 0, faces chosen by the major axis of the direction
(the Vulkan table in ``a4wgpu.resources.cubemaps``), filtered across face edges as Vulkan's
seamless cube maps are: a filter tap beyond an edge reads the texel across that edge, and a tap
beyond a corner (where no texel is) the mean of the other three taps.
"""

from __future__ import annotations

import numpy as np


def _taps(coord: np.ndarray, size: int) -> tuple[np.ndarray, np.ndarray]:
    """(index of the lower tap, weight of the upper tap) of linear filtering along one axis;
    the indices may lie one texel beyond [0, size − 1]."""
    x = coord * size - 0.5
    lower = np.floor(x)
    return lower.astype(np.int64), x - lower


def bilinear(image: np.ndarray, uv: np.ndarray) -> np.ndarray:
    """(P, C) float64: ``image`` (H, W, C) in [0, 1] filtered at ``uv`` (P, 2), clamp-to-edge."""
    height, width = image.shape[:2]
    c0, wx = _taps(uv[:, 0], width)
    r0, wy = _taps(uv[:, 1], height)
    c = [np.clip(c0 + k, 0, width - 1) for k in (0, 1)]
    r = [np.clip(r0 + k, 0, height - 1) for k in (0, 1)]
    wx, wy = wx[:, None], wy[:, None]
    top = image[r[0], c[0]] * (1.0 - wx) + image[r[0], c[1]] * wx
    bottom = image[r[1], c[0]] * (1.0 - wx) + image[r[1], c[1]] * wx
    return top * (1.0 - wy) + bottom * wy


# The Vulkan face table: per face its major axis (index, sign) and, for sc and tc, the axis
# index and sign: sc = sign·r[axis].
_MAJOR = ((0, 1.0), (0, -1.0), (1, 1.0), (1, -1.0), (2, 1.0), (2, -1.0))
_SC = ((2, -1.0), (2, 1.0), (0, 1.0), (0, 1.0), (0, 1.0), (0, -1.0))
_TC = ((1, -1.0), (1, -1.0), (2, 1.0), (2, -1.0), (1, -1.0), (1, -1.0))


def face_of(direction: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(face, sc/|ma|, tc/|ma|) of directions (P, 3): the major axis picks the face (ties to
    x, then y, then z), the two others give the face coordinates in [−1, 1]."""
    magnitude = np.abs(direction)
    axis = np.argmax(magnitude, axis=1)  # the first of equal maxima: x before y before z
    rows = np.arange(len(direction))
    major = direction[rows, axis]
    face = 2 * axis + (major < 0.0)
    sc = np.empty(len(direction))
    tc = np.empty(len(direction))
    for f in range(6):
        on = face == f
        (sa, ss), (ta, ts) = _SC[f], _TC[f]
        sc[on] = ss * direction[on, sa]
        tc[on] = ts * direction[on, ta]
    ma = np.abs(major)
    return face, sc / ma, tc / ma


def _texel_direction(face: np.ndarray, sc: np.ndarray, tc: np.ndarray) -> np.ndarray:
    """The point M + sc·S + tc·T on the face plane (|M| = 1) of face coordinates (sc, tc)."""
    out = np.zeros((len(face), 3))
    for f in range(6):
        on = face == f
        (ma, ms), (sa, ss), (ta, ts) = _MAJOR[f], _SC[f], _TC[f]
        out[on, ma] += ms
        out[on, sa] += ss * sc[on]
        out[on, ta] += ts * tc[on]
    return out


def _cube_texel(faces: np.ndarray, face, col, row) -> tuple[np.ndarray, np.ndarray]:
    """(texel values (P, C), beyond-a-corner mask) of taps (face, col, row), where col or row
    may be one texel beyond the face: such a tap is the texel across the edge."""
    size = faces.shape[1]
    beyond_c = (col < 0) | (col >= size)
    beyond_r = (row < 0) | (row >= size)
    corner = beyond_c & beyond_r
    values = faces[face, np.clip(row, 0, size - 1), np.clip(col, 0, size - 1)].copy()
    edge = (beyond_c | beyond_r) & ~corner
    if edge.any():
        # The tap's centre, off the face by e (in face units) across an edge, lies on the
        # neighbouring face at distance e from that edge: fold the face plane over the edge.
        sc = 2.0 * (col[edge] + 0.5) / size - 1.0
        tc = 2.0 * (row[edge] + 0.5) / size - 1.0
        excess = np.maximum(np.abs(sc), np.abs(tc)) - 1.0
        point = _texel_direction(face[edge], np.clip(sc, -1, 1), np.clip(tc, -1, 1))
        major = np.zeros_like(point)
        for f in range(6):
            on = face[edge] == f
            ma, ms = _MAJOR[f]
            major[on, ma] = ms
        point -= major * excess[:, None]
        f2, s2, t2 = face_of(point)
        c2 = np.clip(np.floor((s2 + 1.0) / 2.0 * size).astype(np.int64), 0, size - 1)
        r2 = np.clip(np.floor((t2 + 1.0) / 2.0 * size).astype(np.int64), 0, size - 1)
        values[edge] = faces[f2, r2, c2]
    return values, corner


def cube(faces: np.ndarray, direction: np.ndarray) -> np.ndarray:
    """(P, C) float64: cube map ``faces`` (6, S, S, C) in [0, 1] filtered along ``direction``
    (P, 3), seamless across face edges."""
    size = faces.shape[1]
    face, sc, tc = face_of(direction)
    c0, wx = _taps((sc + 1.0) / 2.0, size)
    r0, wy = _taps((tc + 1.0) / 2.0, size)
    taps, corners = [], []
    for dr in (0, 1):
        for dc in (0, 1):
            value, corner = _cube_texel(faces, face, c0 + dc, r0 + dr)
            taps.append(value)
            corners.append(corner)
    for k, corner in enumerate(corners):
        if corner.any():
            taps[k][corner] = sum(taps[j][corner] for j in range(4) if j != k) / 3.0
    wx, wy = wx[:, None], wy[:, None]
    top = taps[0] * (1.0 - wx) + taps[1] * wx
    bottom = taps[2] * (1.0 - wx) + taps[3] * wx
    return top * (1.0 - wy) + bottom * wy
