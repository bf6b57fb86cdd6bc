"""Headless Chromium driven over the DevTools protocol (CDP), with no dependency but the stdlib.

Chromium is started with ``--remote-debugging-pipe``: it reads CDP commands from file
descriptor 3 and writes replies and events to descriptor 4, each message a JSON text ended by a
NUL byte (the transport Playwright and Puppeteer use).  A pipe needs no port, no websocket and
no polling for ``DevToolsActivePort``, and the browser exits when we close it.

Flags: ``--headless=new --no-sandbox --enable-unsafe-webgpu`` — without the last,
``requestAdapter()`` returns null, because Chrome blocklists CPU adapters (here SwiftShader) —,
Skia on SwiftShader's Vulkan for the canvas (see ``FLAGS``), and the flags that keep Chromium
off the network (a closed network refuses its background connections, many at a time).
"""

from __future__ import annotations

import base64
import contextlib
import fcntl
import json
import os
import select
import shutil
import subprocess
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from ..errors import A4Error

CHROMIUM_ENV = "A4WGPU_CHROMIUM"
CANDIDATES = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable", "chrome")
INSTALL_HINT = (
    "install Chromium (Debian/Ubuntu: 'sudo apt-get install -y chromium'; 'make test' installs "
    f"it as root), or point {CHROMIUM_ENV} at a Chrome or Chromium binary"
)
FLAGS = (
    "--headless=new",
    "--no-sandbox",
    "--enable-unsafe-webgpu",
    # Headless Chromium's default GL compositor cannot back a WebGPU canvas's swap chain
    # ("SharedImageStub: Unable to create shared image", then the device is lost at the first
    # getCurrentTexture()).  With ANGLE on Vulkan the page draws, but the canvas never reaches
    # the compositor ("Attempt to read from an uninitialized SharedImage": a screenshot, a
    # drawImage or toDataURL of the canvas is transparent black).  Skia on Vulkan
    # (SwiftShader, as Dawn is) with ANGLE's SwiftShader for GL shares the canvas's images
    # with Dawn: the canvas is composited and reads back as drawn.  All three are needed.
    "--use-angle=swiftshader",
    "--enable-features=Vulkan",
    "--use-vulkan=swiftshader",
    "--remote-debugging-pipe",
    "--no-first-run",
    "--no-default-browser-check",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-quic",
    "--disable-extensions",
    "--mute-audio",
)
DEFAULT_TIMEOUT = 60.0


class BrowserError(A4Error):
    """No browser, a browser that failed to start, or a page that failed."""


def find_chromium() -> str:
    """The Chromium binary: ``$A4WGPU_CHROMIUM``, else the first of ``CANDIDATES`` on PATH."""
    named = os.environ.get(CHROMIUM_ENV)
    if named:
        found = shutil.which(named)
        if found is None:
            raise BrowserError(f"{CHROMIUM_ENV}={named} is not an executable; {INSTALL_HINT}")
        return found
    for name in CANDIDATES:
        found = shutil.which(name)
        if found:
            return found
    raise BrowserError(f"no Chromium found on PATH (tried {', '.join(CANDIDATES)}); {INSTALL_HINT}")


