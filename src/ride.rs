//! Sperling's ride index (Wertungsziffer `Wz`) of a car-body floor acceleration record.
//!
//! A post-processing utility: it takes an acceleration time series (m/s^2, uniform step `dt`)
//! recorded on the car-body floor and returns Sperling's ride index `W` for the vertical or
//! lateral direction. It is not part of the FMI interface and has no state.
//!
//! # Definition (the ride index of the study cases, `docs/solver.md`)
//! For each frequency band `i` with acceleration amplitude `a_i` (cm/s^2) at frequency `f_i`
//! (Hz):
//!
//! ```text
//! W_i = 0.896 * (a_i^3 * F(f_i) / f_i)^(1/10)
//! W   = (sum_i W_i^10)^(1/10)
//! ```
//!
//! with the frequency correction factor `F(f)`:
//!
//! ```text
//! vertical:  F = 0.325 f^2   for 0.5 <= f < 5.9 Hz
//!            F = 400 / f^2   for 5.9 <= f < 20 Hz
//!            F = 1           for f >= 20 Hz
//! lateral:   F = 0.8 f^2     for 0.5 <= f < 5.4 Hz
//!            F = 650 / f^2   for 5.4 <= f < 26 Hz
//!            F = 1           for f >= 26 Hz
//! ```
//!
//! Since `W_i^10 = 0.896^10 * a_i^3 * F(f_i) / f_i`, the combination is evaluated directly as
//! `W = (0.896^10 * sum_i a_i^3 F(f_i) / f_i)^(1/10)`, without forming the `W_i`.
//!
//! # Implementation and choices
//! * **Record length.** The record is truncated to its first `N` samples, `N` the largest power
//!   of two not exceeding its length (no zero padding, so no amplitude correction is needed;
//!   the discarded tail is still checked for non-finite values). The analysed window must hold
//!   at least 64 samples and span at least 2 s (`N dt >= 2`), otherwise an error is returned.
//! * **Mean.** The mean of the analysed window is subtracted before the transform.
//! * **Spectrum.** An in-place iterative radix-2 FFT gives `X_k`; bin `k` has frequency
//!   `f_k = k / (N dt)` and single-sided amplitude `a_k = 100 * 2 |X_k| / N` (cm/s^2). Each bin
//!   is one band. No window function is applied: a sinusoid exactly on a bin is reproduced
//!   exactly, off-bin content leaks into neighbouring bins (rectangular window).
//! * **Band limits.** Bins with `0.5 <= f_k <= 40 Hz` are used; bins below 0.5 Hz are excluded
//!   (the correction is undefined there). The upper limit of 40 Hz lies above the last corner
//!   (26 Hz) of both weightings. The Nyquist bin `k = N/2` and above are never used, so for
//!   sampling rates below 80 Hz the effective upper limit is just below Nyquist.
//! * **Corner frequencies.** `F` is slightly discontinuous at 5.9 Hz (vertical) and 5.4 Hz
//!   (lateral); the upper branch applies at the corner itself, as in the table above.
//! * **Errors.** `Err` with a message for: `dt` not finite or not positive, an empty or too
//!   short record, non-finite samples, or a non-finite result (overflowing input). No panics.
//!   A record without content in the band gives `Ok(0.0)`.

use std::f64::consts::PI;

/// Direction of the car-body acceleration, selecting the frequency correction `F(f)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RideDirection {
    Vertical,
    Lateral,
}

/// Lowest band frequency used, Hz.
const F_MIN: f64 = 0.5;
/// Highest band frequency used, Hz (bins are also kept strictly below Nyquist).
const F_MAX: f64 = 40.0;
/// Minimum number of analysed samples.
const MIN_SAMPLES: usize = 64;
/// Minimum analysed duration, s.
const MIN_DURATION: f64 = 2.0;

/// Frequency correction factor `F(f)` for `f >= 0.5 Hz`.
fn correction(f: f64, dir: RideDirection) -> f64 {
    let (c_low, f1, c_high, f2) = match dir {
        RideDirection::Vertical => (0.325, 5.9, 400.0, 20.0),
        RideDirection::Lateral => (0.8, 5.4, 650.0, 26.0),
    };
    if f < f1 {
        c_low * f * f
    } else if f < f2 {
        c_high / (f * f)
    } else {
        1.0
    }
}

/// In-place iterative radix-2 decimation-in-time FFT (`X_k = sum_n x_n e^{-2 pi i k n / N}`).
/// `re.len()` must be a power of two and equal to `im.len()`.
fn fft(re: &mut [f64], im: &mut [f64]) {
    let n = re.len();
    // Bit-reversal permutation.
    let mut j = 0usize;
    for i in 1..n {
        let mut bit = n >> 1;
        while j & bit != 0 {
            j ^= bit;
            bit >>= 1;
        }
        j |= bit;
        if i < j {
            re.swap(i, j);
            im.swap(i, j);
        }
    }
    // Butterflies; twiddles are evaluated directly (no recurrence) for accuracy.
    let mut len = 2;
    while len <= n {
        let half = len / 2;
        for m in 0..half {
            let ang = -2.0 * PI * m as f64 / len as f64;
            let (wi, wr) = ang.sin_cos();
            for start in (0..n).step_by(len) {
                let (a, b) = (start + m, start + m + half);
                let tr = wr * re[b] - wi * im[b];
                let ti = wr * im[b] + wi * re[b];
                re[b] = re[a] - tr;
                im[b] = im[a] - ti;
                re[a] += tr;
                im[a] += ti;
            }
        }
        len <<= 1;
    }
}

/// Sperling's ride index `W` of the floor acceleration `acc` (m/s^2, sampled every `dt` s) in
/// direction `dir`. See the module documentation for the definition and all choices.
pub fn sperling_index(acc: &[f64], dt: f64, dir: RideDirection) -> Result<f64, String> {
    if !dt.is_finite() || dt <= 0.0 {
        return Err(format!(
            "sperling_index: dt must be finite and > 0, got {dt}"
        ));
    }
    if acc.is_empty() {
        return Err("sperling_index: empty acceleration record".to_string());
    }
    if let Some(i) = acc.iter().position(|a| !a.is_finite()) {
        return Err(format!(
            "sperling_index: non-finite sample {} at index {i}",
            acc[i]
        ));
    }
    // Largest power of two not exceeding the record length.
    let n = 1usize << (usize::BITS - 1 - acc.len().leading_zeros());
    let duration = n as f64 * dt;
    if n < MIN_SAMPLES || duration < MIN_DURATION {
        return Err(format!(
            "sperling_index: record too short: analysed window of {n} samples spans {duration} s \
             (need >= {MIN_SAMPLES} samples and >= {MIN_DURATION} s; record has {} samples)",
            acc.len()
        ));
    }

    let mean = acc[..n].iter().sum::<f64>() / n as f64;
    let mut re: Vec<f64> = acc[..n].iter().map(|a| a - mean).collect();
    let mut im = vec![0.0; n];
    fft(&mut re, &mut im);

    let df = 1.0 / duration;
    let mut sum = 0.0;
    for k in 1..n / 2 {
        let f = k as f64 * df;
        if f < F_MIN {
            continue;
        }
        if f > F_MAX {
            break;
        }
        // Single-sided amplitude in cm/s^2.
        let a = 100.0 * 2.0 * re[k].hypot(im[k]) / n as f64;
        sum += a * a * a * correction(f, dir) / f;
    }
    let w = (0.896f64.powi(10) * sum).powf(0.1);
    if !w.is_finite() {
        return Err("sperling_index: non-finite result (acceleration values too large)".into());
    }
    Ok(w)
}
