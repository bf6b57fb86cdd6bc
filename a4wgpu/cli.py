"""The ``a4wgpu`` command line.  Each subcommand lives in ``a4wgpu/commands/<name>.py`` and
exposes ``register(subparsers)``; errors print one paragraph on stderr and exit with code 2."""

from __future__ import annotations

import argparse
import contextlib
import importlib
import os
import re
import sys
import traceback
import warnings
from collections.abc import Callable, Sequence
from typing import NoReturn

from . import __version__
from .errors import A4Error, A4Warning, did_you_mean

# Subcommand modules under a4wgpu/commands, in the order ``--help`` lists them.
COMMANDS = (
    "render", "plan", "view", "compare", "translate", "stress", "texgen", "probe", "report",
    "export", "check_wgsl", "grade",
)  # fmt: skip

EXIT_USER_ERROR = 2
EXIT_INTERNAL_ERROR = 3
EXIT_INTERRUPTED = 130
EXIT_BROKEN_PIPE = 141  # 128 + SIGPIPE, what a shell reports for a tool killed by the signal


class ArgumentParser(argparse.ArgumentParser):
    """argparse's parser, its errors one paragraph as every error of the package: what is
    wrong, the closest choice where a word is misspelt, and where the usage is (exit 2)."""

    def error(self, message: str) -> NoReturn:
        m = re.match(r"argument (\S+): invalid choice: '(.*?)' \(choose from (.*)\)$", message)
        if m:
            choices = re.findall(r"'([^']*)'", m.group(3))
            close = did_you_mean(m.group(2), choices)
            message = (f"argument {m.group(1)}: invalid choice {m.group(2)!r}"
                       f"{f' (did you mean {close}?)' if close else ''}; choose from "
                       + ", ".join(choices))  # fmt: skip
        self.exit(EXIT_USER_ERROR, f"{self.prog}: error: {message}; see '{self.prog} --help'\n")


def build_parser() -> argparse.ArgumentParser:
    parser = ArgumentParser(
        prog="a4wgpu",
        description="Render the CS 4620 shader scenes through WebGPU (WGSL), the translated "
        "GLSL 1.20 reference, or a numpy float64 reference.",
    )
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMANDS:
        importlib.import_module(f".commands.{name}", __package__).register(subparsers)
    scenes = subparsers.add_parser(
        "scenes", help="list the bundled scenes (each usable by name, e.g. TestScenePhong)",
        description="List the scenes shipped with the package. Every command that takes a "
        "SCENE accepts these bare names from any folder.",
    )  # fmt: skip
    scenes.set_defaults(run=_run_scenes)
    return parser


def _run_scenes(args: argparse.Namespace) -> int:
    from .commands import list_scenes

    print(list_scenes())
    return 0


def parse_args(parser: argparse.ArgumentParser, argv: Sequence[str] | None) -> argparse.Namespace:
    """Like ``parser.parse_args``, but an unknown option is reported by its subcommand (with
    that command's usage and the closest option), not by the top-level parser."""
    args, extra = parser.parse_known_args(argv)
    if args.command is None:
        parser.error(f"name a COMMAND before {' '.join(extra)}".rstrip())
    if extra:
        sub = _subparser(parser, args.command)
        message = f"unrecognized arguments: {' '.join(extra)}"
        options = [o for a in sub._actions for o in a.option_strings]
        for word in extra:
            close = did_you_mean(word, options)
            if word.startswith("-") and close:
                message += f" (did you mean {close}?)"
                break
        sub.error(message)
    return args


def _subparser(parser: argparse.ArgumentParser, name: str) -> argparse.ArgumentParser:
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return action.choices[name]
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``a4wgpu`` console script; returns the exit code."""
    parser = build_parser()
    if not (sys.argv[1:] if argv is None else list(argv)):  # plain `a4wgpu`: what it can do
        parser.print_help()
        return 0
    args = parse_args(parser, argv)
    try:
        if getattr(args, "adapter", None):
            from .backends.device import set_adapter

            set_adapter(args.adapter)
        with warnings.catch_warnings():
            warnings.simplefilter("always", A4Warning)
            warnings.showwarning = _scene_warning_printer(warnings.showwarning)
            return int(args.run(args) or 0)
    except BrokenPipeError:
        return _quiet_broken_pipe()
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


def _scene_warning_printer(show: Callable[..., None]) -> Callable[..., None]:
    """A ``warnings.showwarning`` that prints each scene warning (A4Warning) once per command as
    ``a4wgpu: warning: …`` (compare loads a scene once per backend); other warnings go to
    ``show``."""
    printed: set[str] = set()

    def showwarning(message, category, filename, lineno, file=None, line=None):
        if not issubclass(category, A4Warning):
            return show(message, category, filename, lineno, file, line)
        if str(message) not in printed:
            printed.add(str(message))
            print(f"a4wgpu: warning: {message}", file=sys.stderr)

    return showwarning


def _quiet_broken_pipe() -> int:
    """The reader of stdout went away (``| head``): exit quietly as Unix tools do.  stdout is
    pointed at /dev/null so the interpreter's final flush does not complain again."""
    with contextlib.suppress(OSError):
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    return EXIT_BROKEN_PIPE


if __name__ == "__main__":
    sys.exit(main())
