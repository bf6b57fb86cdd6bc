"""The preview window of ``a4wgpu view``: rendercanvas's glfw backend, the offscreen renderer.

Each frame is drawn exactly as ``a4wgpu render`` draws it — the shared ``GpuRenderer``, a
``PreparedFrame`` with an ``rgba8unorm`` (linear) target — and then copied texel for texel into
the window's surface by a tiny pass.  The copy is needed because lavapipe's X11 surface offers
only ``bgra8unorm``/``bgra8unorm-srgb``; the linear one is configured, so the window shows the
same 8-bit values as the PNG (an sRGB surface would brighten them).  Screenshots (P) read the
``rgba8unorm`` target itself.

Live reload polls the modification times of the shader sources and the scene XML; a change
reloads the scene and rebuilds on the next frame, and a failure prints the error and keeps the
last good frame on screen.

The window draws on demand: after input, while a key that moves the camera is held, after a
reload and on a resize; an idle window sleeps in glfw's event wait.  ``run()`` is its own small
loop rather than rendercanvas's: Ctrl-C only sets a flag, seen between frames, so the window is
never closed while a surface texture is in flight (closing it from the signal handler, as
rendercanvas's loop does, aborted the process now and then in a wgpu-hal panic), and ``run()``
then raises ``KeyboardInterrupt`` after a clean shutdown (the command exits with 130).
"""

from __future__ import annotations

import contextlib
import dataclasses
import signal
import sys
import threading
import time
import warnings
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, TextIO

import numpy as np

from ..backends import GPU_BACKENDS, shader_backend
from ..errors import A4Error, A4Warning
from ..io.files import write_png
from ..scene.model import Scene
from ..scene.parser import load_scene
from ..shaders import interface
from ..shaders.sources import source_dir
from .camera_control import CameraController, normalize_key
from .display import glfw_canvas
from .watcher import FileWatcher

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

# Surface formats that store the shader's values unchanged, in order of preference.
LINEAR_SURFACE_FORMATS = ("rgba8unorm", "bgra8unorm")

# Copies the rgba8unorm frame into the surface: one triangle covering the viewport, an exact
# texel fetch (unorm8 → float → unorm8 round-trips every value).
BLIT_WGSL = """
@group(0) @binding(0) var frame: texture_2d<f32>;

@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let corner = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
    return vec4<f32>(corner * 2.0 - 1.0, 0.0, 1.0);
}

@fragment
fn fs_main(@builtin(position) p: vec4<f32>) -> @location(0) vec4<f32> {
    return textureLoad(frame, vec2<i32>(p.xy), 0);
}
"""


