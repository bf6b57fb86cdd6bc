"""Scalar or not: just enough typing to give naga the genType built-ins on ``float``.

GLSL 1.20's ``dot``, ``normalize``, ``reflect``, ``refract`` and ``faceforward`` take any genType,
``float`` included; naga has them for vectors only (and has no ``matrixCompMult`` at all).  The
emitter renames a call whose argument is a scalar to a helper of the same meaning
(``a4_dot(float, float)``...), so it must know when an argument is a scalar: ``shape`` guesses it
from literals, declarations (globals, parameters, locals) and the built-ins' rules, and answers
None when it cannot tell (the call is then left to naga as written).
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from .lexer import Token


def _words(text: str) -> list[str]:
    return text.split()


SCALARS = frozenset(("float", "int", "bool"))
TYPES = SCALARS | frozenset(
    f"{p}vec{n}" for p in ("", "i", "b") for n in (2, 3, 4)
) | frozenset(f"mat{c}" for c in (2, 3, 4)) | frozenset(
    f"mat{c}x{r}" for c in (2, 3, 4) for r in (2, 3, 4)
)  # fmt: skip
# built-ins whose result has the shape of their first argument, or of their last
_LIKE_FIRST = frozenset(
    _words(
        "radians degrees sin cos tan asin acos atan pow exp log exp2 log2 sqrt inversesqrt abs "
        "sign floor ceil fract mod min max clamp mix normalize faceforward reflect refract"
    )
)
_LIKE_LAST = frozenset(("step", "smoothstep"))
_SCALAR_RESULT = frozenset(("length", "distance", "dot", "any", "all"))
_SWIZZLE = re.compile(r"[xyzw]{1,4}|[rgba]{1,4}|[stpq]{1,4}")
_BINARY = frozenset(_words("+ - * / < > <= >= == != && || ^^ ? : ="))

SCALAR, OTHER = "scalar", "other"


def declared_types(toks: Sequence[Token], into: dict[str, str]) -> dict[str, str]:
    """``name → type`` for every ``TYPE name`` (and ``TYPE a, b``) in ``toks``; an array is
    recorded as ``TYPE[]``."""
    sig = [t for t in toks if not t.trivia]
    k = 0
    while k < len(sig):
        t = sig[k]
        if t.text in TYPES and k + 1 < len(sig) and sig[k + 1].kind == "id":
            j = k + 1
            while j < len(sig) and sig[j].kind == "id":
                name = sig[j].text
                array = j + 1 < len(sig) and sig[j + 1].text == "["
                into[name] = t.text + ("[]" if array else "")
                # skip to the next ',' at depth 0 (another declarator) or the end
                depth, j = 0, j + 1
                while j < len(sig):
                    x = sig[j].text
                    depth += x in "([{"
                    depth -= x in ")]}"
                    if depth < 0 or (depth == 0 and x in ";)"):
                        break
                    if depth == 0 and x == ",":
                        break
                    j += 1
                if j < len(sig) and sig[j].text == "," and j + 1 < len(sig):
                    j += 1
                    continue
                break
            k = j
        k += 1
    return into


class Shapes:
    """Shape guesses for expressions, given the declared types and the functions' returns."""

    def __init__(self, types: dict[str, str], returns: dict[str, str]):
        self.types, self.returns = types, returns

    def shape(self, toks: Sequence[Token]) -> str | None:
        sig = [t for t in toks if not t.trivia]
        shapes: list[str | None] = []
        k = 0
        while k < len(sig):
            while k < len(sig) and sig[k].text in ("-", "+", "!", "++", "--"):
                k += 1
            s, k = self._operand(sig, k)
            shapes.append(s)
            while k < len(sig) and sig[k].text in ("++", "--"):
                k += 1
            if k < len(sig) and sig[k].text not in _BINARY:
                return None
            k += 1
        if OTHER in shapes:
            return OTHER
        if None in shapes or not shapes:
            return None
        return SCALAR

    def _operand(self, sig: list[Token], k: int) -> tuple[str | None, int]:
        if k >= len(sig):
            return None, k
        t = sig[k]
        if t.kind == "num":
            return self._postfix(SCALAR, None, sig, k + 1)
        if t.text == "(":
            inner, end = _group(sig, k)
            return self._postfix(self.shape(inner), None, sig, end + 1)
        if t.kind != "id":
            return None, k + 1
        if k + 1 < len(sig) and sig[k + 1].text == "(":
            inner, end = _group(sig, k + 1)
            return self._postfix(self._call(t.text, _args(inner)), None, sig, end + 1)
        type_ = self.types.get(t.text)
        if type_ is None:
            return self._postfix(None, None, sig, k + 1)
        return self._postfix(SCALAR if type_ in SCALARS else OTHER, type_, sig, k + 1)

    def _postfix(
        self, shape: str | None, type_: str | None, sig: list[Token], k: int
    ) -> tuple[str | None, int]:
        while k < len(sig) and sig[k].text in (".", "["):
            if sig[k].text == ".":
                field = sig[k + 1].text if k + 1 < len(sig) else ""
                vector = type_ is not None and "vec" in type_ and not type_.endswith("[]")
                if vector and _SWIZZLE.fullmatch(field):
                    shape = SCALAR if len(field) == 1 else OTHER
                else:
                    shape = None  # a struct member: not tracked
                type_ = None
                k += 2
                continue
            _, end = _group(sig, k)
            if type_ is not None and type_.endswith("[]"):
                type_ = type_[:-2]
                shape = SCALAR if type_ in SCALARS else OTHER
            elif type_ is not None and "vec" in type_:
                shape, type_ = SCALAR, None
            elif type_ is not None and type_.startswith("mat"):
                shape, type_ = OTHER, None
            else:
                shape, type_ = None, None
            k = end + 1
        return shape, k

    def components(self, toks: Sequence[Token]) -> int | None:
        """How many components a simple expression has (a name, a swizzle, a literal, a
        constructor); None for anything else."""
        sig = [t for t in toks if not t.trivia]
        if len(sig) == 1 and sig[0].kind == "num":
            return 1
        if not sig or sig[0].kind != "id":
            return None
        head = sig[0].text
        if len(sig) > 1 and sig[1].text == "(":
            _, end = _group(sig, 1)
            return _size(self.returns.get(head, head)) if end == len(sig) - 1 else None
        type_ = self.types.get(head)
        if type_ is None or type_.endswith("[]"):
            return None
        if len(sig) == 1:
            return _size(type_)
        if len(sig) == 3 and sig[1].text == "." and "vec" in type_:
            return len(sig[2].text) if _SWIZZLE.fullmatch(sig[2].text) else None
        return None

    def _call(self, name: str, args: list[list[Token]]) -> str | None:
        if name in SCALARS or name in _SCALAR_RESULT:
            return SCALAR
        if name in TYPES:
            return OTHER
        if name in _LIKE_FIRST and args:
            return self.shape(args[0])
        if name in _LIKE_LAST and args:
            return self.shape(args[-1])
        if name in self.returns:
            return SCALAR if self.returns[name] in SCALARS else OTHER
        if name.startswith(("texture", "get")):
            return OTHER
        return None


