"""A small evaluator of the spreadsheet formulas the workbooks write, and their references.

Grading follows an error through: a cell that disagrees with the key may still be right
*for the student's own upstream answers* (their coefficients, their K and y …).  To
know what those answers imply, the ledger's formula of the cell is evaluated here on
the student's values.  Only the subset of the formula language the layout writes is
understood: numbers, array constants (``{1,2,3}``), cell and range references (``A5``,
``$K$5``, ``'Swing 24'!A5``, ``$A$1:$A$360``), defined names, the operators
``+ - * / ^ %`` and comparisons with spreadsheet precedence (negation binds before
``^``: ``-2^2 = 4``), and the functions of `FUNCTIONS`.  Values are 2-D float arrays
broadcast as a spreadsheet broadcasts a column against a row; a text or empty input
is NaN, so any result built on it is NaN (never "consistent").

`references` lists what a formula reads, for the dependency graph of the ledger
(`workbook.writing.ledger.Ledger.reads`); `evaluate` computes it through a `Resolver`, by
`compile_formula`: each formula parsed and turned into closures once, then run for
every submission of a class.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache
from typing import Protocol

import numpy as np

__all__ = [
    "FormulaError",
    "Ref",
    "Resolver",
    "FUNCTIONS",
    "ELEMENTWISE",
    "parse",
    "references",
    "compile_formula",
    "evaluate",
    "cell_value",
    "filled_down",
    "column_form",
]


class FormulaError(ValueError):
    """A formula outside the subset this evaluator understands."""


@dataclass(frozen=True)
class Ref:
    """What a formula reads: a cell or range (``sheet`` '' = the formula's own sheet), or a
    defined name (``name``; ``ref`` is then '')."""

    sheet: str = ""
    ref: str = ""
    name: str = ""


class Resolver(Protocol):
    """Where `evaluate` finds the values a formula reads (2-D float arrays)."""

    def cells(self, sheet: str, ref: str) -> np.ndarray: ...

    def name(self, name: str) -> np.ndarray: ...


_TOKEN = re.compile(r"""
    (?P<space>\s+)
  | (?P<number>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)
  | (?P<string>"(?:[^"]|"")*")
  | (?P<ref>(?:(?:'(?:[^']|'')+'|[A-Za-z_][\w.]*)!)?
            \$?[A-Za-z]{1,3}\$?\d+(?::\$?[A-Za-z]{1,3}\$?\d+)?(?![\w(]))
  | (?P<func>[A-Za-z_][\w.]*(?=\())
  | (?P<name>[A-Za-z_\\][\w.]*)
  | (?P<op><>|<=|>=|[-+*/^&=<>%(),;{}])
""", re.VERBOSE)

_BINARY = {"=": 1, "<>": 1, "<": 1, ">": 1, "<=": 1, ">=": 1, "&": 2, "+": 3, "-": 3,
           "*": 4, "/": 4, "^": 5}
_PREFIX_POWER = 6  # negation binds tighter than ^ in every spreadsheet


def _tokens(text: str) -> list[tuple[str, str]]:
    out, pos = [], 0
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if m is None:
            raise FormulaError(f"cannot read {text[pos:pos + 20]!r}")
        pos = m.end()
        if m.lastgroup != "space":
            out.append((m.lastgroup, m.group()))
    return out


class _Parser:
    """Pratt parser into tuples: ('num', v), ('arr', rows), ('ref', Ref), ('name', Ref),
    ('neg', x), ('pct', x), ('bin', op, a, b), ('call', NAME, args)."""

    def __init__(self, text: str) -> None:
        self.toks = _tokens(text)
        self.i = 0

    def peek(self) -> tuple[str, str] | None:
        return self.toks[self.i] if self.i < len(self.toks) else None

    def take(self, value: str | None = None) -> tuple[str, str]:
        tok = self.peek()
        if tok is None or (value is not None and tok[1] != value):
            raise FormulaError(f"expected {value or 'more'} at token {self.i}")
        self.i += 1
        return tok

    def expr(self, power: int = 0) -> tuple:
        left = self.atom()
        while True:
            tok = self.peek()
            if tok is None or tok[0] != "op":
                return left
            if tok[1] == "%":
                self.i += 1
                left = ("pct", left)
                continue
            p = _BINARY.get(tok[1])
            if p is None or p <= power:
                return left
            self.i += 1
            # ^ is left-associative in spreadsheets: 2^3^2 = 64
            left = ("bin", tok[1], left, self.expr(p))

    def atom(self) -> tuple:
        kind, text = self.take()
        if kind == "number":
            return ("num", float(text))
        if kind == "string":
            return ("str", text[1:-1].replace('""', '"'))
        if kind == "ref":
            sheet, _, ref = text.rpartition("!")
            sheet = sheet[1:-1].replace("''", "'") if sheet.startswith("'") else sheet
            return ("ref", Ref(sheet, ref.replace("$", "").upper()))
        if kind == "name":
            if text.upper() in ("TRUE", "FALSE"):
                return ("num", float(text.upper() == "TRUE"))
            return ("name", Ref(name=text))
        if kind == "func":
            self.take("(")
            args = []
            if self.peek() != ("op", ")"):
                args.append(self.expr())
                while self.peek() in (("op", ","), ("op", ";")):
                    self.i += 1
                    args.append(self.expr())
            self.take(")")
            return ("call", text.upper().removeprefix("_XLFN."), tuple(args))
        if text == "(":
            inner = self.expr()
            self.take(")")
            return inner
        if text in ("-", "+"):
            operand = self.expr(_PREFIX_POWER)
            return ("neg", operand) if text == "-" else operand
        if text == "{":
            return self.array()
        raise FormulaError(f"unexpected {text!r}")

    def array(self) -> tuple:
        rows, row = [], []
        while True:
            sign = -1.0 if self.peek() == ("op", "-") else 1.0
            if sign < 0:
                self.i += 1
            kind, text = self.take()
            if kind != "number":
                raise FormulaError(f"array constant holds {text!r}, not a number")
            row.append(sign * float(text))
            sep = self.take()[1]
            if sep == "}":
                rows.append(row)
                break
            if sep == ";":
                rows.append(row)
                row = []
            elif sep != ",":
                raise FormulaError(f"unexpected {sep!r} in an array constant")
        if len({len(r) for r in rows}) != 1:
            raise FormulaError("array constant rows differ in length")
        return ("arr", tuple(tuple(r) for r in rows))


@lru_cache(maxsize=4096)
def parse(formula: str) -> tuple:
    """The syntax tree of ``formula`` (with or without its leading '='), cached."""
    text = formula[1:] if formula.startswith("=") else formula
    parser = _Parser(text)
    tree = parser.expr()
    if parser.peek() is not None:
        raise FormulaError(f"unexpected {parser.peek()[1]!r} after the formula")
    return tree


def references(formula: str) -> list[Ref]:
    """Every cell, range and defined name ``formula`` reads, in order, without repeats.
    A range read only for its shape (``ROW($A$1:$A$360)``) is not a reference."""
    found: list[Ref] = []

    def walk(node: tuple) -> None:
        kind = node[0]
        if kind in ("ref", "name"):
            if node[1] not in found:
                found.append(node[1])
        elif kind in ("neg", "pct"):
            walk(node[1])
        elif kind == "bin":
            walk(node[2])
            walk(node[3])
        elif kind == "call" and node[1] not in ("ROW", "COLUMN"):  # IF: both branches
            for arg in node[2]:
                walk(arg)

    walk(parse(formula))
    return found


def _as2d(x: float | np.ndarray) -> np.ndarray:
    a = np.asarray(x, dtype=float)
    return a.reshape(1, 1) if a.ndim == 0 else (a.reshape(1, -1) if a.ndim == 1 else a)


def _numbers(*args: np.ndarray) -> np.ndarray:
    """The numbers of the arguments, flattened, as SUM/COUNT/MAX read a range."""
    flat = np.concatenate([a.ravel() for a in args]) if args else np.zeros(0)
    return flat[np.isfinite(flat)]


def _linest(y: np.ndarray, x: np.ndarray) -> np.ndarray:
    """LINEST(y, x) with a constant: ``[m_k … m_1, b]`` (the last column of x first).
    The columns are scaled to unit size before the least-squares solve (a polynomial in
    degrees spans 360⁶), which is what keeps the result within 1e-9 of the core's."""
    yv = y.ravel()
    if x.shape[0] != yv.size:
        x = x.T
    if x.shape[0] != yv.size or not (np.all(np.isfinite(x)) and np.all(np.isfinite(yv))):
        return np.full((1, (x.shape[1] if x.ndim == 2 else 1) + 1), np.nan)
    design = np.column_stack([x, np.ones(yv.size)])
    scale = np.max(np.abs(design), axis=0)
    scale[scale == 0] = 1.0
    q, r = np.linalg.qr(design / scale)
    coef = np.linalg.solve(r, q.T @ yv) / scale
    return np.concatenate([coef[-2::-1], coef[-1:]]).reshape(1, -1)


def _index(a: np.ndarray, row: np.ndarray, col: np.ndarray | None = None) -> np.ndarray:
    r = int(row.ravel()[0])
    c = int(col.ravel()[0]) if col is not None else 1
    if a.shape[0] == 1 and col is None:
        r, c = 1, r
    if not (1 <= r <= a.shape[0] and 1 <= c <= a.shape[1]):
        raise FormulaError("INDEX outside the range (#REF!)")
    return a[r - 1:r, c - 1:c]


def _sumproduct(*args: np.ndarray) -> np.ndarray:
    product = args[0]
    for a in args[1:]:
        if a.shape != product.shape:
            raise FormulaError("SUMPRODUCT of ranges of different sizes (#VALUE!)")
        product = product * a
    return _as2d(np.nansum(np.where(np.isnan(product), np.nan, product)))


def _reduce(fn: Callable[[np.ndarray], float]) -> Callable[..., np.ndarray]:
    def apply(*args: np.ndarray) -> np.ndarray:
        values = _numbers(*args)
        return _as2d(fn(values) if values.size else 0.0)
    return apply


def _square(a: np.ndarray, fn: Callable[[np.ndarray], np.ndarray]) -> np.ndarray:
    """MINVERSE/MDETERM of a square matrix; #VALUE! (NaN) for a non-number, #NUM! for a
    singular one."""
    if a.ndim != 2 or a.shape[0] != a.shape[1]:
        raise FormulaError("MINVERSE/MDETERM of a range that is not square (#VALUE!)")
    if not np.all(np.isfinite(a)):
        return np.full_like(fn(np.eye(a.shape[0])), np.nan, dtype=float)
    return _as2d(fn(a))


def _stdevp(values: np.ndarray) -> float:
    return float(np.std(values)) if values.size else math.nan


FUNCTIONS: dict[str, Callable[..., np.ndarray]] = {
    "SIN": np.sin, "COS": np.cos, "TAN": np.tan, "ASIN": np.arcsin, "ACOS": np.arccos,
    "ATAN": np.arctan, "SQRT": np.sqrt, "ABS": np.abs, "EXP": np.exp, "LN": np.log,
    "RADIANS": np.radians, "DEGREES": np.degrees,
    "ATAN2": lambda x, y: np.arctan2(y, x),  # spreadsheet order: ATAN2(x, y)
    "MOD": lambda a, b: a - b * np.floor(a / b),
    "PI": lambda: _as2d(math.pi),
    "SUM": _reduce(np.sum), "SUMSQ": _reduce(lambda v: np.sum(v * v)),
    "COUNT": lambda *a: _as2d(sum(np.isfinite(x).sum() for x in a)),
    "MAX": _reduce(np.max), "MIN": _reduce(np.min), "AVERAGE": _reduce(np.mean),
    "STDEVP": _reduce(_stdevp),
    "SUMPRODUCT": _sumproduct,
    "TRANSPOSE": lambda a: a.T, "MMULT": lambda a, b: a @ b,
    "MINVERSE": lambda a: _square(a, np.linalg.inv), "MDETERM": lambda a: _square(a, np.linalg.det),
    "LINEST": _linest, "INDEX": _index,
}
"""The functions the layout writes (a scan of every ledger formula lists them)."""

_OPS: dict[str, Callable[[np.ndarray, np.ndarray], np.ndarray]] = {
    "+": np.add, "-": np.subtract, "*": np.multiply, "/": np.divide, "^": np.power,
    "=": lambda a, b: (a == b).astype(float), "<>": lambda a, b: (a != b).astype(float),
    "<": lambda a, b: (a < b).astype(float), ">": lambda a, b: (a > b).astype(float),
    "<=": lambda a, b: (a <= b).astype(float), ">=": lambda a, b: (a >= b).astype(float),
}


def _rows(ref: str) -> np.ndarray:
    from openpyxl.utils import range_boundaries

    _, min_row, _, max_row = range_boundaries(ref)
    return np.arange(min_row, max_row + 1, dtype=float).reshape(-1, 1)


Compiled = Callable[[Resolver], np.ndarray]
"""A formula turned into a function of the `Resolver` it reads through."""


def _constant(value: np.ndarray) -> Compiled:
    value.setflags(write=False)  # shared by every evaluation: no caller may change it
    return lambda resolver: value


def _failing(message: str) -> Compiled:
    """What the evaluator does not know, raised only when evaluated (an IF branch that is
    never taken may hold it)."""
    def fail(resolver: Resolver) -> np.ndarray:
        raise FormulaError(message)
    return fail


def _compile(node: tuple, sheet: str) -> Compiled:
    """One syntax-tree node as nested closures: the tree is walked once per formula,
    not once per evaluation."""
    kind = node[0]
    if kind == "num":
        return _constant(_as2d(node[1]))
    if kind == "arr":
        return _constant(np.array(node[1], dtype=float))
    if kind == "str":  # a text value (IF's "" for a check not yet computable)
        return _constant(_as2d(math.nan))
    if kind == "ref":
        ref_sheet, ref = node[1].sheet or sheet, node[1].ref
        return lambda resolver: resolver.cells(ref_sheet, ref)
    if kind == "name":
        name = node[1].name
        return lambda resolver: resolver.name(name)
    if kind == "neg":
        operand = _compile(node[1], sheet)
        return lambda resolver: -operand(resolver)
    if kind == "pct":
        operand = _compile(node[1], sheet)
        return lambda resolver: operand(resolver) / 100.0
    if kind == "bin":
        op = _OPS.get(node[1])
        if op is None:
            return _failing(f"operator {node[1]} is not evaluated")
        left, right = _compile(node[2], sheet), _compile(node[3], sheet)
        return lambda resolver: op(left(resolver), right(resolver))
    if kind == "call":
        return _compile_call(node[1], node[2], sheet)
    return _failing(f"{kind} is not evaluated")


def _compile_call(fname: str, args: tuple, sheet: str) -> Compiled:
    if fname == "IF":  # only the branch taken is evaluated, as a spreadsheet does
        if not 2 <= len(args) <= 3:
            return _failing("IF takes 2 or 3 arguments")
        test, then = _compile(args[0], sheet), _compile(args[1], sheet)
        otherwise = _compile(args[2], sheet) if len(args) == 3 else _constant(_as2d(0.0))

        def branch(resolver: Resolver) -> np.ndarray:
            flag = test(resolver).ravel()
            if flag.size != 1 or not math.isfinite(flag[0]):
                return _as2d(math.nan)
            return then(resolver) if flag[0] else otherwise(resolver)
        return branch
    if fname in ("ROW", "COLUMN"):
        if fname == "COLUMN" or len(args) != 1 or args[0][0] != "ref":
            return _failing(f"{fname} is evaluated only as ROW(range)")
        return _constant(_rows(args[0][1].ref))
    fn = FUNCTIONS.get(fname)
    if fn is None:
        return _failing(f"function {fname} is not evaluated")
    compiled = tuple(_compile(a, sheet) for a in args)
    if len(compiled) == 1:
        (only,) = compiled
        return lambda resolver: _as2d(fn(only(resolver)))
    return lambda resolver: _as2d(fn(*[a(resolver) for a in compiled]))


ELEMENTWISE = frozenset({"SIN", "COS", "TAN", "ASIN", "ACOS", "ATAN", "SQRT", "ABS", "EXP",
                         "LN", "RADIANS", "DEGREES", "ATAN2", "MOD", "PI"})
"""The functions of `FUNCTIONS` that work element by element (`column_form`)."""

_CELL_PARTS = re.compile(r"(\$?)([A-Za-z]{1,3})(\$?)(\d+)")


def _body(formula: str) -> list[tuple[str, str]]:
    return _tokens(formula[1:] if formula.startswith("=") else formula)


def filled_down(formula: str, rows: int) -> str:
    """``formula`` copied ``rows`` rows down, as a spreadsheet fills it: every row number
    without a ``$`` moves (written without spaces, so two formulas compare as text)."""
    def move(m: re.Match[str]) -> str:
        return f"{m[1]}{m[2]}{m[3]}{int(m[4]) + (0 if m[3] else rows)}"

    out = []
    for kind, text in _body(formula):
        if kind == "ref":
            sheet, bang, area = text.rpartition("!")
            text = sheet + bang + _CELL_PARTS.sub(move, area)
        out.append(text)
    return "".join(out)


def column_form(formula: str, rows: int) -> str | None:
    """One formula whose value is the column of the ``rows`` formulas ``formula`` fills
    down into (`filled_down`), its i-th row the i-th of them, when the formula works
    element by element: numbers, single-cell references, the operators and the
    `ELEMENTWISE` functions.  Each reference whose row moves becomes the range of the
    rows it moves through (``=$K$5*A5^2`` for 25 rows: ``=$K$5*A5:A29^2``).  None for
    anything else (a range, a defined name, an array constant, another function)."""
    out = []
    for kind, text in _body(formula):
        if kind == "ref":
            sheet, bang, area = text.rpartition("!")
            m = _CELL_PARTS.fullmatch(area)
            if m is None:
                return None
            if not m[3]:
                text += f":{m[1]}{m[2]}{int(m[4]) + rows - 1}"
        elif kind in ("name", "string") or text in ("{", "&") or \
                (kind == "func" and text.upper() not in ELEMENTWISE):
            return None
        out.append(text)
    return "=" + "".join(out)


@lru_cache(maxsize=8192)
def compile_formula(formula: str, sheet: str) -> Compiled:
    """``formula`` written on ``sheet`` as a function of a `Resolver`, parsed and compiled
    once (cached): a class's submissions share the key's formulas.

    Raises
    ------
    FormulaError
        If the formula cannot be read (what it uses but the evaluator does not know
        raises when evaluated).
    """
    compiled = _compile(parse(formula), sheet)

    def run(resolver: Resolver) -> np.ndarray:
        with np.errstate(all="ignore"):
            return compiled(resolver)
    return run


def evaluate(formula: str, sheet: str, resolver: Resolver) -> np.ndarray:
    """The value of ``formula`` written on ``sheet``, as a 2-D float array
    (`compile_formula`, then evaluated through ``resolver``).

    Raises
    ------
    FormulaError
        If the formula uses what this evaluator does not know.
    """
    return compile_formula(formula, sheet)(resolver)


def cell_value(result: np.ndarray, position: int) -> float:
    """The value one cell shows of a formula's result: the single value, or the element at
    ``position`` (row by row) of an array formula's range; NaN outside it (#N/A)."""
    flat = result.ravel()
    if flat.size == 1:
        return float(flat[0])
    return float(flat[position]) if 0 <= position < flat.size else math.nan
