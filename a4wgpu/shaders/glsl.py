"""GLSL 1.20 (the assignment's dialect) → Vulkan GLSL 450 for naga (SPEC §7).

The translation works on tokens, never on raw text, so a comment or a macro body that holds
``uniform`` or ``varying`` is left alone.  Per stage it

1. tokenizes the file (comments, line continuations, numbers, identifiers, strings);
2. resolves ``#if``/``#ifdef``/``#ifndef``/``#elif``/``#else``/``#endif`` with the variant's
   flags (``TANGENTS``, ``DISPLACED_NORMALS``) and the file's own ``#define``s — it must, since
   it moves functions and a conditional may not straddle a move; ``#define`` is passed through
   and the flags are also emitted as ``#define FLAG 1``;
3. splits the file into top-level items (directives, declarations, prototypes, functions);
4. replaces the loose ``uniform``s of the framework interface (SPEC §3) by std140 blocks whose
   layout is read from ``wgsl/chunks/interface.wgsl`` — the same buffers the WGSL backend binds.
   A uniform outside the interface is an error: nothing would ever set it;
5. turns ``attribute`` into ``layout(location=N) in`` in the variant's attribute order and
   ``varying`` into ``out``/``in`` with locations taken from the vertex stage's order, matched by
   name in the fragment stage; ``gl_FragColor`` becomes ``layout(location=0) out vec4``;
6. adds the providers the stage calls, written as the course framework wrote them (GLSL 1.20
   with ``texture2D``/``textureCube``) and translated like user code: ``texture2D(t, uv)``
   becomes ``texture(sampler2D(t, sLinear), uv)`` in the fragment stage and
   ``textureLod(..., 0.0)`` in the vertex stage (naga requires an explicit level there);
7. emits the functions callee-first (naga requires a function to be defined before a call to
   it; prototypes are dropped), keeping the file's order wherever it is already valid.

Every piece of output remembers the token it came from (``SourceMap``), so naga's byte-offset
spans map back to the original 1.20 file, line and column.  Anything the translator cannot turn
into 450 is refused with a ``ShaderError`` naming the construct and ``file:line:col``.

Choices worth knowing:

- Block members a stage pair never declares are named ``a4_NAME`` (an undeclared uniform is
  not visible, as in GLSL); both stages use the same member names, so the pair also links as
  one program (glslangValidator checks that).  Identifiers that are keywords in 450 but legal
  in 1.20 (``sample``, ``buffer``, ``texture``...) are renamed ``a4_NAME``.
- Samplers of a shader's own are refused: the framework binds textures only for its providers
  (``tDiffuse``, ``tSpecular``, ``tNormal``, ``tEnvironment``, sampler ``sLinear``), which user
  code may also pass to ``texture2D`` & co.  ``texelFetch`` and ``textureSize`` (GLSL 1.30) are
  accepted on those textures as an extension of the dialect.
- Varyings must be floats or vectors (WebGPU passes nothing else between stages).
- ``#undef`` and redefining a macro are refused, because functions move: a macro has to mean
  one thing in the whole file.  Macros are passed through to naga's preprocessor untouched.
- ``gl_FragCoord`` keeps Vulkan's top-left origin (GL's is bottom-left); nothing in the
  framework's interface gives the viewport height that flipping it would need.
- The reference shaders in ``glsl_ref/`` are self-contained, like a student's (1.20 has no
  ``#include`` and naga refuses it); ``tests/test_glsl.py`` checks that the copies of a shared
  function are the same text and that the guard constants equal the WGSL ones.
"""

from __future__ import annotations

import bisect
import operator
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from functools import cache, lru_cache
from pathlib import Path
from typing import ClassVar

from ..errors import ShaderError
from .providers import PROVIDERS, SAMPLER_BINDING, TEXTURE_BINDINGS, called_providers
from .sources import read_source, source_dir

STAGES = ("vertex", "fragment")
PREFIX = "a4_"  # names the translator invents or renames start with this
FRAG_OUT = PREFIX + "FragColor"
SAMPLER = "sLinear"
# The framework's texture uniforms, one per material slot (as the course's providers had).
TEXTURE_UNIFORMS = {
    f"t{slot.capitalize()}": (slot, "samplerCube" if slot == "environment" else "sampler2D")
    for slot in TEXTURE_BINDINGS
}

# Built-in variables that exist in Vulkan GLSL 450 with the same meaning, per stage.
ALLOWED_BUILTINS = {
    "vertex": {"gl_Position", "gl_PointSize"},
    "fragment": {"gl_FragCoord", "gl_FrontFacing", "gl_PointCoord", "gl_FragDepth"},
}
# Legal identifiers in GLSL 1.20 that are keywords or types in Vulkan GLSL 450: renamed.
_RENAMED_WORDS = (
    "sample buffer shared texture smooth layout patch subroutine common partition active "
    "resource precise coherent restrict readonly writeonly noperspective uint uvec2 uvec3 "
    "uvec4 sampler samplerShadow texture1D texture3D textureCube texture2DArray "
    "subpassInput atomic_uint image1D image2D image3D imageCube"
)
RENAMED = frozenset(_RENAMED_WORDS.split())
# Texture functions on the framework's textures: name → (sampler type, kind, arguments).
# texelFetch and textureSize are GLSL 1.30, accepted as an extension of the dialect because the
# displaced-normal variant reads exact texels, as its WGSL twin does with textureLoad.
TEXTURE_CALLS = {
    "texture2D": ("sampler2D", "sample", 2),
    "texture2DLod": ("sampler2D", "lod", 3),
    "textureCube": ("samplerCube", "sample", 2),
    "textureCubeLod": ("samplerCube", "lod", 3),
    "texelFetch": ("sampler2D", "fetch", 3),
    "textureSize": ("sampler2D", "size", 2),
}
UNSUPPORTED_CALLS = {
    "texture1D", "texture1DLod", "texture1DProj", "texture2DProj", "texture2DProjLod",
    "texture3D", "texture3DLod", "texture3DProj", "shadow1D", "shadow2D", "shadow1DProj",
    "shadow2DProj", "shadow1DLod", "shadow2DLod", "ftransform",
}  # fmt: skip
QUALIFIERS = frozenset(
    ("const", "uniform", "attribute", "varying", "centroid", "invariant", "in", "out", "inout")
)
PRECISIONS = frozenset(("highp", "mediump", "lowp"))


# --- sources and tokens -------------------------------------------------------------------------


