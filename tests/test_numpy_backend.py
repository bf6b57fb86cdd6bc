"""The numpy float64 backend: against the WGSL backend on every bundled scene, and its
rasteriser against analytic results.

Bounds of numpy vs WGSL (rgba8unorm, 160×120, in levels of 1/255), and what limits them:

* **Interior pixels** (the 3×3 neighbourhood drawn by one object, in the numpy render):
  - scenes whose drawn materials sample no 2D texture: max difference 2 levels, at most
    0.1 % of pixels over 1 — float32 shading and interpolation vs float64 only move a value
    across a rounding boundary (measured: max 1);
  - scenes with 2D textures: at most 2 % of pixels off by more than 1 level, at most 0.5 %
    by more than 4, max 64.  The limit is lavapipe's bilinear filter of rgba8 textures, which
    rounds its weights to 1/256 and its result to a byte (up to 1.15/255 from the exact
    bilinear value).  Blinn-Phong's exponent amplifies a rounded normal-map texel
    (NormalMapped: max 12), and displacement moves sharp colour boundaries of the terrain by
    the rounded height (DispMapped: max 28, 56 at 800×600).
  - The proof: with ``filtering="unorm8"``, the numpy backend's emulation of that filter,
    every scene is within 2 levels on interior pixels (1 on all but NormalMapped's highlight)
    and edge pixels too — what remains is float32 vs float64.
* **Edge pixels** (the rest): at most 0.5 % off by more than 1 level in untextured scenes, 5 %
  in textured ones (measured: 0 % and up to 1.6 %; the textured neighbour's difference bleeds
  in).  Coverage
  follows the same rules on both sides (8 sub-pixel bits, top-left rule), but the GPU snaps
  float32 positions and the reference float64 ones, so a centre within ~1e-5 pixel of an edge
  may flip.
"""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np
import pytest

from a4wgpu.api import render
from a4wgpu.backends.numpy import (
    prepare,
    raster,
    rasterize_and_shade,
    render_float,
    render_numpy,
    to_target,
)
from a4wgpu.backends.wgsl import WGSL
from a4wgpu.scene.parser import load_scene
from a4wgpu.scene.transforms import perspective
from a4wgpu.shaders.variants import derive_variant

SCENES = sorted((Path(__file__).resolve().parents[1] / "scenes").glob("*.xml"))
SIZE = (160, 120)


def uses_2d_texture(scene) -> bool:
    for obj in scene.drawables():
        material = scene.material_of(obj)
        variant = derive_variant(scene, material, "wgsl", WGSL.scan_source)
        if any(kind == "texture" for _, kind in variant.providers):
            return True
    return False


def interior_mask(draw: np.ndarray) -> np.ndarray:
    """Pixels whose 3×3 neighbourhood belongs to one draw (or is all background)."""
    h, w = draw.shape
    p = np.pad(draw, 1, mode="edge")
    out = np.ones((h, w), bool)
    for dy in range(3):
        for dx in range(3):
            out &= p[dy : dy + h, dx : dx + w] == draw
    return out


def _differences(gpu_image: np.ndarray, color: np.ndarray, draw: np.ndarray):
    """(interior, edge) per-pixel max RGB differences in levels, rgba8unorm."""
    height, width = draw.shape
    ours = to_target(color, "rgba8unorm").astype(int)
    assert ours.shape == gpu_image.shape == (height, width, 4)
    assert np.all(ours[..., 3] == 255)
    diff = np.abs(gpu_image - ours)[..., :3].max(axis=-1)
    interior = interior_mask(draw)
    return diff[interior], diff[~interior]


def _summary(inner: np.ndarray, edge: np.ndarray) -> str:
    return (
        f"interior: max {inner.max()}, >1: {np.mean(inner > 1):.2%}, >4: {np.mean(inner > 4):.2%}"
        f"; edge ({edge.size} px): max {edge.max()}, >1: {np.mean(edge > 1):.2%}"
    )


