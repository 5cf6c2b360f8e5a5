//! Maintenance indicators (`src/wear/maintenance.rs`): the EN 15313 flange dimensions measured
//! on the shipped profiles against a hand measurement of their point tables (linear
//! interpolation of the raw points, no spline), against the published nominal S1002 values, on
//! a synthetic worn (thinned) flange, and the equivalent conicity of the new S1002 pair against
//! the project's EN 15302 computation at the same amplitude.

use locotrackwear::contact::conicity::{equivalent_conicity, rolling_radius_difference};
use locotrackwear::contact::geometry::WheelRailGeometry;
use locotrackwear::contact::profile::{RailProfile, WheelProfile};
use locotrackwear::params::Params;
use locotrackwear::wear::maintenance::{
    flange_dimensions, wheelset_conicity, FlangeDimensions, CONICITY_AMPLITUDE, CONICITY_GRID,
};
use std::path::PathBuf;

fn resource(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("fmu_build/resources")
        .join(name)
}

/// The raw table (m).
fn table(name: &str) -> (Vec<f64>, Vec<f64>) {
    let text = std::fs::read_to_string(resource(name)).unwrap();
    let mut s = Vec::new();
    let mut r = Vec::new();
    for l in text.lines().skip(2) {
        let mut it = l
            .split(',')
            .map(|v| v.trim().parse::<f64>().unwrap() * 1e-3);
        s.push(it.next().unwrap());
        r.push(it.next().unwrap());
    }
    (s, r)
}

/// Flange dimensions by hand: linear interpolation between the points, the crossing nearest the
/// tip on the active face.
fn by_hand(s: &[f64], r: &[f64], flange_back: f64) -> FlangeDimensions {
    let interp = |x: f64| {
        let i = s.windows(2).position(|w| w[0] <= x && x <= w[1]).unwrap();
        r[i] + (r[i + 1] - r[i]) * (x - s[i]) / (s[i + 1] - s[i])
    };
    let r0 = interp(0.0);
    let k = (0..r.len()).max_by(|&a, &b| r[a].total_cmp(&r[b])).unwrap();
    let cross = |level: f64| {
        let mut i = k;
        while r[i - 1] >= level {
            i -= 1;
        }
        s[i - 1] + (level - r[i - 1]) * (s[i] - s[i - 1]) / (r[i] - r[i - 1])
    };
    let (sa, sb) = (cross(r0 + 10e-3), cross(r[k] - 2e-3));
    FlangeDimensions {
        sd: flange_back - sa,
        sh: r[k] - r0,
        qr: sb - sa,
    }
}

fn close(what: &str, got: FlangeDimensions, want: FlangeDimensions, tol: f64) {
    for (n, g, w) in [
        ("Sd", got.sd, want.sd),
        ("Sh", got.sh, want.sh),
        ("qR", got.qr, want.qr),
    ] {
        println!(
            "{what} {n}: {:.3} mm (reference {:.3} mm)",
            g * 1e3,
            w * 1e3
        );
        assert!((g - w).abs() < tol, "{what} {n}: {g} vs {w}");
    }
}

#[test]
fn flange_dimensions_of_the_new_profiles_match_a_hand_measurement() {
    for name in ["S1002_wheel.csv", "LMA_wheel.csv"] {
        let w = WheelProfile::from_csv_file(&resource(name)).unwrap();
        let (s, r) = table(name);
        let hand = by_hand(&s, &r, w.flange_back());
        close(name, flange_dimensions(&w), hand, 0.1e-3);
    }
    // EN 13715 nominal S1002 (flange thickness 32.5 mm): Sd 32.5, Sh 28, qR 10.8 mm
    let w = WheelProfile::from_csv_file(&resource("S1002_wheel.csv")).unwrap();
    let nominal = FlangeDimensions {
        sd: 32.5e-3,
        sh: 28.0e-3,
        qr: 10.8e-3,
    };
    close("S1002 nominal", flange_dimensions(&w), nominal, 0.15e-3);
}

#[test]
fn a_thinned_flange_reads_thinner_by_the_thinning() {
    // synthetic wear: the flange (s >= 30 mm up to 1 mm past the tip) moved towards the flange
    // back by d, blended over 10 mm on the tread side and 2 mm on the back side
    let new = WheelProfile::from_csv_file(&resource("S1002_wheel.csv")).unwrap();
    let (s, r) = new.points();
    let (s_tip, _) = new.flange_tip();
    let d = 1.5e-3;
    let weight = |x: f64| {
        if x < 20e-3 {
            0.0
        } else if x < 30e-3 {
            (x - 20e-3) / 10e-3
        } else if x < s_tip + 1e-3 {
            1.0
        } else {
            (1.0 - (x - s_tip - 1e-3) / 2e-3).max(0.0)
        }
    };
    let sw: Vec<f64> = s.iter().map(|&x| x + d * weight(x)).collect();
    let worn = WheelProfile::from_points_with_flange_back(&sw, r, new.flange_back()).unwrap();
    let (a, b) = (flange_dimensions(&new), flange_dimensions(&worn));
    close(
        "worn vs hand",
        b,
        by_hand(&sw, r, new.flange_back()),
        0.05e-3,
    );
    let expected = FlangeDimensions {
        sd: a.sd - d,
        sh: a.sh,
        qr: a.qr,
    };
    close("worn vs new - d", b, expected, 0.02e-3);
}

