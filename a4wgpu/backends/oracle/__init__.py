"""The ``oracle`` backend: an independent float64 ray-caster of the analytic geometry.

Where the numpy backend re-runs the GPU's pipeline in float64 (the same tessellated meshes,
rasteriser rules and guarded shading functions), the oracle shares none of that: a ray through
each pixel centre (:mod:`.rays`) meets the exact surfaces the mesh generators approximate —
the unit sphere, the plane square, the cube and sky box — in each object's own space, so any
affine world matrix, non-uniform scale included, is handled exactly (:mod:`.shapes`); the
nearest front hit within the near and far planes wins (draw order on ties, as the GPU's
less-equal depth test); the handout's equations are evaluated there with no guards
(:mod:`.lighting`), the textures and cube map filtered as the sampler is specified
(:mod:`.textures`).  Scenes it cannot draw exactly (OBJ files, the teapot, cylinders,
DispMapped, tangent-space normal maps, user shaders, singular objects) are refused with an
``A4Error`` naming the object (:mod:`.support`).

Texture *data* comes from the package's generators and image loader (the same texels the
other backends sample); everything else here is written apart from them.  The difference
between the oracle and the numpy backend is therefore tessellation plus the guards, stated per
shading term in :mod:`.bounds` (docs/design.md, "The oracle").
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...errors import A4Error
from ...resources.loader import ResourceCache
from ...scene.model import Scene
from . import lighting, textures
from .rays import camera_depth, pixel_rays
from .shapes import intersect
from .support import SHADERS, check_supported, shape_of

__all__ = ["SHADERS", "OracleFrame", "check_supported", "render_oracle", "trace"]

MAX_PIXELS = 16 * 1024 * 1024


@dataclass
class OracleFrame:
    """A traced frame: colour before output conversion and which drawable each pixel shows."""

    color: np.ndarray  # (H, W, 4) float64, row 0 at the top
    drawable: np.ndarray  # (H, W) int64: index into scene.drawables(), −1 for the background


def _resources() -> ResourceCache:
    from ..numpy import default_resources  # the process's one cache of decoded resources

    return default_resources()


def trace(scene: Scene, width: int, height: int) -> OracleFrame:
    """Ray-cast ``scene`` at ``width``×``height``: colours (not clamped) and the drawable hit."""
    if not (min(width, height) >= 1 and width * height <= MAX_PIXELS):
        raise A4Error(f"render size {width}x{height} is outside what the oracle traces (1 to "
                      f"{MAX_PIXELS} pixels); choose a smaller --size")  # fmt: skip
    check_supported(scene)
    camera = scene.camera
    rays = pixel_rays(camera, width, height)
    count = width * height
    # depth(t) = depth0 + t·slope along each ray: the near and far planes as ray parameters.
    depth0 = camera_depth(rays, rays.origin)
    slope = camera_depth(rays, rays.origin + rays.direction) - depth0
    t_near = (camera.near - depth0) / slope
    t_far = (camera.far - depth0) / slope
    best_t = np.full(count, np.inf)
    best = np.full(count, -1, dtype=np.int64)
    hits = []
    drawables = scene.drawables()
    for index, obj in enumerate(drawables):
        world = np.asarray(obj.world, dtype=np.float64)
        inverse = np.linalg.inv(world)
        o = rays.origin @ inverse[:3, :3].T + inverse[:3, 3]
        d = rays.direction @ inverse[:3, :3].T
        hit = intersect(shape_of(scene, obj), o, d, t_near)
        hit.t[hit.t > t_far] = np.inf
        closer = hit.t <= best_t  # later draws win ties (depth test less-equal)
        closer &= np.isfinite(hit.t)
        best_t[closer] = hit.t[closer]
        best[closer] = index
        hits.append(hit)
    color = np.empty((count, 4))
    color[:, :3] = scene.background
    color[:, 3] = 1.0
    for index, obj in enumerate(drawables):
        where = np.flatnonzero(best == index)
        if len(where):
            color[where, :3] = _shade(scene, obj, hits[index], where, rays)
    return OracleFrame(color.reshape(height, width, 4), best.reshape(height, width))


def _shade(scene, obj, hit, where, rays) -> np.ndarray:
    """(F, 3) colours of the pixels ``where`` that show ``obj``."""
    material = scene.material_of(obj)
    world = np.asarray(obj.world, dtype=np.float64)
    normal_matrix = np.linalg.inv(world[:3, :3]).T  # mWorldIT
    position = hit.point[where] @ world[:3, :3].T + world[:3, 3]
    uv = hit.uv[where]
    eye = scene.camera.position
    exposure = scene.camera.exposure

    def color_of(slot: str) -> np.ndarray:
        source = material.inputs()[slot]
        if source.is_texture:
            texels = _resources().texture(scene.textures[source.texture])
            return textures.bilinear(texels.astype(np.float64) / 255.0, uv)[:, :3]
        return np.broadcast_to(np.asarray(source.color[:3], dtype=np.float64) / 255.0,
                               (len(where), 3))  # fmt: skip

    def environment(direction: np.ndarray) -> np.ndarray:
        decl = scene.environment
        if decl is None:
            raise A4Error(f"material {material.name!r} ({material.shader}) samples the scene's "
                          "cube map, but the scene declares no <cubemap>",
                          file=material.origin.file, line=material.origin.line)  # fmt: skip
        faces = _resources().cubemap(decl).astype(np.float64) / 255.0
        return textures.cube(faces, direction)[:, :3]

    shader = material.shader
    if shader == "Ambient":
        return np.array(color_of("diffuse"))
    V = eye - position
    V /= np.linalg.norm(V, axis=1, keepdims=True)
    if shader == "Environment":
        return exposure * environment(-V)
    if shader == "NormalMapped":
        n = 2.0 * color_of("normal") - 1.0
    else:
        n = hit.normal[where]
    N = n @ normal_matrix.T
    N /= np.linalg.norm(N, axis=1, keepdims=True)
    if shader == "ReflectionMap":
        return exposure * environment(lighting.reflect(N, V))
    kd, ks = color_of("diffuse"), color_of("specular")
    ambient = np.asarray(scene.ambient, dtype=np.float64)
    if shader == "CookTorrance":
        shaded = lighting.cook_torrance(N, V, position, kd, ks, material.roughness,
                                        scene.lights, ambient)  # fmt: skip
    else:  # Phong, NormalMapped
        shaded = lighting.blinn_phong(N, V, position, kd, ks, material.shininess,
                                      scene.lights, ambient)  # fmt: skip
    return exposure * shaded


def render_oracle(
    scene: Scene, width: int, height: int, *, target_format: str = "rgba8unorm"
) -> np.ndarray:
    """(H, W, 4) like the other backends: uint8 for rgba8unorm (clamped, rounded to nearest),
    float32 for rgba16float / rgba32float (not clamped)."""
    from ..numpy import to_target  # the render target's conversion, shared by the CPU backends

    return to_target(trace(scene, width, height).color, target_format)
