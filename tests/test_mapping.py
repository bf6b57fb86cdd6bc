"""Mapping: cube-map orientation (sky box and reflection), normal mapping and
displacement against independent numpy evaluations, leave-out, and bad input.

Every expected value here is computed from first principles in float64 — rays through pixel
centres, analytic surfaces, docs/design.md §4's equations, the Vulkan face table via
``cube_face_coords`` — never by calling the renderer's own shading code.
"""

from __future__ import annotations

import re

import numpy as np
import pytest
from PIL import Image

from a4wgpu.errors import A4Error
from a4wgpu.plan import make_plan
from a4wgpu.resources.cubemaps import (
    FACE_FILES,
    cube_face_coords,
    validation_cube,
)
from a4wgpu.resources.loader import ResourceCache
from a4wgpu.resources.textures import decode_normals, sphere_normal_map
from a4wgpu.scene.parser import load_scene
from a4wgpu.shaders.wgsl import assemble_wgsl

W, H = 200, 150


# --------------------------------------------------------------------------------------------
# Helpers: scene text, cameras, rays
# --------------------------------------------------------------------------------------------


def look_at(eye, target, up=(0.0, 1.0, 0.0)) -> np.ndarray:
    """Camera world matrix looking from ``eye`` to ``target`` (camera −Z forward, +Y up)."""
    eye, target, up = (np.asarray(a, float) for a in (eye, target, up))
    f = target - eye
    f /= np.linalg.norm(f)
    r = np.cross(f, up)
    r /= np.linalg.norm(r)
    u = np.cross(r, f)
    m = np.eye(4)
    m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3] = r, u, -f, eye
    return m


def camera_xml(world: np.ndarray, image: float = 0.01, exposure: float = 1.0) -> str:
    matrix = " ".join(f"{x:.17g}" for x in world.T.ravel())  # column-major
    return (
        '<object><name>Camera</name><data type="SceneCamera">'
        f"<matrix>{matrix}</matrix><zPlanes>0.02 1000</zPlanes>"
        f"<perspective>{image} {image}</perspective><exposure>{exposure}</exposure>"
        "</data></object>"
    )


def write_scene(tmp_path, *body: str, name: str = "scene.xml"):
    path = tmp_path / name
    path.write_text("<scene>\n" + "\n".join(body) + "\n</scene>\n")
    return path


def pixel_rays(scene, width: int = W, height: int = H):
    """Camera position and unit world directions through every pixel centre, (H, W, 3)."""
    cam = scene.camera
    w, h = cam.image_size
    aspect = width / height
    w, h = (h * aspect, h) if aspect > w / h else (w, w / aspect)
    x = ((np.arange(width) + 0.5) / width * 2 - 1) * (w / 2) / cam.near
    y = (1 - (np.arange(height) + 0.5) / height * 2) * (h / 2) / cam.near
    xx, yy = np.meshgrid(x, y)
    d = np.stack([xx, yy, -np.ones_like(xx)], -1) @ cam.world[:3, :3].T
    return cam.world[:3, 3].copy(), d / np.linalg.norm(d, axis=-1, keepdims=True)


def write_png_texture(path, texture_rows_v0_first: np.ndarray) -> None:
    """Save a texture given in texture order (row 0 = v = 0) as an image file (row 0 = top)."""
    img = np.asarray(texture_rows_v0_first, np.uint8)
    if img.ndim == 2:
        img = np.repeat(img[..., None], 3, -1)
    Image.fromarray(np.ascontiguousarray(img[::-1])).save(path)


# --------------------------------------------------------------------------------------------
# Cube maps: the sky box and the reflection against a numpy lookup of the Vulkan convention
# --------------------------------------------------------------------------------------------

CUBE_SIZE = 64
CUBE = validation_cube(CUBE_SIZE)
VALIDATION_CUBEMAP = (
    '<cubemap><name>Check</name><data><generator type="CubeGenValidation">'
    f"<size>{CUBE_SIZE}</size></generator></data></cubemap>"
)
SKY = (
    "<material><name>Sky</name><data><type>Environment</type></data></material>"
    "<object><name>Box</name><data><mesh>SkyBox</mesh><material>Sky</material></data></object>"
)


