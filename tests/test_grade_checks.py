"""Grading's parts, in process on the session's device: the loop watchdog, both normal-map
conventions, the catalogue of named mistakes on the grading scenes, the mutants, and the
command line's refusals (which come before any render)."""

from __future__ import annotations

import importlib.util
import warnings
from pathlib import Path

import numpy as np
import pytest
from grading_class import WHILE_LOOP, slip, tangent_space

from a4wgpu.cli import main
from a4wgpu.errors import A4Warning
from a4wgpu.grading import tasks
from a4wgpu.grading.mistakes import apply_edit, mistakes
from a4wgpu.grading.mutants import mutants, resolve_flags
from a4wgpu.shaders.glsl.lexer import Source
from a4wgpu.shaders.glsl.translate import translate_program
from a4wgpu.shaders.glsl.watchdog import LOOP_LIMIT, STOPPED_RGBA8, stopped_pixels

ROOT = Path(__file__).resolve().parents[1]
REF = ROOT / "glsl_ref"
SIZE = (32, 24)


def _ref(shader: str, ext: str) -> str:
    return (REF / f"{shader}.{ext}").read_text()


def _task(shader: str, vert: str, frag: str, scene: str, space: str = "object") -> dict:
    from a4wgpu.grading.submissions import ShaderPair

    pair = ShaderPair(shader, f"s/{shader}.vert", f"s/{shader}.frag", vert, frag)
    ref = scene if Path(scene).is_absolute() else f"{tasks.BUNDLED}{scene}"
    return tasks.make_task("s", pair, Path(scene).stem, ref, SIZE, 4 / 255, space)


# --- the loop watchdog ---------------------------------------------------------------------------


def _pair(vert: str, frag: str):
    return translate_program(
        Source("s.vert", vert), Source("s.frag", frag), attributes=("vPosition", "vNormal", "vUV"),
        providers=[("diffuse", "constant"), ("specular", "constant")],
    )  # fmt: skip


def test_watchdog_bounds_every_kind_of_loop():
    frag = _ref("CookTorrance", "frag").replace("void main() {", "void main() {\n"
        "    float k = 0.0;\n    while (k >= 0.0) k += 1.0;\n    for (;;) { k -= 1.0; }\n"
        "    do { k += 2.0; } while (k > 0.0);", 1)  # fmt: skip
    _, fs = _pair(_ref("CookTorrance", "vert"), frag)
    assert "while (a4_wd_tick() && (k >= 0.0))" in fs.text
    assert "for (; a4_wd_tick();) { k -= 1.0; }" in fs.text
    assert "while (a4_wd_tick() && (k > 0.0));" in fs.text
    assert "for (int i = 0; a4_wd_tick() && ( i < numLights); i++)" in fs.text
    assert f"a4_wd_count > {LOOP_LIMIT}" in fs.text and LOOP_LIMIT < 65_535


def test_an_endless_loop_is_stopped_and_recorded(gpu, tmp_path):
    """The issue's loop at the top of a correct main: reported, never an ok picture."""
    from a4wgpu.api import render
    from a4wgpu.scene.parser import load_scene

    scene_file = ROOT / "scenes" / "TestSceneCookTorrance.xml"
    (tmp_path / "CookTorrance.vert").write_text(_ref("CookTorrance", "vert"))
    (tmp_path / "CookTorrance.frag").write_text(
        _ref("CookTorrance", "frag").replace("void main() {", "void main() {\n    " + WHILE_LOOP)
    )
    reference = render(load_scene(scene_file), SIZE, backend="glsl")
    assert stopped_pixels(reference) == 0  # honest loops (the light loop) are never stopped
    with pytest.warns(A4Warning, match=r"a loop did not end in \d+ pixels: the loop watchdog"):
        image = render(load_scene(scene_file, shader_dir=tmp_path), SIZE, backend="glsl")
    stopped = (image == np.array(STOPPED_RGBA8, np.uint8)).all(-1)
    assert stopped.sum() == stopped_pixels(image) > 10  # the CookTorrance sphere
    background = (reference == reference[0, 0]).all(-1)
    assert not (stopped & background).any()  # only where an object is drawn
    assert (image[~stopped] == reference[~stopped]).all()  # everything else untouched


