"""``a4wgpu view``: the camera controller (pure), and the window under a private Xvfb.

The window tests start their own Xvfb on a free display (``-displayfd`` lets the server pick
one), drive the viewer with ``Viewer.step(dt)`` so time is deterministic, hand it input events with
``Viewer.handle_event`` (the running loop's tests submit them to the canvas, as glfw does) and
read back the presented surface texture.
"""

from __future__ import annotations

import dataclasses
import gc
import io
import math
import os
import select
import shutil
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from a4wgpu.api import render
from a4wgpu.errors import A4Error
from a4wgpu.scene.parser import load_scene
from a4wgpu.viewer.camera_control import (
    DRAG_DEGREES_PER_PIXEL,
    EXPOSURE_STEP,
    MOVE_SPEED,
    TURN_SPEED,
    ZOOM_STEP,
    CameraController,
)

ROOT = Path(__file__).resolve().parents[1]
PHONG = ROOT / "scenes" / "TestScenePhong.xml"
SIZE = (160, 120)


def forward(world: np.ndarray) -> np.ndarray:
    """The camera's viewing direction (its −Z axis) in world space."""
    return -world[:3, 2] / np.linalg.norm(world[:3, 2])


def camera_at(z: float = 10.0):
    from a4wgpu.scene.model import Camera

    world = np.eye(4)
    world[2, 3] = z
    return Camera(name="Camera", world=world)


# -- the controller alone: exact rates, no window


def test_w_for_one_second_moves_five_units_along_minus_z():
    c = CameraController(camera_at())
    c.key_down("w")
    c.update(0.25)
    c.update(0.75)
    np.testing.assert_allclose(c.position, [0, 0, 10 - MOVE_SPEED], atol=1e-12)
    assert MOVE_SPEED == 5.0
    c.key_up("w")
    c.update(1.0)
    np.testing.assert_allclose(c.position, [0, 0, 5], atol=1e-12)


@pytest.mark.parametrize(
    ("key", "delta"),
    [
        ("s", (0, 0, 5)),
        ("a", (-5, 0, 0)),
        ("d", (5, 0, 0)),
        (" ", (0, 5, 0)),
        ("Shift", (0, -5, 0)),
        ("W", (0, 0, -5)),  # with Shift held rendercanvas sends upper case
    ],
)
def test_translation_keys(key, delta):
    c = CameraController(camera_at())
    c.key_down(key)
    c.update(1.0)
    np.testing.assert_allclose(c.position - [0, 0, 10], delta, atol=1e-12)


def test_moves_are_in_the_cameras_frame_and_world_units():
    c = CameraController(camera_at())
    c.key_down("ArrowLeft")
    c.update(90 / TURN_SPEED)  # now facing −X
    c.key_up("ArrowLeft")
    c.world[:3, :3] *= 3.0  # a scaled camera still moves 5 world units a second
    c.key_down("w")
    c.update(1.0)
    np.testing.assert_allclose(c.position, [-5, 0, 10], atol=1e-9)


@pytest.mark.parametrize(
    ("key", "expected_forward"),
    [
        ("ArrowLeft", (-1, 0, 0)),
        ("ArrowRight", (1, 0, 0)),
        ("ArrowUp", (0, 1, 0)),
        ("ArrowDown", (0, -1, 0)),
    ],
)
def test_arrows_turn_100_degrees_per_second(key, expected_forward):
    c = CameraController(camera_at())
    c.key_down(key)
    c.update(0.5)
    c.update(0.4)  # 0.9 s at 100°/s = 90°
    np.testing.assert_allclose(forward(c.world), expected_forward, atol=1e-12)
    np.testing.assert_allclose(c.position, [0, 0, 10], atol=1e-12)  # fly: about the eye


def test_q_and_e_roll():
    c = CameraController(camera_at())
    c.key_down("q")
    c.update(0.3)  # 30°: the up vector tilts to the left
    up = c.world[:3, 1]
    np.testing.assert_allclose(up, [-math.sin(math.radians(30)), math.cos(math.radians(30)), 0])
    np.testing.assert_allclose(forward(c.world), [0, 0, -1], atol=1e-12)
    c.key_up("q")
    c.key_down("e")
    c.update(0.3)
    np.testing.assert_allclose(c.world, camera_at().world, atol=1e-12)


