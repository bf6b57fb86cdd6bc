"""Property-based fuzzing: the scene parser, the OBJ loader and the GLSL translator.

Whatever the input, each either loads or raises the package's own ``A4Error`` — never another
exception, a hang (a 20 s alarm per example) or a crash of the process.  Structured inputs are
built from each format's vocabulary (so they get past the first check and reach deep code);
raw ones are byte or token mutations of real files (the bundled scenes, the corpus, the GLSL
reference shaders).

The suite runs a small, derandomized number of examples (seconds in all).  For a long run::

    A4WGPU_FUZZ_EXAMPLES=20000 .venv/bin/python -m pytest -q tests/test_fuzz.py

gives each test that many random examples (and prints the statistics with
``--hypothesis-show-statistics``).
"""

from __future__ import annotations

import contextlib
import os
import re
import signal
import tempfile
import warnings
from contextlib import contextmanager
from pathlib import Path
from xml.sax.saxutils import escape, quoteattr

import numpy as np
import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st
from hypothesis.errors import InvalidArgument

from a4wgpu.backends.glsl import naga_error
from a4wgpu.errors import A4Error, A4Warning, ShaderError
from a4wgpu.resources.loader import register_all
from a4wgpu.resources.obj import load_obj
from a4wgpu.resources.registry import CUBEMAPS, MESHES, TEXTURES
from a4wgpu.scene.model import SHADERS
from a4wgpu.scene.parser import load_scene
from a4wgpu.shaders import interface
from a4wgpu.shaders.glsl import Source, translate_program, translate_stage
from a4wgpu.shaders.providers import called_providers
from a4wgpu.shaders.variants import BASE_ATTRIBUTES, Variant

register_all()  # every generator module imported: the registries below are complete
ROOT = Path(__file__).resolve().parents[1]
CORPUS = ROOT / "tests" / "corpus"
LONG_RUN = int(os.environ.get("A4WGPU_FUZZ_EXAMPLES", "0") or 0)
HANG_SECONDS = 20


def fuzz(examples: int):
    """Hypothesis settings: ``examples`` in the suite (derandomized), or the long run's count."""
    return settings(
        max_examples=LONG_RUN or examples,
        derandomize=not LONG_RUN,
        deadline=None,  # hangs are caught by no_hang(); a slow loaded machine is no failure
        database=None if not LONG_RUN else settings.default.database,
        suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
    )


class Hang(Exception):
    pass


@contextmanager
def no_hang(seconds: int = HANG_SECONDS):
    """Fail an example that runs longer than ``seconds`` (a hang), via SIGALRM."""

    def alarm(signum, frame):
        raise Hang(f"no answer after {seconds} s")

    previous = signal.signal(signal.SIGALRM, alarm)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


def loads_or_a4error(fn, *args, **kwargs):
    """Run ``fn``; return its result, or None when it raised A4Error (the only allowed error)."""
    with no_hang():
        try:
            result = fn(*args, **kwargs)
        except A4Error as exc:
            assert str(exc).strip(), "an A4Error must say something"
            assert "Traceback" not in str(exc)
            # For --hypothesis-show-statistics: which errors the inputs reached.
            _event("A4Error: " + re.sub(r"'[^']*'|\d+", "…", exc.detail)[:50])
            return None
    _event("loaded")
    return result


def _event(text: str) -> None:
    with contextlib.suppress(InvalidArgument):  # outside a hypothesis test: nothing to record
        event(text)


@pytest.fixture(scope="module")
def workdir():
    with tempfile.TemporaryDirectory(prefix="a4wgpu-fuzz-") as d:
        yield Path(d)


# --- numbers and words every format shares -----------------------------------------------------

SPECIAL_NUMBERS = ["nan", "NaN", "inf", "-inf", "1e400", "1e39", "-1e39", "3.4e38", "1e-320",
                   "-0", "0x10", "1,5", "+", "-", ".", "1e", "", "1_0", "٣", "1.0f"]  # fmt: skip
