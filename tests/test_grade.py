"""``a4wgpu grade``: a synthetic class graded end to end (tests/grading_class.py), on local
sandbox processes and on a Dask LocalCluster of two workers, and resumed after an interruption."""

from __future__ import annotations

import contextlib
import json
import os
import re
import shutil
from pathlib import Path

import pytest
from grading_class import (
    CAROL_LINE,
    EXPECTED,
    FAULT_INJECTION,
    MAIN_CALL,
    REF,
    SUMMARIES,
    build_class,
)

from a4wgpu.cli import main
from a4wgpu.grading.submissions import COURSE_SHADERS, read_limited

ROOT = Path(__file__).resolve().parents[1]
SCENE = ROOT / "scenes" / "TestSceneCookTorrance.xml"
#: s1–s5 of the interruption test name this; tests/fault_injection blocks their compile on it.
BLOCK = "a4BlockedUntilKilled"
# a file by path, a bundled scene by name: what render takes
ARGS = ["--scenes", str(SCENE), "TestSceneNormalMapped", "--size", "40x30", "--time-limit", "8",
        "-q"]  # fmt: skip


@pytest.fixture(scope="module", autouse=True)
def fault_injection():
    """Sandboxes and Dask workers started in this module crash on frank's shader."""
    with pytest.MonkeyPatch.context() as mp:
        for name, value in FAULT_INJECTION.items():
            mp.setenv(name, value)
        yield


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """(class folder, report folder, results.json) of the class graded on 2 local workers."""
    base = tmp_path_factory.mktemp("grade")
    klass = build_class(base / "class", base / "outside")
    report = base / "report"
    assert main(["grade", str(klass), "-o", str(report), "--workers", "2", *ARGS]) == 0
    return klass, report, json.loads((report / "results.json").read_text())


def _by_key(results: dict) -> dict:
    return {(e["submission"], e["shader"], e["scene"]): e for e in results["results"]}


def _verdicts(results: dict) -> dict:
    return {(v["submission"], v["shader"]): v for v in results["verdicts"]}


def test_every_submission_gets_its_verdict(graded):
    results = graded[2]
    verdicts = _verdicts(results)
    for key, verdict in EXPECTED.items():
        assert verdicts[key]["verdict"] == verdict, (key, verdicts[key])
    for key, summary in SUMMARIES.items():
        assert verdicts[key]["summary"] == summary, verdicts[key]
    assert verdicts["tom_tangent_space", "NormalMapped"]["summary"] == (
        "tangent-space normals: matches the tangent-space convention; the handout asks for "
        "object space (grade with --normal-space tangent or either to accept it)"
    )
    graded_cells = {k for k, v in verdicts.items() if v["verdict"] != "missing"}
    assert graded_cells == set(EXPECTED)  # nothing else was rendered or refused
    got = _by_key(results)
    # what is not there, or only behind a link, is "missing" — never read through the link
    for sub in ("grace_missing", "mallory_folder_link", "nadia_latin1_\ufffd"):
        assert all(got[sub, s, ""]["verdict"] == "missing" for s in COURSE_SHADERS)
    assert (
        "mallory_folder_link is a symbolic link" in got["mallory_folder_link", "Phong", ""]["error"]
    )
    assert got["heidi_links", "Environment", ""]["verdict"] == "missing"  # shaders/ is a link
    assert ("alice_correct", "Environment", "") not in got  # present, but no scene given uses it
    rows = {e["submission"] for e in results["results"]}
    assert len(rows) == len(os.listdir(graded[0]))  # one per entry: links and odd names too
    # the loop watchdog's pixels, and which objects of each scene use the shader
    walt = got["walt_while_loop", "CookTorrance", "TestSceneCookTorrance"]
    assert walt["stopped_pixels"] > 0 and "a loop did not end in" in walt["error"]
    assert got["alice_correct", "Phong", "TestSceneCookTorrance"]["objects"] == ["Earth2"]


