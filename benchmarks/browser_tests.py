"""What the browser tests add to the suite, and where their time goes (never asserted in tests).

    .venv/bin/python benchmarks/browser_tests.py [--repeats 3] [--whole-suite]

Runs ``tests/test_browser.py`` (the exported pages in headless Chromium and the Tint gate) in
a fresh pytest process ``--repeats`` times and reports the median wall time, with pytest's own
per-test durations of the last run; baseline measured in the same run: the GPU pixel tests
``tests/test_render_pixels.py``, so the ratio is comparable across machines.  With
``--whole-suite`` it also times the rest of the suite without the browser file, so the share
of the browser tests in ``make test`` is printed (slow: the whole suite once per repeat).

Also times the parts once, in this process: Chromium's start, one page's load to
``window.a4wgpu.ready`` plus ``readPixels``, and the Tint gate's batch.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def pytest_seconds(*args: str) -> tuple[float, str]:
    start = time.perf_counter()
    done = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", *args],
        cwd=ROOT, capture_output=True, text=True,
    )  # fmt: skip
    seconds = time.perf_counter() - start
    if done.returncode != 0:
        sys.exit(f"pytest {' '.join(args)} failed:\n{done.stdout[-3000:]}{done.stderr[-2000:]}")
    return seconds, done.stdout


def parts() -> None:
    from a4wgpu.scene.parser import load_scene
    from a4wgpu.web.chromium import Browser
    from a4wgpu.web.export import export_page, read_page_pixels
    from a4wgpu.web.tint import compile_modules, package_modules

    start = time.perf_counter()
    with Browser() as browser, tempfile.TemporaryDirectory() as folder:
        launched = time.perf_counter() - start
        print(f"Chromium start (to Browser.getVersion): {launched:.2f} s  ({browser.version})")
        for scene_path in sorted((ROOT / "scenes").glob("*.xml")):
            scene = load_scene(scene_path)
            t0 = time.perf_counter()
            html = export_page(scene, Path(folder) / scene.name, (200, 150))
            t1 = time.perf_counter()
            read_page_pixels(html, browser)
            t2 = time.perf_counter()
            print(f"  {scene.name:24s} export {t1 - t0:.2f} s, page to ready + readPixels "
                  f"{t2 - t1:.2f} s (200x150)")  # fmt: skip
        modules = package_modules()
        t0 = time.perf_counter()
        reports = compile_modules(modules, browser)
        bad = sum(not r.ok for r in reports)
        print(
            f"Tint gate: {len(modules)} modules in {time.perf_counter() - t0:.2f} s, {bad} failed"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--whole-suite", action="store_true")
    args = parser.parse_args()
    parts()
    browser, baseline, rest = [], [], []
    out = ""
    for _ in range(args.repeats):  # alternate, so that drift hits both alike
        seconds, out = pytest_seconds("tests/test_browser.py", "--durations=8")
        browser.append(seconds)
        baseline.append(pytest_seconds("tests/test_render_pixels.py")[0])
        if args.whole_suite:
            rest.append(pytest_seconds("--ignore=tests/test_browser.py")[0])
    b, base = statistics.median(browser), statistics.median(baseline)
    print(f"\ntests/test_browser.py: {b:.1f} s median of {args.repeats} (process start included)")
    print(f"baseline tests/test_render_pixels.py: {base:.1f} s; ratio {b / base:.2f}")
    if rest:
        r = statistics.median(rest)
        print(f"rest of the suite: {r:.1f} s; the browser tests add {b:.1f} s "
              f"({100 * b / (b + r):.0f} % of {b + r:.1f} s)")  # fmt: skip
    slowest = out[out.find("slowest") :].split("\n\n")[0] if "slowest" in out else ""
    print(f"\npytest's durations, last run:\n{slowest}")


if __name__ == "__main__":
    main()