def test_orbit_pivots_about_the_origin_and_fly_about_the_eye():
    c = CameraController(camera_at())
    assert c.key_down("o") == "orbit"
    c.key_down("ArrowLeft")
    c.update(0.9)
    np.testing.assert_allclose(c.position, [10, 0, 0], atol=1e-12)
    np.testing.assert_allclose(forward(c.world), [-1, 0, 0], atol=1e-12)  # still at the origin
    c.key_up("ArrowLeft")
    assert c.key_down("f") == "fly"
    c.key_down("ArrowLeft")
    c.update(0.9)
    np.testing.assert_allclose(c.position, [10, 0, 0], atol=1e-12)
    np.testing.assert_allclose(forward(c.world), [0, 0, 1], atol=1e-12)


def test_drag_wheel_exposure_and_reset_never_touch_the_scene_camera():
    home = camera_at()
    before = home.world.copy()
    c = CameraController(home)
    c.pointer_down(10, 10, 1)
    c.pointer_move(10 + 40, 10)  # right drag: look right by 40 × sensitivity
    c.pointer_up(1)
    c.pointer_move(500, 500)  # no button: nothing
    angle = math.radians(40 * DRAG_DEGREES_PER_PIXEL)
    np.testing.assert_allclose(forward(c.world), [math.sin(angle), 0, -math.cos(angle)])
    c.reset()
    c.wheel(-200)  # two notches up: zoom in
    np.testing.assert_allclose(c.position, [0, 0, 10 - 2 * ZOOM_STEP])
    assert c.key_down("+") == "exposure" and c.key_down("=") == "exposure"
    assert c.exposure == pytest.approx(home.exposure * EXPOSURE_STEP**2)
    c.key_down("-")
    assert c.exposure == pytest.approx(home.exposure * EXPOSURE_STEP)
    cam = c.camera()
    assert cam is not home and cam.exposure == c.exposure and cam.near == home.near
    assert c.key_down("r") == "reset"
    np.testing.assert_array_equal(c.world, before)
    assert c.exposure == home.exposure
    np.testing.assert_array_equal(home.world, before)


def test_keypad_plus_and_minus_change_exposure():
    c = CameraController(camera_at())
    assert c.key_down(chr(334)) == "exposure"  # what rendercanvas's glfw makes of KP_ADD
    assert c.exposure == pytest.approx(2.0 * EXPOSURE_STEP)
    assert c.key_down(chr(333)) == "exposure"
    assert c.exposure == pytest.approx(2.0)
    assert not c.moving and c.key_down("w") is None and c.moving


def test_shift_with_plus_raises_exposure_and_does_not_move():
    """Shift+= ("+" on a US keyboard): the motion Shift began is undone and Shift moves no
    further while it stays down; Shift alone, or with W, still moves."""
    c = CameraController(camera_at())
    home = c.world.copy()
    c.key_down("shift")
    c.update(0.2)
    assert c.position[1] == pytest.approx(home[1, 3] - 1.0)  # down at 5 units/s
    assert c.key_down("=") == "exposure"
    np.testing.assert_array_equal(c.world, home)
    c.update(0.2)
    np.testing.assert_array_equal(c.world, home)
    c.key_up("=")
    c.key_up("shift")
    assert c.exposure == pytest.approx(2.0 * EXPOSURE_STEP)
    # Shift held with W moving too: "+" stops Shift, keeps what W did.
    c.key_down("w")
    c.key_down("shift")
    c.update(0.1)
    moved = c.world.copy()
    c.key_down("=")
    np.testing.assert_array_equal(c.world, moved)
    assert c.held == {"w", "="}


# -- no display


def test_no_display_is_a_clear_error(monkeypatch, capsys):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    from a4wgpu.cli import main
    from a4wgpu.viewer.window import Viewer

    with pytest.raises(A4Error, match="a4wgpu render SCENE"):
        Viewer(PHONG)
    assert main(["view", str(PHONG)]) == 2
    assert "no display" in capsys.readouterr().err


# -- the window, under Xvfb


