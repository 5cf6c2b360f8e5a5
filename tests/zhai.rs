//! Zhai's explicit method on a single-DOF oscillator (`docs/solver.md`,
//! `docs/validation.md`): order of accuracy against the closed-form solution, and the stability
//! limit from the spectral radius of the scheme's amplification matrix (derived here), compared
//! with the published limit (Zhai 1996: `omega h <= 2` for `psi = phi = 1/2`) and confirmed by
//! runs just below and just above it. The first-order rule is checked on `y' = -y`.
//! The implicit treatment of a stiff damping (`damp_implicitly`) is checked on
//! `v' = -lambda (v - g(t))` and on a two-DOF rank-one damper (the longitudinal creep force on
//! a wheelset's translation and spin): unchanged with no damping, second order, and stable
//! where the explicit rule is not.

use locotrackwear::zhai::{
    damp_implicitly, predict, predict_first_order, ZhaiParams, STABILITY_LIMIT_OMEGA_H,
};

/// Published stability limit of Zhai's method for psi = phi = 1/2 (Zhai 1996, IJNME 39).
const PUBLISHED_LIMIT: f64 = 2.0;

/// Integrates `x'' = -omega^2 x - 2 zeta omega x'` from (x0, v0) over n steps of h.
fn run_oscillator(omega: f64, zeta: f64, x0: f64, v0: f64, h: f64, n: usize) -> (f64, f64, f64) {
    let acc = |x: f64, v: f64| -omega * omega * x - 2.0 * zeta * omega * v;
    let mut x = [x0];
    let mut v = [v0];
    let mut a = [acc(x0, v0)];
    let mut a_prev = [0.0];
    let mut max_abs = x0.abs();
    for i in 0..n {
        let a_now = a;
        predict(
            &mut x,
            &mut v,
            &a_now,
            &a_prev,
            h,
            ZhaiParams::default(),
            i == 0,
        );
        a_prev = a_now;
        a = [acc(x[0], v[0])];
        max_abs = max_abs.max(x[0].abs());
    }
    (x[0], v[0], max_abs)
}

/// Closed-form damped oscillator solution (underdamped).
fn exact(omega: f64, zeta: f64, x0: f64, v0: f64, t: f64) -> (f64, f64) {
    let wd = omega * (1.0 - zeta * zeta).sqrt();
    let s = zeta * omega;
    let c1 = x0;
    let c2 = (v0 + s * x0) / wd;
    let e = (-s * t).exp();
    let x = e * (c1 * (wd * t).cos() + c2 * (wd * t).sin());
    let v = e
        * (-s * (c1 * (wd * t).cos() + c2 * (wd * t).sin())
            + wd * (-c1 * (wd * t).sin() + c2 * (wd * t).cos()));
    (x, v)
}

#[test]
fn second_order_accuracy() {
    let omega = 2.0 * std::f64::consts::PI; // 1 Hz
    let t_end = 2.0;
    for zeta in [0.0, 0.05] {
        let (xe, ve) = exact(omega, zeta, 1.0, 0.3, t_end);
        let mut errs = Vec::new();
        for n in [200usize, 400, 800, 1600, 3200] {
            let h = t_end / n as f64;
            let (x, v, _) = run_oscillator(omega, zeta, 1.0, 0.3, h, n);
            errs.push(((x - xe).abs(), (v - ve).abs()));
        }
        for w in errs.windows(2) {
            let rx = w[0].0 / w[1].0;
            let rv = w[0].1 / w[1].1;
            println!(
                "zeta {zeta}: error ratio x {rx:.3}, v {rv:.3}  (errors {:?})",
                w[1]
            );
            // Second order: ratio 4 when halving h; tolerance 10 %.
            assert!((rx - 4.0).abs() < 0.4, "x ratio {rx}");
            assert!((rv - 4.0).abs() < 0.4, "v ratio {rv}");
        }
    }
}

