//! A traction controller's input: the response of the wheels to an axle-torque step at the
//! model's step against the converged explicit coupling (`docs/solver.md`, "Implicit creep
//! damping of the wheelsets").
//!
//! Rigid track, the default case's first metres (tangent), 1 ms communication steps, 20 kN m on
//! every axle from 0.05 s (about 0.15 of the wheel load in traction). The longitudinal creep
//! force and creepage of the leading left wheel at the model's rigid step (5e-4 s, the implicit
//! coupling with its implicit creep damping) against the explicit coupling at 1.25e-5 s: from
//! 20 ms after the step within 3 % of the reference's peak, and within 10 % over the whole run
//! (the first sample after the step included); measured 2.2 / 7.7 % (force) and 2.1 / 6.3 %
//! (creepage). With the wheelsets' creep damping integrated explicitly (session 14's code at
//! the same step) this test fails: 4.4 / 128 % and 4.0 / 164 % (the spin alternating from step
//! to step after the torque step).

use locotrackwear::params::{Params, COUPLING_EXPLICIT};
use locotrackwear::simulation::Simulation;
use std::path::PathBuf;

/// Time (s) of the torque step and the end of the run.
const STEP_AT: f64 = 0.05;
const END: f64 = 0.4;

/// `(t, creep force, creepage)` of the leading left wheel every 1 ms.
fn response(p: Params) -> Vec<(f64, f64, f64)> {
    let res = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu_build/resources");
    let mut sim = Simulation::new(p, &res).expect("simulation builds");
    let n = (END / 1e-3).round() as usize;
    (0..n)
        .map(|k| {
            let t = k as f64 * 1e-3;
            let torque = if t >= STEP_AT { 20e3 } else { 0.0 };
            for i in 0..4 {
                sim.set_torque(i, torque);
            }
            sim.do_step(1e-3).expect("step");
            let w = &sim.outputs().wheelset[0].wheel[0];
            (t + 1e-3, w.creep_force_long, w.creepage_long)
        })
        .collect()
}

#[test]
fn torque_step_response_at_the_model_step_matches_the_converged_one() {
    let mut p = Params::default();
    p.track.flexible = false;
    let mut reference = p.clone();
    reference.solver.coupling = COUPLING_EXPLICIT;
    reference.solver.step = 1.25e-5;
    assert_eq!(p.internal_step(), locotrackwear::params::AUTO_STEP_RIGID);
    let (r, d) = std::thread::scope(|s| {
        let r = s.spawn(|| response(reference));
        let d = response(p);
        (r.join().expect("reference run"), d)
    });
    let peak = |f: fn(&(f64, f64, f64)) -> f64| r.iter().map(|x| f(x).abs()).fold(0.0, f64::max);
    let (fx_peak, xi_peak) = (peak(|x| x.1), peak(|x| x.2));
    assert!(fx_peak > 1e4, "traction force {fx_peak} N");
    let worst = |from: f64, f: fn(&(f64, f64, f64)) -> f64| {
        r.iter()
            .zip(&d)
            .filter(|(a, _)| a.0 >= from)
            .map(|(a, b)| (f(a) - f(b)).abs())
            .fold(0.0, f64::max)
    };
    let settled = STEP_AT + 0.02;
    let (fx_settled, xi_settled) = (worst(settled, |x| x.1), worst(settled, |x| x.2));
    let (fx_all, xi_all) = (worst(0.0, |x| x.1), worst(0.0, |x| x.2));
    println!(
        "creep force {:.2} % / {:.2} %, creepage {:.2} % / {:.2} % of the peak (after 20 ms / \
         whole run)",
        100.0 * fx_settled / fx_peak,
        100.0 * fx_all / fx_peak,
        100.0 * xi_settled / xi_peak,
        100.0 * xi_all / xi_peak
    );
    assert!(fx_settled <= 0.03 * fx_peak && xi_settled <= 0.03 * xi_peak);
    assert!(fx_all <= 0.10 * fx_peak && xi_all <= 0.10 * xi_peak);
}