def _uniform_blocks(cube: np.ndarray, margin: int) -> np.ndarray:
    """(6, S, S) bool: the texels from margin before to margin + 1 after (r, c), in rows and
    columns, all lie inside the face and equal texel (r, c) — the texels a bilinear sample in
    texel (r, c) mixes, with ``margin`` texels to spare."""
    size = cube.shape[1]
    rgb = cube[..., :3].astype(int)
    ok = np.zeros(cube.shape[:3], bool)
    ok[:, margin : size - 1 - margin, margin : size - 1 - margin] = True
    for dr in range(-margin, margin + 2):
        for dc in range(-margin, margin + 2):
            shifted = np.roll(rgb, (-dr, -dc), axis=(1, 2))
            ok &= (shifted == rgb).all(-1)
    return ok


UNIFORM = _uniform_blocks(CUBE, margin=2)


def cube_lookup(dirs: np.ndarray, mirror: bool = False):
    """The validation cube's colour along ``dirs`` where the lookup is unambiguous.

    Returns (rgb (..., 3), ok (...), face (...), marker (...)): ``ok`` is False where any texel
    within 2 texels of the sample point differs (bilinear filtering mixes them there) or the
    point is within 2 texels of a face edge.  ``mirror`` flips s (a wrong convention), to
    show the check can tell.
    """
    face, s, t = cube_face_coords(dirs)
    if mirror:
        s = 1.0 - s
    c = np.clip(np.floor(s * CUBE_SIZE - 0.5).astype(int), 0, CUBE_SIZE - 1)
    r = np.clip(np.floor(t * CUBE_SIZE - 0.5).astype(int), 0, CUBE_SIZE - 1)
    rgb = CUBE[face, r, c, :3].astype(int)
    marker = (rgb == 255).all(-1)
    return rgb, UNIFORM[face, r, c], face, marker


# Views towards cube corners: each shows three faces, and together they show every face's
# top-left marker (s, t ≈ 0): +X's at (1, 1, 1), -X's and +Y's at (-1, 1, -1), -Y's at
# (-1, -1, 1), +Z's at (-1, 1, 1), -Z's at (1, 1, -1).
FLIP_X = np.array([-1.0, 1.0, 1.0])
CORNERS = [(1, 1, 1), (-1, 1, -1), (-1, -1, 1), (-1, 1, 1), (1, 1, -1), (0.3, -1, -0.6)]


def test_sky_box_faces_and_markers_follow_the_vulkan_convention(gpu, tmp_path):
    faces_seen, markers_seen, checked, wrong_counts = set(), set(), 0, [0, 0]
    for k, corner in enumerate(CORNERS):
        world = look_at((0, 0, 0), corner, up=(0, 0, 1) if corner[0] == 0.3 else (0, 1, 0))
        path = write_scene(
            tmp_path, VALIDATION_CUBEMAP, SKY, camera_xml(world, image=0.04), name=f"v{k}.xml"
        )
        scene = load_scene(path)
        image = gpu.prepare(scene, W, H).render()
        _, dirs = pixel_rays(scene)
        rgb, ok, face, marker = cube_lookup(dirs)
        got = image[..., :3].astype(int)
        diff = np.abs(got - rgb).max(-1)
        assert ok.sum() > 0.5 * W * H
        assert diff[ok].max() <= 1, f"view {corner}: {int((diff[ok] > 1).sum())} pixels off"
        faces_seen |= set(face[ok].tolist())
        markers_seen |= set(face[ok & marker].tolist())
        checked += int(ok.sum())
        # Wrong conventions fail: faces mirrored (labels, markers), or x flipped (+X ↔ −X, a
        # left-handed lookup).
        for wrong, counter in (
            (cube_lookup(dirs, mirror=True), 0),
            (cube_lookup(dirs * FLIP_X), 1),
        ):
            both = ok & wrong[1]
            wrong_counts[counter] += int((np.abs(got - wrong[0]).max(-1)[both] > 1).sum())
    assert faces_seen == set(range(6))
    assert markers_seen == set(range(6)), "every face's top-left marker is seen where expected"
    assert wrong_counts[0] > 100 and wrong_counts[1] > 0.2 * checked


