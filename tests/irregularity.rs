//! Random track irregularity acceptance tests (`docs/track.md`,
//! "Irregularities").
//!
//! - The sampled tracks' spectra match the target PSDs: the variance in octave bands, estimated
//!   from a Hann-windowed periodogram (FFT written in this file) of 1638.4 m records averaged
//!   over 32 seeds, is compared with the integral of the target PSD over the band (written here
//!   from the data file's formulas and coefficients, independently of the library). Tolerance
//!   20 % per band. Expected scatter of the 32-seed average: a band of B periodogram bins has
//!   about 2 B x 0.6 (Hann overlap) degrees of freedom per record, so the relative standard
//!   deviation is sqrt(2 / (32 * 1.2 B)), 3.5 % for the narrowest (48-bin) octave, 20 % = 5 sigma.
//!   Each test uses its own seeds.
//!   Done for the Chinese trunk-line spectrum (four rail channels) and FRA class 6 and class 4
//!   (vertical, cross-level, alignment, gauge reconstructed from the rails).
//! - The table with Hermite interpolation equals the direct harmonic sum.
//! - Same seed: bit-identical; different seed: different; scale scales; disabled: zero.

// Channel loops index several parallel arrays by the channel number; iterators would obscure that.
#![allow(clippy::needless_range_loop)]

use locotrackwear::params::IrregularityParams;
use locotrackwear::track::irregularity::{Irregularity, IrregularitySample};
use std::f64::consts::PI;

/// Record length (m): 16384 samples at 0.1 m.
const RECORD: f64 = 1638.4;
const DX: f64 = 0.1;
const SEEDS: i32 = 32;
const BAND_TOL: f64 = 0.20;

/// Chinese trunk line (data file): A..G for left/right vertical, left/right alignment,
/// S in mm^2/(cycle/m), f in cycle/m.
fn chinese_target(c: usize, f: f64) -> f64 {
    let t = [
        [0.1270, -2.1531, 1.5503, 4.9835, 1.3891, -0.0327, 0.0018],
        [0.3326, -1.3757, 0.5497, 2.4907, 0.4057, 0.0858, -0.0014],
        [0.0627, -1.1840, 0.6773, 2.1237, -0.0847, 0.0340, -0.0005],
        [0.1595, -1.3853, 0.6671, 2.3331, 0.2561, 0.0928, -0.0016],
    ][c];
    let s_mm2 = t[0] * (f * f + t[1] * f + t[2])
        / (f.powi(4) + t[3] * f.powi(3) + t[4] * f * f + t[5] * f + t[6]);
    s_mm2 * 1e-6 // m^2/(cycle/m)
}

/// FRA (data file), S per cycle/m in m^2: S_Omega (cm^2/(rad/m)) * 1e-4 * 2 pi.
/// c: 0 vertical, 1 cross-level, 2 alignment, 3 gauge.
fn fra_target(class: usize, c: usize, f: f64) -> f64 {
    let t = [
        [1.2107, 3.3634, 0.6046, 0.8245],
        [1.0181, 1.2107, 0.9308, 0.8245],
        [0.6816, 0.4128, 0.8520, 0.8245],
        [0.5376, 0.3027, 1.1312, 0.8245],
        [0.2095, 0.0762, 0.8209, 0.8245],
        [0.0339, 0.0339, 0.4380, 0.8245],
    ][class - 1];
    let (av, aa, os, oc) = (t[0], t[1], t[2], t[3]);
    let k = 0.25;
    let om = 2.0 * PI * f;
    let o2 = om * om;
    let s = match c {
        0 => k * av * oc * oc / (o2 * (o2 + oc * oc)),
        2 => k * aa * oc * oc / (o2 * (o2 + oc * oc)),
        _ => 4.0 * k * av * oc * oc / ((o2 + oc * oc) * (o2 + os * os)),
    };
    s * 1e-4 * 2.0 * PI
}

