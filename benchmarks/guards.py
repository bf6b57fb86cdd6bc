"""The cost of the numerical guards: steady frame time of each scene with the real
``wgsl/chunks/lighting.wgsl`` + ``math.wgsl`` against the same chunks assembled with the
``UNGUARDED`` flag (same equations, no floors, clamps or selects; safe_normalize is plain
normalize), same run, same device.

    .venv/bin/python benchmarks/guards.py [--size 800x600] [--frames 60] [SCENE ...]

Each scene is prepared twice — two renderers, so two pipeline caches — and the two frames are
timed interleaved, frame by frame, so drift of a shared machine hits both sides alike; printed:
min and median of each side and the median of the per-pair ratio guarded/unguarded.  Steady
frame = submit + readback of a prepared scene; the clear + readback baseline of an empty scene
is printed so the shading share can be read off.
Besides the bundled scenes, two synthetic ones stress the per-light loop: a sphere filling the
view lit by 16 lights, Cook-Torrance and Blinn-Phong.  Last, a compute kernel that does nothing
but shade (the chunk's blinn_phong + cook_torrance, 16 lights) times the guards without raster,
texture or readback costs.
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import a4wgpu.backends.gpu as gpu_module  # noqa: E402
from a4wgpu.backends import shader_backend  # noqa: E402
from a4wgpu.backends.gpu import GpuRenderer  # noqa: E402
from a4wgpu.backends.wgsl import WgslBackend  # noqa: E402
from a4wgpu.commands import bundled_scenes, parse_size  # noqa: E402
from a4wgpu.scene.parser import load_scene  # noqa: E402
from a4wgpu.shaders.preprocess import preprocess  # noqa: E402
from a4wgpu.shaders.sources import source_dir  # noqa: E402

UNGUARDED = frozenset({"UNGUARDED"})  # the chunks' flag that compiles their guards out
EMPTY_SCENE = """<scene><object><name>Camera</name><data type="SceneCamera">
<translation>0 0 10</translation></data></object></scene>"""


def sixteen_lights(shader: str) -> str:
    param = (
        "<roughness>0.05</roughness>" if shader == "CookTorrance" else "<shininess>50</shininess>"
    )
    lights = "".join(
        f'<object><name>L{i}</name><data type="SceneLight"><translation>{(i % 4) - 1.5} '
        f"{(i // 4) - 1.5} 3</translation><intensity>0.3 0.3 0.3</intensity></data></object>"
        for i in range(16)
    )
    return (
        f"<scene><material><name>M</name><data><type>{shader}</type>{param}</data></material>"
        "<object><name>S</name><data><mesh>Sphere</mesh><material>M</material>"
        "<scale>3 3 3</scale></data></object>"
        f'{lights}<object><name>Camera</name><data type="SceneCamera"><translation>0 0 10'
        "</translation></data></object></scene>"
    )


class UnguardedWgsl(WgslBackend):
    """The WGSL backend with the chunks' guards compiled out (the ``UNGUARDED`` flag)."""

    def create_modules(self, device, variant):
        return super().create_modules(device, without_guards(variant))

    def source_text(self, variant):
        return super().source_text(without_guards(variant))


def without_guards(variant):
    return dataclasses.replace(variant, flags=variant.flags | UNGUARDED)


def prepare(scene, size, unguarded: bool):
    """A prepared frame on a fresh renderer, its pipelines built from the chosen chunks."""
    backends = {"wgsl": UnguardedWgsl()} if unguarded else {}
    frame = GpuRenderer(shader_backends=backends).prepare(scene, *size, backend="wgsl")
    frame.render()  # warm-up
    return frame


def frame_time(frame) -> float:
    start = time.perf_counter()
    frame.render()
    return time.perf_counter() - start


def paired_times(guarded, unguarded, frames: int) -> tuple[list[float], list[float]]:
    """Frame times, the two sides interleaved frame by frame (the order swapped every pair), so
    a shared machine's load hits both alike."""
    g, u = [], []
    for k in range(frames):
        if k % 2:
            u.append(frame_time(unguarded))
            g.append(frame_time(guarded))
        else:
            g.append(frame_time(guarded))
            u.append(frame_time(unguarded))
    return g, u


KERNEL = """
#include <interface>
#include <lighting>

@group(0) @binding(9) var<storage, read_write> out_color: array<vec4<f32>>;

// Shading only: each invocation shades ITERATIONS points of a unit sphere seen from +Z, with the
// frame's 16 lights, through the chunk's blinn_phong and cook_torrance.
@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    var acc = vec4<f32>(0.0);
    for (var k = 0u; k < ITERATIONSu; k++) {
        let t = f32(gid.x * ITERATIONSu + k) * 0.618034;
        let u = fract(t) * 2.0 - 1.0;
        let v = fract(t * 0.7548777) * 2.0 - 1.0;
        let N = safe_normalize(vec3<f32>(u, v, 1.0));
        let P = N;
        let V = safe_normalize(vec3<f32>(0.0, 0.0, 10.0) - P);
        let kd = vec3<f32>(0.8, 0.4, 0.2);
        let bp = blinn_phong(N, V, P, kd, vec3<f32>(1.0), 50.0);
        let ct = cook_torrance(N, V, P, kd, vec3<f32>(1.0), 0.05);
        acc += vec4<f32>(bp, ct.x);
    }
    out_color[gid.x] = acc;
}
"""