class Source:
    """One input text: a shader file, or generated text (``name`` in angle brackets)."""

    def __init__(self, name: str, text: str, path: Path | None = None):
        self.name = name
        self.text = text
        self.path = path
        self._line_starts = [0] + [m.end() for m in re.finditer("\n", text)]

    def line_col(self, pos: int) -> tuple[int, int]:
        """1-based line and column (in characters) of character offset ``pos``."""
        line = bisect.bisect_right(self._line_starts, pos) - 1
        return line + 1, pos - self._line_starts[line] + 1

    def line_text(self, line: int) -> str:
        start = self._line_starts[line - 1]
        end = self.text.find("\n", start)
        return self.text[start : end if end >= 0 else len(self.text)]

    def where(self, pos: int) -> str:
        line, col = self.line_col(pos)
        return f"{self.name}:{line}:{col}"


class Token:
    """One token: ``kind`` is id, num, punct, str, ws, nl or comment; ``pos`` its character
    offset in ``src``.  A plain slotted class: files have thousands of tokens."""

    __slots__ = ("kind", "pos", "src", "text", "trivia")

    def __init__(self, kind: str, text: str, src: Source, pos: int):
        self.kind, self.text, self.src, self.pos = kind, text, src, pos
        self.trivia = kind in ("ws", "nl", "comment")

    def __repr__(self) -> str:
        return f"Token({self.kind}, {self.text!r}, {self.src.where(self.pos)})"


_TOKEN = re.compile(
    r"""
    (?P<comment>//[^\n]*|/\*.*?\*/)
  | (?P<open>/\*)
  | (?P<nl>\n)
  | (?P<ws>(?:[ \t\r\f\v]|\\\r?\n)+)
  | (?P<num>0[xX][0-9a-fA-F]+[uU]?|(?:\d+\.\d*|\.\d+|\d+)(?:[eE][+-]?\d+)?(?:[fF]|[lL][fF]|[uU])?)
  | (?P<id>[A-Za-z_]\w*)
  | (?P<str>"(?:[^"\\\n]|\\.)*")
  | (?P<punct><<=|>>=|\+\+|--|<<|>>|<=|>=|==|!=|&&|\|\||\^\^|[-+*/%&|^]=|\#\#
              |[-+*/%<>=!~&|^?:;,.(){}\[\]\#])
    """,
    re.S | re.X,
)


def tokenize(src: Source) -> list[Token]:
    """All tokens of ``src``, trivia (whitespace, newlines, comments) included."""
    tokens: list[Token] = []
    pos, text = 0, src.text
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if m is None:
            raise _error(src, pos, f"unexpected character {text[pos]!r}")
        kind = m.lastgroup or "punct"
        if kind == "open":
            raise _error(src, pos, "unterminated /* comment")
        tokens.append(Token(kind, m.group(), src, pos))
        pos = m.end()
    return tokens


def _error(src: Source, pos: int, message: str, fix: str = "") -> ShaderError:
    line, col = src.line_col(pos)
    # file:line:col in front, as compilers print it (A4Error alone knows no columns)
    err = ShaderError(f"{src.name}:{line}:{col}: {message}" + (f"; {fix}" if fix else ""))
    err.file, err.line = str(src.path or src.name), line
    err.column = col  # type: ignore[attr-defined]
    return err


def _tok_error(tok: Token, message: str, fix: str = "") -> ShaderError:
    return _error(tok.src, tok.pos, message, fix)


def _sig(tokens: Iterable[Token]) -> list[Token]:
    return [t for t in tokens if not t.trivia]


# --- preprocessor: directives and conditionals --------------------------------------------------


@dataclass
class Directive:
    """A ``#...`` line: its tokens (``#`` first), the name and the tokens after the name."""

    tokens: list[Token]

    @property
    def sig(self) -> list[Token]:
        return _sig(self.tokens)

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
    # stack entries: [this branch active, some branch taken, parent active, directive]
    stack: list[list] = []
    version: Directive | None = None
    seen_code = False

    def active() -> bool:
        return all(entry[0] for entry in stack)

    for item in group_directives(tokenize(src)):
        if not isinstance(item, Directive):
            if active():
                items.append(item)
                seen_code = seen_code or not item.trivia
            continue
        d, name = item, item.name
        if name in ("if", "ifdef", "ifndef"):
            parent = active()
            value = parent and _condition(d, macros, flag_values)
            stack.append([value, value, parent, d])
        elif name == "elif":
            if not stack:
                raise _tok_error(d.at, "#elif without #if")
            entry = stack[-1]
            value = entry[2] and not entry[1] and _condition(d, macros, flag_values)
            entry[0], entry[1] = value, entry[1] or value
        elif name == "else":
            if not stack:
                raise _tok_error(d.at, "#else without #if")
            entry = stack[-1]
            entry[0], entry[1] = entry[2] and not entry[1], True
        elif name == "endif":
            if not stack:
                raise _tok_error(d.at, "#endif without #if")
            stack.pop()
        elif not active():
            continue
        elif name == "version":
            args = d.args
            if seen_code or version is not None:
                raise _tok_error(d.at, "#version must come first in the file, once")
            if not args or args[0].text not in ("110", "120"):
                got = args[0].text if args else "nothing"
                raise _tok_error(
                    d.at,
                    f"#version {got} is not the assignment's dialect",
                    "write '#version 120' (GLSL 1.20); Vulkan GLSL 450 is what the translator "
                    "produces, not what it reads",
                )
            version = d
        elif name == "define":
            macro = _parse_define(d)
            if macro.name in macros and macro.name not in flags:
                raise _tok_error(
                    d.args[0],
                    f"#define {macro.name}: redefining a macro is not supported",
                    "the translator moves functions, so a macro must mean one thing in the "
                    "whole file; give the second one another name",
                )
            macros[macro.name] = macro
            items.append(d)
            seen_code = True
        elif name == "undef":
            raise _tok_error(
                d.at,
                "#undef is not supported",
                "the translator moves functions, so a macro must mean one thing in the whole "
                "file; remove the #undef",
            )
        elif name in ("pragma", "extension"):
            items.append(d)
        elif name == "error":
            message = "".join(t.text for t in d.tokens[2:]).strip()
            raise _tok_error(d.at, f"#error {message}")
        elif name == "include":
            raise _tok_error(
                d.at,
                "#include is not supported (GLSL 1.20 has none and naga rejects it)",
                "paste the code into the file",
            )
        elif name == "line":
            raise _tok_error(d.at, "#line is not supported (it would break error locations)")
        elif name == "":
            continue  # a lone '#' is a null directive
        else:
            raise _tok_error(d.at, f"unknown preprocessor directive #{name}")
    if stack:
        raise _tok_error(stack[-1][3].at, f"#{stack[-1][3].name} without #endif")
    return Preprocessed(items, macros, version)