/// Integral of a PSD over [f0, f1] (Simpson, 2000 panels on a log scale).
fn band_integral(s: &dyn Fn(f64) -> f64, f0: f64, f1: f64) -> f64 {
    let n = 2000;
    let (l0, l1) = (f0.ln(), f1.ln());
    let hstep = (l1 - l0) / n as f64;
    let g = |u: f64| {
        let f = u.exp();
        s(f) * f
    };
    let mut sum = g(l0) + g(l1);
    for i in 1..n {
        let u = l0 + i as f64 * hstep;
        sum += if i % 2 == 1 { 4.0 } else { 2.0 } * g(u);
    }
    sum * hstep / 3.0
}

/// In-place radix-2 FFT, `X_k = sum_j x_j e^{-2 pi i j k / n}` (test-local, n a power of 2).
fn fft(re: &mut [f64], im: &mut [f64]) {
    let n = re.len();
    assert!(n.is_power_of_two());
    let bits = n.trailing_zeros();
    for i in 0..n {
        let j = i.reverse_bits() >> (usize::BITS - bits);
        if j > i {
            re.swap(i, j);
            im.swap(i, j);
        }
    }
    let mut len = 2;
    while len <= n {
        for start in (0..n).step_by(len) {
            for k in 0..len / 2 {
                let ang = -2.0 * PI * k as f64 / len as f64;
                let (wr, wi) = (ang.cos(), ang.sin());
                let (a, b) = (start + k, start + k + len / 2);
                let xr = re[b] * wr - im[b] * wi;
                let xi = re[b] * wi + im[b] * wr;
                re[b] = re[a] - xr;
                im[b] = im[a] - xi;
                re[a] += xr;
                im[a] += xi;
            }
        }
        len *= 2;
    }
}

/// One-sided Hann-windowed periodogram (m^2/(cycle/m)) of `x` at bins k = 0..=kmax,
/// f_k = k / (N dx): `S_k = 2 dx |X_k|^2 / sum w^2`.
fn periodogram(x: &[f64], dx: f64, kmax: usize) -> Vec<f64> {
    let n = x.len();
    let w: Vec<f64> = (0..n)
        .map(|j| 0.5 - 0.5 * (2.0 * PI * j as f64 / n as f64).cos())
        .collect();
    let sw2: f64 = w.iter().map(|v| v * v).sum();
    let mut re: Vec<f64> = x.iter().zip(&w).map(|(a, b)| a * b).collect();
    let mut im = vec![0.0; n];
    fft(&mut re, &mut im);
    (0..=kmax)
        .map(|k| 2.0 * dx * (re[k] * re[k] + im[k] * im[k]) / sw2)
        .collect()
}

fn sample(irr: &Irregularity, start: f64) -> Vec<IrregularitySample> {
    let n = (RECORD / DX).round() as usize;
    (0..n).map(|j| irr.at(start + j as f64 * DX)).collect()
}

/// Octave bands in wavelength between lam_min and lam_max, kept inside the generated band.
fn octave_bands(lam_min: f64, lam_max: f64) -> Vec<(f64, f64)> {
    let mut bands = Vec::new();
    let mut lo = lam_min * 1.05;
    while lo * 2.0 <= lam_max * 0.95 {
        bands.push((lo, lo * 2.0));
        lo *= 2.0;
    }
    bands
}

