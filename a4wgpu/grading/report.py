"""REPORT/: results written as they arrive, so an interrupted run resumes where it stopped.

``results.jsonl`` is the journal: one line per finished task, appended and flushed as the
result arrives (images are written first, atomically, so a line never names a missing file).
``results.json``, ``results.csv`` and ``index.html`` are rebuilt from it, atomically, every
few seconds and at the end.  A resumed run reads the journal back; a half-written last line (the
run killed mid-write) is ignored and that task runs again.
"""

from __future__ import annotations

import csv
import hashlib
import html
import io
import json
import os
import re
import time
from pathlib import Path
from typing import Any

from ..errors import A4Error
from ..io.files import write_atomic, write_text
from .submissions import COURSE_SHADERS
from .tasks import METRICS, VERDICTS

JOURNAL = "results.jsonl"
FIELDS = ("submission", "shader", "scene", "verdict", *METRICS, "error")
REFRESH_SECONDS = 2.0


def slug(name: str) -> str:
    """A file-name-safe, collision-free form of a submission's folder name."""
    safe = re.sub(r"[^A-Za-z0-9_.-]+", "_", name)[:40].strip("._") or "submission"
    return f"{safe}-{hashlib.sha1(name.encode('utf-8', 'surrogateescape')).hexdigest()[:6]}"


def result_key(r: dict[str, Any]) -> tuple[str, str, str]:
    return r["submission"], r["shader"], r["scene"]


class Report:
    """The REPORT/ folder of one grading run."""

    def __init__(self, folder: Path, meta: dict[str, Any], *, resume: bool):
        self.folder = folder
        self.meta = meta
        self.results: dict[tuple[str, str, str], dict[str, Any]] = {}
        self.rows: list[str] = []  # every submission, in order, even one with nothing graded
        self._last_refresh = 0.0
        journal = folder / JOURNAL
        if journal.exists() and not resume:
            raise A4Error(
                f"{folder} already holds the results of a grading run; pass --resume to "
                "continue it, or choose another -o (or remove the folder) to start over",
                file=journal,
            )
        if resume and journal.exists():
            self._read_journal(journal)
        folder.mkdir(parents=True, exist_ok=True)
        tail = journal.read_bytes()[-1:] if journal.exists() else b""
        torn = tail not in (b"", b"\n")
        self._journal = open(journal, "a", encoding="utf-8")  # noqa: SIM115 (open for the run)
        if torn:  # end the half-written line, or the next result would be glued to it
            self._journal.write("\n")

    def _read_journal(self, journal: Path) -> None:
        for line in journal.read_text(encoding="utf-8", errors="replace").splitlines():
            try:
                entry = json.loads(line)
                self.results[result_key(entry)] = entry
            except (json.JSONDecodeError, KeyError, TypeError):
                continue  # the line an interrupted run was writing

    def done(self, key: tuple[str, str, str], digest: str) -> bool:
        """True when the journal holds this task's result for the same inputs."""
        entry = self.results.get(key)
        return entry is not None and entry.get("digest") == digest

    def add(self, result: dict[str, Any]) -> None:
        """Store one result: images, then the journal line, then (throttled) the summaries."""
        entry = {k: v for k, v in result.items() if k != "images"}
        entry["images"] = {}
        for kind, data in sorted(result.get("images", {}).items()):
            if kind == "reference":
                w, h = self.meta["size"]
                rel = f"img/reference/{result['scene']}-{w}x{h}.png"
            else:
                name = f"{result['shader']}-{result['scene']}-{kind}.png"
                rel = f"img/{slug(result['submission'])}/{name}"
            if kind != "reference" or not (self.folder / rel).exists():
                write_atomic(self.folder / rel, data)
            entry["images"][kind] = rel
        self.results[result_key(entry)] = entry
        self._journal.write(json.dumps(entry, sort_keys=True) + "\n")
        self._journal.flush()
        os.fsync(self._journal.fileno())
        if time.monotonic() - self._last_refresh > REFRESH_SECONDS:
            self.refresh()

    def add_unless_same(self, result: dict[str, Any]) -> None:
        """``add`` a result decided without rendering, unless the journal already has it."""
        old = self.results.get(result_key(result))
        same = ("digest", "verdict", "error")
        if old is None or any(old.get(k) != result.get(k) for k in same):
            self.add(result)

    def refresh(self) -> None:
        """Rewrite results.json, results.csv and index.html from what has arrived."""
        self._last_refresh = time.monotonic()
        entries = self.sorted_results()
        write_text(self.folder / "results.json", json.dumps(
            {"meta": self.meta, "results": entries}, indent=1, sort_keys=True) + "\n")  # fmt: skip
        buf = io.StringIO()
        writer = csv.writer(buf, lineterminator="\n")
        writer.writerow(FIELDS)
        for e in entries:
            writer.writerow(["" if e.get(f) is None else e.get(f) for f in FIELDS])
        write_text(self.folder / "results.csv", buf.getvalue())
        write_text(self.folder / "index.html", render_html(self.meta, self.rows, entries))

    def sorted_results(self) -> list[dict[str, Any]]:
        order = {s: i for i, s in enumerate(COURSE_SHADERS)}
        return sorted(
            self.results.values(),
            key=lambda e: (e["submission"], order.get(e["shader"], 99), e["scene"]),
        )

    def close(self) -> None:
        self.refresh()
        self._journal.close()


