//! Coupled-simulation validations (issue 5 and 6 acceptance at the Rust API level).
//! Run with `cargo test --release --test simulation`.

use locotrackwear::frame::Side;
use locotrackwear::params::Params;
use locotrackwear::ride::{sperling_index, RideDirection};
use locotrackwear::simulation::Simulation;
use std::path::PathBuf;

fn resources() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu_build/resources")
}

fn straight(p: &mut Params) {
    p.layout.radius = 0.0;
    p.layout.superelevation = 0.0;
}

/// Runs `sim` for `seconds` with 1 ms communication steps, calling `f` after each.
fn run(sim: &mut Simulation, seconds: f64, mut f: impl FnMut(&Simulation)) {
    let n = (seconds / 1e-3).round() as usize;
    for _ in 0..n {
        sim.do_step(1e-3).expect("step succeeds");
        f(sim);
    }
}

#[test]
fn static_equilibrium_wheel_loads_sum_to_weight() {
    for flexible in [false, true] {
        let mut p = Params::default();
        p.track.flexible = flexible;
        p.irregularity.enabled = false;
        let v = &p.vehicle;
        let weight = v.g * (v.m_c + 2.0 * v.m_t + 4.0 * v.m_w + 4.0 * v.m_m);
        let sim = Simulation::new(p.clone(), &resources()).unwrap();
        let o = sim.outputs();
        let total: f64 = o.wheelset.iter().map(|w| w.wheel[0].p + w.wheel[1].p).sum();
        assert!(
            ((total - weight) / weight).abs() < 1e-3,
            "flexible={flexible}: wheel loads {total} N vs weight {weight} N"
        );
        // lever-arm split: each wheelset carries its own static load, left = right
        let stat = sim.static_wheelset_loads();
        for (w, ws) in o.wheelset.iter().enumerate() {
            let pw = ws.wheel[0].p + ws.wheel[1].p;
            assert!(
                ((pw - stat[w]) / stat[w]).abs() < 1e-3,
                "wheelset {w}: {pw} vs {}",
                stat[w]
            );
            assert!(((ws.wheel[0].p - ws.wheel[1].p) / pw).abs() < 1e-3);
        }
    }
}

#[test]
fn no_settling_transient_on_smooth_tangent_track() {
    for flexible in [false, true] {
        let mut p = Params::default();
        straight(&mut p);
        p.track.flexible = flexible;
        p.irregularity.enabled = false;
        let mut sim = Simulation::new(p, &resources()).unwrap();
        let p0 = sim.outputs().wheelset[0].wheel[0].p;
        let mut max_dev: f64 = 0.0;
        run(&mut sim, 0.3, |s| {
            let pp = s.outputs().wheelset[0].wheel[0].p;
            max_dev = max_dev.max((pp - p0).abs() / p0);
        });
        // a window shift or start-up transient would show here; bound 2 % of the static load
        assert!(
            max_dev < 0.02,
            "flexible={flexible}: wheel load deviates {max_dev}"
        );
    }
}

/// Wheel loads (N) of the eight wheels after each of the first `ms` milliseconds.
fn first_wheel_loads(p: Params, ms: usize) -> Vec<[f64; 8]> {
    let mut sim = Simulation::new(p, &resources()).unwrap();
    let mut out = Vec::new();
    run(&mut sim, ms as f64 * 1e-3, |s| {
        let o = s.outputs();
        out.push(std::array::from_fn(|i| o.wheelset[i / 2].wheel[i % 2].p));
    });
    out
}

#[test]
fn implicit_coupling_starts_where_the_converged_explicit_coupling_does() {
    // On flexible track the implicit coupling predicts the rail's motion under the loads of
    // the last step; before the first step those are the static loads. The first 5 ms at the
    // default step (2e-4 s) against the explicit coupling at 1.25e-5 s: the wheel loads
    // agree within 0.1 % of the static load (measured 0.06 %; 0.79 % when the first step
    // took the last loads as zero).
    let mut p = Params::default();
    straight(&mut p);
    p.irregularity.enabled = false;
    let implicit = first_wheel_loads(p.clone(), 5);
    let mut e = p;
    e.solver.coupling = locotrackwear::params::COUPLING_EXPLICIT;
    e.solver.step = 1.25e-5;
    let explicit = first_wheel_loads(e, 5);
    let mut worst: f64 = 0.0;
    for (a, b) in implicit.iter().zip(&explicit) {
        for w in 0..8 {
            worst = worst.max((a[w] - b[w]).abs() / b[w]);
        }
    }
    println!(
        "largest wheel-load difference in the first 5 ms: {:.4} %",
        100.0 * worst
    );
    assert!(worst < 1e-3, "start-up difference {worst}");
}

