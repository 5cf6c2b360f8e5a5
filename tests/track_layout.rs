//! Track layout acceptance tests (`docs/track.md`, "Track layout"): values on each
//! segment against the closed forms, continuity at the joints, heading over the arc, table
//! layout equal to the parametric one, malformed tables rejected.

use locotrackwear::params::LayoutParams;
use locotrackwear::track::layout::{Layout, LayoutPoint};

/// Round-off tolerance for values that must agree exactly up to a few ulps.
const ROUND_OFF: f64 = 1e-12;

fn r300() -> LayoutParams {
    LayoutParams::default() // R300: 50 / 80 / 800 / 80 / 80 m, h = 0.142 m, direction +1
}

#[test]
fn values_on_each_segment() {
    let p = r300();
    let l = Layout::new(&p).unwrap();
    let r = 300.0;
    let h = 0.142;
    let theta0 = (h / 1.5f64).asin();
    // Tangent in.
    for s in [0.0, 10.0, 49.999] {
        let q = l.at(s);
        assert_eq!(q.kappa, 0.0);
        assert_eq!(q.cant, 0.0);
        assert_eq!(q.theta, 0.0);
    }
    // Mid entry transition (s = 90 m): half curvature, half cant, constant rates.
    let q = l.at(90.0);
    assert!((q.kappa - (-0.5 / r)).abs() < ROUND_OFF, "{q:?}");
    assert!((q.cant - 0.5 * h).abs() < ROUND_OFF);
    assert!((q.theta - (0.5 * h / 1.5f64).asin()).abs() < ROUND_OFF);
    assert!((q.dkappa_ds - (-1.0 / (r * 80.0))).abs() < ROUND_OFF);
    let dtheta_ref = (h / 80.0) / (1.5 * (1.0 - (0.5 * h / 1.5f64).powi(2)).sqrt());
    assert!((q.dtheta_ds - dtheta_ref).abs() < ROUND_OFF);
    // Clothoid heading at mid transition: integral of kappa0 s/L = kappa0 (L/2)^2 / (2 L).
    assert!((q.heading - (-1.0 / r) * 40.0 * 40.0 / (2.0 * 80.0)).abs() < ROUND_OFF);
    // Arc: -1/R (direction +1, curve to the right) and asin(0.142 / 1.5), zero rates.
    for s in [130.0, 500.0, 929.999] {
        let q = l.at(s);
        assert!((q.kappa + 1.0 / r).abs() < ROUND_OFF, "s {s}: {q:?}");
        assert!((q.cant - h).abs() < ROUND_OFF);
        assert!((q.theta - theta0).abs() < ROUND_OFF);
        assert!(q.theta > 0.0, "left rail is outer and higher");
        assert_eq!(q.dkappa_ds, 0.0);
        assert_eq!(q.dtheta_ds, 0.0);
    }
    // Mid exit transition (s = 970 m).
    let q = l.at(970.0);
    assert!((q.kappa + 0.5 / r).abs() < ROUND_OFF);
    assert!((q.cant - 0.5 * h).abs() < ROUND_OFF);
    assert!((q.dkappa_ds - 1.0 / (r * 80.0)).abs() < ROUND_OFF);
    // Exit tangent and beyond the end.
    for s in [1010.0, 1090.0, 1500.0] {
        let q = l.at(s);
        assert!(
            q.kappa.abs() < ROUND_OFF && q.cant.abs() < ROUND_OFF,
            "{q:?}"
        );
    }
    assert_eq!(l.length(), 1090.0);
    // Before the start: the start values.
    assert_eq!(l.at(-5.0), l.at(0.0));
}

#[test]
fn direction_minus_one_mirrors() {
    let p = r300();
    let q = LayoutParams {
        direction: -1,
        ..r300()
    };
    let a = Layout::new(&p).unwrap();
    let b = Layout::new(&q).unwrap();
    for s in [20.0, 90.0, 400.0, 970.0] {
        let pa = a.at(s);
        let pb = b.at(s);
        assert_eq!(pa.kappa, -pb.kappa);
        assert_eq!(pa.cant, -pb.cant);
        assert_eq!(pa.theta, -pb.theta);
        assert_eq!(pa.heading, -pb.heading);
    }
    assert!(b.at(400.0).kappa > 0.0, "direction -1 turns left");
}

/// Continuity: across each joint, the jump of kappa, cant, theta and heading over a step of
/// 1e-9 m is bounded by (max rate) * 1e-9 plus round-off; heading also checked continuous.
#[test]
fn continuous_at_joints() {
    let l = Layout::new(&r300()).unwrap();
    let eps = 1e-9;
    let max_dk = 1.0 / (300.0 * 80.0);
    let max_dh = 0.142 / 80.0;
    for s in [50.0, 130.0, 930.0, 1010.0] {
        let a = l.at(s - eps);
        let b = l.at(s + eps);
        let c = l.at(s);
        for (x, y) in [(a, b), (a, c), (c, b)] {
            assert!(
                (x.kappa - y.kappa).abs() <= 2.0 * eps * max_dk + ROUND_OFF,
                "s {s}"
            );
            assert!(
                (x.cant - y.cant).abs() <= 2.0 * eps * max_dh + ROUND_OFF,
                "s {s}"
            );
            assert!(
                (x.theta - y.theta).abs() <= 2.0 * eps * max_dh + ROUND_OFF,
                "s {s}"
            );
            assert!((x.heading - y.heading).abs() <= 2.0 * eps / 300.0 + ROUND_OFF);
        }
    }
    // A dense scan: no jump anywhere larger than the rate bound times the step.
    let ds = 0.01;
    let mut prev = l.at(-1.0);
    let mut s = -1.0 + ds;
    while s < 1100.0 {
        let q = l.at(s);
        assert!((q.kappa - prev.kappa).abs() <= ds * max_dk * (1.0 + 1e-9) + ROUND_OFF);
        assert!((q.cant - prev.cant).abs() <= ds * max_dh * (1.0 + 1e-9) + ROUND_OFF);
        assert!((q.heading - prev.heading).abs() <= ds / 300.0 * (1.0 + 1e-9) + ROUND_OFF);
        prev = q;
        s += ds;
    }
}