number = st.one_of(
    st.integers(-(2**40), 2**40).map(str),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.floats(-1e3, 1e3, allow_nan=False).map(lambda x: f"{x:.4g}"),
    st.sampled_from(SPECIAL_NUMBERS),
)
numbers = st.lists(number, max_size=17).map(" ".join)


# --- scene XML ----------------------------------------------------------------------------------

TOP = ("texture", "cubemap", "mesh", "material", "object", "background")
_INNER = (
    "name data file generator type diffuse normal specular color texture shininess roughness "
    "dispMagnitude normalSpace displacedNormals mesh material parent translation scale rotation "
    "matrix zPlanes perspective orthographic exposure intensity isAmbient genOptions divLatitude "
    "divLongitude size seed resolution bumpRadius innerRadius divisions height space strength "
    "light scene"
)
INNER = tuple(_INNER.split())
TYPES = [
    *("SceneObject", "SceneCamera", "SceneLight", "cs4620.scene.SceneCamera", "Bogus", ""),
    *MESHES.names(), *TEXTURES.names(), *CUBEMAPS.names(),
    "cs4620.mesh.gen.MeshGenSphere", "a4wgpu.TexGenUVGrid",
]  # fmt: skip
NAMES = ["A", "B", "Cam", "Sphere", "Cube", "Teapot", "Generic", "Checker Board", "UV", "M", "T",
         "", " ", "x" * 300, "../../etc/passwd", "/dev/zero", "."]  # fmt: skip
XML_TEXT = st.characters(codec="utf-8", exclude_categories=["Cs", "Cc"])
words = st.one_of(
    st.sampled_from(NAMES),
    st.sampled_from([*SHADERS, "true", "false", "object", "tangent", "sphere", *TYPES]),
    st.text(XML_TEXT, max_size=20),
)
text = st.one_of(numbers, words)


def _element(tag: str, attrs: dict[str, str], body: str, children: list[str]) -> str:
    attr = "".join(f" {k}={quoteattr(v)}" for k, v in attrs.items())
    return f"<{tag}{attr}>{escape(body)}{''.join(children)}</{tag}>"


type_attr = st.dictionaries(st.just("type"), st.sampled_from(TYPES), max_size=1)
tree = st.recursive(
    st.builds(_element, st.sampled_from(INNER), type_attr, text, st.just([])),
    lambda kids: st.builds(
        _element, st.sampled_from(INNER), type_attr, st.just(""), st.lists(kids, max_size=4)
    ),
    max_leaves=12,
)


small_int = st.one_of(st.integers(-2, 80), st.integers(-(2**40), 2**40)).map(str)
PARAMS = ("divLatitude", "divLongitude", "innerRadius", "divisions", "size", "seed",
          "resolution", "bumpRadius", "height", "space", "strength")  # fmt: skip


def _leaf(tag: str, body: str) -> str:
    return _element(tag, {}, body, [])


def often(draw, likely, rarely, odds: int = 8):
    """``likely`` (a strategy) most of the time, ``rarely`` one time in ``odds``."""
    return draw(rarely if draw(st.integers(0, odds - 1)) == 0 else likely)


GOOD_NAMES = st.sampled_from(["A", "B", "M", "T", "Sphere", "Cube", "Generic", "Checker Board"])
name_text = st.one_of(GOOD_NAMES, GOOD_NAMES, GOOD_NAMES, st.sampled_from(NAMES))


def vector(n: int):
    good = st.lists(st.floats(-5, 5).map(lambda x: f"{x:.3g}"), min_size=n, max_size=n)
    return st.one_of(*[good.map(" ".join)] * 9, numbers)


@st.composite
def generator(draw, registry) -> str:
    kind = often(draw, st.sampled_from(registry.names()), st.sampled_from(TYPES), 20)
    gen = registry.get(kind)
    own = [p.name for p in gen.params] if gen is not None else []
    names = st.one_of(*[st.sampled_from(own)] * 7, st.sampled_from(PARAMS)) if own else (
        st.sampled_from(PARAMS))  # fmt: skip
    most = 3 if own else often(draw, st.just(0), st.just(1))
    params = [
        _leaf(p, often(draw, st.integers(1, 48).map(str), st.one_of(small_int, number, words)))
        for p in draw(st.lists(names, max_size=most, unique=True))
    ]
    return _element("generator", {"type": kind}, "", params)


