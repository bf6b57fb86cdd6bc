"""Resource limits, stated once and enforced before any GPU work (docs/troubleshooting.md).

Where a limit comes from:

* **Render size** and **texture size** (per side): the device's ``max-texture-dimension-2d``
  (16384 on lavapipe); a read-back image must also fit the device's ``max-buffer-size``
  (2 GiB on lavapipe), so ``--save-float`` (16 bytes a pixel) allows less than rgba8.
* **Mesh size**: at most :data:`MAX_MESH_VERTICES` vertices and :data:`MAX_MESH_TRIANGLES`
  triangles — our choice, far above the course meshes (the default sphere has 9 801 vertices)
  and above a 10⁶-face scanned model, low enough that one mesh stays a few hundred MB and
  renders in seconds on lavapipe; every vertex or index buffer must also fit
  ``max-buffer-size``.  Generated meshes are checked from their parameters, before they are
  generated; OBJ files once read.
* **Cube map faces**: at most :data:`MAX_CUBE_FACE` texels per side (six faces of 4096² RGBA8
  are 400 MB), generated or loaded.
* **Images on disk**: Pillow's ``PIL.Image.MAX_IMAGE_PIXELS`` (about 89.5 M pixels) guards
  against decompression bombs (see ``resources/images.py``).
* **Point lights**: at most 16 reach a shader (``scene/model.py``); more are warned about and
  ignored.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from .errors import A4Error

MAX_MESH_VERTICES = 2**22  # 4 194 304
MAX_MESH_TRIANGLES = 2**23  # 8 388 608
MAX_CUBE_FACE = 4096
# Bytes per vertex of the widest attribute (vTangent: float32x4) and per index (uint32).
_VERTEX_BYTES = 16
_INDEX_BYTES = 4


def _n(value: int) -> str:
    return f"{value:,}"


def check_mesh_counts(vertices: int, triangles: int, what: str) -> None:
    """Refuse a mesh over the vertex or triangle limit; ``what`` names it (e.g. "mesh 'Ball'")."""
    if vertices > MAX_MESH_VERTICES:
        raise A4Error(
            f"{what} has {_n(vertices)} vertices, over the limit of {_n(MAX_MESH_VERTICES)}; "
            "use a coarser mesh (fewer divisions, or decimate the OBJ)"
        )
    if triangles > MAX_MESH_TRIANGLES:
        raise A4Error(
            f"{what} has {_n(triangles)} triangles, over the limit of "
            f"{_n(MAX_MESH_TRIANGLES)}; use a coarser mesh (fewer divisions, or decimate the OBJ)"
        )


def check_mesh_buffers(vertices: int, triangles: int, what: str, max_buffer: int) -> None:
    """Every vertex and index buffer of the mesh must fit the device's ``max-buffer-size``."""
    check_mesh_counts(vertices, triangles, what)
    biggest = max(vertices * _VERTEX_BYTES, triangles * 3 * _INDEX_BYTES)
    if biggest > max_buffer:
        raise A4Error(
            f"{what} needs a {_n(biggest)}-byte buffer, over the device's max-buffer-size of "
            f"{_n(max_buffer)} bytes; use a coarser mesh"
        )


def generated_mesh_size(params: Mapping[str, Any]) -> tuple[int, int] | None:
    """Vertices and triangles a grid generator (``divLatitude``/``divLongitude``) will make.

    A lower bound for the cylinder (its caps add a ring each); None for generators without
    divisions (cube, sky box) or with a small fixed range (teapot).
    """
    if "divLatitude" not in params or "divLongitude" not in params:
        return None
    lat, lon = int(params["divLatitude"]), int(params["divLongitude"])
    walls = 2 if float(params.get("innerRadius", 0.0) or 0.0) > 0 else 1
    return walls * (lat + 1) * (lon + 1), walls * 2 * lat * lon


def check_generated_mesh(gen_name: str, params: Mapping[str, Any], what: str) -> None:
    """Refuse, from its parameters alone, a generated mesh over the limits (nothing is built)."""
    size = generated_mesh_size(params)
    if size is None:
        return
    vertices, triangles = size
    if vertices > MAX_MESH_VERTICES or triangles > MAX_MESH_TRIANGLES:
        lat, lon = params["divLatitude"], params["divLongitude"]
        raise A4Error(
            f"{what}: {gen_name} with divLatitude {lat} × divLongitude {lon} would make "
            f"{_n(vertices)} vertices and {_n(triangles)} triangles, over the limit of "
            f"{_n(MAX_MESH_VERTICES)} vertices and {_n(MAX_MESH_TRIANGLES)} triangles; use "
            "fewer divisions (the product of the two must stay under about 4 million)"
        )


def check_generated_cube(gen_name: str, params: Mapping[str, Any], what: str) -> None:
    size = params.get("size")
    if size is not None and int(size) > MAX_CUBE_FACE:
        raise A4Error(
            f"{what}: {gen_name} size {size} is over the cube map limit of {MAX_CUBE_FACE} "
            f"texels per face side; use <size>{MAX_CUBE_FACE}</size> or less"
        )


def check_texture(shape: tuple[int, ...], what: str, max_side: int, cube: bool = False) -> None:
    """A texture ``(H, W, …)`` (or a cube map's face) must fit the device, and a cube face
    :data:`MAX_CUBE_FACE`."""
    h, w = int(shape[0]), int(shape[1])
    limit = min(max_side, MAX_CUBE_FACE) if cube else max_side
    if max(w, h) > limit:
        kind = "cube map face" if cube else "texture"
        source = "the cube map limit" if cube and limit < max_side else "the device's limit"
        raise A4Error(
            f"{what} is {w}x{h} pixels, but a {kind} may have at most {limit} per side "
            f"({source}); shrink the image to {limit} pixels or fewer per side"
        )


def check_render_size(
    width: int, height: int, max_side: int, max_buffer: int, bytes_per_pixel: int = 4
) -> None:
    """The render target must fit the device per side, and its read-back in one buffer."""
    if not (1 <= width <= max_side and 1 <= height <= max_side):
        raise A4Error(
            f"render size {width}x{height} is outside what the device allows (1..{max_side} "
            "per side); choose a smaller size (--size; size= in Python)"
        )
    needed = width * height * bytes_per_pixel
    if needed > max_buffer:
        raise A4Error(
            f"render size {width}x{height} at {bytes_per_pixel} bytes a pixel needs a "
            f"{_n(needed)}-byte read-back buffer, over the device's max-buffer-size of "
            f"{_n(max_buffer)} bytes; choose a smaller size (--size; size= in Python)"
        )
