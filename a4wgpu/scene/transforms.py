"""4×4 matrices in float64, column vectors (p' = M·p), angles in degrees."""

from __future__ import annotations

import numpy as np


def translation(x: float, y: float, z: float) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def scaling(x: float, y: float, z: float) -> np.ndarray:
    return np.diag([x, y, z, 1.0])


def rotation_xyz(rx: float, ry: float, rz: float) -> np.ndarray:
    """Rz·Ry·Rx: rotate about X first, then Y, then Z (angles in degrees), as the course."""
    ax, ay, az = np.radians([rx, ry, rz])
    cx, sx, cy, sy, cz, sz = np.cos(ax), np.sin(ax), np.cos(ay), np.sin(ay), np.cos(az), np.sin(az)
    r_x = np.array([[1, 0, 0, 0], [0, cx, -sx, 0], [0, sx, cx, 0], [0, 0, 0, 1]])
    r_y = np.array([[cy, 0, sy, 0], [0, 1, 0, 0], [-sy, 0, cy, 0], [0, 0, 0, 1]])
    r_z = np.array([[cz, -sz, 0, 0], [sz, cz, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    return r_z @ r_y @ r_x


def normal_matrix(world: np.ndarray) -> np.ndarray:
    """mWorldIT up to a positive factor: the cofactor matrix of the upper 3×3 times the sign of
    its determinant (= |det|·M⁻ᵀ wherever M inverts), scaled so its largest entry is 1.

    A positive factor leaves every normalised normal as the inverse transpose makes it, but
    this matrix exists for every M: a uniform scale s gives the identity (not I/s, whose normals
    fall to |n| = 1/s), a flattened object such as scale (1, 1, 1e-13) or (1, 1, 0) keeps the
    normals of its plane, and a mirrored one (det < 0) keeps its outward normals.  Zeros only
    where M has rank ≤ 1 (no surface left to have a normal)."""
    upper = np.asarray(world, dtype=np.float64)[:3, :3]
    peak = np.abs(upper).max()
    if not np.isfinite(peak) or peak == 0.0:
        return np.zeros((3, 3))
    a, b, c = (upper / peak).T  # the columns, scaled: the products neither over- nor underflow
    cof = np.stack([np.cross(b, c), np.cross(c, a), np.cross(a, b)], axis=1)
    size = np.abs(cof).max()
    if size == 0.0:
        return np.zeros((3, 3))
    sign = -1.0 if np.dot(a, np.cross(b, c)) < 0.0 else 1.0
    return cof * (sign / size)


def mirrors(world: np.ndarray) -> bool:
    """Whether ``world`` reverses orientation (det < 0): its triangles' winding flips on screen,
    so the front faces of its draw are the clockwise ones."""
    return bool(np.linalg.det(np.asarray(world, dtype=np.float64)[:3, :3]) < 0.0)


def relative_to(world: np.ndarray, origin: np.ndarray) -> np.ndarray:
    """``world`` with ``origin`` subtracted from its translation, in float64: the matrix that
    places an object relative to a render origin (the eye) without float32 cancellation."""
    out = np.array(world, dtype=np.float64)
    out[:3, 3] -= origin
    return out


def widen_to_aspect(w: float, h: float, aspect: float) -> tuple[float, float]:
    """Widen the image-plane size (w, h) to the viewport aspect W/H, never shrinking it."""
    if aspect > w / h:
        return h * aspect, h
    return w, w / aspect


def perspective(w: float, h: float, near: float, far: float) -> np.ndarray:
    """Perspective projection to WebGPU clip space (depth in [0, 1]); (w, h) at the near plane."""
    a = far / (near - far)
    return np.array(
        [
            [2 * near / w, 0, 0, 0],
            [0, 2 * near / h, 0, 0],
            [0, 0, a, near * a],
            [0, 0, -1, 0],
        ]
    )


def orthographic(w: float, h: float, near: float, far: float) -> np.ndarray:
    """Orthographic projection of a w×h box to WebGPU clip space (depth in [0, 1])."""
    return np.array(
        [
            [2 / w, 0, 0, 0],
            [0, 2 / h, 0, 0],
            [0, 0, 1 / (near - far), near / (near - far)],
            [0, 0, 0, 1],
        ]
    )
