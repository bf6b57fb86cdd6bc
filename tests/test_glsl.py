"""The GLSL 1.20 reference, its translation to Vulkan GLSL 450 and the GLSL-vs-WGSL cross-check.
Set ``A4WGPU_UPDATE_SNAPSHOTS=1`` to rewrite ``tests/snapshots/glsl/``."""

from __future__ import annotations

import os
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

from a4wgpu.backends.glsl import GLSL, naga_error, translate_variant
from a4wgpu.diagnostics.compare import ONE_LEVEL, compare_pair, coverage, render_backend
from a4wgpu.errors import ShaderError
from a4wgpu.scene.parser import load_scene
from a4wgpu.shaders.glsl import Source, translate_program, translate_stage
from a4wgpu.shaders.providers import called_providers
from a4wgpu.shaders.variants import BASE_ATTRIBUTES, Variant

ROOT = Path(__file__).resolve().parents[1]
GLSL_REF = ROOT / "glsl_ref"
SNAPSHOTS = Path(__file__).parent / "snapshots" / "glsl"
SHADERS = [p.stem for p in sorted(GLSL_REF.glob("*.vert"))]
SCENES = sorted((ROOT / "scenes").glob("*.xml"))
SIZE = (160, 120)


def default_variant(shader: str, flags: frozenset[str] = frozenset()) -> Variant:
    """The variant of a material with default (constant) inputs: cube map for the environment."""
    source = GLSL.scan_source(shader, None, flags)
    providers = tuple(
        (slot, "cube" if slot == "environment" else "constant") for slot in called_providers(source)
    )
    return Variant(shader, "glsl", providers, flags)


def textured_variant(shader: str) -> Variant:
    return textured_variant_with(shader, frozenset())


def textured_variant_with(shader: str, flags: frozenset[str]) -> Variant:
    """Every input a texture (the environment a cube map)."""
    source = GLSL.scan_source(shader, None, flags)
    providers = tuple(
        (slot, "cube" if slot == "environment" else "texture") for slot in called_providers(source)
    )
    return Variant(shader, "glsl", providers, flags)


def translate(vert: str, frag: str, providers=(), flags=frozenset(), reference=False):
    """Translate in-memory 1.20 sources named test.vert / test.frag (by default the
    translator's own checks alone, without glslangValidator's)."""
    return translate_program(
        Source("test.vert", vert),
        Source("test.frag", frag),
        attributes=BASE_ATTRIBUTES,
        providers=providers,
        flags=flags,
        reference=reference,
    )


def compile_450(gpu, vs, fs) -> None:
    """Both stages through naga (raises the mapped ShaderError on failure)."""
    for tr, label in ((vs, "glsl vert"), (fs, "glsl frag")):
        try:
            gpu.device.create_shader_module(label=label, code=tr.text)
        except Exception as exc:
            raise naga_error(tr, str(exc)) from None


VERT = """#version 120
uniform mat4 mViewProjection;
uniform mat4 mWorld;
attribute vec4 vPosition;
attribute vec2 vUV;
varying vec2 uv;
void main() {
    gl_Position = mViewProjection * (mWorld * vPosition);
    uv = vUV;
}
"""
FRAG = """#version 120
varying vec2 uv;
void main() {
    gl_FragColor = vec4(uv, 0.0, 1.0);
}
"""


# --- every bundled scene: GLSL against WGSL -------------------------------------------------------


@pytest.mark.parametrize("scene_path", SCENES, ids=[p.stem for p in SCENES])
def test_scene_glsl_matches_wgsl(gpu, scene_path, record_property):
    scene = load_scene(scene_path)
    wgsl = render_backend(scene, SIZE, "wgsl")
    glsl = render_backend(scene, SIZE, "glsl")
    m = compare_pair(wgsl, glsl)
    record_property("float32_max_difference", m.float_max)
    print(f"{scene_path.stem}: float32 max |GLSL - WGSL| = {m.float_max:.3e}")
    assert m.compared > 0, "nothing was drawn"
    assert m.coverage_mismatch == 0
    # identical math: naga produces the same IR from both, so lavapipe gives the same bits
    assert m.max_abs == 0.0 and m.float_max == 0.0, m


