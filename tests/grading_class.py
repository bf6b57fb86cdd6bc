"""A synthetic class for ``a4wgpu grade``: one submission per behaviour a grader meets, with the
verdict each must get on TestSceneCookTorrance (which draws CookTorrance and Phong) and
TestSceneNormalMapped (NormalMapped), graded with the handout's object-space normal maps."""

from __future__ import annotations

import os
from pathlib import Path

from a4wgpu.grading.mistakes import mistakes_of
from a4wgpu.grading.mutants import resolve_flags

ROOT = Path(__file__).resolve().parents[1]
REF = ROOT / "glsl_ref"
STUDENT = ROOT / "tests" / "students" / "ambient_per_light"
MAIN_CALL = "gl_FragColor = vec4(exposure * color, 1.0);"
#: frank's shader names this; tests/fault_injection/sitecustomize.py crashes naga's process on it.
CRASH_MARKER = "frankCrashesTheCompiler"
FAULT_INJECTION = {
    "PYTHONPATH": os.pathsep.join(
        filter(None, [str(ROOT / "tests" / "fault_injection"), os.environ.get("PYTHONPATH")])
    ),
    "A4WGPU_TEST_CRASH": CRASH_MARKER,
}


def _ref(shader: str, ext: str) -> str:
    return (REF / f"{shader}.{ext}").read_text()


def _put(folder: Path, name: str, text: str | bytes) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / name
    path.write_bytes(text if isinstance(text, bytes) else text.encode())
    return path


def _ct_with(body: str) -> str:
    frag = _ref("CookTorrance", "frag")
    assert MAIN_CALL in frag
    return frag.replace(MAIN_CALL, body + "\n    " + MAIN_CALL)


# The line of carol's error: the last line of the fragment shader's main, a vec4 * vec3.
CAROL_FRAG = _ref("CookTorrance", "frag").replace(
    MAIN_CALL, "gl_FragColor = vec4(exposure * color, 1.0) * color;"
)
CAROL_LINE = CAROL_FRAG.splitlines().index(
    "    gl_FragColor = vec4(exposure * color, 1.0) * color;"
) + 1  # fmt: skip

# the loop of the issue, at the top of a correct main: lavapipe alone would stop it after
# 65,535 iterations and draw the right picture
WHILE_LOOP = "float k = 0.0;\n    while (k >= 0.0) k += 1.0;"


def tangent_space(ext: str) -> str:
    """The reference NormalMapped as a correct tangent-space submission (no #ifdef)."""
    return resolve_flags(_ref("NormalMapped", ext), frozenset({"TANGENTS"}))


def slip(shader: str, name: str) -> tuple[str, str]:
    """(vert, frag) of the catalogued mistake ``name`` of ``shader``."""
    m = next(m for m in mistakes_of(shader) if m.name == name)
    return m.vert, m.frag


EXPECTED = {  # (submission, shader) → the verdict of that submission × shader
    ("alice_correct", "CookTorrance"): "ok",
    ("alice_correct", "Phong"): "ok",
    ("bob_ambient_per_light", "CookTorrance"): "differs",
    ("carol_type_error", "CookTorrance"): "does not compile",
    # loops that never end: the watchdog stops them and says so
    ("dave_endless_loop", "CookTorrance"): "loop did not end",
    ("walt_while_loop", "CookTorrance"): "loop did not end",
    ("olga_object_space", "NormalMapped"): "ok",
    ("tom_tangent_space", "NormalMapped"): "tangent-space normals",
    ("sam_no_exposure", "CookTorrance"): "differs",
    ("erin_huge_array", "CookTorrance"): "timed out",  # a 10⁶-element array: lavapipe spins
    ("frank_crash", "CookTorrance"): "crashed",  # tests/fault_injection: SIGSEGV in naga
    ("heidi_links", "CookTorrance"): "does not compile",  # .vert links outside
    ("ivan_latin1", "CookTorrance"): "does not compile",  # not UTF-8
    ("kate_100mb", "Phong"): "does not compile",  # a 100 MB .frag is never read
}
SUMMARIES = {  # what the report says of the slips
    ("bob_ambient_per_light", "CookTorrance"): "differs: ambient added once per light — "
    "matches exactly",
    ("sam_no_exposure", "CookTorrance"): "differs: exposure not applied — matches exactly",
}


