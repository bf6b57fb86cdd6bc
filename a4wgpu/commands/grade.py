"""``a4wgpu grade SUBMISSIONS/ -o REPORT/ [--scenes …] [--normal-space object|tangent|either]
[--size WxH] [--workers N] [--scheduler tcp://HOST:PORT] [--resume] [--asset-path DIR]``."""

from __future__ import annotations

import argparse
import os
import signal
import sys

from . import add_scene_options, parse_size
from .compare import parse_tolerance


def _positive(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = -1.0
    if not value > 0:
        raise argparse.ArgumentTypeError(f"expected a positive number, got {text!r}")
    return value


def _workers(text: str) -> int:
    if not text.isdigit() or int(text) < 1:
        raise argparse.ArgumentTypeError(f"expected a whole number ≥ 1, got {text!r}")
    return int(text)


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "grade", help="grade a class: every submission's shaders against the package's own",
        description="Every sub-folder of SUBMISSIONS is one submission. Each course shader pair "
        "in it (CookTorrance, ReflectionMap, Environment, NormalMapped, DispMapped, Phong: "
        "NAME.vert + NAME.frag) is translated, compiled and rendered on every scene whose "
        "materials use that type, in place of the built-in shader, and compared with the "
        "package's own shader on the same scene. A SUBMISSIONS folder that holds shader files "
        "itself is graded as one submission. REPORT/ gets index.html, results.csv (one row per "
        "submission × shader), scenes.csv and results.json, written as results arrive.",
    )  # fmt: skip
    p.add_argument("submissions", metavar="SUBMISSIONS", help="folder of submission folders")
    p.add_argument("-o", "--output", required=True, metavar="REPORT", help="report folder")
    p.add_argument("--scenes", nargs="+", metavar="SCENE",
                   help="scene files, folders of them or bundled scene names, as render takes; "
                   "'grading' (the default: the bundled grading scenes, which see every term "
                   "of every course shader) or 'course' (the course's own scenes)")  # fmt: skip
    p.add_argument("--normal-space", choices=("object", "tangent", "either"), default="object",
                   help="the normal-map convention NormalMapped is held to: object (the "
                   "handout's, default), tangent (the course's own earthNormalMap_1k.png), or "
                   "either; a submission that matches the other one gets that verdict")  # fmt: skip
    p.add_argument("--size", type=parse_size, default=(160, 120), metavar="WxH",
                   help="render size (default 160x120)")  # fmt: skip
    p.add_argument("--workers", type=_workers, metavar="N",
                   help="local worker processes (default: the core count)")  # fmt: skip
    p.add_argument(
        "--scheduler", metavar="tcp://HOST:PORT",
        help="run the renders on this Dask distributed scheduler's workers instead (needs "
        "pip install 'a4wgpu[cluster]' here and on every worker)",
    )  # fmt: skip
    p.add_argument("--resume", action="store_true",
                   help="continue an interrupted run into the same REPORT")  # fmt: skip
    p.add_argument("--time-limit", type=_positive, default=60.0, metavar="SECONDS",
                   help="per render; a render past it is 'timed out' (default 60)")  # fmt: skip
    p.add_argument("--tolerance", type=parse_tolerance, default=4 / 255, metavar="T",
                   help="largest max abs difference graded 'ok' (default 4/255)")  # fmt: skip
    p.add_argument("-q", "--quiet", action="store_true", help="no line per result")
    p.add_argument(
        "--pages", action="store_true",
        help="also write REPORT/pages/SUBMISSION/SCENE.html: each scene drawn with the "
        "submission's shaders as a one-file WebGPU page (as 'export --backend glsl')",
    )  # fmt: skip
    add_scene_options(p, shader_dir=False)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from ..grading import grade

    def progress(line: str) -> None:
        if not args.quiet:
            print(line, flush=True)

    def terminate(signum: int, frame: object) -> None:
        raise KeyboardInterrupt  # SIGTERM as Ctrl-C: the sandboxes are killed, REPORT/ kept

    previous = signal.signal(signal.SIGTERM, terminate)
    try:
        summary = grade(
            args.submissions, args.output, scenes=args.scenes, size=args.size,
            workers=args.workers, scheduler=args.scheduler, resume=args.resume,
            time_limit=args.time_limit, tolerance=args.tolerance, progress=progress,
            normal_space=args.normal_space, asset_path=args.asset_path,
        )  # fmt: skip
    except KeyboardInterrupt:
        print(f"a4wgpu: interrupted; the results that arrived are in {args.output} — run the "
              "same command with --resume to go on", file=sys.stderr)  # fmt: skip
        return 130
    finally:
        signal.signal(signal.SIGTERM, previous)
    if args.pages:
        pages = _write_pages(args)
        print(f"pages: {len(pages)} written under {os.path.join(args.output, 'pages')}")
    counts = ", ".join(f"{n} {v}" for v, n in sorted(summary["verdicts"].items()))
    rate = summary["ran"] / summary["seconds"] if summary["seconds"] > 0 else 0.0
    print(f"graded: {counts}; {summary['ran']} renders in {summary['seconds']:.1f} s "
          f"({rate:.2f}/s); report: {os.path.join(args.output, 'index.html')}")  # fmt: skip
    sys.stdout.flush()
    return 0


def _write_pages(args: argparse.Namespace) -> list[str]:
    """The web page of every scene a submission's shaders draw (pairs that were refused, or
    pages naga cannot make, are left out: the report says why)."""
    import tempfile
    from pathlib import Path

    from ..errors import A4Error
    from ..grading import scene_table
    from ..grading.report import slug
    from ..grading.submissions import find_submissions
    from ..grading.tasks import scene_path
    from ..scene.parser import load_scene
    from ..web.export import export_page

    written = []
    table = scene_table(args.scenes)
    for sub in find_submissions(Path(args.submissions)):
        pairs = [p for p in sub.pairs if not p.error and not p.missing]
        with tempfile.TemporaryDirectory(prefix="a4pages-") as tmp:
            for pair in pairs:
                (Path(tmp) / f"{pair.shader}.vert").write_text(pair.vert, encoding="utf-8")
                (Path(tmp) / f"{pair.shader}.frag").write_text(pair.frag, encoding="utf-8")
            for name, ref, types in table:
                if not types & {p.shader for p in pairs}:
                    continue
                out = Path(args.output) / "pages" / slug(sub.name) / f"{name}.html"
                try:
                    scene = load_scene(scene_path(ref), shader_dir=tmp)
                    written.append(str(export_page(scene, out, args.size, backend="glsl")))
                except A4Error as exc:
                    print(f"a4wgpu: note: no page of {name} for {sub.name}: {exc.detail}")
    return written
