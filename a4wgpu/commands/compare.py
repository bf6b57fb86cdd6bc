"""``a4wgpu compare [SCENE ...] [--backends wgsl,glsl] [--diff DIR] [--tolerance T]``."""

from __future__ import annotations

import argparse
import functools
import re
import sys
from typing import TYPE_CHECKING, Any

from ..backends import BACKENDS
from ..errors import A4Error
from ..outputs.compare import (
    ONE_LEVEL,
    compare_renders,
    diff_image,
    format_table,
    render_backend,
)
from ..outputs.files import write_png
from . import add_gpu_options, add_scene_options, load, parse_size, scene_paths

if TYPE_CHECKING:
    import numpy as np

    from ..scene.model import Scene

EXIT_OVER_TOLERANCE = 1


def parse_backends(text: str) -> list[str]:
    """``wgsl,glsl,numpy`` → the names, each a known backend, at least two, no repeats."""
    names = [n.strip() for n in text.split(",") if n.strip()]
    unknown = [n for n in names if n not in BACKENDS]
    if unknown:
        raise argparse.ArgumentTypeError(
            f"unknown backend {unknown[0]!r}; choose from {', '.join(BACKENDS)}"
        )
    if len(names) < 2 or len(set(names)) != len(names):
        raise argparse.ArgumentTypeError(
            f"give two or more different backends separated by commas, got {text!r}"
        )
    return names


def parse_tolerance(text: str) -> float:
    """``1/255``, ``2/255`` or a float such as ``0.004`` (in [0, 1] units)."""
    m = re.fullmatch(r"\s*(\d+(?:\.\d*)?)\s*/\s*255\s*", text)
    try:
        value = float(m.group(1)) / 255.0 if m else float(text)
    except ValueError:
        value = -1.0
    if not value >= 0.0:
        raise argparse.ArgumentTypeError(
            f"expected a tolerance such as 1/255 or 0.004, got {text!r}"
        )
    return value


def _render(scene: Scene, size: tuple[int, int], **kwargs: Any) -> np.ndarray:
    from ..render import render  # looked up at each call, as render_backend does

    return render(scene, size, **kwargs)


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "compare", help="render scenes through several backends and measure the differences",
        description="Render each SCENE (default: the bundled scenes) through each backend and "
        "print, per pair, the max abs difference, RMSE and share of pixels off by more than "
        "1/255 on rgba8, and the max difference of rgba32float renders, on the pixels both "
        "backends cover (a pixel is covered where it does not change with the background "
        "colour). Exit code 1 when a pair's max abs difference exceeds --tolerance.",
    )  # fmt: skip
    p.add_argument("scenes", nargs="*", metavar="SCENE", help="scene XML files")
    p.add_argument(
        "--backends", type=parse_backends, default=["wgsl", "glsl"], metavar="A,B[,C]",
        help=f"backends to compare, comma-separated, from {', '.join(BACKENDS)} "
        "(default: wgsl,glsl)",
    )  # fmt: skip
    p.add_argument(
        "--diff", metavar="DIR",
        help="write amplified diff images DIR/SCENE_A_vs_B.png (×32: one level shows as "
        "32/255; magenta where only one backend drew)",
    )  # fmt: skip
    p.add_argument(
        "--tolerance", type=parse_tolerance, default=ONE_LEVEL, metavar="T",
        help="largest allowed rgba8 max abs difference, e.g. 1/255 (default) or 0.01",
    )  # fmt: skip
    p.add_argument("--size", type=parse_size, default=(400, 300), metavar="WxH",
                   help="render size (default 400x300)")  # fmt: skip
    add_gpu_options(p)
    add_scene_options(p)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    paths = scene_paths(args.scenes)
    rows = []
    failures = 0
    timings = []
    for path in paths:
        try:
            scene = load(path, args)
            with_lod = functools.partial(_render, lod=args.lod)
            renders = [render_backend(scene, args.size, b, with_lod) for b in args.backends]
        except A4Error as exc:
            failures += 1
            print(f"a4wgpu: error: {exc}", file=sys.stderr)
            continue
        timings.append((path.stem, renders))
        for metrics in compare_renders(renders):
            rows.append((path.stem, metrics))
            if args.diff:
                a = next(r for r in renders if r.backend == metrics.a)
                b = next(r for r in renders if r.backend == metrics.b)
                write_png(f"{args.diff}/{path.stem}_{a.backend}_vs_{b.backend}.png",
                          diff_image(a, b))  # fmt: skip
    width, height = args.size
    print(f"{width}x{height}, tolerance {args.tolerance * 255:g}/255 on rgba8")
    print(format_table(rows, args.tolerance))
    if timings:
        print(
            "time for the three renders of each backend (the first backend of a scene also "
            "pays texture generation and decoding; every backend its pipeline builds):"
        )
    for scene, renders in timings:
        times = ", ".join(f"{r.backend} {r.seconds:.2f} s" for r in renders)
        print(f"  {scene}: {times}")
    if failures:
        print(f"a4wgpu: {failures} of {len(paths)} scenes failed", file=sys.stderr)
        return 2
    over = [f"{scene} ({m.pair})" for scene, m in rows if m.exceeds(args.tolerance)]
    if over:
        print(f"over tolerance: {', '.join(over)}", file=sys.stderr)
        return EXIT_OVER_TOLERANCE
    return 0
