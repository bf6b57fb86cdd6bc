"""What objects the camera cannot see cost: a bundled scene with two 200×150 spheres added,
one behind the camera and one beside it, against the same scene without them — steady frames
(draw + read-back) interleaved, median and min–max of each, as ratios from this one run, with
and without ``--lod auto``, and whether the pictures are identical.  A third sphere, a few
pixels wide in view, shows what ``--lod auto`` makes of a lit object that small.

    .venv/bin/python benchmarks/culling.py [--size 800x600] [--frames 40] [SCENE]
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.append(str(ROOT))  # after PYTHONPATH: another checkout's package may be measured

from a4wgpu.backends.gpu import renderer  # noqa: E402
from a4wgpu.bundled import resolve_scene  # noqa: E402
from a4wgpu.commands import parse_size  # noqa: E402
from a4wgpu.scene.model import Scene  # noqa: E402
from a4wgpu.scene.parser import load_scene  # noqa: E402

EXTRA = """
  <mesh><name>BenchFine</name><data><generator type="MeshGenSphere">
    <divLongitude>200</divLongitude><divLatitude>150</divLatitude></generator></data></mesh>
  <material><name>BenchLit</name><data><type>Phong</type>
    <diffuse><color>200 40 40 255</color></diffuse>
    <specular><color>255 255 255 255</color></specular><shininess>30</shininess></data></material>
"""


def hidden_objects(camera_world: np.ndarray) -> str:
    """Two spheres of radius 1: 3 units behind the camera, and 3 units beside it."""
    eye, right, back = camera_world[:3, 3], camera_world[:3, 0], camera_world[:3, 2]
    out = []
    for name, pos in (("BenchBehind", eye + 3 * back), ("BenchBeside", eye + 3 * right)):
        out.append(
            f"<object><name>{name}</name><data><mesh>BenchFine</mesh><material>BenchLit"
            f"</material><translation>{pos[0]} {pos[1]} {pos[2]}</translation></data></object>"
        )
    return "\n".join(out)


def speck(camera_world: np.ndarray) -> str:
    """A sphere of radius 0.05 straight ahead, 60 units away: a few pixels wide."""
    pos = camera_world[:3, 3] - 60 * camera_world[:3, 2]
    return (
        "<object><name>BenchSpeck</name><data><mesh>BenchFine</mesh><material>BenchLit"
        "</material><scale>0.05 0.05 0.05</scale>"
        f"<translation>{pos[0]} {pos[1]} {pos[2]}</translation></data></object>"
    )


def with_objects(scene: Scene, extra: str, folder: Path, name: str) -> Scene:
    """``scene`` with the meshes, materials and objects of ``EXTRA`` + ``extra`` added (loaded
    from a scene file of their own in ``folder``)."""
    path = folder / f"{name}.xml"
    camera = '<object><name>Camera</name><data type="SceneCamera"/></object>'
    path.write_text(f"<scene>{EXTRA}{extra}{camera}</scene>")
    more = load_scene(path)
    objects = tuple(o for o in more.objects if o.mesh is not None)
    return dataclasses.replace(
        scene,
        meshes={**scene.meshes, **more.meshes},
        materials={**scene.materials, **more.materials},
        objects=scene.objects + objects,
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("scene", nargs="?", default="TestScenePhong")
    parser.add_argument("--size", type=parse_size, default=(800, 600))
    parser.add_argument("--frames", type=int, default=40)
    args = parser.parse_args()
    path = Path(resolve_scene(args.scene))
    base = load_scene(path)
    cam = base.camera.world
    with tempfile.TemporaryDirectory() as tmp:
        bare = base
        hidden = with_objects(base, hidden_objects(cam), Path(tmp), "hidden")
        specked = with_objects(base, speck(cam), Path(tmp), "speck")
    gpu = renderer()
    w, h = args.size
    frames = {}
    for lod in ("declared", "auto"):
        frames[("bare", lod)] = gpu.prepare(bare, w, h, lod=lod)
        frames[("hidden", lod)] = gpu.prepare(hidden, w, h, lod=lod)
    for f in frames.values():  # warm-up: pipelines compiled at first draw
        f.render()
    times: dict[tuple[str, str], list[float]] = {k: [] for k in frames}
    for _ in range(args.frames):  # interleaved: drift on the machine hits every case alike
        for key, f in frames.items():
            start = time.perf_counter()
            f.render()
            times[key].append(time.perf_counter() - start)
    print(f"{path.name} at {w}x{h}, {args.frames} frames each, interleaved (median, min–max)")
    med = {k: statistics.median(v) for k, v in times.items()}
    for (case, lod), v in times.items():
        tris = sum(d.index_count // 3 for d in frames[(case, lod)].draws)
        print(
            f"  {case:7s} --lod {lod:8s}: {med[(case, lod)] * 1e3:7.2f} ms "
            f"({min(v) * 1e3:.2f}–{max(v) * 1e3:.2f}), {tris:,} triangles drawn"
        )
    for lod in ("declared", "auto"):
        same = np.array_equal(frames[("hidden", lod)].render(), frames[("bare", lod)].render())
        ratio = med[("hidden", lod)] / med[("bare", lod)]
        print(f"  with the hidden spheres / without, --lod {lod}: {ratio:.2f}×, identical={same}")
    declared = gpu.prepare(specked, w, h)
    auto = gpu.prepare(specked, w, h, lod="auto")
    d, a = declared.draws[-1].index_count // 3, auto.draws[-1].index_count // 3
    changed = int((declared.render() != auto.render()).any(-1).sum())
    print(f"  a sphere a few pixels wide: {d:,} triangles declared, {a:,} with --lod auto "
          f"({changed} pixels differ)")  # fmt: skip


if __name__ == "__main__":
    main()
