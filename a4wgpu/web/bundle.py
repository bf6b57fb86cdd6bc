"""What the exported page draws: the offscreen renderer's modules, buffers and textures as data.

``build_bundle`` ships the frame description the GPU renderer draws (``backends/frame.py``:
every drawable — none culled at export: the page culls for its own moving camera, against
each draw's shipped bounding sphere —, each one's ``Variant`` (so the same assembled WGSL,
``assemble_wgsl``), vertex layout, bindings, draw and sampler state and uniform bytes) plus
the decoded textures and cube maps, as a JSON-able description and one binary blob that holds
every array.  The page (``page/a4wgpu.js``) uploads them and builds its
pipelines from the shipped state (``frame.pipeline_state`` in WebGPU's names), restating none;
it needs no GPU or browser on the machine that exports.

The page recomputes only the per-frame block when the camera moves; the offsets of the values
it rewrites (``FRAME_FLOATS``) and the controller's constants come from here, so the layout and
the keymap have one source.
"""

from __future__ import annotations

import base64
import dataclasses
import io
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from PIL import Image

from .. import limits
from ..backends import frame as frames
from ..backends.layout import DEPTH_FORMAT, vertex_arrays
from ..errors import A4Error, ShaderError
from ..io.files import png_bytes
from ..resources.cubemaps import face_files
from ..resources.culling import object_sphere
from ..resources.loader import ResourceCache, decl_key, located
from ..scene.model import MaterialDecl, Scene
from ..shaders import interface
from ..shaders.variants import Variant
from ..shaders.wgsl import assemble_wgsl_mapped
from ..viewer import camera_control as cc
from .naga_wasm import glsl_to_wgsl
from .tint import WgslModule

# WebGPU's default limits: what every browser grants a page that asks for nothing more.
WEBGPU_MAX_TEXTURE_2D = 8192
WEBGPU_MAX_BUFFER = 256 * 1024 * 1024

# Float index in the frame block (interface.pack_frame) of each value the camera changes, from
# the one interface description.
FRAME_FLOATS = {
    slot.field.name: slot.offset // 4
    for slot in interface.block_layout(interface.FRAME)[0]
    if slot.field.name in ("mView", "mProj", "mViewProjection", "worldCam", "exposure")
}
FORMAT_VERSION = 4  # 3: pipelines carry their state, the frame its clear, sampler, formats;
# 4: texture images by index into Bundle.images (a script each), draws their bounding sphere
_EXIF_ORIENTATION = 0x0112
GLSL_DIAGNOSTIC = "diagnostic(off, derivative_uniformity);\n"
_WGSL_FN = re.compile(r"fn\s+([A-Za-z_]\w*)\s*\(")
WATCHDOG_PREFIX = "a4_wd_"  # the translation's watchdog renames the user's main a4_wd_main


@dataclass
class _Blob:
    """The binary part: arrays appended at 16-byte aligned offsets."""

    parts: list[bytes] = field(default_factory=list)
    size: int = 0

    def add(self, data: bytes) -> list[int]:
        pad = -self.size % 16
        if pad:
            self.parts.append(b"\0" * pad)
            self.size += pad
        self.parts.append(data)
        self.size += len(data)
        return [self.size - len(data), len(data)]

    def bytes(self) -> bytes:
        return b"".join(self.parts)


@dataclass(frozen=True)
class NagaSource:
    """Where a module naga made of a GLSL stage came from, for Tint's messages (which name
    lines of naga's WGSL): the GLSL file as shown and the line of each function defined in it."""

    file: str
    functions: tuple[tuple[str, int], ...]  # (GLSL function name, its line in ``file``)

    def function_at(self, code: str, line: int) -> tuple[str, int | None] | None:
        """The function of naga's WGSL ``code`` that holds its line ``line``, as (name, GLSL
        line where the function is defined; None where a4wgpu generates it), or None outside
        every function.  naga keeps GLSL function names, adding ``_N`` to a name it must
        rename (GLSL ``main`` becomes ``main_1`` beside the entry point ``main``)."""
        lines = code.splitlines()
        for i in range(min(line, len(lines)) - 1, -1, -1):
            found = _WGSL_FN.match(lines[i])
            if found:
                break
            if lines[i].startswith("}") and i != line - 1:
                return None  # the end of an earlier function: the line is between functions
        else:
            return None
        name, known = found.group(1), dict(self.functions)
        for glsl in (name, re.sub(r"_\d+$", "", name)):
            if glsl in known:
                return glsl.removeprefix(WATCHDOG_PREFIX) or glsl, known[glsl]
        return name, None


