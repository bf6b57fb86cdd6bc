"""The source map: output character ranges → the 1.20 token each came from."""

from __future__ import annotations

import bisect
from dataclasses import dataclass, field

from .lexer import Source, Token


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
    warnings: tuple[str, ...] = ()  # file:line:col: what reads a default (unset uniforms, ...)
    # for placing naga's span-less validation errors (placement.py): each user function's
    # tokens, the stage's global types and the functions' return types
    bodies: dict[str, list[Token]] = field(default_factory=dict)
    types: dict[str, str] = field(default_factory=dict)
    returns: dict[str, str] = field(default_factory=dict)