def kernel_time(flags: frozenset[str], invocations: int, iterations: int):
    """Per-dispatch times of the shading kernel, the chunks assembled with ``flags``."""
    import numpy as np
    import wgpu

    from a4wgpu.backends.device import get_device
    from a4wgpu.diagnostics.stability import frame_bytes

    device = get_device()
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "kernel.wgsl"
        path.write_text(KERNEL.replace("ITERATIONS", str(iterations)))
        code = preprocess(path, source_dir("wgsl") / "chunks", flags)
    pipeline = device.create_compute_pipeline(
        layout="auto", compute={"module": device.create_shader_module(code=code),
                                "entry_point": "main"},
    )  # fmt: skip
    positions = np.array([[(i % 4) - 1.5, (i // 4) - 1.5, 3.0] for i in range(16)])
    frame = frame_bytes(positions, np.full((16, 3), 0.3))
    usage = wgpu.BufferUsage
    ubuf = device.create_buffer_with_data(data=frame, usage=usage.UNIFORM)
    out = device.create_buffer(size=invocations * 16, usage=usage.STORAGE | usage.COPY_SRC)
    group = device.create_bind_group(
        layout=pipeline.get_bind_group_layout(0),
        entries=[{"binding": 0, "resource": {"buffer": ubuf}},
                 {"binding": 9, "resource": {"buffer": out}}],
    )  # fmt: skip

    def dispatch() -> None:
        encoder = device.create_command_encoder()
        cpass = encoder.begin_compute_pass()
        cpass.set_pipeline(pipeline)
        cpass.set_bind_group(0, group)
        cpass.dispatch_workgroups(invocations // 64)
        cpass.end()
        device.queue.submit([encoder.finish()])
        device.queue.read_buffer(out, 0, 16)  # waits for the dispatch

    dispatch()
    return dispatch


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("scenes", nargs="*")
    parser.add_argument("--size", type=parse_size, default=(800, 600))
    parser.add_argument("--frames", type=int, default=60)
    parser.add_argument("--kernel-only", action="store_true", help="time only the kernel")
    parser.add_argument("--kernel-iterations", type=int, default=64,
                        help="points per invocation of the shading-only compute kernel "
                        "(0: skip it)")  # fmt: skip
    args = parser.parse_args()
    assert shader_backend("wgsl") is not None
    with tempfile.TemporaryDirectory() as tmp:
        scenes = []
        for name, text in (("Empty", EMPTY_SCENE), ("16LightsCookTorrance",
                           sixteen_lights("CookTorrance")), ("16LightsPhong",
                           sixteen_lights("Phong"))):  # fmt: skip
            path = Path(tmp) / f"{name}.xml"
            path.write_text(text)
            scenes.append((name, load_scene(path)))
        paths = [Path(s) for s in args.scenes] or bundled_scenes()
        scenes[1:1] = [(p.stem, load_scene(p)) for p in paths]

        w, h = args.size
        device = gpu_module.renderer().device.adapter.info.get("device", "?")
        print(f"{w}x{h}, wgsl on {device}, {args.frames} interleaved frame pairs per scene")
        print(f"{'scene':24s} {'guarded ms':>17s} {'unguarded ms':>17s} {'paired ratio':>13s}")
        print(f"{'':24s} {'min':>8s} {'median':>8s} {'min':>8s} {'median':>8s} {'median':>13s}")
        for name, scene in [] if args.kernel_only else scenes:
            guarded, unguarded = prepare(scene, args.size, False), prepare(scene, args.size, True)
            g, u = paired_times(guarded, unguarded, args.frames)
            ratio = statistics.median(a / b for a, b in zip(g, u))
            print(f"{name:24s} {min(g) * 1e3:8.2f} {statistics.median(g) * 1e3:8.2f} "
                  f"{min(u) * 1e3:8.2f} {statistics.median(u) * 1e3:8.2f} {ratio:13.3f}",
                  flush=True)  # fmt: skip

    if args.kernel_iterations:
        n, it = 4096, args.kernel_iterations
        g_run, u_run = kernel_time(frozenset(), n, it), kernel_time(UNGUARDED, n, it)
        g, u = [], []
        for k in range(args.frames):
            for run, times in ((g_run, g), (u_run, u)) if k % 2 == 0 else ((u_run, u), (g_run, g)):
                start = time.perf_counter()
                run()
                times.append(time.perf_counter() - start)
        ratio = statistics.median(a / b for a, b in zip(g, u))
        print(f"shading kernel ({n * it} points × 16 lights, Blinn-Phong + Cook-Torrance): "
              f"guarded min {min(g) * 1e3:.2f} ms, median {statistics.median(g) * 1e3:.2f}; "
              f"unguarded min {min(u) * 1e3:.2f}, median {statistics.median(u) * 1e3:.2f}; "
              f"paired ratio {ratio:.3f}")  # fmt: skip


if __name__ == "__main__":
    main()
