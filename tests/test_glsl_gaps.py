"""Constructs glslang accepts that the translator rewrites for naga, each rendered and its value
checked against the same computation in numpy; and where errors are placed without glslang."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from cli_helpers import run_cli
from test_glsl_corpus import SCENE, SIZE

from a4wgpu.scene.parser import load_scene

ROOT = Path(__file__).resolve().parents[1]
VERT = (ROOT / "glsl_ref" / "Phong.vert").read_text()


def render_value(folder: Path, frag: str, vert: str = VERT) -> np.ndarray:
    """The colours the fragment shader writes on the corpus scene's sphere (rgba32float): the
    pixels of alpha 0.5, which the test's shader writes (the background is 0, 0, 0, 1)."""
    from a4wgpu.api import render

    (folder / "Prog.vert").write_text(vert)
    (folder / "Prog.frag").write_text(frag)
    (folder / "scene.xml").write_text(SCENE.format(name="Prog"))
    image = render(load_scene(folder / "scene.xml"), SIZE, backend="glsl",
                   target_format="rgba32float")  # fmt: skip
    return image[image[..., 3] == 0.5][:, :3]


def test_declaration_as_while_condition(gpu, tmp_path):
    frag = """#version 120
void main() {
    float s = 0.0;
    float k = 0.0;
    while (bool go = k < 5.0) {
        k += 1.0;
        if (k == 2.0) continue;
        s += 0.0625 * k;
    }
    float n = 0.0;
    while (bool more = n < 3.0) n += 1.0;
    gl_FragColor = vec4(s, n / 4.0, k / 8.0, 0.5);
}
"""
    s, k = 0.0, 0.0
    while k < 5.0:  # the same loop, continue included
        k += 1.0
        if k == 2.0:
            continue
        s += 0.0625 * k
    got = render_value(tmp_path, frag)
    assert len(got) > 10
    np.testing.assert_allclose(got, np.broadcast_to([s, 3.0 / 4.0, k / 8.0], got.shape), atol=1e-6)


def test_vertex_main_without_gl_position_compiles_and_warns(gpu, tmp_path, capsys):
    (tmp_path / "NoPos.vert").write_text(
        "#version 120\nvarying vec2 uv;\nvoid main() { uv = vec2(0.0); }\n"
    )
    code, out, err = run_cli(capsys, "translate", str(tmp_path / "NoPos.vert"), "--no-wgsl")
    assert code == 0, err
    assert "gl_Position = vec4(0.0);" in out
    assert (
        "NoPos.vert: the vertex shader never writes gl_Position, so nothing it draws is visible"
        in err
    )
    # as render takes it: nothing of the object is drawn (w = 0 clips every vertex)
    vert = VERT.replace("gl_Position", "vec4 unused")
    got = render_value(tmp_path, "#version 120\nvoid main() { gl_FragColor = vec4(0.5); }\n", vert)
    assert len(got) == 0
    assert (
        len(render_value(tmp_path, "#version 120\nvoid main() { gl_FragColor = vec4(0.5); }\n"))
        > 10
    )


FRAG_MISMATCH = """#version 120
varying vec3 worldNormal;
// vec4 getFiberColorColor(fUV)
void main()
{
    vec4 c = vec4(1.0);
    vec3 n = normalize(worldNormal);
    gl_FragColor = c * n;
}
"""


def test_span_less_naga_error_is_placed_at_its_operator(gpu, tmp_path, monkeypatch, capsys):
    """Without glslang, naga's validator names no place; the operator it names is found."""
    monkeypatch.setenv("A4WGPU_GLSLANG", "0")
    (tmp_path / "Toon.vert").write_text(VERT)
    (tmp_path / "Toon.frag").write_text(FRAG_MISMATCH)
    code, _, err = run_cli(capsys, "translate", str(tmp_path / "Toon.frag"), "--no-wgsl")
    assert code == 2
    assert (
        f"{tmp_path / 'Toon.frag'}:8:22: type mismatch: vec4 * vec3 is not defined in GLSL" in err
    )
    assert "Toon.vert" not in err  # the fragment's file, not its twin's
    # glslang, where present, says the same place
    monkeypatch.setenv("A4WGPU_GLSLANG", "1")
    code, _, err = run_cli(capsys, "translate", str(tmp_path / "Toon.frag"), "--no-wgsl")
    assert code == 2 and f"{tmp_path / 'Toon.frag'}:8:" in err


def test_a_commented_out_call_makes_no_code_and_no_warning(gpu, tmp_path, capsys):
    frag = FRAG_MISMATCH.replace("c * n", "c * vec4(n, 1.0)")
    (tmp_path / "Toon.vert").write_text(VERT)
    (tmp_path / "Toon.frag").write_text(frag)
    code, out, err = run_cli(capsys, "translate", str(tmp_path / "Toon.frag"), "--no-wgsl")
    assert code == 0, err
    assert "getFiberColorColor(vec2" not in out and "colFiberColor" not in out
    assert "warning" not in err


@pytest.mark.parametrize(
    ("text", "line", "message"),
    [
        ("#version 120 core\nvoid main() { gl_FragColor = vec4(1.0); }\n", 1,
         "#version 120 core: a profile (core, compatibility, es) after the version came with "
         "GLSL 1.50; write '#version 120'"),
        ("#version 110 es\nvoid main() { gl_FragColor = vec4(1.0); }\n", 1, "write '#version 120'"),
        ("/* first */\n#version 120\nvoid main() { gl_FragColor = vec4(1.0); }\n", None, ""),
        ("#version 120\nprecision highp float;\nvoid main() { gl_FragColor = vec4(1.0); }\n", 2,
         "'precision' is not part of GLSL 1.20 (precision qualifiers came with GLSL ES and 1.30)"),
        ("#version 120\nin vec3 v;\nvoid main() { gl_FragColor = vec4(v, 1.0); }\n", 2,
         "'in' at global scope is GLSL 1.30+, not 1.20; use 'attribute' (vertex inputs) or "
         "'varying' as the assignment does"),
        (b"#version 120\nvoid main() { gl_FragColor = vec4(1.0); }\n// caf\xe9\n", None, ""),
    ],
)  # fmt: skip
def test_glslang_verdicts_as_messages(glslang, tmp_path, capsys, text, line, message):
    """glslang's verdict (a non-zero exit without a line too), in GLSL terms, at its line."""
    path = tmp_path / "Mine.frag"
    path.write_bytes(text if isinstance(text, bytes) else text.encode())
    code, _, err = run_cli(capsys, "translate", str(path), "--no-validate", "--no-wgsl")
    if line is None:
        assert code == 0, err
        return
    assert code == 2
    assert f"{path}:{line}:" in err and message in err, err
