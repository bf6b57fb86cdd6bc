"""The ``numpy`` backend: a float64 reference of the whole pipeline (docs/design.md §7).

The same frame description as the GPU renderer (:func:`a4wgpu.backends.frame.describe_frame`:
the draws in order less those culled, the same meshes after LOD, the same draw state, the same
uniforms in float64), its variants from declared data (``shaders/providers.py``'s
``BUILTIN_PROVIDERS`` and the material's flags, not the product's shader text), through a
software pipeline that follows the Vulkan rules (see :mod:`.raster`), with the shaders'
equations and guards in float64 (see :mod:`.shading`, :mod:`.stages`).  So a difference
from the ``wgsl`` backend measures float32 shading, interpolation and texture filtering, not
different geometry.

Output conversion, as the GPU's render target does it:

* ``rgba8unorm``: clamp to [0, 1], × 255, round to nearest (half up — Vulkan's float → unorm
  conversion rounds to nearest; ties have measure zero in float64), as uint8.
* ``rgba16float`` / ``rgba32float``: the float64 values as float32, not clamped (no float16
  rounding: this is the reference the GPU's half floats are measured against).

Alpha is 1 everywhere (every shader writes 1, the clear colour's alpha is 1).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...errors import A4Error
from ...resources.loader import ResourceCache
from ...scene.model import Scene
from ...shaders import interface
from ..frame import DrawState, check_target, describe_frame
from ..layout import TARGET_FORMATS as _FORMATS
from . import raster, sampling, stages

__all__ = [
    "TARGET_FORMATS",
    "NumpyFrame",
    "render_float",
    "render_numpy",
    "render_supersampled",
    "supersample_offsets",
    "to_target",
]

TARGET_FORMATS = tuple(_FORMATS)
MAX_PIXELS = 64 * 1024 * 1024  # 64 Mpix: beyond this the buffers alone pass 8 GB

_RESOURCES: ResourceCache | None = None


def default_resources() -> ResourceCache:
    """The GPU renderer's resource cache when it exists (meshes and textures built once per
    process for every backend), else this backend's own."""
    global _RESOURCES
    from .. import gpu

    if gpu._RENDERER is not None:
        return gpu._RENDERER.resources
    if _RESOURCES is None:
        _RESOURCES = ResourceCache()
    return _RESOURCES


@dataclass
class NumpyFrame:
    """A rendered frame before output conversion, with what the rasteriser saw."""

    color: np.ndarray  # (H, W, 4) float64, row 0 at the top
    fragments: raster.FragmentBuffer
    triangles: int  # front-facing triangles after clipping and culling
    covered: int  # fragments generated (before the depth test)


@dataclass
class PreparedScene:
    """A scene after the vertex stage and clipping (everything a sample offset leaves alone)."""

    width: int
    height: int
    frame: interface.FrameValues
    draws: list[tuple[stages.DrawInputs, raster.Primitives]]
    states: list[DrawState]  # each draw's, from the frame description


