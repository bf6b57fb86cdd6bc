"""``a4wgpu report``: the sweep's shape, copies not mutation, Pareto front, and one --quick run
end to end with the stated CSV columns."""

from __future__ import annotations

import csv
import re

import numpy as np
import pytest
from PIL import Image

from a4wgpu.cli import main
from a4wgpu.diagnostics.front import mark_pareto
from a4wgpu.diagnostics.report_files import TABLE_COLUMNS
from a4wgpu.diagnostics.sweep import (
    CSV_COLUMNS,
    PointResult,
    Settings,
    SweepConfig,
    resample,
    sweep_points,
    with_knobs,
)
from a4wgpu.scene.parser import load_scene


def test_knobs_change_copies_never_the_parsed_scene(scenes_dir):
    scene = load_scene(scenes_dir / "TestScenePhong.xml")
    sphere = scene.meshes["Sphere"]
    earth = scene.textures["EarthTexture"]
    copy = with_knobs(scene, 16, 0.5)
    assert scene.meshes["Sphere"] is sphere and sphere.generator.params == ()
    assert scene.textures["EarthTexture"] is earth and earth.generator.params == ()
    params = dict(copy.meshes["Sphere"].generator.params)
    assert params["divLatitude"] == 16 and params["divLongitude"] == 24  # the 80:120 ratio
    assert dict(copy.textures["EarthTexture"].generator.params)["size"] == 256  # 512 × 0.5
    assert copy.objects is scene.objects


def test_sweep_has_every_knob_once(scenes_dir):
    scene = load_scene(scenes_dir / "TestScenePhong.xml")
    points = sweep_points(scene, SweepConfig.full())
    knobs = {k for k, _, _ in points}
    assert knobs == {
        "baseline", "divisions", "size", "texture", "format", "msaa", "backend", "lod",
        "filtering", "msaa×lod",
    }  # fmt: skip
    grid = {(s.samples, s.lod) for k, _, s in points if k in ("msaa×lod", "msaa", "lod")}
    assert grid | {(1, "declared")} == {(1, "declared"), (1, "auto"), (4, "declared"), (4, "auto")}
    filters = {s.filtering for k, _, s in points if k == "filtering"}
    assert filters == {"exact", "unorm8"}
    settings = [s for _, _, s in points]
    assert len(settings) == len(set(settings))  # the baseline is measured once
    assert {s.backend for s in settings} == {"wgsl", "glsl", "numpy"}
    assert {s.target_format for s in settings} == {"rgba8unorm", "rgba16float", "rgba32float"}
    divisions = sorted(s.divisions for s in settings if s.divisions is not None)
    assert divisions[0] == 8 and divisions[-1] == 4 * 80


def test_pareto_front_and_resampling():
    def point(t, e):
        return PointResult("s", "k", "v", Settings(), rmse=e, steady_s=t)

    pts = [point(1, 5), point(2, 3), point(3, 4), point(4, 1), point(2, 3)]
    mark_pareto(pts)
    assert [p.pareto for p in pts] == [True, True, False, True, True]

    # With spreads: a point is beaten only by one better beyond the tolerance AND faster
    # beyond both interquartile ranges.
    def spread(knob, times, e):
        p = PointResult("s", knob, "v", Settings(), rmse=e)
        p.set_times(times)
        return p

    base = spread("baseline", [5.0, 5.2, 5.4, 13.0], 3.841)  # a noisy baseline
    f32 = spread("format", [5.9, 6.1, 6.3, 6.4], 3.840)  # 0.001 better, overlapping in time
    fast = spread("divisions", [1.0, 1.1, 1.2, 1.3], 3.9)  # faster beyond both spreads
    assert (base.steady_q1_s, base.steady_q3_s) == pytest.approx((5.15, 7.3))
    mark_pareto([base, f32, fast], tolerance=0.285)
    # The reference cannot rank them (0.06 apart, uncertainty 0.285): all three tie.
    assert base.pareto and f32.pareto and fast.pareto
    assert base.tie == f32.tie == fast.tie == "A"
    assert f32.indistinguishable and fast.indistinguishable and not base.indistinguishable
    mark_pareto([base, f32])  # no tolerance: 0.001 better, but not faster beyond the spreads
    assert f32.pareto and base.pareto and base.tie == f32.tie == ""  # and ranked: no tie
    good = spread("msaa", [1.4, 1.5, 1.6, 1.7], 1.0)  # better beyond 0.285 and faster: beats
    mark_pareto([base, f32, fast, good], tolerance=0.285)
    assert [p.pareto for p in (base, f32, fast, good)] == [False, False, True, True]
    assert fast.tie == good.tie == ""  # alone in their groups
    image = np.arange(16, dtype=float).reshape(4, 4, 1)
    assert resample(image, (2, 2))[..., 0].tolist() == [[2.5, 4.5], [10.5, 12.5]]
    assert resample(image, (4, 4)) is image
    up = resample(np.ones((2, 2, 3)), (5, 3))
    assert up.shape == (3, 5, 3) and np.allclose(up, 1.0)


