//! Kik-Piotrowski semi-Hertzian normal contact: the normal force, pressure and patch of one
//! contact from the undeformed gap across it, for conformal and non-elliptic zones where the
//! Hertz ellipse of the local curvatures is poor.
//!
//! # Method (W. Kik and J. Piotrowski, 1996; J. Piotrowski and W. Kik, *Vehicle System
//! Dynamics* 46, 2008, "A simplified model of wheel/rail contact mechanics for non-Hertzian
//! problems and its application in rail vehicle dynamic simulations")
//! Across the contact (strip coordinate `y`, the arc length along the rail surface) the
//! undeformed separation above its minimum is `dg(y) >= 0`; along the rolling direction the
//! separation is `A x^2`, `A = 1 / (2 R)` (the rail is straight along x). With the rigid
//! approach `delta` (the penetration of the deepest point `y0`), the *virtual* interpenetration
//! `f(y) = eps delta - dg(y)` (`eps` = [`EPSILON`]) defines the patch: strips with `f > 0`,
//! half-length `L(y) = sqrt(f(y) / A)`. The pressure is semi-elliptic along each strip,
//!
//! ```text
//! p(x, y) = (p0 / L0) sqrt(L(y)^2 - x^2),        L0 = L(y0)
//! ```
//!
//! and `p0` follows from the elastic approach at the deepest point (Boussinesq, both bodies of
//! the same steel, `E* = E / (2 (1 - nu^2))`): `delta = (1 / (pi E*)) int int p / r dA`, so
//!
//! ```text
//! p0 = pi E* delta L0 / I,         I = int dy int sqrt(L^2 - x^2) / sqrt(x^2 + (y - y0)^2) dx
//! N  = (pi / 2) (p0 / L0) int L(y)^2 dy,    area = int 2 L(y) dy
//! ```
//!
//! The inner integral has the closed form `2 sqrt(L^2 + Y^2) (K(m) - E(m))`, `m = L^2 / (L^2 +
//! Y^2)`, `Y = y - y0` (complete elliptic integrals, by the AGM of [`super::hertz`]). It is
//! logarithmically singular at `Y = 0`; on the strip around `y0` the singular part
//! `2 L (ln(4 L / |Y|) - 1)` is integrated exactly and the smooth remainder by Gauss-Legendre.
//! For a paraboloid gap with `eps = 1/2` the method is Hertz's solution exactly (circle); with
//! Piotrowski and Kik's `eps = 0.55` it is within a few per cent of Hertz for ellipses of
//! moderate aspect ratio (`tests` below), and it needs no curvature of the lateral gap, so it
//! holds where the profiles conform.
//!
//! # Inputs and outputs
//! Strips of width `h_i` centred at `y_i` (the caller samples the gap), `dg_i` the
//! separation above the minimum. [`solve`] returns the normal force, the peak pressure `p0`,
//! the area, the longitudinal half-length `L0` and the lateral half-width of the equivalent
//! ellipse `area / (pi L0)` (for FASTSIM), and the pressure centroid `y`. No allocation.

#[cfg(test)]
use super::hertz::agm_k_s;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Piotrowski and Kik's virtual-penetration factor `eps`.
pub const EPSILON: f64 = 0.55;

/// The patch of one contact (all zeros when no strip penetrates).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct SemiHertzPatch {
    /// Normal force (N).
    pub normal: f64,
    /// Peak pressure `p0` at the deepest point (Pa).
    pub p_max: f64,
    /// Patch area (m^2).
    pub area: f64,
    /// Longitudinal half-length at the deepest point `L0` (m).
    pub a: f64,
    /// Lateral half-width of the ellipse of the same area and `a` (m).
    pub b: f64,
    /// Pressure centroid in the strip coordinate (m).
    pub y_centroid: f64,
}

/// Strip geometry of one contact: strip centres `y` and widths `h`, separation `dg` above
/// the minimum at `y0` (all of the same length), rolling-direction curvature `A = 1 / (2 R)`.
#[derive(Debug, Clone, Copy)]
pub struct StripGap<'a> {
    pub y: &'a [f64],
    pub h: &'a [f64],
    pub dg: &'a [f64],
    pub y0: f64,
    pub curv_long: f64,
}