def test_reflection_samples_the_same_map_along_r(gpu, tmp_path):
    """A mirror sphere inside the sky box: sphere pixels show the map along R = 2(N·V)N − V,
    background pixels along the view ray — both against the same numpy lookup, in one frame."""
    eye = np.array([1.6, 1.3, 2.2])
    world = look_at(eye, (0, 0, 0))
    sphere = (
        "<material><name>Mirror</name><data><type>ReflectionMap</type></data></material>"
        "<object><name>Ball</name><data><mesh>Sphere</mesh><material>Mirror</material>"
        "</data></object>"
    )
    path = write_scene(tmp_path, VALIDATION_CUBEMAP, SKY, sphere, camera_xml(world, image=0.016))
    scene = load_scene(path)
    image = gpu.prepare(scene, W, H).render()
    got = image[..., :3].astype(int)
    origin, dirs = pixel_rays(scene)

    b = dirs @ origin
    disc = b * b - (origin @ origin - 1.0)
    t = np.where(disc > 0, -b - np.sqrt(np.maximum(disc, 0)), np.inf)
    hit = np.isfinite(t)
    P = origin + dirs * np.where(hit, t, 0)[..., None]
    N, V = P, -dirs
    n_dot_v = (N * V).sum(-1)
    R = 2 * n_dot_v[..., None] * N - V

    rgb_r, ok_r, face_r, _ = cube_lookup(R)
    on_ball = hit & (n_dot_v > 0.3) & ok_r
    assert on_ball.sum() > 2000
    diff = np.abs(got - rgb_r).max(-1)
    assert diff[on_ball].max() <= 1, f"{int((diff[on_ball] > 1).sum())} reflected pixels off"
    assert len(set(face_r[on_ball].tolist())) >= 3

    # Background: the sky box along the view ray, away from the silhouette.
    grown = hit.copy()
    for axis in (0, 1):
        for shift in (-2, -1, 1, 2):
            grown |= np.roll(hit, shift, axis)
    rgb_v, ok_v, _, _ = cube_lookup(dirs)
    sky = ~grown & ok_v
    assert sky.sum() > 3000
    assert np.abs(got - rgb_v).max(-1)[sky].max() <= 1
    # The two agree: a colour seen in the sky box and in the reflection comes from the same
    # face (both were checked against one lookup); at least two faces appear in both.
    shared = set(face_r[on_ball].tolist()) & set(cube_face_coords(dirs)[0][sky].tolist())
    assert len(shared) >= 2


# --------------------------------------------------------------------------------------------
# Normal mapping: rendered pixels against docs/design.md §4 evaluated in numpy
# --------------------------------------------------------------------------------------------

LIGHTS = (
    '<object><name>L1</name><data type="SceneLight"><translation>0.75 1.5 0</translation>'
    "<intensity>1 1 1</intensity></data></object>"
    '<object><name>L2</name><data type="SceneLight"><translation>-0.75 -1.5 2</translation>'
    "<intensity>1 1 1</intensity></data></object>"
    '<object><name>A</name><data type="SceneLight"><intensity>0.05 0.05 0.05</intensity>'
    "<isAmbient>true</isAmbient></data></object>"
)


def phong(P, N, V, kd, ks, shininess, lights, ambient, exposure):
    total = np.zeros(P.shape)
    for pos, intensity in lights:
        d = np.asarray(pos) - P
        r2 = (d * d).sum(-1, keepdims=True)
        L = d / np.sqrt(r2)
        Hv = L + V
        Hv /= np.linalg.norm(Hv, axis=-1, keepdims=True)
        nl = np.maximum((N * L).sum(-1, keepdims=True), 0)
        nh = np.maximum((N * Hv).sum(-1, keepdims=True), 0)
        total += np.asarray(intensity) / r2 * (kd * nl + ks * nh**shininess)
    return exposure * (total + np.asarray(ambient) * kd)