def _parse_define(d: Directive) -> Macro:
    toks = d.tokens
    idx = [i for i, t in enumerate(toks) if not t.trivia]
    if len(idx) < 3 or toks[idx[2]].kind != "id":
        raise _tok_error(d.at, "#define needs a macro name")
    name_i = idx[2]
    name = toks[name_i].text
    rest = toks[name_i + 1 :]
    params = None
    if rest and rest[0].text == "(":  # a function-like macro: '(' right after the name
        close = next((i for i, t in enumerate(rest) if t.text == ")"), None)
        if close is None:
            raise _tok_error(rest[0], f"#define {name}(: missing ')'")
        params = [t.text for t in rest[1:close] if t.kind == "id"]
        rest = rest[close + 1 :]
    return Macro(name, params, [t for t in rest if not t.trivia])


def _condition(d: Directive, macros: dict[str, Macro], flags: dict[str, int]) -> bool:
    args = d.args
    if d.name in ("ifdef", "ifndef"):
        if len(args) != 1 or args[0].kind != "id":
            raise _tok_error(d.at, f"#{d.name} needs one macro name")
        return (args[0].text in macros) == (d.name == "ifdef")
    if not args:
        raise _tok_error(d.at, f"#{d.name} needs a condition")
    return _PPExpr(args, macros, d).value() != 0


_PP_OPS = {
    "||": lambda v, w: int(bool(v) or bool(w)), "&&": lambda v, w: int(bool(v) and bool(w)),
    "|": operator.or_, "^": operator.xor, "&": operator.and_,
    "==": lambda v, w: int(v == w), "!=": lambda v, w: int(v != w),
    "<": lambda v, w: int(v < w), ">": lambda v, w: int(v > w),
    "<=": lambda v, w: int(v <= w), ">=": lambda v, w: int(v >= w),
    "<<": operator.lshift, ">>": operator.rshift, "+": operator.add, "-": operator.sub,
    "*": operator.mul, "/": lambda v, w: int(v / w), "%": operator.mod,
}  # fmt: skip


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
            raise _tok_error(d.at, "macro expansion in #if is too deep")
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
                    raise _tok_error(t, "defined needs a macro name")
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
            raise _tok_error(self.toks[self.i], f"unexpected {self.toks[self.i].text!r} in #if")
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
                raise _tok_error(self.d.at, "division by zero in #if")
            v = _PP_OPS[op](v, w)
        return v

    def _unary(self) -> int:
        op = self._peek()
        if op in ("!", "-", "+", "~"):
            self.i += 1
            v = self._unary()
            return {"!": int(not v), "-": -v, "+": v, "~": ~v}[op]
        if op == "(":
            self.i += 1
            v = self._binary(0)
            if self._peek() != ")":
                raise _tok_error(self.d.at, "missing ')' in #if")
            self.i += 1
            return v
        if self.i < len(self.toks) and self.toks[self.i].kind == "num":
            text = self.toks[self.i].text.rstrip("uU")
            self.i += 1
            value = _glsl_int(text)
            if value is None:
                raise _tok_error(self.d.at, f"#if needs integers, got {text}")
            return value
        raise _tok_error(self.d.at, f"cannot evaluate #if near {op or 'the end of the line'!r}")


# --- top-level structure -------------------------------------------------------------------------


@dataclass
class TopItem:
    """A top-level piece: leading trivia, then a directive, declaration or function."""

    kind: str  # directive, decl, prototype, function, trailer
    lead: list[Item]
    body: list[Item]
    name: str = ""  # function / prototype name
    calls: list[str] = field(default_factory=list)  # identifiers called (and macros used)

    @property
    def tokens(self) -> list[Token]:
        return [t for t in self.body if isinstance(t, Token)]

    @property
    def first(self) -> Token:
        for t in self.body:
            return t if isinstance(t, Token) else t.at
        raise AssertionError("empty item")


def split_top_level(items: list[Item]) -> list[TopItem]:
    """Top-level items; trivia after an item up to the end of its line stays with it."""
    out: list[TopItem] = []
    lead: list[Item] = []
    i, n = 0, len(items)
    while i < n:
        item = items[i]
        if isinstance(item, Directive):
            out.append(TopItem("directive", lead, [item]))
            lead = []
            i += 1
            continue
        if item.trivia:
            lead.append(item)
            i += 1
            continue
        start = i
        depth = 0
        kind = None
        sig_before_brace: list[Token] = []
        while i < n:
            t = items[i]
            i += 1
            if isinstance(t, Directive) or t.trivia:
                continue
            if t.text in "([":
                depth += 1
            elif t.text in ")]":
                depth -= 1
            elif t.text == "{":
                if depth == 0 and kind is None:
                    sig = _sig(x for x in items[start : i - 1] if isinstance(x, Token))
                    sig_before_brace = sig
                    if sig and sig[-1].text == ")" and not any(s.text == "=" for s in sig):
                        kind = "function"
                    else:
                        kind = "braced"
                depth += 1
            elif t.text == "}":
                depth -= 1
                if depth == 0 and kind == "function":
                    break
            elif t.text == ";" and depth == 0:
                break
            if depth < 0:
                raise _tok_error(t, f"unbalanced {t.text!r}")
        else:
            last = items[i - 1]
            at = last if isinstance(last, Token) else last.at
            raise _tok_error(at, "unexpected end of file (missing ';' or '}')")
        body = items[start:i]
        # trailing trivia on the same line belongs to this item
        while i < n and isinstance(items[i], Token) and items[i].kind in ("ws", "comment"):
            body.append(items[i])
            i += 1
        if i < n and isinstance(items[i], Token) and items[i].kind == "nl":
            body.append(items[i])
            i += 1
        sig = _sig(t for t in body if isinstance(t, Token))
        if kind == "function":
            name = _function_name(sig_before_brace)
            out.append(TopItem("function", lead, body, name, _calls(body)))
        elif kind is None and _is_prototype(sig):
            out.append(TopItem("prototype", lead, body, _function_name(sig[:-1])))
        else:
            out.append(TopItem("decl", lead, body))
        lead = []
    if lead:
        out.append(TopItem("trailer", lead, []))
    return out


