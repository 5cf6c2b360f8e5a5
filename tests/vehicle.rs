//! Acceptance tests of the 50-DOF locomotive model (`src/vehicle`).
//!
//! Every test compares with an independent reference: hand formulas from the stiffnesses and
//! masses of `docs/locomotive.md`, closed-form solutions or conservation/invariance properties.
//! Tolerances are stated at each assertion.

// Dense matrix code (Jacobi, Gaussian elimination) reads best with explicit indices.
#![allow(clippy::needless_range_loop)]

use locotrackwear::params::VehicleParams;
use locotrackwear::vehicle::damper::{bump_stop_force, SerialDamper};
use locotrackwear::vehicle::{dof, BodyFrame, ElementKind, Locomotive, WheelsetLoad, NBODY, NDOF};
use std::f64::consts::PI;

fn loco() -> (VehicleParams, Locomotive) {
    let p = VehicleParams::default();
    let l = Locomotive::new(&p).expect("default parameters are valid");
    (p, l)
}

fn static_loads(l: &Locomotive) -> [WheelsetLoad; 4] {
    let w = l.static_wheelset_loads();
    let mut loads = [WheelsetLoad::default(); 4];
    for i in 0..4 {
        loads[i].f[2] = w[i];
    }
    loads
}

struct Eval {
    acc: Vec<f64>,
    rate: Vec<f64>,
}

fn eval(l: &Locomotive, x: &[f64], v: &[f64], l2: &[f64], fr: &[BodyFrame; NBODY]) -> Eval {
    let mut acc = vec![0.0; NDOF];
    let mut rate = vec![0.0; l.n_dampers()];
    l.accelerations(
        x,
        v,
        l2,
        fr,
        &static_loads(l),
        &[0.0; 4],
        &mut acc,
        &mut rate,
    );
    Eval { acc, rate }
}

/// Generalised force residual `M * acc` with the dampers relaxed (quasi-static).
fn residual(l: &Locomotive, x: &[f64], fr: &[BodyFrame; NBODY]) -> Vec<f64> {
    let mut l2 = vec![0.0; l.n_dampers()];
    l.relaxed_damper_states(x, fr, &mut l2);
    let e = eval(l, x, &[0.0; NDOF], &l2, fr);
    let m = l.mass_diagonal();
    e.acc.iter().zip(m.iter()).map(|(a, m)| a * m).collect()
}

/// The 26 DOFs that remain when the wheelsets are held fixed.
fn body_dofs() -> Vec<usize> {
    (0..18).chain(42..50).collect()
}

/// Stiffness matrix on `idx` by central differences of the residual (N/m etc.).
fn stiffness(l: &Locomotive, idx: &[usize], fr: &[BodyFrame; NBODY], x0: &[f64]) -> Vec<Vec<f64>> {
    let n = idx.len();
    let mut k = vec![vec![0.0; n]; n];
    let h = 1e-6;
    for (j, &dj) in idx.iter().enumerate() {
        let mut xp = x0.to_vec();
        let mut xm = x0.to_vec();
        xp[dj] += h;
        xm[dj] -= h;
        let rp = residual(l, &xp, fr);
        let rm = residual(l, &xm, fr);
        for (i, &di) in idx.iter().enumerate() {
            k[i][j] = -(rp[di] - rm[di]) / (2.0 * h);
        }
    }
    k
}

