"""The library API: ``load_scene`` (a path, a folder of one scene or a bundled scene's name)
and ``render``, the one call over every backend."""

from __future__ import annotations

import os
import threading
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from .backends import BACKENDS, GPU_BACKENDS
from .bundled import one_scene
from .errors import A4Error
from .scene import parser
from .scene.model import Scene

# The shared GpuRenderer (one device, caches of pipelines and textures) is not thread-safe;
# render() serialises its GPU work so that several threads may call it.
_GPU_LOCK = threading.Lock()


def load_scene(
    scene: str | os.PathLike,
    *,
    asset_path: Sequence[str | Path] = (),
    shader_dir: str | Path | None = None,
) -> Scene:
    """Parse and validate a scene: a scene file's path, a folder that holds one scene file, or
    the name of a bundled scene (``"TestScenePhong"``, from any folder, as the command line
    takes it).  ``asset_path`` and ``shader_dir`` are those of ``scene.parser.load_scene``.
    Raises ``A4Error`` (file, line, what is wrong, how to fix it) on any bad input."""
    path = one_scene(scene, who="load_scene()")
    return parser.load_scene(path, asset_path=asset_path, shader_dir=shader_dir)


def render(
    scene: Scene | str | os.PathLike,
    size: tuple[int, int] = (800, 600),
    *,
    backend: str = "wgsl",
    target_format: str = "rgba8unorm",
    sample_count: int = 1,
    lod: str = "declared",
) -> np.ndarray:
    """Render ``scene`` (a ``Scene``, or anything ``load_scene`` takes: a scene file's path or a
    bundled scene's name) at ``size`` = (width, height) pixels.

    Returns (H, W, 4), row 0 at the top: uint8 for ``rgba8unorm`` (the shader's values clamped
    to [0, 1], linear, not sRGB), float32 for ``rgba16float``/``rgba32float`` (values before
    clamping).  ``backend`` is ``wgsl`` (default), ``glsl``, ``numpy`` or ``oracle`` (the
    ray-caster of analytic shapes: ``sample_count`` and ``lod`` do not apply to it).  ``lod="auto"``
    tessellates generated meshes for their size on screen: silhouettes within
    ``a4wgpu.resources.lod.LOD_PIXELS`` (0.25 px) of the true surface, shading within 1/255 of
    the declared tessellation (README, "Level of detail").  Safe to call from several threads
    (GPU renders run one at a time); ``backends.gpu.renderer()`` itself is not.
    """
    if isinstance(scene, str | os.PathLike):
        scene = load_scene(scene)
    if not isinstance(scene, Scene):
        raise A4Error(
            f"render() takes a Scene (from a4wgpu.load_scene), a scene file's path or a bundled "
            f"scene's name, got {type(scene).__name__}"
        )
    width, height = _check_size(size)
    if backend in GPU_BACKENDS:
        from .backends.device import device_errors
        from .backends.gpu import renderer

        # A lost device or no GPU memory: a DeviceError, not a wgpu one.
        with _GPU_LOCK, device_errors():
            frame = renderer().prepare(
                scene, width, height, backend=backend, target_format=target_format,
                sample_count=sample_count, lod=lod,
            )  # fmt: skip
            image = frame.render()
        if backend == "glsl":  # translated shaders: say where the loop watchdog stopped a loop
            from .shaders.glsl.watchdog import warn_if_stopped

            warn_if_stopped(image, scene.path)
        return image
    if backend == "numpy":
        from .backends.numpy import render_numpy

        return render_numpy(
            scene, width, height, target_format=target_format, sample_count=sample_count, lod=lod
        )
    if backend == "oracle":
        from .backends.oracle import render_oracle

        if sample_count != 1:
            raise A4Error("the oracle traces one ray per pixel centre; MSAA (sample count "
                          f"{sample_count}) is for the rasterising backends")  # fmt: skip
        return render_oracle(scene, width, height, target_format=target_format)
    raise A4Error(f"unknown backend {backend!r}; choose one of {', '.join(BACKENDS)}")


def _check_size(size: tuple[int, int]) -> tuple[int, int]:
    try:
        width, height = (int(n) for n in size)
        ok = (width, height) == tuple(size)
    except (TypeError, ValueError):
        ok = False
    if not ok or min(width, height) < 1:
        raise A4Error(
            f"size must be (width, height) in whole pixels, each at least 1, such as (800, 600); "
            f"got {size!r}"
        )
    return width, height
