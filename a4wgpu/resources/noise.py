"""Seeded 3D gradient noise: vectorised Perlin "improved noise", summed in octaves (fBm).

Shared by the procedural textures and cube maps; deterministic for a given seed.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

# The 12 cube-edge gradients of Perlin's improved noise.
_GRADIENTS = np.array(
    [
        [1, 1, 0], [-1, 1, 0], [1, -1, 0], [-1, -1, 0],
        [1, 0, 1], [-1, 0, 1], [1, 0, -1], [-1, 0, -1],
        [0, 1, 1], [0, -1, 1], [0, 1, -1], [0, -1, -1],
    ],
    dtype=np.float64,
)  # fmt: skip


@lru_cache(maxsize=32)
def _noise_tables(seed: int, octaves: int) -> tuple:
    """Permutation table, per-hash gradient components, per-octave rotations and offsets."""
    rng = np.random.default_rng(seed)
    perm = rng.permutation(256).astype(np.intp)
    perm2 = np.concatenate([perm, perm])
    grad = _GRADIENTS[perm2 % 12].astype(np.float32)  # gradient of hash h, one gather per axis
    rotations = []
    for _ in range(octaves):
        # A random rotation per octave hides the lattice's axis-aligned artefacts.
        q, r = np.linalg.qr(rng.normal(size=(3, 3)))
        q = q * np.sign(np.diag(r))
        if np.linalg.det(q) < 0:
            q[:, 0] = -q[:, 0]
        rotations.append(q)
    offsets = rng.uniform(0.0, 256.0, size=(octaves, 3))
    return perm2, tuple(np.ascontiguousarray(grad[:, k]) for k in range(3)), rotations, offsets


_NOISE_CHUNK = 8192


def _fade(t: np.ndarray) -> np.ndarray:
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0)


def _gradient_noise3(
    px: np.ndarray, py: np.ndarray, pz: np.ndarray, perm: np.ndarray, grad: tuple
) -> np.ndarray:
    """Perlin gradient noise at points given as three contiguous float32 ``(N,)`` arrays.

    Values in about [−1, 1], 0 on the integer lattice.  float32 and separate contiguous
    components because this is the generators' hot loop (strided columns cost 2×).
    """
    gx, gy, gz = grad
    x0, y0, z0 = np.floor(px), np.floor(py), np.floor(pz)
    fx, fy, fz = px - x0, py - y0, pz - z0
    x = x0.astype(np.intp) & 255
    y = y0.astype(np.intp) & 255
    z = z0.astype(np.intp) & 255
    fx1, fy1, fz1 = fx - 1.0, fy - 1.0, fz - 1.0
    dots = []  # corner order (x, y, z) = 000 001 010 011 100 101 110 111
    for dx, a in ((fx, perm[x]), (fx1, perm[x + 1])):
        ay = a + y
        for dy, b in ((fy, perm[ay]), (fy1, perm[ay + 1])):
            bz = b + z
            for dz, h in ((fz, bz), (fz1, bz + 1)):
                dots.append(gx[h] * dx + gy[h] * dy + gz[h] * dz)
    wx, wy, wz = _fade(fx), _fade(fy), _fade(fz)
    c00 = dots[0] + wz * (dots[1] - dots[0])
    c01 = dots[2] + wz * (dots[3] - dots[2])
    c10 = dots[4] + wz * (dots[5] - dots[4])
    c11 = dots[6] + wz * (dots[7] - dots[6])
    c0 = c00 + wy * (c01 - c00)
    c1 = c10 + wy * (c11 - c10)
    return c0 + wx * (c1 - c0)


def fractal_noise3(
    points: np.ndarray,
    seed: int,
    octaves: int = 6,
    frequency: float = 1.0,
    lacunarity: float = 2.0,
    gain: float = 0.5,
) -> np.ndarray:
    """Seeded fractal (fBm) gradient noise at ``points (..., 3)``; returns ``(...)`` float64.

    Normalised by the sum of the octave amplitudes, so values lie in about [−1, 1] (standard
    deviation about 0.15).  Being a function of 3D position, noise sampled on the unit sphere
    is seamless everywhere (no u seam, no pole pinch).  Deterministic for a given seed.
    Evaluated in float32 (ample for 8-bit output).
    """
    pts = np.asarray(points, dtype=np.float64)
    shape = pts.shape[:-1]
    cols = [np.ascontiguousarray(pts[..., k].reshape(-1), dtype=np.float32) for k in range(3)]
    perm, grad, rotations, offsets = _noise_tables(int(seed), int(octaves))
    amps = [gain**k for k in range(octaves)]
    # Per octave: rotation·frequency (3×3) and offset, folded into float32 coefficients.
    coef = [(rotations[k] * (frequency * lacunarity**k)).astype(np.float32) for k in range(octaves)]
    off = offsets.astype(np.float32)
    total = np.empty(cols[0].shape[0], np.float32)
    # Chunks small enough that every temporary stays in cache: 2-3× faster than whole arrays.
    for s0 in range(0, total.shape[0], _NOISE_CHUNK):
        x, y, z = (c[s0 : s0 + _NOISE_CHUNK] for c in cols)
        acc = np.zeros(x.shape[0], np.float32)
        for k in range(octaves):
            m = coef[k]
            q = [x * m[0, j] + y * m[1, j] + z * m[2, j] + off[k, j] for j in range(3)]
            acc += np.float32(amps[k]) * _gradient_noise3(q[0], q[1], q[2], perm, grad)
        total[s0 : s0 + _NOISE_CHUNK] = acc
    return (total.astype(np.float64) / sum(amps)).reshape(shape)
