"""Progress bars for long work (``compare``, ``report``, ``stress``, big ``texgen``), through
tqdm on stderr; silent when stderr is not a terminal, so logs and pipes stay clean."""

from __future__ import annotations

import concurrent.futures
import sys
from collections.abc import Callable, Iterable, Iterator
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


def busy(desc: str, work: Callable[[], T]) -> T:
    """``work()``, with a tqdm line counting the seconds on a terminal (one long step, such as
    generating a big texture, has no steps to count)."""
    if not enabled():
        return work()
    from tqdm import tqdm

    pool = concurrent.futures.ThreadPoolExecutor(max_workers=1)
    try:
        future = pool.submit(work)
        with tqdm(desc=desc, file=sys.stderr, leave=False, bar_format="{desc}: {elapsed}") as bar:
            while not future.done():
                concurrent.futures.wait([future], timeout=0.1)
                bar.refresh()
        return future.result()
    finally:
        pool.shutdown(wait=False, cancel_futures=True)  # Ctrl-C does not wait for the work