def test_normal_mapped_pixels_match_numpy(gpu, tmp_path):
    """A rotated, non-uniformly scaled sphere with the disc map: at pixels whose texels are
    locally constant (inside discs), the colour is Phong with N = normalize(mWorldIT·n)."""
    material = (
        '<texture><name>Discs</name><data><generator type="TexGenSphereNormalMap">'
        "<resolution>6</resolution><bumpRadius>0.45</bumpRadius></generator></data></texture>"
        "<material><name>M</name><data><type>NormalMapped</type>"
        "<diffuse><color>255 0 20 255</color></diffuse><normal><texture>Discs</texture></normal>"
        "<specular><color>255 255 255 255</color></specular><shininess>50</shininess>"
        "</data></material>"
        "<object><name>Ball</name><data><mesh>Sphere</mesh><material>M</material>"
        "<scale>1 1.3 0.8</scale><rotation>20 35 0</rotation></data></object>"
    )
    eye = np.array([0.0, 0.0, 5.0])
    path = write_scene(tmp_path, material, LIGHTS, camera_xml(look_at(eye, (0, 0, 0)), exposure=2))
    scene = load_scene(path)
    image = gpu.prepare(scene, W, H, target_format="rgba32float").render()[..., :3]
    origin, dirs = pixel_rays(scene)

    M = scene.objects[0].world
    Minv = np.linalg.inv(M)
    o = Minv[:3, :3] @ origin + Minv[:3, 3]
    d = dirs @ Minv[:3, :3].T
    a = (d * d).sum(-1)
    b = (d * o).sum(-1)
    disc = b * b - a * (o @ o - 1)
    t = np.where(disc > 0, (-b - np.sqrt(np.maximum(disc, 0))) / a, np.nan)
    p = o + d * t[..., None]  # object-space hit on the unit sphere
    u = np.mod(np.arctan2(-p[..., 0], -p[..., 2]), 2 * np.pi) / (2 * np.pi)
    v = 1 - np.arccos(np.clip(p[..., 1], -1, 1)) / np.pi

    tex = sphere_normal_map(resolution=6, bumpRadius=0.45, size=256)
    x, y = u * 256 - 0.5, v * 256 - 0.5
    c0, r0 = np.floor(np.nan_to_num(x)).astype(int), np.floor(np.nan_to_num(y)).astype(int)
    centre = tex[np.clip(r0, 0, 255), np.clip(c0, 0, 255), :3].astype(int)
    constant = np.isfinite(t) & (c0 > 3) & (c0 < 250) & (r0 > 3) & (r0 < 250)
    for dr in range(-3, 5):
        for dc in range(-3, 5):
            nb = tex[np.clip(r0 + dr, 0, 255), np.clip(c0 + dc, 0, 255), :3].astype(int)
            constant &= (nb == centre).all(-1)
    n_obj = decode_normals(centre)
    normal_matrix = np.linalg.inv(M[:3, :3]).T
    N = n_obj @ normal_matrix.T
    N /= np.linalg.norm(N, axis=-1, keepdims=True)
    P = p @ M[:3, :3].T + M[:3, 3]
    V = origin - P
    V /= np.linalg.norm(V, axis=-1, keepdims=True)
    geometric = p @ normal_matrix.T
    geometric /= np.linalg.norm(geometric, axis=-1, keepdims=True)
    chosen = constant & ((geometric * V).sum(-1) > 0.3)
    assert chosen.sum() > 300
    assert len(np.unique(centre[chosen], axis=0)) > 10  # many different discs

    lights = [(light.position, light.intensity) for light in scene.lights]
    args = ((1.0, 0.0, 20 / 255), (1.0, 1.0, 1.0), 50.0, lights, scene.ambient, 2.0)
    expected = phong(P[chosen], N[chosen], V[chosen], *args)
    # The rendered point lies on a facet, on the same pixel ray a little behind the analytic
    # hit: up to the sag 1 − cos(1.9°) of a 3° × 2.25° quad, stretched by the scale and by
    # 1/(N·V).  The bound is the change of the colour along the ray over that distance.
    sag = (1 - np.cos(np.radians(1.9))) * 1.3 / (geometric * V).sum(-1)[chosen]
    spread = np.zeros_like(expected)
    for frac in (0.5, 1.0):
        Pd = P[chosen] + dirs[chosen] * (frac * sag)[:, None]
        Vd = origin - Pd
        Vd /= np.linalg.norm(Vd, axis=-1, keepdims=True)
        spread = np.maximum(spread, np.abs(phong(Pd, N[chosen], Vd, *args) - expected))
    excess = np.abs(image[chosen] - expected) - (1.2 * spread + 3e-4)
    assert excess.max() <= 0, (excess.max(), spread.max())
    # mWorld instead of mWorldIT would be visibly wrong: the check can tell.
    wrong = n_obj[chosen] @ M[:3, :3].T
    wrong /= np.linalg.norm(wrong, axis=-1, keepdims=True)
    off = np.abs(phong(P[chosen], wrong, V[chosen], *args) - expected).max(-1)
    assert (off > 1.2 * spread.max(-1) + 0.02).sum() > 100