#[test]
fn tangent_track_speed_sweep_is_stable_and_indices_rise_with_speed() {
    let speeds_kmh = [80.0, 95.0, 110.0, 125.0, 135.0];
    let mut qp = Vec::new();
    let mut unload = Vec::new();
    for &v in &speeds_kmh {
        let mut p = Params::default();
        straight(&mut p);
        p.track.flexible = false;
        p.wear.enabled = false;
        p.vehicle.speed = v / 3.6;
        let mut sim = Simulation::new(p, &resources()).unwrap();
        let mut max_qp: f64 = 0.0;
        let mut max_un: f64 = 0.0;
        let (mut acc_y, mut acc_z) = (Vec::new(), Vec::new());
        // 150 m of track after the fade-in
        let t = 160.0 / (v / 3.6);
        run(&mut sim, t, |s| {
            if s.outputs().vehicle_position > 15.0 {
                acc_y.push(s.outputs().carbody_floor_acc_y[0]);
                acc_z.push(s.outputs().carbody_floor_acc_z[0]);
                for ws in &s.outputs().wheelset {
                    for w in &ws.wheel {
                        max_qp = max_qp.max(w.derailment_coefficient.abs());
                    }
                    max_un = max_un.max(ws.unloading_ratio);
                }
            }
        });
        assert!(max_qp.is_finite() && max_un.is_finite());
        qp.push(max_qp);
        unload.push(max_un);
        // ride: Sperling index of the floor above bogie 1 (samples every 1 ms) and the largest
        // floor accelerations; a locomotive rides between about 1.5 and 4.5 (W < 2.75 good)
        let wz = sperling_index(&acc_z, 1e-3, RideDirection::Vertical).unwrap();
        let wy = sperling_index(&acc_y, 1e-3, RideDirection::Lateral).unwrap();
        let amax = |a: &[f64]| a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        println!(
            "{v} km/h: Sperling vertical {wz:.3}, lateral {wy:.3}; max floor acceleration vertical {:.3} m/s^2, lateral {:.3} m/s^2",
            amax(&acc_z),
            amax(&acc_y)
        );
        assert!(
            wz > 0.5 && wz < 5.0 && wy > 0.5 && wy < 5.0,
            "Sperling {wz} {wy}"
        );
    }
    println!("speeds {speeds_kmh:?}\n max Q/P {qp:?}\n max unloading {unload:?}");
    // trend: least-squares slope against speed is positive, and the fastest exceeds the slowest
    let slope = |y: &[f64]| {
        let n = y.len() as f64;
        let mx = speeds_kmh.iter().sum::<f64>() / n;
        let my = y.iter().sum::<f64>() / n;
        let sxy: f64 = speeds_kmh
            .iter()
            .zip(y)
            .map(|(x, y)| (x - mx) * (y - my))
            .sum();
        sxy
    };
    assert!(
        slope(&unload) > 0.0 && unload[4] > unload[0],
        "unloading {unload:?}"
    );
    assert!(slope(&qp) > 0.0 && qp[4] > qp[0], "Q/P {qp:?}");
}

/// Mean over the steady part of the circular arc of a quantity.
fn curve_run(p: Params, mut f: impl FnMut(&Simulation)) {
    let mut sim = Simulation::new(p.clone(), &resources()).unwrap();
    let l = &p.layout;
    let arc_start = l.tangent_in + l.transition_in + 30.0;
    let arc_end = arc_start + 60.0;
    let t = arc_end / p.vehicle.speed;
    run(&mut sim, t, |s| {
        let x = s.outputs().vehicle_position;
        if x > arc_start && x < arc_end {
            f(s);
        }
    });
}

