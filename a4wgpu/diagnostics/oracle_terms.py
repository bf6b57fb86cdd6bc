"""How far a rasterising backend is from the oracle, per shading term and per region.

The oracle (``a4wgpu.backends.oracle``) shades the exact surfaces; every other backend shades
tessellated meshes with guarded float32 or float64 equations.  The two differ by construction
along silhouettes and occlusion edges (a tessellated sphere is a polygon inscribed in the
circle, its pixels near the edge show another object or its normals are the most bent) and a
little everywhere (interpolated normals and uvs of flat triangles).  So the differences are
split by the oracle's own picture:

* the *term* of a pixel is the shader of the object the oracle shows there, with "textured"
  when that material reads a texture or the cube map (``term_of``);
* *interior* pixels are those more than two pixels (4-neighbour steps) from any edge of the
  oracle's object map — where the object shown changes, the background included
  (``interior_mask``); the rest of the pixels both backends cover are the *silhouette* band.

Each term has a stated bound per region (:data:`BOUNDS`, rgba8, in [0, 1] units), measured by
``scripts/oracle_bounds.py`` on every bundled scene the oracle supports at 64×48, 161×121 and
400×300 against numpy (exact and unorm8 texture filters) and wgsl (docs/design.md, "The
oracle").
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..scene.model import Scene

LEVEL = 1.0 / 255.0

#: term → (interior bound: rgba8 max abs in [0, 1] units; silhouette band: the share of its
#: pixels allowed to differ by more than the interior bound).  Measured by
#: scripts/oracle_bounds.py (docs/design.md, "The oracle").
BOUNDS: dict[str, tuple[float, float]] = {
    # term: (interior, band share)   measured max: interior levels, band share (any backend)
    "Ambient": (0 * LEVEL, 0.02),  # 0, 0 %: a constant colour is exact
    "CookTorrance": (2 * LEVEL, 0.02),  # 1, 0 %
    "Environment textured": (2 * LEVEL, 0.02),  # 1, 0 %: the sky box is flat, the cube exact
    "NormalMapped textured": (12 * LEVEL, 0.03),  # 11 (unorm8 filter; exact 6), 1.1 %
    "Phong": (4 * LEVEL, 0.02),  # 3, 0.6 %
    "Phong textured": (20 * LEVEL, 0.02),  # 18 (coastlines of the planet map), 0.5 %
    "ReflectionMap textured": (5 * LEVEL, 0.06),  # 4, 3.0 %: the mirror doubles normal errors
}
#: A term no measurement covers: one level inside, 1 % of the band.
UNSTATED = (LEVEL, 0.01)


@dataclass(frozen=True)
class TermMetrics:
    """One term's differences between a backend and the oracle on the pixels both cover."""

    term: str
    interior_max: float  # rgba8 max abs, [0, 1] units
    interior_px: int
    silhouette_max: float
    silhouette_px: int
    silhouette_over: int  # band pixels off by more than the term's interior bound

    @property
    def bounds(self) -> tuple[float, float]:
        """(interior max abs, share of the silhouette band allowed over that)."""
        return BOUNDS.get(self.term, UNSTATED)

    @property
    def silhouette_share(self) -> float:
        return self.silhouette_over / self.silhouette_px if self.silhouette_px else 0.0

    def exceeds(self) -> bool:
        interior, share = self.bounds
        return not (self.interior_max <= interior + 1e-12 and self.silhouette_share <= share)


def term_of(scene: Scene, drawable: int) -> str:
    """The term label of drawable number ``drawable``: its shader, "textured" when it samples
    a texture or the cube map."""
    obj = scene.drawables()[drawable]
    material = scene.material_of(obj)
    textured = (
        material.shader in ("ReflectionMap", "Environment")
        or (material.shader != "Ambient" and any(i.is_texture for i in material.inputs().values()))
        or (material.shader == "Ambient" and material.diffuse.is_texture)
    )
    return material.shader + (" textured" if textured else "")


def interior_mask(drawable: np.ndarray) -> np.ndarray:
    """(H, W) bool: pixels more than two pixels from any edge of the object map ``drawable``
    ((H, W) int, −1 for the background)."""
    from .compare import off_silhouette  # compare imports this module

    out = np.zeros(drawable.shape, dtype=bool)
    for index in np.unique(drawable):
        if index >= 0:
            out |= off_silhouette(drawable == index)
    return out


def term_metrics(
    terms: tuple[str, ...],
    drawable: np.ndarray,
    oracle8: np.ndarray,
    other8: np.ndarray,
    compared: np.ndarray,
) -> list[TermMetrics]:
    """Per term (sorted by name): the max abs difference of two rgba8 images on the
    ``compared`` pixels, interior and silhouette band apart; ``terms`` holds the term of each
    drawable (:func:`term_of`), ``drawable`` the oracle's object map."""
    diff = np.abs(oracle8[..., :3].astype(np.int32) - other8[..., :3].astype(np.int32))
    diff = diff.max(axis=-1) / 255.0
    inner = interior_mask(drawable)
    by_term: dict[str, list[np.ndarray]] = {}
    for index in np.unique(drawable[compared]):
        if index >= 0:
            by_term.setdefault(terms[index], []).append(compared & (drawable == index))
    out = []
    for term, masks in sorted(by_term.items()):
        mask = np.logical_or.reduce(masks)
        interior, band = mask & inner, mask & ~inner
        limit = BOUNDS.get(term, UNSTATED)[0]
        out.append(TermMetrics(
            term,
            float(diff[interior].max()) if interior.any() else 0.0, int(interior.sum()),
            float(diff[band].max()) if band.any() else 0.0, int(band.sum()),
            int((diff[band] > limit + 1e-12).sum()),
        ))  # fmt: skip
    return out
