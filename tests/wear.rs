//! Acceptance tests of the online wear model (`locotrackwear::wear`), `docs/wear.md`.
//!
//! Every test builds its own synthetic FASTSIM cell field (`PatchSolution`) and compares with an
//! independent reference computed in the test: hand calculation with the unit conversions
//! written out, a mass balance, geometry of the mapping, closed-form transfer functions of the
//! filters, the closed-form geometry of a cone, and grid convergence.

use locotrackwear::contact::fastsim::PatchSolution;
use locotrackwear::contact::ContactPoint;
use locotrackwear::frame::Side;
use locotrackwear::params::WearParams;
use locotrackwear::wear::{filter, usfd_rate, CellTraction, WearModel};
use std::f64::consts::PI;

const RHO: f64 = 7800.0;
const R0: f64 = 0.625;

/// One-strip, one-cell patch centred on the patch origin.
fn one_cell_patch(p_pa: f64, slip: f64, dx: f64, dy: f64) -> PatchSolution {
    PatchSolution {
        nx: 1,
        ny: 1,
        a: 0.5 * dx,
        b: 0.5 * dy,
        dy,
        strip_y: vec![0.0],
        strip_dx: vec![dx],
        px: vec![p_pa],
        py: vec![0.0],
        sx: vec![slip],
        sy: vec![0.0],
        fx: 0.0,
        fy: 0.0,
        mz: 0.0,
        forces_only: false,
    }
}

/// Synthetic elliptic patch (semi-axes a, b; nx x ny cells). Traction `mu p3` (direction
/// (0.8, 0.6)) with the Hertz pressure `p3 = p0 sqrt(1 - x^2/a^2 - y^2/b^2)`; slip only in the
/// trailing part of each strip (x < x_s(y)), its magnitude growing linearly towards the trailing
/// edge from `g0` to `g1`, zero (stick) in the leading part. The field is an analytic
/// function of (x, y), so refining the grid converges.
#[allow(clippy::too_many_arguments)]
fn elliptic_patch(
    a: f64,
    b: f64,
    nx: usize,
    ny: usize,
    p0: f64,
    mu: f64,
    g0: f64,
    g1: f64,
) -> PatchSolution {
    let dy = 2.0 * b / ny as f64;
    let mut ps = PatchSolution {
        nx,
        ny,
        a,
        b,
        dy,
        ..Default::default()
    };
    for j in 0..ny {
        let y = -b + (j as f64 + 0.5) * dy;
        let aj = a * (1.0 - (y / b).powi(2)).max(0.0).sqrt();
        let dx = 2.0 * aj / nx as f64;
        ps.strip_y.push(y);
        ps.strip_dx.push(dx);
        // Slip zone: trailing part, its length grows towards +y (asymmetric on purpose).
        let x_s = aj * (0.3 * (y / b));
        for i in 0..nx {
            let x = aj - (i as f64 + 0.5) * dx;
            let p3 = p0 * (1.0 - (x / a).powi(2) - (y / b).powi(2)).max(0.0).sqrt();
            if x < x_s {
                let t = (x_s - x) / (x_s + aj).max(1e-30);
                ps.px.push(mu * p3 * 0.8);
                ps.py.push(mu * p3 * 0.6);
                ps.sx.push((g0 + (g1 - g0) * t) * 0.6);
                ps.sy.push(-(g0 + (g1 - g0) * t) * 0.8);
            } else {
                // Stick: same traction (continuous across the stick/slip boundary), no slip.
                ps.px.push(mu * p3 * 0.8);
                ps.py.push(mu * p3 * 0.6);
                ps.sx.push(0.0);
                ps.sy.push(0.0);
            }
        }
    }
    ps
}

fn contact(s_wheel: f64, angle: f64) -> ContactPoint {
    ContactPoint {
        s_wheel,
        angle,
        penetration: 1e-4,
        rolling_radius: R0,
        ..Default::default()
    }
}

fn params(fine: f64) -> WearParams {
    WearParams {
        fine_grid: fine,
        ..Default::default()
    }
}

/// Sum of depth x cell width over the fine grid (lateral integral of the normal depth).
fn lateral_integral(m: &WearModel, wheel: usize) -> f64 {
    let (_, ds, _) = m.fine_grid();
    m.wheels[wheel].depth_total.iter().sum::<f64>() * ds
}

