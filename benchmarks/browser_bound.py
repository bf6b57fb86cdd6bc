"""The README's table of how close the browser comes: written from ``tests/test_browser.py``.

    .venv/bin/python benchmarks/browser_bound.py [--check]

Runs the test that draws every bundled scene's page in headless Chromium and holds it to the
offscreen render (``test_exported_page_matches_the_offscreen_render``) at 200×150 and 400×300,
with the scenes' generated textures and with course-size texture files
(``tests/course_assets.py``), collects what each case measured — the largest difference away
from silhouettes, the models' prediction there and, where the bound does not hold, how many
pixels exceed it and by how much — and writes the table between the
``browser-bound`` markers of README.md.  The suite runs the 200×150 generated case and fails
when the README's figures are not what it measures.  ``--check`` only prints the table.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
CASES = ["200x150 generated", "200x150 files", "400x300 generated", "400x300 files"]
HEADER = (
    "| scene | 200×150 | 200×150, texture files | 400×300 | 400×300, texture files |\n"
    "|---|---|---|---|---|\n"
)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true", help="print the table, keep README.md")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        out = Path(folder) / "bound.jsonl"
        env = {**os.environ, "A4WGPU_BOUND_CASES": "all", "A4WGPU_BOUND_OUT": str(out)}
        test = "tests/test_browser.py::test_exported_page_matches_the_offscreen_render"
        done = subprocess.run(
            [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", test],
            cwd=ROOT, env=env, capture_output=True, text=True,
        )  # fmt: skip
        rows = [json.loads(line) for line in out.read_text().splitlines()] if out.exists() else []
    if not rows:
        sys.exit(f"the browser test measured nothing:\n{done.stdout[-4000:]}{done.stderr[-2000:]}")
    cells: dict[str, dict[str, str]] = {}
    for r in rows:
        w, h, textures = r["case"]
        over = f", {r['over']} px over by ≤ {r['most_over']}" if r["over"] else ""
        cells.setdefault(r["scene"], {})[f"{w}x{h} {textures}"] = (
            f"{r['max_abs_away']} ({r['model_max']}){over}"
        )
    lines = [
        f"| {scene} | " + " | ".join(cells[scene].get(c, "—") for c in CASES) + " |"
        for scene in sorted(cells)
    ]
    table = HEADER + "\n".join(lines) + "\n"
    print(table, end="")
    if args.check:
        return
    text = README.read_text()
    marker = re.compile(r"(<!-- browser-bound[^\n]*-->\n).*?(<!-- /browser-bound -->)", re.S)
    if not marker.search(text):
        sys.exit("README.md has no <!-- browser-bound --> … <!-- /browser-bound --> markers")
    README.write_text(marker.sub(lambda m: m.group(1) + table + m.group(2), text))
    print(f"wrote the table into {README}")


if __name__ == "__main__":
    main()