/// Average periodogram over the seeds for each derived channel, compared with the target in
/// octave bands. `channels` maps a sample to the 4 channels; `target(c, f)` in m^2/(cycle/m).
fn check_spectrum(
    base: IrregularityParams,
    first_seed: i32,
    channels: &dyn Fn(&IrregularitySample) -> [f64; 4],
    target: &dyn Fn(usize, f64) -> f64,
    names: [&str; 4],
) {
    let n = (RECORD / DX).round() as usize;
    let df = 1.0 / (n as f64 * DX);
    let kmax = (1.05 / df) as usize; // up to 1.05 cycle/m
    let mut avg = vec![vec![0.0; kmax + 1]; 4];
    let mut band = (0.0, 0.0);
    for seed in 0..SEEDS {
        let p = IrregularityParams {
            seed: first_seed + seed,
            ..base.clone()
        };
        let irr = Irregularity::new(&p, -30.0, RECORD + 30.0).unwrap();
        band = irr.wavelength_band();
        let samples = sample(&irr, 0.0);
        for c in 0..4 {
            let x: Vec<f64> = samples.iter().map(|s| channels(s)[c]).collect();
            let pg = periodogram(&x, DX, kmax);
            for k in 0..=kmax {
                avg[c][k] += pg[k] / SEEDS as f64;
            }
        }
    }
    for c in 0..4 {
        let tc = |f: f64| target(c, f);
        for (l0, l1) in octave_bands(band.0, band.1) {
            let (f0, f1) = (1.0 / l1, 1.0 / l0);
            let expected = band_integral(&tc, f0, f1);
            // Periodogram bins whose centre lies in the band.
            let k0 = (f0 / df).ceil() as usize;
            let k1 = (f1 / df).floor() as usize;
            let mut measured: f64 = (k0..=k1).map(|k| avg[c][k] * df).sum();
            // Edge bins carry the fraction of their width inside the band.
            measured += avg[c][k0 - 1] * (k0 as f64 * df - 0.5 * df - f0).max(0.0);
            measured -= avg[c][k0] * (f0 - (k0 as f64 * df - 0.5 * df)).max(0.0);
            measured += avg[c][k1 + 1] * (f1 - (k1 as f64 * df + 0.5 * df)).max(0.0);
            measured -= avg[c][k1] * ((k1 as f64 * df + 0.5 * df) - f1).max(0.0);
            let ratio = measured / expected;
            println!(
                "{:>12} band {l0:6.2}-{l1:6.2} m: measured {:.4e} m^2, target {:.4e} m^2, ratio {ratio:.3}",
                names[c], measured, expected
            );
            assert!(
                (ratio - 1.0).abs() < BAND_TOL,
                "{} band {l0}-{l1} m: ratio {ratio}",
                names[c]
            );
        }
    }
}

#[test]
fn chinese_spectrum_matches_target() {
    let base = IrregularityParams::default(); // spectrum 1, band 1..120 m (used: 1..50 m)
    let irr = Irregularity::new(&base, 0.0, 100.0).unwrap();
    assert_eq!(
        irr.wavelength_band(),
        (1.0, 50.0),
        "Chinese fit restricted to 1..50 m"
    );
    assert!(
        irr.harmonic_count() >= 2000,
        "{} harmonics",
        irr.harmonic_count()
    );
    check_spectrum(
        base,
        1000,
        &|s| [s.left_z, s.right_z, s.left_y, s.right_y],
        &chinese_target,
        ["left z", "right z", "left y", "right y"],
    );
}

#[test]
fn fra_class6_matches_target() {
    let base = IrregularityParams {
        spectrum: 2,
        fra_class: 6,
        ..IrregularityParams::default()
    };
    let irr = Irregularity::new(&base, 0.0, 100.0).unwrap();
    assert_eq!(irr.wavelength_band(), (1.0, 120.0));
    check_spectrum(
        base,
        2000,
        &|s| {
            [
                0.5 * (s.left_z + s.right_z),
                s.left_z - s.right_z,
                0.5 * (s.left_y + s.right_y),
                s.left_y - s.right_y,
            ]
        },
        &|c, f| fra_target(6, c, f),
        ["vertical", "cross-level", "alignment", "gauge"],
    );
}

#[test]
fn fra_class4_matches_target() {
    let base = IrregularityParams {
        spectrum: 2,
        fra_class: 4,
        ..IrregularityParams::default()
    };
    check_spectrum(
        base,
        3000,
        &|s| {
            [
                0.5 * (s.left_z + s.right_z),
                s.left_z - s.right_z,
                0.5 * (s.left_y + s.right_y),
                s.left_y - s.right_y,
            ]
        },
        &|c, f| fra_target(4, c, f),
        ["vertical", "cross-level", "alignment", "gauge"],
    );
}

