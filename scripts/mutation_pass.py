# ruff: noqa: E501  (the mutation table reads best one mutation per line)
"""The mutation pass: change one constant, sign or rule in each claim the suite holds (each
shading term in each backend — wgsl/, glsl_ref/, a4wgpu/backends/numpy/ — and the texture, LOD,
translator, grading and web-page rules that survived an earlier pass), one at a time; run the
tests that guard it; record the first test that fails; restore the file.  A mutation no test
catches is a missing test.

    .venv/bin/python scripts/mutation_pass.py            # all; writes docs/mutations.md
    .venv/bin/python scripts/mutation_pass.py -k exposure   # only those matching; no table

Each mutation names the test files (and optionally a ``-k`` selection) that guard it, run with
``-x``: a caught mutation stops at its first failing test, so the whole pass takes minutes.  A
mutation whose text is no longer in its file is reported as such and the pass goes on (exit 1);
tests/test_mutation_texts.py checks every text in the suite, so moving shader text breaks a fast
test, not this pass.  Snapshot tests (tests/snapshots/) would catch every edit of a shader's
text, so they are left out: a mutation counts as caught only by a test of rendered values.
"""

from __future__ import annotations

import argparse
import dataclasses
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TABLE = ROOT / "docs" / "mutations.md"
DESELECT = "not snapshot"

# The tests that hold the shading claims, in the order that fails a mutation soonest: the
# GLSL↔WGSL bit-for-bit cross-check first for the shaders, numpy↔WGSL first for numpy.
SHADER_TESTS = (
    "tests/test_glsl_reference.py",
    "tests/test_probes.py",
    "tests/test_render_pixels.py",
    "tests/test_mapping.py",
    "tests/test_numpy_backend.py",
    "tests/test_stability.py",
)
NUMPY_TESTS = (
    "tests/test_numpy_backend.py",
    "tests/test_probes.py",
    "tests/test_render_pixels.py",
    "tests/test_mapping.py",
    "tests/test_stability.py",
)


@dataclasses.dataclass(frozen=True)
class Mutation:
    """One change: occurrence ``nth`` (1-based) of ``old`` in ``file`` becomes ``new``; guarded
    by ``tests`` (``select``: a pytest -k expression within them)."""

    backend: str
    term: str
    file: str
    old: str
    new: str
    nth: int = 1
    tests: tuple[str, ...] = ()
    select: str = ""

    def guards(self) -> tuple[str, ...]:
        return self.tests or (NUMPY_TESTS if self.backend == N else SHADER_TESTS)


class TextNotFound(Exception):
    """A mutation's text is not (or no longer) where the mutation expects it."""


def _m(backend: str, term: str, file: str, old: str, new: str, nth: int = 1, **kw) -> Mutation:
    return Mutation(backend, term, file, old, new, nth, **kw)