@dataclass
class Bundle:
    """The page's data: ``description`` (JSON-able) and ``data`` (the blob it points into)."""

    description: dict[str, Any]
    data: bytes
    modules: list[WgslModule] = field(default_factory=list)  # for the Tint gate
    # The image files (PNG/JPEG bytes) that the textures' "images" entries index, each with a
    # label naming its texture and source file (no folder): not in ``data``, so the page can
    # load and decode them in parallel, each in its own file.
    images: list[tuple[bytes, str]] = field(default_factory=list)
    naga_sources: dict[str, NagaSource] = field(default_factory=dict)  # by module name

    @property
    def data_base64(self) -> str:
        return base64.b64encode(self.data).decode("ascii")


def camel_case(value: Any) -> Any:
    """``value`` with every dict key in WebGPU's camelCase (``front_face`` → ``frontFace``)."""
    if isinstance(value, dict):
        return {_camel(k): camel_case(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [camel_case(v) for v in value]
    return value


def _camel(name: str) -> str:
    head, *rest = name.split("_")
    return head + "".join(word.capitalize() for word in rest)


def controls() -> dict[str, Any]:
    """The viewer's keymap and speeds (``viewer/camera_control.py``) for the page."""
    return {
        "moveSpeed": cc.MOVE_SPEED,
        "turnSpeed": cc.TURN_SPEED,
        "dragDegreesPerPixel": cc.DRAG_DEGREES_PER_PIXEL,
        "zoomStep": cc.ZOOM_STEP,
        "wheelNotch": cc.WHEEL_NOTCH,
        "exposureStep": cc.EXPOSURE_STEP,
        "moveKeys": cc.MOVE_KEYS,
        "turnKeys": cc.TURN_KEYS,
        "exposureUpKeys": sorted(k for k in cc.EXPOSURE_UP_KEYS if k.isascii()),
        "exposureDownKeys": sorted(k for k in cc.EXPOSURE_DOWN_KEYS if k.isascii()),
    }


def _file_image(path: Path) -> tuple[bytes, str] | None:
    """The file's own bytes and type when a browser decodes them to the pixels ``read_rgba``
    gives: 8-bit PNG (grey, palette, RGB, with alpha) or JPEG (grey or RGB, no EXIF turn: a
    browser applies the EXIF orientation, the renderer does not).  Else None."""
    try:
        data = path.read_bytes()
        with Image.open(io.BytesIO(data)) as img:
            kind, mode = img.format, img.mode
            turned = kind == "JPEG" and img.getexif().get(_EXIF_ORIENTATION, 1) != 1
    except (OSError, SyntaxError, ValueError):
        return None
    # Pillow opens a 16-bit RGB(A) PNG as 8-bit "RGB"/"RGBA" and says nothing of the depth in
    # img.info: IHDR's bit depth (byte 24 of every PNG file) tells.
    deep = kind == "PNG" and data[24:25] == b"\x10"
    if kind == "PNG" and mode in ("L", "LA", "P", "PA", "RGB", "RGBA") and not deep:
        return data, "image/png"
    if kind == "JPEG" and mode in ("L", "RGB") and not turned:
        return data, "image/jpeg"
    return None


def _images(files: list[Path | None], layers: np.ndarray) -> list[list[Any]]:
    """Per layer (file order, row 0 = top): the image bytes, the MIME type, whether every
    texel is opaque and the file's name (None if generated) — the file's own bytes where a
    browser decodes them alike, else a PNG of the decoded pixels."""
    out = []
    for file, pixels in zip(files, layers):
        own = _file_image(file) if file is not None else None
        data, mime = own or (png_bytes(pixels), "image/png")
        out.append([data, mime, bool((pixels[..., 3] == 255).all()), file and file.name])
    return out


def page_key(variant: Variant) -> str:
    """The variant's key with a user shader named by its file name: no folder of the
    exporting machine goes into the page."""
    key = variant.key
    if variant.shader_file is not None:
        key = key.replace(f" ({variant.shader_file})", f" ({variant.shader_file.name})")
    return key


def _shown(path: Path | str) -> str:
    """A path as a person would type it here: relative to the working directory if inside."""
    path = Path(path)
    try:
        return str(path.resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path)


def _wgsl_modules(variant: Variant) -> list[WgslModule]:
    """The variant's one WGSL module (vs_main + fs_main), lines mapped to the files."""
    code, origins = assemble_wgsl_mapped(variant)
    shown = tuple((_shown(file), line) for file, line in origins)
    return [WgslModule(page_key(variant), code, shown, attributes=variant.attributes)]


def _glsl_modules(
    variants: list[Variant], sources: dict[str, NagaSource]
) -> dict[Variant, list[WgslModule]]:
    """Per variant, naga's WGSL of its two translated stages (one naga-wasm run for all);
    ``sources`` receives where each module came from."""
    from ..backends.glsl import translate_variant

    stages = {v: translate_variant(v) for v in variants}
    if not stages:
        return {}
    flat = [(tr.text, tr.stage) for pair in stages.values() for tr in pair]
    wgsl = iter(glsl_to_wgsl(flat))
    out = {}
    for variant, pair in stages.items():
        modules = []
        for tr in pair:
            code = next(wgsl)
            file = Path(tr.source.path or tr.source.name)
            name = f"{file.name} as naga's WGSL ({page_key(variant)})"
            if isinstance(code, A4Error):
                raise ShaderError(
                    f"naga could not make WGSL of the {tr.stage} stage of {variant.shader} "
                    f"(variant {page_key(variant)}): {code.detail}",
                    file=_shown(file),
                )
            # GLSL has no uniformity rule for implicit derivatives (texture() in a branch is
            # legal GLSL 1.20 and draws on the glsl backend); WGSL's is turned off for it.
            code = GLSL_DIAGNOSTIC + code
            lines = code.count("\n") + 1
            modules.append(WgslModule(name, code, tuple((name, i) for i in range(1, lines + 1))))
            own = [
                (fn, token.src.text.count("\n", 0, token.pos) + 1)
                for fn, token in tr.functions.items()
                if token.src.name == tr.source.name
            ]
            sources[name] = NagaSource(_shown(file), tuple(own))
        out[variant] = modules
    return out


def build_bundle(
    scene: Scene,
    width: int,
    height: int,
    resources: ResourceCache | None = None,
    backend: str = "wgsl",
) -> Bundle:
    """The page data of ``scene`` drawn at ``width``×``height``: built-in shaders from
    ``backend`` (``wgsl``, or ``glsl``: naga's WGSL of ``glsl_ref/``), a user shader in its
    own language (``NAME.wgsl`` as it is, ``NAME.vert/.frag`` as naga's WGSL of it)."""
    if backend not in ("wgsl", "glsl"):
        raise A4Error(f"unknown backend {backend!r} for a page; choose wgsl or glsl")
    limits.check_render_size(width, height, WEBGPU_MAX_TEXTURE_2D, WEBGPU_MAX_BUFFER, 4)
    resources = resources or ResourceCache()
    blob = _Blob()
    textures: dict[tuple[Any, ...], int] = {}
    texture_list: list[dict[str, Any]] = []
    image_list: list[tuple[bytes, str]] = []

    def image(data: bytes, label: str) -> int:
        image_list.append((data, label))
        return len(image_list) - 1

    def texture(slot: str, material: Any) -> int:
        if slot == "environment":
            decl = scene.environment
            assert decl is not None
        else:
            decl = scene.textures[material.inputs()[slot].texture]
        key = decl_key(decl)
        if key not in textures:
            with located(decl):
                if slot == "environment":
                    pixels = resources.cubemap(decl)  # checked against the limits by describe_frame
                    files = face_files(decl.directory) if decl.directory else [None] * 6
                    images = _images(files, pixels)
                else:
                    pixels = resources.texture(decl)[None]
                    images = _images([decl.file], pixels[:, ::-1])  # back to file order
            layers, h, w, _ = pixels.shape
            textures[key] = len(texture_list)
            texture_list.append(
                {
                    "name": decl.name,
                    "width": w,
                    "height": h,
                    "layers": layers,
                    "cube": slot == "environment",
                    # 2D textures have row 0 = v 0 (the file's bottom row): flipped at upload.
                    "flipY": slot != "environment",
                    # [index into Bundle.images, MIME type, opaque]
                    "images": [
                        [
                            image(data, f"{decl.name} {layer}" + (f" ({file})" if file else "")),
                            mime,
                            opaque,
                        ]
                        for layer, (data, mime, opaque, file) in enumerate(images)
                    ],
                }
            )
        return textures[key]

    def language_of(material: MaterialDecl) -> str:
        user_glsl = material.shader_file is not None and material.shader_file.suffix != ".wgsl"
        return "glsl" if user_glsl else backend

    frame = frames.describe_frame(
        scene, width, height, backend=backend, resources=resources, cull=False,
        limits=frames.Limits(WEBGPU_MAX_TEXTURE_2D, WEBGPU_MAX_BUFFER), language_of=language_of,
    )  # fmt: skip
    variants = list(dict.fromkeys(d.variant for d in frame.draws))
    naga_sources: dict[str, NagaSource] = {}
    glsl = _glsl_modules([v for v in variants if v.backend == "glsl"], naga_sources)
    modules: list[WgslModule] = []
    stages: dict[Variant, list[list[Any]]] = {}
    for variant in variants:
        if variant.backend == "glsl":
            vs, fs = glsl[variant]
            entries = [(vs, "main"), (fs, "main")]
        else:
            (module,) = _wgsl_modules(variant)
            entries = [(module, "vs_main"), (module, "fs_main")]
        stages[variant] = []
        for module, entry in entries:
            if module not in modules:
                modules.append(module)
            stages[variant].append([modules.index(module), entry])
    pipelines: dict[tuple[Variant, frames.DrawState], int] = {}
    pipeline_list: list[dict[str, Any]] = []
    for d in frame.draws:
        if (d.variant, d.state) in pipelines:
            continue
        pipelines[d.variant, d.state] = len(pipeline_list)
        pipeline_list.append(
            {
                "key": page_key(d.variant),
                "vertex": stages[d.variant][0],
                "fragment": stages[d.variant][1],
                "material": [
                    {"binding": b.binding, "type": b.kind} for b in d.bindings if b.group == 2
                ],
                "state": camel_case(frames.pipeline_state(d.state, d.layout)),
            }
        )

    meshes: dict[tuple[Any, ...], dict[str, Any]] = {}
    draws = []
    for d in frame.draws:
        attributes = d.variant.attributes
        mesh_key = (*decl_key(d.mesh), attributes)
        if mesh_key not in meshes:
            mesh = resources.mesh(d.mesh, tangents="vTangent" in attributes)  # built, checked
            indices = np.ascontiguousarray(mesh.indices, dtype=np.uint32).ravel()
            meshes[mesh_key] = {
                "vertex": [blob.add(a.tobytes()) for a in vertex_arrays(mesh, attributes)],
                "index": blob.add(indices.tobytes()),
                "count": int(indices.size),
            }
        # The bounding sphere that resources/culling.py tests against the view frustum
        # (displacement included), relative to the render origin as the frame block's
        # positions are: the page leaves the object out of frames where it lies outside.
        centre, radius = object_sphere(scene, d.obj, d.declared, resources)
        draws.append(
            {
                "name": d.name,
                "sphere": [*(float(c) for c in centre - frame.values.origin), float(radius)],
                "pipeline": pipelines[d.variant, d.state],
                **meshes[mesh_key],
                "object": blob.add(d.object_bytes),
                "material": blob.add(d.material_bytes) if d.material_bytes is not None else None,
                "textures": [
                    [b.binding, texture(b.slot, d.material)]
                    for b in d.bindings
                    if b.kind in ("2d", "cube")
                ],
            }
        )

    values = frame.values
    origin = values.origin
    camera = scene.camera
    description = {
        "format": FORMAT_VERSION,
        "scene": scene.name,
        "width": width,
        "height": height,
        "clear": list(frame.clear),
        "targetFormat": frame.target_format,
        "depthFormat": DEPTH_FORMAT,
        "sampler": camel_case(dataclasses.asdict(frame.sampler)),
        "frame": {
            "data": blob.add(frame.frame_bytes),
            "floats": FRAME_FLOATS,
            "proj": values.proj.ravel().tolist(),  # row-major float64
            "world": camera.world.astype(np.float64).ravel().tolist(),
            "origin": [float(c) for c in origin],  # the render origin positions are relative to
            "exposure": float(camera.exposure),
        },
        "controls": controls(),
        "modules": [{"name": m.name, "code": m.code} for m in modules],
        "pipelines": pipeline_list,
        "textures": texture_list,
        "draws": draws,
    }
    return Bundle(description, blob.bytes(), modules, image_list, naga_sources)