@pytest.fixture(scope="session")
def xvfb():
    """A private Xvfb server for the session; yields its DISPLAY (e.g. ':5')."""
    exe = shutil.which("Xvfb")
    if exe is None:
        pytest.fail("Xvfb is not installed: apt-get install xvfb (make test installs it)")
    import glfw

    read_fd, write_fd = os.pipe()
    proc = subprocess.Popen(
        [exe, "-displayfd", str(write_fd), "-screen", "0", "800x600x24", "-nolisten", "tcp"],
        pass_fds=(write_fd,),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    os.close(write_fd)
    try:
        # Xvfb writes the display number it chose once it accepts connections.
        ready, _, _ = select.select([read_fd], [], [], 20)
        number = os.read(read_fd, 64).decode().strip() if ready else ""
        if not number:
            pytest.fail("Xvfb did not start within 20 s")
        yield f":{number}"
    finally:
        os.close(read_fd)
        # glfw must let go of the display before the server goes, or Xlib exits the process.
        gc.collect()
        # Unconditionally: a Viewer that failed after glfw.init() leaves glfw connected too.
        glfw = __import__("glfw")
        glfw.terminate()
        glfw._rc_alive = False
        proc.terminate()
        try:
            proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


@pytest.fixture
def display(xvfb, monkeypatch):
    monkeypatch.setenv("DISPLAY", xvfb)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    return xvfb


@pytest.fixture
def open_viewer(display, gpu, tmp_path):
    """Opens viewers (160×120, reload checked every frame) and closes them after the test."""
    from a4wgpu.viewer.window import Viewer

    viewers = []

    def make(scene=PHONG, **kwargs):
        kwargs.setdefault("size", SIZE)
        kwargs.setdefault("watch_interval", 0.0)
        kwargs.setdefault("screenshot_dir", tmp_path / "shots")
        viewer = Viewer(scene, gpu=gpu, out=io.StringIO(), err=io.StringIO(), **kwargs)
        viewers.append(viewer)
        return viewer

    yield make
    for viewer in viewers:
        viewer.close()


def key_event(name, down=True):
    return {"event_type": "key_down" if down else "key_up", "key": name, "modifiers": ()}


def key(viewer, name, down=True):
    """A key, handled now (as rendercanvas's loop hands a glfw key to the viewer)."""
    viewer.handle_event(key_event(name, down))


def queue_key(viewer, name, down=True):
    """A key submitted to the canvas, as glfw's callback does: the running loop delivers it."""
    viewer.canvas.submit_event(key_event(name, down))


def pointer(viewer, kind, x, y, button=0, buttons=()):
    viewer.handle_event(
        {
            "event_type": kind,
            "x": x,
            "y": y,
            "button": button,
            "buttons": buttons,
            "modifiers": (),
            "ntouches": 0,
            "touches": {},
        }
    )


def offscreen(viewer):
    """The offscreen render (``a4wgpu render``'s path) of the viewer's scene and camera."""
    scene = dataclasses.replace(viewer.scene, camera=viewer.controller.camera())
    return render(scene, SIZE, backend=viewer.backend, lod=viewer.lod)


def assert_close(a, b, tolerance=1):
    diff = np.abs(a.astype(int) - b.astype(int))
    assert diff.max() <= tolerance, f"max diff {diff.max()}, {np.mean(diff > 0):.2%} differ"


def test_presented_frame_matches_the_offscreen_render(open_viewer):
    viewer = open_viewer()
    assert viewer.surface_format in ("rgba8unorm", "bgra8unorm")  # linear, never -srgb
    shown = viewer.step(0.0, capture=True)
    assert shown.shape == (SIZE[1], SIZE[0], 4)
    assert_close(shown, render(load_scene(PHONG), SIZE, lod="auto"))
    assert shown[..., :3].std() > 5  # not a blank frame
    # A moved camera and another exposure still match the offscreen render of that camera.
    key(viewer, "ArrowLeft")
    key(viewer, "+")
    viewer.step(0.1)
    key(viewer, "ArrowLeft", down=False)
    moved = viewer.step(0.0, capture=True)
    assert np.abs(moved.astype(int) - shown.astype(int)).max() > 10
    assert_close(moved, offscreen(viewer))
    assert "exposure 2.38" in viewer.title and viewer.backend in viewer.title


def test_idle_title_shows_the_last_frames_time_not_zero_fps(open_viewer):
    """Frames are drawn on demand: after one frame and a pause the title says how long that
    frame took (a rate would read 0 fps)."""
    import re

    viewer = open_viewer()
    viewer.step(0.0)
    time.sleep(0.6)  # idle, past the title's half-second refresh
    viewer.step(0.0)
    took = re.search(r" — last frame (\d+\.\d) ms$", viewer.title)
    assert took and "fps" not in viewer.title, viewer.title
    assert float(took.group(1)) == round(viewer.frame_seconds * 1e3, 1) > 0


def test_events_move_the_camera_exactly(open_viewer):
    viewer = open_viewer()
    start = viewer.controller.world.copy()
    key(viewer, "w")
    viewer.step(1.0)  # 1 s of W
    key(viewer, "w", down=False)
    viewer.step(1.0)  # released: no further motion
    np.testing.assert_allclose(
        viewer.controller.position, start[:3, 3] + MOVE_SPEED * forward(start), atol=1e-9
    )
    viewer.controller.reset()
    key(viewer, "ArrowLeft")
    viewer.step(0.45)
    viewer.step(0.45)  # 0.9 s × 100°/s = 90° yaw left
    key(viewer, "ArrowLeft", down=False)
    np.testing.assert_allclose(forward(viewer.controller.world), [-1, 0, 0], atol=1e-9)
    viewer.controller.reset()
    pointer(viewer, "pointer_down", 50, 50, button=1, buttons=(1,))
    pointer(viewer, "pointer_move", 70, 50, buttons=(1,))
    pointer(viewer, "pointer_move", 90, 50, buttons=(1,))
    pointer(viewer, "pointer_up", 90, 50, button=1)
    viewer.step(0.0)
    angle = math.radians(40 * DRAG_DEGREES_PER_PIXEL)
    np.testing.assert_allclose(
        forward(viewer.controller.world), [math.sin(angle), 0, -math.cos(angle)], atol=1e-9
    )
    viewer.controller.reset()
    viewer.handle_event(
        {"event_type": "wheel", "dx": 0.0, "dy": -100.0, "x": 0, "y": 0, "buttons": (),
         "modifiers": ()}
    )  # fmt: skip
    viewer.step(0.0)
    np.testing.assert_allclose(viewer.controller.position, [0, 0, 10 - ZOOM_STEP], atol=1e-9)
    key(viewer, "o")
    key(viewer, "ArrowRight")
    viewer.step(0.9)
    key(viewer, "ArrowRight", down=False)
    key(viewer, "r")
    viewer.step(0.0)
    np.testing.assert_array_equal(viewer.controller.world, viewer.scene.camera.world)
    assert viewer.controller.orbit


def test_backend_key_h_and_screenshot(open_viewer, tmp_path):
    viewer = open_viewer()
    key(viewer, "h")
    key(viewer, "b")
    key(viewer, "p")
    shown = viewer.step(0.0, capture=True)
    assert "W / S" in viewer.out.getvalue()
    # B switched to the GLSL backend, which draws the frame; B again goes back to WGSL.
    assert viewer.backend == "glsl", viewer.err.getvalue()
    assert "a4wgpu: backend glsl" in viewer.out.getvalue()
    assert_close(shown, render(load_scene(PHONG), SIZE, backend="glsl", lod="auto"))
    key(viewer, "b")
    viewer.step(0.0)
    assert viewer.backend == "wgsl" and viewer.err.getvalue() == ""
    (png,) = (tmp_path / "shots").glob("*.png")
    from PIL import Image

    saved = np.asarray(Image.open(png).convert("RGBA"))
    np.testing.assert_array_equal(saved, viewer.frame.read())
    assert_close(saved, shown)


def test_a_broken_backend_is_an_error_not_a_fallback(open_viewer, monkeypatch):
    """B onto a GLSL backend that raises (a bug, not a user's shader): the error propagates."""
    from a4wgpu.backends.glsl import GLSL

    viewer = open_viewer()
    viewer.gpu.pipelines.clear()

    def broken(*args, **kwargs):
        raise RuntimeError("translator exploded")

    monkeypatch.setattr(GLSL, "create_modules", broken)
    with pytest.raises(RuntimeError, match="translator exploded"):
        viewer.cycle_backend()
    assert viewer.backend == "wgsl"


def _until(condition, timeout=30.0) -> bool:
    """Poll ``condition`` until it holds (True) or ``timeout`` seconds pass (False)."""
    end = time.perf_counter() + timeout
    while not condition():
        if time.perf_counter() > end:
            return False
        time.sleep(0.005)
    return True


def test_real_event_loop_draws_and_closes(open_viewer):
    viewer = open_viewer(max_fps=200)
    # Escape once two frames are drawn (not after a fixed 0.4 s: a loaded machine may not
    # have drawn them yet); delivered by the loop, it closes the window.
    drawn = threading.Thread(target=lambda: (_until(lambda: viewer.frames >= 2),
                                             queue_key(viewer, "Escape")), daemon=True)  # fmt: skip
    drawn.start()
    start = time.perf_counter()
    viewer.run()
    drawn.join()
    assert viewer.closed and viewer.frames >= 2
    assert time.perf_counter() - start < 40


@pytest.fixture
def user_scene(tmp_path):
    """A copy of the Phong scene whose materials use MyPhong.wgsl, a copy of Phong.wgsl."""
    folder = tmp_path / "user"
    folder.mkdir()
    shader = folder / "MyPhong.wgsl"
    shutil.copy(ROOT / "wgsl" / "Phong.wgsl", shader)
    scene = folder / "scene.xml"
    scene.write_text(PHONG.read_text().replace("<type>Phong</type>", "<type>MyPhong</type>"))
    return scene, shader


def edit(path: Path, text: str) -> None:
    # A different size as well as a new mtime, so the change shows even on coarse clocks.
    path.write_text(text)
    st = path.stat()
    os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns + 1_000_000_000))


