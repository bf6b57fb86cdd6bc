"""What coarser lit spheres buy and cost: for each tessellation of a scene's MeshGenSphere
meshes, the steady frame (× the raw floor, same run) against the largest shading difference
from the declared render, off the silhouette (the band ``--lod auto`` is held to in
tests/test_lod.py: within 1/255 there).  It shows where the frame time of the course's
Cook-Torrance scene goes and why ``--lod auto`` may not coarsen its lit spheres further.

    .venv/bin/python benchmarks/lod_tradeoff.py [--size 800x600] [--frames 60]
                                                [--adapter lavapipe|gpu|NAME] [SCENE]
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from floor import RawClear, median_time  # noqa: E402

from a4wgpu.backends.device import get_device, set_adapter  # noqa: E402
from a4wgpu.backends.gpu import renderer  # noqa: E402
from a4wgpu.bundled import resolve_scene  # noqa: E402
from a4wgpu.commands import parse_size  # noqa: E402
from a4wgpu.diagnostics.compare import off_silhouette  # noqa: E402
from a4wgpu.resources.lod import sphere_deviation  # noqa: E402
from a4wgpu.scene.model import Scene  # noqa: E402
from a4wgpu.scene.parser import load_scene  # noqa: E402

#: (divLongitude, divLatitude) tried, the course's 120×80 first.
LEVELS = ((120, 80), (100, 66), (80, 54), (60, 40), (48, 32), (40, 27), (32, 22), (24, 16))


def with_spheres(scene: Scene, n_long: int, n_lat: int) -> Scene:
    """``scene`` with every MeshGenSphere mesh generated at ``n_long``×``n_lat``."""
    meshes = {}
    for name, decl in scene.meshes.items():
        gen = decl.generator
        if gen is not None and gen.type == "MeshGenSphere":
            params = gen.kwargs() | {"divLongitude": n_long, "divLatitude": n_lat}
            gen = dataclasses.replace(gen, params=tuple(sorted(params.items())))
            decl = dataclasses.replace(decl, generator=gen)
        meshes[name] = decl
    return dataclasses.replace(scene, meshes=meshes)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("scene", nargs="?", default="TestSceneCookTorrance")
    parser.add_argument("--size", type=parse_size, default=(800, 600))
    parser.add_argument("--frames", type=int, default=60)
    parser.add_argument("--adapter", default="lavapipe")
    args = parser.parse_args()
    set_adapter(args.adapter)
    device, gpu = get_device(), renderer()
    scene = load_scene(resolve_scene(args.scene))
    floor = RawClear(device, *args.size)

    declared = gpu.prepare(scene, *args.size)
    ref = declared.render()[..., :3].astype(int)
    inner = off_silhouette(ref.any(-1))
    base = median_time(floor.frame, args.frames)
    w, h = args.size
    print(f"{args.scene} at {w}x{h} on {device.adapter.info.get('device', '?')}; load average "
          f"{os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")  # fmt: skip
    print(f"floor (raw clear + read-back): {base * 1e3:.3f} ms")
    print(f"{'spheres':>8s} {'deviation':>10s} {'triangles':>9s} {'steady ms':>10s} "
          f"{'× floor':>8s} {'max Δ/255':>9s} {'px > 1':>7s}   (of {int(inner.sum())} off the "
          "silhouette)")  # fmt: skip
    rows = [(f"{n}x{m}", sphere_deviation(n, m), {"scene": with_spheres(scene, n, m)})
            for n, m in LEVELS]  # fmt: skip
    rows.append(("lod auto", None, {"scene": scene, "lod": "auto"}))
    for label, deviation, how in rows:
        frame = gpu.prepare(how.pop("scene"), *args.size, **how)
        diff = np.abs(frame.render()[..., :3].astype(int) - ref).max(-1)[inner]
        steady = median_time(frame.render, args.frames)
        tris = sum(d.index_count // 3 for d in frame.draws)
        dev = "per object" if deviation is None else f"{deviation:.2e}"
        print(f"{label:>8s} {dev:>10s} {tris:9d} {steady * 1e3:10.2f} "
              f"{steady / base:8.2f} {int(diff.max()):9d} {int((diff > 1).sum()):7d}")  # fmt: skip


if __name__ == "__main__":
    main()
