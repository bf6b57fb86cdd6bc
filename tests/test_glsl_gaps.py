"""Constructs glslang accepts that the translator rewrites for naga, each rendered and its value
checked against the same computation in numpy; and where errors are placed without glslang."""

from __future__ import annotations

import subprocess
from pathlib import Path

import numpy as np
import pytest
from cli_helpers import run_cli
from test_glsl_corpus import SCENE, SIZE

from a4wgpu.errors import A4Warning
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
    with pytest.warns(A4Warning, match="never writes gl_Position"):
        got = render_value(
            tmp_path, "#version 120\nvoid main() { gl_FragColor = vec4(0.5); }\n", vert
        )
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


def rendered(tmp_path: Path, body: str, head: str = "") -> np.ndarray:
    """The one colour ``body`` writes (as ``vec3 result``) on every pixel of the sphere."""
    frag = (
        f"#version 120\n{head}\nvoid main() {{\n{body}\n    gl_FragColor = vec4(result, 0.5);\n}}\n"
    )
    got = render_value(tmp_path, frag)
    assert len(got) > 10
    assert np.ptp(got, axis=0).max() == 0.0  # the same on every pixel
    return got[0]


def test_mat2_of_a_vec4(gpu, tmp_path):
    body = "    mat2 m = mat2(vec4(0.1, 0.2, 0.3, 0.4));\n    vec2 v = m * vec2(1.0, 2.0);\n"
    got = rendered(tmp_path, body + "    vec3 result = vec3(m[0].y, v);")
    m = np.array([0.1, 0.2, 0.3, 0.4]).reshape(2, 2).T  # column-major: columns (.1 .2) (.3 .4)
    np.testing.assert_allclose(got, [m[1, 0], *(m @ [1.0, 2.0])], atol=1e-6)


def test_every_one_argument_mat2(gpu, tmp_path):
    """Of a vec4 the translator cannot type (a struct member), an ivec4, an int, a mat3."""
    head = "struct T { vec4 q; };"
    got = rendered(
        tmp_path,
        """    T t = T(vec4(0.25, 0.5, 0.75, 1.0));
    mat2 a = mat2(t.q);
    mat2x2 b = mat2x2(ivec4(1, 2, 3, 4));
    mat2 c = mat2(2);
    mat2 d = mat2(mat3(0.5));
    vec3 result = vec3(a[1].x, b[0].y * 0.125 + c[1].y * 0.0625, d[1].y + d[0].y);""",
        head,
    )
    a = np.array([0.25, 0.5, 0.75, 1.0]).reshape(2, 2)  # rows here are GLSL's columns
    b, c, d = np.array([1, 2, 3, 4]).reshape(2, 2), 2.0 * np.eye(2), 0.5 * np.eye(2)
    np.testing.assert_allclose(got, [a[1][0], b[0][1] * 0.125 + c[1][1] * 0.0625,
                                     d[1][1] + d[0][1]], atol=1e-6)  # fmt: skip


def test_outer_product_of_vectors_of_different_sizes(gpu, tmp_path):
    got = rendered(tmp_path, "    mat2x3 m = outerProduct(vec3(0.1, 0.2, 0.3), vec2(0.5, 2.0));\n"
                   "    mat3x2 n = outerProduct(vec2(0.25, 0.5), vec3(1.0, 0.5, 0.25));\n"
                   "    vec3 result = vec3(m[1].z, m[0].y, n[2].y);")  # fmt: skip
    m = np.outer([0.1, 0.2, 0.3], [0.5, 2.0])  # rows: c, columns: r; GLSL's m[j] is column j
    n = np.outer([0.25, 0.5], [1.0, 0.5, 0.25])
    np.testing.assert_allclose(got, [m[2, 1], m[1, 0], n[1, 2]], atol=1e-6)


def test_assignment_through_a_swizzle_of_a_matrix_column(gpu, tmp_path):
    got = rendered(tmp_path, "    mat3 m = mat3(0.0);\n    int i = 1;\n"
                   "    m[i].xy = vec2(0.25, 0.5);\n    m[2].zx = vec2(0.75, 0.125);\n"
                   "    m[i].yx += vec2(0.125, 0.0625);\n"
                   "    vec3 result = vec3(m[1].x, m[1].y, m[2].z + m[2].x);")  # fmt: skip
    m = np.zeros((3, 3))  # m[column][row], as GLSL indexes
    m[1][[0, 1]] = [0.25, 0.5]
    m[2][[2, 0]] = [0.75, 0.125]
    m[1][[1, 0]] += [0.125, 0.0625]
    np.testing.assert_allclose(got, [m[1][0], m[1][1], m[2][2] + m[2][0]], atol=1e-6)


def test_struct_comparison_and_a_constructor_with_an_array(gpu, tmp_path):
    head = "struct P { vec2 a; float b; };\nstruct A { float v[2]; P p; };"
    got = rendered(
        tmp_path,
        """    P s = P(vec2(1.0, 2.0), 0.5);
    P t = P(vec2(1.0, 2.0), 0.5);
    P u = P(vec2(1.0, 3.0), 0.5);
    A x = A(float[2](0.25, 0.5), s);
    A y = A(float[2](0.25, 0.5), u);
    float same = (s == t && !(s != t)) ? 1.0 : 0.0;
    float differ = (s != u && x != y) ? 1.0 : 0.0;
    vec3 result = vec3(same, differ, x.v[0] + x.v[1] + x.p.b);""",
        head,
    )
    s, t, u = ((1.0, 2.0), 0.5), ((1.0, 2.0), 0.5), ((1.0, 3.0), 0.5)
    x, y = ((0.25, 0.5), s), ((0.25, 0.5), u)
    want = [float(s == t), float(s != u and x != y), 0.25 + 0.5 + s[1]]
    np.testing.assert_allclose(got, want, atol=1e-6)


