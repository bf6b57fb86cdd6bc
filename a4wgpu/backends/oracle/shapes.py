"""Ray intersection with the analytic shapes of the mesh generators, in object space.

A ray (o, d) in world space becomes (M⁻¹o, M⁻¹d) in the object's space — the ray parameter t
is the same in both — so a sphere under any affine world matrix, non-uniform scale included,
is the unit sphere here.  Only *front* surfaces count: those whose generated mesh normal faces
the ray (d·n < 0 in object space, which is d·(M⁻ᵀn) < 0 in the world), as back-face culling
keeps only them.  The shapes and their surface parameterisations are docs/design.md §5:

* ``MeshGenSphere``: |p| = 1, N = p, θ = atan2(−x, −z) ∈ [0, 2π), φ = acos(y),
  uv = (θ/2π, 1 − φ/π).
* ``MeshGenPlane``: y = 0, x, z ∈ [−1, 1], N = +Y (front seen from +Y), uv = ((x+1)/2, (z+1)/2).
* ``MeshGenCube``: the box [−1, 1]³ seen from outside; ``MeshGenSkyBox``: [−100, 100]³ seen
  from inside (normals inward).  uv per face: u along the face's u axis, v along its v axis,
  each from 0 to 1 (side faces: v up; top: u = +X, v = −Z; bottom: u = +X, v = +Z; seen from
  inside the u axis is reversed).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

SHAPES = ("MeshGenSphere", "MeshGenPlane", "MeshGenCube", "MeshGenSkyBox")


@dataclass
class Hits:
    """Per ray: the ray parameter of the front hit (inf: none), the object-space point, the
    object-space unit normal and the uv there."""

    t: np.ndarray  # (P,)
    point: np.ndarray  # (P, 3)
    normal: np.ndarray  # (P, 3)
    uv: np.ndarray  # (P, 2)


def _empty(count: int) -> Hits:
    return Hits(np.full(count, np.inf), np.zeros((count, 3)), np.zeros((count, 3)),
                np.zeros((count, 2)))  # fmt: skip


def intersect(shape: str, origin: np.ndarray, direction: np.ndarray, t_min: np.ndarray) -> Hits:
    """The front hits of ``shape`` (one of ``SHAPES``) for object-space rays, with t ≥ ``t_min``
    (P,) — the near plane: a surface point in front of it is clipped away, not hidden."""
    if shape == "MeshGenSphere":
        return _sphere(origin, direction, t_min)
    if shape == "MeshGenPlane":
        return _plane(origin, direction, t_min)
    if shape == "MeshGenCube":
        return _box(origin, direction, t_min, 1.0, inward=False)
    if shape == "MeshGenSkyBox":
        return _box(origin, direction, t_min, 100.0, inward=True)
    raise ValueError(shape)


def _sphere(o: np.ndarray, d: np.ndarray, t_min: np.ndarray) -> Hits:
    # |o + t d|² = 1: a t² + 2 b t + c = 0; the entry root (smaller t) is the front surface.
    a = np.einsum("ij,ij->i", d, d)
    b = np.einsum("ij,ij->i", o, d)
    c = np.einsum("ij,ij->i", o, o) - 1.0
    disc = b * b - a * c
    hit = disc >= 0.0
    t = np.where(hit, (-b - np.sqrt(np.where(hit, disc, 0.0))) / a, np.inf)
    t = np.where(t >= t_min, t, np.inf)  # the exit root is a back face: culled
    out = _empty(len(t))
    found = np.isfinite(t)
    p = o[found] + t[found, None] * d[found]
    p /= np.linalg.norm(p, axis=1, keepdims=True)  # on the unit sphere to rounding
    out.t[found] = t[found]
    out.point[found] = p
    out.normal[found] = p
    theta = np.mod(np.arctan2(-p[:, 0], -p[:, 2]), 2.0 * np.pi)
    phi = np.arccos(np.clip(p[:, 1], -1.0, 1.0))
    out.uv[found] = np.column_stack([theta / (2.0 * np.pi), 1.0 - phi / np.pi])
    return out


def _plane(o: np.ndarray, d: np.ndarray, t_min: np.ndarray) -> Hits:
    front = d[:, 1] < 0.0  # seen from +Y
    t = np.where(front, -o[:, 1] / np.where(front, d[:, 1], 1.0), np.inf)
    p = o + np.where(np.isfinite(t), t, 0.0)[:, None] * d
    inside = (np.abs(p[:, 0]) <= 1.0) & (np.abs(p[:, 2]) <= 1.0)
    t = np.where(inside & (t >= t_min), t, np.inf)
    out = _empty(len(t))
    found = np.isfinite(t)
    out.t[found] = t[found]
    out.point[found] = p[found] * [1.0, 0.0, 1.0]
    out.normal[found] = [0.0, 1.0, 0.0]
    out.uv[found] = np.column_stack([(p[found, 0] + 1.0) / 2.0, (p[found, 2] + 1.0) / 2.0])
    return out


# Per face (+X −X +Y −Y +Z −Z), seen from outside: the outward axis and the u and v axes.
_OUTWARD = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)
_U_AXIS = np.array([[0, 0, -1], [0, 0, 1], [1, 0, 0], [1, 0, 0], [1, 0, 0], [-1, 0, 0]], float)
_V_AXIS = np.array([[0, 1, 0], [0, 1, 0], [0, 0, -1], [0, 0, 1], [0, 1, 0], [0, 1, 0]], float)


def _box(o: np.ndarray, d: np.ndarray, t_min: np.ndarray, half: float, *, inward: bool) -> Hits:
    # Slabs: the ray is inside the box for t in [t_enter, t_exit].  From outside the front
    # surface is the entry point; from inside (a sky box) it is the exit point.
    with np.errstate(divide="ignore", invalid="ignore"):
        t_lo = (-half - o) / d
        t_hi = (half - o) / d
    near = np.fmin(t_lo, t_hi)
    far = np.fmax(t_lo, t_hi)
    parallel_inside = (d == 0.0) & (np.abs(o) <= half)
    near = np.where(d == 0.0, np.where(parallel_inside, -np.inf, np.inf), near)
    far = np.where(d == 0.0, np.where(parallel_inside, np.inf, -np.inf), far)
    t_enter, t_exit = near.max(axis=1), far.min(axis=1)
    ok = t_enter <= t_exit
    if inward:
        t = np.where(ok, t_exit, np.inf)
        axis = np.argmin(far, axis=1)
    else:
        t = np.where(ok, t_enter, np.inf)
        axis = np.argmax(near, axis=1)
    t = np.where(np.isfinite(t) & (t >= t_min), t, np.inf)
    out = _empty(len(t))
    found = np.flatnonzero(np.isfinite(t))
    p = o[found] + t[found, None] * d[found]
    a = axis[found]
    positive = p[np.arange(len(found)), a] > 0.0
    face = 2 * a + np.where(positive, 0, 1)
    u_axis = _U_AXIS[face] * (-1.0 if inward else 1.0)
    out.t[found] = t[found]
    out.point[found] = p
    out.normal[found] = _OUTWARD[face] * (-1.0 if inward else 1.0)
    out.uv[found] = np.column_stack([
        (np.einsum("ij,ij->i", p, u_axis) / half + 1.0) / 2.0,
        (np.einsum("ij,ij->i", p, _V_AXIS[face]) / half + 1.0) / 2.0,
    ])  # fmt: skip
    return out