W, G, N, X = "wgsl", "glsl", "numpy", "other"
LIGHT = "wgsl/chunks/lighting.wgsl"
SHADING = "a4wgpu/backends/numpy/shading.py"
STAGES = "a4wgpu/backends/numpy/stages.py"
MUTATIONS = [
    _m(*row)
    for row in [
    # --- WGSL
        (W, "Lambert diffuse sign", LIGHT, "max(dot(N, light.L), 0.0)", "max(-dot(N, light.L), 0.0)", 1),
        (W, "Blinn-Phong half vector", LIGHT, "half_vector(light.L, V)", "half_vector(light.L, -V)", 1),
        (W, "Blinn-Phong ambient sign", LIGHT, "sum + frame.ambientLightIntensity * kd", "sum - frame.ambientLightIntensity * kd", 1),
        (W, "1/r² attenuation", LIGHT, "frame.lightIntensity[i] / r2, lit", "frame.lightIntensity[i] / sqrt(r2), lit", 1),
        (W, "Blinn-Phong exponent", LIGHT, "specular_power(dot(N, H), shininess)", "specular_power(dot(N, H), shininess * 1.1)", 1),
        (W, "Fresnel F0", LIGHT, "const F0: f32 = 0.04;", "const F0: f32 = 0.05;", 1),
        (W, "Fresnel power", LIGHT, "(1.0 - F0) * x2 * x2 * x", "(1.0 - F0) * x2 * x2", 1),
        (W, "Beckmann exp sign", LIGHT, "exp(-tan2 / m2)", "exp(-tan2 / m2 * 1.1)", 2),  # 1: the UNGUARDED branch
        (W, "Beckmann cos⁴", LIGHT, "(m2 * c2 * c2)", "(m2 * c2)", 2),  # 1: the UNGUARDED branch
        (W, "G factor 2", LIGHT, "2.0 * n_dot_h * n_dot_v / vh", "1.0 * n_dot_h * n_dot_v / vh", 1),
        (W, "G light term", LIGHT, "2.0 * n_dot_h * n_dot_l / vh", "1.0 * n_dot_h * n_dot_l / vh", 1),
        (W, "Cook-Torrance π", LIGHT, "const PI: f32 = 3.141592653589793;", "const PI: f32 = 3.0;", 1),
        (W, "Cook-Torrance diffuse", LIGHT, "(kd + ks * specular)", "(0.9 * kd + ks * specular)", 1),
        (W, "Cook-Torrance ambient sign", LIGHT, "sum + frame.ambientLightIntensity * kd", "sum - frame.ambientLightIntensity * kd", 2),
        (W, "roughness floor", LIGHT, "const MIN_ROUGHNESS: f32 = 1e-3;", "const MIN_ROUGHNESS: f32 = 2e-3;", 1),
        (W, "exposure", "wgsl/chunks/fragment.wgsl", "frame.exposure * color", "(frame.exposure + 0.01) * color", 1),
        (W, "Ambient colour", "wgsl/Ambient.wgsl", "getDiffuseColor(varying_uv(v)).rgb, 1.0", "getDiffuseColor(varying_uv(v)).rgb * 0.99, 1.0", 1),
        (W, "mirror direction sign", "wgsl/chunks/math.wgsl", "2.0 * dot(N, V) * N - V", "2.0 * dot(N, V) * N + V", 1),
        (W, "sky-box direction sign", "wgsl/Environment.wgsl", "v.worldPos - frame.worldCam", "frame.worldCam - v.worldPos", 1),
        (W, "normal-map decode", "wgsl/NormalMapped.wgsl", "2.0 * getNormalColor(v.uv).rgb - 1.0", "2.0 * getNormalColor(v.uv).rgb - 0.9", 1),
        (W, "tangent-frame handedness", "wgsl/NormalMapped.wgsl", "cross(Nv, T) * v.worldTangent.w", "cross(T, Nv) * v.worldTangent.w", 1),
        (W, "displacement sign", "wgsl/DispMapped.wgsl", "in.vPosition.xyz + in.vNormal * height_at", "in.vPosition.xyz - in.vNormal * height_at", 2),
        (W, "displacement sign (DISPLACED_NORMALS)", "wgsl/DispMapped.wgsl", "in.vPosition.xyz + in.vNormal * height_at", "in.vPosition.xyz - in.vNormal * height_at", 1),
        (W, "displaced-normal gradient sign", "wgsl/DispMapped.wgsl", "height_gradient(uv) * material.dispMagnitude", "height_gradient(uv) * -material.dispMagnitude", 1),
    # --- GLSL 1.20 reference
        (G, "Lambert diffuse sign", "glsl_ref/Phong.frag", "max(dot(N, light.L), 0.0)", "max(-dot(N, light.L), 0.0)", 1),
        (G, "Blinn-Phong half vector", "glsl_ref/Phong.frag", "half_vector(light.L, V)", "half_vector(light.L, -V)", 1),
        (G, "Blinn-Phong ambient sign", "glsl_ref/Phong.frag", "sum + ambientLightIntensity * kd", "sum - ambientLightIntensity * kd", 1),
        (G, "1/r² attenuation", "glsl_ref/Phong.frag", "lightIntensity[i] / r2", "lightIntensity[i] / sqrt(r2)", 1),
        (G, "Blinn-Phong exponent", "glsl_ref/Phong.frag", "specular_power(dot(N, H), shininess)", "specular_power(dot(N, H), shininess * 1.1)", 1),
        (G, "exposure", "glsl_ref/Phong.frag", "vec4(exposure * color", "vec4((exposure + 0.01) * color", 1),
        (G, "Fresnel F0", "glsl_ref/CookTorrance.frag", "const float F0 = 0.04;", "const float F0 = 0.05;", 1),
        (G, "Fresnel power", "glsl_ref/CookTorrance.frag", "(1.0 - F0) * x2 * x2 * x", "(1.0 - F0) * x2 * x2", 1),
        (G, "Beckmann exp", "glsl_ref/CookTorrance.frag", "exp(-tan2 / m2)", "exp(-tan2 / m2 * 1.1)", 1),
        (G, "Beckmann cos⁴", "glsl_ref/CookTorrance.frag", "(m2 * c2 * c2)", "(m2 * c2)", 1),
        (G, "G factor 2", "glsl_ref/CookTorrance.frag", "2.0 * n_dot_h * n_dot_v / vh", "1.0 * n_dot_h * n_dot_v / vh", 1),
        (G, "Cook-Torrance π", "glsl_ref/CookTorrance.frag", "const float PI = 3.141592653589793;", "const float PI = 3.0;", 1),
        (G, "Cook-Torrance diffuse", "glsl_ref/CookTorrance.frag", "(kd + ks * specular)", "(0.9 * kd + ks * specular)", 1),
        (G, "roughness floor", "glsl_ref/CookTorrance.frag", "const float MIN_ROUGHNESS = 1e-3;", "const float MIN_ROUGHNESS = 2e-3;", 1),
        (G, "Ambient colour", "glsl_ref/Ambient.frag", "getDiffuseColor(uv).rgb, 1.0", "getDiffuseColor(uv).rgb * 0.99, 1.0", 1),
        (G, "mirror direction sign", "glsl_ref/ReflectionMap.frag", "2.0 * dot(N, V) * N - V", "2.0 * dot(N, V) * N + V", 1),
        (G, "sky-box direction sign", "glsl_ref/Environment.frag", "worldPos - worldCam", "worldCam - worldPos", 1),
        (G, "normal-map decode", "glsl_ref/NormalMapped.frag", "2.0 * getNormalColor(uv).rgb - 1.0", "2.0 * getNormalColor(uv).rgb - 0.9", 1),
        (G, "tangent-frame handedness", "glsl_ref/NormalMapped.frag", "cross(Nv, T) * worldTangent.w", "cross(T, Nv) * worldTangent.w", 1),
        (G, "NormalMapped Blinn-Phong ambient", "glsl_ref/NormalMapped.frag", "sum + ambientLightIntensity * kd", "sum - ambientLightIntensity * kd", 1),
        (G, "displacement sign", "glsl_ref/DispMapped.vert", "vPosition.xyz + vNormal * height_at", "vPosition.xyz - vNormal * height_at", 1),
        (G, "displaced-normal gradient sign", "glsl_ref/DispMapped.vert", "height_gradient(uv) * dispMagnitude", "height_gradient(uv) * -dispMagnitude", 1),
        (G, "displaced-normal texel centre", "glsl_ref/DispMapped.vert", "(texel + 0.5) / normalTextureSize", "(texel + 0.4) / normalTextureSize", 1),
        (G, "DispMapped Blinn-Phong ambient", "glsl_ref/DispMapped.frag", "sum + ambientLightIntensity * kd", "sum - ambientLightIntensity * kd", 1),
    # --- numpy float64 backend
        (N, "Lambert diffuse sign", SHADING, "np.maximum(dot(N, L), 0.0)", "np.maximum(-dot(N, L), 0.0)", 1),
        (N, "Blinn-Phong half vector", SHADING, "H = half_vector(L, V)\n        diffuse", "H = half_vector(L, -V)\n        diffuse", 1),
        (N, "Blinn-Phong ambient sign", SHADING, "return total + ambient * kd", "return total - ambient * kd", 1),
        (N, "1/r² attenuation", SHADING, "light_intensity / safe_r2, 0.0)", "light_intensity / np.sqrt(safe_r2), 0.0)", 1),
        (N, "Blinn-Phong exponent", SHADING, "specular_power(dot(N, H), shininess)", "specular_power(dot(N, H), shininess * 1.1)", 1),
        (N, "Fresnel F0", SHADING, "F0 = 0.04  #", "F0 = 0.05  #", 1),
        (N, "Fresnel power", SHADING, "(1.0 - F0) * x2 * x2 * x", "(1.0 - F0) * x2 * x2", 1),
        (N, "Beckmann exp", SHADING, "np.exp(-tan2 / m2)", "np.exp(-tan2 / m2 * 1.1)", 1),
        (N, "Beckmann cos⁴", SHADING, "(m2 * c2 * c2)", "(m2 * c2)", 1),
        (N, "G factor 2", SHADING, "2.0 * n_dot_h * n_dot_v / vh", "1.0 * n_dot_h * n_dot_v / vh", 1),
        (N, "Cook-Torrance π", SHADING, "PI = 3.141592653589793\n", "PI = 3.0\n", 1),
        (N, "Cook-Torrance diffuse", SHADING, "(kd + ks * specular[..., None])", "(0.9 * kd + ks * specular[..., None])", 1),
        (N, "Cook-Torrance ambient sign", SHADING, "return total + ambient * kd", "return total - ambient * kd", 2),
        (N, "roughness floor", SHADING, "MIN_ROUGHNESS = 1e-3  #", "MIN_ROUGHNESS = 2e-3  #", 1),
        (N, "mirror direction sign", SHADING, "2.0 * dot(N, V)[..., None] * N - V", "2.0 * dot(N, V)[..., None] * N + V", 1),
        (N, "exposure", STAGES, "    return frame.exposure * color", "    return (frame.exposure + 0.01) * color", 1),
        (N, "Ambient colour", STAGES, 'return np.array(get["diffuse"](uv)[:, :3])', 'return np.array(get["diffuse"](uv)[:, :3]) * 0.99', 1),
        (N, "sky-box direction sign", STAGES, "safe_normalize(pos - frame.camera_position)", "safe_normalize(frame.camera_position - pos)", 1),
        (N, "normal-map decode", STAGES, '2.0 * get["normal"](uv)[:, :3] - 1.0', '2.0 * get["normal"](uv)[:, :3] - 0.9', 1),
        (N, "tangent-frame handedness", STAGES, "np.cross(Nv, T) * tw[:, 3:4]", "np.cross(T, Nv) * tw[:, 3:4]", 1),
        (N, "displacement sign", STAGES, "p = p + n * (_height_at", "p = p - n * (_height_at", 1),
        (N, "displaced-normal gradient sign", STAGES, "g = height_gradient(draw.normal_image, uv) * draw", "g = -height_gradient(draw.normal_image, uv) * draw", 1),
    ]
] + [
    # --- claims that survived an earlier pass, each with the test written to catch it
    _m(X, "normal-from-height relief sign", "a4wgpu/resources/textures.py", "normal - a * grad", "normal + a * grad",
       tests=("tests/test_textures.py",), select="relief"),
    _m(X, "matrixCompMult as a matrix product (square)", "a4wgpu/shaders/glsl/shapes.py",
       'cols = ", ".join(f"a[{i}] * b[{i}]" for i in range(c))',
       'cols = ", ".join(f"(a * b)[{i}]" if c == r else f"a[{i}] * b[{i}]" for i in range(c))',
       tests=("tests/test_glsl_contract.py",), select="gentype"),
    _m(X, "LOD screen scale ÷3", "a4wgpu/resources/lod.py", "return stretch * focal * (1.0 + corner) / nearest",
       "return stretch * focal * (1.0 + corner) / nearest / 3.0", tests=("tests/test_lod.py",)),
    _m(X, "grade's default tolerance 4 → 20/255", "a4wgpu/commands/grade.py", "default=4 / 255", "default=20 / 255",
       tests=("tests/test_grade.py",), select="default_tolerance"),
    _m(X, "exported page's back-face culling off", "a4wgpu/web/bundle.py",
       '"state": camel_case(frames.pipeline_state(d.state, d.layout)),',
       '"state": camel_case(frames.pipeline_state(dataclasses.replace(d.state, cull_mode="none"), d.layout)),',
       tests=("tests/test_browser.py",), select="back_faces"),
]  # fmt: skip