/// `int_{-L}^{L} sqrt(L^2 - x^2) / sqrt(x^2 + Y^2) dx = 2 sqrt(L^2 + Y^2) (K(m) - E(m))`,
/// `m = L^2 / (L^2 + Y^2)`, by Hastings' polynomial approximations of the complete elliptic
/// integrals (Abramowitz and Stegun 17.3.34 and 17.3.36, error below 2e-8 each; checked
/// against the AGM of [`super::hertz`] in the tests).
#[inline]
pub fn strip_kernel(l: f64, y: f64) -> f64 {
    let rho2 = l * l + y * y;
    let m1 = (y * y / rho2).max(1e-300);
    let lg = -m1.ln();
    // K - E = (a0 - 1) + sum (aK_i - aE_i) m1^i + (b0 + sum (bK_i - bE_i) m1^i) ln(1 / m1)
    let a = 0.386_294_361_12
        + m1 * (-0.346_587_972_04
            + m1 * (-0.026_705_088_37 + m1 * (-0.010_148_198_33 + m1 * -0.002_853_102_39)));
    let b = 0.5
        + m1 * (-0.124_997_747_13
            + m1 * (-0.023_199_314_61 + m1 * (-0.007_413_418_20 + m1 * -0.000_846_626_27)));
    2.0 * rho2.sqrt() * (a + b * lg)
}

/// The same kernel by the AGM (reference for the tests).
#[cfg(test)]
fn strip_kernel_agm(l: f64, y: f64) -> f64 {
    let rho = (l * l + y * y).sqrt();
    let (kk, s) = agm_k_s((y.abs() / rho).max(1e-300));
    2.0 * rho * kk * s
}

/// Its singular part near `Y = 0`: `2 L (ln(4 L / |Y|) - 1)`.
#[inline]
fn kernel_singular(l: f64, y: f64) -> f64 {
    2.0 * l * ((4.0 * l / y.abs()).ln() - 1.0)
}

/// `int_0^w strip_kernel(L, Y) dY` for the strip next to the singular point: the singular
/// part exactly and the remainder by 8-point Gauss-Legendre up to `Y = L` (within 2e-7 of a
/// fine reference quadrature at `w = L`, 1e-12 at `w = L / 100`), and beyond `L`, where the
/// kernel is smooth and falls like `1 / Y`, 4-point Gauss-Legendre on panels of unit width in
/// `ln Y` (without them the remainder's rule was 2.4e-3 off at `w = 100 L`).
pub fn kernel_integral_from_zero(l: f64, w: f64) -> f64 {
    // no strip, or a strip without pressure (L = 0)
    if w <= 0.0 || l <= 0.0 {
        return 0.0;
    }
    if w > l {
        return near_integral_from_zero(l, l) + far_integral(l, l, w);
    }
    near_integral_from_zero(l, w)
}

/// `int_a^b strip_kernel(L, Y) dY` for `0 < a < b` by 4-point Gauss-Legendre on panels of at
/// most unit width in `z = ln Y` (the integrand `Y K(L, Y)` is smooth in `z`).
fn far_integral(l: f64, a: f64, b: f64) -> f64 {
    const X: [f64; 2] = [0.339_981_043_584_856_3, 0.861_136_311_594_052_6];
    const W: [f64; 2] = [0.652_145_154_862_546_1, 0.347_854_845_137_453_9];
    let (za, zb) = (a.ln(), b.ln());
    let panels = (zb - za).ceil().max(1.0) as usize;
    let dz = (zb - za) / panels as f64;
    let mut sum = 0.0;
    for p in 0..panels {
        let mid = za + (p as f64 + 0.5) * dz;
        for (xi, wi) in X.iter().zip(W) {
            for sg in [-1.0, 1.0] {
                let y = (mid + sg * 0.5 * dz * xi).exp();
                sum += wi * y * strip_kernel(l, y);
            }
        }
    }
    0.5 * dz * sum
}

/// [`kernel_integral_from_zero`] for `w <= L`.
fn near_integral_from_zero(l: f64, w: f64) -> f64 {
    // exact integral of the singular part: 2 L w ln(4 L / w)
    let singular = 2.0 * l * w * (4.0 * l / w).ln();
    // 8-point Gauss-Legendre on the (bounded, smooth up to Y ln Y terms) remainder
    const X: [f64; 4] = [
        0.183_434_642_495_649_8,
        0.525_532_409_916_329,
        0.796_666_477_413_626_7,
        0.960_289_856_497_536_3,
    ];
    const W: [f64; 4] = [
        0.362_683_783_378_362,
        0.313_706_645_877_887_3,
        0.222_381_034_453_374_5,
        0.101_228_536_290_376_3,
    ];
    let mut rem = 0.0;
    for (xi, wi) in X.iter().zip(W) {
        for s in [-1.0, 1.0] {
            let y = 0.5 * w * (1.0 + s * xi);
            rem += wi * (strip_kernel(l, y) - kernel_singular(l, y));
        }
    }
    singular + 0.5 * w * rem
}