#[test]
fn quasi_static_curving_force_balance() {
    // lateral force of the rails on the vehicle balances the unbalanced centrifugal force
    for (speed_kmh, label) in [(60.0, "R300 60 km/h"), (75.0, "R300 75 km/h")] {
        let mut p = Params::default();
        p.track.flexible = false;
        p.irregularity.enabled = false;
        p.wear.enabled = false;
        p.layout.circular = 200.0;
        p.vehicle.speed = speed_kmh / 3.6;
        let v = &p.vehicle;
        let mass = v.m_c + 2.0 * v.m_t + 4.0 * v.m_w + 4.0 * v.m_m;
        let g = v.g;
        let theta = (p.layout.superelevation / 1.5).asin();
        let kappa = -1.0 / p.layout.radius;
        let speed = v.speed;
        // required lateral force on the vehicle (track y), towards the curve centre
        let expected = mass * (speed * speed * kappa * theta.cos() + v.g * theta.sin());
        let mut sum = 0.0;
        let mut n = 0.0;
        let mut sum_abs = 0.0;
        curve_run(p.clone(), |s| {
            let mut fy = 0.0;
            let mut fabs = 0.0;
            for ws in 0..4 {
                for side in Side::BOTH {
                    let f = s.wheel_contact(ws, side).force[1];
                    fy += f;
                    fabs += f.abs();
                }
            }
            sum += fy;
            sum_abs += fabs;
            n += 1.0;
        });
        let mean = sum / n;
        let weight = mass * g;
        // 2 % of the unbalanced force, with a floor of 0.2 % of the vehicle weight for the
        // (nearly) balanced case where the expected force is close to zero
        let tol = 0.02 * expected.abs() + 0.002 * weight;
        println!(
            "{label}: mean lateral force {mean:.1} N, expected {expected:.1} N, tolerance {tol:.1} N (sum |F| {:.1} N)",
            sum_abs / n
        );
        assert!(
            (mean - expected).abs() < tol,
            "{label}: mean {mean} vs expected {expected} (tolerance {tol})"
        );
    }
}

/// Running mean over `n` samples; returns its maximum.
fn max_sliding_mean(x: &[f64], n: usize) -> f64 {
    let mut sum: f64 = x[..n].iter().sum();
    let mut best = sum;
    for i in n..x.len() {
        sum += x[i] - x[i - n];
        best = best.max(sum);
    }
    best / n as f64
}

#[test]
fn r300_leading_outer_wheel_in_flange_contact_below_nadal() {
    // R300 case (rigid track, irregularities on). Q/P is evaluated as the safety standards do
    // (EN 14363: sliding mean over 2 m of track) against Nadal's limit for the 70 deg flange;
    // the instantaneous maximum is printed too. Flange contact: some contact of the wheel on a
    // face steeper than 60 deg (S1002 on UIC60 1:40 runs in two-point contact there: flange
    // root at about 32 deg plus the 70 deg flank).
    let mut p = Params::default();
    p.track.flexible = false;
    p.wear.enabled = false;
    let mu = p.contact.friction;
    let speed = p.vehicle.speed;
    let mut max_angle: f64 = 0.0;
    let mut qp = Vec::new();
    curve_run(p, |s| {
        let w = &s.outputs().wheelset[0].wheel[0]; // leading wheelset, left = outer
        let wc = s.wheel_contact(0, Side::Left);
        for c in &wc.contacts[..wc.count] {
            max_angle = max_angle.max(c.point.angle);
        }
        qp.push(w.derailment_coefficient);
    });
    let window = (2.0 / (speed * 1e-3)).round() as usize; // samples every 1 ms
    let qp_2m = max_sliding_mean(&qp, window);
    let qp_max = qp.iter().cloned().fold(f64::MIN, f64::max);
    let flange = 60f64.to_radians();
    let nadal = (70f64.to_radians().tan() - mu) / (1.0 + mu * 70f64.to_radians().tan());
    println!(
        "leading outer wheel: max contact angle {max_angle} rad, Q/P 2 m mean max {qp_2m}, instantaneous max {qp_max}, Nadal {nadal}"
    );
    assert!(
        max_angle > flange,
        "no flange contact: max contact angle {max_angle}"
    );
    assert!(qp_2m < nadal, "Q/P {qp_2m} above Nadal {nadal}");
}

