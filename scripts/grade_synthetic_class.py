"""The whole synthetic class graded as a teacher would, every verdict checked: the suite's class
(tests/grading_class.py: correct object- and tangent-space submissions, endless loops, type
errors, hostile files, a crash, a timeout) plus one submission per catalogued mistake
(a4wgpu/grading/mistakes.toml), each of which must be named, and submissions no slip matches
(two slips at once, an uncatalogued one), for which the report must say which terms differ.

    .venv/bin/python scripts/grade_synthetic_class.py [--size 160x120] [--workers 2] [--keep DIR]

Grades on the bundled grading scenes plus TestSceneCookTorrance and TestSceneNormalMapped (the
scenes the suite's expectations are written for).  Prints every wrong verdict and the count of
right ones; exits 1 when any is wrong.  The suite runs a sample of the same (test_grade.py,
test_grade_checks.py); this is the full run.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "tests")]

from grading_class import EXPECTED, FAULT_INJECTION, SUMMARIES, build_class  # noqa: E402

from a4wgpu.commands import parse_size  # noqa: E402
from a4wgpu.grading import grade  # noqa: E402
from a4wgpu.grading.mistakes import mistakes  # noqa: E402

# Submissions no catalogued slip matches: the report says which terms differ (the end of its
# summary after "differs on N of M scenes; ").
TERM_CASES = {
    "uma_two_slips": (
        "Phong",
        [
            (
                "return sum + ambientLightIntensity * kd;",
                "return sum + ambientLightIntensity * ks;",
            ),
            ("vec3 diffuse = kd * max(", "vec3 diffuse = 0.5 * kd * max("),
        ],
        "…the ambient and diffuse terms differ",
    ),
    "vic_sharper_highlight": (
        "Phong",
        [
            ("specular_power(dot(N, H), shininess)", "specular_power(dot(N, H), 2.0 * shininess)"),
        ],
        "…the specular term differs",
    ),
    "wes_fresnel_of_n_dot_l": (
        "CookTorrance",
        [
            ("float F = fresnel_schlick(v_dot_h);", "float F = fresnel_schlick(n_dot_l);"),
        ],
        "…the specular term differs",
    ),
}


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--size", type=parse_size, default=(160, 120))
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--keep", type=Path, help="write the class and its report here")
    args = p.parse_args()
    os.environ.update(FAULT_INJECTION)  # frank's shader crashes the compiler's process
    with tempfile.TemporaryDirectory() as tmp:
        base = args.keep or Path(tmp)
        klass = build_class(base / "class", base / "outside")
        expected = {k: (v, SUMMARIES.get(k)) for k, v in EXPECTED.items()}
        for k, m in enumerate(mistakes()):
            name = f"slip{k:02d}_{m.shader}_{re.sub(r'[^A-Za-z0-9]+', '_', m.name)[:30]}"
            (klass / name).mkdir()
            (klass / name / f"{m.shader}.vert").write_text(m.vert)
            (klass / name / f"{m.shader}.frag").write_text(m.frag)
            expected[name, m.shader] = ("differs", f"differs: {m.name} — matches exactly")
        for name, (shader, edits, says) in TERM_CASES.items():
            vert, frag = (ROOT / f"glsl_ref/{shader}.vert").read_text(), \
                (ROOT / f"glsl_ref/{shader}.frag").read_text()  # fmt: skip
            for search, replace in edits:
                assert frag.count(search) == 1, search
                frag = frag.replace(search, replace)
            (klass / name).mkdir()
            (klass / name / f"{shader}.vert").write_text(vert)
            (klass / name / f"{shader}.frag").write_text(frag)
            expected[name, shader] = ("differs", says)
        scenes = ["grading", "TestSceneCookTorrance", "TestSceneNormalMapped"]
        summary = grade(klass, base / "report", scenes=scenes, size=args.size,
                        workers=args.workers, time_limit=20)  # fmt: skip
        data = json.loads((base / "report" / "results.json").read_text())
    got = {(v["submission"], v["shader"]): v for v in data["verdicts"]}
    wrong = 0
    for key, (verdict, text) in expected.items():
        v = got.get(key, {"verdict": "(none)", "summary": ""})
        said = v["summary"]
        if text is not None and text.startswith("…"):  # the end of the summary
            said = "…" + said.split("; ", 1)[-1]
        if v["verdict"] != verdict or (text is not None and said != text):
            wrong += 1
            print(f"WRONG {key[0]} {key[1]}: {v['summary']!r}, expected {text or verdict!r}")
    w, h = args.size
    print(f"{len(expected) - wrong} of {len(expected)} verdicts right ({len(mistakes())} "
          f"catalogued slips, {len(EXPECTED)} other cases) at {w}x{h}; {summary['ran']} renders "
          f"in {summary['seconds']:.0f} s")  # fmt: skip
    return 1 if wrong else 0


if __name__ == "__main__":
    raise SystemExit(main())
