"""What specialising the variants buys: the light count as a constant of the variant against
the loop over the uniform ``frame.numLights``, and both with every variant streaming position,
normal and uv and binding the Material block (the pipelines as they were before) — steady
frames of each bundled scene with ``--lod auto``, interleaved, median and min–max, as ratios
from this one run and against the raw floor (clear + read-back); and whether the pictures are
identical (rgba32float).

    .venv/bin/python benchmarks/light_count.py [--size 800x600] [--frames 30] [--lod auto]
                                               [SCENE ...]
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics
import sys
import time
from pathlib import Path
from unittest import mock

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from floor import RawClear  # noqa: E402

from a4wgpu.backends import frame  # noqa: E402
from a4wgpu.backends.gpu import GpuRenderer, renderer  # noqa: E402
from a4wgpu.backends.wgsl import WgslBackend  # noqa: E402
from a4wgpu.bundled import resolve_scene  # noqa: E402
from a4wgpu.commands import parse_size  # noqa: E402
from a4wgpu.resources.lod import LOD_MODES  # noqa: E402
from a4wgpu.scene.parser import load_scene  # noqa: E402
from a4wgpu.shaders.variants import derive_variant  # noqa: E402

SCENES = ("TestScenePhong", "TestSceneCookTorrance", "TestSceneNormalMapped",
          "TestSceneDispMapped", "TestSceneReflection")  # fmt: skip


class UniformCount(WgslBackend):
    """The WGSL backend with the light count read from ``frame.numLights``."""

    def source_text(self, variant):
        return super().source_text(dataclasses.replace(variant, lights=None))

    def create_modules(self, device, variant):
        return super().create_modules(device, dataclasses.replace(variant, lights=None))


def before_variant(*args, **kwargs):
    """A variant as before: the uniform light count, every attribute streamed, Material bound."""
    v = derive_variant(*args, **kwargs)
    flags = v.flags - {"NO_NORMAL", "NO_UV"}
    return dataclasses.replace(v, flags=flags, material_uniform=True, lights=None)


class Before(GpuRenderer):
    """Frames of the variants as before.  The frame description derives every variant
    (``frame.describe_frame``), so that is where the old variants are put in."""

    def describe(self, *args, **kwargs):
        with mock.patch.object(frame, "derive_variant", before_variant):
            return super().describe(*args, **kwargs)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("scenes", nargs="*", default=list(SCENES))
    parser.add_argument("--size", type=parse_size, default=(800, 600))
    parser.add_argument("--frames", type=int, default=30)
    parser.add_argument("--lod", choices=LOD_MODES, default="auto")
    args = parser.parse_args()
    const = renderer()
    uniform = GpuRenderer(const.device, const.resources, shader_backends={"wgsl": UniformCount()})
    before = Before(const.device, const.resources)
    w, h = args.size
    floor = RawClear(const.device, w, h)
    print(f"{w}x{h}, --lod {args.lod}, {args.frames} frames each, interleaved; const: the light "
          "count a constant; uniform: read from frame.numLights; before: uniform count, all "
          "attributes streamed, Material bound")  # fmt: skip
    for name in args.scenes:
        scene = load_scene(Path(resolve_scene(name)))
        frames = {
            "const": const.prepare(scene, w, h, lod=args.lod).render,
            "uniform": uniform.prepare(scene, w, h, lod=args.lod).render,
            "before": before.prepare(scene, w, h, lod=args.lod).render,
            "floor": floor.frame,
        }
        for f in frames.values():
            f()
        times: dict[str, list[float]] = {k: [] for k in frames}
        for _ in range(args.frames):
            for key, f in frames.items():
                start = time.perf_counter()
                f()
                times[key].append(time.perf_counter() - start)
        same = np.array_equal(
            const.prepare(scene, w, h, target_format="rgba32float").render(),
            uniform.prepare(scene, w, h, target_format="rgba32float").render(),
        )
        same_before = np.array_equal(
            const.prepare(scene, w, h, target_format="rgba32float").render(),
            before.prepare(scene, w, h, target_format="rgba32float").render(),
        )
        med = {k: statistics.median(v) for k, v in times.items()}
        spread = {k: f"{min(v) * 1e3:.1f}–{max(v) * 1e3:.1f}" for k, v in times.items()}
        print(f"  {name} ({len(scene.lights)} lights), floor {med['floor'] * 1e3:.2f} ms:")
        for key in ("const", "uniform", "before"):
            print(f"    {key:8s} {med[key] * 1e3:7.2f} ms ({spread[key]}), "
                  f"{med[key] / med['floor']:.2f}× floor")  # fmt: skip
        print(f"    const / uniform {med['const'] / med['uniform']:.2f}, const / before "
              f"{med['const'] / med['before']:.2f}; identical: {same} (uniform), "
              f"{same_before} (before)")  # fmt: skip


if __name__ == "__main__":
    main()
