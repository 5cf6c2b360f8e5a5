//! Cubic splines: natural interpolating spline and Reinsch smoothing spline.
//!
//! A [`CubicSpline`] is a piecewise cubic `f(x) = a_i + b_i t + c_i t^2 + d_i t^3`,
//! `t = x - x_i` on `[x_i, x_{i+1}]`, with continuous value, slope and curvature (C2).
//!
//! - [`CubicSpline::interpolate`]: the natural cubic interpolant (f'' = 0 at both ends); the knot
//!   second derivatives solve the usual symmetric tridiagonal system (Thomas algorithm).
//! - [`CubicSpline::smoothing`]: Reinsch's smoothing spline (Reinsch 1967; notation of Green &
//!   Silverman, *Nonparametric Regression and GLMs*, 1994, ch. 2): the natural cubic spline `g`
//!   minimising `sum_i (y_i - g(x_i))^2 + lambda * integral g''(x)^2 dx` (unit weights). With the
//!   band matrices `Q` (n x n-2) and `R` (n-2 x n-2) of Green & Silverman,
//!   `(R + lambda Q^T Q) gamma = Q^T y`, `g = y - lambda Q gamma`; the pentadiagonal system is
//!   solved by a banded LDL^T factorisation. `lambda` has units of `y^2 x^3 / y^2`, i.e. `x^3`.
//!   On a uniform grid of spacing `h` the sum approximates `(1/h) integral (y - g)^2 dx`, so the
//!   smoother acts like the low-pass filter `1 / (1 + lambda h omega^4)`; [`lambda_for_cutoff`] gives the `lambda` whose half-power
//!   wavelength is a given length.
//!
//! Evaluation: when the knots are uniform (relative spacing error < 1e-9) the interval is found in
//! O(1) (`floor((x - x0) / h)`), otherwise by binary search. Outside `[x_0, x_{n-1}]` the spline
//! is continued linearly with the end slope (C2, since a natural spline has f'' = 0 at its ends;
//! for splines built otherwise the continuation is C1). No allocation in evaluation.

use serde::{Deserialize, Serialize};

/// A C2 piecewise cubic on knots `x_0 < ... < x_{n-1}` (n >= 2).
/// Work vectors of [`CubicSpline::interpolate_into`] (kept by the caller and reused).
#[derive(Debug, Clone, Default)]
pub struct SplineWork {
    m: Vec<f64>,
    diag: Vec<f64>,
    rhs: Vec<f64>,
    up: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CubicSpline {
    x: Vec<f64>,
    /// Coefficients `[a, b, c, d]` per interval.
    coef: Vec<[f64; 4]>,
    uniform: bool,
    x0: f64,
    inv_h: f64,
}

/// `lambda` of [`CubicSpline::smoothing`] on a uniform grid of spacing `h` whose half-power
/// cutoff wavelength is `wavelength` (same length unit): `lambda = 1 / (h (2 pi / wavelength)^4)`.
pub fn lambda_for_cutoff(h: f64, wavelength: f64) -> f64 {
    let w = 2.0 * std::f64::consts::PI / wavelength;
    1.0 / (h * w * w * w * w)
}

fn check_knots(x: &[f64], y: &[f64], min: usize) -> Result<(), String> {
    if x.len() != y.len() {
        return Err(format!(
            "spline: {} abscissae but {} ordinates",
            x.len(),
            y.len()
        ));
    }
    if x.len() < min {
        return Err(format!(
            "spline: need at least {min} points, got {}",
            x.len()
        ));
    }
    for i in 0..x.len() {
        if !x[i].is_finite() || !y[i].is_finite() {
            return Err(format!("spline: non-finite value at point {i}"));
        }
        if i > 0 && x[i] <= x[i - 1] {
            return Err(format!(
                "spline: abscissae not strictly increasing at point {i}"
            ));
        }
    }
    Ok(())
}

impl CubicSpline {
    /// Natural cubic interpolating spline through `(x_i, y_i)`, `x` strictly increasing, n >= 2.
    pub fn interpolate(x: &[f64], y: &[f64]) -> Result<Self, String> {
        let mut s = Self::empty();
        s.interpolate_into(x, y, &mut SplineWork::default())?;
        Ok(s)
    }

