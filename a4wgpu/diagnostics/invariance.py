"""Invariance checks: transformations of a whole scene that must not change its picture.

Each check renders the scene as loaded and a transformed copy (made with
``dataclasses.replace``; the loaded scene is never changed) through one backend into rgba8unorm
and reports Δ, the largest difference of any pixel channel in 1/255 steps, against the stated
bound of the check.  The transformations (docs/stability.md, "Invariance checks"):

* ``scale S``: every object, the camera's position, the lights, near, far and the image-plane
  size multiplied by S (object-space displacement scales with its object); light intensity
  multiplied by S² so I/r² is unchanged.  The picture is the same in exact arithmetic.
* ``translate T``: everything moved by (T, −T/2, T/3).
* ``rotate``: world and camera rotated together (skipped where a cube map is sampled: the
  environment is fixed in the world, so its picture does turn).
* ``split light``: the first point light replaced by two at its place, of half its intensity.
* ``exposure ×K``: exposure × K, every light (ambient included) ÷ K (not applicable where a
  sky box or mirror shows the environment, which exposure scales with no light to trade).
* ``mirror``: each object whose generated mesh is symmetric under x → −x and whose material
  reads no texture, mirrored in its own x (scale (−1, 1, 1) first): the same surface, drawn
  with the winding reversed and a negative determinant.
* ``reorder``: the objects in reverse order.
* ``unused declarations``: a texture, a mesh and a material that nothing uses, added.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Iterable
from dataclasses import dataclass

import numpy as np

from ..errors import A4Error
from ..scene import transforms
from ..scene.model import (
    GeneratorRef,
    MaterialDecl,
    MeshDecl,
    Origin,
    Scene,
    SceneObject,
    TextureDecl,
)

SCALES = (1e-9, 1e-6, 1e-3, 1e3, 1e6, 1e9)
TRANSLATIONS = (1e3, 1e5, 1e7, 1e9)
ROTATION_DEGREES = (37.0, -23.0, 61.0)
EXPOSURE_FACTOR = 1000.0
# Meshes whose generated surface is symmetric under x → −x in object space.
MIRROR_SYMMETRIC = ("MeshGenSphere", "MeshGenCube", "MeshGenPlane", "MeshGenCylinder")

# Bounds in 1/255 steps of rgba8unorm (the largest channel difference of any pixel):
# ``pixels`` is how many pixels may exceed ``delta``; ``worst`` caps them.
Render = Callable[[Scene, tuple[int, int]], np.ndarray]


@dataclass(frozen=True)
class Bound:
    """Δ ≤ ``delta`` at all pixels but at most ``pixels`` of them, which stay ≤ ``worst``."""

    delta: int
    pixels: int = 0
    worst: int = 0

    def holds(self, diff: np.ndarray) -> bool:
        over = diff > self.delta
        return int(over.sum()) <= self.pixels and (not over.any() or diff.max() <= self.worst)

    def __str__(self) -> str:
        text = f"Δ ≤ {self.delta}"
        if self.pixels:
            text += f" (≤ {self.worst} at {self.pixels} px)"
        return text


# Scale, translation, rotation, mirroring change every float32 rounding of positions: shading
# moves by a rounding step, and a pixel centre on an edge (to rounding) may change triangle.
GEOMETRY_BOUND = Bound(1, pixels=2, worst=255)
# Intensities halved / traded against exposure: float32 products in another order.
SHADING_BOUND = Bound(1)
# Reordered objects, unused declarations: the same draws (no coplanar surfaces in the bundled
# scenes), the same pixels.
EXACT_BOUND = Bound(0)


@dataclass(frozen=True)
class Check:
    """One transformation of a scene and the bound its render must keep."""

    name: str
    transform: Callable[[Scene], Scene]
    bound: Bound


@dataclass(frozen=True)
class Outcome:
    """A check's result: Δ (largest channel difference, 1/255 steps) and pixels over the
    bound's ``delta``; ``skipped`` says why a check does not apply."""

    scene: str
    check: str
    bound: Bound
    delta: int = 0
    over: int = 0
    skipped: str | None = None
    error: str | None = None

    @property
    def ok(self) -> bool:
        return self.skipped is not None or (self.error is None and self._holds)

    @property
    def _holds(self) -> bool:
        return self.over <= self.bound.pixels and (self.over == 0 or self.delta <= self.bound.worst)


