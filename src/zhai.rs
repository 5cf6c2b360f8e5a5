//! Zhai's two-step explicit integration method (W. Zhai, "Two simple fast integration methods
//! for large-scale dynamic problems in engineering", Int. J. Numer. Meth. Engng 39 (1996)
//! 4199-4214), as documented in `docs/solver.md`.
//!
//! # Scheme
//! For second-order DOFs with displacement `X`, velocity `V` and acceleration `A = M^-1 F`:
//!
//! ```text
//! X(n+1) = X(n) + V(n) h + (1/2 + psi) A(n) h^2 - psi A(n-1) h^2
//! V(n+1) = V(n) + (1 + phi) A(n) h - phi A(n-1) h
//! A(n+1) = M^-1 F(X(n+1), V(n+1), t(n+1))      (computed by the caller)
//! ```
//!
//! with `psi = phi = 1/2` by default. On the first step (no `A(n-1)` yet) and after any restart
//! (for example a change of the step size, where `A(n-1)` belongs to a different `h`), the
//! scheme starts with `psi = phi = 0`, i.e. a second-order Taylor predictor for `X` and an
//! explicit Euler step for `V`; the local error of that single start step is O(h^2) in `V`,
//! which leaves the global accuracy second order.
//!
//! First-order states `y' = f(y, t)` (the serial damper lengths) advance with the matching
//! explicit two-step rule `y(n+1) = y(n) + h ((1 + phi) f(n) - phi f(n-1))`; for `phi = 1/2`
//! this is the second-order Adams-Bashforth method. The first step is explicit Euler.
//!
//! # Stability
//! For the undamped oscillator `x'' = -omega^2 x` the state `(x, h v, h^2 a(n-1))` is mapped by
//! the amplification matrix
//!
//! ```text
//! [ 1 - (1/2 + psi) W^2   1   -psi ]
//! [ -(1 + phi) W^2        1   -phi ]      W = omega h
//! [ -W^2                  0    0   ]
//! ```
//!
//! whose spectral radius stays at 1 (no numerical damping) up to `W = 2` for
//! `psi = phi = 1/2`, the stability limit published by Zhai (1996), the same as the central
//! difference method: the step must satisfy `h <= 2 / omega_max`. The test `tests/zhai.rs`
//! derives this from the matrix numerically. [`STABILITY_LIMIT_OMEGA_H`] holds the value.
//!
//! # Change of step
//! The spec's rule is a restart (`first = true`) after a change of step size. Each restart step
//! is only first-order accurate in `V`, harmless when rare but first order overall if the step
//! changes every step (measured in `tests/zhai.rs`). [`predict_variable_step`] is an optional
//! extension that rescales the history terms by `h / h_prev` and stays second order through
//! step changes (variable-step Adams-Bashforth-2 for `V`).
//!
//! # Stiff damping of velocities (the wheelsets on their creep forces, [`damp_implicitly`])
//! Velocities with a strong damping, `M v' = -D v + f` (a wheelset on its creep forces: the
//! longitudinal creep force damps the combination of longitudinal motion and spin at a rate
//! `f11 (1 / m_w + R^2 / I_wy) / V` summed over the wheels, about 1300 1/s for the default
//! locomotive), are stable in the two-step rule only for `lambda h < 1` for every eigenvalue
//! `lambda` of `M^-1 D` (`phi = 1/2`: the roots of `z^2 - (1 - 3x/2) z - x/2` with
//! `x = lambda h`; at `x = 1` one is -1), and the second root `z ~ -x/2` makes the velocity
//! alternate from step to step well before that. [`damp_implicitly`] takes the damping with
//! the trapezoidal rule and the rest with the two-step rule (an implicit-explicit split:
//! `f = M A + D V` explicit, `-D V` implicit):
//!
//! ```text
//! (M + h D / 2) V(n+1) = M V*(n+1) + h D ((1/2 + phi) V(n) - phi V(n-1))
//! ```
//!
//! where `V*` is the velocity of the explicit predictor. With `D = 0` it is the explicit
//! scheme; for any bounded `D` the change from it is `O(h^3)` per step (the scheme stays
//! second order for `phi = 1/2`; `D` only needs to approximate the damping), and for the
//! damping alone it is A-stable (factor `(1 - x/2) / (1 + x/2)` per step).
//!
//! All functions work in place on caller-owned slices and never allocate.

