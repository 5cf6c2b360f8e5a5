#!/usr/bin/env python3
"""Regenerates every figure of the model documentation (docs/figures/*.png).

Usage (from the repository root, after `make venv`):

    .venv/bin/python docs/figures/make_figures.py              # Rust data + all figures
    .venv/bin/python docs/figures/make_figures.py --only contact,track
    .venv/bin/python docs/figures/make_figures.py --skip-rust  # re-plot existing data

Data: the `#[ignore]`d tests of `tests/figure_data.rs` write CSV files into the folder given
by the environment variable FIGURE_DATA_DIR (here `target/figure_data`, or `--data DIR`).
Groups and their cost on a 2-core machine: contact (seconds), zhai (seconds), track (about a
minute), coupled (about 10 minutes: R300 runs at four step sizes).

Every reference curve drawn here is computed in this script from published data or closed
forms, independently of the Rust code: the EN 15302 reference files (tests/data/en15302),
Kalker's table (tests/data/kalker-coefficients.md, interpolated here by CONTACT's rule), the
Timoshenko frequency equation, the Winkler beam, the amplification matrix of Zhai's scheme.
"""

import argparse
import csv
import math
import os
import pathlib
import subprocess
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
FIG = ROOT / "docs" / "figures"
TESTDATA = ROOT / "tests" / "data"
GROUPS = ["contact", "zhai", "track", "coupled"]

plt.rcParams.update({
    "figure.dpi": 110,
    "savefig.dpi": 110,
    "font.size": 9,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "legend.fontsize": 8,
})


def read_csv(path):
    """Columns of a CSV file with a header line, as numpy arrays (strings kept where needed)."""
    with open(path) as fh:
        rows = list(csv.reader(fh))
    head, body = rows[0], rows[1:]
    out = {}
    for i, name in enumerate(head):
        col = [r[i] for r in body if i < len(r)]
        try:
            out[name] = np.array([float(v) if v != "" else np.nan for v in col])
        except ValueError:
            out[name] = np.array(col)
    return out


def save(fig, name):
    path = FIG / name
    fig.savefig(path, bbox_inches="tight")
    plt.close(fig)
    print(f"figure {path.relative_to(ROOT)}")


def run_rust(groups, data):
    env = dict(os.environ, FIGURE_DATA_DIR=str(data))
    for g in groups:
        cmd = ["cargo", "test", "--release", "--test", "figure_data", "--", "--ignored",
               "--nocapture", "--test-threads=1", "--exact", f"figure_data_{g}"]
        print("running", " ".join(cmd))
        subprocess.run(cmd, cwd=ROOT, env=env, check=True)


# ---------------------------------------------------------------------------------------------
# Contact
# ---------------------------------------------------------------------------------------------

EN_CASES = [
    ("E1", "A/A, 920/920 mm"), ("E2", "B/B, 920/920 mm"), ("E3", "H/H, 920/920 mm"),
    ("E4", "I/I, 920/920 mm"), ("E5", "A/A, 918/920 mm"), ("E6", "B/B, 918/920 mm"),
    ("E7", "H/H, 918/920 mm"), ("E8", "I/I, 918/920 mm"), ("E9", "B/A, 920/920 mm"),
]
EN_GRID_START = [-6.8, -6.8, -6.8, -7.1, -6.8, -6.9, -6.8, -7.1, -6.8]  # mm, as in the test


def en_reference_delta_r(k):
    vals = (TESTDATA / "en15302" / f"dr_ce_E{k + 1}.dat").read_text().split()
    dr = np.array([float(v) for v in vals])
    y = EN_GRID_START[k] + 0.1 * np.arange(len(dr))
    return y, dr