def test_metrics_and_messages(graded):
    klass, report, results = graded
    got = {(e["submission"], e["shader"]): e for e in results["results"] if e["scene"]}
    alice = got["alice_correct", "CookTorrance"]  # the reference GLSL: bit-identical to WGSL
    assert (alice["max_abs"], alice["rmse"], alice["share_over_4"], alice["flip_mean"]) == (
        0,
        0,
        0,
        0,
    )
    bob = got["bob_ambient_per_light", "CookTorrance"]
    # one extra exposure·Ia·kd = 2 · 0.05 · 1.0 = 0.1 in blue: 25.5 levels (every metric /255)
    assert round(bob["max_abs"]) in (25, 26) and 0 < bob["rmse"] < bob["max_abs"]
    assert 0 < bob["share_over_4"] < 0.5 and bob["flip_mean"] > 0
    assert "ambient added once per light" in bob["mistakes"]
    verdicts = _verdicts(results)
    carol = verdicts["carol_type_error", "CookTorrance"]["error"]
    m = re.search(r"carol_type_error/CookTorrance\.frag:(\d+):(\d+): ", carol)
    assert m and int(m.group(1)) <= CAROL_LINE, carol  # at the faulty line (or main's)
    messages = {
        ("heidi_links", "CookTorrance"): "heidi_links/CookTorrance.vert is a symbolic link; "
        "grading never follows one",
        ("ivan_latin1", "CookTorrance"): "ivan_latin1/CookTorrance.frag:2: not UTF-8 text "
        "(byte 0xe9); save the file as UTF-8 or plain ASCII",
        ("kate_100mb", "Phong"): "kate_100mb/Phong.frag is 104,857,600 bytes; shaders over "
        "262,144 bytes are not graded",
        ("erin_huge_array", "CookTorrance"): "the render ran past the time limit of 8 s (an "
        "endless or very long loop?); the worker was killed and replaced",
    }
    for key, text in messages.items():
        assert verdicts[key]["error"] == text
    assert verdicts["frank_crash", "CookTorrance"]["error"].startswith(
        "the render process died (killed by signal SIGSEGV)"
    )
    # the report: a row per submission, thumbnails that exist, errors escaped, each error once
    page = (report / "index.html").read_text()
    assert page.count("<tr><td data-k=") == len(os.listdir(klass)) and "nadia_latin1_\ufffd" in page
    for e in results["results"]:
        for rel in e["images"].values():
            assert (report / rel).is_file() and f"src='{rel}'" in page
    assert "&lt;submission&gt;" not in page and "<submission>" not in page
    assert page.count("heidi_links/CookTorrance.vert is a symbolic link") == 1  # once
    assert "matches exactly" in page and "Difference (largest of R, G, B, in /255)" in page
    # thumbnails as the metric sees them: opaque, whatever alpha the shader wrote
    from PIL import Image

    for e in results["results"]:
        for rel in e["images"].values():
            assert Image.open(report / rel).getextrema()[3] == (255, 255), rel
    # results.csv: one row per submission × shader, sortable by student
    import csv

    rows = list(csv.DictReader((report / "results.csv").open()))
    assert [(r["submission"], r["shader"]) for r in rows] == [
        (v["submission"], v["shader"]) for v in results["verdicts"]
    ]
    assert rows == sorted(rows, key=lambda r: r["submission"])
    bob_row = next(r for r in rows if r["submission"] == "bob_ambient_per_light")
    assert bob_row["verdict"] == "differs" and float(bob_row["max_abs"]) == bob["max_abs"]


def test_default_tolerance_is_4_levels(tmp_path):
    """Without --tolerance, a shader 0.03 (7.65 levels) off everywhere it draws differs: the
    default is 4/255, between the reference's exact match and a visible error."""
    sub = tmp_path / "class" / "olivia_offset"
    sub.mkdir(parents=True)
    (sub / "CookTorrance.vert").write_text((REF / "CookTorrance.vert").read_text())
    frag = (REF / "CookTorrance.frag").read_text()
    assert MAIN_CALL in frag
    off = "gl_FragColor = vec4(exposure * color + 0.03, 1.0);"
    (sub / "CookTorrance.frag").write_text(frag.replace(MAIN_CALL, off))
    report = tmp_path / "report"
    assert main(["grade", str(sub.parent), "-o", str(report), "--workers", "1", *ARGS]) == 0
    results = json.loads((report / "results.json").read_text())
    (entry,) = [e for e in results["results"] if e["scene"]]
    assert round(entry["max_abs"]) in (7, 8) and entry["verdict"] == "differs"  # in levels
    assert results["meta"]["tolerance"] == 4  # levels of 1/255


def test_dask_local_cluster_gives_the_same_report(graded, tmp_path):
    import distributed  # the test extra has it: the cluster path is always tested

    klass, report, results = graded
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        code = main(["grade", str(klass), "-o", str(tmp_path / "r"), "--scheduler",
                     cluster.scheduler_address, *ARGS])  # fmt: skip
    assert code == 0
    assert json.loads((tmp_path / "r" / "results.json").read_text()) == results
    for e in results["results"]:
        for rel in e["images"].values():
            assert (tmp_path / "r" / rel).read_bytes() == (report / rel).read_bytes()


def test_resume_after_an_interruption(graded, tmp_path, capsys):
    klass, report, results = graded
    copy = shutil.copytree(report, tmp_path / "r")
    for name in ("results.json", "results.csv", "index.html"):
        (copy / name).unlink()
    # the run was killed after all but two renders, in the middle of writing a line
    lines = (copy / "results.jsonl").read_text().splitlines()
    lost = [ln for ln in lines if '"submission": "alice_correct"' in ln and '"scene": "Test' in ln]
    assert len(lost) == 2
    kept = [ln for ln in lines if ln not in lost]
    (copy / "results.jsonl").write_text("\n".join(kept) + "\n" + lost[0][:40])
    capsys.readouterr()
    # without --resume the finished results are never overwritten
    assert main(["grade", str(klass), "-o", str(copy), *ARGS]) == 2
    assert "pass --resume to continue it" in capsys.readouterr().err
    assert main(["grade", str(klass), "-o", str(copy), "--resume", *ARGS[:-1]]) == 0
    out = capsys.readouterr().out
    assert "9 renders kept from the interrupted run" in out and "; 2 renders in" in out
    assert json.loads((copy / "results.json").read_text()) == results
    # the journal now holds everything once: a second resume renders nothing, adds no line
    lines = (copy / "results.jsonl").read_text().count("\n")
    assert main(["grade", str(klass), "-o", str(copy), "--resume", *ARGS[:-1]]) == 0
    assert "0 renders to do (11 renders kept" in capsys.readouterr().out
    assert (copy / "results.jsonl").read_text().count("\n") == lines


