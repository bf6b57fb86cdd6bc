"""A sandbox process that renders grading tasks: one wgpu device, reused task after task, killed
and replaced when a task runs past its time limit (lavapipe spinning in a shader) or when a
shader takes it down (naga or the driver crashing the process).

The child is ``python -m a4wgpu.grading.sandbox``, started with ``subprocess`` (a Dask worker is
a daemon process, which may not fork ``multiprocessing`` children).  The parent sends pickled
tasks on the child's stdin; the child answers on a private copy of its stdout (fd 1 itself goes
to stderr, so nothing the driver prints can corrupt the stream): first ``"started"`` once the
reference is rendered, then (optionally) ``OWN_WORK`` once the submission's render is done,
then the result.  Only the parent's pickles are ever loaded: a
submission's text is data inside them.
"""

from __future__ import annotations

import os
import pickle
import select
import signal
import struct
import subprocess
import sys
import tempfile
import threading
import time
from typing import Any

from .tasks import CRASHED, TIMED_OUT, empty_result

SETUP_LIMIT = 300.0  # seconds for a fresh process to start and render a scene's reference
#: Sent by the child once the submission's render is done, before the package's own renders
#: (the catalogued mistakes): the time limit stops counting there.
OWN_WORK = "own work"
_HEADER = struct.Struct("<Q")


def _send(stream: Any, obj: Any) -> None:
    data = pickle.dumps(obj, protocol=pickle.HIGHEST_PROTOCOL)
    stream.write(_HEADER.pack(len(data)) + data)
    stream.flush()


def _read_exact(fd: int, n: int, deadline: float) -> bytes | None:
    """``n`` bytes from ``fd``, or None at the deadline; EOFError when the child is gone."""
    chunks, left = [], n
    while left:
        wait = deadline - time.monotonic()
        if wait <= 0 or not select.select([fd], [], [], wait)[0]:
            return None
        chunk = os.read(fd, min(left, 1 << 20))
        if not chunk:
            raise EOFError
        chunks.append(chunk)
        left -= len(chunk)
    return b"".join(chunks)


def _receive(fd: int, timeout: float) -> Any:
    deadline = time.monotonic() + timeout
    head = _read_exact(fd, _HEADER.size, deadline)
    if head is None:
        return None
    body = _read_exact(fd, _HEADER.unpack(head)[0], deadline + SETUP_LIMIT)
    if body is None:
        raise EOFError
    return pickle.loads(body)


class Sandbox:
    """A child process running tasks one at a time; ``run`` never raises for a bad task."""

    def __init__(self, env: dict[str, str] | None = None):
        self.env = env
        self.proc: subprocess.Popen | None = None
        self.log: Any = None
        self.replaced = 0  # processes killed or lost, for the summary

    def _start(self) -> subprocess.Popen:
        if self.proc is None or self.proc.poll() is not None:
            self.log = tempfile.TemporaryFile()  # noqa: SIM115 (lives as long as the process)
            env = dict(os.environ if self.env is None else self.env)
            env.setdefault("RENDERCANVAS_FORCE_OFFSCREEN", "1")
            self.proc = subprocess.Popen(
                [sys.executable, "-m", "a4wgpu.grading.sandbox"],
                stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=self.log, env=env,
            )  # fmt: skip
        return self.proc

    def run(self, task: dict[str, Any], time_limit: float) -> dict[str, Any]:
        """The task's result; a timeout or a dead process becomes its verdict and the process
        is replaced on the next task."""
        proc = self._start()
        try:
            try:
                _send(proc.stdin, task)
            except (BrokenPipeError, OSError):  # it died while idle: not this task's doing
                self._kill()
                proc = self._start()
                _send(proc.stdin, task)
            fd = proc.stdout.fileno()  # type: ignore[union-attr]
            if _receive(fd, SETUP_LIMIT) != "started":
                self._kill()
                return empty_result(task, TIMED_OUT, f"no render after {SETUP_LIMIT:.0f} s "
                                    "(the sandbox did not start)")  # fmt: skip
            result = _receive(fd, time_limit)
            while result == OWN_WORK:  # the package's own renders follow: not the shader's time
                result = _receive(fd, SETUP_LIMIT)
        except (EOFError, BrokenPipeError, OSError, pickle.UnpicklingError):
            return empty_result(task, CRASHED, self._crash_text())
        if result is None:
            self._kill()
            return empty_result(
                task, TIMED_OUT, f"the render ran past the time limit of {time_limit:g} s "
                "(an endless or very long loop?); the worker was killed and replaced",
            )  # fmt: skip
        return result

    def _crash_text(self) -> str:
        proc = self.proc
        assert proc is not None
        try:
            code = proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self._kill()
            code = proc.returncode
        self.replaced += 1
        how = (f"killed by signal {signal.Signals(-code).name}" if code is not None and code < 0
               else f"exit code {code}")  # fmt: skip
        tail = ""
        if self.log is not None:
            self.log.seek(0)
            text = self.log.read()[-4000:].decode(errors="replace")
            lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
            telling = [ln for ln in lines if "panicked" in ln or "overflow" in ln] or lines
            tail = f": {telling[-1][:300]}" if telling else ""
        self.proc = None
        return f"the render process died ({how}){tail}; the worker was replaced"

    def _kill(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()
            self.replaced += 1
        self.proc = None

    def close(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            try:
                self.proc.stdin.close()  # type: ignore[union-attr]
                self.proc.wait(timeout=10)
            except (OSError, subprocess.TimeoutExpired):
                self._kill()
        self.proc = None


_local = threading.local()


def run_in_thread_sandbox(task: dict[str, Any], time_limit: float) -> dict[str, Any]:
    """``Sandbox.run`` on this thread's own sandbox (kept between calls: one device per
    thread) — what a Dask worker runs for each task."""
    box = getattr(_local, "sandbox", None)
    if box is None:
        box = _local.sandbox = Sandbox()
    return box.run(task, time_limit)


def _child() -> None:
    """The sandbox process: read tasks on stdin, answer on the private copy of stdout."""
    # Ctrl-C reaches the whole process group: only the parent acts on it (it kills us), so an
    # interrupted render is never recorded as a crash
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    out = os.fdopen(os.dup(1), "wb")
    os.dup2(2, 1)  # whatever else writes to stdout lands in the log
    sys.stdout = sys.stderr
    import warnings

    from ..errors import A4Warning
    from .tasks import execute

    # scene and loop warnings are in each result; printed here they would end up in the log
    # whose last line a crash report quotes
    warnings.simplefilter("ignore", A4Warning)

    stdin = sys.stdin.buffer
    while True:
        head = stdin.read(_HEADER.size)
        if len(head) < _HEADER.size:
            return
        task = pickle.loads(stdin.read(_HEADER.unpack(head)[0]))
        sent: list[bool] = []

        def started(sent: list[bool] = sent) -> None:
            _send(out, "started")
            sent.append(True)

        try:
            result = execute(task, started=started, own_work=lambda: _send(out, OWN_WORK))
        except Exception as exc:  # a failure of ours or of wgpu on this shader: this task only
            result = empty_result(task, CRASHED, f"{type(exc).__name__}: {exc}")
        if not sent:
            started()
        _send(out, result)


if __name__ == "__main__":
    _child()