@st.composite
def plausible_data(draw, kind: str) -> tuple[dict[str, str], list[str]]:
    """The attributes and children of a ``<data>`` that is right in shape for ``kind``."""
    if kind in ("texture", "cubemap", "mesh"):
        registry = {"texture": TEXTURES, "cubemap": CUBEMAPS, "mesh": MESHES}[kind]
        if draw(st.integers(0, 4)) == 0:
            files = st.sampled_from(["good.png", "meshes/face_1.obj", "cubes/mixed_channels"])
            return {}, [_leaf("file", often(draw, files, st.sampled_from(NAMES)))]
        return {}, [draw(generator(registry))]
    if kind == "material":
        children = [_leaf("type", draw(st.sampled_from([*SHADERS, "Glass", ""])))]
        for slot in draw(st.lists(st.sampled_from(["diffuse", "normal", "specular"]), max_size=3)):
            if draw(st.booleans()):
                inner = _leaf("color", often(draw, st.just("255 0 0 255"), numbers, 3))
            else:
                inner = _leaf("texture", draw(name_text))
            children.append(_element(slot, {}, "", [inner]))
        for tag in draw(st.lists(st.sampled_from(
            ["shininess", "roughness", "dispMagnitude", "normalSpace", "displacedNormals"]
        ), max_size=3)):  # fmt: skip
            value = {
                "normalSpace": st.sampled_from(["object", "tangent"]),
                "displacedNormals": st.sampled_from(["true", "false"]),
            }.get(tag, vector(1))
            children.append(_leaf(tag, often(draw, value, text, 4)))
        return {}, children
    # an object: a camera, a light or a plain object
    kind_attr = often(
        draw, st.sampled_from(["SceneObject", "SceneCamera", "SceneLight"]), st.sampled_from(TYPES)
    )
    tags = ["mesh", "material", "parent", "translation", "scale", "rotation", "matrix"]
    if kind_attr == "SceneCamera":
        tags += ["zPlanes", "perspective", "orthographic", "exposure"]
    if kind_attr == "SceneLight":
        tags += ["intensity", "isAmbient"]
    arity = {"matrix": 16, "zPlanes": 2, "perspective": 2, "orthographic": 2, "exposure": 1}
    children = []
    for tag in draw(st.lists(st.sampled_from(tags), max_size=5)):
        if tag in ("mesh", "material", "parent"):
            body = draw(name_text)
        elif tag == "isAmbient":
            body = often(draw, st.sampled_from(["true", "false"]), text)
        else:
            body = often(draw, vector(arity.get(tag, 3)), st.sampled_from(["0 0 0", "1e30 1 1"]))
        children.append(_leaf(tag, body))
    return {"type": kind_attr}, children


@st.composite
def resource(draw) -> str:
    """``<kind><name>N</name><data …>…</data></kind>``: mostly right in shape (to reach the
    deep checks), sometimes random trees, sometimes with an extra random child."""
    if draw(st.integers(0, 29)) == 0:
        return draw(tree)
    kind = draw(st.sampled_from(TOP))
    if kind == "background":
        return _leaf("background", draw(vector(3)))
    name = _leaf("name", draw(name_text))
    attrs, children = draw(plausible_data(kind))
    if draw(st.integers(0, 19)) == 0:
        children.insert(draw(st.integers(0, len(children))), draw(tree))
    parts = [name, _element("data", attrs, "", children)]
    if draw(st.integers(0, 19)) == 0:
        parts.reverse()
    return _element(kind, {}, "", parts)


CAMERA = '<object><name>Cam</name><data type="SceneCamera"><translation>0 0 5</translation></data></object>'  # noqa: E501


@st.composite
def scene_xml(draw) -> str:
    body = draw(st.lists(resource(), max_size=6))
    if draw(st.integers(0, 5)):
        body.insert(draw(st.integers(0, len(body))), CAMERA)
    return "<scene>" + "\n".join(body) + "</scene>"