def plot_en15302(data):
    fig, axs = plt.subplots(3, 3, figsize=(10, 8.5), sharex=True)
    for k, (name, label) in enumerate(EN_CASES):
        ax = axs.flat[k]
        y_ref, dr_ref = en_reference_delta_r(k)
        m = read_csv(data / f"en15302_{name}_delta_r.csv")
        ax.plot(y_ref, dr_ref, "k-", lw=2.2, alpha=0.35, label="EN 15302 reference")
        ax.plot(m["y_mm"], m["delta_r_mm"], "C0-", lw=1.0, label="model")
        ax.set_title(f"{name}: {label}", fontsize=9)
        ax.set_xlim(-8.5, 8.5)
        lim = max(abs(dr_ref).max(), 1.0)
        ax.set_ylim(-1.15 * lim, 1.15 * lim)
        if k % 3 == 0:
            ax.set_ylabel("r_right - r_left (mm)")
        if k >= 6:
            ax.set_xlabel("lateral displacement y towards the right rail (mm)")
    axs.flat[0].legend(loc="upper left")
    fig.suptitle("EN 15302 benchmark: rolling-radius difference, model against the reference")
    fig.tight_layout()
    save(fig, "en15302_delta_r.png")

    fig, axs = plt.subplots(3, 3, figsize=(10, 8.5), sharex=True)
    for k, (name, label) in enumerate(EN_CASES):
        ax = axs.flat[k]
        ben = np.loadtxt(TESTDATA / "en15302" / f"ben_E{k + 1}.dat")
        m = read_csv(data / f"en15302_{name}_conicity.csv")
        ax.fill_between(ben[:, 0], ben[:, 3], ben[:, 2], color="0.85", label="tolerance band")
        ax.plot(ben[:, 0], ben[:, 1], "k-", lw=1.2, label="reference")
        ax.plot(m["amplitude_mm"], m["tan_gamma_e"], "C0--", lw=1.2, label="model")
        # the model at the reference amplitudes (the same 0.1 mm grid): inside the band?
        mi = np.interp(ben[:, 0], m["amplitude_mm"], m["tan_gamma_e"])
        ok = (mi >= ben[:, 3] - 1e-9) & (mi <= ben[:, 2] + 1e-9)
        if (~ok).any():
            ax.plot(ben[~ok, 0], mi[~ok], "rx", ms=5, label="model outside the band")
        whole = np.isclose(np.mod(ben[:, 0] + 1e-9, 1.0), 0.0, atol=1e-6)
        print(f"  {name}: model inside the band at {ok.sum()} of {len(ok)} amplitudes "
              f"(whole mm: {ok[whole].sum()} of {whole.sum()}), max |model - reference| "
              f"{np.abs(mi - ben[:, 1]).max():.4f}; outside at {ben[~ok, 0]} mm")
        ax.set_title(f"{name}: {label}", fontsize=9)
        ax.set_xlim(0.5, 7.5)
        if k % 3 == 0:
            ax.set_ylabel("equivalent conicity tan(gamma_e)")
        if k >= 6:
            ax.set_xlabel("amplitude (mm)")
    axs.flat[0].legend(loc="upper left")
    axs.flat[2].legend(loc="lower right")
    fig.suptitle("EN 15302 benchmark: equivalent conicity (Annex B method), model against the "
                 "reference and its tolerance band")
    fig.tight_layout()
    save(fig, "en15302_conicity.png")


def plot_default_pair(data):
    d = read_csv(data / "s1002_uic60_delta_r.csv")
    c = read_csv(data / "s1002_uic60_conicity.csv")
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 3.6))
    a1.plot(d["y_mm"], d["delta_r_mm"], "C0-")
    a1.set_xlabel("wheelset lateral displacement y (mm, + left)")
    a1.set_ylabel("r_left - r_right (mm)")
    a1.set_title("rolling-radius difference")
    a2.plot(c["amplitude_mm"], c["tan_gamma_e"], "C0-")
    a2.set_xlabel("amplitude (mm)")
    a2.set_ylabel("tan(gamma_e)")
    a2.set_title("equivalent conicity (EN 15302 Annex B)")
    fig.suptitle("Default pair: S1002 wheel on UIC60 rail 1:40, gauge 1435 mm, "
                 "flange-back spacing 1360 mm")
    fig.tight_layout()
    save(fig, "s1002_uic60_conicity.png")