def test_shader_edit_reloads_and_a_broken_one_keeps_the_last_frame(open_viewer, user_scene):
    scene, shader = user_scene
    viewer = open_viewer(scene)
    first = viewer.step(0.0, capture=True)
    assert_close(first, render(load_scene(PHONG), SIZE, lod="auto"))  # as the original

    original = shader.read_text()
    edit(shader, original.replace("return phong_fragment(", "return 0.5 * phong_fragment("))
    darker = viewer.step(0.0, capture=True)
    assert "MyPhong.wgsl changed" in viewer.out.getvalue()
    assert darker[..., :3].astype(int).sum() < 0.8 * first[..., :3].astype(int).sum()

    edit(shader, original + "\nfn broken( {\n")
    kept = viewer.step(0.0, capture=True)
    errors = viewer.err.getvalue()
    assert "MyPhong.wgsl" in errors and "last good frame" in errors
    assert viewer.last_error is not None and not viewer.closed
    np.testing.assert_array_equal(kept, darker)
    np.testing.assert_array_equal(viewer.step(0.0, capture=True), darker)  # no retry spam
    assert errors == viewer.err.getvalue()

    edit(shader, original)  # fixed: back to the first image
    np.testing.assert_array_equal(viewer.step(0.0, capture=True), first)
    assert viewer.last_error is None


