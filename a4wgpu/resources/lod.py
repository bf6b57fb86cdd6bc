"""Error-bounded tessellation (``--lod auto``): generated meshes tessellated for their size on
screen, never finer than declared, so that the silhouette stays within ``LOD_PIXELS`` of the
true surface's.

The bound.  A mesh's triangles lie inside the surface they approximate, at most ``δ`` (object
units) from it: for a chord of angle ``α`` on a circle of radius r, the sagitta is
``r(1 − cos(α/2))``.  On MeshGenSphere (radius 1, ``N`` = divLongitude, ``M`` = divLatitude)
a cell spans ``2π/N`` by ``π/M`` and its two triangles fit in a cap of angular radius
``ρ = ½·√((2π/N)² + (π/M)²)`` (the half diagonal), so ``δ ≤ 1 − cos ρ``; on MeshGenCylinder
the side is exact along y and ``δ = 1 − cos(π/N)`` around it (caps share the side's polygon);
MeshGenPlane is exact at any division (``δ = 0``: positions, normal and uv are affine over the
square), so it is drawn as one cell where its material reads no texture (a textured one keeps
its mesh: the rounding of uv interpolated over other triangles moves lavapipe's 8-bit filtered
lookups by 2 levels where neighbouring texels differ a lot, tests/test_lod.py).
An object-space displacement ``δ`` moves the image of a point at depth ``z`` by at most
``δ·s·f·(1 + t)/z`` pixels, ``s`` the world matrix's largest stretch, ``f`` the focal length in
pixels and ``t`` the tangent of the image corner's off-axis angle (the ``x·δz/z²`` term of a
perspective division); with ``z`` the nearest depth of the object's bounding sphere this is a
bound for the whole object; where the sphere reaches the near plane (the camera inside or beside
it) ``z`` is the near plane's depth, since every point drawn lies beyond it. Objects wholly
outside the frustum are not drawn at all (``culling.py``). Levels are the declared divisions
times ``2^(−j/4)``; the coarsest level meeting ``δ·scale ≤ LOD_PIXELS`` is used. The coarser
mesh deviates from the declared one by at most its own ``δ`` (both lie inside the surface, the
declared one closer), so the rendered silhouettes differ by less than ``LOD_PIXELS``.
Per-fragment shading reads interpolated normals that are exact at the vertices, so the shading
error falls with the square of the cell size; tests/test_lod.py checks it against the declared
render. All of this holds for the built-in shaders, which shade per fragment: a user's shader
(which may light per vertex) keeps its declared mesh, and so does MeshGenTeapot (no deviation
bound derived for its patches).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from ..scene.model import MaterialDecl, MeshDecl, Scene, SceneObject
from .registry import MESHES

#: ``--lod``: the meshes as declared, or tessellated for their size on screen.  Stated here, in
#: the room that does the tessellating, so the API and the command line read it without the GPU.
LOD_MODES = ("declared", "auto")

#: The stated bound: silhouette deviation from the true surface, in pixels.
LOD_PIXELS = 0.25
#: How much farther (object units, radius 1) a lit material's triangles may lie from the
#: surface than the declared ones'.  A fragment's normal is the direction of the point the pixel's
#: ray hits on the triangle, so a coarser mesh turns it by about (δ − δ_declared)·tan θ (θ the
#: angle between ray and normal) whatever the size on screen; 2e-4 keeps the sharpest bundled
#: highlight (Blinn-Phong, shininess 50) within 1/255 (tests/test_lod.py).
LIT_SLACK = 2e-4
#: ... or, whichever allows more, how far (pixels) that turn may move the shading: the normal at a
#: hit point that moved (δ − δ_declared)·tan θ over a unit sphere is the declared mesh's normal
#: (δ − δ_declared)·tan θ·scale pixels away, so an object a few pixels wide may coarsen until
#: its shading is the declared one's sampled 1/500 pixel (times tan θ) off; 0.002 keeps the
#: bundled scenes at 160×120 within 1/255 (tests/test_view.py), 0.004 does not.
LIT_PIXELS = 0.002
#: Shaders whose colour does not depend on the normal: only the silhouette bound applies.
UNLIT = frozenset({"Ambient"})
#: Shaders whose colour moves too fast with the normal or the mesh for any coarsening: the mirror
#: (a reflected texture) and displacement (the mesh carries the height field).
DECLARED_ONLY = frozenset({"ReflectionMap", "DispMapped"})
#: Levels tried, as fractions of the declared divisions (finest first).
_LEVELS = tuple(2.0 ** (-j / 4) for j in range(0, 33))
#: Object-space bounding radius of each generator that has divisions (about its origin).
_BOUNDS = {"MeshGenSphere": 1.0, "MeshGenCylinder": math.sqrt(2.0), "MeshGenPlane": math.sqrt(2.0)}


def sphere_deviation(div_longitude: int, div_latitude: int) -> float:
    """Largest distance of a MeshGenSphere's triangles from the unit sphere (an upper bound)."""
    rho = 0.5 * math.hypot(2.0 * math.pi / div_longitude, math.pi / div_latitude)
    return 1.0 - math.cos(min(rho, math.pi / 2))


