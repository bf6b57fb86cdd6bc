"""The preprocessor: directives grouped, conditionals resolved, macros recorded."""

from __future__ import annotations

import operator
from dataclasses import dataclass
from typing import ClassVar

from .lexer import (
    Source,
    Token,
    bad_token_error,
    significant,
    tok_error,
    tokenize,
    unexpected_character,
)  # fmt: skip

# --- preprocessor: directives and conditionals --------------------------------------------------


@dataclass
class Directive:
    """A ``#...`` line: its tokens (``#`` first), the name and the tokens after the name."""

    tokens: list[Token]

    @property
    def sig(self) -> list[Token]:
        return significant(self.tokens)

    @property
    def name(self) -> str:
        sig = self.sig
        return sig[1].text if len(sig) > 1 else ""

    @property
    def args(self) -> list[Token]:
        return self.sig[2:]

    @property
    def at(self) -> Token:
        return self.tokens[0]


@dataclass
class Macro:
    name: str
    params: list[str] | None
    body: list[Token]


Item = Token | Directive


def group_directives(tokens: list[Token]) -> list[Item]:
    """Tokens with each ``#`` line (at the start of a line) folded into one ``Directive``."""
    out: list[Item] = []
    line_start = True
    i = 0
    while i < len(tokens):
        tok = tokens[i]
        if line_start and tok.text == "#" and tok.kind == "punct":
            j = i
            while j < len(tokens) and tokens[j].kind != "nl":
                j += 1
            out.append(Directive(tokens[i:j]))
            i = j
            continue
        if tok.kind == "nl":
            line_start = True
        elif tok.kind not in ("ws", "comment"):
            line_start = False
        out.append(tok)
        i += 1
    return out


class Preprocessed:
    """A stage's items with conditionals resolved; ``macros`` holds the active ``#define``s."""

    def __init__(self, items: list[Item], macros: dict[str, Macro], version: Directive | None):
        self.items = items
        self.macros = macros
        self.version = version

    def text(self) -> str:
        """The active text (conditionals resolved), as the provider scan reads it."""
        parts = []
        for item in self.items:
            toks = item.tokens if isinstance(item, Directive) else [item]
            parts.extend(t.text for t in toks)
        return "".join(parts)