def test_scene_edit_reloads_and_a_broken_scene_keeps_the_last_frame(open_viewer, user_scene):
    scene, _ = user_scene
    viewer = open_viewer(scene)
    first = viewer.step(0.0, capture=True)
    text = scene.read_text()
    assert text.count("<scale>0.5 0.5 0.5</scale>") == 1  # the Earth
    edit(scene, text.replace("<scale>0.5 0.5 0.5</scale>", "<scale>0.5 0.5 0.5</scale>"
                             "<translation>1 0 0</translation>"))  # fmt: skip
    moved = viewer.step(0.0, capture=True)
    assert np.abs(moved.astype(int) - first.astype(int)).max() > 10
    edit(scene, text.replace("</scene>", ""))  # not well-formed
    kept = viewer.step(0.0, capture=True)
    assert "scene.xml" in viewer.err.getvalue() and not viewer.closed
    np.testing.assert_array_equal(kept, moved)


def test_resized_window_renders_at_the_new_size(open_viewer):
    viewer = open_viewer()
    viewer.step(0.0)
    viewer.canvas.set_logical_size(200, 100)
    # The X server reports the new size asynchronously: frames until one has it (a bound
    # for a lost resize only, not a count of frames that fits in some time).
    shown, deadline = viewer.step(0.0, capture=True), time.perf_counter() + 10.0
    while shown.shape[:2] != (100, 200) and time.perf_counter() < deadline:
        time.sleep(0.005)
        shown = viewer.step(0.0, capture=True)
    assert shown.shape[:2] == (100, 200)
    scene = dataclasses.replace(viewer.scene, camera=viewer.controller.camera())
    assert_close(shown, render(scene, (200, 100), lod="auto"))


