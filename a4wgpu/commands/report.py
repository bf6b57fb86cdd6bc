"""``a4wgpu report [SCENE ...] [-o DIR] [--quick]``: error against run time over quality knobs."""

from __future__ import annotations

import argparse

from ..bundled import scene_paths
from ..errors import A4Error
from ..io.files import check_writable, folder_option
from . import add_scene_options, load


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "report", help="sweep quality knobs: error against a float64 reference vs run time",
        description="For each SCENE (default: the bundled scenes) sweep mesh divisions, render "
        "size, generated-texture size, texture filtering, render-target format, MSAA, backend, "
        "LOD and (with --adapters) the Vulkan adapter, one knob at a time around the scene as "
        "declared, and MSAA x LOD as a grid; "
        "measure each point's error against a supersampled, finely tessellated numpy float64 "
        "reference (whose own uncertainty is given) over all pixels, the interior and the edges "
        "and per object, and its run time (steady median and interquartile range, repeats "
        "interleaved; first frame; cold first frame in a fresh process); write report.md, "
        "report.csv and plots/SCENE.png (RMSE against time, Pareto front marked) into DIR. See "
        "a4wgpu/diagnostics/report.py for the exact reference.",
    )  # fmt: skip
    p.add_argument("scenes", nargs="*", metavar="SCENE", help="scene XML files")
    p.add_argument("-o", "--output", metavar="DIR", default="out/report",
                   help="output folder (default: out/report)")  # fmt: skip
    p.add_argument(
        "--quick", action="store_true",
        help="a tiny sweep of the same shape (160x120, two values per knob, 15 steady frames "
        "a point), under a minute",
    )  # fmt: skip
    p.add_argument(
        "--adapters", metavar="LIST", default="lavapipe",
        help="comma-separated Vulkan adapters, each as --adapter takes it (lavapipe, gpu or "
        "part of an adapter's name): every GPU point runs on the first, and the baseline "
        "again on each of the others (default: lavapipe), e.g. --adapters lavapipe,gpu",
    )  # fmt: skip
    add_scene_options(p)
    p.set_defaults(run=run)


def adapter_list(text: str) -> list[str]:
    """``--adapters``' comma-separated choices, in order, each once."""
    names = [name.strip() for name in text.split(",")]
    if not all(names):
        raise A4Error(
            f"--adapters {text!r}: an empty name in the list; give comma-separated adapters, "
            "each lavapipe, gpu or part of an adapter's name (e.g. --adapters lavapipe,gpu)"
        )
    return list(dict.fromkeys(names))


def run(args: argparse.Namespace) -> int:
    from ..diagnostics.report import run_report

    out = folder_option("-o", args.output)
    check_writable([out / "report.md", out / "plots" / "x.png"], "-o")
    scenes = []
    for path in scene_paths(args.scenes):
        scene = load(path, args)
        scenes.append(scene)
    report = run_report(scenes, out, quick=args.quick, adapters=adapter_list(args.adapters))
    points = len(report.results)
    skipped = [r for r in report.results if not r.ok]
    print(f"{points} points over {len(scenes)} scenes in {report.seconds:.1f} s"
          + (f" ({len(skipped)} skipped, see the notes)" if skipped else ""))  # fmt: skip
    for path in report.files:
        print(f"  {path}")
    if not any(p.suffix == ".png" for p in report.files):
        print("  (no plots: install matplotlib, e.g. pip install 'a4wgpu[report]')")
    return 0