def check_scene(path: Path, **kwargs) -> None:
    kwargs.setdefault("asset_path", [CORPUS / "images", CORPUS])
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        scene = loads_or_a4error(load_scene, path, **kwargs)
    if scene is None:
        return
    # a scene's warnings reach API users as A4Warnings, one per entry of scene.warnings
    assert all(issubclass(w.category, A4Warning) for w in caught), caught
    assert [str(w.message) for w in caught] == [f"{path}: {w}" for w in scene.warnings]
    # What a renderer computes first, on the CPU, must work for every scene that loaded.
    with no_hang():
        frame = interface.frame_values(scene, 8, 6)
        interface.pack_frame(frame)
        for obj in scene.drawables():
            interface.pack_object(obj)
            interface.pack_material(scene.material_of(obj))
            assert obj.mesh in scene.meshes


@fuzz(examples=150)
@given(scene_xml())
def test_scene_parser_structured(workdir, xml):
    path = workdir / "fuzz.xml"
    path.write_text(xml, encoding="utf-8")
    check_scene(path)


SCENE_SEEDS = sorted(
    [*ROOT.glob("scenes/*.xml"), *ROOT.glob("scenes/stress/*.xml"), *CORPUS.glob("scenes/*.xml")]
)


@st.composite
def mutated(draw, seeds: list[bytes], vocabulary: list[bytes]) -> bytes:
    """A seed file with a few byte-level edits: flip, insert (random or vocabulary), delete,
    duplicate a span, truncate."""
    data = bytearray(draw(st.sampled_from(seeds)))
    for _ in range(draw(st.integers(1, 8))):
        op = draw(st.sampled_from(["flip", "insert", "word", "delete", "dup", "truncate"]))
        at = draw(st.integers(0, len(data)))
        if op == "flip" and at < len(data):
            data[at] = draw(st.integers(0, 255))
        elif op == "insert":
            data[at:at] = draw(st.binary(max_size=8))
        elif op == "word":
            data[at:at] = draw(st.sampled_from(vocabulary))
        elif op == "delete":
            del data[at : at + draw(st.integers(1, 64))]
        elif op == "dup":
            data[at:at] = data[at : at + draw(st.integers(1, 64))]
        elif op == "truncate":
            del data[at:]
    return bytes(data)


XML_WORDS = [w.encode() for w in (
    "<", ">", "</", "/>", "&", "&amp;", "&#0;", "&#xD800;", "<!DOCTYPE scene>", "<?xml?>",
    "<![CDATA[", "]]>", "<!--", "-->", '"', "'", " type=\"SceneLight\"", "<object>",
    "<data>", "</data>", "<name>", "</name>", "nan", "1e400", "-1", "\x00", "\r\n", "\xef\xbb\xbf",
)]  # fmt: skip


@fuzz(examples=150)
@given(mutated([p.read_bytes() for p in SCENE_SEEDS], XML_WORDS))
def test_scene_parser_mutated_bytes(workdir, data):
    path = workdir / "mutated.xml"
    path.write_bytes(data)
    # Relative files of the seeds (stress/degenerate.obj …) resolve through the asset path.
    check_scene(path, asset_path=[ROOT / "scenes", ROOT / "scenes" / "stress", CORPUS])


# --- OBJ ----------------------------------------------------------------------------------------


@st.composite
def face_vertex(draw, n: int) -> str:
    """One ``f`` token; indices mostly in 1..n or -n..-1, now and then anything."""
    good = st.one_of(st.integers(1, max(n, 1)), st.integers(-max(n, 1), -1))
    odd = st.one_of(st.integers(-6, 12), st.integers(-(2**63), 2**63 - 1), st.just(0))
    v, t, nn = (str(often(draw, good, odd, 40)) for _ in range(3))
    form = often(draw, st.sampled_from(["v", "v/t", "v//n", "v/t/n"]), st.just("odd"), 60)
    if form == "odd":
        return draw(st.sampled_from(["", "/", "//", "1/", "/1", "1/2/3/4", "a", "1//", "-", "1.5"]))
    return form.replace("v", v).replace("t", t).replace("n", nn)