#: TestScenePhong's --quick points as measured on a loaded machine: (knob, value, median ms,
#: RMSE in levels); the reference's uncertainty there was 1.464 levels.
PHONG_QUICK = (
    ("baseline", "as declared", 6.0, 3.901), ("divisions", "8", 1.8, 4.216),
    ("size", "80x60", 5.0, 4.479), ("texture", "×0.5", 6.0, 3.884),
    ("filtering", "numpy exact", 33.0, 3.900), ("filtering", "numpy unorm8", 35.0, 3.901),
    ("format", "rgba16float", 6.0, 3.901), ("format", "rgba32float", 6.3, 3.901),
    ("msaa", "4x", 14.0, 2.244), ("backend", "glsl", 6.6, 3.901), ("lod", "auto", 3.4, 3.901),
    ("msaa×lod", "4x auto", 6.4, 2.379),
)  # fmt: skip


def _noisy_draw(seed):
    """One report's steady frames of PHONG_QUICK under load, as time_interleaved takes them:
    15 rounds (numpy 3), each round slowed by a load shared by its frames (1 + an exponential
    of mean 0.5), each frame by its own noise (up to ~2×) and one frame in six by a slow spell
    of 1.5–4× more.  Load only slows a frame down: none is faster than its median here."""
    rng = np.random.default_rng(seed)
    load = 1.0 + rng.exponential(0.5, 15)
    points = []
    for knob, value, ms, levels in PHONG_QUICK:
        n = 3 if "numpy" in value else 15
        frame = np.exp(np.abs(rng.normal(0.0, 0.3, n))) * np.where(
            rng.random(n) < 1 / 6, rng.uniform(1.5, 4.0, n), 1.0
        )
        p = PointResult("s", knob, value, Settings(), rmse=levels / 255)
        p.set_times(list(ms / 1e3 * load[:n] * frame))
        points.append(p)
    mark_pareto(points, tolerance=1.464 / 255)
    return {(p.knob, p.value): (p.pareto, p.tie) for p in points}


def test_the_front_is_the_same_for_every_draw_of_the_noise():
    """The same measurements with the noise drawn again give the same front and ties.  (The
    rule before, beaten when faster beyond the min–max spreads or better without being
    slower beyond them, put msaa 4x and divisions 8 on or off the front from draw to draw:
    whether two min–max ranges overlap depends on a few slow frames.)"""
    draws = [_noisy_draw(seed) for seed in range(20)]
    expected = {(k, v): (True, "A" if "4x" in v else "B") for k, v, _, _ in PHONG_QUICK}
    # numpy is beaten: MSAA is better beyond the uncertainty and faster beyond the spreads.
    expected["filtering", "numpy exact"] = expected["filtering", "numpy unorm8"] = (False, "")
    assert all(draw == draws[0] for draw in draws)
    assert draws[0] == expected