def test_read_limited_refuses_what_is_not_a_plain_file(tmp_path):
    os.mkfifo(tmp_path / "Phong.frag")  # would block a plain open() forever
    assert read_limited(tmp_path / "Phong.frag", "s/Phong.frag") == (
        "",
        "s/Phong.frag is not a regular file",
    )
    (tmp_path / "big.frag").write_bytes(b"x" * 11)
    assert read_limited(tmp_path / "big.frag", "b", limit=10)[1] == (
        "b is 11 bytes; shaders over 10 bytes are not graded"
    )


def test_ctrl_c_keeps_the_results_and_resume_finishes(tmp_path):
    """A real interruption: SIGINT to a running ``a4wgpu grade`` once a result has arrived.
    s1–s5 name an identifier that blocks their sandbox while it compiles
    (tests/fault_injection), so when the signal is sent exactly s0 is done, however fast the
    renders are; the resume runs without the block."""
    import signal
    import subprocess
    import sys

    klass = tmp_path / "class"
    for i in range(6):
        for ext in ("vert", "frag"):
            text = (ROOT / "glsl_ref" / f"CookTorrance.{ext}").read_text()
            if i and ext == "frag":
                text = text.replace(MAIN_CALL, f"float {BLOCK} = 1.0;\n    color *= {BLOCK};\n    "
                                    + MAIN_CALL)  # fmt: skip
            (klass / f"s{i}").mkdir(parents=True, exist_ok=True)
            (klass / f"s{i}" / f"CookTorrance.{ext}").write_text(text)
    report = tmp_path / "report"
    cmd = [sys.executable, "-m", "a4wgpu", "grade", str(klass), "-o", str(report),
           "--workers", "1", *ARGS, "--time-limit", "600"]  # fmt: skip
    # PYTHONFAULTHANDLER: a grade that hangs after the signal is sent SIGABRT, and the failure
    # shows where each of its threads was
    env = {**os.environ, "A4WGPU_TEST_BLOCK": BLOCK, "PYTHONFAULTHANDLER": "1"}
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
                            start_new_session=True)  # fmt: skip
    try:
        _interrupt_and_resume(proc, cmd, report)
    finally:  # a failure leaves no grade and no blocked sandbox behind
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()


def _interrupt_and_resume(proc, cmd: list[str], report: Path) -> None:
    import ctypes
    import signal
    import subprocess
    import time

    journal = report / "results.jsonl"
    deadline = time.monotonic() + 120  # a safety net only: s1 blocks until the signal
    while time.monotonic() < deadline and proc.poll() is None:
        if journal.exists() and '"verdict": "ok"' in journal.read_text():
            break
        time.sleep(0.05)
    assert proc.poll() is None, proc.communicate()
    # The hardest moment for it: the main thread asleep waiting for results, and the signal
    # taken by another thread (a terminal's Ctrl-C goes to the process; the kernel may hand
    # it to any thread).  A plain queue.get() there slept through it until a result came.
    main_thread = Path(f"/proc/{proc.pid}/task/{proc.pid}/wchan")
    asleep = 0  # checks in a row that found it in a futex wait: 20 = a second, not the GIL
    while time.monotonic() < deadline and asleep < 20:
        asleep = asleep + 1 if "futex" in main_thread.read_text() else 0
        time.sleep(0.05)
    others = [int(t) for t in os.listdir(f"/proc/{proc.pid}/task") if int(t) != proc.pid]
    tgkill = ctypes.CDLL(None, use_errno=True).tgkill
    assert asleep == 20 and others and tgkill(proc.pid, others[0], signal.SIGINT) == 0
    try:
        _, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        proc.send_signal(signal.SIGABRT)
        raise AssertionError(f"grade did not end after SIGINT:\n{proc.communicate()[1]}") from None
    assert proc.returncode == 130 and "run the same command with --resume to go on" in err
    assert journal.read_text().count('"verdict": "ok"') == 1  # s0, and nothing after it
    done = subprocess.run([*cmd, "--resume"], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "6 ok; 5 renders in" in done.stdout  # only the five not done
    results = json.loads((report / "results.json").read_text())["results"]
    assert [e["verdict"] for e in results if e["scene"]] == ["ok"] * 6