#[test]
fn one_cell_by_hand_each_regime() {
    // Cell: dx = 0.5 mm along rolling, strip dy = 0.1 mm (one fine cell, aligned with it).
    // Traction p = 400 MPa = 400 N/mm^2; slip chosen so that I_w = p * slip hits each regime.
    let dx = 0.5e-3;
    let dy = 1e-4;
    let p_pa = 400e6;
    let p_n_mm2 = p_pa * 1e-6; // Pa -> N/mm^2
    let v = 20.0; // m/s
    let dt = 1e-4; // s
                   // (I_w, K_w by hand from the published table)
    let cases = [
        (4.0, 5.3 * 4.0),               // K1
        (10.39, 5.3 * 10.39),           // just below 10.4: K1 = 55.067
        (10.41, 55.0),                  // just above 10.4: K2
        (40.0, 55.0),                   // K2
        (77.19, 55.0),                  // just below 77.2: K2
        (77.21, 61.9 * 77.21 - 4778.7), // just above 77.2: K3 = 0.599 (the published jump)
        (120.0, 61.9 * 120.0 - 4778.7), // K3 = 2649.3
    ];
    for &(i_w, k_w) in &cases {
        assert!((usfd_rate(i_w) - k_w).abs() < 1e-9, "K_w({i_w})");
        let slip = i_w / p_n_mm2;
        let mut m = WearModel::new(&params(1e-4), (-0.01, 0.01), 1);
        // The literal per-node product |p_i| |gamma_i| (the interval mean is checked below).
        m.cell_traction = CellTraction::Node;
        // Contact at the centre of fine cell 100 (s0 = -10 mm, ds = 0.1 mm), tread angle 0.
        let sc = m.fine_cell_centre(100);
        let patch = one_cell_patch(p_pa, slip, dx, dy);
        m.accumulate(
            0,
            Side::Left,
            &contact(sc, 0.0),
            &patch,
            v,
            dt,
            R0,
            1.0,
            RHO,
        );
        // By hand: K_w [ug/(m mm^2)] * dx [m] = ug/mm^2; * 1e-9 kg/ug / 1e-6 m^2/mm^2 = kg/m^2;
        // / rho -> m per passage; times v dt / (2 pi r0) passages in the step.
        let delta_cell = k_w * dx * (1e-9 / 1e-6) / RHO;
        let expected = delta_cell * v * dt / (2.0 * PI * R0);
        let got = m.wheels[0].depth_total[100];
        assert!(
            (got - expected).abs() <= 1e-9 * expected,
            "I_w {i_w}: depth {got:e} expected {expected:e}"
        );
        // Nothing elsewhere (strip exactly covers one cell up to rounding).
        let total = lateral_integral(&m, 0);
        assert!((total - expected * dy).abs() <= 1e-9 * expected * dy);
    }
    // Interval-mean traction (default), by hand: a strip of two cells of dx = 0.5 mm, the first
    // sticking with |p_0| = 300 MPa, the second slipping with |p_1| = 200 MPa (on the bound)
    // and slip 0.01: p = (300 + 200) / 2 = 250 N/mm^2, I_w = 2.5 N/mm^2 -> K1: K_w = 13.25
    // ug/(m mm^2). A single slipping cell at the leading edge uses (0 + |p|) / 2.
    let mut patch = one_cell_patch(0.0, 0.0, dx, dy);
    patch.nx = 2;
    patch.strip_dx = vec![dx];
    patch.px = vec![300e6, 0.0];
    patch.py = vec![0.0, 200e6];
    patch.sx = vec![0.0, 0.0];
    patch.sy = vec![0.0, 0.01];
    let mut m = WearModel::new(&params(1e-4), (-0.01, 0.01), 1);
    assert_eq!(m.cell_traction, CellTraction::IntervalMean);
    let sc = m.fine_cell_centre(100);
    m.accumulate(
        0,
        Side::Right,
        &contact(sc, 0.0),
        &patch,
        v,
        dt,
        R0,
        1.0,
        RHO,
    );
    let k_w = 5.3 * (0.5 * (300.0 + 200.0) * 0.01);
    let expected = k_w * dx * (1e-9 / 1e-6) / RHO * v * dt / (2.0 * PI * R0);
    let got = m.wheels[0].depth_total[100];
    assert!(
        (got - expected).abs() <= 1e-9 * expected,
        "{got:e} vs {expected:e}"
    );
    let patch = one_cell_patch(400e6, 0.02, dx, dy); // I_w = (0 + 400)/2 * 0.02 = 4 -> K1
    let mut m = WearModel::new(&params(1e-4), (-0.01, 0.01), 1);
    m.accumulate(
        0,
        Side::Left,
        &contact(sc, 0.0),
        &patch,
        v,
        dt,
        R0,
        1.0,
        RHO,
    );
    let expected = 5.3 * 4.0 * dx * (1e-9 / 1e-6) / RHO * v * dt / (2.0 * PI * R0);
    let got = m.wheels[0].depth_total[100];
    assert!(
        (got - expected).abs() <= 1e-9 * expected,
        "{got:e} vs {expected:e}"
    );

    // Breakpoint sides: 10.4 continuous to rounding (55.12 vs 55), 77.2 jumps down to ~0.6.
    assert!((usfd_rate(10.399_999_9) - usfd_rate(10.400_000_1)).abs() < 0.13);
    assert!(usfd_rate(77.200_001) < 1.0 && usfd_rate(77.2) == 55.0);
}

#[test]
fn mass_balance_to_1e9() {
    for mode in [CellTraction::Node, CellTraction::IntervalMean] {
        mass_balance(mode);
    }
}

