"""The uniform interface is described once (a4wgpu/shaders/interface.py) and rendered three
times — WGSL structs, std140 GLSL blocks, packed bytes.  Here all three meet on the GPU: a
compute shader in each language reads every component of every uniform from a buffer packed by
Python and must return exactly the values that were packed."""

from __future__ import annotations

import os
import re
import subprocess

import numpy as np
import pytest

from a4wgpu.shaders.interface import (
    TYPES,
    UNIFORM_BLOCKS,
    Field,
    UniformBlock,
    block_dtype,
    block_layout,
    glsl_block,
    pack_block,
    wgsl_block,
    wgsl_uniforms,
)
from a4wgpu.shaders.variants import Variant

OUT_BINDING = 15


def distinct_values(block):
    """A value per field whose every component differs (exact in float32), and per component
    (GLSL expression, WGSL expression, expected value), in the order the probes write them."""
    values, reads = {}, []
    for i, f in enumerate(block.fields):
        t, g = TYPES[f.type], f.glsl_name  # GLSL reads by the framework's name
        base = 1000.0 * (i + 1)
        if t.integer:
            values[f.name] = 7 + i
            reads.append((f"float({g})", f"f32({block.var}.{f.name})", 7.0 + i))
        elif f.count is not None:
            n = f.count - 3  # a short array: the rest must read as zeros
            arr = base + np.arange(n * t.rows).reshape(n, t.rows)
            values[f.name] = arr
            for k in range(f.count):
                for c in range(t.rows):
                    expect = arr[k, c] if k < n else 0.0
                    reads.append((f"{g}[{k}][{c}]", f"{block.var}.{f.name}[{k}][{c}]", expect))
        elif t.columns > 1:
            mat = base + 10 * np.arange(t.rows)[:, None] + np.arange(t.columns)[None, :]
            values[f.name] = mat
            for c in range(t.columns):
                for r in range(t.rows):  # [c][r]: column c, row r in both languages
                    reads.append((f"{g}[{c}][{r}]", f"{block.var}.{f.name}[{c}][{r}]", mat[r, c]))
        elif t.rows == 1:
            values[f.name] = base + 0.5
            reads.append((g, f"{block.var}.{f.name}", base + 0.5))
        else:
            vec = base + np.arange(t.rows)
            values[f.name] = vec
            reads += [(f"{g}[{c}]", f"{block.var}.{f.name}[{c}]", vec[c]) for c in range(t.rows)]
    return values, reads


def wgsl_probe(block, reads) -> str:
    body = "\n".join(f"    out_values[{k}] = {w};" for k, (_, w, _) in enumerate(reads))
    return (
        f"{wgsl_block(block)}\n@group({block.group}) @binding({OUT_BINDING}) "
        "var<storage, read_write> out_values: array<f32>;\n"
        f"@compute @workgroup_size(1)\nfn main() {{\n{body}\n}}\n"
    )


def glsl_probe(block, reads) -> str:
    body = "\n".join(f"    out_values[{k}] = {g};" for k, (g, _, _) in enumerate(reads))
    return (
        f"#version 450\nlayout(local_size_x = 1) in;\n{glsl_block(block)}"
        f"layout(set={block.group}, binding={OUT_BINDING}, std430) buffer A4Out "
        "{ float out_values[]; };\n"
        f"void main() {{\n{body}\n}}\n"
    )


def run_probe(device, code: str, label: str, block, data: bytes, n: int) -> np.ndarray:
    import wgpu

    module = device.create_shader_module(label=label, code=code)
    pipeline = device.create_compute_pipeline(
        layout="auto", compute={"module": module, "entry_point": "main"}
    )
    ubuf = device.create_buffer_with_data(data=data, usage=wgpu.BufferUsage.UNIFORM)
    out = device.create_buffer(
        size=4 * n, usage=wgpu.BufferUsage.STORAGE | wgpu.BufferUsage.COPY_SRC
    )
    group = device.create_bind_group(
        layout=pipeline.get_bind_group_layout(block.group),
        entries=[
            {"binding": block.binding, "resource": {"buffer": ubuf}},
            {"binding": OUT_BINDING, "resource": {"buffer": out}},
        ],
    )
    encoder = device.create_command_encoder()
    cpass = encoder.begin_compute_pass()
    cpass.set_pipeline(pipeline)
    cpass.set_bind_group(block.group, group)
    cpass.dispatch_workgroups(1)
    cpass.end()
    device.queue.submit([encoder.finish()])
    return np.frombuffer(device.queue.read_buffer(out), dtype=np.float32)


