"""Error-bounded tessellation (``lod="auto"``) against the declared tessellation and the true
surface: the bound stated in a4wgpu/resources/lod.py and the README."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

from a4wgpu.diagnostics.compare import off_silhouette
from a4wgpu.resources import lod
from a4wgpu.resources.meshes import cylinder, sphere
from a4wgpu.resources.registry import MESHES
from a4wgpu.scene.parser import load_scene

W, H = 160, 120

SCENE = """<scene>
  <mesh><name>Fine</name><data><generator type="MeshGenSphere">
    <divLongitude>400</divLongitude><divLatitude>300</divLatitude></generator></data></mesh>
  <material><name>Lit</name><data><type>Phong</type>
    <diffuse><color>255 0 20 255</color></diffuse>
    <specular><color>255 255 255 255</color></specular><shininess>50</shininess></data></material>
  <material><name>Flat</name><data><type>Ambient</type>
    <diffuse><color>255 255 255 255</color></diffuse></data></material>
  <object><name>Big</name><data><mesh>Fine</mesh><material>Lit</material>
    <scale>0.6 0.6 0.6</scale><translation>-0.5 0 0</translation></data></object>
  <object><name>Marker</name><data><mesh>Sphere</mesh><material>Flat</material>
    <scale>0.15 0.15 0.15</scale><translation>0.75 0.5 0</translation></data></object>
  <object><name>Far</name><data><mesh>Sphere</mesh><material>Flat</material>
    <scale>0.4 0.3 0.4</scale><translation>0.9 -0.5 -6</translation></data></object>
  <object><name>Light</name><data type="SceneLight"><translation>1 2 3</translation>
    <intensity>1 1 1</intensity></data></object>
  <object><name>Camera</name><data type="SceneCamera"><translation>0 0 6</translation>
    <perspective>0.01 0.01</perspective><zPlanes>0.02 100</zPlanes></data></object>
