"""Size and first-frame time of the exported pages of the course's five scenes.

    .venv/bin/python benchmarks/web_pages.py [--size 800x600] [--repeats 2] [--code DIR]

Exports each of TestScenePhong, TestSceneCookTorrance, TestSceneNormalMapped,
TestSceneReflection and TestSceneDispMapped twice — with the generated stand-in textures and
with course-size texture files (``tests/course_assets.py``: 1k/2k JPEG and PNG, 2048² JPEG
cube faces) — as a folder, and prints the page's total size and the time headless Chromium
takes from navigation to ``window.a4wgpu.ready`` (the first frame drawn; median of
``--repeats``), with the page's own marks of that load (``window.a4wgpu.timings``, ms since
navigation): when its scripts had run (``start``) and when every texture was uploaded.
``--code DIR`` imports a4wgpu from another checkout (e.g. an older commit
unpacked with ``git archive``), so before and after are measured by the same script on the
same machine; the baseline printed with each time is Chromium's load of an empty page in the
same run.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCENES = ("TestScenePhong", "TestSceneCookTorrance", "TestSceneNormalMapped",
          "TestSceneReflection", "TestSceneDispMapped")  # fmt: skip
MARKS = ("start", "textures")  # of window.a4wgpu.timings


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--size", default="800x600")
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--code", type=Path, default=ROOT, help="the a4wgpu checkout to measure")
    args = parser.parse_args()
    sys.path.insert(0, str(args.code))
    sys.path.insert(1, str(ROOT / "tests"))
    from course_assets import make_course_assets

    from a4wgpu.scene.parser import load_scene
    from a4wgpu.web import chromium
    from a4wgpu.web.export import export_page

    width, height = (int(v) for v in args.size.split("x"))
    work = Path(tempfile.mkdtemp(prefix="a4wgpu-web-bench-"))
    assets = make_course_assets(work / "assets")
    print(f"a4wgpu from {args.code}; pages at {width}x{height}; median of {args.repeats} loads")
    print(
        f"{'scene':24} {'textures':9} {'page MB':>8} {'first frame s':>14} {'empty page s':>13}"
        f" {'scripts run s':>14} {'textures in s':>14}"
    )
    with chromium.Browser() as browser:
        for name in SCENES:
            for label, asset_path in (("generated", ()), ("files", (assets,))):
                scene = load_scene(ROOT / "scenes" / f"{name}.xml", asset_path=asset_path)
                html = export_page(scene, work / f"{name}-{label}", (width, height))
                size = sum(f.stat().st_size for f in html.parent.rglob("*") if f.is_file()) / 1e6
                times, empty, marks = [], [], []
                for _ in range(args.repeats):
                    page = browser.new_page()
                    start = time.perf_counter()
                    page.goto("about:blank")
                    empty.append(time.perf_counter() - start)
                    start = time.perf_counter()
                    page.goto(html.as_uri(), timeout=120)
                    page.evaluate("window.a4wgpu.ready", timeout=120)
                    times.append(time.perf_counter() - start)
                    marks.append(page.evaluate("window.a4wgpu.timings"))
                    page.close()
                ms = statistics.median(times)
                run, tex = (statistics.median(m[k] / 1e3 for m in marks) for k in MARKS)
                print(
                    f"{name:24} {label:9} {size:8.1f} {ms:14.2f} {statistics.median(empty):13.3f}"
                    f" {run:14.2f} {tex:14.2f}"
                )


if __name__ == "__main__":
    main()
