"""Numerical-stability probes: the lighting terms of ``wgsl/chunks/lighting.wgsl`` run
on the GPU in a compute shader and compared with float64 on the exact geometry.

``wgsl/stability/probe.wgsl`` ``#include``s the real chunk (through the package's preprocessor),
so what is measured is what the fragment shaders run.  Each probe is three vec4 inputs; each
entry point writes one vec4.  The float32 inputs are float64 unit vectors rounded to float32 —
what a shader gets — and the reference is the float64 value of the term at the *exact* angle,
which is what the numpy backend computes from its float64 geometry.

    from a4wgpu.diagnostics.stability import error_tables
    print(format_tables(error_tables()))
"""

from __future__ import annotations

from functools import cache
from typing import Any

import numpy as np

from ..shaders.preprocess import preprocess
from ..shaders.sources import source_dir
from .probes import ProbeRunner

ENTRY_POINTS = ("d_chunk", "d_legacy", "fresnel", "geometry", "shade")
F0 = 0.04
MIN_ROUGHNESS = 1e-3


def kernel_source() -> str:
    """The probe module: ``wgsl/stability/probe.wgsl`` with the real chunks pasted in."""
    wgsl = source_dir("wgsl")
    return preprocess(wgsl / "stability" / "probe.wgsl", wgsl / "chunks", frozenset())


class Probes:
    """The stability probe module on the shared compute harness of ``a4wgpu.diagnostics.probes``."""

    def __init__(self, device: Any | None = None):
        self.runner = ProbeRunner(
            device, code=kernel_source(), entry_points=ENTRY_POINTS, label="stability probes"
        )

    def run(
        self,
        entry: str,
        a: np.ndarray,
        b: np.ndarray | None = None,
        c: np.ndarray | None = None,
        frame: bytes | None = None,
    ) -> np.ndarray:
        """Run ``entry`` on probes a, b, c ((n, 3) or (n, 4) each); returns (n, 4) float32.

        ``frame`` is the packed Frame uniform (lights) for the ``shade`` entry point.
        """
        assert entry != "shade" or frame is not None, "the shade probe needs the lights"
        data = np.zeros((len(a), 3, 4), dtype=np.float32)
        for k, arr in enumerate((a, b, c)):
            if arr is not None:
                arr = np.asarray(arr, dtype=np.float32)
                data[:, k, : arr.shape[1]] = arr
        return self.runner.run(entry, data, frame)


@cache
def probes() -> Probes:
    return Probes()


# --- geometry of the probes ----------------------------------------------------------------


