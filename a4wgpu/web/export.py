"""Writes the static WebGPU page of a scene (``a4wgpu export``).

Two forms, both opened straight from disk (``file://``) or from any static server, with no
build step: a folder (``index.html`` + ``a4wgpu.js``, the renderer + ``scene.js``, the data)
or one ``.html`` file with both scripts inlined.  The data travels as a script that sets
``window.A4WGPU_SCENE`` (JSON) and ``window.A4WGPU_DATA`` (the blob, base64), not as files
fetched at run time: browsers refuse ``fetch()`` of ``file://`` URLs.
"""

from __future__ import annotations

import base64
import json
from pathlib import Path
from string import Template
from typing import Any

import numpy as np

from ..io.files import write_text
from ..scene.model import Scene
from .bundle import Bundle, build_bundle

PAGE_DIR = Path(__file__).resolve().parent / "page"


def page_file(name: str) -> str:
    """A file of the page's template (``index.html``, ``a4wgpu.js``, ``tint.js``)."""
    return (PAGE_DIR / name).read_text(encoding="utf-8")


def scene_script(bundle: Bundle, source: str) -> str:
    """``scene.js``: the description and the blob of ``bundle`` as two globals."""
    description = _readable_json(bundle.description)
    return (
        f"// Written by `a4wgpu export` from {source}: the scene's pipelines (assembled WGSL),\n"
        "// meshes, uniform blocks and textures, described in a4wgpu/web/bundle.py.\n"
        f"window.A4WGPU_SCENE = {description};\n"
        f'window.A4WGPU_DATA = "{bundle.data_base64}";\n'
    )


def _readable_json(value: dict[str, Any]) -> str:
    """JSON with a line per top-level key and per element of a list of objects (pipelines,
    textures, draws), each compact: readable in a diff, and short."""
    lines = []
    for key, item in value.items():
        if isinstance(item, list) and item and isinstance(item[0], dict):
            body = ",\n".join(f"  {json.dumps(x, ensure_ascii=False)}" for x in item)
            text = f"[\n{body}\n ]"
        else:
            text = json.dumps(item, ensure_ascii=False)
        lines.append(f" {json.dumps(key)}: {text}")
    return "{\n" + ",\n".join(lines) + "\n}"


def _inline(script: str) -> str:
    # "</script" inside an inline script would end it; "<\/" is the same string in JS.
    return "<script>\n" + script.replace("</", "<\\/") + "</script>"


def export_page(scene: Scene, output: str | Path, size: tuple[int, int] = (800, 600)) -> Path:
    """Write the page of ``scene`` at ``size`` (width, height) and return the HTML file.

    ``output`` ending in ``.html`` gets one self-contained file; anything else is a folder
    that receives ``index.html``, ``a4wgpu.js`` and ``scene.js`` (each written atomically,
    the page last, so a reader never finds a page without its scripts).
    """
    width, height = size
    bundle = build_bundle(scene, width, height)
    output = Path(output)
    data = scene_script(bundle, scene.path.name)
    renderer = page_file("a4wgpu.js")
    single = output.suffix.lower() in (".html", ".htm")
    if single:
        scripts = _inline(data) + "\n" + _inline(renderer)
        page = output
    else:
        write_text(output / "scene.js", data)
        write_text(output / "a4wgpu.js", renderer)
        scripts = '<script src="scene.js"></script>\n<script src="a4wgpu.js"></script>'
        page = output / "index.html"
    html = Template(page_file("index.html")).substitute(
        title=_escape(scene.name), width=width, height=height, scripts=scripts
    )
    return write_text(page, html)


def read_page_pixels(html: Path, browser: Any | None = None) -> np.ndarray:
    """Open the exported page in headless Chromium and return its first frame: (H, W, 4)
    uint8, row 0 at the top, read back by ``window.a4wgpu.readPixels()`` (a screenshot of the
    window would not show a WebGPU canvas in headless mode)."""
    from .chromium import BrowserError, page_at

    with page_at(html, browser) as page:
        try:
            page.evaluate("window.a4wgpu.ready")
        except BrowserError as exc:
            raise BrowserError(f"the page did not draw ({exc.detail})", file=html) from None
        got = page.evaluate("window.a4wgpu.readPixels()")
    pixels = np.frombuffer(base64.b64decode(got["data"]), np.uint8)
    return pixels.reshape(got["height"], got["width"], 4).copy()


def _escape(text: str) -> str:
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
