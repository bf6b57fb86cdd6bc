"""What the exported page draws: the offscreen renderer's modules, buffers and textures as data.

``build_bundle`` walks a scene exactly as ``GpuRenderer.prepare`` does — the drawables in scene
order, each material's ``Variant`` (so the same assembled WGSL, ``assemble_wgsl``), its vertex
attributes in shader-location order, the uniform bytes of ``shaders/interface.py``, the
decoded textures and cube maps — and returns a JSON-able description plus one binary blob that
holds every array.  The page (``page/a4wgpu.js``) uploads them and builds the same bind group
layouts, pipelines and draw state; it needs no GPU or browser on the machine that exports.

The page recomputes only the per-frame block when the camera moves; the offsets of the values
it rewrites (``FRAME_FLOATS``) and the controller's constants come from here, so the layout and
the keymap have one source.
"""

from __future__ import annotations

import base64
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .. import limits
from ..backends.gpu import ATTRIBUTE_FORMATS, material_bindings, vertex_arrays
from ..backends.wgsl import WGSL
from ..resources.loader import ResourceCache, decl_key, located
from ..scene import transforms
from ..scene.model import Scene
from ..shaders import interface
from ..shaders.providers import TEXTURE_BINDINGS
from ..shaders.variants import Variant, derive_variant
from ..shaders.wgsl import assemble_wgsl
from ..viewer import camera_control as cc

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
FORMAT_VERSION = 1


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


@dataclass
class Bundle:
    """The page's data: ``description`` (JSON-able) and ``data`` (the blob it points into)."""

    description: dict[str, Any]
    data: bytes

    @property
    def data_base64(self) -> str:
        return base64.b64encode(self.data).decode("ascii")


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


def build_bundle(
    scene: Scene, width: int, height: int, resources: ResourceCache | None = None
) -> Bundle:
    """The page data of ``scene`` drawn at ``width``×``height`` with the wgsl backend."""
    limits.check_render_size(width, height, WEBGPU_MAX_TEXTURE_2D, WEBGPU_MAX_BUFFER, 4)
    resources = resources or ResourceCache()
    blob = _Blob()
    pipelines: dict[tuple[Variant, bool], int] = {}
    pipeline_list: list[dict[str, Any]] = []
    meshes: dict[tuple[Any, ...], dict[str, Any]] = {}
    textures: dict[tuple[Any, ...], int] = {}
    texture_list: list[dict[str, Any]] = []
    draws = []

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
                    pixels = resources.cubemap(decl)
                    what = f"a face of cube map {decl.name!r}"
                    limits.check_texture(pixels.shape[1:], what, WEBGPU_MAX_TEXTURE_2D, cube=True)
                else:
                    pixels = resources.texture(decl)[None]
                    what = f"texture {decl.name!r}"
                    limits.check_texture(pixels.shape[1:], what, WEBGPU_MAX_TEXTURE_2D)
            layers, h, w, _ = pixels.shape
            textures[key] = len(texture_list)
            texture_list.append(
                {
                    "name": decl.name,
                    "width": w,
                    "height": h,
                    "layers": layers,
                    "cube": slot == "environment",
                    "data": blob.add(np.ascontiguousarray(pixels, dtype=np.uint8).tobytes()),
                }
            )
        return textures[key]

    values = interface.frame_values(scene, width, height)
    origin = values.origin  # objects are packed relative to it, as GpuRenderer.prepare does
    for obj in scene.drawables():
        material = scene.material_of(obj)
        variant = derive_variant(scene, material, "wgsl", WGSL.scan_source)
        mirrored = transforms.mirrors(obj.world)  # clockwise front faces, as the GPU renderer
        if (variant, mirrored) not in pipelines:
            pipelines[variant, mirrored] = len(pipeline_list)
            pipeline_list.append(
                {
                    "key": variant.key,
                    "frontFace": "cw" if mirrored else "ccw",
                    "code": assemble_wgsl(variant),
                    "attributes": [
                        {
                            "name": a,
                            "format": ATTRIBUTE_FORMATS[a][0],
                            "stride": ATTRIBUTE_FORMATS[a][1],
                        }
                        for a in variant.attributes
                    ],
                    "material": material_bindings(variant),
                }
            )
        assert obj.mesh is not None
        decl = scene.meshes[obj.mesh]
        mesh_key = (*decl_key(decl), variant.attributes)
        if mesh_key not in meshes:
            with located(decl):
                mesh = resources.mesh(decl, tangents="vTangent" in variant.attributes)
                what = f"mesh {decl.name!r}"
                limits.check_mesh_buffers(
                    mesh.vertex_count, mesh.triangle_count, what, WEBGPU_MAX_BUFFER
                )
            indices = np.ascontiguousarray(mesh.indices, dtype=np.uint32).ravel()
            meshes[mesh_key] = {
                "vertex": [blob.add(a.tobytes()) for a in vertex_arrays(mesh, variant.attributes)],
                "index": blob.add(indices.tobytes()),
                "count": int(indices.size),
            }
        draws.append(
            {
                "name": obj.name,
                "pipeline": pipelines[variant, mirrored],
                **meshes[mesh_key],
                "object": blob.add(interface.pack_object(obj, origin)),
                "material": blob.add(interface.pack_material(material)),
                "textures": [
                    [TEXTURE_BINDINGS[slot], texture(slot, material)]
                    for slot in variant.texture_slots
                ],
            }
        )

    camera = scene.camera
    description = {
        "format": FORMAT_VERSION,
        "scene": scene.name,
        "width": width,
        "height": height,
        "background": [float(c) for c in scene.background],
        "frame": {
            "data": blob.add(interface.pack_frame(values)),
            "floats": FRAME_FLOATS,
            "proj": values.proj.ravel().tolist(),  # row-major float64
            "world": camera.world.astype(np.float64).ravel().tolist(),
            "origin": [float(c) for c in origin],  # the render origin positions are relative to
            "exposure": float(camera.exposure),
        },
        "controls": controls(),
        "pipelines": pipeline_list,
        "textures": texture_list,
        "draws": draws,
    }
    return Bundle(description, blob.bytes())