def _function_name(sig: list[Token]) -> str:
    depth = 0
    for k in range(len(sig) - 1, -1, -1):
        t = sig[k].text
        if t == ")":
            depth += 1
        elif t == "(":
            depth -= 1
            if depth == 0:
                if k == 0 or sig[k - 1].kind != "id":
                    raise _tok_error(sig[k], "expected a function name before '('")
                return sig[k - 1].text
    raise _tok_error(sig[0], "cannot find the function's name")


def _is_prototype(sig: list[Token]) -> bool:
    if len(sig) < 4 or sig[-1].text != ";" or sig[-2].text != ")":
        return False
    first_paren = next(k for k, t in enumerate(sig) if t.text in "(=[")
    return sig[first_paren].text == "(" and first_paren > 0 and sig[first_paren - 1].kind == "id"


def _calls(body: Sequence[Item]) -> list[str]:
    """Names a function body refers to, in order: calls (an identifier before '(') as they are,
    other identifiers prefixed with '?' (they matter only when they name a macro)."""
    toks = [t for t in body if isinstance(t, Token) and not t.trivia]
    start = next((k for k, t in enumerate(toks) if t.text == "{"), len(toks))
    toks = toks[start:]  # the body only: the function's own name is not a call
    names: list[str] = []
    for k, t in enumerate(toks):
        if t.kind != "id":
            continue
        call = k + 1 < len(toks) and toks[k + 1].text == "("
        name = t.text if call else "?" + t.text
        if name not in names:
            names.append(name)
    return names


# --- the interface (SPEC §3), read from wgsl/chunks/interface.wgsl --------------------------------


@dataclass(frozen=True)
class Member:
    name: str
    type: str  # GLSL type
    array: int | None  # array length, or None


@dataclass(frozen=True)
class Block:
    name: str  # GLSL block name
    group: int
    binding: int
    members: tuple[Member, ...]


@cache
def interface_blocks() -> tuple[Block, ...]:
    """The uniform blocks of the interface description (``interface.UNIFORM_BLOCKS``) as GLSL
    std140 blocks: the layout the WGSL backend's structs and the packed buffers also follow."""
    from .interface import UNIFORM_BLOCKS

    return tuple(
        Block(
            b.glsl_name,
            b.group,
            b.binding,
            tuple(Member(f.name, f.type, f.count) for f in b.fields),
        )
        for b in UNIFORM_BLOCKS
    )


def _interface_uniforms() -> dict[str, tuple[Block, Member]]:
    return {m.name: (b, m) for b in interface_blocks() for m in b.members}


def _type_text(type_: str, array: int | None) -> str:
    return f"{type_}[{array}]" if array is not None else type_


# --- providers, written as the course framework wrote them ---------------------------------------


def provider_source(stage_providers: Sequence[tuple[str, str]]) -> str:
    """GLSL 1.20 text of the providers a stage calls: ``(slot, texture|constant|cube)``."""
    lines = []
    for slot, kind in stage_providers:
        fn = next(name for name, s in PROVIDERS.items() if s == slot)
        if kind == "constant":
            lines += [
                f"uniform vec4 {slot}Color;",
                f"vec4 {fn}(vec2 uv) {{",
                f"    return {slot}Color;",
                "}",
            ]
        elif kind == "cube":
            lines += [
                f"uniform samplerCube t{slot.capitalize()};",
                "// The raw world-space direction, Vulkan cube convention (+X -X +Y -Y +Z -Z).",
                f"vec4 {fn}(vec3 dir) {{",
                f"    return textureCube(t{slot.capitalize()}, dir);",
                "}",
            ]
        else:
            lines += [
                f"uniform sampler2D t{slot.capitalize()};",
                f"vec4 {fn}(vec2 uv) {{",
                f"    return texture2D(t{slot.capitalize()}, uv);",
                "}",
            ]
    return "\n".join(lines) + ("\n" if lines else "")


# --- translation ----------------------------------------------------------------------------------


@dataclass
class Piece:
    text: str
    origin: Token | None  # where it came from
    verbatim: bool  # text is origin.text exactly (offsets inside map 1:1)


class SourceMap:
    """Output character ranges → the token (file, offset) each came from."""

    def __init__(self, pieces: list[Piece]):
        self.starts: list[int] = []
        self.pieces = pieces
        pos = 0
        for p in pieces:
            self.starts.append(pos)
            pos += len(p.text)
        self.length = pos

    def locate(self, out_pos: int) -> tuple[Source, int] | None:
        """(source, character offset) of output character ``out_pos``; None for generated text."""
        if not self.pieces:
            return None
        k = max(0, bisect.bisect_right(self.starts, out_pos) - 1)
        # step back over generated pieces with no origin to the nearest real one
        while k >= 0 and self.pieces[k].origin is None:
            k -= 1
        if k < 0:
            return None
        piece = self.pieces[k]
        tok = piece.origin
        assert tok is not None
        offset = out_pos - self.starts[k] if piece.verbatim else 0
        return tok.src, tok.pos + min(max(offset, 0), max(len(tok.text) - 1, 0))


@dataclass
class Translation:
    """One translated stage: the 450 text, its source map and what it declared."""

    stage: str
    source: Source
    text: str
    source_map: SourceMap
    functions: dict[str, Token]  # user function name → its name token (for validation errors)


@dataclass
class _Var:
    name: str
    type: str
    array: int | None
    tok: Token


@dataclass
class _Stage:
    stage: str
    source: Source
    pre: Preprocessed
    items: list[TopItem]
    provider_items: list[TopItem]
    uniforms: dict[str, _Var] = field(default_factory=dict)
    attributes: dict[str, _Var] = field(default_factory=dict)
    varyings: dict[str, _Var] = field(default_factory=dict)


def translate_program(
    vertex: Source,
    fragment: Source,
    *,
    attributes: Sequence[str],
    providers: Sequence[tuple[str, str]],
    flags: frozenset[str] = frozenset(),
) -> tuple[Translation, Translation]:
    """Translate a vertex + fragment pair of GLSL 1.20 sources to Vulkan GLSL 450.

    ``attributes`` is the vertex layout (location = index), ``providers`` the variant's
    ``(slot, texture|constant|cube)`` pairs, ``flags`` the variant's feature flags.
    Raises ``ShaderError`` naming the construct and ``file:line:col`` of the 1.20 source.
    """
    vs = _analyse("vertex", vertex, providers, flags)
    fs = _analyse("fragment", fragment, providers, flags)
    _check_attributes(vs, attributes)
    locations = _varying_locations(vs, fs)
    return (
        _emit(vs, attributes, locations, flags, set(vs.uniforms) | set(fs.uniforms)),
        _emit(fs, attributes, locations, flags, set(vs.uniforms) | set(fs.uniforms)),
    )