/// Total variance of each source channel (sum of a_n^2 / 2) equals the integral of the target
/// PSD over the generated band (per-bin Simpson quadrature in the library, log-Simpson
/// here: within 0.1 %).
#[test]
fn total_variance_equals_band_integral() {
    let p = IrregularityParams::default();
    let irr = Irregularity::new(&p, 0.0, 100.0).unwrap();
    let (l0, l1) = irr.wavelength_band();
    let v = irr.source_variances();
    for c in 0..4 {
        let expected = band_integral(&|f| chinese_target(c, f), 1.0 / l1, 1.0 / l0);
        println!(
            "Chinese channel {c}: variance {:.4e} m^2 (rms {:.2} mm), target {expected:.4e}",
            v[c],
            v[c].sqrt() * 1e3
        );
        assert!((v[c] / expected - 1.0).abs() < 0.001);
    }
    let p = IrregularityParams {
        spectrum: 2,
        fra_class: 5,
        ..IrregularityParams::default()
    };
    let irr = Irregularity::new(&p, 0.0, 100.0).unwrap();
    let v = irr.source_variances();
    for c in 0..4 {
        let expected = band_integral(&|f| fra_target(5, c, f), 1.0 / 120.0, 1.0);
        println!(
            "FRA 5 channel {c}: variance {:.4e} m^2 (rms {:.2} mm), target {expected:.4e}",
            v[c],
            v[c].sqrt() * 1e3
        );
        assert!((v[c] / expected - 1.0).abs() < 0.001);
    }
}

/// The FFT-built table with Hermite interpolation equals the direct sum of cosines, and its
/// slope equals the direct derivative (tolerances 1e-6 of the channel rms, the Hermite error
/// bound for the shortest wave at 0.025 m spacing being ~2e-6 of that wave's small amplitude).
#[test]
fn table_equals_direct_sum() {
    for spectrum in [1, 2] {
        let p = IrregularityParams {
            spectrum,
            seed: 7,
            ..IrregularityParams::default()
        };
        let irr = Irregularity::new(&p, -20.0, 1200.0).unwrap();
        let rms = irr
            .source_variances()
            .iter()
            .cloned()
            .fold(0.0, f64::max)
            .sqrt();
        let mut max_err = 0.0f64;
        let mut max_slope_err = 0.0f64;
        let mut s = -19.987;
        while s < 1199.0 {
            let a = irr.at(s);
            let d = irr.slope_at(s);
            let (a2, d2) = irr.at_and_slope(s);
            assert_eq!(a, a2);
            for (x, y) in [(d.left_z, d2.left_z), (d.right_y, d2.right_y)] {
                assert!((x - y).abs() < 1e-15, "slope {x} vs {y}");
            }
            let (ra, rd) = irr.evaluate_direct(s);
            for (x, y) in [
                (a.left_z, ra.left_z),
                (a.right_z, ra.right_z),
                (a.left_y, ra.left_y),
                (a.right_y, ra.right_y),
            ] {
                max_err = max_err.max((x - y).abs());
            }
            for (x, y) in [
                (d.left_z, rd.left_z),
                (d.right_z, rd.right_z),
                (d.left_y, rd.left_y),
                (d.right_y, rd.right_y),
            ] {
                max_slope_err = max_slope_err.max((x - y).abs());
            }
            s += 3.71;
        }
        println!("spectrum {spectrum}: rms {rms:.3e} m, max |table - direct| {max_err:.3e} m, slope {max_slope_err:.3e}");
        assert!(max_err < 1e-6 * rms, "value error {max_err}");
        // Slope rms is about Omega_max times larger for the short waves; 1e-5 m/m absolute.
        assert!(max_slope_err < 1e-6, "slope error {max_slope_err}");
    }
}