# --------------------------------------------------------------------------------------------
# Displacement
# --------------------------------------------------------------------------------------------


def disp_scene(
    tmp_path,
    height_png: str,
    *,
    scale,
    rise=None,
    k=0.5,
    flag=False,
    eye=None,
    target=(0, 0, 0),
    divisions=None,
):
    """A DispMapped plane (height map ``height_png``), or with ``rise`` a Phong plane moved up
    by ``rise`` instead; white, lit by an ambient light and one point light."""
    if rise is None:
        material = (
            f"<texture><name>Hm</name><data><file>{height_png}</file></data></texture>"
            "<material><name>M</name><data><type>DispMapped</type>"
            "<diffuse><color>200 200 200 255</color></diffuse><normal><texture>Hm</texture>"
            "</normal><specular><color>0 0 0 255</color></specular>"
            f"<dispMagnitude>{k}</dispMagnitude>"
            f"<displacedNormals>{str(flag).lower()}</displacedNormals></data></material>"
        )
        move = ""
    else:
        material = (
            "<material><name>M</name><data><type>Phong</type>"
            "<diffuse><color>200 200 200 255</color></diffuse>"
            "<specular><color>0 0 0 255</color></specular></data></material>"
        )
        move = f"<translation>0 {rise!r} 0</translation>"
    mesh = "Plane"
    if divisions is not None:
        mesh = "Grid"
        material += (
            '<mesh><name>Grid</name><data><generator type="MeshGenPlane">'
            f"<divLongitude>{divisions}</divLongitude><divLatitude>{divisions}</divLatitude>"
            "</generator></data></mesh>"
        )
    plane = (
        f"<object><name>Ground</name><data><mesh>{mesh}</mesh><material>M</material>"
        f"<scale>{scale[0]} {scale[1]} {scale[2]}</scale>{move}</data></object>"
    )
    light = (
        '<object><name>L</name><data type="SceneLight"><translation>-3 6 2</translation>'
        "<intensity>20 20 20</intensity></data></object>"
        '<object><name>A</name><data type="SceneLight"><intensity>0.2 0.2 0.2</intensity>'
        "<isAmbient>true</isAmbient></data></object>"
    )
    eye = (0.0, 9.0, 8.0) if eye is None else eye
    cam = camera_xml(look_at(eye, target), image=0.012, exposure=1.0)
    return load_scene(write_scene(tmp_path, material, plane, light, cam, name="disp.xml"))


def test_constant_height_raises_the_plane_by_h_k_scale(gpu, tmp_path):
    grey = 153  # h = 0.6
    write_png_texture(tmp_path / "flat.png", np.full((8, 8), grey, np.uint8))
    scale, k = (3.0, 2.0, 2.5), 0.5
    rise = grey / 255 * k * scale[1]  # = 0.6
    displaced = disp_scene(tmp_path, "flat.png", scale=scale, k=k)
    image = gpu.prepare(displaced, W, H).render()[..., :3].astype(int)
    covered = (image != 0).any(-1)

    # Coverage against the analytic square |x| < 3, |z| < 2.5 at y = rise (pixel-centre rays).
    origin, dirs = pixel_rays(displaced)

    def mask(y):
        t = (y - origin[1]) / dirs[..., 1]
        hit = origin + dirs * t[..., None]
        margin = np.minimum(scale[0] - np.abs(hit[..., 0]), scale[2] - np.abs(hit[..., 2]))
        return (t > 0) & (margin > 0), np.abs(margin)

    expected, margin = mask(rise)
    clear = margin > 2e-3  # pixel centres on an edge may go either way
    assert expected.sum() > 5000
    assert np.array_equal(covered[clear], expected[clear])
    for wrong in (0.0, 0.9 * rise, 1.1 * rise):  # a rise 10 % off is seen
        assert (mask(wrong)[0] != expected)[clear].sum() > 20

    # And pixel for pixel the same as a flat Phong plane moved up by h·k·scale_y.
    moved = disp_scene(tmp_path, "flat.png", scale=scale, rise=rise)
    ref = gpu.prepare(moved, W, H).render()[..., :3].astype(int)
    assert (np.abs(image - ref).max(-1) > 1).sum() <= 3


