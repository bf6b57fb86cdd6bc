"""The GLSL 1.20 corpus (tests/glsl_corpus/), differentially against glslangValidator.

For every program: glslangValidator, given the course framework's prelude for the corpus
material, agrees with the program's label; the translator *alone* (glslang turned off, so the
verdict is the translator's and naga's) agrees with glslang on valid vs invalid; every valid
program renders finite values on a tiny sphere; and for an invalid one, the package's error
(glslang on, as a user gets it) is at glslang's line, in the student's file.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from a4wgpu.errors import ShaderError
from a4wgpu.scene.parser import load_scene
from a4wgpu.shaders.glsl import Source
from a4wgpu.shaders.glsl.glslang import check_with_glslang

CORPUS = Path(__file__).parent / "glsl_corpus"
PROGRAMS = sorted({p.stem for p in (*CORPUS.glob("*.vert"), *CORPUS.glob("*.frag"))})
TEXTURES = ("diffuse", "normal")  # the corpus material; its specular input is a colour
SIZE = (16, 12)
SCENE = """<?xml version="1.0" encoding="UTF-8"?>
<scene>
  <cubemap><name>Sky</name><data><generator type="CubeGenSky"/></data></cubemap>
  <material><name>M</name><data><type>{name}</type>
    <diffuse><texture>Checker Board</texture></diffuse>
    <normal><texture>NormalMapped</texture></normal>
    <specular><color>200 180 160 255</color></specular>
  </data></material>
  <object><name>Ball</name><data><mesh>Sphere</mesh><material>M</material></data></object>
  <object><name>Lamp</name><data type="SceneLight"><translation>2 3 4</translation>
    <intensity>20 20 20</intensity></data></object>
  <object><name>Cam</name><data type="SceneCamera"><translation>0 0 3</translation>
    <perspective>0.02 0.02</perspective><zPlanes>0.02 100</zPlanes></data></object>
</scene>
"""

# glslangValidator is the reference this corpus is checked against: required, never skipped
pytestmark = pytest.mark.usefixtures("glslang")


def stages(name: str) -> dict[str, Path]:
    """The program's two files; a stage it lacks is the corpus's base stage."""
    out = {}
    for stage, suffix in (("vertex", ".vert"), ("fragment", ".frag")):
        own = CORPUS / f"{name}{suffix}"
        out[stage] = own if own.is_file() else CORPUS / f"base{suffix}"
    return out


def label(name: str) -> bool:
    """True where the program is meant to be valid (its files' first lines say)."""
    return all(p.read_text().splitlines()[0] == "// expect: valid" for p in stages(name).values())


def glslang_verdict(name: str) -> tuple[bool, ShaderError | None]:
    for stage, path in stages(name).items():
        try:
            check_with_glslang(Source(str(path), path.read_text(), path), stage, TEXTURES)
        except ShaderError as exc:
            return False, exc
    return True, None


def render_program(name: str, folder: Path) -> np.ndarray:
    """The program as a user shader of the corpus scene, through the glsl backend."""
    for path in stages(name).values():
        shutil.copy(path, folder / f"Prog{path.suffix}")
    (folder / "scene.xml").write_text(SCENE.format(name="Prog"))
    from a4wgpu.api import render

    return render(load_scene(folder / "scene.xml"), SIZE, backend="glsl",
                  target_format="rgba32float")  # fmt: skip


def test_corpus_size_and_both_kinds():
    valid = [n for n in PROGRAMS if label(n)]
    assert len(PROGRAMS) >= 50, len(PROGRAMS)
    assert len(valid) >= 24 and len(PROGRAMS) - len(valid) >= 25


@pytest.mark.parametrize("name", PROGRAMS)
def test_translator_agrees_with_glslang(gpu, name, tmp_path, monkeypatch):
    ok, reference_error = glslang_verdict(name)
    assert ok == label(name), f"glslangValidator says {reference_error}, unlike the label"
    monkeypatch.setenv("A4WGPU_GLSLANG", "0")  # the translator and naga alone
    if ok:
        image = render_program(name, tmp_path)
        assert np.isfinite(image).all()
        assert (image[..., 3] > 0).sum() > 10  # the sphere was drawn
        return
    with pytest.raises(ShaderError):
        render_program(name, tmp_path)
    # as a user gets it: glslang's verdict, at glslang's line and column, in the student's file
    monkeypatch.setenv("A4WGPU_GLSLANG", "1")
    with pytest.raises(ShaderError) as info:
        render_program(name, tmp_path)
    assert reference_error is not None
    got, want = info.value, reference_error
    assert Path(got.file).name == "Prog" + Path(want.file).suffix
    assert (got.line, got.column) == (want.line, want.column)
    assert str(got).split(": ", 1)[1] == str(want).split(": ", 1)[1]
