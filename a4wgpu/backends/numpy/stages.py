"""The vertex and fragment stages of the seven shaders in float64, mirroring ``wgsl/*.wgsl``.

The variant (providers and flags) is declared, not read from the WGSL (``declared_variant``:
``BUILTIN_PROVIDERS`` and the material's flags; a test checks the WGSL and GLSL texts call
exactly those providers), so this backend calls a texture provider where the GPU samples a
texture and takes the ``TANGENTS`` branch where the WGSL does, without trusting the product.

Varyings are packed per vertex as columns: worldPos 0:3, worldNormal 3:6, uv 6:8 and, with
``TANGENTS``, worldTangent 8:12 (xyz, handedness w).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ...errors import A4Error
from ...resources.loader import ResourceCache, decl_key
from ...resources.mesh import Mesh
from ...scene.model import MaterialDecl, Scene, SceneObject
from ...shaders import interface
from ...shaders.variants import Variant
from . import shading
from .raster import Primitives
from .sampling import sample_2d, sample_cube, unorm

WORLD_POS = slice(0, 3)
WORLD_NORMAL = slice(3, 6)
UV = slice(6, 8)
WORLD_TANGENT = slice(8, 12)

Provider = Callable[[np.ndarray], np.ndarray]


class Textures:
    """Float64 copies of the textures and cube map a scene's providers read (cached by content)."""

    def __init__(self, resources: ResourceCache):
        self.resources = resources
        self._cache: dict[tuple, np.ndarray] = {}

    def texture(self, scene: Scene, name: str) -> np.ndarray:
        decl = scene.textures[name]
        key = decl_key(decl)
        if key not in self._cache:
            self._cache[key] = unorm(self.resources.texture(decl))
        return self._cache[key]

    def cubemap(self, scene: Scene) -> np.ndarray:
        decl = scene.environment
        assert decl is not None
        key = decl_key(decl)
        if key not in self._cache:
            self._cache[key] = unorm(self.resources.cubemap(decl))
        return self._cache[key]


def providers(
    scene: Scene,
    material: MaterialDecl,
    variant: Variant,
    textures: Textures,
    filtering: str = "exact",
) -> dict[str, Provider]:
    """getDiffuseColor & co. as functions of uv (or of the direction, for the environment)."""
    colors = interface.material_colors(material)
    out: dict[str, Provider] = {}
    for slot, kind in variant.providers:
        if kind == "cube":
            faces = textures.cubemap(scene)
            out[slot] = lambda d, faces=faces: sample_cube(faces, d)
        elif kind == "texture":
            image = textures.texture(scene, material.inputs()[slot].texture)
            out[slot] = lambda uv, image=image: sample_2d(image, uv, filtering)
        else:
            c = colors[slot]
            out[slot] = lambda uv, c=c: np.broadcast_to(c, (*uv.shape[:-1], 4))
    return out


@dataclass
class DrawInputs:
    """Everything one draw's fragments need: its object, material, variant and providers."""

    obj: SceneObject
    material: MaterialDecl
    variant: Variant
    providers: dict[str, Provider]
    normal_matrix: np.ndarray  # mWorldIT (3, 3)
    normal_image: np.ndarray | None = None  # the normal-slot texture (H, W, C) float64, if any


def _height_at(draw: DrawInputs, uv: np.ndarray) -> np.ndarray:
    """DispMapped's height_at: the mean of the height map's rgb (level 0)."""
    return draw.providers["normal"](uv)[:, :3].sum(axis=1) / 3.0


