"""How far another adapter's renders are from lavapipe's: each ``SCENE.png`` in the folders
given (made elsewhere, e.g. on a machine with a GPU by ``a4wgpu render --adapter gpu -o DIR/``)
against lavapipe's render of the bundled scene of that name at the PNG's size, here.

    .venv/bin/python benchmarks/adapter_diff.py DIR [DIR ...] [--lod declared|auto]
                                                [--against lavapipe|exact|unorm8]

``--against exact`` takes the numpy float64 reference with exact bilinear texture filtering
instead of lavapipe, ``unorm8`` the same with lavapipe's 8-bit filter emulated.

Per scene, on the pixels lavapipe covers: the largest difference in levels of 255 (silhouette
pixels included, where a rasteriser's sub-pixel precision decides coverage), the largest more
than two pixels from a silhouette, the share of those pixels off by more than one level, and
the mean FLIP error of the whole images.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
from PIL import Image

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from a4wgpu.bundled import bundled_scene  # noqa: E402
from a4wgpu.commands.compare import render_function  # noqa: E402
from a4wgpu.diagnostics.compare import flip_mean, off_silhouette, render_backend  # noqa: E402
from a4wgpu.resources.lod import LOD_MODES  # noqa: E402
from a4wgpu.scene.parser import load_scene  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("folders", nargs="+", type=Path)
    parser.add_argument("--lod", default="declared", choices=LOD_MODES)
    parser.add_argument("--against", default="lavapipe", choices=("lavapipe", "exact", "unorm8"))
    args = parser.parse_args()
    backend = "wgsl" if args.against == "lavapipe" else "numpy"
    render_fn = render_function("unorm8" if backend == "wgsl" else args.against, args.lod)
    print(f"against {args.against} ({backend})")
    print(f"{'folder':12s} {'scene':24s} {'size':>9s} {'max':>4s} {'inner':>5s} "
          f"{'>1 inner':>8s} {'FLIP':>6s}")  # fmt: skip
    for folder in args.folders:
        for png in sorted(folder.glob("*.png")):
            path = bundled_scene(png.stem)
            if path is None:
                continue
            other = np.asarray(Image.open(png).convert("RGB")).astype(int)
            h, w = other.shape[:2]
            ours = render_backend(load_scene(path), (w, h), backend, render_fn)
            ref = ours.rgba8[..., :3].astype(int)
            diff = np.abs(other - ref).max(-1)
            inner = off_silhouette(ours.covered)
            print(f"{folder.name:12s} {png.stem:24s} {f'{w}x{h}':>9s} "
                  f"{int(diff[ours.covered].max()):4d} {int(diff[inner].max()):5d} "
                  f"{(diff[inner] > 1).mean():8.2%} "
                  f"{flip_mean(ours.rgba8[..., :3], other.astype(np.uint8)):6.4f}")  # fmt: skip


if __name__ == "__main__":
    main()
