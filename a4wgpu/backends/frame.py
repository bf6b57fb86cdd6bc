"""One description of a frame: what drawing a scene at a size draws, as plain frozen data.

``describe_frame(scene, width, height, backend=…, target_format=…, sample_count=…, lod=…)`` is
the one walk of a scene.  It returns the frame's uniform values and a draw list: per drawable
its variant, its mesh after LOD, whether it is culled (and why), its vertex layout (from
``shaders/attributes.py``), its bindings, its draw state, and its uniform bytes; plus the one
sampler state and the clear colour.  Every renderer reads it instead of the scene: the GPU
renderer (``gpu.py``, for ``wgsl`` and ``glsl``), the float64 reference (``numpy/``, whose
variants come from declared data), the exported web page (``web/bundle.py`` ships the draw and
sampler state as data ``page/a4wgpu.js`` reads) and ``a4wgpu plan``.

A moved camera (the viewer) changes only what ``in_view`` computes — which drawables are
culled and, with ``lod="auto"``, their meshes —; ``FrameDescription.for_camera`` re-derives
those through the same functions and keeps the rest.

Nothing here makes a GPU object: the meshes and textures a drawn object needs are built on the
CPU (through the ``ResourceCache``) and checked against ``Limits`` when given, so a bad or
oversized resource fails here, naming its file.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from .. import limits as resource_limits
from ..errors import A4Error
from ..resources import culling
from ..resources.loader import ResourceCache, located
from ..resources.lod import LOD_MODES, scene_meshes
from ..scene import transforms
from ..scene.model import Camera, MaterialDecl, MeshDecl, Scene, SceneObject
from ..shaders import interface
from ..shaders.attributes import ATTRIBUTES
from ..shaders.variants import Variant, declared_variant, derive_variant
from . import shader_backend
from .layout import DEPTH_FORMAT, TARGET_FORMATS, material_bindings

#: Why a drawable is left out of a frame.
OUTSIDE_VIEW = "outside the view frustum"


@dataclass(frozen=True)
class VertexAttribute:
    """One vertex buffer of a draw: one attribute, offset 0, stepped per vertex."""

    name: str
    format: str
    stride: int
    location: int


@dataclass(frozen=True)
class Binding:
    """One resource a draw binds: ``kind`` is ``uniform``, ``sampler``, ``2d`` or ``cube``;
    ``slot`` names what it holds (``frame``, ``object``, ``material``, ``sampler`` or the
    texture's material slot)."""

    group: int
    binding: int
    kind: str
    slot: str


@dataclass(frozen=True)
class DrawState:
    """The fixed-function state of a draw's pipeline (the course framework's)."""

    front_face: str = "ccw"  # "cw" for an object whose world matrix mirrors it (det < 0)
    cull_mode: str = "back"
    topology: str = "triangle-list"
    depth_format: str = DEPTH_FORMAT
    depth_compare: str = "less-equal"
    depth_write: bool = True
    target_format: str = "rgba8unorm"
    sample_count: int = 1


@dataclass(frozen=True)
class SamplerState:
    """The one sampler every texture is read through."""

    mag_filter: str = "linear"
    min_filter: str = "linear"
    mipmap_filter: str = "nearest"
    address_mode_u: str = "clamp-to-edge"
    address_mode_v: str = "clamp-to-edge"
    address_mode_w: str = "clamp-to-edge"


SAMPLER = SamplerState()


@dataclass(frozen=True)
class Limits:
    """What the target device takes: texture side and buffer size (``limits.py`` checks)."""

    max_texture_side: int
    max_buffer: int


@dataclass(frozen=True)
class Draw:
    """One drawable of the frame, in draw order."""

    obj: SceneObject
    material: MaterialDecl
    variant: Variant
    declared: MeshDecl  # the mesh as the scene declares it
    mesh: MeshDecl  # as drawn: after LOD
    culled: str | None  # why it is left out (``OUTSIDE_VIEW``); None: drawn
    layout: tuple[VertexAttribute, ...]
    bindings: tuple[Binding, ...]
    state: DrawState
    object_bytes: bytes  # the Object block, mWorld relative to the frame's origin
    # The Material block; None where the variant binds none or the draw was never in view
    # (nothing of a culled object is read until it comes into view: ``for_camera``).
    material_bytes: bytes | None
    built: bool  # its mesh and textures were built (and checked): it was in view

    @property
    def name(self) -> str:
        return self.obj.name


@dataclass(frozen=True)
class FrameDescription:
    """Everything one frame draws (``describe_frame``)."""

    scene: Scene
    width: int
    height: int
    backend: str
    target_format: str
    sample_count: int
    lod: str
    values: interface.FrameValues  # the Frame block's values (float64)
    frame_bytes: bytes
    clear: tuple[float, float, float, float]
    sampler: SamplerState
    draws: tuple[Draw, ...]
    resources: ResourceCache = dataclasses.field(repr=False, compare=False)
    limits: Limits | None = None

    @property
    def drawn(self) -> tuple[Draw, ...]:
        """The draws not culled, in draw order."""
        return tuple(d for d in self.draws if d.culled is None)

    @property
    def origin(self) -> Any:
        """The render origin every position is relative to (``interface.FrameValues``)."""
        return self.values.origin

    def for_camera(self, camera: Camera) -> FrameDescription:
        """This frame seen from a moved ``camera`` (a viewer's): culling and LOD re-derived
        (``in_view``), objects now in view described in full; variants, origin and the other
        draws' uniforms kept (the frame values are the caller's, relative to ``origin``)."""
        scene = dataclasses.replace(self.scene, camera=camera)
        seen = in_view(scene, self.width, self.height, self.lod, self.resources)
        draws = []
        for draw, (mesh, culled) in zip(self.draws, seen, strict=True):
            if culled is None and (not draw.built or mesh != draw.mesh):
                draw = _describe_draw(
                    self.scene, draw.obj, draw.variant, draw.declared, mesh, None, self.origin,
                    self.resources, self.limits,
                )  # fmt: skip
            draws.append(dataclasses.replace(draw, mesh=mesh, culled=culled))
        return dataclasses.replace(self, draws=tuple(draws))


def in_view(
    scene: Scene, width: int, height: int, lod: str, resources: ResourceCache, cull: bool = True
) -> list[tuple[MeshDecl, str | None]]:
    """Per drawable (draw order): its mesh — as declared, or with ``lod="auto"`` tessellated
    for its size on screen (``resources/lod.py`` states the bound) — and why it is culled
    (None: in view).  The part of a frame a moved camera changes."""
    if lod not in LOD_MODES:
        raise A4Error(f"unknown --lod {lod!r}; choose one of {', '.join(LOD_MODES)}")
    if lod == "auto":
        meshes = scene_meshes(scene, width, height)
    else:
        meshes = [scene.meshes[o.mesh] for o in scene.drawables() if o.mesh is not None]
    shown = culling.visible(scene, width, height, resources) if cull else [True] * len(meshes)
    return [(m, None if s else OUTSIDE_VIEW) for m, s in zip(meshes, shown, strict=True)]


def check_target(target_format: str, sample_count: int) -> None:
    """Refuse a target format or sample count no backend draws."""
    if target_format not in TARGET_FORMATS:
        raise A4Error(
            f"unknown target format {target_format!r}; choose one of {', '.join(TARGET_FORMATS)}"
        )
    if sample_count not in (1, 4):
        raise A4Error(f"MSAA sample count must be 1 or 4, got {sample_count}")
    if sample_count > 1 and target_format == "rgba32float":
        raise A4Error("rgba32float targets do not support multisampling; use rgba16float")


def vertex_layout(variant: Variant) -> tuple[VertexAttribute, ...]:
    """The variant's vertex buffers, from the one attribute table, location = order."""
    return tuple(
        VertexAttribute(name, ATTRIBUTES[name].format, ATTRIBUTES[name].stride, location)
        for location, name in enumerate(variant.attributes)
    )


def bindings(variant: Variant) -> tuple[Binding, ...]:
    """Groups 0 (frame) and 1 (object) and the variant's material group (group 2)."""
    slots = {"uniform": "material", "sampler": "sampler"}
    material = zip(material_bindings(variant), variant.bindings, strict=True)
    return (
        Binding(0, 0, "uniform", "frame"),
        Binding(1, 0, "uniform", "object"),
        *(Binding(2, e["binding"], e["type"], slots.get(s, s)) for e, s in material),
    )


def draw_state(variant: Variant, mirrored: bool) -> DrawState:
    """The draw state of ``variant`` for an object that mirrors (clockwise fronts) or not."""
    return DrawState(
        front_face="cw" if mirrored else "ccw",
        target_format=variant.target_format,
        sample_count=variant.sample_count,
    )


def pipeline_state(state: DrawState, layout: tuple[VertexAttribute, ...]) -> dict[str, Any]:
    """The parts of a render pipeline's descriptor that ``state`` and ``layout`` fix, in
    wgpu-py's names: what the GPU renderer builds and (in WebGPU's camelCase) the page."""
    return {
        "buffers": [
            {
                "array_stride": a.stride,
                "step_mode": "vertex",
                "attributes": [{"format": a.format, "offset": 0, "shader_location": a.location}],
            }
            for a in layout
        ],
        "primitive": {
            "topology": state.topology,
            "front_face": state.front_face,
            "cull_mode": state.cull_mode,
        },
        "depth_stencil": {
            "format": state.depth_format,
            "depth_write_enabled": state.depth_write,
            "depth_compare": state.depth_compare,
        },
        "multisample": {"count": state.sample_count},
        "targets": [{"format": state.target_format}],
    }


def describe_frame(
    scene: Scene,
    width: int,
    height: int,
    *,
    backend: str = "wgsl",
    target_format: str = "rgba8unorm",
    sample_count: int = 1,
    lod: str = "declared",
    resources: ResourceCache | None = None,
    limits: Limits | None = None,
    cull: bool = True,
    shader_backends: Callable[[str], Any] = shader_backend,
    language_of: Callable[[MaterialDecl], str] | None = None,
) -> FrameDescription:
    """The frame of ``scene`` drawn at ``width``×``height`` on ``backend`` (``wgsl``,
    ``glsl``: variants from the shader text; ``numpy``: from declared data).

    ``limits``: check the meshes and textures drawn against them; ``cull=False`` draws every
    object (the exported page, whose camera moves freely); ``shader_backends``: the shader
    backend of a name (a renderer's own); ``language_of``: the shader backend of a material
    (default: ``backend``; the page runs a user's GLSL through naga on any backend)."""
    check_target(target_format, sample_count)
    resources = resources or ResourceCache()
    values = interface.frame_values(scene, width, height)
    seen = in_view(scene, width, height, lod, resources, cull)

    def variant_of(material: MaterialDecl) -> Variant:
        language = language_of(material) if language_of else backend
        target = {"target_format": target_format, "sample_count": sample_count}
        if language == "numpy":
            return declared_variant(scene, material, **target)
        scan = shader_backends(language).scan_source
        return derive_variant(scene, material, language, scan, **target)

    variants: dict[str, Variant] = {}
    draws = []
    for obj, (mesh, culled) in zip(scene.drawables(), seen, strict=True):
        material = scene.material_of(obj)
        if material.name not in variants:
            variants[material.name] = variant_of(material)
        assert obj.mesh is not None
        declared = scene.meshes[obj.mesh]
        variant = variants[material.name]
        draw = _describe_draw(
            scene, obj, variant, declared, mesh, culled, values.origin, resources, limits
        )
        draws.append(draw)
    bg = scene.background
    return FrameDescription(
        scene, width, height, backend, target_format, sample_count, lod, values,
        interface.pack_frame(values), (float(bg[0]), float(bg[1]), float(bg[2]), 1.0), SAMPLER,
        tuple(draws), resources, limits,
    )  # fmt: skip


def _describe_draw(
    scene: Scene,
    obj: SceneObject,
    variant: Variant,
    declared: MeshDecl,
    mesh: MeshDecl,
    culled: str | None,
    origin: Any,
    resources: ResourceCache,
    limits: Limits | None,
) -> Draw:
    """One drawable; a drawn one's mesh and textures built (and checked against ``limits``)."""
    material = scene.material_of(obj)
    material_bytes = None
    if culled is None:
        normal_size = _preflight(scene, material, variant, mesh, resources, limits)
        if variant.material_uniform:
            material_bytes = interface.pack_material(material, normal_size)
    return Draw(
        obj, material, variant, declared, mesh, culled, vertex_layout(variant), bindings(variant),
        draw_state(variant, transforms.mirrors(obj.world)), interface.pack_object(obj, origin),
        material_bytes, culled is None,
    )  # fmt: skip


def _preflight(
    scene: Scene,
    material: MaterialDecl,
    variant: Variant,
    mesh: MeshDecl,
    resources: ResourceCache,
    limits: Limits | None,
) -> tuple[int, int]:
    """Build the mesh, textures and cube map a drawn object needs, check them against
    ``limits``; returns the normal texture's size (the GLSL DispMapped's normalTextureSize)."""
    with located(mesh):  # a generator's own errors, too, name the declaration
        built = resources.mesh(mesh, tangents="vTangent" in variant.attributes)
        if limits is not None:
            resource_limits.check_mesh_buffers(
                built.vertex_count, built.triangle_count, f"mesh {mesh.name!r}", limits.max_buffer
            )
    normal_size = (0, 0)
    for slot in variant.texture_slots:
        if slot == "environment":
            cube = scene.environment
            assert cube is not None
            with located(cube):
                faces = resources.cubemap(cube)
                if limits is not None:
                    what = f"a face of cube map {cube.name!r}"
                    resource_limits.check_texture(
                        faces.shape[1:], what, limits.max_texture_side, cube=True
                    )
            continue
        tex = scene.textures[material.inputs()[slot].texture]
        with located(tex):
            pixels = resources.texture(tex)
            if limits is not None:
                what = f"texture {tex.name!r}"
                resource_limits.check_texture(pixels.shape, what, limits.max_texture_side)
        if slot == "normal":
            normal_size = (pixels.shape[1], pixels.shape[0])
    return normal_size
