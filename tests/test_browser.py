"""The WGSL port in a real browser: headless Chromium (Tint + Dawn on SwiftShader) draws the
exported page of every bundled scene, and compiles every WGSL module the package assembles.

One browser serves the whole session (``browser`` below); the Tint gate compiles all modules,
with its control cases, in one batch on one page.  Chromium is required here (``make test``
installs it); the package itself runs without it.

**The bound, and why.**  SwiftShader and lavapipe draw the same geometry with the same
modules, but differ in two measured ways, which the numpy float64 backend reproduces:

1. SwiftShader interpolates varyings (and depth) from vertex positions snapped to 1/16 pixel —
   4 sub-pixel bits, Vulkan's minimum — while lavapipe sets its interpolation up from the
   unsnapped floats.  Every varying is shifted by up to 1/32 pixel times its screen gradient;
   measured on TestScenePhong, the uv of the page and of the numpy model with 4-bit snapped
   positions agree to 7.6e-6 (the 16-bit read-back step), while page and lavapipe differ by up
   to 6.5e-4 (a third of a texel of the 512-wide planet map).  Through texture detail that is
   up to 19 levels on the planet.
2. lavapipe filters unorm8 textures in 8 bits (weights rounded to 1/256, each lerp rounded),
   SwiftShader in float.  In TestSceneDispMapped the height lookup of the vertex stage moves
   the displaced terrain by up to 0.5/255 · dispMagnitude 0.5 · scale 20 = 0.02 units, and the
   terrain's colour and shading move with it: this is the 20–33-level difference; with a
   constant diffuse colour it stays (25 levels), with dispMagnitude 0 it goes (8, the
   snapping alone).

So the page's pixels are compared with the offscreen render against a per-pixel prediction:
with S the numpy render with 4-bit snapped interpolation and float filtering (SwiftShader's
rules) and L the one with unsnapped interpolation and the 8-bit filter (lavapipe's), both to
rgba8, ``|page − offscreen| ≤ |S − L| + 2 levels`` on every pixel away from silhouettes.  The
2 levels cover float32 arithmetic that neither model has (measured: at most 1).  Away from
silhouettes means: the pixel's 3×3 neighbourhood shows one draw in both models, and the normals
in it are within 25° of the pixel's own — where the surface turns faster than that within a
pixel (the sky box's cube edges, the teapot's spout and rim in front of its body) a 1/32-pixel
shift changes which surface is seen, and both models place that edge only to the sub-pixel
grid.  A step in depth inside one draw (``depth_steps``: the terrain's ridges hiding the slope
behind them) is such an edge too.  Measured: page vs S and lavapipe vs L agree to 1 level
almost everywhere.  The README's table of these figures, at 200×150 and 400×300, with the
generated and with course-size file textures, is written by benchmarks/browser_bound.py from
``test_exported_page_matches_the_offscreen_render``; the suite runs its 200×150 column and
fails when the table is stale.
"""

from __future__ import annotations

import base64
import dataclasses
import functools
import http.server
import io
import itertools
import json
import os
import re
import threading
import time
import zlib
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from a4wgpu.api import render
from a4wgpu.backends import numpy as numpy_backend
from a4wgpu.backends.numpy import raster
from a4wgpu.cli import main
from a4wgpu.scene.parser import load_scene
from a4wgpu.shaders import interface
from a4wgpu.viewer.camera_control import CameraController
from a4wgpu.web import chromium
from a4wgpu.web.export import export_page, read_page_pixels
from a4wgpu.web.tint import WgslModule, compile_modules, package_modules, user_modules

ROOT = Path(__file__).resolve().parents[1]
SCENES = sorted((ROOT / "scenes").glob("*.xml"))
W, H = 200, 150
SLACK = 2  # levels beyond the model's prediction (see the module docstring)
CREASE_DEGREES = 25.0
DEPTH_STEP = 4.0  # a depth difference this many times both neighbours' is a step
SWIFTSHADER_SUBPIXEL = 16  # 4 sub-pixel bits


# ``browser`` (the session's one Chromium) and ``commands_share_the_browser``: tests/conftest.py


def page_pixels(browser, html: Path | str, init: str | None = None):
    """(page, pixels) of the page at ``html`` once ``window.a4wgpu.ready`` resolved."""
    page = browser.new_page()
    if init:
        page.add_init_script(init)
    page.goto(html if isinstance(html, str) else html.as_uri())
    try:
        page.evaluate("window.a4wgpu.ready")
    except chromium.BrowserError as exc:
        raise AssertionError(f"{exc}; console: {page.console()}") from None
    return page, read_pixels(page)


def read_pixels(page) -> np.ndarray:
    got = page.evaluate("window.a4wgpu.readPixels()")
    data = np.frombuffer(base64.b64decode(got["data"]), np.uint8)
    return data.reshape(got["height"], got["width"], 4)


# -- the two GPUs' rules, in the numpy float64 backend -----------------------------------------


def depth_steps(depth: np.ndarray, ids: np.ndarray) -> np.ndarray:
    """Pixels beside a step in depth inside one draw: where a surface hides another part of
    itself (the terrain's ridges).  Depth (z/w) is affine in screen space on a triangle, so
    along a row or column of one surface its differences change slowly; a difference more
    than ``DEPTH_STEP`` times both of its neighbours is a step, and the pixels on either side
    of it border two surfaces, as a silhouette does."""
    step = np.zeros(depth.shape, bool)
    for axis in (0, 1):
        d = np.moveaxis(depth, axis, 0)
        same = np.moveaxis(ids, axis, 0)
        diff = np.abs(np.diff(d, axis=0))
        both = (same[1:] == same[:-1]) & (same[1:] >= 0)
        around = np.maximum(
            np.pad(diff[:-1], [(1, 0), (0, 0)], mode="edge"),
            np.pad(diff[1:], [(0, 1), (0, 0)], mode="edge"),
        )
        jump = both & (diff > DEPTH_STEP * around) & (diff > 1e-7)
        mark = np.zeros(d.shape, bool)
        mark[1:] |= jump
        mark[:-1] |= jump
        step |= np.moveaxis(mark, 0, axis)
    return step


def model_renders(scene, monkeypatch, size):
    """(S, L, compared): the SwiftShader and lavapipe models as rgba8 (int) and the pixels away
    from silhouettes (module docstring)."""
    W, H = size
    plain = raster.to_screen

    def snapped(*args, **kwargs):
        screen = plain(*args, **kwargs)
        grid = SWIFTSHADER_SUBPIXEL
        return dataclasses.replace(screen, position=np.rint(screen.position * grid) / grid)

    lav_prepared = numpy_backend.prepare(scene, W, H, filtering="unorm8")
    lav = numpy_backend.rasterize_and_shade(lav_prepared)
    swift_prepared = numpy_backend.prepare(scene, W, H, filtering="exact")
    with monkeypatch.context() as m:
        m.setattr(raster, "to_screen", snapped)
        swift = numpy_backend.rasterize_and_shade(swift_prepared)
    to8 = lambda f: numpy_backend.to_target(f.color, "rgba8unorm").astype(int)  # noqa: E731

    fragments = lav.fragments
    normals = np.zeros((H * W, 3))
    for index, (_draw, prims) in enumerate(lav_prepared.draws):
        where = np.flatnonzero(fragments.draw == index)
        screen = raster.to_screen(prims, W, H)
        n = raster.interpolate(prims, screen, fragments.triangle[where], fragments.bary[where])
        normals[where] = n[:, 3:6] / np.maximum(np.linalg.norm(n[:, 3:6], axis=1)[:, None], 1e-30)
    ids = fragments.draw.reshape(H, W)
    ids_swift = swift.fragments.draw.reshape(H, W)
    normals = normals.reshape(H, W, 3)
    edge = np.zeros((H, W), bool)
    crease = np.zeros((H, W), bool)
    cos_limit = np.cos(np.radians(CREASE_DEGREES))
    pad = lambda a: np.pad(a, [(1, 1), (1, 1)] + [(0, 0)] * (a.ndim - 2), mode="edge")  # noqa: E731
    steps = depth_steps(fragments.depth.reshape(H, W), ids)
    p_ids, p_swift, p_n, p_steps = pad(ids), pad(ids_swift), pad(normals), pad(steps)
    for dy in range(3):
        for dx in range(3):
            win = np.s_[dy : dy + H, dx : dx + W]
            edge |= (p_ids[win] != ids) | (p_swift[win] != ids) | p_steps[win]
            crease |= np.sum(p_n[win] * normals, axis=-1) < cos_limit
    compared = ~edge & ~(crease & (ids >= 0))
    return to8(swift), to8(lav), compared


