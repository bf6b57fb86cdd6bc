"""The lighting terms of docs/design.md §4 in float64, one function per term, with the WGSL guards.

Each function mirrors its namesake in ``wgsl/chunks/lighting.wgsl`` / ``math.wgsl`` line for
line — the same clamps, the same floors, the same order of operations where it matters — so
that a difference between this backend and the GPU measures float32 rounding, not a different
equation.  Keep the constants equal to the WGSL ones (``tests/test_probes.py`` reads them back
out of the WGSL source and compares).

Arrays: vectors are (..., 3) float64, scalars (...) float64; every function is vectorised over
the leading axes (one entry per fragment or per probe input).
"""

from __future__ import annotations

import numpy as np

PI = 3.141592653589793
F0 = 0.04  # Schlick's normal-incidence reflectance
MIN_ROUGHNESS = 1e-3  # Beckmann m is clamped here
MIN_N_DOT_V = 1e-4  # Cook-Torrance denominator floor (silhouettes)
MIN_V_DOT_H = 1e-4  # G denominator floor
MIN_N_DOT_H = 1e-4  # D's cos^4 floor
MIN_R2_REL = 1e-10  # r² below this × (|P|² + |light|²): d is rounding noise
MIN_POW_BASE = 1e-30  # pow(0, s) is undefined in SPIR-V: clamp the base
MIN_LEN2 = 1e-12  # |L + V|² of unit L, V below this: H has no direction (math.wgsl)

# Name in the WGSL source → value here; the probes test that the two agree.
WGSL_CONSTANTS = {
    "PI": PI,
    "F0": F0,
    "MIN_ROUGHNESS": MIN_ROUGHNESS,
    "MIN_N_DOT_V": MIN_N_DOT_V,
    "MIN_V_DOT_H": MIN_V_DOT_H,
    "MIN_N_DOT_H": MIN_N_DOT_H,
    "MIN_R2_REL": MIN_R2_REL,
    "MIN_POW_BASE": MIN_POW_BASE,
    "MIN_LEN2": MIN_LEN2,
}


def dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.einsum("...i,...i->...", a, b)


def safe_normalize(v: np.ndarray) -> np.ndarray:
    """normalize(v), or the zero vector for the zero vector (math.wgsl): v is divided by its
    largest component first, so the result does not depend on the units of v."""
    m = np.abs(v).max(axis=-1)
    ok = m > 0.0
    u = v / np.where(ok, m, 1.0)[..., None]
    inv = 1.0 / np.sqrt(dot(u, u))
    return np.where(ok[..., None], u * inv[..., None], 0.0)


def half_vector(L: np.ndarray, V: np.ndarray) -> np.ndarray:
    """H = normalize(L + V) of unit L and V, or zero where |L + V|² ≤ MIN_LEN2 (math.wgsl)."""
    s = L + V
    len2 = dot(s, s)
    ok = len2 > MIN_LEN2
    inv = 1.0 / np.sqrt(np.where(ok, len2, 1.0))
    return np.where(ok[..., None], s * inv[..., None], 0.0)


def reflection_dir(N: np.ndarray, V: np.ndarray) -> np.ndarray:
    """R = 2(N·V)N − V: the mirror direction of V about N (ReflectionMap)."""
    return 2.0 * dot(N, V)[..., None] * N - V