def prepare(
    scene: Scene,
    width: int,
    height: int,
    *,
    resources: ResourceCache | None = None,
    filtering: str = "exact",
    target_format: str = "rgba8unorm",
    sample_count: int = 1,
    lod: str = "declared",
) -> PreparedScene:
    """Run the vertex stage and clipping of every draw of ``scene``'s frame description (in
    draw order, ``lod`` as the GPU renderer's).

    ``filtering`` of 2D textures: ``exact`` float64 bilinear (the reference), or ``unorm8`` to
    emulate lavapipe's 8-bit filter (see :func:`.sampling.sample_2d`).
    """
    if filtering not in sampling.FILTERS:
        raise A4Error(f"unknown filtering {filtering!r}; choose one of {sampling.FILTERS}")
    if not (min(width, height) >= 1 and width * height <= MAX_PIXELS):
        raise A4Error(
            f"render size {width}x{height} is outside what the numpy backend renders "
            f"(1 to {MAX_PIXELS} pixels); choose a smaller size (--size; size= in Python)"
        )
    resources = resources or default_resources()
    textures = stages.Textures(resources)
    description = describe_frame(
        scene, width, height, backend="numpy", target_format=target_format,
        sample_count=sample_count, lod=lod, resources=resources,
    )  # fmt: skip
    frame = description.values
    draws = []
    for d in description.drawn:
        if (d.state.depth_compare, d.state.depth_write) != ("less-equal", True):
            raise A4Error(f"the numpy backend has no depth test {d.state.depth_compare!r}")
        draw = stages.DrawInputs(
            d.obj,
            d.material,
            d.variant,
            stages.providers(scene, d.material, d.variant, textures, filtering),
            interface.object_normal_matrix(d.obj),
            stages.normal_texture(scene, d.material, d.variant, textures),
        )
        mesh = resources.mesh(d.mesh, tangents="TANGENTS" in d.variant.flags)
        clip, varyings = stages.vertex_stage(draw, mesh, frame)
        prims = stages.primitives(clip, varyings, mesh.indices)
        near_w = scene.camera.near if not scene.camera.orthographic else 1.0
        draws.append((draw, raster.clip_primitives(prims, frame.view_projection, near_w)))
    return PreparedScene(width, height, frame, draws, [d.state for d in description.drawn])


def rasterize_and_shade(
    prepared: PreparedScene,
    jitter: tuple[float, float] = (0.0, 0.0),
    *,
    shade_at_centre: bool = False,
) -> NumpyFrame:
    """Rasterise the prepared draws (depth test in draw order), then shade the visible
    fragments.  ``jitter`` (pixels) samples every pixel at its centre + jitter.

    ``shade_at_centre``: evaluate the varyings of the sample's triangle at the pixel centre
    (extrapolated where the centre lies outside it), as MSAA does — coverage and depth per
    sample, one shading per pixel and triangle.
    """
    width, height, frame = prepared.width, prepared.height, prepared.frame
    buffer = raster.FragmentBuffer.empty(width, height)
    screens = []
    triangles = covered = 0
    for index, ((_, prims), state) in enumerate(zip(prepared.draws, prepared.states)):
        screen = raster.to_screen(
            prims, width, height, jitter, front_face=state.front_face, cull_mode=state.cull_mode
        )
        triangles += len(screen.triangles)
        covered += raster.rasterize(screen, buffer, index)
        screens.append(screen)
    color = np.empty((height * width, 4))
    color[:, :3] = frame.background
    color[:, 3] = 1.0
    for index, ((draw, prims), screen) in enumerate(zip(prepared.draws, screens)):
        where = np.flatnonzero(buffer.draw == index)
        if len(where) == 0:
            continue
        bary = buffer.bary[where]
        if shade_at_centre:
            vid = screen.triangles[buffer.triangle[where]]
            py, px = np.divmod(where, width)
            bary = np.stack(raster.barycentrics(screen.position, vid, px + 0.5 - jitter[0],
                                                py + 0.5 - jitter[1]), axis=1)  # fmt: skip
        varyings = raster.interpolate(prims, screen, buffer.triangle[where], bary)
        color[where, :3] = stages.fragment_stage(draw, varyings, frame)
    return NumpyFrame(color.reshape(height, width, 4), buffer, triangles, covered)


def render_float(
    scene: Scene,
    width: int,
    height: int,
    *,
    resources: ResourceCache | None = None,
    jitter: tuple[float, float] = (0.0, 0.0),
    filtering: str = "exact",
    lod: str = "declared",
) -> NumpyFrame:
    """Render ``scene`` in float64: the shader's colour values, not clamped.

    ``jitter`` (pixels) samples every pixel at its centre + jitter instead of its centre;
    ``filtering`` and ``lod`` as in :func:`prepare`.
    """
    prepared = prepare(scene, width, height, resources=resources, filtering=filtering, lod=lod)
    return rasterize_and_shade(prepared, jitter)