fn mass_balance(mode: CellTraction) {
    let fac = 3.0;
    let mut m = WearModel::new(&params(1e-4), (-0.07, 0.04), 2);
    m.cell_traction = mode;
    let mut mass_expected = [0.0f64; 2];
    let dt = 1e-4;
    for step in 0..2000 {
        let v = 15.0 + 5.0 * (step as f64 * 1e-3).sin();
        // Vary the patch so all three regimes occur: p0 up to 1.5 GPa, mu 0.3, slip to 8e-3.
        let p0 = 0.9e9 + 0.6e9 * (step as f64 * 0.01).cos().abs();
        let g1 = 2e-3 + 1e-3 * (step % 7) as f64;
        let patch = elliptic_patch(6e-3, 5e-3, 12, 15, p0, 0.3, 1e-4, g1);
        let cps = [contact(0.002, 0.04), contact(0.034, 1.05)]; // tread and flange
        for (w, cp) in cps.iter().enumerate() {
            let side = if w == 0 { Side::Left } else { Side::Right };
            m.accumulate(w, side, cp, &patch, v, dt, R0, fac, RHO);
            // Independent mass: each cell area dx dy [m^2] = 1e6 dx dy mm^2 is rolled over for
            // v dt metres; K_w in ug/(m mm^2); 1 ug = 1e-9 kg. Cell traction per `mode`.
            for j in 0..patch.ny {
                for i in 0..patch.nx {
                    let c = j * patch.nx + i;
                    let p_node = patch.px[c].hypot(patch.py[c]);
                    let p = match mode {
                        CellTraction::Node => p_node,
                        CellTraction::IntervalMean => {
                            let prev = if i == 0 {
                                0.0
                            } else {
                                patch.px[c - 1].hypot(patch.py[c - 1])
                            };
                            0.5 * (prev + p_node)
                        }
                    } * 1e-6;
                    let g = patch.sx[c].hypot(patch.sy[c]);
                    let area_mm2 = patch.strip_dx[j] * patch.dy * 1e6;
                    mass_expected[w] += fac * usfd_rate(p * g) * v * dt * area_mm2 * 1e-9;
                }
            }
        }
    }
    for (w, &expected) in mass_expected.iter().enumerate() {
        let mass_model = m.worn_volume(w, R0) * RHO;
        let rel = (mass_model - expected).abs() / expected;
        println!("{mode:?} wheel {w}: mass model {mass_model:e} kg, expected {expected:e} kg, rel {rel:e}");
        assert!(expected > 0.0);
        assert!(rel < 1e-9, "mass balance rel error {rel:e}");
    }
    // Lateral integral of the depth equals the area * cos(delta) (tread and flange).
    let li = lateral_integral(&m, 0);
    assert!((li - m.wear_area(0) * 0.04f64.cos()).abs() < 1e-9 * li);
    let li1 = lateral_integral(&m, 1);
    assert!((li1 - m.wear_area(1) * 1.05f64.cos()).abs() < 1e-9 * li1);
}

#[test]
fn flange_patch_lands_on_flange_and_sides_mirror() {
    let (a, b) = (3e-3, 2.5e-3);
    let patch = elliptic_patch(a, b, 10, 20, 1.2e9, 0.3, 1e-4, 3e-3);
    let delta = 1.1; // rad, flange contact
    let sc = 0.032;
    let mut m = WearModel::new(&params(1e-4), (-0.07, 0.04), 2);
    m.accumulate(
        0,
        Side::Left,
        &contact(sc, delta),
        &patch,
        20.0,
        1e-4,
        R0,
        1.0,
        RHO,
    );
    m.accumulate(
        1,
        Side::Right,
        &contact(sc, delta),
        &patch,
        20.0,
        1e-4,
        R0,
        1.0,
        RHO,
    );
    let (_, ds, n) = m.fine_grid();
    let half_extent = b * delta.cos(); // projected half width of the patch on s_w
    for w in 0..2 {
        let d = &m.wheels[w].depth_total;
        let first = d.iter().position(|&v| v > 0.0).unwrap();
        let last = d.iter().rposition(|&v| v > 0.0).unwrap();
        let lo = m.fine_cell_centre(first) - 0.5 * ds;
        let hi = m.fine_cell_centre(last) + 0.5 * ds;
        println!(
            "wheel {w}: wear on [{lo:.5}, {hi:.5}] m, expected [{:.5}, {:.5}]",
            sc - half_extent,
            sc + half_extent
        );
        // On the flange only (nothing on the tread, s_w < 25 mm).
        assert!(lo > 0.025);
        // Lateral extent = patch width projected (2 b cos delta), within one fine cell per end
        // (the outermost strip may carry no slip, hence up to one strip width dy cos(delta) too).
        let strip = patch.dy * delta.cos();
        assert!((lo - (sc - half_extent)).abs() <= ds + strip, "lo {lo}");
        assert!((hi - (sc + half_extent)).abs() <= ds + strip, "hi {hi}");
    }
    // Mirror: the slip zone is larger at +y_p. Left wheel (sigma +1): +y_p -> smaller s_w.
    // Right wheel: +y_p -> larger s_w. So depth_left(sc + u) = depth_right(sc - u).
    let k_c = ((sc - m.fine_grid().0) / ds).round() as usize; // cell edge at sc
    let mut max_diff: f64 = 0.0;
    let mut max_val: f64 = 0.0;
    for u in 0..40 {
        if k_c + u >= n || u + 1 > k_c {
            break;
        }
        let l = m.wheels[0].depth_total[k_c + u];
        let r = m.wheels[1].depth_total[k_c - 1 - u];
        max_diff = max_diff.max((l - r).abs());
        max_val = max_val.max(l.abs());
    }
    println!("mirror: max diff {max_diff:e}, max depth {max_val:e}");
    assert!(max_diff <= 1e-9 * max_val);
    // And the distribution is not symmetric about sc (so the mirror test is meaningful).
    let left_lo: f64 = m.wheels[0].depth_total[..k_c].iter().sum();
    let left_hi: f64 = m.wheels[0].depth_total[k_c..].iter().sum();
    assert!(
        left_lo > 1.2 * left_hi,
        "more wear at s < sc on the left wheel: {left_lo} vs {left_hi}"
    );
}