/// Heading change over the arc = arc length / R; over each transition = L / (2 R); the
/// derivative of the heading equals kappa (finite difference, O(ds^2) error).
#[test]
fn heading_is_integral_of_curvature() {
    let l = Layout::new(&r300()).unwrap();
    let r = 300.0;
    let d_arc = l.at(930.0).heading - l.at(130.0).heading;
    assert!(
        (d_arc - (-800.0 / r)).abs() < 1e-12,
        "arc heading change {d_arc}"
    );
    let d_tr = l.at(130.0).heading - l.at(50.0).heading;
    assert!((d_tr - (-80.0 / (2.0 * r))).abs() < 1e-12);
    let total = l.at(1090.0).heading;
    assert!((total - (-(800.0 + 80.0) / r)).abs() < 1e-12);
    let ds = 1e-3;
    for s in [20.0, 77.7, 300.0, 955.5] {
        let dh = (l.at(s + ds).heading - l.at(s - ds).heading) / (2.0 * ds);
        // Central difference of a piecewise quadratic: exact up to round-off of ~1e-13 / ds.
        assert!(
            (dh - l.at(s).kappa).abs() < 1e-9,
            "s {s}: {dh} vs {}",
            l.at(s).kappa
        );
    }
}

#[test]
fn straight_track_when_radius_zero() {
    let p = LayoutParams {
        radius: 0.0,
        ..r300()
    };
    let l = Layout::new(&p).unwrap();
    for s in (0..110).map(|i| i as f64 * 10.0) {
        assert_eq!(l.at(s), LayoutPoint::default());
    }
}

/// Writing the parametric layout as a table (its knots, plus comments and a header) and
/// reading it back gives the same layout at every point.
#[test]
fn table_equals_parametric() {
    let l = Layout::new(&r300()).unwrap();
    let mut text = String::from("# distance_m,curvature_1_per_m,cant_m\n# R300 study case\n\n");
    for (s, k, h) in l.knots() {
        text.push_str(&format!("{s:e}, {k:e}, {h:e}  # knot\n"));
    }
    let t = Layout::from_table(&text).unwrap();
    assert_eq!(t.length(), l.length());
    let mut s = -2.0;
    while s < 1095.0 {
        let a = l.at(s);
        let b = t.at(s);
        for (x, y) in [
            (a.kappa, b.kappa),
            (a.dkappa_ds, b.dkappa_ds),
            (a.cant, b.cant),
            (a.theta, b.theta),
            (a.dtheta_ds, b.dtheta_ds),
            (a.heading, b.heading),
        ] {
            assert!((x - y).abs() <= ROUND_OFF, "s {s}: {a:?} vs {b:?}");
        }
        s += 0.37;
    }
    // A hand-written table with a denser sampling of the same layout also matches (the
    // layout is piecewise linear, so extra collinear rows change nothing).
    let mut dense = String::new();
    for i in 0..=1090 {
        let s = i as f64;
        let q = l.at(s);
        dense.push_str(&format!("{s},{:e},{:e}\n", q.kappa, q.cant));
    }
    let d = Layout::from_table(&dense).unwrap();
    for s in [25.0, 90.5, 500.25, 970.75, 1050.0] {
        assert!((d.at(s).kappa - l.at(s).kappa).abs() < 1e-12);
        assert!((d.at(s).cant - l.at(s).cant).abs() < 1e-12);
        assert!((d.at(s).heading - l.at(s).heading).abs() < 1e-9);
    }
}

#[test]
fn malformed_tables_rejected() {
    let bad = [
        ("", "empty"),
        ("# only a comment\n", "no rows"),
        ("0,0,0\n", "one row"),
        ("0,0,0\n10,0\n", "two fields"),
        ("0,0,0\n10,0,0,1\n", "four fields"),
        ("0,0,0\n10,abc,0\n", "not a number"),
        ("0,0,0\n10,NaN,0\n", "NaN"),
        ("0,0,0\n10,inf,0\n", "inf"),
        ("0,0,0\n10,0,0\n5,0,0\n", "decreasing distance"),
        ("-1,0,0\n10,0,0\n", "negative distance"),
        ("0,0,0\n10,0,1.6\n", "cant beyond 1.5 m"),
        ("5,0,0\n5,0.001,0\n", "zero length"),
        (
            "distance,curvature,cant\n0,0,0\n10,0,0\n",
            "header without #",
        ),
    ];
    for (text, what) in bad {
        let r = Layout::from_table(text);
        assert!(r.is_err(), "{what}: accepted");
        assert!(!r.unwrap_err().is_empty());
    }
    // A step in curvature (two rows at the same distance) is accepted.
    let step = Layout::from_table("0,0,0\n10,0,0\n10,-0.001,0.05\n20,-0.001,0.05\n").unwrap();
    assert_eq!(step.at(9.0).kappa, 0.0);
    assert_eq!(step.at(11.0).kappa, -0.001);
}

/// The FMU saves its state with bincode: a round trip restores an identical layout.
#[test]
fn bincode_round_trip() {
    let l = Layout::new(&r300()).unwrap();
    let bytes = bincode::serialize(&l).unwrap();
    let back: Layout = bincode::deserialize(&bytes).unwrap();
    assert_eq!(l, back);
    assert_eq!(l.at(512.3), back.at(512.3));
}