def translate_stage(
    source: Source,
    stage: str,
    *,
    attributes: Sequence[str],
    providers: Sequence[tuple[str, str]],
    flags: frozenset[str] = frozenset(),
) -> Translation:
    """Translate one stage alone (``a4wgpu translate`` of a file without its twin): varyings
    get locations in this file's declaration order."""
    st = _analyse(stage, source, providers, flags)
    _check_attributes(st, attributes)
    locations = {}
    next_loc = 0
    for name, var in st.varyings.items():
        locations[name] = next_loc
        next_loc += _location_count(var)
    return _emit(st, attributes, locations, flags, set(st.uniforms))


def _check_attributes(vs: _Stage, attributes: Sequence[str]) -> None:
    for name, var in vs.attributes.items():
        if name not in attributes:
            raise _tok_error(
                var.tok,
                f"attribute {name} is not a vertex attribute of this mesh layout",
                f"the framework supplies {', '.join(attributes)}",
            )


def _analyse(
    stage: str, src: Source, providers: Sequence[tuple[str, str]], flags: frozenset[str]
) -> _Stage:
    if stage not in STAGES:
        raise ShaderError(f"unknown stage {stage!r}; expected vertex or fragment")
    pre = preprocess(src, flags)
    items = split_top_level(pre.items)
    called = set(called_providers(pre.text()))  # #define bodies included
    stage_providers = [(slot, kind) for slot, kind in providers if slot in called]
    missing = called - {slot for slot, _ in stage_providers}
    if missing:  # the variant was made from other text than this: a bug, but say it plainly
        raise ShaderError(f"{stage} stage calls providers {sorted(missing)} the variant lacks")
    gen = Source("<providers>", provider_source(stage_providers))
    provider_items = split_top_level(group_directives(tokenize(gen)))
    st = _Stage(stage, src, pre, items, provider_items)
    defined = {it.name: it for it in items if it.kind == "function"}
    for name in PROVIDERS:
        if name in defined:
            raise _tok_error(
                defined[name].first,
                f"function {name} is supplied by the framework",
                "remove your definition and call it as the assignment does",
            )
    if "main" not in defined:
        at = items[0].first if items else Token("ws", "", src, 0)
        raise _tok_error(at, f"the {stage} shader has no main()")
    consts = _int_constants(items, pre.macros)
    for it in provider_items + items:
        if it.kind == "decl":
            _declare(st, it, consts)
    return st


def _glsl_int(text: str) -> int | None:
    """The value of a GLSL integer literal (decimal, 0-prefixed octal, 0x hex, optional u);
    None for anything else (a float such as ``1.5``, or ``09``)."""
    text = text.rstrip("uU")
    try:
        if text[:2] in ("0x", "0X"):
            return int(text[2:], 16)
        return int(text, 8) if len(text) > 1 and text[0] == "0" else int(text, 10)
    except ValueError:
        return None


def _int_constants(items: list[TopItem], macros: dict[str, Macro]) -> dict[str, int]:
    """Integer constants usable as array sizes: ``const int N = 16;`` and ``#define N 16``."""
    out = {}
    for name, macro in macros.items():
        if macro.params is None and len(macro.body) == 1 and macro.body[0].kind == "num":
            value = _glsl_int(macro.body[0].text)
            if value is not None:
                out[name] = value
    for it in items:
        sig = _sig(it.tokens)
        texts = [t.text for t in sig]
        if it.kind == "decl" and texts[:2] == ["const", "int"] and len(sig) == 6:  # noqa: SIM102
            if texts[3] == "=" and sig[4].kind == "num" and texts[5] == ";":
                value = _glsl_int(texts[4])
                if value is not None:
                    out[texts[2]] = value
    return out


def _declare(st: _Stage, it: TopItem, consts: dict[str, int]) -> None:
    """Record a uniform/attribute/varying declaration (and check it against the interface)."""
    sig = _sig(it.tokens)
    quals = []
    k = 0
    while k < len(sig) and sig[k].text in QUALIFIERS | PRECISIONS:
        quals.append(sig[k])
        k += 1
    storage = [q for q in quals if q.text in ("uniform", "attribute", "varying")]
    if not storage:
        for q in quals:
            if q.text in ("in", "out", "inout"):
                raise _tok_error(
                    q,
                    f"'{q.text}' at global scope is GLSL 1.30+, not 1.20",
                    "use 'attribute' or 'varying' as the assignment does",
                )
        return
    if len(storage) > 1:
        raise _tok_error(storage[1], f"'{storage[0].text} {storage[1].text}' is not valid")
    storage_kw = storage[0].text
    if k >= len(sig) or sig[k].kind != "id":
        raise _tok_error(storage[0], f"{storage_kw}: expected a type")
    type_tok = sig[k]
    if k + 1 < len(sig) and sig[k + 1].text == "{":
        raise _tok_error(
            type_tok, f"{storage_kw} blocks are not GLSL 1.20", "declare loose uniforms"
        )
    for q in quals:
        if q.text not in ("uniform", "attribute", "varying", *PRECISIONS) and not (
            q.text == "centroid" and storage_kw == "varying"
        ):
            raise _tok_error(q, f"qualifier '{q.text}' on a {storage_kw} is not supported")
    declarators = _declarators(sig[k + 1 :], type_tok, consts)
    for name_tok, array, init in declarators:
        var = _Var(name_tok.text, type_tok.text, array, name_tok)
        if init is not None:
            raise _tok_error(
                init, f"{storage_kw} {var.name}: initializers are not supported",
                "the framework sets every uniform; remove '= ...'",
            )  # fmt: skip
        if storage_kw == "uniform":
            _declare_uniform(st, var)
        elif storage_kw == "attribute":
            if st.stage != "vertex":
                raise _tok_error(storage[0], "'attribute' is only allowed in the vertex shader")
            st.attributes[var.name] = var
        else:
            if var.name in st.varyings:
                raise _tok_error(name_tok, f"varying {var.name} is declared twice")
            if var.array is not None or var.type.startswith("mat"):
                # WebGPU (and so naga) pass only scalars and vectors between the stages
                raise _tok_error(
                    name_tok,
                    f"varying {_type_text(var.type, var.array)} {var.name}: only float and "
                    "vector varyings can pass between stages here",
                    "pass the columns or elements as separate vec varyings",
                )
            st.varyings[var.name] = var