def test_a_loop_in_the_vertex_stage_is_recorded_too(gpu, tmp_path):
    from a4wgpu.api import render
    from a4wgpu.scene.parser import load_scene

    vert = _ref("CookTorrance", "vert").replace(
        "void main() {", "void main() {\n    int n = 0;\n    for (int j = 0; j >= 0; j++) n++;", 1
    )
    (tmp_path / "CookTorrance.vert").write_text(vert)
    (tmp_path / "CookTorrance.frag").write_text(_ref("CookTorrance", "frag"))
    scene = load_scene(ROOT / "scenes" / "TestSceneCookTorrance.xml", shader_dir=tmp_path)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", A4Warning)
        assert stopped_pixels(render(scene, SIZE, backend="glsl")) > 10


def test_a_long_honest_loop_is_not_stopped(gpu, tmp_path):
    from a4wgpu.api import render
    from a4wgpu.scene.parser import load_scene

    body = f"float acc = 0.0;\n    for (int j = 0; j < {LOOP_LIMIT - 100}; j++) acc += 1e-9;"
    frag = _ref("CookTorrance", "frag").replace(
        "gl_FragColor = vec4(exposure * color, 1.0);",
        f"{body}\n    gl_FragColor = vec4(exposure * color + acc * 0.0, 1.0);",
    )
    (tmp_path / "CookTorrance.vert").write_text(_ref("CookTorrance", "vert"))
    (tmp_path / "CookTorrance.frag").write_text(frag)
    scene = load_scene(ROOT / "scenes" / "TestSceneCookTorrance.xml", shader_dir=tmp_path)
    image = render(scene, (8, 6), backend="glsl")
    reference = render(load_scene(ROOT / "scenes" / "TestSceneCookTorrance.xml"), (8, 6))
    assert stopped_pixels(image) == 0 and (image == reference).all()


# --- both normal-map conventions ------------------------------------------------------------------


@pytest.mark.parametrize(
    ("space", "object_verdict", "tangent_verdict"),
    [
        ("object", "ok", "tangent-space normals"),
        ("tangent", "object-space normals", "ok"),
        ("either", "ok", "ok"),
    ],
)
def test_normal_space(gpu, space, object_verdict, tangent_verdict):
    scene = "TestSceneNormalMapped.xml"
    obj = tasks.execute(_task("NormalMapped", _ref("NormalMapped", "vert"),
                              _ref("NormalMapped", "frag"), scene, space))  # fmt: skip
    tan = tasks.execute(_task("NormalMapped", tangent_space("vert"), tangent_space("frag"),
                              scene, space))  # fmt: skip
    assert (obj["verdict"], tan["verdict"]) == (object_verdict, tangent_verdict)
    for result, verdict in ((obj, object_verdict), (tan, tangent_verdict)):
        if verdict == "ok":  # within the tolerance of the reference of the convention asked
            assert result["max_abs"] <= 4, result
        else:  # far from it, and told which convention it does match
            assert result["max_abs"] > 30 and "-space convention" in result["detail"], result


# --- named mistakes -------------------------------------------------------------------------------


def test_every_catalogue_entry_edits_the_reference_once_and_translates():
    found = mistakes()
    assert len(found) >= 50 and len({m.key for m in found}) == len(found)
    for m in found:
        ref = (_ref(m.shader, "vert"), _ref(m.shader, "frag"))
        assert (m.vert, m.frag) != ref, m.key
        attrs = ("vPosition", "vNormal", "vUV")
        providers = [("diffuse", "texture"), ("specular", "texture"), ("normal", "texture")]
        if m.shader in ("Environment", "ReflectionMap"):
            providers = [("environment", "cube")]
        translate_program(Source("m.vert", m.vert), Source("m.frag", m.frag), attributes=attrs,
                          providers=[p for p in providers if p[0] in m.vert + m.frag or
                                     p[0] == "environment"], reference=False)  # fmt: skip
    with pytest.raises(ValueError, match="occurs 0 times, not once"):
        apply_edit("abc", "x", "y", "here")