/// Wear area of the leading outer wheel after a short run on the R300 arc (rigid track,
/// smooth: with irregularities the run is sensitive to the smallest change, a friction change
/// of 1e-9 moves the 5 s wear area by 1.3 %, which would hide the nanometre profile change
/// at mileage factor 1; on the smooth arc that sensitivity is 4e-7).
fn wear_after_short_curve(strategy: i32, factor: f64) -> (f64, u64) {
    let mut p = Params::default();
    p.track.flexible = false;
    p.irregularity.enabled = false;
    p.layout.tangent_in = 10.0;
    p.layout.transition_in = 30.0;
    p.layout.circular = 300.0;
    p.wear.update_strategy = strategy;
    p.wear.mileage_factor = factor;
    let mut sim = Simulation::new(p, &resources()).unwrap();
    run(&mut sim, 5.0, |_| {});
    let o = sim.outputs();
    let area: f64 = (0..4)
        .map(|w| o.wheelset[w].wheel[0].wear_area + o.wheelset[w].wheel[1].wear_area)
        .sum();
    (area, sim.revolutions()[0])
}

#[test]
fn fixed_and_per_revolution_differ_only_through_the_profile_change() {
    let (fixed_1, _) = wear_after_short_curve(0, 1.0);
    let (rev_1, revs) = wear_after_short_curve(1, 1.0);
    let (fixed_k, _) = wear_after_short_curve(0, 3000.0);
    let (rev_k, _) = wear_after_short_curve(1, 3000.0);
    assert!(revs >= 15, "only {revs} revolutions");
    let d1 = ((rev_1 - fixed_1) / fixed_1).abs();
    // compare per unit mileage factor
    let dk = ((rev_k - fixed_k) / fixed_k).abs();
    println!("wear area fixed {fixed_1:e} per_rev {rev_1:e} (rel diff {d1:e}); x3000: {fixed_k:e} {rev_k:e} (rel diff {dk:e})");
    assert!(fixed_1 > 0.0 && rev_1 > 0.0);
    // with the physical mileage the profile barely changes: nearly the same wear
    assert!(
        d1 < 0.01,
        "fixed vs per_revolution differ by {d1} at mileage factor 1"
    );
    // the difference comes from the profile change: it grows when the profile changes more
    assert!(
        dk > d1,
        "difference does not grow with the mileage factor: {d1} vs {dk}"
    );
    // with a fixed profile, wear is linear in the mileage factor (same dynamics)
    assert!(((fixed_k / 3000.0 - fixed_1) / fixed_1).abs() < 1e-9);
}

#[test]
fn instability_is_detected_and_names_the_dof() {
    // an internal step far beyond the stability limit of the wheel/rail contact: the run must
    // stop with an error naming a DOF, never return garbage
    let mut p = Params::default();
    p.track.flexible = false;
    p.solver.step = 5e-3;
    let mut sim = Simulation::new(p, &resources()).unwrap();
    let mut err = None;
    for _ in 0..200 {
        if let Err(e) = sim.do_step(5e-3) {
            err = Some(e);
            break;
        }
        for ws in &sim.outputs().wheelset {
            assert!(ws.y.is_finite() && ws.wheel[0].p.is_finite());
        }
    }
    match err {
        Some(locotrackwear::simulation::SimError::Unstable(m)) => {
            println!("{m}");
            assert!(
                m.contains("wheelset")
                    || m.contains("bogie")
                    || m.contains("car body")
                    || m.contains("motor")
                    || m.contains("track"),
                "message does not name the DOF: {m}"
            );
        }
        other => panic!("expected an instability error, got {other:?}"),
    }
}