def test_glsl_user_shader_edit_reloads(open_viewer, tmp_path):
    folder = tmp_path / "glsl"
    folder.mkdir()
    for suffix in (".vert", ".frag"):
        shutil.copy(ROOT / "glsl_ref" / f"Phong{suffix}", folder / f"MyPhong{suffix}")
    scene = folder / "scene.xml"
    scene.write_text(PHONG.read_text().replace("<type>Phong</type>", "<type>MyPhong</type>"))
    viewer = open_viewer(scene, backend="glsl")
    first = viewer.step(0.0, capture=True)
    frag = folder / "MyPhong.frag"
    original = frag.read_text()
    edit(frag, original.replace("vec4(exposure * color", "vec4(0.5 * exposure * color"))
    darker = viewer.step(0.0, capture=True)
    assert "MyPhong.frag changed" in viewer.out.getvalue()
    assert darker[..., :3].astype(int).sum() < 0.8 * first[..., :3].astype(int).sum()
    edit(frag, original.replace("gl_FragColor = vec4(", "gl_FragColor = vec4(undeclared + "))
    np.testing.assert_array_equal(viewer.step(0.0, capture=True), darker)
    assert "MyPhong.frag" in viewer.err.getvalue() and not viewer.closed


# -- the window's life: drawing on demand, Ctrl-C


def _when_drawn(viewer, then, timeout=10.0):
    """Run ``then()`` on a thread once the viewer has drawn its first frame."""

    def wait_then():
        end = time.perf_counter() + timeout
        while viewer.frames < 1 and time.perf_counter() < end:
            time.sleep(0.005)
        then()

    thread = threading.Thread(target=wait_then, daemon=True)
    thread.start()
    return thread


def test_idle_window_draws_nothing_and_uses_no_cpu(open_viewer):
    """Idle for 8 watch intervals: no frame and (nearly) no CPU; a held key draws frame after
    frame; its release makes the window idle again.  Every span is measured by the loop's own
    idle checks and frame count, never by a fixed sleep, so a busy machine only slows it."""
    viewer = open_viewer(watch_interval=0.25)
    loop, seen = viewer.loop, {}
    wait = 20.0  # seconds, a bound for a stuck loop only: each wait ends on the loop's news

    def measure():
        # Idle: a watch interval with no input and no frame; then 8 more (2 s) watched, the
        # test's thread blocked (not polling) so the process's CPU time is the loop's own.
        seen["went_idle"] = loop.wait_idle(wait)
        frames, cpu = viewer.frames, time.process_time()
        seen["idle_checks"] = loop.wait_checks(8, wait)
        seen["idle_frames"] = viewer.frames - frames
        seen["idle_cpu"] = time.process_time() - cpu
        seen["polling_slowly"] = loop.idle  # input polled at IDLE_FPS, not max_fps
        # Held: the camera moves, so each frame asks for the next; 30 frames (one key event
        # asks for one) drawn while the key is still down.
        frames = viewer.frames
        queue_key(viewer, "w")
        seen["held_drew"] = _until(lambda: viewer.frames >= frames + 30, wait)
        seen["held_frames"] = viewer.frames - frames
        seen["awake_while_held"] = not loop.idle
        queue_key(viewer, "w", down=False)
        # Released: the loop goes idle again and stays so, no frame over 4 more checks.
        seen["idle_again"] = loop.wait_idle(wait)
        frames = viewer.frames
        seen["quiet_checks"] = loop.wait_checks(4, wait)
        seen["after_release"] = viewer.frames - frames
        seen["still_idle"] = loop.idle
        viewer.stop()

    thread = _when_drawn(viewer, measure)
    viewer.run()
    thread.join()
    assert seen["went_idle"] and seen["idle_checks"], seen
    assert seen["idle_frames"] == 0, seen
    assert seen["idle_cpu"] < 0.1, seen  # was a whole core: 200 frames in 4 s
    assert seen["polling_slowly"], seen  # at 60 Hz the polls alone took 4 % of a core
    assert seen["held_drew"] and seen["awake_while_held"], seen
    assert seen["idle_again"] and seen["quiet_checks"], seen
    assert seen["after_release"] == 0 and seen["still_idle"], seen
    assert viewer.closed


