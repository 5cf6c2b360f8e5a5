"""Plot and check the vertical track receptance written by the Rust test.

The Rust test ``receptance_track_and_pinned_pinned_resonances`` (tests/track_flexible.rs)
drives the flexible track (default parameters, 40 m window, exact modal integrator) with a
harmonic vertical point load on both rails, once above a sleeper and once at midspan between
two sleepers, and writes the steady-state receptance amplitudes (m/N) to
``target/validation/track_receptance.csv``. This test saves the plot
``target/validation/track_receptance.png`` and checks, independently of the Rust code:

- the track resonance (largest receptance below 400 Hz) lies between 20 and 150 Hz
  (docs/validation.md: "tens of Hz to about 150 Hz");
- the pinned-pinned resonance: the frequency (above 400 Hz) of the largest ratio of midspan to
  above-sleeper receptance lies within 15 % of the first natural frequency of a simply
  supported Timoshenko beam of span l_s (wavelength 2 l_s), computed here from the
  closed-form frequency equation with the spec's rail data; the midspan receptance has a local
  maximum there and exceeds the one above the sleeper at least twofold.

It skips only when the CSV is absent (``cargo test --release --test track_flexible`` writes it).
"""

import csv
import math
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
CSV = ROOT / "target" / "validation" / "track_receptance.csv"
PNG = ROOT / "target" / "validation" / "track_receptance.png"

# docs/track.md, Table 2 (vertical bending).
E = 2.059e11
G = E / (2.0 * 1.3)
RHO = 7860.0
M_R = 60.64
I_Y = 3.217e-5
KAPPA_Z = 0.5329
L_S = 0.545


def timoshenko_ss_frequency_hz(span):
    """Lower root of rho A rho I w^4 - w^2 [rho A (EI l^2 + kGA) + rho I kGA l^2] + kGA EI l^4."""
    lam = math.pi / span
    area = M_R / RHO
    kga = KAPPA_Z * G * area
    ri = RHO * I_Y
    ei = E * I_Y
    a = M_R * ri
    b = -(M_R * (ei * lam**2 + kga) + ri * kga * lam**2)
    c = kga * ei * lam**4
    w2 = (-b - math.sqrt(b * b - 4 * a * c)) / (2 * a)
    return math.sqrt(w2) / (2 * math.pi)


def load():
    if not CSV.exists():
        pytest.skip(f"{CSV} missing: run `cargo test --release --test track_flexible` first")
    rows = []
    with CSV.open() as f:
        for r in csv.DictReader(f):
            rows.append(
                (
                    float(r["frequency_hz"]),
                    float(r["receptance_sleeper_m_per_n"]),
                    float(r["receptance_midspan_m_per_n"]),
                )
            )
    assert len(rows) > 20
    return rows


def test_track_receptance_resonances_and_plot():
    rows = load()
    f_pp = timoshenko_ss_frequency_hz(L_S)
    low = max((r for r in rows if r[0] < 400.0), key=lambda r: r[2])
    high = max((r for r in rows if r[0] > 400.0), key=lambda r: r[2] / r[1])
    i = rows.index(high)
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(7, 4.5))
        ax.loglog([r[0] for r in rows], [r[1] for r in rows], label="above sleeper")
        ax.loglog([r[0] for r in rows], [r[2] for r in rows], label="midspan")
        ax.axvline(f_pp, ls="--", c="k", lw=0.8, label=f"Timoshenko span l_s: {f_pp:.0f} Hz")
        ax.set_xlabel("frequency (Hz)")
        ax.set_ylabel("vertical receptance (m/N)")
        ax.set_title("Flexible track, harmonic point load on both rails")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
        fig.tight_layout()
        fig.savefig(PNG, dpi=120)
        plt.close(fig)
        assert PNG.exists()
    except ImportError:
        pytest.fail("matplotlib is required to save the receptance plot")
    assert 20.0 < low[0] < 150.0, f"track resonance at {low[0]} Hz"
    assert abs(high[0] / f_pp - 1.0) < 0.15, f"pinned-pinned {high[0]} Hz vs {f_pp:.1f} Hz"
    assert rows[i - 1][2] < high[2] > rows[i + 1][2], "no midspan peak at pinned-pinned"
    assert high[2] / high[1] > 2.0, "midspan/sleeper receptance ratio at pinned-pinned"
