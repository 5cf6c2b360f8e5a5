//! No direct feedthrough: `modelDescription.xml` declares `dependencies=""` for every output
//! (`src/model_description.rs`), i.e. no output depends on an input without a step. Checked
//! here on the model: setting the `traction.torque` inputs changes no output until the next
//! step, and the next step does change outputs (so the inputs are not ignored).

use locotrackwear::params::Params;
use locotrackwear::simulation::{Outputs, Simulation};
use locotrackwear::variables::{self, Access, Causality};
use std::path::PathBuf;

fn resources() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu_build/resources")
}

/// Every output value as bits, in table order.
fn all_outputs(o: &Outputs) -> Vec<u64> {
    variables::table()
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| match v.access {
            Access::RealOutput { get, ix } | Access::OnDemandOutput { get, ix } => {
                get(o, ix).to_bits()
            }
            Access::IntOutput { get, ix } => get(o, ix) as u64,
            _ => panic!("output {} has no output accessor", v.name),
        })
        .collect()
}

#[test]
fn torque_inputs_reach_the_outputs_only_through_a_step() {
    let mut p = Params::default();
    p.track.flexible = false; // faster; the coupling path of the inputs is the same
    let mut driven = Simulation::new(p.clone(), &resources()).unwrap();
    let mut idle = Simulation::new(p, &resources()).unwrap();
    for _ in 0..5 {
        driven.do_step(1e-3).unwrap();
        idle.do_step(1e-3).unwrap();
    }
    let before = all_outputs(driven.outputs());
    assert_eq!(before, all_outputs(idle.outputs()), "twins must agree");
    for i in 0..4 {
        driven.set_torque(i, 2.0e4);
    }
    assert_eq!(
        all_outputs(driven.outputs()),
        before,
        "an output changed when only the torque inputs were set (direct feedthrough)"
    );
    driven.do_step(1e-3).unwrap();
    idle.do_step(1e-3).unwrap();
    let (a, b) = (all_outputs(driven.outputs()), all_outputs(idle.outputs()));
    let changed = a.iter().zip(&b).filter(|(x, y)| x != y).count();
    assert!(
        changed > 10,
        "20 kN m per axle must change the outputs after a step ({changed} changed)"
    );
}
