"""The figures of docs/stability.md, "Scale and distance from the origin": how a scene's units
and its distance from the world origin change its picture, measured.

    .venv/bin/python benchmarks/scale_free.py [--size 48x36] [SECTION ...]

Sections (default: all):
  scale      each bundled scene scaled by 1e-16 … 1e17 (everything, intensity × s²): Δ against
             the unit scene, wgsl, as "s:Δmax/pixels over 1" (1/255 steps)
  translate  each bundled scene moved by 1e3 … 1e10: Δ of wgsl against numpy (the same Δ as
             at the origin means distance does not matter)
  grazing    L ≈ −V on a plane (light and eye grazing it from opposite sides): Cook-Torrance
             peak on wgsl against float64 (numpy), relative
  mirror     a Cook-Torrance sphere scaled (1, 1, 1) and (−1, 1, 1): peak per backend
  disc       a sphere squashed to (1, 1, 1e-13): peak per backend (lit, not singular)
  plane      a plane 0.001 under the eye at scales 1e4 … 1e38: pixels covered, wgsl and numpy
Not a timing: nothing here is a speed.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from a4wgpu.api import render  # noqa: E402
from a4wgpu.backends.numpy import render_numpy  # noqa: E402
from a4wgpu.commands import bundled_scenes, parse_size  # noqa: E402
from a4wgpu.diagnostics.invariance import channel_delta, scaled, translated  # noqa: E402
from a4wgpu.scene.parser import load_scene  # noqa: E402

SCALES = (1e-16, 1e-12, 1e-9, 1e-6, 1e-3, 1e3, 0.99e6, 1.01e6, 1e9, 1e12, 1e17)
TRANSLATIONS = (0.0, 1e3, 1e4, 1e5, 1e6, 1e7, 1e9, 1e10)
TMP = Path(tempfile.mkdtemp(prefix="a4wgpu-scale-free-"))


def scene_text(body: str, camera: str, name: str):
    path = TMP / f"{name}.xml"
    path.write_text(f'<scene>{body}<object><name>Camera</name><data type="SceneCamera">{camera}'
                    "</data></object></scene>")  # fmt: skip
    return load_scene(path)


def peak(scene, size, backend="wgsl") -> float:
    return float(render(scene, size, backend=backend, target_format="rgba32float")[..., :3].max())


def scale_sweep(size):
    print("scale: Δ (1/255) of the scaled scene against the unit one, wgsl; s:max/pixels > 1")
    for path in bundled_scenes():
        scene = load_scene(path)
        base = render(scene, size)
        cells = []
        for s in SCALES:
            d = channel_delta(render(scaled(scene, s), size), base)
            cells.append(f"{s:g}:{d.max()}/{(d > 1).sum()}")
        print(f"  {path.stem:24s} " + " ".join(cells), flush=True)


def textured(scene) -> bool:
    drawn = [scene.material_of(o) for o in scene.drawables()]
    return any(i.is_texture for m in drawn for i in m.inputs().values())


def translation_sweep(size):
    print(
        "translate: Δ (1/255) of wgsl against numpy, the scene moved by (T, −T/2, T/3); "
        "T:Δ, and /Δ against numpy with lavapipe's 8-bit filter emulated (textured)"
    )
    for path in bundled_scenes():
        scene = load_scene(path)
        cells = []
        for t in TRANSLATIONS:
            moved = translated(scene, t) if t else scene
            gpu = render(moved, size)
            cell = f"{t:g}:{channel_delta(gpu, render(moved, size, backend='numpy')).max()}"
            if textured(moved):
                emulated = render_numpy(moved, *size, filtering="unorm8")
                cell += f"/{channel_delta(gpu, emulated).max()}"
            cells.append(cell)
        print(f"  {path.stem:24s} " + " ".join(cells), flush=True)


def grazing(size):
    body = (
        "<material><name>M</name><data><type>CookTorrance</type><roughness>0.2</roughness>"
        "</data></material><object><name>P</name><data><mesh>Plane</mesh><material>M"
        "</material><scale>2000 1 2000</scale></data></object>"
        '<object><name>L</name><data type="SceneLight"><translation>0 {ly} -1000</translation>'
        "<intensity>1e6 1e6 1e6</intensity></data></object>"
    )
    camera = ("<translation>0 0.2 8</translation><zPlanes>0.02 1000</zPlanes>"
              "<perspective>1e-4 1e-4</perspective>")  # fmt: skip
    print("grazing: L ≈ −V, Cook-Torrance, max |wgsl − numpy| / numpy's peak")
    for ly in (0.01, 0.1, 1.0):
        scene = scene_text(body.format(ly=ly), camera, f"grazing{ly}")
        a = render(scene, size, target_format="rgba32float")[..., :3].astype(float)
        b = render(scene, size, backend="numpy", target_format="rgba32float")[..., :3]
        print(f"  light height {ly:5g}: peak {b.max():.6g}, relative error "
              f"{np.abs(a - b).max() / b.max():.2e}")  # fmt: skip


def sphere(scale: str) -> str:
    return (
        "<material><name>M</name><data><type>CookTorrance</type><roughness>0.2</roughness>"
        "</data></material><object><name>S</name><data><mesh>Sphere</mesh><material>M"
        f"</material><scale>{scale}</scale></data></object>"
        '<object><name>L</name><data type="SceneLight"><translation>3 3 5</translation>'
        "<intensity>10 10 10</intensity></data></object>"
    )


CAMERA = ("<translation>0 0 6</translation><zPlanes>0.02 1000</zPlanes>"
          "<perspective>0.01 0.01</perspective><exposure>2</exposure>")  # fmt: skip


def mirror(size):
    print("mirror: peak of a Cook-Torrance sphere (rgba32float)")
    for scale in ("1 1 1", "-1 1 1"):
        scene = scene_text(sphere(scale), CAMERA, "mirror" + scale.replace(" ", "_"))
        cells = [f"{b} {peak(scene, size, b):.4f}" for b in ("wgsl", "glsl", "numpy")]
        print(f"  scale {scale:8s}: " + ", ".join(cells))


def disc(size):
    scene = scene_text(sphere("1 1 1e-13"), CAMERA, "disc")
    cells = [f"{b} {peak(scene, size, b):.4f}" for b in ("wgsl", "glsl", "numpy")]
    print("disc: a sphere scaled (1, 1, 1e-13), peak: " + ", ".join(cells))


def plane(size):
    print("plane: a plane 0.001 under the eye (camera tilted 5° down), pixels covered")
    for scale in ("1e4", "1e20", "1e30", "1e38"):
        body = (
            "<material><name>M</name><data><type>Ambient</type></data></material>"
            f"<object><name>P</name><data><mesh>Plane</mesh><material>M</material><scale>{scale}"
            f" 1 {scale}</scale><translation>0 -0.001 6</translation></data></object>"
        )
        scene = scene_text(body, "<rotation>-5 0 0</rotation><translation>0 0 6</translation>",
                           f"plane{scale}")  # fmt: skip
        cells = []
        for backend in ("wgsl", "numpy"):
            image = render(scene, size, backend=backend)
            cells.append(f"{backend} {int((image[..., :3].max(axis=-1) > 0).sum())}")
        print(f"  scale {scale:5s}: " + ", ".join(cells), flush=True)


SECTIONS = {"scale": scale_sweep, "translate": translation_sweep, "grazing": grazing,
            "mirror": mirror, "disc": disc, "plane": plane}  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sections", nargs="*", choices=[*SECTIONS, []], metavar="SECTION")
    parser.add_argument("--size", type=parse_size, default=(48, 36), metavar="WxH")
    args = parser.parse_args()
    for name in args.sections or SECTIONS:
        SECTIONS[name](args.size)


if __name__ == "__main__":
    main()
