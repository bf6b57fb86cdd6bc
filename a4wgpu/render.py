"""The one-call rendering API over every backend."""

from __future__ import annotations

import numpy as np

from .backends import BACKENDS, GPU_BACKENDS
from .errors import A4Error
from .scene.model import Scene


def render(
    scene: Scene,
    size: tuple[int, int] = (800, 600),
    *,
    backend: str = "wgsl",
    target_format: str = "rgba8unorm",
    sample_count: int = 1,
    lod: str = "declared",
) -> np.ndarray:
    """Render ``scene`` at ``size`` = (width, height) pixels.

    Returns (H, W, 4), row 0 at the top: uint8 for ``rgba8unorm`` (the shader's values clamped
    to [0, 1], linear, not sRGB), float32 for ``rgba16float``/``rgba32float`` (values before
    clamping).  ``backend`` is ``wgsl`` (default), ``glsl`` or ``numpy``.  ``lod="auto"``
    tessellates generated meshes for their size on screen: silhouettes within
    ``a4wgpu.resources.lod.LOD_PIXELS`` (0.25 px) of the true surface, shading within 1/255 of
    the declared tessellation (README, "Level of detail").
    """
    width, height = size
    if backend in GPU_BACKENDS:
        from .backends.device import device_errors
        from .backends.gpu import renderer

        with device_errors():  # a lost device or no GPU memory: a DeviceError, not a wgpu one
            frame = renderer().prepare(
                scene, width, height, backend=backend, target_format=target_format,
                sample_count=sample_count, lod=lod,
            )  # fmt: skip
            return frame.render()
    if backend == "numpy":
        from .backends.gpu import LOD_MODES
        from .backends.numpy import render_numpy

        if lod not in LOD_MODES:
            raise A4Error(f"unknown --lod {lod!r}; choose one of {', '.join(LOD_MODES)}")
        if lod == "auto":
            from .resources.lod import lod_scene

            scene = lod_scene(scene, width, height)

        return render_numpy(
            scene, width, height, target_format=target_format, sample_count=sample_count
        )
    raise A4Error(f"unknown backend {backend!r}; choose one of {', '.join(BACKENDS)}")