def _declarators(
    sig: list[Token], type_tok: Token, consts: dict[str, int]
) -> list[tuple[Token, int | None, Token | None]]:
    out = []
    k = 0
    while k < len(sig):
        if sig[k].kind != "id":
            raise _tok_error(sig[k], f"expected a variable name after {type_tok.text}")
        name_tok = sig[k]
        k += 1
        array = None
        init = None
        if k < len(sig) and sig[k].text == "[":
            if k + 2 >= len(sig) or sig[k + 2].text != "]":
                raise _tok_error(sig[k], f"{name_tok.text}[...]: array size must be one number "
                                 "or one constant name")  # fmt: skip
            size = sig[k + 1]
            if size.kind == "num" and _glsl_int(size.text) is not None:
                array = _glsl_int(size.text)
            elif size.text in consts:
                array = consts[size.text]
            else:
                raise _tok_error(
                    size, f"array size {size.text} is not an integer constant the translator "
                    "knows", "use a number, 'const int N = 16;' or '#define N 16'",
                )  # fmt: skip
            k += 3
        if k < len(sig) and sig[k].text == "=":
            init = sig[k]
            depth = 0
            while k < len(sig) and not (depth == 0 and sig[k].text in ",;"):
                depth += sig[k].text in "([{"
                depth -= sig[k].text in ")]}"
                k += 1
        out.append((name_tok, array, init))
        if k < len(sig) and sig[k].text == ",":
            k += 1
            continue
        if k < len(sig) and sig[k].text == ";":
            k += 1
            break
        if k < len(sig):
            raise _tok_error(sig[k], f"unexpected {sig[k].text!r} in a declaration")
    return out


def _declare_uniform(st: _Stage, var: _Var) -> None:
    if var.name in TEXTURE_UNIFORMS:
        slot, type_ = TEXTURE_UNIFORMS[var.name]
        if var.type != type_ or var.array is not None:
            raise _tok_error(var.tok, f"uniform {var.name} is a {type_} in the framework")
        if var.tok.src.name != "<providers>" and var.name not in st.uniforms:
            raise _tok_error(
                var.tok, f"uniform {type_} {var.name}: the framework binds this texture only "
                "for its providers", f"call get{slot.capitalize()}Color(...) instead",
            )  # fmt: skip
        st.uniforms[var.name] = var
        return
    if var.type in ("sampler2D", "samplerCube", "sampler1D", "sampler3D"):
        raise _tok_error(
            var.tok,
            f"uniform {var.type} {var.name}: the framework binds no samplers of a shader's own",
            "read textures through getDiffuseColor(uv), getSpecularColor(uv), "
            "getNormalColor(uv) and getEnvironmentColor(dir)",
        )
    table = _interface_uniforms()
    if var.name not in table:
        known = ", ".join(m.name for b in interface_blocks() for m in b.members if "Color" not in
                          m.name)  # fmt: skip
        raise _tok_error(
            var.tok,
            f"uniform {var.name} is not part of the framework's shader interface, so nothing "
            "would ever set it",
            f"use one of {known}, or make it a const",
        )
    member = table[var.name][1]
    if (var.type, var.array) != (member.type, member.array):
        raise _tok_error(
            var.tok,
            f"uniform {var.name} is declared {_type_text(var.type, var.array)}, but the "
            f"framework supplies {_type_text(member.type, member.array)}",
            f"declare 'uniform {member.type} {var.name}"
            + (f"[{member.array}]" if member.array is not None else "")
            + ";'",
        )
    st.uniforms[var.name] = var


def _location_count(var: _Var) -> int:
    per = {"mat2": 2, "mat3": 3, "mat4": 4}.get(var.type, 1)
    return per * (var.array or 1)


def _varying_locations(vs: _Stage, fs: _Stage) -> dict[str, int]:
    """Locations by the vertex stage's declaration order; the fragment stage matches by name."""
    locations = {}
    next_loc = 0
    for name, var in vs.varyings.items():
        locations[name] = next_loc
        next_loc += _location_count(var)
    for name, var in fs.varyings.items():
        out = vs.varyings.get(name)
        if out is None:
            raise _tok_error(
                var.tok,
                f"varying {name} is read by the fragment shader but the vertex shader does "
                "not declare it",
                "declare and write it in the .vert file (varyings are matched by name)",
            )
        if (out.type, out.array) != (var.type, var.array):
            raise _tok_error(
                var.tok,
                f"varying {name} is {_type_text(var.type, var.array)} here but "
                f"{_type_text(out.type, out.array)} in the vertex shader "
                f"({out.tok.src.where(out.tok.pos)})",
            )
    return locations


def _emit(
    st: _Stage,
    attributes: Sequence[str],
    locations: dict[str, int],
    flags: frozenset[str],
    declared: set[str],
) -> Translation:
    pieces: list[Piece] = []

    def gen(text: str, origin: Token | None = None) -> None:
        pieces.append(Piece(text, origin, False))

    name = Path(st.source.name).name
    gen(f"#version 450\n// {name}: {st.stage} stage, translated from GLSL 1.20 by a4wgpu "
        "(do not edit)\n")  # fmt: skip
    for flag in sorted(flags):
        gen(f"#define {flag} 1\n")
    # uniform blocks: a member neither stage declared gets a name it cannot clash with (the
    # same names in both stages, so the pair also links as one program, e.g. in glslang)
    for block in interface_blocks():
        used = [m for m in block.members if m.name in st.uniforms]
        if not used:
            continue
        gen(f"layout(set={block.group}, binding={block.binding}, std140) uniform {block.name} {{\n")
        for m in block.members:
            var = st.uniforms.get(m.name)
            name = m.name if m.name in declared else PREFIX + m.name
            gen(f"    {m.type} ")
            gen(name, var.tok if var else None)
            gen(f"{'' if m.array is None else f'[{m.array}]'};\n")
        gen("};\n")
    textures = [v for v in st.uniforms.values() if v.name in TEXTURE_UNIFORMS]
    if textures:
        gen(f"layout(set=2, binding={SAMPLER_BINDING}) uniform sampler {SAMPLER};\n")
        for var in textures:
            slot, type_ = TEXTURE_UNIFORMS[var.name]
            gen(f"layout(set=2, binding={TEXTURE_BINDINGS[slot]}) uniform "
                f"{'textureCube' if type_ == 'samplerCube' else 'texture2D'} ")  # fmt: skip
            gen(var.name, var.tok)
            gen(";\n")
    if st.stage == "fragment":
        gen(f"layout(location=0) out vec4 {FRAG_OUT};\n")
    ctx = _Rewriter(st)
    # globals in file order (providers' first), then functions callee-first
    functions: dict[str, list[TopItem]] = {}
    order: list[str] = []
    for it in st.provider_items + st.items:
        if it.kind == "function":
            if it.name not in functions:
                order.append(it.name)
            functions.setdefault(it.name, []).append(it)
            continue
        if it.kind == "prototype":
            continue  # definitions are emitted callee-first instead
        if it.kind == "decl":
            replaced = _rewrite_decl(st, it, attributes, locations)
            if replaced is not None:
                pieces += ctx.trivia(it.lead) + replaced
                continue
        pieces += ctx.rewrite(it.lead + it.body)
    provider_names = {it.name for it in st.provider_items if it.kind == "function"}
    for name in _callee_first(functions, order, st):
        if name in provider_names and provider_names:
            gen("\n// the providers this stage calls, generated for the material's inputs\n")
            provider_names = set()
        for it in functions[name]:
            pieces += ctx.rewrite(it.lead + it.body)
    text = "".join(p.text for p in pieces)
    fn_tokens = {
        name: next(t for t in its[0].tokens if t.text == name) for name, its in functions.items()
    }
    return Translation(st.stage, st.source, text, SourceMap(pieces), fn_tokens)


