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
from .tasks import DIFFERS, HEAT_STOPS, LIT_SHADERS, METRICS, OK, TERMS, VERDICTS

JOURNAL = "results.jsonl"
#: results.csv: one row per submission × shader (a spreadsheet sorts it by student)
FIELDS = ("submission", "shader", "verdict", "summary", "scenes", "max_abs", "rmse",
          "share_over_4", "flip_mean", "error")  # fmt: skip
#: scenes.csv: one row per render
SCENE_FIELDS = ("submission", "shader", "scene", "verdict", *METRICS, "mistakes", "terms",
                "detail", "objects", "warnings", "error")  # fmt: skip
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
        try:
            if resume and journal.exists():
                self._read_journal(journal)
            folder.mkdir(parents=True, exist_ok=True)
            tail = journal.read_bytes()[-1:] if journal.exists() else b""
            torn = tail not in (b"", b"\n")
            self._journal = open(journal, "a", encoding="utf-8")  # noqa: SIM115 (for the run)
            if torn:  # end the half-written line, or the next result would be glued to it
                self._journal.write("\n")
        except OSError as exc:
            raise _write_error(folder, exc) from None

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
        try:
            self._add(result)
        except OSError as exc:
            raise _write_error(self.folder, exc) from None

    def _add(self, result: dict[str, Any]) -> None:
        entry = {k: v for k, v in result.items() if k != "images"}
        entry["images"] = {}
        for kind, data in sorted(result.get("images", {}).items()):
            if kind == "reference":
                w, h = self.meta["size"]
                space = "" if result.get("space", "object") == "object" else "-tangent"
                rel = f"img/reference/{result['scene']}{space}-{w}x{h}.png"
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
        """Rewrite results.json, results.csv, scenes.csv and index.html from what has arrived."""
        self._last_refresh = time.monotonic()
        entries = self.sorted_results()
        verdicts = shader_verdicts(entries)
        try:
            write_text(self.folder / "results.json", json.dumps(
                {"meta": self.meta, "verdicts": verdicts, "results": entries}, indent=1,
                sort_keys=True) + "\n")  # fmt: skip
            write_text(self.folder / "results.csv", _csv(FIELDS, verdicts))
            write_text(self.folder / "scenes.csv", _csv(SCENE_FIELDS, entries))
            write_text(self.folder / "index.html", render_html(self.meta, self.rows, entries))
        except OSError as exc:
            raise _write_error(self.folder, exc) from None

    def sorted_results(self) -> list[dict[str, Any]]:
        order = {s: i for i, s in enumerate(COURSE_SHADERS)}
        return sorted(
            self.results.values(),
            key=lambda e: (e["submission"], order.get(e["shader"], 99), e["scene"]),
        )

    def close(self) -> None:
        try:
            self.refresh()
        finally:
            self._journal.close()


def _write_error(folder: Path, exc: OSError) -> A4Error:
    return A4Error(f"cannot write the report ({exc.strerror or exc}); give -o a folder you may "
                   "write to, on a disk with room", file=folder)  # fmt: skip


def _csv(fields: tuple[str, ...], rows: list[dict[str, Any]]) -> str:
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(fields)
    for row in rows:
        cells = []
        for f in fields:
            v = row.get(f)
            cells.append("" if v is None else "; ".join(v) if isinstance(v, list) else v)
        writer.writerow(cells)
    return buf.getvalue()


