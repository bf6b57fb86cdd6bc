"""Nothing lost, limits enforced, device trouble worded.

Interrupted and failing writes leave no partial file; limits are refused with a message before
any GPU work; no Vulkan adapter, a GL-only adapter and a device lost mid-run each give one
clear ``DeviceError`` (exit 2), simulated without disturbing the session's device.
"""

from __future__ import annotations

import errno
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from cli_helpers import listing, run_cli

from a4wgpu import limits
from a4wgpu.backends import device as device_mod
from a4wgpu.errors import A4Error, A4Warning, DeviceError
from a4wgpu.io import files
from a4wgpu.scene.parser import load_scene

ROOT = Path(__file__).resolve().parents[1]
PHONG = ROOT / "scenes" / "TestScenePhong.xml"
CAMERA = '<object><name>Cam</name><data type="SceneCamera"><translation>0 0 3</translation></data></object>'  # noqa: E501
SIMPLE = (
    f"<scene>\n<object><name>O</name><data><mesh>Cube</mesh></data></object>\n{CAMERA}\n</scene>\n"
)


# --- nothing lost -------------------------------------------------------------------------------


def test_interrupt_during_png_write_leaves_nothing(capsys, tmp_path, monkeypatch):
    """Ctrl-C while the PNG is being written (after its bytes reached the temporary file)."""

    def interrupt(fd):
        raise KeyboardInterrupt

    monkeypatch.setattr(files.os, "fsync", interrupt)
    out = tmp_path / "out"
    code, _, err = run_cli(
        capsys, "render", str(PHONG), "--backend", "numpy", "--size", "8x8", "-o", f"{out}/"
    )
    assert code == 130
    assert err == "a4wgpu: interrupted; no partial output was written\n"
    assert listing(out) == []