#[test]
fn reproducible_and_seed_dependent() {
    let p = IrregularityParams::default();
    let a = Irregularity::new(&p, -20.0, 1110.0).unwrap();
    let b = Irregularity::new(&p, -20.0, 1110.0).unwrap();
    assert_eq!(a, b, "same seed must give a bit-identical table");
    let q = IrregularityParams {
        seed: 2,
        ..p.clone()
    };
    let c = Irregularity::new(&q, -20.0, 1110.0).unwrap();
    let mut diff = 0usize;
    let mut s = 0.0;
    while s < 1100.0 {
        if a.at(s) != c.at(s) {
            diff += 1;
        }
        let (x, y) = (a.at(s), b.at(s));
        assert_eq!(x.left_z.to_bits(), y.left_z.to_bits());
        assert_eq!(x.right_y.to_bits(), y.right_y.to_bits());
        s += 1.0;
    }
    assert_eq!(diff, 1100, "a different seed changes every point");
    // The value at a point does not depend on the table range (same harmonics and grid;
    // the FFT input phases differ by the grid origin, hence round-off differences only:
    // tolerance 1e-12 m against values of a few mm).
    let d = Irregularity::new(&p, 300.0, 700.0).unwrap();
    for s in [300.0, 412.3456, 699.9] {
        let (x, y) = (a.at(s), d.at(s));
        for (u, v) in [
            (x.left_z, y.left_z),
            (x.right_z, y.right_z),
            (x.left_y, y.left_y),
            (x.right_y, y.right_y),
        ] {
            assert!((u - v).abs() < 1e-12, "{u} vs {v}");
        }
    }
    // Independent phases: the four Chinese channels are mutually uncorrelated. The sample
    // correlation of two independent long-wave (up to 50 m) signals over 1100 m scatters with
    // a standard deviation of about 0.15 (~45 independent wavelengths), so the mean over 16
    // seeds has a standard deviation of about 0.04: tolerance 0.15 (~4 sigma).
    let ch = |s: &IrregularitySample, c: usize| [s.left_z, s.right_z, s.left_y, s.right_y][c];
    let mut mean_r = [[0.0f64; 4]; 4];
    for seed in 0..16 {
        let q = IrregularityParams {
            seed: 500 + seed,
            ..p.clone()
        };
        let irr = Irregularity::new(&q, 0.0, 1100.0).unwrap();
        let xs: Vec<IrregularitySample> = (0..11000).map(|j| irr.at(j as f64 * 0.1)).collect();
        for c1 in 0..4 {
            for c2 in (c1 + 1)..4 {
                let (mut sxy, mut sxx, mut syy) = (0.0, 0.0, 0.0);
                for s in &xs {
                    sxy += ch(s, c1) * ch(s, c2);
                    sxx += ch(s, c1).powi(2);
                    syy += ch(s, c2).powi(2);
                }
                mean_r[c1][c2] += sxy / (sxx * syy).sqrt() / 16.0;
            }
        }
    }
    for c1 in 0..4 {
        for c2 in (c1 + 1)..4 {
            let r = mean_r[c1][c2];
            println!("channels {c1},{c2}: mean correlation over 16 seeds {r:.3}");
            assert!(r.abs() < 0.15, "channels {c1},{c2}: mean correlation {r}");
        }
    }
}

#[test]
fn scale_and_disabled() {
    let p = IrregularityParams::default();
    let a = Irregularity::new(&p, 0.0, 500.0).unwrap();
    let q = IrregularityParams {
        scale: 2.5,
        ..p.clone()
    };
    let b = Irregularity::new(&q, 0.0, 500.0).unwrap();
    for s in [1.0, 123.456, 499.0] {
        let (x, y) = (a.at(s), b.at(s));
        for (u, v) in [
            (x.left_z, y.left_z),
            (x.right_z, y.right_z),
            (x.left_y, y.left_y),
            (x.right_y, y.right_y),
        ] {
            assert!((v - 2.5 * u).abs() <= 1e-12 * u.abs().max(1e-6), "{u} {v}");
        }
    }
    let off = IrregularityParams {
        enabled: false,
        ..p.clone()
    };
    let z = Irregularity::new(&off, 0.0, 500.0).unwrap();
    let zero = IrregularityParams {
        scale: 0.0,
        ..p.clone()
    };
    let z0 = Irregularity::new(&zero, 0.0, 500.0).unwrap();
    for s in [-10.0, 0.0, 250.0, 1e4] {
        assert_eq!(z.at(s), IrregularitySample::default());
        assert_eq!(z.slope_at(s), IrregularitySample::default());
        assert_eq!(z0.at(s), IrregularitySample::default());
    }
}