/// Amplification matrix of the scheme for x'' = -omega^2 x, state (x, h v, h^2 a(n-1)),
/// W = omega h, derived from the update formulas with a(n) = -omega^2 x(n):
///   x+      = (1 - (1/2 + psi) W^2) x + h v - psi h^2 a_prev
///   h v+    = -(1 + phi) W^2 x + h v - phi h^2 a_prev
///   h^2 a+  = -W^2 x
fn amplification(w: f64, psi: f64, phi: f64) -> [[f64; 3]; 3] {
    let w2 = w * w;
    [
        [1.0 - (0.5 + psi) * w2, 1.0, -psi],
        [-(1.0 + phi) * w2, 1.0, -phi],
        [-w2, 0.0, 0.0],
    ]
}

#[derive(Clone, Copy, Debug)]
struct C(f64, f64);
impl C {
    fn add(self, o: C) -> C {
        C(self.0 + o.0, self.1 + o.1)
    }
    fn sub(self, o: C) -> C {
        C(self.0 - o.0, self.1 - o.1)
    }
    fn mul(self, o: C) -> C {
        C(self.0 * o.0 - self.1 * o.1, self.0 * o.1 + self.1 * o.0)
    }
    fn div(self, o: C) -> C {
        let d = o.0 * o.0 + o.1 * o.1;
        C(
            (self.0 * o.0 + self.1 * o.1) / d,
            (self.1 * o.0 - self.0 * o.1) / d,
        )
    }
    fn abs(self) -> f64 {
        self.0.hypot(self.1)
    }
}

/// Spectral radius of a 3x3 matrix: roots of its characteristic polynomial
/// `l^3 + c2 l^2 + c1 l + c0` by the Durand-Kerner iteration.
fn spectral_radius(m: [[f64; 3]; 3]) -> f64 {
    let tr = m[0][0] + m[1][1] + m[2][2];
    let minors = m[0][0] * m[1][1] - m[0][1] * m[1][0] + m[0][0] * m[2][2] - m[0][2] * m[2][0]
        + m[1][1] * m[2][2]
        - m[1][2] * m[2][1];
    let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    let (c2, c1, c0) = (-tr, minors, -det);
    let p = |z: C| {
        z.mul(z)
            .mul(z)
            .add(C(c2, 0.0).mul(z.mul(z)))
            .add(C(c1, 0.0).mul(z))
            .add(C(c0, 0.0))
    };
    let mut r = [C(0.4, 0.9), C(0.4, 0.9).mul(C(0.4, 0.9)), C(-0.7, 0.2)];
    for _ in 0..500 {
        for i in 0..3 {
            let mut den = C(1.0, 0.0);
            for j in 0..3 {
                if j != i {
                    den = den.mul(r[i].sub(r[j]));
                }
            }
            r[i] = r[i].sub(p(r[i]).div(den));
        }
    }
    r.iter().map(|z| z.abs()).fold(0.0, f64::max)
}

