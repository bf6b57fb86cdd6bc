"""The window's event loop and its signals, on rendercanvas's public loop API.

rendercanvas's scheduler draws on demand (``canvas.request_draw()``; the canvas is made with
``update_mode="ondemand"``), so an idle window draws nothing.  Between frames the scheduler
still wakes ``max_fps`` times a second to poll the window system's events (each wake costs
about half a millisecond of CPU, 4 % of a core at 60 Hz); after a watch interval with no input
and no frame the loop lowers that to ``IDLE_FPS``, and the first input raises it again — so an
idle window uses next to no CPU, and a key pressed after a pause is seen within
``1 / IDLE_FPS`` seconds, the next ones at once.

Ctrl-C only sets a flag and asks the loop, thread-safely, to close the window at its next
callback — never inside a frame, where the surface texture may be in flight (rendercanvas's own
SIGINT handler closes the windows from inside the signal handler, which aborted the process now
and then in a wgpu-hal panic).  ``run()`` then raises ``KeyboardInterrupt`` after the clean
shutdown (the command exits with 130).  rendercanvas installs its handler as its ``run()``
starts; ours replaces it in the loop's first callback, before the first frame (rendercanvas's
scheduler waits 20 ms for that), and the command's "viewing" line is printed only then.  A
Ctrl-C in the sub-millisecond gap between the two is rendercanvas's: the window closes with no
frame in flight, and the command exits 0.
"""

from __future__ import annotations

import math
import signal
import threading
import time
from collections.abc import Callable
from typing import Any

#: How often an idle window polls for input (a pause's first key waits at most 1/IDLE_FPS s).
IDLE_FPS = 10.0


class WindowLoop:
    """Runs rendercanvas's ``loop`` until the window is closed (by the user, :meth:`stop` or
    Ctrl-C); ``close`` is the window's safe shutdown, called in the loop, between frames.
    The window calls :meth:`wake` on input and at every frame."""

    def __init__(self, canvas: Any, loop: Any, close: Callable[[], None], *, max_fps: float):
        self.canvas = canvas
        self.loop = loop
        self.max_fps = max_fps
        self._close = close
        self.interrupted = False  # Ctrl-C ended the loop
        self.idle = False  # polling at IDLE_FPS
        self.checks = 0  # idle checks run so far (one per watch interval)
        self._woken = True  # input or a frame since the last idle check
        self._checked = threading.Condition()  # notified after each idle check

    def wake(self) -> None:
        """Input came or a frame was drawn: poll at ``max_fps`` again."""
        self._woken = True
        if self.idle:
            self.idle = False
            self.canvas.set_update_mode("ondemand", max_fps=self.max_fps)

    def _check_idle(self) -> None:
        if not self._woken and not self.idle:
            self.idle = True
            self.canvas.set_update_mode("ondemand", max_fps=min(IDLE_FPS, self.max_fps))
        self._woken = False
        with self._checked:
            self.checks += 1
            self._checked.notify_all()

    def wait_checks(self, count: int, timeout: float) -> bool:
        """Block (from another thread) until the loop has run ``count`` more idle checks:
        True, or False when ``timeout`` seconds pass first.  The loop's own clock then
        measures a span — e.g. "``count`` watch intervals idle" — where a fixed sleep would
        depend on how busy the machine is."""
        with self._checked:
            target = self.checks + count
            return self._checked.wait_for(lambda: self.checks >= target, timeout)

    def wait_idle(self, timeout: float) -> bool:
        """Block (from another thread) until an idle check finds the loop idle (a watch
        interval with no input and no frame): True, or False after ``timeout`` seconds."""
        with self._checked:
            return self._checked.wait_for(lambda: self.idle, timeout)

    def run(
        self,
        on_start: Callable[[], None] = lambda: None,
        every: tuple[float, Callable[[], None]] | None = None,
    ) -> None:
        """Enter the loop; ``on_start`` runs once it is running (with Ctrl-C handled here),
        ``every = (seconds, callback)`` repeats a callback (not for an infinite period), and
        the idle check with it.  Raises ``KeyboardInterrupt`` after the shutdown when Ctrl-C
        ended it."""
        main = threading.current_thread() is threading.main_thread()
        previous = signal.signal(signal.SIGINT, self._on_sigint) if main else None

        def started() -> None:
            if main:
                # rendercanvas's run() puts its own handler in place; ours again, before any
                # frame is drawn (its scheduler waits 20 ms before the first one).
                signal.signal(signal.SIGINT, self._on_sigint)
            on_start()
            if every is not None and math.isfinite(every[0]):
                self._repeat(*every)

        self.loop.call_soon(started)
        try:
            self.loop.run()
        finally:
            if previous is not None:
                signal.signal(signal.SIGINT, previous)
            self._close()
        if self.interrupted:
            raise KeyboardInterrupt

    def _repeat(self, seconds: float, callback: Callable[[], None]) -> None:
        def tick() -> None:
            callback()
            self._check_idle()
            self.loop.call_later(seconds, tick)

        self.loop.call_later(seconds, tick)

    def _on_sigint(self, _signum: int, _frame: Any) -> None:
        # Only a flag and a request: the loop closes the window at its next callback.
        self.interrupted = True
        self.stop()

    def stop(self) -> None:
        """Ask the loop to close the window and return (from any thread, or a signal handler)."""
        self.loop.call_soon_threadsafe(self._close)


class FrameClock:
    """Each frame's time step — the time since the last frame on ``clock``, at most
    ``MAX_STEP`` (no leap after a stall), or the one :attr:`given` for the next frame — and,
    in real time, how long drawing a frame took and the rate of the last half second."""

    MAX_STEP = 0.1  # seconds

    def __init__(self, clock: Callable[[], float] = time.perf_counter):
        self.clock = clock
        self.given: float | None = None  # the next frame's step, chosen (tests, benchmarks)
        self.frames = 0
        self.fps = 0.0
        self.frame_seconds: float | None = None  # how long the last frame took to draw
        self._last = clock()
        self._began = 0.0
        self._since, self._counted = time.perf_counter(), 0

    def begin(self) -> tuple[float, float]:
        """(now on ``clock``, this frame's time step), at the start of a frame."""
        self._began = time.perf_counter()
        now = self.clock()
        if self.given is not None:
            dt, self.given = self.given, None
        else:
            dt = min(max(now - self._last, 0.0), self.MAX_STEP)
        self._last = now
        return now, dt

    def end(self) -> None:
        """A frame was drawn."""
        now = time.perf_counter()  # real time even when the step is given
        self.frame_seconds = now - self._began
        self.frames += 1
        self._counted += 1
        if now - self._since >= 0.5:
            self.fps = self._counted / (now - self._since)
            self._since, self._counted = now, 0