def cylinder_deviation(div_longitude: int) -> float:
    """Largest distance of a MeshGenCylinder's side from the unit cylinder: the sagitta."""
    return 1.0 - math.cos(math.pi / div_longitude)


def pixels_per_unit(
    world: np.ndarray, radius: float, view: np.ndarray, proj: np.ndarray, width: int, height: int
) -> float | None:
    """Pixels an object-space displacement of 1 moves the image at most, anywhere the object is
    drawn (bounding sphere ``radius`` about its origin); where the sphere reaches the near
    plane, the bound at the near plane (nothing nearer is drawn).  None for a non-finite
    matrix."""
    stretch = float(np.linalg.norm(world[:3, :3], 2))
    focal = max(proj[0, 0] * width, proj[1, 1] * height) / 2.0
    if abs(proj[3, 3] - 1.0) < 1e-12 and abs(proj[3, 2]) < 1e-12:  # orthographic
        return stretch * focal
    depth = -(view @ world[:, 3])[2]  # camera looks down −z
    nearest = depth - stretch * radius
    near = proj[2, 3] / proj[2, 2]  # transforms.perspective: a = far/(near − far), near·a
    if not math.isfinite(nearest):
        return None
    nearest = max(nearest, abs(near), 1e-9)
    corner = math.hypot(1.0 / proj[0, 0], 1.0 / proj[1, 1])
    return stretch * focal * (1.0 + corner) / nearest


def lod_params(
    kind: str,
    params: dict[str, object],
    scale: float,
    pixels: float = LOD_PIXELS,
    slack: float = math.inf,
) -> dict[str, object]:
    """The coarsest level of generator ``kind`` whose deviation δ has ``δ·scale ≤ pixels``
    (``scale``: pixels per object unit) and ``δ ≤ δ_declared + slack``; ``params`` (the
    declared ones) when none is coarser."""
    if kind == "MeshGenSphere":
        n, m = int(params["divLongitude"]), int(params["divLatitude"])  # type: ignore[call-overload]
        best, limit = (n, m), sphere_deviation(n, m) + slack
        for k in _LEVELS:
            cand = (max(3, math.ceil(k * n)), max(2, math.ceil(k * m)))
            dev = sphere_deviation(*cand)
            if dev * scale > pixels or dev > limit:
                break
            best = cand
        return {**params, "divLongitude": best[0], "divLatitude": best[1]}
    if kind == "MeshGenCylinder":
        n = int(params["divLongitude"])  # type: ignore[call-overload]
        best_n, limit = n, cylinder_deviation(n) + slack
        for k in _LEVELS:
            cand = max(3, math.ceil(k * n))
            dev = cylinder_deviation(cand)
            if dev * scale > pixels or dev > limit:
                break
            best_n = cand
        # The side is straight along y: one row renders the same positions, normals and uvs.
        return {**params, "divLongitude": best_n, "divLatitude": 1}
    if kind == "MeshGenPlane":  # flat: every division renders the same surface
        return {**params, "divLongitude": 1, "divLatitude": 1}
    return params


def lod_mesh(
    decl: MeshDecl,
    material: MaterialDecl,
    obj: SceneObject,
    view: np.ndarray,
    proj: np.ndarray,
    width: int,
    height: int,
    pixels: float | None = None,
) -> MeshDecl:
    """``decl`` re-tessellated for ``obj``'s size on screen (or ``decl`` itself) when drawn
    with ``material``; ``pixels`` defaults to ``LOD_PIXELS``."""
    pixels = LOD_PIXELS if pixels is None else pixels
    gen = decl.generator
    if gen is None or gen.type not in _BOUNDS or material.shader in DECLARED_ONLY:
        return decl
    if material.shader_file is not None:  # a user's shader may light per vertex
        return decl
    textured = any(i.texture is not None for i in material.inputs().values())
    if gen.type == "MeshGenPlane" and textured:
        return decl
    scale = pixels_per_unit(obj.world, _BOUNDS[gen.type], view, proj, width, height)
    if scale is None:
        return decl
    from . import meshes  # noqa: F401  (registers the generators)

    declared = MESHES.lookup(gen.type).defaults() | gen.kwargs()
    slack = math.inf if material.shader in UNLIT else max(LIT_SLACK, LIT_PIXELS / scale)
    params = lod_params(gen.type, declared, scale, pixels, slack)
    if params == declared:
        return decl
    ref = dataclasses.replace(gen, params=tuple(sorted(params.items())))
    return dataclasses.replace(decl, generator=ref)


def scene_meshes(scene: Scene, width: int, height: int) -> list[MeshDecl]:
    """Each drawable's mesh for a ``width``×``height`` image, in draw order (``lod_mesh``)."""
    view = scene.camera.view_matrix()
    proj = scene.camera.projection_matrix(width, height)
    out = []
    for obj in scene.drawables():
        assert obj.mesh is not None
        material = scene.material_of(obj)
        out.append(lod_mesh(scene.meshes[obj.mesh], material, obj, view, proj, width, height))
    return out
