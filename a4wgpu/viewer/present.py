"""Presenting a frame in the window: the surface configured with a linear 8-bit format and the
frame's ``rgba8unorm`` target copied into it texel for texel.

The copy is needed because lavapipe's X11 surface offers only ``bgra8unorm``/
``bgra8unorm-srgb``; the linear one is configured, so the window shows the same 8-bit values as
the PNG of ``a4wgpu render`` (an sRGB surface would brighten them).
"""

from __future__ import annotations

import contextlib
from typing import Any

import numpy as np

from ..errors import A4Error

# Surface formats that store the shader's values unchanged, in order of preference.
LINEAR_SURFACE_FORMATS = ("rgba8unorm", "bgra8unorm")

# Copies the rgba8unorm frame into the surface: one triangle covering the viewport, an exact
# texel fetch (unorm8 → float → unorm8 round-trips every value).
BLIT_WGSL = """
@group(0) @binding(0) var frame: texture_2d<f32>;

@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let corner = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
    return vec4<f32>(corner * 2.0 - 1.0, 0.0, 1.0);
}

@fragment
fn fs_main(@builtin(position) p: vec4<f32>) -> @location(0) vec4<f32> {
    return textureLoad(frame, vec2<i32>(p.xy), 0);
}
"""


class Presenter:
    """Draws a ``PreparedFrame`` and copies it into a rendercanvas canvas's wgpu surface.

    Call :meth:`present` from the canvas's draw function: rendercanvas presents the surface
    texture when the draw function returns.
    """

    def __init__(self, canvas: Any, gpu: Any):
        self.gpu = gpu
        self.context = canvas.get_context("wgpu")
        self.surface_format = self._configure()
        self._pipeline, self._layout = self._blit_pipeline()
        self._source: tuple[Any, Any] | None = None  # (frame, bind group of its target)

    def _configure(self) -> str:
        usage = self.gpu.wgpu.TextureUsage
        for fmt in LINEAR_SURFACE_FORMATS:
            try:
                self.context.configure(
                    device=self.gpu.device,
                    format=fmt,
                    # COPY_SRC so tests can read back exactly what is presented.
                    usage=usage.RENDER_ATTACHMENT | usage.COPY_SRC,
                )
                return fmt
            except ValueError:
                continue
        raise A4Error(
            "the window surface offers no linear 8-bit format "
            f"({' or '.join(LINEAR_SURFACE_FORMATS)}); render offscreen with 'a4wgpu render'"
        )

    def _blit_pipeline(self) -> tuple[Any, Any]:
        device = self.gpu.device
        module = device.create_shader_module(label="a4wgpu-window-blit", code=BLIT_WGSL)
        layout = device.create_bind_group_layout(
            entries=[
                {
                    "binding": 0,
                    "visibility": self.gpu.wgpu.ShaderStage.FRAGMENT,
                    "texture": {"sample_type": "float", "view_dimension": "2d"},
                }
            ]
        )
        pipeline = device.create_render_pipeline(
            layout=device.create_pipeline_layout(bind_group_layouts=[layout]),
            vertex={"module": module, "entry_point": "vs_main", "buffers": []},
            primitive={"topology": "triangle-list"},
            fragment={
                "module": module,
                "entry_point": "fs_main",
                "targets": [{"format": self.surface_format}],
            },
        )
        return pipeline, layout

    def present(self, frame: Any, *, read_back: bool = False) -> np.ndarray | None:
        """Draw ``frame`` and copy its target into the current surface texture; with
        ``read_back`` the surface texture is read back as (H, W, 4) uint8 RGBA."""
        surface = self.context.get_current_texture()
        self.gpu.device.queue.submit([frame.encode(), self._blit(frame, surface.create_view())])
        return self._read(surface) if read_back else None

    def _blit(self, frame: Any, surface_view: Any) -> Any:
        if self._source is None or self._source[0] is not frame:
            group = self.gpu.device.create_bind_group(
                layout=self._layout,
                entries=[{"binding": 0, "resource": frame.target.create_view()}],
            )
            self._source = (frame, group)
        encoder = self.gpu.device.create_command_encoder()
        rpass = encoder.begin_render_pass(
            color_attachments=[
                {
                    "view": surface_view,
                    "clear_value": (0, 0, 0, 1),
                    "load_op": "clear",
                    "store_op": "store",
                }
            ]
        )
        rpass.set_pipeline(self._pipeline)
        rpass.set_bind_group(0, self._source[1])
        rpass.draw(3)
        rpass.end()
        return encoder.finish()

    def _read(self, surface: Any) -> np.ndarray:
        w, h = surface.size[0], surface.size[1]
        data = self.gpu.device.queue.read_texture(
            {"texture": surface, "mip_level": 0, "origin": (0, 0, 0)},
            {"offset": 0, "bytes_per_row": w * 4},
            (w, h, 1),
        )
        image = np.frombuffer(data, dtype=np.uint8).reshape(h, w, 4)
        if self.surface_format.startswith("bgra"):
            image = image[..., [2, 1, 0, 3]]
        return image.copy()

    def release(self) -> None:
        """Let the GPU finish the submitted frames and drop our views of the frame, so the
        surface can be destroyed with the window."""
        with contextlib.suppress(Exception):
            self.gpu.device.queue.on_submitted_work_done_sync()
        self._source = None
