# ruff: noqa: E501  (the mutation table reads best one mutation per line)
"""One mutation pass over the shading code: change one constant or sign in each shading term, in
each backend (wgsl/, glsl_ref/, a4wgpu/backends/numpy/), one at a time; run the tests that hold
the shading claims; record which tests fail; restore the file.  A mutation no test catches is a
missing test.  Not part of the suite (it runs the suite's shading tests once per mutation).

    .venv/bin/python scripts/mutation_pass.py [-o table.md] [-k SUBSTRING]

Snapshot tests (tests/snapshots/) would catch every edit of a shader's text, so they are left
out: a mutation counts as caught only by a test of rendered values.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TESTS = [
    "tests/test_render_pixels.py",
    "tests/test_probes.py",
    "tests/test_glsl_reference.py",
    "tests/test_numpy_backend.py",
    "tests/test_stability.py",
    "tests/test_mapping.py",
]
DESELECT = ["-k", "not snapshot"]

# (backend, term, file, old text, new text, which occurrence (1-based))
W, G, N = "wgsl", "glsl", "numpy"
LIGHT = "wgsl/chunks/lighting.wgsl"
SHADING = "a4wgpu/backends/numpy/shading.py"
STAGES = "a4wgpu/backends/numpy/stages.py"
MUTATIONS = [
    # --- WGSL
    (W, "Lambert diffuse sign", LIGHT, "max(dot(N, light.L), 0.0)", "max(-dot(N, light.L), 0.0)", 1),
    (W, "Blinn-Phong half vector", LIGHT, "half_vector(light.L, V)", "half_vector(light.L, -V)", 1),
    (W, "Blinn-Phong ambient sign", LIGHT, "sum + frame.ambientLightIntensity * kd", "sum - frame.ambientLightIntensity * kd", 1),
    (W, "1/r² attenuation", LIGHT, "frame.lightIntensity[i] / r2, lit", "frame.lightIntensity[i] / sqrt(r2), lit", 1),
    (W, "Blinn-Phong exponent", LIGHT, "specular_power(dot(N, H), shininess)", "specular_power(dot(N, H), shininess * 1.1)", 1),
    (W, "Fresnel F0", LIGHT, "const F0: f32 = 0.04;", "const F0: f32 = 0.05;", 1),
    (W, "Fresnel power", LIGHT, "(1.0 - F0) * x2 * x2 * x", "(1.0 - F0) * x2 * x2", 1),
    (W, "Beckmann exp sign", LIGHT, "exp(-tan2 / m2)", "exp(-tan2 / m2 * 1.1)", 1),
    (W, "Beckmann cos⁴", LIGHT, "(m2 * c2 * c2)", "(m2 * c2)", 1),
    (W, "G factor 2", LIGHT, "2.0 * n_dot_h * n_dot_v / vh", "1.0 * n_dot_h * n_dot_v / vh", 1),
    (W, "G light term", LIGHT, "2.0 * n_dot_h * n_dot_l / vh", "1.0 * n_dot_h * n_dot_l / vh", 1),
    (W, "Cook-Torrance π", LIGHT, "const PI: f32 = 3.141592653589793;", "const PI: f32 = 3.0;", 1),
    (W, "Cook-Torrance diffuse", LIGHT, "(kd + ks * specular)", "(0.9 * kd + ks * specular)", 1),
    (W, "Cook-Torrance ambient sign", LIGHT, "sum + frame.ambientLightIntensity * kd", "sum - frame.ambientLightIntensity * kd", 2),
    (W, "roughness floor", LIGHT, "const MIN_ROUGHNESS: f32 = 1e-3;", "const MIN_ROUGHNESS: f32 = 2e-3;", 1),
    (W, "exposure", "wgsl/Phong.wgsl", "frame.exposure * color", "(frame.exposure + 0.01) * color", 1),
    (W, "Ambient colour", "wgsl/Ambient.wgsl", "getDiffuseColor(v.uv).rgb, 1.0", "getDiffuseColor(v.uv).rgb * 0.99, 1.0", 1),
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
]  # fmt: skip


def replace_nth(text: str, old: str, new: str, n: int) -> str:
    start = -1
    for _ in range(n):
        start = text.find(old, start + 1)
        if start < 0:
            raise SystemExit(f"mutation text not found (occurrence {n}): {old!r}")
    return text[:start] + new + text[start + len(old) :]


def run_tests(junit: Path) -> tuple[int, list[str]]:
    """Run the shading tests; (exit code, failing test ids)."""
    cmd = [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", *DESELECT,
           f"--junitxml={junit}", *TESTS]  # fmt: skip
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, check=False)
    failed = []
    if junit.is_file():
        for case in ET.parse(junit).iter("testcase"):
            if case.find("failure") is not None or case.find("error") is not None:
                module = case.get("classname", "").rsplit(".", 1)[-1]
                failed.append(f"{module}::{case.get('name')}")
    return proc.returncode, failed


def summarize(failed: list[str]) -> str:
    """Failing tests grouped by test function (parameters counted)."""
    groups: dict[str, int] = {}
    for name in failed:
        groups[name.split("[")[0]] = groups.get(name.split("[")[0], 0) + 1
    return "; ".join(f"{k} ×{v}" if v > 1 else k for k, v in groups.items())


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("-o", "--output", type=Path, help="write the markdown table here too")
    parser.add_argument("-k", "--select", default="", help="only mutations matching this")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        code, failed = run_tests(Path(tmp) / "baseline.xml")
        if code != 0:
            print("the unmutated tests fail; fix that first:", *failed, sep="\n  ")
            return 1
        rows = ["| backend | term | file | change | caught by |", "|---|---|---|---|---|"]
        survivors = 0
        for k, (backend, term, rel, old, new, nth) in enumerate(MUTATIONS):
            if args.select not in f"{backend} {term}":
                continue
            path = ROOT / rel
            original = path.read_text(encoding="utf-8")
            start = time.perf_counter()
            try:
                path.write_text(replace_nth(original, old, new, nth), encoding="utf-8")
                code, failed = run_tests(Path(tmp) / f"m{k}.xml")
            finally:
                path.write_text(original, encoding="utf-8")
            caught = summarize(failed) or ("**survived**" if code == 0 else f"exit {code}")
            survivors += not failed
            change = f"`{old.strip()}` → `{new.strip()}`".replace("\n", " ").replace("|", "\\|")
            rows.append(f"| {backend} | {term} | {rel} | {change} | {caught} |")
            print(rows[-1], f"({time.perf_counter() - start:.0f} s)", flush=True)
    table = "\n".join(rows)
    print(f"\n{table}\n\n{survivors} survived of {len(rows) - 2}")
    if args.output:
        args.output.write_text(table + "\n", encoding="utf-8")
    return 1 if survivors else 0


if __name__ == "__main__":
    raise SystemExit(main())
