"""Steady and first-frame times of the bundled scenes, as ratios to the raw floor and to an empty
scene measured in the same run (never asserted in tests: machines are shared and noisy).

    .venv/bin/python benchmarks/frame_times.py [--size 800x600] [--frames 30] [--repeats 3]
                                               [--adapter lavapipe|gpu|NAME] [--lod declared|auto]
                                               [SCENE ...]

Floor: a raw wgpu-py clear + read-back of the target (benchmarks/floor.py).  Empty: a4wgpu's
frame of a scene with a camera and no objects.  Steady: median of N frames of a prepared scene,
submit + read-back into numpy included.  First frame: a fresh ``python -m a4wgpu render SCENE
-o tmp.png`` process, start to PNG written, median of ``--repeats`` after one untimed run (warm
bytecode and Mesa shader caches, as on a user's second run).
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from floor import RawClear, median_time  # noqa: E402

from a4wgpu.backends.device import get_device, set_adapter  # noqa: E402
from a4wgpu.backends.gpu import renderer  # noqa: E402
from a4wgpu.bundled import scene_paths  # noqa: E402
from a4wgpu.commands import parse_size  # noqa: E402
from a4wgpu.resources.lod import LOD_MODES  # noqa: E402
from a4wgpu.scene.parser import load_scene  # noqa: E402

EMPTY_SCENE = """<scene><object><name>Camera</name><data type="SceneCamera">
<translation>0 0 10</translation></data></object></scene>"""


def first_frame(scene_path: Path, size, args) -> float:
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [sys.executable, "-m", "a4wgpu", "render", str(scene_path), "-o", f"{tmp}/x.png",
               "--size", f"{size[0]}x{size[1]}", "--backend", args.backend, "--adapter",
               args.adapter, "--lod", args.lod]  # fmt: skip

        def once() -> float:
            start = time.perf_counter()
            subprocess.run(cmd, check=True, cwd=ROOT, env=env, stdout=subprocess.DEVNULL)
            return time.perf_counter() - start

        once()  # untimed: caches warm
        return statistics.median(once() for _ in range(args.repeats))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("scenes", nargs="*")
    parser.add_argument("--size", type=parse_size, default=(800, 600))
    parser.add_argument("--frames", type=int, default=30)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--backend", default="wgsl")
    parser.add_argument("--adapter", default="lavapipe")
    parser.add_argument("--lod", default="declared", choices=LOD_MODES)
    args = parser.parse_args()
    paths = scene_paths(args.scenes)  # file names, bare bundled names, or all bundled
    set_adapter(args.adapter)
    device = get_device()
    gpu = renderer()

    with tempfile.TemporaryDirectory() as tmp:
        empty_path = Path(tmp) / "Empty.xml"
        empty_path.write_text(EMPTY_SCENE)
        empty = gpu.prepare(load_scene(empty_path), *args.size, backend=args.backend)
        floor = RawClear(device, *args.size)
        # alternate so that drift on a shared machine hits both alike
        f_runs, e_runs = [], []
        for _ in range(5):
            f_runs.append(median_time(floor.frame, args.frames))
            e_runs.append(median_time(empty.render, args.frames))
        base, empty_t = statistics.median(f_runs), statistics.median(e_runs)
        empty_first = first_frame(empty_path, args.size, args)

    w, h = args.size
    print(f"{w}x{h} on {device.adapter.info.get('device', '?')} ({args.adapter}), backend "
          f"{args.backend}, --lod {args.lod}; steady = median of {args.frames} frames, first "
          f"frame = median of {args.repeats} fresh processes; load average "
          f"{os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")  # fmt: skip
    print(f"floor (raw clear + read-back): {base * 1e3:.3f} ms")
    print(f"empty scene: steady {empty_t * 1e3:.3f} ms ({empty_t / base:.2f}× floor), first "
          f"frame {empty_first:.2f} s")  # fmt: skip
    print(f"{'scene':28s} {'triangles':>9s} {'steady ms':>10s} {'× floor':>8s} {'first s':>8s}")
    for path in paths:
        scene = load_scene(path)
        frame = gpu.prepare(scene, *args.size, backend=args.backend, lod=args.lod)
        s = median_time(frame.render, args.frames)
        tris = sum(d.index_count // 3 for d in frame.draws)
        f = first_frame(path, args.size, args)
        print(f"{path.stem:28s} {tris:9d} {s * 1e3:10.2f} {s / base:8.2f} {f:8.2f}")


if __name__ == "__main__":
    main()
