"""``a4wgpu view SCENE [--size WxH] [--backend B]``: a live preview window."""

from __future__ import annotations

import argparse

from ..backends import GPU_BACKENDS
from ..io.files import check_writable, folder_option
from . import add_gpu_options, add_scene_options, one_scene, parse_size


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "view", help="open SCENE in a window with camera controls and live shader reload",
        description="Show SCENE in a window drawn by the same renderer as 'a4wgpu render'. "
        "Keys: W/S/A/D/Space/Shift move, arrows and Q/E turn, left drag rotates, O orbit, "
        "F fly, scroll zooms, B backend, L level of detail, +/- exposure, R reset, P screenshot, "
        "H help. Saving a "
        "shader or the scene rebuilds the next frame. Needs a display (X11 or Wayland).",
    )  # fmt: skip
    p.add_argument("scene", metavar="SCENE", help="scene XML file or bundled scene name")
    p.add_argument("--size", type=parse_size, default=(800, 600), metavar="WxH",
                   help="window size in pixels (default 800x600)")  # fmt: skip
    p.add_argument("--backend", choices=GPU_BACKENDS, default="wgsl", help="default: wgsl")
    p.add_argument("--screenshot-dir", metavar="DIR", default=".",
                   help="where P saves PNG screenshots (default: the current folder)")  # fmt: skip
    add_gpu_options(p, lod="auto")
    add_scene_options(p)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    # The screenshot folder is checked before the window opens, not when P is pressed.
    shots = folder_option("--screenshot-dir", args.screenshot_dir)
    check_writable([shots / "screenshot.png"], "--screenshot-dir")
    # Imported here so that 'a4wgpu render' never loads glfw.
    from ..viewer.window import Viewer

    viewer = Viewer(
        one_scene(args.scene), size=args.size, backend=args.backend, asset_path=args.asset_path,
        shader_dir=args.shader_dir, screenshot_dir=args.screenshot_dir, lod=args.lod,
    )  # fmt: skip
    viewer.run()
    return 0