STRESS = [p for p in sorted((ROOT / "scenes" / "stress").glob("*.xml"))
          if not p.stem.startswith("reject_")]  # fmt: skip


def test_stress_scenes_glsl_bit_identical_to_wgsl(gpu):
    """Every stress scene that loads, in rgba32float: the same bits (NaN where NaN)."""
    from a4wgpu.api import render

    assert len(STRESS) >= 30
    for path in STRESS:
        scene = load_scene(path)
        wgsl = render(scene, (32, 24), backend="wgsl", target_format="rgba32float")
        glsl = render(scene, (32, 24), backend="glsl", target_format="rgba32float")
        assert np.array_equal(wgsl, glsl, equal_nan=True), path.name


def test_flag_variants_glsl_matches_wgsl(gpu, flag_scene):
    flag, scene = flag_scene
    keys = {gpu.variant(scene, scene.material_of(o), "glsl").key for o in scene.drawables()}
    assert any(f"+{flag}" in key for key in keys), keys
    m = compare_pair(render_backend(scene, SIZE, "wgsl"), render_backend(scene, SIZE, "glsl"))
    print(f"{scene.name} +{flag}: float32 max |GLSL - WGSL| = {m.float_max:.3e}")
    assert m.compared > 0 and m.coverage_mismatch == 0
    assert m.max_abs <= ONE_LEVEL and m.float_max <= 1e-6, m


# --- snapshots of the translated text (naga's practice: generated text under review) ----------


@pytest.mark.parametrize("shader", SHADERS)
def test_translation_snapshot(shader):
    vs, fs = translate_variant(default_variant(shader))
    update = os.environ.get("A4WGPU_UPDATE_SNAPSHOTS") == "1"
    for tr, suffix in ((vs, "vert"), (fs, "frag")):
        path = SNAPSHOTS / f"{shader}.{suffix}.450"
        if update:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(tr.text, encoding="utf-8")
            continue
        assert path.is_file(), f"missing snapshot {path}; run with A4WGPU_UPDATE_SNAPSHOTS=1"
        assert tr.text == path.read_text(encoding="utf-8"), (
            f"the translation of {shader}.{suffix} changed; review the diff and rerun with "
            "A4WGPU_UPDATE_SNAPSHOTS=1 to accept it"
        )


# --- glslangValidator accepts the translated text ------------------------------------------------


def test_glslang_validator_accepts_translations(tmp_path, glslang):
    variants = [default_variant(s) for s in SHADERS] + [textured_variant(s) for s in SHADERS]
    variants.append(default_variant("NormalMapped", frozenset({"TANGENTS"})))
    variants.append(textured_variant_with("DispMapped", frozenset({"DISPLACED_NORMALS"})))
    runs = []
    for k, variant in enumerate(variants):
        files = []
        for tr, suffix in zip(translate_variant(variant), ("vert", "frag")):
            path = tmp_path / f"{k}_{variant.shader}.{suffix}"
            path.write_text(tr.text, encoding="utf-8")
            files.append(str(path))
        # the pair in one run: glslang links them, which also checks the stage interface
        out = tmp_path / str(k)
        out.mkdir()
        runs.append((variant, subprocess.Popen(
            ["glslangValidator", "-V", *files], cwd=out, stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT, text=True,
        )))  # fmt: skip
    for variant, proc in runs:
        output = proc.communicate()[0]
        assert proc.returncode == 0, f"{variant.key}:\n{output}"


def test_every_variant_compiles_in_naga(gpu):
    for shader in SHADERS:
        for variant in (default_variant(shader), textured_variant(shader)):
            GLSL.create_modules(gpu.device, variant)
    GLSL.create_modules(gpu.device, default_variant("NormalMapped", frozenset({"TANGENTS"})))


