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
//! * **Record length.** The whole record of `N` samples is analysed, whatever `N` (no
//!   truncation, no zero padding, so no amplitude correction is needed). It must hold at
//!   least 64 samples and span at least 2 s (`N dt >= 2`), otherwise an error is returned.
//! * **Mean.** The mean of the record is subtracted before the transform.
//! * **Spectrum.** The DFT `X_k = sum_n x_n e^{-2 pi i k n / N}` of the whole record: an
//!   in-place iterative radix-2 FFT when `N` is a power of two, otherwise Bluestein's chirp-z
//!   algorithm (the DFT of any length as a convolution, evaluated with radix-2 FFTs of length
//!   `M >= 2N - 1`; O(N log N), exact up to round-off). Bin `k` has frequency `f_k = k / (N dt)`
//!   and single-sided amplitude `a_k = 100 * 2 |X_k| / N` (cm/s^2). Each bin is one band. No
//!   window function is applied: a sinusoid exactly on a bin is reproduced exactly, off-bin
//!   content leaks into neighbouring bins (rectangular window). (Before issue 13 the record
//!   was truncated to its first power of two of samples: the 65.4 s default case contributed
//!   only its first 32.8 s.)
//! * **Band limits.** Bins with `0.5 <= f_k <= 40 Hz` are used; bins below 0.5 Hz are excluded
//!   (the correction is undefined there). The upper limit of 40 Hz lies above the last corner
//!   (26 Hz) of both weightings. The Nyquist bin `k = N/2` and above are never used, so for
//!   sampling rates below 80 Hz the effective upper limit is just below Nyquist.
//! * **Corner frequencies.** `F` is slightly discontinuous at 5.9 Hz (vertical) and 5.4 Hz
//!   (lateral); the upper branch applies at the corner itself, as in the table above.
//! * **Record-length dependence.** Each bin is a band, so for broadband content the index
//!   depends weakly on the record length (the bin width `1/(N dt)`): with a flat spectrum
//!   `W ~ (N dt)^(-1/20)`, 3.4 % between a 32.8 s and a 65.4 s record. Cases compared with each
//!   other should have similar record lengths.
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