/// Nodes of [`self_integral`]'s table: `s = ln(w / L)` from [`SELF_S_MIN`] in steps of
/// [`SELF_DS`].
const SELF_NODES: usize = 401;
const SELF_S_MIN: f64 = -10.0;
const SELF_DS: f64 = 0.05;

/// `Phi(t) = int_0^t strip_kernel(1, u) du` and `dPhi / d(ln t) = t strip_kernel(1, t)` at the
/// nodes `t = exp(s)` (built once, on the first call; fixed size, no heap).
fn self_table() -> &'static [[f64; 2]; SELF_NODES] {
    static TABLE: std::sync::OnceLock<[[f64; 2]; SELF_NODES]> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        let mut t = [[0.0; 2]; SELF_NODES];
        for (k, row) in t.iter_mut().enumerate() {
            let u = (SELF_S_MIN + k as f64 * SELF_DS).exp();
            *row = [kernel_integral_from_zero(1.0, u), u * strip_kernel(1.0, u)];
        }
        t
    })
}

/// [`kernel_integral_from_zero`] by its homogeneity, `int_0^w K(L, Y) dY = L^2 Phi(w / L)`
/// (the kernel is of degree 1 in `(L, Y)`), with `Phi` interpolated by cubic Hermite
/// polynomials in `ln(w / L)` on a table of its values and slopes (within 2e-8 of the
/// quadrature, the tests; one logarithm instead of seventeen to thirty). Outside the table
/// (`w / L` below 4.5e-5 or above 2.2e4) the quadrature itself.
pub fn self_integral(l: f64, w: f64) -> f64 {
    if !(w > 0.0 && l > 0.0) {
        return kernel_integral_from_zero(l, w);
    }
    let x = ((w / l).ln() - SELF_S_MIN) / SELF_DS;
    if !(x >= 0.0 && x < (SELF_NODES - 1) as f64) {
        return kernel_integral_from_zero(l, w);
    }
    let k = x as usize;
    let u = x - k as f64;
    let tab = self_table();
    let ([p0, d0], [p1, d1]) = (tab[k], tab[k + 1]);
    let [h00, h10, h01, h11] = crate::hermite::weights(u);
    let phi = h00 * p0 + h10 * SELF_DS * d0 + h01 * p1 + h11 * SELF_DS * d1;
    l * l * phi
}

/// `int_lo^hi strip_kernel(L, Y) dY`: one strip `[lo, hi]` of half-length `L`, the coordinates
/// relative to the point where the displacement is taken. The strip holding that point is
/// split there, each part by [`self_integral`] (the singular part exactly), its neighbours
/// within three strip widths by 2-point Gauss, the others by the midpoint rule.
#[inline]
pub fn strip_integral(l: f64, lo: f64, hi: f64) -> f64 {
    let (c, w) = (0.5 * (lo + hi), hi - lo);
    if lo < 0.0 && hi > 0.0 {
        self_integral(l, -lo) + self_integral(l, hi)
    } else if c.abs() > 3.0 * w {
        // far from the point the kernel is smooth over the strip: the midpoint rule
        w * strip_kernel(l, c)
    } else {
        let d = 0.5 * w / 3f64.sqrt();
        0.5 * w * (strip_kernel(l, c - d) + strip_kernel(l, c + d))
    }
}

