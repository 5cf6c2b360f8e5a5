//! Modal Timoshenko rail: mode frequencies, shape functions and the exact (first-order-hold)
//! integration of the modal equations.
//!
//! # Equations (`docs/track.md`)
//! A rail of calculation length `l_r`, simply supported at both ends, with the mass-normalised
//! shape functions `sqrt(2/(m_r l_r)) sin(k pi x / l_r)` (deflection) and
//! `sqrt(2/(rho I l_r)) cos(k pi x / l_r)` (section rotation). With `lambda = k pi / l_r` the
//! bending mode `k` obeys
//!
//! ```text
//! [q'']   [ a  -b ] [q]   [f]      a = kappa G A lambda^2 / m_r
//! [w''] + [-b   c ] [w] = [0],     b = kappa G A lambda / sqrt(m_r rho I)
//!                                  c = kappa G A / (rho I) + E I lambda^2 / (rho I)
//! ```
//!
//! where `f = sqrt(2/(m_r l_r)) sum_i sin(lambda x_i) F_i` is the modal force of point forces
//! `F_i` at `x_i`. Torsion mode `k`: `q'' + (G K / (rho I_0)) lambda^2 q = f`, with
//! `f = sqrt(2/(rho I_0 l_r)) sum_i sin(lambda x_i) M_i`.
//!
//! The symmetric 2x2 block is diagonalised once, `[q, w]^T = V eta`, `V = [[p1, p2], [r1, r2]]`
//! orthonormal, so every bending mode becomes two undamped oscillators
//! `eta_m'' + omega_m^2 eta_m = p_m f` (the lower "bending" branch and the upper "shear" branch),
//! and `q = sum_m p_m eta_m`. The torsion mode is one oscillator with `p = 1`.
//!
//! # Exact integration over a step h
//! For `eta'' + omega^2 eta = g(tau)` with the forcing extrapolated linearly,
//! `g(tau) = g_n + r (g_n - g_{n-1}) tau / h` (`r` = ramp weight; the track uses `r = 2 phi`,
//! i.e. plain linear extrapolation for Zhai's phi = 1/2 and a zero-order hold on restart):
//!
//! ```text
//! eta_{n+1} = C eta + S v + D0 g_n + r D1 dg          C = cos(omega h), S = sin(omega h)/omega
//! v_{n+1}   = -omega sin(omega h) eta + C v + V0 g_n + r V1 dg
//! D0 = (1 - C)/omega^2, D1 = (h - S)/(omega^2 h), V0 = S, V1 = (1 - C)/(omega^2 h)
//! ```
//!
//! The homogeneous part is exact for any `omega h` (no numerical damping or period error);
//! the forcing is extrapolated explicitly from `t_n`, `t_{n-1}`. As `omega -> 0` the
//! coefficients tend to `h^2/2, h^2/6, h, h/2`: Zhai's method with phi = 1/2 and psi = 1/6
//! (psi = 1/2 would weight the displacement ramp three times more; that choice was measured
//! unstable with the fastener coupling at h = 1e-4 s, see `flexible.rs`).
//! For `omega h < 1e-3` the coefficients use Taylor series to avoid cancellation.

use serde::{Deserialize, Serialize};

/// Section properties of one bending plane of the rail.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BendingSection {
    /// Young's modulus E (Pa).
    pub e: f64,
    /// Shear modulus G (Pa).
    pub g: f64,
    /// Density rho (kg/m^3).
    pub rho: f64,
    /// Mass per unit length m_r = rho A (kg/m).
    pub m_r: f64,
    /// Second moment of area of the bending plane (m^4).
    pub i: f64,
    /// Shear coefficient kappa.
    pub kappa: f64,
}

impl BendingSection {
    /// Cross-section area A = m_r / rho (m^2).
    pub fn area(&self) -> f64 {
        self.m_r / self.rho
    }

    /// Coefficients (a, b, c) of the mass-normalised 2x2 block of mode `k` on span `l`.
    pub fn block(&self, k: usize, l: f64) -> (f64, f64, f64) {
        let lam = k as f64 * std::f64::consts::PI / l;
        let kga = self.kappa * self.g * self.area();
        let rho_i = self.rho * self.i;
        let a = kga * lam * lam / self.m_r;
        let b = kga * lam / (self.m_r * rho_i).sqrt();
        let c = kga / rho_i + self.e * self.i * lam * lam / rho_i;
        (a, b, c)
    }

