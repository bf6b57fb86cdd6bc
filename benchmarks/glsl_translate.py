"""GLSL 1.20 → 450 translation + naga compile time per shader pair, and glslangValidator's share;
the corpus size and the agreement of the translator alone with glslang, in one run.

    .venv/bin/python benchmarks/glsl_translate.py [--repeats 5]

For every pair — the corpus programs (tests/glsl_corpus/) glslang accepts and the package's own
glsl_ref/ pairs — one measurement is: the glslang check of both stages (one glslangValidator
run, as a user's shader gets it), the translation of the pair and naga's
``create_shader_module`` of both stages.  glslang's result cache is emptied before each
measurement, so every one runs the subprocess.  The baseline, measured in the same run and
interleaved pair by pair, is the same without glslang (the translator and naga alone).
Reported: the median over pairs of each pair's median over ``--repeats``, and glslang's share
of the full time.  Agreement: the translator alone (no glslang) + naga on every corpus program
against glslang's verdict.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from a4wgpu.backends.device import get_device  # noqa: E402
from a4wgpu.errors import ShaderError  # noqa: E402
from a4wgpu.shaders.glsl import Source, preprocess, scan_markers, translate_program  # noqa: E402
from a4wgpu.shaders.glsl import glslang as gl  # noqa: E402
from a4wgpu.shaders.providers import called_providers  # noqa: E402
from a4wgpu.shaders.variants import Variant  # noqa: E402

CORPUS = ROOT / "tests" / "glsl_corpus"
TEXTURES = ("diffuse", "normal")
LABELS = {"vertex": "glsl vert", "fragment": "glsl frag"}


def pair_sources(vert: Path, frag: Path) -> tuple[Source, Source]:
    return Source(str(vert), vert.read_text(), vert), Source(str(frag), frag.read_text(), frag)


def corpus_pairs() -> dict[str, tuple[Path, Path]]:
    names = sorted({p.stem for p in (*CORPUS.glob("*.vert"), *CORPUS.glob("*.frag"))})
    out = {}
    for name in names:
        vert = CORPUS / f"{name}.vert"
        frag = CORPUS / f"{name}.frag"
        out[name] = (vert if vert.is_file() else CORPUS / "base.vert",
                     frag if frag.is_file() else CORPUS / "base.frag")  # fmt: skip
    return out


def options(vs: Source, fs: Source) -> dict:
    """The variant the corpus material gives this pair (as derive_variant would)."""
    flags: frozenset[str] = frozenset()
    text = preprocess(vs, flags).text() + "\n" + preprocess(fs, flags).text()
    text += "\n" + " ".join(scan_markers(text))
    providers = tuple(
        (s, "cube" if s == "environment" else "texture" if s in TEXTURES else "constant")
        for s in called_providers(text)
    )
    if "vTangent" in text:
        flags = frozenset({"TANGENTS"})
    attributes = Variant("bench", "glsl", providers, flags).attributes
    return {"attributes": attributes, "providers": providers, "flags": flags}


def build(device, vs: Source, fs: Source, reference: bool) -> tuple[float, float]:
    """(total seconds, of which glslang) for one check + translate + compile of the pair."""
    gl._run.cache_clear()
    opts = options(vs, fs)
    t0 = time.perf_counter()
    g = 0.0
    if reference:
        textures = [s for s, k in opts["providers"] if k == "texture"]
        g0 = time.perf_counter()  # one glslangValidator run for the pair, as the package does
        gl.check_stages_with_glslang([(vs, "vertex"), (fs, "fragment")], textures, opts["flags"])
        g += time.perf_counter() - g0
    stages = translate_program(vs, fs, reference=False, **opts)
    for tr in stages:
        device.create_shader_module(label=LABELS[tr.stage], code=tr.text)
    return time.perf_counter() - t0, g


def alone_accepts(device, vs: Source, fs: Source) -> bool:
    try:
        for tr in translate_program(vs, fs, reference=False, **options(vs, fs)):
            device.create_shader_module(label=LABELS[tr.stage], code=tr.text)
    except (ShaderError, Exception):
        return False
    return True


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    if gl.glslang_executable() is None:
        print("glslangValidator is not installed (apt-get install glslang-tools)")
        return 1
    device = get_device()
    corpus = corpus_pairs()
    agree = 0
    valid: dict[str, tuple[Source, Source]] = {}
    for name, (vert, frag) in corpus.items():
        vs, fs = pair_sources(vert, frag)
        textures = TEXTURES
        try:
            gl.check_stages_with_glslang([(vs, "vertex"), (fs, "fragment")], textures)
            reference_ok = True
        except ShaderError:
            reference_ok = False
        ok = alone_accepts(device, vs, fs)
        agree += ok == reference_ok
        if ok != reference_ok:
            print(f"  disagreement: {name} (glslang {reference_ok}, translator {ok})")
        if reference_ok:
            valid[name] = (vs, fs)
    for vert in sorted((ROOT / "glsl_ref").glob("*.vert")):
        valid["glsl_ref/" + vert.stem] = pair_sources(vert, vert.with_suffix(".frag"))
    print(f"corpus: {len(corpus)} programs, {sum(1 for n in corpus if n in valid)} valid; "
          f"translator alone agrees with glslang on {agree}/{len(corpus)} "
          f"({100 * agree / len(corpus):.0f} %)")  # fmt: skip
    for vs, fs in valid.values():  # warm-up: naga, imports, the first subprocess
        build(device, vs, fs, True)
    full, alone, share = [], [], []
    for vs, fs in valid.values():
        f_runs, a_runs, g_runs = [], [], []
        for _ in range(args.repeats):  # interleaved: drift hits both alike
            total, g = build(device, vs, fs, True)
            f_runs.append(total)
            g_runs.append(g)
            a_runs.append(build(device, vs, fs, False)[0])
        full.append(statistics.median(f_runs))
        alone.append(statistics.median(a_runs))
        share.append(statistics.median(g_runs) / statistics.median(f_runs))
    print(f"pairs timed: {len(valid)} ({args.repeats} repeats each)")
    f, a = statistics.median(full), statistics.median(alone)
    print(f"translate + compile per pair, glslang included: median {1e3 * f:.1f} ms")
    print(f"translate + compile per pair, translator alone: median {1e3 * a:.1f} ms "
          f"(with glslang / alone: {f / a:.2f})")  # fmt: skip
    print(f"glslang's share of the full time: median {100 * statistics.median(share):.0f} %")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
