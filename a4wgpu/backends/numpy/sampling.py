"""Texture sampling as the GPU's sampler does it, in float64 (docs/design.md §3).

Linear filter, clamp-to-edge, level 0 only (the GPU backends upload no mipmaps), texel centres
at half-integers: texel (row r, column c) of a W×H image sits at uv = ((c + ½)/W, (r + ½)/H), so
a lookup at uv reads the four texels around (u·W − ½, v·H − ½).  Images are linear unorm: a
texel's value is byte/255, never sRGB-decoded.

Cube maps select a face with :func:`a4wgpu.resources.cubemaps.cube_face_coords` (the Vulkan
table, llvmpipe's tie order) and filter bilinearly with seamless edges: a tap beyond the face
reads the adjacent face, as Vulkan requires and lavapipe does (see :func:`sample_cube`).
"""

from __future__ import annotations

import numpy as np

from ...resources.cubemaps import cube_face_coords


def unorm(texels: np.ndarray) -> np.ndarray:
    """uint8 texels → float64 in [0, 1] (unorm8: byte/255)."""
    return texels.astype(np.float64) / 255.0


def _bilinear_weights(coord: np.ndarray, size: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Lower texel index, upper texel index (both clamped) and the weight of the upper one."""
    x = coord * size - 0.5
    x0 = np.floor(x)
    f = x - x0
    i0 = x0.astype(np.int64)
    return np.clip(i0, 0, size - 1), np.clip(i0 + 1, 0, size - 1), f


def _blend(flat: np.ndarray, i00, i01, i10, i11, fx, fy) -> np.ndarray:
    """Bilinear blend of four texel rows of ``flat`` (N, C) by the weights fx (columns) and
    fy (rows); np.take on a flat table is several times faster than 3-D fancy indexing."""
    fx, fy = fx[..., None], fy[..., None]
    top = np.take(flat, i00, axis=0) * (1.0 - fx) + np.take(flat, i01, axis=0) * fx
    bottom = np.take(flat, i10, axis=0) * (1.0 - fx) + np.take(flat, i11, axis=0) * fx
    return top * (1.0 - fy) + bottom * fy


def _blend_unorm8(flat: np.ndarray, i00, i01, i10, i11, fx, fy) -> np.ndarray:
    """llvmpipe's 8-bit bilinear filter of unorm8 texels: weights rounded to 1/256, each lerp
    a + round((b − a)·w/256) on the byte values, the result a byte again (÷255)."""
    table = np.rint(flat * 255.0)
    wx = np.rint(fx * 256.0)[..., None]
    wy = np.rint(fy * 256.0)[..., None]

    def lerp(a, b, w):
        return a + np.floor((b - a) * w / 256.0 + 0.5)

    top = lerp(np.take(table, i00, axis=0), np.take(table, i01, axis=0), wx)
    bottom = lerp(np.take(table, i10, axis=0), np.take(table, i11, axis=0), wx)
    return lerp(top, bottom, wy) / 255.0


FILTERS = ("exact", "unorm8")


def sample_2d(image: np.ndarray, uv: np.ndarray, filtering: str = "exact") -> np.ndarray:
    """Bilinear, clamp-to-edge lookup of ``image`` (H, W, C) float64 at ``uv`` (..., 2).

    Row 0 of ``image`` is v = 0 (the loader flips files at load, as GL does).  Returns
    (..., C) float64.  Non-finite uvs read texel (0, 0) (the GPU's result there is undefined).

    ``filtering``: ``exact`` (the float64 bilinear value, the reference) or ``unorm8``, which
    emulates lavapipe: its filter of rgba8 textures rounds the weights to 1/256 and the result
    to a byte (measured: 99.99 % of filtered texels equal this emulation, the rest are one
    level off; the exact value is up to 1.15 levels away).  The emulation exists to show that
    this filter is what separates the numpy and GPU renders of textured scenes.
    """
    uv = np.where(np.isfinite(uv), uv, 0.0)
    h, w = image.shape[:2]
    c0, c1, fx = _bilinear_weights(uv[..., 0], w)
    r0, r1, fy = _bilinear_weights(uv[..., 1], h)
    flat = image.reshape(h * w, -1)
    r0, r1 = r0 * w, r1 * w
    blend = _blend_unorm8 if filtering == "unorm8" else _blend
    return blend(flat, r0 + c0, r0 + c1, r1 + c0, r1 + c1, fx, fy)


# Per face (+X −X +Y −Y +Z −Z): the major axis M and the directions of growing s and t, so that
# the face point (sc, tc) = (2s − 1, 2t − 1) is the direction M + sc·S + tc·T (the inverse of the
# Vulkan face selection, as cubemaps.cube_texel_directions).
_FACE_M = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)
_FACE_S = np.array([[0, 0, -1], [0, 0, 1], [1, 0, 0], [1, 0, 0], [1, 0, 0], [-1, 0, 0]], float)
_FACE_T = np.array([[0, -1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1], [0, -1, 0], [0, -1, 0]], float)


def _cube_texel_index(face: np.ndarray, col: np.ndarray, row: np.ndarray, size: int):
    """Flat texel index of (face, col, row), where col or row may be one texel beyond the face:
    such a texel is taken from the adjacent face, found by folding the face plane over the edge
    (Vulkan's cube map edge handling).  Also returns the mask of corner taps (beyond two edges),
    which have no texel."""
    out_c = (col < 0) | (col >= size)
    out_r = (row < 0) | (row >= size)
    corner = out_c & out_r
    index = face * (size * size) + np.clip(row, 0, size - 1) * size + np.clip(col, 0, size - 1)
    fold = (out_c ^ out_r) & ~corner
    if np.any(fold):
        f = face[fold]
        sc = 2.0 * (col[fold] + 0.5) / size - 1.0
        tc = 2.0 * (row[fold] + 0.5) / size - 1.0
        # Beyond the edge by d: the point moves d along −M on the adjacent face instead.
        d = np.maximum(np.abs(sc), np.abs(tc)) - 1.0
        point = (
            _FACE_M[f] * (1.0 - d)[:, None]
            + _FACE_S[f] * np.clip(sc, -1.0, 1.0)[:, None]
            + _FACE_T[f] * np.clip(tc, -1.0, 1.0)[:, None]
        )
        f2, s2, t2 = cube_face_coords(point)
        c2 = np.clip(np.floor(s2 * size).astype(np.int64), 0, size - 1)
        r2 = np.clip(np.floor(t2 * size).astype(np.int64), 0, size - 1)
        index[fold] = f2 * (size * size) + r2 * size + c2
    return index, corner


def sample_cube(faces: np.ndarray, dirs: np.ndarray, seamless: bool = True) -> np.ndarray:
    """Bilinear lookup of cube map ``faces`` (6, S, S, C) float64 along ``dirs`` (..., 3).

    The direction is used as is (need not be unit length); the face comes from the Vulkan face
    selection, then (s, t) are filtered like a 2D texture within that face (row 0 = t 0, the
    top: cube faces are not flipped).  Returns (..., C) float64.

    ``seamless`` (the default, what Vulkan requires and lavapipe does — measured: per-face
    clamping differs from it by up to 0.05 within half a texel of the face edges of a 16-texel
    cube): a tap beyond a face edge reads the adjacent face's texel; a tap beyond a corner,
    where three faces meet, is the mean of the other three taps.  ``seamless=False`` clamps
    within the face.
    """
    dirs = np.where(np.isfinite(dirs), dirs, 0.0)
    face, s, t = cube_face_coords(dirs)
    size = faces.shape[1]
    flat = faces.reshape(6 * size * size, -1)
    if not seamless:
        c0, c1, fx = _bilinear_weights(s, size)
        r0, r1, fy = _bilinear_weights(t, size)
        base = face * (size * size)
        r0, r1 = base + r0 * size, base + r1 * size
        return _blend(flat, r0 + c0, r0 + c1, r1 + c0, r1 + c1, fx, fy)
    shape = face.shape
    face, s, t = face.ravel(), s.ravel(), t.ravel()
    x, y = s * size - 0.5, t * size - 0.5
    c0, r0 = np.floor(x).astype(np.int64), np.floor(y).astype(np.int64)
    fx, fy = x - c0, y - r0
    taps = []
    corners = []
    for dc, dr in ((0, 0), (1, 0), (0, 1), (1, 1)):
        index, corner = _cube_texel_index(face, c0 + dc, r0 + dr, size)
        taps.append(np.take(flat, index, axis=0))
        corners.append(corner)
    for k, corner in enumerate(corners):
        if np.any(corner):
            others = [taps[j][corner] for j in range(4) if j != k]
            taps[k][corner] = sum(others) / 3.0
    wx, wy = fx[:, None], fy[:, None]
    top = taps[0] * (1.0 - wx) + taps[1] * wx
    bottom = taps[2] * (1.0 - wx) + taps[3] * wx
    return (top * (1.0 - wy) + bottom * wy).reshape(*shape, -1)
