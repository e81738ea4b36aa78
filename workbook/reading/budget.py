"""A time and memory budget for the work on one untrusted file.

`file_budget(path)` raises `SubmissionTimeoutError` in the block when it runs longer than
`TIME_LIMIT_S`, and turns the process's address space beyond `MEMORY_LIMIT_MB` more than
it used on entry into a `MemoryError`, which the caller reports as that file's fault.
The limits are set on entry and restored on exit, so a subprocess started outside the
block (LibreOffice) is not bound by them.  Where the platform has no ``setitimer`` or
``RLIMIT_AS`` (Windows), or outside the main thread, the block runs unbounded.
"""

from __future__ import annotations

import contextlib
import signal
import threading
from collections.abc import Iterator
from pathlib import Path

from ..errors import SubmissionTimeoutError

try:
    import resource
except ImportError:  # pragma: no cover - Windows
    resource = None  # type: ignore[assignment]

__all__ = ["TIME_LIMIT_S", "MEMORY_LIMIT_MB", "file_budget"]

TIME_LIMIT_S = 8.0
"""Reading and grading an exercise takes milliseconds; a file taking longer is hostile."""
MEMORY_LIMIT_MB = 400
"""Address space a file may add; reading an exercise adds a few MB."""


def _address_space() -> int | None:
    """The process's current virtual size in bytes (Linux), else None."""
    try:
        with open("/proc/self/statm", "rb") as handle:
            pages = int(handle.read().split()[0])
    except (OSError, ValueError, IndexError):
        return None
    return pages * resource.getpagesize()


@contextlib.contextmanager
def file_budget(path: str | Path, *, seconds: float = TIME_LIMIT_S,
                megabytes: int = MEMORY_LIMIT_MB) -> Iterator[None]:
    """Bound the block's time and memory (see the module docstring)."""
    name = Path(path).name
    timed = hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread()
    previous_handler = None
    if timed:
        def expire(_signum, _frame):
            raise SubmissionTimeoutError(
                f"{name}: checking it took more than {seconds:g} s and was stopped; "
                "an exercise is checked in milliseconds, so hand in a fresh copy")

        previous_handler = signal.signal(signal.SIGALRM, expire)
        signal.setitimer(signal.ITIMER_REAL, seconds)
    limited = None
    if resource is not None and megabytes:
        current = _address_space()
        soft, hard = resource.getrlimit(resource.RLIMIT_AS)
        if current is not None:
            wanted = current + megabytes * 1024 * 1024
            if hard == resource.RLIM_INFINITY or wanted < hard:
                if soft == resource.RLIM_INFINITY or wanted < soft:
                    resource.setrlimit(resource.RLIMIT_AS, (wanted, hard))
                    limited = (soft, hard)
    try:
        yield
    finally:
        if limited is not None:
            resource.setrlimit(resource.RLIMIT_AS, limited)
        if timed:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, previous_handler)
