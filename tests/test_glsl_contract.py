"""The course framework's contract and the GLSL 1.20 constructs, one test each, with pixels.

Each test writes a student-style shader pair into a scene folder (a user shader, as the
framework loads it by the material's type name), renders a tiny sphere through the glsl backend
into rgba32float and checks the values against what GLSL 1.20 and the framework define.  The
exact-message tests give the message a student sees, at the faulty construct's file:line:col.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from a4wgpu.cli import main
from a4wgpu.errors import A4Warning, ShaderError
from a4wgpu.scene.parser import load_scene

SIZE = (12, 12)
CENTRE = (6, 6)
SCENE = """<?xml version="1.0" encoding="UTF-8"?>
<scene>
  <cubemap><name>Sky</name><data><generator type="CubeGenSky"/></data></cubemap>
  <material><name>M</name><data><type>Prog</type>
    <diffuse>{diffuse}</diffuse>
    <normal><texture>NormalMapped</texture></normal>
    <specular><color>51 102 153 255</color></specular>
  </data></material>
  <object><name>Ball</name><data><mesh>Sphere</mesh><material>M</material></data></object>
  <object><name>Lamp</name><data type="SceneLight"><translation>2 3 4</translation></data></object>
  <object><name>Lamp2</name><data type="SceneLight"><translation>-2 3 4</translation>
    </data></object>
  <object><name>Cam</name><data type="SceneCamera"><translation>0 0 1.4</translation>
    <perspective>0.02 0.02</perspective><zPlanes>0.02 100</zPlanes><exposure>1.5</exposure>
  </data></object>
</scene>
"""
COLOR = "<color>255 128 0 255</color>"
TEXTURE = "<texture>Checker Board</texture>"

VERT = """#version 120
uniform mat4 mViewProjection;
uniform mat4 mWorld;
uniform mat3 mWorldIT;
attribute vec3 vPosition;
attribute vec3 vNormal;
attribute vec2 vUV;
varying vec3 fPos;
varying vec3 fN;
varying vec2 fUV;
void main() {
    vec4 w = mWorld * vec4(vPosition, 1.0);
    gl_Position = mViewProjection * w;
    fPos = w.xyz;
    fN = mWorldIT * vNormal;
    fUV = vUV;
}
"""
FRAG_HEAD = "#version 120\nvarying vec3 fPos;\nvarying vec3 fN;\nvarying vec2 fUV;\n"

needs_glslang = pytest.mark.usefixtures("glslang")  # glslangValidator gives these


def write(folder: Path, frag: str, vert: str = VERT, diffuse: str = COLOR) -> Path:
    (folder / "Prog.vert").write_text(vert)
    (folder / "Prog.frag").write_text(frag)
    (folder / "scene.xml").write_text(SCENE.format(diffuse=diffuse))
    return folder / "scene.xml"


def render(folder: Path, frag: str, vert: str = VERT, diffuse: str = COLOR) -> np.ndarray:
    """Render in a fresh subfolder per call: a pipeline is cached by its variant, which names
    the shader file, so a second shader text under the same path would reuse the first."""
    from a4wgpu.api import render as render_scene

    own = folder / f"r{len(list(folder.glob('r*')))}"
    own.mkdir()
    scene = load_scene(write(own, frag, vert, diffuse))
    return render_scene(scene, SIZE, backend="glsl", target_format="rgba32float")


def messages(warned) -> list[str]:
    """The texts of the A4Warnings recorded by ``pytest.warns``, in order."""
    return [str(w.message) for w in warned if issubclass(w.category, A4Warning)]


def covered(image: np.ndarray) -> np.ndarray:
    """Every pixel: the camera sits 1.4 from the unit sphere, which fills its view."""
    return image.reshape(-1, 4)


# --- the framework's contract ------------------------------------------------------------------


def test_prelude_names_read_directly_equal_the_providers(gpu, tmp_path):
    direct = (
        FRAG_HEAD
        + """uniform vec3 worldCam;
