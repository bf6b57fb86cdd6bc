"""The GPU renderer shared by the ``wgsl`` and ``glsl`` backends (they differ only in modules).

It draws a frame description (``frame.py``): the draw list, draw and sampler state, vertex
layouts and uniform bytes come from there, this module only makes their GPU objects.
Pipelines are cached by variant and the content of the files
their shader is built from (an edited user shader or chunk is compiled again; an unchanged one
is neither assembled nor translated); meshes and textures are uploaded once per version of
their declaration and only when a drawn object needs them.  Every cache is a bounded LRU with
one slot per variant or file (``SlotCache``).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .. import limits
from ..errors import A4Error
from ..resources.loader import ResourceCache, SlotCache, decl_slot
from ..resources.mesh import Mesh
from ..scene.model import MaterialDecl, MeshDecl, Scene
from ..shaders import interface
from ..shaders.variants import Variant, derive_variant
from . import ShaderBackend, shader_backend
from . import frame as frames
from .device import get_device
from .in_view import InView
from .layout import DEPTH_FORMAT, TARGET_FORMATS, material_layout_entries, vertex_arrays

__all__ = ["GpuRenderer", "PreparedFrame", "renderer"]

#: GPU objects kept per cache (pipelines, meshes, textures): the least recently used beyond go.
GPU_SLOTS = 64


@dataclass
class _Pipeline:
    """A variant's modules and layouts, and a pipeline per draw state a draw asked for (the
    clockwise twin of a mirrored object is built when one first needs it)."""

    variant: Variant
    layout: Any
    material_layout: Any
    modules: tuple[Any, str, Any, str]
    built: dict[frames.DrawState, Any] = field(default_factory=dict)


@dataclass
class _Draw:
    pipeline: Any  # the wgpu render pipeline, for the draw's winding
    buffers: list[Any]
    index_buffer: Any
    index_count: int
    object_group: Any
    material_group: Any
    attributes: tuple[str, ...] = ()
    mesh: MeshDecl | None = None
    visible: bool = True  # not culled in the frame description: drawn


class GpuRenderer:
    """Renders scenes on the process's wgpu device; one instance is shared (``renderer()``)."""

    def __init__(
        self,
        device: Any | None = None,
        resources: ResourceCache | None = None,
        shader_backends: Mapping[str, ShaderBackend] | None = None,
    ):
        """``shader_backends`` replaces the shader backend of a name (``"wgsl"``: another set of
        chunks, for a measurement) on this renderer only; the others stay the built-in ones."""
        import wgpu

        self.wgpu = wgpu
        self.shader_backends = dict(shader_backends or {})
        self.device = device or get_device()
        self.resources = resources or ResourceCache()
        self.pipelines = SlotCache(GPU_SLOTS)  # variant -> (source_version, _Pipeline)
        self._buffers = SlotCache(GPU_SLOTS)  # mesh slot + attributes -> (buffers, index, count)
        self._textures = SlotCache(GPU_SLOTS)  # texture or cube map slot -> view
        u = wgpu.ShaderStage.VERTEX | wgpu.ShaderStage.FRAGMENT
        self._uniform_layout = self.device.create_bind_group_layout(
            entries=[{"binding": 0, "visibility": u, "buffer": {"type": "uniform"}}]
        )
        self._sampler = self.device.create_sampler(**dataclasses.asdict(frames.SAMPLER))

    def shader_backend(self, name: str) -> ShaderBackend:
        """The shader backend this renderer uses for ``name``."""
        return self.shader_backends.get(name) or shader_backend(name)

    # -- what a scene needs

    def variant(self, scene: Scene, material: MaterialDecl, backend: str) -> Variant:
        """``material``'s variant on ``backend`` with this renderer's shader backends (as
        ``describe`` derives it for an rgba8unorm, single-sample target)."""
        scan = self.shader_backend(backend).scan_source
        return derive_variant(scene, material, backend, scan)

    def check_size(self, width: int, height: int, bytes_per_pixel: int = 4) -> None:
        """The target must fit the device per side and its read-back in one buffer."""
        lim = self.device.limits
        limits.check_render_size(
            width, height, lim["max-texture-dimension-2d"], lim["max-buffer-size"], bytes_per_pixel
        )

    def limits(self) -> frames.Limits:
        """What this renderer's device takes, for the frame description's checks."""
        lim = self.device.limits
        return frames.Limits(lim["max-texture-dimension-2d"], lim["max-buffer-size"])

    def describe(
        self,
        scene: Scene,
        width: int,
        height: int,
        *,
        backend: str = "wgsl",
        target_format: str = "rgba8unorm",
        sample_count: int = 1,
        lod: str = "declared",
    ) -> frames.FrameDescription:
        """The frame description this renderer draws: its shader backends, resources and the
        device's limits (every mesh and texture drawn built and checked before any GPU object
        exists, so a bad or oversized one fails naming its file)."""
        return frames.describe_frame(
            scene, width, height, backend=backend, target_format=target_format,
            sample_count=sample_count, lod=lod, resources=self.resources, limits=self.limits(),
            shader_backends=self.shader_backend,
        )  # fmt: skip

    # -- GPU objects, cached

    def pipeline(self, variant: Variant) -> _Pipeline:
        """The variant's pipeline, built again when a source it is built from changed (by
        content: the shader isn't assembled or translated to find out)."""
        version = self.shader_backend(variant.backend).source_version(variant)
        return self.pipelines.get(variant, version, lambda: self._build_pipeline(variant))

    def _build_pipeline(self, variant: Variant) -> _Pipeline:
        modules = self.shader_backend(variant.backend).create_modules(self.device, variant)
        material_layout = self.device.create_bind_group_layout(
            entries=material_layout_entries(
                variant, self.wgpu.ShaderStage.VERTEX | self.wgpu.ShaderStage.FRAGMENT
            )
        )
        layout = self.device.create_pipeline_layout(
            bind_group_layouts=[self._uniform_layout, self._uniform_layout, material_layout]
        )
        return _Pipeline(variant, layout, material_layout, modules)

    def render_pipeline(self, pipe: _Pipeline, state: frames.DrawState) -> Any:
        """The pipeline of ``pipe``'s variant with draw ``state``, built on first use."""
        if state not in pipe.built:
            vs, vs_entry, fs, fs_entry = pipe.modules
            fixed = frames.pipeline_state(state, frames.vertex_layout(pipe.variant))
            mirrored = " (mirrored)" if state.front_face == "cw" else ""
            pipe.built[state] = self.device.create_render_pipeline(
                label=pipe.variant.key + mirrored,
                layout=pipe.layout,
                vertex={"module": vs, "entry_point": vs_entry, "buffers": fixed["buffers"]},
                primitive=fixed["primitive"],
                depth_stencil=fixed["depth_stencil"],
                multisample=fixed["multisample"],
                fragment={"module": fs, "entry_point": fs_entry, "targets": fixed["targets"]},
            )
        return pipe.built[state]

    def mesh_buffers(
        self, decl: MeshDecl, attributes: tuple[str, ...]
    ) -> tuple[list[Any], Any, int]:
        """Vertex buffers (one per attribute, in ``attributes`` order) and the index buffer."""
        slot, version = decl_slot(decl)  # the declaration's content: the mesh is built on a miss
        mesh = lambda: self.resources.mesh(decl, tangents="vTangent" in attributes)  # noqa: E731
        return self._buffers.get(
            (*slot, attributes), version, lambda: self._upload_mesh(mesh(), attributes)
        )

    def _upload_mesh(self, mesh: Mesh, attributes: tuple[str, ...]) -> tuple[list[Any], Any, int]:
        usage = self.wgpu.BufferUsage
        buffers = [
            self.device.create_buffer_with_data(data=a, usage=usage.VERTEX)
            for a in vertex_arrays(mesh, attributes)
        ]
        indices = np.ascontiguousarray(mesh.indices, dtype=np.uint32).ravel()
        index_buffer = self.device.create_buffer_with_data(data=indices, usage=usage.INDEX)
        return buffers, index_buffer, int(indices.size)

    def texture_view(self, scene: Scene, slot: str, material: MaterialDecl) -> Any:
        """The view of a slot's texture, uploaded once per version of its declaration."""
        if slot == "environment":
            cube = scene.environment
            assert cube is not None
            upload = lambda: self._upload(self.resources.cubemap(cube), layers=6)  # noqa: E731
            return self._textures.get(
                *decl_slot(cube), lambda: upload().create_view(dimension="cube")
            )
        decl = scene.textures[material.inputs()[slot].texture]
        upload = lambda: self._upload(self.resources.texture(decl)[None], layers=1)  # noqa: E731
        return self._textures.get(*decl_slot(decl), lambda: upload().create_view())

    def _upload(self, layers_pixels: np.ndarray, layers: int) -> Any:
        _, h, w, _ = layers_pixels.shape
        limit = self.device.limits["max-texture-dimension-2d"]
        if max(w, h) > limit:
            raise A4Error(f"a {w}x{h} texture exceeds the device's limit of {limit} per side")
        usage = self.wgpu.TextureUsage
        texture = self.device.create_texture(
            size=(w, h, layers), format="rgba8unorm", usage=usage.TEXTURE_BINDING | usage.COPY_DST
        )
        self.device.queue.write_texture(
            {"texture": texture, "mip_level": 0, "origin": (0, 0, 0)},
            np.ascontiguousarray(layers_pixels, dtype=np.uint8),
            {"offset": 0, "bytes_per_row": w * 4, "rows_per_image": h},
            (w, h, layers),
        )
        return texture

    def uniform_buffer(self, data: bytes) -> Any:
        usage = self.wgpu.BufferUsage
        return self.device.create_buffer_with_data(data=data, usage=usage.UNIFORM | usage.COPY_DST)

    # -- frames

    def prepare(
        self,
        scene: Scene,
        width: int = 800,
        height: int = 600,
        *,
        backend: str = "wgsl",
        target_format: str = "rgba8unorm",
        sample_count: int = 1,
        lod: str = "declared",
    ) -> PreparedFrame:
        """Build everything the scene's frame description needs (pipelines, buffers, textures,
        bind groups).  ``lod="auto"`` draws generated meshes tessellated for their size on
        screen."""
        frames.check_target(target_format, sample_count)
        self.check_size(width, height, TARGET_FORMATS[target_format][0])
        description = self.describe(
            scene, width, height, backend=backend, target_format=target_format,
            sample_count=sample_count, lod=lod,
        )  # fmt: skip
        prepared = PreparedFrame(self, description)
        prepared.build()
        return prepared

    def gpu_draw(self, scene: Scene, draw: frames.Draw) -> _Draw:
        """The GPU objects of one described draw."""
        pipe = self.pipeline(draw.variant)
        buffers, index_buffer, count = self.mesh_buffers(draw.mesh, draw.variant.attributes)
        object_buffer = {"buffer": self.uniform_buffer(draw.object_bytes)}
        object_group = self.device.create_bind_group(
            layout=self._uniform_layout, entries=[{"binding": 0, "resource": object_buffer}]
        )
        entries: list[dict[str, Any]] = []
        for b in draw.bindings:
            if b.group != 2:
                continue
            if b.kind == "uniform":
                assert draw.material_bytes is not None
                resource: Any = {"buffer": self.uniform_buffer(draw.material_bytes)}
            elif b.kind == "sampler":
                resource = self._sampler
            else:
                resource = self.texture_view(scene, b.slot, draw.material)
            entries.append({"binding": b.binding, "resource": resource})
        material_group = self.device.create_bind_group(layout=pipe.material_layout, entries=entries)
        return _Draw(
            self.render_pipeline(pipe, draw.state), buffers, index_buffer, count, object_group,
            material_group, draw.variant.attributes, draw.mesh,
        )  # fmt: skip