def _compare_with_wgsl(scene, unorm8_max: int = 2, filter_bounds: bool = True):
    """numpy vs WGSL at SIZE with the bounds of the module docstring; returns the unorm8 run's
    (interior, edge) differences (of the exact run for scenes without 2D textures).
    ``filter_bounds=False`` leaves out the bounds of the run *without* the 8-bit filter
    emulated (they measure lavapipe's filter rounding, not the shading)."""
    width, height = SIZE
    gpu_image = render(scene, SIZE).astype(int)
    prepared = prepare(scene, width, height)
    frame = rasterize_and_shade(prepared)
    draw = frame.fragments.draw.reshape(height, width)
    inner, edge = _differences(gpu_image, frame.color, draw)
    assert inner.size > 0.8 * (inner.size + edge.size)
    summary = _summary(inner, edge)
    if uses_2d_texture(scene) and filter_bounds:
        assert np.mean(inner > 1) <= 0.02, summary
        assert np.mean(inner > 4) <= 0.005, summary
        assert inner.max() <= 64, summary
    if uses_2d_texture(scene):
        # With lavapipe's 8-bit texture filter emulated, only float32 vs float64 remains.
        emulated = rasterize_and_shade(prepare(scene, width, height, filtering="unorm8"))
        inner, edge = _differences(gpu_image, emulated.color, draw)
        summary = "unorm8 filter: " + _summary(inner, edge)
    assert inner.max() <= unorm8_max and np.mean(inner > 1) <= 0.001, summary
    assert np.mean(edge > 1) <= (0.05 if uses_2d_texture(scene) else 0.005), summary
    return inner, edge


@pytest.mark.parametrize("path", SCENES, ids=[p.stem for p in SCENES])
def test_numpy_matches_wgsl(gpu, path):
    _compare_with_wgsl(load_scene(path))


def test_numpy_matches_wgsl_with_flag(gpu, flag_scene):
    """The generic bounds, and with the unorm8 filter emulated every pixel, edges included,
    within 1 level: float32 vs float64 only (measured at 160×120: max 1 level for both; float
    interior max 1.3e-3 for both).  DISPLACED_NORMALS: the normal is rebuilt from *raw* texel
    heights (textureLoad) on both sides, exactly the same equations; with the older numpy
    gradient (filtered heights at uv ± one texel, which lavapipe rounds to 8 bits) the unorm8
    run was off by up to 10 levels on 1.8 % of interior pixels (float: 3.9e-2)."""
    flag, scene = flag_scene
    keys = {derive_variant(scene, scene.material_of(o), "wgsl", WGSL.scan_source).flags
            for o in scene.drawables()}  # fmt: skip
    assert any(flag in k for k in keys), keys
    # Without the filter emulated, the course's DispMapped scene (white specular on the
    # displaced terrain: the filtered heights move the highlights) is off by more than 1 level
    # on 2.8 % of interior pixels with DISPLACED_NORMALS (1.7 % without); with it emulated,
    # every pixel is within 1 level, which is what this test is for.
    _, edge = _compare_with_wgsl(scene, unorm8_max=1, filter_bounds=False)
    assert edge.max() <= 1, edge.max()


def test_msaa_matches_the_gpus(gpu, scenes_dir):
    # Coverage and depth at the standard 4× positions, shading once per pixel at the centre,
    # resolve = mean of the stored bytes: the GPU's MSAA, to one level.
    scene = load_scene(scenes_dir / "TwoSpheresPhong.xml")  # large spheres: many edge pixels
    gpu_image = render(scene, SIZE, sample_count=4).astype(int)
    ours = render(scene, SIZE, sample_count=4, backend="numpy").astype(int)
    plain = render(scene, SIZE).astype(int)
    diff = np.abs(gpu_image - ours)[..., :3].max(axis=-1)
    assert np.mean(diff > 1) <= 0.001, np.mean(diff > 1)
    assert np.mean(np.abs(gpu_image - plain).max(axis=-1) > 1) > 0.005  # MSAA did something


