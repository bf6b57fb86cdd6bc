"""Running grading tasks: on local sandbox processes, or on a Dask distributed cluster.

Both run every task through ``Sandbox.run`` (a time limit, a crashed or hung process replaced),
so a task gives the same result on either; results reach ``on_result`` in the calling thread,
one at a time, as they finish.
"""

from __future__ import annotations

import os
import queue
import threading
from collections.abc import Callable, Sequence
from typing import Any

from .sandbox import Sandbox, run_in_thread_sandbox
from .tasks import CRASHED, empty_result


def sandbox_env(workers: int) -> dict[str, str]:
    """The sandboxes' environment: lavapipe's rasterizer threads shared out among the workers
    (each lavapipe would otherwise start one thread per core), unless LP_NUM_THREADS is set."""
    env = dict(os.environ)
    env.setdefault("LP_NUM_THREADS", str(max(1, (os.cpu_count() or 1) // max(1, workers))))
    return env


def run_local(
    tasks: Sequence[dict[str, Any]],
    workers: int,
    time_limit: float,
    on_result: Callable[[dict[str, Any]], None],
) -> int:
    """Run ``tasks`` on ``workers`` sandbox processes; returns how many were replaced."""
    todo: queue.Queue = queue.Queue()
    for task in tasks:
        todo.put(task)
    done: queue.Queue = queue.Queue()
    workers = max(1, min(workers, len(tasks)))
    boxes = [Sandbox(sandbox_env(workers)) for _ in range(workers)]
    stop = threading.Event()

    def work(box: Sandbox) -> None:
        while not stop.is_set():
            try:
                task = todo.get_nowait()
            except queue.Empty:
                return
            try:
                done.put(box.run(task, time_limit))
            except BaseException as exc:  # never lose a task's row
                done.put(empty_result(task, CRASHED, f"{type(exc).__name__}: {exc}"))

    threads = [threading.Thread(target=work, args=(b,), daemon=True) for b in boxes]
    for t in threads:
        t.start()
    finished = False
    try:
        for _ in range(len(tasks)):
            on_result(_next(done))
        finished = True
    finally:
        stop.set()
        for box in boxes:  # interrupted: kill the renders in flight, their rows come next run
            box.close() if finished else box._kill()
        for t in threads:
            t.join(timeout=5)
    return sum(b.replaced for b in boxes)


def _next(results: queue.Queue) -> Any:
    """The next result, waited for in short slices: Ctrl-C is acted on in the main thread, and
    a plain ``get()`` sleeps through a SIGINT that the kernel handed to another thread (a
    worker waiting on its sandbox), until a result arrives — never, while a render hangs."""
    while True:
        try:
            return results.get(timeout=0.2)
        except queue.Empty:
            continue


def connect(address: str) -> Any:
    """A Dask ``Client`` of the scheduler at ``address`` (``tcp://HOST:PORT``), or a clear
    error: Dask is not installed, or nothing answers there."""
    try:
        from distributed import Client
    except ImportError:
        from ..errors import A4Error

        raise A4Error(
            "--scheduler needs Dask: pip install 'a4wgpu[cluster]' (dask + distributed), on "
            "this machine and on every worker"
        ) from None
    from ..errors import A4Error

    try:
        return Client(address, timeout=15)
    except (OSError, TimeoutError, ValueError) as exc:
        raise A4Error(
            f"cannot reach the Dask scheduler at {address} ({exc}); start it with "
            "'dask scheduler' and give the tcp://HOST:PORT it prints"
        ) from None


def run_dask(
    tasks: Sequence[dict[str, Any]],
    client: Any,
    time_limit: float,
    on_result: Callable[[dict[str, Any]], None],
) -> int:
    """Submit ``tasks`` through ``client`` (``connect``); each Dask worker thread keeps its
    own sandbox process.  Returns -1: replacements happen on the workers, uncounted here."""
    from distributed import as_completed

    try:
        futures = {
            client.submit(run_in_thread_sandbox, task, time_limit, pure=False): task
            for task in tasks
        }
        for future in as_completed(futures):
            try:
                result = future.result()
            except Exception as exc:  # the Dask worker itself was lost
                result = empty_result(futures[future], CRASHED, f"{type(exc).__name__}: {exc}")
            on_result(result)
    finally:
        client.close()
    return -1
