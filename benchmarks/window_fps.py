"""Frames per second of the ``a4wgpu view`` window on each bundled scene.

Run on a display, e.g. a virtual one:

    xvfb-run -a -s "-screen 0 1024x768x24" .venv/bin/python benchmarks/window_fps.py

Each frame is what the window does in its event loop — poll events, draw the scene into the
rgba8unorm target, copy it to the surface, present — timed with no frame-rate cap and vsync
off.  For comparison the offscreen path (draw + read back, as ``a4wgpu render``) is timed too.
"""

from __future__ import annotations

import argparse
import os
import time

from a4wgpu.backends.device import adapter_description
from a4wgpu.backends.gpu import renderer
from a4wgpu.commands import bundled_scenes, parse_size
from a4wgpu.viewer.window import Viewer


def measure(seconds: float, frame) -> tuple[float, float]:
    """(frames per second of wall time, CPU milliseconds per frame of this process).

    lavapipe renders on this process's threads, so CPU time per frame is what a frame costs
    even when other programs share the cores (wall-clock fps then drops, CPU time does not).
    """
    frame()  # warm: first-draw JIT, texture uploads
    frame()
    count, start, cpu = 0, time.perf_counter(), time.process_time()
    while time.perf_counter() - start < seconds or count < 5:
        frame()
        count += 1
    wall = time.perf_counter() - start
    return count / wall, 1000 * (time.process_time() - cpu) / count


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--size", type=parse_size, default=(800, 600), metavar="WxH")
    parser.add_argument("--backend", choices=("wgsl", "glsl"), default="wgsl")
    parser.add_argument("--seconds", type=float, default=3.0, help="per scene (default 3)")
    parser.add_argument("--lod", choices=("auto", "declared"), default="auto",
                        help="level of detail (default auto, as the viewer)")  # fmt: skip
    args = parser.parse_args()
    width, height = args.size
    gpu = renderer()
    print(
        f"{adapter_description()}, {args.backend}, --lod {args.lod}, window {width}x{height}, "
        "vsync off, "
        f"no fps cap; {os.cpu_count()} cores, load average {os.getloadavg()[0]:.1f}"
    )
    print(f"{'':<24} {'window':>19}   {'offscreen (render)':>19}")
    print(f"{'scene':<24} {'fps':>8} {'CPU ms':>10}   {'fps':>8} {'CPU ms':>10}")
    for path in bundled_scenes():
        viewer = Viewer(
            path, size=(width, height), backend=args.backend, gpu=gpu, max_fps=10_000,
            vsync=False, watch_interval=float("inf"),  # others' edits must not rebuild mid-run
            lod=args.lod,
        )  # fmt: skip
        try:
            win_fps, win_cpu = measure(args.seconds, viewer.step)
        finally:
            viewer.close()
        prepared = gpu.prepare(viewer.scene, width, height, backend=args.backend, lod=args.lod)
        off_fps, off_cpu = measure(args.seconds, prepared.render)
        print(
            f"{path.stem:<24} {win_fps:>8.1f} {win_cpu:>10.1f}   {off_fps:>8.1f} {off_cpu:>10.1f}"
        )


if __name__ == "__main__":
    main()
