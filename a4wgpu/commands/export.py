"""``a4wgpu export SCENE -o DIR [--size WxH]``: a static WebGPU page of a scene."""

from __future__ import annotations

import argparse
from pathlib import Path

from . import add_scene_options, load, parse_size


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "export", help="write a static web page that draws SCENE with WebGPU",
        description="Write a self-contained static page that draws SCENE in any WebGPU "
        "browser with the offscreen renderer's WGSL modules, uniform layout, meshes, textures "
        "and cube maps, and the viewer's camera and exposure keys. -o DIR writes "
        "DIR/index.html, DIR/a4wgpu.js and DIR/scene.js; -o FILE.html writes one file. Open it "
        "from disk or any static server; no build step. Needs no GPU or browser to export.",
    )  # fmt: skip
    p.add_argument("scene", metavar="SCENE", help="scene XML file")
    p.add_argument("-o", "--output", required=True, metavar="DIR",
                   help="output folder, or a .html file for a single-file page")  # fmt: skip
    p.add_argument("--size", type=parse_size, default=(800, 600), metavar="WxH",
                   help="canvas size in pixels (default 800x600)")  # fmt: skip
    p.add_argument(
        "--screenshot", metavar="FILE.png",
        help="also open the page in headless Chromium and save its first frame as a PNG "
        "(needs Chromium; proves the page draws)",
    )  # fmt: skip
    add_scene_options(p)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from ..web.export import export_page

    scene = load(args.scene, args)
    page = export_page(scene, args.output, args.size)
    size = sum(f.stat().st_size for f in _written(page)) / 1e6
    width, height = args.size
    print(f"{page}  ({width}x{height}, {size:.1f} MB); {open_hint(page)}")
    if args.screenshot:
        from ..io.files import write_png
        from ..web.export import read_page_pixels

        png = write_png(args.screenshot, read_page_pixels(page))
        print(f"{png}  (the page's first frame, drawn by headless Chromium)")
    return 0


def open_hint(page: Path) -> str:
    """How to open the page: a single file from disk (it needs no server); a folder from disk
    or served, with the URL to open."""
    url = page.resolve().as_uri()
    if page.name != "index.html":
        return f"open it in a WebGPU browser: {url} (one file: no server needed)"
    return (f"open it in a WebGPU browser: {url}, or serve the folder: python3 -m http.server "
            f"-d {page.parent} and open http://localhost:8000/")  # fmt: skip


def _written(page: Path) -> list[Path]:
    if page.name != "index.html":
        return [page]
    return [page.parent / name for name in ("index.html", "a4wgpu.js", "scene.js")]