# --- the reference files stay in step with each other and with the WGSL -------------------------


def _functions(text: str) -> dict[str, str]:
    """Top-level GLSL function definitions by name (from the signature to the closing brace)."""
    out = {}
    for m in re.finditer(r"^\w+ (\w+)\([^)]*\) \{\n.*?^\}", text, re.S | re.M):
        out[m.group(1)] = m.group(0)
    return out


def test_copies_of_shared_functions_are_identical():
    seen: dict[str, tuple[str, str]] = {}
    for path in sorted(GLSL_REF.glob("*.frag")) + sorted(GLSL_REF.glob("*.vert")):
        text = path.read_text(encoding="utf-8")
        for name, body in _functions(text).items():
            if name == "main":
                continue
            if name in seen:
                assert body == seen[name][1], f"{name} in {path.name} differs from {seen[name][0]}"
            seen[name] = (path.name, body)
    assert {"safe_normalize", "light_sample", "blinn_phong", "cook_torrance"} <= set(seen)


def test_guard_constants_match_wgsl():
    wgsl = "".join(p.read_text() for p in (ROOT / "wgsl" / "chunks").glob("*.wgsl"))
    wgsl_consts = dict(re.findall(r"const (\w+): f32 = ([^;]+);", wgsl))
    for path in GLSL_REF.glob("*.frag"):
        for name, value in re.findall(r"const float (\w+) = ([^;]+);", path.read_text()):
            assert float(value) == float(wgsl_consts[name]), f"{name} in {path.name}"


# --- translator: the tricky inputs of a student's shader -----------------------------------------


def test_helpers_after_main_behind_prototypes(gpu):
    frag = """#version 120
varying vec2 uv;
vec3 shade(vec2 p);
float ramp(float x);

void main() {
    gl_FragColor = vec4(shade(uv), 1.0);
}

vec3 shade(vec2 p) {
    return vec3(ramp(p.x), ramp(p.y), 0.0);
}

float ramp(float x) {
    return clamp(x * 2.0, 0.0, 1.0);
}
"""
    vs, fs = translate(VERT, frag)
    order = [m.group(1) for m in re.finditer(r"^\w+ (\w+)\(", fs.text, re.M)]
    order = [n for n in order if not n.startswith("a4_wd_")]  # the loop watchdog's own
    assert order == ["ramp", "shade", "main"]  # callee first; prototypes gone
    assert "vec3 shade(vec2 p);" not in fs.text
    compile_450(gpu, vs, fs)


def test_vertex_stage_texture_lookups_use_level_zero(gpu):
    vert = VERT.replace(
        "    uv = vUV;",
        "    uv = vUV;\n    gl_Position.z += 0.0 * texture2D(texNormal, vUV).r"
        " + 0.0 * getNormalColor(vUV).r;",
    )
    frag = FRAG.replace("vec4(uv, 0.0, 1.0)", "getNormalColor(uv)")
    vs, fs = translate(vert, frag, providers=(("normal", "texture"),))
    assert "textureLod(sampler2D(texNormal, sLinear), uv, 0.0)" in vs.text  # the provider
    assert "textureLod(sampler2D(texNormal, sLinear), vUV, 0.0)" in vs.text  # the direct call
    assert "texture(sampler2D(texNormal, sLinear), uv)" in fs.text
    assert "texture2D" not in vs.text.replace("uniform texture2D", "")
    compile_450(gpu, vs, fs)


