"""glslang's own GLSL 1.10/1.20 test files (tests/glslang_suite/) against a4wgpu, differentially.

glslangValidator's verdict on each (``-d -l``) is recorded in ``expected.tsv`` (by
``scripts/glslang_suite.py --record``), so each file's expectation is known without asking; the
first test checks the record against the installed glslangValidator (the suite requires it).
Then every file, translated alone as ``a4wgpu translate FILE`` does: where glslang rejects,
a4wgpu rejects (exit 2) at glslang's first error line; where it accepts, a4wgpu translates and
naga compiles, or refuses with the reason the table names; never an internal error.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
_spec = importlib.util.spec_from_file_location("glslang_suite", ROOT / "scripts/glslang_suite.py")
suite = importlib.util.module_from_spec(_spec)
sys.modules["glslang_suite"] = suite  # its dataclasses look their module up
_spec.loader.exec_module(suite)  # type: ignore[union-attr]

TABLE = suite.read_table()
FILES = suite.suite_files()


def test_the_suite_is_glslangs_glsl_files_with_licence_and_origin():
    assert len(FILES) == len(TABLE) == 60
    assert {p.name for p in FILES} == set(TABLE)
    readme = (suite.SUITE / "README.md").read_text()
    assert "90afccfbd49dff0349d86a41762e9de24e1df811" in readme
    assert "BSD" in (suite.SUITE / "LICENSE.txt").read_text()


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
def test_recorded_verdict_is_glslangs(glslang, path):
    code, line, _ = suite.ask_glslang(path, glslang)
    want = TABLE[path.name]
    assert (code, line) == (want.exit, want.line)


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
def test_a4wgpu_agrees_with_glslang(gpu, glslang, path):
    want, got = TABLE[path.name], suite.translate_alone(path)
    assert got.code in (0, 2), got.message  # never an internal error
    if want.accepted:
        if want.refusal:  # refused by design, with the fix
            assert got.code == 2 and want.refusal in got.message, got.message
        else:
            assert got.code == 0, got.message
        return
    assert got.code == 2, "glslang rejects this file; a4wgpu must not accept it"
    if want.line is not None:
        assert got.line == want.line, got.message
    assert got.message.count("a4wgpu: error:") == 1


def test_outcome_table(gpu):
    """The README's table: what scripts/glslang_suite.py prints."""
    rows = {row: 0 for row in suite.ROWS}
    for path in FILES:
        rows[suite.classify(TABLE[path.name], suite.translate_alone(path))] += 1
    assert rows["internal error"] == 0 and rows["glslang rejects, a4wgpu accepts"] == 0
    assert rows["both reject, at another line"] == 0
    assert rows["glslang accepts, a4wgpu fails"] == 0
    assert rows["glslang accepts, a4wgpu translates and naga compiles"] == 17


def test_translator_alone_never_fails_internally(gpu, monkeypatch):
    """Without glslangValidator (the translator's lexer, preprocessor and naga alone) every
    file still gets a translation or one located error."""
    monkeypatch.setenv("A4WGPU_GLSLANG", "0")
    for path in FILES:
        got = suite.translate_alone(path)
        assert got.code in (0, 2), f"{path.name}: {got.message}"
        if got.code == 2:
            assert got.message.count("a4wgpu: error:") == 1, got.message


@pytest.mark.parametrize(
    ("name", "line", "message"),
    [
        ("cppDeepNest.frag", 66, "#if nested 66 deep: glslang allows 65"),
        ("cppIntMinOverNegativeOne.frag", 1, "the fragment shader has no main()"),  # no #error
        ("cppBad.vert", 3, "cannot evaluate #if near '#'"),  # before the '"' of line 6
        ("badChars.frag", 1, "#if: byte 0xFE is not text: the file is not UTF-8"),
        ("120.frag", 9, "'in' at global scope is GLSL 1.30+, not 1.20"),  # `float lowp;` is legal
        ("cppNest.vert", 144, "#elif after #else"),
        ("preprocessor.defined.vert", 2, "#define defined: this name is reserved"),
        ("errors.frag", 1, "main() takes no parameters; declare it 'void main()'"),
    ],
)
def test_translator_alone_reports_glslangs_first_error(monkeypatch, name, line, message):
    """Without glslang, as glslang: #if in 32-bit ints nested at most 65 deep, in file order."""
    monkeypatch.setenv("A4WGPU_GLSLANG", "0")
    want, got = TABLE[name], suite.translate_alone(suite.SUITE / name)
    assert got.code == 2 and message in got.message, got.message
    assert got.line == line == (want.line or 1)