/// In-place DFT of any length: [`fft`] for a power of two, Bluestein's chirp-z otherwise.
fn dft(re: &mut [f64], im: &mut [f64]) {
    let n = re.len();
    if n.is_power_of_two() {
        fft(re, im);
        return;
    }
    // X_k = c_k sum_j (x_j c_j) conj(c_{k-j}), c_j = e^{-i pi j^2 / n}: a linear convolution,
    // done as a cyclic one of length m >= 2n - 1.
    let m = (2 * n - 1).next_power_of_two();
    // chirp with j^2 reduced mod 2n (exact in integers) for an accurate angle
    let chirp: Vec<(f64, f64)> = (0..n as u64)
        .map(|j| {
            let q = (j * j) % (2 * n as u64);
            let (s, c) = (-PI * q as f64 / n as f64).sin_cos();
            (c, s)
        })
        .collect();
    let (mut ar, mut ai) = (vec![0.0; m], vec![0.0; m]);
    for j in 0..n {
        let (c, s) = chirp[j];
        ar[j] = re[j] * c - im[j] * s;
        ai[j] = re[j] * s + im[j] * c;
    }
    let (mut br, mut bi) = (vec![0.0; m], vec![0.0; m]);
    for j in 0..n {
        let (c, s) = chirp[j];
        br[j] = c;
        bi[j] = -s;
        if j > 0 {
            br[m - j] = c;
            bi[m - j] = -s;
        }
    }
    fft(&mut ar, &mut ai);
    fft(&mut br, &mut bi);
    // product, then the inverse FFT as conj(fft(conj(z))) / m
    for k in 0..m {
        let (x, y) = (ar[k] * br[k] - ai[k] * bi[k], ar[k] * bi[k] + ai[k] * br[k]);
        ar[k] = x;
        ai[k] = -y;
    }
    fft(&mut ar, &mut ai);
    for k in 0..n {
        let (x, y) = (ar[k] / m as f64, -ai[k] / m as f64);
        let (c, s) = chirp[k];
        re[k] = x * c - y * s;
        im[k] = x * s + y * c;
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
    // The whole record.
    let n = acc.len();
    let duration = n as f64 * dt;
    if n < MIN_SAMPLES || duration < MIN_DURATION {
        return Err(format!(
            "sperling_index: record too short: {n} samples span {duration} s \
             (need >= {MIN_SAMPLES} samples and >= {MIN_DURATION} s)"
        ));
    }

    let mean = acc.iter().sum::<f64>() / n as f64;
    let mut re: Vec<f64> = acc.iter().map(|a| a - mean).collect();
    let mut im = vec![0.0; n];
    dft(&mut re, &mut im);

    let df = 1.0 / duration;
    let mut sum = 0.0;
    // bins strictly below Nyquist (k < N/2, also for odd N)
    for k in 1..n.div_ceil(2) {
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Direct O(N^2) DFT, the reference for [`dft`].
    fn naive(x: &[f64]) -> Vec<(f64, f64)> {
        let n = x.len();
        (0..n)
            .map(|k| {
                x.iter().enumerate().fold((0.0, 0.0), |(r, i), (j, &v)| {
                    let q = (k * j) % n;
                    let (s, c) = (-2.0 * PI * q as f64 / n as f64).sin_cos();
                    (r + v * c, i + v * s)
                })
            })
            .collect()
    }

    #[test]
    fn dft_of_any_length_matches_the_direct_sum() {
        for n in [1usize, 2, 3, 5, 64, 100, 127, 1000, 1023, 1025] {
            let x: Vec<f64> = (0..n)
                .map(|j| ((j * 7919 % 1013) as f64 / 1013.0 - 0.5) + (0.01 * j as f64).sin())
                .collect();
            let (mut re, mut im) = (x.clone(), vec![0.0; n]);
            dft(&mut re, &mut im);
            let want = naive(&x);
            let scale = want.iter().map(|(r, i)| r.hypot(*i)).fold(1.0, f64::max);
            for k in 0..n {
                let e = (re[k] - want[k].0).hypot(im[k] - want[k].1);
                assert!(e <= 1e-11 * scale, "n = {n}, k = {k}: error {e:e}");
            }
        }
    }

    const DT: f64 = 1e-3;

    fn sine(n: usize, a: f64, f: f64) -> impl Iterator<Item = f64> {
        (0..n).map(move |i| a * (2.0 * PI * f * i as f64 * DT).sin())
    }

    /// A record of 6000 samples (6 s, not a power of two) whose second half differs from its
    /// first: 3 s of a weak 2 Hz sinusoid, then 3 s of a strong 10 Hz one. The old analysis
    /// (the first 4096 samples) saw only 1.1 s of the second half; the whole record is used
    /// now, so the index does not depend on the order of the halves (the amplitude spectrum of
    /// the whole record is invariant to a circular shift).
    #[test]
    fn the_whole_record_counts_when_its_second_half_differs() {
        let half = 3000;
        let mut x: Vec<f64> = sine(half, 0.05, 2.0).collect();
        x.extend(sine(half, 0.5, 10.0));
        let mut swapped = x[half..].to_vec();
        swapped.extend_from_slice(&x[..half]);
        for dir in [RideDirection::Vertical, RideDirection::Lateral] {
            let w = sperling_index(&x, DT, dir).unwrap();
            let w_swapped = sperling_index(&swapped, DT, dir).unwrap();
            assert!((w - w_swapped).abs() <= 1e-9 * w, "{w} vs {w_swapped}");
            // the old truncation: the first 4096 samples
            let w_old = sperling_index(&x[..4096], DT, dir).unwrap();
            let w_old_swapped = sperling_index(&swapped[..4096], DT, dir).unwrap();
            assert!(
                (w_old - w_old_swapped).abs() > 0.05 * w_old,
                "truncated windows differ: {w_old} vs {w_old_swapped}"
            );
            // the strong half dominates: W lies between the first-half-only and
            // second-half-only records (quiet elsewhere), close to the latter
            let mut first = x.clone();
            first[half..].iter_mut().for_each(|v| *v = 0.0);
            let mut second = x.clone();
            second[..half].iter_mut().for_each(|v| *v = 0.0);
            let w1 = sperling_index(&first, DT, dir).unwrap();
            let w2 = sperling_index(&second, DT, dir).unwrap();
            assert!(w1 < w2 && w2 < w * 1.0001 && w < w2 * 1.05, "{w1} {w2} {w}");
        }
    }

    /// A sinusoid on a bin of a record of any length is reproduced exactly (no truncation).
    #[test]
    fn on_bin_sinusoid_of_a_non_power_of_two_record() {
        // 6000 samples = 6 s: 10 Hz is bin 60, F(10) = 400/100 vertical
        let x: Vec<f64> = sine(6000, 0.5, 10.0).collect();
        let w = sperling_index(&x, DT, RideDirection::Vertical).unwrap();
        let want = 0.896 * ((100.0f64 * 0.5).powi(3) * 4.0 / 10.0).powf(0.1);
        assert!((w - want).abs() <= 1e-9 * want, "{w} vs {want}");
    }
}