#[test]
fn invalid_parameters_rejected() {
    let p = IrregularityParams::default();
    let bad = [
        IrregularityParams {
            spectrum: 3,
            ..p.clone()
        },
        IrregularityParams {
            spectrum: 2,
            fra_class: 7,
            ..p.clone()
        },
        IrregularityParams {
            spectrum: 2,
            fra_class: 0,
            ..p.clone()
        },
        IrregularityParams {
            scale: -1.0,
            ..p.clone()
        },
        IrregularityParams {
            scale: f64::NAN,
            ..p.clone()
        },
        IrregularityParams {
            wavelength_min: 0.0,
            ..p.clone()
        },
        IrregularityParams {
            wavelength_min: 10.0,
            wavelength_max: 5.0,
            ..p.clone()
        },
        // Chinese fit is not usable beyond 50 m only.
        IrregularityParams {
            wavelength_min: 60.0,
            wavelength_max: 120.0,
            ..p.clone()
        },
    ];
    for b in bad {
        assert!(Irregularity::new(&b, 0.0, 100.0).is_err(), "{b:?} accepted");
    }
    assert!(Irregularity::new(&p, 100.0, 0.0).is_err());
    assert!(Irregularity::new(&p, 0.0, f64::INFINITY).is_err());
}

/// Cost of construction (whole R300 track plus margins) and of a lookup, printed for the
/// record (no timing assertion: machine dependent). Checks the lookups are finite.
#[test]
fn construction_and_lookup_cost() {
    let p = IrregularityParams::default();
    let t0 = std::time::Instant::now();
    let irr = Irregularity::new(&p, -40.0, 1130.0).unwrap();
    let t_build = t0.elapsed();
    let n = 1_000_000;
    let t1 = std::time::Instant::now();
    let mut acc = 0.0;
    for i in 0..n {
        let s = (i as f64) * 1.1e-3;
        let (a, d) = irr.at_and_slope(s);
        acc += a.left_z + a.right_y + d.left_y + d.right_z;
    }
    let t_look = t1.elapsed();
    assert!(acc.is_finite());
    println!(
        "construction {:.3} s ({} harmonics, {} table nodes); at_and_slope {:.1} ns per call",
        t_build.as_secs_f64(),
        irr.harmonic_count(),
        ((irr.table_range().1 - irr.table_range().0) / 0.025).round() + 1.0,
        t_look.as_secs_f64() * 1e9 / n as f64
    );
}

/// The FMU saves its state with bincode: a round trip restores an identical generator, and a
/// user band inside the Chinese fit's usable range is used as given.
#[test]
fn bincode_round_trip_and_user_band() {
    let p = IrregularityParams {
        wavelength_min: 2.0,
        wavelength_max: 30.0,
        ..IrregularityParams::default()
    };
    let irr = Irregularity::new(&p, 0.0, 200.0).unwrap();
    assert_eq!(irr.wavelength_band(), (2.0, 30.0));
    assert!(irr.harmonic_count() >= 2048, "{}", irr.harmonic_count());
    let bytes = bincode::serialize(&irr).unwrap();
    let back: Irregularity = bincode::deserialize(&bytes).unwrap();
    assert_eq!(irr, back);
    assert_eq!(irr.at(123.4), back.at(123.4));
}