class Browser:
    """One headless Chromium process; ``new_page()`` opens tabs.  Use as a context manager."""

    def __init__(self, executable: str | None = None, extra_flags: tuple[str, ...] = ()):
        self.executable = executable or find_chromium()
        self.profile = tempfile.mkdtemp(prefix="a4wgpu-chromium-")
        self._log = tempfile.TemporaryFile()  # noqa: SIM115 (closed by close())
        to_browser, self._write_fd = os.pipe()
        self._read_fd, from_browser = os.pipe()

        def child_fds() -> None:
            # In the child, before exec: the pipe ends onto fds 3 and 4, moved out of the way
            # first (either end may itself be fd 3 or 4).  dup2 clears close-on-exec, so only
            # these two survive the exec (Python opens every other fd non-inheritable).
            high = [fcntl.fcntl(fd, fcntl.F_DUPFD, 10) for fd in (to_browser, from_browser)]
            for target, fd in zip((3, 4), high):
                os.dup2(fd, target)
                os.close(fd)

        args = [self.executable, *FLAGS, *extra_flags, f"--user-data-dir={self.profile}"]
        try:
            self.process = subprocess.Popen(
                [*args, "about:blank"],
                close_fds=False,
                preexec_fn=child_fds,
                stdin=subprocess.DEVNULL,
                stdout=subprocess.DEVNULL,
                stderr=self._log,
            )
        except OSError as exc:
            self._cleanup()
            raise BrowserError(f"cannot start {self.executable} ({exc}); {INSTALL_HINT}") from None
        finally:
            os.close(to_browser)
            os.close(from_browser)
        self._buffer = b""
        self._next_id = 0
        self.events: list[dict[str, Any]] = []
        try:
            self.version = self.call("Browser.getVersion", timeout=30.0)["product"]
        except BaseException:
            self.close()
            raise

    # -- the protocol

    def call(
        self, method: str, session: str | None = None, *, timeout: float = DEFAULT_TIMEOUT, **params
    ) -> dict[str, Any]:
        """Send one CDP command and wait for its reply (events met meanwhile are kept)."""
        self._next_id += 1
        message: dict[str, Any] = {"id": self._next_id, "method": method, "params": params}
        if session:
            message["sessionId"] = session
        try:
            os.write(self._write_fd, json.dumps(message).encode() + b"\0")
        except OSError:
            raise BrowserError(self._died(f"while sending {method}")) from None
        deadline = time.monotonic() + timeout
        while True:
            reply = self._receive(deadline, method)
            if reply.get("id") == self._next_id:
                if "error" in reply:
                    raise BrowserError(f"Chromium refused {method}: {reply['error']['message']}")
                return reply.get("result", {})
            self.events.append(reply)

    def wait_event(self, method: str, session: str | None, timeout: float) -> dict[str, Any]:
        """The first event ``method`` of ``session`` (kept ones first), its params."""
        deadline = time.monotonic() + timeout
        while True:
            for i, event in enumerate(self.events):
                if event.get("method") == method and event.get("sessionId") == session:
                    del self.events[i]
                    return event.get("params", {})
            self.events.append(self._receive(deadline, method))

    def _receive(self, deadline: float, waiting_for: str) -> dict[str, Any]:
        while b"\0" not in self._buffer:
            left = deadline - time.monotonic()
            if left <= 0:
                raise BrowserError(f"Chromium did not answer {waiting_for} in time")
            ready, _, _ = select.select([self._read_fd], [], [], left)
            if not ready:
                continue
            chunk = os.read(self._read_fd, 1 << 20)
            if not chunk:
                raise BrowserError(self._died(f"while waiting for {waiting_for}"))
            self._buffer += chunk
        text, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(text)

    def _died(self, when: str) -> str:
        self._log.seek(0)
        lines = self._log.read().decode(errors="replace").splitlines()
        useful = [ln for ln in lines if "dbus" not in ln and "unexpected operator" not in ln]
        tail = " | ".join(useful[-3:]) or "no output"
        return f"Chromium ({self.executable}) exited {when} ({tail}); {INSTALL_HINT}"

    # -- pages

    def new_page(self) -> Page:
        target = self.call("Target.createTarget", url="about:blank")["targetId"]
        session = self.call("Target.attachToTarget", targetId=target, flatten=True)["sessionId"]
        page = Page(self, target, session)
        self.call("Page.enable", session)
        self.call("Runtime.enable", session)
        return page

    def close(self) -> None:
        if self.process.poll() is None:
            with contextlib.suppress(BrowserError, OSError):
                self.call("Browser.close", timeout=5.0)
            try:
                self.process.wait(timeout=5.0)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        self._cleanup()

    def _cleanup(self) -> None:
        for fd in ("_write_fd", "_read_fd"):
            with contextlib.suppress(AttributeError, OSError):
                os.close(getattr(self, fd))
        self._log.close()
        shutil.rmtree(self.profile, ignore_errors=True)

    def __enter__(self) -> Browser:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class Page:
    """One tab: navigate, evaluate JavaScript, read its console."""

    def __init__(self, browser: Browser, target: str, session: str):
        self.browser, self.target, self.session = browser, target, session

    def add_init_script(self, source: str) -> None:
        """Run ``source`` in every document this tab loads, before the page's own scripts."""
        self.browser.call("Page.addScriptToEvaluateOnNewDocument", self.session, source=source)

    def goto(self, url: str, timeout: float = DEFAULT_TIMEOUT) -> None:
        """Load ``url`` and wait for its load event."""
        self.browser.events = [e for e in self.browser.events if e.get("sessionId") != self.session]
        reply = self.browser.call("Page.navigate", self.session, url=url, timeout=timeout)
        if reply.get("errorText"):
            raise BrowserError(f"Chromium could not load {url}: {reply['errorText']}")
        self.browser.wait_event("Page.loadEventFired", self.session, timeout)

    def evaluate(self, expression: str, timeout: float = DEFAULT_TIMEOUT) -> Any:
        """The value of ``expression`` (awaited when it is a Promise), as JSON gives it."""
        reply = self.browser.call(
            "Runtime.evaluate",
            self.session,
            timeout=timeout,
            expression=expression,
            awaitPromise=True,
            returnByValue=True,
        )
        if "exceptionDetails" in reply:
            details = reply["exceptionDetails"]
            text = details.get("exception", {}).get("description") or details.get("text", "")
            raise BrowserError(f"the page raised: {text.strip()}")
        return reply["result"].get("value")

    def screenshot(self, selector: str) -> bytes:
        """A PNG of what the compositor shows of the element ``selector`` (its bounding
        rectangle at one device pixel per CSS pixel): a WebGPU canvas as presented."""
        box = self.evaluate(
            f"(() => {{ const r = document.querySelector({json.dumps(selector)})"
            ".getBoundingClientRect(); return [r.x, r.y, r.width, r.height]; })()"
        )
        clip = dict(zip(("x", "y", "width", "height"), box), scale=1)
        shot = self.browser.call("Page.captureScreenshot", self.session, format="png", clip=clip)
        return base64.b64decode(shot["data"])

    def console(self) -> list[str]:
        """The page's console messages and uncaught exceptions so far, as text."""
        lines = []
        for event in self.browser.events:
            if event.get("sessionId") != self.session:
                continue
            params = event.get("params", {})
            if event.get("method") == "Runtime.consoleAPICalled":
                args = [str(a.get("value", a.get("description", ""))) for a in params["args"]]
                lines.append(f"console.{params['type']}: {' '.join(args)}")
            elif event.get("method") == "Runtime.exceptionThrown":
                details = params["exceptionDetails"]
                lines.append(details.get("exception", {}).get("description") or details["text"])
        return lines

    def close(self) -> None:
        with contextlib.suppress(BrowserError):
            self.browser.call("Target.closeTarget", targetId=self.target)


@contextlib.contextmanager
def page_at(path: Path, browser: Browser | None = None) -> Iterator[Page]:
    """A tab showing the local file ``path`` (a fresh browser unless one is given)."""
    own = browser is None
    browser = browser or Browser()
    try:
        page = browser.new_page()
        try:
            page.goto(Path(path).resolve().as_uri())
            yield page
        finally:
            page.close()
    finally:
        if own:
            browser.close()
