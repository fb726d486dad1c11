"""Tasks run in spawned worker processes, their results in the tasks' order.

``map_in_order(function, tasks, workers, bar)`` is ``[function(t) for t in tasks]`` spread over
``workers`` processes (``concurrent.futures`` with the ``spawn`` context: no state is forked
from the parent, numba's threads and torch's included). Each worker runs one numba thread and,
where asked, one torch thread: on a 2-core machine two processes of several threads each
would contend for the cores. No worker outlives the call: on Ctrl-C, SIGTERM or a task's error
the parent ends them before it raises, and a worker whose parent is killed outright exits by
itself. With one worker the tasks run in this process, on one thread each meanwhile.
"""

from __future__ import annotations

import os
import signal
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from contextlib import contextmanager
from multiprocessing import get_context
from typing import Any, TypeVar

from tqdm.auto import tqdm

__all__ = ["map_in_order"]

T = TypeVar("T")
R = TypeVar("R")


def map_in_order(
    function: Callable[[T], R], tasks: Sequence[T], workers: int, bar: tqdm, torch_threads: bool
) -> list[R]:
    """``function`` of every task, in the tasks' order (module docstring); ``bar`` counts the
    finished tasks. ``function`` and the tasks must pickle (a module-level function)."""
    if workers == 1:
        with _one_thread(torch_threads):
            results = []
            for task in tasks:
                results.append(function(task))
                bar.update(1)
            return results
    return _run_pool(function, tasks, workers, bar, torch_threads)


@contextmanager
def _one_thread(torch_threads: bool) -> Iterator[None]:
    """One numba (and torch) thread in this process meanwhile; the counts restored after."""
    import numba

    threads = numba.get_num_threads()
    numba.set_num_threads(1)
    torch_before = None
    if torch_threads:
        import torch

        torch_before = torch.get_num_threads()
        torch.set_num_threads(1)
    try:
        yield
    finally:
        numba.set_num_threads(threads)
        if torch_before is not None:
            torch.set_num_threads(torch_before)


def _init_worker(torch_threads: bool) -> None:
    """One numba and one torch thread a worker; Ctrl-C is the parent's to handle, and a
    worker whose parent is gone (killed outright) exits instead of running on alone."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    parent = os.getppid()

    def orphaned() -> None:
        while os.getppid() == parent:
            time.sleep(1.0)
        os._exit(1)

    threading.Thread(target=orphaned, daemon=True).start()
    import numba

    numba.set_num_threads(1)
    if torch_threads:
        import torch

        torch.set_num_threads(1)


def _run_pool(
    function: Callable[[T], R], tasks: Sequence[T], workers: int, bar: tqdm, torch_threads: bool
) -> list[R]:
    """Every task's result, in the tasks' order, from ``workers`` spawned processes."""
    results: list[Any] = [None] * len(tasks)
    pool = ProcessPoolExecutor(
        workers, mp_context=get_context("spawn"), initializer=_init_worker,
        initargs=(torch_threads,),
    )  # fmt: skip
    terminate = _terminate_as_exit()
    try:
        index = {pool.submit(function, task): i for i, task in enumerate(tasks)}
        pending: set[Future] = set(index)
        while pending:
            done, pending = wait(pending, return_when=FIRST_COMPLETED)
            for future in done:
                results[index[future]] = future.result()
                bar.update(1)
    except BaseException:
        # Ctrl-C, SIGTERM or a task's error: no worker may outlive this call (the pool's own
        # shutdown would wait for the tasks under way)
        processes = list(getattr(pool, "_processes", {}).values())
        pool.shutdown(wait=False, cancel_futures=True)
        for process in processes:
            process.terminate()
        for process in processes:
            process.join()
        raise
    finally:
        if terminate is not None:
            signal.signal(signal.SIGTERM, terminate)
    pool.shutdown()
    return results


def _terminate_as_exit() -> Any:
    """SIGTERM raises SystemExit in this process meanwhile, so the pool's workers are ended as
    on Ctrl-C; returns the handler to restore (None off the main thread, where none is set)."""
    if threading.current_thread() is not threading.main_thread():
        return None
    if signal.getsignal(signal.SIGTERM) is None:  # a handler from outside Python: left alone
        return None

    def leave(signum: int, frame: Any) -> None:
        raise SystemExit(128 + signum)

    return signal.signal(signal.SIGTERM, leave)
