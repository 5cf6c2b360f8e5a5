//! Wear sampling (`wear.sample_interval`, `docs/wear.md`): the wear is accumulated from the
//! contact field of one internal step per interval, weighted by the time since the last sample.
//! It must converge to the every-step accumulation (`sample_interval = 0`, the reference
//! scheme): on a short R300 curve with flange contact (3 s), the default interval (5 ms) and
//! 1 ms give every wheel's wear area and max depth within 1 % of every-step sampling (measured
//! 0.27 / 0.22 % and 0.04 / 0.03 %); the dynamics is the same (the forces do not depend on the
//! sampling).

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
    for _ in 0..3000 {
        sim.do_step(1e-3).unwrap();
    }
    sim
}

#[test]
fn sampled_wear_converges_to_every_step_wear() {
    let default = Params::default().wear.sample_interval;
    assert!(
        default > 1e-3,
        "the default samples less often than every 1 ms"
    );
    let every = run(0.0);
    let a = every.outputs();
    let mut runs = Vec::new();
    for interval in [1e-3, default, 1e-2] {
        let s = run(interval);
        let b = s.outputs();
        let mut worst = (0.0f64, 0.0f64);
        for w in 0..4 {
            for k in 0..2 {
                let (x, y) = (&a.wheelset[w].wheel[k], &b.wheelset[w].wheel[k]);
                // identical dynamics: the forces do not depend on the sampling
                assert_eq!(
                    x.p.to_bits(),
                    y.p.to_bits(),
                    "P of wheelset {} side {k}",
                    w + 1
                );
                assert_eq!(
                    x.q.to_bits(),
                    y.q.to_bits(),
                    "Q of wheelset {} side {k}",
                    w + 1
                );
                assert!(x.wear_area > 0.0);
                let ea = (y.wear_area / x.wear_area - 1.0).abs();
                let ed = (y.wear_depth_max / x.wear_depth_max - 1.0).abs();
                worst = (worst.0.max(ea), worst.1.max(ed));
            }
        }
        println!(
            "sampled every {interval} s: largest difference of a wheel's wear area {:.3} %, \
             max depth {:.3} %",
            100.0 * worst.0,
            100.0 * worst.1
        );
        runs.push((interval, worst));
    }
    for &(interval, (ea, ed)) in &runs[..2] {
        assert!(
            ea < 0.01 && ed < 0.01,
            "sampled every {interval} s: area {ea}, depth {ed}"
        );
    }
    // the coarse interval is further off: the test can tell sampling errors apart
    assert!(runs[2].1 .0 > runs[0].1 .0, "10 ms further off than 1 ms");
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