def texel_slopes(image: np.ndarray) -> np.ndarray:
    """(H, W, 2) ∂h/∂u, ∂h/∂v per unit of uv at every texel centre of the height map ``image``
    (H, W, C), from the raw texel heights (mean of rgb, level 0; DispMapped.wgsl's texel_slope):
    the central difference h[i+1] − h[i−1] over two texels, one-sided over one texel at the
    map's edges, 0 along a side one texel long; times the size to make it per unit of uv."""
    heights = image[..., :3].sum(axis=-1) / 3.0
    out = np.zeros((*heights.shape, 2))
    for k, axis in ((0, 1), (1, 0)):  # ∂/∂u along the columns (axis 1), ∂/∂v along the rows
        size = heights.shape[axis]
        if size < 2:
            continue  # span 0: the WGSL's select gives 0
        i = np.arange(size)
        hi, lo = np.minimum(i + 1, size - 1), np.maximum(i - 1, 0)
        per_uv = size / (hi - lo)
        diff = np.take(heights, hi, axis=axis) - np.take(heights, lo, axis=axis)
        out[..., k] = diff * (per_uv if axis == 1 else per_uv[:, None])
    return out


def height_gradient(image: np.ndarray, uv: np.ndarray) -> np.ndarray:
    """(N, 2) (h_u, h_v) at ``uv`` (N, 2): :func:`texel_slopes` interpolated with the bilinear
    weights of clamp-to-edge linear filtering (DispMapped.wgsl's height_gradient): texel
    coordinate x = clamp(uv·size − ½, 0, size − 1), i0 = floor(x), i1 = min(i0 + 1, size − 1),
    weight of i1 = x − floor(x).  NaN uvs read as 0 (the GPU's clamp of NaN is undefined)."""
    h, w = image.shape[:2]
    size = np.array([w, h], dtype=np.float64)
    x = np.clip(np.nan_to_num(uv, nan=0.0) * size - 0.5, 0.0, size - 1.0)
    x0 = np.floor(x)
    f = x - x0
    i0 = x0.astype(np.int64)
    i1 = np.minimum(i0 + 1, np.array([w, h]) - 1)
    c0, c1, r0, r1 = i0[:, 0], i1[:, 0], i0[:, 1] * w, i1[:, 1] * w
    flat = texel_slopes(image).reshape(h * w, 2)
    fx, fy = f[:, 0:1], f[:, 1:2]
    s0 = np.take(flat, r0 + c0, axis=0) * (1.0 - fx) + np.take(flat, r0 + c1, axis=0) * fx
    s1 = np.take(flat, r1 + c0, axis=0) * (1.0 - fx) + np.take(flat, r1 + c1, axis=0) * fx
    return s0 * (1.0 - fy) + s1 * fy


def displaced_normal(
    draw: DrawInputs, n: np.ndarray, uv: np.ndarray, dpdu: np.ndarray, dpdv: np.ndarray
) -> np.ndarray:
    """DISPLACED_NORMALS: the normal of P + N·k·h(u, v) from the height gradient of the raw
    texels, P'_u × P'_v oriented like P_u × P_v against N; the mesh normal where the uv frame
    is degenerate or the product is zero (DispMapped.wgsl's displaced_normal)."""
    assert draw.normal_image is not None
    g = height_gradient(draw.normal_image, uv) * draw.material.disp_magnitude
    base = np.cross(dpdu, dpdv)
    nn = np.cross(dpdu + n * g[:, 0:1], dpdv + n * g[:, 1:2])
    oriented = np.where((shading.dot(base, n) < 0.0)[:, None], -nn, nn)
    usable = shading.dot(base, base) > 1e-12 * shading.dot(dpdu, dpdu) * shading.dot(dpdv, dpdv)
    return np.where((usable & (shading.dot(nn, nn) > 0.0))[:, None], oriented, n)