#[test]
fn constant_creepage_linear_in_distance() {
    let patch = elliptic_patch(6e-3, 5e-3, 10, 12, 1.0e9, 0.3, 1e-4, 2e-3);
    let mut m = WearModel::new(&params(1e-4), (-0.07, 0.04), 1);
    let (v, dt) = (25.0, 1e-4);
    let cp = contact(0.0, 0.05);
    let mut samples = Vec::new();
    for step in 1..=3000 {
        m.accumulate(0, Side::Left, &cp, &patch, v, dt, R0, 1.0, RHO);
        if step % 1000 == 0 {
            samples.push((step as f64 * v * dt, m.wear_area(0), m.max_depth(0)));
        }
    }
    let (d1, a1, h1) = samples[0];
    for &(d, a, h) in &samples[1..] {
        let ra = (a / a1) / (d / d1);
        let rh = (h / h1) / (d / d1);
        println!("distance {d} m: area ratio/dist ratio {ra}, depth ratio/dist ratio {rh}");
        assert!((ra - 1.0).abs() < 1e-9 && (rh - 1.0).abs() < 1e-9);
    }
}

#[test]
fn filter_and_spline_preserve_shape_area_and_attenuate_ripple() {
    let h = 1e-4;
    let window = 2e-3;
    let n = 1000;
    let x: Vec<f64> = (0..n).map(|k| (k as f64 + 0.5) * h).collect();
    let xc = 0.5 * n as f64 * h;
    let sig = 5e-3;
    let smooth: Vec<f64> = x
        .iter()
        .map(|&s| (-(s - xc).powi(2) / (2.0 * sig * sig)).exp())
        .collect();

    // Moving average: area preserved exactly (any input), Gaussian kept within 1 % of its peak.
    let mut out = Vec::new();
    filter::moving_average(&smooth, h, window, &mut out);
    let a0: f64 = smooth.iter().sum();
    let a1: f64 = out.iter().sum();
    assert!((a0 - a1).abs() < 1e-12 * a0);
    let err = smooth
        .iter()
        .zip(&out)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    println!("moving average: Gaussian (sigma 5 mm) max change {err:.4} of peak");
    assert!(err < 0.01);
    // Area preserved also with wear at the grid edge.
    let edge: Vec<f64> = (0..n)
        .map(|k| if k < 7 { 1.0 + k as f64 } else { 0.0 })
        .collect();
    filter::moving_average(&edge, h, window, &mut out);
    let (e0, e1): (f64, f64) = (edge.iter().sum(), out.iter().sum());
    assert!((e0 - e1).abs() < 1e-12 * e0);

    // Ripple: interior amplitude ratio equals the discrete transfer function (closed form).
    let w = filter::moving_average_weights(window, h);
    for &lambda_r in &[3e-3, 1.5e-3, 1e-3] {
        let k = 2.0 * PI / lambda_r;
        let ripple: Vec<f64> = x.iter().map(|&s| (k * s).sin()).collect();
        filter::moving_average(&ripple, h, window, &mut out);
        let (mut num, mut den) = (0.0, 0.0);
        for i in 100..900 {
            num += out[i] * ripple[i];
            den += ripple[i] * ripple[i];
        }
        let measured = num / den;
        let expected = filter::moving_average_transfer(&w, k, h);
        let cont = (k * window / 2.0).sin() / (k * window / 2.0);
        println!("moving average, wavelength {lambda_r}: gain {measured:.5} (discrete {expected:.5}, continuous sinc {cont:.5})");
        assert!((measured - expected).abs() < 1e-3);
    }

    // Smoothing spline (cut-off L_c = 4 mm, lambda = (L_c/2pi)^4): gain 1/(1 + (L_c/L)^4).
    let lc = 4e-3;
    let lam = filter::lambda_for_cutoff(lc);
    let wts = vec![h; n];
    let mut g = Vec::new();
    filter::smoothing_spline(&x, &smooth, &wts, lam, &mut g).unwrap();
    let err = smooth
        .iter()
        .zip(&g)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    let (s0, s1): (f64, f64) = (smooth.iter().sum(), g.iter().sum());
    println!(
        "spline: Gaussian max change {err:.5} of peak, area change {:e}",
        (s0 - s1) / s0
    );
    assert!(err < 0.01);
    assert!((s0 - s1).abs() < 1e-10 * s0);
    for &lambda_r in &[12e-3, 4e-3, 2e-3] {
        let k = 2.0 * PI / lambda_r;
        let ripple: Vec<f64> = x.iter().map(|&s| (k * s).sin()).collect();
        filter::smoothing_spline(&x, &ripple, &wts, lam, &mut g).unwrap();
        let (mut num, mut den) = (0.0, 0.0);
        for i in 200..800 {
            num += g[i] * ripple[i];
            den += ripple[i] * ripple[i];
        }
        let measured = num / den;
        let expected = 1.0 / (1.0 + (lc / lambda_r).powi(4));
        println!(
            "spline, wavelength {lambda_r}: gain {measured:.5} (continuous theory {expected:.5})"
        );
        assert!((measured - expected).abs() < 0.02 * expected.max(0.05));
    }

    // The whole chain used by the model (moving average 2 mm + spline 4 mm): a 1 mm ripple on a
    // Gaussian wear shape is attenuated below 1e-3 of its amplitude, the shape kept within 2 %.
    let mut m = WearModel::new(&params(h), (0.0, n as f64 * h), 1);
    assert_eq!(m.fine_grid().2, n);
    let amp = 0.2;
    m.wheels[0].depth_since_update = x
        .iter()
        .zip(&smooth)
        .map(|(&s, &g)| 1e-6 * (g + amp * g * (2.0 * PI * s / 1e-3).sin()))
        .collect();
    let f = m.filtered_since_update(0).unwrap();
    let resid = f
        .iter()
        .zip(&smooth)
        .map(|(a, b)| (a / 1e-6 - b).abs())
        .fold(0.0, f64::max);
    println!("chain: max deviation from the ripple-free shape {resid:.5} (ripple amplitude {amp})");
    assert!(resid < 0.02);
    let area_in: f64 = m.wheels[0].depth_since_update.iter().sum();
    let area_out: f64 = f.iter().sum();
    assert!((area_in - area_out).abs() < 1e-10 * area_in);
}

