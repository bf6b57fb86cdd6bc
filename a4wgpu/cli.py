"""The ``a4wgpu`` command line.  Each subcommand lives in ``a4wgpu/commands/<name>.py`` and
exposes ``register(subparsers)``; errors print one paragraph on stderr and exit with code 2."""

from __future__ import annotations

import argparse
import importlib
import os
import sys
import traceback
from collections.abc import Sequence

from .errors import A4Error

# Subcommand modules under a4wgpu/commands, in the order ``--help`` lists them.
COMMANDS = ("render", "plan", "view", "compare", "translate", "stress", "texgen", "probe", "report")

EXIT_USER_ERROR = 2
EXIT_INTERNAL_ERROR = 3
EXIT_INTERRUPTED = 130


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="a4wgpu",
        description="Render the CS 4620 shader scenes through WebGPU (WGSL), the translated "
        "GLSL 1.20 reference, or a numpy float64 reference.",
    )
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for name in COMMANDS:
        importlib.import_module(f".commands.{name}", __package__).register(subparsers)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``a4wgpu`` console script; returns the exit code."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        if getattr(args, "adapter", None):
            from .backends.device import set_adapter

            set_adapter(args.adapter)
        return int(args.run(args) or 0)
    except A4Error as exc:
        print(f"a4wgpu: error: {exc}", file=sys.stderr)
        return EXIT_USER_ERROR
    except KeyboardInterrupt:
        print("a4wgpu: interrupted; no partial output was written", file=sys.stderr)
        return EXIT_INTERRUPTED
    except Exception as exc:  # a bug of ours: say so in one paragraph, trace only on request
        if os.environ.get("A4WGPU_DEBUG"):
            traceback.print_exc()
        print(
            f"a4wgpu: internal error: {type(exc).__name__}: {exc}. This is a bug in a4wgpu; "
            "rerun with A4WGPU_DEBUG=1 for a traceback and report it.",
            file=sys.stderr,
        )
        return EXIT_INTERNAL_ERROR


if __name__ == "__main__":
    sys.exit(main())