def measure_against_offscreen(
    scene, web, monkeypatch, backend="wgsl", model=None, models=None
) -> dict:
    """What the bound of the module docstring compares, against ``backend``'s render.
    ``model``: the scene the numpy models draw (the same scene with the built-in shaders where
    ``scene`` runs a user's, which numpy cannot); ``models``: its ``model_renders``, if made."""
    H, W = web.shape[:2]
    offscreen = render(scene, (W, H), backend=backend).astype(int)
    swift, lav, compared = models or model_renders(model or scene, monkeypatch, (W, H))
    web = web.astype(int)
    assert web.shape == (H, W, 4) and (web[..., 3] == 255).all()
    diff = np.abs(web - offscreen)[..., :3].max(-1)
    predicted = np.abs(swift - lav)[..., :3].max(-1)
    over = compared & (diff > predicted + SLACK)
    worst = np.unravel_index(np.argmax(np.where(compared, diff - predicted, -999)), diff.shape)
    return {
        "max_abs_away": int(diff[compared].max()),
        "max_abs_all": int(diff.max()),
        "model_max": int(predicted[compared].max()),
        "compared": float(compared.mean()),
        "over": int(over.sum()),
        "most_over": int(np.max(np.where(compared, diff - predicted, 0))),
        "worst": (
            f"worst at (row, col) {tuple(int(i) for i in worst)}: page {web[worst][:3]}, "
            f"offscreen {offscreen[worst][:3]}, SwiftShader model {swift[worst][:3]}, "
            f"lavapipe model {lav[worst][:3]}"
        ),
    }


def assert_bound(scene, stats: dict) -> None:
    assert stats["over"] == 0, (
        f"{scene.name}: {stats['over']} pixels away from silhouettes differ from the offscreen "
        f"render by more than the model predicts + {SLACK}; {stats['worst']}"
    )
    # The mask leaves most of the picture compared: silhouettes are thin.  The most folded
    # surface, the displaced terrain with DISPLACED_NORMALS (creases and ridges), keeps 80 %.
    share = stats["compared"]
    assert share > 0.78, f"{scene.name}: only {share:.0%} of pixels compared"


def check_against_offscreen(
    scene, web, monkeypatch, backend="wgsl", model=None, models=None
) -> dict:
    """Assert the bound of the module docstring; return what was measured."""
    stats = measure_against_offscreen(scene, web, monkeypatch, backend, model, models)
    assert_bound(scene, stats)
    return stats


# -- the export -----------------------------------------------------------------------------------


# The bound's cases: (width, height, textures) where textures is "generated" (the scenes'
# stand-ins) or "files" (course-size files, tests/course_assets.py).  The suite runs the first;
# benchmarks/browser_bound.py runs all four and writes the README's table.
BOUND_CASES = [(200, 150, "generated"), (200, 150, "files"), (400, 300, "generated"),
               (400, 300, "files")]  # fmt: skip
CASES = [
    c
    for c in BOUND_CASES
    if os.environ.get("A4WGPU_BOUND_CASES", "suite") == "all" or c == (W, H, "generated")
]
README = ROOT / "README.md"
TABLE = re.compile(r"<!-- browser-bound.*?-->\n(.*?)<!-- /browser-bound -->", re.S)


def readme_bound(scene: str, case_index: int) -> tuple[int, int] | None:
    """(measured, predicted) of the README's table for ``scene`` and case ``case_index``."""
    table = TABLE.search(README.read_text())
    if table is None:
        return None
    for row in table.group(1).splitlines():
        cells = [c.strip() for c in row.strip("|").split("|")]
        if cells[0] == scene:
            found = re.match(r"(\d+) \((\d+)\)", cells[1 + case_index])
            return (int(found.group(1)), int(found.group(2))) if found else None
    return None


@pytest.fixture(scope="module")
def course_assets(tmp_path_factory):
    import course_assets

    return course_assets.make_course_assets(tmp_path_factory.mktemp("course-assets"))


IMAGE_SCRIPT = re.compile(r'window\.A4WGPU_IMAGE\((\d+), "([A-Za-z0-9+/=]*)"\);')


def image_scripts(folder: Path) -> dict[str, bytes]:
    """The image bytes each ``images/*.js`` of an exported folder hands the page, by name."""
    out = {}
    for path in sorted((folder / "images").glob("*.js")):
        index, data = IMAGE_SCRIPT.search(path.read_text()).groups()
        assert path.name.startswith(f"{index}-")
        out[path.name] = base64.b64decode(data)
    return out


def assert_page_files(folder: Path, scene) -> None:
    """The folder holds the page, its two scripts and one script per texture image (each cube
    face, each 2D texture a shader reads): a file's own bytes where it came from a JPEG, a PNG
    the browser decodes otherwise."""
    images = image_scripts(folder)
    assert sorted(p.name for p in folder.iterdir()) == sorted(
        ["a4wgpu.js", "index.html", "scene.js", *(["images"] if images else [])]
    )
    files = {t.file.read_bytes() for t in scene.textures.values() if t.file}
    if scene.environment is not None and scene.environment.directory:
        files |= {f.read_bytes() for f in scene.environment.directory.iterdir()}
    for name, data in images.items():
        assert data in files or data.startswith(b"\x89PNG\r\n\x1a\n"), name
        if name.endswith((".jpg.js", ".jpeg.js")):
            assert data in files, f"{name} is not the file's own bytes"


@pytest.mark.parametrize("case", CASES, ids=[f"{w}x{h}-{t}" for w, h, t in CASES])
@pytest.mark.parametrize("path", SCENES, ids=[p.stem for p in SCENES])
def test_exported_page_matches_the_offscreen_render(
    browser, tmp_path, path, case, monkeypatch, request
):
    width, height, textures = case
    assets = [request.getfixturevalue("course_assets")] if textures == "files" else []
    scene = load_scene(path, asset_path=assets)
    html = export_page(scene, tmp_path / "page", (width, height))
    assert_page_files(html.parent, scene)
    page, web = page_pixels(browser, html)
    try:
        info = page.evaluate("window.a4wgpu.info")
        assert info["vendor"] == "google" and info["architecture"] == "swiftshader"
        assert page.console() == []  # no WebGPU error or warning
    finally:
        page.close()
    stats = measure_against_offscreen(scene, web, monkeypatch)
    print(f"{scene.name} {width}x{height} {textures}: {stats}")
    out = os.environ.get("A4WGPU_BOUND_OUT")
    if out:  # benchmarks/browser_bound.py collects the figures
        with open(out, "a") as f:
            f.write(json.dumps({"scene": scene.name, "case": list(case), **stats}) + "\n")
    assert_bound(scene, stats)
    # The README's table is this test's output: stale figures fail here.
    index = BOUND_CASES.index(case)
    measured = (stats["max_abs_away"], stats["model_max"])
    assert readme_bound(scene.name, index) == measured, (
        f"README.md's browser bound table is stale for {scene.name} at {width}x{height} "
        f"({textures} textures): this test measures {measured[0]} ({measured[1]}); "
        "regenerate it with .venv/bin/python benchmarks/browser_bound.py"
    )