#[test]
fn stability_limit_matches_published() {
    let (psi, phi) = (0.5, 0.5);
    let unstable = |w: f64| spectral_radius(amplification(w, psi, phi)) > 1.0 + 1e-7;
    // Scan for the first unstable W, then bisect.
    let mut w = 0.01;
    while !unstable(w) {
        w += 0.01;
        assert!(w < 5.0, "no stability limit found");
    }
    let (mut lo, mut hi) = (w - 0.01, w);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if unstable(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let w_cr = 0.5 * (lo + hi);
    println!("critical omega h from the amplification matrix: {w_cr:.9}");
    // Tolerance 1e-5: the spectral radius rises like sqrt(W - 2) past the limit, so the
    // 1e-7 threshold on rho shifts the detected limit by about 1e-7..1e-6.
    assert!(
        (w_cr - PUBLISHED_LIMIT).abs() < 1e-5,
        "critical omega h {w_cr}"
    );
    assert!((STABILITY_LIMIT_OMEGA_H - w_cr).abs() < 1e-5);
    // Below the limit the scheme has no numerical damping (rho = 1 within round-off).
    for w in [0.1, 0.5, 1.0, 1.5, 1.9] {
        let rho = spectral_radius(amplification(w, psi, phi));
        assert!((rho - 1.0).abs() < 1e-7, "rho({w}) = {rho}");
    }
    // psi = phi = 0 (the start step) alone would be unstable at any step: rho > 1.
    for w in [0.05, 0.5, 1.0] {
        assert!(spectral_radius(amplification(w, 0.0, 0.0)) > 1.0 + 1e-6);
    }

    // Runs: just below the limit stays bounded, just above grows without bound.
    let omega = 100.0;
    let n = 20_000;
    let (_, _, max_below) = run_oscillator(omega, 0.0, 1.0, 0.0, 0.99 * w_cr / omega, n);
    let n_above = 1000;
    let (_, _, max_above) = run_oscillator(omega, 0.0, 1.0, 0.0, 1.01 * w_cr / omega, n_above);
    println!(
        "max |x|: omega h = 0.99 limit over {n} steps {max_below:.3e}, \
         1.01 limit over {n_above} steps {max_above:.3e}"
    );
    // Bounded: the neutrally stable scheme keeps the amplitude of order 1 (the eigenvector
    // basis distorts it near the limit, hence the factor 20).
    assert!(max_below < 20.0, "below the limit: max |x| = {max_below}");
    assert!(max_above > 1e6, "above the limit: max |x| = {max_above}");
}

#[test]
fn first_order_rule_second_order_accuracy() {
    let t_end: f64 = 1.0;
    let exact = (-t_end).exp();
    let mut errs = Vec::new();
    for n in [50usize, 100, 200, 400, 800] {
        let h = t_end / n as f64;
        let mut y = [1.0];
        let mut f_prev = [0.0];
        for i in 0..n {
            let f = [-y[0]];
            predict_first_order(&mut y, &f, &f_prev, h, 0.5, i == 0);
            f_prev = f;
        }
        errs.push((y[0] - exact).abs());
    }
    for w in errs.windows(2) {
        let r = w[0] / w[1];
        println!("y' = -y: error ratio {r:.3} (error {:.3e})", w[1]);
        assert!((r - 4.0).abs() < 0.4, "ratio {r}");
    }
}

/// Variable-step extension: with the step alternating between h and 0.6 h, the maximum error
/// over the run (against the closed form) falls by 4 when both steps are halved (second
/// order). The same steps with a psi = phi = 0 restart at every change of step are only
/// first order (ratio 2), which is why restarts must stay rare.
#[test]
fn variable_step_second_order() {
    use locotrackwear::zhai::predict_variable_step;
    let omega = 2.0 * std::f64::consts::PI;
    let t_end = 2.0;
    // Steps alternate h, 0.6 h; `pairs` pairs cover t_end exactly. Returns max |x - exact|.
    let run = |pairs: usize, restart: bool| {
        let h_big = t_end / (1.6 * pairs as f64);
        let mut x = [1.0];
        let mut v = [0.3];
        let mut a = [-omega * omega];
        let mut a_prev = [0.0];
        let mut t = 0.0;
        let mut h_prev = 0.0;
        let mut max_err = 0.0f64;
        for i in 0..2 * pairs {
            let h = if i % 2 == 0 { h_big } else { 0.6 * h_big };
            let a_now = a;
            if restart {
                predict(
                    &mut x,
                    &mut v,
                    &a_now,
                    &a_prev,
                    h,
                    ZhaiParams::default(),
                    true,
                );
            } else {
                predict_variable_step(
                    &mut x,
                    &mut v,
                    &a_now,
                    &a_prev,
                    h,
                    h_prev,
                    ZhaiParams::default(),
                );
            }
            a_prev = a_now;
            a = [-omega * omega * x[0]];
            h_prev = h;
            t += h;
            max_err = max_err.max((x[0] - exact(omega, 0.0, 1.0, 0.3, t).0).abs());
        }
        max_err
    };
    let levels = [125usize, 250, 500, 1000, 2000];
    let errs: Vec<f64> = levels.iter().map(|&n| run(n, false)).collect();
    let errs_restart: Vec<f64> = levels.iter().map(|&n| run(n, true)).collect();
    for k in 0..levels.len() - 1 {
        let r = errs[k] / errs[k + 1];
        let rr = errs_restart[k] / errs_restart[k + 1];
        println!(
            "variable step: error ratio {r:.3} (max error {:.3e}); restarting: ratio {rr:.3} ({:.3e})",
            errs[k + 1],
            errs_restart[k + 1]
        );
        assert!((r - 4.0).abs() < 0.4, "variable-step ratio {r}");
        assert!((rr - 2.0).abs() < 0.3, "restart ratio {rr}");
    }
    // r = 1 reproduces the constant-step scheme.
    let (mut x1, mut v1) = ([0.3], [0.2]);
    let (mut x2, mut v2) = ([0.3], [0.2]);
    predict(
        &mut x1,
        &mut v1,
        &[1.5],
        &[1.2],
        1e-3,
        ZhaiParams::default(),
        false,
    );
    predict_variable_step(
        &mut x2,
        &mut v2,
        &[1.5],
        &[1.2],
        1e-3,
        1e-3,
        ZhaiParams::default(),
    );
    assert_eq!((x1, v1), (x2, v2));
}

/// Integrates the velocity DOFs `M v' = -D v + f(t)` (no displacement dependence) with the
/// two-step rule and, when `implicit`, the damping taken implicitly; returns the velocities
/// after `n` steps of `h` and the largest magnitude reached.
fn run_damped<const N: usize>(
    mass: [f64; N],
    d: [[f64; N]; N],
    f: &dyn Fn(f64) -> [f64; N],
    v0: [f64; N],
    h: f64,
    n: usize,
    implicit: bool,
) -> ([f64; N], f64) {
    let acc = |v: &[f64; N], t: f64| -> [f64; N] {
        let ft = f(t);
        std::array::from_fn(|i| (ft[i] - (0..N).map(|j| d[i][j] * v[j]).sum::<f64>()) / mass[i])
    };
    let mut x = [0.0; N];
    let mut v = v0;
    let mut v_prev = v0;
    let mut a = acc(&v, 0.0);
    let mut a_prev = [0.0; N];
    let mut max_abs = 0.0f64;
    let p = ZhaiParams::default();
    for i in 0..n {
        let first = i == 0;
        let v_n = v;
        predict(&mut x, &mut v, &a, &a_prev, h, p, first);
        if implicit {
            let phi = if first { 0.0 } else { p.phi };
            damp_implicitly(&mut v, &v_n, &v_prev, &mass, &d, h, phi);
        }
        v_prev = v_n;
        a_prev = a;
        a = acc(&v, (i + 1) as f64 * h);
        for vi in v {
            max_abs = max_abs.max(vi.abs());
        }
    }
    (v, max_abs)
}

/// With no damping matrix the implicit step is the explicit rule, bit for bit.
#[test]
fn implicit_damping_without_damping_is_the_explicit_rule() {
    let f = |t: f64| [(30.0 * t).sin(), (7.0 * t).cos()];
    let zero = [[0.0; 2]; 2];
    let a = run_damped([2.0, 3.0], zero, &f, [0.1, -0.2], 1e-3, 500, false);
    let b = run_damped([2.0, 3.0], zero, &f, [0.1, -0.2], 1e-3, 500, true);
    assert_eq!(a.0.map(f64::to_bits), b.0.map(f64::to_bits));
}

/// `v' = -lambda (v - sin(w t))` against its closed form: second order with the implicit
/// damping (as the explicit rule is where it is stable), and stable far beyond the explicit
/// rule's `lambda h < 1`.
#[test]
fn implicit_damping_is_second_order_and_stable_beyond_the_explicit_limit() {
    let (lambda, w) = (900.0, 60.0);
    let f = |t: f64| [lambda * (w * t).sin()];
    // v(t) = A sin(w t) + B cos(w t) + C e^(-lambda t), from v(0) = 0
    let den = lambda * lambda + w * w;
    let (a, b) = (lambda * lambda / den, -lambda * w / den);
    let exact = |t: f64| a * (w * t).sin() + b * (w * t).cos() - b * (-lambda * t).exp();
    let t_end = 0.1;
    let err = |h: f64, implicit: bool| {
        let n = (t_end / h).round() as usize;
        let (v, _) = run_damped([1.0], [[lambda]], &f, [0.0], h, n, implicit);
        (v[0] - exact(t_end)).abs()
    };
    // order: halving h from lambda h = 0.45 to 0.056
    let e: Vec<f64> = [5e-4, 2.5e-4, 1.25e-4, 6.25e-5]
        .iter()
        .map(|&h| err(h, true))
        .collect();
    eprintln!("implicit damping errors on halving h: {e:?}");
    for k in 1..e.len() {
        let ratio = e[k - 1] / e[k];
        assert!(
            (3.2..5.0).contains(&ratio),
            "error ratio {ratio:.2} on halving h (errors {e:?})"
        );
    }
    // explicit rule: fine at lambda h = 0.45, unstable at 2.25; implicit: bounded and accurate
    assert!(err(5e-4, false) < 1e-2);
    let h = 2.5e-3;
    let n = (t_end / h).round() as usize;
    let (_, max_explicit) = run_damped([1.0], [[lambda]], &f, [0.0], h, n, false);
    let (v, max_implicit) = run_damped([1.0], [[lambda]], &f, [0.0], h, n, true);
    assert!(
        max_explicit > 1e3,
        "explicit rule stayed bounded: {max_explicit}"
    );
    assert!(max_implicit < 1.1, "implicit damping grew: {max_implicit}");
    assert!(
        (v[0] - exact(t_end)).abs() < 0.05,
        "{} against {}",
        v[0],
        exact(t_end)
    );
}

/// A rank-one damper on two DOFs (the longitudinal creep force on a wheelset's translation
/// `m v_x' = -k (v_x + r Omega)` and spin `I Omega' = -k r (v_x + r Omega)`): its one stiff
/// mode, `lambda = k (1 / m + r^2 / I)`, is damped implicitly; the undamped combination keeps
/// its value; the explicit rule diverges at `lambda h = 1.3`.
#[test]
fn implicit_damping_of_a_rank_one_coupled_damper() {
    let (m, i, r, k) = (3562.0, 573.0, -0.625, 1.3e6);
    let u = [1.0, r];
    let d = [
        [k * u[0] * u[0], k * u[0] * u[1]],
        [k * u[1] * u[0], k * u[1] * u[1]],
    ];
    let lambda = k * (1.0 / m + r * r / i);
    let h = 1.3 / lambda;
    let none = |_t: f64| [0.0, 0.0];
    let v0 = [0.01, 0.02];
    let n = 400;
    let (_, max_explicit) = run_damped([m, i], d, &none, v0, h, n, false);
    let (v, max_implicit) = run_damped([m, i], d, &none, v0, h, n, true);
    assert!(
        max_explicit > 1.0,
        "explicit rule stayed bounded: {max_explicit}"
    );
    assert!(
        max_implicit <= 0.0201,
        "implicit damping grew: {max_implicit}"
    );
    // the slip s = u.v decays to zero, and the combination the damper cannot change is kept:
    // d/dt (r m v_x - I Omega) = -k r s + k r s = 0
    let slip = u[0] * v[0] + u[1] * v[1];
    assert!(slip.abs() < 1e-9, "slip {slip}");
    let inv = |v: [f64; 2]| m * v[0] * r - i * v[1];
    assert!(((inv(v) - inv(v0)) / inv(v0)).abs() < 1e-9);
}