def test_float_targets_and_conversion(gpu, scenes_dir):
    scene = load_scene(scenes_dir / "TestSceneCookTorrance.xml")
    floats = render_numpy(scene, 80, 60, target_format="rgba32float")
    assert floats.dtype == np.float32 and floats.shape == (60, 80, 4)
    assert floats.max() > 1.0  # the highlight is not clamped
    rgba8 = render_numpy(scene, 80, 60)
    assert rgba8.dtype == np.uint8
    expected = np.floor(np.clip(floats.astype(np.float64), 0, 1) * 255 + 0.5)
    assert np.abs(rgba8.astype(float) - expected).max() <= 1  # float32 vs float64 rounding
    gpu_floats = render(scene, (80, 60), target_format="rgba32float")
    diff = np.abs(gpu_floats - floats).max(axis=-1)
    assert np.all(np.isfinite(diff))
    assert np.quantile(diff, 0.99) < 1e-3  # the rest: edge pixels of the tiny light markers


# -- the rasteriser against analytic results ------------------------------------------------


def _screen_prims(points_px: np.ndarray, tris: np.ndarray, width: int, height: int, z=0.5):
    """Primitives whose vertices land exactly on the given framebuffer positions (w = 1)."""
    x = points_px[:, 0] / width * 2.0 - 1.0
    y = 1.0 - points_px[:, 1] / height * 2.0
    clip = np.stack([x, y, np.full(len(x), z), np.ones(len(x))], axis=1)
    return raster.Primitives(clip, np.zeros((len(x), 0)), np.asarray(tris, np.int64))


def _coverage(points, tris, width=16, height=16) -> np.ndarray:
    """Per-pixel count of triangles covering each pixel centre (no depth test)."""
    counts = np.zeros((height, width), int)
    for tri in tris:
        prims = raster.clip_primitives(_screen_prims(points, [tri], width, height))
        buf = raster.FragmentBuffer.empty(width, height)
        raster.rasterize(raster.to_screen(prims, width, height), buf, 0)
        counts += (buf.draw.reshape(height, width) == 0).astype(int)
    return counts


def test_top_left_rule_on_edges_through_pixel_centres():
    # The square [0.5, 8.5]² split along its diagonal: every edge passes exactly through pixel
    # centres.  Counter-clockwise on screen as seen with y up (CCW in NDC = front-facing).
    pts = np.array([[0.5, 0.5], [8.5, 0.5], [8.5, 8.5], [0.5, 8.5]])
    lower = [0, 3, 2]  # (0.5,0.5) (0.5,8.5) (8.5,8.5): left edge x=0.5, bottom edge y=8.5
    upper = [0, 2, 1]  # (0.5,0.5) (8.5,8.5) (8.5,0.5): top edge y=0.5, right edge x=8.5
    py, px = np.mgrid[0:16, 0:16]
    c_lower = _coverage(pts, [lower])
    c_upper = _coverage(pts, [upper])
    # lower: its left edge (column 0) is in, its bottom edge (row 8) out; the diagonal
    # px = py is its top-right edge, out.
    assert np.array_equal(c_lower == 1, (px >= 0) & (py <= 7) & (px < py))
    # upper: its top edge (row 0) is in, its right edge (column 8) out; the diagonal is its
    # left edge, in.
    assert np.array_equal(c_upper == 1, (py >= 0) & (px <= 7) & (px >= py))
    both = c_lower + c_upper
    assert both.max() == 1  # the shared diagonal is drawn exactly once
    assert both.sum() == 64 and both[:8, :8].sum() == 64  # exactly the 8×8 pixels


def test_back_faces_are_culled():
    pts = np.array([[0.5, 0.5], [8.5, 0.5], [8.5, 8.5]])
    assert _coverage(pts, [[0, 2, 1]]).sum() > 0  # CCW with y up: front
    assert _coverage(pts, [[0, 1, 2]]).sum() == 0  # clockwise: back face, culled