# Every type a uniform may have, in an order that needs padding, as a future uniform would be.
EVERY_TYPE = UniformBlock(
    "Everything", "everything", 3, 0,
    (
        *(Field(f"u_{name}", name) for name in TYPES),
        Field("u_float2", "float"), Field("u_vec2b", "vec2"), Field("u_vec3b", "vec3"),
        Field("u_vec3s", "vec3", 5), Field("u_vec4s", "vec4", 4),
    ),
)  # fmt: skip


@pytest.mark.parametrize("block", [*UNIFORM_BLOCKS, EVERY_TYPE], ids=lambda b: b.struct)
def test_wgsl_glsl_and_packing_agree_on_the_gpu(gpu, block):
    values, reads = distinct_values(block)
    data = pack_block(block, values)
    assert len(data) == block_layout(block)[1]
    expected = np.array([e for _, _, e in reads], dtype=np.float32)
    from_wgsl = run_probe(gpu.device, wgsl_probe(block, reads), "wgsl", block, data, len(reads))
    from_glsl = run_probe(
        gpu.device, glsl_probe(block, reads), "probe.comp", block, data, len(reads)
    )
    np.testing.assert_array_equal(from_wgsl, expected)
    np.testing.assert_array_equal(from_glsl, expected)


def test_the_translator_declares_the_described_blocks():
    from a4wgpu.backends.glsl import GLSL

    variant = Variant("Phong", "glsl", (("diffuse", "constant"), ("specular", "constant")))
    text = GLSL.source_text(variant)
    for block in UNIFORM_BLOCKS:
        head = glsl_block(block).splitlines()[0]  # layout(set=…, binding=…, std140) uniform …
        assert head in text, block.struct
        emitted = text[text.index(head) : text.index("};\n", text.index(head)) + 3]
        # members the shader does not use are emitted renamed (a4_...), at the same place
        assert re.sub(r" a4_(\w+);", r" \1;", emitted) == glsl_block(block)


def test_the_wgsl_modules_paste_the_generated_structs():
    from a4wgpu.shaders.wgsl import assemble_wgsl

    text = assemble_wgsl(
        Variant("Phong", "wgsl", (("diffuse", "constant"), ("specular", "constant")))
    )
    assert wgsl_uniforms() in text


def test_packing_refuses_a_uniform_left_unfilled_or_misspelt():
    block = UNIFORM_BLOCKS[1]
    with pytest.raises(KeyError, match="mWorldIT"):
        pack_block(block, {"mWorld": np.eye(4)})
    with pytest.raises(KeyError, match="mWorldITT"):
        pack_block(block, {"mWorld": np.eye(4), "mWorldIT": np.eye(3), "mWorldITT": np.eye(3)})


def test_layout_offsets_follow_std140():
    slots, size = block_layout(UNIFORM_BLOCKS[0])
    offsets = {s.field.name: s.offset for s in slots}
    assert (offsets["worldCam"], offsets["exposure"], offsets["numLights"]) == (192, 204, 220)
    assert (offsets["lightPosition"], offsets["lightIntensity"], size) == (224, 480, 736)


def _touch(f: Field) -> str:
    """A GLSL expression reading ``f`` (its last element for an array: glslang reflects only
    what a shader uses, and an array as far as it is read)."""
    t, g = TYPES[f.type], f.glsl_name
    if f.count is not None:
        return f"{g}[{f.count - 1}].x"
    if t.columns > 1:
        return f"{g}[0][0]"
    if t.integer:
        return f"float({g})"
    return g if t.rows == 1 else f"{g}.x"