use nalgebra::{SMatrix, SVector};
use serde::{Deserialize, Serialize};

/// Critical `omega h` of the scheme with `psi = phi = 1/2` for an undamped oscillator
/// (Zhai 1996; confirmed numerically from the amplification matrix in `tests/zhai.rs`).
pub const STABILITY_LIMIT_OMEGA_H: f64 = 2.0;

/// Largest stable step (s) of the scheme with `psi = phi = 1/2` for a system whose highest
/// undamped natural circular frequency is `omega_max` (rad/s): `2 / omega_max`. A practical
/// step keeps a margin below it (damping and nonlinear contact stiffening shift the limit).
/// Returns `f64::INFINITY` for `omega_max <= 0` (no oscillatory mode).
pub fn max_stable_step(omega_max: f64) -> f64 {
    if omega_max > 0.0 {
        STABILITY_LIMIT_OMEGA_H / omega_max
    } else {
        f64::INFINITY
    }
}

/// The two free parameters of Zhai's method.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ZhaiParams {
    /// Displacement parameter `psi`.
    pub psi: f64,
    /// Velocity parameter `phi`.
    pub phi: f64,
}

impl Default for ZhaiParams {
    /// `psi = phi = 1/2`, the values of the specification.
    fn default() -> Self {
        Self { psi: 0.5, phi: 0.5 }
    }
}

/// The velocities `V(n+1)` of `N` DOFs with the stiff linear damping matrix `d` (symmetric,
/// positive semi-definite, from the state of t_n) taken implicitly (module docs), in place:
/// `v` holds the explicit predictor's `V(n+1)` and receives the result; `v_n`, `v_prev` the
/// velocities of t_n and t_{n-1}; `mass` the DOFs' (diagonal) masses; `phi` Zhai's parameter
/// (0 on a first or restart step, where `v_prev` is not used). A zero `d`, or one for which
/// `M + h d / 2` is not positive definite (not finite), leaves `v` unchanged. On the stack.
pub fn damp_implicitly<const N: usize>(
    v: &mut [f64; N],
    v_n: &[f64; N],
    v_prev: &[f64; N],
    mass: &[f64; N],
    d: &[[f64; N]; N],
    h: f64,
    phi: f64,
) {
    if d.iter().flatten().all(|&x| x == 0.0) {
        return;
    }
    let history: [f64; N] = std::array::from_fn(|i| {
        if phi == 0.0 {
            0.5 * v_n[i]
        } else {
            (0.5 + phi) * v_n[i] - phi * v_prev[i]
        }
    });
    let a = SMatrix::<f64, N, N>::from_fn(|i, j| {
        let m = if i == j { mass[i] } else { 0.0 };
        m + 0.5 * h * d[i][j]
    });
    let rhs = SVector::<f64, N>::from_fn(|i, _| {
        mass[i] * v[i] + h * (0..N).map(|j| d[i][j] * history[j]).sum::<f64>()
    });
    if let Some(ch) = a.cholesky() {
        let x = ch.solve(&rhs);
        if x.iter().all(|y| y.is_finite()) {
            for (vi, xi) in v.iter_mut().zip(x.iter()) {
                *vi = *xi;
            }
        }
    }
}

/// One predictor step for second-order DOFs, in place:
/// `X(n+1) = X + V h + (1/2 + psi) A h^2 - psi A_prev h^2`,
/// `V(n+1) = V + (1 + phi) A h - phi A_prev h`.
///
/// `first = true` uses `psi = phi = 0` (no `A_prev` yet, or after a restart); `a_prev` is then
/// not read (it may be empty). All slices must have the same length (checked in debug builds;
/// in release builds the shortest common length is used). No allocation.
pub fn predict(
    x: &mut [f64],
    v: &mut [f64],
    a: &[f64],
    a_prev: &[f64],
    h: f64,
    p: ZhaiParams,
    first: bool,
) {
    debug_assert_eq!(x.len(), v.len());
    debug_assert_eq!(x.len(), a.len());
    let h2 = h * h;
    if first {
        let cx = 0.5 * h2;
        for ((xi, vi), &ai) in x.iter_mut().zip(v.iter_mut()).zip(a) {
            *xi += *vi * h + cx * ai;
            *vi += h * ai;
        }
    } else {
        debug_assert_eq!(x.len(), a_prev.len());
        let cx = (0.5 + p.psi) * h2;
        let cxp = p.psi * h2;
        let cv = (1.0 + p.phi) * h;
        let cvp = p.phi * h;
        for (((xi, vi), &ai), &api) in x.iter_mut().zip(v.iter_mut()).zip(a).zip(a_prev) {
            *xi += *vi * h + cx * ai - cxp * api;
            *vi += cv * ai - cvp * api;
        }
    }
}