    /// [`Self::interpolate`] into `self`, reusing its storage and the work vectors `work`
    /// (no allocation once they have grown to the number of knots; the same arithmetic, so
    /// the same spline bit for bit). On an error `self` is unchanged.
    pub fn interpolate_into(
        &mut self,
        x: &[f64],
        y: &[f64],
        work: &mut SplineWork,
    ) -> Result<(), String> {
        check_knots(x, y, 2)?;
        let n = x.len();
        let SplineWork { m, diag, rhs, up } = work;
        m.clear();
        m.resize(n, 0.0); // second derivatives
        if n > 2 {
            let k = n - 2;
            for v in [&mut *diag, &mut *rhs, &mut *up] {
                v.clear();
                v.resize(k, 0.0);
            }
            for j in 0..k {
                let i = j + 1;
                let h0 = x[i] - x[i - 1];
                let h1 = x[i + 1] - x[i];
                diag[j] = 2.0 * (h0 + h1);
                up[j] = h1;
                rhs[j] = 6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
            }
            for j in 1..k {
                let w = up[j - 1] / diag[j - 1];
                diag[j] -= w * up[j - 1];
                rhs[j] -= w * rhs[j - 1];
            }
            m[k] = rhs[k - 1] / diag[k - 1];
            for j in (0..k - 1).rev() {
                m[j + 1] = (rhs[j] - up[j] * m[j + 2]) / diag[j];
            }
        }
        self.set_from_values_and_second_derivatives(x, y, m);
        Ok(())
    }

    /// A spline without knots (to be filled by [`Self::interpolate_into`]).
    fn empty() -> Self {
        Self {
            x: Vec::new(),
            coef: Vec::new(),
            uniform: false,
            x0: 0.0,
            inv_h: 0.0,
        }
    }

