"""Checkers that fail: ``compare`` with a backend that draws nothing, or draws only
part of what the other does; a ``glsl:DIR`` whose files replace nothing; a missing
``--shader-dir`` or ``--asset-path``; one case-insensitive naming rule for user shaders in the
loader and in ``grade``; ``stress`` over a case's bound.  Exit codes and exact messages."""

from __future__ import annotations

import dataclasses
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from a4wgpu import api
from a4wgpu.errors import A4Error
from a4wgpu.scene.parser import load_scene
from a4wgpu.scene.shader_files import pick
from tests.cli_helpers import run_cli

ROOT = Path(__file__).resolve().parents[1]
SCENES = ROOT / "scenes"
COOK = SCENES / "TestSceneCookTorrance.xml"


def drawing_only(monkeypatch, broken: str, keep) -> None:
    """Make backend ``broken`` draw only the drawables ``keep(obj)`` accepts."""
    real = api.render

    def render(scene, size, *, backend="wgsl", **kwargs):
        if backend == broken:
            objects = tuple(o for o in scene.objects if o.mesh is None or keep(o))
            scene = dataclasses.replace(scene, objects=objects)
        return real(scene, size, backend=backend, **kwargs)

    monkeypatch.setattr(api, "render", render)


def test_compare_fails_when_a_backend_draws_nothing(gpu, capsys, monkeypatch):
    drawing_only(monkeypatch, "glsl", lambda obj: False)
    code, out, err = run_cli(capsys, "compare", "TestScenePhong", "--backends", "wgsl,glsl",
                             "--size", "64x48")  # fmt: skip
    assert code == 1
    row = next(ln for ln in out.splitlines() if ln.startswith("TestScenePhong"))
    assert row.endswith("FAIL: compared no pixels (83 covered by one only)")
    assert err.strip().endswith("a4wgpu: compare failed: TestScenePhong (wgsl vs glsl): "
                                "compared no pixels (83 covered by one only)")  # fmt: skip


def test_compare_fails_when_too_few_pixels_are_compared(gpu, capsys, monkeypatch):
    """The glsl backend drops the Phong sphere: 2 % of the covered pixels remain compared —
    every one of them agrees, which used to print "ok"."""
    drawing_only(monkeypatch, "glsl", lambda obj: obj.name != "Earth")
    code, out, _ = run_cli(capsys, "compare", "TestScenePhong", "--backends", "wgsl,glsl",
                             "--size", "64x48")  # fmt: skip
    assert code == 1
    row = next(ln for ln in out.splitlines() if ln.startswith("TestScenePhong"))
    assert "   0/255 " in row  # what was compared agrees
    assert ("FAIL: compared 7 of the 83 pixels either covers (8.4%, under the 98% required) "
            "(76 px covered by one only)"
            in row)  # fmt: skip


def test_a_replaced_renderer_does_not_outlive_its_test(gpu, capsys, monkeypatch, tmp_path):
    """The command modules imported for the first time while ``api.render`` is replaced (as
    ``drawing_only`` does) must not keep the replacement: ``render --backend glsl`` afterwards
    draws the scene.  Used to leave later tests' renders empty, depending on test order."""
    import a4wgpu.commands

    for name in [m for m in sys.modules if m.startswith("a4wgpu.commands.")]:
        monkeypatch.delitem(sys.modules, name)  # imported afresh below, restored afterwards
        monkeypatch.delattr(a4wgpu.commands, name.rpartition(".")[2], raising=False)
    with monkeypatch.context() as patch:
        drawing_only(patch, "glsl", lambda obj: False)
        code, _, _ = run_cli(capsys, "compare", "TestScenePhong", "--backends", "wgsl,glsl",
                             "--size", "16x12")  # fmt: skip
        assert code == 1
    out = tmp_path / "phong.png"
    code, _, err = run_cli(capsys, "render", "TestScenePhong", "--backend", "glsl",
                           "--size", "16x12", "-o", str(out))  # fmt: skip
    assert code == 0, err
    drawn = np.asarray(Image.open(out))
    scene = api.load_scene("TestScenePhong")
    np.testing.assert_array_equal(drawn, api.render(scene, (16, 12), backend="glsl"))
    empty = dataclasses.replace(scene, objects=())  # what the replacement drew: no sphere
    assert not np.array_equal(drawn, api.render(empty, (16, 12), backend="glsl"))


def test_a_shader_folder_that_replaces_nothing_is_an_error(capsys, tmp_path):
    for ext in ("vert", "frag"):  # misspelt: CookTorance
        shutil.copy(ROOT / "glsl_ref" / f"CookTorrance.{ext}", tmp_path / f"CookTorance.{ext}")
    code, out, err = run_cli(capsys, "compare", str(COOK), "--backends", f"glsl:{tmp_path},wgsl",
                             "--size", "16x12")  # fmt: skip
    assert code == 2 and out == ""
    assert err == (
        f"a4wgpu: error: {tmp_path}: glsl:{tmp_path}: the folder replaces no shader of the "
        "scenes compared; expected Ambient.vert + Ambient.frag, CookTorrance.vert + "
        "CookTorrance.frag, Phong.vert + Phong.frag (the scenes' material types; names compare "
        "case-insensitively), found CookTorance.frag, CookTorance.vert; rename the files after "
        "the material type they implement\n"
    )


def test_names_compare_case_insensitively_in_the_loader(gpu, capsys, tmp_path):
    shutil.copy(ROOT / "glsl_ref" / "CookTorrance.vert", tmp_path / "cooktorrance.vert")
    shutil.copy(ROOT / "glsl_ref" / "CookTorrance.frag", tmp_path / "COOKTORRANCE.FRAG")
    scene = load_scene(COOK, shader_dir=tmp_path)
    assert scene.materials["CookTorranceMaterial"].shader_file == tmp_path / "cooktorrance.vert"
    code, out, _ = run_cli(capsys, "compare", str(COOK), "--backends", f"glsl:{tmp_path},wgsl",
                           "--size", "40x30")  # fmt: skip
    assert code == 0
    assert "    0/255" in next(ln for ln in out.splitlines() if ln.startswith("TestScene"))


