"""Shading-function probes: each WGSL lighting term on the GPU vs float64.

Each term's relative error stays under its stated, conditioning-aware bound (see
``a4wgpu.diagnostics.probes.TERMS``) over its well-conditioned region, i.e. away from the
documented guard regions; no term outputs NaN or ±Inf anywhere in the sweeps, guard regions
included.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

from a4wgpu.backends.numpy import shading
from a4wgpu.diagnostics.probes import TERMS, ProbeRunner, format_table, kernel_source, run_probes
from a4wgpu.shaders.sources import source_dir


@pytest.fixture(scope="module")
def results(gpu):
    return run_probes(30_000, runner=ProbeRunner(gpu.device))


def test_every_term_is_within_its_bound(results):
    table = format_table(results)
    assert len(results) == len(TERMS)
    for r in results:
        assert r.nonfinite == 0, table
        assert r.valid_count > 0.3 * r.count, table
        assert r.within_bound, f"{r.term.name} over its bound\n{table}"


def test_the_table_names_the_worst_case(results):
    table = format_table(results)
    for term in TERMS:
        assert term.name in table
    spec = next(r for r in results if r.term.entry == "specular")
    assert set(spec.worst) == {"cos", "s"}
    assert spec.max_ulp > 0  # pow is not exact in float32: the probe does see rounding


def test_probe_uses_the_product_chunks():
    src = kernel_source()
    lighting = (source_dir("wgsl") / "chunks" / "lighting.wgsl").read_text()
    for fn in ("fn specular_power", "fn fresnel_schlick", "fn beckmann_d", "fn cook_torrance"):
        assert fn in lighting and fn in src
    assert "fn reflection_dir" in src
    assert "reflection_dir(N, V)" in (source_dir("wgsl") / "ReflectionMap.wgsl").read_text()


def test_guard_constants_equal_the_wgsl_ones():
    chunks = source_dir("wgsl") / "chunks"
    text = (chunks / "lighting.wgsl").read_text() + (chunks / "math.wgsl").read_text()
    found = dict(re.findall(r"const\s+(\w+)\s*:\s*f32\s*=\s*([0-9.eE+-]+)\s*;", text))
    for name, value in shading.WGSL_CONSTANTS.items():
        assert name in found, name
        assert np.float32(found[name]) == np.float32(value), name


def test_terminal_table_is_readable_and_markdown_on_request(results, capsys):
    from a4wgpu.diagnostics.probes import format_text

    text = format_text(results)
    assert max(len(line) for line in text.splitlines()) <= 100
    for r in results:
        assert f"{r.term.name}: ok" in text.splitlines()
    assert text.endswith("non-finite GPU outputs: 0")
    markdown = format_table(results)
    assert max(len(line) for line in markdown.splitlines()) > 100  # why the text form exists
    from a4wgpu.cli import main

    assert main(["probe", "--count", "500", "--markdown"]) == 0
    assert capsys.readouterr().out.startswith("| term | probes in region |")
    assert main(["probe", "--count", "500"]) == 0
    assert capsys.readouterr().out.startswith(f"{results[0].term.name}: ")
