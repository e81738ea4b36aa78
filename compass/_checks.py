"""Small input checks shared by the core modules (raise, never assert)."""

from __future__ import annotations

import math

import numpy as np

from .errors import InputError, NonFiniteInputError

__all__ = ["finite_array", "finite_scalar", "whole_number", "curve_values"]


def finite_array(name: str, value) -> np.ndarray:
    """Return ``value`` as a float array, or raise `NonFiniteInputError` naming ``name``."""
    try:
        array = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise NonFiniteInputError(f"{name} must be numbers, got {value!r}") from None
    if not np.isfinite(array).all():
        raise NonFiniteInputError(f"{name} must be finite numbers, got {value!r}")
    return array


def finite_scalar(name: str, value) -> float:
    """Return ``value`` as a float, or raise `NonFiniteInputError` naming ``name``."""
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise NonFiniteInputError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(number):
        raise NonFiniteInputError(f"{name} must be finite, got {value!r}")
    return number


def whole_number(name: str, value, low: int = 0) -> int:
    """Return ``value`` as an int, or raise `InputError` unless it is an integer ≥ ``low``.

    ``bool`` is refused (True is no order); numpy integers are accepted.
    """
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < low:
        what = "a non-negative integer" if low == 0 else f"an integer >= {low}"
        raise InputError(f"{name} must be {what}, got {value!r}")
    return int(value)


def curve_values(name: str, curve, x: np.ndarray) -> np.ndarray:
    """``curve(x)`` as a float array, one finite value per element of ``x``.

    Raises
    ------
    InputError
        If the curve returns another shape than ``x``'s.
    NonFiniteInputError
        If it returns NaN or an infinity.
    """
    values = np.asarray(curve(x), dtype=float)
    if values.shape != np.shape(x):
        raise InputError(
            f"{name} must return one value per heading (shape {np.shape(x)}), got shape {values.shape}"
        )
    return finite_array(f"{name} values", values)


def read_file_bytes(path, what: str, error: type[Exception] = InputError,
                    max_bytes: int | None = None) -> bytes:
    """The bytes of the file at ``path``, or ``error`` (an exception class) with one line
    that names the file and says what to give instead; ``what`` names the file expected
    ('a heading,deviation CSV').  A file over ``max_bytes`` is refused unread."""
    from pathlib import Path

    path = Path(path)
    try:
        if max_bytes is not None and (size := path.stat().st_size) > max_bytes:
            raise error(f"{path}: {size} bytes is too large for {what}")
        return path.read_bytes()
    except FileNotFoundError:
        raise error(f"{path}: no such file; give the path of {what}") from None
    except IsADirectoryError:
        raise error(f"{path}: is a folder; give the path of {what}") from None
    except OSError as exc:
        raise error(f"{path}: cannot read it ({exc.strerror})") from None


def read_utf8_text(path, what: str) -> str:
    """The text of the UTF-8 file at ``path`` (a byte-order mark allowed), or an
    `InputError` that names the file and says what to give instead (`read_file_bytes`)."""
    try:
        return read_file_bytes(path, what).decode("utf-8-sig")
    except UnicodeDecodeError:
        raise InputError(f"{path}: not UTF-8 text; save the CSV as UTF-8") from None