    /// Closed-form natural frequencies (rad/s) of mode `k` of the simply supported Timoshenko
    /// beam, from the frequency equation
    /// `rho A rho I w^4 - w^2 [rho A (E I l^2 + kGA) + rho I kGA l^2] + kGA E I l^4 = 0`
    /// (l = k pi / span), lower (bending) and upper (shear) branch.
    pub fn closed_form_frequencies(&self, k: usize, span: f64) -> (f64, f64) {
        let lam = k as f64 * std::f64::consts::PI / span;
        let kga = self.kappa * self.g * self.area();
        let ra = self.m_r;
        let ri = self.rho * self.i;
        let ei = self.e * self.i;
        let qa = ra * ri;
        let qb = -(ra * (ei * lam * lam + kga) + ri * kga * lam * lam);
        let qc = kga * ei * lam.powi(4);
        let disc = (qb * qb - 4.0 * qa * qc).max(0.0).sqrt();
        // Numerically stable roots of the quadratic in w^2.
        let big = (-qb + disc) / (2.0 * qa);
        let small = qc / (qa * big);
        (small.sqrt(), big.sqrt())
    }
}

/// Static modal data of one family (lateral, vertical or torsion) of rail modes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModalFamily {
    /// Number of modes N.
    pub n_modes: usize,
    /// Oscillators per mode: 2 (bending: q, w) or 1 (torsion).
    pub per_mode: usize,
    /// Oscillator circular frequencies (rad/s), index `k * per_mode + b` for mode k+1.
    pub omega: Vec<f64>,
    /// Participation of each oscillator in the deflection coordinate q (and of f in its force).
    pub p: Vec<f64>,
    /// Participation of each oscillator in the rotation coordinate w (0 for torsion).
    pub r: Vec<f64>,
    /// Static compliance dq/df of each mode.
    pub stat_q: Vec<f64>,
    /// Static rotation response dw/df of each mode (0 for torsion).
    pub stat_w: Vec<f64>,
    /// `true` for the upper (shear) branch oscillator of a bending mode.
    pub upper: Vec<bool>,
}

impl ModalFamily {
    /// Bending family of `n` modes on span `l`.
    pub fn bending(sec: &BendingSection, n: usize, l: f64) -> Self {
        let mut fam = ModalFamily {
            n_modes: n,
            per_mode: 2,
            omega: Vec::with_capacity(2 * n),
            p: Vec::with_capacity(2 * n),
            r: Vec::with_capacity(2 * n),
            stat_q: Vec::with_capacity(n),
            stat_w: Vec::with_capacity(n),
            upper: Vec::with_capacity(2 * n),
        };
        for k in 1..=n {
            let (a, b, c) = sec.block(k, l);
            // Symmetric [[a, d], [d, c]] with d = -b: Jacobi rotation.
            let d = -b;
            let th = 0.5 * (2.0 * d).atan2(a - c);
            let (s, co) = th.sin_cos();
            let l1 = a * co * co + 2.0 * d * s * co + c * s * s;
            let l2 = a * s * s - 2.0 * d * s * co + c * co * co;
            // v1 = (co, s), v2 = (-s, co): q = co e1 - s e2, w = s e1 + co e2.
            fam.omega.push(l1.max(0.0).sqrt());
            fam.omega.push(l2.max(0.0).sqrt());
            fam.upper.push(l1 > l2);
            fam.upper.push(l2 >= l1);
            fam.p.push(co);
            fam.p.push(-s);
            fam.r.push(s);
            fam.r.push(co);
            let det = a * c - b * b;
            fam.stat_q.push(c / det);
            fam.stat_w.push(b / det);
        }
        fam
    }

    /// Torsion family of `n` modes on span `l`: `omega_k = (k pi / l) sqrt(G K / (rho I_0))`.
    pub fn torsion(gk: f64, rho_i0: f64, n: usize, l: f64) -> Self {
        let mut fam = ModalFamily {
            n_modes: n,
            per_mode: 1,
            omega: Vec::with_capacity(n),
            p: vec![1.0; n],
            r: vec![0.0; n],
            stat_q: Vec::with_capacity(n),
            stat_w: vec![0.0; n],
            upper: vec![false; n],
        };
        for k in 1..=n {
            let lam = k as f64 * std::f64::consts::PI / l;
            let w2 = gk / rho_i0 * lam * lam;
            fam.omega.push(w2.sqrt());
            fam.stat_q.push(1.0 / w2);
        }
        fam
    }

    /// Number of oscillators.
    pub fn n_osc(&self) -> usize {
        self.n_modes * self.per_mode
    }

    /// The two frequencies (lower, upper) of bending mode `k` (1-based), rad/s.
    pub fn mode_frequencies(&self, k: usize) -> (f64, f64) {
        let i = (k - 1) * self.per_mode;
        if self.per_mode == 2 {
            let (a, b) = (self.omega[i], self.omega[i + 1]);
            (a.min(b), a.max(b))
        } else {
            (self.omega[i], self.omega[i])
        }
    }
}