    /// Reinsch smoothing spline (see the module doc) with smoothing parameter `lambda >= 0`
    /// (`lambda = 0` gives the interpolant). n >= 3.
    pub fn smoothing(x: &[f64], y: &[f64], lambda: f64) -> Result<Self, String> {
        check_knots(x, y, 3)?;
        if lambda.is_nan() || lambda < 0.0 || !lambda.is_finite() {
            return Err(format!(
                "spline: smoothing parameter must be finite and >= 0, got {lambda}"
            ));
        }
        if lambda == 0.0 {
            return Self::interpolate(x, y);
        }
        let n = x.len();
        let k = n - 2;
        let h: Vec<f64> = (0..n - 1).map(|i| x[i + 1] - x[i]).collect();
        // Column j (0-based, knot i = j + 1) of Q has entries at rows i-1, i, i+1:
        let q0: Vec<f64> = (0..k).map(|j| 1.0 / h[j]).collect();
        let q1: Vec<f64> = (0..k).map(|j| -1.0 / h[j] - 1.0 / h[j + 1]).collect();
        let q2: Vec<f64> = (0..k).map(|j| 1.0 / h[j + 1]).collect();
        // A = R + lambda Q^T Q, pentadiagonal symmetric: a0 (diag), a1 (j, j+1), a2 (j, j+2).
        let mut a0 = vec![0.0; k];
        let mut a1 = vec![0.0; k];
        let mut a2 = vec![0.0; k];
        for j in 0..k {
            a0[j] =
                (h[j] + h[j + 1]) / 3.0 + lambda * (q0[j] * q0[j] + q1[j] * q1[j] + q2[j] * q2[j]);
            if j + 1 < k {
                // columns j and j+1 overlap at rows j+1 (q1[j], q0[j+1]) and j+2 (q2[j], q1[j+1])
                a1[j] = h[j + 1] / 6.0 + lambda * (q1[j] * q0[j + 1] + q2[j] * q1[j + 1]);
            }
            if j + 2 < k {
                a2[j] = lambda * q2[j] * q0[j + 2];
            }
        }
        let mut rhs: Vec<f64> = (0..k)
            .map(|j| q0[j] * y[j] + q1[j] * y[j + 1] + q2[j] * y[j + 2])
            .collect();
        // Banded LDL^T: L has unit diagonal and sub-diagonals l1, l2.
        let mut d = vec![0.0; k];
        let mut l1 = vec![0.0; k];
        let mut l2 = vec![0.0; k];
        for j in 0..k {
            let mut dj = a0[j];
            if j >= 1 {
                dj -= l1[j - 1] * l1[j - 1] * d[j - 1];
            }
            if j >= 2 {
                dj -= l2[j - 2] * l2[j - 2] * d[j - 2];
            }
            if dj <= 0.0 {
                return Err("spline: smoothing system not positive definite".into());
            }
            d[j] = dj;
            if j + 1 < k {
                let mut v = a1[j];
                if j >= 1 {
                    v -= l1[j - 1] * l2[j - 1] * d[j - 1];
                }
                l1[j] = v / dj;
            }
            if j + 2 < k {
                l2[j] = a2[j] / dj;
            }
        }
        // Solve L z = rhs, D w = z, L^T gamma = w (in place).
        for j in 0..k {
            if j >= 1 {
                rhs[j] -= l1[j - 1] * rhs[j - 1];
            }
            if j >= 2 {
                rhs[j] -= l2[j - 2] * rhs[j - 2];
            }
        }
        for j in 0..k {
            rhs[j] /= d[j];
        }
        for j in (0..k).rev() {
            if j + 1 < k {
                rhs[j] -= l1[j] * rhs[j + 1];
            }
            if j + 2 < k {
                rhs[j] -= l2[j] * rhs[j + 2];
            }
        }
        let gamma = rhs;
        let mut g = y.to_vec();
        for j in 0..k {
            g[j] -= lambda * q0[j] * gamma[j];
            g[j + 1] -= lambda * q1[j] * gamma[j];
            g[j + 2] -= lambda * q2[j] * gamma[j];
        }
        let mut m = vec![0.0; n];
        m[1..(k + 1)].copy_from_slice(&gamma[..k]);
        Ok(Self::from_values_and_second_derivatives(x, &g, &m))
    }

    fn from_values_and_second_derivatives(x: &[f64], y: &[f64], m: &[f64]) -> Self {
        let mut s = Self::empty();
        s.set_from_values_and_second_derivatives(x, y, m);
        s
    }

    fn set_from_values_and_second_derivatives(&mut self, x: &[f64], y: &[f64], m: &[f64]) {
        let n = x.len();
        let coef = &mut self.coef;
        coef.clear();
        for i in 0..n - 1 {
            let h = x[i + 1] - x[i];
            let a = y[i];
            let b = (y[i + 1] - y[i]) / h - h * (2.0 * m[i] + m[i + 1]) / 6.0;
            let c = 0.5 * m[i];
            let d = (m[i + 1] - m[i]) / (6.0 * h);
            coef.push([a, b, c, d]);
        }
        let span = x[n - 1] - x[0];
        let h = span / (n - 1) as f64;
        let uniform = x
            .iter()
            .enumerate()
            .all(|(i, &xi)| ((x[0] + i as f64 * h) - xi).abs() <= 1e-9 * span.abs().max(1e-300));
        self.x.clear();
        self.x.extend_from_slice(x);
        self.uniform = uniform;
        self.x0 = x[0];
        self.inv_h = 1.0 / h;
    }

    /// Knots.
    pub fn knots(&self) -> &[f64] {
        &self.x
    }

