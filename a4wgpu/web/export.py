"""Writes the static WebGPU page of a scene (``a4wgpu export``).

Two forms, both opened straight from disk (``file://``) or from any static server, with no
build step: a folder (``index.html`` + ``a4wgpu.js``, the renderer + ``scene.js``, the data +
``images/``, one script per texture image) or one ``.html`` file with every script inlined.
The data travels as scripts — ``scene.js`` sets ``window.A4WGPU_SCENE`` (JSON) and
``window.A4WGPU_DATA`` (the blob of meshes and uniforms, base64); each ``images/N-….js``
calls ``window.A4WGPU_IMAGE(N, base64)`` with one PNG/JPEG file's bytes — not as files
fetched at run time: browsers refuse ``fetch()`` of ``file://`` URLs, and an ``<img>`` of
one is cross-origin there, so WebGPU refuses to copy it.  One script per image lets the page
load, decode and upload them in parallel (and in parallel with its GPU device and pipelines),
where one script holding them all would block the page while the browser reads it.
"""

from __future__ import annotations

import base64
import json
import re
from pathlib import Path
from string import Template
from typing import Any

import numpy as np

from ..errors import ShaderError
from ..io.files import write_text
from ..scene.model import Scene
from .bundle import Bundle, NagaSource, build_bundle
from .tint import Message, WgslModule

PAGE_DIR = Path(__file__).resolve().parent / "page"


def page_file(name: str) -> str:
    """A file of the page's template (``index.html``, ``a4wgpu.js``, ``tint.js``)."""
    return (PAGE_DIR / name).read_text(encoding="utf-8")


def scene_script(bundle: Bundle, source: str, image_files: list[str] | None = None) -> str:
    """``scene.js``: the description and the blob of ``bundle`` as two globals, and where the
    images are: ``image_files`` (scripts beside the page), else inline as base64 strings."""
    description = _readable_json(bundle.description)
    if image_files is None:
        images = ",\n".join(f'  "{_base64(data)}"' for data, _ in bundle.images)
        where = f"window.A4WGPU_IMAGES = [\n{images}\n];\n"
    else:
        where = f"window.A4WGPU_IMAGE_FILES = {json.dumps(image_files)};\n"
    return (
        f"// Written by `a4wgpu export` from {source}: the scene's pipelines (assembled WGSL),\n"
        "// meshes, uniform blocks and textures, described in a4wgpu/web/bundle.py.\n"
        f"window.A4WGPU_SCENE = {description};\n"
        f'window.A4WGPU_DATA = "{bundle.data_base64}";\n' + where
    )


IMAGE_NAME = re.compile(r"\d+-[A-Za-z0-9_.-]*\.js")


def image_file_name(index: int, label: str) -> str:
    """The page-relative name of image ``index``'s script: its number and label, in the
    characters every file system and URL keep."""
    return f"images/{index}-{re.sub(r'[^A-Za-z0-9_.-]+', '-', label).strip('-')}.js"


def image_script(index: int, data: bytes, label: str) -> str:
    """One image's script: its file's bytes handed to the page's loader."""
    return (
        f"// Written by `a4wgpu export`: image {index} of the page, {label}, base64.\n"
        f'window.A4WGPU_IMAGE({index}, "{_base64(data)}");\n'
    )


def _base64(data: bytes) -> str:
    return base64.b64encode(data).decode("ascii")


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


def check_modules(bundle: Bundle, browser: Any) -> str:
    """Compile every module of the page with the browser's WebGPU (Chromium: Tint) and
    return a one-line verdict; the first error or warning is an :class:`A4Error` at the file
    and line a person wrote (the user's shader or the package's chunk)."""
    from .tint import compile_modules

    reports = compile_modules(bundle.modules, browser)
    problems = [m for r in reports for m in r.problems]
    if problems:
        first = problems[0]
        others = len({str(m) for m in problems}) - 1
        more = f" (and {others} more)" if others > 0 else ""
        module = next(r.module for r in reports if first in r.problems)
        source = bundle.naga_sources.get(module.name)
        if source is not None:
            raise naga_tint_error(source, module, first, more)
        raise ShaderError(
            f"{first.kind}: {first.text}{more}; a browser would refuse this page's module "
            f"{module.name}; nothing was written",
            file=first.file,
            line=first.line or None,
            column=first.column or None,
        )
    return f"{len(reports)} module(s) checked by {browser.version} (Tint): no errors, no warnings"