@pytest.mark.parametrize(
    ("shader", "name", "scene"),
    [
        ("Environment", "exposure not applied", "GradeSkyLevel"),
        ("Environment", "sky sampled towards the camera (direction reversed)", "GradeSkyAbove"),
        # seen only because the grading scenes pass world coordinates (<renderOrigin>world)
        ("Environment", "sky sampled at the fragment position instead of along the view "
         "direction", "GradeSkyAbove"),
    ],
)  # fmt: skip
def test_a_slip_is_named(gpu, shader, name, scene):
    """A sample (Environment has the fewest entries to render); bob and sam in test_grade.py
    are two more, scripts/grade_synthetic_class.py runs every entry."""
    result = tasks.execute(_task(shader, *slip(shader, name), f"grading/{scene}.xml"))
    assert result["verdict"] == "differs" and name in result["mistakes"], result["mistakes"]
    assert result["mistakes"][0] == name  # no earlier entry draws the same picture


def test_translator_warnings_reach_the_result(gpu):
    frag = _ref("Phong", "frag").replace("uniform float shininess;", "uniform float shininess;\n"
                                         "uniform float glossiness;")  # fmt: skip
    frag = frag.replace(
        "vec3 color = blinn_phong(N, V, worldPos, kd, ks, shininess);",
        "vec3 color = blinn_phong(N, V, worldPos, kd, ks, shininess + glossiness);",
    )
    with pytest.warns(A4Warning, match="glossiness"):  # the render's, in this process
        result = tasks.execute(_task("Phong", _ref("Phong", "vert"), frag, "TestScenePhong.xml"))
    assert result["verdict"] == "ok"  # an unset uniform reads 0
    assert any(w.startswith("s/Phong.frag:") and "glossiness" in w for w in result["warnings"])


def test_the_grading_scenes_see_what_the_course_scenes_cannot(gpu):
    """mWorld for normals is invisible under uniform scaling (the course's scenes), visible in
    the grading set (non-uniform scale)."""
    wrong = slip("CookTorrance", "normals transformed by mWorld instead of mWorldIT")
    course = tasks.execute(_task("CookTorrance", *wrong, "TestSceneCookTorrance.xml"))
    task = _task("CookTorrance", *wrong, "grading/GradeLitThreeLights.xml")
    grading = tasks.execute({**task, "name_mistakes": False})
    assert course["verdict"] == "ok" and grading["verdict"] == "differs"


def _ct_mutant(line_start: str, before: str):
    """The mutant of the first ``before`` on the reference line that starts so."""
    ref = resolve_flags(_ref("CookTorrance", "frag")).splitlines()
    found = [m for m in mutants("CookTorrance") if m.stage == "frag" and m.before == before
             and ref[m.line - 1].strip().startswith(line_start)]  # fmt: skip
    assert found, line_start
    return min(found, key=lambda m: m.column)


@pytest.mark.parametrize(
    ("line_start", "before", "scene"),
    [
        ("return n_dot_h > 0.0 ?", "0.0", "GradeRubberBall"),  # D cut at N·H = 0.5
        ("const float MIN_LEN2", "1e-12", "GradeLitThreeLights"),  # L nearly opposite V
    ],
)
def test_the_grading_scenes_see_the_guards_acting_at_extremes(gpu, line_start, before, scene):
    m = _ct_mutant(line_start, before)
    task = _task("CookTorrance", m.vert, m.frag, f"grading/{scene}.xml")
    assert tasks.execute({**task, "name_mistakes": False})["verdict"] == "differs", m.label


# --- which terms differ ---------------------------------------------------------------------------


def _phong_with(*edits: tuple[str, str]) -> tuple[str, str]:
    frag = _ref("Phong", "frag")
    for search, replace in edits:
        assert frag.count(search) == 1, search
        frag = frag.replace(search, replace)
    return _ref("Phong", "vert"), frag


AMBIENT_FROM_KS = ("return sum + ambientLightIntensity * kd;",
                   "return sum + ambientLightIntensity * ks;")  # fmt: skip
HALF_DIFFUSE = ("vec3 diffuse = kd * max(", "vec3 diffuse = 0.5 * kd * max(")
SHARPER = ("specular_power(dot(N, H), shininess)", "specular_power(dot(N, H), 2.0 * shininess)")