def kalker_tables():
    """The two tables of tests/data/kalker-coefficients.md: {case: [(g, C[3 coef][3 nu])]}."""
    text = (TESTDATA / "kalker-coefficients.md").read_text().splitlines()
    tables, cur = [], None
    for line in text:
        if line.startswith("## a"):
            cur = []
            tables.append(cur)
        elif cur is not None and (line.startswith("| 0.") or line.startswith("| 1.0")):
            cells = [c.strip() for c in line.strip("|").split("|")]
            g = float(cells[0])
            coef = [[float(v) for v in cells[i].split("/")] for i in (1, 2, 3)]
            cur.append((g, coef))
    assert len(tables) == 2 and all(len(t) == 10 for t in tables)
    return {"a<=b": tables[0], "a>b": tables[1]}


def kalker_contact_rule(ab, nu, tables):
    """C11, C22, C23 by CONTACT's rule: linear in g between rows on C, Lagrange in nu on 1/C.
    Only for g >= 0.1 (the asymptotes below are not drawn)."""
    case = "a<=b" if ab <= 1.0 else "a>b"
    g = ab if ab <= 1.0 else 1.0 / ab
    rows = tables[case]
    gs = np.array([r[0] for r in rows])
    nus = np.array([0.0, 0.25, 0.5])
    lag = []
    for i in range(3):
        others = [j for j in range(3) if j != i]
        lag.append(np.prod([(nu - nus[j]) / (nus[i] - nus[j]) for j in others]))
    out = []
    for c in range(3):
        col = []
        for n in range(3):
            vals = np.array([r[1][c][n] for r in rows])
            col.append(np.interp(g, gs, vals))
        out.append(1.0 / sum(lag[n] / col[n] for n in range(3)))
    return out


def plot_fastsim(data):
    tables = kalker_tables()
    nu = 0.28
    d = read_csv(data / "fastsim_linear_coefficients.csv")
    # The table interpolation holds for min(a/b, b/a) >= 0.101; below, the model (like CONTACT)
    # switches to the slender-ellipse asymptotes, which this script does not re-implement.
    keep = (d["a_over_b"] >= 0.101) & (d["a_over_b"] <= 1.0 / 0.101)
    d = {k: v[keep] for k, v in d.items()}
    ab = d["a_over_b"]
    fig, axs = plt.subplots(1, 2, figsize=(10, 3.8))
    ax = axs[0]
    names = ["C11", "C22", "C23"]
    for c, key in enumerate(["c11_fastsim", "c22_fastsim", "c23_fastsim"]):
        ax.loglog(ab, d[key], f"C{c}-", lw=1.2, label=f"{names[c]} from FASTSIM forces")
        nodes = [r[0] for r in tables["a<=b"]] + [1.0 / r[0] for r in tables["a>b"]]
        nodes = sorted(set(round(v, 9) for v in nodes))
        ax.loglog(nodes, [kalker_contact_rule(v, nu, tables)[c] for v in nodes], f"C{c}o",
                  ms=3.5, label=f"{names[c]} Kalker table (nu = 0.28)")
    ax.set_xlabel("a/b (a along the rolling direction), 0.101 .. 9.9")
    ax.set_ylabel("creep coefficient")
    ax.set_title("linear regime (creepage 1e-5, no cell slips), 50 x 16 grid")
    ax.legend(ncol=1, fontsize=7)
    ax = axs[1]
    rel = []
    for c, key in enumerate(["c11_fastsim", "c22_fastsim", "c23_fastsim"]):
        ref = np.array([kalker_contact_rule(v, nu, tables)[c] for v in ab])
        r = 100.0 * (d[key] / ref - 1.0)
        rel.append(np.max(np.abs(r)))
        ax.semilogx(ab, r, f"C{c}-", label=names[c])
    ax.axhline(0.5, ls="--", c="k", lw=0.8)
    ax.axhline(-0.5, ls="--", c="k", lw=0.8, label="test tolerance 0.5 %")
    ax.set_xlabel("a/b")
    ax.set_ylabel("FASTSIM / Kalker - 1 (%)")
    ax.set_title("relative difference")
    ax.legend()
    fig.tight_layout()
    save(fig, "fastsim_kalker_linear.png")
    print("  FASTSIM vs Kalker table (this script's interpolation), max |rel| % C11/C22/C23:",
          ", ".join(f"{v:.3f}" for v in rel))

    cc = read_csv(data / "fastsim_creep_curves.csv")
    fig, axs = plt.subplots(1, 2, figsize=(10, 3.8), sharey=True)
    for ax, case, comp, title in ((axs[0], "long", "fx_over_mun", "longitudinal creepage only"),
                                  (axs[1], "lat", "fy_over_mun", "lateral creepage only")):
        for i, r in enumerate([0.5, 1.0, 2.0]):
            sel = (cc["case"] == case) & (cc["a_over_b"] == r)
            x = cc["creepage"][sel]
            ax.semilogx(x, cc[comp][sel], f"C{i}-", label=f"FASTSIM, a/b = {r}")
            ax.semilogx(x, np.minimum(cc["kalker_linear_over_mun"][sel], 1.2), f"C{i}:", lw=1)
        ax.axhline(1.0, c="k", lw=0.8)
        ax.set_xlabel("creepage")
        ax.set_title(title)
        ax.set_ylim(0, 1.2)
    axs[0].set_ylabel("|creep force| / (mu N)")
    axs[0].plot([], [], "k:", lw=1, label="Kalker linear theory")
    axs[0].legend(loc="upper left")
    fig.suptitle("FASTSIM creep-force curves (N = 100 kN, mu = 0.3, a b = 25 mm2): linear "
                 "theory at small creepage, saturation at mu N")
    fig.tight_layout()
    save(fig, "fastsim_creep_curves.png")