def test_comments_holding_keywords_are_left_alone(gpu):
    frag = """#version 120
// uniform float bogus; varying vec3 nope; attribute vec4 never;
/* uniform sampler2D notReal;
   varying vec2 alsoNot; gl_FragColor texture2D(x, y) */
varying vec2 uv;  // varying vec4 trailing; uniform mat4 x;
void main() {
    gl_FragColor = vec4(uv, 0.0, 1.0); // gl_FragColor = uniform;
}
"""
    vs, fs = translate(VERT, frag)
    assert "// uniform float bogus; varying vec3 nope; attribute vec4 never;" in fs.text
    assert "varying vec2 alsoNot; gl_FragColor texture2D(x, y) */" in fs.text
    assert "layout(location=0) in vec2 uv; // varying vec4 trailing; uniform mat4 x;" in fs.text
    assert "a4_FragColor = vec4(uv, 0.0, 1.0); // gl_FragColor = uniform;" in fs.text
    compile_450(gpu, vs, fs)


def test_defines_conditionals_loops_and_arrays(gpu):
    frag = """#version 120
#define MAX_LIGHTS 16
#define SCALE 0.5
#define KD getDiffuseColor(uv).rgb
const int N = 4;
uniform int numLights;
uniform vec3 lightIntensity[MAX_LIGHTS];
varying vec2 uv;
float weights[N];

float total() {
    float s = 0.0;
    for (int i = 0; i < N; i++) {
        s += weights[i];
    }
    return s;
}

void main() {
    for (int i = 0; i < N; ++i) {
        weights[i] = float(i) * SCALE;
    }
    vec3 sum = vec3(0.0);
    for (int i = 0; i < numLights; i++) {
        if (i > 2) break;
        sum += lightIntensity[i];
    }
#ifdef TANGENTS
    sum = vec3(1.0);
#elif defined(NOT_DEFINED) || MAX_LIGHTS < 8
    sum = vec3(2.0);
#else
    sum *= KD * total();
#endif
    gl_FragColor = vec4(sum, 1.0);
}
"""
    vs, fs = translate(VERT, frag, providers=(("diffuse", "constant"),))
    assert "#define MAX_LIGHTS 16" in fs.text and "#define KD getDiffuseColor(uv).rgb" in fs.text
    assert "sum *= KD * total();" in fs.text and "vec3(2.0)" not in fs.text
    assert "vec3 lightIntensity[16];" in fs.text  # the block, sized by the interface
    order = [m.group(1) for m in re.finditer(r"^\w+ (\w+)\(", fs.text, re.M)]
    assert order.index("getDiffuseColor") < order.index("main")  # called through a macro
    compile_450(gpu, vs, fs)
    _, fs_t = translate(VERT, frag, providers=(("diffuse", "constant"),),
                        flags=frozenset({"TANGENTS"}))  # fmt: skip
    assert "sum = vec3(1.0);" in fs_t.text and "#define TANGENTS 1" in fs_t.text


def test_varyings_match_by_name_with_locations(gpu):
    vert = VERT.replace(
        "varying vec2 uv;", "varying vec3 a, b;\nvarying float f;\nvarying vec2 uv;"
    )
    vert = vert.replace("uv = vUV;", "uv = vUV; a = vec3(1.0); b = a; f = 1.0;")
    frag = FRAG.replace("varying vec2 uv;", "varying vec2 uv;\nvarying vec3 b;")
    frag = frag.replace("vec4(uv, 0.0, 1.0)", "vec4(uv, b.x, 1.0)")
    vs, fs = translate(vert, frag)
    assert "layout(location=0) out vec3 a;" in vs.text
    assert "layout(location=1) out vec3 b;" in vs.text
    assert "layout(location=2) out float f;" in vs.text
    assert "layout(location=3) out vec2 uv;" in vs.text
    assert "layout(location=3) in vec2 uv;" in fs.text  # the vertex stage's numbers, by name
    assert "layout(location=1) in vec3 b;" in fs.text
    compile_450(gpu, vs, fs)


def test_names_that_are_keywords_in_450_are_renamed(gpu):
    frag = FRAG.replace("gl_FragColor = vec4(uv, 0.0, 1.0);",
                        "float sample = uv.x; float buffer = uv.y;\n"
                        "    gl_FragColor = vec4(sample, buffer, 0.0, 1.0);")  # fmt: skip
    vs, fs = translate(VERT, frag)
    assert "float a4_sample = uv.x;" in fs.text
    compile_450(gpu, vs, fs)