def test_displaced_normals_of_a_ramp_match_the_analytic_plane(gpu, tmp_path):
    """Height 2(i + j)/255 at texel (i, j) of a 64² map — a plane in uv — on a Plane of scale
    s: the surface is the plane y = s·k·h(u, v) with normal ∝ (−k·h_u/2, 1, −k·h_v/2).

    The plane has 32 × 32 quads, so every vertex samples the map midway between texel
    centres, where the filtered height is a whole 8-bit step (lavapipe rounds filtered unorm8
    samples to 8 bits): the displaced vertices lie exactly on the analytic plane, and what is
    left to check is the recomputed normal."""
    n = 64
    i = np.arange(n)
    ramp = (2 * (i[None, :] + i[:, None])).astype(np.uint8)  # [row j = v, column i = u]
    write_png_texture(tmp_path / "ramp.png", ramp)
    s, k = 2.0, 1.0
    eye = (1.0, 7.0, 5.0)
    scene = disp_scene(
        tmp_path,
        "ramp.png",
        scale=(s, s, s),
        k=k,
        flag=True,
        eye=eye,
        target=(0, 2, 0),
        divisions=n // 2,
    )
    assert "DISPLACED_NORMALS" in make_plan(scene).materials[0].variant.flags
    image = gpu.prepare(scene, W, H, target_format="rgba32float").render()[..., :3]
    flat = disp_scene(
        tmp_path,
        "ramp.png",
        scale=(s, s, s),
        k=k,
        flag=False,
        eye=eye,
        target=(0, 2, 0),
        divisions=n // 2,
    )
    unlit = gpu.prepare(flat, W, H, target_format="rgba32float").render()[..., :3]

    # h(u, v) = 2(n·u − ½ + n·v − ½)/255 between texel centres, u = (x/s + 1)/2, v = (z/s + 1)/2:
    # the world surface y = s·k·h is y = a·x + c·z + y0.
    h_u = h_v = 2 * n / 255
    a, c = k * h_u / 2, k * h_v / 2
    y0 = s * k * 2 * (n - 1) / 255
    normal = np.array([-a, 1.0, -c]) / np.linalg.norm([-a, 1.0, -c])

    origin, dirs = pixel_rays(scene)
    denom = dirs @ normal
    t = ((np.array([0.0, y0, 0.0]) - origin) @ normal) / denom
    P = origin + dirs * t[..., None]
    inner = (np.abs(P[..., 0]) < 0.9 * s) & (np.abs(P[..., 2]) < 0.9 * s) & (t > 0)
    assert inner.sum() > 4000
    V = origin - P[inner]
    V /= np.linalg.norm(V, axis=-1, keepdims=True)
    lights = [(light.position, light.intensity) for light in scene.lights]
    kd = np.full(3, 200 / 255)
    expected = phong(P[inner], normal, V, kd, np.zeros(3), 50.0, lights, scene.ambient, 1.0)
    err = np.abs(image[inner] - expected).max()
    assert err < 2e-3, err
    # Without the flag the plane keeps the normal +Y and is lit differently.
    flat_expected = phong(P[inner], np.array([0.0, 1, 0]), V, kd, np.zeros(3), 50.0, lights,
                          scene.ambient, 1.0)  # fmt: skip
    assert np.abs(unlit[inner] - flat_expected).max() < 2e-3
    assert np.abs(flat_expected - expected).max() > 0.05


