//! Filters used by the per-revolution profile update: an area-preserving moving average and a
//! cubic smoothing spline (Reinsch).
//!
//! # Moving average
//! A centred box of width `W` (the parameter `wear.filter_window`) on a uniform grid of spacing
//! `h`. The grid value `j` represents the cell `[(j - 1/2) h, (j + 1/2) h]`; its weight is the
//! overlap of that cell with the box `[-W/2, W/2]` divided by `h` (so the two end weights are
//! fractional and the weights sum to `W / h`: the box width is exactly `W`, not rounded to a
//! number of points). In the interior this is the usual moving average, with transfer function
//! `H(k) = sum_j w_j cos(k j h) / sum_j w_j` (-> `sin(k W/2) / (k W/2)` for `h -> 0`).
//! At the ends the data are extended by half-sample symmetric reflection (`y_{-1} = y_0`,
//! `y_{-2} = y_1`, ...; repeated for windows longer than the grid). The resulting operator is a
//! symmetric matrix whose rows sum to one, hence its columns also sum to one: constants are kept
//! exactly and the discrete area `sum y h` is preserved exactly (no wear leaks out of the grid).
//!
//! # Smoothing spline
//! The natural cubic smoothing spline `g` minimising
//! `sum_i w_i (y_i - g(x_i))^2 + lambda * integral g''(x)^2 dx`
//! (Reinsch 1967; Green & Silverman 1994, ch. 2), computed with the Reinsch algorithm:
//! `(R + lambda Q^T W^-1 Q) gamma = Q^T y`, `g = y - lambda W^-1 Q gamma`, with `Q` the
//! `n x (n-2)` second-difference matrix, `R` the `(n-2) x (n-2)` tridiagonal matrix of the
//! spline's second-derivative continuity, and the pentadiagonal SPD system solved by a banded
//! Cholesky factorisation (O(n)). Properties used by the wear model (exact, since the columns
//! of `Q` annihilate constants and linear functions):
//! - straight lines are reproduced exactly;
//! - the weighted sum `sum_i w_i g_i = sum_i w_i y_i` is preserved (with `w_i = h` for cell
//!   means, the wear area is preserved).
//!
//! With weights that approximate the integral (`w_i ~ h_i`), the spline is, away from the ends,
//! a low-pass filter with transfer function `H(k) = 1 / (1 + lambda k^4)`. The model chooses
//! `lambda` from a cut-off wavelength `L_c` at which `H = 1/2`: `lambda = (L_c / 2 pi)^4`
//! ([`lambda_for_cutoff`]).

/// Smoothing parameter `lambda` (m^3 when weights are in m) of the smoothing spline whose
/// transfer function `1 / (1 + lambda k^4)` is 1/2 at the wavelength `cutoff` (m).
pub fn lambda_for_cutoff(cutoff: f64) -> f64 {
    (cutoff / (2.0 * std::f64::consts::PI)).powi(4)
}

/// Weight of grid offset `j` in a box of width `window` on spacing `h` (overlap of the cell
/// `[(j-1/2)h, (j+1/2)h]` with `[-window/2, window/2]`, divided by `h`).
#[inline]
fn box_weight(j: isize, half_cells: f64) -> f64 {
    let jf = j as f64;
    let hi = (jf + 0.5).min(half_cells);
    let lo = (jf - 0.5).max(-half_cells);
    (hi - lo).clamp(0.0, 1.0)
}

/// Weights `w_0 .. w_m` (offset 0 to m; symmetric) of the moving average of width `window` on
/// spacing `h`. A window narrower than one cell gives the identity (`[1]`).
pub fn moving_average_weights(window: f64, h: f64) -> Vec<f64> {
    let mut w = Vec::new();
    moving_average_weights_into(window, h, &mut w);
    w
}

/// [`moving_average_weights`] into `w` (its storage reused).
fn moving_average_weights_into(window: f64, h: f64, w: &mut Vec<f64>) {
    let half_cells = if window.is_finite() && window > 0.0 && h > 0.0 {
        (0.5 * window / h).max(0.5)
    } else {
        0.5
    };
    let m = (half_cells + 0.5).ceil() as isize;
    w.clear();
    w.extend((0..=m).map(|j| box_weight(j, half_cells)));
    while w.len() > 1 && *w.last().unwrap_or(&1.0) == 0.0 {
        w.pop();
    }
}