@pytest.mark.parametrize(
    ("frag_line", "message"),
    [
        (
            "uniform sampler2D myTexture;",
            "test.frag:2:19: uniform sampler2D myTexture: the framework binds no samplers of a "
            "shader's own; read textures through getDiffuseColor(uv), getSpecularColor(uv), "
            "getNormalColor(uv) and getEnvironmentColor(dir)",
        ),
        (
            "uniform vec3 lightPosition[8];",
            "test.frag:2:14: uniform lightPosition is declared vec3[8], but the framework supplies "
            "vec3[16]; declare 'uniform vec3 lightPosition[16];'",
        ),
        (
            "float f(float x) { return x > 0.0 ? f(x - 1.0) : 0.0; }",
            "test.frag:2:1: recursion (f → f) is not allowed in GLSL; rewrite it as a loop",
        ),
        (
            "#include \"lighting.glsl\"",
            "test.frag:2:1: #include is not supported (GLSL 1.20 has none and naga rejects it); "
            "paste the code into the file",
        ),
        (
            "vec4 f() { return gl_ModelViewMatrix[0]; }",
            "test.frag:2:19: built-in gl_ModelViewMatrix is not available to fragment shaders of "
            "this framework; use the framework's uniforms (mWorld, mView, mProj, "
            "mViewProjection, ...) and attributes (vPosition, vNormal, vUV)",
        ),
        (
            "varying vec3 neverWritten;",
            "test.frag:2:14: varying neverWritten is read by the fragment shader but the vertex "
            "shader does not declare it; declare and write it in the .vert file (varyings are "
            "matched by name)",
        ),
    ],
    ids=["sampler", "wrong-size", "recursion", "include", "compat-builtin",
         "unmatched-varying"],
)  # fmt: skip
def test_unsupported_constructs_are_refused_with_file_line_col(frag_line, message):
    frag = FRAG.replace("varying vec2 uv;", frag_line + "\nvarying vec2 uv;")
    with pytest.raises(ShaderError) as info:
        translate(VERT, frag)
    assert str(info.value) == message
    assert info.value.line == 2


def test_texture_of_a_constant_input_is_refused():
    frag = FRAG.replace("vec4(uv, 0.0, 1.0)", "texture2D(texDiffuse, uv) + getDiffuseColor(uv)")
    with pytest.raises(ShaderError) as info:
        translate(VERT, frag, providers=(("diffuse", "constant"),))
    assert str(info.value) == (
        "test.frag:4:30: texture2D(texDiffuse, ...): texDiffuse exists only where the material's "
        "diffuse input is a texture (for a colour the framework declares colDiffuse); call "
        "getDiffuseColor(...), which works for both"
    )


def test_version_other_than_120_is_refused():
    with pytest.raises(ShaderError, match=r"test.frag:1:1: #version 330 is not the assignment"):
        translate(VERT, FRAG.replace("#version 120", "#version 330"))


def test_single_stage_translation():
    tr = translate_stage(Source("x.frag", FRAG), "fragment", attributes=BASE_ATTRIBUTES,
                         providers=())  # fmt: skip
    assert tr.text.startswith("#version 450\n")
    assert "layout(location=0) in vec2 uv;" in tr.text


# --- naga's errors, mapped back to the 1.20 file ------------------------------------------------


def _user_shader(tmp_path: Path, frag_text: str) -> Variant:
    (tmp_path / "Mine.vert").write_text((GLSL_REF / "Phong.vert").read_text())
    (tmp_path / "Mine.frag").write_text(frag_text)
    providers = (("diffuse", "constant"), ("specular", "constant"))
    return Variant("Mine", "glsl", providers, shader_file=tmp_path / "Mine.vert")