/// Cyclic Jacobi eigen solver for a symmetric matrix: returns (eigenvalues, eigenvectors as
/// columns).
fn jacobi(mut a: Vec<Vec<f64>>) -> (Vec<f64>, Vec<Vec<f64>>) {
    let n = a.len();
    let mut v = vec![vec![0.0; n]; n];
    for (i, row) in v.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    for _sweep in 0..100 {
        let mut off = 0.0;
        for i in 0..n {
            for j in 0..n {
                if i != j {
                    off += a[i][j] * a[i][j];
                }
            }
        }
        let scale: f64 = (0..n).map(|i| a[i][i] * a[i][i]).sum();
        if off <= 1e-26 * scale {
            break;
        }
        for p in 0..n {
            for q in p + 1..n {
                if a[p][q].abs() < 1e-300 {
                    continue;
                }
                let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for k in 0..n {
                    let akp = a[k][p];
                    let akq = a[k][q];
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for k in 0..n {
                    let apk = a[p][k];
                    let aqk = a[q][k];
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for row in v.iter_mut() {
                    let vp = row[p];
                    let vq = row[q];
                    row[p] = c * vp - s * vq;
                    row[q] = s * vp + c * vq;
                }
            }
        }
    }
    ((0..n).map(|i| a[i][i]).collect(), v)
}

/// Natural frequencies (Hz) and mass-normalised mode shapes (columns, in sqrt(M) x coordinates)
/// of the DOFs `idx` about `x0` on tangent track.
fn modes(l: &Locomotive, idx: &[usize]) -> (Vec<f64>, Vec<Vec<f64>>) {
    let fr = [BodyFrame::default(); NBODY];
    let k = stiffness(l, idx, &fr, &[0.0; NDOF]);
    let m = l.mass_diagonal();
    let n = idx.len();
    let mut a = vec![vec![0.0; n]; n];
    let mut asym: f64 = 0.0;
    let kmax = k.iter().flatten().fold(0.0f64, |s, v| s.max(v.abs()));
    for i in 0..n {
        for j in 0..n {
            asym = asym.max((k[i][j] - k[j][i]).abs());
            let ks = 0.5 * (k[i][j] + k[j][i]);
            a[i][j] = ks / (m[idx[i]] * m[idx[j]]).sqrt();
        }
    }
    // Symmetric stiffness (virtual-work consistent elements): FD asymmetry < 1e-6 of max.
    assert!(
        asym < 1e-6 * kmax,
        "stiffness asymmetry {asym:e} vs {kmax:e}"
    );
    let (lam, vecs) = jacobi(a);
    let f = lam
        .iter()
        .map(|&w2| w2.max(0.0).sqrt() / (2.0 * PI))
        .collect();
    (f, vecs)
}

/// Frequency of the mode with the largest modal-mass participation of DOF `d` (Hz).
fn mode_of(idx: &[usize], f: &[f64], v: &[Vec<f64>], d: usize) -> (f64, f64) {
    let r = idx.iter().position(|&i| i == d).unwrap();
    let (best, share) = (0..f.len())
        .map(|c| (c, v[r][c] * v[r][c]))
        .fold((0, 0.0), |b, c| if c.1 > b.1 { c } else { b });
    (f[best], share)
}

fn series(a: f64, b: f64) -> f64 {
    a * b / (a + b)
}

#[test]
fn static_equilibrium_all_accelerations_zero() {
    let (p, l) = loco();
    let fr = [BodyFrame::default(); NBODY];
    let mut l2 = vec![1.0; l.n_dampers()];
    l.initial_damper_states(&mut l2);
    let e = eval(&l, &[0.0; NDOF], &[0.0; NDOF], &l2, &fr);
    // Tolerance: 1e-9 g for every DOF (rotations in rad/s^2 on the same scale), damper rates
    // below 1e-12 m/s.
    for (i, a) in e.acc.iter().enumerate() {
        assert!(a.abs() < 1e-9 * p.g, "DOF {i}: acc {a:e}");
    }
    for (i, r) in e.rate.iter().enumerate() {
        assert!(r.abs() < 1e-12, "damper {i}: rate {r:e}");
    }
}

#[test]
fn static_wheelset_loads_sum_to_weight_and_split_by_lever_arms() {
    let (p, l) = loco();
    let w = l.static_wheelset_loads();
    let total = (p.m_c + 2.0 * p.m_t + 4.0 * p.m_w + 4.0 * p.m_m) * p.g;
    let sum: f64 = w.iter().sum();
    println!("wheelset loads {w:?} N, sum {sum} N, weight {total} N");
    assert!((sum - total).abs() < 1e-3 * total, "0.1 % tolerance");
    // Hand calculation per wheelset: the motor hangs on its axle (bearing) and on the bogie
    // (nose link at l_nose): nose share M_m g l_m / l_nose goes through the bogie, which is
    // symmetric fore-aft (both motors towards its centre), so each axle gets half of the bogie
    // load: W = (M_c g / 2 + M_t g + 2 F_n) / 2 + (M_m g - F_n) + M_w g.
    let f_n = p.m_m * p.g * p.l_m / p.l_nose;
    let hand =
        (p.m_c * p.g / 2.0 + p.m_t * p.g + 2.0 * f_n) / 2.0 + (p.m_m * p.g - f_n) + p.m_w * p.g;
    for (i, wi) in w.iter().enumerate() {
        assert!(
            (wi - hand).abs() < 1e-9 * hand,
            "wheelset {i}: {wi} vs {hand}"
        );
    }
    // Spec: "static wheel load of about 110 kN" (per wheel: half the wheelset load), 5 %.
    assert!(
        (hand / 2.0 - 110e3).abs() < 0.05 * 110e3,
        "wheel load {}",
        hand / 2.0
    );
}

#[test]
fn suspension_deflections_at_equilibrium() {
    let (p, l) = loco();
    let (dp, ds) = l.static_deflections();
    // Hand: primary per axle box carries (half car body + bogie + two nose loads) / 4.
    let f_n = p.m_m * p.g * p.l_m / p.l_nose;
    let dp_hand = (p.m_c * p.g / 2.0 + p.m_t * p.g + 2.0 * f_n) / 4.0 / p.k_pz;
    let ds_hand = p.m_c * p.g / 4.0 / p.k_sz;
    println!(
        "primary {:.2} mm (hand {:.2}), secondary {:.2} mm (hand {:.2})",
        dp * 1e3,
        dp_hand * 1e3,
        ds * 1e3,
        ds_hand * 1e3
    );
    assert!((dp - dp_hand).abs() < 1e-9 * dp_hand);
    assert!((ds - ds_hand).abs() < 1e-9 * ds_hand);
    // Spec: "about 30 mm primary static deflection" (10 %).
    assert!((dp - 0.030).abs() < 0.003, "primary deflection {dp}");
    // The element forces at equilibrium are the preloads: primary pushes the wheelset down by
    // the hand value, secondary pushes the bogie down by M_c g / 4 (1e-9 relative).
    let fr = [BodyFrame::default(); NBODY];
    let mut out = vec![[0.0; 3]; l.n_elements()];
    l.element_forces(&[0.0; NDOF], &vec![0.0; l.n_dampers()], &fr, &mut out);
    for (i, f) in out.iter().enumerate() {
        match l.element_kind(i).unwrap() {
            ElementKind::PrimarySpring { .. } => {
                assert!((f[2] + dp_hand * p.k_pz).abs() < 1e-9 * dp_hand * p.k_pz)
            }
            ElementKind::SecondarySpring { .. } => {
                assert!((f[2] + ds_hand * p.k_sz).abs() < 1e-9 * ds_hand * p.k_sz)
            }
            _ => {}
        }
    }
}

#[test]
fn uniform_shift_changes_no_suspension_force() {
    let (_p, l) = loco();
    let fr = [BodyFrame::default(); NBODY];
    let l2 = vec![0.0; l.n_dampers()];
    let mut base = vec![[0.0; 3]; l.n_elements()];
    l.element_forces(&[0.0; NDOF], &l2, &fr, &mut base);
    // Shift every body by 10 mm vertically and 5 mm laterally (motors: vertical only).
    let mut x = [0.0; NDOF];
    for b in [dof::CB, dof::bogie(0), dof::bogie(1)]
        .into_iter()
        .chain((0..4).map(dof::wheelset))
    {
        x[b + dof::Y] = 0.005;
        x[b + dof::Z] = 0.010;
    }
    for m in 0..4 {
        x[dof::motor(m)] = 0.010;
    }
    let mut out = vec![[0.0; 3]; l.n_elements()];
    l.element_forces(&x, &l2, &fr, &mut out);
    for (a, b) in out.iter().zip(base.iter()) {
        for k in 0..3 {
            // 1e-6 N absolute (forces up to 1e5 N: rounding only).
            assert!((a[k] - b[k]).abs() < 1e-6, "{a:?} vs {b:?}");
        }
    }
}

#[test]
fn linearised_body_modes_match_hand_formulas() {
    let (p, l) = loco();
    let idx = body_dofs();
    let (f, v) = modes(&l, &idx);
    // Car body bounce: secondary (4 k_sz) in series with primary (8 k_pz), massless bogies.
    let k_eq = series(4.0 * p.k_sz, 8.0 * p.k_pz);
    let f_bounce = (k_eq / p.m_c).sqrt() / (2.0 * PI);
    // Car body pitch: vertically, per bogie 2 k_sz in series with 4 k_pz at lever arm l_c.
    // The traction rods (at h_tr, a = h_c - h_tr below the CG) couple pitch with the car body
    // x: each rod in series with its bogie's primary longitudinal springs, k_l = k_tx || 4 k_px
    // (bogie pitch neglected), plus the drawbar k_db on x. 2-DOF (x, pitch) eigenproblem; the
    // pitch mode is the lower root.
    let k_vert = 2.0 * series(2.0 * p.k_sz, 4.0 * p.k_pz) * p.l_c * p.l_c;
    let k_l = series(p.k_tx, 4.0 * p.k_px);
    let a_tr = p.h_c - p.h_tr;
    let f_pitch = {
        let kxx = 2.0 * k_l + p.k_db;
        let kxp = 2.0 * k_l * a_tr;
        let kpp = k_vert + 2.0 * k_l * a_tr * a_tr;
        let b = kxx / p.m_c + kpp / p.i_cy;
        let c = (kxx * kpp - kxp * kxp) / (p.m_c * p.i_cy);
        ((b - (b * b - 4.0 * c).sqrt()) / 2.0).sqrt() / (2.0 * PI)
    };
    // Bogie bounce (car body and wheelsets quasi-fixed): 2 k_sz + 4 k_pz on the bogie mass plus
    // the two motors pivoting about their axle bearings, seen at the nose:
    // (I_my + M_m l_m^2) / l_nose^2 each.
    let m_eff = p.m_t + 2.0 * (p.i_my + p.m_m * p.l_m * p.l_m) / (p.l_nose * p.l_nose);
    let f_tb = ((2.0 * p.k_sz + 4.0 * p.k_pz) / m_eff).sqrt() / (2.0 * PI);
    let (m_bounce, s1) = mode_of(&idx, &f, &v, dof::CB + dof::Z);
    let (m_pitch, s2) = mode_of(&idx, &f, &v, dof::CB + dof::PITCH);
    let (m_tb, s3) = mode_of(&idx, &f, &v, dof::bogie(0) + dof::Z);
    let f_max = f.iter().cloned().fold(0.0, f64::max);
    println!("highest body-mode frequency (wheelsets fixed, dampers relaxed) {f_max:.1} Hz");
    println!("car body bounce {m_bounce:.4} Hz (hand {f_bounce:.4}, share {s1:.3})");
    println!("car body pitch  {m_pitch:.4} Hz (hand {f_pitch:.4}, share {s2:.3})");
    println!("bogie bounce    {m_tb:.4} Hz (hand {f_tb:.4}, share {s3:.3})");
    for (m, h) in [(m_bounce, f_bounce), (m_pitch, f_pitch), (m_tb, f_tb)] {
        assert!((m - h).abs() < 0.05 * h, "5 % tolerance: {m} vs {h}");
    }
    // Spec: car body bounce "near 1.5 Hz" (10 %).
    assert!((m_bounce - 1.5).abs() < 0.15);

    // Car body roll / lateral with the bogies held fixed (isolated DOFs y, roll): lateral
    // secondary springs at a = h_c - h_s_top below the CG, vertical at +-d_s.
    let idx2 = vec![dof::CB + dof::Y, dof::CB + dof::ROLL];
    let (f2, _) = modes(&l, &idx2);
    let a = p.h_c - p.h_s_top;
    let kyy = 4.0 * p.k_sy;
    let kyr = 4.0 * p.k_sy * a;
    let krr = 4.0 * p.k_sy * a * a + 4.0 * p.k_sz * p.d_s * p.d_s;
    // det(K - w^2 M) = 0 for M = diag(M_c, I_cx).
    let (m1, m2) = (p.m_c, p.i_cx);
    let b = kyy / m1 + krr / m2;
    let c = (kyy * krr - kyr * kyr) / (m1 * m2);
    let w_lo = ((b - (b * b - 4.0 * c).sqrt()) / 2.0).sqrt() / (2.0 * PI);
    let w_hi = ((b + (b * b - 4.0 * c).sqrt()) / 2.0).sqrt() / (2.0 * PI);
    let mut f2s = f2.clone();
    f2s.sort_by(|a, b| a.partial_cmp(b).unwrap());
    println!(
        "car body lower sway {:.4} Hz (hand {w_lo:.4}), upper sway {:.4} Hz (hand {w_hi:.4})",
        f2s[0], f2s[1]
    );
    assert!((f2s[0] - w_lo).abs() < 0.05 * w_lo);
    assert!((f2s[1] - w_hi).abs() < 0.05 * w_hi);
}

/// Solves for the static equilibrium of car body, bogies and motors (wheelsets held at their
/// frames) in the given frames: two Newton steps with the finite-difference stiffness and
/// Gaussian elimination.
fn equilibrium(l: &Locomotive, fr: &[BodyFrame; NBODY]) -> [f64; NDOF] {
    let idx = body_dofs();
    let n = idx.len();
    let mut x = [0.0; NDOF];
    for _ in 0..2 {
        let k = stiffness(l, &idx, fr, &x);
        let r = residual(l, &x, fr);
        // Solve K dx = r (r = generalised force = -K (x - x_eq)).
        let mut a: Vec<Vec<f64>> = (0..n)
            .map(|i| {
                let mut row = k[i].clone();
                row.push(r[idx[i]]);
                row
            })
            .collect();
        for c in 0..n {
            let piv = (c..n)
                .max_by(|&i, &j| a[i][c].abs().partial_cmp(&a[j][c].abs()).unwrap())
                .unwrap();
            a.swap(c, piv);
            for i in c + 1..n {
                let f = a[i][c] / a[c][c];
                for j in c..=n {
                    a[i][j] -= f * a[c][j];
                }
            }
        }
        let mut dx = vec![0.0; n];
        for i in (0..n).rev() {
            let s: f64 = (i + 1..n).map(|j| a[i][j] * dx[j]).sum();
            dx[i] = (a[i][n] - s) / a[i][i];
        }
        for (i, &d) in idx.iter().enumerate() {
            x[d] += dx[i];
        }
    }
    x
}

fn curve_frames(kappa: f64, theta: f64) -> [BodyFrame; NBODY] {
    [BodyFrame {
        kappa,
        theta,
        ..BodyFrame::default()
    }; NBODY]
}

#[test]
fn steady_curve_at_balanced_cant_has_no_spurious_forces() {
    let (p, l) = loco();
    // R300 curve to the right (left rail outer): kappa < 0, balanced cant theta > 0.
    let kappa = -1.0 / 300.0;
    let theta = (-p.speed * p.speed * kappa / p.g).atan();
    let fr = curve_frames(kappa, theta);
    let x = equilibrium(&l, &fr);
    let r = residual(&l, &x, &fr);
    let m = l.mass_diagonal();
    for &i in &body_dofs() {
        // Converged: residual acceleration < 1e-9 g.
        assert!(
            (r[i] / m[i]).abs() < 1e-9 * p.g,
            "DOF {i}: {:e}",
            r[i] / m[i]
        );
    }
    // Geometry of a rigid vehicle following the curve (hand): bogie centre inside its frame by
    // kappa l_t^2 / 2 (chord of its wheelsets), car body by a further kappa l_c^2 / 2.
    let y_t = kappa * p.l_t * p.l_t / 2.0;
    let y_c = y_t + kappa * p.l_c * p.l_c / 2.0;
    println!(
        "car body y {:.5} m (hand {y_c:.5}), bogie y {:.6} / {:.6} (hand {y_t:.6})",
        x[1], x[7], x[13]
    );
    // Tolerances 1e-6 m (the equilibrium is linear; FD stiffness rounding only).
    assert!((x[dof::CB + dof::Y] - y_c).abs() < 1e-6);
    assert!((x[dof::bogie(0) + dof::Y] - y_t).abs() < 1e-6);
    assert!((x[dof::bogie(1) + dof::Y] - y_t).abs() < 1e-6);
    // No roll of any body, no car body yaw (symmetry), 1e-8 rad.
    for b in [dof::CB, dof::bogie(0), dof::bogie(1)] {
        assert!(x[b + dof::ROLL].abs() < 1e-8, "roll {}", x[b + dof::ROLL]);
    }
    assert!(x[dof::CB + dof::YAW].abs() < 1e-8);
    // Bogie yaw against the secondary yaw moment (hand): the bogie frame is yawed by
    // kappa l_c against the car body; secondary yaw stiffness 2 k_sx d_s^2 against the primary
    // 4 k_py l_t^2 + 4 k_px d_p^2 (wheelsets radial in their frames).
    let ks = 2.0 * p.k_sx * p.d_s * p.d_s;
    let kp = 4.0 * p.k_py * p.l_t * p.l_t + 4.0 * p.k_px * p.d_p * p.d_p;
    let psi_front = -ks * kappa * p.l_c / (ks + kp);
    println!(
        "bogie yaw {:.4e} / {:.4e} rad (hand {psi_front:.4e} / {:.4e})",
        x[11], x[17], -psi_front
    );
    assert!((x[dof::bogie(0) + dof::YAW] - psi_front).abs() < 1e-3 * psi_front.abs());
    assert!((x[dof::bogie(1) + dof::YAW] + psi_front).abs() < 1e-3 * psi_front.abs());
    // Vertical: the normal load grows by 1 / cos(theta) (g cos + V^2 |kappa| sin = g / cos at
    // balance): every static deflection scales by it.
    let (dp, ds) = l.static_deflections();
    let scale = 1.0 / theta.cos() - 1.0;
    let z_t = -scale * dp;
    let z_c = -scale * (dp + ds);
    println!(
        "car body z {:.6} m (hand {z_c:.6}), bogie z {:.6} (hand {z_t:.6})",
        x[2], x[8]
    );
    assert!((x[dof::CB + dof::Z] - z_c).abs() < 1e-3 * z_c.abs());
    assert!((x[dof::bogie(0) + dof::Z] - z_t).abs() < 1e-3 * z_t.abs());
    // No spurious lateral suspension forces: every secondary spring and bump stop carries no
    // lateral force, and each bogie's primary lateral forces sum to zero (< 1 N, against static
    // forces of 1e5 N).
    let mut l2 = vec![0.0; l.n_dampers()];
    l.relaxed_damper_states(&x, &fr, &mut l2);
    let mut out = vec![[0.0; 3]; l.n_elements()];
    l.element_forces(&x, &l2, &fr, &mut out);
    let mut prim = [0.0; 2];
    for (i, f) in out.iter().enumerate() {
        match l.element_kind(i).unwrap() {
            ElementKind::SecondarySpring { .. } | ElementKind::BumpStop { .. } => {
                assert!(f[1].abs() < 1.0, "{:?}: {f:?}", l.element_kind(i))
            }
            ElementKind::PrimarySpring { wheelset, .. } => prim[wheelset / 2] += f[1],
            _ => {}
        }
    }
    assert!(prim[0].abs() < 1.0 && prim[1].abs() < 1.0, "{prim:?}");
}

#[test]
fn cant_deficiency_is_carried_by_the_lateral_suspension() {
    let (p, l) = loco();
    // Same curve without cant: the unbalanced lateral force of the car body,
    // M_c V^2 |kappa|, must pass through the secondary springs (the bump stop stays inside its
    // clearance at this speed).
    let kappa = -1.0 / 300.0;
    let fr = curve_frames(kappa, 0.0);
    let x = equilibrium(&l, &fr);
    let mut l2 = vec![0.0; l.n_dampers()];
    l.relaxed_damper_states(&x, &fr, &mut l2);
    let mut out = vec![[0.0; 3]; l.n_elements()];
    l.element_forces(&x, &l2, &fr, &mut out);
    let mut sec = 0.0;
    let mut prim = 0.0;
    for (i, f) in out.iter().enumerate() {
        match l.element_kind(i).unwrap() {
            ElementKind::SecondarySpring { .. } | ElementKind::BumpStop { .. } => sec += f[1],
            ElementKind::PrimarySpring { .. } => prim += f[1],
            _ => {}
        }
    }
    // d'Alembert load on the car body: -M_c V^2 kappa (outwards, +y for kappa < 0); the
    // secondary suspension must supply +M_c V^2 kappa to the car body, so the force on the
    // bogies (what `element_forces` reports: force on the second body) is -M_c V^2 kappa. The
    // primary springs carry car body and bogies onto the wheelsets. 1e-6 relative.
    let f_cb = -p.m_c * p.speed * p.speed * kappa;
    let f_all = -(p.m_c + 2.0 * p.m_t) * p.speed * p.speed * kappa;
    println!(
        "secondary lateral {sec:.1} N (hand {f_cb:.1}), primary {prim:.1} N (hand {f_all:.1})"
    );
    assert!((sec - f_cb).abs() < 1e-6 * f_cb.abs());
    assert!((prim - f_all).abs() < 1e-6 * f_all.abs());
}

#[test]
fn serial_damper_step_response_linear() {
    // Step of the element length l0 at t = 0 from rest (l2 = 0): F = k l0 exp(-k t / c).
    let (k, c) = (10e6, 20e3);
    let d = SerialDamper::new(c, c, 0.1, k).unwrap();
    let l0 = 1e-3;
    let h = 1e-7;
    let mut l2 = 0.0;
    let mut t = 0.0;
    let f = |l2: f64| d.evaluate(l0, l2).1;
    let mut max_err: f64 = 0.0;
    while t < 10e-3 {
        // RK4 on dl2/dt = c^-1(k (l0 - l2)).
        let k1 = f(l2);
        let k2 = f(l2 + 0.5 * h * k1);
        let k3 = f(l2 + 0.5 * h * k2);
        let k4 = f(l2 + h * k3);
        l2 += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        t += h;
        let exact = k * l0 * (-k * t / c).exp();
        max_err = max_err.max((d.tension(l0, l2) - exact).abs());
    }
    println!(
        "linear serial damper: max force error {max_err:e} N of {} N",
        k * l0
    );
    assert!(max_err < 1e-6 * k * l0, "1e-6 relative");
}

#[test]
fn serial_damper_step_response_bilinear() {
    // Bilinear closed form. Above the knee force F_k = c1 v_k: dl2/dt = v_k + (F - F_k) / c2
    // with F = k (l0 - l2), so F(t) = (F0 - F_k + c2 v_k) e^{-k t / c2} + F_k - c2 v_k until F
    // reaches F_k at t1; then F = F_k e^{-k (t - t1) / c1}.
    let (k, c1, c2, vk) = (10e6, 20e3, 5e3, 0.1);
    let d = SerialDamper::new(c1, c2, vk, k).unwrap();
    let l0 = 2e-3;
    let f0 = k * l0;
    let fk = c1 * vk;
    let a = f0 - fk + c2 * vk;
    let b = fk - c2 * vk;
    let t1 = -(c2 / k) * ((fk - b) / a).ln();
    let exact = |t: f64| {
        if t < t1 {
            a * (-k * t / c2).exp() + b
        } else {
            fk * (-k * (t - t1) / c1).exp()
        }
    };
    let h = 1e-8;
    let mut l2 = 0.0;
    let mut max_err: f64 = 0.0;
    let n = (6e-3 / h) as usize;
    let f = |l2: f64| d.evaluate(l0, l2).1;
    for i in 1..=n {
        let k1 = f(l2);
        let k2 = f(l2 + 0.5 * h * k1);
        let k3 = f(l2 + 0.5 * h * k2);
        let k4 = f(l2 + h * k3);
        l2 += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        let t = i as f64 * h;
        max_err = max_err.max((d.tension(l0, l2) - exact(t)).abs());
    }
    println!(
        "bilinear serial damper: knee at t1 = {t1:e} s, max force error {max_err:e} N of {f0} N"
    );
    // The kink at the knee limits RK4 to first order over one step: 1e-5 relative.
    assert!(max_err < 1e-5 * f0);
}

#[test]
fn vehicle_damper_states_relax_to_zero_force() {
    // A car body lift of 10 mm with the damper states at equilibrium: each secondary vertical
    // damper is stretched by 10 mm. Element coordinate l = (lower point - upper point) . e_z
    // = -0.01 m, so l2 moves at c^-1(k l) (bilinear inverse, negative); the primary dampers do
    // not move.
    let (p, l) = loco();
    let fr = [BodyFrame::default(); NBODY];
    let mut x = [0.0; NDOF];
    x[dof::CB + dof::Z] = 0.01;
    let e = eval(&l, &x, &[0.0; NDOF], &vec![0.0; l.n_dampers()], &fr);
    let d = SerialDamper::new(p.svd_c1, p.svd_c2, p.svd_v_knee, p.svd_k).unwrap();
    let expected = d.velocity_for_force(-p.svd_k * 0.01);
    // independent: |F| = 1e5 N > F_knee = 4e3 N: |v| = 0.1 + (1e5 - 4e3) / 1e4 = 9.7 m/s.
    assert!((expected + 9.7).abs() < 1e-12);
    let mut n_svd = 0;
    for r in &e.rate {
        if (r - expected).abs() < 1e-9 {
            n_svd += 1;
        } else {
            assert!(r.abs() < 1e-12, "unexpected damper rate {r}");
        }
    }
    assert_eq!(n_svd, 4, "four secondary vertical dampers");
    let mut l2 = vec![0.0; l.n_dampers()];
    l.relaxed_damper_states(&x, &fr, &mut l2);
    let e2 = eval(&l, &x, &[0.0; NDOF], &l2, &fr);
    assert!(e2.rate.iter().all(|r| r.abs() < 1e-12));
}

#[test]
fn bump_stop_through_the_vehicle() {
    let (p, l) = loco();
    let fr = [BodyFrame::default(); NBODY];
    for dy in [0.0, 0.010, 0.0199, 0.025, -0.03, 0.05] {
        let mut x = [0.0; NDOF];
        x[dof::CB + dof::Y] = dy;
        let mut l2 = vec![0.0; l.n_dampers()];
        l.relaxed_damper_states(&x, &fr, &mut l2);
        let e = eval(&l, &x, &[0.0; NDOF], &l2, &fr);
        let f = e.acc[dof::CB + dof::Y] * p.m_c;
        // Hand: 4 secondary springs in shear plus two bump stops, zero inside the clearance,
        // K_ST (|dy| - delta) outside (1e-6 relative).
        let stop = if dy.abs() < p.bump_clearance {
            0.0
        } else {
            p.k_bump * (dy.abs() - p.bump_clearance) * dy.signum()
        };
        let hand = -4.0 * p.k_sy * dy - 2.0 * stop;
        assert!(
            (f - hand).abs() <= 1e-6 * hand.abs().max(1.0),
            "dy {dy}: {f} vs {hand}"
        );
        assert_eq!(bump_stop_force(dy, p.bump_clearance, p.k_bump), stop);
    }
}

#[test]
fn traction_torque_and_gyroscopic_terms() {
    let (p, l) = loco();
    let fr = [BodyFrame::default(); NBODY];
    let l2 = vec![0.0; l.n_dampers()];
    let torque = [10e3, 20e3, 30e3, 40e3];
    let mut acc = vec![0.0; NDOF];
    let mut rate = vec![0.0; l.n_dampers()];
    let mut v = [0.0; NDOF];
    v[dof::wheelset(1) + dof::YAW] = 0.01;
    v[dof::wheelset(2) + dof::ROLL] = 0.02;
    l.accelerations(
        &[0.0; NDOF],
        &v,
        &l2,
        &fr,
        &static_loads(&l),
        &torque,
        &mut acc,
        &mut rate,
    );
    let omega = p.speed / p.r0;
    for w in 0..4 {
        // Axle torque on the spin DOF, reaction on the motor pitch (1e-12 relative).
        let a = acc[dof::wheelset(w) + dof::SPIN];
        assert!((a - torque[w] / p.i_wy).abs() < 1e-12 * a.abs());
        let am = acc[dof::motor(w) + dof::MOTOR_PITCH];
        assert!((am + torque[w] / p.i_my).abs() < 1e-12 * am.abs());
    }
    // Gyroscopic: roll acc I_wy Omega psi_dot / I_wx, yaw acc -I_wy Omega phi_dot / I_wz.
    let r = acc[dof::wheelset(1) + dof::ROLL];
    assert!((r - p.i_wy * omega * 0.01 / p.i_wx).abs() < 1e-12 * r.abs());
    let y = acc[dof::wheelset(2) + dof::YAW];
    assert!((y + p.i_wy * omega * 0.02 / p.i_wz).abs() < 1e-12 * y.abs());

    // Frame yaw acceleration on a transition: every yaw DOF gets -d(V kappa)/dt
    // = -V kappa_rate (here on the car body only, 1e-12 relative).
    let mut fr = [BodyFrame::default(); NBODY];
    fr[0].kappa_rate = 1e-4;
    l.accelerations(
        &[0.0; NDOF],
        &[0.0; NDOF],
        &l2,
        &fr,
        &static_loads(&l),
        &[0.0; 4],
        &mut acc,
        &mut rate,
    );
    let a = acc[dof::CB + dof::YAW];
    assert!((a + p.speed * 1e-4).abs() < 1e-12 * a.abs(), "{a}");
}

#[test]
fn bad_parameters_are_rejected() {
    let p = VehicleParams {
        m_c: -1.0,
        ..VehicleParams::default()
    };
    assert!(Locomotive::new(&p).unwrap_err().contains("m_c"));
    let p = VehicleParams {
        pd_c2: 0.0,
        ..VehicleParams::default()
    };
    assert!(Locomotive::new(&p).unwrap_err().contains("primary damper"));
    let p = VehicleParams {
        l_t: 5.0,
        ..VehicleParams::default()
    };
    assert!(Locomotive::new(&p).is_err());
}

#[test]
fn serialises_and_evaluates_fast() {
    let (_p, l) = loco();
    let bytes = bincode::serialize(&l).unwrap();
    let l2: Locomotive = bincode::deserialize(&bytes).unwrap();
    let fr = curve_frames(-1.0 / 300.0, 0.09);
    let mut x = [0.0; NDOF];
    for (i, xi) in x.iter_mut().enumerate() {
        *xi = 1e-4 * ((i * 7 % 13) as f64 - 6.0);
    }
    let st = vec![1e-5; l.n_dampers()];
    let e1 = eval(&l, &x, &x, &st, &fr);
    let e2 = eval(&l2, &x, &x, &st, &fr);
    // Bit-identical after a save/restore round trip.
    assert_eq!(e1.acc, e2.acc);
    assert_eq!(e1.rate, e2.rate);
    let mut acc = vec![0.0; NDOF];
    let mut rate = vec![0.0; l.n_dampers()];
    let loads = static_loads(&l);
    let n = 100_000;
    let t0 = std::time::Instant::now();
    for _ in 0..n {
        l.accelerations(&x, &x, &st, &fr, &loads, &[0.0; 4], &mut acc, &mut rate);
        std::hint::black_box(&acc);
    }
    let dt = t0.elapsed().as_secs_f64() / n as f64;
    println!("accelerations: {:.3} us per call", dt * 1e6);
}

#[test]
fn rigid_straight_configuration_in_transition_frames_has_zero_deflection() {
    // Frames of a clothoid (kappa linear in s, origin at the car body centre) with a constant
    // cant. Place every body where it would be on straight track, aligned with the car body's
    // frame, and express that in its own frame: lateral offset of the curve from the car body
    // tangent Y(x) = kappa0 x^2 / 2 + kappa1 x^3 / 6 and heading psi(x) = kappa0 x +
    // kappa1 x^2 / 2. This independent geometric construction of the frame offsets must give
    // zero suspension deflection (forces equal the preloads, 1e-6 N).
    // (A cant *ramp* cannot be tested this way: aligning all bodies with the car body would
    // roll each pair of bodies together against its own frame, and the linear two-point
    // elements of the spec are not invariant under a common rotation of both bodies when their
    // attachment points are at different heights; see the module docs.)
    let (_p, l) = loco();
    let (k0, k1) = (-1.0 / 500.0, -1.0 / (300.0 * 80.0));
    let (t0, t1) = (0.05, 0.0);
    let off = l.body_offsets();
    let h = l.body_heights();
    let mut fr = [BodyFrame::default(); NBODY];
    for b in 0..NBODY {
        fr[b].kappa = k0 + k1 * off[b];
        fr[b].theta = t0 + t1 * off[b];
    }
    let mut x = [0.0; NDOF];
    let blocks: Vec<(usize, usize)> = vec![(0, dof::CB), (1, dof::bogie(0)), (2, dof::bogie(1))]
        .into_iter()
        .chain((0..4).map(|w| (3 + w, dof::wheelset(w))))
        .collect();
    for (b, i) in blocks {
        let s = off[b];
        let y = k0 * s * s / 2.0 + k1 * s * s * s / 6.0;
        let psi = k0 * s + k1 * s * s / 2.0;
        let dth = t1 * s;
        x[i + dof::Y] = -y + dth * h[b];
        x[i + dof::ROLL] = -dth;
        x[i + dof::YAW] = -psi;
    }
    let l2 = vec![0.0; l.n_dampers()];
    let mut out = vec![[0.0; 3]; l.n_elements()];
    let mut base = vec![[0.0; 3]; l.n_elements()];
    l.element_forces(&x, &l2, &fr, &mut out);
    l.element_forces(&[0.0; NDOF], &l2, &[BodyFrame::default(); NBODY], &mut base);
    for (i, (a, b)) in out.iter().zip(base.iter()).enumerate() {
        for k in 0..3 {
            assert!(
                (a[k] - b[k]).abs() < 1e-6,
                "{:?}: {a:?} vs {b:?}",
                l.element_kind(i)
            );
        }
    }
    // And the same configuration on tangent frames is strongly loaded (the test is not void).
    l.element_forces(&x, &l2, &[BodyFrame::default(); NBODY], &mut out);
    let dev = out
        .iter()
        .zip(base.iter())
        .map(|(a, b)| (a[1] - b[1]).abs())
        .fold(0.0, f64::max);
    assert!(dev > 1e3, "lateral force deviation {dev}");
}

/// Total mechanical energy of the vehicle with the wheelsets held fixed, about the static
/// equilibrium on tangent track: kinetic energy, the potential `x^T K x / 2` of the springs
/// (with gravity: linear about equilibrium, K from finite differences with relaxed dampers) and
/// the energy `k (l - l2)^2 / 2` stored in the damper joints.
fn energy(
    l: &Locomotive,
    k: &[Vec<f64>],
    idx: &[usize],
    x: &[f64],
    v: &[f64],
    l2: &[f64],
    joints: &[f64],
) -> f64 {
    let m = l.mass_diagonal();
    let fr = [BodyFrame::default(); NBODY];
    let mut e = 0.0;
    for (i, &di) in idx.iter().enumerate() {
        e += 0.5 * m[di] * v[di] * v[di];
        for (j, &dj) in idx.iter().enumerate() {
            e += 0.5 * x[di] * k[i][j] * x[dj];
        }
    }
    let mut l_relaxed = vec![0.0; l.n_dampers()];
    l.relaxed_damper_states(x, &fr, &mut l_relaxed);
    for ((lr, s), kj) in l_relaxed.iter().zip(l2.iter()).zip(joints.iter()) {
        e += 0.5 * kj * (lr - s) * (lr - s);
    }
    e
}

#[test]
fn free_vibration_is_passive_and_decays() {
    // Initial car body bounce, pitch and sway, wheelsets fixed, integrated with RK4
    // (h = 1e-5 s, well inside the 150 Hz motor bearing mode): the total energy must never
    // grow (a sign error in any damper or in the element kinematics would pump energy) and
    // must decay. Tolerance: growth per step < 1e-9 E0 (RK4 truncation).
    let (p, l) = loco();
    let fr = [BodyFrame::default(); NBODY];
    let idx = body_dofs();
    let k = stiffness(&l, &idx, &fr, &[0.0; NDOF]);
    let nd = l.n_dampers();
    // Joint stiffness per damper state (order of construction: per bogie 2 vertical + 2
    // lateral, then 2 primary per wheelset).
    let mut joints = Vec::new();
    for _ in 0..2 {
        joints.extend([p.svd_k, p.svd_k, p.sld_k, p.sld_k]);
    }
    for _ in 0..8 {
        joints.push(p.pd_k);
    }
    assert_eq!(joints.len(), nd);
    let mut y = vec![0.0; 2 * NDOF + nd];
    y[dof::CB + dof::Z] = 0.02;
    y[dof::CB + dof::PITCH] = 0.002;
    y[dof::CB + dof::Y] = 0.01;
    y[dof::bogie(0) + dof::ROLL] = 0.002;
    let loads = static_loads(&l);
    let deriv = |y: &[f64], dy: &mut [f64]| {
        let (x, rest) = y.split_at(NDOF);
        let (v, l2) = rest.split_at(NDOF);
        let mut acc = [0.0; NDOF];
        let mut rate = vec![0.0; nd];
        l.accelerations(x, v, l2, &fr, &loads, &[0.0; 4], &mut acc, &mut rate);
        for w in 0..4 {
            for j in 0..6 {
                acc[dof::wheelset(w) + j] = 0.0;
            }
        }
        dy[..NDOF].copy_from_slice(v);
        dy[NDOF..2 * NDOF].copy_from_slice(&acc);
        dy[2 * NDOF..].copy_from_slice(&rate);
    };
    let e_of = |y: &[f64]| {
        energy(
            &l,
            &k,
            &idx,
            &y[..NDOF],
            &y[NDOF..2 * NDOF],
            &y[2 * NDOF..],
            &joints,
        )
    };
    let e0 = e_of(&y);
    let h = 1e-5;
    let n = y.len();
    let (mut k1, mut k2, mut k3, mut k4) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut tmp = vec![0.0; n];
    let mut e_prev = e0;
    let mut max_growth: f64 = 0.0;
    for _ in 0..200_000 {
        deriv(&y, &mut k1);
        for i in 0..n {
            tmp[i] = y[i] + 0.5 * h * k1[i];
        }
        deriv(&tmp, &mut k2);
        for i in 0..n {
            tmp[i] = y[i] + 0.5 * h * k2[i];
        }
        deriv(&tmp, &mut k3);
        for i in 0..n {
            tmp[i] = y[i] + h * k3[i];
        }
        deriv(&tmp, &mut k4);
        for i in 0..n {
            y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        let e = e_of(&y);
        max_growth = max_growth.max(e - e_prev);
        e_prev = e;
    }
    println!("energy {e0:.3} J -> {e_prev:.3} J after 2 s, max growth per step {max_growth:e} J");
    assert!(max_growth < 1e-9 * e0);
    // Damped: after 2 s (about 3 car body periods) less than half the energy is left.
    assert!(e_prev < 0.5 * e0);
}
