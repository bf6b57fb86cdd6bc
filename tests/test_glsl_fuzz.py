"""No input makes ``a4wgpu translate`` fail with an internal error: every file gets a
translation or one error paragraph at a line of the file (exit 2).

Seeded (the same cases every run), a few hundred in all, no GPU (``--no-validate``), with
glslangValidator off (the translator's own lexer, preprocessor and analysis are what each case
reaches) and, for a seventh of them, on: token soup of GLSL's vocabulary, truncations of the
reference shaders at every kind of place, and files of only comments, blank lines and
directives.  A file without
code also goes through ``render`` and ``grade`` (with the GPU), which must say the same.
"""

from __future__ import annotations

import random
import re
from pathlib import Path

import pytest
from cli_helpers import run_cli

ROOT = Path(__file__).resolve().parents[1]
REFERENCE = sorted((ROOT / "glsl_ref").glob("*.frag")) + sorted((ROOT / "glsl_ref").glob("*.vert"))
VOCABULARY = (  # noqa: SIM905 (one string reads better than 100 items)
    "#version 120|#version 110|#version 120 core|#if|#ifdef|#ifndef|#elif|#else|#endif|#define|"
    "#line|#include|#pragma|#extension|#error|#undef|#|defined|__LINE__|__FILE__|void|main|float|"
    "int|bool|vec2|vec3|vec4|mat2|mat3|mat4|struct|uniform|attribute|varying|const|in|out|inout|"
    "if|else|for|while|do|return|break|continue|discard|true|false|gl_FragColor|gl_Position|"
    "texture2D|getDiffuseColor|mWorld|lightPosition|numLights|precision|highp|( | ) | { | } | [ |"
    " ] | ; | , | . | = | + | - | * | / | % | < | > | <= | == | != | && | || | ! | ? | : |0|1|"
    '2147483648|-2147483648|0x7fffffff|1.5|1e3|.5|// c|/* c */|/*|\\\n| \n|\n|\t|\ufeff|"s"|\''
).split("|")
SEED = 23


def _soup(rng: random.Random) -> str:
    return "".join(
        rng.choice(VOCABULARY) + rng.choice(("", " ", "\n")) for _ in range(rng.randint(1, 60))
    )


def _truncated(rng: random.Random) -> str:
    text = rng.choice(REFERENCE).read_text()
    return text[: rng.randint(0, len(text))]


def _comments_and_directives(rng: random.Random) -> str:
    parts = ["", "\n", "// only a comment", "/* a\n block */", "#if 0\nvoid main() {}\n#endif",
             "#version 110", "#version 120", "#define X 1", "#ifdef X\n#endif", "#pragma x",
             "\ufeff", "   \t", "// vec4 getFiberColorColor(fUV)"]  # fmt: skip
    return "\n".join(rng.choice(parts) for _ in range(rng.randint(1, 6)))


def cases() -> list[tuple[str, str]]:
    """(file name, text): the reference shaders whole, then the generated cases."""
    rng = random.Random(SEED)
    out = [(p.name, p.read_text()) for p in REFERENCE]
    stage = lambda: rng.choice(("vert", "frag"))  # noqa: E731
    out += [(f"soup{k}.{stage()}", _soup(rng)) for k in range(90)]
    out += [(f"cut{k}.{stage()}", _truncated(rng)) for k in range(70)]
    out += [(f"only{k}.{stage()}", _comments_and_directives(rng)) for k in range(50)]
    return out


@pytest.mark.parametrize("with_glslang", [False, True], ids=["translator", "glslang"])
def test_no_input_gives_an_internal_error(tmp_path, monkeypatch, capsys, glslang, with_glslang):
    """The translator's own checks on every case; glslang's verdict first on every 7th (a
    process each)."""
    monkeypatch.setenv("A4WGPU_GLSLANG", "1" if with_glslang else "0")
    outcomes = {0: 0, 2: 0}
    for name, text in cases()[:: 7 if with_glslang else 1]:
        path = tmp_path / name
        path.write_text(text, encoding="utf-8")
        code, _, err = run_cli(capsys, "translate", str(path), "--no-validate", "--no-wgsl")
        assert code in (0, 2), f"{name}: exit {code}: {err}\n--- input ---\n{text!r}"
        if code == 2:  # one paragraph, at a line of this file
            assert re.search(rf"{re.escape(str(path))}:\d+", err), f"{name}: {err}"
            assert err.count("a4wgpu: error:") == 1
        outcomes[code] += 1
        path.unlink()
    assert outcomes[0] >= (1 if with_glslang else 3), outcomes  # both kinds were reached
    assert outcomes[2] >= (25 if with_glslang else 180), outcomes


@pytest.mark.parametrize(
    "text",
    [
        "",
        "\n",
        "\n\n\n",
        "// one comment\n",
        "#version 110\n",
        "/* a */\n#if 0\nvoid main() {}\n#endif\n",
    ],
)
def test_a_file_without_code_is_told_it_has_no_main(tmp_path, monkeypatch, capsys, text):
    """glslang's own empty.frag, empty2.frag and empty3.frag, and kin: not "internal error"."""
    monkeypatch.setenv("A4WGPU_GLSLANG", "0")
    path = tmp_path / "Empty.frag"
    path.write_text(text)
    code, _, err = run_cli(capsys, "translate", str(path), "--no-validate", "--no-wgsl")
    assert code == 2
    assert f"{path}:1:1: the fragment shader has no main()" in err


def test_render_and_grade_of_a_comment_only_shader(gpu, tmp_path, capsys):
    """The same file through render (a shader folder) and grade: an error at its line, "does
    not compile" — never an internal error or "crashed"."""
    shaders = tmp_path / "class" / "alice"
    shaders.mkdir(parents=True)
    (shaders / "Phong.vert").write_text((ROOT / "glsl_ref" / "Phong.vert").read_text())
    (shaders / "Phong.frag").write_text("// nothing here yet\n")
    scene = str(ROOT / "scenes" / "TestScenePhong.xml")
    out = tmp_path / "phong.png"
    code, _, err = run_cli(capsys, "render", scene, "--backend", "glsl", "--shader-dir",
                           str(shaders), "--size", "16x12", "-o", str(out))  # fmt: skip
    assert code == 2 and not out.exists()
    assert f"{shaders / 'Phong.frag'}:1:1: the fragment shader has no main()" in err
    report = str(tmp_path / "rep")
    code, _, err = run_cli(capsys, "grade", str(tmp_path / "class"), "-o", report, "--scenes",
                           scene, "--size", "16x12", "--workers", "1", "-q")  # fmt: skip
    assert code == 0, err
    rows = (tmp_path / "rep" / "results.csv").read_text().splitlines()
    phong = [row for row in rows if row.startswith("alice,Phong,")]
    assert phong and all(",does not compile," in row for row in phong), phong
    assert "the fragment shader has no main()" in phong[0]