/// The default wheel profile (new S1002) and the contact geometry on the default rail.
fn new_profile_and_geometry() -> (WheelProfile, WheelRailGeometry) {
    let p = Params::default();
    let w = WheelProfile::from_csv_file(&resource(&p.contact.wheel_profile)).unwrap();
    let rail = RailProfile::from_csv_file(&resource(&p.contact.rail_profile)).unwrap();
    let g = WheelRailGeometry::new(rail, &w, &p.contact, &p.track, p.vehicle.r0).unwrap();
    (w, g)
}

/// The conicity from each wheel's own rolling-radius table (`rolling_radii`, what the
/// simulation caches per wheel) is bit for bit the EN 15302 method on the pair's
/// rolling-radius-difference table, for the new pair and for a pair with one worn tread.
#[test]
fn conicity_from_the_wheels_own_tables_is_the_pair_table_bit_for_bit() {
    let (new, g) = new_profile_and_geometry();
    // a tread hollow of 0.2 mm (Gaussian, 8 mm wide) at s_w = 2 mm on one wheel
    let (s, r) = new.points();
    let worn_r: Vec<f64> = s
        .iter()
        .zip(r)
        .map(|(&si, &ri)| ri - 0.2e-3 * (-((si - 2e-3) / 4e-3).powi(2)).exp())
        .collect();
    let worn = WheelProfile::from_points(s, &worn_r).unwrap();
    let mut values = Vec::new();
    for (l, r) in [(&new, &new), (&new, &worn), (&worn, &new)] {
        let ys: Vec<f64> = (-16..=16).map(|i| i as f64 * CONICITY_GRID).collect();
        let dr: Vec<f64> = ys
            .iter()
            .map(|&y| rolling_radius_difference(&g, l, r, y))
            .collect();
        let pair = equivalent_conicity(&ys, &dr, CONICITY_AMPLITUDE);
        let own = wheelset_conicity(&g, l, r);
        assert!(pair.is_finite(), "{pair}");
        assert_eq!(own.to_bits(), pair.to_bits(), "{own} vs {pair}");
        values.push(own);
    }
    // the worn tread changes the conicity (the test compares different tables)
    assert!((values[1] - values[0]).abs() > 1e-3, "{values:?}");
}

#[test]
fn conicity_of_the_new_pair_is_the_en15302_value_at_3_mm() {
    let (w, g) = new_profile_and_geometry();
    let c = wheelset_conicity(&g, &w, &w);
    // reference: the same method on a 0.1 mm table
    let ys: Vec<f64> = (-80..=80).map(|i| i as f64 * 1e-4).collect();
    let dr: Vec<f64> = ys
        .iter()
        .map(|&y| rolling_radius_difference(&g, &w, &w, y))
        .collect();
    let fine = equivalent_conicity(&ys, &dr, 3e-3);
    println!("equivalent conicity at 3 mm: {c:.4} (0.1 mm table {fine:.4})");
    assert!(c > 0.02 && c < 0.6, "{c}");
    assert!((c - fine).abs() < 0.02 * fine, "{c} vs {fine}");
}

/// The FMU's outputs follow the worn profiles: on a short R300 curve on rigid track with a
/// large mileage factor, the leading outer wheel's flange wears (its Sd output drops), every
/// output equals the measurement of the wheel's current profile, and the conicity output is
/// the pair's current conicity.
#[test]
fn outputs_follow_the_worn_profiles() {
    use locotrackwear::frame::Side;
    use locotrackwear::simulation::Simulation;
    let mut p = Params::default();
    p.track.flexible = false;
    p.irregularity.enabled = false;
    p.layout.tangent_in = 2.0;
    p.layout.transition_in = 10.0;
    p.layout.circular = 100.0;
    p.wear.mileage_factor = 3000.0;
    let res = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu_build/resources");
    let mut sim = Simulation::new(p.clone(), &res).unwrap();
    let sd0 = sim.outputs().wheelset[0].wheel[0].flange_thickness;
    assert!((sd0 - 32.5e-3).abs() < 0.15e-3, "new Sd {sd0}");
    for _ in 0..2500 {
        sim.do_step(1e-3).unwrap();
    }
    // the conicity is computed when it is read
    sim.refresh_indicators();
    let o = sim.outputs();
    // the curve turns right (direction +1: left rail outer): leading outer wheel = 1 left
    let outer = &o.wheelset[0].wheel[0];
    println!(
        "after {} revolutions: Sd {:.4} mm (new {:.4}), qR {:.4} mm, wear area {:.3} mm2",
        sim.revolutions()[0],
        outer.flange_thickness * 1e3,
        sd0 * 1e3,
        outer.flange_slope * 1e3,
        outer.wear_area * 1e6
    );
    assert!(outer.wear_area > 0.0);
    assert!(
        outer.flange_thickness < sd0 - 1e-6,
        "flange wear must thin the flange"
    );
    for w in 0..4 {
        for (k, side) in [Side::Left, Side::Right].into_iter().enumerate() {
            let m = flange_dimensions(sim.wheel_profile(w, side));
            let out = &o.wheelset[w].wheel[k];
            assert_eq!(out.flange_thickness, m.sd);
            assert_eq!(out.flange_height, m.sh);
            assert_eq!(out.flange_slope, m.qr);
        }
    }
    let rail = RailProfile::from_csv_file(&resource(&p.contact.rail_profile)).unwrap();
    let nominal = WheelProfile::from_csv_file(&resource(&p.contact.wheel_profile)).unwrap();
    let g = WheelRailGeometry::new(rail, &nominal, &p.contact, &p.track, p.vehicle.r0).unwrap();
    let c = wheelset_conicity(
        &g,
        sim.wheel_profile(0, Side::Left),
        sim.wheel_profile(0, Side::Right),
    );
    assert_eq!(o.wheelset[0].equivalent_conicity, c);
}