def vertex_stage(
    draw: DrawInputs, mesh: Mesh, frame: interface.FrameValues
) -> tuple[np.ndarray, np.ndarray]:
    """(clip (V, 4), varyings (V, K)) of a mesh's vertices: ``surface_varyings`` + the shader's
    own vertex work (DispMapped's displacement and normals, NormalMapped's tangent)."""
    p = mesh.positions.astype(np.float64)
    n = mesh.normals.astype(np.float64)
    uv = mesh.uvs.astype(np.float64)
    tangents = mesh.tangents
    if draw.material.shader == "DispMapped":
        # Displace along the object-space normal by height · dispMagnitude.
        p = p + n * (_height_at(draw, uv) * draw.material.disp_magnitude)[:, None]
        if "DISPLACED_NORMALS" in draw.variant.flags:
            from ...resources.uv_frame import uv_derivatives

            dpdu, dpdv = (d.astype(np.float64) for d in uv_derivatives(mesh))
            n = displaced_normal(draw, n, uv, dpdu, dpdv)
    world_m = interface.object_world(draw.obj, frame.origin)  # eye-relative, as the GPU's
    world = p @ world_m[:3, :3].T + world_m[:3, 3]
    clip = world @ frame.view_projection[:, :3].T + frame.view_projection[:, 3]
    parts = [world, n @ draw.normal_matrix.T, uv]
    if "TANGENTS" in draw.variant.flags:
        if tangents is None:
            raise A4Error(f"mesh {draw.obj.mesh!r} has no tangents for {draw.material.name!r}")
        t = tangents.astype(np.float64)
        parts += [t[:, :3] @ world_m[:3, :3].T, t[:, 3:4]]
    return clip, np.concatenate(parts, axis=1)


def fragment_stage(
    draw: DrawInputs, varyings: np.ndarray, frame: interface.FrameValues
) -> np.ndarray:
    """(F, 3) linear colours of fragments given their interpolated varyings (``fs_main``)."""
    shader = draw.material.shader
    get = draw.providers
    pos = varyings[:, WORLD_POS]
    uv = varyings[:, UV]
    if shader == "Ambient":
        return np.array(get["diffuse"](uv)[:, :3])
    lights = (frame.light_positions, frame.light_intensities)
    V = shading.safe_normalize(frame.camera_position - pos)
    if shader == "Environment":
        d = shading.safe_normalize(pos - frame.camera_position)
        return frame.exposure * get["environment"](d)[:, :3]
    if shader == "NormalMapped":
        n = 2.0 * get["normal"](uv)[:, :3] - 1.0
        if "TANGENTS" in draw.variant.flags:
            # Tangent space: +X along +u, +Y along +v, +Z the interpolated normal.
            Nv = shading.safe_normalize(varyings[:, WORLD_NORMAL])
            tw = varyings[:, WORLD_TANGENT]
            t = tw[:, :3]
            T = shading.safe_normalize(t - shading.dot(t, Nv)[:, None] * Nv)
            B = np.cross(Nv, T) * tw[:, 3:4]
            N = shading.safe_normalize(T * n[:, 0:1] + B * n[:, 1:2] + Nv * n[:, 2:3])
        else:
            N = shading.safe_normalize(n @ draw.normal_matrix.T)
    else:
        N = shading.safe_normalize(varyings[:, WORLD_NORMAL])
    if shader == "ReflectionMap":
        R = shading.reflection_dir(N, V)
        return frame.exposure * get["environment"](R)[:, :3]
    kd = get["diffuse"](uv)[:, :3]
    ks = get["specular"](uv)[:, :3]
    if shader == "CookTorrance":
        color = shading.cook_torrance(
            N, V, pos, kd, ks, draw.material.roughness, lights, frame.ambient
        )
    elif shader in ("Phong", "NormalMapped", "DispMapped"):
        color = shading.blinn_phong(
            N, V, pos, kd, ks, draw.material.shininess, lights, frame.ambient
        )
    else:
        raise A4Error(
            f"the numpy backend has no float64 version of shader {shader!r} (a user shader); "
            "render it with --backend wgsl or glsl",
            file=draw.material.origin.file,
            line=draw.material.origin.line,
        )
    return frame.exposure * color


def normal_texture(
    scene: Scene, material: MaterialDecl, variant: Variant, textures: Textures
) -> np.ndarray | None:
    """The texture in the normal slot (H, W, C) float64, for textureLoad(tNormal, ·, 0)."""
    if ("normal", "texture") not in variant.providers:
        return None
    return textures.texture(scene, material.inputs()["normal"].texture)


def primitives(clip: np.ndarray, varyings: np.ndarray, indices: np.ndarray) -> Primitives:
    return Primitives(clip, varyings, indices.astype(np.int64).reshape(-1, 3))
