"""Pipeline build time per shader, WGSL against GLSL, and steady frame times of both backends
on the same scene, in one run (never asserted in tests: machines are shared and noisy).

    .venv/bin/python benchmarks/pipeline_build.py [--size 400x300] [--frames 60] [--repeats 3]
                                                  [--scene S]

Build = source (WGSL assembly, or GLSL 1.20 → 450 translation) + naga (shader modules) +
``create_render_pipeline`` + the first draw of one object with that pipeline (lavapipe compiles
the shaders with LLVM at the first draw).  Every bundled material's variant is built cold: the
renderer's pipeline cache and the translation cache are emptied first, Mesa's on-disk shader
cache is off, and a warm-up pass at another target format has already paid the once-per-process
costs (device, LLVM start-up, mesh and texture uploads), so both backends start level.  The two
backends alternate shader by shader so that drift hits both alike; each build is repeated
``--repeats`` times (cold each time) and the median is reported.

Steady frame: median over N frames of the prepared scene, submit + readback included, the two
backends alternating frame by frame.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import statistics
import sys
import time
from pathlib import Path

os.environ.setdefault("MESA_SHADER_CACHE_DISABLE", "true")  # cold builds every time

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from a4wgpu.backends import glsl as glsl_backend  # noqa: E402
from a4wgpu.backends import shader_backend  # noqa: E402
from a4wgpu.backends.gpu import renderer  # noqa: E402
from a4wgpu.commands import bundled_scenes, parse_size  # noqa: E402
from a4wgpu.scene.parser import load_scene  # noqa: E402

BACKENDS = ("wgsl", "glsl")


def only_material(scene, material_name: str):
    """A copy of ``scene`` drawing only the objects of one material (camera and lights kept)."""
    objects = tuple(
        o for o in scene.objects if o.mesh is None or scene.material_of(o).name == material_name
    )
    return dataclasses.replace(scene, objects=objects)


def build_once(scene, material, backend: str, size) -> dict[str, float]:
    """Times (s) of one cold build of ``material``'s pipeline through ``backend``."""
    gpu = renderer()
    variant = gpu.variant(scene, material, backend)
    gpu.pipelines.pop(variant)
    glsl_backend._translate.cache_clear()
    t0 = time.perf_counter()
    shader_backend(backend).source_text(variant)  # assemble / translate (cached for the next)
    t1 = time.perf_counter()
    gpu.pipeline(variant)  # naga + create_render_pipeline
    t2 = time.perf_counter()
    gpu.prepare(only_material(scene, material.name), *size, backend=backend).render()
    t3 = time.perf_counter()
    return {"source": t1 - t0, "naga+pipeline": t2 - t1, "first draw": t3 - t2, "total": t3 - t0}


def steady(scene, size, frames: int) -> dict[str, float]:
    prepared = {b: renderer().prepare(scene, *size, backend=b) for b in BACKENDS}
    for p in prepared.values():
        p.render()
    times: dict[str, list[float]] = {b: [] for b in BACKENDS}
    for _ in range(frames):
        for b, p in prepared.items():
            start = time.perf_counter()
            p.render()
            times[b].append(time.perf_counter() - start)
    return {b: statistics.median(t) for b, t in times.items()}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--size", type=parse_size, default=(400, 300))
    parser.add_argument("--frames", type=int, default=60)
    parser.add_argument("--repeats", type=int, default=3, help="cold builds per shader")
    parser.add_argument("--scene", default=str(ROOT / "scenes" / "TestSceneCookTorrance.xml"),
                        help="scene for the steady frame times")  # fmt: skip
    args = parser.parse_args()
    size = args.size
    scenes = [load_scene(p) for p in bundled_scenes()]
    start = time.perf_counter()
    for scene in scenes:  # warm-up at another target format: pays once-per-process costs
        for b in BACKENDS:
            renderer().prepare(scene, *size, backend=b, target_format="rgba16float").render()
    print(f"warm-up (device, LLVM start-up, uploads): {time.perf_counter() - start:.2f} s")

    seen = set()
    rows = []
    for scene in scenes:
        for obj in scene.drawables():
            material = scene.material_of(obj)
            key = renderer().variant(scene, material, "wgsl").key
            if key in seen:
                continue
            seen.add(key)
            runs: dict[str, list[dict[str, float]]] = {b: [] for b in BACKENDS}
            for _ in range(args.repeats):
                for b in BACKENDS:
                    runs[b].append(build_once(scene, material, b, size))
            timing = {
                b: {k: statistics.median(r[k] for r in runs[b]) for k in runs[b][0]}
                for b in BACKENDS
            }
            rows.append((f"{material.shader} ({scene.name}:{material.name})", timing))

    print(f"\npipeline build per shader variant, cold, {size[0]}x{size[1]} first draw, "
          f"median of {args.repeats} (ms)")  # fmt: skip
    head = f"{'shader (scene:material)':<52} {'backend':<5} {'source':>7} {'naga+pipe':>9} "
    head += f"{'1st draw':>8} {'total':>7}"
    print(head)
    print("-" * len(head))
    ratios = []
    for name, timing in rows:
        for b in BACKENDS:
            t = timing[b]
            print(f"{name if b == 'wgsl' else '':<52} {b:<5} {t['source'] * 1e3:>7.1f} "
                  f"{t['naga+pipeline'] * 1e3:>9.1f} {t['first draw'] * 1e3:>8.1f} "
                  f"{t['total'] * 1e3:>7.1f}")  # fmt: skip
        ratio = timing["glsl"]["total"] / timing["wgsl"]["total"]
        ratios.append(ratio)
        print(f"{'':<52} {'ratio glsl/wgsl: ' + format(ratio, '.2f'):>40}")
    if ratios:
        print(f"median build ratio glsl/wgsl: {statistics.median(ratios):.2f} "
              f"(range {min(ratios):.2f}–{max(ratios):.2f})")  # fmt: skip

    scene = load_scene(args.scene)
    s = steady(scene, size, args.frames)
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"\nload average (1 min) now: {load:.2f} on {os.cpu_count()} cores")
    print(f"steady frame, {scene.name} at {size[0]}x{size[1]}, median of {args.frames} "
          "(submit + readback):")  # fmt: skip
    for b in BACKENDS:
        print(f"  {b}: {s[b] * 1e3:.2f} ms")
    print(f"  ratio glsl/wgsl: {s['glsl'] / s['wgsl']:.3f}")


if __name__ == "__main__":
    main()