void main() {
    vec3 R = reflect(normalize(fPos - worldCam), normalize(fN));
    gl_FragColor = vec4(0.5 * textureCube(cubeMap, R).rgb + 0.3 * texture2D(texDiffuse, fUV).rgb
                        + 0.2 * colSpecular.rgb, 1.0);
}
"""
    )
    via = direct.replace("textureCube(cubeMap, R)", "getEnvironmentColor(R)")
    via = via.replace("texture2D(texDiffuse, fUV)", "getDiffuseColor(fUV)")
    via = via.replace("colSpecular.rgb", "getSpecularColor(fUV).rgb")
    a = render(tmp_path, direct, diffuse=TEXTURE)
    b = render(tmp_path, via, diffuse=TEXTURE)
    assert np.array_equal(a, b)
    assert np.ptp(covered(a)[:, :3], axis=0).min() > 0.05  # the textures vary over the sphere


def test_sem_comments_bind_attributes_named_freely(gpu, tmp_path):
    vert = """#version 120
uniform mat4 mViewProjection;
uniform mat4 mWorld;
attribute vec3 inPos;   // Sem (POSITION 0)
attribute vec2 a;       //sem(texcoord 0)
attribute vec3 b;       // SEM ( NORMAL 0 )
varying vec3 fPos;
varying vec3 fN;
varying vec2 fUV;
void main() {
    gl_Position = mViewProjection * mWorld * vec4(inPos, 1.0);
    fPos = inPos; fN = b; fUV = a;
}
"""
    frag = FRAG_HEAD + "void main() { gl_FragColor = vec4(fUV, normalize(fN).z, 1.0); }\n"
    named = render(tmp_path, frag)
    by_sem = render(tmp_path, frag, vert)
    assert np.array_equal(named, by_sem)  # the same inputs as the framework's own names


def test_unbound_attribute_reads_the_generic_default_with_a_warning(gpu, tmp_path):
    vert = VERT.replace("attribute vec2 vUV;", "attribute vec2 vUV;\nattribute vec4 extra;")
    vert = vert.replace("fUV = vUV;", "fUV = extra.zw;")
    frag = FRAG_HEAD + "void main() { gl_FragColor = vec4(fUV, 0.5, 1.0); }\n"
    with pytest.warns(A4Warning) as warned:
        px = covered(render(tmp_path, frag, vert))
    # (0, 0, 0, 1).zw, interpolated (a constant comes out within one float32 step)
    np.testing.assert_allclose(px[:, :2], np.tile([0.0, 1.0], (len(px), 1)), atol=1e-7)
    assert messages(warned) == [
        f"{tmp_path / 'r0' / 'Prog.vert'}:8:16: attribute extra has no "
        "// Sem (...) comment and is not one of the framework's names (vPosition, vNormal, vUV, "
        "vTangent, vBitangent), so nothing feeds it and it reads (0, 0, 0, 1); add e.g. "
        "'// Sem (POSITION 0)' after its ';'"
    ]


def test_bitangent_is_unit_perpendicular_and_along_plus_v(gpu, tmp_path):
    # On the sphere +v runs north: the bitangent w·cross(N, T) must be a unit vector at right
    # angles to the normal with a positive y, whatever names the shader gives the attributes.
    vert = VERT.replace("attribute vec2 vUV;", "attribute vec2 vUV;\n"
                        "attribute vec3 bit; // Sem (BINORMAL 0)\nvarying vec3 fB;")  # fmt: skip
    vert = vert.replace("fUV = vUV;", "fUV = vUV; fB = bit;")
    frag = (
        FRAG_HEAD
        + """varying vec3 fB;
void main() {
    vec3 n = normalize(fN);
    gl_FragColor = vec4(length(fB), abs(dot(fB, n)), fB.y, 1.0);
}
"""
    )
    px = covered(render(tmp_path, frag, vert))
    np.testing.assert_allclose(px[:, 0], 1.0, atol=0.02)  # interpolated unit vectors
    assert px[:, 1].max() < 0.02 and px[:, 2].min() > 0.0


def test_every_framework_uniform_is_accepted_and_unset_ones_read_zero(gpu, tmp_path):
    frag = (
        FRAG_HEAD
        + """uniform mat4 mWorld;