def test_interrupt_keeps_the_previous_file(tmp_path, monkeypatch):
    """An interrupted rewrite leaves the old PNG/.npy/report intact and no temporary beside it."""
    old = {"a.png": b"old png", "a.npy": b"old npy", "report.md": b"old report"}
    for name, data in old.items():
        (tmp_path / name).write_bytes(data)
    real_write = os.write

    def half_then_interrupt(fd, data):  # the write of the new bytes is cut in the middle
        real_write(fd, bytes(data)[: len(data) // 2])
        raise KeyboardInterrupt

    class Cut:
        def __init__(self, fd, mode):
            self.fd = fd

        def __enter__(self):
            return self

        def __exit__(self, *exc):
            os.close(self.fd)

        def write(self, data):
            half_then_interrupt(self.fd, data)

    monkeypatch.setattr(files.os, "fdopen", Cut)
    image = np.zeros((4, 4, 4), np.uint8)
    for call in (
        lambda: files.write_png(tmp_path / "a.png", image),
        lambda: files.write_npy(tmp_path / "a.npy", image.astype(np.float32)),
        lambda: files.write_text(tmp_path / "report.md", "# new report\n" * 100),
    ):
        with pytest.raises(KeyboardInterrupt):
            call()
    assert {n: (tmp_path / n).read_bytes() for n in listing(tmp_path)} == old


def test_failed_write_is_an_error_and_leaves_no_temporary(capsys, tmp_path, monkeypatch):
    def full(src, dst):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(files.os, "replace", full)
    out = tmp_path / "out" / "x.png"
    code, _, err = run_cli(
        capsys, "render", str(PHONG), "--backend", "numpy", "--size", "8x8", "-o", f"{out}/"
    )
    assert code == 2
    assert err == (
        f"a4wgpu: error: {out}: cannot write the output (No space left on device); check the "
        "free space and the permissions there, or choose another -o\n"
        "a4wgpu: 1 of 1 scenes failed\n"
    )
    assert listing(out.parent) == []


def test_outputs_are_complete(tmp_path):
    """Written files read back whole (PNG decodes, .npy loads), with no temporary left."""
    from PIL import Image

    image = np.arange(4 * 6 * 4, dtype=np.uint8).reshape(4, 6, 4)
    files.write_png(tmp_path / "x.png", image)
    files.write_npy(tmp_path / "x.npy", image.astype(np.float32) / 255)
    files.write_text(tmp_path / "r.md", "report\n")
    assert np.array_equal(np.asarray(Image.open(tmp_path / "x.png")), image)
    assert np.array_equal(np.load(tmp_path / "x.npy"), image.astype(np.float32) / 255)
    assert listing(tmp_path) == ["r.md", "x.npy", "x.png"]


# --- limits -------------------------------------------------------------------------------------


def test_render_size_limits(gpu, capsys, tmp_path):
    code, _, err = run_cli(capsys, "render", str(PHONG), "--size", "20000x10", "-o", str(tmp_path))
    assert code == 2
    assert err == (
        "a4wgpu: error: render size 20000x10 is outside what the device allows (1..16384 per "
        "side); choose a smaller size (--size; size= in Python)\n"
        "a4wgpu: 1 of 1 scenes failed\n"
    )
    assert listing(tmp_path) == []
    # --save-float reads back 16 bytes a pixel: 12000² of them do not fit one 2 GiB buffer.
    with pytest.raises(A4Error) as info:
        gpu.check_size(12000, 12000, 16)
    assert str(info.value) == (
        "render size 12000x12000 at 16 bytes a pixel needs a 2,304,000,000-byte read-back "
        "buffer, over the device's max-buffer-size of 2,147,483,647 bytes; choose a smaller "
        "size (--size; size= in Python)"
    )
    gpu.check_size(12000, 12000, 4)


def test_mesh_limit_before_gpu_work(gpu, capsys, tmp_path, monkeypatch):
    """An OBJ over the (here lowered) triangle limit is refused naming its file, before any
    pipeline or buffer is made for it."""
    obj = tmp_path / "quad.obj"
    obj.write_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n")
    scene = tmp_path / "s.xml"
    scene.write_text(
        f"<scene><mesh><name>Quad</name><data><file>{obj}</file></data></mesh>"
        f"<object><name>O</name><data><mesh>Quad</mesh></data></object>{CAMERA}</scene>"
    )
    monkeypatch.setattr(limits, "MAX_MESH_TRIANGLES", 1)
    made = []
    monkeypatch.setattr(gpu, "pipeline", lambda variant: made.append(variant))
    code, _, err = run_cli(
        capsys, "render", str(scene), "--size", "8x8", "-o", f"{tmp_path / 'o'}/"
    )
    assert code == 2
    assert err == (
        f"a4wgpu: error: {obj}: mesh 'Quad' has 2 triangles, over the limit of 1; use a coarser "
        "mesh (fewer divisions, or decimate the OBJ)\na4wgpu: 1 of 1 scenes failed\n"
    )
    assert made == []
    assert listing(tmp_path / "o") == []


def test_mesh_buffer_limit():
    with pytest.raises(A4Error) as info:
        limits.check_mesh_buffers(1000, 10, "mesh 'M'", max_buffer=8000)
    assert str(info.value) == (
        "mesh 'M' needs a 16,000-byte buffer, over the device's max-buffer-size of 8,000 bytes; "
        "use a coarser mesh"
    )
    limits.check_mesh_buffers(500, 10, "mesh 'M'", max_buffer=8000)


@pytest.mark.parametrize(
    "generator, expected",
    [
        (
            '<cubemap><name>Sky</name><data><generator type="CubeGenSky"><size>8192</size>'
            "</generator></data></cubemap>",
            # The cube map limit is the size parameter's own range (the one texgen and --list
            # use too), so the parameter's range check speaks first.
            "<size> of CubeGenSky in cubemap 'Sky': must be at most 4096, got 8192",
        ),
        (
            '<mesh><name>P</name><data><generator type="MeshGenPlane"><divLatitude>4096'
            "</divLatitude><divLongitude>2048</divLongitude></generator></data></mesh>",
            "mesh 'P': MeshGenPlane with divLatitude 4096 × divLongitude 2048 would make "
            "8,394,753 vertices and 16,777,216 triangles, over the limit of 4,194,304 vertices "
            "and 8,388,608 triangles; use fewer divisions (the product of the two must stay "
            "under about 4 million)",
        ),
    ],
)
def test_generator_limits_from_parameters(tmp_path, generator, expected):
    path = tmp_path / "g.xml"
    path.write_text(f"<scene>\n{generator}\n{CAMERA}\n</scene>\n")
    with pytest.raises(A4Error) as info:
        load_scene(path)
    assert str(info.value) == f"{path}:2: {expected}"


def test_light_count_warned(capsys, tmp_path):
    """More than 16 point lights: a warning naming the ignored ones, and the render goes on."""
    lights = "".join(
        f'<object><name>L{i}</name><data type="SceneLight"><translation>{i} 2 2</translation>'
        "</data></object>"
        for i in range(18)
    )
    path = tmp_path / "lights.xml"
    path.write_text(f"<scene>{lights}{SIMPLE[8:]}")
    warning = (
        "18 point lights, but at most 16 reach a shader; keeping the strongest at the scene's "
        "objects, ignoring L16, L17"
    )
    with pytest.warns(A4Warning) as caught:  # API users get it through warnings.warn
        scene = load_scene(path)
    assert [str(w.message) for w in caught] == [f"{path}: {warning}"]
    assert len(scene.lights) == limits_max_lights() == 16
    assert scene.warnings == (warning,)
    code, _, err = run_cli(
        capsys, "render", str(path), "--backend", "numpy", "--size", "4x4", "-o", str(tmp_path)
    )
    assert code == 0
    assert err == f"a4wgpu: warning: {path}: {warning}\n"


def limits_max_lights() -> int:
    from a4wgpu.scene.model import MAX_POINT_LIGHTS

    return MAX_POINT_LIGHTS


# --- device trouble -----------------------------------------------------------------------------


def test_no_vulkan_adapter(tmp_path):
    """An empty Vulkan ICD list, in a subprocess (the session's device is left alone)."""
    env = dict(os.environ, VK_ICD_FILENAMES="/nonexistent.json", VK_DRIVER_FILES="/nonexistent")
    out = tmp_path / "x.png"
    proc = subprocess.run(
        [sys.executable, "-m", "a4wgpu", "render", str(PHONG), "--size", "8x8", "-o", f"{out}/"],
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 2, proc.stderr
    assert "Traceback" not in proc.stderr
    first, rest = proc.stderr.split("\n", 1)
    assert first.startswith("a4wgpu: error: no Vulkan adapter found (")
    assert first.endswith(device_mod.INSTALL_HINT)
    assert "No suitable graphics adapter found" in first
    assert rest == ""  # one paragraph, reported once
    assert not out.exists() and listing(tmp_path) == []


class FakeAdapter:
    def __init__(self, backend: str):
        self.info = {"backend_type": backend, "device": "llvmpipe (LLVM 15.0.6, 256 bits)"}


@pytest.mark.parametrize(
    "adapter, expected",
    [
        (
            FakeAdapter("OpenGL"),
            "the only adapter found runs on OpenGL (llvmpipe (LLVM 15.0.6, 256 bits)), not "
            "Vulkan; "
            "a4wgpu needs Vulkan (wgpu's GL fallback lacks rgba32float targets and windows); ",
        ),
        (None, "no Vulkan adapter found; "),
    ],
)
def test_gl_fallback_or_no_adapter(monkeypatch, adapter, expected):
    import wgpu

    monkeypatch.setattr(wgpu.gpu, "request_adapter_sync", lambda **kw: adapter)
    with pytest.raises(DeviceError) as info:
        device_mod.get_device.__wrapped__()
    assert str(info.value) == expected + device_mod.INSTALL_HINT


def test_device_lost_mid_run(gpu, capsys, tmp_path, monkeypatch):
    """A second, private device is destroyed after the frame is prepared: the render reports a
    lost device (exit 2), not a wgpu validation error, and writes nothing."""
    from a4wgpu.backends import gpu as gpu_mod

    device = gpu.device.adapter.request_device_sync()
    private = gpu_mod.GpuRenderer(device=device)
    real_prepare = private.prepare

    def prepare_then_lose(*args, **kwargs):
        frame = real_prepare(*args, **kwargs)
        device.destroy()  # as a driver reset would, between preparing and submitting
        return frame

    monkeypatch.setattr(private, "prepare", prepare_then_lose)
    monkeypatch.setattr(gpu_mod, "renderer", lambda: private)
    scene = tmp_path / "simple.xml"
    scene.write_text(SIMPLE)
    out = tmp_path / "out"
    code, _, err = run_cli(capsys, "render", str(scene), "--size", "8x8", "-o", f"{out}/")
    assert code == 2
    assert "Traceback" not in err
    last = err.strip().splitlines()[-1]
    assert last.startswith("a4wgpu: error: the GPU device was lost mid-run (")
    assert "device is lost" in last
    assert last.endswith(device_mod.LOST_HINT)
    assert listing(out) == []


def test_wgpu_errors_other_than_lost_pass_through():
    import wgpu

    with pytest.raises(wgpu.GPUValidationError), device_mod.device_errors():
        raise wgpu.GPUValidationError("In wgpuDeviceCreateBuffer: size too large")
    with pytest.raises(DeviceError) as info, device_mod.device_errors():
        raise wgpu.GPUOutOfMemoryError("Out of memory")
    assert str(info.value) == (
        "the GPU ran out of memory (Out of memory); try a smaller size (--size; size= in "
        "Python), fewer or smaller textures, or --samples 1 (sample_count=1)"
    )


def _deep_fragment(statements: str) -> str:
    return (
        "#version 120\nvarying vec3 worldPos;\nvarying vec3 worldNormal;\nvarying vec2 uv;\n"
        f"void main() {{\n{statements}\n"
        "gl_FragColor = vec4(getDiffuseColor(uv).rgb * x * y, 1.0);\n}\n"
    )


def test_deeply_nested_glsl_compiles_without_crashing(tmp_path):
    # Both crashed naga on the main thread's stack (SIGSEGV); glslangValidator accepts both.
    nested = "float x = " + "(" * 6000 + "uv.x" + ")" * 6000 + ";"
    chain = "float y = " + " + ".join(["uv.y"] * 30000) + ";"
    frag = tmp_path / "Deep.frag"
    frag.write_text(_deep_fragment(f"{nested}\n{chain}"))
    run = subprocess.run(
        [sys.executable, "-m", "a4wgpu", "translate", str(frag), "--no-wgsl"],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert (run.returncode, run.stderr) == (0, "")
    assert "layout(location=0) out vec4" in run.stdout


PREFIX = "float y = 1.0; float x = "  # 25 columns


@pytest.mark.parametrize(
    ("statement", "column", "what"),
    [  # main's '{' is the first level; the 50 000th '(' the 50 001st
        (PREFIX + "(" * 50000 + "1.0" + ")" * 50000 + ";", len(PREFIX) + 50000,
         "brackets nested over 50000 deep"),
        # 'float x =' are tokens 1-3, then "1.0+1.0...": token 200 001 is the 99 999th '+'
        (PREFIX + "+".join(["1.0"] * 100001) + ";", len(PREFIX) + 4 * 99999,
         "a statement of over 200000 tokens"),
    ],
    ids=["nesting", "statement"],
)  # fmt: skip
def test_glsl_too_deep_for_naga_is_refused(monkeypatch, statement, column, what):
    from a4wgpu.shaders.glsl import Source, translate_stage

    monkeypatch.setenv("A4WGPU_GLSLANG", "0")  # glslang refuses the first itself (its stack)
    text = _deep_fragment(statement)
    with pytest.raises(A4Error) as info:
        translate_stage(Source("deep.frag", text), "fragment", attributes=(), providers=())
    assert str(info.value) == (
        f"deep.frag:6:{column}: {what}: more than a4wgpu's GLSL compiler (naga) can parse; split "
        "the expression into several statements with temporaries"
    )


_NAGA_LOGS = """
from a4wgpu.backends.device import get_device
from a4wgpu.backends.glsl import compile_stage
from a4wgpu.errors import ShaderError
from a4wgpu.shaders.glsl import Source, Translation
from a4wgpu.shaders.glsl.sourcemap import Piece, SourceMap

text = "#version 450\\nlayout(location=0) out vec4 o;\\n" \\
    "void main() { mat2 m = mat2(vec4(1.0)); o = vec4(m[0], m[1]); }\\n"
tr = Translation("fragment", Source("Mat.frag", text), text,
                 SourceMap([Piece(text, None, False)]), {})
try:
    compile_stage(get_device(), tr)
except ShaderError as exc:
    print(exc)
"""


def test_naga_rust_debug_text_stays_out_of_the_error():
    # naga refuses mat2(vec4) and logs Rust debug text first (the translator now rewrites it
    # for naga, so this hands naga such 450 text itself)
    run = subprocess.run(
        [sys.executable, "-c", _NAGA_LOGS], capture_output=True, text=True, timeout=120
    )  # fmt: skip
    assert run.returncode == 0, run.stderr
    assert run.stdout.startswith("naga rejected the translated fragment shader")
    assert "Mat.frag: fragment stage: in function main: Composing 0's component type is not " \
        "expected" in run.stdout  # fmt: skip
    assert "Value(" not in run.stderr + run.stdout and "Matrix component" not in run.stderr
