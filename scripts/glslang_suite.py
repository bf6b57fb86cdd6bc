"""glslang's own GLSL 1.10/1.20 test files against ``a4wgpu translate``: the outcome table.

    .venv/bin/python scripts/glslang_suite.py            # the table (markdown) and each file
    .venv/bin/python scripts/glslang_suite.py --record   # ask glslangValidator again and
                                                          # rewrite tests/glslang_suite/expected.tsv
    .venv/bin/python scripts/glslang_suite.py --glslang-off   # the translator + naga alone

The files (tests/glslang_suite/, see its README) are KhronosGroup/glslang's ``Test/*.vert|frag``
of ``#version 110``, ``120`` or none that are GLSL.  The oracle is ``glslangValidator -d -l FILE``
(desktop profile for a file without ``#version``; ``-l`` links, so a missing ``main`` is an
error): any non-zero exit is a rejection, and its first ``ERROR: FILE:LINE:`` is the line.  The
verdicts are recorded in ``expected.tsv`` so that the test suite knows them without asking; its
last column, kept by ``--record``, names why a4wgpu refuses a file glslang accepts (empty: it must
translate).  Each file is translated alone (copied to a folder of its own, so no twin stage joins
it) by ``a4wgpu translate FILE --no-wgsl``, in this process, as a user runs it: translation plus
naga's compile on the GPU device.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import os
import re
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from a4wgpu.cli import main  # noqa: E402

SUITE = ROOT / "tests" / "glslang_suite"
TABLE = SUITE / "expected.tsv"
HEADER = "file\tglslang_exit\tglslang_line\tglslang_first_error\ta4wgpu_refuses_because"
_GLSLANG_LINE = re.compile(r"^ERROR: .*?:(\d+): ", re.M)


@dataclass(frozen=True)
class Expected:
    """One file's recorded glslang verdict and, for an accepted one, a4wgpu's named refusal."""

    file: str
    exit: int
    line: int | None
    first_error: str
    refusal: str  # a phrase a4wgpu's message must hold; "" where it must translate

    @property
    def accepted(self) -> bool:
        return self.exit == 0


@dataclass(frozen=True)
class Outcome:
    """What ``a4wgpu translate FILE`` did: exit code, the error's line (None if none) and text."""

    code: int
    line: int | None
    message: str


def suite_files() -> list[Path]:
    return sorted(p for p in SUITE.iterdir() if p.suffix in (".vert", ".frag"))


def read_table(path: Path = TABLE) -> dict[str, Expected]:
    rows = path.read_text(encoding="utf-8").splitlines()
    assert rows[0] == HEADER, f"{path}: unexpected header"
    out = {}
    for row in rows[1:]:
        name, code, line, first, refusal = row.split("\t")
        out[name] = Expected(name, int(code), int(line) if line != "-" else None, first, refusal)
    return out


def ask_glslang(path: Path, exe: str = "glslangValidator") -> tuple[int, int | None, str]:
    """``glslangValidator -d -l`` on the file: (exit code, first error's line or None, text)."""
    proc = subprocess.run(
        [exe, "-d", "-l", path.name], cwd=path.parent, capture_output=True, timeout=60,
        check=False,
    )  # fmt: skip
    out = (proc.stdout + proc.stderr).decode("utf-8", errors="replace")
    first = next((ln for ln in out.splitlines() if ln.startswith("ERROR: ")), "")
    m = _GLSLANG_LINE.match(first)
    return proc.returncode, int(m.group(1)) if m else None, first.strip()


def record(exe: str) -> None:
    """Rewrite expected.tsv from glslangValidator, keeping the refusal column."""
    old = read_table() if TABLE.is_file() else {}
    rows = [HEADER]
    for path in suite_files():
        code, line, first = ask_glslang(path, exe)
        refusal = old[path.name].refusal if path.name in old and code == 0 else ""
        first = first.replace("\t", " ")
        rows.append(f"{path.name}\t{code}\t{line if line is not None else '-'}\t{first}\t{refusal}")
    TABLE.write_text("\n".join(rows) + "\n", encoding="utf-8")


def translate_alone(path: Path) -> Outcome:
    """``a4wgpu translate FILE --no-wgsl`` on a copy of the file alone in a folder."""
    with tempfile.TemporaryDirectory(prefix="a4wgpu-suite-") as tmp:
        copy = Path(tmp) / path.name
        shutil.copyfile(path, copy)
        err = io.StringIO()
        with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(err):
            code = main(["translate", str(copy), "--no-wgsl"])
    message = err.getvalue().strip()
    m = re.search(re.escape(str(copy)) + r":(\d+)", message)
    return Outcome(code, int(m.group(1)) if m else None, message.replace(str(copy), path.name))


def classify(want: Expected, got: Outcome) -> str:
    """The row of the outcome table this file falls in."""
    if got.code not in (0, 2):
        return "internal error"
    if want.accepted:
        if got.code == 0:
            return "glslang accepts, a4wgpu translates and naga compiles"
        if want.refusal and want.refusal in got.message:
            return "glslang accepts, a4wgpu names why it refuses (by design or a naga gap)"
        return "glslang accepts, a4wgpu fails"
    if got.code == 0:
        return "glslang rejects, a4wgpu accepts"
    if want.line is None:
        return "both reject (glslang names no line: a link error or #version's profile)"
    if want.line == got.line:
        return "both reject, at glslang's line"
    return "both reject, at another line"


ROWS = (
    "glslang accepts, a4wgpu translates and naga compiles",
    "glslang accepts, a4wgpu names why it refuses (by design or a naga gap)",
    "glslang accepts, a4wgpu fails",
    "both reject, at glslang's line",
    "both reject (glslang names no line: a link error or #version's profile)",
    "both reject, at another line",
    "glslang rejects, a4wgpu accepts",
    "internal error",
)


def main_(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--record", action="store_true", help="rewrite expected.tsv")
    parser.add_argument("-v", "--verbose", action="store_true", help="print every file")
    parser.add_argument(
        "--glslang-off", action="store_true",
        help="the translator and naga alone (A4WGPU_GLSLANG=0), as where glslang is missing",
    )  # fmt: skip
    args = parser.parse_args(argv)
    if args.glslang_off:
        os.environ["A4WGPU_GLSLANG"] = "0"
    exe = shutil.which("glslangValidator")
    if args.record:
        if exe is None:
            parser.error("--record needs glslangValidator (apt-get install glslang-tools)")
        record(exe)
    table = read_table()
    counts = dict.fromkeys(ROWS, 0)
    for path in suite_files():
        want, got = table[path.name], translate_alone(path)
        row = classify(want, got)
        counts[row] += 1
        if args.verbose or row not in ROWS[:2] + ROWS[3:5]:
            glslang = "accepts" if want.accepted else f"exit {want.exit} line {want.line}"
            first = got.message.splitlines()[0][:150] if got.message else ""
            print(f"{path.name}: {row}; glslang {glslang}; a4wgpu exit {got.code} "
                  f"line {got.line}: {first}", file=sys.stderr)  # fmt: skip
    print(f"{len(table)} files of glslang's Test/ (GLSL 1.10/1.20/versionless)\n")
    print("| outcome | files |\n|---|---|")
    for row in ROWS:
        print(f"| {row} | {counts[row]} |")
    return 0


if __name__ == "__main__":
    sys.exit(main_())
