"""What the analysis records of one stage, for the emitter."""

from __future__ import annotations

from dataclasses import dataclass, field

from .lexer import Source, Token
from .preprocessor import Preprocessed
from .toplevel import TopItem


@dataclass
class Var:
    name: str
    type: str
    array: int | None
    tok: Token


@dataclass
class Stage:
    stage: str
    source: Source
    pre: Preprocessed
    items: list[TopItem]
    provider_items: list[TopItem]
    uniforms: dict[str, Var] = field(default_factory=dict)
    attributes: dict[str, Var] = field(default_factory=dict)
    varyings: dict[str, Var] = field(default_factory=dict)
    bindings: dict[str, str | None] = field(default_factory=dict)  # attribute → vertex input
    unset: dict[str, Var] = field(default_factory=dict)  # uniforms nothing sets: read zero
    warnings: list[str] = field(default_factory=list)
    indirect: set[str] = field(default_factory=set)  # attributes read through a hidden input