def preprocess(src: Source, flags: frozenset[str]) -> Preprocessed:
    """Resolve conditionals; keep ``#define``, ``#pragma`` and ``#extension``; check the rest."""
    macros: dict[str, Macro] = {f: Macro(f, None, []) for f in flags}
    flag_values = {f: 1 for f in flags}
    items: list[Item] = []
    # stack entries: [this branch active, some branch taken, parent active, directive, #else seen]
    stack: list[list] = []
    version: Directive | None = None
    seen_code = False

    def active() -> bool:
        return all(entry[0] for entry in stack)

    for item in group_directives(tokenize(src, lenient=True)):
        if not isinstance(item, Directive):
            if active():
                if item.kind == "bad":
                    raise bad_token_error(item)
                items.append(item)
                seen_code = seen_code or not item.trivia
            continue
        d, name = item, item.name
        bad = next((t for t in d.tokens if t.kind == "bad"), None)
        if bad is not None and active() and name not in ("else", "endif"):
            if name in ("if", "elif", "ifdef", "ifndef"):  # as glslang: at the directive
                raise tok_error(d.at, f"#{name}: " + unexpected_character(bad.text)[0])
            raise bad_token_error(bad)
        if name in ("if", "ifdef", "ifndef"):
            if len(stack) >= MAX_IF_NESTING:
                raise tok_error(
                    d.at, f"#{name} nested {len(stack) + 1} deep: glslang allows "
                    f"{MAX_IF_NESTING}", "flatten the conditionals (#elif, or && in one #if)",
                )  # fmt: skip
            parent = active()
            value = parent and _condition(d, macros, flag_values)
            stack.append([value, value, parent, d, False])
        elif name == "elif":
            if not stack:
                raise tok_error(d.at, "#elif without #if")
            entry = stack[-1]
            if entry[4]:
                raise tok_error(d.at, "#elif after #else", "put the #elif before the #else")
            value = entry[2] and not entry[1] and _condition(d, macros, flag_values)
            entry[0], entry[1] = value, entry[1] or value
        elif name == "else":
            if not stack:
                raise tok_error(d.at, "#else without #if")
            entry = stack[-1]
            if entry[4]:
                raise tok_error(d.at, "#else after #else", "one #if has one #else")
            entry[0], entry[1], entry[4] = entry[2] and not entry[1], True, True
        elif name == "endif":
            if not stack:
                raise tok_error(d.at, "#endif without #if")
            stack.pop()
        elif not active():
            continue
        elif name == "version":
            args = d.args
            if seen_code or version is not None:
                raise tok_error(d.at, "#version must come first in the file, once")
            if not args or args[0].text not in ("110", "120"):
                got = args[0].text if args else "nothing"
                raise tok_error(
                    d.at,
                    f"#version {got} is not the assignment's dialect",
                    "write '#version 120' (GLSL 1.20); Vulkan GLSL 450 is what the translator "
                    "produces, not what it reads",
                )
            version = d
        elif name == "define":
            macro = _parse_define(d)
            if macro.name == "defined" or macro.name.startswith("GL_"):
                raise tok_error(d.args[0], f"#define {macro.name}: this name is reserved",
                                "give the macro another name")  # fmt: skip
            if macro.name in macros and macro.name not in flags:
                raise tok_error(
                    d.args[0],
                    f"#define {macro.name}: redefining a macro is not supported",
                    "the translator moves functions, so a macro must mean one thing in the "
                    "whole file; give the second one another name",
                )
            macros[macro.name] = macro
            items.append(d)
            seen_code = True
        elif name == "undef":
            raise tok_error(
                d.at,
                "#undef is not supported",
                "the translator moves functions, so a macro must mean one thing in the whole "
                "file; remove the #undef",
            )
        elif name in ("pragma", "extension"):
            items.append(d)
        elif name == "error":
            message = "".join(t.text for t in d.tokens[2:]).strip()
            raise tok_error(d.at, f"#error {message}")
        elif name == "include":
            raise tok_error(
                d.at,
                "#include is not supported (GLSL 1.20 has none and naga rejects it)",
                "paste the code into the file",
            )
        elif name == "line":
            raise tok_error(d.at, "#line is not supported (it would break error locations)")
        elif name == "":
            continue  # a lone '#' is a null directive
        else:
            raise tok_error(d.at, f"unknown preprocessor directive #{name}")
    if stack:
        raise tok_error(stack[-1][3].at, f"#{stack[-1][3].name} without #endif")
    return Preprocessed(items, macros, version)


def _parse_define(d: Directive) -> Macro:
    toks = d.tokens
    idx = [i for i, t in enumerate(toks) if not t.trivia]
    if len(idx) < 3 or toks[idx[2]].kind != "id":
        raise tok_error(d.at, "#define needs a macro name")
    name_i = idx[2]
    name = toks[name_i].text
    rest = toks[name_i + 1 :]
    params = None
    if rest and rest[0].text == "(":  # a function-like macro: '(' right after the name
        close = next((i for i, t in enumerate(rest) if t.text == ")"), None)
        if close is None:
            raise tok_error(rest[0], f"#define {name}(: missing ')'")
        params = [t.text for t in rest[1:close] if t.kind == "id"]
        rest = rest[close + 1 :]
    return Macro(name, params, [t for t in rest if not t.trivia])


def _condition(d: Directive, macros: dict[str, Macro], flags: dict[str, int]) -> bool:
    args = d.args
    if d.name in ("ifdef", "ifndef"):
        if len(args) != 1 or args[0].kind != "id":
            raise tok_error(d.at, f"#{d.name} needs one macro name")
        return (args[0].text in macros) == (d.name == "ifdef")
    if not args:
        raise tok_error(d.at, f"#{d.name} needs a condition")
    return _PPExpr(args, macros, d).value() != 0


_INT_MIN = -(2**31)
#: glslang's preprocessor refuses #if nested deeper than this (PpContext.h maxIfNesting)
MAX_IF_NESTING = 65

_PP_OPS = {
    "||": lambda v, w: int(bool(v) or bool(w)), "&&": lambda v, w: int(bool(v) and bool(w)),
    "|": operator.or_, "^": operator.xor, "&": operator.and_,
    "==": lambda v, w: int(v == w), "!=": lambda v, w: int(v != w),
    "<": lambda v, w: int(v < w), ">": lambda v, w: int(v > w),
    "<=": lambda v, w: int(v <= w), ">=": lambda v, w: int(v >= w),
    # glslang's (Pp.cpp): a shift count outside 0..31 gives 0 (or -1 for >> of a negative)
    "<<": lambda v, w: 0 if not 0 <= w < 32 else v << w,
    ">>": lambda v, w: (-1 if v < 0 else 0) if not 0 <= w < 32 else v >> w,
    "+": operator.add, "-": operator.sub,
    "*": operator.mul, "/": lambda v, w: 0 if (v, w) == (_INT_MIN, -1) else _c_div(v, w),
    "%": lambda v, w: 0 if (v, w) == (_INT_MIN, -1) else v - _c_div(v, w) * w,
}  # fmt: skip