class Viewer:
    """A window showing ``scene_path``, with the course's camera controls and live reload.

    ``run()`` enters rendercanvas's event loop; tests and benchmarks call ``step(dt)`` instead,
    which processes submitted events and draws one frame with a chosen time step.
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
        self.lod = lod
        self.err = err or sys.stderr
        self.scene_path = Path(scene_path)
        self.asset_path = list(asset_path)
        self.shader_dir = Path(shader_dir) if shader_dir is not None else None
        self.screenshot_dir = Path(screenshot_dir)
        self.watch_interval = watch_interval
        self.clock = clock
        if backend not in GPU_BACKENDS:
            raise A4Error(f"the window draws with a GPU backend: {', '.join(GPU_BACKENDS)}")
        canvas_class, self._loop = glfw_canvas()
        import glfw

        self._glfw = glfw
        shader_backend(backend)  # both GPU backends ship; anything but an A4Error is a bug

        if gpu is None:
            from ..backends.gpu import renderer

            gpu = renderer()
        self.gpu = gpu
        self.backend = backend
        # Everything that can fail on the user's files fails here, before a window opens.
        self.scene = self._load()
        self._warn(self.scene)
        width, height = size
        self.frame = self.gpu.prepare(self.scene, width, height, backend=backend, lod=lod)
        self.controller = CameraController(self.scene.camera)
        self.watcher = FileWatcher(*self._watch_lists())

        self.canvas = canvas_class(
            size=size,
            title=self._title_text(None),
            update_mode="manual",  # run() decides when to draw (on demand)
            max_fps=max_fps,
            vsync=vsync,
        )
        try:
            self.context = self.canvas.get_wgpu_context()
            self.surface_format = self._configure_surface()
            self._make_blit()
        except BaseException:
            self.canvas.close()  # no half-made window left on screen
            raise
        self.canvas.add_event_handler(
            self._on_event, "key_down", "key_up", "pointer_down", "pointer_up", "pointer_move",
            "wheel", "resize",
        )  # fmt: skip
        self.max_fps = max_fps
        self._dirty = True  # something changed since the last frame: draw one
        self._stop = threading.Event()  # set by Ctrl-C or stop(), seen between frames
        self._interrupted = False

        self.frames = 0
        self.fps = 0.0
        self.frame_seconds: float | None = None  # how long the last frame took to draw
        self._frame_began = 0.0
        self.last_error: str | None = None
        self.captured: np.ndarray | None = None
        self._capture = False
        self._screenshot_wanted = False
        self._next_dt: float | None = None
        self._draw_error: BaseException | None = None
        self._last_draw_failure: str | None = None
        now = time.perf_counter()
        self._last_time = self.clock()
        self._last_watch = float("-inf")
        self._fps_since, self._fps_frames, self._title_at = now, 0, now
        self.canvas.request_draw(self._draw)

    # -- files

    def _load(self) -> Scene:
        with warnings.catch_warnings():  # _warn prints them, again after every reload
            warnings.simplefilter("ignore", A4Warning)
            return load_scene(
                self.scene_path, asset_path=self.asset_path, shader_dir=self.shader_dir
            )

    def _warn(self, scene: Scene) -> None:
        for warning in scene.warnings:
            print(f"a4wgpu: warning: {self.scene_path}: {warning}", file=self.err)

    def _watch_lists(self) -> tuple[list[Path], list[Path], list[Path]]:
        trees = [source_dir("wgsl"), source_dir("glsl_ref")]  # both ship in the wheel
        # Resolved paths: the parser resolves user shader files, so one file has one name.
        folders = [(self.shader_dir or self.scene_path.parent).resolve()]
        files = [self.scene_path.resolve()]
        files += [m.shader_file for m in self.scene.materials.values() if m.shader_file]
        # Image and OBJ files too: the resource caches key on mtime, so a reload re-decodes.
        resource_files = {
            d.file.resolve()
            for d in (*self.scene.textures.values(), *self.scene.meshes.values())
            if d.file is not None
        }
        cubes = [c.directory.resolve() for c in self.scene.cubemaps.values() if c.directory]
        return trees + cubes, folders, files + sorted(resource_files)

    def check_reload(self) -> bool:
        """Rebuild if a watched file changed since the last check; True when it rebuilt."""
        changed = self.watcher.poll()
        if not changed:
            return False
        what = ", ".join(sorted(p.name for p in changed)[:4]) + (" …" if len(changed) > 4 else "")
        print(f"a4wgpu: {what} changed; rebuilding", file=self.out)
        return self.rebuild()

    def rebuild(self) -> bool:
        """Reload the scene and rebuild the frame (pipelines whose assembled source changed are
        built again); on failure report it and keep the old one."""
        try:
            scene = self._load()
            frame = self.gpu.prepare(
                scene, self.frame.width, self.frame.height, backend=self.backend, lod=self.lod
            )
        except Exception as exc:
            self._report(exc, "still showing the last good frame; save a fix to retry")
            return False
        self.scene, self.frame = scene, frame
        self.controller.set_home(scene.camera)
        self.watcher = FileWatcher(*self._watch_lists())  # a new user shader may be referenced
        self._warn(scene)
        self.last_error = None
        self._update_title(force=True)
        return True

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

    # -- events

    def _on_event(self, event: dict) -> None:
        kind = event["event_type"]
        self._dirty = True  # any input may change what is shown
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
                self.canvas.close()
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

    def _configure_surface(self) -> str:
        usage = self.gpu.wgpu.TextureUsage
        for fmt in LINEAR_SURFACE_FORMATS:
            try:
                self.context.configure(
                    device=self.gpu.device,
                    format=fmt,
                    # COPY_SRC so tests can read back exactly what is presented.
                    usage=usage.RENDER_ATTACHMENT | usage.COPY_SRC,
                )
                return fmt
            except ValueError:
                continue
        raise A4Error(
            "the window surface offers no linear 8-bit format "
            f"({' or '.join(LINEAR_SURFACE_FORMATS)}); render offscreen with 'a4wgpu render'"
        )

    def _make_blit(self) -> None:
        device = self.gpu.device
        module = device.create_shader_module(label="a4wgpu-window-blit", code=BLIT_WGSL)
        self._blit_layout = device.create_bind_group_layout(
            entries=[
                {
                    "binding": 0,
                    "visibility": self.gpu.wgpu.ShaderStage.FRAGMENT,
                    "texture": {"sample_type": "float", "view_dimension": "2d"},
                }
            ]
        )
        self._blit_pipeline = device.create_render_pipeline(
            layout=device.create_pipeline_layout(bind_group_layouts=[self._blit_layout]),
            vertex={"module": module, "entry_point": "vs_main", "buffers": []},
            primitive={"topology": "triangle-list"},
            fragment={
                "module": module,
                "entry_point": "fs_main",
                "targets": [{"format": self.surface_format}],
            },
        )
        self._blit_source: tuple[Any, Any] | None = None  # (frame, bind group)

    def _blit(self, surface_view: Any) -> Any:
        if self._blit_source is None or self._blit_source[0] is not self.frame:
            group = self.gpu.device.create_bind_group(
                layout=self._blit_layout,
                entries=[{"binding": 0, "resource": self.frame.target.create_view()}],
            )
            self._blit_source = (self.frame, group)
        encoder = self.gpu.device.create_command_encoder()
        rpass = encoder.begin_render_pass(
            color_attachments=[
                {
                    "view": surface_view,
                    "clear_value": (0, 0, 0, 1),
                    "load_op": "clear",
                    "store_op": "store",
                }
            ]
        )
        rpass.set_pipeline(self._blit_pipeline)
        rpass.set_bind_group(0, self._blit_source[1])
        rpass.draw(3)
        rpass.end()
        return encoder.finish()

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

    def _draw_frame(self) -> None:
        self._frame_began = time.perf_counter()
        now = self.clock()
        if self._next_dt is not None:
            dt, self._next_dt = self._next_dt, None
        else:
            dt = min(max(now - self._last_time, 0.0), 0.1)  # no leap after a stall
        self._last_time = now
        self.controller.update(dt)
        self._poll_files(now)
        width, height = self.canvas.get_physical_size()
        if (width, height) != (self.frame.width, self.frame.height):
            self._resize(width, height)
        self.frame.set_frame(self.frame_values())
        self.frame.update_lod(self.controller.camera())
        surface = self.context.get_current_texture()
        queue = self.gpu.device.queue
        queue.submit([self.frame.encode(), self._blit(surface.create_view())])
        if self._capture:
            self._capture = False
            self.captured = self._read_surface(surface)
        if self._screenshot_wanted:
            self._screenshot_wanted = False
            try:
                self.screenshot()
            except A4Error as exc:
                self._report(exc, "no screenshot was written")
        self.frames += 1
        self._count_fps()

    def _poll_files(self, now: float) -> bool:
        """Check the watched files once per ``watch_interval``; True when it rebuilt."""
        if now - self._last_watch < self.watch_interval:
            return False
        self._last_watch = now
        return self.check_reload()

    def _resize(self, width: int, height: int) -> None:
        try:
            self.frame = self.gpu.prepare(
                self.scene, width, height, backend=self.backend, lod=self.lod
            )
        except Exception as exc:
            self._report(exc, f"keeping the {self.frame.width}x{self.frame.height} frame")

    def _read_surface(self, surface: Any) -> np.ndarray:
        w, h = surface.size[0], surface.size[1]
        data = self.gpu.device.queue.read_texture(
            {"texture": surface, "mip_level": 0, "origin": (0, 0, 0)},
            {"offset": 0, "bytes_per_row": w * 4},
            (w, h, 1),
        )
        image = np.frombuffer(data, dtype=np.uint8).reshape(h, w, 4)
        if self.surface_format.startswith("bgra"):
            image = image[..., [2, 1, 0, 3]]
        return image.copy()

    def _count_fps(self) -> None:
        now = time.perf_counter()  # real time even when tests inject dt
        self.frame_seconds = now - self._frame_began
        self._fps_frames += 1
        if now - self._fps_since >= 0.5:
            self.fps = self._fps_frames / (now - self._fps_since)
            self._fps_since, self._fps_frames = now, 0
        self._update_title()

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
        """Deliver submitted events, then draw and present one frame.

        ``dt`` is the time step in seconds (default: the real time since the last frame).
        With ``capture`` the presented surface texture is read back and returned as (H, W, 4)
        uint8 RGBA.  Raises what the draw raised.
        """
        # rendercanvas's scheduler normally does this before each draw: poll glfw, then flush
        # the queued events (submit_event only queues them) to our handler.
        self.canvas._process_events()
        self._next_dt = dt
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
        previous = None
        if threading.current_thread() is threading.main_thread():
            previous = signal.signal(signal.SIGINT, self._on_sigint)
        try:
            print(f"a4wgpu: viewing {self.scene_path} (press H for the keys)", file=self.out,
                  flush=True)  # fmt: skip
            self._run_loop()
        finally:
            if previous is not None:
                signal.signal(signal.SIGINT, previous)
            self.shutdown()
        if self._interrupted:
            raise KeyboardInterrupt

    def _on_sigint(self, _signum: int, _frame: Any) -> None:
        # Only a flag: the loop stops at its next check, never inside a frame.
        self._interrupted = True
        self._stop.set()

    def stop(self) -> None:
        """Ask :meth:`run` to return after the current frame (from any thread)."""
        self._stop.set()
        with contextlib.suppress(Exception):
            self._glfw.post_empty_event()  # wake the event wait

    def _run_loop(self) -> None:
        period = 1.0 / self.max_fps if self.max_fps > 0 else 0.0
        idle_wait = max(self.watch_interval, 0.05)  # wake to poll the watched files
        last_draw = float("-inf")
        while not self._stop.is_set() and not self.closed:
            animating = self.controller.moving
            if self._dirty or animating:
                wait = max(0.0, last_draw + period - time.perf_counter())
            else:
                wait = idle_wait
            if wait > 0:
                self._glfw.wait_events_timeout(wait)
            self.canvas._process_events()  # glfw input → _on_event (which marks _dirty)
            if self._stop.is_set() or self.closed:
                break
            if self._poll_files(self.clock()):
                self._dirty = True
            if self.canvas.get_physical_size() != (self.frame.width, self.frame.height):
                self._dirty = True
            if (self._dirty or self.controller.moving) and (
                time.perf_counter() - last_draw >= period
            ):
                self._dirty = False
                last_draw = time.perf_counter()
                self.canvas.force_draw()

    def shutdown(self) -> None:
        """Close the window in a safe order: let the GPU finish the submitted frames, drop
        our references to the surface's views, then destroy the surface with the window."""
        if self.closed:
            return
        with contextlib.suppress(Exception):
            self.gpu.device.queue.on_submitted_work_done_sync()
        self._blit_source = None
        self.canvas.close()
        with contextlib.suppress(Exception):
            self._glfw.poll_events()  # let glfw process the window's destruction

    def close(self) -> None:
        self.shutdown()

    @property
    def closed(self) -> bool:
        return self.canvas.get_closed()