def test_naga_error_reported_at_original_line_and_column(gpu, tmp_path, monkeypatch):
    monkeypatch.setenv("A4WGPU_GLSLANG", "0")  # naga's own message, mapped back
    text = (GLSL_REF / "Phong.frag").read_text()
    good = "vec3 V = safe_normalize(worldCam - worldPos);"
    assert good in text
    text = text.replace(good, good.replace("- worldPos", "- wrldPos"))
    line = next(i for i, ln in enumerate(text.splitlines(), 1) if "wrldPos" in ln)
    col = text.splitlines()[line - 1].index("wrldPos") + 1
    with pytest.raises(ShaderError) as info:
        GLSL.create_modules(gpu.device, _user_shader(tmp_path, text))
    err = info.value
    assert (err.line, err.column) == (line, col)
    assert err.file == str(tmp_path / "Mine.frag")
    assert f"Mine.frag:{line}:{col}: unknown variable 'wrldPos'" in str(err)


def test_naga_syntax_error_mapped(gpu, tmp_path, monkeypatch):
    monkeypatch.setenv("A4WGPU_GLSLANG", "0")  # naga's own message, mapped back
    text = (GLSL_REF / "Phong.frag").read_text()
    text = text.replace("vec3 kd = getDiffuseColor(uv).rgb;", "vec3 kd = getDiffuseColor(uv).rgb")
    line = next(i for i, ln in enumerate(text.splitlines(), 1) if "vec3 ks =" in ln)
    with pytest.raises(ShaderError) as info:
        GLSL.create_modules(gpu.device, _user_shader(tmp_path, text))
    assert info.value.line == line  # naga stops at the next token: the start of that line
    assert "unexpected type name (expected ',' or ';'); is a ';' missing before it?" in str(
        info.value
    )


def test_naga_validation_error_names_the_function(gpu, tmp_path, monkeypatch):
    monkeypatch.setenv("A4WGPU_GLSLANG", "0")  # naga's own message, mapped back
    text = (GLSL_REF / "Phong.frag").read_text()
    text = text.replace("    vec3 ks = getSpecularColor(uv).rgb;",
                        "    vec3 ks = getSpecularColor(uv).rgb;\n    vec2 q = ks;")  # fmt: skip
    line = next(i for i, ln in enumerate(text.splitlines(), 1) if ln.startswith("void main()"))
    with pytest.raises(ShaderError) as info:
        GLSL.create_modules(gpu.device, _user_shader(tmp_path, text))
    assert (info.value.line, info.value.column) == (line, 6)  # no span from the validator
    assert f"Mine.frag:{line}:6: in this function a value of another type is assigned or " \
        "initialised (GLSL converts only int to float by itself); use a constructor " \
        "(vec3(...)) or a swizzle" in str(info.value)  # fmt: skip
    # glslangValidator (the suite has it) finds the line and the column itself
    monkeypatch.setenv("A4WGPU_GLSLANG", "1")
    with pytest.raises(ShaderError) as info:
        GLSL.create_modules(gpu.device, _user_shader(tmp_path, text))
    assert str(info.value) == (
        f"{tmp_path / 'Mine.frag'}:{text.splitlines().index('    vec2 q = ks;') + 1}:12: "
        "cannot convert vec3 to vec2; GLSL 1.20 converts only int to float by itself; write "
        "vec2(...) or pick the components you mean with a swizzle"
    )


def test_user_glsl_shader_renders_from_scene_folder(gpu, tmp_path):
    (tmp_path / "Flat.vert").write_text((GLSL_REF / "Ambient.vert").read_text())
    (tmp_path / "Flat.frag").write_text(
        FRAG.replace("vec4(uv, 0.0, 1.0)", "vec4(0.0, 1.0, 0.0, 1.0)")
    )
    scene_text = (ROOT / "scenes" / "TestScenePhong.xml").read_text()
    scene_text = scene_text.replace("<type>Phong</type>", "<type>Flat</type>")
    (tmp_path / "scene.xml").write_text(scene_text)
    scene = load_scene(tmp_path / "scene.xml")
    from a4wgpu.api import render

    image = render(scene, (80, 60), backend="glsl")
    assert (image[..., 1] == 255).sum() > 50 and (image[..., 0] == 255).sum() > 0
    with pytest.raises(ShaderError, match="render it with --backend glsl"):
        render(scene, (80, 60), backend="wgsl")


