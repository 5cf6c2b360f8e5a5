//! The Kik-Piotrowski zones of the contact search (`contact.normal_law = 2`, the default) in
//! the Hertz limit: a wheel and a rail whose cross-sections are circular arcs touch in a
//! paraboloid gap, where Hertz's theory is exact. Through the model's own search (scan, zone,
//! strips, basin, patch), at a given penetration, the zone's normal force and patch area are
//! compared with the Hertz ellipse of the contact's own curvatures at that approach.
//!
//! Reference: Hertz, `N = (delta / G)^1.5` with `G` from the relative curvatures
//! (`hertz::hertz_g`) and the ellipse area `pi a b` at that force. Tolerances: Piotrowski and
//! Kik's virtual penetration `eps = 0.55` (> 1/2) widens the patch of a Hertzian contact;
//! their method gives a few per cent more force and 10-20 % more area than Hertz (the strip
//! formula alone, `kik_piotrowski` unit test `ellipses_near_hertz_with_the_published_eps`:
//! force +2.9 .. +4.9 %, area +10 .. +16 %). The zones must stay within 6 % in force and
//! within 0 .. +20 % in area, the same bounds, with 20 strips instead of 200 and the gap
//! sampled from the profiles; and their area within 1 % of the method's own closed form on a
//! paraboloid, `pi eps delta / sqrt(A B)`.
//!
//! Measured (B/A 0.52 .. 2.71, 30 and 80 um): force +4.9 .. +5.4 % against Hertz, area
//! +10.6 .. +11.9 % against Hertz and +0.2 .. +0.4 % against the closed form.
//! The arcs are coned 1:40 like the rail's inclination so that the contact sits on the crown
//! (without the cone a concave wheel on the crowned rail touches 26 mm off the crown, at the
//! end of the test rail's arc).

use locotrackwear::contact::geometry::WheelRailGeometry;
use locotrackwear::contact::hertz;
use locotrackwear::contact::kik_piotrowski::EPSILON;
use locotrackwear::contact::profile::{RailProfile, WheelProfile};
use locotrackwear::contact::{ContactSet, RailPose, WheelsetPose};
use locotrackwear::frame::Side;
use locotrackwear::params::{
    ContactParams, TrackParams, NORMAL_LAW_KIK_PIOTROWSKI, NORMAL_LAW_ZONE_STRIPS,
};
use std::f64::consts::PI;

/// Circular arc `z(y)` of radius `r` (m; > 0 convex, bulging towards the other body, < 0
/// concave), 0 at `y = 0`, sampled every 0.1 mm on `[-half, half]`.
fn arc(r: f64, half: f64) -> (Vec<f64>, Vec<f64>) {
    let n = (2.0 * half / 1e-4).round() as usize;
    let y: Vec<f64> = (0..=n).map(|i| -half + i as f64 * 1e-4).collect();
    let z = y
        .iter()
        .map(|&y| {
            let d = r.abs() - (r * r - y * y).sqrt();
            if r > 0.0 {
                -d
            } else {
                d
            }
        })
        .collect();
    (y, z)
}

/// The zone contacts of the left wheel at `depth` below touching, centred wheelset.
fn zone_contact(rail_r: f64, wheel_r: f64, depth: f64) -> (ContactSet, ContactParams) {
    zone_contact_with(NORMAL_LAW_KIK_PIOTROWSKI, rail_r, wheel_r, depth)
}

/// [`zone_contact`] with the normal-force law `law` (2 or 3).
fn zone_contact_with(
    law: i32,
    rail_r: f64,
    wheel_r: f64,
    depth: f64,
) -> (ContactSet, ContactParams) {
    // the crown arc over +-30 mm and steep sides down to 40 mm below the crown (the gauge
    // face the geometry places the rail by, far from the contact)
    let (mut y, mut z) = arc(rail_r, 0.030);
    let (z_end, n) = (z[0], 40);
    for i in 1..=n {
        let t = i as f64 / n as f64;
        y.insert(0, -0.030 - 0.006 * t);
        z.insert(0, z_end + (-0.040 - z_end) * t);
        y.push(0.030 + 0.006 * t);
        z.push(z_end + (-0.040 - z_end) * t);
    }
    let rail = RailProfile::from_points(&y, &z).expect("rail arc");
    // the wheel's radius offset: a convex cross-section loses radius away from s = 0; coned
    // 1:40 like the rail's inclination, so that the contact sits on the crown near s = 0
    let (s, mut r) = arc(wheel_r, 0.045);
    for (r, s) in r.iter_mut().zip(&s) {
        *r += s / 40.0;
    }
    let wheel = WheelProfile::from_points_with_flange_back(&s, &r, 0.070).expect("wheel arc");
    let cp = ContactParams {
        normal_law: law,
        ..ContactParams::default()
    };
    let g = WheelRailGeometry::new(rail, &wheel, &cp, &TrackParams::default(), 0.625)
        .expect("geometry");
    let ws = WheelsetPose::default();
    let (_, dz) = g
        .rigid_contact(Side::Left, &wheel, &ws, &RailPose::default())
        .expect("touching");
    let mut out = ContactSet::default();
    let ws = WheelsetPose {
        z: dz - depth,
        ..ws
    };
    g.search(Side::Left, &wheel, &ws, &RailPose::default(), &mut out);
    (out, cp)
}