class PreparedFrame(InView):
    """A scene ready to draw: call ``render()`` for an image, or ``encode()`` into a target.

    Objects outside the view frustum are not drawn, and nothing of theirs is built until a
    moved camera (``update_lod``) brings them into view."""

    def __init__(self, renderer: GpuRenderer, description: frames.FrameDescription):
        self.renderer = renderer
        self.description = description
        self.device = renderer.device
        self.scene = description.scene
        width, height = description.width, description.height
        self.width, self.height = width, height
        target_format = self.target_format = description.target_format
        sample_count = self.sample_count = description.sample_count
        # The render origin the objects' mWorld were packed relative to: set_frame's values
        # must use it too (a viewer's moved camera keeps it).
        self.origin = description.origin
        self.frame_buffer = renderer.uniform_buffer(description.frame_bytes)
        self.frame_group = self.device.create_bind_group(
            layout=renderer._uniform_layout,
            entries=[{"binding": 0, "resource": {"buffer": self.frame_buffer}}],
        )
        usage = renderer.wgpu.TextureUsage
        size = (width, height, 1)
        self.target = self.device.create_texture(
            size=size,
            format=target_format,
            usage=usage.RENDER_ATTACHMENT | usage.COPY_SRC | usage.TEXTURE_BINDING,
        )
        self.msaa = None
        if sample_count > 1:
            self.msaa = self.device.create_texture(
                size=size,
                format=target_format,
                sample_count=sample_count,
                usage=usage.RENDER_ATTACHMENT,
            )
        self.depth = self.device.create_texture(
            size=size,
            format=DEPTH_FORMAT,
            sample_count=sample_count,
            usage=usage.RENDER_ATTACHMENT,
        )
        # Everything a frame records is made once here, so a frame allocates no GPU objects
        # but its command encoder: views, attachments, the read-back buffer.
        self.target_view = self.target.create_view()
        self._msaa_view = self.msaa.create_view() if self.msaa else None
        self._clear = description.clear
        self._depth_attachment = {
            "view": self.depth.create_view(),
            "depth_clear_value": 1.0,
            "depth_load_op": "clear",
            "depth_store_op": "store",
        }
        bpp, self._dtype = TARGET_FORMATS[target_format]
        self._row_bytes = width * bpp
        self._stride = -(-self._row_bytes // 256) * 256  # copies need 256-byte row alignment
        buffer_usage = renderer.wgpu.BufferUsage
        self._readback = self.device.create_buffer(
            size=self._stride * height, usage=buffer_usage.COPY_DST | buffer_usage.MAP_READ
        )
        self._index_format = renderer.wgpu.IndexFormat.uint32

    def set_frame(self, frame: interface.FrameValues) -> None:
        """Replace the per-frame uniforms (camera, exposure, lights), e.g. from a viewer; they
        must be relative to this frame's ``origin``."""
        assert np.array_equal(frame.origin, self.origin), "frame values of another origin"
        self.device.queue.write_buffer(self.frame_buffer, 0, interface.pack_frame(frame))

    def encode(self, color_view: Any | None = None, *, read_back: bool = False) -> Any:
        """Record the frame into ``color_view`` (default: the offscreen target); with
        ``read_back``, also its copy into the read-back buffer (then call ``map_image``)."""
        target_view = color_view or self.target_view
        attachment: dict[str, Any] = {
            "view": self._msaa_view or target_view,
            "clear_value": self._clear,
            "load_op": "clear",
            "store_op": "store",
        }
        if self._msaa_view:
            attachment["resolve_target"] = target_view
        encoder = self.device.create_command_encoder()
        rpass = encoder.begin_render_pass(
            color_attachments=[attachment], depth_stencil_attachment=self._depth_attachment
        )
        rpass.set_bind_group(0, self.frame_group)
        pipeline = None
        for draw in self.draws:  # the objects in view
            if draw.pipeline is not pipeline:
                pipeline = draw.pipeline
                rpass.set_pipeline(pipeline)
            rpass.set_bind_group(1, draw.object_group)
            rpass.set_bind_group(2, draw.material_group)
            for slot, buffer in enumerate(draw.buffers):
                rpass.set_vertex_buffer(slot, buffer)
            rpass.set_index_buffer(draw.index_buffer, self._index_format)
            rpass.draw_indexed(draw.index_count)
        rpass.end()
        if read_back:
            self._copy_out(encoder)
        return encoder.finish()

    def _copy_out(self, encoder: Any) -> None:
        encoder.copy_texture_to_buffer(
            {"texture": self.target},
            {
                "buffer": self._readback,
                "bytes_per_row": self._stride,
                "rows_per_image": self.height,
            },
            (self.width, self.height, 1),
        )

    def render(self) -> np.ndarray:
        """Draw and read back: (H, W, 4), row 0 at the top; uint8 for rgba8unorm, else float32
        (the shader's values before any clamping).  One submit, one map of the read-back buffer."""
        self.device.queue.submit([self.encode(read_back=True)])
        return self.map_image()

    def read(self) -> np.ndarray:
        """Read back what the target holds now (e.g. after ``encode`` drew into it)."""
        encoder = self.device.create_command_encoder()
        self._copy_out(encoder)
        self.device.queue.submit([encoder.finish()])
        return self.map_image()

    def map_image(self) -> np.ndarray:
        """Map the read-back buffer once and copy its rows (without the row padding) out."""
        self._readback.map_sync("READ")
        try:
            raw = np.frombuffer(self._readback.read_mapped(copy=False), np.uint8)
            rows = raw.reshape(self.height, self._stride)[:, : self._row_bytes]
            image = rows.copy().view(self._dtype)  # a copy: the mapping ends at unmap
        finally:
            self._readback.unmap()
        image = image.reshape(self.height, self.width, 4)
        return image.astype(np.float32) if self._dtype == np.float16 else image


_RENDERER: GpuRenderer | None = None


def renderer() -> GpuRenderer:
    """The process's shared GPU renderer (one device, one set of caches)."""
    global _RENDERER
    if _RENDERER is None:
        _RENDERER = GpuRenderer()
    return _RENDERER
