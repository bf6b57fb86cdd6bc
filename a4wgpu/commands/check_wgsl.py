"""``a4wgpu check-wgsl FILE ...``: compile WGSL with Chromium's Tint, as a browser would."""

from __future__ import annotations

import argparse
from collections import defaultdict


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "check-wgsl",
        help="compile WGSL shaders with Chromium's WebGPU compiler (Tint)",
        description="Compile each FILE.wgsl in headless Chromium (Tint, WebGPU's own "
        "compiler, which enforces WGSL's uniformity rules that naga in wgpu does not) and "
        "build its pipelines. A shader written for a4wgpu (#include, #if, getDiffuseColor …) "
        "is checked in every variant a material can ask for. --package checks every module "
        "a4wgpu itself assembles. Prints each error and warning at its file:line:col; exit "
        "code 1 if there is any. Needs Chromium (A4WGPU_CHROMIUM names another binary).",
    )
    p.add_argument("files", nargs="*", metavar="FILE", help=".wgsl files")
    p.add_argument(
        "--package", action="store_true", help="also check every WGSL module the package assembles"
    )
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from ..errors import A4Error
    from ..web.chromium import Browser
    from ..web.tint import compile_modules, package_modules, user_modules

    if not args.files and not args.package:
        raise A4Error("name a .wgsl file to check, or pass --package for a4wgpu's own modules")
    groups = [(f, user_modules(f)) for f in args.files]  # bad input fails before the browser
    if args.package:
        groups.append(("a4wgpu's own WGSL", package_modules()))
    failed = 0
    with Browser() as browser:
        reports = compile_modules([m for _, ms in groups for m in ms], browser)
        engine = browser.version
    start = 0
    for label, modules in groups:
        mine = reports[start : start + len(modules)]
        start += len(modules)
        bad = [r for r in mine if not r.ok]
        failed += len(bad)
        verdict = f"{len(bad)} with errors or warnings" if bad else "no errors, no warnings"
        print(f"{label}: {len(mine)} module(s) compiled by {engine} (Tint): {verdict}")
        _print_problems(bad)
    for extra in reports[start:]:
        failed += 1
        _print_problems([extra])
    return 1 if failed else 0


def _print_problems(reports) -> None:
    # The same message in several variants is printed once, with the variants it is in.
    seen: dict[str, list[str]] = defaultdict(list)
    notes: dict[str, list[str]] = {}
    for report in reports:
        for message in report.problems:
            seen[str(message)].append(report.module.name)
            notes.setdefault(
                str(message), [f"    {m}" for m in report.messages if m.kind == "info"]
            )
    for text, variants in seen.items():
        print(text)
        for note in notes[text]:
            print(note)
        shown = "; ".join(variants[:3]) + (
            f"; and {len(variants) - 3} more" if len(variants) > 3 else ""
        )
        print(f"    in {shown}")
