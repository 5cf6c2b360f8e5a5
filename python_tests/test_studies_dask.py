"""The Dask runner of load collectives (studies/, docs/running.md "Load collectives on Dask")
on a local cluster of 2 worker processes, and its report.

Three shortened cases (length scale 0.015: 16.35 m of layout, 0.74 s simulated at 80 km/h):
R4000 on flexible and on rigid track, and one with a parameter the FMU rejects
(vehicle.speed = 500 m/s, outside [0.1, 100]); plus a row whose cell is not a Boolean (a case
table error, reported without a task). The command line is run as a user runs it.
"""

import csv
import math
import pathlib
import re
import shutil
import subprocess
import sys
import time

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from studies import cases as study_cases  # noqa: E402
from studies import report as study_report  # noqa: E402

SCALE = 0.015
TABLE = """case,track.curve.radius,track.curve.superelevation,vehicle.speed,track.flexible,wear.update_strategy
R4000-flex,4000,0.019,22.22222222222222,true,1
R4000-rigid,4000,0.019,22.22222222222222,false,1
bad-speed,4000,0.019,500,false,1
bad-bool,4000,0.019,22.2,maybe,1
"""


def _rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def study(fmu_path, tmp_path_factory):
    d = tmp_path_factory.mktemp("dask_study")
    table = d / "cases.csv"
    table.write_text(TABLE)
    out = d / "results"
    t0 = time.perf_counter()
    p = subprocess.run([sys.executable, "-m", "studies.run", str(table), "--out", str(out),
                        "--workers", "2", "--length-scale", str(SCALE), "--fmu", fmu_path],
                       cwd=ROOT, capture_output=True, text=True, timeout=600)
    return {"out": out, "proc": p, "wall": time.perf_counter() - t0}


def test_bad_case_reported_after_one_retry_and_others_finish(study):
    p = study["proc"]
    assert p.returncode == 1, p.stdout + p.stderr
    rows = _rows(study["out"] / "failed.csv")
    assert [r["case"] for r in rows] == ["bad-speed", "bad-bool"]  # in the order of the table
    failed = {r["case"]: r for r in rows}
    # the FMU's own message reaches the report; the task ran twice
    assert failed["bad-speed"]["attempts"] == "2"
    assert "vehicle.speed = 500 is outside its range" in failed["bad-speed"]["error"]
    assert "bad-speed failed" in p.stderr and "retrying" in p.stderr
    assert "bad-speed FAILED after 2 attempts" in p.stderr
    # a table error is not a task: reported with 0 attempts
    assert failed["bad-bool"]["attempts"] == "0"
    assert "track.flexible" in failed["bad-bool"]["error"]
    assert [r["case"] for r in _rows(study["out"] / "cases.csv")] == ["R4000-flex", "R4000-rigid"]
    # plain progress lines count every task to the end
    assert re.search(r"^\[3/3\] ", p.stdout, re.M), p.stdout
    assert "2 done, 2 failed" in p.stdout


def test_good_cases_have_finite_results(study):
    rows = _rows(study["out"] / "summary.csv")
    assert [(r["case"], r["wheel"]) for r in rows] == [
        (c, "ws%d_%s" % (i, s)) for c in ("R4000-flex", "R4000-rigid") for i in range(1, 5) for s in "LR"]
    numeric = ["wear_area_mm2", "max_wear_depth_um", "max_wear_depth_s_w_mm", "max_qp", "max_qp_2m",
               "max_unloading", "sd_mm", "sh_mm", "qr_mm", "sd_change_mm", "equivalent_conicity"]
    for r in rows:
        for c in numeric:
            assert math.isfinite(float(r[c])), (r["case"], r["wheel"], c, r[c])
        assert float(r["wear_area_mm2"]) > 0
        assert 0 <= float(r["max_qp_2m"]) <= float(r["max_qp"]) + 1e-12
        assert 0 <= float(r["max_unloading"]) < 1
        # new S1002 after 16 m: the indicators are those of the new profile (docs/running.md)
        assert abs(float(r["sd_mm"]) - 32.5) < 0.05 and abs(float(r["qr_mm"]) - 10.8) < 0.1
        assert 0.1 < float(r["equivalent_conicity"]) < 0.3
        assert r["max_wear_depth_zone"] in ("tread", "flange")
        assert r["length_scale"] == repr(SCALE)
    cases = {r["case"]: r for r in _rows(study["out"] / "cases.csv")}
    for r in cases.values():
        stop = 1090 * SCALE / (80 / 3.6)
        assert float(r["stop_time_s"]) == pytest.approx(stop)
        assert float(r["distance_m"]) == pytest.approx(80 / 3.6 * stop, rel=1e-6)
        ends = [float(x) for x in r["section_ends_m"].split(";")]
        assert ends == pytest.approx([SCALE * x for x in (50, 130, 930, 1010, 1090)], rel=1e-5)
        for c in ("max_floor_acc_z", "max_floor_acc_y", "max_rail_y_ws1_mm", "wall_s"):
            assert math.isfinite(float(r[c]))
    # flexible track: the rails move and roll and the gauge widens; rigid: they do not
    assert float(cases["R4000-flex"]["max_gauge_widening_ws1_mm"]) > 0
    assert float(cases["R4000-flex"]["max_rail_roll_ws1_mrad"]) > 0
    assert float(cases["R4000-rigid"]["max_gauge_widening_ws1_mm"]) == 0
    assert float(cases["R4000-rigid"]["max_rail_roll_ws1_mrad"]) == 0