@pytest.mark.parametrize(
    ("edits", "terms"),
    [
        ((AMBIENT_FROM_KS, HALF_DIFFUSE), ["ambient", "diffuse"]),  # two slips at once
        ((SHARPER,), ["specular"]),  # a slip the catalogue does not have
    ],
)
def test_which_terms_differ_when_no_slip_matches(gpu, edits, terms):
    task = _task("Phong", *_phong_with(*edits), "grading/GradeLitOneLight.xml")
    assert tasks.differing_terms(task, (), "object") == terms


def test_a_differing_submission_without_a_named_slip_gets_its_terms(gpu, monkeypatch):
    # (the catalogue's own pictures are stood in for: they take seconds and are tested above)
    task = _task("Phong", *_phong_with(SHARPER), "grading/GradeLitOneLight.xml")
    monkeypatch.setattr(tasks, "matching_mistakes", lambda *a: [])
    result = tasks.execute(task)
    assert result["verdict"] == "differs" and result["terms"] == ["specular"]
    monkeypatch.setattr(tasks, "matching_mistakes", lambda *a: ["a named slip"])
    assert "terms" not in tasks.execute(task)  # a named slip says enough


def test_the_report_names_the_terms_or_says_it_cannot():
    from a4wgpu.grading.report import shader_verdicts

    def summary(shader: str, *terms: list[str] | None) -> str:
        entries = [{"submission": "s", "shader": shader, "scene": f"S{k}",
                    "verdict": "differs", **({} if t is None else {"terms": t})}
                   for k, t in enumerate(terms)]  # fmt: skip
        return shader_verdicts(entries)[0]["summary"]

    assert summary("Phong", ["ambient", "diffuse"], ["diffuse"]) == (
        "differs on 2 of 2 scenes; the ambient and diffuse terms differ"
    )
    assert summary("CookTorrance", ["specular"], []) == (
        "differs on 2 of 2 scenes; the specular term differs; could not attribute it to a term "
        "on 1 of 2 scenes")  # fmt: skip
    assert summary("Phong", []) == "differs on 1 of 1 scenes; could not attribute it to a term"
    assert summary("Environment", None) == (
        "differs on 1 of 1 scenes; could not attribute it to a term"
    )  # nothing to isolate


# --- mutants --------------------------------------------------------------------------------------


def test_mutants_change_one_token_of_graded_code():
    ms = mutants("CookTorrance")
    assert len(ms) > 80
    ref = {e: resolve_flags(_ref("CookTorrance", e)) for e in ("vert", "frag")}
    for m in ms[::9]:
        text = m.vert if m.stage == "vert" else m.frag
        before = ref[m.stage].splitlines()[m.line - 1]
        after = text.splitlines()[m.line - 1]
        assert before != after and m.before in before and m.after in after, m.label
    assert "#ifdef" not in resolve_flags(_ref("NormalMapped", "frag"))
    labels = {m.label.split(": ", 1)[1] for m in ms}
    assert {"exposure → roughness", "* → /", "rgb → bgr", "+ → -", "< → >"} <= labels


_spec = importlib.util.spec_from_file_location("grading_mutants",
                                               ROOT / "scripts/grading_mutants.py")  # fmt: skip
grading_mutants = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(grading_mutants)


#: Not a grading scene: each lamp leaves a dark disc where the r² guard turns it off.
LAMP = str(ROOT / "tests/guard_scenes/LampOnPlate.xml")


def _verdict(m, scene: str = LAMP) -> dict:
    return tasks.execute({**_task(m.shader, m.vert, m.frag, scene), "name_mistakes": False})


