"""How much of each course shader the grading scenes see: every single-token mutant of the
reference shaders (a4wgpu/grading/mutants.py) graded as a submission of its own, and the
false alarms on the reference and on correct variants (object- and tangent-space).

    .venv/bin/python scripts/grading_mutants.py [--size 160x120] [--workers 2] [--scenes grading]
        [--shaders CookTorrance Phong ...] [--json OUT.json]

Runs ``a4wgpu grade`` itself (sandboxes, time limits, the same verdicts a class gets) on a
class of one submission per mutant, at the size ``grade`` uses by default.  A mutant is
detected when its verdict is not ok.  Prints, per shader, the share detected and every mutant
that survives; then the verdicts of the correct submissions, which must all be ok (0 false
alarms).  The README's figure (Grading a class) comes from this script.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from a4wgpu.commands import parse_size  # noqa: E402
from a4wgpu.grading import grade  # noqa: E402
from a4wgpu.grading.mutants import mutants, resolve_flags  # noqa: E402
from a4wgpu.grading.submissions import COURSE_SHADERS  # noqa: E402


def correct_variants() -> dict[str, dict[str, tuple[str, str]]]:
    """Submissions that are right and written differently: name → shader → (vert, frag)."""
    ref = ROOT / "glsl_ref"
    plain = {s: tuple(resolve_flags((ref / f"{s}.{e}").read_text()) for e in ("vert", "frag"))
             for s in COURSE_SHADERS}  # fmt: skip
    builtins = {}
    for s, (vert, frag) in plain.items():
        head, sep, body = frag.partition("vec3 safe_normalize(vec3 v) {")
        body = body.replace("safe_normalize(", "normalize(")
        frag = head + sep + body
        if s == "ReflectionMap":
            frag = frag.replace("2.0 * dot(N, V) * N - V", "reflect(-V, N)")
        builtins[s] = (vert, frag)
    nm = ref / "NormalMapped"
    tangent = tuple(resolve_flags(Path(f"{nm}.{e}").read_text(), frozenset({"TANGENTS"}))
                    for e in ("vert", "frag"))  # fmt: skip
    return {"reference": plain, "builtins": builtins, "tangent_space": {"NormalMapped": tangent}}


def write_class(root: Path, subs: dict[str, dict[str, tuple[str, str]]]) -> None:
    for name, pairs in subs.items():
        folder = root / name
        folder.mkdir(parents=True)
        for shader, (vert, frag) in pairs.items():
            (folder / f"{shader}.vert").write_text(vert)
            (folder / f"{shader}.frag").write_text(frag)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--size", type=parse_size, default=(160, 120))
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--scenes", nargs="+", default=["grading"])
    p.add_argument("--shaders", nargs="+", default=list(COURSE_SHADERS))
    p.add_argument("--json", type=Path, help="write the per-mutant verdicts here")
    args = p.parse_args()
    everything = {s: mutants(s) for s in args.shaders}
    with tempfile.TemporaryDirectory() as tmp:
        klass = Path(tmp) / "mutants"
        subs = {f"{m.shader}-{k:03d}": {m.shader: (m.vert, m.frag)}
                for s in args.shaders for k, m in enumerate(everything[s])}  # fmt: skip
        write_class(klass, subs)
        summary = grade(klass, Path(tmp) / "report", scenes=args.scenes, size=args.size,
                        workers=args.workers, name_mistakes=False)  # fmt: skip
        verdicts = _verdicts(Path(tmp) / "report")
        good = Path(tmp) / "correct"
        write_class(good, correct_variants())
        grade(good, Path(tmp) / "report-correct", scenes=args.scenes, size=args.size,
              workers=args.workers, normal_space="either")  # fmt: skip
        correct = _verdicts(Path(tmp) / "report-correct")
    rows, survivors, total_detected, total = [], [], 0, 0
    out: dict[str, list[dict[str, str]]] = {}
    for shader in args.shaders:
        ms = everything[shader]
        got = [verdicts[(f"{shader}-{k:03d}", shader)] for k in range(len(ms))]
        counts = Counter(got)
        detected = sum(v != "ok" for v in got)
        total_detected += detected
        total += len(ms)
        rows.append((shader, len(ms), detected, counts))
        survivors += [m.label for m, v in zip(ms, got) if v == "ok"]
        out[shader] = [{"mutant": m.label, "verdict": v} for m, v in zip(ms, got)]
    w, h = args.size
    print(f"single-token mutants of glsl_ref/ graded on {' '.join(args.scenes)} at {w}x{h} "
          f"({summary['ran']} renders in {summary['seconds']:.0f} s)")  # fmt: skip
    print(f"{'shader':<14} {'mutants':>7} {'detected':>8} {'share':>7}  verdicts")
    for shader, n, detected, counts in rows:
        how = ", ".join(f"{c} {v}" for v, c in counts.most_common())
        print(f"{shader:<14} {n:>7} {detected:>8} {detected / n:>7.1%}  {how}")
    print(f"{'all':<14} {total:>7} {total_detected:>8} {total_detected / total:>7.1%}")
    print("\nundetected (the picture of every grading scene within tolerance):")
    for label in survivors:
        print(f"  {label}")
    alarms = {k: v for k, v in correct.items() if v not in ("ok", "missing")}
    graded = sum(v != "missing" for v in correct.values())
    print(f"\ncorrect submissions (reference, built-ins, tangent space; --normal-space either): "
          f"{graded} graded, {len(alarms)} false alarms {alarms or ''}")  # fmt: skip
    if args.json:
        args.json.write_text(json.dumps({"mutants": out, "false_alarms": len(alarms)}, indent=1))
    return 0 if not alarms else 1


def _verdicts(report: Path) -> dict[tuple[str, str], str]:
    data = json.loads((report / "results.json").read_text())
    return {(v["submission"], v["shader"]): v["verdict"] for v in data["verdicts"]}


if __name__ == "__main__":
    raise SystemExit(main())