</scene>"""


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    path = tmp_path_factory.mktemp("lod") / "lod.xml"
    path.write_text(SCENE)
    return load_scene(path)


@pytest.mark.parametrize(("n_long", "n_lat"), [(3, 2), (8, 5), (15, 10), (30, 20), (120, 80)])
def test_sphere_triangles_lie_within_the_stated_deviation(n_long, n_lat):
    mesh = sphere(n_lat, n_long)
    tri = mesh.positions.astype(np.float64)[mesh.indices]  # (T, 3, 3)
    grid = [(a, b) for a in np.linspace(0, 1, 9) for b in np.linspace(0, 1, 9) if a + b <= 1]
    weights = np.array([(1 - a - b, a, b) for a, b in grid])  # barycentric samples
    points = np.einsum("sk,tkx->tsx", weights, tri)
    deviation = 1.0 - np.linalg.norm(points, axis=-1).min()
    bound = lod.sphere_deviation(n_long, n_lat)
    assert deviation <= bound + 1e-6
    assert deviation >= 0.4 * bound  # the bound is not loose by much


@pytest.mark.parametrize("n_long", [3, 7, 40])
def test_cylinder_side_lies_within_the_sagitta(n_long):
    mesh = cylinder(1, n_long, 0.0)
    tri = mesh.positions.astype(np.float64)[mesh.indices]
    mid = 0.5 * (tri + np.roll(tri, 1, axis=1)).reshape(-1, 3)  # edge midpoints: the farthest
    radial = np.hypot(mid[:, 0], mid[:, 2])
    side = np.abs(mid[:, 1]) < 1 - 1e-6
    deviation = 1.0 - radial[side].min()
    assert deviation == pytest.approx(lod.cylinder_deviation(n_long), rel=1e-5)


def test_levels_never_exceed_the_declared_divisions():
    declared = {"divLongitude": 120, "divLatitude": 80}
    for scale in (1e-3, 1.0, 50.0, 1e3, 1e6, 1e9):
        for slack in (0.0, lod.LIT_SLACK, math.inf):
            got = lod.lod_params("MeshGenSphere", declared, scale, slack=slack)
            assert got["divLongitude"] <= 120 and got["divLatitude"] <= 80
            dev = lod.sphere_deviation(got["divLongitude"], got["divLatitude"])
            if got != declared:
                assert dev * scale <= lod.LOD_PIXELS
                assert dev <= lod.sphere_deviation(120, 80) + slack
    tiny = lod.lod_params("MeshGenSphere", declared, 1e-3)
    assert (tiny["divLongitude"], tiny["divLatitude"]) == (3, 2)  # a dot: the coarsest level
    assert lod.lod_params("MeshGenSphere", declared, 1e9) == declared


def measured_pixels_per_unit(scene, obj, rng) -> float:
    """The camera itself: the largest image motion (pixels) of points of ``obj``'s bounding
    ball (radius 1) moved by 1e-6 object units in random directions, per unit."""
    view, proj = scene.camera.view_matrix(), scene.camera.projection_matrix(W, H)
    points = rng.normal(size=(20000, 3))
    points /= np.linalg.norm(points, axis=1, keepdims=True)
    points[10000:] *= rng.uniform(0, 1, size=(10000, 1))  # the ball, surface and inside
    step = rng.normal(size=points.shape)
    step *= 1e-6 / np.linalg.norm(step, axis=1, keepdims=True)
    to_clip = (proj @ view @ obj.world).T

    def pixels(p):
        clip = np.c_[p, np.ones(len(p))] @ to_clip
        return (clip[:, :2] / clip[:, 3:] + 1) * np.array([W, H]) / 2

    return float(np.linalg.norm(pixels(points + step) - pixels(points), axis=1).max() / 1e-6)


def test_pixels_per_unit_bounds_the_measured_image_motion(scene):
    """The stated screen scale must hold (no motion larger) and be tight within 2× (measured:
    1.4×), so the LOD levels it picks are the ones the bound says."""
    view, proj = scene.camera.view_matrix(), scene.camera.projection_matrix(W, H)
    rng = np.random.default_rng(7)
    for obj in scene.drawables():
        measured = measured_pixels_per_unit(scene, obj, rng)
        bound = lod.pixels_per_unit(obj.world, 1.0, view, proj, W, H)
        assert measured <= bound <= 2 * measured, (obj.name, measured, bound)


def test_the_readme_bounds_hold_on_the_chosen_meshes(gpu, scene):
    """The README's promises, as its numbers (not lod's constants): every chosen sphere's
    silhouette within 0.25 px of the true one at the measured screen scale; a lit material's
    triangles at most 2·10⁻⁴ farther from the surface than the declared ones; the unlit marker
    bound by the silhouette only (so coarser than lit spheres of its size on screen would be);
    the mirror and displacement keep their mesh."""
    rng = np.random.default_rng(11)
    meshes = [d.mesh for d in gpu.describe(scene, W, H, lod="auto").draws]
    for obj, decl in zip(scene.drawables(), meshes, strict=True):
        params = decl.generator.kwargs()
        dev = lod.sphere_deviation(params["divLongitude"], params["divLatitude"])
        assert dev * measured_pixels_per_unit(scene, obj, rng) <= 0.25, obj.name
        gen = scene.meshes[obj.mesh].generator
        n, m = (gen.kwargs().get(k, MESHES.get(gen.type).param(k).default)
                for k in ("divLongitude", "divLatitude"))  # fmt: skip
        slack = dev - lod.sphere_deviation(n, m)
        if scene.material_of(obj).shader == "Ambient":
            assert slack > 2e-4, obj.name  # only the silhouette bound applies
        else:
            assert slack <= 2e-4, obj.name
    view, proj = scene.camera.view_matrix(), scene.camera.projection_matrix(W, H)
    obj = scene.drawables()[0]
    decl = scene.meshes[obj.mesh]
    for shader in ("ReflectionMap", "DispMapped"):
        material = dataclasses.replace(scene.material_of(obj), shader=shader)
        assert lod.lod_mesh(decl, material, obj, view, proj, W, H) is decl, shader


def _ray_distances(scene, obj):
    """Per pixel, the distance of the pixel centre's ray from ``obj``'s centre (world units)."""
    cam = scene.camera
    inv = np.linalg.inv(cam.projection_matrix(W, H) @ cam.view_matrix())
    x, y = np.meshgrid((np.arange(W) + 0.5) / W * 2 - 1, 1 - (np.arange(H) + 0.5) / H * 2)
    ends = []
    for depth in (0.0, 1.0):
        clip = np.stack([x, y, np.full_like(x, depth), np.ones_like(x)], -1) @ inv.T
        ends.append(clip[..., :3] / clip[..., 3:])
    d = ends[1] - ends[0]
    d /= np.linalg.norm(d, axis=-1, keepdims=True)
    rel = obj.world[:3, 3] - ends[0]
    return np.linalg.norm(rel - (rel * d).sum(-1, keepdims=True) * d, axis=-1)


def test_auto_lod_against_the_declared_render_and_the_true_spheres(gpu, scene):
    declared = gpu.prepare(scene, W, H)
    auto = gpu.prepare(scene, W, H, lod="auto")
    ref, img = declared.render().astype(int), auto.render().astype(int)
    counts = [(d.index_count, a.index_count) for d, a in zip(declared.draws, auto.draws)]
    assert all(a < d for d, a in counts)  # every object got coarser ...
    assert counts[1][1] < counts[1][0] / 20  # ... the unlit marker much coarser
    meshes = [d.mesh for d in gpu.describe(scene, W, H, lod="auto").draws]

    # Silhouettes: a pixel covered by one render and not the other lies where the true
    # sphere's outline passes within the LOD mesh's deviation of its centre.
    covered_ref, covered = ref[..., :3].any(-1), img[..., :3].any(-1)
    flips = covered_ref ^ covered
    assert flips.any()
    view, proj = scene.camera.view_matrix(), scene.camera.projection_matrix(W, H)
    explained = np.zeros_like(flips)
    for obj, decl in zip(scene.drawables(), meshes, strict=True):
        params = decl.generator.kwargs()
        dev = lod.sphere_deviation(params["divLongitude"], params["divLatitude"])
        scale = lod.pixels_per_unit(obj.world, 1.0, view, proj, W, H)
        assert dev * scale <= lod.LOD_PIXELS  # the stated bound, in pixels
        radius_min = float(np.linalg.svd(obj.world[:3, :3], compute_uv=False).min())
        radius_max = float(np.linalg.norm(obj.world[:3, :3], 2))
        dist = _ray_distances(scene, obj)
        # within the polytope's inscribed ball and the sphere (1e-4: float32 rasterisation)
        explained |= (dist >= radius_min * (1 - dev) - 1e-4) & (dist <= radius_max + 1e-4)
    assert not (flips & ~explained).any()

    # Shading: every pixel both renders cover, off the declared silhouette, within 1/255.
    away = off_silhouette(covered_ref)
    inner = away & covered
    assert inner.sum() > 0.9 * away.sum()
    assert np.abs(img - ref)[inner].max() <= 1


def test_lod_meshes_are_cached_and_declared_only_shaders_keep_their_mesh(gpu, scene):
    first = gpu.prepare(scene, W, H, lod="auto")
    second = gpu.prepare(scene, W, H, lod="auto")
    assert [d.index_buffer for d in first.draws] == [d.index_buffer for d in second.draws]
    obj = scene.drawables()[1]
    view, proj = scene.camera.view_matrix(), scene.camera.projection_matrix(W, H)
    decl = scene.meshes[obj.mesh]
    flat = scene.material_of(obj)
    mirror = dataclasses.replace(flat, shader="ReflectionMap")
    assert lod.lod_mesh(decl, mirror, obj, view, proj, W, H) is decl
    assert lod.lod_mesh(decl, flat, obj, view, proj, W, H) is not decl
    # a user's shader may light per vertex: its mesh is kept
    users = dataclasses.replace(flat, shader="Toon", shader_file=Path("Toon.vert"))
    assert lod.lod_mesh(decl, users, obj, view, proj, W, H) is decl
    # no deviation bound is derived for the teapot's patches: its mesh is kept
    teapot = dataclasses.replace(
        decl, generator=dataclasses.replace(decl.generator, type="MeshGenTeapot", params=())
    )
    assert lod.lod_mesh(teapot, flat, obj, view, proj, W, H) is teapot


PLANES = """<scene>
  <texture><name>Map</name><data><generator type="TexGenPlanetColor"/></data></texture>
  <mesh><name>Floor</name><data><generator type="MeshGenPlane">
    <divLongitude>120</divLongitude><divLatitude>80</divLatitude></generator></data></mesh>
  <material><name>Shiny</name><data><type>CookTorrance</type>
    <diffuse><color>200 30 30 255</color></diffuse><roughness>0.2</roughness></data></material>
  <material><name>Mapped</name><data><type>Phong</type><diffuse><texture>Map</texture></diffuse>
    <shininess>50</shininess></data></material>
  <object><name>Wall</name><data><mesh>Floor</mesh><material>Shiny</material>
    <rotation>90 0 0</rotation><translation>0 0.5 -2</translation></data></object>
  <object><name>Ground</name><data><mesh>Floor</mesh><material>Mapped</material>
    <scale>2 1 2</scale><translation>0 -0.7 0</translation></data></object>
  <object><name>Light</name><data type="SceneLight"><translation>0.3 0.6 0.5</translation>
    </data></object>
  <object><name>Camera</name><data type="SceneCamera"><translation>0 0.8 3</translation>
    </data></object>
