"""How much of each course shader the grading scenes see: every single-token mutant of the
reference shaders (a4wgpu/grading/mutants.py) graded as a submission of its own, and the
false alarms on the reference and on correct variants (object- and tangent-space).

    .venv/bin/python scripts/grading_mutants.py [--size 160x120] [--workers 2] [--scenes grading]
        [--shaders CookTorrance Phong ...] [--json OUT.json] [--verdicts OUT.json]

Runs ``a4wgpu grade`` itself (sandboxes, time limits, the same verdicts a class gets) on a
class of one submission per mutant.  A mutant is detected when its verdict is not ok; one no
picture can show (``equivalent``: the alpha written, a varying the fragment stage never
reads, ...) is listed with the reason and left out of the share; so is one that acts only
where the reference's r² guard turns a light off (``guard only``: a correct shader without
the guard differs there too, so no grading scene may show it), listed with its verdict.
Prints, per shader, the share detected and every mutant that survives; then the verdicts of
the correct submissions, which must all be ok (0 false alarms).  ``--verdicts`` prints again
from a saved ``--json`` run.  The README's figure (Grading a class) comes from this script.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import tempfile
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from a4wgpu.commands import parse_size  # noqa: E402
from a4wgpu.grading import grade  # noqa: E402
from a4wgpu.grading.mutants import Mutant, mutants, resolve_flags  # noqa: E402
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
    # a student's own Cook-Torrance (tests/students/, none of the package's guards or floors)
    # with its slip, the ambient term inside the light loop, put right
    student = ROOT / "tests/students/ambient_per_light/CookTorrance"
    frag = Path(f"{student}.frag").read_text()
    fixed = frag.replace("        total += ambientLightIntensity * kd;\n    }\n",
                         "    }\n    total += ambientLightIntensity * kd;\n")  # fmt: skip
    assert fixed != frag
    own = {"CookTorrance": (Path(f"{student}.vert").read_text(), fixed)}
    return {"reference": plain, "builtins": builtins, "tangent_space": {"NormalMapped": tangent},
            "student_style": own}  # fmt: skip


def equivalent(m: Mutant) -> str | None:
    """Why no picture can show mutant ``m`` (an equivalent mutant), or None."""
    text = m.vert if m.stage == "vert" else m.frag
    line = text.splitlines()[m.line - 1].strip()
    # the fragment stage's code: no comments, no declarations of varyings
    frag = re.sub(r"//[^\n]*|/\*.*?\*/|^\s*varying [^;]*;", "", m.frag, flags=re.S | re.M)
    if line.startswith("gl_FragColor = vec4(") and line.endswith(f", {m.after});"):
        return "the alpha written: grading compares R, G, B (as the course's framework shows)"
    target = re.match(r"(\w+) = ", line)
    written = target.group(1) if target else ""
    if m.stage == "vert" and written and not re.search(rf"\b{written}\b", frag) and written \
            not in ("gl_Position", "world", "p", "n"):  # fmt: skip
        return f"writes the varying {written}, which the fragment stage never reads"
    if re.search(r"inversesqrt\((len2|dot\(u, u\))\) : vec3\(", line) and m.before == "0.0":
        return "safe_normalize's result for a vector shorter than 1e-6, which never occurs"
    if ("abs(v." in line and line.startswith("float m = ")) or line.startswith("vec3 u = v "):
        return "safe_normalize's pre-scaling of v: any positive scale leaves its direction"
    if m.shader == "Environment" and re.search(r"(v|u) / inversesqrt\(", line):
        return "scales the view direction (by its length²): a cube-map lookup uses the direction"
    if re.search(
        r"clamp\((dot\(\w+, \w+\)|cos_angle|n_dot_h|1\.0 - v_dot_h), [\w.]+, 1\.75\)", line
    ):
        return "the upper bound of a cosine of unit vectors (or 1 − V·H), which never exceeds 1"
    if line.startswith("float v_dot_h = clamp(0.5 * length(light.L + V), 0.0, ") and \
            m.after == "1.75":  # fmt: skip
        return "the upper bound of half the length of a sum of two unit vectors, never above 1"
    if line.startswith("return LightSample(lit ? d * inversesqrt(r2) : vec3(") and m.after == "0.5":
        return (
            "the direction of a light the r² guard turned off: only ever multiplied by that "
            "light's irradiance, which is 0 there (every other factor finite)"
        )
    if m.shader == "CookTorrance" and line.startswith("lit ? lightIntensity[i] / r2 : vec3(") \
            and m.after == "0.5":  # fmt: skip
        return (
            "the irradiance of a light the r² guard turned off: its direction is 0 there, "
            "so N·L = 0 and the Cook-Torrance loop skips it (Blinn-Phong does not: there "
            "H = V and it adds 0.5·ks·(N·V)^s)"
        )
    if line.startswith("return n_dot_h > 0.0 ?") and line.endswith(": 0.5;"):
        return "D for N·H ≤ 0, which never occurs where N·L > 0 and N·V > 0 (H lies between)"
    if "vec3(1.0 / 3.0)" in line and m.before in ("rgb", "xyz"):
        return "the mean of the three channels does not depend on their order"
    if m.shader == "DispMapped" and line.startswith("return dot(getNormalColor(vUV)"):
        return "height_at's parameter uv is vUV at its only call"
    return None


#: Why a mutant that acts only where the reference's r² guard turns a light off is left out of
#: the share: there a correct course shader without the guard (the handout's formula) differs
#: from the reference too, so a scene that showed the mutant would mark correct work wrong.
GUARD_ONLY = (
    "acts only where a light is within ~1e-5 of the scene's distances from the origin of a "
    "lit point, where the reference's r² guard turns the light off and a correct shader "
    "without the guard does not"
)


def guard_only(m: Mutant) -> str | None:
    """Why mutant ``m`` changes the picture only where the r² guard acts (for scenes whose
    points and lights lie 1 or more from the origin), or None.  Shown on
    tests/guard_scenes/LampOnPlate.xml by tests/test_grade_checks.py."""
    text = m.vert if m.stage == "vert" else m.frag
    line = text.splitlines()[m.line - 1].strip()
    if line.startswith("bool lit = r2 > MIN_R2_REL") and m.before in ("*", "+", "worldPos"):
        return f"moves the guard's threshold 1e-10·(|P|² + |light|²): it {GUARD_ONLY}"
    if line.startswith("lit ? lightIntensity[i] / r2 : vec3(") and m.after == "0.5":
        return f"the irradiance of a light the guard turned off: it {GUARD_ONLY}"
    return None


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
    p.add_argument("--verdicts", type=Path, metavar="JSON",
                   help="print from a previous --json run's verdicts (no rendering)")  # fmt: skip
    args = p.parse_args()
    everything = {s: mutants(s) for s in args.shaders}
    if args.verdicts:
        saved = json.loads(args.verdicts.read_text())
        by_label = {e["mutant"]: e["verdict"] for es in saved["mutants"].values() for e in es}
        verdicts = {(f"{m.shader}-{k:03d}", m.shader): by_label[m.label]
                    for ms in everything.values() for k, m in enumerate(ms)}  # fmt: skip
        correct = saved["correct"]
        summary = saved["summary"]
    else:
        verdicts, correct, summary = _run(args, everything)
    return _print(args, everything, verdicts, correct, summary)


def _run(args: argparse.Namespace, everything: dict[str, list[Mutant]]) -> tuple:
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
    summary = {"ran": summary["ran"], "seconds": summary["seconds"]}
    return verdicts, {f"{k[0]} {k[1]}": v for k, v in correct.items()}, summary


def _print(args, everything, verdicts, correct, summary) -> int:
    rows, survivors, equivalents, guarded = [], [], [], []
    out: dict[str, list[dict[str, str]]] = {}
    for shader in args.shaders:
        ms = everything[shader]
        got = [verdicts[(f"{shader}-{k:03d}", shader)] for k in range(len(ms))]
        why = [equivalent(m) for m in ms]
        guard = [None if w else guard_only(m) for m, w in zip(ms, why)]
        counts = Counter(got)
        detected = sum(v != "ok" and not g for v, g in zip(got, guard))
        n_equivalent = sum(1 for v, w in zip(got, why) if v == "ok" and w)
        n_guard = sum(1 for g in guard if g)
        rows.append((shader, len(ms), n_equivalent, n_guard, detected, counts))
        survivors += [m.label for m, v, w, g in zip(ms, got, why, guard)
                      if v == "ok" and not w and not g]  # fmt: skip
        equivalents += [f"{m.label} — {w}" for m, v, w in zip(ms, got, why) if v == "ok" and w]
        guarded += [f"{m.label} ({v}) — {g}" for m, v, g in zip(ms, got, guard) if g]
        out[shader] = [{"mutant": m.label, "verdict": v, "equivalent": w or "",
                        "guard_only": g or ""}
                       for m, v, w, g in zip(ms, got, why, guard)]  # fmt: skip
    w, h = args.size
    print(f"single-token mutants of glsl_ref/ graded on {' '.join(args.scenes)} at {w}x{h} "
          f"({summary['ran']} renders in {summary['seconds']:.0f} s)")  # fmt: skip
    print("| shader | mutants | equivalent | guard only | detected | share of the others |")
    print("| --- | ---: | ---: | ---: | ---: | ---: |")
    totals = [0, 0, 0, 0]
    for shader, n, eq, g, detected, _ in rows:
        totals = [totals[0] + n, totals[1] + eq, totals[2] + g, totals[3] + detected]
        print(f"| {shader} | {n} | {eq} | {g} | {detected} | {detected / (n - eq - g):.1%} |")
    n, eq, g, detected = totals
    print(f"| all | {n} | {eq} | {g} | {detected} | {detected / (n - eq - g):.1%} |")
    print(f"\ncounting the guard-only mutants as undetected: {detected / (n - eq):.1%}")
    print("\nverdicts: " + "; ".join(
        f"{shader} " + ", ".join(f"{c} {v}" for v, c in counts.most_common())
        for shader, _, _, _, _, counts in rows))  # fmt: skip
    print("\nequivalent (no picture can show them):")
    for label in equivalents:
        print(f"  {label}")
    print("\nguard only (left out of the share; their verdict on these scenes in brackets):")
    for label in guarded or ["(none)"]:
        print(f"  {label}")
    print("\nundetected (every grading scene within tolerance):")
    for label in survivors or ["(none)"]:
        print(f"  {label}")
    alarms = {k: v for k, v in correct.items() if v not in ("ok", "missing")}
    graded = sum(v != "missing" for v in correct.values())
    print(f"\ncorrect submissions (reference, built-ins, tangent space, a student's own "
          f"Cook-Torrance; --normal-space either): {graded} graded, "
          f"{len(alarms)} false alarms {alarms or ''}")  # fmt: skip
    if args.json:
        saved = {"mutants": out, "correct": correct, "summary": summary}
        args.json.write_text(json.dumps(saved, indent=1) + "\n")
    return 0 if not alarms else 1


def _verdicts(report: Path) -> dict[tuple[str, str], str]:
    data = json.loads((report / "results.json").read_text())
    return {(v["submission"], v["shader"]): v["verdict"] for v in data["verdicts"]}


if __name__ == "__main__":
    raise SystemExit(main())