/// Kik-Piotrowski patch for the rigid approach `delta` (m) over the strips `g`, with
/// `e_star = E / (2 (1 - nu^2))` (Pa) and the virtual-penetration factor `eps`.
pub fn solve(g: &StripGap, delta: f64, e_star: f64, eps: f64) -> SemiHertzPatch {
    if !(delta > 0.0 && g.curv_long > 0.0 && e_star > 0.0) {
        return SemiHertzPatch::default();
    }
    let f0 = eps * delta;
    let l0 = (f0 / g.curv_long).sqrt();
    let (mut i_int, mut l2_int, mut area, mut ym) = (0.0, 0.0, 0.0, 0.0);
    for ((&y, &h), &dg) in g.y.iter().zip(g.h).zip(g.dg) {
        let f = f0 - dg;
        if f <= 0.0 || h <= 0.0 {
            continue;
        }
        let l = (f / g.curv_long).sqrt();
        i_int += strip_integral(l, y - 0.5 * h - g.y0, y + 0.5 * h - g.y0);
        l2_int += h * l * l;
        area += h * 2.0 * l;
        ym += h * l * l * y;
    }
    if i_int <= 0.0 || l2_int <= 0.0 {
        return SemiHertzPatch::default();
    }
    let p0 = PI * e_star * delta * l0 / i_int;
    let normal = 0.5 * PI * p0 / l0 * l2_int;
    SemiHertzPatch {
        normal,
        p_max: p0,
        area,
        a: l0,
        b: area / (PI * l0),
        y_centroid: ym / l2_int,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::hertz;

    const E: f64 = 2.1e11;
    const NU: f64 = 0.28;

    fn e_star() -> f64 {
        E / (2.0 * (1.0 - NU * NU))
    }

    /// Paraboloid gap `A x^2 + B y^2` sampled on `n` strips over `[-w, w]`, offset `y0`.
    fn parabolic(
        a: f64,
        b: f64,
        w: f64,
        n: usize,
        y0: f64,
        delta: f64,
        eps: f64,
    ) -> SemiHertzPatch {
        let h = 2.0 * w / n as f64;
        let y: Vec<f64> = (0..n).map(|i| -w + (i as f64 + 0.5) * h + y0).collect();
        let dg: Vec<f64> = y.iter().map(|y| b * (y - y0) * (y - y0)).collect();
        let hs = vec![h; n];
        let g = StripGap {
            y: &y,
            h: &hs,
            dg: &dg,
            y0,
            curv_long: a,
        };
        solve(&g, delta, e_star(), eps)
    }

    #[test]
    fn self_integral_table_matches_the_quadrature() {
        // log-spaced ratios w / L across the table, off the nodes, and two half-lengths
        let mut worst = 0.0f64;
        for i in 0..4000 {
            let t = (-9.9 + i as f64 * 0.00495 + 0.0011).exp();
            for l in [1e-3, 7e-3] {
                let exact = kernel_integral_from_zero(l, t * l);
                let fast = self_integral(l, t * l);
                worst = worst.max((fast / exact - 1.0).abs());
            }
        }
        println!("self_integral: largest relative difference {worst:.2e}");
        assert!(worst < 2e-8, "{worst}");
        // outside the table, and degenerate strips: the quadrature
        assert_eq!(
            self_integral(1e-3, 1e-9),
            kernel_integral_from_zero(1e-3, 1e-9)
        );
        assert_eq!(self_integral(0.0, 1e-3), 0.0);
        assert_eq!(self_integral(1e-3, 0.0), 0.0);
    }

    #[test]
    fn kernel_polynomials_match_the_agm() {
        let l = 4e-3;
        let mut worst = 0.0f64;
        for i in 0..=2000 {
            let y = l * 10f64.powf(-4.0 + 6.0 * i as f64 / 2000.0);
            let r = strip_kernel(l, y) / strip_kernel_agm(l, y) - 1.0;
            worst = worst.max(r.abs());
        }
        assert!(worst < 1e-6, "{worst}");
    }

    #[test]
    fn kernel_closed_form_matches_quadrature() {
        let (l, y) = (3e-3, 1.2e-3);
        let n = 200_000;
        let dx = 2.0 * l / n as f64;
        let q: f64 = (0..n)
            .map(|i| {
                let x = -l + (i as f64 + 0.5) * dx;
                (l * l - x * x).sqrt() / (x * x + y * y).sqrt() * dx
            })
            .sum();
        assert!((strip_kernel(l, y) / q - 1.0).abs() < 1e-5);
        // the singular strip: against a fine midpoint sum of the exact kernel
        let w = 0.8e-3;
        let m = 400_000;
        let s: f64 = (0..m)
            .map(|i| strip_kernel(l, (i as f64 + 0.5) * w / m as f64) * w / m as f64)
            .sum();
        assert!((kernel_integral_from_zero(l, w) / s - 1.0).abs() < 1e-4);
    }

    #[test]
    fn circle_with_eps_one_half_is_hertz() {
        // A = B: Hertz circle a = sqrt(R delta), N = (4/3) E* sqrt(R) delta^1.5, p0 = 2 E* a / (pi R)
        let (curv, delta): (f64, f64) = (1.0, 1e-4); // R_rel = 1 / (2 A) = 0.5 m
        let r = 0.5 / curv;
        let c = (r * delta).sqrt();
        let p = parabolic(curv, curv, 1.2 * c, 240, 0.3e-3, delta, 0.5);
        let n_h = 4.0 / 3.0 * e_star() * r.sqrt() * delta.powf(1.5);
        assert!((p.normal / n_h - 1.0).abs() < 2e-3, "{} vs {n_h}", p.normal);
        assert!((p.p_max / (2.0 * e_star() * c / (PI * r)) - 1.0).abs() < 2e-3);
        assert!((p.area / (PI * c * c) - 1.0).abs() < 2e-3);
        assert!((p.a / c - 1.0).abs() < 1e-12 && (p.b / c - 1.0).abs() < 2e-3);
        assert!((p.y_centroid - 0.3e-3).abs() < 1e-6);
    }

    #[test]
    fn ellipses_near_hertz_with_the_published_eps() {
        // Hertz: the normal force at the same approach, from the ellipse's own constant
        for ratio in [0.3, 1.0, 3.0, 8.0] {
            let (a, delta): (f64, f64) = (0.8, 1e-4);
            let b = a * ratio;
            let n_h = hertz::normal_force(delta, hertz::hertz_g(a, b, E, NU));
            let w = (delta / b).sqrt();
            let p = parabolic(a, b, w, 200, 0.0, delta, EPSILON);
            // measured: force +2.9 .. +4.9 %, area +10 .. +16 % (eps = 0.55 > 1/2 widens the patch)
            let err = p.normal / n_h - 1.0;
            assert!(
                err.abs() < 0.06,
                "B/A {ratio}: KP {} vs Hertz {n_h} ({err})",
                p.normal
            );
            let ell = hertz::ellipse(n_h, a, b, E, NU);
            let err_area = p.area / (PI * ell.a * ell.b) - 1.0;
            assert!(
                err_area > 0.0 && err_area < 0.2,
                "B/A {ratio}: area {err_area}"
            );
        }
    }

    #[test]
    fn strip_count_converges() {
        let (a, b, delta): (f64, f64, f64) = (0.8, 0.05, 1e-4);
        let w = (delta / b).sqrt();
        let fine = parabolic(a, b, w, 800, 0.0, delta, EPSILON).normal;
        let mut last = f64::INFINITY;
        for n in [10, 20, 40, 80] {
            let err = (parabolic(a, b, w, n, 0.0, delta, EPSILON).normal / fine - 1.0).abs();
            assert!(err < last, "{n}: {err}");
            last = err;
        }
        assert!(last < 5e-3, "{last}");
    }

    #[test]
    fn degenerate_inputs() {
        let g = StripGap {
            y: &[0.0],
            h: &[1e-3],
            dg: &[0.0],
            y0: 0.0,
            curv_long: 0.8,
        };
        assert_eq!(solve(&g, 0.0, e_star(), EPSILON), SemiHertzPatch::default());
        assert_eq!(
            solve(&g, f64::NAN, e_star(), EPSILON),
            SemiHertzPatch::default()
        );
        let g = StripGap {
            y: &[0.0],
            h: &[1e-3],
            dg: &[1.0],
            y0: 0.0,
            curv_long: 0.8,
        };
        assert_eq!(
            solve(&g, 1e-4, e_star(), EPSILON),
            SemiHertzPatch::default()
        );
    }

    /// `int_0^w strip_kernel(L, Y) dY` by the substitution `Y = w v^2` (which removes the
    /// logarithmic singularity's steep derivative) and composite Simpson on 200 000 panels.
    fn reference(l: f64, w: f64) -> f64 {
        let n = 200_000;
        let mut sum = 0.0;
        for i in 1..=n {
            let v = i as f64 / n as f64;
            let f = strip_kernel(l, w * v * v) * 2.0 * w * v;
            let c = if i == n {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            sum += c * f;
        }
        sum / (3.0 * n as f64)
    }

    #[test]
    fn the_singular_strip_integral_holds_for_wide_strips() {
        for t in [1e-3, 0.1, 0.3, 1.0, 3.0, 10.0, 100.0, 1e3, 1e4] {
            let (l, w) = (2e-3, 2e-3 * t);
            let r = reference(l, w);
            let k = kernel_integral_from_zero(l, w);
            let err = k / r - 1.0;
            println!("w / L = {t:e}: relative error {err:.2e}");
            assert!(err.abs() < 5e-7, "w / L = {t}: {err}");
        }
    }
}
