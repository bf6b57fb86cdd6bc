"""The shading equations of docs/design.md §4 as the handout writes them, in float64, with no
guards: no floors, no clamps beyond the equations' own max(·, 0), no special cases.  The oracle
only shades points whose geometry is exact (a unit normal of the true surface, a view vector
from a camera outside it), where the equations are well defined without them.

Vectors are (P, 3) float64; every function works on all shaded points at once.
"""

from __future__ import annotations

import numpy as np

F0 = 0.04  # Schlick's normal-incidence reflectance (the handout's value)


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.einsum("ij,ij->i", a, b)


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def _lights(position: np.ndarray, lights) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """Per point light: (L, I/r², I) at every point."""
    out = []
    for light in lights:
        d = np.asarray(light.position, dtype=np.float64) - position
        r2 = _dot(d, d)
        out.append((d / np.sqrt(r2)[:, None], np.asarray(light.intensity) / r2[:, None]))
    return out


def blinn_phong(N, V, position, kd, ks, shininess, lights, ambient) -> np.ndarray:
    """Σᵢ (I/r²)·(kd·max(N·L, 0) + ks·max(N·H, 0)^s) + Ia·kd, before exposure."""
    total = np.asarray(ambient, dtype=np.float64) * kd
    for L, irradiance in _lights(position, lights):
        H = _unit(L + V)
        diffuse = kd * np.maximum(_dot(N, L), 0.0)[:, None]
        specular = ks * (np.maximum(_dot(N, H), 0.0) ** shininess)[:, None]
        total = total + irradiance * (diffuse + specular)
    return total


def cook_torrance(N, V, position, kd, ks, roughness, lights, ambient) -> np.ndarray:
    """Σᵢ (I/r²)·max(N·L, 0)·(kd + ks·F·D·G / (π·(N·V)·(N·L))) + Ia·kd, before exposure, with
    Schlick's F, Beckmann's D without 1/π and the Cook-Torrance G (docs/design.md §4)."""
    total = np.asarray(ambient, dtype=np.float64) * kd
    m2 = float(roughness) ** 2
    n_dot_v = _dot(N, V)
    for L, irradiance in _lights(position, lights):
        n_dot_l = _dot(N, L)
        lit = n_dot_l > 0.0  # max(N·L, 0) = 0: the term vanishes, its BRDF is not evaluated
        H = _unit(L + V)
        n_dot_h = _dot(N, H)
        v_dot_h = _dot(V, H)
        F = F0 + (1.0 - F0) * (1.0 - v_dot_h) ** 5
        cos2 = n_dot_h**2
        tan2 = (1.0 - cos2) / cos2
        D = np.exp(-tan2 / m2) / (m2 * cos2 * cos2)
        G = np.minimum(1.0, np.minimum(2 * n_dot_h * n_dot_v / v_dot_h,
                                       2 * n_dot_h * n_dot_l / v_dot_h))  # fmt: skip
        with np.errstate(divide="ignore", invalid="ignore"):
            brdf = F * D * G / (np.pi * n_dot_v * n_dot_l)
        term = irradiance * n_dot_l[:, None] * (kd + ks * brdf[:, None])
        total = total + np.where(lit[:, None], term, 0.0)
    return total


def reflect(N: np.ndarray, V: np.ndarray) -> np.ndarray:
    """R = 2(N·V)N − V (ReflectionMap)."""
    return 2.0 * _dot(N, V)[:, None] * N - V