def _c_div(v: int, w: int) -> int:
    """C's integer division, truncating toward zero (Python's // floors)."""
    q = abs(v) // abs(w)
    return q if (v < 0) == (w < 0) else -q


def _int32(v: int) -> int:
    """``v`` wrapped to a 32-bit signed int, as glslang's preprocessor computes."""
    return (v + 2**31) % 2**32 - 2**31


class _PPExpr:
    """Integer expressions of ``#if``: defined(X), macros with integer bodies, C operators."""

    BINARY: ClassVar[list[tuple[str, ...]]] = [
        ("||",), ("&&",), ("|",), ("^",), ("&",), ("==", "!="), ("<", ">", "<=", ">="),
        ("<<", ">>"), ("+", "-"), ("*", "/", "%"),
    ]  # fmt: skip

    def __init__(self, tokens: list[Token], macros: dict[str, Macro], d: Directive):
        self.toks = self._expand(tokens, macros, d, 0)
        self.i = 0
        self.d = d

    def _expand(self, toks, macros, d, depth) -> list[Token]:
        if depth > 32:
            raise tok_error(d.at, "macro expansion in #if is too deep")
        out: list[Token] = []
        i = 0
        while i < len(toks):
            t = toks[i]
            if t.text == "defined":
                j = i + 1
                paren = j < len(toks) and toks[j].text == "("
                if paren:
                    j += 1
                if j >= len(toks) or toks[j].kind != "id":
                    raise tok_error(t, "defined needs a macro name")
                value = "1" if toks[j].text in macros else "0"
                out.append(Token("num", value, t.src, t.pos))
                i = j + (2 if paren else 1)
                continue
            if t.kind == "id":
                macro = macros.get(t.text)
                if macro is not None and macro.params is None:
                    body = macro.body or [Token("num", "1", t.src, t.pos)]
                    out.extend(self._expand(body, macros, d, depth + 1))
                else:
                    out.append(Token("num", "0", t.src, t.pos))  # C: unknown names are 0
                i += 1
                continue
            out.append(t)
            i += 1
        return out

    def value(self) -> int:
        v = self._binary(0)
        if self.i != len(self.toks):
            raise tok_error(self.toks[self.i], f"unexpected {self.toks[self.i].text!r} in #if")
        return v

    def _peek(self) -> str:
        return self.toks[self.i].text if self.i < len(self.toks) else ""

    def _binary(self, level: int) -> int:
        if level == len(self.BINARY):
            return self._unary()
        v = self._binary(level + 1)
        while self._peek() in self.BINARY[level]:
            op = self._peek()
            self.i += 1
            w = self._binary(level + 1)
            if op in ("/", "%") and w == 0:
                raise tok_error(self.d.at, "division by zero in #if")
            v = _int32(_PP_OPS[op](v, w))
        return v

    def _unary(self) -> int:
        op = self._peek()
        if op in ("!", "-", "+", "~"):
            self.i += 1
            v = self._unary()
            return _int32({"!": int(not v), "-": -v, "+": v, "~": ~v}[op])
        if op == "(":
            self.i += 1
            v = self._binary(0)
            if self._peek() != ")":
                raise tok_error(self.d.at, "missing ')' in #if")
            self.i += 1
            return v
        if self.i < len(self.toks) and self.toks[self.i].kind == "num":
            text = self.toks[self.i].text.rstrip("uU")
            self.i += 1
            value = glsl_int(text)
            if value is None:
                raise tok_error(self.d.at, f"#if needs integers, got {text}")
            return _int32(value)
        raise tok_error(self.d.at, f"cannot evaluate #if near {op or 'the end of the line'!r}")


def glsl_int(text: str) -> int | None:
    """The value of a GLSL integer literal (decimal, 0-prefixed octal, 0x hex, optional u);
    None for anything else (a float such as ``1.5``, or ``09``)."""
    text = text.rstrip("uU")
    try:
        if text[:2] in ("0x", "0X"):
            return int(text[2:], 16)
        return int(text, 8) if len(text) > 1 and text[0] == "0" else int(text, 10)
    except ValueError:
        return None
