"""Grading throughput: renders per second with 1 and 2 local workers and a 2-worker Dask
LocalCluster, on the same synthetic class, and the projected time for a class of 300.

    .venv/bin/python benchmarks/grade_throughput.py [--submissions 6] [--size 160x120]
        [--project 300] [--workers-for-projection 8 32] [--scenes course|grading]

The class is N correct submissions of all six course shaders (the reference GLSL, each copy
made distinct by a comment so nothing is shared between submissions: every task translates,
compiles and builds its pipeline afresh, as a real class does), graded on the course's bundled
scenes (7 renders per submission; ``--scenes grading``: the grading set, ``grade``'s
default).  Each figure is the whole ``grade`` run — sandbox start, reference
renders, report writing included — divided into renders; the 1-worker local run is the
baseline of the ratios.  Never asserted anywhere: machines are shared and noisy.
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from a4wgpu.commands import parse_size  # noqa: E402
from a4wgpu.grading import grade  # noqa: E402
from a4wgpu.grading.submissions import COURSE_SHADERS  # noqa: E402


def make_class(root: Path, n: int) -> None:
    for i in range(n):
        for shader in COURSE_SHADERS:
            for ext in ("vert", "frag"):
                text = (ROOT / "glsl_ref" / f"{shader}.{ext}").read_text()
                folder = root / f"student{i:03d}"
                folder.mkdir(parents=True, exist_ok=True)
                (folder / f"{shader}.{ext}").write_text(text + f"\n// student {i}\n")


def run(klass: Path, out: Path, size: tuple[int, int], **kw) -> tuple[float, int]:
    shutil.rmtree(out, ignore_errors=True)
    summary = grade(klass, out, size=size, **kw)
    assert set(summary["verdicts"]) == {"ok"}, summary["verdicts"]
    return summary["ran"] / summary["seconds"], summary["ran"]


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--submissions", type=int, default=6)
    p.add_argument("--size", type=parse_size, default=(160, 120))
    p.add_argument("--project", type=int, default=300, help="class size to project")
    p.add_argument("--workers-for-projection", type=int, nargs="+", default=[8, 32])
    p.add_argument("--scenes", choices=("course", "grading"), default="course")
    args = p.parse_args()
    folder = ROOT / "scenes" / ("grading" if args.scenes == "grading" else "")
    scenes = sorted(folder.glob("*.xml"))  # file paths: what every version of grade takes
    load_before = os.getloadavg()[0]
    with tempfile.TemporaryDirectory() as tmp:
        klass = Path(tmp) / "class"
        make_class(klass, args.submissions)
        rates = {}
        for workers in (1, 2):
            rates[f"local {workers}"], renders = run(
                klass, Path(tmp) / f"local{workers}", args.size, workers=workers, scenes=scenes
            )
        from distributed import LocalCluster

        with LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
        ) as cluster:
            rates["LocalCluster 2"], _ = run(
                klass,
                Path(tmp) / "dask",
                args.size,
                scheduler=cluster.scheduler_address,
                scenes=scenes,
            )
    base = rates["local 1"]
    w, h = args.size
    each = renders // args.submissions  # every shader on each bundled scene that uses it
    print(f"{args.submissions} submissions x {each} renders ({args.scenes} scenes) = {renders} "
          f"renders at {w}x{h}, "
          f"{os.cpu_count()} cores, load average {load_before:.1f} before, "
          f"{os.getloadavg()[0]:.1f} after (other work skews the ratios)")  # fmt: skip
    print(f"{'runner':<16} {'renders/s':>10} {'vs 1 worker':>12}")
    for name, rate in rates.items():
        print(f"{name:<16} {rate:>10.2f} {rate / base:>11.2f}x")
    total = args.project * renders / args.submissions
    print(f"\nprojected for {args.project} submissions ({total:.0f} renders):")
    print(f"  this machine, 2 local workers: {total / rates['local 2'] / 60:.1f} min")
    per_worker = rates["LocalCluster 2"] / 2  # a cluster worker's share, overheads included
    for n in args.workers_for_projection:
        print(f"  {n} cluster workers at that rate each: {total / (per_worker * n) / 60:.1f} min")
    return 0


if __name__ == "__main__":
    sys.exit(main())
