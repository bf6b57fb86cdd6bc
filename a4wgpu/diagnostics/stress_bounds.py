"""The bound of every case of the numerical-stability catalogue (``scenes/stress/``,
docs/stability.md): how far a GPU render may be from the numpy float64 reference, as
Δ/peak = max |GPU − numpy| / max(1, numpy's peak) over rgb, at any render size (``a4wgpu
stress`` checks 64×48 and 161×121), and why.

The reference of a textured case is numpy with lavapipe's 8-bit texture filter emulated
(``filtering="unorm8"``), so the bound measures float32 against float64, not two filters; an
untextured case is compared with the exact reference.  A case without its own entry has the
default bound of its kind.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..scene.model import Scene


@dataclass(frozen=True)
class CaseBound:
    """Δ/peak allowed against the reference (None: no bound, finiteness only) and why."""

    rel: float | None
    reason: str

    def holds(self, rel: float | None) -> bool:
        return self.rel is None or (rel is not None and rel <= self.rel)


UNTEXTURED = CaseBound(1e-4, "float32 shading against float64 (measured ≤ 5e-6 on most cases)")
TEXTURED = CaseBound(1e-3, "float32 against float64 with the same 8-bit texture filter "
                     "(measured ≤ 2.2e-4 on most cases)")  # fmt: skip

#: Cases whose conditioning needs a bound of its own (measured at 64×48 → 161×121).
CASES: dict[str, CaseBound] = {
    "highlight_sharp": CaseBound(
        5e-4,
        "the stiff regime: D's float32 error is input-bound, "
        "≈ 2t·δθ/m with δθ ≈ 1e-7 the direction error of rounded unit "
        "vectors (1.9e-4 → 6.8e-5)",
    ),
    "grazing": CaseBound(
        2e-3,
        "shininess 1e4 and roughness 1e-3 at N·V → 0: pow and D amplify "
        "the ~1e-7 direction error of the rounded inputs by s·tan θh ≈ 1e4 at "
        "the silhouette pixel (1.4e-6 → 3.0e-4)",
    ),
    "light_on_surface": CaseBound(
        1e-3,
        "I/r² at r → 0 amplifies the float32 rounding of the "
        "positions, δr ≈ 6e-8·|p| (|p| ≈ 5, eye-relative), by 2/r: a pixel "
        "centre nearer the light is worse (2.0e-4 → 5.3e-4)",
    ),
    "bump_radius_0.5": CaseBound(
        5e-3,
        "tangent-space disc normals: the 8-bit filter "
        "emulation matches 99.99 % of lavapipe's texels, the rest "
        "are one level off, which tilts N by up to 2/255 at a disc "
        "edge (6.4e-3 exact / 1.3e-3 emulated at 161×121)",
    ),
    "bump_radius_1.5": CaseBound(
        5e-3,
        "as bump_radius_0.5: one-level filter misses at facet "
        "edges tilt N (2.0e-3 emulated at 161×121)",
    ),
    "disp_normals_huge": CaseBound(
        1e-1,
        "dispMagnitude k = 1e6 with displacedNormals: the "
        "normal of P_u + N·k·h_u, P_v + N·k·h_v is ill-conditioned — "
        "float32's error in the interpolated gradient, ≈ 6e-8·|slope|, "
        "times k is comparable to |P_u|; one float32 ulp of uv moves "
        "numpy's own render by 1.7e-3 (64×48) and 3.5e-3 (161×121) "
        "(scripts/disp_normals_sensitivity.py): 3.6e-4 at 64×48 → "
        "4.5e-2 at 161×121, about 13 ulps there",
    ),
    "normal_texel_128": CaseBound(
        None,
        "texels 127/128 filter to a ≈ zero normal whose "
        "direction is rounding noise of the filter weights: only "
        "finiteness is defined",
    ),
}


def uses_texture(scene: Scene) -> bool:
    """Whether a material of ``scene`` samples a texture or the cube map."""
    return any(
        inp.is_texture for m in scene.materials.values() for inp in m.inputs().values()
    ) or any(m.shader in ("ReflectionMap", "Environment") for m in scene.materials.values())


def case_bound(case: str, scene: Scene) -> CaseBound:
    """The bound of stress case ``case`` (its scene's file stem)."""
    return CASES.get(case) or (TEXTURED if uses_texture(scene) else UNTEXTURED)


def reference_filtering(scene: Scene) -> str:
    """The numpy texture filter a GPU render of ``scene`` is measured against."""
    return "unorm8" if uses_texture(scene) else "exact"