class NotApplicable(Exception):
    """A check that does not apply to a scene (the reason is the message)."""


# --- the transformations -------------------------------------------------------------------------


def _affine(scene: Scene, m: np.ndarray, intensity_factor: float = 1.0) -> Scene:
    """Every world matrix left-multiplied by the similarity ``m`` (uniform scale × rotation +
    translation); the camera keeps its own axes' lengths, its near/far/image size scale with
    m; light positions move with m, point intensities × ``intensity_factor``."""
    s = float(np.cbrt(np.linalg.det(m[:3, :3])))
    objects = tuple(dataclasses.replace(o, world=m @ o.world) for o in scene.objects)
    unscale = np.diag([1 / s, 1 / s, 1 / s, 1.0])
    cam = scene.camera
    camera = dataclasses.replace(
        cam,
        world=m @ cam.world @ unscale,
        near=cam.near * s,
        far=cam.far * s,
        image_size=(cam.image_size[0] * s, cam.image_size[1] * s),
    )
    lights = tuple(
        dataclasses.replace(
            light,
            position=m[:3, :3] @ light.position + m[:3, 3],
            intensity=tuple(c * intensity_factor for c in light.intensity),
        )
        for light in scene.lights
    )
    return dataclasses.replace(scene, objects=objects, camera=camera, lights=lights)


def scaled(scene: Scene, s: float) -> Scene:
    """The whole scene scaled by ``s`` about the origin, intensities × s² (I/r² unchanged)."""
    return _affine(scene, transforms.scaling(s, s, s), s * s)


def translated(scene: Scene, t: float) -> Scene:
    """The whole scene moved by (t, −t/2, t/3)."""
    return _affine(scene, transforms.translation(t, -t / 2, t / 3))


def rotated(scene: Scene, degrees: tuple[float, float, float] = ROTATION_DEGREES) -> Scene:
    """World and camera rotated together (a cube map would turn with it: not applicable)."""
    if scene.environment is not None:
        raise NotApplicable("the cube map is fixed in the world")
    return _affine(scene, transforms.rotation_xyz(*degrees))


def split_light(scene: Scene) -> Scene:
    """The first point light replaced by two of half its intensity at the same place."""
    if not scene.lights:
        raise NotApplicable("no point light")
    if len(scene.lights) >= 16:
        raise NotApplicable("16 point lights already")
    first = scene.lights[0]
    half = tuple(c / 2 for c in first.intensity)
    twins = (
        dataclasses.replace(first, intensity=half),
        dataclasses.replace(first, name=first.name + " (twin)", intensity=half),
    )
    return dataclasses.replace(scene, lights=twins + scene.lights[1:])


UNLIT_SHADERS = ("Environment", "ReflectionMap")  # exposure × the environment: no light to trade


def exposure_traded(scene: Scene, k: float = EXPOSURE_FACTOR) -> Scene:
    """Exposure × k, every light intensity (ambient included) ÷ k."""
    unlit = sorted(
        {m.shader for m in map(scene.material_of, scene.drawables())} & set(UNLIT_SHADERS)
    )
    if unlit:
        raise NotApplicable(f"{', '.join(unlit)} scale(s) the environment by exposure, not a light")
    lights = tuple(
        dataclasses.replace(light, intensity=tuple(c / k for c in light.intensity))
        for light in scene.lights
    )
    camera = dataclasses.replace(scene.camera, exposure=scene.camera.exposure * k)
    ambient = tuple(c / k for c in scene.ambient)
    return dataclasses.replace(scene, camera=camera, lights=lights, ambient=ambient)


def _mirrorable(scene: Scene, obj: SceneObject) -> bool:
    if obj.mesh is None:
        return False
    mesh = scene.meshes[obj.mesh]
    material = scene.material_of(obj)
    symmetric = mesh.generator is not None and mesh.generator.type in MIRROR_SYMMETRIC
    plain = not any(i.is_texture for i in material.inputs().values())
    return symmetric and plain and material.shader != "DispMapped"