def test_texture_with_alpha_keeps_its_colours(browser, tmp_path, monkeypatch):
    """A PNG with alpha below 255 (random, down to 0, on every texel): its colour channels
    reach the shader unpremultiplied, as the renderer uploads them (through a 2-D canvas they
    would be premultiplied: RGB lost where alpha is small)."""
    rgba = np.random.default_rng(7).integers(0, 256, (32, 64, 4), dtype=np.uint8)
    earth = tmp_path / "assets" / "data" / "textures" / "Earth.png"
    earth.parent.mkdir(parents=True)
    Image.fromarray(rgba, "RGBA").save(earth)
    scene = load_scene(ROOT / "scenes" / "TestScenePhong.xml", asset_path=[tmp_path / "assets"])
    assert scene.textures["EarthTexture"].file == earth
    html = export_page(scene, tmp_path / "page", (W, H))
    page, web = page_pixels(browser, html)
    page.close()
    check_against_offscreen(scene, web, monkeypatch)


def test_flag_variants_in_the_page(browser, tmp_path, flag_scene, monkeypatch):
    """TANGENTS (a fourth vertex attribute) and DISPLACED_NORMALS (five) draw as offscreen."""
    flag, scene = flag_scene
    html = export_page(scene, tmp_path / "page", (W, H))
    assert f"+{flag}" in (tmp_path / "page" / "scene.js").read_text()
    page, web = page_pixels(browser, html)
    page.close()
    check_against_offscreen(scene, web, monkeypatch)


BACK_FACES = """<scene>
  <material><name>White</name><data><type>Ambient</type>
    <diffuse><color>255 255 255 255</color></diffuse></data></material>
  <object><name>Facing</name><data><mesh>Plane</mesh><material>White</material>
    <scale>0.4 0.4 0.4</scale><rotation>90 0 0</rotation><translation>-0.5 0 0</translation>
  </data></object>
  <object><name>Away</name><data><mesh>Plane</mesh><material>White</material>
    <scale>0.4 0.4 0.4</scale><rotation>-90 0 0</rotation><translation>0.5 0 0</translation>
  </data></object>
  <object><name>Camera</name><data type="SceneCamera"><translation>0 0 6</translation>
    <perspective>0.01 0.01</perspective><zPlanes>0.02 100</zPlanes></data></object>
</scene>"""


def test_back_faces_are_culled_in_the_page(browser, tmp_path):
    """Two planes, one turned towards the camera and one away: the page, like the offscreen
    render, draws the front face white and leaves the back face's square the background."""
    (tmp_path / "back.xml").write_text(BACK_FACES)
    scene = load_scene(tmp_path / "back.xml")
    html = export_page(scene, tmp_path / "page", (64, 48))
    page, web = page_pixels(browser, html)
    page.close()
    offscreen = render(scene, (64, 48))
    for img in (offscreen, web):
        white = (img[..., :3] == 255).all(-1)
        black = (img[..., :3] == 0).all(-1)
        assert white[:, :32].sum() > 50 and not white[:, 32:].any()  # the facing plane only
        assert (white | black).mean() > 0.95  # nothing but the plane and the background
    assert np.array_equal(web[..., :3] == 255, offscreen[..., :3] == 255)


