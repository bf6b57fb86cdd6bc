"""The GLSL 1.20 corpus (tests/glsl_corpus/), differentially against glslangValidator.

For every program: glslangValidator, given the course framework's prelude for the corpus
material, agrees with the program's label; the translator *alone* (glslang turned off, so the
verdict is the translator's and naga's) agrees with glslang on valid vs invalid; every valid
program draws on a tiny sphere what its numpy twin (``TWINS``, float64) computes there; and for
an invalid one, the package's error (glslang on, as a user gets it) is at glslang's line, in the
student's file.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import re
import shutil
import types
import warnings
from pathlib import Path

import numpy as np
import pytest

from a4wgpu.errors import A4Warning, ShaderError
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


# --- what each valid program draws, computed independently in numpy (float64) ----------------


def _unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def _dot(a, b):
    return (a * b).sum(-1)


def _rgb1(rgb, alpha=1.0):
    return np.concatenate([rgb, np.full((len(rgb), 1), alpha)], axis=1)


def _base(f):
    return _rgb1(f.diffuse[:, :3] * (0.5 + 0.5 * _unit(f.N)[:, 1:2]))


def _functions(f):
    u, v = f.UV[:, 0], f.UV[:, 1]
    b = np.minimum(1.5 * u, 1.0)
    return np.stack([b, 0.25 + 0.5 * v, b + v, np.ones_like(u)], -1)


def _ternary_bool(f):
    big = f.UV > 0.5
    both, some = big.all(-1), big.any(-1)
    v = np.where(some, np.where(both, 1.0, 0.5), 0.0)
    n = np.where(both, 1, 3)  # do { n++ } while (n < 3 && !both)
    return np.stack([v, n / 3.0, both.astype(float), np.ones_like(v)], -1)


def _builtins_frag(f):  # discarded where u < 0.02: those pixels are left to the test's mask
    c = np.stack([f.UV[:, 0], np.full(len(f.UV), 0.5), f.UV[:, 1]], -1)  # front faces only
    c *= (0.5 + 0.5 * np.modf(f.coord[:, 0] * 0.01)[0])[:, None]
    return _rgb1(c)


def _matrices(f):
    n = _unit(f.N) @ f.frame.view[:3, :3]  # vec3 * mat3: the row vector times the matrix
    extra = np.stack([0.5 * f.UV[:, 1], np.full(len(n), 0.1), np.full(len(n), 0.2)], -1)
    return _rgb1(np.abs(n) * 0.5 + extra * 0.25 + n * n[:, :1] * 0.01)


def _scalar_gentype(f):
    x, y = f.UV[:, 0] * 0.5 + 0.25, f.UV[:, 1] * 0.5 + 0.25
    s = np.radians(x) + np.degrees(x) * 0.001 + np.sin(x) + np.cos(x) + np.tan(x)
    s += np.arcsin(x) + np.arccos(x) + np.arctan(x) + np.arctan2(y, x)
    s += x**y + np.exp(x) + np.log(x) + 2**x + np.log2(x) + np.sqrt(x) + 1 / np.sqrt(x)
    s += x + 1.0 + np.floor(x) + np.ceil(x) + (x - np.floor(x)) + (x - 0.3 * np.floor(x / 0.3))
    s += np.minimum(x, y) + np.maximum(x, y) + np.clip(x, 0.1, 0.9) + 0.5 * (x + y)
    s += (x >= 0.5) + x * x * (3 - 2 * x)
    s += x + np.abs(x - y) + x * y + 1.0
    k = 1 - 0.25 * (1 - (x * y) ** 2)
    s += -x + (x - 2 * y * x * y) + (0.5 * x - (0.5 * x * y + np.sqrt(k)) * y)
    return _rgb1(np.repeat(((s - np.floor(s)) + x * y)[:, None], 3, axis=1))


def _nested_loops(f):
    n, total = _unit(f.N), 0.0
    for pos, intensity in zip(f.frame.light_positions, f.frame.light_intensities, strict=True):
        d = pos - f.P
        lit = np.maximum(_dot(n, _unit(d)), 0.0) / np.maximum(_dot(d, d), 1e-4)
        total = total + intensity * lit[:, None]
    return _rgb1(total)


def _structs_arrays(f):
    lights = [((2, 2, 2), (1, 0.5, 0.5)), ((-2, 1, 2), (0.5, 1, 0.5)), ((0, -2, 2), (0.5, 0.5, 1))]
    n, c = _unit(f.N), np.zeros_like(f.P)
    for i, ((pos, color), w) in enumerate(zip(lights, (0.2, 0.3, 0.5), strict=True)):
        lit = w * np.array(color) * np.maximum(_dot(n, _unit(np.array(pos) - f.P)), 0)[:, None]
        c += lit if i != 1 else np.where(f.UV[:, :1] > 0.9, 0.0, lit)
    return _rgb1(c * 0.99 * 0.99)


def _phong_student(f):
    n, v = _unit(f.N), _unit(f.cam - f.P)
    kd, ks, total = f.diffuse[:, :3], f.specular[:, :3], 0.0
    for pos, intensity in zip(f.frame.light_positions, f.frame.light_intensities, strict=True):
        d = pos - f.P
        el, h = _unit(d), _unit(_unit(d) + v)
        spec = np.maximum(_dot(n, h), 0.0) ** f.material.shininess
        lit = kd * np.maximum(_dot(n, el), 0.0)[:, None] + ks * spec[:, None]
        total = total + intensity / _dot(d, d)[:, None] * lit
    return _rgb1((total + f.frame.ambient * kd) * f.frame.exposure)


def _cooktorrance_student(f):
    n, v = _unit(f.N), _unit(f.cam - f.P)
    kd, ks, total = f.diffuse[:, :3], f.specular[:, :3], 0.0
    m = max(f.material.roughness, 0.01)
    for pos, intensity in zip(f.frame.light_positions, f.frame.light_intensities, strict=True):
        d = pos - f.P
        el = _unit(d)
        h = _unit(el + v)
        nl = np.maximum(_dot(n, el), 0.0)
        nh, nv, vh = (np.maximum(_dot(a, b), 1e-4) for a, b in ((n, h), (n, v), (v, h)))
        fresnel = 0.04 + 0.96 * (1.0 - vh) ** 5
        c2 = nh * nh
        beckmann = np.exp(-((1 - c2) / np.maximum(c2, 1e-6)) / m**2) / (m**2 * c2 * c2 + 1e-6)
        g = np.minimum(1.0, np.minimum(2 * nh * nv / vh, 2 * nh * nl / vh))
        spec = fresnel * beckmann * g / (3.14159265 * nv * np.maximum(nl, 1e-4))
        r2 = np.maximum(_dot(d, d), 1e-6)
        total = total + intensity / r2[:, None] * nl[:, None] * (kd + ks * spec[:, None])
    return _rgb1(f.frame.exposure * (total + f.frame.ambient * kd))


TWINS = {
    "base": _base,
    "functions": _functions,
    "ternary_bool": _ternary_bool,
    "float_suffix": lambda f: _rgb1(np.c_[f.UV, np.full(len(f.UV), 0.751)]),
    "builtins_frag": _builtins_frag,
    "conversions": lambda f: _rgb1(np.array([1, 2, 3]) / 3.0 * f.UV[:, :1], alpha=0.6),
    "global_uniform_init": lambda f: _rgb1(
        f.diffuse[:, :3]
        * f.normal[:, 2:3]
        * (0.5 * f.frame.exposure)
        * np.abs(_unit(f.cam - f.P)[:, 2:3])
    ),
    "macros": lambda f: _rgb1(
        0.5 * (f.diffuse[:, :3] + ((1 - np.abs(_unit(f.N)[:, 2])) ** 2)[:, None])
    ),
    "matrices": _matrices,
    "matrix_attribute_math": lambda f: _rgb1((_unit(f.N) >= 0) * 0.5 + 0.25),  # mWorldIT = 1
    "names_450": lambda f: _rgb1(np.c_[0.5 * f.UV[:, 0], f.UV[:, 1], np.zeros(len(f.UV))]),
    "no_version": lambda f: _rgb1(np.c_[f.UV, np.zeros(len(f.UV))]),
    "prelude_direct": lambda f: _rgb1(
        0.5 * f.environment(_reflect(_unit(f.P - f.cam), _unit(f.N)))[:, :3]
        + 0.3 * f.diffuse[:, :3]
        + 0.2 * f.specular[:, :3]
    ),
    "scalar_gentype": _scalar_gentype,
    # time and myTint read 0; roughness is the material's (an interface uniform)
    "unset_uniforms": lambda f: _rgb1(f.diffuse[:, :3] + f.material.roughness),
    "nested_loops": _nested_loops,
    "structs_arrays": _structs_arrays,
    "phong_student": _phong_student,
    "cooktorrance_student": _cooktorrance_student,
    "early_return": lambda f: _rgb1(np.abs(f.N)),  # basis[0] = the per-vertex normal
    "more_qualifiers": lambda f: _rgb1(f.diffuse[:, :3] * 0.5 + 0.5 * _unit(f.N)),
    "varying_array": lambda f: _rgb1(np.c_[f.UV, np.full(len(f.UV), 0.5)]),
    # the vertex stage's cube lookup at the vertex normals, interpolated
    "cube_lod_vertex": lambda f: _rgb1(f.interpolate(f.environment(f.vertex_normals)[:, :3])),
}
#: Valid programs whose attributes or geometry the numpy backend has no twin for, each checked
#: by its own test below: sem_names binds tangent and bitangent attributes by their Sem
#: comments (it must draw what the framework's own attribute names draw); lod_vertex displaces
#: the sphere by the normal map's red channel (the numpy backend displaces by the rgb mean,
#: DispMapped's rule: its silhouette is checked against the displaced sphere's instead).
WITHOUT_TWIN = {"sem_names", "lod_vertex"}
#: What the translator says of the valid programs that read uniforms nobody sets.
UNSET = {
    "unset_uniforms": [
        "4:15: uniform time (the framework's clock) is not set: a4wgpu renders still frames, so "
        "it reads zero",
        "5:14: uniform myTint is not set by the framework, so it reads zero",
    ]
}


def _reflect(i, n):
    return i - 2.0 * _dot(n, i)[:, None] * n


@functools.cache
def _fragments():
    """The corpus scene's fragments as the numpy backend rasterises them (the sphere through
    base.vert's varyings: world position, normal, uv), with what the providers read there
    (lavapipe's 8-bit texture filter)."""
    import tempfile

    from a4wgpu.backends import numpy as numpy_backend
    from a4wgpu.backends.numpy import raster

    folder = Path(tempfile.mkdtemp())
    got = {}
    for builtin in ("NormalMapped", "ReflectionMap"):  # diffuse/specular/normal; environment
        (folder / f"{builtin}.xml").write_text(SCENE.format(name=builtin))
        scene = load_scene(folder / f"{builtin}.xml")
        prepared = numpy_backend.prepare(scene, *SIZE, filtering="unorm8")
        fragments = numpy_backend.rasterize_and_shade(prepared).fragments
        where = np.flatnonzero(fragments.draw == 0)
        draw, prims = prepared.draws[0]
        screen = raster.to_screen(prims, *SIZE)
        var = raster.interpolate(prims, screen, fragments.triangle[where], fragments.bary[where])
        got[builtin] = (where, var, draw.providers, prepared.frame, draw.material, prims, screen)
        tri, bary = fragments.triangle[where], fragments.bary[where]
    where, var, get, frame, material, prims, screen = got["NormalMapped"]
    w, h = SIZE
    f = types.SimpleNamespace(
        where=where, P=var[:, 0:3], N=var[:, 3:6], UV=var[:, 6:8], frame=frame,
        cam=frame.camera_position, material=material,
        environment=got["ReflectionMap"][2]["environment"],
        coord=np.stack([where % w + 0.5, h - where // w - 0.5], -1),
    )  # fmt: skip
    f.vertex_normals = prims.varyings[:, 3:6]
    f.interpolate = lambda values: raster.interpolate(
        dataclasses.replace(prims, varyings=values), screen, tri, bary)  # fmt: skip
    f.diffuse, f.specular, f.normal = (get[s](f.UV) for s in ("diffuse", "specular", "normal"))
    # away from the silhouette: the 3x3 neighbourhood is all sphere
    covered = np.zeros(w * h, bool)
    covered[where] = True
    grid = np.pad(covered.reshape(h, w), 1)
    inner = np.ones((h, w), bool)
    for dy in range(3):
        for dx in range(3):
            inner &= grid[dy : dy + h, dx : dx + w]
    f.inner = inner.ravel()[where]
    return f


def check_against_twin(name: str, image: np.ndarray) -> None:
    """The glsl backend's render of a valid program against its numpy twin, on every pixel of
    the sphere away from its silhouette (the twin reads textures through lavapipe's 8-bit
    filter, as the render does)."""
    f = _fragments()
    want = TWINS[name](f)
    got = image.reshape(-1, 4)[f.where].astype(np.float64)
    keep = f.inner & (f.UV[:, 0] >= 0.03 if name == "builtins_frag" else f.inner)
    assert keep.sum() > 20
    err = np.abs(got - want)[keep].max()
    # float32 arithmetic (measured ≤ 4e-6); scalar_gentype sums 30 built-ins, each within
    # Vulkan's 2^-11 absolute precision for sin, cos & co. (measured 2.7e-4)
    bound = 2e-3 if name == "scalar_gentype" else 2e-5
    assert err < bound, f"{name}: the render differs from its numpy twin by {err:.3g}"


@pytest.mark.parametrize("name", PROGRAMS)
def test_translator_agrees_with_glslang(gpu, name, tmp_path, monkeypatch):
    ok, reference_error = glslang_verdict(name)
    assert ok == label(name), f"glslangValidator says {reference_error}, unlike the label"
    monkeypatch.setenv("A4WGPU_GLSLANG", "0")  # the translator and naga alone
    if ok:
        with warnings.catch_warnings(record=True) as warned:
            warnings.simplefilter("always")
            image = render_program(name, tmp_path)
        frag = f"{tmp_path / 'Prog.frag'}:"
        said = [str(w.message).removeprefix(frag) for w in warned if w.category is A4Warning]
        assert said == UNSET.get(name, []), said  # a valid program draws without a warning
        assert np.isfinite(image).all()
        if name not in WITHOUT_TWIN:
            check_against_twin(name, image)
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


def test_sem_comments_bind_what_the_framework_names_bind(gpu, tmp_path, monkeypatch):
    """sem_names' attributes, bound by their ``// Sem`` comments, are fed exactly what the
    framework's own names (vPosition, vNormal, vUV, vTangent, vBitangent) are: the renders are
    equal bit for bit, and the normal map's tangent frame shows (not one flat shade)."""
    monkeypatch.setenv("A4WGPU_GLSLANG", "0")
    by_sem = render_program("sem_names", tmp_path)
    vert = (CORPUS / "sem_names.vert").read_text()
    for ours, framework in (("inPos", "vPosition"), ("inNormal", "vNormal"), ("inTex", "vUV"),
                            ("inTan", "vTangent"), ("inBitan", "vBitangent")):  # fmt: skip
        vert = re.sub(rf"\b{ours}\b", framework, vert)
    vert = re.sub(r"//\s*sem\s*\(.*?\)", "", vert, flags=re.IGNORECASE)
    assert not re.search(r"//\s*sem\s*\(", vert, re.IGNORECASE) and "inTan" not in vert
    named = tmp_path / "named"
    named.mkdir()
    (named / "Prog.vert").write_text(vert)
    shutil.copy(CORPUS / "sem_names.frag", named / "Prog.frag")
    (named / "scene.xml").write_text(SCENE.format(name="Prog"))
    from a4wgpu.api import render

    by_name = render(load_scene(named / "scene.xml"), SIZE, backend="glsl",
                     target_format="rgba32float")  # fmt: skip
    lit = by_sem[..., 0] > 0  # the sphere, on the black background
    assert lit.sum() > 0.1 * lit.size and np.ptp(by_sem[lit][:, 0]) > 0.3
    np.testing.assert_array_equal(by_sem, by_name)


def test_vertex_lod_lookup_displaces_the_sphere_by_the_red_channel(gpu, tmp_path, monkeypatch):
    """lod_vertex moves each vertex of the unit sphere out along its normal by 0.3
    (dispMagnitude's default) times the normal map's red channel there, read with texture2DLod
    in the vertex stage: the silhouette's radius on screen lies between those of the spheres of
    radius 1 + 0.3·min(red) and 1 + 0.3·max(red), and is on average the median red's (a lookup
    that read nothing, or the blue channel, 1 where the map is flat, would fail; green, 0.5
    there like red, would not: the bumps' two channels differ only in direction)."""
    from a4wgpu.api import render
    from a4wgpu.resources.loader import ResourceCache

    monkeypatch.setenv("A4WGPU_GLSLANG", "0")
    size = 96  # square, so that the perspective's 0.02 x 0.02 window gives square pixels
    radii = {}
    for name in ("lod_vertex", "base"):
        folder = tmp_path / name
        folder.mkdir()
        shutil.copy(stages(name)["vertex"], folder / "Prog.vert")
        # white where the sphere is drawn, on the black background
        white = "#version 120\nvoid main() { gl_FragColor = vec4(1.0); }\n"
        (folder / "Prog.frag").write_text(white)
        (folder / "scene.xml").write_text(SCENE.format(name="Prog"))
        scene = load_scene(folder / "scene.xml")
        image = render(scene, (size, size), backend="glsl", target_format="rgba32float")
        radii[name] = math.sqrt((image[..., 0] > 0.5).sum() / math.pi)  # of the covered disc
    red = ResourceCache().texture(scene.textures["NormalMapped"])[..., 0] / 255.0

    def on_screen(radius: float) -> float:
        # the camera 3 units from the centre; the near plane's half-width 0.01 at 0.02: the
        # silhouette's half-angle asin(r/3), tan(.) / 0.5 of the half image
        return math.tan(math.asin(radius / 3.0)) / 0.5 * size / 2

    low, high = on_screen(1 + 0.3 * red.min()), on_screen(1 + 0.3 * red.max())
    assert low - 1 < radii["lod_vertex"] < high + 1, (low, radii, high)
    assert abs(radii["base"] - on_screen(1.0)) < 1, radii  # the measure itself, undisplaced
    # The map is flat (red 0.5) but for its bumps, which lean both ways: on average the rim
    # is the sphere displaced by the median red (6 px beyond the undisplaced one).
    assert abs(radii["lod_vertex"] - on_screen(1 + 0.3 * np.median(red))) < 1, radii
