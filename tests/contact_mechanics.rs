//! Contact mechanics validation: Hertz, Zhai's normal force, Kalker's coefficients, FASTSIM and
//! creepages, each against a reference that does not come from the code under test (closed-form
//! solutions, a published table, the data file of Kalker's table, an independent FASTSIM written
//! here from Kalker's 1982 paper, conservation identities, grid convergence).
//!
//! Run with `cargo test --release --test contact_mechanics`. Tolerances are stated per test.

use locotrackwear::contact::creepage::{creepages, Creepage, WheelsetKinematics};
use locotrackwear::contact::fastsim::{Fastsim, DEFAULT_NX, DEFAULT_NY};
use locotrackwear::contact::{hertz, kalker, ContactPoint, WheelsetPose};
use locotrackwear::frame::Side;
use locotrackwear::track::RailKinematics;
use std::f64::consts::PI;

const E: f64 = 2.1e11;
const NU: f64 = 0.28;
const G: f64 = 8.2e10;

/// Seeded SplitMix64 (deterministic, hand-written).
struct Rng(u64);
impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }
    fn log_uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.uniform(lo.ln(), hi.ln()).exp()
    }
    fn sign(&mut self) -> f64 {
        if self.next_u64() & 1 == 0 {
            1.0
        } else {
            -1.0
        }
    }
    fn int(&mut self, lo: usize, hi: usize) -> usize {
        lo + (self.next_u64() % (hi - lo + 1) as u64) as usize
    }
}

// ---------------------------------------------------------------------------------------------
// Hertz
// ---------------------------------------------------------------------------------------------

fn e_star() -> f64 {
    E / (2.0 * (1.0 - NU * NU))
}

/// K(m), E(m) by composite Simpson quadrature of the defining integrals (independent of the
/// AGM used in the library).
fn elliptic_quadrature(m: f64) -> (f64, f64) {
    let n = 4000;
    let h = (PI / 2.0) / n as f64;
    let (mut k, mut e) = (0.0, 0.0);
    for i in 0..=n {
        let th = i as f64 * h;
        let w = if i == 0 || i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        let d = (1.0 - m * th.sin().powi(2)).sqrt();
        k += w / d;
        e += w * d;
    }
    (k * h / 3.0, e * h / 3.0)
}