uniform mat3 mWorldIT;
uniform mat4 mView;
uniform mat4 mProj;
uniform mat4 mViewProjection;
uniform vec3 worldCam;
uniform vec3 lightPosition[16];
uniform vec3 lightIntensity[16];
uniform int numLights;
uniform vec3 ambientLightIntensity;
uniform float exposure;
uniform float shininess;
uniform float roughness;
uniform float dispMagnitude;
uniform float time;
uniform vec3 myTint;
void main() {
    float touch = mWorld[0][0] + mWorldIT[0][0] + mView[0][0] + mProj[0][0] + mViewProjection[0][0]
        + worldCam.x + lightPosition[0].x + lightIntensity[0].x + ambientLightIntensity.x
        + shininess + roughness + dispMagnitude;
    gl_FragColor = vec4(float(numLights) / 4.0, exposure / 2.0, 1.0 - time - myTint.y
                        + 0.0 * touch, 1.0);
}
"""
    )
    with pytest.warns(A4Warning) as warned:
        px = covered(render(tmp_path, frag))
    np.testing.assert_array_equal(px[:, :3], np.tile([0.5, 0.75, 1.0], (len(px), 1)))
    assert messages(warned) == [
        f"{tmp_path / 'r0' / 'Prog.frag'}:19:15: uniform time (the framework's "
        "clock) is not set: a4wgpu renders still frames, so it reads zero",
        f"{tmp_path / 'r0' / 'Prog.frag'}:20:14: uniform myTint is not set by the "
        "framework, so it reads zero",
    ]


def test_the_command_line_prints_a_translator_warning_once_as_before(gpu, tmp_path, capsys):
    """On the command line an A4Warning of the translator reads ``a4wgpu: warning: …``, as the
    scene's own warnings do."""
    frag = FRAG_HEAD + "uniform vec3 myTint;\nvoid main() { gl_FragColor = vec4(myTint, 1.0); }\n"
    scene = write(tmp_path, frag)
    out = tmp_path / "out.png"
    assert main(["render", str(scene), "--backend", "glsl", "--size", "8x8", "-o", str(out)]) == 0
    assert capsys.readouterr().err == (
        f"a4wgpu: warning: {tmp_path / 'Prog.frag'}:5:14: uniform myTint is not set by the "
        "framework, so it reads zero\n"
    )


def test_fiber_inputs_of_the_prelude_read_zero(gpu, tmp_path):
    frag = FRAG_HEAD + (
        "void main() { gl_FragColor = getFiberColorColor(fUV) + colFiberDirection "
        "+ vec4(0.25, 0.5, 0.75, 1.0); }\n"
    )
    with pytest.warns(A4Warning) as warned:
        px = covered(render(tmp_path, frag))
    np.testing.assert_array_equal(px, np.tile([0.25, 0.5, 0.75, 1.0], (len(px), 1)))
    assert sorted(messages(warned)) == [
        f"{tmp_path / 'r0' / 'Prog.frag'}: uniform {name} (the framework's "
        "fiber input) is not set: a4wgpu's materials have none, so it reads zero"
        for name in ("colFiberColor", "colFiberDirection")
    ]


# --- the language --------------------------------------------------------------------------------

