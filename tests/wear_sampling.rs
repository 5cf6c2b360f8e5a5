//! Wear sampling (`wear.sample_interval`, `docs/wear.md`): the wear is accumulated from the
//! contact field of one internal step per interval, weighted by the time since the last sample.
//! It must converge to the every-step accumulation (`sample_interval = 0`, the reference
//! scheme): on a short R300 curve with flange contact, the default 1 ms interval gives every
//! wheel's wear area and max depth within 1 % of every-step sampling; the dynamics is the same
//! (the forces do not depend on the sampling).

use locotrackwear::params::Params;
use locotrackwear::simulation::{SimError, Simulation};
use std::path::PathBuf;

fn resources() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu_build/resources")
}

fn run(interval: f64) -> Simulation {
    let mut p = Params::default();
    p.track.flexible = false;
    p.layout.tangent_in = 2.0;
    p.layout.transition_in = 10.0;
    p.layout.circular = 100.0;
    p.wear.update_strategy = 0; // fixed profiles: the same contact history for every interval
    p.wear.sample_interval = interval;
    let mut sim = Simulation::new(p, &resources()).unwrap();
    for _ in 0..1500 {
        sim.do_step(1e-3).unwrap();
    }
    sim
}

#[test]
fn sampled_wear_converges_to_every_step_wear() {
    let every = run(0.0);
    let sampled = run(1e-3);
    let coarse = run(1e-2);
    let (a, b, c) = (every.outputs(), sampled.outputs(), coarse.outputs());
    let mut worst = (0.0f64, 0.0f64);
    for w in 0..4 {
        for s in 0..2 {
            let (x, y, z) = (
                &a.wheelset[w].wheel[s],
                &b.wheelset[w].wheel[s],
                &c.wheelset[w].wheel[s],
            );
            // identical dynamics: the forces do not depend on the sampling
            assert_eq!(
                x.p.to_bits(),
                y.p.to_bits(),
                "P of wheelset {} side {s}",
                w + 1
            );
            assert_eq!(
                x.q.to_bits(),
                z.q.to_bits(),
                "Q of wheelset {} side {s}",
                w + 1
            );
            assert!(x.wear_area > 0.0);
            let ea = (y.wear_area / x.wear_area - 1.0).abs();
            let ed = (y.wear_depth_max / x.wear_depth_max - 1.0).abs();
            let ec = (z.wear_area / x.wear_area - 1.0).abs();
            println!(
                "wheelset {} side {s}: wear area {:.4e} m2 (every step), 1 ms {:+.3} %, 10 ms {:+.3} %; depth 1 ms {:+.3} %",
                w + 1,
                x.wear_area,
                100.0 * (y.wear_area / x.wear_area - 1.0),
                100.0 * (z.wear_area / x.wear_area - 1.0),
                100.0 * (y.wear_depth_max / x.wear_depth_max - 1.0)
            );
            assert!(
                ea < 0.01 && ed < 0.01,
                "1 ms sampling: area {ea}, depth {ed}"
            );
            worst = (worst.0.max(ea), worst.1.max(ec));
        }
    }
    println!(
        "largest wear-area difference: 1 ms {:.3} %, 10 ms {:.3} %",
        100.0 * worst.0,
        100.0 * worst.1
    );
}

#[test]
fn negative_or_nan_interval_is_rejected() {
    for bad in [-1e-3, f64::NAN, f64::INFINITY] {
        let mut p = Params::default();
        p.wear.sample_interval = bad;
        match Simulation::new(p, &resources()) {
            Err(SimError::Param(m)) => assert!(m.contains("wear.sample_interval"), "{m}"),
            Err(e) => panic!("wrong error for {bad}: {e}"),
            Ok(_) => panic!("{bad} accepted"),
        }
    }
}