def light_sample(
    light_position: np.ndarray, light_intensity: np.ndarray, world_pos: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """(L, I/r²) for one light; (0, 0) where the light is closer to the point than the rounding
    of their positions, r² ≤ MIN_R2_REL·(|P|² + |light|²) (lighting.wgsl): it lights nothing."""
    d = light_position - world_pos
    r2 = dot(d, d)
    lit = r2 > MIN_R2_REL * (dot(world_pos, world_pos) + dot(light_position, light_position))
    safe_r2 = np.where(lit, r2, 1.0)[..., None]
    L = np.where(lit[..., None], d / np.sqrt(safe_r2), 0.0)
    return L, np.where(lit[..., None], light_intensity / safe_r2, 0.0)


def specular_power(cos_angle: np.ndarray, exponent: np.ndarray | float) -> np.ndarray:
    """max(cos, 0)^exponent with the base clamped to [MIN_POW_BASE, 1] (no pow(0, 0) NaN)."""
    return np.power(np.clip(cos_angle, MIN_POW_BASE, 1.0), exponent)


def fresnel_schlick(v_dot_h: np.ndarray) -> np.ndarray:
    """Schlick: F0 + (1 − F0)(1 − V·H)⁵, the base clamped to [0, 1]."""
    x = np.clip(1.0 - v_dot_h, 0.0, 1.0)
    x2 = x * x
    return F0 + (1.0 - F0) * x2 * x2 * x


def beckmann_d(n_dot_h: np.ndarray, sin2_h: np.ndarray, m: np.ndarray | float) -> np.ndarray:
    """Beckmann without 1/π: exp(−tan²θh/m²) / (m²·cos⁴θh); zero for N·H ≤ 0.

    ``sin2_h`` = |N×H|²: tan²θh = sin²θh / cos²θh from the vectors, as the WGSL does.
    """
    c = np.clip(n_dot_h, MIN_N_DOT_H, 1.0)
    c2 = c * c
    m2 = np.asarray(m, dtype=np.float64) ** 2
    tan2 = sin2_h / c2
    return np.where(n_dot_h > 0.0, np.exp(-tan2 / m2) / (m2 * c2 * c2), 0.0)


def geometric_attenuation(
    n_dot_h: np.ndarray, n_dot_v: np.ndarray, n_dot_l: np.ndarray, v_dot_h: np.ndarray
) -> np.ndarray:
    """Cook-Torrance G: min(1, 2(N·H)(N·V)/(V·H), 2(N·H)(N·L)/(V·H)), V·H ≥ MIN_V_DOT_H."""
    vh = np.maximum(v_dot_h, MIN_V_DOT_H)
    return np.minimum(1.0, np.minimum(2.0 * n_dot_h * n_dot_v / vh, 2.0 * n_dot_h * n_dot_l / vh))


def cook_torrance_specular(
    N: np.ndarray, V: np.ndarray, L: np.ndarray, roughness: np.ndarray | float
) -> tuple[np.ndarray, np.ndarray]:
    """(N·L, F·D·G / (π (N·V)(N·L))) for one light: the specular BRDF of ``cook_torrance``.

    N·L is returned unclamped; the caller skips the light where it is ≤ 0 (the WGSL
    ``continue``), and the BRDF there is zero here.
    """
    m = np.maximum(roughness, MIN_ROUGHNESS)
    n_dot_v = np.maximum(dot(N, V), MIN_N_DOT_V)
    n_dot_l = dot(N, L)
    lit = n_dot_l > 0.0
    H = half_vector(L, V)
    n_dot_h = np.clip(dot(N, H), 0.0, 1.0)
    s = L + V
    v_dot_h = np.clip(0.5 * np.sqrt(dot(s, s)), 0.0, 1.0)  # = V·H for unit L, V
    F = fresnel_schlick(v_dot_h)
    NxH = np.cross(N, H)
    D = beckmann_d(n_dot_h, dot(NxH, NxH), m)
    G = geometric_attenuation(n_dot_h, n_dot_v, n_dot_l, v_dot_h)
    safe_nl = np.where(lit, n_dot_l, 1.0)
    return n_dot_l, np.where(lit, F * D * G / (PI * n_dot_v * safe_nl), 0.0)


def blinn_phong(
    N: np.ndarray,
    V: np.ndarray,
    world_pos: np.ndarray,
    kd: np.ndarray,
    ks: np.ndarray,
    shininess: float,
    lights: tuple[np.ndarray, np.ndarray],
    ambient: np.ndarray,
) -> np.ndarray:
    """Σ (I/r²)(kd·max(N·L,0) + ks·max(N·H,0)^s) + Ia·kd, before exposure."""
    total = np.zeros_like(kd)
    for position, intensity in zip(*lights):
        L, irradiance = light_sample(position, intensity, world_pos)
        H = half_vector(L, V)
        diffuse = kd * np.maximum(dot(N, L), 0.0)[..., None]
        specular = ks * specular_power(dot(N, H), shininess)[..., None]
        total += irradiance * (diffuse + specular)
    return total + ambient * kd


def cook_torrance(
    N: np.ndarray,
    V: np.ndarray,
    world_pos: np.ndarray,
    kd: np.ndarray,
    ks: np.ndarray,
    roughness: float,
    lights: tuple[np.ndarray, np.ndarray],
    ambient: np.ndarray,
) -> np.ndarray:
    """Σ (I/r²)·max(N·L,0)·(kd + ks·F·D·G / (π (N·V)(N·L))) + Ia·kd, before exposure."""
    total = np.zeros_like(kd)
    for position, intensity in zip(*lights):
        L, irradiance = light_sample(position, intensity, world_pos)
        n_dot_l, specular = cook_torrance_specular(N, V, L, roughness)
        lit = (n_dot_l > 0.0)[..., None]
        term = irradiance * n_dot_l[..., None] * (kd + ks * specular[..., None])
        total += np.where(lit, term, 0.0)
    return total + ambient * kd
