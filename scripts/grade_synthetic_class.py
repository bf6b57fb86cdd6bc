"""The whole synthetic class graded as a teacher would, every verdict checked: the suite's class
(tests/grading_class.py: correct object- and tangent-space submissions, endless loops, type
errors, hostile files, a crash, a timeout) plus one submission per catalogued mistake
(a4wgpu/grading/mistakes.toml), each of which must be named.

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
        scenes = ["grading", "TestSceneCookTorrance", "TestSceneNormalMapped"]
        summary = grade(klass, base / "report", scenes=scenes, size=args.size,
                        workers=args.workers, time_limit=20)  # fmt: skip
        data = json.loads((base / "report" / "results.json").read_text())
    got = {(v["submission"], v["shader"]): v for v in data["verdicts"]}
    wrong = 0
    for key, (verdict, text) in expected.items():
        v = got.get(key, {"verdict": "(none)", "summary": ""})
        if v["verdict"] != verdict or (text is not None and v["summary"] != text):
            wrong += 1
            print(f"WRONG {key[0]} {key[1]}: {v['summary']!r}, expected {text or verdict!r}")
    w, h = args.size
    print(f"{len(expected) - wrong} of {len(expected)} verdicts right ({len(mistakes())} "
          f"catalogued slips, {len(EXPECTED)} other cases) at {w}x{h}; {summary['ran']} renders "
          f"in {summary['seconds']:.0f} s")  # fmt: skip
    return 1 if wrong else 0


if __name__ == "__main__":
    raise SystemExit(main())