OTHER_OBJ_LINES = ["o obj", "g group", "s off", "usemtl m", "mtllib a.mtl", "# comment f 1 2 3",
                   "", "l 1 2", "p 1", "vp 0.5", "f"]  # fmt: skip
good_coord = st.floats(-10, 10).map(lambda x: f"{x:.3g}")


@st.composite
def obj_line(draw, n: int) -> str:
    kind = draw(st.sampled_from(["v", "vt", "vn", "f", "f", "f", "other"]))
    if kind in ("v", "vt", "vn"):
        count = {"v": 3, "vn": 3, "vt": 2}[kind]
        count = often(draw, st.just(count), st.integers(0, 5), 20)
        nums = [often(draw, good_coord, number, 30) for _ in range(count)]
        line = " ".join([kind, *nums])
    elif kind == "f":
        size = often(draw, st.integers(3, 6), st.integers(0, 8), 20)
        line = " ".join(["f", *(draw(face_vertex(n)) for _ in range(size))])
    else:
        line = often(draw, st.sampled_from(OTHER_OBJ_LINES), st.text(max_size=30), 4)
    indent = often(draw, st.just(""), st.sampled_from([" ", "\t", "  "]), 20)
    return indent + line


@st.composite
def obj_text(draw) -> bytes:
    # Vertices first, so that most faces have something to refer to.
    n = draw(st.integers(0, 8))
    points = draw(st.lists(st.tuples(*[st.integers(-3, 3)] * 3), min_size=n, max_size=n))
    lines = [f"v {x} {y} {z}" for x, y, z in points]
    if draw(st.booleans()):  # texture coordinates and normals for v/t/n faces
        lines += [f"vt {x / 3:g} {y / 3:g}" for x, y, _ in points]
        lines += [f"vn {x} {y} {z}" for x, y, z in points]
    lines += draw(st.lists(obj_line(n), max_size=20))
    if draw(st.integers(0, 7)):  # a face last, so that most files have one
        lines.append("f " + " ".join(draw(face_vertex(n)) for _ in range(3)))
    end = draw(st.sampled_from(["\n", "\r\n", "\r"]))
    return (end.join(lines) + draw(st.sampled_from(["", end]))).encode("utf-8", "surrogatepass")


def check_obj(path: Path) -> None:
    mesh = loads_or_a4error(load_obj, path)
    if mesh is None:
        return
    n = mesh.vertex_count
    assert mesh.indices.dtype == np.uint32 and mesh.indices.shape[1] == 3
    assert mesh.triangle_count > 0 and int(mesh.indices.max()) < n
    for array in (mesh.positions, mesh.normals, mesh.uvs):
        assert array.dtype == np.float32 and len(array) == n
        assert np.isfinite(array).all()
    assert np.allclose(np.linalg.norm(mesh.normals, axis=1), 1.0, atol=1e-3)


@fuzz(examples=200)
@given(obj_text())
def test_obj_loader_structured(workdir, data):
    path = workdir / "fuzz.obj"
    path.write_bytes(data)
    check_obj(path)


OBJ_WORDS = [w.encode() for w in ("\nf ", "\nv ", "\nvt ", "\nvn ", " 1", " -1", " 0", "/",
                                  "//", " nan", " 1e39", "\n", "\r", "#", "\t", " ")]  # fmt: skip
OBJ_SEEDS = [p.read_bytes() for p in sorted(CORPUS.glob("meshes/*.obj"))] + [
    b"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n"
    b"f 1/1/1 2/2/1 3/3/1\nf 2//1 4//1 3//1\nf -3 -2 -1 1\n"
]


@fuzz(examples=200)
@given(mutated(OBJ_SEEDS, OBJ_WORDS))
def test_obj_loader_mutated_bytes(workdir, data):
    path = workdir / "mutated.obj"
    path.write_bytes(data)
    check_obj(path)


