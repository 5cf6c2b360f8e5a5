//! Long runs at a huge wear rate (issue 12): with `wear.mileage_factor = 1000` the wheel
//! profiles change a thousand times faster than in service. The run must either stay stable
//! (every output finite after every successful step) or stop with an error that names its
//! cause (a rejected profile or an unstable DOF), never produce NaN outputs with success.
//!
//! Bounded in `make test`: the shortened R300 case of the accuracy guard (10 m tangent, 40 m
//! transition, 50 m arc, flexible track, irregularities, worn flange within seconds; 5.4 s).
//! `LTW_LONG_RUN=full` runs the whole default case (1090 m, 65.4 s; about 8 minutes).

use locotrackwear::params::Params;
use locotrackwear::simulation::{Outputs, SimError, Simulation};
use locotrackwear::variables::{self, Access, Causality};
use std::path::PathBuf;

fn resources() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu_build/resources")
}

/// The first Real output that is not finite, by name.
fn non_finite(o: &Outputs) -> Option<String> {
    variables::table()
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .find_map(|v| match v.access {
            Access::RealOutput { get, ix } | Access::OnDemandOutput { get, ix }
                if !get(o, ix).is_finite() =>
            {
                Some(format!("{} = {}", v.name, get(o, ix)))
            }
            _ => None,
        })
}

#[test]
fn huge_wear_rate_stays_finite_or_stops_with_a_named_cause() {
    let full = std::env::var("LTW_LONG_RUN").is_ok_and(|v| v == "full");
    let mut p = Params::default();
    if !full {
        let l = &mut p.layout;
        l.tangent_in = 10.0;
        l.transition_in = 40.0;
        l.circular = 50.0;
        l.transition_out = 0.0;
        l.tangent_out = 0.0;
    }
    p.wear.mileage_factor = 1000.0;
    let stop = if full {
        p.layout.total_length() / p.vehicle.speed
    } else {
        90.0 / p.vehicle.speed
    };
    let mut sim = Simulation::new(p, &resources()).unwrap();
    let n = (stop / 1e-3).round() as usize;
    let mut outcome = String::from("stable");
    for k in 0..n {
        match sim.do_step(1e-3) {
            Ok(()) => {
                sim.refresh_indicators(); // the conicity, as a reader of the outputs gets it
                if let Some(bad) = non_finite(sim.outputs()) {
                    panic!("step {k} (t = {:.3} s) succeeded with {bad}", sim.time());
                }
            }
            Err(e) => {
                let msg = e.to_string();
                match &e {
                    SimError::Unstable(m) => {
                        assert!(
                            m.contains("rejected") || m.contains(" at t = ") || m.contains("track"),
                            "the error must name its cause: {msg}"
                        );
                    }
                    other => panic!("unexpected error kind at step {k}: {other}"),
                }
                outcome = format!("stopped at t = {:.3} s: {msg}", sim.time());
                break;
            }
        }
    }
    let o = sim.outputs();
    let area: f64 = (0..4)
        .flat_map(|w| (0..2).map(move |s| (w, s)))
        .map(|(w, s)| o.wheelset[w].wheel[s].wear_area)
        .sum();
    println!(
        "{} s simulated, mileage factor 1000: {outcome}; total wear area {:.1} mm2, leading outer Sd {:.2} mm",
        sim.time(),
        area * 1e6,
        o.wheelset[0].wheel[0].flange_thickness * 1e3
    );
    assert!(area > 0.0, "the wheels must wear");
}
