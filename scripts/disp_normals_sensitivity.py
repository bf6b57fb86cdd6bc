"""How much one float32 ulp of uv moves the displaced normals of ``disp_normals_huge``
(dispMagnitude 1e6, displacedNormals): numpy's float64 render against the same render with the
uv of the height gradient moved by ±k float32 ulps (random signs, fixed seed), and the wgsl
render's distance from numpy — the figures behind that case's bound in
``a4wgpu.diagnostics.stress_bounds``.

    .venv/bin/python scripts/disp_normals_sensitivity.py [--size 161x121] [--ulps 1,4,16]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from a4wgpu.api import render
from a4wgpu.backends.numpy import render_numpy, stages
from a4wgpu.scene.parser import load_scene

CASE = Path(__file__).resolve().parents[1] / "scenes" / "stress" / "disp_normals_huge.xml"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", default="161x121")
    parser.add_argument("--ulps", default="1,4,16")
    args = parser.parse_args()
    w, h = (int(n) for n in args.size.split("x"))
    scene = load_scene(CASE)

    def numpy_render() -> np.ndarray:
        out = render_numpy(scene, w, h, target_format="rgba32float", filtering="unorm8")
        return out[..., :3].astype(np.float64)

    reference = numpy_render()
    peak = max(1.0, float(np.abs(reference).max()))
    gpu = render(scene, (w, h), backend="wgsl", target_format="rgba32float")[..., :3]
    print(f"{w}x{h}: wgsl vs numpy (unorm8 filter) Δ/peak "
          f"{np.abs(gpu - reference).max() / peak:.2e}")  # fmt: skip
    original = stages.height_gradient
    try:
        for k in (int(n) for n in args.ulps.split(",")):
            rng = np.random.default_rng(0)

            def moved(image, uv, k=k, rng=rng):
                ulp = np.spacing(np.abs(uv).astype(np.float32)).astype(np.float64)
                return original(image, uv + rng.choice([-1.0, 1.0], uv.shape) * ulp * k)

            stages.height_gradient = moved
            print(f"  numpy with uv ± {k} float32 ulp: Δ/peak "
                  f"{np.abs(numpy_render() - reference).max() / peak:.2e}")  # fmt: skip
    finally:
        stages.height_gradient = original


if __name__ == "__main__":
    main()
