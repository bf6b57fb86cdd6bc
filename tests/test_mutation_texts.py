"""scripts/mutation_pass.py's mutations still apply: each text is found at the occurrence the
script changes, in a file that exists, and each names guarding tests that exist — so moving
shader text breaks this fast test, not the (minutes-long) pass.  docs/mutations.md, the pass's
table, lists exactly these mutations."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
_spec = importlib.util.spec_from_file_location("mutation_pass", ROOT / "scripts/mutation_pass.py")
assert _spec and _spec.loader
mutation_pass = importlib.util.module_from_spec(_spec)
sys.modules["mutation_pass"] = mutation_pass  # dataclasses look their module up
_spec.loader.exec_module(mutation_pass)
MUTATIONS = mutation_pass.MUTATIONS


@pytest.mark.parametrize("m", MUTATIONS, ids=[f"{m.backend} {m.term}" for m in MUTATIONS])
def test_mutation_text_is_where_the_pass_changes_it(m):
    mutated = mutation_pass.mutated_text(m)  # raises TextNotFound naming file and text
    assert mutated != (ROOT / m.file).read_text(encoding="utf-8")
    for test in m.guards():
        assert (ROOT / test).is_file(), f"{m.term}: guarding test file {test} does not exist"


def _open_branches(text: str, offset: int) -> list[str]:
    """The preprocessor branches (``#if X`` or ``#else of X``) open at ``offset``."""
    stack: list[str] = []
    for line in text[:offset].splitlines():
        words = line.split()
        if words[:1] == ["#if"]:
            stack.append(words[1])
        elif words[:1] == ["#else"]:
            stack[-1] = f"else of {stack[-1]}"
        elif words[:1] == ["#endif"]:
            stack.pop()
    return stack


@pytest.mark.parametrize("m", [m for m in MUTATIONS if m.file.endswith(".wgsl")],
                         ids=lambda m: f"{m.backend} {m.term}")  # fmt: skip
def test_wgsl_mutations_change_the_guarded_code(m):
    """Not the UNGUARDED branch (only the stability diagnostics compile it): a mutation there
    changes nothing any render draws."""
    text = (ROOT / m.file).read_text(encoding="utf-8")
    offset = -1
    for _ in range(m.nth):
        offset = text.find(m.old, offset + 1)
    assert "UNGUARDED" not in _open_branches(text, offset)


def test_a_moved_text_is_reported_not_a_crash(tmp_path):
    moved = mutation_pass.Mutation("wgsl", "exposure", "wgsl/Phong.wgsl", "frame.exposure * color",
                                   "(frame.exposure + 0.01) * color")  # fmt: skip
    with pytest.raises(mutation_pass.TextNotFound) as e:
        mutation_pass.mutated_text(moved)
    assert str(e.value) == (
        "wgsl/Phong.wgsl: occurrence 1 of 'frame.exposure * color' not found (0 there)"
    )


def test_every_mutation_is_distinct_and_in_the_committed_table():
    keys = [(m.file, m.old, m.nth) for m in MUTATIONS]
    assert len(set(keys)) == len(keys)
    table = (ROOT / "docs" / "mutations.md").read_text(encoding="utf-8")
    rows = [line for line in table.splitlines() if line.startswith("| ") and "---" not in line]
    assert len(rows) - 1 == len(MUTATIONS)  # header + one row per mutation
    assert "**survived**" not in table and "**text not found**" not in table