def test_one_half_of_a_pair_names_the_other(tmp_path):
    shutil.copy(ROOT / "glsl_ref" / "CookTorrance.vert", tmp_path / "cooktorrance.vert")
    with pytest.raises(A4Error) as info:
        load_scene(COOK, shader_dir=tmp_path)
    assert info.value.detail == (
        f"user shader 'CookTorrance': found {tmp_path / 'cooktorrance.vert'} but no "
        f"CookTorrance.frag in {tmp_path}; a GLSL shader needs both"
    )


def test_the_rule_prefers_the_exact_spelling_then_sorted_order():
    assert pick(["cooktorrance.frag", "CookTorrance.frag"], "CookTorrance.frag") == (
        "CookTorrance.frag"
    )
    assert pick(["COOKTORRANCE.frag", "cookTorrance.frag"], "CookTorrance.frag") == (
        "COOKTORRANCE.frag"
    )
    assert pick(["CookTorrance.vert"], "CookTorrance.frag") is None


def test_grade_finds_the_same_files(tmp_path):
    from a4wgpu.grading.submissions import read_submission

    (tmp_path / "src").mkdir()
    for name in ("cooktorrance.vert", "COOKTORRANCE.FRAG"):
        shutil.copy(ROOT / "glsl_ref" / f"CookTorrance{Path(name).suffix.lower()}",
                    tmp_path / "src" / name)  # fmt: skip
    pair = next(p for p in read_submission(tmp_path).pairs if p.shader == "CookTorrance")
    assert not pair.missing and not pair.error
    assert pair.vert_name.endswith("src/cooktorrance.vert")
    assert pair.frag_name.endswith("src/COOKTORRANCE.FRAG")


@pytest.mark.parametrize(
    "argv",
    [
        ["render", "TestScenePhong", "-o", "{tmp}/out.png"],
        ["compare", "TestScenePhong"],
        ["export", "TestScenePhong", "-o", "{tmp}/page"],
        ["plan", "TestScenePhong"],
        ["stress", "zero_scale"],
        ["report", "TestScenePhong", "-o", "{tmp}/report"],
        ["view", "TestScenePhong"],
    ],
    ids=lambda argv: argv[0],
)
@pytest.mark.parametrize("option", ["--shader-dir", "--asset-path"])
def test_a_missing_folder_is_an_error_in_every_command(capsys, tmp_path, argv, option):
    missing = tmp_path / "nope"
    with pytest.raises(SystemExit) as exc:
        run_cli(capsys, *[a.format(tmp=tmp_path) for a in argv], option, str(missing))
    assert exc.value.code == 2
    what = ("the user shaders (NAME.wgsl or NAME.vert + NAME.frag, NAME a material type; "
            "names compare case-insensitively)" if option == "--shader-dir"
            else "the scene's texture, mesh or cube-map files")  # fmt: skip
    assert (f"error: argument {option}: {missing} does not exist; give the folder that holds "
            f"{what}") in capsys.readouterr().err  # fmt: skip


def test_load_scene_refuses_a_missing_folder(tmp_path):
    with pytest.raises(A4Error) as info:
        load_scene(COOK, shader_dir=tmp_path / "nope")
    assert info.value.detail == (
        f"--shader-dir {tmp_path / 'nope'} is not a folder; give an existing folder (or leave "
        "the option out)"
    )


# --- stress ---------------------------------------------------------------------------------


def test_stress_fails_on_a_case_over_its_bound(gpu, capsys, monkeypatch):
    """numpy's MIN_N_DOT_V floor raised to 0.5 (a guard changed in one backend only):
    Cook-Torrance at grazing view differs, and stress says so — it used to report every case
    "as expected" whatever the difference."""
    from a4wgpu.backends.numpy import shading

    monkeypatch.setattr(shading, "MIN_N_DOT_V", 0.5)
    code, out, err = run_cli(capsys, "stress", "roughness_1", "--backends", "wgsl,numpy",
                             "--size", "64x48")  # fmt: skip
    assert code == 1
    row = next(ln for ln in out.splitlines() if ln.startswith("roughness_1 ") and "wgsl" in ln)
    rel = float(row.split()[-3])
    assert rel > 1e-4 and row.split()[-2:] == ["1e-04", "OVER"]
    assert out.strip().endswith("1 cases, 64x48, backends wgsl,numpy: 1 "
                                "problem(s) (NaN/Inf, a bound exceeded or an unexpected "
                                "outcome)")  # fmt: skip
    assert err == (
        "a4wgpu: stress: NaN/Inf, a difference over its bound or an unexpected "
        "outcome; see above (the bounds and their reasons: docs/stability.md)\n"
    )


def test_stress_checks_both_sizes_by_default(gpu, capsys):
    code, out, _ = run_cli(capsys, "stress", "disp_negative", "--backends", "wgsl,numpy")
    assert code == 0
    rows = [ln.split() for ln in out.splitlines() if ln.startswith("disp_negative")]
    assert [(r[1], r[2]) for r in rows] == [("64x48", "wgsl"), ("64x48", "numpy"),
                                           ("161x121", "wgsl"), ("161x121", "numpy")]  # fmt: skip
    # against the 8-bit filter emulation: was 1.5e-1 against the exact filter at 161x121
    assert all(float(r[-3]) < 1e-5 for r in rows if r[2] == "wgsl")
    assert np.isfinite([float(r[5]) for r in rows]).all()