/// Exact-step coefficients of one oscillator for step h (see module docs).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct StepCoeffs {
    pub c: f64,
    pub s: f64,
    pub ws: f64,
    pub d0: f64,
    pub d1: f64,
    pub v0: f64,
    pub v1: f64,
}

impl StepCoeffs {
    /// Coefficients for `eta'' + omega^2 eta = g` over step `h`.
    pub fn new(omega: f64, h: f64) -> Self {
        let x = omega * h;
        if x < 1e-3 {
            // Taylor series in x (relative truncation error < 1e-13).
            let x2 = x * x;
            let h2 = h * h;
            StepCoeffs {
                c: 1.0 - x2 / 2.0 + x2 * x2 / 24.0,
                s: h * (1.0 - x2 / 6.0 + x2 * x2 / 120.0),
                ws: omega * omega * h * (1.0 - x2 / 6.0 + x2 * x2 / 120.0),
                d0: h2 * (0.5 - x2 / 24.0 + x2 * x2 / 720.0),
                d1: h2 * (1.0 / 6.0 - x2 / 120.0 + x2 * x2 / 5040.0),
                v0: h * (1.0 - x2 / 6.0 + x2 * x2 / 120.0),
                v1: h * (0.5 - x2 / 24.0 + x2 * x2 / 720.0),
            }
        } else {
            let (sn, cs) = x.sin_cos();
            let w2 = omega * omega;
            StepCoeffs {
                c: cs,
                s: sn / omega,
                ws: omega * sn,
                d0: (1.0 - cs) / w2,
                d1: (h - sn / omega) / (w2 * h),
                v0: sn / omega,
                v1: (1.0 - cs) / (w2 * h),
            }
        }
    }
}

/// Fill `out[k] = sin((k+1) t)` for k = 0..out.len() by the Chebyshev recurrence
/// `sin((k+1)t) = 2 cos t sin(kt) - sin((k-1)t)` (one sin/cos call in total).
#[inline]
pub fn sin_series(t: f64, out: &mut [f64]) {
    let (s1, c1) = t.sin_cos();
    let c2 = 2.0 * c1;
    let mut prev = 0.0;
    let mut cur = s1;
    for o in out.iter_mut() {
        *o = cur;
        let next = c2 * cur - prev;
        prev = cur;
        cur = next;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sec() -> BendingSection {
        BendingSection {
            e: 2.059e11,
            g: 2.059e11 / 2.6,
            rho: 7860.0,
            m_r: 60.64,
            i: 3.217e-5,
            kappa: 0.5329,
        }
    }

    #[test]
    fn low_modes_tend_to_euler_bernoulli() {
        // Mode 1 of a 40 m span: shear/rotary corrections are O((k pi r / l)^2) ~ 1e-5.
        let s = sec();
        let fam = ModalFamily::bending(&s, 3, 40.0);
        let lam = std::f64::consts::PI / 40.0;
        let eb = lam * lam * (s.e * s.i / s.m_r).sqrt();
        let (lo, _) = fam.mode_frequencies(1);
        assert!((lo / eb - 1.0).abs() < 1e-4, "{lo} vs {eb}");
    }

    #[test]
    fn step_coeffs_exact_for_free_and_forced_oscillator() {
        // Free vibration: 1000 exact steps of omega h = 2.5 give cos(omega t) to 1e-9.
        let (w, h) = (25_000.0, 1e-4);
        let c = StepCoeffs::new(w, h);
        let (mut e, mut v) = (1.0, 0.0);
        for _ in 0..1000 {
            let en = c.c * e + c.s * v;
            v = -c.ws * e + c.c * v;
            e = en;
        }
        assert!((e - (w * 1000.0 * h).cos()).abs() < 1e-9);
        // Constant force g from rest: eta = g (1 - cos w t)/w^2.
        let g = 3.0;
        let (mut e, mut v) = (0.0, 0.0);
        for _ in 0..100 {
            let en = c.c * e + c.s * v + c.d0 * g;
            v = -c.ws * e + c.c * v + c.v0 * g;
            e = en;
        }
        let exact = g * (1.0 - (w * 100.0 * h).cos()) / (w * w);
        assert!((e - exact).abs() < 1e-9 * g / (w * w));
    }

    #[test]
    fn chebyshev_series_matches_sin() {
        let mut out = [0.0; 150];
        sin_series(0.7, &mut out);
        for (k, o) in out.iter().enumerate() {
            assert!((o - (0.7 * (k + 1) as f64).sin()).abs() < 1e-12);
        }
    }
}