#[test]
fn balanced_cant_lateral_forces_on_the_two_rails_balance() {
    // speed with zero cant deficiency: V^2 / R cos(theta) = g sin(theta)
    let mut p = Params::default();
    p.track.flexible = false;
    p.irregularity.enabled = false;
    p.wear.enabled = false;
    p.layout.circular = 200.0;
    let theta = (p.layout.superelevation / 1.5).asin();
    p.vehicle.speed = (p.vehicle.g * p.layout.radius * theta.tan()).sqrt();
    let (mut left, mut right, mut n) = (0.0, 0.0, 0.0);
    curve_run(p.clone(), |s| {
        for ws in 0..4 {
            left += s.wheel_contact(ws, Side::Left).force[1];
            right += s.wheel_contact(ws, Side::Right).force[1];
        }
        n += 1.0;
    });
    let (fl, fr) = (left / n, right / n);
    println!(
        "balanced speed {:.2} km/h: mean lateral force on the vehicle from the left rail {fl:.1} N, right rail {fr:.1} N",
        p.vehicle.speed * 3.6
    );
    // the rails' lateral forces cancel: net within 2 % of the force on each rail
    assert!(fl.abs() > 1000.0 && fr.abs() > 1000.0);
    assert!(
        (fl + fr).abs() < 0.02 * 0.5 * (fl.abs() + fr.abs()),
        "left {fl} N, right {fr} N do not balance"
    );
}

/// Leading left wheel load and wheelset lateral displacement every 1 ms over 1.5 s of tangent
/// track with irregularities, with every support stiffness of the flexible track (fasteners
/// vertical, lateral and in roll, ballast, subgrade, lateral ballast resistance) scaled by
/// `stiffer` (None: rigid track).
fn tangent_series(stiffer: Option<f64>) -> (Vec<f64>, Vec<f64>) {
    let mut p = Params::default();
    straight(&mut p);
    p.wear.enabled = false;
    match stiffer {
        None => p.track.flexible = false,
        Some(f) => {
            let t = &mut p.track;
            t.k_pv *= f;
            t.k_ph *= f;
            t.k_pr *= f; // the fastener's roll restraint (was K_pv b_f^2 / 12, scaled with K_pv)
            t.e_b *= f;
            t.e_f *= f;
            t.k_bh *= f;
            t.k_w *= f;
        }
    }
    let mut sim = Simulation::new(p, &resources()).unwrap();
    let (mut load, mut y) = (Vec::new(), Vec::new());
    run(&mut sim, 1.5, |s| {
        load.push(s.outputs().wheelset[0].wheel[0].p);
        y.push(s.outputs().wheelset[0].y);
    });
    (load, y)
}

/// A stiffer flexible track converges to the rigid-track result (07-validation): with every
/// support stiffness x10 the difference to rigid track of the wheelset's lateral motion and of
/// the wheel load below ~40 Hz (25 ms moving mean) shrinks by more than half. The wheel load
/// above that keeps a ~2 kN rms difference (measured: 2095 N at x1, 2055 N at x10), which
/// stiffer supports do not remove: our reading is that the rail's own mass and its bending
/// between the sleepers stay in the contact loop (not separated by a run); x100 is beyond the
/// explicit coupling's stable step at 5e-5 s.
#[test]
fn stiffer_flexible_track_converges_to_rigid_track() {
    let (p_rigid, y_rigid) = tangent_series(None);
    let skip = 300; // the first 0.3 s: irregularity fade-in
    let rms = |a: &[f64], b: &[f64]| {
        let d: Vec<f64> = a.iter().zip(b).skip(skip).map(|(x, y)| x - y).collect();
        (d.iter().map(|v| v * v).sum::<f64>() / d.len() as f64).sqrt()
    };
    let lowpass = |a: &[f64]| -> Vec<f64> {
        let w = 25;
        (0..a.len())
            .map(|i| {
                let lo = i.saturating_sub(w / 2);
                let hi = (i + w / 2 + 1).min(a.len());
                a[lo..hi].iter().sum::<f64>() / (hi - lo) as f64
            })
            .collect()
    };
    let lp_rigid = lowpass(&p_rigid);
    let mut res = Vec::new();
    for f in [1.0, 10.0] {
        let (p, y) = tangent_series(Some(f));
        let r = (
            rms(&y, &y_rigid),
            rms(&lowpass(&p), &lp_rigid),
            rms(&p, &p_rigid),
        );
        println!(
            "supports x{f}: rms difference to rigid: wheelset y {:.4} mm, wheel load (25 ms mean) {:.0} N, wheel load {:.0} N",
            r.0 * 1e3,
            r.1,
            r.2
        );
        res.push(r);
    }
    assert!(res[1].0 < 0.5 * res[0].0, "lateral: {res:?}");
    assert!(res[1].1 < 0.5 * res[0].1, "wheel load: {res:?}");
}