#[test]
fn update_profile_cone_and_reset() {
    let alpha: f64 = 0.4; // cone angle (rad)
    let mut m = WearModel::new(&params(1e-4), (-0.04, 0.04), 2);
    let d = 2e-6;
    for v in m.wheels[1].depth_since_update.iter_mut() {
        *v = d;
    }
    m.wheels[1].area_since_update = 1.0;
    let s: Vec<f64> = (0..61).map(|i| -0.03 + i as f64 * 1e-3).collect();
    let r: Vec<f64> = s.iter().map(|&x| 0.46 + x * alpha.tan()).collect();
    let (mut so, mut ro) = (Vec::new(), Vec::new());
    m.update_profile(1, &s, &r, &mut so, &mut ro);
    assert_eq!(so, s);
    assert_eq!(ro.len(), r.len());
    let expected = d / alpha.cos();
    let mut max_err: f64 = 0.0;
    for (a, b) in ro.iter().zip(&r) {
        max_err = max_err.max(((b - a) - expected).abs());
    }
    println!(
        "cone: lowered by {:e} m, expected d/cos = {expected:e}, max error {max_err:e}",
        r[30] - ro[30]
    );
    assert!(max_err < 1e-6 * expected);
    assert!(m.wheels[1].depth_since_update.iter().all(|&v| v == 0.0));
    assert_eq!(m.wheels[1].area_since_update, 0.0);
    assert_eq!(m.wheels[1].updates, 1);
    // A second update with nothing accumulated leaves the profile unchanged.
    let (mut so2, mut ro2) = (Vec::new(), Vec::new());
    m.update_profile(1, &so, &ro, &mut so2, &mut ro2);
    assert!(ro2.iter().zip(&ro).all(|(a, b)| (a - b).abs() < 1e-15));
    // Bad input: lengths differ -> error, profile unchanged.
    assert!(m
        .try_update_profile(1, &s, &r[..10], &mut so2, &mut ro2)
        .is_err());
}

#[test]
fn revolution_bookkeeping() {
    let mut m = WearModel::new(&params(1e-4), (-0.01, 0.01), 2);
    let dphi = 20.0 * 1e-4 / R0; // V h / r per step
    let mut count = 0;
    let steps = 100_000;
    for _ in 0..steps {
        if m.advance_rotation(0, dphi) {
            count += 1;
        }
    }
    let expected = (steps as f64 * dphi / (2.0 * PI)).floor() as u64;
    assert_eq!(count, expected);
    assert_eq!(m.wheels[0].revolutions, expected);
    assert_eq!(m.wheels[1].revolutions, 0);
    assert!(!m.advance_rotation(7, 1.0));
}