def test_displaced_normals_need_a_height_texture(tmp_path):
    """A constant height has no gradient: the flag is dropped (no extra attributes)."""
    text = (
        "<material><name>M</name><data><type>DispMapped</type>"
        "<normal><color>50 50 50 255</color></normal>"
        "<displacedNormals>true</displacedNormals></data></material>"
        "<object><name>G</name><data><mesh>Plane</mesh><material>M</material></data></object>"
    )
    scene = load_scene(write_scene(tmp_path, text, camera_xml(np.eye(4))))
    variant = make_plan(scene).materials[0].variant
    assert "DISPLACED_NORMALS" not in variant.flags
    assert variant.attributes == ("vPosition", "vNormal", "vUV")


# --------------------------------------------------------------------------------------------
# Leave out
# --------------------------------------------------------------------------------------------


def test_no_cube_map_means_no_cube_texture_binding_or_sky(gpu, scenes_dir, tmp_path):
    from a4wgpu.backends.gpu import GpuRenderer

    scene = load_scene(scenes_dir / "TestSceneNormalMapped.xml")
    assert scene.environment is None
    plan = make_plan(scene)
    assert plan.cubemap() is None
    for variant in plan.pipelines:
        assert all(kind != "cube" for _, kind in variant.providers)
        assert variant.shader != "Environment"
        wgsl = assemble_wgsl(variant)
        assert "texture_cube" not in wgsl and "getEnvironmentColor" not in wgsl
        assert "@binding(5)" not in wgsl

    # A declared cube map that no drawn material samples is never generated nor uploaded.
    text = (
        VALIDATION_CUBEMAP + "<material><name>M</name><data><type>Phong</type></data></material>"
        "<object><name>B</name><data><mesh>Sphere</mesh><material>M</material></data></object>"
    )
    declared = load_scene(write_scene(tmp_path, text, camera_xml(look_at((0, 0, 5), (0, 0, 0)))))
    fresh = GpuRenderer(gpu.device, ResourceCache())
    fresh.prepare(declared, 32, 24).render()
    assert fresh.resources.log == ["mesh Sphere"]
    assert make_plan(declared).cubemap() is None


def test_reflection_scene_uploads_its_cube_map_once(gpu, scenes_dir):
    from a4wgpu.backends.gpu import GpuRenderer

    scene = load_scene(scenes_dir / "TestSceneReflection.xml")
    fresh = GpuRenderer(gpu.device, ResourceCache())
    frame = fresh.prepare(scene, 32, 24)
    assert sorted(fresh.resources.log) == ["cubemap EnvMap", "mesh SkyBox.obj", "mesh Teapot.obj"]
    assert len(fresh._textures) == 1  # one cube texture shared by the sky box and the teapot
    image = frame.render()
    assert image[..., :3].max() > 0
    plan = make_plan(scene)
    assert plan.cubemap() == "EnvMap"
    assert {v.shader: v.providers for v in plan.pipelines} == {
        "Environment": (("environment", "cube"),),
        "ReflectionMap": (("environment", "cube"),),
    }


def test_constant_normal_input_gets_the_constant_provider(tmp_path):
    text = (
        "<material><name>M</name><data><type>NormalMapped</type>"
        "<normal><color>128 200 255 255</color></normal></data></material>"
        "<object><name>B</name><data><mesh>Sphere</mesh><material>M</material></data></object>"
    )
    scene = load_scene(write_scene(tmp_path, text, camera_xml(np.eye(4))))
    variant = make_plan(scene).materials[0].variant
    assert dict(variant.providers)["normal"] == "constant"
    assert variant.texture_slots == ()
    wgsl = assemble_wgsl(variant)
    assert "return material.normalColor;" in wgsl
    assert not re.search(r"\btNormal\b", wgsl)
    assert "texture_2d" not in wgsl and "sLinear" not in wgsl


# --------------------------------------------------------------------------------------------
# Bad input: exact messages
# --------------------------------------------------------------------------------------------


def _cube_folder(folder, sizes: dict[str, int]) -> None:
    folder.mkdir()
    for stem, size in sizes.items():
        Image.new("RGB", (size, size), (10, 20, 30)).save(folder / f"{stem}.png")


def _render_error(gpu, path) -> str:
    with pytest.raises(A4Error) as info:
        gpu.prepare(load_scene(path), 16, 12)
    return str(info.value)