    /// Spline values at the knots.
    pub fn knot_values(&self) -> Vec<f64> {
        let n = self.x.len();
        let mut v: Vec<f64> = (0..n - 1).map(|i| self.coef[i][0]).collect();
        v.push(self.eval(self.x[n - 1]));
        v
    }

    /// Covered interval `[x_0, x_{n-1}]`.
    pub fn range(&self) -> (f64, f64) {
        (self.x[0], self.x[self.x.len() - 1])
    }

    /// True when the knots are uniform (O(1) interval look-up).
    pub fn is_uniform(&self) -> bool {
        self.uniform
    }

    #[inline]
    fn interval(&self, x: f64) -> usize {
        let last = self.x.len() - 2;
        if self.uniform {
            let f = (x - self.x0) * self.inv_h;
            if f <= 0.0 {
                0
            } else {
                // f > 0 here (or NaN, giving 0 as before): the signed conversion gives the
                // same index with fewer instructions than the saturating unsigned one
                ((f as i64) as usize).min(last)
            }
        } else {
            let p = self.x.partition_point(|&k| k <= x);
            p.saturating_sub(1).min(last)
        }
    }

    /// Value, slope and second derivative at `x` (linear continuation outside the knots).
    /// Always inlined: the contact search calls it twice per gap sample, and a caller that
    /// needs only the value and slope then drops the second derivative.
    #[inline(always)]
    pub fn eval3(&self, x: f64) -> (f64, f64, f64) {
        let n = self.x.len();
        if x < self.x[0] {
            let (a, b) = (self.coef[0][0], self.coef[0][1]);
            let t = x - self.x[0];
            return (a + b * t, b, 0.0);
        }
        if x > self.x[n - 1] {
            let i = n - 2;
            let h = self.x[n - 1] - self.x[i];
            let c = &self.coef[i];
            let y1 = c[0] + h * (c[1] + h * (c[2] + h * c[3]));
            let s1 = c[1] + h * (2.0 * c[2] + 3.0 * h * c[3]);
            return (y1 + s1 * (x - self.x[n - 1]), s1, 0.0);
        }
        let i = self.interval(x);
        let t = x - self.x[i];
        let c = &self.coef[i];
        (
            c[0] + t * (c[1] + t * (c[2] + t * c[3])),
            c[1] + t * (2.0 * c[2] + 3.0 * t * c[3]),
            2.0 * c[2] + 6.0 * t * c[3],
        )
    }

    /// Value and slope at `x`.
    #[inline]
    pub fn eval2(&self, x: f64) -> (f64, f64) {
        let (v, s, _) = self.eval3(x);
        (v, s)
    }

    /// Value at `x`.
    #[inline]
    pub fn eval(&self, x: f64) -> f64 {
        self.eval3(x).0
    }

    /// First derivative at `x`.
    #[inline]
    pub fn deriv(&self, x: f64) -> f64 {
        self.eval3(x).1
    }

