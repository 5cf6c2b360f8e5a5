"""Coupled locomotive / track / contact / wear runs through the packaged FMU (issues 5 and 6).

- flexible and rigid track runs of the same case both work and differ;
- a 10 s R300 run through fmpy (shortened entry so the locomotive is on the arc after ~3 s),
  outputs plotted to ``target/validation/r300_10s.png`` (an artefact kept by the test run);
- wear through the FMU on that run: depths non-negative, concentrated on the flange / flange
  root of the leading outer (left) wheel and on the tread of the leading inner (right) wheel,
  and the wear area grows monotonically with distance.
"""

import pathlib

import numpy as np
import pytest
from fmpy import simulate_fmu

ROOT = pathlib.Path(__file__).resolve().parent.parent
OUT = ROOT / "target" / "validation"

# R300 curve of the study (142 mm, 60 km/h) with a short entry: 10 m tangent, 30 m transition.
SHORT_R300 = {
    "track.layout.tangent_in": 10.0,
    "track.layout.transition_in": 30.0,
    "track.layout.circular": 300.0,
}


def wheel_vars(md, prefix):
    return [v.name for v in md.modelVariables if v.name.startswith(prefix)]


@pytest.fixture(scope="module")
def r300_run(fmu_path, model_description):
    names = ["vehicle.position"]
    for i in (1, 3):
        names += [f"wheelset[{i}].y", f"wheelset[{i}].yaw"]
        for s in ("left", "right"):
            p = f"wheelset[{i}].{s}"
            names += [f"{p}.{q}" for q in ("P", "Q", "derailment_coefficient", "contact_angle",
                                           "contact_position", "wear_area", "wear_depth_max",
                                           "wear_number", "contact_count", "rail_z")]
    names += wheel_vars(model_description, "wheelset[1].left.wear_depth[")
    names += wheel_vars(model_description, "wheelset[1].right.wear_depth[")
    names += wheel_vars(model_description, "wear.grid[")
    r = simulate_fmu(fmu_path, stop_time=10.0, step_size=1e-3, start_values=SHORT_R300,
                     output=names, output_interval=0.01)
    return r


def test_r300_10s_run_plotted(r300_run):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    r = r300_run
    t = r["time"]
    for n in r.dtype.names:
        assert np.all(np.isfinite(r[n])), n
    OUT.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(4, 1, figsize=(9, 11), sharex=True)
    ax[0].plot(t, r["wheelset[1].y"] * 1e3, label="wheelset 1")
    ax[0].plot(t, r["wheelset[3].y"] * 1e3, label="wheelset 3")
    ax[0].set_ylabel("lateral y (mm)")
    for s in ("left", "right"):
        ax[1].plot(t, r[f"wheelset[1].{s}.P"] / 1e3, label=f"P {s}")
        ax[1].plot(t, r[f"wheelset[1].{s}.Q"] / 1e3, label=f"Q {s}")
        ax[2].plot(t, r[f"wheelset[1].{s}.derailment_coefficient"], label=f"Q/P {s}")
        ax[3].plot(t, r[f"wheelset[1].{s}.wear_area"] * 1e6, label=f"wear area {s}")
    ax[1].set_ylabel("wheelset 1 forces (kN)")
    ax[2].set_ylabel("Q/P")
    ax[3].set_ylabel("wear area (mm2)")
    ax[3].set_xlabel("time (s)")
    for a in ax:
        a.legend(loc="best", fontsize=7)
        a.grid(True)
    fig.suptitle("R300, 142 mm, 60 km/h, flexible track: leading wheelset")
    fig.tight_layout()
    path = OUT / "r300_10s.png"
    fig.savefig(path, dpi=90)
    assert path.stat().st_size > 10_000


def test_r300_leading_outer_wheel_flange_contact(r300_run):
    r = r300_run
    on_arc = r["vehicle.position"] > 60.0
    angle = r["wheelset[1].left.contact_angle"][on_arc]
    pos = r["wheelset[1].left.contact_position"][on_arc]
    count = r["wheelset[1].left.contact_count"][on_arc]
    qp = r["wheelset[1].left.derailment_coefficient"][on_arc]
    # flange contact: the main contact (largest normal force) sits on the flange root beyond
    # the tread (S1002: tread for s_w < +20 mm, contact angles there a few degrees) at a contact
    # angle well above the tread's, and the wheel runs in two-point contact (root + 70 deg
    # flank) on the arc
    assert np.max(pos) > 0.025, np.max(pos)
    assert np.max(angle) > np.radians(25.0), np.max(angle)
    assert np.max(count) >= 2, np.max(count)
    assert np.all(np.isfinite(qp))
    # Q/P against the Nadal limit (2 m sliding mean, EN 14363) is checked by the Rust test
    # r300_leading_outer_wheel_in_flange_contact_below_nadal.


def test_r300_wear_distribution(r300_run, model_description):
    r = r300_run
    grid = np.array([r[f"wear.grid[{k}]"][-1] for k in range(1, 117)])
    assert np.allclose(np.diff(grid), 1e-3)
    left = np.array([r[f"wheelset[1].left.wear_depth[{k}]"][-1] for k in range(1, 117)])
    right = np.array([r[f"wheelset[1].right.wear_depth[{k}]"][-1] for k in range(1, 117)])
    assert np.all(left >= 0.0) and np.all(right >= 0.0)
    assert left.sum() > 0.0 and right.sum() > 0.0
    # S1002 geometry: tread for s_w < +20 mm (radius within 1.6 mm of the taping line), flange
    # root from +20 mm, flange from about +32 mm.
    # outer (left) wheel: wear centroid on the flange root / flange; inner (right): on the tread
    c_left = np.sum(grid * left) / left.sum()
    c_right = np.sum(grid * right) / right.sum()
    assert c_left > 0.020, c_left
    assert -0.040 < c_right < 0.020, c_right
    # wear area grows monotonically with distance
    for i in (1, 3):
        for s in ("left", "right"):
            a = r[f"wheelset[{i}].{s}.wear_area"]
            assert np.all(np.diff(a) >= 0.0), (i, s)
            assert a[-1] > 0.0


def test_flexible_and_rigid_track_both_run_and_differ(fmu_path):
    out = ["wheelset[1].left.P", "wheelset[1].left.rail_z", "wheelset[1].gauge_widening",
           "wheelset[1].y"]
    res = {}
    for flex in (True, False):
        res[flex] = simulate_fmu(fmu_path, stop_time=1.5, step_size=1e-3,
                                 start_values={"track.flexible": flex}, output=out)
        for n in out:
            assert np.all(np.isfinite(res[flex][n])), (flex, n)
    f, g = res[True], res[False]
    # flexible track: rail deflects ~1 mm under the wheel and the gauge widens; rigid: neither
    assert np.min(f["wheelset[1].left.rail_z"]) < -5e-4
    assert np.max(np.abs(g["wheelset[1].gauge_widening"])) == 0.0
    assert np.max(np.abs(f["wheelset[1].gauge_widening"])) > 0.0
    assert np.max(np.abs(f["wheelset[1].left.P"] - g["wheelset[1].left.P"])) > 100.0
