"""numpy float64 backend time per scene against the WGSL backend, in the same run.

    .venv/bin/python benchmarks/numpy_vs_wgsl.py [--size 800x600] [--frames 5] [SCENE ...]

For each scene: the WGSL steady frame (median of N frames of a prepared scene: submit, draw,
readback) and the numpy frame (median of N renders with meshes and textures already built:
vertex stage, clipping, rasterisation, shading, output conversion), both to rgba8unorm, and
the ratio numpy / WGSL.  Also the WGSL ``render()`` call as a user makes it (prepare + draw +
readback, caches warm).  Never asserted anywhere: machines are shared and noisy.
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

import floor  # noqa: E402  (the benchmarks' one median_time)

from a4wgpu.api import render  # noqa: E402
from a4wgpu.backends.gpu import renderer  # noqa: E402
from a4wgpu.backends.numpy import render_float, render_numpy  # noqa: E402
from a4wgpu.commands import bundled_scenes, parse_size  # noqa: E402
from a4wgpu.scene.parser import load_scene  # noqa: E402


def median_time(fn, frames: int) -> float:
    # one warm-up call: JIT, mesh and texture generation are not part of a frame
    return floor.median_time(fn, frames, warmup=1)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scenes", nargs="*")
    ap.add_argument("--size", type=parse_size, default=(800, 600))
    ap.add_argument("--frames", type=int, default=5)
    args = ap.parse_args()
    paths = [Path(p) for p in args.scenes] or bundled_scenes()
    w, h = args.size
    print(f"{w}x{h}, median of {args.frames} frames, rgba8unorm")
    print(f"{'scene':28s} {'wgsl frame':>11s} {'wgsl render()':>14s} {'numpy':>9s} "
          f"{'numpy/wgsl':>11s} {'triangles':>10s} {'fragments':>10s}")  # fmt: skip
    ratios = []
    for path in paths:
        scene = load_scene(path)
        frame = renderer().prepare(scene, w, h)
        t_gpu = median_time(frame.render, args.frames)
        t_call = median_time(lambda scene=scene: render(scene, (w, h)), args.frames)
        t_np = median_time(lambda scene=scene: render_numpy(scene, w, h), args.frames)
        stats = render_float(scene, w, h)
        ratios.append(t_np / t_gpu)
        print(f"{path.stem:28s} {t_gpu * 1e3:9.1f}ms {t_call * 1e3:12.1f}ms {t_np * 1e3:7.0f}ms "
              f"{t_np / t_gpu:10.1f}x {stats.triangles:10d} {stats.covered:10d}")  # fmt: skip
    print(f"geometric mean numpy/wgsl: {statistics.geometric_mean(ratios):.1f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
