//! The normal-force law option `contact.normal_law` (src/contact/hertz.rs) in the coupled
//! simulation: with the Hertz law every contact's normal force is the one whose Hertz ellipse
//! (from the contact's own curvatures) has the contact's approach; with Zhai's law it is not
//! (the paper's `G(R)` ignores the curvatures). Both laws keep the static equilibrium.
//! Run with `cargo test --release --test normal_law`.

use locotrackwear::contact::hertz;
use locotrackwear::frame::Side;
use locotrackwear::params::{Params, NORMAL_LAW_HERTZ, NORMAL_LAW_KIK_PIOTROWSKI, NORMAL_LAW_ZHAI};
use locotrackwear::simulation::Simulation;
use std::path::PathBuf;

fn resources() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu_build/resources")
}

/// Smooth tangent track without contact damping (the normal force is then the law's alone;
/// the rail's small vibration on flexible track would otherwise add `-c v_n`), run 0.2 s;
/// returns the parameters, the simulation and the total static wheel load of the
/// initialisation over the weight.
fn settled_sim(law: i32, flexible: bool) -> (Params, Simulation, f64) {
    let mut p = Params::default();
    p.layout.radius = 0.0;
    p.layout.superelevation = 0.0;
    p.irregularity.enabled = false;
    p.track.flexible = flexible;
    p.contact.normal_law = law;
    p.contact.normal_damping = 0.0;
    let v = &p.vehicle;
    let weight = v.g * (v.m_c + 2.0 * v.m_t + 4.0 * v.m_w + 4.0 * v.m_m);
    let mut sim = Simulation::new(p.clone(), &resources()).unwrap();
    let total: f64 = sim
        .outputs()
        .wheelset
        .iter()
        .map(|w| w.wheel[0].p + w.wheel[1].p)
        .sum();
    for _ in 0..200 {
        sim.do_step(1e-3).unwrap();
    }
    (p, sim, total / weight)
}

/// Smooth tangent track, 0.2 s settled; returns for every contact of every wheel the ratio of
/// the Hertz approach of its normal force to its penetration, and the total static wheel load
/// of the initialisation over the weight.
fn settled(law: i32, flexible: bool) -> (Vec<f64>, f64) {
    let (p, sim, load) = settled_sim(law, flexible);
    let mut ratios = Vec::new();
    for ws in 0..4 {
        for side in [Side::Left, Side::Right] {
            let wc = sim.wheel_contact(ws, side);
            for c in &wc.contacts[..wc.count] {
                let (ca, cb) = (
                    0.5 * c.point.curv_wheel_long,
                    0.5 * (c.point.curv_wheel_lat + c.point.curv_rail_lat),
                );
                let ell = hertz::ellipse(c.normal, ca, cb, p.contact.e, p.contact.nu);
                ratios.push(ell.approach / c.point.penetration);
            }
        }
    }
    (ratios, load)
}

#[test]
fn hertz_law_gives_each_contact_the_force_of_its_own_ellipse() {
    for flexible in [false, true] {
        let (hertz, load) = settled(NORMAL_LAW_HERTZ, flexible);
        assert!(hertz.len() >= 8, "{hertz:?}");
        for r in &hertz {
            assert!((r - 1.0).abs() < 1e-9, "flexible={flexible}: {hertz:?}");
        }
        assert!(
            (load - 1.0).abs() < 1e-3,
            "flexible={flexible}: load/weight {load}"
        );
        let (zhai, load) = settled(NORMAL_LAW_ZHAI, flexible);
        assert!(
            (load - 1.0).abs() < 1e-3,
            "flexible={flexible}: load/weight {load}"
        );
        // the paper's law differs from the ellipse's own by far more than the tolerance above
        let worst = zhai.iter().fold(0.0f64, |m, r| m.max((r - 1.0).abs()));
        assert!(worst > 0.05, "flexible={flexible}: {zhai:?}");
    }
}

/// Kik-Piotrowski zones: the contacts carry their semi-Hertzian patches' forces (at rest,
/// without damping, exactly on rigid track; the implicit coupling on flexible track scales the
/// force as `delta^1.5` from the searched depth), FASTSIM gets the patch's ellipse, the static
/// equilibrium holds, and the centred S1002 wheel on UIC60 1:40 touches in one connected zone
/// (as CONTACT finds) that spans the tread minimum (s_w = -3.3 mm) and the nearly conformal
/// band near +7.7 mm: the band's minimum, barely above the col between them, hands nearly all
/// of its load to the tread's contact (at least 90 % of the wheel load in one contact), whose
/// load centre lies between the two, at least 2 mm from the tread minimum (a contact of the
/// tread alone would centre on it).
#[test]
fn kik_piotrowski_patch_spans_the_conformal_tread() {
    for flexible in [false, true] {
        let (_, sim, load) = settled_sim(NORMAL_LAW_KIK_PIOTROWSKI, flexible);
        assert!(
            (load - 1.0).abs() < 1e-3,
            "flexible={flexible}: load/weight {load}"
        );
        for ws in 0..4 {
            for side in [Side::Left, Side::Right] {
                let wc = sim.wheel_contact(ws, side);
                assert!(wc.count >= 1, "flexible={flexible} ws {ws}: {wc:?}");
                let total: f64 = wc.contacts[..wc.count].iter().map(|c| c.normal).sum();
                for c in &wc.contacts[..wc.count] {
                    let sh = c.point.semi_hertz;
                    assert!(sh.normal > 0.0 && sh.area > 0.0);
                    let tol = if flexible { 2e-3 } else { 1e-12 };
                    assert!(
                        (c.normal / sh.normal - 1.0).abs() < tol,
                        "{} vs {}",
                        c.normal,
                        sh.normal
                    );
                    let f = (c.normal / sh.normal).cbrt();
                    assert!((c.a / (sh.a * f) - 1.0).abs() < 1e-12);
                    assert!((c.b / (sh.b * f) - 1.0).abs() < 1e-12);
                }
                let main = wc.contacts[..wc.count]
                    .iter()
                    .max_by(|a, b| a.normal.total_cmp(&b.normal))
                    .unwrap();
                assert!(
                    main.normal > 0.9 * total,
                    "ws {ws} {side:?}: {} of {total}",
                    main.normal
                );
                let s = main.point.s_wheel;
                assert!(s > -1.3e-3 && s < 7.7e-3, "ws {ws} {side:?}: centre {s}");
            }
        }
    }
}