def test_wear_distributions_match_the_summary(study):
    wear = _rows(study["out"] / "wear_depth.csv")
    assert len(wear) == 2 * 8 * 116
    by = {}
    for r in wear:
        by.setdefault((r["case"], r["wheel"]), []).append((float(r["s_w_mm"]), float(r["wear_depth_um"])))
    for r in _rows(study["out"] / "summary.csv"):
        d = by[(r["case"], r["wheel"])]
        assert [s for s, _ in d] == pytest.approx([-60 + k for k in range(116)])
        assert all(math.isfinite(w) and w >= 0 for _, w in d)
        s_max, w_max = max(d, key=lambda x: x[1])
        assert w_max == pytest.approx(float(r["max_wear_depth_um"]))
        assert s_max == pytest.approx(float(r["max_wear_depth_s_w_mm"]))
    ts = _rows(study["out"] / "timeseries" / "R4000-flex.csv")
    assert len(ts) >= 70 and float(ts[-1]["vehicle.position"]) > 15


def test_report_from_the_results(study, tmp_path):
    out = tmp_path / "res"
    shutil.copytree(study["out"], out)
    p = subprocess.run([sys.executable, "-m", "studies.report", str(out)], cwd=ROOT,
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    md = (out / "report.md").read_text()
    for name in ("wear_depth_flex_rigid.png", "wear_area.png"):
        assert "](figures/%s)" % name in md
        assert (out / "figures" / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # absent cases: skipped with a note, no figure
    assert "*Skipped: no R300 case with a 200 m arc" in md
    assert "*Skipped: no tangent-track cases" in md
    assert not (out / "figures" / "tangent_speed.png").exists()
    assert "| R4000-flex | 4000 | 80.0 | flexible, per_revolution |" in md
    assert "| bad-speed | 2 |" in md
    page = (out / "report.html").read_text()
    assert page.count("data:image/png;base64,") == 2 and "figures/" not in page


def test_report_tangent_and_arc_figures(study, tmp_path):
    """The same results relabelled (the rigid case as a 60 km/h tangent case, the flexible one
    as the R300 200 m arc case): the two other figures are drawn from them."""
    out = tmp_path / "res"
    shutil.copytree(study["out"], out)
    for name in ("cases.csv", "summary.csv"):
        rows = _rows(out / name)
        for r in rows:
            if r["case"] == "R4000-rigid":
                r["track.curve.radius"] = "0.0"
                if "speed_kmh" in r:
                    r["speed_kmh"] = "60.0"
            if r["case"] == "R4000-flex":
                r["track.curve.radius"] = "300.0"
                r["track.layout.circular"] = repr(200 * SCALE)
        with open(out / name, "w", newline="") as f:
            w = csv.DictWriter(f, list(rows[0]))
            w.writeheader()
            w.writerows(rows)
    _, figures = study_report.write_report(out)
    made = {p.name for _, (p, _) in figures if p}
    assert {"r300_arc200_rail.png", "tangent_speed.png"} <= made
    assert "wear_depth_flex_rigid.png" not in made  # R300 flexible only, tangent rigid only


def test_runtime(study):
    assert study["wall"] < 120, study["wall"]


def test_paper_table_is_the_cases_of_fmu_build():
    text = (ROOT / "studies" / "cases" / "paper.csv").read_text()
    gen = __import__("io").StringIO()
    study_cases.write_paper(gen)
    assert text == gen.getvalue()
    rows = list(csv.DictReader(text.splitlines()))
    assert len(rows) == 48 and len({r["case"] for r in rows}) == 48
    # the curve list and the tangent speeds of fmu_build/src/cases.rs
    src = (ROOT / "fmu_build" / "src" / "cases.rs").read_text()
    curves = re.findall(r"\((\d), (\d+)\.0, ([0-9.]+), (\d+)\.0, (\d+)\.0\)", src)
    assert len(curves) == 9
    lo, hi, step = map(int, re.search(r"for kmh in \((\d+)\.\.=(\d+)\)\.step_by\((\d+)\)", src).groups())
    expect = {}
    for g, r, cant, kmh, arc in curves:
        for flex in ("true", "false"):
            for strat in ("1", "0"):
                cid = "c%s-R%s%s-%s-%s" % (g, r, "-arc200" if g == "3" else "",
                                          "flex" if flex == "true" else "rigid", "rev" if strat == "1" else "fixed")
                expect[cid] = (float(r), float(cant), float(arc), int(kmh), flex, strat)
    for kmh in range(lo, hi + 1, step):
        expect["t-%03d" % kmh] = (0.0, 0.0, 800.0, kmh, "true", "1")
    got = {r["case"]: (float(r["track.curve.radius"]), float(r["track.curve.superelevation"]),
                       float(r["track.layout.circular"]), round(float(r["vehicle.speed"]) * 3.6, 9),
                       r["track.flexible"], r["wear.update_strategy"]) for r in rows}
    assert got == expect


def test_case_settings(model_description):
    v = {x.name: x for x in model_description.modelVariables}
    start, stop = study_cases.case_settings(
        {"case": "a", "vehicle.speed": "20", "track.flexible": "0", "wear.update_strategy": "1",
         "track.layout.circular": "100", "contact.friction": ""}, v, 0.5)
    assert start["track.flexible"] is False and start["wear.update_strategy"] == 1
    assert "contact.friction" not in start  # an empty cell keeps the default
    assert start["track.layout.circular"] == 50.0
    assert start["track.layout.tangent_in"] == pytest.approx(0.5 * float(v["track.layout.tangent_in"].start))
    length = sum(start[n] for n in study_cases.LAYOUT)
    assert length == pytest.approx(0.5 * (1090 - 800 + 100))
    assert stop == pytest.approx(length / 20)
    _, stop = study_cases.case_settings({"case": "b", "stop_time": "1.5"}, v)
    assert stop == 1.5
    with pytest.raises(ValueError, match="track.flexible"):
        study_cases.case_settings({"case": "c", "track.flexible": "maybe"}, v)


def test_toml_case_table(tmp_path):
    p = tmp_path / "c.toml"
    p.write_text('[[case]]\nid = "x"\n"vehicle.speed" = 20.0\n"track.flexible" = false\n'
                 '[[case]]\nid = "y"\n"track.curve.radius" = 0\n')
    rows = study_cases.read_table(p)
    assert rows == [{"case": "x", "vehicle.speed": 20.0, "track.flexible": False},
                    {"case": "y", "track.curve.radius": 0}]
    p.write_text('[[case]]\nid = "x"\n[[case]]\nid = "x"\n')
    with pytest.raises(ValueError, match="duplicate"):
        study_cases.read_table(p)


def test_shared_pins_agree():
    """studies/ and the tests share .venv: the packages both pin must carry the same version."""
    def pins(path):
        out = {}
        for line in path.read_text().splitlines():
            line = line.split("#")[0].strip()
            if line:
                name, ver = line.split("==")
                out[re.sub(r"\[.*\]", "", name).lower()] = ver
        return out

    a = pins(ROOT / "studies" / "requirements.txt")
    b = pins(ROOT / "python_tests" / "requirements.txt")
    assert {"dask", "distributed", "fmpy", "numpy", "matplotlib"} <= set(a)
    shared = set(a) & set(b)
    assert {"fmpy", "numpy", "matplotlib"} <= shared
    assert {k: a[k] for k in shared} == {k: b[k] for k in shared}


def test_existing_scheduler(fmu_path, tmp_path):
    """--scheduler: the cases go to a cluster started elsewhere (here a 1-worker local cluster
    of this process); a 0.7 s tangent case (11.7 m, past the 10 m fade-in) on rigid track."""
    from dask.distributed import LocalCluster

    table = tmp_path / "c.csv"
    table.write_text("case,track.curve.radius,track.curve.superelevation,track.flexible,stop_time\n"
                     "tangent,0,0,false,0.7\n")
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None) as cl:
        p = subprocess.run([sys.executable, "-m", "studies.run", str(table), "--out", str(tmp_path / "r"),
                            "--scheduler", cl.scheduler_address, "--fmu", fmu_path],
                           cwd=ROOT, capture_output=True, text=True, timeout=300)
        assert p.returncode == 0, p.stdout + p.stderr
        assert "on %s (1 worker(s))" % cl.scheduler_address in p.stdout
    rows = _rows(tmp_path / "r" / "summary.csv")
    assert len(rows) == 8 and all(math.isfinite(float(r["max_unloading"])) for r in rows)
    assert float(_rows(tmp_path / "r" / "cases.csv")[0]["stop_time_s"]) == 0.7
