"""Plots the results folder written by `fmu_build run` (used by `make run`).

usage: plot_results.py RESULTS_DIR [OUT_DIR]

Reads summary.json, wear_depth.csv, worn_profiles.csv and timeseries.csv from RESULTS_DIR and
writes to OUT_DIR (default RESULTS_DIR):

* wear_depth.png: the new wheel profile (and the worn ones) and the final wear-depth
  distribution of all 8 wheels on it, against the profile coordinate s_w; tread and flange
  marked (flange from the first point steeper than 1:2, see summary.json "zones"), the taping
  line at s_w = 0.
* leading_wheelset.png: Q/P, P and Q of both wheels of the leading wheelset, rail lateral
  displacement and rail roll under it and the dynamic gauge widening, against the distance
  of the car body centre along the track, with the layout sections (summary.json
  "sections") marked. A quantity missing from timeseries.csv (run with --outputs) is noted
  on its panel instead.

Uses only numpy and matplotlib (Agg backend, no display needed).
"""

import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

WHEELS = [f"ws{w}_{s}" for w in range(1, 5) for s in ("L", "R")]
SECTION_COLOURS = {"tangent": "#ffffff", "transition": "#fff3d6", "curve": "#dcebff"}


def read_table(path):
    """(header, float array) of a CSV file with one header line."""
    with open(path) as f:
        header = next(csv.reader(f))
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return header, data


def mark_zones(ax, zones, label):
    root, tip = zones["flange_root_mm"], zones["flange_tip_mm"]
    ax.axvspan(root, tip + 15.0, color="#f3dede", zorder=0)
    ax.axvline(0.0, color="0.4", lw=0.8, ls=":")
    ax.axvline(root, color="#b04040", lw=0.8, ls="--")
    if label:
        y = ax.get_ylim()[1]
        ax.text(-30.0, y, "tread", ha="center", va="top", fontsize=9)
        ax.text(0.5 * (root + tip), y, "flange", ha="center", va="top", fontsize=9, color="#802020")
        ax.text(0.5, ax.get_ylim()[0], " taping line", fontsize=7, color="0.3", va="bottom")


def plot_wear(res, out, summary):
    zones = summary["zones"]
    hp, prof = read_table(os.path.join(res, "worn_profiles.csv"))
    hd, depth = read_table(os.path.join(res, "wear_depth.csv"))
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(10, 8), sharex=True, gridspec_kw={"height_ratios": [1, 1.3]})
    s = prof[:, 0]
    ax1.plot(s, prof[:, 1], color="k", lw=1.4, label=f"new ({zones['wheel_profile']})")
    for i, name in enumerate(WHEELS):
        col = hp.index(f"{name}_mm")
        ax1.plot(
            s,
            prof[:, col],
            lw=0.7,
            color=f"C{i // 2}",
            ls="-" if name.endswith("L") else "--",
            label="worn (coloured as below)" if i == 0 else None,
        )
    ax1.set_ylabel("r - r0 (mm)")
    ax1.set_title("Wheel profile (new and worn) and final wear depth of the 8 wheels")
    ax1.legend(loc="upper left", fontsize=8)
    ax1.grid(True, lw=0.3)
    mark_zones(ax1, zones, label=True)
    sd = depth[:, 0]
    for i, name in enumerate(WHEELS):
        col = hd.index(f"{name}_um")
        w = summary["wheels"][i]
        ax2.plot(
            sd,
            depth[:, col],
            lw=1.1,
            color=f"C{i // 2}",
            ls="-" if name.endswith("L") else "--",
            label=f"{name}: max {w['wear_depth_max'] * 1e6:.3g} um at {w['wear_depth_place'] * 1e3:.0f} mm",
        )
    ax2.set_xlabel("wheel profile coordinate s_w (mm, + towards the flange)")
    ax2.set_ylabel("wear depth (um)")
    ax2.grid(True, lw=0.3)
    ax2.legend(fontsize=7, ncol=2, loc="upper left")
    mark_zones(ax2, zones, label=False)
    ax2.set_xlim(min(s[0], sd[0]), max(zones["flange_tip_mm"] + 5.0, sd[-1]))
    fig.tight_layout()
    path = os.path.join(out, "wear_depth.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def mark_sections(ax, sections, xmax, label):
    """Shades the layout sections up to `xmax` and (on the top panel) names them."""
    for sec in sections:
        end = min(sec["end_m"], xmax)
        ax.axvspan(sec["start_m"], sec["end_m"], color=SECTION_COLOURS.get(sec["name"], "#eeeeee"), zorder=0)
        ax.axvline(sec["start_m"], color="0.6", lw=0.5)
        if label and end > sec["start_m"]:
            ax.text(
                0.5 * (sec["start_m"] + end),
                1.02,
                sec["name"],
                transform=ax.get_xaxis_transform(),
                ha="center",
                fontsize=7,
            )


def plot_leading(res, out, summary):
    header, data = read_table(os.path.join(res, "timeseries.csv"))
    col = {n: i for i, n in enumerate(header)}
    x = data[:, col["vehicle.position"]]
    ws = "wheelset[1]"
    panels = [
        ("Q/P", 1.0, [f"{ws}.left.derailment_coefficient", f"{ws}.right.derailment_coefficient"]),
        ("P (kN)", 1e-3, [f"{ws}.left.P", f"{ws}.right.P"]),
        ("Q (kN)", 1e-3, [f"{ws}.left.Q", f"{ws}.right.Q"]),
        ("rail lateral (mm)", 1e3, [f"{ws}.left.rail_y", f"{ws}.right.rail_y"]),
        ("rail roll (mrad)", 1e3, [f"{ws}.left.rail_roll", f"{ws}.right.rail_roll"]),
        ("gauge widening (mm)", 1e3, [f"{ws}.gauge_widening"]),
    ]
    fig, axes = plt.subplots(len(panels), 1, figsize=(10, 2.0 * len(panels) + 1.0), sharex=True, layout="constrained")
    sections = [s for s in summary["sections"] if s["start_m"] <= max(x.max(), 1e-9)]
    for k, (ax, (label, scale, names)) in enumerate(zip(axes, panels)):
        mark_sections(ax, sections, x.max(), label=(k == 0))
        found = False
        for name in names:
            if name in col:
                side = "left" if ".left." in name else ("right" if ".right." in name else "")
                ax.plot(x, data[:, col[name]] * scale, lw=0.7, label=side or None)
                found = True
        if not found:
            ax.text(0.5, 0.5, f"not in timeseries.csv: {', '.join(names)}", transform=ax.transAxes, ha="center")
        elif len(names) > 1:
            ax.legend(fontsize=7, loc="upper right")
        ax.set_ylabel(label, fontsize=8)
        ax.grid(True, lw=0.3)
    axes[0].set_title("Leading wheelset (wheelset 1)", pad=14)
    axes[-1].set_xlabel("distance of the car body centre along the track (m)")
    axes[-1].set_xlim(x.min(), max(x.max(), x.min() + 1e-6))
    path = os.path.join(out, "leading_wheelset.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main(argv):
    if len(argv) not in (2, 3):
        print(__doc__)
        return 2
    res = argv[1]
    out = argv[2] if len(argv) == 3 else res
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(res, "summary.json")) as f:
        summary = json.load(f)
    for path in (plot_wear(res, out, summary), plot_leading(res, out, summary)):
        print(f"plot_results: wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
