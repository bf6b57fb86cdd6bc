"""Sources and tokens: the lexer every later stage works on, and located errors."""

from __future__ import annotations

import bisect
import re
from collections.abc import Iterable
from pathlib import Path

from ...errors import ShaderError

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


BOM = "\ufeff"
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


def tokenize(src: Source, lenient: bool = False) -> list[Token]:
    """All tokens of ``src``, trivia (whitespace, newlines, comments) included.  ``lenient``:
    a character no token starts with becomes a token of kind ``bad`` (the preprocessor refuses
    it where it is active, so an earlier error is reported first, in file order as glslang
    reads it, and an inactive ``#if 0`` block may hold anything)."""
    tokens: list[Token] = []
    pos, text = 0, src.text
    if text.startswith(BOM):  # a UTF-8 byte-order mark, as editors on Windows write: no code
        tokens.append(Token("ws", " ", src, 0))  # one character, as in the file
        pos = 1
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if m is None and lenient:
            tokens.append(Token("bad", text[pos], src, pos))
            pos += 1
            continue
        if m is None:
            raise error(src, pos, *unexpected_character(text[pos]))
        kind = m.lastgroup or "punct"
        if kind == "open":
            raise error(src, pos, "unterminated /* comment")
        tokens.append(Token(kind, m.group(), src, pos))
        pos = m.end()
    return tokens


def bad_token_error(tok: Token) -> ShaderError:
    """The error for a ``bad`` token of a lenient tokenize."""
    message, fix = unexpected_character(tok.text)
    return error(tok.src, tok.pos, message, fix)


def unexpected_character(char: str) -> tuple[str, str]:
    """(message, fix) for a character no GLSL token starts with."""
    if "\udc80" <= char <= "\udcff":  # a byte read_glsl could not decode (surrogateescape)
        return (f"byte 0x{ord(char) - 0xDC00:02X} is not text: the file is not UTF-8 (nor ASCII)",
                "GLSL source is ASCII; remove the byte or save the file as UTF-8")  # fmt: skip
    if char == BOM:
        return "a byte-order mark (U+FEFF) inside the file", "remove it"
    return f"unexpected character {char!r}", ""


def error(src: Source, pos: int, message: str, fix: str = "") -> ShaderError:
    line, col = src.line_col(pos)
    # file:line:col in front, as compilers print it (A4Error alone knows no columns)
    err = ShaderError(f"{src.name}:{line}:{col}: {message}" + (f"; {fix}" if fix else ""))
    err.file, err.line = str(src.path or src.name), line
    err.column = col  # type: ignore[attr-defined]
    return err


def tok_error(tok: Token, message: str, fix: str = "") -> ShaderError:
    return error(tok.src, tok.pos, message, fix)


def significant(tokens: Iterable[Token]) -> list[Token]:
    return [t for t in tokens if not t.trivia]


def previous_significant(toks: list[Token], i: int) -> int | None:
    for j in range(i - 1, -1, -1):
        if not toks[j].trivia:
            return j
    return None


def next_significant(toks: list[Token], i: int) -> int | None:
    while i < len(toks) and toks[i].trivia:
        i += 1
    return i if i < len(toks) else None


def closing_brackets(toks: list[Token]) -> dict[int, int]:
    """Index of each bracket's closer, by the opener's index, counted as ``split_args`` counts
    (any of ``([{`` opens, any of ``)]}`` closes); an opener never closed has no entry.  One
    pass, so that a walk asking at every bracket stays linear (6000 nested '(' took 40 s)."""
    closers: dict[int, int] = {}
    open_at: list[int] = []
    for j, t in enumerate(toks):
        if t.text in "([{":
            open_at.append(j)
        elif t.text in ")]}" and open_at:
            closers[open_at.pop()] = j
    return closers


def split_args(toks: list[Token], open_i: int) -> tuple[list[list[Token]], int]:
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
    raise tok_error(toks[open_i], "missing ')'")