def _mirror_scene(tmp_path, folder: str):
    return write_scene(
        tmp_path,
        f"<cubemap><name>Env</name><data><file>{folder}/</file></data></cubemap>",
        "<material><name>M</name><data><type>ReflectionMap</type></data></material>",
        "<object><name>B</name><data><mesh>Sphere</mesh><material>M</material></data></object>",
        camera_xml(look_at((0, 0, 5), (0, 0, 0))),
    )


def test_missing_cube_face_is_named(gpu, tmp_path):
    _cube_folder(tmp_path / "env", {s: 4 for s in FACE_FILES if s != "posy"})
    folder = (tmp_path / "env").resolve()
    assert _render_error(gpu, _mirror_scene(tmp_path, "env")) == (
        f"{folder}: missing cube map face +Y (posy with .jpg, .jpeg or .png); found: negx.png, "
        "negy.png, negz.png, posx.png, posz.png; a cube map folder needs posx negx posy negy "
        "posz negz"
    )


def test_unequal_cube_faces_are_named(gpu, tmp_path):
    _cube_folder(tmp_path / "env", {s: (8 if s == "negz" else 4) for s in FACE_FILES})
    folder = (tmp_path / "env").resolve()
    assert _render_error(gpu, _mirror_scene(tmp_path, "env")) == (
        f"{folder}: cube map faces differ in size: +X (posx.png) is 4x4 but -Z (negz.png) is "
        "8x8 pixels; all six faces must be the same size"
    )


def _load_error(tmp_path, body: str) -> str:
    path = write_scene(tmp_path, body, camera_xml(np.eye(4)), name="bad.xml")
    with pytest.raises(A4Error) as info:
        load_scene(path)
    return str(info.value).replace(str(path), "FILE")


@pytest.mark.parametrize(
    ("param", "expected"),
    [
        ("<resolution>0</resolution>", "<resolution> of TexGenSphereNormalMap in texture 'N': "
         "must be at least 1, got 0"),
        ("<bumpRadius>-0.5</bumpRadius>", "<bumpRadius> of TexGenSphereNormalMap in texture "
         "'N': must be at least 0, got -0.5"),
        ("<radius>2</radius>", "unknown parameter <radius> for TexGenSphereNormalMap in texture "
         "'N'; its parameters are: <resolution>, <bumpRadius>, <size>"),
        ("<resolution>2.5</resolution>", "<resolution> of TexGenSphereNormalMap in texture "
         "'N': expected an integer, got '2.5'"),
    ],
)  # fmt: skip
def test_bad_generator_parameters(tmp_path, param, expected):
    body = (
        '<texture><name>N</name><data><generator type="TexGenSphereNormalMap">'
        f"{param}</generator></data></texture>"
    )
    assert _load_error(tmp_path, body) == f"FILE:2: {expected}"


def test_bad_cube_generator_and_material_inputs(tmp_path):
    cube = (
        '<cubemap><name>C</name><data><generator type="CubeGenValidation"><size>0</size>'
        "</generator></data></cubemap>"
    )
    assert _load_error(tmp_path, cube) == (
        "FILE:2: <size> of CubeGenValidation in cubemap 'C': must be at least 1, got 0"
    )
    flag = (
        "<material><name>M</name><data><type>DispMapped</type>"
        "<displacedNormals>yes please</displacedNormals></data></material>"
    )
    assert _load_error(tmp_path, flag) == (
        "FILE:2: <displacedNormals> must be true or false, got 'yes please'"
    )
    space = (
        "<material><name>M</name><data><type>NormalMapped</type>"
        "<normalSpace>world</normalSpace></data></material>"
    )
    assert _load_error(tmp_path, space) == (
        "FILE:2: <normalSpace> must be 'object' or 'tangent', got 'world'"
    )


def test_reflection_without_a_cube_map_is_an_error(gpu, tmp_path):
    path = write_scene(
        tmp_path,
        "<material><name>M</name><data><type>ReflectionMap</type></data></material>",
        "<object><name>B</name><data><mesh>Sphere</mesh><material>M</material></data></object>",
        camera_xml(np.eye(4)),
    )
    assert _render_error(gpu, path) == (
        f"{path}:2: material 'M' uses shader ReflectionMap, which samples the environment "
        "(getEnvironmentColor), but the scene declares no <cubemap>; add one or use another "
        "shader"
    )
