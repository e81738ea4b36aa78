"""Spread per-file work (building exercises, checking submissions) over the machine's cores."""

from __future__ import annotations

import contextlib
import ctypes
import ctypes.util
import gc
import os
import signal
from collections.abc import Callable, Iterable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor
from typing import Any

__all__ = ["PARALLEL_FROM", "default_workers", "long_lived_frozen", "process_map"]

PARALLEL_FROM = 8
"""Below this many jobs a process pool costs more to start than it saves."""

MAX_CHUNK = 8
"""The most jobs a worker is sent at once (a class of 300 sends 4 at a time)."""

_SHARED: Any = None


def default_workers(n_jobs: int) -> int:
    """Two processes on a multi-core machine for ``PARALLEL_FROM`` jobs or more, else one."""
    return min(2, os.cpu_count() or 1) if n_jobs >= PARALLEL_FROM else 1


_PR_SET_PDEATHSIG = 1  # linux/prctl.h


def die_with_parent(parent: int) -> None:
    """Have the kernel kill this process when its parent dies (Linux), even by ``kill -9``.

    Elsewhere nothing is done: the pool's own shutdown ends its workers on a normal exit.
    """
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or None, use_errno=True)
        libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    except (OSError, AttributeError):
        return
    if os.getppid() != parent:  # the parent died before prctl took effect
        os._exit(1)


def _share(value: Any, parent: int) -> None:
    global _SHARED
    die_with_parent(parent)
    _SHARED = value
    # What the worker inherited lives as long as it does: kept out of the collector's
    # scans, its pages are not copied from the parent's by the collector touching them.
    gc.freeze()


def _call_with_shared(job: tuple[Callable, Any]) -> Any:
    func, item = job
    return func(item, _SHARED)


@contextlib.contextmanager
def long_lived_frozen(young: int | None = None) -> Iterator[None]:
    """Exempt what exists now (modules, a class key, the caller's own objects) from
    garbage collection while a class is made or checked, here and in the workers forked
    meanwhile; with ``young``, collect the young objects only every ``young``
    allocations.  Each file makes thousands of objects, and every collection of the
    oldest generation would otherwise walk the whole heap again.  What the caller froze
    itself is left as it is (nothing is done then)."""
    if gc.get_freeze_count():
        yield
        return
    thresholds = gc.get_threshold()
    gc.freeze()
    if young is not None:
        gc.set_threshold(young, *thresholds[1:])
    try:
        yield
    finally:
        gc.set_threshold(*thresholds)
        gc.unfreeze()


@contextlib.contextmanager
def _collector_paused(paused: bool) -> Iterator[None]:
    """No garbage collection (when ``paused``) while the results of a pool are gathered."""
    enabled = paused and gc.isenabled()
    if enabled:
        gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()


@contextlib.contextmanager
def process_map(func: Callable, jobs: Sequence, workers: int | None = None, *,
                shared: Any = None, pause_collector: bool = False) -> Iterator[Iterable]:
    """Yield ``func(job, shared)`` for every job, in order, computed by ``workers`` processes.

    ``shared`` (a class key, say) goes to each worker once, not with every job: a large
    object pickled per chunk of jobs would cost more than the work.  ``func`` and the
    jobs must pickle when ``workers > 1``; with one worker they run here.

    ``pause_collector`` keeps the garbage collector off while the workers' results are
    gathered (here, not in the workers), for results that live as long as the run: every
    collection of the oldest objects would walk all those gathered so far again.
    """
    workers = default_workers(len(jobs)) if workers is None else workers
    if workers <= 1:
        yield (func(job, shared) for job in jobs)
        return
    with ProcessPoolExecutor(max_workers=workers, initializer=_share,
                             initargs=(shared, os.getpid())) as pool, \
            _collector_paused(pause_collector):
        # Small chunks: the last one leaves a worker idle for at most a few jobs, in a
        # class of 3 000 as in one of 300.
        yield pool.map(_call_with_shared, [(func, job) for job in jobs],
                       chunksize=max(1, min(MAX_CHUNK, len(jobs) // (32 * workers))))
