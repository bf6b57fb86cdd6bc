"""``a4wgpu render [SCENE ...] [-o PATH] [--size WxH] [--save-float FILE.npy]``."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from .. import api  # api.render looked up at each call: the one place a test replaces
from ..backends import BACKENDS
from ..bundled import scene_paths
from ..errors import A4Error, DeviceError
from ..io.files import check_writable, output_targets, write_npy, write_png
from . import add_gpu_options, add_scene_options, list_scenes, load, parse_size


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "render", help="render scenes to PNG (default: the bundled scenes into out/)",
        description="Render each SCENE to a linear rgba8 PNG. With no SCENE, renders the "
        "bundled test scenes into out/. Every good scene is rendered; bad ones are reported "
        "and the exit code is 2 at the end.",
    )  # fmt: skip
    p.add_argument(
        "scenes", nargs="*", metavar="SCENE",
        help="scene XML files, folders of them, or bundled scene names (see --list)",
    )  # fmt: skip
    p.add_argument(
        "-o", "--output", metavar="PATH", default="out/",
        help="a .png file (one scene), or a folder: an existing one or a name ending in '/' "
        "(default: out/)",
    )  # fmt: skip
    p.add_argument("--list", action="store_true", help="list the bundled scenes and exit")
    p.add_argument("--size", type=parse_size, default=(800, 600), metavar="WxH",
                   help="image size in pixels (default 800x600)")  # fmt: skip
    p.add_argument(
        "--save-float", metavar="FILE.npy",
        help="also write the float32 H×W×4 image (values before clamping; an rgba32float "
        "target, or rgba16float with --samples 4, the PNG's samples resolved): a .npy file "
        "(one scene), or a folder as for -o",
    )  # fmt: skip
    p.add_argument("--backend", choices=BACKENDS, default="wgsl", help="default: wgsl")
    p.add_argument("--samples", type=int, choices=(1, 4), default=1, help="MSAA sample count")
    add_gpu_options(p)
    add_scene_options(p)
    p.set_defaults(run=run)


def plan_outputs(args: argparse.Namespace, paths: list[Path]) -> tuple[list, list]:
    """(PNG paths, .npy paths or Nones), one per scene, each checked before any rendering."""
    named = bool(args.scenes)
    pngs = output_targets("-o", args.output, paths, ".png", scenes_named=named)
    check_writable(pngs, "-o")
    npys: list = [None] * len(paths)
    if args.save_float:
        npys = output_targets("--save-float", args.save_float, paths, ".npy", scenes_named=named)
        check_writable(npys, "--save-float")
    return pngs, npys


def run(args: argparse.Namespace) -> int:
    if args.list:
        print(list_scenes())
        return 0
    paths = scene_paths(args.scenes)
    pngs, npys = plan_outputs(args, paths)
    width, height = args.size
    failures = 0
    for path, png_path, npy_path in zip(paths, pngs, npys, strict=True):
        try:
            start = time.perf_counter()
            scene = load(path, args)
            image = api.render(scene, (width, height), backend=args.backend,
                           sample_count=args.samples, lod=args.lod)  # fmt: skip
            png = write_png(png_path, image)
            message = f"{png}  ({width}x{height}, {args.backend}"
            if args.save_float:
                # The same samples as the PNG: MSAA resolves only to rgba16float targets.
                target = "rgba16float" if args.samples > 1 else "rgba32float"
                floats = api.render(scene, (width, height), backend=args.backend, lod=args.lod,
                                target_format=target, sample_count=args.samples)  # fmt: skip
                npy = write_npy(npy_path, floats)
                message += f", {target} in {npy}"
            print(f"{message}, {time.perf_counter() - start:.2f} s)")
        except DeviceError:
            raise  # no GPU (or it was lost): the scenes after this one cannot render either
        except A4Error as exc:
            failures += 1
            print(f"a4wgpu: error: {exc}", file=sys.stderr)
    if failures:
        print(f"a4wgpu: {failures} of {len(paths)} scenes failed", file=sys.stderr)
        return 2
    return 0