#[test]
fn grid_refinement_changes_area_less_than_5_percent() {
    let run = |fine: f64, nx: usize, ny: usize, mode: CellTraction| -> (f64, Vec<f64>) {
        let patch = elliptic_patch(6e-3, 5e-3, nx, ny, 1.1e9, 0.3, 1e-4, 2.5e-3);
        let mut m = WearModel::new(&params(fine), (-0.07, 0.04), 1);
        m.cell_traction = mode;
        let cp = contact(0.004, 0.3);
        for _ in 0..100 {
            m.accumulate(0, Side::Left, &cp, &patch, 20.0, 1e-4, R0, 1.0, RHO);
        }
        let mut out = vec![0.0; m.output_grid().len()];
        m.depth_on_output_grid(0, &mut out);
        (m.wear_area(0), out)
    };
    let max_diff = |d: &[f64], r: &[f64]| -> f64 {
        let peak = r.iter().fold(0.0f64, |m, &v| m.max(v));
        d.iter()
            .zip(r)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
            / peak
    };
    // (1) Wear (fine) grid 0.4, 0.2, 0.1 (default), 0.05 mm against 0.025 mm, same patch:
    // area within 5 % (conservative mapping: expected at round-off), depth on the 1 mm output
    // grid within 5 % of the peak.
    let mode = CellTraction::default();
    let (a_ref, d_ref) = run(2.5e-5, 20, 20, mode);
    for &fine in &[4e-4, 2e-4, 1e-4, 5e-5] {
        let (a, d) = run(fine, 20, 20, mode);
        let rel = (a - a_ref).abs() / a_ref;
        let dm = max_diff(&d, &d_ref);
        println!(
            "wear grid {fine} m: area rel diff {rel:e}, output depth max diff {dm:.4} of peak"
        );
        assert!(rel < 0.05);
        assert!(dm < 0.05);
    }
    // (2) Patch grid of the synthetic field 10..80 against 160 x 160: the difference decreases
    // with refinement and is < 5 % from 20 x 20 on. The synthetic slip is sampled at the cell
    // centres, so it pairs with the node traction (`CellTraction::Node`); the interval mean is
    // matched to FASTSIM's slip of the step between centres and is checked with the real
    // FASTSIM in `fastsim_grid_refinement_wear_area` and
    // `fastsim_mild_regime_wear_converges_to_5_3_t_gamma`. (With the interval mean this
    // synthetic field converges at first order only: 13 % at 10 x 10, 6.8 % at 20 x 20.)
    for mode in [CellTraction::Node] {
        let (a_ref, _) = run(1e-4, 160, 160, mode);
        let mut prev = f64::INFINITY;
        for &n in &[10usize, 20, 40, 80] {
            let (a, _) = run(1e-4, n, n, mode);
            let rel = (a - a_ref).abs() / a_ref;
            println!("{mode:?}: synthetic patch {n}x{n}: area rel diff {rel:.4}");
            assert!(rel < prev);
            if n >= 20 {
                assert!(rel < 0.05);
            }
            prev = rel;
        }
    }
}

#[test]
fn output_grid_and_state_roundtrip() {
    let mut m = WearModel::new(&params(1e-4), (-0.0705, 0.0401), 8);
    let g = m.output_grid();
    assert!((g[0] + 0.071).abs() < 1e-12 && (g[g.len() - 1] - 0.041).abs() < 1e-12);
    assert!(g.windows(2).all(|p| (p[1] - p[0] - 1e-3).abs() < 1e-12));
    let patch = elliptic_patch(6e-3, 5e-3, 10, 10, 1.0e9, 0.3, 1e-4, 2e-3);
    m.accumulate(
        5,
        Side::Right,
        &contact(0.01, 0.1),
        &patch,
        20.0,
        1e-4,
        R0,
        1.0,
        RHO,
    );
    let bytes = bincode::serialize(&m).unwrap();
    let back: WearModel = bincode::deserialize(&bytes).unwrap();
    assert_eq!(back, m);
    // Wear number: |Fx xi_x| + |Fy xi_y| + |Mz phi|.
    assert_eq!(
        WearModel::wear_number(-1000.0, 500.0, 20.0, 1e-3, -2e-3, 0.1),
        1.0 + 1.0 + 2.0
    );
}

// ---------------------------------------------------------------------------------------------
// Through the real FASTSIM (`locotrackwear::contact::fastsim::Fastsim`).
// ---------------------------------------------------------------------------------------------

use locotrackwear::contact::creepage::Creepage;
use locotrackwear::contact::fastsim::Fastsim;

/// Wear mass per metre rolled (kg/m) of one FASTSIM patch, from the model: worn volume x rho
/// divided by the distance rolled.
fn model_mass_per_metre(patch: &PatchSolution, angle: f64, mode: CellTraction) -> f64 {
    let mut m = WearModel::new(&params(1e-4), (-0.07, 0.04), 1);
    m.cell_traction = mode;
    let (v, dt) = (20.0, 1e-4);
    m.accumulate(
        0,
        Side::Left,
        &contact(0.0, angle),
        patch,
        v,
        dt,
        R0,
        1.0,
        RHO,
    );
    m.worn_volume(0, R0) * RHO / (v * dt)
}

/// Largest wear index I_w (N/mm^2) over the cells of a patch.
fn max_wear_index(p: &PatchSolution) -> f64 {
    (0..p.px.len())
        .map(|c| p.px[c].hypot(p.py[c]) * 1e-6 * p.sx[c].hypot(p.sy[c]))
        .fold(0.0, f64::max)
}