def mutated_text(m: Mutation) -> str:
    """The file's text with the mutation applied; TextNotFound when occurrence ``nth`` of its
    text is not there."""
    path = ROOT / m.file
    if not path.is_file():
        raise TextNotFound(f"{m.file} does not exist")
    text = path.read_text(encoding="utf-8")
    start = -1
    for _ in range(m.nth):
        start = text.find(m.old, start + 1)
        if start < 0:
            found = text.count(m.old)
            raise TextNotFound(
                f"{m.file}: occurrence {m.nth} of {m.old!r} not found ({found} there)"
            )
    return text[:start] + m.new + text[start + len(m.old) :]


def run_tests(tests: tuple[str, ...], select: str, junit: Path) -> tuple[int, list[str]]:
    """Run ``tests`` (``select``: a -k expression) with -x; (exit code, failing test ids)."""
    where = DESELECT if not select else f"({select}) and {DESELECT}"
    cmd = [sys.executable, "-m", "pytest", "-q", "-x", "-p", "no:cacheprovider", "-k", where,
           f"--junitxml={junit}", *tests]  # fmt: skip
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, check=False)
    failed = []
    if junit.is_file():
        for case in ET.parse(junit).iter("testcase"):
            if case.find("failure") is not None or case.find("error") is not None:
                module = case.get("classname", "").rsplit(".", 1)[-1]
                failed.append(f"{module}::{case.get('name')}")
    return proc.returncode, failed