def _rewrite_decl(
    st: _Stage, it: TopItem, attributes: Sequence[str], locations: dict[str, int]
) -> list[Piece] | None:
    """Pieces replacing a uniform/attribute/varying declaration ([] drops it), or None."""
    sig = _sig(it.tokens)
    storage = next((t for t in sig if t.text in ("uniform", "attribute", "varying")), None)
    if storage is None or storage.text not in [t.text for t in sig[:4]]:
        return None
    if storage.text == "uniform":
        return []  # the blocks above hold it
    type_i = next(k for k, t in enumerate(sig) if t.kind == "id" and t.text not in
                  QUALIFIERS | PRECISIONS)  # fmt: skip
    type_tok = sig[type_i]
    pieces: list[Piece] = []
    names = [t for t in sig[type_i + 1 :] if t.kind == "id" and t.text in
             (st.attributes if storage.text == "attribute" else st.varyings)]  # fmt: skip
    centroid = any(t.text == "centroid" for t in sig[:type_i])
    for name_tok in names:
        var = (st.attributes if storage.text == "attribute" else st.varyings)[name_tok.text]
        if var.tok is not name_tok:
            continue
        if storage.text == "attribute":
            loc, direction = attributes.index(var.name), "in"
        else:
            loc, direction = locations.get(var.name), "out" if st.stage == "vertex" else "in"
            if loc is None:
                continue  # unreachable: unmatched fragment varyings were refused
        text = f"layout(location={loc}) {'centroid ' if centroid else ''}{direction} "
        pieces.append(Piece(text, storage, False))
        pieces.append(Piece(type_tok.text, type_tok, True))
        pieces.append(Piece(" ", None, False))
        pieces.append(Piece(var.name, name_tok, True))
        if var.array is not None:
            pieces.append(Piece(f"[{var.array}]", name_tok, False))
        pieces.append(Piece(";", name_tok, False))
        pieces.append(Piece("\n", None, False))
    trailing = it.body[len(it.body) - 1]
    if isinstance(trailing, Token) and trailing.kind == "nl" and pieces:
        pieces.pop()
        tail = [t for t in it.body[::-1] if isinstance(t, Token)]
        comments = []
        for t in tail[1:]:
            if t.kind == "comment":
                comments.append(t)
            elif t.kind != "ws":
                break
        for c in reversed(comments):
            pieces += [Piece(" ", None, False), Piece(c.text, c, True)]
        pieces.append(Piece("\n", trailing, True))
    return pieces


def _callee_first(functions: dict[str, list[TopItem]], order: list[str], st: _Stage) -> list[str]:
    """Function names ordered so each comes after everything it calls, else in file order."""
    macro_refs = {
        name: [t.text for t in m.body if t.kind == "id"] for name, m in st.pre.macros.items()
    }

    def callees(name: str) -> list[str]:
        # calls, and (transitively) every identifier in the body of a macro the function uses
        out: list[str] = []
        stack = [c for it in functions[name] for c in it.calls]
        seen = set()
        while stack:
            c = stack.pop(0)
            if c in seen:
                continue
            seen.add(c)
            bare = c.lstrip("?")
            if bare in st.pre.macros:
                stack.extend(macro_refs[bare])
            elif c in functions and c not in out:
                out.append(c)
        return out

    result: list[str] = []
    state: dict[str, int] = {}  # 1 visiting, 2 done
    path: list[str] = []

    def visit(name: str) -> None:
        if state.get(name) == 2:
            return
        if state.get(name) == 1:
            cycle = [*path[path.index(name) :], name]
            tok = functions[name][0].first
            raise _tok_error(
                tok, f"recursion ({' → '.join(cycle)}) is not allowed in GLSL",
                "rewrite it as a loop",
            )  # fmt: skip
        state[name] = 1
        path.append(name)
        for callee in callees(name):
            visit(callee)
        path.pop()
        state[name] = 2
        result.append(name)

    for name in order:
        visit(name)
    return result


