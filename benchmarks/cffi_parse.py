"""What a4wgpu/backends/cffi_types.py saves: cffi's own parse of each C type string wgpu-py
asks for in a render, against the parse that declares only the typedef names the string uses,
in one run (median of ``--repeats`` per string; never asserted in tests).

    .venv/bin/python benchmarks/cffi_parse.py [--repeats 5] [--scene scenes/TestScenePhong.xml]

Prints the strings' count, the per-string medians of both parses, their sum (what the first
frame of a fresh process pays, once per string) and the ratio.  docs/cffi_proposal.md quotes
these numbers.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from a4wgpu.backends import cffi_types  # noqa: E402
from a4wgpu.backends.gpu import renderer  # noqa: E402
from a4wgpu.scene.parser import load_scene  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--scene", default=str(ROOT / "scenes" / "TestScenePhong.xml"))
    args = parser.parse_args()
    renderer().prepare(load_scene(args.scene), 16, 12).render()  # SEEN: what a render parses
    from wgpu.backends.wgpu_native._ffi import ffi

    strings = sorted(cffi_types.SEEN)
    p = ffi._parser
    own, fast = [], []
    parses = ((lambda s: cffi_types.cffi_parse_many(p, [s]), own),
              (lambda s: cffi_types.fast_parse_type_and_quals(p, s), fast))  # fmt: skip
    for s in strings:
        for parse, out in parses:
            times = []
            for _ in range(args.repeats):
                t0 = time.perf_counter()
                parse(s)
                times.append(time.perf_counter() - t0)
            out.append(statistics.median(times))
    print(f"cffi {sys.modules['cffi'].__version__}, wgpu-py's ffi with "
          f"{sum(k.startswith('typedef ') for k in p._declarations)} typedefs; "
          f"{len(strings)} type strings in one render of {Path(args.scene).name}")  # fmt: skip
    print(f"cffi's parse:        median {statistics.median(own) * 1e3:7.2f} ms a string, "
          f"{sum(own):6.3f} s in all")  # fmt: skip
    print(f"typedefs it uses:    median {statistics.median(fast) * 1e3:7.2f} ms a string, "
          f"{sum(fast):6.3f} s in all")  # fmt: skip
    print(f"ratio: {sum(own) / sum(fast):.0f}x less")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