/// Discrete transfer function of the interior moving average with weights `w` (from
/// [`moving_average_weights`]) at wavenumber `k` (rad/m) on spacing `h`.
pub fn moving_average_transfer(w: &[f64], k: f64, h: f64) -> f64 {
    let mut num = 0.0;
    let mut den = 0.0;
    for (j, &wj) in w.iter().enumerate() {
        let mult = if j == 0 { 1.0 } else { 2.0 };
        num += mult * wj * (k * j as f64 * h).cos();
        den += mult * wj;
    }
    num / den
}

/// Area-preserving moving average of `y` (uniform spacing `h`, box width `window`) into `out`
/// (same length; resized). See the module doc for the boundary treatment.
pub fn moving_average(y: &[f64], h: f64, window: f64, out: &mut Vec<f64>) {
    moving_average_with(y, h, window, out, &mut Vec::new());
}

/// [`moving_average`] with the weights' storage `weights` kept by the caller (no allocation
/// once `out` and `weights` have grown).
pub fn moving_average_with(
    y: &[f64],
    h: f64,
    window: f64,
    out: &mut Vec<f64>,
    weights: &mut Vec<f64>,
) {
    let n = y.len();
    out.clear();
    if n == 0 {
        return;
    }
    moving_average_weights_into(window, h, weights);
    let w = &weights[..];
    let m = w.len() as isize - 1;
    let norm: f64 = w[0] + 2.0 * w[1..].iter().sum::<f64>();
    let period = 2 * n as isize;
    let reflect = |i: isize| -> usize {
        let r = i.rem_euclid(period);
        if r >= n as isize {
            (period - 1 - r) as usize
        } else {
            r as usize
        }
    };
    let ni = n as isize;
    let edge = |k: isize| {
        let mut acc = 0.0;
        for j in -m..=m {
            acc += w[j.unsigned_abs()] * y[reflect(k + j)];
        }
        acc / norm
    };
    let mut k: isize = 0;
    while k < ni {
        if k >= m && k + 3 + m < ni {
            // four interior outputs at once, without reflection: each sums the same terms in
            // the same order as `edge`, so the results are the same; the four independent
            // sums overlap the latency of the additions
            let base = (k - m) as usize;
            let win = &y[base..base + (2 * m as usize) + 4];
            let mut acc = [0.0f64; 4];
            for (t, jj) in (-m..=m).enumerate() {
                let c = w[jj.unsigned_abs()];
                for (q, a) in acc.iter_mut().enumerate() {
                    *a += c * win[t + q];
                }
            }
            for a in acc {
                out.push(a / norm);
            }
            k += 4;
        } else {
            out.push(edge(k));
            k += 1;
        }
    }
}

/// Natural cubic smoothing spline values `g(x_i)` for data `(x_i, y_i)` with weights `w_i > 0`
/// and smoothing parameter `lambda >= 0` (see the module doc), written into `out` (resized).
///
/// Errors: lengths differ, `x` not strictly increasing, a weight not positive, `lambda`
/// negative or non-finite. With fewer than 3 points, or `lambda == 0`, the data are returned
/// unchanged (the interpolating spline).
pub fn smoothing_spline(
    x: &[f64],
    y: &[f64],
    w: &[f64],
    lambda: f64,
    out: &mut Vec<f64>,
) -> Result<(), String> {
    smoothing_spline_with(x, y, w, lambda, out, &mut SmoothingWork::default())
}

/// Work vectors of [`smoothing_spline_with`] (kept by the caller and reused).
#[derive(Debug, Clone, Default)]
pub struct SmoothingWork {
    h: Vec<f64>,
    inv_h: Vec<f64>,
    band: Vec<[f64; 3]>,
    rhs: Vec<f64>,
    l: Vec<[f64; 3]>,
}

