"""Where a naga validation error without a span happened: the operation it names, found in the
1.20 tokens of the function it names.

naga's GLSL front end gives validation errors no source span (only the function), so without
glslangValidator a ``vec4 * vec3`` would be reported at ``void main()``.  naga does name the
operation and the operand types; the operator in that function whose operands are of those
types (as far as declarations, literals, constructors, swizzles and calls tell) is where it
is.  None when no operator fits, or more than one does: then the function is the place.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from .lexer import Token
from .shapes import TYPES, declared_types

#: naga's operator names → GLSL's operator (and its compound assignment)
OPERATORS = {"Add": "+", "Subtract": "-", "Multiply": "*", "Divide": "/"}
_SWIZZLE = re.compile(r"[xyzw]{1,4}|[rgba]{1,4}|[stpq]{1,4}")


def place_operation(
    tokens: Sequence[Token], types: dict[str, str], returns: dict[str, str],
    operation: str, left: str, right: str,
) -> Token | None:  # fmt: skip
    """The operator token of ``left operation right`` in ``tokens`` (a function), or None."""
    op = OPERATORS.get(operation)
    if op is None:
        return None
    sig = [t for t in tokens if not t.trivia]
    types = declared_types(sig, dict(types))  # the function's parameters and locals
    found = []
    for k, tok in enumerate(sig):
        if tok.kind != "punct" or tok.text not in (op, op + "="):
            continue
        if k == 0 or (sig[k - 1].kind == "punct" and sig[k - 1].text not in (")", "]")):
            continue  # a unary sign, not a binary operator
        got = (_type_before(sig, k, types, returns), _type_after(sig, k + 1, types, returns))
        if got == (left, right):
            found.append(tok)
    return found[0] if len(found) == 1 else None


def _swizzled(type_: str | None, field: str) -> str | None:
    if type_ is None or "vec" not in type_ or not _SWIZZLE.fullmatch(field):
        return None
    scalar = {"": "float", "i": "int", "b": "bool"}[type_.split("vec")[0]]
    return scalar if len(field) == 1 else f"{type_.split('vec')[0]}vec{len(field)}"


def _indexed(type_: str | None) -> str | None:
    if type_ is None:
        return None
    if type_.endswith("[]"):
        return type_[:-2]
    m = re.fullmatch(r"([ib]?)vec[234]", type_)
    if m:
        return {"": "float", "i": "int", "b": "bool"}[m.group(1)]
    m = re.fullmatch(r"mat([234])(?:x([234]))?", type_)
    return f"vec{m.group(2) or m.group(1)}" if m else None


def _call_type(name: str, returns: dict[str, str]) -> str | None:
    if name in TYPES:
        return name
    return returns.get(name)


def _type_after(sig: list[Token], k: int, types: dict, returns: dict) -> str | None:
    """The type of the operand that starts at ``k`` (a primary with its postfixes)."""
    if k >= len(sig):
        return None
    t = sig[k]
    if t.kind == "num":
        type_, k = ("float" if re.search(r"[.eEfF]", t.text) else "int"), k + 1
    elif t.kind == "id" and k + 1 < len(sig) and sig[k + 1].text == "(":
        type_, k = _call_type(t.text, returns), _close(sig, k + 1) + 1
    elif t.kind == "id":
        type_, k = types.get(t.text), k + 1
    else:
        return None
    while k < len(sig) and sig[k].text in (".", "["):
        if sig[k].text == ".":
            type_ = _swizzled(type_, sig[k + 1].text if k + 1 < len(sig) else "")
            k += 2
        else:
            type_, k = _indexed(type_), _close(sig, k) + 1
    return type_


def _type_before(sig: list[Token], k: int, types: dict, returns: dict) -> str | None:
    """The type of the operand that ends just before ``k``."""
    j = k - 1
    # walk back over postfixes to the primary, then read it forwards
    while j >= 0:
        t = sig[j]
        if t.text in (")", "]"):
            j = _open(sig, j)
            if sig[j].text == "(" and j > 0 and sig[j - 1].kind == "id":
                j -= 1  # a call or constructor
                break
            if sig[j].text == "[":
                j -= 1
                continue
            break  # a bracketed expression: its type is not tracked
        if t.kind == "id" and j > 0 and sig[j - 1].text == ".":
            j -= 2
            continue
        break
    if j < 0 or sig[j].text == "(":
        return None
    return _type_after(sig[:k], j, types, returns) if _end_of(sig, j, types) == k else None


def _end_of(sig: list[Token], j: int, types: dict) -> int:
    """Index just after the operand read forwards from ``j``."""
    k = j + 1
    if sig[j].kind == "id" and k < len(sig) and sig[k].text == "(":
        k = _close(sig, k) + 1
    while k < len(sig) and sig[k].text in (".", "["):
        k = k + 2 if sig[k].text == "." else _close(sig, k) + 1
    return k


def _close(sig: list[Token], k: int) -> int:
    depth = 0
    for j in range(k, len(sig)):
        depth += sig[j].text in "([{"
        depth -= sig[j].text in ")]}"
        if depth == 0:
            return j
    return len(sig) - 1


def _open(sig: list[Token], k: int) -> int:
    depth = 0
    for j in range(k, -1, -1):
        depth += sig[j].text in ")]}"
        depth -= sig[j].text in "([{"
        if depth == 0:
            return j
    return 0