def naga_tint_error(
    source: NagaSource, module: WgslModule, message: Message, more: str = ""
) -> ShaderError:
    """Tint's ``message`` about a module naga made of the GLSL file ``source.file``: its line
    is one of naga's WGSL, not of the GLSL, so the error says so, shows that WGSL line, and
    points at the GLSL function that holds it where there is one."""
    lines = module.code.splitlines()
    row = message.line
    shown = lines[row - 1].strip() if 1 <= row <= len(lines) else ""
    at = f"line {row}:{message.column}" if row else "a line it does not give"
    text = (
        f"{message.kind}: {message.text}{more} — Tint's {message.kind} at {at} of naga's WGSL "
        f"translation of {source.file}, not at a line of the GLSL"
    )
    if shown:
        text += f"; that WGSL line is `{shown}`"
    found = source.function_at(module.code, row) if row else None
    line = None
    if found is not None and found[1] is not None:
        name, line = found
        text += (
            f", in function {name} (line {line} of {source.file} is where it starts); change "
            f"what naga translated so in {name}"
        )
    elif found is not None:
        text += f", in {found[0]}, which a4wgpu adds around your shader (a bug to report)"
    text += f"; a browser would refuse this page's module {module.name}; nothing was written"
    return ShaderError(text, file=source.file, line=line)


def export_page(
    scene: Scene,
    output: str | Path,
    size: tuple[int, int] = (800, 600),
    *,
    backend: str = "wgsl",
    browser: Any | None = None,
) -> Path:
    """Write the page of ``scene`` at ``size`` (width, height) and return the HTML file.

    ``output`` ending in ``.html`` gets one self-contained file; anything else is a folder
    that receives ``index.html``, ``a4wgpu.js``, ``scene.js`` and ``images/`` (each written
    atomically, the page last, so a reader never finds a page without its scripts).
    ``backend`` picks the built-in shaders (:func:`.bundle.build_bundle`).  With a ``browser``
    (:class:`.chromium.Browser`) every module is compiled first (:func:`check_modules`) and
    nothing is written if one fails.
    """
    width, height = size
    bundle = build_bundle(scene, width, height, backend=backend)
    if browser is not None:
        check_modules(bundle, browser)
    return write_page(bundle, scene, output)


def write_page(bundle: Bundle, scene: Scene, output: str | Path) -> Path:
    """Write ``bundle`` as the page of ``scene`` (see :func:`export_page`)."""
    output = Path(output)
    renderer = page_file("a4wgpu.js")
    single = output.suffix.lower() in (".html", ".htm")
    if single:
        data = scene_script(bundle, scene.path.name)
        scripts = _inline(data) + "\n" + _inline(renderer)
        page = output
    else:
        names = [image_file_name(i, label) for i, (_, label) in enumerate(bundle.images)]
        for i, ((image, label), name) in enumerate(zip(bundle.images, names)):
            write_text(output / name, image_script(i, image, label))
        write_text(output / "scene.js", scene_script(bundle, scene.path.name, names))
        write_text(output / "a4wgpu.js", renderer)
        scripts = '<script src="scene.js"></script>\n<script src="a4wgpu.js"></script>'
        page = output / "index.html"
    html = Template(page_file("index.html")).substitute(
        title=_escape(scene.name),
        width=bundle.description["width"],
        height=bundle.description["height"],
        scripts=scripts,
    )
    written = write_text(page, html)
    if not single:  # image scripts of an earlier export into this folder would only mislead
        for old in page_files(written)[3:]:
            if old.relative_to(output).as_posix() not in names:
                old.unlink()
    return written


def page_files(page: Path) -> list[Path]:
    """The files of the exported page ``page``: itself, or a folder's ``index.html``,
    ``a4wgpu.js``, ``scene.js`` and its image scripts."""
    if page.name != "index.html":
        return [page]
    folder = page.parent
    images = sorted(p for p in (folder / "images").glob("*.js") if IMAGE_NAME.fullmatch(p.name))
    return [folder / name for name in ("index.html", "a4wgpu.js", "scene.js")] + images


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
