"""`fmu_build run` (the runner of `make run`) and `plot_results.py` on a short run.

Runs the release binary `target/release/fmu_build` (built by `make fmu`, which `make test`
runs first) for 0.1 s on the packaged FMU, then the plot script on its results folder.
"""

import json
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
BIN = ROOT / "target" / "release" / "fmu_build"
PLOT = ROOT / "python_tests" / "plot_results.py"


def run(fmu_path, out, *extra):
    if not BIN.exists():
        pytest.fail(f"{BIN} not found: run `make fmu` first")
    cmd = [str(BIN), "run", "--fmu", fmu_path, "--stop-time", "0.1", "--out-dir", str(out), *extra]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=600)


def png_ok(path):
    data = path.read_bytes()
    return data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000


def test_run_then_plot(fmu_path, tmp_path):
    out = tmp_path / "res"
    r = run(fmu_path, out)
    assert r.returncode == 0, r.stderr
    # the summary table on stdout: 8 wheel rows, wall time and real-time factor
    for w in ("ws1_L", "ws4_R"):
        assert w in r.stdout
    assert "real-time factor" in r.stdout
    # not a terminal: no progress bar escape codes in the captured stdout
    assert "\x1b[" not in r.stdout
    summary = json.loads((out / "summary.json").read_text())
    assert [w["wheel"] for w in summary["wheels"]] == [f"ws{i}_{s}" for i in range(1, 5) for s in "LR"]
    p = subprocess.run([sys.executable, str(PLOT), str(out)], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    for name in ("wear_depth.png", "leading_wheelset.png"):
        assert png_ok(out / name), name


def test_plot_notes_missing_quantities(fmu_path, tmp_path):
    # a narrow --outputs selection: the plot still works, the missing panels say so
    out = tmp_path / "narrow"
    r = run(fmu_path, out, "--outputs", "wheelset[1].*.P")
    assert r.returncode == 0, r.stderr
    header = (out / "timeseries.csv").read_text().splitlines()[0].split(",")
    assert header == ["time", "vehicle.position", "wheelset[1].left.P", "wheelset[1].right.P"]
    plots = tmp_path / "plots"
    p = subprocess.run([sys.executable, str(PLOT), str(out), str(plots)], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    assert png_ok(plots / "leading_wheelset.png")
    assert not (out / "leading_wheelset.png").exists()


def test_bad_parameter_writes_nothing(fmu_path, tmp_path):
    out = tmp_path / "bad"
    r = run(fmu_path, out, "--set", "vehicle.speed=-3")
    assert r.returncode != 0
    assert "vehicle.speed" in r.stderr and "range" in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
    assert not out.exists()
    assert os.listdir(tmp_path) == []