    /// Second derivative at `x`.
    #[inline]
    pub fn deriv2(&self, x: f64) -> f64 {
        self.eval3(x).2
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_cubic_in_the_interior_and_knots_exactly() {
        // A natural spline reproduces a straight line exactly (tolerance 1e-12).
        let x: Vec<f64> = (0..20)
            .map(|i| i as f64 * 0.37 + (i as f64).sin() * 0.05)
            .collect();
        let y: Vec<f64> = x.iter().map(|&v| 2.0 * v - 1.0).collect();
        let s = CubicSpline::interpolate(&x, &y).unwrap();
        for t in [0.1, 1.3, 5.55, 7.0] {
            assert!((s.eval(t) - (2.0 * t - 1.0)).abs() < 1e-12);
            assert!((s.deriv(t) - 2.0).abs() < 1e-12);
            assert!(s.deriv2(t).abs() < 1e-10);
        }
        // passes through the knots of a sine (tolerance 1e-12)
        let y: Vec<f64> = x.iter().map(|v| v.sin()).collect();
        let s = CubicSpline::interpolate(&x, &y).unwrap();
        for (xi, yi) in x.iter().zip(&y) {
            assert!((s.eval(*xi) - yi).abs() < 1e-12);
        }
    }

    #[test]
    fn interpolation_converges_fourth_order() {
        // sin on [0, 3] with uniform knots: interior error O(h^4); halving h divides the
        // error by ~16 (accept > 12) away from the natural ends (within [1, 2]).
        let err = |n: usize| {
            let x: Vec<f64> = (0..=n).map(|i| 3.0 * i as f64 / n as f64).collect();
            let y: Vec<f64> = x.iter().map(|v| v.sin()).collect();
            let s = CubicSpline::interpolate(&x, &y).unwrap();
            assert!(s.is_uniform());
            (0..=100)
                .map(|k| 1.0 + k as f64 / 100.0)
                .map(|t| (s.eval(t) - t.sin()).abs())
                .fold(0.0, f64::max)
        };
        let (e1, e2) = (err(30), err(60));
        assert!(e1 / e2 > 12.0, "ratio {}", e1 / e2);
    }

    #[test]
    fn smoothing_limits_and_filter_response() {
        let n = 401;
        let h = 1e-4;
        let x: Vec<f64> = (0..n).map(|i| i as f64 * h).collect();
        // lambda -> 0 : interpolant
        let y: Vec<f64> = x.iter().map(|v| (v * 300.0).sin()).collect();
        let s = CubicSpline::smoothing(&x, &y, 1e-30).unwrap();
        for (xi, yi) in x.iter().zip(&y) {
            assert!((s.eval(*xi) - yi).abs() < 1e-9);
        }
        // a straight line is never changed (the penalty vanishes), tolerance 1e-12
        let yl: Vec<f64> = x.iter().map(|v| 3.0 * v + 0.5).collect();
        let s = CubicSpline::smoothing(&x, &yl, 1.0).unwrap();
        for (xi, yi) in x.iter().zip(&yl) {
            assert!((s.eval(*xi) - yi).abs() < 1e-12);
        }
        // filter response: a sinusoid at the cutoff wavelength keeps ~1/2 of its amplitude in
        // the middle of the range (accept 0.4..0.6), one 4x longer passes (> 0.95), one 4x
        // shorter is removed (< 0.02).
        let wl = 2e-3;
        let lam = lambda_for_cutoff(h, wl);
        for (wave, lo, hi) in [
            (wl, 0.4, 0.6),
            (4.0 * wl, 0.95, 1.01),
            (wl / 4.0, 0.0, 0.02),
        ] {
            let k = 2.0 * std::f64::consts::PI / wave;
            let y: Vec<f64> = x.iter().map(|v| (k * v).cos()).collect();
            let s = CubicSpline::smoothing(&x, &y, lam).unwrap();
            // amplitude by projection over the central half of the range
            let (mut c, mut ss, mut cc) = (0.0, 0.0, 0.0);
            for &v in &x[n / 4..3 * n / 4] {
                c += s.eval(v) * (k * v).cos();
                ss += s.eval(v) * (k * v).sin();
                cc += (k * v).cos() * (k * v).cos();
            }
            let amp = (c * c + ss * ss).sqrt() / cc;
            assert!(amp > lo && amp < hi, "wave {wave}: amplitude {amp}");
        }
    }

    #[test]
    fn bad_input_is_an_error() {
        assert!(CubicSpline::interpolate(&[0.0, 0.0], &[1.0, 2.0]).is_err());
        assert!(CubicSpline::interpolate(&[0.0], &[1.0]).is_err());
        assert!(CubicSpline::smoothing(&[0.0, 1.0, 2.0], &[1.0, 2.0], 1.0).is_err());
        assert!(CubicSpline::smoothing(&[0.0, 1.0, 2.0], &[1.0, 2.0, 0.0], -1.0).is_err());
    }
}