# every genType built-in of GLSL 1.20 on float, against numpy (x = 0.3, y = 0.7)
X, Y = 0.3, 0.7
GENTYPE = {
    "radians(x)": math.radians(X), "degrees(x)": math.degrees(X), "sin(x)": math.sin(X),
    "cos(x)": math.cos(X), "tan(x)": math.tan(X), "asin(x)": math.asin(X),
    "acos(x)": math.acos(X), "atan(x)": math.atan(X), "atan(y, x)": math.atan2(Y, X),
    "pow(x, y)": X**Y, "exp(x)": math.exp(X), "log(x)": math.log(X), "exp2(x)": 2**X,
    "log2(x)": math.log2(X), "sqrt(x)": math.sqrt(X), "inversesqrt(x)": 1 / math.sqrt(X),
    "abs(-x)": X, "sign(x)": 1.0, "floor(y * 3.0)": 2.0, "ceil(x)": 1.0, "fract(y * 3.0)": 0.1,
    "mod(y, x)": 0.1, "min(x, y)": X, "max(x, y)": Y, "clamp(y, 0.0, 0.5)": 0.5,
    "mix(x, y, 0.25)": 0.4, "step(0.5, x)": 0.0, "smoothstep(0.0, 1.0, x)": 3 * X**2 - 2 * X**3,
    "length(x)": X, "distance(x, y)": 0.4, "dot(x, y)": X * Y, "normalize(-x)": -1.0,
    "faceforward(x, y, x)": -X, "reflect(x, y)": X - 2 * Y * Y * X,
    "refract(x, y, 0.5)": 0.5 * X - (0.5 * Y * X + math.sqrt(1 - 0.25 * (1 - (Y * X) ** 2))) * Y,
    "matrixCompMult(mat2(x), mat2(y))[0][0]": X * Y,
    # off-diagonal entries tell a component-wise product from a matrix product (0.54 here)
    "matrixCompMult(mat2(x, y, 0.5, 0.2), mat2(y, x, 0.3, 0.9))[1][0]": 0.5 * 0.3,
}  # fmt: skip


def test_every_gentype_builtin_on_float(gpu, tmp_path):
    exprs = list(GENTYPE)
    got: list[float] = []
    for k in range(0, len(exprs), 4):
        group = (exprs[k : k + 4] + ["0.0"] * 3)[:4]
        frag = FRAG_HEAD + (
            "void main() {\n    float x = 0.3 + 0.0 * fUV.x;\n    float y = 0.7;\n"
            f"    gl_FragColor = vec4({', '.join(group)});\n}}\n"
        )
        got += list(render(tmp_path, frag)[CENTRE])
    for expr, value in zip(exprs, got, strict=False):
        # Vulkan's precision for sin/cos & co. is 2^-11 absolute: a wrong formula is far off
        assert value == pytest.approx(GENTYPE[expr], rel=5e-4, abs=5e-4), expr


def test_matrix_varyings_pass_as_columns(gpu, tmp_path):
    vert = VERT.replace("varying vec2 fUV;", "varying vec2 fUV;\nvarying mat3 mTBN;")
    body = (
        "fUV = vUV;\n    mTBN = mat3(0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9);\n"
        "    if (vUV.x > 2.0) return;\n    mTBN[1].y = 0.25;"
    )
    vert = vert.replace("fUV = vUV;", body)
    frag = FRAG_HEAD + "varying mat3 mTBN;\nvoid main() { gl_FragColor = vec4(mTBN[1], 1.0); }\n"
    px = covered(render(tmp_path, frag, vert))
    np.testing.assert_allclose(px[:, :3], np.tile([0.4, 0.25, 0.6], (len(px), 1)), rtol=1e-6)


def test_globals_initialised_from_providers_and_uniforms(gpu, tmp_path):
    frag = (
        FRAG_HEAD
        + """uniform float exposure;
vec4 kd = getDiffuseColor(fUV);
float e = exposure * 0.5, f = e + 0.125;
void main() { gl_FragColor = vec4(kd.r, kd.g, e + f * 0.0, f); }
"""
    )
    px = render(tmp_path, frag)[CENTRE]
    np.testing.assert_allclose(px, [1.0, 128 / 255, 0.75, 0.875], rtol=1e-6)


def test_int_to_float_conversions_and_fragdata(gpu, tmp_path):
    frag = (
        FRAG_HEAD
        + """float half_of(float v) { return v / 2; }
float zero() { return 0; }
void main() {
    int i = 3;
    float a = i;
    vec3 v = vec3(1, 2, 3) * 2;
    gl_FragData[0] = vec4(half_of(1) + zero(), a / 4.0, v.z / 8.0, 1);
}
"""
    )
    np.testing.assert_allclose(render(tmp_path, frag)[CENTRE], [0.5, 0.75, 0.75, 1.0])