def _size(type_: str) -> int | None:
    if type_ in SCALARS:
        return 1
    m = re.fullmatch(r"[ib]?vec([234])", type_)
    return int(m.group(1)) if m else None


def _group(sig: list[Token], k: int) -> tuple[list[Token], int]:
    """Tokens inside the bracket at ``k`` and the index of its partner."""
    depth = 0
    for j in range(k, len(sig)):
        depth += sig[j].text in "([{"
        depth -= sig[j].text in ")]}"
        if depth == 0:
            return sig[k + 1 : j], j
    return sig[k + 1 :], len(sig)


def _args(toks: list[Token]) -> list[list[Token]]:
    out: list[list[Token]] = [[]]
    depth = 0
    for t in toks:
        depth += t.text in "([{"
        depth -= t.text in ")]}"
        if depth == 0 and t.text == ",":
            out.append([])
        else:
            out[-1].append(t)
    return [a for a in out if a]


# helpers of the same meaning as GLSL's genType built-ins on a float (GLSL 1.20 §8.4)
SCALAR_HELPERS = {
    "dot": "float a4_dot(float a, float b) { return a * b; }",
    "normalize": "float a4_normalize(float x) { return sign(x); }",
    "faceforward": "float a4_faceforward(float n, float i, float nref) { return nref * i < 0.0 "
    "? n : -n; }",
    "reflect": "float a4_reflect(float i, float n) { return i - 2.0 * n * i * n; }",
    "refract": "float a4_refract(float i, float n, float eta) { float k = 1.0 - eta * eta * "
    "(1.0 - n * i * n * i); return k < 0.0 ? 0.0 : eta * i - (eta * n * i + sqrt(k)) * n; }",
}


def matrix_comp_mult() -> str:
    """``matrixCompMult`` for every matrix type (naga has none): column by column."""
    lines = []
    for c in (2, 3, 4):
        for r in (2, 3, 4):
            t = f"mat{c}" if c == r else f"mat{c}x{r}"
            cols = ", ".join(f"a[{i}] * b[{i}]" for i in range(c))
            lines.append(f"{t} a4_matrixCompMult({t} a, {t} b) {{ return {t}({cols}); }}")
    return "\n".join(lines)
