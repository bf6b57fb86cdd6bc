"""The preview window of ``a4wgpu view``: what it shows and what the keys do.

Each frame is drawn exactly as ``a4wgpu render`` draws it — the shared ``GpuRenderer``, a
``PreparedFrame`` with an ``rgba8unorm`` (linear) target — and copied into the window's surface
(``present.py``); screenshots (P) read the ``rgba8unorm`` target itself.  The window draws on
demand: after input, while a key that moves the camera is held, after a reload and on a resize
(the loop and Ctrl-C: ``loop.py``).  Saving a watched file reloads the scene and rebuilds the
frame (``reload.py``); a failure prints the error and keeps the last good frame on screen.

Only rendercanvas's public API is used: the glfw canvas, ``canvas.get_context("wgpu")``,
``request_draw``/``force_draw``, event handlers and the loop's ``run``/``call_later``.
"""

from __future__ import annotations

import contextlib
import dataclasses
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, TextIO

import numpy as np

from ..backends import GPU_BACKENDS, shader_backend
from ..errors import A4Error
from ..io.files import write_png
from ..shaders import interface
from .camera_control import CameraController, normalize_key
from .display import glfw_canvas
from .loop import FrameClock, WindowLoop
from .present import Presenter
from .reload import LiveScene

KEYS_HELP = """\
a4wgpu view keys:
  W / S          forward / back (5 units/s)
  A / D          left / right
  Space / Shift  up / down
  arrows         pitch / yaw (100 degrees/s)
  Q / E          roll
  left drag      rotate
  O / F          orbit about the origin / fly about the eye
  scroll         zoom
  B              cycle backend (wgsl, glsl)
  L              level of detail: auto (meshes tessellated for their size) / as declared
  + / -          exposure up / down (a quarter stop)
  R              reset camera and exposure
  P              save a PNG screenshot
  H              print these keys
  Esc            close the window"""

# The input events the viewer reacts to (rendercanvas's event types).
INPUT_EVENTS = ("key_down", "key_up", "pointer_down", "pointer_up", "pointer_move", "wheel")


