"""Opening a window: the display is there, glfw is installed and starts, or an ``A4Error`` says
what to do instead (render offscreen, or run under a virtual display)."""

from __future__ import annotations

import os
import warnings
from typing import Any

from ..errors import A4Error

NO_DISPLAY = (
    "no display to open a window on (neither DISPLAY nor WAYLAND_DISPLAY is set). "
    "Render offscreen instead: 'a4wgpu render SCENE -o image.png'; or run the viewer on a "
    "virtual display: 'xvfb-run -a -s \"-screen 0 1024x768x24\" a4wgpu view SCENE'"
)


def glfw_canvas() -> tuple[type, Any]:
    """(RenderCanvas class, loop) of rendercanvas's glfw backend, or an A4Error saying why not.

    The display is checked *before* glfw is imported: rendercanvas.auto (never used here)
    aborts the whole process in C when glfw is installed and there is no display.
    """
    display = os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
    if not display:
        raise A4Error(NO_DISPLAY)
    try:
        import glfw
    except ImportError as exc:
        raise A4Error(
            f"the window needs the glfw package ({exc}); install it with "
            "'pip install glfw' (or pip install 'a4wgpu[window]'), or render offscreen with "
            "'a4wgpu render SCENE'"
        ) from None
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # glfw reports failure as a warning and a False
        ok = glfw.init()
    if not ok:
        raise A4Error(
            f"cannot open the display {display!r} (glfw failed to initialise); check that the "
            "X server or Wayland compositor is running. " + NO_DISPLAY.split(". ", 1)[1]
        )
    from rendercanvas.glfw import RenderCanvas, loop

    return RenderCanvas, loop
