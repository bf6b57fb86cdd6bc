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
        "and cube maps, and the viewer's camera and exposure keys. Every module is compiled by "
        "Chromium's Tint first when Chromium is found (an error stops the export at your file's "
        "line, exit 2, nothing written). -o DIR writes "
        "DIR/index.html, DIR/a4wgpu.js, DIR/scene.js and DIR/images/ (a script per texture "
        "image); -o FILE.html writes one file. Open it "
        "from disk or any static server; no build step. Needs no GPU to export.",
    )  # fmt: skip
    p.add_argument("scene", metavar="SCENE", help="scene XML file")
    p.add_argument("-o", "--output", required=True, metavar="DIR",
                   help="output folder, or a .html file for a single-file page")  # fmt: skip
    p.add_argument("--size", type=parse_size, default=(800, 600), metavar="WxH",
                   help="canvas size in pixels (default 800x600)")  # fmt: skip
    p.add_argument(
        "--backend", choices=("wgsl", "glsl"), default="wgsl",
        help="the built-in shaders: wgsl/ (default) or glsl_ref/ as naga's WGSL of the glsl "
        "backend's Vulkan GLSL (needs Node.js and naga-wasm); a user's NAME.vert/.frag from "
        "--shader-dir is always taken as GLSL, NAME.wgsl as WGSL",
    )  # fmt: skip
    p.add_argument(
        "--screenshot", metavar="FILE.png",
        help="also open the page in headless Chromium and save its first frame as a PNG "
        "(needs Chromium; proves the page draws)",
    )  # fmt: skip
    add_scene_options(p)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from ..errors import A4Error
    from ..web.bundle import build_bundle
    from ..web.chromium import Browser, BrowserError, find_chromium
    from ..web.export import check_modules, page_files, write_page

    scene = load(args.scene, args)
    width, height = args.size
    bundle = build_bundle(scene, width, height, backend=args.backend)
    try:
        find_chromium()
    except BrowserError as exc:
        if args.screenshot:  # before anything is written
            raise A4Error(f"--screenshot needs Chromium: {exc.detail}") from None
        browser = None
        verdict = (
            f"not checked by a browser's WGSL compiler (Tint): {exc.detail}; "
            "'a4wgpu check-wgsl' and this check need it"
        )
    else:
        browser = Browser()
    try:
        if browser is not None:
            verdict = check_modules(bundle, browser)
        page = write_page(bundle, scene, args.output)
        size = sum(f.stat().st_size for f in page_files(page)) / 1e6
        print(f"WGSL: {verdict}")
        print(f"{page}  ({width}x{height}, {args.backend}, {size:.1f} MB); {open_hint(page)}")
        if args.screenshot:
            from ..io.files import write_png
            from ..web.export import read_page_pixels

            png = write_png(args.screenshot, read_page_pixels(page, browser))
            print(f"{png}  (the page's first frame, drawn by headless Chromium)")
    finally:
        if browser is not None:
            browser.close()
    return 0


def open_hint(page: Path) -> str:
    """How to open the page: a single file from disk (it needs no server); a folder from disk
    or served, with the URL to open."""
    url = page.resolve().as_uri()
    if page.name != "index.html":
        return f"open it in a WebGPU browser: {url} (one file: no server needed)"
    return (f"open it in a WebGPU browser: {url}, or serve the folder: python3 -m http.server "
            f"-d {page.parent} and open http://localhost:8000/")  # fmt: skip