# --- GLSL translator ----------------------------------------------------------------------------


SHADER_NAMES = [p.stem for p in sorted(ROOT.glob("glsl_ref/*.vert"))]
GLSL_PAIRS = [
    (p.read_text(), p.with_suffix(".frag").read_text())
    for p in sorted(ROOT.glob("glsl_ref/*.vert"))
]
GLSL_WORDS = [
    "#if TANGENTS\n", "#ifdef A\n", "#ifndef X\n", "#elif 1\n", "#else\n", "#endif\n",
    "#define A(x) x\n", "#define A A\n", "#undef A\n", "#version 120\n", "#version 450\n",
    "#extension GL_OES_standard_derivatives : enable\n", "#pragma optimize(on)\n", "#line 3\n",
    "#error stop\n", "#if defined(A) && (1/0)\n", "#if A\n", "#\n", "defined", "A", "A(1)",
    "{", "}", "(", ")", "[", "]", ";", ",", ".", "=", "+", "?", ":", "##", "/*", "*/", "//", "\\\n",
    '"', "'", "@", "$", "\n", " ", "uniform ", "varying ", "attribute ", "const ", "in ", "out ",
    "inout ", "centroid ", "invariant ", "highp ", "void ", "main", "main()", "float ", "int ",
    "bool ", "vec2 ", "vec3 ", "vec4 ", "mat3 ", "mat4 ", "sampler2D ", "samplerCube ",
    "struct S { float x; };", "float f();", "float f(float x) { return f(x); }",
    "texture2D(", "textureCube(", "texture2DLod(", "texture1D(", "ftransform()", "gl_FragColor",
    "gl_FragData[0]", "gl_Position", "gl_ModelViewMatrix", "gl_FragCoord", "discard;", "return;",
    "getDiffuseColor(vUV)", "getNormalColor(vUV)", "getEnvironmentColor(vec3(1.0))",
    "mWorld", "mViewProjection", "vPosition", "vUV", "texture", "sample", "0", "1.0", "1e40",
    "0x7fffffffffffffff", "16", "-1", "[16]", "[-1]", "[0]", "[1000000000]",
]  # fmt: skip
GLSL_TOKEN = re.compile(r"\s+|[A-Za-z_]\w*|\d+\.?\d*(?:[eE][+-]?\d+)?|.", re.S)


@st.composite
def mutated_glsl(draw) -> tuple[str, str, frozenset[str]]:
    """A reference vertex/fragment pair with token-level edits in one or both stages."""
    vert, frag = draw(st.sampled_from(GLSL_PAIRS))
    stages = [vert, frag]
    for _ in range(draw(st.integers(1, 6))):
        k = draw(st.integers(0, 1))
        tokens = GLSL_TOKEN.findall(stages[k])
        op = draw(st.sampled_from(["delete", "insert", "insert", "dup", "swap", "char"]))
        at = draw(st.integers(0, len(tokens)))
        if op == "delete":
            del tokens[at : at + draw(st.integers(1, 8))]
        elif op == "insert":
            tokens[at:at] = [draw(st.sampled_from(GLSL_WORDS))]
        elif op == "dup":
            tokens[at:at] = tokens[at : at + draw(st.integers(1, 30))]
        elif op == "swap" and tokens:
            j = draw(st.integers(0, len(tokens) - 1))
            at = min(at, len(tokens) - 1)
            tokens[at], tokens[j] = tokens[j], tokens[at]
        elif op == "char":
            tokens[at:at] = [draw(st.text(max_size=3))]
        stages[k] = "".join(tokens)
    flags = frozenset(draw(st.sets(st.sampled_from(["TANGENTS", "DISPLACED_NORMALS", "X"]))))
    return stages[0], stages[1], flags


