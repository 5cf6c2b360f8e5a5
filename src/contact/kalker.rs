//! Kalker's creep coefficients C11, C22, C23 of the linear theory of rolling contact for an
//! elliptic contact patch.
//!
//! # Source
//! J.J. Kalker, *Three-dimensional elastic bodies in rolling contact*, Kluwer 1990, Table E.3,
//! as tabulated and interpolated in the `linrol` routine of E. Vollebregt's CONTACT
//! (`src/m_hertz.f90`, Apache-2.0); the table is reproduced in
//! `tests/data/kalker-coefficients.md` (read by the tests) and discussed in `docs/contact.md`.
//!
//! Linear theory (forces on the wheel, creepages wheel minus rail):
//! `F_x = -G a b C11 xi_x`, `F_y = -G a b (C22 xi_y + sqrt(a b) C23 phi)`.
//!
//! # Interpolation (the rule CONTACT applies)
//! With `g = min(a/b, b/a)` and the table chosen by whether `a <= b` or `a > b`:
//! 1. for `g >= 0.101`: rows are 0.1 apart; the row index is `floor(10 g - 0.005)` and the
//!    coefficients are interpolated **linearly in g on C** between that row and the next, for
//!    each of the three Poisson columns nu = 0, 0.25, 0.5;
//! 2. then the three column values are combined by the quadratic Lagrange polynomial in nu
//!    through 0, 0.25, 0.5 applied to **1/C** (not to C): `1/C(nu) = sum_i l_i(nu) / C_i`;
//! 3. for `g < 0.101` (very slender ellipses) the closed-form asymptotes for `g -> 0` are used:
//!    - `a < b`: `C11 = pi^2 / (4 (1 - nu))`, `C22 = pi^2 / 4`,
//!      `C23 = pi sqrt(g) / (3 (1 - nu)) (1 + nu (ln(16/g) - 5))`;
//!    - `a > b`, with `L = ln(16 / g^2)`:
//!      `C11 = 2 pi / ((L - 2 nu) g) (1 + (3 - ln 4) / (L - 2 nu))`,
//!      `C22 = 2 pi / g (1 + (1 - nu)(3 - ln 4) / ((1 - nu) L + 2 nu)) / ((1 - nu) L + 2 nu)`,
//!      `C23 = 2 pi / (3 g^1.5 ((1 - nu) L - 2 + 4 nu))`.
//!
//! CONTACT switches to the asymptotes below `g = 0.101`, so the coefficients jump slightly there
//! (by a few per cent); this module reproduces that behaviour rather than smoothing it.
//!
//! Bad input (`a` or `b` not positive or not finite) falls back to the circular patch `a = b`;
//! `nu` is used as given (the Lagrange rule extrapolates outside 0..0.5).

/// Table rows `g = 0.1, 0.2, .., 1.0`; per row `[C11; 3], [C22; 3], [C23; 3]` for
/// `nu = 0, 0.25, 0.5`. Case `a <= b`, `g = a / b`. (Tabulated data: a 3.14 here is a
/// coefficient, not pi.)
#[allow(clippy::approx_constant)]
const TABLE_A_LE_B: [[[f64; 3]; 3]; 10] = [
    [
        [2.51, 3.31, 4.85],
        [2.51, 2.52, 2.53],
        [0.334, 0.473, 0.731],
    ],
    [
        [2.59, 3.37, 4.81],
        [2.59, 2.63, 2.66],
        [0.483, 0.603, 0.809],
    ],
    [
        [2.68, 3.44, 4.80],
        [2.68, 2.75, 2.81],
        [0.607, 0.715, 0.889],
    ],
    [
        [2.78, 3.53, 4.82],
        [2.78, 2.88, 2.98],
        [0.720, 0.823, 0.977],
    ],
    [[2.88, 3.62, 4.83], [2.88, 3.01, 3.14], [0.827, 0.929, 1.07]],
    [[2.98, 3.72, 4.91], [2.98, 3.14, 3.31], [0.930, 1.03, 1.18]],
    [[3.09, 3.81, 4.97], [3.09, 3.28, 3.48], [1.03, 1.14, 1.29]],
    [[3.19, 3.91, 5.05], [3.19, 3.41, 3.65], [1.13, 1.25, 1.40]],
    [[3.29, 4.01, 5.12], [3.29, 3.54, 3.82], [1.23, 1.36, 1.51]],
    [[3.40, 4.12, 5.20], [3.40, 3.67, 3.98], [1.33, 1.47, 1.63]],
];