def _cell(text: str) -> str:
    return text.strip().replace("\n", " ").replace("|", "\\|")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("-k", "--select", default="", help="only mutations matching this "
                        "(then no table is written)")  # fmt: skip
    parser.add_argument(
        "-o",
        "--output",
        type=Path,
        help=f"the table (default {TABLE.relative_to(ROOT)} for a full pass)",
    )
    args = parser.parse_args()
    chosen = [m for m in MUTATIONS if args.select in f"{m.backend} {m.term}"]
    output = args.output or (None if args.select else TABLE)
    began = time.perf_counter()
    rows = [
        "| # | backend | term | file | change | first failing test | s |",
        "|---|---|---|---|---|---|---|",
    ]
    survived = missing = 0
    with tempfile.TemporaryDirectory() as tmp:
        for n, (tests, select) in enumerate(dict.fromkeys((m.guards(), m.select) for m in chosen)):
            code, failed = run_tests(tests, select, Path(tmp) / f"baseline{n}.xml")
            if code != 0:
                print("the unmutated tests fail; fix that first:", *tests, *failed, sep="\n  ")
                return 1
        for k, m in enumerate(MUTATIONS, 1):
            if m not in chosen:
                continue
            start = time.perf_counter()
            path = ROOT / m.file
            try:
                text = mutated_text(m)
            except TextNotFound as exc:
                missing += 1
                caught = f"**text not found**: {exc}"
            else:
                original = path.read_text(encoding="utf-8")
                try:
                    path.write_text(text, encoding="utf-8")
                    code, failed = run_tests(m.guards(), m.select, Path(tmp) / f"m{k}.xml")
                finally:
                    path.write_text(original, encoding="utf-8")
                if failed:
                    caught = failed[0]
                else:
                    survived += 1
                    caught = (
                        "**survived**" if code in (0, 5) else f"**exit {code}, no test failed**"
                    )
            change = f"`{_cell(m.old)}` → `{_cell(m.new)}`"
            rows.append(
                f"| {k} | {m.backend} | {m.term} | {m.file} | {change} | {caught} | {time.perf_counter() - start:.0f} |"
            )
            print(rows[-1], flush=True)
    minutes = (time.perf_counter() - began) / 60
    summary = (
        f"{len(chosen)} mutations: {len(chosen) - survived - missing} caught, {survived} survived, "
        f"{missing} with their text not found; {minutes:.1f} min in all (baseline included)."
    )
    print("\n" + summary)
    if output:
        output.write_text(
            "# The mutation pass\n\nWritten by `scripts/mutation_pass.py` (run it again after changing "
            "the shading code or the tests; tests/test_mutation_texts.py checks that every text below "
            "is still in its file).  Each row: one change, the tests that guard it run with `-x`, the "
            "first that failed.\n\n" + "\n".join(rows) + f"\n\n{summary}\n",
            encoding="utf-8",
        )
    return 1 if survived or missing else 0


if __name__ == "__main__":
    raise SystemExit(main())
