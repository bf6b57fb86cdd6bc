"""``a4wgpu render [SCENE ...] [-o PATH] [--size WxH] [--save-float FILE.npy]``."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from ..backends import BACKENDS
from ..errors import A4Error, DeviceError
from ..outputs.files import write_npy, write_png
from ..render import render
from . import add_gpu_options, add_scene_options, load, parse_size, scene_paths


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "render", help="render scenes to PNG (default: the bundled scenes into out/)",
        description="Render each SCENE to a linear rgba8 PNG. With no SCENE, renders the "
        "bundled test scenes into out/. Every good scene is rendered; bad ones are reported "
        "and the exit code is 2 at the end.",
    )  # fmt: skip
    p.add_argument("scenes", nargs="*", metavar="SCENE", help="scene XML files")
    p.add_argument(
        "-o", "--output", metavar="PATH", default="out",
        help="output folder, or a .png file when rendering one scene (default: out/)",
    )  # fmt: skip
    p.add_argument("--size", type=parse_size, default=(800, 600), metavar="WxH",
                   help="image size in pixels (default 800x600)")  # fmt: skip
    p.add_argument(
        "--save-float", metavar="FILE.npy",
        help="also write the float32 H×W×4 image (rgba32float target, values before clamping); "
        "with several scenes, a folder",
    )  # fmt: skip
    p.add_argument("--backend", choices=BACKENDS, default="wgsl", help="default: wgsl")
    p.add_argument("--samples", type=int, choices=(1, 4), default=1, help="MSAA sample count")
    add_gpu_options(p)
    add_scene_options(p)
    p.set_defaults(run=run)


def _output_for(args: argparse.Namespace, scene_path: Path, count: int) -> Path:
    out = Path(args.output)
    if out.suffix.lower() == ".png":
        if count > 1:
            raise A4Error(f"-o {out} names one PNG file, but {count} scenes were given; "
                          "give a folder instead")  # fmt: skip
        return out
    return out / f"{scene_path.stem}.png"


def _float_output_for(args: argparse.Namespace, scene_path: Path, count: int) -> Path:
    out = Path(args.save_float)
    if count == 1 and out.suffix.lower() == ".npy":
        return out
    return out / f"{scene_path.stem}.npy"


def run(args: argparse.Namespace) -> int:
    paths = scene_paths(args.scenes)
    width, height = args.size
    failures = 0
    for path in paths:
        try:
            start = time.perf_counter()
            scene = load(path, args)
            for warning in scene.warnings:
                print(f"a4wgpu: warning: {path}: {warning}", file=sys.stderr)
            image = render(scene, (width, height), backend=args.backend,
                           sample_count=args.samples, lod=args.lod)  # fmt: skip
            png = write_png(_output_for(args, path, len(paths)), image)
            message = f"{png}  ({width}x{height}, {args.backend}"
            if args.save_float:
                floats = render(scene, (width, height), backend=args.backend,
                                target_format="rgba32float", lod=args.lod)  # fmt: skip
                npy = write_npy(_float_output_for(args, path, len(paths)), floats)
                message += f", float32 in {npy}"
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
