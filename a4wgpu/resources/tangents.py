"""Per-vertex tangent frames for tangent-space normal maps."""

from __future__ import annotations

import dataclasses

import numpy as np

from .mesh import Mesh
from .uv_frame import uv_jacobian_sums


def _unit(v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rows of v normalised, and the boolean mask of rows too short to normalise."""
    length = np.linalg.norm(v, axis=1, keepdims=True)
    tiny = length[:, 0] <= 1e-12
    return v / np.where(tiny[:, None], 1.0, length), tiny


def with_tangents(mesh: Mesh) -> Mesh:
    """A copy of ``mesh`` with ``tangents`` (N, 4) float32: unit xyz and handedness w = ±1.

    The tangent points along +u (dP/du), the bitangent is ``w · cross(normal, tangent)`` and
    points along +v; the GLSL translator derives a shader's ``// Sem (BINORMAL 0)`` attribute
    from these two in the vertex stage.  (The course framework stored dP/dv of the last triangle
    written to a vertex instead: neither averaged, normalised nor orthogonal to the normal.)
    Per triangle, dP/du and dP/dv are solved from the edge and uv deltas,
    weighted by the triangle's uv area (so slivers in uv do not dominate), summed per vertex,
    and made perpendicular to the vertex normal (Gram-Schmidt).  Where the uvs are degenerate
    (no uv area around a vertex, or dP/du parallel to the normal) the tangent is some unit vector
    perpendicular to the normal and w = +1: always finite.
    """
    t_acc, b_acc, _ = uv_jacobian_sums(mesh)

    n, n_bad = _unit(mesh.normals.astype(np.float64))
    n[n_bad] = (0.0, 1.0, 0.0)
    t, t_bad = _unit(t_acc - n * np.sum(n * t_acc, axis=1, keepdims=True))
    if np.any(t_bad):
        # Any perpendicular: Gram-Schmidt of the coordinate axis least aligned with the normal.
        nb = n[t_bad]
        axis = np.eye(3)[np.argmin(np.abs(nb), axis=1)]
        t[t_bad] = _unit(axis - nb * np.sum(nb * axis, axis=1, keepdims=True))[0]

    w = np.where(np.sum(np.cross(n, t) * b_acc, axis=1) < 0.0, -1.0, 1.0)
    tangents = np.concatenate([t, w[:, None]], 1).astype(np.float32)
    return dataclasses.replace(mesh, tangents=tangents)