/// [`smoothing_spline`] with its work vectors kept by the caller: the same arithmetic (the
/// same values bit for bit), no allocation once `out` and `work` have grown.
pub fn smoothing_spline_with(
    x: &[f64],
    y: &[f64],
    w: &[f64],
    lambda: f64,
    out: &mut Vec<f64>,
    work: &mut SmoothingWork,
) -> Result<(), String> {
    let n = x.len();
    if y.len() != n || w.len() != n {
        return Err(format!(
            "smoothing_spline: lengths differ (x {}, y {}, w {})",
            n,
            y.len(),
            w.len()
        ));
    }
    if !lambda.is_finite() || lambda < 0.0 {
        return Err(format!(
            "smoothing_spline: lambda must be >= 0 and finite, got {lambda}"
        ));
    }
    if !x.windows(2).all(|p| p[1] > p[0]) {
        return Err("smoothing_spline: x must be strictly increasing".to_string());
    }
    if !w.iter().all(|&wi| wi.is_finite() && wi > 0.0) {
        return Err("smoothing_spline: weights must be positive and finite".to_string());
    }
    out.clear();
    out.extend_from_slice(y);
    if n < 3 || lambda == 0.0 {
        return Ok(());
    }
    let m = n - 2;
    let SmoothingWork {
        h,
        inv_h,
        band,
        rhs,
        l,
    } = work;
    h.clear();
    h.extend(x.windows(2).map(|p| p[1] - p[0]));
    // 1 / h once per interval (the closures below use exactly these quotients)
    inv_h.clear();
    inv_h.extend(h.iter().map(|&hi| 1.0 / hi));
    let (h, inv_h) = (&h[..], &inv_h[..]);
    // Q column a (interior node j = a + 1): rows j-1, j, j+1.
    let qm = |a: usize| inv_h[a];
    let qp = |a: usize| inv_h[a + 1];
    let q0 = |a: usize| -(inv_h[a] + inv_h[a + 1]);
    // Banded matrix A = R + lambda Q^T W^-1 Q, rows: [diag, first super, second super].
    band.clear();
    band.resize(m, [0.0f64; 3]);
    for a in 0..m {
        let j = a + 1;
        band[a][0] = (h[a] + h[a + 1]) / 3.0
            + lambda * (qm(a) * qm(a) / w[j - 1] + q0(a) * q0(a) / w[j] + qp(a) * qp(a) / w[j + 1]);
        if a + 1 < m {
            // Shared rows j and j+1 with column a+1 (node j+1).
            band[a][1] =
                h[a + 1] / 6.0 + lambda * (q0(a) * qm(a + 1) / w[j] + qp(a) * q0(a + 1) / w[j + 1]);
        }
        if a + 2 < m {
            // Shared row j+1 with column a+2 (node j+2).
            band[a][2] = lambda * qp(a) * qm(a + 2) / w[j + 1];
        }
    }
    // Right-hand side Q^T y.
    rhs.clear();
    rhs.extend((0..m).map(|a| qm(a) * y[a] + q0(a) * y[a + 1] + qp(a) * y[a + 2]));
    // Banded Cholesky A = L L^T; l[i] = [L(i,i-2), L(i,i-1), L(i,i)].
    l.clear();
    l.resize(m, [0.0f64; 3]);
    for i in 0..m {
        let a_ii2 = if i >= 2 { band[i - 2][2] } else { 0.0 };
        let a_ii1 = if i >= 1 { band[i - 1][1] } else { 0.0 };
        let l_i2 = if i >= 2 { a_ii2 / l[i - 2][2] } else { 0.0 };
        let l_i1 = if i >= 1 {
            let mut s = a_ii1;
            if i >= 2 {
                // L(i,i-2) * L(i-1,i-2)
                s -= l_i2 * l[i - 1][1];
            }
            s / l[i - 1][2]
        } else {
            0.0
        };
        let d = band[i][0] - l_i2 * l_i2 - l_i1 * l_i1;
        if d.is_nan() || d <= 0.0 {
            return Err("smoothing_spline: system not positive definite".to_string());
        }
        l[i] = [l_i2, l_i1, d.sqrt()];
    }
    // Forward substitution L z = rhs.
    for i in 0..m {
        let mut s = rhs[i];
        if i >= 1 {
            s -= l[i][1] * rhs[i - 1];
        }
        if i >= 2 {
            s -= l[i][0] * rhs[i - 2];
        }
        rhs[i] = s / l[i][2];
    }
    // Back substitution L^T gamma = z.
    for i in (0..m).rev() {
        let mut s = rhs[i];
        if i + 1 < m {
            s -= l[i + 1][1] * rhs[i + 1];
        }
        if i + 2 < m {
            s -= l[i + 2][0] * rhs[i + 2];
        }
        rhs[i] = s / l[i][2];
    }
    // g = y - lambda W^-1 Q gamma.
    for (a, &g) in rhs.iter().enumerate() {
        out[a] -= lambda * qm(a) * g / w[a];
        out[a + 1] -= lambda * q0(a) * g / w[a + 1];
        out[a + 2] -= lambda * qp(a) * g / w[a + 2];
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The interior outputs, computed four at a time, are bit for bit the plain reflected sum
    /// (the same terms in the same order), for lengths around the block size and the window.
    #[test]
    fn moving_average_equals_the_plain_sum_bit_for_bit() {
        for n in [1, 2, 5, 23, 24, 25, 26, 27, 60, 1151] {
            let y: Vec<f64> = (0..n)
                .map(|i| ((i as f64) * 0.37).sin() * 1e-6 + 1e-7)
                .collect();
            for (h, window) in [(1e-4, 2e-3), (1e-4, 0.35e-3), (2e-4, 5e-3)] {
                let w = moving_average_weights(window, h);
                let m = w.len() as isize - 1;
                let norm: f64 = w[0] + 2.0 * w[1..].iter().sum::<f64>();
                let period = 2 * n as isize;
                let reflect = |i: isize| {
                    let r = i.rem_euclid(period);
                    if r >= n as isize {
                        (period - 1 - r) as usize
                    } else {
                        r as usize
                    }
                };
                let plain: Vec<u64> = (0..n as isize)
                    .map(|k| {
                        let mut acc = 0.0;
                        for j in -m..=m {
                            acc += w[j.unsigned_abs()] * y[reflect(k + j)];
                        }
                        (acc / norm).to_bits()
                    })
                    .collect();
                let mut out = Vec::new();
                moving_average(&y, h, window, &mut out);
                let got: Vec<u64> = out.iter().map(|v| v.to_bits()).collect();
                assert_eq!(got, plain, "n {n}, h {h}, window {window}");
            }
        }
    }

    #[test]
    fn weights_sum_to_window() {
        let w = moving_average_weights(2e-3, 1e-4);
        let sum: f64 = w[0] + 2.0 * w[1..].iter().sum::<f64>();
        assert!((sum - 20.0).abs() < 1e-9, "sum {sum}");
        assert_eq!(moving_average_weights(0.0, 1e-4), vec![1.0]);
    }

    #[test]
    fn spline_reproduces_line_and_preserves_weighted_sum() {
        let x: Vec<f64> = (0..50)
            .map(|i| i as f64 * 0.1 + 0.01 * (i % 3) as f64)
            .collect();
        let y: Vec<f64> = x.iter().map(|&xi| 2.0 - 0.5 * xi).collect();
        let w = vec![0.1; 50];
        let mut g = Vec::new();
        smoothing_spline(&x, &y, &w, 10.0, &mut g).unwrap();
        for (a, b) in g.iter().zip(&y) {
            assert!((a - b).abs() < 1e-9);
        }
        let y2: Vec<f64> = x.iter().map(|&xi| (3.0 * xi).sin() + xi * xi).collect();
        smoothing_spline(&x, &y2, &w, 0.01, &mut g).unwrap();
        let s1: f64 = y2.iter().sum();
        let s2: f64 = g.iter().sum();
        assert!((s1 - s2).abs() < 1e-9 * s1.abs());
    }

    #[test]
    fn spline_rejects_bad_input() {
        let mut g = Vec::new();
        assert!(smoothing_spline(&[0.0, 1.0], &[0.0], &[1.0, 1.0], 1.0, &mut g).is_err());
        assert!(smoothing_spline(&[0.0, 0.0, 1.0], &[0.0; 3], &[1.0; 3], 1.0, &mut g).is_err());
        assert!(smoothing_spline(&[0.0, 1.0, 2.0], &[0.0; 3], &[1.0; 3], -1.0, &mut g).is_err());
    }
}
