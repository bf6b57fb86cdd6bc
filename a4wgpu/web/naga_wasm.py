"""naga's WGSL of the glsl backend's Vulkan GLSL 450, made by the npm package ``naga-wasm``.

The glsl backend hands the translated 450 text of a GLSL 1.20 shader to naga inside wgpu; a
browser takes only WGSL, so an exported page of a GLSL material carries what naga's WGSL
writer makes of the same 450 text (naga-wasm 30, through Node.js, at export time).  Found in
``$A4WGPU_NAGA_WASM``, ``./node_modules``, the repository's ``node_modules`` or npm's global
folder; ``make setup-test`` installs it.
"""

from __future__ import annotations

import functools
import json
import os
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

from ..errors import A4Error

NAGA_WASM_ENV = "A4WGPU_NAGA_WASM"
INSTALL_HINT = (
    "install Node.js and run 'npm install naga-wasm@30.1.0' in the working directory "
    f"(or point {NAGA_WASM_ENV} at its folder)"
)
# Many stages per Node process: JSON [{glsl, stage}] on stdin, [{wgsl} | {error}] on stdout.
_BATCH_SCRIPT = r"""
const [url] = process.argv.slice(1);
const { parseGlsl, validate, writeWgsl } = await import(url);
const chunks = [];
for await (const c of process.stdin) chunks.push(c);
const out = JSON.parse(Buffer.concat(chunks).toString("utf8")).map(({ glsl, stage }) => {
  try {
    const module = parseGlsl(glsl, { stage });
    return { wgsl: writeWgsl(module, validate(module), {}) };
  } catch (e) {
    return { error: String((e && (e.formatted || e.message)) || e) };
  }
});
process.stdout.write(JSON.stringify(out));
"""


@dataclass(frozen=True)
class NagaWasm:
    """Node.js and naga-wasm's Node entry point."""

    node: str
    entry: Path


@functools.cache
def find_naga_wasm() -> NagaWasm | None:
    """Node.js and naga-wasm, or None when either is missing (looked up once a process)."""
    node = shutil.which("node")
    if node is None:
        return None
    candidates = []
    if os.environ.get(NAGA_WASM_ENV):
        candidates.append(Path(os.environ[NAGA_WASM_ENV]))
    candidates += [Path.cwd() / "node_modules" / "naga-wasm"]
    candidates += [Path(__file__).resolve().parents[2] / "node_modules" / "naga-wasm"]
    for folder in candidates:
        if (folder / "dist" / "node.js").is_file():
            return NagaWasm(node, folder / "dist" / "node.js")
    try:  # npm's global folder last: asking npm takes a second or two
        root = subprocess.run(
            ["npm", "root", "-g"], capture_output=True, text=True, timeout=20, check=False
        ).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return None
    entry = Path(root) / "naga-wasm" / "dist" / "node.js"
    return NagaWasm(node, entry) if root and entry.is_file() else None


# (450 text, stage) → WGSL: a page of many variants, or many pages, runs Node once per text.
_MADE: dict[tuple[str, str], str] = {}


def glsl_to_wgsl(
    stages: list[tuple[str, str]], naga: NagaWasm | None = None
) -> list[str | A4Error]:
    """naga's WGSL of each ``(glsl 450 text, "vertex" | "fragment")``, or the error naga gave
    for it (an :class:`A4Error` without a file: the caller knows which shader it was)."""
    todo = list(dict.fromkeys(s for s in stages if s not in _MADE))
    made = dict(zip(todo, _run(todo, naga))) if todo else {}
    _MADE.update((k, v) for k, v in made.items() if isinstance(v, str))
    return [_MADE.get(s) or made[s] for s in stages]


def _run(stages: list[tuple[str, str]], naga: NagaWasm | None) -> list[str | A4Error]:
    naga = naga or find_naga_wasm()
    if naga is None:
        raise A4Error(
            f"a GLSL material needs naga-wasm to become WGSL for the page; {INSTALL_HINT}"
        )
    payload = json.dumps([{"glsl": text, "stage": stage} for text, stage in stages])
    try:
        proc = subprocess.run(
            [naga.node, "--input-type=module", "-e", _BATCH_SCRIPT, naga.entry.as_uri()],
            input=payload, capture_output=True, text=True, timeout=120, check=False,
        )  # fmt: skip
    except (OSError, subprocess.SubprocessError) as exc:
        raise A4Error(f"naga-wasm could not run ({exc}); {INSTALL_HINT}") from None
    if proc.returncode != 0:
        tail = " | ".join(proc.stderr.strip().splitlines()[-3:]) or "no output"
        raise A4Error(f"naga-wasm failed ({tail}); {INSTALL_HINT}")
    return [
        r["wgsl"] if "wgsl" in r else A4Error(" ".join(r["error"].split()))
        for r in json.loads(proc.stdout)
    ]
