"""a4wgpu against pygfx 0.17 on the course's Cook-Torrance scene, with the raw floor, in one run.

    .venv/bin/python benchmarks/peers.py [--size 800x600] [--frames 60] [--repeats 3]
                                         [--adapter lavapipe|gpu|NAME] [--no-pygfx]

(pygfx is the optional ``bench`` extra: ``pip install -e '.[bench]'``.)

The scene is the course's scenes/TestSceneCookTorrance.xml: two r=0.5 spheres at x=±0.5
(Cook-Torrance, Blinn-Phong shininess 50), two r=0.1 light-marker spheres, every sphere
MeshGenSphere 120×80 (4 × 18,960 = 75,840 triangles), camera at z=10 with a 28.07° vertical
field of view.
pygfx draws the same geometry (``sphere_geometry(r, 120, 80)``), a MeshStandardMaterial
(roughness 0.2) and a MeshPhongMaterial (shininess 50), MeshBasicMaterial markers, the same two
point lights and ambient — the same work, not the same pixels (their shading models differ).

Measured, each in its own process so that neither library's state helps the other:
* floor: a raw wgpu-py clear + read-back of the target (benchmarks/floor.py), the least a frame
  that returns pixels costs; a4wgpu's empty scene (a camera, no objects) beside it;
* steady: median of ``--frames`` frames of a prepared scene, draw + read-back into numpy;
* first frame: a fresh ``python`` process from start to the image (a4wgpu: ``a4wgpu render
  SCENE -o x.png``; pygfx: this file's ``--worker pygfx-first``), median of ``--repeats``, after
  one untimed run (so Python's bytecode cache and Mesa's on-disk shader cache are warm, as on a
  user's second run; the cold-cache a4wgpu figure is printed too).
Ratios are against numbers measured in this same run; the machine is shared, so read ratios.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCENE = ROOT / "scenes" / "TestSceneCookTorrance.xml"
EMPTY_SCENE = """<scene><object><name>Camera</name><data type="SceneCamera">
<translation>0 0 10</translation></data></object></scene>"""
FOV_DEG = 28.072486935852954  # 2·atan(0.005 / 0.02): the scene's near-plane size and distance


def _env(**extra: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    env.update(extra)
    return env


def _worker(kind: str, args: argparse.Namespace) -> dict:
    cmd = [sys.executable, __file__, "--worker", kind, "--size", f"{args.size[0]}x{args.size[1]}",
           "--frames", str(args.frames), "--adapter", args.adapter]  # fmt: skip
    proc = subprocess.run(cmd, capture_output=True, text=True, env=_env(), cwd=ROOT)
    if proc.returncode != 0:
        raise SystemExit(f"worker {kind} failed:\n{proc.stderr[-3000:]}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


def _wall(cmd: list[str], **env: str) -> float:
    start = time.perf_counter()
    subprocess.run(cmd, check=True, cwd=ROOT, env=_env(**env), stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)  # fmt: skip
    return time.perf_counter() - start


def _first_frames(cmd: list[str], repeats: int, **env: str) -> float:
    _wall(cmd, **env)  # untimed: bytecode and shader caches as on a second run
    return statistics.median(_wall(cmd, **env) for _ in range(repeats))


# -- workers (run in their own process)


def a4wgpu_worker(size: tuple[int, int], frames: int, adapter: str) -> dict:
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from floor import RawClear, median_time

    from a4wgpu.backends.device import get_device, set_adapter
    from a4wgpu.backends.gpu import renderer
    from a4wgpu.scene.parser import load_scene

    set_adapter(adapter)
    device = get_device()
    gpu = renderer()
    with tempfile.TemporaryDirectory() as tmp:
        (Path(tmp) / "Empty.xml").write_text(EMPTY_SCENE)
        empty = gpu.prepare(load_scene(Path(tmp) / "Empty.xml"), *size)
    scene = load_scene(SCENE)
    declared = gpu.prepare(scene, *size)
    auto = gpu.prepare(scene, *size, lod="auto")
    floor = RawClear(device, *size)
    out: dict[str, float | str] = {"adapter": device.adapter.info.get("device", "?")}
    # Interleave the measurements in rounds so drift on a shared machine hits all alike.
    runs: dict[str, list[float]] = {"floor": [], "empty": [], "steady": [], "steady_lod": []}
    fns = {"floor": floor.frame, "empty": empty.render, "steady": declared.render,
           "steady_lod": auto.render}  # fmt: skip
    for _ in range(5):
        for name, fn in fns.items():
            runs[name].append(median_time(fn, max(1, frames // 5), warmup=2))
    out.update({k: statistics.median(v) for k, v in runs.items()})
    out["triangles"] = sum(d.index_count // 3 for d in declared.draws)
    out["triangles_lod"] = sum(d.index_count // 3 for d in auto.draws)
    return out


def _pygfx_scene(size: tuple[int, int], adapter: str):
    import pygfx as gfx
    import wgpu
    from rendercanvas.offscreen import RenderCanvas
    from wgpu.backends.wgpu_native.extras import set_instance_extras

    set_instance_extras(backends=["Vulkan"])
    if adapter == "lavapipe":
        gfx.renderers.wgpu.select_adapter(
            wgpu.gpu.request_adapter_sync(force_fallback_adapter=True)
        )
    elif adapter != "gpu":
        found = [a for a in wgpu.gpu.enumerate_adapters_sync()
                 if adapter.lower() in a.info.get("device", "").lower()]  # fmt: skip
        gfx.renderers.wgpu.select_adapter(found[0])
    canvas = RenderCanvas(size=size, pixel_ratio=1)
    renderer = gfx.WgpuRenderer(canvas, pixel_ratio=1)  # no supersampling: the same pixels
    scene = gfx.Scene()
    scene.add(gfx.AmbientLight("#fff", 0.05))
    red = (1, 0, 20 / 255)  # the course's 255 0 20
    spheres = [
        ((-0.5, 0, 0), 0.5, gfx.MeshStandardMaterial(color=red, roughness=0.2)),
        ((0.5, 0, 0), 0.5, gfx.MeshPhongMaterial(color=red, shininess=50)),
        ((0.75, 1.5, 0), 0.1, gfx.MeshBasicMaterial(color=(1, 1, 1))),
        ((-0.75, -1.5, 2), 0.1, gfx.MeshBasicMaterial(color=(1, 1, 1))),
    ]  # fmt: skip
    for position, radius, material in spheres:
        mesh = gfx.Mesh(gfx.sphere_geometry(radius, 120, 80), material)
        mesh.local.position = position
        scene.add(mesh)
    for position in ((0.75, 1.5, 0), (-0.75, -1.5, 2)):
        light = gfx.PointLight("#fff", 1.0, decay=0)
        light.local.position = position
        scene.add(light)
    camera = gfx.PerspectiveCamera(FOV_DEG, size[0] / size[1], depth_range=(0.02, 1000))
    camera.local.position = (0, 0, 10)
    canvas.request_draw(lambda: renderer.render(scene, camera))
    return canvas


def pygfx_worker(size: tuple[int, int], frames: int, adapter: str) -> dict:
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from floor import median_time

    canvas = _pygfx_scene(size, adapter)
    image = canvas.draw()
    assert image.shape[:2] == (size[1], size[0]) and image[..., :3].std() > 1  # drew something
    return {"steady": median_time(canvas.draw, frames, warmup=2)}


# -- the run


def main() -> None:
    sys.path.insert(0, str(ROOT))
    from a4wgpu.commands import parse_size

    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--size", type=parse_size, default=(800, 600))
    parser.add_argument("--frames", type=int, default=60)
    parser.add_argument("--repeats", type=int, default=3, help="fresh processes per first frame")
    parser.add_argument("--adapter", default="lavapipe")
    parser.add_argument("--no-pygfx", action="store_true", help="a4wgpu and the floor only")
    parser.add_argument("--worker", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker == "a4wgpu":
        print(json.dumps(a4wgpu_worker(args.size, args.frames, args.adapter)))
        return
    if args.worker == "pygfx":
        print(json.dumps(pygfx_worker(args.size, args.frames, args.adapter)))
        return
    if args.worker == "pygfx-first":
        _pygfx_scene(args.size, args.adapter).draw()
        return

    w, h = args.size
    a4 = _worker("a4wgpu", args)
    with tempfile.TemporaryDirectory() as tmp:
        render = [sys.executable, "-m", "a4wgpu", "render", str(SCENE), "-o", f"{tmp}/x.png",
                  "--size", f"{w}x{h}", "--adapter", args.adapter]  # fmt: skip
        first = _first_frames(render, args.repeats)
        first_lod = _first_frames([*render, "--lod", "auto"], args.repeats)
        first_cold = statistics.median(
            _wall(render, MESA_SHADER_CACHE_DISABLE="true") for _ in range(args.repeats)
        )
    peer = None
    if not args.no_pygfx:
        peer = _worker("pygfx", args)
        pygfx_cmd = [sys.executable, __file__, "--worker", "pygfx-first", "--size", f"{w}x{h}",
                     "--adapter", args.adapter]  # fmt: skip
        peer["first"] = _first_frames(pygfx_cmd, args.repeats)

    floor = a4["floor"]
    load = os.getloadavg()[0]
    print(f"{SCENE.stem} at {w}x{h} on {a4['adapter']} ({args.adapter}); load average "
          f"{load:.2f} on {os.cpu_count()} cores; steady = median of {args.frames} frames, first "
          f"frame = median of {args.repeats} fresh processes")  # fmt: skip
    print(f"{'':44s} {'steady ms':>10s} {'× floor':>8s} {'first s':>8s} {'× pygfx':>8s}")

    def row(name: str, steady: float | None, first_s: float | None, vs: float | None) -> None:
        s = f"{steady * 1e3:10.2f} {steady / floor:8.2f}" if steady is not None else " " * 19
        f = f"{first_s:8.2f}" if first_s is not None else " " * 8
        r = f"{vs:8.3f}" if vs is not None else ""
        print(f"{name:44s} {s} {f} {r}")

    row("raw clear + read-back (the floor)", floor, None, None)
    row("a4wgpu, empty scene", a4["empty"], None, None)
    ps = peer["steady"] if peer else None
    pf = peer["first"] if peer else None
    row(f"a4wgpu, declared ({a4['triangles']} triangles)", a4["steady"], first,
        a4["steady"] / ps if ps else None)  # fmt: skip
    row(f"a4wgpu, --lod auto ({a4['triangles_lod']} triangles)", a4["steady_lod"], first_lod,
        a4["steady_lod"] / ps if ps else None)  # fmt: skip
    row("a4wgpu, declared, Mesa shader cache off", None, first_cold, None)
    if peer:
        row("pygfx 0.17 (same geometry and lights)", ps, pf, 1.0)
        print(f"first frame a4wgpu / pygfx: {first / pf:.3f} (declared), {first_lod / pf:.3f} "
              "(--lod auto)")  # fmt: skip
    print("(× pygfx: a4wgpu's steady time over pygfx's; first-frame ratios on the line above)")


if __name__ == "__main__":
    main()