def test_ctrl_c_always_exits_cleanly(open_viewer):
    """SIGINT at random moments of a window that draws every frame (a key is held): each time
    run() shuts down and raises KeyboardInterrupt, never a wgpu panic or another error."""
    import random
    import signal

    rng = random.Random(4620)
    for _ in range(30):
        viewer = open_viewer(max_fps=1000)
        queue_key(viewer, "d")  # keeps it drawing, so the signal lands in or between frames
        delay = rng.uniform(0.0, 0.03)

        def interrupt(delay=delay):
            time.sleep(delay)
            os.kill(os.getpid(), signal.SIGINT)

        thread = _when_drawn(viewer, interrupt)
        with pytest.raises(KeyboardInterrupt):
            viewer.run()
        thread.join()
        assert viewer.closed and viewer.last_error is None
        assert viewer.err.getvalue() == ""


def test_view_command_exits_130_on_ctrl_c(display):
    """The command itself: Ctrl-C prints one line and exits 130, as render does."""
    import signal

    for delay in (0.0, 0.3):
        proc = subprocess.Popen(
            [sys.executable, "-m", "a4wgpu", "view", "TestScenePhong", "--size", "64x48"],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
            env={**os.environ, "DISPLAY": display},
        )  # fmt: skip
        first = proc.stdout.readline()
        assert first.startswith("a4wgpu: viewing "), first + proc.stderr.read()
        time.sleep(delay)
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=30)
        assert proc.returncode == 130, err
        assert err == "a4wgpu: interrupted; no partial output was written\n"


def test_lod_is_on_by_default_follows_the_camera_and_l_toggles_it(open_viewer):
    viewer = open_viewer()
    assert viewer.lod == "auto" and "declared" not in viewer._title_text(None)
    viewer.step(0.0)
    coarse = [d.index_count for d in viewer.frame.draws]
    declared = [d.index_count for d in viewer.gpu.prepare(viewer.scene, *SIZE).draws]
    assert all(c <= d for c, d in zip(coarse, declared)) and sum(coarse) < sum(declared)
    key(viewer, "w")  # fly towards the spheres: they grow on screen, so do their meshes
    viewer.step(1.5)
    key(viewer, "w", down=False)
    near = viewer.step(0.0, capture=True)
    finer = [d.index_count for d in viewer.frame.draws]
    # Closer, the spheres grow (their meshes as the offscreen render chooses them, below) and
    # the light markers leave the view: they are no longer drawn.
    assert len(finer) < len(coarse) and max(finer) >= max(coarse)
    assert_close(near, offscreen(viewer))  # as the offscreen render of that camera, LOD on
    key(viewer, "l")
    shown = viewer.step(0.0, capture=True)
    assert viewer.lod == "declared" and "declared meshes" in viewer.title
    moved = dataclasses.replace(viewer.scene, camera=viewer.controller.camera())
    declared_now = [d.index_count for d in viewer.gpu.prepare(moved, *SIZE).draws]
    assert [d.index_count for d in viewer.frame.draws] == declared_now  # those in view
    assert set(declared_now) <= set(declared)
    assert_close(shown, offscreen(viewer))
    key(viewer, "l")
    viewer.step(0.0)
    assert viewer.lod == "auto" and "level of detail auto" in viewer.out.getvalue()


def test_view_checks_the_screenshot_folder_before_opening_a_window(tmp_path, capsys, monkeypatch):
    """A screenshot folder that cannot be written is an error at start, not when P is pressed
    (no display is needed to see it: the window is never opened)."""
    from a4wgpu.cli import main

    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    blocker = tmp_path / "notes.txt"
    blocker.write_text("a file, not a folder")
    assert main(["view", str(PHONG), "--screenshot-dir", str(blocker)]) == 2
    assert capsys.readouterr().err == (
        f"a4wgpu: error: --screenshot-dir {blocker} is an existing file; --screenshot-dir "
        "takes a folder\n"
    )
    assert main(["view", str(PHONG), "--screenshot-dir", str(blocker / "shots")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("a4wgpu: error: ") and f"Not a directory: {blocker}" in err, err