def test_per_object_fronts_say_which_settings_are_best_for_each_object():
    from a4wgpu.diagnostics.front import mark_object_fronts
    from a4wgpu.diagnostics.sweep import Reference

    def point(knob, times, earth, box):
        p = PointResult("s", knob, "v", Settings(), objects={"Earth": earth, "Box": box})
        p.set_times(times)
        return p

    fast = point("divisions", [1.0, 1.1, 1.2], 5.0 / 255, 0.30 / 255)
    good = point("msaa", [2.0, 2.1, 2.2], 2.0 / 255, 0.31 / 255)
    slow = point("size", [4.0, 4.1, 4.2], 5.1 / 255, 0.30 / 255)  # beaten by msaa on Earth
    near = point("texture", [4.0, 4.1, 4.2], 2.2 / 255, 0.30 / 255)  # within 0.5 of the best
    ids = np.zeros((2, 2), int)
    ref = Reference(np.zeros((2, 2, 3)), ids, ["Earth", "Box"], np.ones((2, 2), bool),
                    object_uncertainty={"Earth": 0.5 / 255, "Box": 0.05 / 255})  # fmt: skip
    lines = mark_object_fronts([fast, good, slow, near], ref)
    assert [p.object_fronts for p in (fast, good, slow, near)] == [["Earth"], ["Earth"], [],
                                                                   ["Earth"]]  # fmt: skip
    assert lines["Earth"] == (
        "best 2.000/255: msaa v (and 1 more within the uncertainty 0.500/255 of it)"
    )
    # The box's errors lie within its uncertainty: no front, no P marks.
    assert lines["Box"] == "no point moves it beyond the reference's uncertainty (0.050/255)"
    assert good.row()["objects_pareto"] == "Earth" and slow.row()["objects_pareto"] == ""