/// Variable-step form of [`predict`] (an extension, not in the spec): with the step ratio
/// `r = h / h_prev`, the history terms are scaled so that `(A - A_prev) / h_prev` stays the
/// estimate of the jerk:
/// `X(n+1) = X + V h + (1/2 + psi r) A h^2 - psi r A_prev h^2`,
/// `V(n+1) = V + (1 + phi r) A h - phi r A_prev h`.
/// For `r = 1` this is [`predict`]; for `phi = 1/2` the velocity update is the variable-step
/// Adams-Bashforth-2 rule, so a change of step keeps second-order accuracy without the
/// `psi = phi = 0` restart. `h_prev <= 0` or non-finite falls back to the restart step.
/// No allocation.
pub fn predict_variable_step(
    x: &mut [f64],
    v: &mut [f64],
    a: &[f64],
    a_prev: &[f64],
    h: f64,
    h_prev: f64,
    p: ZhaiParams,
) {
    if !(h_prev.is_finite() && h_prev > 0.0) {
        predict(x, v, a, a_prev, h, p, true);
        return;
    }
    let r = h / h_prev;
    let q = ZhaiParams {
        psi: p.psi * r,
        phi: p.phi * r,
    };
    predict(x, v, a, a_prev, h, q, false);
}

/// One step for first-order states, in place: `y(n+1) = y + h ((1 + phi) f - phi f_prev)`.
///
/// `first = true` is explicit Euler (`f_prev` not read). No allocation.
pub fn predict_first_order(
    y: &mut [f64],
    f: &[f64],
    f_prev: &[f64],
    h: f64,
    phi: f64,
    first: bool,
) {
    debug_assert_eq!(y.len(), f.len());
    if first {
        for (yi, &fi) in y.iter_mut().zip(f) {
            *yi += h * fi;
        }
    } else {
        debug_assert_eq!(y.len(), f_prev.len());
        let c = (1.0 + phi) * h;
        let cp = phi * h;
        for ((yi, &fi), &fpi) in y.iter_mut().zip(f).zip(f_prev) {
            *yi += c * fi - cp * fpi;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn max_stable_step_values() {
        assert_eq!(max_stable_step(1000.0), 2e-3);
        assert_eq!(max_stable_step(0.0), f64::INFINITY);
    }

    /// Constant acceleration: the scheme is exact for a quadratic trajectory (any psi, phi,
    /// because A_prev = A), a closed-form check of the coefficients.
    #[test]
    fn exact_for_constant_acceleration() {
        let g = -9.81;
        let h = 0.01;
        let mut x = [1.0];
        let mut v = [2.0];
        let a = [g];
        predict(&mut x, &mut v, &a, &[], h, ZhaiParams::default(), true);
        for _ in 1..100 {
            predict(&mut x, &mut v, &a, &a, h, ZhaiParams::default(), false);
        }
        let t = 100.0 * h;
        let x_ref = 1.0 + 2.0 * t + 0.5 * g * t * t;
        let v_ref = 2.0 + g * t;
        assert!((x[0] - x_ref).abs() < 1e-12, "x {} vs {}", x[0], x_ref);
        assert!((v[0] - v_ref).abs() < 1e-12, "v {} vs {}", v[0], v_ref);
    }

    /// Linear f(t) = t: the Adams-Bashforth-2 rule integrates it exactly after the first
    /// (Euler) step, whose error is h^2/2.
    #[test]
    fn first_order_linear_rate() {
        let h = 0.1;
        let mut y = [0.0];
        let mut f_prev = [0.0];
        for n in 0..10 {
            let f = [n as f64 * h];
            predict_first_order(&mut y, &f, &f_prev, h, 0.5, n == 0);
            f_prev = f;
        }
        // Exact integral of t over [0, 1] is 0.5. The Euler start step gives 0 instead of
        // h^2/2; AB2 is exact for linear f afterwards.
        let y_ref = 0.5 - 0.5 * h * h;
        assert!((y[0] - y_ref).abs() < 1e-12, "{} vs {}", y[0], y_ref);
    }
}
