"""<renderOrigin>: positions reach the shaders relative to the eye (default: float32 keeps the
detail of a scene far from the world origin) or in world coordinates (as the course's
framework passes them, what the grading scenes use); every renderer agrees on it."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from a4wgpu.api import render
from a4wgpu.errors import A4Error
from a4wgpu.scene.parser import load_scene
from a4wgpu.shaders import interface

ROOT = Path(__file__).resolve().parents[1]
SKY = ROOT / "scenes" / "grading" / "GradeSkyAbove.xml"


def _with_origin(tmp_path: Path, source: Path, origin: str | None) -> Path:
    text = source.read_text().replace("  <renderOrigin>world</renderOrigin>\n", "")
    if origin is not None:
        text = text.replace("<scene>\n", f"<scene>\n  <renderOrigin>{origin}</renderOrigin>\n", 1)
    path = tmp_path / f"{source.stem}-{origin}.xml"
    path.write_text(text)
    return path


def test_the_origin_the_frame_values_are_relative_to(tmp_path):
    eye = load_scene(_with_origin(tmp_path, SKY, None))
    world = load_scene(_with_origin(tmp_path, SKY, "world"))
    assert eye.render_origin == "eye" and world.render_origin == "world"
    np.testing.assert_array_equal(interface.render_origin(eye), eye.camera.position)
    np.testing.assert_array_equal(interface.render_origin(world), np.zeros(3))
    values = interface.frame_values(world, 40, 30)
    np.testing.assert_array_equal(values.camera_position, world.camera.position)  # worldCam
    assert not interface.frame_values(eye, 40, 30).camera_position.any()


def test_both_origins_draw_the_same_picture_in_every_backend(gpu, tmp_path):
    """Near the world origin the choice changes only rounding: wgsl, glsl and numpy agree."""
    eye = load_scene(_with_origin(tmp_path, SKY, "eye"))
    world = load_scene(_with_origin(tmp_path, SKY, "world"))
    for backend in ("wgsl", "glsl", "numpy"):
        a = render(eye, (40, 30), backend=backend).astype(int)
        b = render(world, (40, 30), backend=backend).astype(int)
        assert np.abs(a - b).max() <= 1, backend


def test_world_coordinates_show_a_shader_that_treats_positions_as_world_points(gpu, tmp_path):
    """The slip textureCube(env, worldPos): invisible eye-relative (worldPos − worldCam is
    worldPos there), visible in world coordinates."""
    shaders = tmp_path / "shaders"
    shaders.mkdir()
    (shaders / "Environment.vert").write_text((ROOT / "glsl_ref/Environment.vert").read_text())
    frag = (ROOT / "glsl_ref/Environment.frag").read_text()
    slip = frag.replace("safe_normalize(worldPos - worldCam)", "worldPos")
    assert slip != frag
    (shaders / "Environment.frag").write_text(slip)
    for origin, visible in (("eye", False), ("world", True)):
        path = _with_origin(tmp_path, SKY, origin)
        ref = render(load_scene(path), (40, 30), backend="wgsl").astype(int)
        got = render(load_scene(path, shader_dir=shaders), (40, 30), backend="glsl").astype(int)
        assert (np.abs(ref - got)[..., :3].max() > 16) == visible, origin


def _message(tmp_path: Path, body: str, camera: str) -> str:
    path = tmp_path / "s.xml"
    path.write_text(f"<scene>\n{body}\n<object><name>C</name><data type=\"SceneCamera\">"
                    f"{camera}</data></object>\n</scene>\n")  # fmt: skip
    with pytest.raises(A4Error) as info:
        load_scene(path)
    return str(info.value).replace(str(path), "FILE")


def test_a_bad_render_origin_is_refused_at_its_line(tmp_path):
    assert _message(tmp_path, "<renderOrigin>camera</renderOrigin>", "") == (
        "FILE:2: <renderOrigin> must be eye (positions relative to the camera's eye, the "
        "default) or world (world coordinates, as the course's framework passes them), got "
        "'camera'"
    )
    far = "<translation>0 0 30</translation><zPlanes>0.02 100</zPlanes>"
    assert _message(tmp_path, "<renderOrigin>world</renderOrigin>", far) == (
        "FILE:2: <renderOrigin>world: the camera is 30 from the world origin, 1500 times its "
        "near distance (0.02); in world coordinates the supported ratio is at most 1000, beyond "
        "which float32 cannot place positions near the eye to a ten-thousandth of near; use "
        "<renderOrigin>eye (the default) or move the scene nearer the origin"
    )
    path = tmp_path / "ok.xml"
    path.write_text(f"<scene>\n<object><name>C</name><data type=\"SceneCamera\">{far}</data>"
                    "</object>\n</scene>\n")  # fmt: skip
    assert load_scene(path).render_origin == "eye"  # the same camera, eye-relative: fine


def test_the_page_and_the_viewer_get_the_scene_s_origin(tmp_path):
    """The exported page packs objects relative to the frame's origin and keeps it as its
    camera moves (a4wgpu.js), as the viewer keeps its PreparedFrame's: both come from
    frame_values, so both follow <renderOrigin>."""
    from a4wgpu.web.bundle import build_bundle

    for origin, expected in (("eye", [0.5, 3.5, 6.0]), ("world", [0.0, 0.0, 0.0])):
        scene = load_scene(_with_origin(tmp_path, SKY, origin))
        frame = build_bundle(scene, 16, 12).description["frame"]
        assert frame["origin"] == expected, origin