/// The wheels' revolutions start at staggered phases (`simulation::revolution_phase`): on
/// tangent track at 60 km/h each wheel turns once in 0.236 s, and the eight wheels complete
/// their first revolution in eight different communication steps, wheel `i` (0-7) after `1 -
/// phase(i)` of the turn of the wheel at phase 0 (within one 1 ms step), so at most one
/// profile update falls in a step.
#[test]
fn wheel_revolutions_complete_at_staggered_phases() {
    use locotrackwear::simulation::revolution_phase;
    let mut p = Params::default();
    straight(&mut p);
    p.track.flexible = false;
    p.irregularity.enabled = false;
    let mut sim = Simulation::new(p.clone(), &resources()).unwrap();
    let mut first = [None; 8];
    let mut k = 0usize;
    run(&mut sim, 0.3, |s| {
        k += 1;
        for (wi, f) in first.iter_mut().enumerate() {
            if f.is_none() && s.revolutions()[wi] >= 1 {
                *f = Some(k);
            }
        }
    });
    let turn = 2.0 * std::f64::consts::PI * p.vehicle.r0 / p.vehicle.speed; // s per revolution
    let steps: Vec<usize> = first
        .iter()
        .map(|f| f.expect("every wheel turned"))
        .collect();
    let mut distinct = steps.clone();
    distinct.sort();
    distinct.dedup();
    assert_eq!(distinct.len(), 8, "first revolutions in steps {steps:?}");
    for (wi, &s) in steps.iter().enumerate() {
        let expected = (1.0 - revolution_phase(wi)) * turn / 1e-3;
        assert!(
            (s as f64 - expected).abs() <= 1.5,
            "wheel {wi}: first revolution in step {s}, expected about {expected:.1}"
        );
    }
}

/// An importer that computes each communication step as the difference of two communication
/// points, `(k + 1) H - k H`, passes steps that differ from `H` by a few ulp of the time. With
/// the former rule (a tolerance of 1e-12) such a 1 ms step was split into 6 internal steps
/// instead of 5 now and then from 8 s on, each time restarting the two-step method (the default
/// case failed at 11.88 s). Now the run is bit for bit the run with constant 1 ms steps (no
/// restart, the same split), here over 8.6 s.
#[test]
fn rounded_communication_steps_do_not_restart_the_integration() {
    let n = 8600u64;
    let exact = std::thread::spawn(move || {
        let mut sim = Simulation::new(Params::default(), &resources()).unwrap();
        for _ in 0..n {
            sim.do_step(1e-3).unwrap();
        }
        let (x, v) = sim.dofs();
        (x.to_vec(), v.to_vec(), sim.time())
    });
    let mut sim = Simulation::new(Params::default(), &resources()).unwrap();
    let h_nom = sim.params().internal_step();
    let mut split_apart = 0;
    for k in 0..n {
        let h = (k + 1) as f64 * 1e-3 - k as f64 * 1e-3;
        // the former rule's split of this step
        split_apart += usize::from((h / h_nom * (1.0 - 1e-12)).ceil() != (1e-3 / h_nom).round());
        sim.do_step(h).unwrap();
    }
    assert!(
        split_apart > 50,
        "{split_apart} steps the former rule split apart"
    );
    let (x, v, t) = exact.join().unwrap();
    let bits = |s: &[f64]| s.iter().map(|a| a.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(sim.dofs().0), bits(&x));
    assert_eq!(bits(sim.dofs().1), bits(&v));
    assert_eq!(sim.time().to_bits(), t.to_bits());
}