def test_depth_of_a_tilted_plane_is_exact():
    width, height, near, far = 64, 48, 0.1, 100.0
    proj = perspective(0.05 * width / height, 0.05, near, far)
    # The plane z = −3 − 0.5·y (view space), as a quad much larger than the view.
    xs, ys = np.array([-4.0, 4.0, 4.0, -4.0]), np.array([-3.0, -3.0, 3.0, 3.0])
    view = np.stack([xs, ys, -3.0 - 0.5 * ys, np.ones(4)], axis=1)
    clip = view @ proj.T
    prims = raster.Primitives(clip, np.zeros((4, 0)), np.array([[0, 1, 2], [0, 2, 3]]))
    prims = raster.clip_primitives(prims)
    buf = raster.FragmentBuffer.empty(width, height)
    raster.rasterize(raster.to_screen(prims, width, height), buf, 0)
    assert np.all(buf.draw == 0)
    py = np.mgrid[0:height, 0:width][0]
    # Ray through each pixel centre: view direction (x_ndc·w/2n, y_ndc·h/2n, −1); the plane
    # does not depend on x.
    y_ndc = 1 - (py + 0.5) / height * 2
    dy = y_ndc / proj[1, 1]
    # z = −t, y = dy·t on the plane z = −3 − 0.5 y  →  t = 3 / (1 − 0.5·dy)
    t = 3.0 / (1.0 - 0.5 * dy)
    z_view = -t
    a = proj[2, 2]
    expected = (a * z_view + proj[2, 3]) / (-z_view)
    assert np.abs(buf.depth.reshape(height, width) - expected).max() < 1e-12