# ---------------------------------------------------------------------------------------------
# Track
# ---------------------------------------------------------------------------------------------

def timoshenko_ss(k, span, e, g, rho, m_r, inertia, kappa):
    """Both circular frequencies of mode k of a simply supported Timoshenko beam: roots of
    rho A rho I w^4 - w^2 [rho A (EI l^2 + kGA) + rho I kGA l^2] + kGA EI l^4 = 0."""
    lam = k * math.pi / span
    area = m_r / rho
    kga = kappa * g * area
    ri = rho * inertia
    ei = e * inertia
    a = m_r * ri
    b = -(m_r * (ei * lam ** 2 + kga) + ri * kga * lam ** 2)
    c = kga * ei * lam ** 4
    disc = math.sqrt(b * b - 4 * a * c)
    w2_hi = (-b + disc) / (2 * a)
    w2_lo = c / (a * w2_hi)  # product of the roots: no cancellation for the lower root
    return math.sqrt(w2_lo), math.sqrt(w2_hi)


def plot_track(data):
    p = read_csv(data / "track_parameters.csv")
    par = {k: float(v[0]) for k, v in p.items()}
    l_r, e, rho, m_r = par["window_length_m"], par["e_pa"], par["rho"], par["m_r"]
    g = e / (2.0 * (1.0 + par["nu"]))
    modes = read_csv(data / "timoshenko_modes.csv")
    fig, axs = plt.subplots(1, 2, figsize=(10, 3.9))
    worst = {}
    for fam, inertia, kappa, col in (("lateral", par["i_z"], par["kappa_y"], "C0"),
                                     ("vertical", par["i_y"], par["kappa_z"], "C1")):
        sel = modes["family"] == fam
        k = modes["k"][sel].astype(int)
        lo, hi = modes["omega_lower_rad_s"][sel], modes["omega_upper_rad_s"][sel]
        ref = np.array([timoshenko_ss(kk, l_r, e, g, rho, m_r, inertia, kappa) for kk in k])
        axs[0].semilogy(k, lo / (2 * math.pi), col + "-", label=f"{fam}, bending branch (model)")
        axs[0].semilogy(k, hi / (2 * math.pi), col + "--", label=f"{fam}, shear branch (model)")
        axs[0].semilogy(k[::5], ref[::5, 0] / (2 * math.pi), col + "o", ms=3.5, mfc="none")
        axs[0].semilogy(k[::5], ref[::5, 1] / (2 * math.pi), col + "s", ms=3.5, mfc="none")
        err = np.maximum(np.abs(lo / ref[:, 0] - 1), np.abs(hi / ref[:, 1] - 1))
        worst[fam] = err.max()
        axs[1].semilogy(k, np.maximum(err, 1e-17), col + ".-", ms=3, label=fam)
    sel = modes["family"] == "torsion"
    k = modes["k"][sel].astype(int)
    w_t = k * math.pi / l_r * math.sqrt(par["gk"] / (rho * par["i_r0"]))
    axs[0].semilogy(k, modes["omega_lower_rad_s"][sel] / (2 * math.pi), "C2-", label="torsion (model)")
    axs[0].semilogy(k[::5], w_t[::5] / (2 * math.pi), "C2^", ms=3.5, mfc="none")
    err_t = np.abs(modes["omega_lower_rad_s"][sel] / w_t - 1)
    worst["torsion"] = err_t.max()
    axs[1].semilogy(k, np.maximum(err_t, 1e-17), "C2.-", ms=3, label="torsion")
    axs[0].plot([], [], "ko", mfc="none", ms=3.5, label="closed form (markers)")
    axs[0].set_xlabel("mode number k")
    axs[0].set_ylabel("natural frequency (Hz)")
    axs[0].set_title(f"unsupported rail, simply supported over the {l_r:.0f} m window")
    axs[0].legend(fontsize=7, ncol=2)
    axs[1].set_xlabel("mode number k")
    axs[1].set_ylabel("|model / closed form - 1| (both branches)")
    axs[1].set_title("relative difference, model against the closed form")
    axs[1].legend()
    fig.tight_layout()
    save(fig, "timoshenko_frequencies.png")
    print("  Timoshenko: worst relative difference", {k: f"{v:.2e}" for k, v in worst.items()})

    r = read_csv(data / "track_receptance.csv")
    f = r["frequency_hz"]
    # Winkler beam static receptance (fastener, ballast, subgrade in series per rail seat)
    t = math.tan(math.radians(35.0))
    l_e, l_b, h_b, e_b, e_f = 0.95, 0.273, 0.45, 1.1e8, 9.0e7
    k_b = 2 * (l_e - l_b) * t * e_b / math.log(l_e * (l_b + 2 * h_b * t) / (l_b * (l_e + 2 * h_b * t)))
    k_f = e_f * (l_e + 2 * h_b * t) * (l_b + 2 * h_b * t)
    k_s = 1.0 / (1.0 / par["k_pv"] + 1.0 / k_b + 1.0 / k_f)
    kw = k_s / par["l_s_m"]
    beta = (kw / (4 * e * par["i_y"])) ** 0.25
    static = beta / (2 * kw)
    f_pp = timoshenko_ss(1, par["l_s_m"], e, g, rho, m_r, par["i_y"], par["kappa_z"])[0] / (2 * math.pi)
    low = f < 400
    i_res = np.argmax(np.where(low, r["receptance_midspan_m_per_n"], 0))
    hi = f > 400
    ratio = r["receptance_midspan_m_per_n"] / r["receptance_sleeper_m_per_n"]
    i_pp = np.argmax(np.where(hi, ratio, 0))
    fig, ax = plt.subplots(figsize=(7.5, 4.3))
    ax.loglog(f, r["receptance_sleeper_m_per_n"], "C0-", label="above a sleeper")
    ax.loglog(f, r["receptance_midspan_m_per_n"], "C1-", label="midspan between sleepers")
    ax.axhline(static, c="0.4", ls=":", lw=1, label=f"Winkler beam, static: {static:.2e} m/N")
    ax.axvline(f_pp, c="k", ls="--", lw=0.8,
               label=f"Timoshenko beam of span l_s (pinned-pinned): {f_pp:.0f} Hz")
    ax.plot(f[i_res], r["receptance_midspan_m_per_n"][i_res], "kv", ms=6,
            label=f"track resonance (model): {f[i_res]:.0f} Hz")
    ax.plot(f[i_pp], r["receptance_midspan_m_per_n"][i_pp], "k^", ms=6,
            label=f"largest midspan/sleeper ratio (model): {f[i_pp]:.0f} Hz")
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("vertical rail receptance (m/N)")
    ax.set_title("Flexible track (default parameters): harmonic point load on both rails")
    ax.legend(fontsize=7)
    fig.tight_layout()
    save(fig, "track_receptance.png")
    print(f"  receptance: track resonance {f[i_res]:.1f} Hz, pinned-pinned (ratio max) "
          f"{f[i_pp]:.1f} Hz vs Timoshenko {f_pp:.1f} Hz, Winkler static {static:.3e} m/N, "
          f"model 20 Hz midspan {r['receptance_midspan_m_per_n'][0]:.3e} m/N")