def test_quick_report_end_to_end(gpu, scenes_dir, tmp_path, capsys):
    out = tmp_path / "rep"
    # The adapter knob on a second device of lavapipe's adapter (here its only one), by name.
    code = main(["report", str(scenes_dir / "TestSceneCookTorrance.xml"), "-o", str(out),
                 "--quick", "--adapters", "lavapipe,llvmpipe"])  # fmt: skip
    assert code == 0
    printed = capsys.readouterr()
    assert str(out / "report.csv") in printed.out and str(out / "report.md") in printed.out
    assert printed.err == ""  # no progress bar when stderr is not a terminal
    with open(out / "report.csv", newline="") as f:
        reader = csv.DictReader(f)
        rows = list(reader)
        assert tuple(reader.fieldnames) == CSV_COLUMNS
    assert {r["knob"] for r in rows} >= {"baseline", "divisions", "size", "format", "msaa",
                                         "backend"}  # fmt: skip
    assert {r["backend"] for r in rows} == {"wgsl", "glsl", "numpy"}
    measured = rows
    assert [r["note"] for r in rows] == [""] * len(rows)  # every point rendered, none skipped
    assert all(float(r["steady_median_s"]) > 0 for r in rows)
    # The errors, by what each knob does: GLSL renders bit for bit as WGSL; 4× MSAA comes
    # closer to the supersampled reference and an 8-division sphere farther; the float
    # targets differ from rgba8 by its rounding only.
    by = {(r["knob"], r["value"]): r for r in rows}
    base = by["baseline", "as declared"]
    assert 0 < float(base["rmse"]) < 0.05
    assert (by["backend", "glsl"]["rmse"], by["backend", "glsl"]["max_abs"]) == (
        base["rmse"], base["max_abs"])  # fmt: skip
    assert (
        float(by["msaa", "4x"]["rmse"]) < float(base["rmse"]) < float(by["divisions", "8"]["rmse"])
    )
    for fmt in ("rgba16float", "rgba32float"):
        assert abs(float(by["format", fmt]["rmse"]) - float(base["rmse"])) < 0.5 / 255
    # Every point's spread; the edges carry most of the error, the interior little.
    for r in rows:
        q1, med, q3 = (float(r[k]) for k in ("steady_q1_s", "steady_median_s", "steady_q3_s"))
        assert q1 <= med <= q3
        assert float(r["interior_rmse"]) < float(r["rmse"]) < float(r["edge_rmse"])
        assert "Earth=" in r["objects_interior_rmse"]
    base_row = next(r for r in rows if r["knob"] == "baseline")
    assert float(base_row["cold_first_frame_s"]) > float(base_row["first_frame_s"])
    assert float(base_row["reference_uncertainty"]) > 0
    assert {r["knob"] for r in rows} >= {"msaa×lod"}
    assert any(r["pareto"] == "1" for r in rows)
    # Enough steady frames on the GPU points to rank them (2 were noise); FLIP beside RMSE.
    gpu_rows = [r for r in measured if r["backend"] != "numpy"]
    assert gpu_rows and all(int(r["steady_frames"]) >= 15 for r in gpu_rows)
    assert all(0 <= float(r["flip"]) < 1 for r in measured)
    # The adapter knob: the baseline again, on the other device; the same adapter renders
    # the same pixels, timed like every point.
    on = by["adapter", "llvmpipe"]
    assert (on["adapter"], on["backend"], base["adapter"]) == ("llvmpipe", "wgsl", "lavapipe")
    assert (on["rmse"], on["max_abs"], on["interior_rmse"]) == (
        base["rmse"], base["max_abs"], base["interior_rmse"])  # fmt: skip
    assert int(on["steady_frames"]) >= 15 and float(on["steady_median_s"]) > 0
    assert {r["adapter"] for r in rows if r["backend"] == "numpy"} == {""}
    # lod=auto: within a level of the declared tessellation's error against the reference
    lod_row = next(r for r in rows if r["knob"] == "lod")
    base_row = next(r for r in rows if r["knob"] == "baseline")
    assert lod_row["lod"] == "auto" and base_row["lod"] == "declared"
    assert abs(float(lod_row["rmse"]) - float(base_row["rmse"])) < 1 / 255
    # The numpy point is measured against its own supersampled, finer twin: close, not equal.
    numpy_row = next(r for r in rows if r["backend"] == "numpy")
    assert 0 < float(numpy_row["rmse"]) < 0.05
    md = (out / "report.md").read_text()
    assert "Reference: numpy float64" in md and "TestSceneCookTorrance" in md
    assert "| " + " | ".join(TABLE_COLUMNS) + " |" in md
    assert "Reference uncertainty: RMSE " in md and "Interior RMSE per object" in md
    assert "GPU points on the adapter lavapipe = llvmpipe (LLVM" in md
    assert "the adapter knob: llvmpipe = llvmpipe (LLVM" in md
    with Image.open(out / "plots" / "TestSceneCookTorrance.png") as plot:  # matplotlib: test extra
        assert plot.format == "PNG" and min(plot.size) >= 300


def test_each_adapter_point_renders_on_its_own_device(gpu, scenes_dir):
    """The adapter knob's point runs on a device of its adapter (here a second one of
    lavapipe's, chosen by name); the other points on the process's device."""
    from a4wgpu.backends.device import device_for
    from a4wgpu.diagnostics.sweep import _prepare_gpu

    scene = load_scene(scenes_dir / "TwoSpheresPhong.xml")
    render, image, _ = _prepare_gpu(scene, Settings(size=(16, 12), adapter="llvmpipe"))
    assert render.__self__.device is device_for("llvmpipe")
    assert device_for("llvmpipe") is not gpu.device
    base_render, base_image, _ = _prepare_gpu(scene, Settings(size=(16, 12)))
    assert base_render.__self__.device is gpu.device
    assert np.array_equal(image, base_image)  # one adapter: the same pixels