/// As [`TABLE_A_LE_B`] for the case `a > b`, `g = b / a`.
const TABLE_A_GT_B: [[[f64; 3]; 3]; 10] = [
    [[10.7, 11.7, 12.9], [10.7, 12.8, 16.0], [12.2, 14.6, 18.0]],
    [[6.96, 7.78, 8.82], [6.96, 8.14, 9.79], [5.72, 6.63, 7.89]],
    [[5.57, 6.34, 7.34], [5.57, 6.40, 7.51], [3.79, 4.32, 5.01]],
    [[4.84, 5.57, 6.57], [4.84, 5.48, 6.31], [2.88, 3.24, 3.70]],
    [[4.37, 5.10, 6.11], [4.37, 4.90, 5.56], [2.35, 2.62, 2.96]],
    [[4.06, 4.78, 5.80], [4.06, 4.50, 5.04], [2.01, 2.23, 2.50]],
    [[3.82, 4.54, 5.58], [3.82, 4.21, 4.67], [1.76, 1.95, 2.18]],
    [[3.65, 4.36, 5.42], [3.65, 3.99, 4.39], [1.58, 1.75, 1.94]],
    [[3.51, 4.22, 5.30], [3.51, 3.81, 4.16], [1.44, 1.59, 1.77]],
    [[3.40, 4.12, 5.20], [3.40, 3.67, 3.98], [1.33, 1.47, 1.63]],
];

/// Below this `g = min(a/b, b/a)` the asymptotic formulas replace the table (CONTACT's value).
pub const ASYMPTOTE_THRESHOLD: f64 = 0.101;

/// Kalker's coefficients `(C11, C22, C23)` for semi-axes `a` (rolling direction) and `b`
/// (lateral) and Poisson ratio `nu`, interpolated as CONTACT does (see the module docs).
pub fn coefficients(a: f64, b: f64, nu: f64) -> (f64, f64, f64) {
    let a_over_b = if a > 0.0 && b > 0.0 && a.is_finite() && b.is_finite() {
        a / b
    } else {
        1.0
    };
    let (a_le_b, g) = if a_over_b <= 1.0 {
        (true, a_over_b)
    } else {
        (false, 1.0 / a_over_b)
    };
    if g < ASYMPTOTE_THRESHOLD {
        return asymptotes(a_le_b, g, nu);
    }
    let table = if a_le_b { &TABLE_A_LE_B } else { &TABLE_A_GT_B };
    // Row index as in CONTACT: floor(10 g - 0.005), 1-based there; `lower` is the 0-based index
    // of the row at g = 0.1 * row. With g in [0.101, 1] this is 1..=9 (1-based).
    let row = ((10.0 * g - 0.005).floor() as usize).clamp(1, 9);
    let w = 10.0 * g - row as f64; // weight of the upper row
    let lo = &table[row - 1];
    let hi = &table[row];
    // Lagrange basis in nu through 0, 0.25, 0.5.
    let l0 = 8.0 * (nu - 0.25) * (nu - 0.5);
    let l1 = -16.0 * nu * (nu - 0.5);
    let l2 = 8.0 * nu * (nu - 0.25);
    let mut out = [0.0; 3];
    for (c, o) in out.iter_mut().enumerate() {
        let col = |k: usize| w * hi[c][k] + (1.0 - w) * lo[c][k];
        let inv = l0 / col(0) + l1 / col(1) + l2 / col(2);
        *o = 1.0 / inv;
    }
    (out[0], out[1], out[2])
}

/// Closed-form `g -> 0` asymptotes (CONTACT `linrol`).
fn asymptotes(a_le_b: bool, g: f64, nu: f64) -> (f64, f64, f64) {
    use std::f64::consts::PI;
    let g = g.max(1e-12);
    if a_le_b {
        let c11 = PI * PI / (4.0 * (1.0 - nu));
        let c22 = PI * PI / 4.0;
        let c23 = PI * g.sqrt() / (3.0 * (1.0 - nu)) * (1.0 + nu * ((16.0 / g).ln() - 5.0));
        (c11, c22, c23)
    } else {
        let l = (16.0 / (g * g)).ln();
        let k = 3.0 - 4.0_f64.ln();
        let c11 = 2.0 * PI / ((l - 2.0 * nu) * g) * (1.0 + k / (l - 2.0 * nu));
        let d = (1.0 - nu) * l + 2.0 * nu;
        let c22 = 2.0 * PI / g * (1.0 + (1.0 - nu) * k / d) / d;
        let c23 = 2.0 * PI / (3.0 * g.powf(1.5) * ((1.0 - nu) * l - 2.0 + 4.0 * nu));
        (c11, c22, c23)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circle_nu_025_is_table_node() {
        let (c11, c22, c23) = coefficients(1.0, 1.0, 0.25);
        assert!((c11 - 4.12).abs() < 1e-12);
        assert!((c22 - 3.67).abs() < 1e-12);
        assert!((c23 - 1.47).abs() < 1e-12);
    }

    #[test]
    fn bad_input_is_circle() {
        assert_eq!(coefficients(-1.0, 2.0, 0.28), coefficients(1.0, 1.0, 0.28));
        assert_eq!(
            coefficients(f64::NAN, 2.0, 0.28),
            coefficients(1.0, 1.0, 0.28)
        );
    }
}