def _frames(count: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """``count`` random orthonormal pairs (N, T) in float64 (random orientation, so no input
    component is exactly 0 or 1 and the float32 rounding is generic)."""
    rng = np.random.default_rng(seed)
    n = rng.normal(size=(count, 3))
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    t = rng.normal(size=(count, 3))
    t -= np.sum(t * n, axis=1, keepdims=True) * n
    t /= np.linalg.norm(t, axis=1, keepdims=True)
    return n, t


def _at_angle(n: np.ndarray, t: np.ndarray, theta: np.ndarray) -> np.ndarray:
    """The unit vector at angle ``theta`` from n, towards t (float64)."""
    return np.cos(theta)[:, None] * n + np.sin(theta)[:, None] * t


def beckmann64(theta: np.ndarray, m: np.ndarray) -> np.ndarray:
    """Beckmann D without 1/π at the exact angle θh, float64."""
    c = np.cos(theta)
    return np.exp(-(np.tan(theta) ** 2) / m**2) / (m**2 * c**4)


def fresnel64(theta: np.ndarray) -> np.ndarray:
    """Schlick F at the exact angle between V and H, float64 (1 − cos θ without cancellation)."""
    x = 2.0 * np.sin(theta / 2.0) ** 2
    return F0 + (1.0 - F0) * x**5


def geometry64(theta_v: np.ndarray, theta_l: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Cook-Torrance G (and G/(N·V)) for V and L in one plane with N at signed angles θv, θl
    from N; float64.  H bisects them: N·H = cos((θv + θl)/2), V·H = cos((θv − θl)/2)."""
    nv, nl = np.cos(theta_v), np.cos(theta_l)
    nh, vh = np.cos((theta_v + theta_l) / 2.0), np.cos((theta_v - theta_l) / 2.0)
    g = np.minimum(1.0, np.minimum(2 * nh * nv / vh, 2 * nh * nl / vh))
    return g, g / nv


def _rel(got: np.ndarray, want: np.ndarray) -> np.ndarray:
    return np.abs(got.astype(np.float64) - want) / np.abs(want)


# --- the tables ----------------------------------------------------------------------------

ROUGHNESSES = (1e-3, 3e-3, 1e-2, 3e-2, 0.1, 0.3)
SAMPLES = 512


def beckmann_table(p: Probes | None = None, samples: int = SAMPLES) -> list[dict[str, float]]:
    """Max relative error of D (float32, GPU) against float64, per roughness m, over θh with
    tan θh / m in [0, 3] (D from its peak down to e⁻⁹ of it) and random orientations."""
    p = p or probes()
    rows = []
    for k, m in enumerate(ROUGHNESSES):
        n, t = _frames(samples, seed=k)
        ratio = np.linspace(0.0, 3.0, samples)
        theta = np.arctan(ratio * m)
        h = _at_angle(n, t, theta)
        ms = np.full((samples, 1), m)
        a = np.hstack([n, ms])
        want = beckmann64(theta, np.full(samples, max(m, MIN_ROUGHNESS)))
        legacy = p.run("d_legacy", a, h)[:, 0]
        chunk = p.run("d_chunk", a, h)[:, 0]
        rows.append(
            {
                "m": m,
                "before": float(_rel(legacy, want).max()),
                "after": float(_rel(chunk, want).max()),
            }
        )
    return rows


FRESNEL_ANGLES = (1e-4, 1e-3, 1e-2, 0.1, 0.5, 1.0, 1.5)


def fresnel_table(p: Probes | None = None, samples: int = SAMPLES) -> list[dict[str, float]]:
    """Max relative error of F, and of its base x = 1 − V·H, near V·H = 1: the current form
    1 − V·H against the candidate |V − H|²/2."""
    p = p or probes()
    rows = []
    for k, angle in enumerate(FRESNEL_ANGLES):
        v, t = _frames(samples, seed=100 + k)
        theta = np.full(samples, angle) * np.linspace(0.5, 1.0, samples)
        h = _at_angle(v, t, theta)
        want = fresnel64(theta)
        got = p.run("fresnel", v, h)
        want_x = 2.0 * np.sin(theta / 2.0) ** 2
        rows.append(
            {
                "angle": angle,
                "before": float(_rel(got[:, 0], want).max()),
                "after": float(_rel(got[:, 1], want).max()),
                "x_before": float(_rel(got[:, 2], want_x).max()),
                "x_after": float(_rel(got[:, 3], want_x).max()),
            }
        )
    return rows


GRAZING = (1e-1, 1e-2, 1e-3, 3e-4)


def geometry_table(p: Probes | None = None, samples: int = SAMPLES) -> list[dict[str, float]]:
    """Max relative error of G and of G/(N·V) at grazing view (N·V = ε, L at 30°–80° on the
    other side of N, so the N·V branch of G is the active one)."""
    p = p or probes()
    rows = []
    for k, eps in enumerate(GRAZING):
        n, t = _frames(samples, seed=200 + k)
        theta_v = np.full(samples, np.pi / 2 - eps)
        theta_l = np.radians(np.linspace(30.0, 80.0, samples))
        v = _at_angle(n, t, theta_v)
        l_dir = _at_angle(n, t, -theta_l)
        want_g, want_ratio = geometry64(theta_v, -theta_l)
        got = p.run("geometry", n, v, l_dir)
        rows.append(
            {
                "n_dot_v": eps,
                "g": float(_rel(got[:, 0], want_g).max()),
                "g_over_nv": float(_rel(got[:, 1], want_ratio).max()),
            }
        )
    return rows


# --- whole renders with another lighting chunk ---------------------------------------------------


def legacy_lighting_chunk() -> str:
    """lighting.wgsl with D's tan² back in its earlier, unguarded form (1 − c²)/c²."""
    chunks = source_dir("wgsl") / "chunks"
    text = (chunks / "lighting.wgsl").read_text(encoding="utf-8")
    current = "    let tan2 = sin2_h / c2;"
    if current not in text:
        raise RuntimeError("lighting.wgsl changed: update legacy_lighting_chunk (stability.py)")
    return text.replace(current, "    let tan2 = (1.0 - c2) / c2;")


def render_with_lighting(scene: Any, size: tuple[int, int], lighting: str) -> np.ndarray:
    """Render ``scene`` (wgsl, rgba32float) with ``lighting`` pasted for ``#include <lighting>``,
    on a renderer of its own (its own pipeline cache)."""
    from ..backends import gpu
    from ..backends.wgsl import WgslBackend
    from ..shaders import wgsl as assembly

    class _Backend(WgslBackend):
        def source_text(self, variant: Any) -> str:
            path = assembly.wgsl_shader_path(variant.shader, variant.shader_file)
            generated = {"providers": assembly.wgsl_providers(variant), "lighting": lighting}
            return preprocess(path, source_dir("wgsl") / "chunks", variant.flags, generated)

        def create_modules(self, device: Any, variant: Any) -> tuple[Any, str, Any, str]:
            code = self.source_text(variant)
            module = device.create_shader_module(label=f"{variant.shader} (variant)", code=code)
            return module, "vs_main", module, "fs_main"

    renderer = gpu.GpuRenderer(shader_backends={"wgsl": _Backend()})
    frame = renderer.prepare(scene, *size, target_format="rgba32float")
    return frame.render()


# --- extreme inputs of the whole lighting functions -----------------------------------------------

ROUGHNESS_EDGES = (0.0, 1e-6, 1e-3, 1.0, 10.0, 1e4, 1e38)
SHININESS_EDGES = (0.0, 1.0, 50.0, 1e4, 1e38)


def extreme_inputs(seed: int = 7) -> dict[str, np.ndarray]:
    """Inputs of ``blinn_phong`` / ``cook_torrance`` at the catalogue's edges, as arrays:
    N (zero, unit, non-unit), V (unit, zero, = L, = −L, grazing), the shading point on a light
    (r = 0) or next to it, every roughness and shininess edge; float32-exact values."""
    rng = np.random.default_rng(seed)
    lights = np.array([[0.0, 0.0, 1.0], [0.0, 1e6, 1e6]])
    normals = [np.zeros(3), np.array([0.0, 0.0, 1.0]), np.array([0.3, -0.2, 0.9]) / 255.0]
    rows = []
    for N in normals:
        for P in (np.zeros(3), lights[0], lights[0] * (1 - 1e-6), rng.normal(size=3) * 0.1):
            L = lights[0] - P
            L = L / np.linalg.norm(L) if np.linalg.norm(L) > 0 else np.array([0.0, 0.0, 1.0])
            grazing = np.cross(N, [1.0, 0.0, 0.0]) if N.any() else np.array([1.0, 0.0, 0.0])
            views = [np.array([0.0, 0.0, 1.0]), np.zeros(3), L, -L]
            views.append(grazing / np.linalg.norm(grazing) + 1e-5 * np.array([0.0, 0.0, 1.0]))
            for V in views:
                for m in ROUGHNESS_EDGES:
                    for s in SHININESS_EDGES:
                        rows.append(np.concatenate([N, [m], V, [s], P, [0.0]]))
    data = np.array(rows, dtype=np.float32).astype(np.float64)
    return {
        "N": data[:, 0:3], "roughness": data[:, 3], "V": data[:, 4:7], "shininess": data[:, 7],
        "P": data[:, 8:11], "light_positions": lights,
        "light_intensities": np.full((2, 3), 0.5e14),
    }  # fmt: skip


def frame_bytes(light_positions: np.ndarray, light_intensities: np.ndarray) -> bytes:
    """A Frame uniform holding only lights (ambient 0), for the ``shade`` probe."""
    from ..shaders.interface import FrameValues, pack_frame

    eye = np.eye(4)
    values = FrameValues(
        view=eye, proj=eye, view_projection=eye, camera_position=np.zeros(3), exposure=1.0,
        ambient=np.zeros(3), light_positions=light_positions,
        light_intensities=light_intensities, background=np.zeros(3),
    )  # fmt: skip
    return pack_frame(values)


def shade_extremes(p: Probes | None = None) -> tuple[dict[str, np.ndarray], np.ndarray]:
    """(inputs, GPU output (n, 4): Blinn-Phong, Cook-Torrance, red and green) at the edges."""
    p = p or probes()
    x = extreme_inputs()
    a = np.hstack([x["N"], x["roughness"][:, None]])
    b = np.hstack([x["V"], x["shininess"][:, None]])
    frame = frame_bytes(x["light_positions"], x["light_intensities"])
    return x, p.run("shade", a, b, x["P"], frame=frame)


def error_tables(p: Probes | None = None) -> dict[str, list[dict[str, float]]]:
    p = p or probes()
    return {
        "beckmann": beckmann_table(p),
        "fresnel": fresnel_table(p),
        "geometry": geometry_table(p),
    }


def format_tables(tables: dict[str, list[dict[str, float]]]) -> str:
    lines = ["Beckmann D, max relative error (float32 GPU vs float64), tan θh/m ∈ [0, 3]:"]
    lines.append(f"  {'m':>8} {'(1−c²)/c²':>12} {'|N×H|²/c²':>12} {'gain':>8}")
    for r in tables["beckmann"]:
        gain = r["before"] / r["after"] if r["after"] else float("inf")
        lines.append(f"  {r['m']:8.0e} {r['before']:12.2e} {r['after']:12.2e} {gain:8.0f}×")
    lines.append("Fresnel F near V·H = 1, max relative error of F and of its base x:")
    lines.append(
        f"  {'θ(V,H)':>8} {'F: 1−V·H':>12} {'F: |V−H|²/2':>12} {'x: 1−V·H':>12} {'x: |V−H|²/2':>12}"
    )
    for r in tables["fresnel"]:
        lines.append(
            f"  {r['angle']:8.2g} {r['before']:12.2e} {r['after']:12.2e} "
            f"{r['x_before']:12.2e} {r['x_after']:12.2e}"
        )
    lines.append("Cook-Torrance G at grazing view, max relative error:")
    lines.append(f"  {'N·V':>8} {'G':>12} {'G/(N·V)':>12}")
    for r in tables["geometry"]:
        lines.append(f"  {r['n_dot_v']:8.0e} {r['g']:12.2e} {r['g_over_nv']:12.2e}")
    return "\n".join(lines)


if __name__ == "__main__":
    print(format_tables(error_tables()))