class Viewer:
    """A window showing ``scene_path``, with the course's camera controls and live reload.

    ``run()`` enters rendercanvas's event loop; tests and benchmarks call ``step(dt)`` instead,
    which polls the window system and draws one frame with a chosen time step (input is then
    given to :meth:`handle_event`, as rendercanvas's loop gives it).
    """

    def __init__(
        self,
        scene_path: str | Path,
        *,
        size: tuple[int, int] = (800, 600),
        backend: str = "wgsl",
        asset_path: Sequence[str | Path] = (),
        shader_dir: str | Path | None = None,
        gpu: Any | None = None,
        max_fps: float = 60.0,
        vsync: bool = True,
        watch_interval: float = 0.25,
        screenshot_dir: str | Path = ".",
        clock: Callable[[], float] = time.perf_counter,
        out: TextIO | None = None,
        err: TextIO | None = None,
        lod: str = "auto",
    ):
        self.out = out or sys.stdout
        self.err = err or sys.stderr
        self.lod = lod
        self.scene_path = Path(scene_path)
        self.screenshot_dir = Path(screenshot_dir)
        self.watch_interval = watch_interval
        self.timing = FrameClock(clock)
        if backend not in GPU_BACKENDS:
            raise A4Error(f"the window draws with a GPU backend: {', '.join(GPU_BACKENDS)}")
        canvas_class, loop = glfw_canvas()
        import glfw

        self._glfw = glfw
        shader_backend(backend)  # both GPU backends ship; anything but an A4Error is a bug

        if gpu is None:
            from ..backends.gpu import renderer

            gpu = renderer()
        self.gpu = gpu
        self.backend = backend
        # Everything that can fail on the user's files fails here, before a window opens.
        self.live = LiveScene(
            self.scene_path, asset_path=asset_path, shader_dir=shader_dir, err=self.err
        )
        width, height = size
        self.frame = self.gpu.prepare(self.scene, width, height, backend=backend, lod=lod)
        self.controller = CameraController(self.scene.camera)

        self.canvas = canvas_class(
            size=size,
            title=self._title_text(None),
            update_mode="ondemand",  # drawn after request_draw(): nothing while idle
            max_fps=max_fps,
            vsync=vsync,
        )
        try:
            self.presenter = Presenter(self.canvas, self.gpu)
        except BaseException:
            self.canvas.close()  # no half-made window left on screen
            raise
        self.canvas.add_event_handler(self.handle_event, *INPUT_EVENTS, "resize")
        self.loop = WindowLoop(self.canvas, loop, self.shutdown, max_fps=max_fps)

        self.last_error: str | None = None
        self.captured: np.ndarray | None = None
        self._capture = False
        self._screenshot_wanted = False
        self._draw_error: BaseException | None = None
        self._last_draw_failure: str | None = None
        self._last_watch = float("-inf")
        self._title_at = time.perf_counter()
        self.canvas.request_draw(self._draw)

    @property
    def scene(self):
        """The scene shown: the last one that loaded (a broken edit keeps the previous)."""
        return self.live.scene

    @property
    def surface_format(self) -> str:
        return self.presenter.surface_format

    @property
    def frames(self) -> int:
        """Frames drawn so far."""
        return self.timing.frames

    @property
    def frame_seconds(self) -> float | None:
        """How long the last frame took to draw (None before the first)."""
        return self.timing.frame_seconds

    # -- files

    def check_reload(self) -> bool:
        """Rebuild if a watched file changed since the last check; True when it rebuilt."""
        changed = self.live.changed()
        if not changed:
            return False
        what = ", ".join(sorted(p.name for p in changed)[:4]) + (" …" if len(changed) > 4 else "")
        print(f"a4wgpu: {what} changed; rebuilding", file=self.out)
        return self.rebuild()

    def rebuild(self) -> bool:
        """Reload the scene and rebuild the frame (pipelines whose assembled source changed are
        built again); on failure report it and keep the old one."""
        try:
            scene = self.live.load()
            frame = self.gpu.prepare(
                scene, self.frame.width, self.frame.height, backend=self.backend, lod=self.lod
            )
        except Exception as exc:
            self._report(exc, "still showing the last good frame; save a fix to retry")
            return False
        self.live.accept(scene)
        self.frame = frame
        self.controller.set_home(scene.camera)
        self.last_error = None
        self._update_title(force=True)
        return True

    def _poll_files(self, now: float) -> bool:
        """Check the watched files once per ``watch_interval``; True when it rebuilt."""
        if now - self._last_watch < self.watch_interval:
            return False
        self._last_watch = now
        return self.check_reload()

    def _watch(self) -> None:
        # The loop's timer: an edit redraws the idle window.
        if self._poll_files(self.timing.clock()):
            self.canvas.request_draw()

    def _report(self, exc: BaseException, then: str) -> None:
        if isinstance(exc, A4Error):
            text = str(exc)
            print(f"a4wgpu: error: {text}", file=self.err)
        else:  # a bug of ours, but the window stays up
            text = f"{type(exc).__name__}: {exc}"
            print(f"a4wgpu: internal error: {text}", file=self.err)
        print(f"a4wgpu: {then}", file=self.err)
        self.last_error = text

    # -- actions

    def cycle_backend(self) -> str:
        """Switch to the next GPU backend.  Where the scene cannot be built with it (an
        ``A4Error``: a user shader that does not compile in that language), say so and stay;
        any other exception is a bug and propagates."""
        new = GPU_BACKENDS[(GPU_BACKENDS.index(self.backend) + 1) % len(GPU_BACKENDS)]
        try:
            frame = self.gpu.prepare(
                self.scene, self.frame.width, self.frame.height, backend=new, lod=self.lod
            )
        except A4Error as exc:
            self._report(exc, f"the {new} backend failed on this scene; staying on {self.backend}")
            return self.backend
        self.backend, self.frame = new, frame
        print(f"a4wgpu: backend {new}", file=self.out)
        self._update_title(force=True)
        return new

    def toggle_lod(self) -> str:
        """Switch between ``auto`` and ``declared`` tessellation; returns the new mode (an
        ``A4Error``, such as a mesh over the size limits, is reported and the mode stays)."""
        new = "declared" if self.lod == "auto" else "auto"
        try:
            frame = self.gpu.prepare(
                self.scene, self.frame.width, self.frame.height, backend=self.backend, lod=new
            )
        except A4Error as exc:
            self._report(exc, f"staying on --lod {self.lod}")
            return self.lod
        self.lod, self.frame = new, frame
        print(f"a4wgpu: level of detail {new}", file=self.out)
        self._update_title(force=True)
        return new

    def screenshot(self, path: str | Path | None = None) -> Path:
        """Write the last drawn frame (the rgba8unorm target, as ``a4wgpu render``) to a PNG."""
        if path is None:
            stamp = time.strftime("%Y%m%d-%H%M%S")
            path = self.screenshot_dir / f"{self.scene.name}-{stamp}.png"
            n = 1
            while path.exists():
                n += 1
                path = self.screenshot_dir / f"{self.scene.name}-{stamp}-{n}.png"
        written = write_png(path, self.frame.read())
        print(f"a4wgpu: screenshot {written}", file=self.out)
        return written

    # -- input

    def handle_event(self, event: dict) -> None:
        """One rendercanvas input event (``key_down``, ``pointer_move``, ``wheel``…): the
        camera, the keys' actions, and a new frame asked for."""
        kind = event["event_type"]
        self.loop.wake()
        self.canvas.request_draw()  # any input may change what is shown
        c = self.controller
        if kind == "key_down":
            key = normalize_key(event["key"])
            action = c.key_down(key)
            if action in ("orbit", "fly"):
                print(f"a4wgpu: {action} mode", file=self.out)
            elif action == "exposure":
                self._update_title(force=True)
            elif key == "b":
                self.cycle_backend()
            elif key == "l":
                self.toggle_lod()
            elif key == "p":
                self._screenshot_wanted = True  # taken after the next draw, as shown
            elif key == "h":
                print(KEYS_HELP, file=self.out)
            elif key == "escape":
                self.shutdown()
        elif kind == "key_up":
            c.key_up(event["key"])
        elif kind == "pointer_down":
            c.pointer_down(event["x"], event["y"], event["button"])
        elif kind == "pointer_up":
            c.pointer_up(event["button"])
        elif kind == "pointer_move":
            c.pointer_move(event["x"], event["y"])
        elif kind == "wheel":
            c.wheel(event["dy"])

    # -- drawing

    def frame_values(self) -> interface.FrameValues:
        """Per-frame uniforms for the controller's camera (the parsed scene stays untouched)."""
        scene = dataclasses.replace(self.scene, camera=self.controller.camera())
        return interface.frame_values(
            scene, self.frame.width, self.frame.height, origin=self.frame.origin
        )

    def _draw(self) -> None:
        # rendercanvas logs and swallows exceptions from the draw function; keep ours so
        # step() can raise them and run() can report them once.
        try:
            self._draw_frame()
        except Exception as exc:
            self._draw_error = exc
            if str(exc) != self._last_draw_failure:  # once, not at every frame
                self._last_draw_failure = str(exc)
                self._report(exc, "the frame could not be drawn")
        else:
            self._last_draw_failure = None
        self.loop.wake()
        if self.controller.moving:
            self.canvas.request_draw()  # a held key animates: the next frame, at max_fps

    def _draw_frame(self) -> None:
        now, dt = self.timing.begin()
        self.controller.update(dt)
        self._poll_files(now)
        width, height = self.canvas.get_physical_size()
        if (width, height) != (self.frame.width, self.frame.height):
            self._resize(width, height)
        self.frame.set_frame(self.frame_values())
        self.frame.update_lod(self.controller.camera())
        capture, self._capture = self._capture, False
        self.captured = self.presenter.present(self.frame, read_back=capture)
        if self._screenshot_wanted:
            self._screenshot_wanted = False
            try:
                self.screenshot()
            except A4Error as exc:
                self._report(exc, "no screenshot was written")
        self.timing.end()
        self._update_title()

    def _resize(self, width: int, height: int) -> None:
        try:
            self.frame = self.gpu.prepare(
                self.scene, width, height, backend=self.backend, lod=self.lod
            )
        except Exception as exc:
            self._report(exc, f"keeping the {self.frame.width}x{self.frame.height} frame")

    def _title_text(self, frame_seconds: float | None) -> str:
        """The window's title.  Frames are drawn on demand, so a rate would read 0 fps when
        idle: the title shows how long the last frame took to draw instead."""
        e = self.controller.exposure
        lod = "" if self.lod == "auto" else " — declared meshes"
        took = "" if frame_seconds is None else f" — last frame {frame_seconds * 1e3:.1f} ms"
        return f"{self.scene.name} — {self.backend}{lod} — exposure {e:.2f}{took}"

    def _update_title(self, force: bool = False) -> None:
        now = time.perf_counter()
        if force or now - self._title_at >= 0.5:
            self._title_at = now
            self.title = self._title_text(self.frame_seconds)
            self.canvas.set_title(self.title)

    # -- driving

    def step(self, dt: float | None = None, *, capture: bool = False) -> np.ndarray | None:
        """Poll the window system, then draw and present one frame.

        ``dt`` is the time step in seconds (default: the real time since the last frame).
        With ``capture`` the presented surface texture is read back and returned as (H, W, 4)
        uint8 RGBA.  Raises what the draw raised.
        """
        self._glfw.poll_events()  # the window system's news (a new size) reach the canvas
        self.timing.given = dt
        self._capture = capture
        self._draw_error = None
        self.captured = None
        self.canvas.force_draw()
        if self._draw_error is not None:
            raise self._draw_error
        return self.captured

    def run(self) -> None:
        """Show the window until it is closed (Esc, the close button, :meth:`stop`); raises
        ``KeyboardInterrupt`` after a clean shutdown when Ctrl-C ended it."""

        def started() -> None:
            print(f"a4wgpu: viewing {self.scene_path} (press H for the keys)", file=self.out,
                  flush=True)  # fmt: skip

        self.loop.run(started, every=(max(self.watch_interval, 0.05), self._watch))

    def stop(self) -> None:
        """Ask :meth:`run` to return after the current frame (from any thread)."""
        self.loop.stop()

    def shutdown(self) -> None:
        """Close the window in a safe order: let the GPU finish the submitted frames, drop
        our references to the surface's views, then destroy the surface with the window."""
        if self.closed:
            return
        self.presenter.release()
        self.canvas.close()
        with contextlib.suppress(Exception):  # glfw already terminated: nothing to process
            self._glfw.poll_events()  # let glfw process the window's destruction

    def close(self) -> None:
        self.shutdown()

    @property
    def closed(self) -> bool:
        return self.canvas.get_closed()
