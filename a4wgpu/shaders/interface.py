"""The uniform interface (docs/design.md §3): one description, three renderings.

``UNIFORM_BLOCKS`` below is the only place the uniform blocks are written.  From it come

- the WGSL structs and their ``var<uniform>`` bindings (``wgsl_uniforms``), pasted by the WGSL
  preprocessor wherever a shader says ``#include <uniforms>`` (``wgsl/chunks/interface.wgsl``);
- the std140 GLSL blocks the GLSL translator declares (``glsl_block``; the translator reads
  ``UNIFORM_BLOCKS`` through its ``interface_blocks``);
- the byte layout the packers fill (``block_layout``, ``pack_block``), shared by both GPU
  backends, which bind the same buffers.

WGSL's uniform address space and std140 agree for the types used here (a vec3 aligned to 16, a
scalar after a vec3 packed into its last 4 bytes, arrays and matrix columns 16 bytes apart), so
one offset table serves both; ``block_dtype`` states it as a numpy structured dtype, which
``pack_block`` fills.  Adding a uniform is one ``Field`` here plus the value its packer
writes; ``tests/test_interface.py`` checks on the GPU that WGSL, GLSL and the bytes agree.

The values themselves are computed in float64 by ``frame_values`` & co. — the numpy backend
uses those directly — and packed to float32 here for the GPU backends.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cache

import numpy as np

from ..scene import transforms
from ..scene.model import MAX_POINT_LIGHTS, MaterialDecl, Scene, SceneObject
from .providers import MATERIAL_UNIFORM_BINDING


@dataclass(frozen=True)
class UniformType:
    """A type a uniform may have, with its WGSL and GLSL names and its std140 shape."""

    wgsl: str
    glsl: str
    size: int  # bytes
    align: int  # bytes
    columns: int  # matrix columns, each 16 bytes apart; 1 for scalars and vectors
    rows: int  # components per column
    integer: bool = False


TYPES = {
    t.glsl: t
    for t in (
        UniformType("f32", "float", 4, 4, 1, 1),
        UniformType("i32", "int", 4, 4, 1, 1, integer=True),
        UniformType("vec2<f32>", "vec2", 8, 8, 1, 2),
        UniformType("vec3<f32>", "vec3", 12, 16, 1, 3),
        UniformType("vec4<f32>", "vec4", 16, 16, 1, 4),
        UniformType("mat3x3<f32>", "mat3", 48, 16, 3, 3),
        UniformType("mat4x4<f32>", "mat4", 64, 16, 4, 4),
    )
}


@dataclass(frozen=True)
class Field:
    """One uniform: its name (WGSL and the packers), its type (a key of ``TYPES``), an array
    length (None: not an array), a comment for the generated WGSL and, where the course
    framework's GLSL calls it otherwise (its prelude's ``colDiffuse``), that GLSL name."""

    name: str
    type: str
    count: int | None = None
    comment: str = ""
    glsl: str = ""

    @property
    def glsl_name(self) -> str:
        return self.glsl or self.name


@dataclass(frozen=True)
class UniformBlock:
    """A uniform buffer: WGSL ``struct`` + ``var<uniform>``, GLSL ``uniform A4<struct>``."""

    struct: str  # WGSL struct name; the GLSL block is "A4" + struct
    var: str  # WGSL variable name
    group: int
    binding: int
    fields: tuple[Field, ...]
    comment: str = ""

    @property
    def glsl_name(self) -> str:
        return "A4" + self.struct


FRAME = UniformBlock(
    "Frame", "frame", 0, 0,
    (
        Field("mView", "mat4"),
        Field("mProj", "mat4"),
        Field("mViewProjection", "mat4"),
        Field("worldCam", "vec3"),
        Field("exposure", "float"),
        Field("ambientLightIntensity", "vec3"),
        Field("numLights", "int"),
        Field("lightPosition", "vec3", MAX_POINT_LIGHTS, "16-byte stride, as std140"),
        Field("lightIntensity", "vec3", MAX_POINT_LIGHTS),
    ),
    "Per frame: the camera, the exposure and the lights.",
)  # fmt: skip
OBJECT = UniformBlock(
    "Object", "obj", 1, 0,
    (
        Field("mWorld", "mat4"),
        Field("mWorldIT", "mat3", comment="inverse transpose of mWorld's upper 3x3"),
    ),
    "Per object: its world matrix and the normals' matrix.",
)  # fmt: skip
MATERIAL = UniformBlock(
    "Material", "material", 2, MATERIAL_UNIFORM_BINDING,
    (
        Field("diffuseColor", "vec4", glsl="colDiffuse"),
        Field("specularColor", "vec4", glsl="colSpecular"),
        Field("normalColor", "vec4", glsl="colNormal"),
        Field("shininess", "float"),
        Field("roughness", "float"),
        Field("dispMagnitude", "float"),
        # The GLSL 1.20 DispMapped reference needs it for DISPLACED_NORMALS (1.20 has no
        # textureSize); WGSL has textureDimensions and does not read it. The one uniform the
        # course framework never had.
        Field("normalTextureSize", "vec2", comment="normal-slot texture size in texels; 0: none"),
    ),
    "Per material: constant-colour providers read their colour here; textured ones ignore it.",
)  # fmt: skip
UNIFORM_BLOCKS = (FRAME, OBJECT, MATERIAL)


# --- layout --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Slot:
    """Where a field lives in its buffer."""

    field: Field
    type: UniformType
    offset: int  # bytes from the start of the buffer
    stride: int  # bytes between array elements (0: not an array)


def _round_up(n: int, to: int) -> int:
    return -(-n // to) * to


@cache
def block_layout(block: UniformBlock) -> tuple[tuple[Slot, ...], int]:
    """(each field's slot, the buffer size in bytes), by the std140 = WGSL uniform rules."""
    slots, offset = [], 0
    for f in block.fields:
        t = TYPES[f.type]
        if f.count is None:
            offset = _round_up(offset, t.align)
            slots.append(Slot(f, t, offset, 0))
            offset += t.size
            continue
        stride = _round_up(t.size, 16)
        if t.columns > 1:
            raise ValueError(f"uniform {f.name}: arrays of matrices are not supported")
        if _round_up(t.size, t.align) % 16:
            # WGSL needs a 16-byte element stride in uniform buffers; std140 would pad: the two
            # would disagree, so such an array (e.g. of floats) is refused here.
            raise ValueError(f"uniform {f.name}: an array of {f.type} differs in WGSL and std140")
        offset = _round_up(offset, 16)
        slots.append(Slot(f, t, offset, stride))
        offset += stride * f.count
    return tuple(slots), _round_up(offset, 16)


def _element(t: UniformType, size: int) -> np.dtype:
    """A matrix column or an array element of ``t``: its ``rows`` float32 components as field
    ``v``, in ``size`` bytes — the padding std140 and WGSL leave after a vec3 included."""
    return np.dtype({"names": ["v"], "formats": [("<f4", (t.rows,))], "offsets": [0],
                     "itemsize": size})  # fmt: skip


@cache
def block_dtype(block: UniformBlock) -> np.dtype:
    """The buffer of ``block`` as a numpy structured dtype: one field per uniform at its
    ``block_layout`` offset, the padding between them as holes, ``itemsize`` the buffer size.
    A matrix is its columns (each a 16-byte element), an array its elements (each ``stride``
    bytes: arrays are of vectors, ``block_layout`` refuses others); an element's components
    are its field ``v``."""
    slots, size = block_layout(block)
    formats: list[object] = []
    for s in slots:
        t = s.type
        if s.stride:
            formats.append((_element(t, s.stride), (s.field.count,)))
        elif t.columns > 1:
            formats.append((_element(t, 16), (t.columns,)))
        elif t.rows > 1:
            formats.append((np.dtype("<f4"), (t.rows,)))
        else:
            formats.append(np.dtype("<i4" if t.integer else "<f4"))
    return np.dtype({"names": [s.field.name for s in slots], "formats": formats,
                     "offsets": [s.offset for s in slots], "itemsize": size})  # fmt: skip


def pack_block(block: UniformBlock, values: Mapping[str, object]) -> bytes:
    """The buffer of ``block`` holding ``values`` (float64 in, float32 out): one value per
    field — a matrix as a (rows, columns) array, as numpy writes it; an array of vectors as
    (n, components) with n up to the length, the rest zero."""
    slots, _ = block_layout(block)
    names = {f.name for f in block.fields}
    if names != set(values):  # a uniform added to the description but not filled, or a typo
        wrong = sorted(names ^ set(values))
        raise KeyError(f"{block.struct}: missing or unknown uniform(s) {', '.join(wrong)}")
    buf = np.zeros((), dtype=block_dtype(block))  # padding and unfilled array elements: zero
    for s in slots:
        value = np.asarray(values[s.field.name], dtype=np.float64)
        if s.stride:  # arrays: the first n elements
            elements = value.reshape(-1, s.type.rows)
            assert s.field.count is not None and len(elements) <= s.field.count, s.field.name
            buf[s.field.name]["v"][: len(elements)] = elements
        elif s.type.columns > 1:  # matrices: column-major, one column per element
            buf[s.field.name]["v"] = value.T
        elif s.type.integer:
            buf[s.field.name] = int(value)
        else:
            buf[s.field.name] = value.reshape(buf[s.field.name].shape)
    return buf.tobytes()


# --- the texts -----------------------------------------------------------------------------------


def _array_type(f: Field, t: UniformType) -> str:
    return t.wgsl if f.count is None else f"array<{t.wgsl}, {f.count}>"


def wgsl_block(block: UniformBlock) -> str:
    """The WGSL struct of ``block`` and its ``var<uniform>`` declaration."""
    lines = [f"// {block.comment}"] if block.comment else []
    lines.append(f"struct {block.struct} {{")
    for f in block.fields:
        code = f"    {f.name}: {_array_type(f, TYPES[f.type])},"
        lines.append(f"{code.ljust(max(43, len(code) + 2))}// {f.comment}" if f.comment else code)
    lines.append("};")
    lines.append(
        f"@group({block.group}) @binding({block.binding}) var<uniform> {block.var}: {block.struct};"
    )
    return "\n".join(lines) + "\n"


@cache
def wgsl_uniforms() -> str:
    """The WGSL structs and ``var<uniform>`` declarations of every block."""
    header = "// Generated from UNIFORM_BLOCKS in a4wgpu/shaders/interface.py: edit them there.\n"
    return "\n".join([header, *(wgsl_block(b) for b in UNIFORM_BLOCKS)])


def wgsl_light_count(count: int | None) -> str:
    """The ``<light_count>`` chunk: ``num_lights()``, the loop bound of the lighting sums.  A
    variant knows its scene's count and gets it as a ``const`` (a pipeline constant: the
    compiler sees the trip count, one pipeline per count); a module built for no scene
    (probes, measurements) reads ``frame.numLights``, which is always filled."""
    if count is None:
        return "fn num_lights() -> i32 { return frame.numLights; }\n"
    return (
        f"const NUM_LIGHTS: i32 = {int(count)};  // the scene's point lights (Variant.lights)\n"
        "fn num_lights() -> i32 { return NUM_LIGHTS; }\n"
    )


def glsl_block(block: UniformBlock) -> str:
    """The Vulkan GLSL 450 std140 block of ``block`` (the translator writes the same)."""
    lines = [
        f"layout(set={block.group}, binding={block.binding}, std140) uniform {block.glsl_name} {{"
    ]
    for f in block.fields:
        lines.append(f"    {f.type} {f.glsl_name}{'' if f.count is None else f'[{f.count}]'};")
    return "\n".join(lines) + "\n};\n"


# --- the values ----------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class FrameValues:
    """Per-frame uniforms in float64 (row-major matrices, column vectors).

    Positions are relative to ``origin`` (the render origin, the scene camera's eye): the view
    matrix has the eye's translation removed, ``camera_position`` and ``light_positions`` are
    eye-relative, and every object's mWorld has the origin subtracted (:func:`pack_object`), all
    in float64 before the float32 rounding, so a scene far from the world origin renders like
    the same scene at it (docs/stability.md, "Large coordinates").  The picture is the same as
    with world coordinates: every shader depends on positions only through their differences.
    """

    view: np.ndarray
    proj: np.ndarray
    view_projection: np.ndarray
    camera_position: np.ndarray
    exposure: float
    ambient: np.ndarray
    light_positions: np.ndarray  # (numLights, 3)
    light_intensities: np.ndarray  # (numLights, 3)
    background: np.ndarray
    origin: np.ndarray = field(default_factory=lambda: np.zeros(3))


def render_origin(scene: Scene) -> np.ndarray:
    """The point positions are made relative to: the eye of the scene's own camera, or the
    world origin for a scene with ``<renderOrigin>world`` (world coordinates, as the course's
    framework passes them; ``worldCam`` is then the eye's world position)."""
    if scene.render_origin == "world":
        return np.zeros(3)
    return scene.camera.position


def frame_values(
    scene: Scene, width: int, height: int, origin: np.ndarray | None = None
) -> FrameValues:
    """The frame block's values for ``scene``, relative to ``origin`` (default: the scene
    camera's eye; a viewer that moves the camera keeps the origin its objects were packed at)."""
    camera = scene.camera
    origin = render_origin(scene) if origin is None else np.asarray(origin, dtype=np.float64)
    view = np.linalg.inv(transforms.relative_to(camera.world, origin))
    proj = camera.projection_matrix(width, height)
    lights = scene.lights
    positions = np.array([light.position for light in lights]).reshape(-1, 3)
    return FrameValues(
        view=view,
        proj=proj,
        view_projection=proj @ view,
        camera_position=camera.position - origin,
        exposure=camera.exposure,
        ambient=np.array(scene.ambient, dtype=np.float64),
        light_positions=positions - origin,
        light_intensities=np.array([light.intensity for light in lights]).reshape(-1, 3),
        background=np.array(scene.background, dtype=np.float64),
        origin=origin,
    )


def object_world(obj: SceneObject, origin: np.ndarray) -> np.ndarray:
    """The object's mWorld relative to the render origin (float64)."""
    return transforms.relative_to(obj.world, origin)


def object_normal_matrix(obj: SceneObject) -> np.ndarray:
    """mWorldIT: the normalised, sign-corrected cofactor matrix (``transforms.normal_matrix``),
    a positive multiple of the inverse transpose; zeros only for a rank ≤ 1 mWorld."""
    return transforms.normal_matrix(obj.world)


def pack_frame(values: FrameValues) -> bytes:
    return pack_block(
        FRAME,
        {
            "mView": values.view,
            "mProj": values.proj,
            "mViewProjection": values.view_projection,
            "worldCam": values.camera_position,
            "exposure": values.exposure,
            "ambientLightIntensity": values.ambient,
            "numLights": len(values.light_positions),
            "lightPosition": values.light_positions,
            "lightIntensity": values.light_intensities,
        },
    )


def pack_object(obj: SceneObject, origin: np.ndarray) -> bytes:
    """The Object block: mWorld relative to ``origin`` (the frame's ``FrameValues.origin``)
    and mWorldIT."""
    world = object_world(obj, origin)
    return pack_block(OBJECT, {"mWorld": world, "mWorldIT": object_normal_matrix(obj)})


def material_colors(material: MaterialDecl) -> dict[str, np.ndarray]:
    """Constant colours /255 for each input slot (a textured slot's constant is unused)."""
    colors = {}
    for slot, inp in material.inputs().items():
        rgba = inp.color if inp.color is not None else (0, 0, 0, 0)
        colors[slot] = np.array(rgba, dtype=np.float64) / 255.0
    return colors


def pack_material(material: MaterialDecl, normal_size: tuple[int, int] = (0, 0)) -> bytes:
    """The Material block; ``normal_size`` = (width, height) of the normal-slot texture."""
    colors = material_colors(material)
    return pack_block(
        MATERIAL,
        {
            **{f"{slot}Color": rgba for slot, rgba in colors.items()},
            "shininess": material.shininess,
            "roughness": material.roughness,
            "dispMagnitude": material.disp_magnitude,
            "normalTextureSize": normal_size,
        },
    )
