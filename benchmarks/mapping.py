"""The mapping measurements: the three mapping scenes against a clear-plus-readback baseline, the
cube-map upload, and every texture and cube-map generator at its default size.

    .venv/bin/python benchmarks/mapping.py [--size 800x600] [--frames 30] [--repeat 3]

Frame times reuse ``benchmarks/frame_times.py`` (steady = median of N prepared frames, submit +
readback; first frame = a fresh ``python -m a4wgpu render`` process, start to PNG written),
with the baseline (the empty scene) measured in the same run.  Generators: median of
``--repeat`` calls, each with the generators' internal caches cleared first (the planet and
terrain fields are cached between a colour map and its height map), so every call pays the
full cost.  Cube upload: ``write_texture`` of the six faces plus creating the cube view, timed
up to the queue being idle, the generation excluded.  First frames: the best of
``--first-runs`` fresh processes (the first process of a run also pays for a cold disk
cache).  Numbers only, never asserted.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

import frame_times  # noqa: E402

from a4wgpu.backends.device import adapter_description  # noqa: E402
from a4wgpu.backends.gpu import GpuRenderer, renderer  # noqa: E402
from a4wgpu.commands import parse_size  # noqa: E402
from a4wgpu.resources import cubemaps, textures  # noqa: E402
from a4wgpu.resources.loader import ResourceCache, register_all  # noqa: E402
from a4wgpu.resources.registry import CUBEMAPS, TEXTURES  # noqa: E402
from a4wgpu.scene.parser import load_scene  # noqa: E402

SCENES = ("TestSceneReflection", "TestSceneNormalMapped", "TestSceneDispMapped")


def clear_generator_caches() -> None:
    for module in (textures, cubemaps):
        for obj in vars(module).values():
            if callable(getattr(obj, "cache_clear", None)):
                obj.cache_clear()


def time_generator(gen, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        clear_generator_caches()
        start = time.perf_counter()
        gen()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def wait_for_queue(device, probe) -> None:
    """Block until the queue's work is done: a readback waits for everything before it
    (``on_submitted_work_done_sync`` does not work in this wgpu-native build)."""
    device.queue.read_buffer(probe)


def time_cube_upload(scene, repeat: int) -> tuple[float, tuple[int, ...]]:
    """Seconds to upload the scene's cube map (generated beforehand), and its shape."""
    material = next(m for m in scene.materials.values() if m.shader == "Environment")
    resources = ResourceCache()
    faces = resources.cubemap(scene.environment)  # generation, not timed
    device = renderer().device
    probe = device.create_buffer(size=4, usage="COPY_SRC")
    times = []
    for _ in range(repeat):
        fresh = GpuRenderer(device, resources)  # empty texture cache, warm resource cache
        wait_for_queue(device, probe)
        start = time.perf_counter()
        fresh.texture_view(scene, "environment", material)
        wait_for_queue(device, probe)
        times.append(time.perf_counter() - start)
    return statistics.median(times), faces.shape


def first_frame(path: Path, args: argparse.Namespace) -> float:
    return min(frame_times.first_frame(path, args.size, "wgsl") for _ in range(args.first_runs))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--size", type=parse_size, default=(800, 600))
    parser.add_argument("--frames", type=int, default=30)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--first-runs", type=int, default=2)
    args = parser.parse_args()
    register_all()
    w, h = args.size

    with tempfile.TemporaryDirectory() as tmp:
        empty_path = Path(tmp) / "Empty.xml"
        empty_path.write_text(frame_times.EMPTY_SCENE)
        base_steady = frame_times.steady(load_scene(empty_path), args.size, args.frames, "wgsl")
        base_first = first_frame(empty_path, args)

    load = " ".join(f"{x:.1f}" for x in os.getloadavg())
    print(f"adapter: {adapter_description()}; {os.cpu_count()} CPUs, load average {load}")
    print(f"{w}x{h}, backend wgsl, steady = median of {args.frames} frames, "
          f"first = best of {args.first_runs} processes")  # fmt: skip
    print(f"baseline (clear + readback): steady {base_steady * 1e3:.2f} ms, "
          f"first frame {base_first:.2f} s")  # fmt: skip
    print(f"{'scene':24s} {'steady ms':>10s} {'× base':>8s} {'first s':>8s} {'× base':>8s}")
    for name in SCENES:
        path = ROOT / "scenes" / f"{name}.xml"
        scene = load_scene(path)
        s = frame_times.steady(scene, args.size, args.frames, "wgsl")
        f = first_frame(path, args)
        print(f"{name:24s} {s * 1e3:10.2f} {s / base_steady:8.2f} {f:8.2f} "
              f"{f / base_first:8.2f}")  # fmt: skip

    reflection = load_scene(ROOT / "scenes" / "TestSceneReflection.xml")
    upload, shape = time_cube_upload(reflection, args.repeat)
    mib = shape[0] * shape[1] * shape[2] * shape[3] / 2**20
    print(f"\ncube-map upload ({shape[0]}×{shape[1]}×{shape[2]} rgba8, {mib:.1f} MiB, "
          f"{reflection.environment.generator.type}): {upload * 1e3:.2f} ms")  # fmt: skip

    print(f"\ngenerators at their default size (median of {args.repeat}, caches cleared):")
    for title, registry in (("texture", TEXTURES), ("cube map", CUBEMAPS)):
        for name in registry.names():
            gen = registry.get(name)
            size = gen.defaults().get("size")
            seconds = time_generator(gen, args.repeat)
            print(f"  {title:8s} {name:24s} size {size!s:>4s}  {seconds * 1e3:9.1f} ms")
    load = " ".join(f"{x:.1f}" for x in os.getloadavg())
    print(f"load average at the end: {load} (other work on the machine inflates every number)")


if __name__ == "__main__":
    main()