class _Rewriter:
    """Token-level rewriting of code: built-ins, texture calls, renamed identifiers."""

    def __init__(self, st: _Stage):
        self.st = st

    def trivia(self, items: list[Item]) -> list[Piece]:
        return self.rewrite(items)

    def rewrite(self, items: Sequence[Item]) -> list[Piece]:
        out: list[Piece] = []
        toks: list[Token] = []
        for item in items:
            if isinstance(item, Directive):
                out += self._tokens(toks)
                toks = []
                out += self._directive(item)
            else:
                toks.append(item)
        out += self._tokens(toks)
        return out

    def _directive(self, d: Directive) -> list[Piece]:
        if d.name == "define":  # rewrite the body like code (it may hold gl_FragColor)
            sig_idx = [i for i, t in enumerate(d.tokens) if not t.trivia]
            head = d.tokens[: sig_idx[2] + 1]
            return [Piece(t.text, t, True) for t in head] + self._tokens(d.tokens[sig_idx[2] + 1 :])
        return [Piece(t.text, t, True) for t in d.tokens]

    def _tokens(self, toks: list[Token]) -> list[Piece]:
        out: list[Piece] = []
        i = 0
        stage = self.st.stage
        while i < len(toks):
            t = toks[i]
            if t.kind != "id":
                out.append(Piece(t.text, t, True))
                i += 1
                continue
            name = t.text
            nxt = _next_sig(toks, i + 1)
            is_call = nxt is not None and toks[nxt].text == "("
            if name == "gl_FragColor":
                if stage != "fragment":
                    raise _tok_error(t, "gl_FragColor is only available in the fragment shader")
                out.append(Piece(FRAG_OUT, t, False))
            elif name == "gl_FragData":
                raise _tok_error(t, "gl_FragData is not supported", "write gl_FragColor")
            elif name.startswith("gl_") and name not in ALLOWED_BUILTINS[stage]:
                raise _tok_error(
                    t,
                    f"built-in {name} is not available to {stage} shaders of this framework",
                    "use the framework's uniforms (mWorld, mView, mProj, mViewProjection, ...) "
                    "and attributes (vPosition, vNormal, vUV)",
                )
            elif name in TEXTURE_CALLS and is_call:
                assert nxt is not None
                pieces, i = self._texture_call(toks, i, nxt)
                out += pieces
                continue
            elif name in UNSUPPORTED_CALLS or (name in TEXTURE_CALLS and not is_call):
                raise _tok_error(
                    t,
                    f"{name} is not supported by the translator",
                    "read textures through the providers (getDiffuseColor(uv), ...)",
                )
            elif name in RENAMED or name.startswith(PREFIX):
                out.append(Piece(PREFIX + name, t, False))  # a 450 keyword: rename
            else:
                out.append(Piece(name, t, True))
            i += 1
        return out

    def _texture_call(self, toks: list[Token], i: int, open_i: int) -> tuple[list[Piece], int]:
        fn = toks[i]
        sampler_type, kind, want = TEXTURE_CALLS[fn.text]
        args, close_i = _split_args(toks, open_i)
        bias = kind == "sample" and len(args) == 3
        if len(args) != want and not bias:
            raise _tok_error(fn, f"{fn.text} takes {want} arguments, got {len(args)}")
        first = _sig(args[0])
        var = self.st.uniforms.get(first[0].text) if len(first) == 1 else None
        if var is not None and kind == "size" and var.type == "samplerCube":
            sampler_type = "samplerCube"
        if var is None and len(first) == 1 and first[0].text in TEXTURE_UNIFORMS:
            slot = TEXTURE_UNIFORMS[first[0].text][0]
            raise _tok_error(
                first[0],
                f"{fn.text}({first[0].text}, ...): {first[0].text} is bound only where the "
                f"material's {slot} input is a texture and this stage calls "
                f"get{slot.capitalize()}Color",
                f"call get{slot.capitalize()}Color(...) instead",
            )
        if var is None or var.type != sampler_type:
            raise _tok_error(
                first[0] if first else fn,
                f"{fn.text}: the first argument must be a framework {sampler_type}",
                "read textures through the providers (getDiffuseColor(uv), ...)",
            )
        if bias and self.st.stage == "vertex":
            raise _tok_error(fn, f"{fn.text} with a bias is not allowed in the vertex stage")
        # naga rejects implicit-LOD sampling in the vertex stage: level 0 (no mipmaps anyway)
        implicit_in_vertex = kind == "sample" and self.st.stage == "vertex"
        name = {"sample": "texture", "lod": "textureLod", "fetch": "texelFetch",
                "size": "textureSize"}[kind]  # fmt: skip
        out = [Piece("textureLod" if implicit_in_vertex else name, fn, False)]
        out.append(Piece("(", toks[open_i], True))
        out.append(Piece(f"{sampler_type}(", fn, False))
        out.append(Piece(first[0].text, first[0], True))
        out.append(Piece(f", {SAMPLER})", fn, False))
        for arg in args[1:]:
            out.append(Piece(",", fn, False))
            out += self._tokens(arg)
        if implicit_in_vertex:
            out.append(Piece(", 0.0", fn, False))
        out.append(Piece(")", toks[close_i], True))
        return out, close_i + 1


def _next_sig(toks: list[Token], i: int) -> int | None:
    while i < len(toks) and toks[i].trivia:
        i += 1
    return i if i < len(toks) else None


def _split_args(toks: list[Token], open_i: int) -> tuple[list[list[Token]], int]:
    """Arguments of the call whose '(' is at ``open_i``; returns them and the ')' index."""
    args: list[list[Token]] = [[]]
    depth = 0
    for j in range(open_i, len(toks)):
        t = toks[j]
        if t.text in "([{":
            depth += 1
            if depth == 1:
                continue
        elif t.text in ")]}":
            depth -= 1
            if depth == 0:
                return ([] if args == [[]] else args), j
        elif t.text == "," and depth == 1:
            args.append([])
            continue
        args[-1].append(t)
    raise _tok_error(toks[open_i], "missing ')'")


# --- files ----------------------------------------------------------------------------------------


def glsl_shader_paths(shader: str, shader_file: Path | None = None) -> tuple[Path, Path]:
    """The ``.vert`` and ``.frag`` files of a built-in shader, or of the user's ``NAME.vert``."""
    if shader_file is not None:
        if shader_file.suffix != ".vert":
            raise ShaderError(
                f"user shader {shader!r} is WGSL ({shader_file.name}), which the glsl backend "
                "cannot run; render it with --backend wgsl (or write NAME.vert + NAME.frag)",
                file=shader_file,
            )
        return shader_file, shader_file.with_suffix(".frag")
    folder = source_dir("glsl_ref")
    return folder / f"{shader}.vert", folder / f"{shader}.frag"


def load_sources(shader: str, shader_file: Path | None = None) -> tuple[Source, Source]:
    """The two GLSL 1.20 sources of a shader, named by their paths for error messages."""
    vert, frag = glsl_shader_paths(shader, shader_file)
    return (
        Source(str(vert), read_source(vert), vert),
        Source(str(frag), read_source(frag), frag),
    )


def scan_glsl(shader: str, shader_file: Path | None, flags: frozenset[str]) -> str:
    """Both stages' active text (conditionals resolved by ``flags``), for the provider scan."""
    vert, frag = load_sources(shader, shader_file)
    return _scan(vert.name, vert.text, frag.name, frag.text, flags)


@lru_cache(maxsize=64)
def _scan(
    vert_name: str, vert_text: str, frag_name: str, frag_text: str, flags: frozenset[str]
) -> str:
    # keyed by the files' text: every material of every prepared frame scans its shader
    vert, frag = Source(vert_name, vert_text), Source(frag_name, frag_text)
    return preprocess(vert, flags).text() + "\n" + preprocess(frag, flags).text()