#[test]
fn fastsim_mild_regime_wear_converges_to_5_3_t_gamma() {
    // In the K1 regime K_w = 5.3 I_w, so the mass lost per metre is 5.3 ug/(m mm^2) per N/mm^2
    // times the integral of |p||w| dA [N/mm^2 * mm^2 = N], i.e. 5.3e-9 kg/(m N) x the frictional
    // energy per metre rolled. In steady rolling without spin that energy equals the wear
    // number T gamma = |Fx xi_x + Fy xi_y| (the elastic part of the slip integrates to zero
    // along each strip), so mass/m -> 5.3e-9 T gamma as the FASTSIM grid is refined.
    // (With spin, FASTSIM's separate flexibility L_phi != L_y makes the simplified theory's
    // frictional power differ from Fx xi_x + Fy xi_y + Mz phi, so spin cases are not used.)
    // Discrete FASTSIM loses L sum (dp)^2 / 2 per strip where the traction drops in few cells:
    // an O(1/nx) deficit with the node traction, large in partial slip on coarse grids
    // (printed); the interval-mean traction (default) makes the work telescope and the
    // deficit second order. Checked: the convergence order of each mode (ratio of successive
    // errors per grid halving in [0.4, 0.6] resp. [0.15, 0.35]) and the error at 320 x 320.
    let (a, b) = (6e-3, 4e-3);
    let (n, mu, g, nu) = (80e3, 0.3, 8.2e10, 0.28);
    let cases = [
        (1e-3, 0.0),   // partial slip, longitudinal
        (0.0, 1.5e-3), // partial slip, lateral
        (3e-3, 0.0),   // partial slip, larger slip zone
        (0.012, 0.0),  // full sliding
    ];
    // (mode, expected ratio of successive errors per grid halving, tolerance at 320 x 320):
    // node traction first order (1/2), interval mean second order (1/4).
    let modes = [
        (CellTraction::Node, 0.4..0.6, 0.03),
        (CellTraction::IntervalMean, 0.15..0.35, 0.003),
    ];
    for (mode, ratio_range, tol) in modes {
        for &(xi_x, xi_y) in &cases {
            let mut prev_err = f64::INFINITY;
            for &grid in &[20usize, 40, 80, 160, 320] {
                let mut fs = Fastsim::new(grid, grid);
                let c = Creepage {
                    xi_x,
                    xi_y,
                    phi: 0.0,
                };
                let patch = fs.solve(a, b, &c, n, mu, g, nu).clone();
                let imax = max_wear_index(&patch);
                assert!(imax < 10.4, "case must stay in K1: I_w max {imax}");
                if xi_x == 0.012 {
                    assert_eq!(fs.slip_cells(), grid * grid, "full sliding expected");
                }
                let tg = (patch.fx * xi_x + patch.fy * xi_y).abs();
                let expected = 5.3e-9 * tg;
                let got = model_mass_per_metre(&patch, 0.0, mode);
                let err = (got - expected).abs() / expected;
                println!(
                    "{mode:?}, FASTSIM {grid}x{grid}, creep ({xi_x}, {xi_y}): mass/m {got:e} \
                     kg/m, 5.3e-9 T gamma {expected:e}, rel {err:.5}, I_w max {imax:.2}"
                );
                // Convergence order, checked while the error is well above round-off and the
                // O(h^3) remainder (grids up to 160).
                if prev_err.is_finite() && grid <= 160 {
                    let ratio = err / prev_err;
                    assert!(ratio_range.contains(&ratio), "convergence ratio {ratio}");
                }
                if grid == 320 {
                    assert!(err < tol);
                }
                prev_err = err;
            }
        }
    }
}

#[test]
fn fastsim_grid_refinement_wear_area() {
    // Partial slip with spin, severe regime included, flange-like angle, default cell traction
    // (interval mean). (1) Wear grid: 0.2, 0.1, 0.05 mm at a fixed FASTSIM grid change the area
    // by < 5 % (the mapping is conservative, so expected ~1e-15). (2) FASTSIM grid 10..160
    // against 320 x 320: the difference decreases monotonically and is < 5 % from the default
    // 20 x 20 on (the acceptance criterion).
    let (a, b) = (4e-3, 7e-3);
    let c = Creepage {
        xi_x: 4e-3,
        xi_y: -6e-3,
        phi: 1.5,
    };
    let run = |grid: usize, fine: f64| -> f64 {
        let mut fs = Fastsim::new(grid, grid);
        let patch = fs.solve(a, b, &c, 60e3, 0.35, 8.2e10, 0.28).clone();
        let mut m = WearModel::new(&params(fine), (-0.07, 0.04), 1);
        m.accumulate(
            0,
            Side::Right,
            &contact(0.02, 0.8),
            &patch,
            20.0,
            1e-4,
            R0,
            1.0,
            RHO,
        );
        m.wear_area(0)
    };
    let base = run(20, 1e-4);
    for &fine in &[2e-4, 5e-5] {
        let rel = (run(20, fine) - base).abs() / base;
        println!("wear grid {fine} m vs 1e-4 m (FASTSIM 20x20): area rel diff {rel:e}");
        assert!(rel < 0.05);
    }
    let reference = run(320, 1e-4);
    assert!(reference > 0.0);
    let mut prev = f64::INFINITY;
    for &grid in &[10usize, 20, 40, 80, 160] {
        let rel = (run(grid, 1e-4) - reference).abs() / reference;
        println!("FASTSIM {grid}x{grid} vs 320x320: wear area rel diff {rel:.4}");
        assert!(rel < prev, "not converging");
        if grid >= 20 {
            assert!(rel < 0.05);
        }
        prev = rel;
    }
}