_COLOURS = {"ok": "#2e7d32", "differs": "#ef6c00", "does not compile": "#c62828",
            "timed out": "#6a1b9a", "crashed": "#4e342e", "missing": "#9e9e9e"}  # fmt: skip

_STYLE = """body{font:14px system-ui,sans-serif;margin:1em}table{border-collapse:collapse}
td,th{border:1px solid #ccc;padding:4px;vertical-align:top}th{cursor:pointer;background:#eee}
.v{color:#fff;padding:1px 5px;border-radius:3px;font-weight:600}.m{font:12px monospace}
pre{max-width:28em;white-space:pre-wrap;font-size:11px;margin:2px 0}img{image-rendering:pixelated;
width:96px;border:1px solid #999}.s{margin-bottom:6px}.n{color:#999;font-size:12px}"""

_SCRIPT = """function sortBy(c){const t=document.getElementById('g'),b=t.tBodies[0],
r=[...b.rows],k=x=>x.cells[c].dataset.k,n=r.every(x=>!isNaN(parseFloat(k(x))));
const d=t.dataset.c==c&&t.dataset.d!='1';t.dataset.c=c;t.dataset.d=d?'1':'0';
r.sort((p,q)=>{const a=k(p),e=k(q),v=n?parseFloat(a)-parseFloat(e):a.localeCompare(e);
return d?-v:v});r.forEach(x=>b.appendChild(x))}"""


def render_html(meta: dict[str, Any], rows: list[str], entries: list[dict[str, Any]]) -> str:
    """One row per submission, one column per shader; click a header to sort by it."""
    by_cell: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for e in entries:
        by_cell.setdefault((e["submission"], e["shader"]), []).append(e)
    names = list(dict.fromkeys([*rows, *(e["submission"] for e in entries)]))
    rank = {v: i for i, v in enumerate(VERDICTS)}
    out = [
        "<!doctype html><meta charset=utf-8><title>a4wgpu grade</title>",
        f"<style>{_STYLE}</style><script>{_SCRIPT}</script>",
        f"<h1>Grading report</h1><p>{len(names)} submissions; {len(entries)} results; "
        f"{meta['size'][0]}x{meta['size'][1]}; ok = max abs difference ≤ "
        f"{meta['tolerance'] * 255:g}/255 against the package's own shader on the same scene. "
        "Images: reference | submission | difference ×32. Click a header to sort.</p>",
        "<table id=g><thead><tr><th onclick=sortBy(0)>submission</th><th onclick=sortBy(1)>ok</th>",
    ]
    out += [f"<th onclick=sortBy({i + 2})>{s}</th>" for i, s in enumerate(COURSE_SHADERS)]
    out.append("</tr></thead><tbody>")
    for name in names:
        cells = [by_cell.get((name, s), []) for s in COURSE_SHADERS]
        graded = [e for c in cells for e in c if e["verdict"] != "missing"]
        ok = sum(e["verdict"] == "ok" for e in graded)
        out.append(f"<tr><td data-k='{html.escape(name, quote=True)}'>{html.escape(name)}</td>"
                   f"<td data-k={ok}>{ok}/{len(graded)}</td>")  # fmt: skip
        for cell in cells:
            worst = max((rank.get(e["verdict"], 0) for e in cell), default=len(VERDICTS))
            flips = [e["flip_mean"] for e in cell if e.get("flip_mean") is not None]
            key = worst + (max(flips) if flips else 0.99)
            out.append(f"<td data-k={key:.6f}>")
            out += [_scene_html(e) for e in cell] or ["<span class=n>not graded: no scene of "
                                                      "this run uses it</span>"]  # fmt: skip
            out.append("</td>")
        out.append("</tr>")
    out.append("</tbody></table>")
    return "\n".join(out) + "\n"


def _scene_html(e: dict[str, Any]) -> str:
    v = e["verdict"]
    parts = [f"<div class=s><span class=v style='background:{_COLOURS.get(v, '#000')}'>"
             f"{html.escape(v)}</span> {html.escape(e['scene'])}"]  # fmt: skip
    if e.get("max_abs") is not None:
        parts.append(
            f"<div class=m>max {e['max_abs'] * 255:.0f}/255 · RMSE {e['rmse']:.4f} · "
            f"&gt;4/255 {e['share_over_4'] * 100:.2f}% · FLIP {e['flip_mean']:.4f}</div>"
        )
    imgs = e.get("images") or {}
    if imgs:
        parts.append("<div>" + "".join(
            f"<a href='{html.escape(imgs[k])}'><img src='{html.escape(imgs[k])}' alt='{k}' "
            f"title='{k}'></a>" for k in ("reference", "submission", "difference") if k in imgs
        ) + "</div>")  # fmt: skip
    if e.get("error"):
        parts.append(f"<pre>{html.escape(e['error'])}</pre>")
    return "".join(parts) + "</div>"