def shader_verdicts(entries: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """One verdict per submission × shader, from its scenes' results (in ``entries`` order):
    the worst scene verdict; a "differs" whose every differing scene matches one catalogued
    mistake names it.  Metrics are the worst over the scenes, in 1/255 (RMSE too)."""
    rank = {v: i for i, v in enumerate(VERDICTS)}
    cells: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for e in entries:
        cells.setdefault((e["submission"], e["shader"]), []).append(e)
    out = []
    for (sub, shader), scenes in cells.items():
        verdict = max((e["verdict"] for e in scenes), key=lambda v: rank.get(v, len(rank)))
        summary = verdict
        differing = [e for e in scenes if e["verdict"] == DIFFERS]
        mistake = ""
        if verdict == DIFFERS:
            common = [set(e.get("mistakes") or []) for e in differing]
            named = [m for m in differing[0].get("mistakes") or [] if all(m in c for c in common)]
            if named:
                mistake = named[0]
                summary = f"differs: {mistake} — matches exactly"
            else:
                summary = f"differs on {len(differing)} of {len(scenes)} scenes"
                summary += terms_text(differing)
        elif verdict != OK:
            details = [
                e.get("detail") for e in scenes if e["verdict"] == verdict and e.get("detail")
            ]
            summary = f"{verdict}: {details[0]}" if details else verdict

        errors = list(dict.fromkeys(e["error"] for e in scenes if e.get("error")))
        out.append({
            "submission": sub, "shader": shader, "verdict": verdict, "summary": summary,
            "mistake": mistake, "scenes": [e["scene"] for e in scenes if e["scene"]],
            **{k: _worst(scenes, k) for k in METRICS}, "error": "\n".join(errors),
        })  # fmt: skip
    return out


_COLOURS = {"ok": "#2e7d32", "object-space normals": "#558b2f", "tangent-space normals": "#558b2f",
            "differs": "#ef6c00", "loop did not end": "#ad1457", "does not compile": "#c62828",
            "timed out": "#6a1b9a", "crashed": "#4e342e", "missing": "#9e9e9e"}  # fmt: skip

_STYLE = """body{font:14px system-ui,sans-serif;margin:1em}table{border-collapse:collapse}
td,th{border:1px solid #ccc;padding:4px;vertical-align:top}th{cursor:pointer;background:#eee}
.v{color:#fff;padding:1px 5px;border-radius:3px;font-weight:600}.m{font:12px monospace}
pre{max-width:28em;white-space:pre-wrap;font-size:11px;margin:2px 0}img{image-rendering:pixelated;
width:72px;border:1px solid #999}
.t{white-space:nowrap}.s{margin:6px 0 0 8px;border-left:2px solid #ddd;padding-left:6px}
.n{color:#777;font-size:12px}.w{color:#8d6e00;font-size:12px}.bar{display:inline-block;width:320px;
height:14px;border:1px solid #999;vertical-align:middle}.ticks{display:inline-block;width:320px;
position:relative;height:14px;font-size:11px}
.ticks span{position:absolute;transform:translateX(-50%)}"""

_SCRIPT = """function sortBy(c){const t=document.getElementById('g'),b=t.tBodies[0],
r=[...b.rows],k=x=>x.cells[c].dataset.k,n=r.every(x=>!isNaN(parseFloat(k(x))));
const d=t.dataset.c==c&&t.dataset.d!='1';t.dataset.c=c;t.dataset.d=d?'1':'0';
r.sort((p,q)=>{const a=k(p),e=k(q),v=n?parseFloat(a)-parseFloat(e):a.localeCompare(e);
return d?-v:v});r.forEach(x=>b.appendChild(x))}"""


def _scale_bar() -> str:
    """The heat map's colour scale (tasks.HEAT_STOPS) with its levels, 0 to 255 /255."""
    import math

    top = math.log2(256)
    stops = ",".join(f"rgb{c} {math.log2(1 + v) / top * 100:.1f}%" for v, c in HEAT_STOPS)
    ticks = "".join(f"<span style='left:{math.log2(1 + v) / top * 100:.1f}%'>{v}</span>"
                    for v, _ in HEAT_STOPS)  # fmt: skip
    return (f"<p>Difference (largest of R, G, B, in /255): <span class=bar style='background:"
            f"linear-gradient(to right,{stops})'></span><br><span style='display:inline-block;"
            f"width:15.5em'></span><span class=ticks>{ticks}</span></p>")  # fmt: skip


def _worst(scenes: list[dict[str, Any]], key: str) -> Any:
    values = [e[key] for e in scenes if e.get(key) is not None]
    return max(values) if values else None


def render_html(meta: dict[str, Any], rows: list[str], entries: list[dict[str, Any]]) -> str:
    """One row per submission, one column per shader: the verdict of each submission × shader
    with its scenes beneath; click a header to sort."""
    verdicts = {(v["submission"], v["shader"]): v for v in shader_verdicts(entries)}
    by_cell: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for e in entries:
        by_cell.setdefault((e["submission"], e["shader"]), []).append(e)
    names = list(dict.fromkeys([*rows, *(e["submission"] for e in entries)]))
    rank = {v: i for i, v in enumerate(VERDICTS)}
    space = meta.get("normal_space", "object")
    note = f"<p class=w>{html.escape(meta['note'])}</p>" if meta.get("note") else ""
    out = [
        "<!doctype html><meta charset=utf-8><title>a4wgpu grade</title>",
        f"<style>{_STYLE}</style><script>{_SCRIPT}</script>",
        f"<h1>Grading report</h1>{note}<p>{len(names)} submissions; {len(verdicts)} verdicts "
        f"(one per submission × shader) from {sum(1 for e in entries if e['scene'])} renders at "
        f"{meta['size'][0]}x{meta['size'][1]}; ok = every scene within "
        f"{meta['tolerance']:g}/255 (max abs difference of R, G, B) of the package's own shader; "
        f"NormalMapped held to {html.escape(space)}-space normal maps. All differences are in "
        "/255 (max, RMSE); &gt;4 = share of pixels off by more than 4/255; FLIP: mean error, 0–1."
        " Images: reference | submission (opaque, as graded) | difference. Click a header to "
        "sort.</p>",
        _scale_bar(),
        "<table id=g><thead><tr><th onclick=sortBy(0)>submission</th><th onclick=sortBy(1)>ok</th>",
    ]
    out += [f"<th onclick=sortBy({i + 2})>{s}</th>" for i, s in enumerate(COURSE_SHADERS)]
    out.append("</tr></thead><tbody>")
    scene_objects = meta.get("scene_objects", {})
    for name in names:
        cells = [verdicts.get((name, s)) for s in COURSE_SHADERS]
        graded = [c for c in cells if c is not None and c["verdict"] != "missing"]
        ok = sum(c["verdict"] == OK for c in graded)
        out.append(f"<tr><td data-k='{html.escape(name, quote=True)}'>{html.escape(name)}</td>"
                   f"<td data-k={ok}>{ok}/{len(graded)} shaders</td>")  # fmt: skip
        for shader, cell in zip(COURSE_SHADERS, cells):
            if cell is None:
                users = [n for n, t in scene_objects.items() if shader in t]
                why = "no scene of this run uses it" if not users else "not graded"
                out.append(f"<td data-k={len(VERDICTS) + 1}><span class=n>{why}</span></td>")
                continue
            key = rank.get(cell["verdict"], len(VERDICTS)) + min((cell["max_abs"] or 0) / 256, 0.99)
            out.append(f"<td data-k={key:.6f}>{_verdict_html(cell)}")
            out += [_scene_html(e) for e in by_cell[(name, shader)] if e["scene"]]
            out.append("</td>")
        out.append("</tr>")
    out.append("</tbody></table>")
    return "\n".join(out) + "\n"


def _badge(verdict: str) -> str:
    return (f"<span class=v style='background:{_COLOURS.get(verdict, '#000')}'>"
            f"{html.escape(verdict)}</span>")  # fmt: skip


def _verdict_html(v: dict[str, Any]) -> str:
    parts = [f"<div>{_badge(v['verdict'])}"]
    if v["summary"] != v["verdict"]:
        parts.append(f" {html.escape(v['summary'].removeprefix(v['verdict'] + ': '))}")
    parts.append("</div>")
    if v.get("error"):  # shown once for the shader, not once per scene
        parts.append(f"<pre>{html.escape(v['error'])}</pre>")
    return "".join(parts)


def terms_text(differing: list[dict[str, Any]]) -> str:
    """What the report says about which lighting terms differ, from the differing scenes'
    ``terms`` (``tasks.differing_terms``: absent where not tried, [] where no isolated term
    differs); it names a term only where a scene showed it alone."""
    tried = [e for e in differing if "terms" in e]
    if not tried:
        # a mirror or a sky has no terms to isolate; a lit shader was not tried (name_mistakes off)
        unlit = bool(differing) and differing[0]["shader"] not in LIT_SHADERS
        return "; could not attribute it to a term" if unlit else ""
    found = [t for t in TERMS if any(t in e["terms"] for e in tried)]
    unknown = sum(1 for e in tried if not e["terms"]) + len(differing) - len(tried)
    parts = []
    if found:
        names = found[0] if len(found) == 1 else ", ".join(found[:-1]) + " and " + found[-1]
        parts.append(f"the {names} term{'s' if len(found) > 1 else ''} "
                     f"differ{'' if len(found) > 1 else 's'}")  # fmt: skip
    if unknown:
        parts.append("could not attribute it to a term"
                     + (f" on {unknown} of {len(differing)} scenes" if found else ""))  # fmt: skip
    return "; " + "; ".join(parts)


def _scene_html(e: dict[str, Any]) -> str:
    parts = [f"<div class=s>{_badge(e['verdict'])} {html.escape(e['scene'])}"]
    if e.get("objects"):
        parts.append(f" <span class=n>({html.escape(', '.join(e['objects']))})</span>")
    if e.get("max_abs") is not None:
        parts.append(
            f"<div class=m>max {e['max_abs']:.0f}/255 · RMSE {e['rmse']:.2f}/255 · "
            f"&gt;4 {e['share_over_4'] * 100:.2f}% · FLIP {e['flip_mean']:.4f}</div>"
        )
    if e.get("mistakes"):
        parts.append(f"<div class=n>matches: {html.escape('; '.join(e['mistakes']))}</div>")
    elif "terms" in e and e["verdict"] == DIFFERS:
        shown = ", ".join(e["terms"]) or "none alone (could not attribute)"
        parts.append(f"<div class=n>terms that differ on their own: {html.escape(shown)}</div>")
    if e.get("detail"):
        parts.append(f"<div class=n>{html.escape(e['detail'])}</div>")
    imgs = e.get("images") or {}
    if imgs:
        parts.append("<div class=t>" + "".join(
            f"<a href='{html.escape(imgs[k])}'><img src='{html.escape(imgs[k])}' alt='{k}' "
            f"title='{k}'></a>" for k in ("reference", "submission", "difference") if k in imgs
        ) + "</div>")  # fmt: skip
    parts += [f"<div class=w>warning: {html.escape(w)}</div>" for w in e.get("warnings") or []]
    return "".join(parts) + "</div>"