def compiles_in_naga_or_mapped_error(device, translation) -> bool:
    """Hand each translated stage to naga: it compiles, or naga's refusal becomes a located
    ShaderError in the user's file (never another exception, never a crash)."""
    compiled = True
    for tr in translation:
        assert tr.text.startswith("#version 450")
        try:
            device.create_shader_module(label=f"glsl {tr.stage[:4]}", code=tr.text)
        except Exception as exc:  # wgpu's GPUValidationError: mapped back to the 1.20 file
            err = naga_error(tr, str(exc))
            assert isinstance(err, ShaderError) and err.file in ("fuzz.vert", "fuzz.frag")
            assert "naga rejected the translated" in str(err), str(err)
            compiled = False
    _event("naga: compiled" if compiled else "naga: refused, mapped")
    return compiled


@fuzz(examples=120)
@given(mutated_glsl(), st.data())
def test_glsl_translator_mutated(gpu, shaders, data):
    vert, frag, flags = shaders
    slots = called_providers(vert + "\n" + frag)
    kind = st.sampled_from(["texture", "constant"])
    kinds = {s: "cube" if s == "environment" else data.draw(kind) for s in slots}
    if data.draw(st.integers(0, 9)) == 0 and slots:  # now and then the variant lacks one
        kinds.pop(slots[0])
    providers = tuple(kinds.items())
    attributes = Variant("fuzz", "glsl", providers, flags).attributes
    opts = {"attributes": attributes, "providers": providers, "flags": flags}
    result = loads_or_a4error(
        translate_program, Source("fuzz.vert", vert), Source("fuzz.frag", frag), **opts
    )
    if result is not None:
        compiles_in_naga_or_mapped_error(gpu.device, result)
    stage = data.draw(st.sampled_from(["vertex", "fragment"]))
    src = Source("fuzz." + stage[:4], vert if stage == "vertex" else frag)
    loads_or_a4error(translate_stage, src, stage, **opts)


# --- generators ---------------------------------------------------------------------------------

SMALL = {"size": 16, "divLatitude": 12, "divLongitude": 12, "resolution": 16, "divisions": 3}


@st.composite
def generator_call(draw):
    """A registered generator with parameters anywhere in their declared ranges (sizes kept
    small, so that each example builds in milliseconds)."""
    registry = draw(st.sampled_from([MESHES, TEXTURES, CUBEMAPS]))
    gen = registry.get(draw(st.sampled_from(registry.names())))
    params = {}
    for p in gen.params:
        if not draw(st.integers(0, 3)):
            continue  # the default
        lo, hi = p.min, p.max
        if p.kind is int:
            hi = min(hi if hi is not None else 2**31, SMALL.get(p.name, 2**31))
            params[p.name] = draw(st.integers(int(lo if lo is not None else -(2**31)), int(hi)))
        elif p.kind is float:
            params[p.name] = draw(st.floats(lo, hi, allow_nan=False, allow_infinity=False))
        elif p.kind is bool:
            params[p.name] = draw(st.booleans())
        else:
            params[p.name] = draw(st.one_of(st.sampled_from([*TYPES, "sphere", "tangent"]), text))
    return registry, gen, params


@fuzz(examples=60)
@given(generator_call())
def test_generators_in_range(call):
    registry, gen, params = call
    result = loads_or_a4error(gen, **params)
    if result is None:
        return
    if registry is MESHES:
        assert int(result.indices.max()) < result.vertex_count
        for array in (result.positions, result.normals, result.uvs):
            assert np.isfinite(array).all()
    else:
        assert result.dtype == np.uint8 and result.shape[-1] == 4


@pytest.mark.parametrize("size", ["016", "020", "0x10", "1.5", "09"])
def test_glsl_array_size_literals(size):
    """Found by the long fuzz run: ``lightIntensity[016]`` (GLSL octal) raised ValueError."""
    vert, frag = GLSL_PAIRS[SHADER_NAMES.index("Phong")]
    assert "[16]" in frag
    frag = frag.replace("[16]", f"[{size}]")
    result = loads_or_a4error(
        translate_program, Source("Phong.vert", vert), Source("Phong.frag", frag),
        attributes=BASE_ATTRIBUTES, providers=(("diffuse", "constant"), ("specular", "constant")),
    )  # fmt: skip
    assert (result is not None) == (size in ("020", "0x10"))  # 16 in octal and in hex