def to_target(color: np.ndarray, target_format: str) -> np.ndarray:
    """Convert float64 colours to what a ``target_format`` render target reads back as."""
    if target_format == "rgba8unorm":
        return np.floor(np.clip(color, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)
    if target_format in ("rgba16float", "rgba32float"):
        return color.astype(np.float32)
    raise A4Error(
        f"unknown target format {target_format!r}; choose one of {', '.join(TARGET_FORMATS)}"
    )


def supersample_offsets(grid: int) -> list[tuple[float, float]]:
    """Sample offsets (pixels) of a grid×grid pattern: the centres of grid² equal sub-pixels."""
    steps = [(i + 0.5) / grid - 0.5 for i in range(grid)]
    return [(dx, dy) for dy in steps for dx in steps]


def render_supersampled(
    scene: Scene,
    width: int,
    height: int,
    grid: int,
    *,
    clamp: bool = False,
    resources: ResourceCache | None = None,
    filtering: str = "exact",
    lod: str = "declared",
) -> np.ndarray:
    """(H, W, 4) float64: the mean of grid² renders jittered over each pixel (a box filter).

    With ``clamp`` each sample is clamped to [0, 1] before the mean, as an rgba8unorm target
    stores its samples before an MSAA resolve averages them.  Memory stays that of one render.
    """
    total = np.zeros((height, width, 4))
    offsets = supersample_offsets(grid)
    # The vertex stage and clipping are shared by every offset.
    prepared = prepare(scene, width, height, resources=resources, filtering=filtering, lod=lod)
    for offset in offsets:
        color = rasterize_and_shade(prepared, offset).color
        total += np.clip(color, 0.0, 1.0) if clamp else color
    return total / len(offsets)


# The standard 4× sample positions of Vulkan and D3D (relative to the pixel's top-left corner),
# which lavapipe uses for MSAA ×4.
STANDARD_4X = ((0.375, 0.125), (0.875, 0.375), (0.125, 0.625), (0.625, 0.875))


def render_numpy(
    scene: Scene,
    width: int,
    height: int,
    *,
    target_format: str = "rgba8unorm",
    sample_count: int = 1,
    supersample: int = 1,
    resources: ResourceCache | None = None,
    filtering: str = "exact",
    lod: str = "declared",
) -> np.ndarray:
    """Render ``scene`` at width×height: (H, W, 4), row 0 at the top, like the GPU backends
    (uint8 for rgba8unorm, float32 otherwise).

    ``sample_count`` = 4 is MSAA as the GPU does it: coverage and depth at the standard 4×
    sample positions, one shading per pixel and triangle at the pixel centre, the resolve the
    mean of the stored samples (an rgba8 target stores each sample as a byte first).
    ``supersample`` = k averages k×k jittered samples per pixel in float64 before the output
    conversion (a box-filtered reference).  ``filtering`` and ``lod`` as in :func:`prepare`.
    """
    check_target(target_format, sample_count)
    if supersample < 1:
        raise A4Error(f"supersample must be at least 1, got {supersample}")
    how = {"resources": resources, "filtering": filtering, "lod": lod}
    if sample_count == 4:
        prepared = prepare(scene, width, height, **how)
        samples = []
        for x, y in STANDARD_4X:
            color = rasterize_and_shade(prepared, (x - 0.5, y - 0.5), shade_at_centre=True).color
            stored = to_target(color, target_format)
            samples.append(stored.astype(np.float64) / (255.0 if stored.dtype == np.uint8 else 1))
        return to_target(np.mean(samples, axis=0), target_format)
    if supersample == 1:
        color = render_float(scene, width, height, **how).color  # type: ignore[arg-type]
    else:
        color = render_supersampled(scene, width, height, supersample, **how)  # type: ignore[arg-type]
    return to_target(color, target_format)