# --- diagnostics: exact messages at the faulty construct ------------------------------------------


def render_error(tmp_path: Path, frag: str, vert: str = VERT) -> str:
    with pytest.raises(ShaderError) as info:
        render(tmp_path, frag, vert)
    return str(info.value)


@needs_glslang
@pytest.mark.parametrize(
    ("body", "message"),
    [
        (
            "    vec4 kd = getDiffuseColor(fUV);\n    gl_FragColor = kd * normalize(fN);\n",
            "7:23: type mismatch: vec4 * vec3 is not defined in GLSL; convert one side so the "
            "types fit, e.g. a swizzle (.xyz) or a constructor (vec4(v, 1.0))",
        ),
        (
            "    gl_FragColor = vec4(fUv, 0.0, 1.0);\n",
            "6:25: undeclared identifier 'fUv'; did you mean 'fUV'?",
        ),
        (
            "    vec4 n = getNormalColor(fUV);\n    gl_FragColor = new vec4(n.rgb, 1.0);\n",
            "7:20: 'new vec4(...)': GLSL has no 'new'; build the value by calling its type: "
            "vec4(...)",
        ),
    ],
    ids=["type-mismatch", "undeclared", "new"],
)
def test_messages_from_the_reference_compiler(gpu, tmp_path, body, message):
    frag = FRAG_HEAD + "void main() {\n" + body + "}\n"
    assert render_error(tmp_path, frag) == f"{tmp_path / 'r0' / 'Prog.frag'}:{message}"


def test_message_uniform_of_the_wrong_type(gpu, tmp_path):
    vert = VERT.replace("uniform mat4 mWorld;", "uniform mat3 mWorld;")
    vert = vert.replace("mWorld * vec4(vPosition, 1.0)", "vec4(mWorld * vPosition, 1.0)")
    assert render_error(
        tmp_path, FRAG_HEAD + "void main() { gl_FragColor = vec4(1.0); }\n", vert
    ) == (
        f"{tmp_path / 'r0' / 'Prog.vert'}:3:14: uniform mWorld is declared mat3, but the framework "
        "supplies mat4; declare 'uniform mat4 mWorld;'"
    )


def test_message_fixed_function_builtins(gpu, tmp_path):
    vert = VERT.replace("gl_Position = mViewProjection * w;",
                        "gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;")  # fmt: skip
    assert render_error(
        tmp_path, FRAG_HEAD + "void main() { gl_FragColor = vec4(1.0); }\n", vert
    ) == (
        f"{tmp_path / 'r0' / 'Prog.vert'}:13:19: built-in gl_ModelViewProjectionMatrix is not "
        "available to vertex shaders of this framework; use the framework's uniforms (mWorld, "
        "mView, mProj, mViewProjection, ...) and attributes (vPosition, vNormal, vUV)"
    )


@needs_glslang
def test_translate_exits_2_with_the_message_render_gives(gpu, tmp_path, capsys):
    frag = FRAG_HEAD + "void main() {\n    vec4 kd = getDiffuseColor(fUV);\n" \
        "    gl_FragColor = kd * normalize(fN);\n}\n"  # fmt: skip
    scene = write(tmp_path, frag)
    assert main(["render", str(scene), "-o", str(tmp_path / "out.png"), "--backend", "glsl",
                 "--size", "16x12"]) == 2  # fmt: skip
    rendered = capsys.readouterr().err.splitlines()[0]
    assert main(["translate", str(tmp_path / "Prog"), "--no-wgsl"]) == 2
    translated = capsys.readouterr()
    assert translated.out == ""
    assert (
        rendered + "\n"
        == translated.err
        == (
            f"a4wgpu: error: {tmp_path / 'Prog.frag'}:7:23: type mismatch: vec4 * vec3 is not "
            "defined in GLSL; convert one side so the types fit, e.g. a swizzle (.xyz) or a "
            "constructor (vec4(v, 1.0))\n"
        )
    )
    assert not (tmp_path / "out.png").exists()