#[test]
fn update_profile_removes_the_accumulated_area_from_a_curved_profile() {
    // Curved profile r(s) = r0 + c1 s + s^2 / (2 R_p) (R_p = 0.2 m, concave towards the
    // flange like a flange root), points every 0.2 mm. A FASTSIM-like patch at s_c with the
    // contact angle equal to the local slope, accumulated over many steps; one update. The
    // cross-section area between the old and the new profile, integral (r_old - r_new) ds,
    // must equal the removed area the model accounted (normal depth x arc width) to 1 %
    // (differences: tangent-line mapping across the 10 mm wide patch on a curved profile,
    // trapezoidal quadrature). The removal lies under the patch footprint.
    let rp = 0.2;
    let c1 = 0.025;
    let prof = |s: f64| 0.46 + c1 * s + s * s / (2.0 * rp);
    let slope = |s: f64| c1 + s / rp;
    let s: Vec<f64> = (0..=500).map(|i| -0.06 + i as f64 * 2e-4).collect();
    let r: Vec<f64> = s.iter().map(|&x| prof(x)).collect();
    let sc = 0.02;
    let delta = slope(sc).atan();
    let patch = elliptic_patch(6e-3, 5e-3, 20, 20, 1.1e9, 0.3, 1e-4, 3e-3);
    let mut m = WearModel::new(&params(1e-4), (-0.06, 0.04), 1);
    for _ in 0..2000 {
        m.accumulate(
            0,
            Side::Left,
            &contact(sc, delta),
            &patch,
            20.0,
            1e-4,
            R0,
            1e4,
            RHO,
        );
    }
    let area = m.wheels[0].area_since_update;
    let (mut so, mut ro) = (Vec::new(), Vec::new());
    m.try_update_profile(0, &s, &r, &mut so, &mut ro).unwrap();
    let mut removed = 0.0;
    for i in 1..s.len() {
        let d0 = r[i - 1] - ro[i - 1];
        let d1 = r[i] - ro[i];
        removed += 0.5 * (d0 + d1) * (s[i] - s[i - 1]);
    }
    let rel = (removed - area).abs() / area;
    let max_removed = r.iter().zip(&ro).map(|(a, b)| a - b).fold(0.0, f64::max);
    println!(
        "curved profile: removed area {removed:e} m^2, accounted {area:e} m^2, rel {rel:.5}, \
         max radial removal {max_removed:e} m, delta {delta:.4} rad"
    );
    assert!(rel < 0.01);
    // Outside the footprint (+- b cos(delta) plus the 2 mm filter and 4 mm spline scales) the
    // profile is unchanged to 1e-3 of the peak removal.
    let reach = 5e-3 * delta.cos() + 6e-3;
    for (i, &x) in s.iter().enumerate() {
        if (x - sc).abs() > reach + 4e-3 {
            assert!(
                (r[i] - ro[i]).abs() < 1e-3 * max_removed,
                "s {x}: {}",
                r[i] - ro[i]
            );
        }
    }
    assert_eq!(m.wheels[0].area_since_update, 0.0);
    assert!(m.wheels[0].depth_since_update.iter().all(|&v| v == 0.0));
    // The total (output) depth is untouched by the update.
    assert!(m.max_depth(0) > 0.0);
}

/// `max_depth` (eight running maxima, read after every communication step) is the plain
/// maximum over the fine grid bit for bit: the largest depth wherever it lies (also in the
/// remainder after the last group of eight), NaN cells ignored, at least 0.
#[test]
fn max_depth_is_the_plain_maximum_over_the_fine_grid() {
    let mut m = WearModel::new(&params(1e-4), (-0.06, 0.055), 1);
    let n = m.wheels[0].depth_total.len();
    assert!(
        !n.is_multiple_of(8),
        "the grid leaves a remainder after groups of eight"
    );
    let plain = |d: &[f64]| d.iter().fold(0.0, |a: f64, &v| a.max(v));
    // a deterministic field of small depths, then the largest moved over every cell
    let mut x = 0.3_f64;
    for d in m.wheels[0].depth_total.iter_mut() {
        x = (x * 3.9 * (1.0 - x)).clamp(1e-6, 1.0 - 1e-6);
        *d = 1e-6 * x;
    }
    m.wheels[0].depth_total[n / 3] = f64::NAN;
    for k in (0..n).step_by(7).chain(n - 3..n) {
        let keep = m.wheels[0].depth_total[k];
        m.wheels[0].depth_total[k] = 5e-6;
        let d = &m.wheels[0].depth_total;
        assert_eq!(
            m.max_depth(0).to_bits(),
            plain(d).to_bits(),
            "max at cell {k}"
        );
        assert_eq!(m.max_depth(0), 5e-6);
        m.wheels[0].depth_total[k] = keep;
    }
    m.wheels[0].depth_total.iter_mut().for_each(|d| *d = -1e-9);
    assert_eq!(m.max_depth(0), 0.0, "never below 0");
}