# ---------------------------------------------------------------------------------------------
# Zhai
# ---------------------------------------------------------------------------------------------

def zhai_spectral_radius(w, psi=0.5, phi=0.5):
    m = np.array([[1 - (0.5 + psi) * w * w, 1.0, -psi],
                  [-(1 + phi) * w * w, 1.0, -phi],
                  [-w * w, 0.0, 0.0]])
    return max(abs(np.linalg.eigvals(m)))


def plot_zhai(data):
    d = read_csv(data / "zhai_convergence.csv")
    fig, axs = plt.subplots(1, 2, figsize=(10, 3.8))
    ax = axs[0]
    ax.loglog(d["h_s"], d["error_x"], "C0o-", label="displacement error")
    ax.loglog(d["h_s"], d["error_v"], "C1s-", label="velocity error / omega")
    h0 = d["h_s"][-1]
    ax.loglog(d["h_s"], d["error_v"][-1] * (d["h_s"] / h0) ** 2, "k:", label="slope 2")
    ax.set_xlabel("step h (s)")
    ax.set_ylabel("error at t = 1.3 s")
    ax.set_title("x'' = -(2 pi)^2 x, x(0) = 1: error against cos(2 pi t)")
    ax.legend()
    ax = axs[1]
    w = np.linspace(0.01, 2.6, 400)
    ax.plot(w, [zhai_spectral_radius(x) for x in w], "C0-", label="psi = phi = 1/2")
    ax.plot(w, [zhai_spectral_radius(x, 0.0, 0.0) for x in w], "C3--", label="psi = phi = 0 (start step)")
    ax.axvline(2.0, c="k", ls=":", lw=1, label="published limit omega h = 2")
    ax.set_ylim(0.9, 1.6)
    ax.set_xlabel("omega h")
    ax.set_ylabel("spectral radius of the amplification matrix")
    ax.set_title("stability of Zhai's method, undamped oscillator")
    ax.legend()
    fig.tight_layout()
    save(fig, "zhai_convergence.png")
    r = d["error_x"][:-1] / d["error_x"][1:]
    print("  Zhai: displacement error ratio per halving", ", ".join(f"{v:.3f}" for v in r))


