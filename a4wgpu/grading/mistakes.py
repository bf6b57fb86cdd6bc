"""The catalogue of named mistakes (``mistakes.toml``): common slips of the assignment, each a
small edit of the reference shader.  A submission that differs from the package's shader but
matches one of these pictures within 1/255 is told which slip it made."""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

CATALOGUE = Path(__file__).with_name("mistakes.toml")
MATCH = 1.0 / 255.0  # a mistake "matches exactly" within one level on every channel


@dataclass(frozen=True)
class Mistake:
    """One slip applied to one course shader: the whole edited pair, ready to render."""

    name: str
    shader: str
    vert: str
    frag: str

    @property
    def key(self) -> str:
        return f"{self.shader}: {self.name}"


def apply_edit(text: str, search: str, replace: str, where: str) -> str:
    """``text`` with the one occurrence of ``search`` replaced; ValueError when it does not
    occur exactly once (the catalogue no longer fits the reference shader)."""
    count = text.count(search)
    if count != 1:
        raise ValueError(f"{where}: the search text occurs {count} times, not once: {search!r}")
    return text.replace(search, replace)


@lru_cache(maxsize=1)
def mistakes() -> tuple[Mistake, ...]:
    """Every catalogued mistake, applied to the reference GLSL (``glsl_ref/``)."""
    from ..shaders.sources import source_dir

    ref = source_dir("glsl_ref")
    out = []
    with open(CATALOGUE, "rb") as f:
        entries = tomllib.load(f)["mistake"]
    for k, entry in enumerate(entries):
        searches = entry["search"] if isinstance(entry["search"], list) else [entry["search"]]
        replaces = entry["replace"] if isinstance(entry["replace"], list) else [entry["replace"]]
        if len(searches) != len(replaces):
            raise ValueError(f"{CATALOGUE.name} entry {k + 1}: as many replace as search texts")
        for shader in entry["shader"]:
            texts = {e: (ref / f"{shader}.{e}").read_text("utf-8") for e in ("vert", "frag")}
            stage = entry["stage"]
            for search, replace in zip(searches, replaces):
                where = f"{CATALOGUE.name} entry {k + 1} ({entry['name']}) in {shader}.{stage}"
                texts[stage] = apply_edit(texts[stage], search, replace, where)
            out.append(Mistake(entry["name"], shader, texts["vert"], texts["frag"]))
    return tuple(out)


def mistakes_of(shader: str) -> tuple[Mistake, ...]:
    """The catalogued mistakes of one course shader, in catalogue order."""
    return tuple(m for m in mistakes() if m.shader == shader)