def mirrored(scene: Scene) -> Scene:
    """Each x-symmetric, untextured object mirrored in its own x (a negative determinant)."""
    flip = transforms.scaling(-1.0, 1.0, 1.0)
    chosen = [o for o in scene.objects if _mirrorable(scene, o)]
    if not chosen:
        raise NotApplicable("no untextured object with an x-symmetric generated mesh")
    objects = tuple(
        dataclasses.replace(o, world=o.world @ flip) if _mirrorable(scene, o) else o
        for o in scene.objects
    )
    return dataclasses.replace(scene, objects=objects)


def reordered(scene: Scene) -> Scene:
    """The objects in reverse order."""
    return dataclasses.replace(scene, objects=scene.objects[::-1])


def with_unused_declarations(scene: Scene) -> Scene:
    """A texture, a mesh and a material nobody uses, added to the declarations."""
    origin = Origin(str(scene.path))
    texture = TextureDecl("a4 unused texture", origin, generator=GeneratorRef("TexGenUV"))
    mesh = MeshDecl("a4 unused mesh", origin, generator=GeneratorRef("MeshGenCube"))
    material = MaterialDecl("a4 unused material", origin, shader="Phong")
    return dataclasses.replace(
        scene,
        textures={**scene.textures, texture.name: texture},
        meshes={**scene.meshes, mesh.name: mesh},
        materials={**scene.materials, material.name: material},
    )


def checks(
    scales: Iterable[float] = SCALES, translations: Iterable[float] = TRANSLATIONS
) -> list[Check]:
    """The checks in the order they run, each with its bound."""
    out = [Check(f"scale {s:g}", lambda sc, s=s: scaled(sc, s), GEOMETRY_BOUND) for s in scales]
    out += [
        Check(f"translate {t:g}", lambda sc, t=t: translated(sc, t), GEOMETRY_BOUND)
        for t in translations
    ]
    out += [
        Check("rotate", rotated, GEOMETRY_BOUND),
        Check("split light", split_light, SHADING_BOUND),
        Check(f"exposure ×{EXPOSURE_FACTOR:g}", exposure_traded, SHADING_BOUND),
        Check("mirror", mirrored, GEOMETRY_BOUND),
        Check("reorder", reordered, EXACT_BOUND),
        Check("unused declarations", with_unused_declarations, EXACT_BOUND),
    ]
    return out


def channel_delta(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(H, W) largest rgb difference per pixel of two rgba8 images, in 1/255 steps."""
    return np.abs(a[..., :3].astype(np.int16) - b[..., :3].astype(np.int16)).max(axis=-1)


def run_checks(
    scene: Scene, size: tuple[int, int], render: Render, selected: Iterable[Check] | None = None
) -> list[Outcome]:
    """Every check on ``scene`` at ``size`` through ``render(scene, size)`` (rgba8)."""
    base = render(scene, size)
    outcomes = []
    for check in selected if selected is not None else checks():
        try:
            variant = check.transform(scene)
        except NotApplicable as why:
            outcomes.append(Outcome(scene.name, check.name, check.bound, skipped=str(why)))
            continue
        try:
            image = render(variant, size)
        except A4Error as exc:
            outcomes.append(Outcome(scene.name, check.name, check.bound, error=str(exc)))
            continue
        diff = channel_delta(image, base)
        over = int((diff > check.bound.delta).sum())
        outcomes.append(Outcome(scene.name, check.name, check.bound, int(diff.max()), over))
    return outcomes


def format_outcome(o: Outcome) -> str:
    """One line of the table ``a4wgpu stress --invariance`` prints."""
    head = f"{o.scene:26s} {o.check:22s}"
    if o.skipped is not None:
        return f"{head} skipped: {o.skipped}"
    if o.error is not None:
        return f"{head} FAILED: {o.error}"
    status = "ok" if o.ok else "OVER"
    return (
        f"{head} Δ {o.delta:3d}/255 ({o.over:4d} px > {o.bound.delta})  bound {o.bound}  {status}"
    )


__all__ = [
    "Bound",
    "Check",
    "NotApplicable",
    "Outcome",
    "channel_delta",
    "checks",
    "exposure_traded",
    "format_outcome",
    "mirrored",
    "reordered",
    "rotated",
    "run_checks",
    "scaled",
    "split_light",
    "translated",
    "with_unused_declarations",
]