def test_index_of_a_bracketed_conditional(gpu, tmp_path):
    got = rendered(
        tmp_path,
        """    vec4 a = vec4(0.1, 0.2, 0.3, 0.4);
    vec4 b = vec4(0.5, 0.6, 0.7, 0.8);
    float k = 1.0;
    vec3 result = vec3((k > 2.0 ? a : b)[3], (k > 0.5 ? a : b)[1],
                       (k > 2.0 ? a : k > 0.5 ? b : a)[2]);""",
    )
    a, b, k = np.array([0.1, 0.2, 0.3, 0.4]), np.array([0.5, 0.6, 0.7, 0.8]), 1.0
    want = [
        (a if k > 2 else b)[3],
        (a if k > 0.5 else b)[1],
        (a if k > 2 else b if k > 0.5 else a)[2],
    ]
    np.testing.assert_allclose(got, want, atol=1e-6)


def test_precision_words_and_450_keywords_are_names_in_120(gpu, tmp_path, capsys):
    """``lowp``, ``precision`` (and ``sample``) are plain identifiers in GLSL 1.20, as glslang
    takes them, also as globals with initializers; as qualifiers they are refused."""
    head = "float lowp;\nfloat precision = 0.5;\nfloat sample = 0.125;"
    got = rendered(
        tmp_path, "    lowp = 0.25;\n    vec3 result = vec3(lowp, precision, sample);", head
    )
    np.testing.assert_allclose(got, [0.25, 0.5, 0.125], atol=1e-6)
    (tmp_path / "Q.frag").write_text(
        "#version 120\nlowp float f;\nvoid main() { gl_FragColor = vec4(f); }\n"
    )
    code, _, err = run_cli(
        capsys, "translate", str(tmp_path / "Q.frag"), "--no-validate", "--no-wgsl"
    )
    assert code == 2 and f"{tmp_path / 'Q.frag'}:2:1: 'lowp' is not part of GLSL 1.20" in err


def test_a_byte_order_mark(gpu, glslang, tmp_path, monkeypatch, capsys):
    """The translator reads a UTF-8 byte-order mark; with glslang, its verdict on the file."""
    path = tmp_path / "Bom.frag"
    body = b"#version 120\nvoid main() { gl_FragColor = vec4(0.5); }\n"
    path.write_bytes(b"\xef\xbb\xbf/* saved on Windows */\n" + body)
    monkeypatch.setenv("A4WGPU_GLSLANG", "0")
    code, out, err = run_cli(capsys, "translate", str(path), "--no-wgsl")
    assert code == 0, err
    assert "\ufeff" not in out
    monkeypatch.setenv("A4WGPU_GLSLANG", "1")
    reference = subprocess.run([glslang, str(path)], capture_output=True, check=False).returncode
    code, _, err = run_cli(capsys, "translate", str(path), "--no-wgsl")
    assert (code == 0) == (reference == 0), err
    if code:  # glslang before 13 refuses the mark
        assert f"{path}:1:" in err and "byte-order mark" in err, err


def test_a_link_error_of_the_pair_is_placed_in_the_fragment_file(glslang, tmp_path, capsys):
    """glslang (which links the pair) gives the mismatch no line; the translator's own check
    places it at the fragment's declaration and names the vertex one."""
    (tmp_path / "L.vert").write_text(
        "#version 120\nvarying vec3 v;\nvoid main() { v = vec3(1.0); gl_Position = vec4(1.0); }\n"
    )
    (tmp_path / "L.frag").write_text(
        "#version 120\nvarying vec2 v;\nvoid main() { gl_FragColor = vec4(v, 0.0, 1.0); }\n"
    )
    code, _, err = run_cli(capsys, "translate", str(tmp_path / "L.frag"), "--no-wgsl")
    assert code == 2
    assert f"{tmp_path / 'L.frag'}:2:14: varying v is vec2 here but vec3 in the vertex shader " \
        f"({tmp_path / 'L.vert'}:2:14)" in err  # fmt: skip


def test_a_known_naga_gap_is_named_with_the_rewrite_that_works(gpu, tmp_path, capsys):
    """An array copied whole into a struct's array member: glslang takes it, naga cannot (its
    member arrays are of another type); the message says so and how to write it, and that
    rewrite renders."""
    copy = "    S s;\n    float v[2];\n    v[0] = 0.25;\n    v[1] = 0.5;\n"
    head = "#version 120\nstruct S { float v[2]; };\nvoid main() {\n"
    (tmp_path / "A.frag").write_text(
        head + copy + "    s.v = v;\n    gl_FragColor = vec4(1.0);\n}\n"
    )
    (tmp_path / "A.vert").write_text(VERT)
    code, _, err = run_cli(capsys, "translate", str(tmp_path / "A.frag"), "--no-wgsl")
    assert code == 2
    assert "where a whole array is copied to or from an array member of a struct, which naga " \
        "cannot take, copy it element by element" in err  # fmt: skip
    body = copy + "    for (int i = 0; i < 2; i++) s.v[i] = v[i];\n    vec3 result = vec3(s.v[1]);"
    np.testing.assert_allclose(rendered(tmp_path, body, "struct S { float v[2]; };"), [0.5] * 3)