#[test]
fn zones_reproduce_hertz_on_circular_profiles() {
    // rail crown 0.3 m; wheel cross-section from concave to convex: lateral over rolling
    // relative curvature B / A from about 0.4 to 2 (A = cos(delta) / (2 R_roll))
    for wheel_r in [-0.4, -1.0, 1e3, 1.0] {
        for depth in [3e-5, 8e-5] {
            let (set, p) = zone_contact(0.3, wheel_r, depth);
            assert_eq!(set.count, 1, "wheel {wheel_r} m, {depth} m: one contact");
            let c = &set.points[0];
            let (ca, cb) = (
                0.5 * c.curv_wheel_long,
                0.5 * (c.curv_wheel_lat + c.curv_rail_lat),
            );
            // on the crown, within both arcs, with their curvatures
            assert!(
                c.s_wheel.abs() < 0.01 && c.s_rail.abs() < 0.01,
                "off the crown"
            );
            assert!(
                (c.curv_rail_lat - 1.0 / 0.3).abs() < 0.02 / 0.3,
                "rail {}",
                c.curv_rail_lat
            );
            assert!(
                (c.curv_wheel_lat - 1.0 / wheel_r).abs() < 0.02 * (1.0 / wheel_r).abs() + 1e-3,
                "wheel {} against {}",
                c.curv_wheel_lat,
                1.0 / wheel_r
            );
            let n_h = hertz::normal_force(c.penetration, hertz::hertz_g(ca, cb, p.e, p.nu));
            let ell = hertz::ellipse(n_h, ca, cb, p.e, p.nu);
            let kp = &c.semi_hertz;
            // Kik-Piotrowski's own closed form on a paraboloid gap: strips of half-length
            // sqrt((eps delta - B y^2) / A) give the area pi eps delta / sqrt(A B)
            let area_kp = PI * EPSILON * c.penetration / (ca * cb).sqrt();
            let err_n = kp.normal / n_h - 1.0;
            let err_area = kp.area / (PI * ell.a * ell.b) - 1.0;
            let err_kp = kp.area / area_kp - 1.0;
            println!(
                "wheel {wheel_r:7.1} m, B/A {:.2}, {:.0} um: N {:.0} against Hertz {n_h:.0} \
                 ({:+.2} %), area {:+.2} % against Hertz, {:+.2} % against Kik-Piotrowski's \
                 closed form",
                cb / ca,
                c.penetration * 1e6,
                kp.normal,
                err_n * 100.0,
                err_area * 100.0,
                err_kp * 100.0,
            );
            assert!(err_kp.abs() < 0.01, "area against the closed form {err_kp}");
            assert!(err_n.abs() < 0.06, "force {err_n}");
            assert!(err_area > 0.0 && err_area < 0.2, "area {err_area}");
        }
    }
}

/// Strip collocation (`contact.normal_law = 3`) in the Hertz limit: every strip's amplitude
/// from the elastic approach at its centre. On a paraboloid gap Hertz's pressure satisfies
/// that condition at every point, so with `eps = 1/2` the collocation would return Hertz's
/// pressure on Hertz's patch; with the zones' `eps = 0.55` the patch is wider and its edge
/// strips are unloaded or lightly loaded. Checked: the force within 5 % of Hertz at the same
/// approach (the collocation meets the approach of each strip, not only of the deepest
/// point). Measured: +0.9 .. +4.4 % (one amplitude per zone: +4.9 .. +5.4 %).
#[test]
fn strip_collocation_reproduces_hertz_on_circular_profiles() {
    for wheel_r in [-0.4, -1.0, 1e3, 1.0] {
        for depth in [3e-5, 8e-5] {
            let (set, p) = zone_contact_with(NORMAL_LAW_ZONE_STRIPS, 0.3, wheel_r, depth);
            assert_eq!(set.count, 1, "wheel {wheel_r} m, {depth} m: one contact");
            let c = &set.points[0];
            let (ca, cb) = (
                0.5 * c.curv_wheel_long,
                0.5 * (c.curv_wheel_lat + c.curv_rail_lat),
            );
            let n_h = hertz::normal_force(c.penetration, hertz::hertz_g(ca, cb, p.e, p.nu));
            let (kp_set, _) = zone_contact(0.3, wheel_r, depth);
            let n_kp = kp_set.points[0].semi_hertz.normal;
            let err = c.semi_hertz.normal / n_h - 1.0;
            println!(
                "wheel {wheel_r:7.1} m, B/A {:.2}, {:.0} um: collocation {:.0} N, Hertz {n_h:.0} N \
                 ({:+.2} %), one amplitude per zone {n_kp:.0} N ({:+.2} %)",
                cb / ca,
                c.penetration * 1e6,
                c.semi_hertz.normal,
                err * 100.0,
                (n_kp / n_h - 1.0) * 100.0
            );
            assert!(err.abs() < 0.05, "collocation against Hertz {err}");
        }
    }
}
