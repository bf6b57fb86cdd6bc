"""``a4wgpu probe [--count N]``: each WGSL lighting term on the GPU against float64."""

from __future__ import annotations

import argparse
import time


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "probe", help="measure each WGSL lighting term's float32 error on the GPU",
        description="Run every term of wgsl/chunks/lighting.wgsl (Blinn-Phong specular, "
        "Fresnel, Beckmann D, G, the Cook-Torrance BRDF, the reflection direction) in a compute "
        "shader over sweeps of angles and parameters, compare with float64 on the same float32 "
        "inputs, and print per term the max relative error and ULPs, the stated bound, and "
        "where the worst case sits (a markdown table with --markdown). Exit code 1 if a term "
        "is over its bound.",
    )  # fmt: skip
    p.add_argument("--count", type=int, default=200_000, metavar="N",
                   help="probes per term (default 200000)")  # fmt: skip
    p.add_argument("--seed", type=int, default=4620, help="seed of the random sweeps")
    p.add_argument("--markdown", action="store_true",
                   help="a markdown table (as in docs/probes.md) instead of text")  # fmt: skip
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from ..diagnostics.probes import format_table, format_text, run_probes
    from ..errors import A4Error

    if not 1 <= args.count <= 4_000_000:
        raise A4Error(f"--count must be between 1 and 4000000, got {args.count}")
    start = time.perf_counter()
    results = run_probes(args.count, seed=args.seed)
    print(format_table(results) if args.markdown else format_text(results))
    print(f"\n{len(results)} terms, {args.count} probes each, {time.perf_counter() - start:.1f} s")
    return 0 if all(r.within_bound for r in results) else 1
