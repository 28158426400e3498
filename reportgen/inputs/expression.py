"""A safe evaluator for load formulas such as ``3*cos(2*t)``.

The formula is parsed with :mod:`ast` and checked against a closed list: numbers, the
names ``t``, ``pi`` and ``e``, the operators ``+ - * / **`` (and unary ``+ -``), and calls
of the functions in :data:`FUNCTIONS` by name. Anything else (attributes, subscripts,
strings, comparisons, lambdas, comprehensions, keyword arguments, other names) is
refused with the offending part quoted. The checked tree is compiled into nested numpy
closures; nothing is ever passed to ``eval`` or ``exec``.
"""

from __future__ import annotations

import ast
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

MAX_LENGTH = 2000
MAX_DEPTH = 60

Evaluator = Callable[[np.ndarray], np.ndarray]


def _heaviside(x: np.ndarray) -> np.ndarray:
    """Unit step, 1 for ``x >= 0`` (a load switched on at ``t0`` acts at ``t0``)."""
    return np.heaviside(x, 1.0)


#: name -> (numpy function, minimum number of arguments, maximum or None)
FUNCTIONS: dict[str, tuple[Callable[..., np.ndarray], int, int | None]] = {
    "sin": (np.sin, 1, 1),
    "cos": (np.cos, 1, 1),
    "tan": (np.tan, 1, 1),
    "exp": (np.exp, 1, 1),
    "log": (np.log, 1, 1),
    "sqrt": (np.sqrt, 1, 1),
    "abs": (np.abs, 1, 1),
    "sinh": (np.sinh, 1, 1),
    "cosh": (np.cosh, 1, 1),
    "tanh": (np.tanh, 1, 1),
    "heaviside": (_heaviside, 1, 1),
    "min": (np.minimum, 2, None),
    "max": (np.maximum, 2, None),
}
CONSTANTS = {"pi": float(np.pi), "e": float(np.e)}
_BINARY = {ast.Add: np.add, ast.Sub: np.subtract, ast.Mult: np.multiply, ast.Div: np.divide, ast.Pow: np.power}
_UNARY = {ast.UAdd: np.positive, ast.USub: np.negative}


class ExpressionError(ValueError):
    """A formula that is not in the allowed language; the message quotes the offending part."""


@dataclass(frozen=True)
class Expression:
    """A checked formula in ``t``; call it with an array of times [s]."""

    source: str
    _evaluate: Evaluator

    def __call__(self, t: np.ndarray) -> np.ndarray:
        t = np.asarray(t, dtype=float)
        with np.errstate(all="ignore"):
            out = self._evaluate(t)
        return np.broadcast_to(np.asarray(out, dtype=float), t.shape).copy()


def parse_expression(source: str) -> Expression:
    """Check ``source`` and return an :class:`Expression`; raise :class:`ExpressionError` if refused."""
    if not isinstance(source, str) or not source.strip():
        raise ExpressionError("the formula is empty")
    if len(source) > MAX_LENGTH:
        raise ExpressionError(f"the formula is {len(source)} characters long; at most {MAX_LENGTH} are allowed")
    try:
        tree = ast.parse(source.strip(), mode="eval")
    except SyntaxError as exc:
        raise ExpressionError(f"the formula is not valid syntax: {exc.msg}") from None
    except (RecursionError, MemoryError):
        raise ExpressionError("the formula is nested too deeply") from None
    text = source.strip()
    return Expression(source, _compile(tree.body, text, 0))


def _refuse(node: ast.AST, text: str, why: str) -> ExpressionError:
    part = ast.get_source_segment(text, node) or type(node).__name__
    return ExpressionError(f"{why}: '{part}'")


def _compile(node: ast.AST, text: str, depth: int) -> Evaluator:
    if depth > MAX_DEPTH:
        raise ExpressionError(f"the formula is nested more than {MAX_DEPTH} levels deep")
    if isinstance(node, ast.Constant):
        if isinstance(node.value, bool) or not isinstance(node.value, int | float):
            raise _refuse(node, text, "only numbers are allowed as constants")
        value = float(node.value)
        return lambda t: value
    if isinstance(node, ast.Name):
        if node.id == "t":
            return lambda t: t
        if node.id in CONSTANTS:
            value = CONSTANTS[node.id]
            return lambda t: value
        raise _refuse(node, text, "unknown name (allowed: t, pi, e)")
    if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
        op = _BINARY[type(node.op)]
        left = _compile(node.left, text, depth + 1)
        right = _compile(node.right, text, depth + 1)
        return lambda t: op(left(t), right(t))
    if isinstance(node, ast.UnaryOp) and type(node.op) in _UNARY:
        uop = _UNARY[type(node.op)]
        operand = _compile(node.operand, text, depth + 1)
        return lambda t: uop(operand(t))
    if isinstance(node, ast.Call):
        if not isinstance(node.func, ast.Name) or node.func.id not in FUNCTIONS:
            raise _refuse(node.func, text, f"unknown function (allowed: {', '.join(FUNCTIONS)})")
        if node.keywords:
            raise _refuse(node, text, "keyword arguments are not allowed")
        func, lo, hi = FUNCTIONS[node.func.id]
        nargs = len(node.args)
        if nargs < lo or (hi is not None and nargs > hi):
            expected = str(lo) if hi == lo else f"at least {lo}"
            raise _refuse(node, text, f"{node.func.id}() takes {expected} argument(s), got {nargs}")
        if any(isinstance(a, ast.Starred) for a in node.args):
            raise _refuse(node, text, "starred arguments are not allowed")
        args = [_compile(a, text, depth + 1) for a in node.args]
        if len(args) == 1:
            only = args[0]
            return lambda t: func(only(t))

        def reduce(t: np.ndarray) -> np.ndarray:
            out = args[0](t)
            for arg in args[1:]:
                out = func(out, arg(t))
            return out

        return reduce
    raise _refuse(node, text, "not allowed in a formula")
