"""The light count as a constant of the variant against the loop over the uniform
``frame.numLights`` (the code before): steady frames of each bundled scene, interleaved, median
and min–max, as ratios from this one run; and whether the pictures are identical (rgba32float).

    .venv/bin/python benchmarks/light_count.py [--size 800x600] [--frames 30] [SCENE ...]
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from a4wgpu.backends.gpu import GpuRenderer, renderer  # noqa: E402
from a4wgpu.backends.wgsl import WgslBackend  # noqa: E402
from a4wgpu.commands import parse_size, resolve_scene  # noqa: E402
from a4wgpu.scene.parser import load_scene  # noqa: E402

SCENES = ("TestScenePhong", "TestSceneCookTorrance", "TestSceneNormalMapped",
          "TestSceneDispMapped", "TestSceneReflection")  # fmt: skip


class UniformCount(WgslBackend):
    """The WGSL backend with the light count read from ``frame.numLights``."""

    def source_text(self, variant):
        return super().source_text(dataclasses.replace(variant, lights=None))

    def create_modules(self, device, variant):
        return super().create_modules(device, dataclasses.replace(variant, lights=None))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("scenes", nargs="*", default=list(SCENES))
    parser.add_argument("--size", type=parse_size, default=(800, 600))
    parser.add_argument("--frames", type=int, default=30)
    args = parser.parse_args()
    const = renderer()
    uniform = GpuRenderer(const.device, const.resources, shader_backends={"wgsl": UniformCount()})
    w, h = args.size
    print(f"{w}x{h}, {args.frames} frames each, interleaved: constant / uniform light count")
    for name in args.scenes:
        scene = load_scene(Path(resolve_scene(name)))
        frames = {"const": const.prepare(scene, w, h), "uniform": uniform.prepare(scene, w, h)}
        for f in frames.values():
            f.render()
        times: dict[str, list[float]] = {k: [] for k in frames}
        for _ in range(args.frames):
            for key, f in frames.items():
                start = time.perf_counter()
                f.render()
                times[key].append(time.perf_counter() - start)
        same = np.array_equal(
            const.prepare(scene, w, h, target_format="rgba32float").render(),
            uniform.prepare(scene, w, h, target_format="rgba32float").render(),
        )
        med = {k: statistics.median(v) for k, v in times.items()}
        spread = {k: f"{min(v) * 1e3:.1f}–{max(v) * 1e3:.1f}" for k, v in times.items()}
        print(
            f"  {name:24s} {len(scene.lights)} lights: const {med['const'] * 1e3:6.2f} ms "
            f"({spread['const']}), uniform {med['uniform'] * 1e3:6.2f} ms ({spread['uniform']}), "
            f"ratio {med['const'] / med['uniform']:.2f}, identical={same}"
        )


if __name__ == "__main__":
    main()