def build_class(root: Path, outside: Path) -> Path:
    """Write the class under ``root`` (files a hostile submission points at under ``outside``)."""
    for shader in ("CookTorrance", "Phong", "Environment"):
        for ext in ("vert", "frag"):
            _put(root / "alice_correct", f"{shader}.{ext}", _ref(shader, ext))
    for ext in ("vert", "frag"):
        _put(root / "bob_ambient_per_light" / "src", f"CookTorrance.{ext}",
             (STUDENT / f"CookTorrance.{ext}").read_text())  # fmt: skip
    _put(root / "carol_type_error", "CookTorrance.vert", _ref("CookTorrance", "vert"))
    _put(root / "carol_type_error", "CookTorrance.frag", CAROL_FRAG)
    # the classic slip: the loop counter never incremented
    loop = "for (int i = 0; i < numLights; ) { color += kd * 0.001; }"
    _put(root / "dave_endless_loop", "CookTorrance.vert", _ref("CookTorrance", "vert"))
    _put(root / "dave_endless_loop", "CookTorrance.frag", _ct_with(loop))
    _put(root / "walt_while_loop", "CookTorrance.vert", _ref("CookTorrance", "vert"))
    _put(root / "walt_while_loop", "CookTorrance.frag", _ref("CookTorrance", "frag").replace(
        "void main() {", "void main() {\n    " + WHILE_LOOP, 1))  # fmt: skip
    for ext in ("vert", "frag"):
        _put(root / "olga_object_space", f"NormalMapped.{ext}", _ref("NormalMapped", ext))
        _put(root / "tom_tangent_space", f"NormalMapped.{ext}", tangent_space(ext))
    for ext, text in zip(("vert", "frag"), slip("CookTorrance", "exposure not applied")):
        _put(root / "sam_no_exposure", f"CookTorrance.{ext}", text)
    huge = "float big[1000000];\n    big[numLights] = 1.0;\n    color += vec3(big[0]);"
    _put(root / "erin_huge_array", "CookTorrance.vert", _ref("CookTorrance", "vert"))
    _put(root / "erin_huge_array", "CookTorrance.frag", _ct_with(huge))
    crash = f"float {CRASH_MARKER} = 1.0;\n    color *= {CRASH_MARKER};"
    _put(root / "frank_crash", "CookTorrance.vert", _ref("CookTorrance", "vert"))
    _put(root / "frank_crash", "CookTorrance.frag", _ct_with(crash))
    _put(root / "grace_missing", "README.txt", "I could not get it to work, sorry\n")
    # links leading outside: a shader file, and a folder of shaders (never entered)
    secret = _put(outside, "secret.vert", _ref("CookTorrance", "vert"))
    for ext in ("vert", "frag"):
        _put(outside / "elsewhere", f"Environment.{ext}", _ref("Environment", ext))
    _put(root / "heidi_links", "CookTorrance.frag", _ref("CookTorrance", "frag"))
    os.symlink(secret, root / "heidi_links" / "CookTorrance.vert")
    os.symlink(outside / "elsewhere", root / "heidi_links" / "shaders")
    _put(root / "ivan_latin1", "CookTorrance.vert", _ref("CookTorrance", "vert"))
    latin1 = b"#version 120\n// r\xe9flexion sp\xe9culaire\n"
    _put(root / "ivan_latin1", "CookTorrance.frag", latin1 + _ref("CookTorrance", "frag").encode())
    _put(root / "kate_100mb", "Phong.vert", _ref("Phong", "vert"))
    with open(_put(root / "kate_100mb", "Phong.frag", b""), "wb") as f:
        f.truncate(100 * 1024 * 1024)  # 100 MB (sparse: cheap to make, as big to stat)
    os.symlink(outside, root / "mallory_folder_link")  # a whole submission that is a link
    os.mkdir(os.fsencode(root) + b"/nadia_latin1_\xe9")  # a folder name that is not UTF-8
    return root