def test_page_from_a_static_server_and_as_one_file(browser, tmp_path):
    """The folder served over HTTP and the single file opened from disk draw the same."""
    scene = load_scene(ROOT / "scenes" / "TestSceneReflection.xml")
    folder = export_page(scene, tmp_path / "folder", (64, 48))
    single = export_page(scene, tmp_path / "one.html", (64, 48))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["folder", "one.html"]
    assert '<script src="' not in single.read_text()
    requested = []

    class Handler(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            requested.append(self.path)

    handler = functools.partial(Handler, directory=folder.parent)
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    try:
        served, pixels = page_pixels(browser, f"http://127.0.0.1:{server.server_port}/")
        # What the canvas is handed (its current texture, read back) is what readPixels()
        # reads: the copy keeps size, orientation and format.
        shown = served.evaluate("window.a4wgpu.readCanvas()")["data"]
        served.close()
    finally:
        server.shutdown()
        server.server_close()
    # No favicon request; the six generated faces as PNG scripts, loaded by the page.
    faces = [f"/images/{i}-EnvMap-{i}.js" for i in range(6)]
    assert sorted(requested) == sorted(["/", "/a4wgpu.js", "/scene.js", *faces])
    assert all(data.startswith(b"\x89PNG") for data in image_scripts(folder.parent).values())
    canvas = np.frombuffer(base64.b64decode(shown), np.uint8).reshape(pixels.shape)
    assert np.array_equal(canvas, pixels)
    one, same = page_pixels(browser, single)
    one.close()
    assert np.array_equal(pixels, same)
    # readPixels() called at once (before ready) waits for the first frame.
    early = browser.new_page()
    early.goto(single.as_uri())
    assert np.array_equal(read_pixels(early), pixels)
    early.close()
    # Browsers without Uint8Array.fromBase64/toBase64 (new in 2025) take the fallback paths.
    old = "delete Uint8Array.fromBase64; delete Uint8Array.prototype.toBase64;"
    legacy, also = page_pixels(browser, single, init=old)
    assert legacy.evaluate("typeof Uint8Array.fromBase64") == "undefined"
    legacy.close()
    assert np.array_equal(pixels, also)
    assert np.array_equal(pixels, read_page_pixels(folder, browser))


def test_export_command(tmp_path, capsys, commands_share_the_browser, monkeypatch):
    scene = ROOT / "scenes" / "TestScenePhong.xml"
    shot = tmp_path / "shot.png"
    argv = ["export", str(scene), "-o", str(tmp_path / "web"), "--size", "64x48"]
    assert main([*argv, "--screenshot", str(shot)]) == 0
    out = capsys.readouterr().out.splitlines()
    assert re.fullmatch(
        r"WGSL: 2 module\(s\) checked by Chrome/[\d.]+ \(Tint\): no errors, no warnings", out[0]
    )
    assert out[1].startswith(f"{tmp_path / 'web' / 'index.html'}  (64x48, wgsl, ")
    assert out[2] == f"{shot}  (the page's first frame, drawn by headless Chromium)"
    png = np.asarray(Image.open(shot))
    assert png.shape == (48, 64, 4)
    assert np.array_equal(png, read_page_pixels(tmp_path / "web" / "index.html"))
    html = (tmp_path / "web" / "index.html").read_text()
    assert '<canvas id="view" width="64" height="48"' in html
    assert "<title>TestScenePhong — a4wgpu</title>" in html
    assert main(["export", str(tmp_path / "missing.xml"), "-o", str(tmp_path / "x")]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"a4wgpu: error: {tmp_path / 'missing.xml'}")
    assert not (tmp_path / "x").exists()
    assert main([*argv, "--size", "9000x10"]) == 2
    assert "render size 9000x10 is outside what the device allows (1..8192 per side)" in (
        capsys.readouterr().err
    )
    # Without Chromium: the page is written and says it was not checked; --screenshot
    # refuses before writing anything.
    monkeypatch.undo()
    monkeypatch.setenv(chromium.CHROMIUM_ENV, str(tmp_path / "no-such-chromium"))
    nothing = ["export", str(scene), "-o", str(tmp_path / "none"), "--size", "8x8"]
    assert main([*nothing, "--screenshot", str(tmp_path / "none.png")]) == 2
    assert capsys.readouterr().err.startswith(
        f"a4wgpu: error: --screenshot needs Chromium: {chromium.CHROMIUM_ENV}="
    )
    assert not (tmp_path / "none").exists() and not (tmp_path / "none.png").exists()
    assert main(nothing) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith(
        "WGSL: not checked by a browser's WGSL compiler (Tint): "
        f"{chromium.CHROMIUM_ENV}={tmp_path / 'no-such-chromium'} is not an executable"
    )
    assert (tmp_path / "none" / "index.html").is_file()


def test_export_refuses_a_shader_browsers_reject(browser, tmp_path, capsys, monkeypatch):
    """A user Phong.wgsl with dpdx in a branch: naga renders it, Tint refuses it; export says
    where in the user's file, exits 2 and writes nothing."""
    shaders = tmp_path / "shaders"
    shaders.mkdir()
    phong = (ROOT / "wgsl" / "Phong.wgsl").read_text()
    line = "    return phong_fragment(v, surface_normal(v));"
    body = f"    var N = surface_normal(v);\n{BRANCHED_DPDX}\n    return phong_fragment(v, N);"
    (shaders / "Phong.wgsl").write_text(phong.replace(line, body))
    row = 1 + (shaders / "Phong.wgsl").read_text().splitlines().index(BRANCHED_DPDX)
    column = 1 + BRANCHED_DPDX.index("dpdx")
    monkeypatch.setattr(chromium, "Browser", lambda: browser)
    monkeypatch.setattr(browser, "close", lambda: None)
    scene = ROOT / "scenes" / "TestScenePhong.xml"
    argv = ["export", str(scene), "--shader-dir", str(shaders), "-o", str(tmp_path / "web")]
    assert main([*argv, "--size", "32x24"]) == 2
    err = capsys.readouterr().err
    assert err.startswith(
        f"a4wgpu: error: {shaders / 'Phong.wgsl'}:{row}:{column}: error: 'dpdx' must only be "
        "called from uniform control flow"
    ), err
    assert "a browser would refuse this page's module Phong/wgsl (Phong.wgsl) [" in err
    assert "nothing was written" in err
    assert not (tmp_path / "web").exists()


def _student_pair(folder: Path, slip: bool) -> Path:
    """A student's CookTorrance.vert/.frag: the classic slip (ambient added once per light)
    or the same shader with the ambient term after the loop."""
    folder.mkdir(parents=True)
    source = ROOT / "tests" / "students" / "ambient_per_light"
    (folder / "CookTorrance.vert").write_text((source / "CookTorrance.vert").read_text())
    frag = (source / "CookTorrance.frag").read_text()
    ambient = "        total += ambientLightIntensity * kd;\n"
    assert ambient in frag
    if not slip:
        frag = frag.replace(ambient, "").replace(
            "    gl_FragColor", "    total += ambientLightIntensity * kd;\n    gl_FragColor"
        )
    (folder / "CookTorrance.frag").write_text(frag)
    return folder


def test_glsl_student_pages_match_the_glsl_backend(browser, tmp_path, monkeypatch):
    """A student's GLSL pair exported (naga's WGSL of the glsl backend's Vulkan GLSL): each
    page matches `render --backend glsl` within the bound, and the slip shows."""
    path = ROOT / "scenes" / "TestSceneCookTorrance.xml"
    size = (W // 2, H // 2)
    models = model_renders(load_scene(path), monkeypatch, size)  # the same for both
    pages = {}
    for slip in (False, True):
        shaders = _student_pair(tmp_path / f"student-{slip}", slip)
        scene = load_scene(path, shader_dir=shaders)
        html = export_page(scene, tmp_path / f"page-{slip}", size, browser=browser)
        text = "".join(f.read_text() for f in html.parent.iterdir())
        assert "CookTorrance.frag as naga's WGSL" in text
        assert str(tmp_path) not in text and str(ROOT) not in text  # no folder of this machine
        page, pages[slip] = page_pixels(browser, html)
        page.close()
        stats = check_against_offscreen(scene, pages[slip], monkeypatch, "glsl", models=models)
        print(f"student slip={slip}: {stats}")
    # Four lights: the slip adds the ambient term three times too often, on every pixel of
    # the Cook-Torrance spheres (179 at 100×75): 25 levels brighter there, darker nowhere.
    raised = pages[True].astype(int)[..., :3] - pages[False].astype(int)[..., :3]
    assert (raised.max(-1) >= 20).sum() > 150
    assert raised.min() >= -1


def test_the_glsl_reference_as_a_page(browser, tmp_path, monkeypatch):
    """--backend glsl: the package's glsl_ref/ through naga-wasm draws as the glsl backend."""
    scene = load_scene(ROOT / "scenes" / "TestSceneNormalMapped.xml")
    html = export_page(scene, tmp_path / "page", (W // 2, H // 2), backend="glsl", browser=browser)
    assert "NormalMapped.frag as naga's WGSL" in (html.parent / "scene.js").read_text()
    page, web = page_pixels(browser, html)
    page.close()
    check_against_offscreen(scene, web, monkeypatch, "glsl")


@pytest.mark.parametrize(
    ("init", "expected"),
    [
        (
            "delete Navigator.prototype.gpu;",
            "This browser has no WebGPU (navigator.gpu is missing)",
        ),
        (
            "navigator.gpu.requestAdapter = async () => null;",
            "This browser has WebGPU, but it offered no adapter",
        ),
        (
            "delete Navigator.prototype.gpu;"
            "Object.defineProperty(window, 'isSecureContext', { value: false });",
            "This page came over plain HTTP from",
        ),
        (  # headed Chromium under X11 without ANGLE on Vulkan loses the canvas's device
            "Object.defineProperty(navigator, 'userAgent', { value: 'Mozilla/5.0 (X11; Linux "
            "x86_64) AppleWebKit/537.36 (KHTML, like Gecko) Chrome/156.0.0.0 Safari/537.36' });"
            "GPUCanvasContext.prototype.getCurrentTexture = () => { throw new Error("
            "'A valid external Instance reference no longer exists.'); };",
            "A valid external Instance reference no longer exists. (Chromium on Linux presents "
            "a WebGPU canvas through ANGLE on Vulkan: start it with --enable-unsafe-webgpu "
            "--use-angle=vulkan --enable-features=Vulkan,VulkanFromANGLE; headless without a "
            "GPU, with --enable-unsafe-webgpu --use-angle=swiftshader --enable-features=Vulkan "
            "--use-vulkan=swiftshader.)",
        ),
    ],
    ids=["no-navigator-gpu", "no-adapter", "insecure-origin", "linux-lost-canvas"],
)
def test_page_says_clearly_when_there_is_no_webgpu(browser, tmp_path, init, expected):
    scene = load_scene(ROOT / "scenes" / "TestScenePhong.xml")
    html = export_page(scene, tmp_path / "page", (32, 24))
    page = browser.new_page()
    try:
        page.add_init_script(init)
        page.goto(html.as_uri())
        with pytest.raises(chromium.BrowserError, match="Error: " + re.escape(expected)):
            page.evaluate("window.a4wgpu.ready")
        shown = page.evaluate("document.getElementById('message').textContent")
        assert shown.startswith(expected)
        assert page.evaluate("window.a4wgpu.ready.catch((e) => e.message)") == shown
        assert page.evaluate("document.getElementById('message').className") == "error"
        status = page.evaluate("document.getElementById('status').textContent")
        assert status == "stopped: the scene cannot be drawn (see above)"
    finally:
        page.close()


def test_camera_and_exposure_keys_are_the_viewers(browser, tmp_path, monkeypatch):
    """Real key events and the controller's input in the page give the frame uniforms the
    viewer's CameraController gives, and the moved camera draws as the offscreen renderer."""
    scene = load_scene(ROOT / "scenes" / "TestSceneCookTorrance.xml")
    html = export_page(scene, tmp_path / "page", (W, H))
    page, home = page_pixels(browser, html)
    try:
        assert page.evaluate("window.a4wgpu.frameUniforms()") == list(
            np.frombuffer(interface.pack_frame(interface.frame_values(scene, W, H)), np.float32)
        )
        viewer = CameraController(scene.camera)
        # "+" twice (Shift held 60 ms, then "=": exposure up, the camera where it was) and "-"
        # once, as real keyboard events, named by their physical key as the viewer names them.
        shift = {"key": "Shift", "code": "ShiftLeft", "windowsVirtualKeyCode": 16}
        plus = {"key": "+", "code": "Equal", "text": "+", "modifiers": 8}
        minus = {"key": "-", "code": "Minus", "text": "-"}
        presses = [([shift, plus], ["shift", "="]), ([shift, plus], ["shift", "="]),
                   ([minus], ["-"])]  # fmt: skip
        for events, names in presses:
            for event in events:
                browser.call("Input.dispatchKeyEvent", page.session, type="keyDown", **event)
                if event is shift:  # the page moves the camera down meanwhile
                    page.evaluate("new Promise((done) => setTimeout(done, 60))")
            for event in reversed(events):
                up = {k: v for k, v in event.items() if k != "text"}
                browser.call("Input.dispatchKeyEvent", page.session, type="keyUp", **up)
            for name in names:
                viewer.key_down(name)
            for name in reversed(names):
                viewer.key_up(name)
        assert page.evaluate("window.a4wgpu.controller.held.size") == 0
        # Shift started the page's animation loop; it ends at its next frame (nothing held),
        # before the scripted steps below, which must not meet a tick of real time.
        page.evaluate(
            "new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)))"
        )
        # Exposure up twice, down once, and the camera where it was.
        assert page.evaluate("window.a4wgpu.controller.world") == list(
            scene.camera.world.astype(np.float64).ravel()
        )
        # Held keys, a drag, the wheel and orbit mode, through the page's controller.
        steps = [
            ("key_down", "w"), ("update", 0.25), ("key_up", "w"),
            ("key_down", "arrowleft"), ("key_down", "q"), ("update", 0.1),
            ("key_up", "arrowleft"), ("key_up", "q"),
            ("pointer_down", 10.0, 10.0, 1), ("pointer_move", 30.0, 4.0), ("pointer_up", 1),
            ("wheel", -100.0), ("key_down", "o"), ("key_down", "arrowup"), ("update", 0.2),
        ]  # fmt: skip
        js = {"key_down": "keyDown", "key_up": "keyUp", "pointer_down": "pointerDown",
              "pointer_up": "pointerUp", "pointer_move": "pointerMove"}  # fmt: skip
        for name, *args in steps:
            getattr(viewer, name)(*args)
            js_args = ", ".join(repr(a) if isinstance(a, str) else str(a) for a in args)
            if name in ("pointer_down", "pointer_up"):
                js_args = ", ".join(str(a) for a in args[:-1])
            page.evaluate(f"window.a4wgpu.controller.{js.get(name, name)}({js_args})")
        camera = viewer.camera()
        assert camera.exposure == pytest.approx(2.0 * 2**0.25, rel=1e-15)
        moved = dataclasses.replace(scene, camera=camera)
        want = np.frombuffer(
            interface.pack_frame(
                interface.frame_values(moved, W, H, interface.render_origin(scene))
            ),
            np.float32,
        )
        got = np.array(page.evaluate("window.a4wgpu.frameUniforms()"), np.float32)
        # float64 in both, rounded once to float32: equal up to one float32 step.
        np.testing.assert_allclose(got, want, rtol=2.5e-7, atol=1e-7)
        page.evaluate("window.a4wgpu.draw()")
        web = read_pixels(page)
    finally:
        page.close()
    assert not np.array_equal(web, home)
    check_against_offscreen(moved, web, monkeypatch)


# -- Tint, the second WGSL gate -------------------------------------------------------------------

BRANCHY = """\
@group(0) @binding(0) var t: texture_2d<f32>;
@group(0) @binding(1) var s: sampler;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    if (uv.x > 0.5) {
        return textureSample(t, s, uv);
    }
    return vec4<f32>(0.0);
}
"""
UNIFORMITY_ERROR = "'textureSample' must only be called from uniform control flow"
BRANCHED_DPDX = "    if (v.uv.x > 0.5) { N = N * dpdx(v.uv.x); }"


def control_modules(tmp_path) -> dict[str, list[WgslModule]]:
    """Modules the gate must fail, each for its own reason."""
    branchy = tmp_path / "Branchy.wgsl"
    branchy.write_text(BRANCHY)
    warned = tmp_path / "Warned.wgsl"
    warned.write_text("diagnostic(warning, derivative_uniformity);\n" + BRANCHY)
    # A shader written for a4wgpu (chunks, providers) with a derivative in a branch on a varying.
    phong = (ROOT / "wgsl" / "Phong.wgsl").read_text()
    line = "    return phong_fragment(v, surface_normal(v));"
    assert line in phong
    mine = tmp_path / "MyPhong.wgsl"
    body = f"    var N = surface_normal(v);\n{BRANCHED_DPDX}\n    return phong_fragment(v, N);"
    mine.write_text(phong.replace(line, body))
    # Fine for the compiler, refused by pipeline validation: an input no vertex buffer feeds.
    extra = tmp_path / "Extra.wgsl"
    extra.write_text(phong.replace("fn vs_main(in: VertexInput)", "fn vs_main(in: VertexInput, "
                                   "@location(7) extra: vec4<f32>)"))  # fmt: skip
    files = {"branchy": branchy, "warned": warned, "mine": mine, "extra": extra}
    return {name: user_modules(path) for name, path in files.items()}


def test_tint_gate_every_package_module_and_the_controls(browser, tmp_path, gpu):
    modules = package_modules()
    names = [m.name for m in modules]
    for shader in ("Ambient", "Phong", "CookTorrance", "ReflectionMap", "Environment",
                   "NormalMapped", "DispMapped"):  # fmt: skip
        assert any(n.startswith(f"{shader}/wgsl [") for n in names), shader

    # Every combination, by reason: each slot a shader calls is a texture or a constant, each
    # lit module comes twice (the lighting chunk and the pre-guard one), TANGENTS doubles
    # NormalMapped, DISPLACED_NORMALS needs a normal texture.
    def combos(*slots):
        kinds = itertools.product(("constant", "texture"), repeat=len(slots))
        return {" ".join(f"{s}={k}" for s, k in zip(slots, ks, strict=True)) for ks in kinds}

    def variants(prefix, suffix=""):
        # the light count and NO_UV (no texture read) ride along; they split nothing here
        plain = [re.sub(r" \+NO_UV| lights=\d+", "", n) for n in names]
        found = [
            re.fullmatch(rf"{re.escape(prefix)} \[(.*)\]{re.escape(suffix)}", n) for n in plain
        ]
        return sorted(m.group(1) for m in found if m)

    for lighting in ("", " (pre-guard lighting)"):
        assert variants("Phong/wgsl", lighting) == sorted(combos("diffuse", "specular"))
        assert variants("NormalMapped/wgsl", " +TANGENTS" + lighting) == sorted(
            combos("diffuse", "specular", "normal"))  # fmt: skip
        displaced = [c for c in combos("diffuse", "specular", "normal") if "normal=texture" in c]
        assert variants("DispMapped/wgsl", " +DISPLACED_NORMALS" + lighting) == sorted(displaced)
    assert any(n.startswith("probes") for n in names)
    assert any(n.startswith("stability probes") for n in names)
    assert any(n.startswith("window blit") for n in names)
    controls = control_modules(tmp_path)
    batch = modules + [m for ms in controls.values() for m in ms]
    start = time.perf_counter()
    reports = compile_modules(batch, browser)
    seconds = time.perf_counter() - start
    print(f"Tint gate: {len(batch)} modules in {seconds:.2f} s")
    by_module = dict(zip([m.name for m in batch], reports))
    package = reports[: len(modules)]
    assert [str(m) for r in package for m in r.messages] == []
    assert all(r.ok for r in package)

    # The controls fail, each at the line a person wrote.
    (branchy,) = [by_module[m.name] for m in controls["branchy"]]
    assert [(m.kind, m.line, m.column, m.text) for m in branchy.problems] == [
        ("error", 7, 16, UNIFORMITY_ERROR)
    ]
    (warned,) = [by_module[m.name] for m in controls["warned"]]
    assert [(m.kind, m.line) for m in warned.problems] == [("warning", 8)]
    assert not warned.ok
    mine = [by_module[m.name] for m in controls["mine"]]
    assert len(mine) == 4  # diffuse × specular, texture or constant
    row = 1 + (tmp_path / "MyPhong.wgsl").read_text().splitlines().index(BRANCHED_DPDX)
    for report in mine:
        assert [(m.kind, m.file, m.line) for m in report.problems] == [
            ("error", str(tmp_path / "MyPhong.wgsl"), row)
        ]
        assert "'dpdx' must only be called from uniform control flow" in report.problems[0].text
    for report in (by_module[m.name] for m in controls["extra"]):
        assert [m.kind for m in report.problems] == ["validation"]
        assert "Vertex attribute slot 7" in report.problems[0].text

    # naga, the first gate, accepts the uniformity violations: Tint is what catches them.
    gpu.device.create_shader_module(code=BRANCHY)
    gpu.device.create_shader_module(code=controls["mine"][0].code)


def test_check_wgsl_command(browser, tmp_path, capsys, monkeypatch, commands_share_the_browser):
    bad = tmp_path / "Branchy.wgsl"
    bad.write_text(BRANCHY)
    good = tmp_path / "Fine.wgsl"
    good.write_text(BRANCHY.replace("textureSample(t, s, uv)", "textureSampleLevel(t, s, uv, 0.0)"))
    assert main(["check-wgsl", str(good)]) == 0
    out = capsys.readouterr().out
    assert (
        out == f"{good}: 1 module(s) compiled by {browser.version} (Tint): no errors, no warnings\n"
    )
    assert main(["check-wgsl", str(bad)]) == 1
    lines = capsys.readouterr().out.splitlines()
    assert lines[1] == f"{bad}:7:16: error: {UNIFORMITY_ERROR}"
    assert lines[2] == f"    {bad}:6:5: info: control flow depends on possibly non-uniform value"
    # A shader written for a4wgpu is named as given too (relative here), like a plain file.
    phong = (ROOT / "wgsl" / "Phong.wgsl").read_text()
    line = "    return phong_fragment(v, surface_normal(v));"
    body = f"    var N = surface_normal(v);\n{BRANCHED_DPDX}\n    return phong_fragment(v, N);"
    (tmp_path / "Toon.wgsl").write_text(phong.replace(line, body))
    row = 1 + (tmp_path / "Toon.wgsl").read_text().splitlines().index(BRANCHED_DPDX)
    monkeypatch.chdir(tmp_path)
    assert main(["check-wgsl", "Toon.wgsl"]) == 1
    lines = capsys.readouterr().out.splitlines()
    assert lines[1].startswith(f"Toon.wgsl:{row}:{1 + BRANCHED_DPDX.index('dpdx')}: error: ")

    monkeypatch.undo()  # the real Browser again, which must find no binary
    monkeypatch.setenv(chromium.CHROMIUM_ENV, str(tmp_path / "no-such-chromium"))
    assert main(["check-wgsl", str(good)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(
        f"a4wgpu: error: {chromium.CHROMIUM_ENV}={tmp_path / 'no-such-chromium'} is not an "
        "executable; install Chromium (Debian/Ubuntu: 'sudo apt-get install -y chromium'"
    )
    monkeypatch.setenv(chromium.CHROMIUM_ENV, "false")  # starts, and exits at once
    assert main(["check-wgsl", str(good)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("a4wgpu: error: Chromium (") and "exited while" in err, err
    assert main(["check-wgsl", str(tmp_path / "shader.glsl")]) == 2
    assert "check-wgsl takes a .wgsl file" in capsys.readouterr().err


def test_mouse_drag_and_wheel_in_the_page(browser, tmp_path):
    """Real mouse events on the canvas turn and move the camera as the viewer's do."""
    scene = load_scene(ROOT / "scenes" / "TestScenePhong.xml")
    html = export_page(scene, tmp_path / "page", (W, H))
    page, _ = page_pixels(browser, html)
    try:
        mouse = [
            ("mousePressed", 60, 50, "left"), ("mouseMoved", 80, 44, "left"),
            ("mouseReleased", 80, 44, "left"), ("mouseMoved", 90, 60, "none"),
        ]  # fmt: skip
        for kind, x, y, button in mouse:
            buttons = 1 if button == "left" and kind != "mouseReleased" else 0
            browser.call("Input.dispatchMouseEvent", page.session, type=kind, x=x, y=y,
                         button=button, buttons=buttons, clickCount=1)  # fmt: skip
        browser.call("Input.dispatchMouseEvent", page.session, type="mouseWheel", x=90, y=60,
                     deltaX=0, deltaY=-100)  # fmt: skip
        page.evaluate("new Promise((done) => requestAnimationFrame(() => done()))")
        viewer = CameraController(scene.camera)
        viewer.pointer_down(60, 50, 1)
        viewer.pointer_move(80, 44)
        viewer.pointer_up(1)
        viewer.pointer_move(90, 60)  # no button: no turn
        viewer.wheel(-100.0)
        moved = dataclasses.replace(scene, camera=viewer.camera())
        want = np.frombuffer(
            interface.pack_frame(
                interface.frame_values(moved, W, H, interface.render_origin(scene))
            ),
            np.float32,
        )
        got = np.array(page.evaluate("window.a4wgpu.frameUniforms()"), np.float32)
        np.testing.assert_allclose(got, want, rtol=2.5e-7, atol=1e-7)
        assert not np.allclose(got[:16], np.frombuffer(interface.pack_frame(
            interface.frame_values(scene, W, H)), np.float32)[:16])  # fmt: skip
        # H hides the key list, and shows it again.
        for _ in range(2):
            for kind in ("keyDown", "keyUp"):
                browser.call("Input.dispatchKeyEvent", page.session, type=kind, key="h", text="h")
            hidden = page.evaluate("document.getElementById('keys').hidden")
            assert hidden is (_ == 0)
    finally:
        page.close()


def test_grade_writes_each_submissions_page(browser, tmp_path, capsys, monkeypatch):
    """grade --pages: a submission's page draws its own shader (the slip), as the glsl
    backend renders it."""
    _student_pair(tmp_path / "class" / "bob", slip=True)
    path = ROOT / "scenes" / "TestSceneCookTorrance.xml"
    argv = ["grade", str(tmp_path / "class"), "-o", str(tmp_path / "report"), "--scenes",
            str(path), "--size", "40x30", "--workers", "1", "-q", "--pages"]  # fmt: skip
    assert main(argv) == 0
    assert f"pages: 1 written under {tmp_path / 'report' / 'pages'}" in capsys.readouterr().out
    (page,) = (tmp_path / "report" / "pages").glob("bob-*/TestSceneCookTorrance.html")
    web = read_page_pixels(page, browser)
    scene = load_scene(path, shader_dir=tmp_path / "class" / "bob")
    check_against_offscreen(scene, web, monkeypatch, "glsl", load_scene(path))
    correct = render(load_scene(path), (40, 30), backend="glsl").astype(int)
    assert (web[..., :3].astype(int) - correct[..., :3]).max() >= 20  # the slip shows


def test_glsl_page_without_naga_wasm_says_how_to_get_it(tmp_path, capsys, monkeypatch):
    from a4wgpu.web import naga_wasm

    monkeypatch.setattr(naga_wasm, "find_naga_wasm", lambda: None)
    monkeypatch.setattr(naga_wasm, "_MADE", {})
    monkeypatch.setenv(chromium.CHROMIUM_ENV, str(tmp_path / "no-such-chromium"))
    scene = ROOT / "scenes" / "TestScenePhong.xml"
    argv = ["export", str(scene), "--backend", "glsl", "-o", str(tmp_path / "web")]
    assert main(argv) == 2
    assert capsys.readouterr().err == (
        "a4wgpu: error: a GLSL material needs naga-wasm to become WGSL for the page; install "
        "Node.js and run 'npm install naga-wasm@30.1.0' in the working directory (or point "
        "A4WGPU_NAGA_WASM at its folder)\n"
    )
    assert not (tmp_path / "web").exists()


def test_page_names_a_missing_image_script(browser, tmp_path):
    """A folder copied without its images/ says which file is missing and what to keep."""
    scene = load_scene(ROOT / "scenes" / "TestSceneReflection.xml")
    html = export_page(scene, tmp_path / "page", (32, 24))
    (tmp_path / "page" / "images" / "3-EnvMap-3.js").unlink()
    page = browser.new_page()
    page.goto(html.as_uri())
    with pytest.raises(chromium.BrowserError) as info:
        page.evaluate("window.a4wgpu.ready")
    shown = page.evaluate("document.getElementById('message').textContent")
    page.close()
    expected = (
        "images/3-EnvMap-3.js did not load: keep the images folder next to index.html, "
        "a4wgpu.js and scene.js"
    )
    assert shown == expected and expected in str(info.value)


def test_export_into_the_same_folder_keeps_only_its_images(tmp_path):
    """A second export into a folder removes the first one's image scripts (a copy of the
    folder would carry them, unread) and keeps the ones its scene.js names."""
    folder = tmp_path / "page"
    export_page(load_scene(ROOT / "scenes" / "TestSceneReflection.xml"), folder, (16, 12))
    assert len(image_scripts(folder)) == 6
    (folder / "images" / "notes.txt").write_text("mine")
    export_page(load_scene(ROOT / "scenes" / "TestScenePhong.xml"), folder, (16, 12))
    named = json.loads(
        re.search(r"window\.A4WGPU_IMAGE_FILES = (.*);", (folder / "scene.js").read_text())[1]
    )
    assert named and sorted(f"images/{n}" for n in image_scripts(folder)) == sorted(named)
    assert (folder / "images" / "notes.txt").read_text() == "mine"


def png_rgb16(rgb: np.ndarray) -> bytes:
    """A 16-bit RGB PNG file of ``rgb`` (uint16 (H, W, 3)); Pillow writes none."""

    def chunk(kind: bytes, body: bytes) -> bytes:
        crc = zlib.crc32(kind + body).to_bytes(4, "big")
        return len(body).to_bytes(4, "big") + kind + body + crc

    h, w, _ = rgb.shape
    rows = b"".join(b"\0" + row.astype(">u2").tobytes() for row in rgb)
    header = w.to_bytes(4, "big") + h.to_bytes(4, "big") + bytes([16, 2, 0, 0, 0])
    return (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", header)
        + chunk(b"IDAT", zlib.compress(rows))
        + chunk(b"IEND", b"")
    )


def test_a_texture_file_travels_as_itself_only_where_a_browser_decodes_it_alike(tmp_path):
    """8-bit PNG and plain JPEG files go into the page as their own bytes; a 16-bit PNG, a
    CMYK JPEG and an EXIF-turned JPEG (a browser would scale, convert or turn them otherwise
    than ``read_rgba``) go as a PNG of the pixels the renderer decoded."""
    from a4wgpu.resources.images import read_rgba
    from a4wgpu.web.bundle import _images

    deep = np.arange(6 * 8 * 3, dtype=np.uint16).reshape(6, 8, 3) * 450
    rgb = Image.fromarray((deep // 257).astype(np.uint8))
    turned = Image.Exif()
    turned[0x0112] = 6  # rotate 90° on display
    files = {"rgb.png": True, "rgb.jpg": True, "deep.png": False, "grey16.png": False,
             "cmyk.jpg": False, "turned.jpg": False}  # fmt: skip
    rgb.save(tmp_path / "rgb.png")
    rgb.save(tmp_path / "rgb.jpg")
    (tmp_path / "deep.png").write_bytes(png_rgb16(deep))  # Pillow opens it as 8-bit "RGB"
    Image.fromarray(deep[..., 0]).save(tmp_path / "grey16.png")  # mode I;16
    rgb.convert("CMYK").save(tmp_path / "cmyk.jpg")
    rgb.save(tmp_path / "turned.jpg", exif=turned)
    paths = [tmp_path / name for name in files]
    layers = np.stack([read_rgba(p) for p in paths])
    shipped = _images(paths, layers)
    for path, own, layer, (data, mime, _, name) in zip(paths, files.values(), layers, shipped):
        assert name == path.name
        assert (data == path.read_bytes()) == own, path.name
        if not own:
            assert mime == "image/png"
            decoded = np.asarray(Image.open(io.BytesIO(data)).convert("RGBA"))
            assert np.array_equal(decoded, layer), path.name


BEHIND = """<scene>
  <material><name>White</name><data><type>Ambient</type>
    <diffuse><color>255 255 255 255</color></diffuse></data></material>
  <object><name>Ahead</name><data><mesh>Sphere</mesh><material>White</material></data></object>
  <object><name>Behind</name><data><mesh>Sphere</mesh><material>White</material>
    <translation>0.5 0 12</translation></data></object>
  <object><name>Camera</name><data type="SceneCamera"><translation>0 0 6</translation>
    <perspective>0.01 0.01</perspective><zPlanes>0.02 100</zPlanes></data></object>
</scene>"""


def test_page_leaves_out_objects_outside_the_view(browser, tmp_path):
    """A sphere behind the camera is not drawn (the rule of resources/culling.py, from the
    bundle's bounding spheres), and the frame is the same as with every object drawn; turned
    round, the camera sees and draws it, and leaves out the one now behind it."""
    from a4wgpu.resources.culling import visible
    from a4wgpu.resources.loader import ResourceCache

    (tmp_path / "behind.xml").write_text(BEHIND)
    scene = load_scene(tmp_path / "behind.xml")
    html = export_page(scene, tmp_path / "page", (64, 48))
    page, home = page_pixels(browser, html)
    try:
        viewer = CameraController(scene.camera)
        for turn in (None, [0.0, 180.0, 0.0]):
            if turn is not None:
                viewer.rotate(np.array(turn))
                page.evaluate(f"window.a4wgpu.controller.rotate({turn})")
                page.evaluate("window.a4wgpu.draw()")
            moved = dataclasses.replace(scene, camera=viewer.camera())
            shown = visible(moved, 64, 48, ResourceCache())
            expected = [o.name for o, v in zip(scene.drawables(), shown) if v]
            assert expected == (["Ahead"] if turn is None else ["Behind"])
            assert page.evaluate("window.a4wgpu.drawnObjects") == expected
            culled = read_pixels(page)
            assert (culled[24, 32, :3] == 255).all()  # the sphere in view, at the centre
            page.evaluate("window.a4wgpu.culling = false; window.a4wgpu.draw()")
            assert page.evaluate("window.a4wgpu.drawnObjects") == ["Ahead", "Behind"]
            assert np.array_equal(read_pixels(page), culled)
            page.evaluate("window.a4wgpu.culling = true")
        assert np.array_equal(home, render(scene, (64, 48)))
    finally:
        page.close()


SLIPPED_WGSL = "    let a4_not_an_int: i32 = 1.5;"


def test_tint_error_in_a_glsl_page_names_the_glsl_file_and_function(
    browser, tmp_path, capsys, monkeypatch
):
    """Tint refusing naga's WGSL of a student's GLSL (a statement slipped into the WGSL of
    the fragment shader's main, as a naga translation Tint refuses would be): export says
    that the line is one of naga's WGSL of that GLSL file, shows it, and points at the GLSL
    function that holds it; exit 2, nothing written."""
    from a4wgpu.web import bundle

    real = bundle.glsl_to_wgsl

    def slipped(stages, naga=None):
        out = real(stages, naga)
        return [
            code.replace("fn main_1() {\n", "fn main_1() {\n" + SLIPPED_WGSL + "\n", 1)
            if stage == "fragment" and isinstance(code, str)
            else code
            for code, (_, stage) in zip(out, stages)
        ]

    monkeypatch.setattr(bundle, "glsl_to_wgsl", slipped)
    monkeypatch.setattr(chromium, "Browser", lambda: browser)
    monkeypatch.setattr(browser, "close", lambda: None)
    shaders = _student_pair(tmp_path / "student", slip=False)
    frag = shaders / "CookTorrance.frag"
    main_line = 1 + frag.read_text().splitlines().index("void main() {")
    scene = ROOT / "scenes" / "TestSceneCookTorrance.xml"
    argv = ["export", str(scene), "--shader-dir", str(shaders), "-o", str(tmp_path / "web")]
    assert main([*argv, "--size", "32x24"]) == 2
    err = capsys.readouterr().err
    found = re.match(
        rf"a4wgpu: error: {re.escape(str(frag))}:{main_line}: error: (.+?) — Tint's error at "
        rf"line (\d+):(\d+) of naga's WGSL translation of {re.escape(str(frag))}, not at a line "
        rf"of the GLSL; that WGSL line is `{re.escape(SLIPPED_WGSL.strip())}`, in function main "
        rf"\(line {main_line} of {re.escape(str(frag))} is where it starts\); change what naga "
        r"translated so in main; a browser would refuse this page's module CookTorrance.frag "
        r"as naga's WGSL \(CookTorrance/glsl \(CookTorrance.vert\) .*\); nothing was written\n$",
        err,
    )
    assert found, err
    assert "i32" in found[1] and int(found[3]) >= 5
    assert not (tmp_path / "web").exists()


def test_tint_error_message_outside_the_students_functions():
    """The same message for a WGSL line in a function a4wgpu generates (a provider) and for
    one between functions: no GLSL line is claimed."""
    from a4wgpu.web.bundle import NagaSource
    from a4wgpu.web.export import naga_tint_error
    from a4wgpu.web.tint import Message

    code = (
        "struct S {\n    x: f32,\n}\n\nfn getDiffuseColor(uv: vec2<f32>) -> vec4<f32> {\n"
        "    return vec4(bad);\n}\n\nconst k = bad2;\n\nfn main_1() {\n    return;\n}\n"
    )
    source = NagaSource("s/Phong.frag", (("main", 12), ("a4_wd_main", 12)))
    module = WgslModule("Phong.frag as naga's WGSL (Phong/glsl)", code)
    provider = naga_tint_error(source, module, Message("error", "m", 6, 17, "unresolved 'bad'"))
    assert str(provider) == (
        "s/Phong.frag: error: unresolved 'bad' — Tint's error at line 6:17 of naga's WGSL "
        "translation of s/Phong.frag, not at a line of the GLSL; that WGSL line is "
        "`return vec4(bad);`, in getDiffuseColor, which a4wgpu adds around your shader (a bug "
        "to report); a browser would refuse this page's module Phong.frag as naga's WGSL "
        "(Phong/glsl); nothing was written"
    )
    between = naga_tint_error(source, module, Message("error", "m", 9, 11, "no 'bad2'"), " (+1)")
    assert str(between).startswith(
        "s/Phong.frag: error: no 'bad2' (+1) — Tint's error at line 9:11 of naga's WGSL "
        "translation of s/Phong.frag, not at a line of the GLSL; that WGSL line is "
        "`const k = bad2;`; a browser would refuse"
    )
    inside = naga_tint_error(source, module, Message("error", "m", 12, 5, "x"))
    assert inside.line == 12 and "in function main (line 12 of s/Phong.frag" in str(inside)


def test_the_page_builds_its_pipelines_from_the_frame_description(browser, tmp_path, monkeypatch):
    """The page states no draw state of its own: with the frame description's cull mode turned
    to ``none`` (one change, in ``frame.draw_state``), the page, the GPU renderer and the numpy
    reference all draw the plane that faces away, and every pipeline the page built has exactly
    the shipped state — ``frame.pipeline_state`` of the description, in WebGPU's names."""
    from a4wgpu.backends import frame
    from a4wgpu.web.bundle import build_bundle, camel_case

    (tmp_path / "back.xml").write_text(BACK_FACES)
    scene = load_scene(tmp_path / "back.xml")
    culled_both = render(scene, (64, 48))
    state = frame.draw_state
    monkeypatch.setattr(
        frame, "draw_state", lambda *a: dataclasses.replace(state(*a), cull_mode="none")
    )
    html = export_page(scene, tmp_path / "page", (64, 48))
    page, web = page_pixels(browser, html)
    built = page.evaluate("window.a4wgpu.pipelineStates")
    page.close()
    described = frame.describe_frame(scene, 64, 48, cull=False)
    want = [camel_case(frame.pipeline_state(d.state, d.layout)) for d in described.draws]
    assert built and all(b in want for b in built), (built, want)
    assert build_bundle(scene, 64, 48).description["pipelines"][0]["state"] == built[0]
    for img in (web, render(scene, (64, 48)), render(scene, (64, 48), backend="numpy")):
        white = (img[..., :3] == 255).all(-1)
        assert white[:, :32].sum() > 50 and white[:, 32:].sum() > 50  # both planes now
    assert not (culled_both[:, 32:, :3] == 255).all(-1).any()  # before: the facing one only


def test_the_canvas_shows_what_read_pixels_reads(browser, tmp_path):
    """What the compositor shows of the canvas (a DevTools screenshot of its rectangle, one
    device pixel per CSS pixel) is, pixel for pixel, the frame readPixels() reads: the first
    frame and one drawn after the camera turned."""
    scene = load_scene(ROOT / "scenes" / "TestScenePhong.xml")
    html = export_page(scene, tmp_path / "page", (64, 48))
    page, first = page_pixels(browser, html)
    try:
        assert page.evaluate("window.devicePixelRatio") == 1
        shown = [page.screenshot("#view")]
        page.evaluate("window.a4wgpu.controller.rotate([0, 20, 0]); window.a4wgpu.draw()")
        turned = read_pixels(page)
        shown.append(page.screenshot("#view"))
    finally:
        page.close()
    assert not np.array_equal(first, turned)
    for png, frame in zip(shown, (first, turned)):
        canvas = np.asarray(Image.open(io.BytesIO(png)).convert("RGBA"))
        assert canvas.shape == frame.shape and np.array_equal(canvas, frame)