/// Reference Hertz solution: bisection on the eccentricity equation with quadrature integrals;
/// returns (a, b, approach) for curvatures A (x) and B (y).
fn hertz_reference(p: f64, ca: f64, cb: f64) -> (f64, f64, f64) {
    let (c1, c2) = (ca.min(cb), ca.max(cb));
    let ratio = c2 / c1;
    let f = |e2: f64| {
        let (k, e) = elliptic_quadrature(e2);
        (e / (1.0 - e2) - k) / (k - e) - ratio
    };
    let e2 = if ratio < 1.0 + 1e-9 {
        0.0
    } else {
        let (mut lo, mut hi) = (1e-8, 1.0 - 1e-12);
        for _ in 0..80 {
            let mid = 0.5 * (lo + hi);
            if f(mid) > 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        0.5 * (lo + hi)
    };
    let (k, e) = elliptic_quadrature(e2);
    let ke_over_m = if e2 > 0.0 { (k - e) / e2 } else { PI / 4.0 };
    let major = (3.0 * p * ke_over_m / (2.0 * PI * e_star() * c1)).cbrt();
    let minor = major * (1.0 - e2).sqrt();
    let approach = 3.0 * p * k / (2.0 * PI * major * e_star());
    if ca <= cb {
        (major, minor, approach)
    } else {
        (minor, major, approach)
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Sphere on a plane (and equal crossed cylinders, the same A = B = 1/(2R) case):
/// a = b = (3 P R / (4 E*))^(1/3), approach = a^2 / R. Tolerance 0.5 %.
#[test]
fn hertz_sphere_on_plane_closed_form() {
    for &r in &[0.01, 0.1, 0.46, 2.0] {
        for &p in &[10.0, 1e3, 1e5] {
            let h = hertz::ellipse(p, 0.5 / r, 0.5 / r, E, NU);
            let a = (3.0 * p * r / (4.0 * e_star())).cbrt();
            assert!(
                rel(h.a, a) < 5e-3 && rel(h.b, a) < 5e-3,
                "R={r} P={p}: {h:?} vs {a}"
            );
            assert!(rel(h.approach, a * a / r) < 5e-3);
        }
    }
}

/// Published table of the Hertz coefficients m, n (S. Timoshenko & J.N. Goodier, *Theory of
/// Elasticity*, 3rd ed., 1970, sec. 140): a = m (3 P / (4 E* (A + B)))^(1/3), b likewise with n,
/// cos(theta) = (B - A) / (A + B). Table values have 4 significant digits; tolerance 0.5 %.
#[test]
fn hertz_timoshenko_table() {
    let table = [
        (30.0, 2.731, 0.493),
        (35.0, 2.397, 0.530),
        (40.0, 2.136, 0.567),
        (45.0, 1.926, 0.604),
        (50.0, 1.754, 0.641),
        (55.0, 1.611, 0.678),
        (60.0, 1.486, 0.717),
        (65.0, 1.378, 0.759),
        (70.0, 1.284, 0.802),
        (75.0, 1.202, 0.846),
        (80.0, 1.128, 0.893),
        (85.0, 1.061, 0.944),
        (90.0, 1.000, 1.000),
    ];
    let p = 5e4;
    for &(theta, m, n) in &table {
        let c = f64::cos(theta * PI / 180.0);
        // A + B = 2 (1/m): A = 1 - c (along x, the major axis), B = 1 + c.
        let (ca, cb) = (1.0 - c, 1.0 + c);
        let h = hertz::ellipse(p, ca, cb, E, NU);
        let scale = (3.0 * p / (4.0 * e_star() * (ca + cb))).cbrt();
        assert!(
            rel(h.a / scale, m) < 5e-3,
            "theta {theta}: m {} vs {m}",
            h.a / scale
        );
        assert!(
            rel(h.b / scale, n) < 5e-3,
            "theta {theta}: n {} vs {n}",
            h.b / scale
        );
    }
}

/// Crossed cylinders of radii R1 (axis along y: curvature along x) and R2 (axis along x), and a
/// sweep of curvature ratios giving a/b from below 0.1 to above 10, against the independent
/// quadrature + bisection solution. Tolerance 0.5 %. Writes the CSV for the scipy check.
#[test]
fn hertz_ellipse_against_independent_solution_and_export() {
    let mut cases: Vec<(f64, f64, f64)> = Vec::new();
    // Crossed cylinders: A = 1/(2 R1), B = 1/(2 R2).
    for &(r1, r2) in &[
        (0.05, 0.05),
        (0.05, 0.2),
        (0.46, 0.3),
        (0.46, 0.08),
        (1.0, 0.01),
    ] {
        cases.push((0.5 / r1, 0.5 / r2, 1e5));
    }
    // Ratios B/A from 1/40 to 40: a/b spans about 0.09 .. 11.
    for i in 0..=24 {
        let t = -1.0 + 2.0 * i as f64 / 24.0;
        let ratio = 40f64.powf(t);
        cases.push((1.0, ratio, 1e5 * (1.0 + 0.5 * t)));
    }
    let mut csv = String::from("A,B,P,E,nu,a,b,approach\n");
    let (mut min_ab, mut max_ab) = (f64::INFINITY, 0.0f64);
    for &(ca, cb, p) in &cases {
        let h = hertz::ellipse(p, ca, cb, E, NU);
        let (a, b, d) = hertz_reference(p, ca, cb);
        assert!(rel(h.a, a) < 5e-3, "A={ca} B={cb}: a {} vs {a}", h.a);
        assert!(rel(h.b, b) < 5e-3, "A={ca} B={cb}: b {} vs {b}", h.b);
        assert!(rel(h.approach, d) < 5e-3, "approach {} vs {d}", h.approach);
        min_ab = min_ab.min(h.a / h.b);
        max_ab = max_ab.max(h.a / h.b);
        csv.push_str(&format!(
            "{ca:.17e},{cb:.17e},{p:.17e},{E:.17e},{NU:.17e},{:.17e},{:.17e},{:.17e}\n",
            h.a, h.b, h.approach
        ));
    }
    assert!(
        min_ab < 0.1 && max_ab > 10.0,
        "a/b range {min_ab}..{max_ab}"
    );
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/validation");
    std::fs::create_dir_all(&dir).expect("create target/validation");
    std::fs::write(dir.join("hertz_cases.csv"), csv).expect("write hertz_cases.csv");
}

/// Zhai's law: P(delta) inverts delta = G P^(2/3); zero without compression; Hertz's approach
/// scales as P^(2/3) (to 1e-9); Zhai's G agrees with the Hertz approach of a nominal tread
/// contact (wheel R = 0.625 m, rail crown 0.3 m, flat tread) to within the accuracy of such
/// fits: measured ratio 0.88 (worn fit) and 1.06 (conical fit); tolerance band +-25 %.
#[test]
fn zhai_normal_force_and_approach_consistency() {
    for &conical in &[false, true] {
        let g = hertz::zhai_g(0.625, conical);
        for &p in &[1.0, 1e3, 5e4, 1e5, 2e5] {
            let delta = g * f64::powf(p, 2.0 / 3.0);
            assert!(rel(hertz::normal_force(delta, g), p) < 1e-12);
            assert!(rel(hertz::normal_force(2.0 * delta, g), 2f64.powf(1.5) * p) < 1e-12);
        }
        assert_eq!(hertz::normal_force(0.0, g), 0.0);
        assert_eq!(hertz::normal_force(-1e-4, g), 0.0);
        let (ca, cb) = (0.5 / 0.625, 0.5 / 0.3);
        let h1 = hertz::ellipse(5e4, ca, cb, E, NU);
        let h2 = hertz::ellipse(1.5e5, ca, cb, E, NU);
        assert!(rel(h2.approach / h1.approach, 3f64.powf(2.0 / 3.0)) < 1e-9);
        assert!(rel(h2.a / h1.a, 3f64.cbrt()) < 1e-9);
        let ratio = g * f64::powf(1e5, 2.0 / 3.0) / hertz::ellipse(1e5, ca, cb, E, NU).approach;
        println!("Zhai/Hertz approach ratio (conical={conical}): {ratio:.4}");
        assert!((0.75..1.25).contains(&ratio), "ratio {ratio}");
    }
    // The published constants themselves.
    assert!(rel(hertz::zhai_g(1.0, true), 4.57e-8) < 1e-12);
    assert!(rel(hertz::zhai_g(1.0, false), 3.86e-8) < 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Kalker coefficients
// ---------------------------------------------------------------------------------------------

/// Reads the two tables of `tests/data/kalker-coefficients.md` (source and licence:
/// `tests/data/README.md`): rows (g, [C11;3], [C22;3], [C23;3]) for a <= b and for a > b.
type KalkerRow = (f64, [[f64; 3]; 3]);
fn read_kalker_tables() -> (Vec<KalkerRow>, Vec<KalkerRow>) {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/kalker-coefficients.md");
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("reference data missing: {}: {e}", path.display()));
    let mut tables: Vec<Vec<KalkerRow>> = Vec::new();
    for line in text.lines() {
        if line.starts_with("## a") {
            tables.push(Vec::new());
            continue;
        }
        let cells: Vec<&str> = line.trim().trim_matches('|').split('|').collect();
        if cells.len() != 4 || tables.is_empty() {
            continue;
        }
        let Ok(g) = cells[0].trim().parse::<f64>() else {
            continue;
        };
        let mut row = [[0.0; 3]; 3];
        for c in 0..3 {
            let vals: Vec<f64> = cells[c + 1]
                .split('/')
                .map(|v| v.trim().parse().expect("number"))
                .collect();
            row[c] = [vals[0], vals[1], vals[2]];
        }
        tables.last_mut().unwrap().push((g, row));
    }
    assert_eq!(tables.len(), 2);
    assert_eq!(tables[0].len(), 10);
    assert_eq!(tables[1].len(), 10);
    (tables[0].clone(), tables[1].clone())
}

/// Every table node with g >= 0.2 (both tables, all three nu columns) is reproduced exactly
/// (1e-12); at g = 0.1 CONTACT uses the g -> 0 asymptotes, which lie within 6 % of the node.
#[test]
fn kalker_reproduces_table_nodes() {
    let (le, gt) = read_kalker_tables();
    for (case, table) in [(0, &le), (1, &gt)] {
        for &(g, row) in table.iter() {
            for (k, &nu) in [0.0, 0.25, 0.5].iter().enumerate() {
                let (a, b) = if case == 0 { (g, 1.0) } else { (1.0, g) };
                let c = kalker::coefficients(a, b, nu);
                let got = [c.0, c.1, c.2];
                for i in 0..3 {
                    let want = row[i][k];
                    if g > 0.15 {
                        assert!(
                            (got[i] - want).abs() < 1e-12 * want,
                            "case {case} g {g} nu {nu} C{i}: {} vs {want}",
                            got[i]
                        );
                    } else {
                        assert!(rel(got[i], want) < 0.06, "asymptote g=0.1 C{i}: {}", got[i]);
                    }
                }
            }
        }
    }
}

/// The nu rule: 1/C is the quadratic through the three columns (checked at nu = 0.28 and 0.1 on
/// nodes and between rows, where the g interpolation is linear in C); and C is linear in g
/// between rows at a table nu.
#[test]
fn kalker_nu_and_g_interpolation_rules() {
    let (le, gt) = read_kalker_tables();
    let lagrange_inv = |c: [f64; 3], nu: f64| {
        let l0 = (nu - 0.25) * (nu - 0.5) / (0.25 * 0.5);
        let l1 = nu * (nu - 0.5) / (0.25 * -0.25);
        let l2 = nu * (nu - 0.25) / (0.5 * 0.25);
        1.0 / (l0 / c[0] + l1 / c[1] + l2 / c[2])
    };
    for (case, table) in [(0, &le), (1, &gt)] {
        for r in 1..9 {
            let (g0, lo) = table[r];
            let (g1, hi) = table[r + 1];
            for &w in &[0.0, 0.3, 0.5, 1.0] {
                let g = g0 + w * (g1 - g0);
                let (a, b) = if case == 0 { (g, 1.0) } else { (1.0, g) };
                for &nu in &[0.1, 0.28, 0.25] {
                    let c = kalker::coefficients(a, b, nu);
                    let got = [c.0, c.1, c.2];
                    for i in 0..3 {
                        let cols = [
                            w * hi[i][0] + (1.0 - w) * lo[i][0],
                            w * hi[i][1] + (1.0 - w) * lo[i][1],
                            w * hi[i][2] + (1.0 - w) * lo[i][2],
                        ];
                        let want = lagrange_inv(cols, nu);
                        assert!(
                            rel(got[i], want) < 1e-10,
                            "case {case} g {g} nu {nu} C{i}: {} vs {want}",
                            got[i]
                        );
                    }
                }
            }
        }
    }
    // nu = 0.28 lies between the 0.25 and 0.5 columns.
    let c25 = kalker::coefficients(1.0, 1.0, 0.25);
    let c28 = kalker::coefficients(1.0, 1.0, 0.28);
    let c50 = kalker::coefficients(1.0, 1.0, 0.5);
    assert!(c25.0 < c28.0 && c28.0 < c50.0);
    // Slender asymptote, a < b: closed form.
    let g: f64 = 0.05;
    let c = kalker::coefficients(g, 1.0, NU);
    assert!(rel(c.0, PI * PI / (4.0 * (1.0 - NU))) < 1e-12);
    assert!(rel(c.1, PI * PI / 4.0) < 1e-12);
    let c23 = PI * g.sqrt() / (3.0 * (1.0 - NU)) * (1.0 + NU * ((16.0 / g).ln() - 5.0));
    assert!(rel(c.2, c23) < 1e-12);
}

// ---------------------------------------------------------------------------------------------
// FASTSIM
// ---------------------------------------------------------------------------------------------

/// Output of the reference implementation.
struct RefSolution {
    fx: f64,
    fy: f64,
    mz: f64,
    px: Vec<f64>,
    py: Vec<f64>,
    sx: Vec<f64>,
    sy: Vec<f64>,
}

/// Independent FASTSIM written from Kalker (1982), in his dimensionless variables: coordinates
/// scaled by the semi-axes (u = x/a, v = y/b), tractions by mu p_max. Plain nested loops, one
/// strip after the other; the same discretisation as the library (cell centres, half first
/// step, pressure normalised so that its cell sum is N), coded independently.
#[allow(clippy::too_many_arguments)]
fn reference_fastsim(
    a: f64,
    b: f64,
    xi: f64,
    eta: f64,
    phi: f64,
    n: f64,
    mu: f64,
    nx: usize,
    ny: usize,
) -> RefSolution {
    let (c11, c22, c23) = kalker::coefficients(a, b, NU);
    let l1 = 8.0 * a / (3.0 * G * c11);
    let l2 = 8.0 * a / (3.0 * G * c22);
    let l3 = PI * a * (a / b).sqrt() / (4.0 * G * c23);
    // Discrete integral of (1 - u^2 - v^2) du dv over the cells.
    let mut total = 0.0;
    for j in 0..ny {
        let v = (2.0 * j as f64 + 1.0 - ny as f64) / ny as f64;
        let half = (1.0 - v * v).sqrt();
        for i in 0..nx {
            let u = half * (1.0 - (2.0 * i as f64 + 1.0) / nx as f64);
            total += (1.0 - u * u - v * v) * (2.0 * half / nx as f64) * (2.0 / ny as f64);
        }
    }
    let pmax = n / (a * b * total);
    let scale = mu * pmax; // traction unit
    let mut out = RefSolution {
        fx: 0.0,
        fy: 0.0,
        mz: 0.0,
        px: vec![0.0; nx * ny],
        py: vec![0.0; nx * ny],
        sx: vec![0.0; nx * ny],
        sy: vec![0.0; nx * ny],
    };
    for j in 0..ny {
        let v = (2.0 * j as f64 + 1.0 - ny as f64) / ny as f64;
        let half = (1.0 - v * v).sqrt();
        let (mut tx, mut ty) = (0.0, 0.0);
        let mut u_old = half;
        for i in 0..nx {
            let u = half * (1.0 - (2.0 * i as f64 + 1.0) / nx as f64);
            let du = u_old - u; // dimensionless step
            tx -= (xi / l1 - phi * (b * v) / l3) * (a * du) / scale;
            ty -= (eta / l2 + phi * a * 0.5 * (u_old + u) / l3) * (a * du) / scale;
            let bound = 1.0 - u * u - v * v;
            let mag = (tx * tx + ty * ty).sqrt();
            let k = j * nx + i;
            if mag > bound {
                let (ux, uy) = (tx, ty);
                tx *= bound / mag;
                ty *= bound / mag;
                out.sx[k] = l1 * scale * (tx - ux) / (a * du);
                out.sy[k] = l2 * scale * (ty - uy) / (a * du);
            }
            out.px[k] = tx * scale;
            out.py[k] = ty * scale;
            let area = (2.0 * a * half / nx as f64) * (2.0 * b / ny as f64);
            out.fx += tx * scale * area;
            out.fy += ty * scale * area;
            out.mz += (a * u * ty - b * v * tx) * scale * area;
            u_old = u;
        }
    }
    out
}

fn crp(xi_x: f64, xi_y: f64, phi: f64) -> Creepage {
    Creepage { xi_x, xi_y, phi }
}

/// At least 100 random cases (seeded): library FASTSIM equals the independent implementation to
/// round-off: forces to 1e-12 mu N, moment to 1e-12 mu N max(a, b), per-cell tractions to
/// 1e-12 mu p_max, slips to 1e-12 of the slip scale (creepage + max elastic slip).
#[test]
fn fastsim_matches_independent_implementation() {
    let mut rng = Rng(0x5EED_F457);
    let mut cases = 0;
    let mut max_err: f64 = 0.0;
    for _ in 0..150 {
        let c = rng.log_uniform(2e-3, 8e-3);
        let ab = rng.log_uniform(0.2, 5.0);
        let a = c * ab.sqrt();
        let b = c / ab.sqrt();
        let n = rng.log_uniform(1e4, 2e5);
        let mu = rng.uniform(0.1, 0.6);
        let xi = rng.sign() * rng.log_uniform(1e-6, 1e-1);
        let eta = rng.sign() * rng.log_uniform(1e-6, 1e-1);
        let phi = rng.sign() * rng.log_uniform(1e-2, 5.0);
        let nx = rng.int(3, 45);
        let ny = rng.int(3, 45);
        let mut f = Fastsim::new(nx, ny);
        let s = f.solve(a, b, &crp(xi, eta, phi), n, mu, G, NU).clone();
        let r = reference_fastsim(a, b, xi, eta, phi, n, mu, nx, ny);
        let fs = mu * n;
        let e = [
            (s.fx - r.fx).abs() / fs,
            (s.fy - r.fy).abs() / fs,
            (s.mz - r.mz).abs() / (fs * a.max(b)),
        ];
        for &x in &e {
            assert!(x < 1e-12, "case {cases}: force errors {e:?}");
            max_err = max_err.max(x);
        }
        let (lx, ly, _) = f.flexibilities();
        let pscale =
            r.px.iter()
                .chain(&r.py)
                .fold(0.0f64, |m, &p| m.max(p.abs()));
        let min_h = s
            .strip_dx
            .iter()
            .fold(f64::INFINITY, |m, &d| m.min(0.5 * d));
        let sscale = xi.abs() + eta.abs() + phi.abs() * a.max(b) + lx.max(ly) * pscale / min_h;
        for k in 0..nx * ny {
            assert!((s.px[k] - r.px[k]).abs() <= 1e-12 * pscale, "px cell {k}");
            assert!((s.py[k] - r.py[k]).abs() <= 1e-12 * pscale, "py cell {k}");
            assert!((s.sx[k] - r.sx[k]).abs() <= 1e-12 * sscale, "sx cell {k}");
            assert!((s.sy[k] - r.sy[k]).abs() <= 1e-12 * sscale, "sy cell {k}");
        }
        cases += 1;
    }
    println!("FASTSIM vs reference: {cases} cases, max relative force error {max_err:.2e}");
    assert!(cases >= 100);
}

/// Linear regime (|xi| = 1e-5, no cell slips) against Kalker's linear theory for a/b in
/// 0.2..5 on the default grid. FASTSIM with these flexibilities reproduces F_x (C11), F_y from
/// xi_y (C22) and from spin (C23) exactly in the continuum; the grid error of the default grid
/// is 1/(2 ny^2) = 0.195 % for pure xi_x, xi_y (measured, the y midpoint rule) and 0.07 % for
/// spin; the tolerance is 0.5 %. The spin moment from xi_y is the simplified theory's
/// (3 pi / 32) G a^2 b C22 xi_y (checked to 0.5 %), which differs from Kalker's linear theory
/// G (ab)^(3/2) C23 xi_y by the known FASTSIM factor (printed; about 0.73 for a = b).
#[test]
fn fastsim_linear_regime_matches_kalker() {
    let mut f = Fastsim::new(DEFAULT_NX, DEFAULT_NY);
    let n = 1e5;
    let mu = 0.3;
    for &ab in &[0.2, 0.3, 0.5, 1.0, 2.0, 3.0, 5.0] {
        let c = 5e-3;
        let a = c * f64::sqrt(ab);
        let b = c / f64::sqrt(ab);
        let (c11, c22, c23) = kalker::coefficients(a, b, NU);
        let x = 1e-5;
        let phi = x / (a * b).sqrt();
        // Pure longitudinal.
        let s = f.solve(a, b, &crp(x, 0.0, 0.0), n, mu, G, NU);
        let fx_k = -G * a * b * c11 * x;
        assert!(rel(s.fx, fx_k) < 5e-3, "a/b {ab}: Fx {} vs {fx_k}", s.fx);
        assert!(s.fy.abs() < 1e-9 * fx_k.abs());
        assert_eq!(f.slip_cells(), 0, "linear regime");
        // Pure lateral.
        let s = f.solve(a, b, &crp(0.0, x, 0.0), n, mu, G, NU);
        let fy_k = -G * a * b * c22 * x;
        assert!(rel(s.fy, fy_k) < 5e-3, "a/b {ab}: Fy {} vs {fy_k}", s.fy);
        let mz_simpl = 3.0 * PI / 32.0 * G * a * a * b * c22 * x;
        assert!(rel(s.mz, mz_simpl) < 5e-3, "Mz {} vs {mz_simpl}", s.mz);
        let mz_kalker = G * (a * b).powf(1.5) * c23 * x;
        println!(
            "a/b {ab}: Mz(xi_y) FASTSIM / Kalker linear theory = {:.3}",
            s.mz / mz_kalker
        );
        assert_eq!(f.slip_cells(), 0);
        // Pure spin.
        let s = f.solve(a, b, &crp(0.0, 0.0, phi), n, mu, G, NU).clone();
        let fy_k = -G * a * b * (a * b).sqrt() * c23 * phi;
        assert!(
            rel(s.fy, fy_k) < 5e-3,
            "a/b {ab}: Fy(phi) {} vs {fy_k}",
            s.fy
        );
        // Simplified theory M_z(phi) = -(8/15) a^2 b^3 phi / L_phi.
        let (_, _, lphi) = f.flexibilities();
        assert_eq!(f.slip_cells(), 0);
        let mz_phi = -8.0 / 15.0 * a * a * b.powi(3) * phi / lphi;
        // The y-midpoint rule on y^2 (1 - y^2/b^2) over-estimates by 15 h^2 / 24 with
        // h = 2/ny (0.98 % at ny = 16); tolerance that estimate + 0.3 %.
        let h = 2.0 / DEFAULT_NY as f64;
        let tol = 15.0 * h * h / 24.0 + 3e-3;
        assert!(rel(s.mz, mz_phi) < tol, "Mz(phi) {} vs {mz_phi}", s.mz);
        // Combined lateral + spin superpose.
        let s = f.solve(a, b, &crp(0.0, x, phi), n, mu, G, NU);
        let fy_k = -G * a * b * (c22 * x + (a * b).sqrt() * c23 * phi);
        assert!(
            rel(s.fy, fy_k) < 5e-3,
            "a/b {ab}: Fy(xi_y+phi) {} vs {fy_k}",
            s.fy
        );
    }
}

/// Saturation: |F| never exceeds mu N (random cases incl. heavy spin, 1e-12 relative), tends to
/// it as creepage grows (monotone creep-force curve, within 1e-9 of mu N at xi = 1), and full
/// sliding gives the rigid slip plus the elastic part (slip identity along each strip).
#[test]
fn fastsim_saturation_and_bound() {
    let mut rng = Rng(42);
    for _ in 0..300 {
        let a = rng.log_uniform(1e-3, 1e-2);
        let b = rng.log_uniform(1e-3, 1e-2);
        let n = rng.log_uniform(1e3, 3e5);
        let mu = rng.uniform(0.05, 0.8);
        let c = crp(
            rng.sign() * rng.log_uniform(1e-5, 1.0),
            rng.sign() * rng.log_uniform(1e-5, 1.0),
            rng.sign() * rng.log_uniform(1e-3, 20.0),
        );
        let mut f = Fastsim::new(rng.int(2, 50), rng.int(2, 50));
        let s = f.solve(a, b, &c, n, mu, G, NU);
        assert!(s.fx.hypot(s.fy) <= mu * n * (1.0 + 1e-12), "{c:?}");
    }
    let mut f = Fastsim::default();
    let (a, b, n, mu) = (6e-3, 4e-3, 1e5, 0.3);
    let mut last = 0.0;
    for k in 0..=25 {
        let x = 10f64.powf(-5.0 + 5.0 * k as f64 / 25.0);
        let s = f.solve(a, b, &crp(x, 0.5 * x, 0.0), n, mu, G, NU);
        let fm = s.fx.hypot(s.fy);
        assert!(
            fm >= last * (1.0 - 1e-12),
            "monotone creep-force curve at xi = {x}"
        );
        assert!(fm <= mu * n * (1.0 + 1e-12));
        last = fm;
    }
    assert!(rel(last, mu * n) < 1e-9, "saturated |F| {last}");
}

/// In every slipping cell the traction does negative work on the local slip (p.w < 0), and
/// (w_x / L_x, w_y / L_y) is antiparallel to p (the scaled-back part of the traction); the slip
/// obeys the strip identity sum_i w_i h_i = xi' x length + L p_last (telescoping of
/// w = xi' + L (p_i - p_{i-1}) / h with xi'_x = xi_x - phi y L_x/L_phi,
/// xi'_y = xi_y + phi x L_y/L_phi), to 1e-9 of its scale.
#[test]
fn fastsim_local_slip_identity() {
    let mut rng = Rng(7);
    for _ in 0..50 {
        let a = rng.log_uniform(2e-3, 8e-3);
        let b = rng.log_uniform(2e-3, 8e-3);
        let (n, mu) = (rng.log_uniform(2e4, 2e5), rng.uniform(0.2, 0.5));
        let (xi, eta, phi) = (
            rng.sign() * rng.log_uniform(1e-4, 5e-2),
            rng.sign() * rng.log_uniform(1e-4, 5e-2),
            rng.sign() * rng.log_uniform(1e-2, 3.0),
        );
        let mut f = Fastsim::new(rng.int(5, 40), rng.int(5, 30));
        let s = f.solve(a, b, &crp(xi, eta, phi), n, mu, G, NU).clone();
        let (lx, ly, lphi) = f.flexibilities();
        for j in 0..s.ny {
            let y = s.strip_y[j];
            let dx = s.strip_dx[j];
            let aj = 0.5 * dx * s.nx as f64;
            let (mut swx, mut swy) = (0.0, 0.0);
            let mut x_prev = aj;
            let mut x_last = aj;
            for i in 0..s.nx {
                let x = s.cell_x(j, i);
                let h = x_prev - x;
                let k = j * s.nx + i;
                swx += s.sx[k] * h;
                swy += s.sy[k] * h;
                let (p, w) = ((s.px[k], s.py[k]), (s.sx[k], s.sy[k]));
                let wm = w.0.hypot(w.1);
                if wm > 0.0 {
                    let pm = p.0.hypot(p.1);
                    let q = (w.0 / lx, w.1 / ly);
                    let qm = q.0.hypot(q.1);
                    assert!(
                        (p.0 * q.1 - p.1 * q.0).abs() <= 1e-9 * pm * qm,
                        "p parallel w/L"
                    );
                    assert!(p.0 * w.0 + p.1 * w.1 < 0.0, "traction opposes slip");
                }
                x_prev = x;
                x_last = x;
            }
            let len = aj - x_last;
            let last = j * s.nx + s.nx - 1;
            // The spin part of the traction rate is phi/L_phi, so with w = (L/h)(p_s - p) the
            // spin enters the slip scaled by L_x/L_phi resp. L_y/L_phi (see fastsim docs).
            let want_x = (xi - phi * y * lx / lphi) * len + lx * s.px[last];
            let want_y =
                eta * len + phi * ly / lphi * 0.5 * (aj * aj - x_last * x_last) + ly * s.py[last];
            let scale = (xi.abs() + eta.abs() + phi.abs() * a.max(b)) * 2.0 * aj;
            assert!(
                (swx - want_x).abs() <= 1e-9 * scale,
                "strip {j}: {swx} vs {want_x}"
            );
            assert!(
                (swy - want_y).abs() <= 1e-9 * scale,
                "strip {j}: {swy} vs {want_y}"
            );
        }
    }
}

/// Mirror symmetry y -> -y: (xi, eta, phi) -> (xi, -eta, -phi) gives F_x equal, F_y and M_z
/// opposite, and mirrored cells (strip j <-> ny-1-j), to 1e-12 relative.
#[test]
fn fastsim_mirror_symmetry() {
    let mut rng = Rng(99);
    for _ in 0..100 {
        let a = rng.log_uniform(1e-3, 1e-2);
        let b = rng.log_uniform(1e-3, 1e-2);
        let (n, mu) = (rng.log_uniform(1e4, 2e5), rng.uniform(0.1, 0.6));
        let (xi, eta, phi) = (
            rng.sign() * rng.log_uniform(1e-6, 1e-1),
            rng.sign() * rng.log_uniform(1e-6, 1e-1),
            rng.sign() * rng.log_uniform(1e-3, 5.0),
        );
        let (nx, ny) = (rng.int(3, 40), rng.int(3, 40));
        let mut f1 = Fastsim::new(nx, ny);
        let mut f2 = Fastsim::new(nx, ny);
        let s1 = f1.solve(a, b, &crp(xi, eta, phi), n, mu, G, NU);
        let s2 = f2.solve(a, b, &crp(xi, -eta, -phi), n, mu, G, NU);
        let fs = mu * n;
        assert!((s1.fx - s2.fx).abs() < 1e-12 * fs);
        assert!((s1.fy + s2.fy).abs() < 1e-12 * fs);
        assert!((s1.mz + s2.mz).abs() < 1e-12 * fs * a.max(b));
        let pscale = s1
            .px
            .iter()
            .chain(&s1.py)
            .fold(0.0f64, |m, &p| m.max(p.abs()));
        for j in 0..ny {
            for i in 0..nx {
                let k1 = j * nx + i;
                let k2 = (ny - 1 - j) * nx + i;
                assert!((s1.px[k1] - s2.px[k2]).abs() <= 1e-12 * pscale);
                assert!((s1.py[k1] + s2.py[k2]).abs() <= 1e-12 * pscale);
            }
        }
        // xi_x -> -xi_x with the others zero flips F_x.
        let s1 = f1.solve(a, b, &crp(xi, 0.0, 0.0), n, mu, G, NU).fx;
        let s2 = f2.solve(a, b, &crp(-xi, 0.0, 0.0), n, mu, G, NU).fx;
        assert!((s1 + s2).abs() < 1e-12 * fs);
    }
}

/// Grid convergence: the default grid's tangential force is within 1 % of a 200 x 200 grid
/// (|dF| <= 0.01 |F_fine|) over creepages 1e-5..1e-1 with spin up to 2 1/m and a/b 0.2..5.
/// The measured worst errors of a few grids are printed (the module docs and report quote them).
#[test]
fn fastsim_default_grid_converged() {
    let cases = [
        (1e-5, 1e-5, 0.0),
        (1e-4, 2e-4, 0.0),
        (1e-3, 0.0, 0.0),
        (1e-3, 1e-3, 0.1),
        (3e-3, -2e-3, 0.5),
        (2e-3, 5e-3, 1.0),
        (-5e-3, 1e-2, 2.0),
        (0.0, 0.0, 1.0),
        (2e-2, 3e-2, 0.0),
        (0.1, 0.05, 2.0),
    ];
    let (n, mu) = (1e5, 0.3);
    let mut fine = Fastsim::new(200, 200);
    let grids = [
        (DEFAULT_NX, DEFAULT_NY),
        (20, 20),
        (40, 20),
        (60, 20),
        (80, 20),
    ];
    let mut worst = vec![0.0f64; grids.len()];
    for &ab in &[0.2, 0.5, 1.0, 2.0, 5.0] {
        let c = 5e-3;
        let (a, b) = (c * f64::sqrt(ab), c / f64::sqrt(ab));
        for &(x, y, p) in &cases {
            let r = fine.solve(a, b, &crp(x, y, p), n, mu, G, NU);
            let (rx, ry) = (r.fx, r.fy);
            for (g, &(nx, ny)) in grids.iter().enumerate() {
                let mut f = Fastsim::new(nx, ny);
                let s = f.solve(a, b, &crp(x, y, p), n, mu, G, NU);
                let e = (s.fx - rx).hypot(s.fy - ry) / rx.hypot(ry);
                worst[g] = worst[g].max(e);
                if g == 0 {
                    assert!(e < 0.01, "a/b {ab}, creep ({x},{y},{p}): error {e}");
                }
            }
        }
    }
    for (g, &(nx, ny)) in grids.iter().enumerate() {
        println!(
            "grid {nx} x {ny}: worst |dF|/|F| vs 200x200 = {:.3} %",
            100.0 * worst[g]
        );
    }
}

// ---------------------------------------------------------------------------------------------
// Creepages
// ---------------------------------------------------------------------------------------------

/// A contact point at wheel-fixed offset (x_w, sigma b0, -radius) rotated with the wheelset's
/// roll and yaw, on a tread of contact angle `angle`.
fn contact_at(side: Side, pose: &WheelsetPose, b0: f64, radius: f64, angle: f64) -> ContactPoint {
    let r = [0.0, side.sigma() * b0, -radius];
    let (sr, cr) = pose.roll.sin_cos();
    let (sy, cy) = pose.yaw.sin_cos();
    let r1 = [r[0], cr * r[1] - sr * r[2], sr * r[1] + cr * r[2]];
    let r2 = [cy * r1[0] - sy * r1[1], sy * r1[0] + cy * r1[1], r1[2]];
    ContactPoint {
        angle,
        x: r2[0],
        y: r2[1],
        z: r2[2],
        rolling_radius: radius,
        ..Default::default()
    }
}

/// Pure rolling on straight track: zero creepages for a flat tread (to 1e-15); on a coned
/// contact (angle d) xi_x = xi_y = 0 and the geometric spin -sigma sin(d)/R.
#[test]
fn creepage_pure_rolling() {
    let (v, r0, b0) = (30.0, 0.625, 0.75);
    for side in Side::BOTH {
        for &d in &[0.0, 0.05, 1.2] {
            let pose = WheelsetPose::default();
            let cp = contact_at(side, &pose, b0, r0, d);
            let ws = WheelsetKinematics {
                pose,
                spin: v / r0,
                speed: v,
                ..Default::default()
            };
            let c = creepages(side, &cp, &ws, &RailKinematics::default());
            assert!(c.xi_x.abs() < 1e-15 && c.xi_y.abs() < 1e-15, "{c:?}");
            assert!((c.phi + side.sigma() * d.sin() / r0).abs() < 1e-15, "{c:?}");
        }
    }
}

/// Small-angle hand formulas (Garg & Dukkipati 1984, ch. 5; Wickens): for a tread contact
/// (angle d = 0.02..0.05) and small yaw, lateral velocity, roll rate, yaw rate and curvature,
/// with the vertical velocity given by the wheel rolling on the rail (v.n = 0):
/// xi_x = 1 - Omega R/V - kappa (y + sigma b0) - sigma b0 yaw_rate / V,
/// xi_y = ((vy + R roll_rate)/V - yaw) / cos d, phi = -sigma sin d / R + cos d (yaw_rate/V + kappa).
/// Neglected terms are products of two small quantities (<= 1e-5 here); tolerance 2e-5 on
/// creepages and 2e-3 1/m on spin.
#[test]
fn creepage_small_angle_hand_formulas() {
    let mut rng = Rng(2024);
    let (v, r0, b0) = (25.0, 0.625, 0.7465);
    for _ in 0..200 {
        let side = if rng.next_u64() & 1 == 0 {
            Side::Left
        } else {
            Side::Right
        };
        let sigma = side.sigma();
        let pose = WheelsetPose {
            y: rng.uniform(-5e-3, 5e-3),
            z: 0.0,
            roll: 0.0,
            yaw: rng.uniform(-2e-3, 2e-3),
        };
        let radius = r0 + rng.uniform(-3e-3, 3e-3);
        let d = rng.uniform(0.02, 0.05);
        let cp = contact_at(side, &pose, b0, radius, d);
        let vy = rng.uniform(-0.05, 0.05);
        let roll_rate = rng.uniform(-0.01, 0.01);
        let yaw_rate = rng.uniform(-0.02, 0.02);
        let kappa = rng.uniform(-1.0 / 300.0, 1.0 / 300.0);
        let spin = v / r0 + rng.uniform(-0.05, 0.05);
        // Vertical velocity from rolling on the rail: the normal relative velocity vanishes,
        // to first order vz + roll_rate r_y = sigma tan(d) (vy + R roll_rate - V yaw).
        let vz = sigma * d.tan() * (vy + radius * roll_rate - v * pose.yaw) - roll_rate * cp.y;
        let ws = WheelsetKinematics {
            pose,
            vx: 0.0,
            vy,
            vz,
            roll_rate,
            yaw_rate,
            spin,
            speed: v,
            kappa,
        };
        let c = creepages(side, &cp, &ws, &RailKinematics::default());
        let xi_x =
            1.0 - spin * radius / v - kappa * (pose.y + sigma * b0) - sigma * b0 * yaw_rate / v;
        let xi_y = ((vy + radius * roll_rate) / v - pose.yaw) / d.cos();
        let phi = -sigma * d.sin() / radius + d.cos() * (yaw_rate / v + kappa);
        assert!((c.xi_x - xi_x).abs() < 2e-5, "xi_x {} vs {xi_x}", c.xi_x);
        assert!((c.xi_y - xi_y).abs() < 2e-5, "xi_y {} vs {xi_y}", c.xi_y);
        assert!((c.phi - phi).abs() < 2e-3, "phi {} vs {phi}", c.phi);
    }
    // Outer (left) wheel of a right-hand curve (kappa < 0), radial wheelset, equal radii:
    // xi_x = +b0 / R_curve > 0 (the outer wheel is braked), inner wheel the opposite.
    let pose = WheelsetPose::default();
    let ws = WheelsetKinematics {
        spin: v / r0,
        speed: v,
        kappa: -1.0 / 300.0,
        ..Default::default()
    };
    let cl = creepages(
        Side::Left,
        &contact_at(Side::Left, &pose, b0, r0, 0.0),
        &ws,
        &RailKinematics::default(),
    );
    let cr = creepages(
        Side::Right,
        &contact_at(Side::Right, &pose, b0, r0, 0.0),
        &ws,
        &RailKinematics::default(),
    );
    assert!((cl.xi_x - b0 / 300.0).abs() < 1e-14 && (cr.xi_x + b0 / 300.0).abs() < 1e-14);
}

/// Relative motion only: a rail moving laterally and vertically with the wheelset, or rolling
/// about its torsion centre together with the wheelset, leaves the creepages of pure rolling
/// (zero) unchanged; a rail moving alone gives the opposite creepage of the wheelset moving.
#[test]
fn creepage_rail_motion_is_relative() {
    let (v, r0, b0) = (20.0, 0.625, 0.75);
    let pose = WheelsetPose::default();
    for side in Side::BOTH {
        let mut cp = contact_at(side, &pose, b0, r0, 0.0);
        // Torsion centre 0.08 m below the rail top, 0.01 m inboard.
        let centre = [cp.y - side.sigma() * 0.01, cp.z - 0.08];
        cp.rail_lever_y = cp.y - centre[0];
        cp.rail_lever_z = cp.z - centre[1];
        let base = WheelsetKinematics {
            pose,
            spin: v / r0,
            speed: v,
            ..Default::default()
        };
        // Common translation.
        let ws = WheelsetKinematics {
            vy: 0.03,
            vz: -0.02,
            ..base
        };
        let rail = RailKinematics {
            vy: 0.03,
            vz: -0.02,
            ..Default::default()
        };
        let c = creepages(side, &cp, &ws, &rail);
        assert!(c.xi_x.abs() < 1e-15 && c.xi_y.abs() < 1e-15, "{c:?}");
        // Common rotation about the rail's torsion centre at rate w: the wheelset centre
        // (0, 0) moves with w e_x x (p - c).
        let w = 0.4;
        let ws = WheelsetKinematics {
            vy: -w * (0.0 - centre[1]),
            vz: w * (0.0 - centre[0]),
            roll_rate: w,
            ..base
        };
        let rail = RailKinematics {
            roll_rate: w,
            ..Default::default()
        };
        let c = creepages(side, &cp, &ws, &rail);
        assert!(c.xi_x.abs() < 1e-15 && c.xi_y.abs() < 1e-15, "{c:?}");
        // Rail alone moving laterally: opposite of the wheelset moving.
        let c_rail = creepages(
            side,
            &cp,
            &base,
            &RailKinematics {
                vy: 0.05,
                ..Default::default()
            },
        );
        let c_ws = creepages(
            side,
            &cp,
            &WheelsetKinematics { vy: 0.05, ..base },
            &RailKinematics::default(),
        );
        assert!((c_rail.xi_y + c_ws.xi_y).abs() < 1e-15 && c_ws.xi_y > 0.0);
    }
}