# ---------------------------------------------------------------------------------------------
# Coupled runs
# ---------------------------------------------------------------------------------------------

STEPS = [1e-4, 5e-5, 2.5e-5, 1.25e-5]


def moving_mean(a, w):
    """Centred moving mean over w samples, truncated at the ends (as tests/simulation.rs)."""
    out = np.empty(len(a))
    for i in range(len(a)):
        lo, hi = max(0, i - w // 2), min(len(a), i + w // 2 + 1)
        out[i] = a[lo:hi].mean()
    return out


def rust_exp(x):
    """Rust's `{:.3e}` of x (no zero padding of the exponent): 1.000e-4."""
    m, e = f"{x:.3e}".split("e")
    return f"{m}e{int(e)}"


def plot_coupled(data):
    runs = {}
    for h in STEPS:
        p = data / f"r300_step_h{rust_exp(h)}.csv"
        if p.exists():
            runs[h] = read_csv(p)
    if runs:
        fig, axs = plt.subplots(4, 2, figsize=(11, 11.5), sharex="col",
                                gridspec_kw={"width_ratios": [3, 1]})
        colors = {1e-4: "0.75", 5e-5: "C0", 2.5e-5: "C1", 1.25e-5: "k"}
        widths = {1e-4: 0.6, 5e-5: 0.9, 2.5e-5: 0.9, 1.25e-5: 0.7}
        zoom = (100.0, 102.0)
        for h, r in sorted(runs.items(), reverse=True):
            x = r["position_m"]
            lab = f"h = {h:.3g} s"
            z = (x >= zoom[0]) & (x <= zoom[1])
            for col, sel in ((0, slice(None)), (1, z)):
                kw = dict(color=colors.get(h, "C3"), lw=widths.get(h, 0.8), label=lab)
                axs[0, col].plot(x[sel], r["ws1_left_P_N"][sel] / 1e3, **kw)
                axs[1, col].plot(x[sel], r["ws1_left_Q_N"][sel] / 1e3, **kw)
                axs[2, col].plot(x[sel], r["ws1_y_m"][sel] * 1e3, **kw)
        if 1.25e-5 in runs:
            ref = runs[1.25e-5]
            for h in (5e-5, 2.5e-5):
                if h not in runs:
                    continue
                r = runs[h]
                x = ref["position_m"]
                z = (x >= zoom[0]) & (x <= zoom[1])
                d = (r["ws1_left_P_N"] - ref["ws1_left_P_N"]) / 1e3
                for col, sel in ((0, slice(None)), (1, z)):
                    axs[3, col].plot(x[sel], d[sel], color=colors[h], lw=0.8,
                                     label=f"h = {h:.3g} s")
            axs[3, 0].legend(loc="upper left")
        axs[0, 0].set_ylabel("P, leading outer wheel (kN)")
        axs[1, 0].set_ylabel("Q, leading outer wheel (kN)")
        axs[2, 0].set_ylabel("wheelset 1 lateral y (mm)")
        axs[3, 0].set_ylabel("P - P(h = 1.25e-5 s) (kN)")
        axs[3, 0].set_xlabel("position of the car body centre (m); the leading wheelset "
                             "enters the arc at 34.1 m")
        axs[3, 1].set_xlabel(f"zoom {zoom[0]:.0f} .. {zoom[1]:.0f} m")
        axs[0, 0].legend(ncol=4, loc="upper left")
        fig.suptitle("Step convergence: R300, 142 mm, 60 km/h, flexible track, irregularities, "
                     "new S1002 profiles")
        fig.tight_layout()
        save(fig, "r300_step_convergence.png")
        # statistics on the arc after the car body has travelled 20 m into it
        rows = []
        for h, r in sorted(runs.items(), reverse=True):
            on = r["position_m"] > 60.0
            rows.append((h, r["ws1_left_P_N"][on].min(), r["ws1_left_P_N"][on].max(),
                         r["ws1_left_Q_N"][on].max(), r["ws1_left_Q_N"][on].mean(),
                         r["ws1_y_m"][on].mean()))
        print("  R300 step convergence (position > 60 m): h, P min, P max, Q max, Q mean (kN), "
              "y mean (mm)")
        for h, pmin, pmax, qmax, qmean, ym in rows:
            print(f"    {h:.3g}: {pmin / 1e3:.2f} {pmax / 1e3:.2f} {qmax / 1e3:.2f} "
                  f"{qmean / 1e3:.3f} {ym * 1e3:.3f}")
        if 1.25e-5 in runs:
            ref = runs[1.25e-5]
            on = ref["position_m"] > 60.0
            for h, r in sorted(runs.items(), reverse=True):
                if h == 1.25e-5:
                    continue
                dp = np.abs(r["ws1_left_P_N"][on] - ref["ws1_left_P_N"][on])
                dq = np.abs(r["ws1_left_Q_N"][on] - ref["ws1_left_Q_N"][on])
                dy = np.abs(r["ws1_y_m"][on] - ref["ws1_y_m"][on])
                print(f"    {h:.3g} against 1.25e-5: max |dP| {dp.max() / 1e3:.3f} kN, "
                      f"max |dQ| {dq.max() / 1e3:.3f} kN, max |dy| {dy.max() * 1e3:.4f} mm")
        with open(data / "r300_step_summary.csv", "w") as fh:
            fh.write("h_s,P_min_N,P_max_N,Q_max_N,Q_mean_N,y_mean_m\n")
            for row in rows:
                fh.write(",".join(f"{v:.6g}" for v in row) + "\n")

    p = data / "r300_wear_distribution.csv"
    if p.exists():
        w = read_csv(p)
        fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True,
                                     gridspec_kw={"height_ratios": [1, 2]})
        a1.plot(w["s_w_mm"], w["profile_r_mm"], "k-")
        a1.set_ylabel("S1002 radius - r0 (mm)")
        a1.set_title("wheel profile (tread left, flange right)")
        for key, lab, st in (("ws1_left_depth_um", "wheelset 1, left (outer)", "C3-"),
                             ("ws1_right_depth_um", "wheelset 1, right (inner)", "C0-"),
                             ("ws3_left_depth_um", "wheelset 3, left (outer)", "C3--"),
                             ("ws3_right_depth_um", "wheelset 3, right (inner)", "C0--")):
            a2.plot(w["s_w_mm"], w[key] * 1e3, st, label=lab)
        a2.set_xlabel("wheel profile coordinate s_w (mm, + towards the flange)")
        a2.set_ylabel("accumulated wear depth (nm)")
        a2.set_title("after 8 s (133 m of travel, the leading wheelset's last 99 m on the R300 arc), "
                     "mileage factor 1", fontsize=9)
        a2.legend()
        for key in ("ws1_left_depth_um", "ws1_right_depth_um"):
            d = w[key]
            k = int(np.argmax(d))
            print(f"  wear {key}: peak {d[k] * 1e3:.0f} nm at s_w = {w['s_w_mm'][k]:.0f} mm, "
                  f"centroid {np.sum(w['s_w_mm'] * d) / np.sum(d):.1f} mm")
        fig.tight_layout()
        save(fig, "r300_wear_distribution.png")

    st = {}
    for key in ("rigid", "x1", "x10"):
        p = data / f"stiff_track_{key}.csv"
        if p.exists():
            st[key] = read_csv(p)
    if len(st) == 3:
        fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
        labels = {"rigid": "rigid track", "x1": "flexible, default supports",
                  "x10": "flexible, every support stiffness x10"}
        styles = {"rigid": "k-", "x1": "C0-", "x10": "C1-"}
        for key in ("x1", "x10", "rigid"):
            r = st[key]
            a1.plot(r["time_s"], r["ws1_y_m"] * 1e3, styles[key], lw=0.9, label=labels[key])
            pl = moving_mean(r["ws1_left_P_N"], 25)
            a2.plot(r["time_s"], pl / 1e3, styles[key], lw=0.9, label=labels[key])
        a1.set_ylabel("wheelset 1 lateral y (mm)")
        a2.set_ylabel("P leading left wheel,\n25 ms moving mean (kN)")
        a2.set_xlabel("time (s)")
        a1.legend()
        skip = 300

        def rms(a, b):
            return float(np.sqrt(np.mean((a[skip:] - b[skip:]) ** 2)))

        for key in ("x1", "x10"):
            lp = moving_mean(st[key]["ws1_left_P_N"], 25)
            lr = moving_mean(st["rigid"]["ws1_left_P_N"], 25)
            print(f"  stiff track {key}: rms difference to rigid, y "
                  f"{rms(st[key]['ws1_y_m'], st['rigid']['ws1_y_m']) * 1e3:.4f} mm, "
                  f"P (25 ms mean) {rms(lp, lr):.0f} N")
        fig.suptitle("Tangent track, 60 km/h, irregularities: a stiffer flexible track approaches "
                     "the rigid track")
        fig.tight_layout()
        save(fig, "stiff_track_convergence.png")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", default=",".join(GROUPS),
                    help=f"comma-separated groups among {','.join(GROUPS)}")
    ap.add_argument("--skip-rust", action="store_true", help="plot the existing CSV data only")
    ap.add_argument("--data", default=str(ROOT / "target" / "figure_data"),
                    help="folder of the CSV data (FIGURE_DATA_DIR)")
    a = ap.parse_args()
    groups = [g for g in a.only.split(",") if g]
    for g in groups:
        if g not in GROUPS:
            sys.exit(f"unknown group {g}; groups: {','.join(GROUPS)}")
    data = pathlib.Path(a.data).resolve()
    data.mkdir(parents=True, exist_ok=True)
    FIG.mkdir(parents=True, exist_ok=True)
    if not a.skip_rust:
        run_rust(groups, data)
    if "contact" in groups:
        plot_en15302(data)
        plot_default_pair(data)
        plot_fastsim(data)
    if "zhai" in groups:
        plot_zhai(data)
    if "track" in groups:
        plot_track(data)
    if "coupled" in groups:
        plot_coupled(data)


if __name__ == "__main__":
    main()