def test_the_r2_guard_rules_hold_where_the_guard_turns_a_light_off(gpu):
    """On LampOnPlate the mutants the script calls equivalent for the guard run their changed
    code and still draw the reference's picture to the level; the guard-only mutants (and
    Blinn-Phong's counterpart of the Cook-Torrance irradiance rule among them) differ there,
    as does a correct shader without the guard: why no grading scene may show them."""
    ruled = [m for s in ("CookTorrance", "Phong") for m in mutants(s)
             if "r² guard" in (grading_mutants.equivalent(m) or "")]  # fmt: skip
    assert len(ruled) == 3, [m.label for m in ruled]  # two directions, one irradiance
    for m in ruled:
        assert _verdict(m)["max_abs"] <= 1, m.label
    guarded = [m for m in mutants("Phong") if grading_mutants.guard_only(m)]
    assert len(guarded) == 5 and all(grading_mutants.equivalent(m) is None for m in guarded)
    for m in guarded:
        assert _verdict(m)["verdict"] == "differs", m.label
    vert, frag = _ref("Phong", "vert"), _ref("Phong", "frag")
    unguarded = frag.replace("bool lit = r2 > MIN_R2_REL * (dot(worldPos, worldPos) + dot(p, p));",
                             "bool lit = r2 > 0.0;")  # fmt: skip
    assert unguarded != frag
    pair = type(guarded[0])("Phong", "frag", 0, 0, "", "", vert, unguarded)
    assert _verdict(pair)["verdict"] == "differs"
    assert _verdict(pair, "grading/GradeLitThreeLights.xml")["verdict"] == "ok"


# --- the command line refuses what cannot work, before rendering ----------------------------------


def test_output_problems_are_clear_errors(tmp_path, capsys):
    klass = tmp_path / "class"
    (klass / "s").mkdir(parents=True)
    a_file = tmp_path / "taken"
    a_file.write_text("x")
    scene = ["--scenes", "TestScenePhong"]
    cases = {
        str(a_file): "the report folder is a file; give -o a folder",
        str(a_file / "x") + "/": "the report folder is inside",
        "/proc/a4wgpu-report": "cannot write the report folder (",
    }
    for out, text in cases.items():
        assert main(["grade", str(klass), "-o", out, *scene, "-q"]) == 2
        err = capsys.readouterr().err
        assert text in err and "this is a bug" not in err and err.count("\n") == 1, err


def test_scenes_take_what_render_takes(tmp_path, capsys):
    from a4wgpu.grading import scene_table

    folder = tmp_path / "scenes"
    folder.mkdir()
    (folder / "Mine.xml").write_text((ROOT / "scenes" / "TestScenePhong.xml").read_text())
    names = [n for n, _, _ in scene_table([str(folder), "TestSceneCookTorrance", "grading"])]
    assert names[:2] == ["Mine", "TestSceneCookTorrance"] and "GradeLitOneLight" in names
    default = [n for n, _, _ in scene_table(None)]
    assert default == sorted(p.stem for p in (ROOT / "scenes" / "grading").glob("*.xml"))
    with pytest.raises(SystemExit):
        main(["grade", "--help"])
    assert "--asset-path DIR" in capsys.readouterr().out


def test_a_folder_of_shader_files_is_graded_as_one_submission(tmp_path, capsys):
    student = tmp_path / "erika"
    student.mkdir()
    for ext in ("vert", "frag"):
        (student / f"Phong.{ext}").write_text(_ref("Phong", ext))
    out = tmp_path / "report"
    code = main(["grade", str(student), "-o", str(out), "--scenes", "TestScenePhong", "--size",
                 "16x12", "--workers", "1", "-q"])  # fmt: skip
    printed = capsys.readouterr()
    assert code == 0 and f"{student} holds shader files itself (Phong.frag, Phong.vert): graded " \
        "as one submission, erika" in printed.err  # fmt: skip
    assert "graded: 5 missing, 1 ok;" in printed.out


def test_the_difference_heat_map_separates_small_from_large():
    ref = np.zeros((1, 4, 4), np.uint8)
    img = ref.copy()
    img[0, :, 0] = (0, 1, 26, 226)  # none, one level, an ambient offset, a wrong normal
    heat = tasks.difference_heat_map(ref, img)
    colours = [tuple(int(x) for x in c) for c in heat[0, :, :3]]
    assert colours[0] == (0, 0, 0) and colours[1] == (40, 40, 150)  # HEAT_STOPS at 0 and 1
    assert len(set(colours)) == 4 and (heat[..., 3] == 255).all()
    # monotone in brightness: more difference, a lighter colour
    assert [sum(c) for c in colours] == sorted(sum(c) for c in colours)