@pytest.mark.parametrize("block", [*UNIFORM_BLOCKS, EVERY_TYPE], ids=lambda b: b.struct)
def test_the_dtype_puts_each_member_where_glslang_does(glslang, tmp_path, block):
    """``block_dtype`` (what ``pack_block`` fills) against std140 as glslangValidator's own
    layout engine reflects it: every member's offset and array stride; the size is glslang's
    rounded up to the struct's 16-byte alignment, as WGSL sizes a uniform struct (the GPU test
    above reads every member through WGSL as well)."""
    dtype = block_dtype(block)
    touch = " + ".join(_touch(f) for f in block.fields)
    probe = tmp_path / "probe.comp"
    probe.write_text(
        "#version 450\nlayout(local_size_x = 1) in;\n" + glsl_block(block)
        + f"layout(set = 3, binding = {OUT_BINDING}, std430) buffer Out {{ float o[]; }};\n"
        + f"void main() {{ o[0] = {touch}; }}\n"
    )  # fmt: skip
    done = subprocess.run([glslang, "-V", "-q", str(probe), "-o", os.devnull],
                          capture_output=True, text=True, check=True)  # fmt: skip
    members = dict(re.findall(r"^(\w+): offset (\d+),", done.stdout, re.MULTILINE))
    strides = dict(
        re.findall(r"^(\w+): offset \d+,.* arrayStride (\d+)", done.stdout, re.MULTILINE)
    )
    (size,) = re.findall(rf"^{block.glsl_name}: offset -1, .* size (\d+),", done.stdout, re.M)
    for f in block.fields:
        subtype, offset = dtype.fields[f.name]
        assert offset == int(members[f.glsl_name]), f.name
        if f.count is not None:
            assert subtype.base.itemsize == int(strides[f.glsl_name]), f.name
    assert dtype.itemsize == -(-int(size) // 16) * 16


def test_the_packed_bytes_are_the_dtype_filled():
    """``pack_block`` writes through ``block_dtype``: the bytes read back through the dtype
    give the values (float32), the holes between members are zero."""
    for block in (*UNIFORM_BLOCKS, EVERY_TYPE):
        values, _ = distinct_values(block)
        dtype = block_dtype(block)
        data = pack_block(block, values)
        record = np.frombuffer(data, dtype=dtype)[0]
        for f in block.fields:
            t, got, want = TYPES[f.type], record[f.name], np.asarray(values[f.name])
            if f.count is not None:
                np.testing.assert_array_equal(got["v"][: len(want)], want.astype(np.float32))
                assert not got["v"][len(want) :].any(), f.name
            elif t.columns > 1:
                np.testing.assert_array_equal(got["v"], want.T.astype(np.float32))
            else:
                np.testing.assert_array_equal(got, want.astype(got.dtype))
        # Every member's components set to a pattern without a zero byte: what stays zero in
        # that record is padding, and the packed bytes must be zero there.
        marked = np.zeros((), dtype=dtype)
        for f in block.fields:
            t = TYPES[f.type]
            pattern = np.frombuffer(b"\x11\x22\x33\x44", dtype="<i4" if t.integer else "<f4")
            padded = f.count is not None or t.columns > 1  # elements with a field v
            (marked[f.name]["v"] if padded else marked[f.name])[...] = pattern[0]
        padding = np.frombuffer(marked.tobytes(), dtype=np.uint8) == 0
        assert not np.frombuffer(data, dtype=np.uint8)[padding].any(), block.struct


def test_docs_design_states_the_interface_blocks():
    """docs/design.md §3's table of uniform blocks: each row's binding, names, size in bytes
    and members (arrays with their length), in order, are those of UNIFORM_BLOCKS."""
    from pathlib import Path

    design = (Path(__file__).resolve().parents[1] / "docs" / "design.md").read_text()
    rows = re.findall(r"^\| (\d), (\d) \| `(\w+): (\w+)` / `(\w+)` \((\d+) bytes\) \| (.*) \|$",
                      design, re.MULTILINE)  # fmt: skip
    assert len(rows) == len(UNIFORM_BLOCKS)
    for (group, binding, var, struct, glsl, size, members), block in zip(
        rows, UNIFORM_BLOCKS, strict=True
    ):
        assert (int(group), int(binding), var, struct) == (
            block.group, block.binding, block.var, block.struct)  # fmt: skip
        assert glsl == f"A4{block.struct}"
        assert int(size) == block_layout(block)[1], f"{struct}: the size in docs/design.md"
        # the members: the backticked names outside parentheses, in order
        named = re.findall(r"`(\w+(?:\[\d+\])?)`", re.sub(r"\([^()]*\)", "", members))
        assert named == [f.name + (f"[{f.count}]" if f.count else "") for f in block.fields]