</scene>"""


def test_untextured_planes_are_drawn_as_one_cell(gpu, tmp_path):
    path = tmp_path / "planes.xml"
    path.write_text(PLANES)
    scene = load_scene(path)
    declared, auto = gpu.prepare(scene, W, H), gpu.prepare(scene, W, H, lod="auto")
    counts = [(d.index_count // 3, a.index_count // 3) for d, a in zip(declared.draws, auto.draws)]
    assert counts == [(19200, 2), (19200, 19200)]  # the textured ground keeps its mesh
    ref, img = declared.render().astype(int), auto.render().astype(int)
    covered = ref[..., :3].any(-1)
    assert covered.mean() > 0.2  # a quarter of the image: wall and ground
    assert (covered == img[..., :3].any(-1)).all()  # flat: the same coverage
    assert np.abs(img - ref).max() <= 1


def test_camera_inside_the_bounding_sphere_keeps_the_declared_mesh(scene):
    world = np.eye(4)
    view = np.eye(4)  # camera at the sphere's centre
    from a4wgpu.scene import transforms

    proj = transforms.perspective(0.01, 0.01, 0.02, 100)
    # Nothing nearer than the near plane is drawn: the bound is taken there.
    corner = math.hypot(1 / proj[0, 0], 1 / proj[1, 1])
    expected = max(proj[0, 0] * W, proj[1, 1] * H) / 2 * (1 + corner) / 0.02
    assert lod.pixels_per_unit(world, 1.0, view, proj, W, H) == pytest.approx(expected)
    obj = dataclasses.replace(scene.drawables()[0], world=world)
    decl = scene.meshes[obj.mesh]
    assert lod.lod_mesh(decl, scene.material_of(obj), obj, view, proj, W, H) is decl


def test_a_lit_sphere_a_few_pixels_wide_is_coarsened_within_both_bounds(scene):
    """The lit slack follows the size on screen: LIT_PIXELS / scale once that allows more."""
    obj = dataclasses.replace(scene.drawables()[0], world=np.diag([0.6, 0.6, 0.6, 1.0]))
    from a4wgpu.scene import transforms

    view = transforms.translation(0, 0, -60)  # 60 units away: ~3 pixels wide
    proj = scene.camera.projection_matrix(W, H)
    decl = scene.meshes[obj.mesh]
    coarse = lod.lod_mesh(decl, scene.material_of(obj), obj, view, proj, W, H).generator.kwargs()
    scale = lod.pixels_per_unit(obj.world, 1.0, view, proj, W, H)
    assert 1 < scale < 10
    dev = lod.sphere_deviation(coarse["divLongitude"], coarse["divLatitude"])
    assert dev * scale <= lod.LOD_PIXELS
    assert dev - lod.sphere_deviation(400, 300) <= lod.LIT_PIXELS / scale
    assert coarse["divLongitude"] * coarse["divLatitude"] < 400 * 300 / 10


def test_unknown_lod_mode_is_refused(gpu, scene):
    from a4wgpu.errors import A4Error

    with pytest.raises(A4Error, match="unknown --lod 'fast'; choose one of declared, auto"):
        gpu.prepare(scene, W, H, lod="fast")


def test_cli_lod_and_adapter(gpu, scenes_dir, tmp_path):
    import subprocess
    import sys

    from PIL import Image

    from a4wgpu.cli import main

    phong = scenes_dir / "TestScenePhong.xml"
    out = tmp_path / "auto.png"
    assert main(["render", str(phong), "--size", "64x48", "--lod", "auto", "-o", str(out)]) == 0
    from a4wgpu import render

    expected = render(load_scene(phong), (64, 48), lod="auto")
    assert np.array_equal(np.asarray(Image.open(out).convert("RGBA")), expected)
    proc = subprocess.run(
        [sys.executable, "-m", "a4wgpu", "render", str(phong), "--size", "8x8", "--adapter",
         "NoSuchCard", "-o", str(tmp_path / "x.png")],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert proc.returncode == 2
    assert proc.stderr.startswith(
        "a4wgpu: error: --adapter NoSuchCard: no Vulkan adapter's name contains 'NoSuchCard' "
        "(adapters: llvmpipe"
    )
    assert not (tmp_path / "x.png").exists()


def test_the_adapter_is_chosen_before_the_device(gpu):
    from a4wgpu.backends import device
    from a4wgpu.errors import A4Error

    device.set_adapter("lavapipe")  # the one in use: fine
    with pytest.raises(A4Error, match="created on --adapter lavapipe already; choose the adapter"):
        device.set_adapter("gpu")
    assert gpu.device.adapter.info["adapter_type"] == "CPU"  # the suite runs on lavapipe


def test_a_textured_plane_would_move_by_more_than_a_level_as_one_cell(gpu, tmp_path):
    """Why the textured ground keeps its mesh: drawn as one cell, the rounding of its
    interpolated uv moves lavapipe's 8-bit filtered texture lookups by 2 levels (800×600)."""
    path = tmp_path / "planes.xml"
    path.write_text(PLANES)
    scene = load_scene(path)
    declared = "<divLongitude>120</divLongitude><divLatitude>80</divLatitude>"
    one_cell = PLANES.replace(declared, declared.replace("120", "1").replace("80", "1"))
    (tmp_path / "one_cell.xml").write_text(one_cell)
    ref = gpu.prepare(scene, 800, 600).render().astype(int)
    img = gpu.prepare(load_scene(tmp_path / "one_cell.xml"), 800, 600).render().astype(int)
    diff = np.abs(img - ref)[..., :3].max(-1)
    assert diff.max() > 1  # more than a level: why a textured plane keeps its mesh
    # Rounding, not a shift of the picture: a few pixels, where the texture changes fast —
    # their 3×3 neighbourhoods vary more than 90% of the image's.
    moved = diff > 0
    assert moved.mean() < 1e-3
    rgb = ref[..., :3]
    padded = np.pad(rgb, ((1, 1), (1, 1), (0, 0)), mode="edge")
    spread = np.zeros(diff.shape, int)
    for dy in range(3):
        for dx in range(3):
            window = padded[dy : dy + rgb.shape[0], dx : dx + rgb.shape[1]]
            spread = np.maximum(spread, np.abs(window - rgb).max(-1))
    assert np.median(spread[moved]) > np.percentile(spread, 90)