def test_sphere_silhouette_area(tmp_path):
    # A unit sphere 6 units in front of the camera; its silhouette is a circle of angular
    # radius asin(1/6), i.e. r = tan(asin(1/6))·(2n/h)·H/2 pixels.
    scene_file = tmp_path / "sphere.xml"
    scene_file.write_text(
        """<scene>
  <mesh><name>Fine</name><data><generator type="MeshGenSphere">
    <divLatitude>256</divLatitude><divLongitude>512</divLongitude></generator></data></mesh>
  <object><name>S</name><data><mesh>Fine</mesh></data></object>
  <object><name>Camera</name><data type="SceneCamera"><translation>0 0 6</translation>
    <zPlanes>0.02 100</zPlanes><perspective>0.01 0.01</perspective></data></object>
</scene>"""
    )
    scene = load_scene(scene_file)
    size = 400
    frame = render_float(scene, size, size)
    covered = np.count_nonzero(frame.fragments.draw == 0)
    alpha = math.asin(1.0 / 6.0)
    radius_px = math.tan(alpha) * (2 * 0.02 / 0.01) * size / 2
    # The inscribed polygon of 512 × 256 segments loses ~(π/256)²/6 of the radius in the worst
    # direction; the pixel count of a circle of ~100 px radius is within ~0.2 % of its area.
    area = math.pi * radius_px**2
    assert abs(covered - area) / area < 4e-3, (covered, area)
    # The depth of the silhouette centre is the sphere's front point, z = −5 in view space.
    centre = frame.fragments.depth.reshape(size, size)[size // 2, size // 2]
    a = 100.0 / (0.02 - 100.0)
    z = -5.0
    assert abs(centre - (a * z + 0.02 * a) / -z) < 1e-6


def test_floor_through_the_near_and_far_planes():
    # A floor y = −1 from behind the camera (z = +10) to beyond the far plane (z = −500):
    # clipped at the near and far planes.  Every pixel below the horizon whose ray meets the
    # floor between near and far shows it, at the exact depth; the others show the background.
    width, height, near, far = 64, 48, 0.1, 100.0
    proj = perspective(0.05 * width / height, 0.05, near, far)
    view = np.array([[-50, -1, 10, 1], [50, -1, 10, 1], [50, -1, -500, 1], [-50, -1, -500, 1.0]])
    prims = raster.Primitives(view @ proj.T, np.zeros((4, 0)), np.array([[0, 1, 2], [0, 2, 3]]))
    prims = raster.clip_primitives(prims)
    used = prims.clip[np.unique(prims.triangles)]
    assert np.all(used[:, 3] >= near * (1 - 1e-9))  # nothing behind the camera is left
    assert np.all(used[:, 2] <= used[:, 3] * (1 + 1e-9))  # nor beyond the far plane
    buf = raster.FragmentBuffer.empty(width, height)
    raster.rasterize(raster.to_screen(prims, width, height), buf, 0)
    py = np.mgrid[0:height, 0:width][0]
    dy = (1 - (py + 0.5) / height * 2) / proj[1, 1]
    with np.errstate(divide="ignore"):
        t = np.where(dy < 0, -1.0 / dy, np.inf)  # distance along −z to the floor
    visible = t <= far
    covered = buf.draw.reshape(height, width) == 0
    assert np.array_equal(covered, visible)
    assert 0 < visible.sum() < visible.size
    z = -t[visible]
    expected = (proj[2, 2] * z + proj[2, 3]) / -z
    assert np.abs(buf.depth.reshape(height, width)[visible] - expected).max() < 1e-12


def test_triangles_with_non_finite_vertices_are_dropped():
    # A quad over the whole view, and beside it triangles sharing two of its vertices whose third
    # vertex is NaN, Inf or beyond float32 (Inf on the GPU): those are dropped, silently, as
    # lavapipe's clipper discards them; the quad is drawn as if they were not there.
    width, height = 16, 12
    clip = np.array(
        [[-2, -2, 0.5, 1], [2, -2, 0.5, 1], [2, 2, 0.5, 1], [-2, 2, 0.5, 1],
         [np.nan, 0, 0.5, 1], [np.inf, 0, 0.5, 1], [0, -1e39, 0.5, 1], [0, 0, 0.5, -np.inf]]
    )  # fmt: skip
    quad = [[0, 1, 2], [0, 2, 3]]
    prims = raster.Primitives(
        clip, np.zeros((8, 0)), np.array(quad + [[0, 1, k] for k in (4, 5, 6, 7)])
    )
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no "invalid value encountered" anywhere
        kept = raster.clip_primitives(prims)
        screen = raster.to_screen(kept, width, height)
        buf = raster.FragmentBuffer.empty(width, height)
        covered = raster.rasterize(screen, buf, 0)
    assert np.all(np.isfinite(kept.clip))
    assert covered == width * height and np.all(buf.draw == 0)
    assert len(raster.drop_non_finite(prims).triangles) == 2


def test_top_left_rule_agrees_with_lavapipe(gpu, tmp_path):
    # An 8×8 grid of quads, one pixel each, whose every edge and diagonal passes exactly
    # through pixel centres (orthographic, 1 unit = 1 pixel, offset by half a pixel): the
    # top-left rule keeps the top row and the left column, drops the bottom and right ones,
    # and every interior tie is drawn by exactly one triangle — on the GPU and in numpy alike.
    scene_file = tmp_path / "grid.xml"
    scene_file.write_text(
        """<scene>
  <mesh><name>Grid</name><data><generator type="MeshGenPlane">
    <divLatitude>8</divLatitude><divLongitude>8</divLongitude></generator></data></mesh>
  <material><name>White</name><data><type>Ambient</type>
    <diffuse><color>255 255 255 255</color></diffuse></data></material>
  <object><name>P</name><data><mesh>Grid</mesh><material>White</material>
    <rotation>90 0 0</rotation><scale>4 4 1</scale><translation>0.5 0.5 0</translation></data>
  </object>
  <object><name>Camera</name><data type="SceneCamera"><translation>0 0 5</translation>
    <orthographic>16 16</orthographic><zPlanes>0.1 100</zPlanes></data></object>
</scene>"""
    )
    scene = load_scene(scene_file)
    # x ∈ [−3.5, 4.5] → X ∈ [4.5, 12.5]: columns 4..11; y ∈ [−3.5, 4.5] → Y ∈ [3.5, 11.5]:
    # rows 3..10.
    expected = np.zeros((16, 16), bool)
    expected[3:11, 4:12] = True
    assert np.array_equal(render(scene, (16, 16))[..., 0] == 255, expected)
    frame = render_float(scene, 16, 16)
    assert np.array_equal(frame.fragments.draw.reshape(16, 16) == 0, expected)
    assert frame.covered == 64  # no centre drawn twice by the 128 triangles


def test_depth_ties_go_to_the_later_draw(gpu, tmp_path):
    # Two identical spheres, red then green: less-equal lets the later one win every tie.
    scene_file = tmp_path / "ties.xml"
    scene_file.write_text(
        """<scene>
  <material><name>Red</name><data><type>Ambient</type>
    <diffuse><color>255 0 0 255</color></diffuse></data></material>
  <material><name>Green</name><data><type>Ambient</type>
    <diffuse><color>0 255 0 255</color></diffuse></data></material>
  <object><name>A</name><data><mesh>Sphere</mesh><material>Red</material></data></object>
  <object><name>B</name><data><mesh>Sphere</mesh><material>Green</material></data></object>
  <object><name>Camera</name><data type="SceneCamera"><translation>0 0 6</translation>
    <zPlanes>0.02 100</zPlanes><perspective>0.01 0.01</perspective></data></object>
</scene>"""
    )
    scene = load_scene(scene_file)
    for image in (render(scene, (64, 48)), render(scene, (64, 48), backend="numpy")):
        drawn = image[..., :3].max(axis=-1) > 0
        assert drawn.sum() > 300
        assert np.all(image[drawn][:, 0] == 0) and np.all(image[drawn][:, 1] == 255)


def test_seamless_cube_filtering_blends_across_edges_and_corners():
    from a4wgpu.backends.numpy.sampling import sample_cube

    colors = np.eye(6, 4)  # face k is the unit colour k (+X −X +Y −Y +Z −Z)
    faces = np.broadcast_to(colors[:, None, None, :], (6, 8, 8, 4)).copy()
    inside = sample_cube(faces, np.array([[1.0, 0.1, -0.2]]))
    assert np.allclose(inside, colors[0])
    edge = sample_cube(faces, np.array([[1.0, 0.2, 1.0]]))  # the +X / +Z edge
    assert np.allclose(edge, (colors[0] + colors[4]) / 2)
    corner = sample_cube(faces, np.array([[1.0, 1.0, 1.0]]))  # +X, +Y, +Z meet
    assert np.allclose(corner, (colors[0] + colors[2] + colors[4]) / 3)
    clamped = sample_cube(faces, np.array([[1.0, 0.2, 1.0]]), seamless=False)
    assert np.allclose(clamped, colors[0])  # per-face clamping sees only +X


def test_height_gradient_from_raw_texels():
    # DispMapped.wgsl's height_gradient: slopes of the raw texel heights (mean of rgb), central
    # over two texels, one-sided at the edges, 0 along a side one texel long; bilinear at uv.
    from a4wgpu.backends.numpy.stages import height_gradient

    w, h = 8, 5
    cols = np.arange(w)[None, :] * 3.0 + np.zeros((h, 1))
    image = np.repeat(cols[..., None], 4, axis=2) / 255.0  # a ramp in u: h = 3i/255
    uv = np.array([[0.0, 0.0], [0.03, 0.5], [0.5, 0.5], [0.97, 0.9], [1.0, 1.0], [np.nan, 2.0]])
    assert np.allclose(height_gradient(image, uv), [[3.0 * w / 255, 0.0]] * len(uv), atol=1e-12)
    # One step at column 4: central slope (h[5] − h[3]) / 2 texels at columns 3 and 4, one-sided
    # at the edges (nothing there), interpolated midway between texel centres 3 and 4.
    step = np.zeros((1, w, 4))
    step[0, 4:, :3] = [0.3, 0.6, 0.9]  # mean 0.6
    g = height_gradient(step, np.array([[4.0 / w, 0.5], [3.5 / w, 0.5], [0.5 / w, 0.5]]))
    assert np.allclose(g, [[0.6 * w / 2, 0.0], [0.6 * w / 2, 0.0], [0.0, 0.0]], atol=1e-12)
    edge = np.zeros((1, 2, 4))
    edge[0, 1, :3] = 0.5
    assert np.allclose(height_gradient(edge, np.array([[0.25, 0.5]])), [[0.5 * 2, 0.0]])
