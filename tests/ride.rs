//! Sperling ride index against closed forms for on-bin sinusoids (no spectral leakage); the
//! whole record of any length is analysed.

use locotrackwear::ride::{sperling_index, RideDirection};

/// 4096 samples at dt = 5/1024 s: a 20 s window, bin width 0.05 Hz, Nyquist 102.4 Hz.
const N: usize = 4096;
const DT: f64 = 5.0 / 1024.0;

fn sines(n: usize, parts: &[(f64, f64, f64)]) -> Vec<f64> {
    (0..n)
        .map(|i| {
            let t = i as f64 * DT;
            parts
                .iter()
                .map(|&(a, f, ph)| a * (2.0 * std::f64::consts::PI * f * t + ph).sin())
                .sum()
        })
        .collect()
}

/// Closed form for one sinusoid of amplitude `a` (m/s^2) at `f` Hz with correction factor `ff`.
fn expected(a: f64, f: f64, ff: f64) -> f64 {
    0.896 * ((100.0 * a).powi(3) * ff / f).powf(0.1)
}

fn assert_rel(got: f64, want: f64, tol: f64) {
    let rel = (got - want).abs() / want.abs();
    assert!(rel <= tol, "got {got}, want {want}, rel err {rel:e}");
}

#[test]
fn single_sinusoids_match_closed_form() {
    // (direction, amplitude m/s^2, frequency Hz, F(f) evaluated by hand)
    let cases = [
        (RideDirection::Vertical, 0.3, 2.0, 0.325 * 4.0),
        (RideDirection::Vertical, 0.5, 10.0, 400.0 / 100.0),
        (RideDirection::Vertical, 0.2, 30.0, 1.0),
        (RideDirection::Lateral, 0.4, 3.0, 0.8 * 9.0),
        (RideDirection::Lateral, 0.25, 15.0, 650.0 / 225.0),
    ];
    for (dir, a, f, ff) in cases {
        let acc = sines(N, &[(a, f, 0.7)]);
        let w = sperling_index(&acc, DT, dir).unwrap();
        assert_rel(w, expected(a, f, ff), 1e-9);
    }
}

#[test]
fn two_sinusoids_combine_as_tenth_power_sum() {
    let (a1, f1) = (0.3, 2.0);
    let (a2, f2) = (0.5, 10.0);
    let acc = sines(N, &[(a1, f1, 0.1), (a2, f2, 1.3)]);
    let w = sperling_index(&acc, DT, RideDirection::Vertical).unwrap();
    let w1 = expected(a1, f1, 0.325 * 4.0);
    let w2 = expected(a2, f2, 400.0 / 100.0);
    assert_rel(w, (w1.powi(10) + w2.powi(10)).powf(0.1), 1e-9);
}

#[test]
fn band_below_half_hertz_is_excluded() {
    // 0.3 Hz is bin 6 of the 20 s window; it lies below the 0.5 Hz lower band limit. W is zero
    // up to round-off: in-band bins hold only FFT round-off (~1e-13 cm/s^2), which the 1/10 power
    // lifts to W ~ 1e-4 (observed 6.3e-5), against W ~ 3.4 for the same sinusoid at 2 Hz.
    let acc = sines(N, &[(1.0, 0.3, 0.0)]);
    let w = sperling_index(&acc, DT, RideDirection::Vertical).unwrap();
    assert!(w < 1e-3, "W = {w}");
    let w = sperling_index(&acc, DT, RideDirection::Lateral).unwrap();
    assert!(w < 1e-3, "W = {w}");
}

#[test]
fn doubling_amplitude_scales_by_two_to_three_tenths() {
    for (dir, f) in [
        (RideDirection::Vertical, 4.0),
        (RideDirection::Lateral, 8.0),
    ] {
        let w1 = sperling_index(&sines(N, &[(0.2, f, 0.0)]), DT, dir).unwrap();
        let w2 = sperling_index(&sines(N, &[(0.4, f, 0.0)]), DT, dir).unwrap();
        assert_rel(w2 / w1, 2f64.powf(0.3), 1e-9);
    }
}

#[test]
fn mean_is_removed_and_the_whole_record_analysed() {
    let base = sines(N, &[(0.3, 2.0, 0.0)]);
    let w0 = sperling_index(&base, DT, RideDirection::Vertical).unwrap();
    // Constant offset: removed with the mean.
    let offset: Vec<f64> = base.iter().map(|a| a + 9.81).collect();
    let w1 = sperling_index(&offset, DT, RideDirection::Vertical).unwrap();
    assert_rel(w1, w0, 1e-9);
    // 1024 extra samples (25 s, not a power of two): the whole record is analysed; 2 Hz is
    // on bin 50 of it, so the closed form holds again.
    let longer = sines(N + 1024, &[(0.3, 2.0, 0.0)]);
    let w2 = sperling_index(&longer, DT, RideDirection::Vertical).unwrap();
    assert_rel(w2, w0, 1e-9);
    // 1000 extra samples of a different signal change the index (they used to be ignored).
    let mut changed = base.clone();
    changed.extend(sines(1000, &[(3.0, 10.0, 0.0)]));
    let w3 = sperling_index(&changed, DT, RideDirection::Vertical).unwrap();
    assert!(w3 > 1.1 * w0, "{w3} vs {w0}");
}

#[test]
fn invalid_input_is_rejected() {
    let good = sines(N, &[(0.3, 2.0, 0.0)]);
    let v = RideDirection::Vertical;
    assert!(sperling_index(&[], DT, v).is_err());
    let mut nan = good.clone();
    nan[100] = f64::NAN;
    assert!(sperling_index(&nan, DT, v).is_err());
    let mut inf = good.clone();
    inf[N - 1] = f64::INFINITY;
    assert!(sperling_index(&inf, DT, v).is_err());
    for dt in [0.0, -DT, f64::NAN, f64::INFINITY] {
        assert!(sperling_index(&good, dt, v).is_err(), "dt = {dt}");
    }
    // Fewer than 64 samples, and 64 samples spanning less than 2 s.
    assert!(sperling_index(&good[..63], 1.0, v).is_err());
    assert!(sperling_index(&good[..64], 0.01, v).is_err());
    // 64 samples over 2.56 s is accepted.
    assert!(sperling_index(&good[..64], 0.04, v).is_ok());
}
