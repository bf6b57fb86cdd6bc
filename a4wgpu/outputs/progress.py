"""Progress bars for long work (``compare``, ``report``, ``stress``, big ``texgen``), through
tqdm on stderr; silent when stderr is not a terminal, so logs and pipes stay clean."""

from __future__ import annotations

import sys
from collections.abc import Iterable, Iterator
from typing import TypeVar

T = TypeVar("T")


def enabled() -> bool:
    """True when stderr is a terminal (a person is watching)."""
    return bool(getattr(sys.stderr, "isatty", lambda: False)())


def progress(items: Iterable[T], *, desc: str, total: int | None = None) -> Iterator[T]:
    """``items``, with a tqdm bar on stderr when it is a terminal (left behind: no)."""
    from tqdm import tqdm

    yield from tqdm(items, desc=desc, total=total, disable=not enabled(), leave=False,
                    file=sys.stderr, unit="")  # fmt: skip


def write(line: str, file=None) -> None:
    """Print ``line`` without breaking a bar that is on screen."""
    from tqdm import tqdm

    stream = file or sys.stdout
    tqdm.write(line, file=stream)
    stream.flush()  # a line at a time through pipes too