# --- compare: metrics and the command ------------------------------------------------------------


def test_coverage_and_metrics_on_synthetic_renders():
    from a4wgpu.diagnostics.compare import Renders

    h, w = 4, 5
    bg = np.zeros((h, w, 4), np.float32)
    bg[..., 3] = 1
    alt = bg.copy()
    alt[..., :3] = 0.5
    drawn = bg.copy()
    drawn[1:3, 1:4, :3] = 0.25
    alt_drawn = alt.copy()
    alt_drawn[1:3, 1:4, :3] = 0.25
    cov = coverage(drawn, alt_drawn)
    assert cov.sum() == 6
    a8 = np.round(drawn * 255).astype(np.uint8)
    b8 = a8.copy()
    b8[1, 1, 0] += 2
    a = Renders("a", a8, drawn, cov, 0.0)
    b = Renders("b", b8, drawn + 1e-3 * cov[..., None], cov, 0.0)
    m = compare_pair(a, b)
    assert m.compared == 6 and m.max_abs == pytest.approx(2 / 255)
    assert m.share_off == pytest.approx(1 / 6) and m.float_max == pytest.approx(1e-3, rel=1e-3)
    assert m.exceeds(ONE_LEVEL) and not m.exceeds(2 / 255)


def test_compare_command_exit_code_and_diff_images(gpu, tmp_path, monkeypatch, capsys):
    import a4wgpu.api as render_module
    from a4wgpu.cli import main

    scene = str(ROOT / "scenes" / "TestScenePhong.xml")
    assert main(["compare", scene, "--size", "64x48", "--diff", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "wgsl vs glsl" in out and "0/255" in out
    assert (tmp_path / "TestScenePhong_wgsl_vs_glsl.png").is_file()
    real = render_module.render

    def off_by_two(scene, size, *, backend, target_format, **kw):
        image = real(scene, size, backend="wgsl", target_format=target_format, **kw)
        if backend == "glsl" and target_format == "rgba8unorm":
            image = np.minimum(image.astype(np.int32) + 2, 255).astype(np.uint8)
        return image

    monkeypatch.setattr(render_module, "render", off_by_two)
    assert main(["compare", scene, "--size", "64x48"]) == 1
    assert main(["compare", scene, "--size", "64x48", "--tolerance", "2/255"]) == 0


def test_plan_glsl_and_translate_commands(capsys):
    from a4wgpu.cli import main

    assert main(["plan", str(ROOT / "scenes" / "TestScenePhong.xml"), "--glsl"]) == 0
    out = capsys.readouterr().out
    assert "// ----- fragment stage -----\n#version 450" in out
    assert main(["translate", str(GLSL_REF / "Phong.frag"), "--no-wgsl"]) == 0
    out = capsys.readouterr().out
    assert "layout(location=0) out vec4 a4_FragColor;" in out


def test_translate_prints_naga_wgsl_where_naga_wasm_is_installed(capsys):
    from a4wgpu.cli import main
    from a4wgpu.commands.translate import _naga_wasm

    if _naga_wasm() is None:  # optional for users; the suite needs it (make test installs it)
        pytest.fail("Node.js with the npm package naga-wasm is not installed: npm install "
                    "naga-wasm@30.1.0 here (make test installs it)")  # fmt: skip
    assert main(["translate", str(GLSL_REF / "CookTorrance.frag")]) == 0
    out = capsys.readouterr().out
    assert "// ===== WGSL made by naga-wasm (fragment) =====" in out
    assert "@fragment" in out