def test_a_missing_adapter_is_named_before_anything_is_measured(gpu, scenes_dir, tmp_path,
                                                                capsys):  # fmt: skip
    out = tmp_path / "rep"
    scene = str(scenes_dir / "TwoSpheresPhong.xml")
    assert main(["report", scene, "-o", str(out), "--adapters", "lavapipe,NoSuchCard"]) == 2
    err = capsys.readouterr().err
    assert err.startswith(
        "a4wgpu: error: --adapters NoSuchCard: no Vulkan adapter's name contains 'NoSuchCard' "
        "(adapters: llvmpipe"
    )
    assert err.rstrip().endswith("use lavapipe, gpu or part of one of these names")
    assert main(["report", scene, "-o", str(out), "--adapters", "lavapipe,,gpu"]) == 2
    assert "--adapters 'lavapipe,,gpu': an empty name in the list" in capsys.readouterr().err
    assert not out.exists()  # nothing written


def _clustered_points():
    """The Phong plot's crowd: the baseline, both float formats and the 160 size within a few
    percent of each other, beside points far away."""

    def point(knob, value, ms, levels):
        return PointResult("s", knob, value, Settings(), rmse=levels / 255, steady_s=ms / 1e3)

    pts = [point("baseline", "as declared", 3.0, 0.50), point("format", "rgba16float", 3.05, 0.51),
           point("format", "rgba32float", 3.1, 0.505), point("size", "160", 3.02, 0.49),
           point("msaa", "4", 4.0, 0.3), point("divisions", "8", 2.0, 3.0),
           point("backend", "glsl", 3.0, 0.5), point("backend", "numpy", 300.0, 0.05)]  # fmt: skip
    mark_pareto(pts)
    return pts


def test_plot_labels_do_not_overlap_and_ticks_are_plain():
    import matplotlib.pyplot as plt

    from a4wgpu.diagnostics.report_files import plot_figure

    pts = _clustered_points()
    fig = plot_figure("s", pts)
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    ax, side = fig.axes
    labels = ax.texts
    assert [t.get_text() for t in labels] == [str(n) for n in range(1, len(pts) + 1)]
    boxes = [t.get_window_extent(renderer) for t in labels]
    overlapping = [(labels[i].get_text(), labels[j].get_text())
                   for i in range(len(boxes)) for j in range(i + 1, len(boxes))
                   if boxes[i].overlaps(boxes[j])]  # fmt: skip
    assert overlapping == []
    table = side.texts[0].get_text().splitlines()
    assert table[0] == " 1  baseline: as declared" and len(table) == len(pts)
    ticks = [t.get_text() for axis in (ax.xaxis, ax.yaxis)
             for t in axis.get_ticklabels(which="both") if t.get_text()]  # fmt: skip
    assert ticks and all(re.fullmatch(r"[0-9.]+", t) for t in ticks), ticks
    plt.close(fig)


def test_the_docs_report_is_the_tools_output():
    """docs/report.md is regenerated by scripts/report_docs.py from a real run: a page whose
    tables lack the tool's columns is older than the tool."""
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    text = (root / "docs" / "report.md").read_text(encoding="utf-8")
    assert text.startswith("<!-- Generated by scripts/report_docs.py")
    header = "| " + " | ".join(TABLE_COLUMNS) + " |"
    tables = [line for line in text.splitlines() if line.startswith("| knob | value | backend")]
    assert len(tables) >= 5 and all(line == header for line in tables)
    assert text.count("Reference uncertainty: RMSE ") == len(tables)
    assert (root / "docs" / "report_phong.png").stat().st_size > 10_000
    # The adapters section (scripts/report_docs.py --adapters gpu,lavapipe) ends the page as
    # written, its tables in the same columns, both adapters measured.
    section = (root / "docs" / "report_adapters.md").read_text(encoding="utf-8")
    assert text.endswith("\n\n" + section) and text.count(section) == 1
    assert "## On other adapters" in section and "| adapter | lavapipe | wgsl |" in section
    assert "GPU points on the adapter gpu = NVIDIA" in section
