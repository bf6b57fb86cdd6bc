"""Measure the differences between the oracle and the rasterising backends, per shading term,
interior and silhouette band apart, on every bundled scene the oracle supports — the figures
behind ``a4wgpu.diagnostics.oracle_terms.BOUNDS`` and docs/design.md, "The oracle".

    .venv/bin/python scripts/oracle_bounds.py [SCENE ...] [--sizes 64x48,161x121,400x300]
        [--backends numpy,numpy-unorm8,wgsl]

SCENE defaults to the bundled scenes and ``tests/oracle/shapes.xml`` (a mirror ball in a sky
box, a textured cube, a plane, an ellipsoid: the shapes and terms no bundled scene draws).

Prints one row per (scene, size, backend, term): interior max abs and pixels, silhouette-band
max abs and pixels (rgba8 levels), the share of the band over the term's interior bound, and
the interior max abs apart on the highlights (pixels where the specular term adds more than
1/255: the scene traced again with black specular colours) and off them; then per term the
largest of each over all rows.
"""

from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path

import numpy as np

from a4wgpu.api import render
from a4wgpu.backends.numpy import render_numpy
from a4wgpu.backends.oracle import trace
from a4wgpu.backends.oracle.support import check_supported
from a4wgpu.commands import bundled_scenes
from a4wgpu.diagnostics.compare import coverage, other_background
from a4wgpu.diagnostics.oracle_terms import interior_mask, term_metrics, term_of
from a4wgpu.errors import A4Error
from a4wgpu.scene.model import Input
from a4wgpu.scene.parser import load_scene

SHAPES = Path(__file__).resolve().parents[1] / "tests" / "oracle" / "shapes.xml"


def highlights(scene, frame, width: int, height: int) -> np.ndarray:
    """(H, W) bool: where the specular term adds more than 1/255 (the scene traced again with
    every specular colour black)."""
    black = Input(color=(0, 0, 0, 255))
    dull = dataclasses.replace(scene, materials={
        name: dataclasses.replace(m, specular=black) for name, m in scene.materials.items()
    })  # fmt: skip
    added = np.abs(frame.color[..., :3] - trace(dull, width, height).color[..., :3])
    return added.max(axis=-1) > 1.0 / 255.0


def covered(scene, size, fn):
    a = fn(scene, "rgba32float")
    b = fn(dataclasses.replace(scene, background=other_background(scene.background)),
           "rgba32float")  # fmt: skip
    return coverage(a, b)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenes", nargs="*", metavar="SCENE")
    parser.add_argument("--sizes", default="64x48,161x121,400x300")
    parser.add_argument("--backends", default="numpy,numpy-unorm8,wgsl")
    args = parser.parse_args()
    sizes = [tuple(int(n) for n in s.split("x")) for s in args.sizes.split(",")]
    worst: dict[tuple[str, str], list[float]] = {}
    print(f"{'scene':26s} {'size':>8s} {'backend':13s} {'term':22s} {'interior (px)':>14s} "
          f"{'band (px)':>14s} {'over':>7s} {'highlight':>9s} {'off it':>6s}")  # fmt: skip
    paths = [Path(p) for p in args.scenes] or [*bundled_scenes(), SHAPES]
    for path in paths:
        scene = load_scene(path)
        try:
            check_supported(scene)
        except A4Error as exc:
            print(f"{path.stem:26s} refused: {exc.detail.split(';')[0]}")
            continue
        for w, h in sizes:
            frame = trace(scene, w, h)
            highlight = highlights(scene, frame, w, h)
            inner = interior_mask(frame.drawable)
            labels = tuple(term_of(scene, i) for i in range(len(scene.drawables())))
            oracle8 = render(scene, (w, h), backend="oracle")
            size = (w, h)
            oracle_cov = covered(scene, size, lambda s, f, size=size: render(
                s, size, backend="oracle", target_format=f))  # fmt: skip
            for backend in args.backends.split(","):
                if backend.startswith("numpy"):
                    filtering = "unorm8" if backend.endswith("unorm8") else "exact"

                    def fn(s, f, filtering=filtering, size=size):
                        return render_numpy(s, *size, target_format=f, filtering=filtering)
                else:

                    def fn(s, f, backend=backend, size=size):
                        return render(s, size, backend=backend, target_format=f)

                other8 = fn(scene, "rgba8unorm")
                both = oracle_cov & covered(scene, (w, h), fn)
                diff = np.abs(oracle8[..., :3].astype(int) - other8[..., :3].astype(int))
                diff = diff.max(axis=-1)
                for t in term_metrics(labels, frame.drawable, oracle8, other8, both):
                    key = (t.term, backend)
                    row = worst.setdefault(key, [0.0, 0.0, 0.0, 0.0, 0.0])
                    mine = (
                        np.isin(
                            frame.drawable, [i for i, lab in enumerate(labels) if lab == t.term]
                        )
                        & both
                        & inner
                    )
                    on = int(diff[mine & highlight].max(initial=0))
                    off = int(diff[mine & ~highlight].max(initial=0))
                    for k, value in enumerate(
                        (t.interior_max, t.silhouette_max, t.silhouette_share, on / 255, off / 255)
                    ):
                        row[k] = max(row[k], value)
                    print(f"{path.stem:26s} {w:>4d}x{h:<4d} {backend:13s} {t.term:22s} "
                          f"{t.interior_max * 255:5.0f} ({t.interior_px:6d}) "
                          f"{t.silhouette_max * 255:5.0f} ({t.silhouette_px:6d}) "
                          f"{t.silhouette_share:7.2%} {on:9d} {off:6d}")  # fmt: skip
    print(
        "\nlargest per term and backend: interior max abs, silhouette-band max abs (rgba8 "
        "levels), share of the band over the term's interior bound, interior max abs on the "
        "highlights and off them"
    )
    for (term, backend), (inner, band, share, on, off) in sorted(worst.items()):
        print(f"  {term:22s} {backend:13s} {inner * 255:5.0f} {band * 255:5.0f} {share:7.2%} "
              f"{on * 255:5.0f} {off * 255:5.0f}")  # fmt: skip


if __name__ == "__main__":
    main()
