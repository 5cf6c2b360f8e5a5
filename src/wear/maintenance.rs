//! Maintenance indicators of the current (worn) wheel profiles: the EN 15313 flange dimensions
//! of each wheel and the equivalent conicity of each wheelset (`docs/wear.md`).
//!
//! # Flange dimensions (EN 15313 measuring points)
//! On the profile `r(s_w)` (radius minus nominal radius, `s_w` from the taping line towards the
//! flange, [`crate::contact::profile`]), with the tread datum `r_0 = r(0)` (the measuring circle
//! on the taping line) and the flange back `s_fb` ([`WheelProfile::flange_back`], the inner face
//! of the wheel, 70 mm from the taping line for S1002 and LMA):
//! - flange height `Sh = r_tip - r_0`, `r_tip` the largest radius (flange tip);
//! - flange thickness `Sd = s_fb - s_A`, `s_A` the point of the flange's active face (between the
//!   taping line and the tip) at `r_0 + 10 mm`;
//! - flange slope `qR = s_B - s_A`, `s_B` the point of the active face 2 mm below the tip,
//!   `r_tip - 2 mm`.
//!
//! Each point is the crossing of the level nearest the tip on the active face: scanned from
//! the tip towards the taping line in 0.1 mm steps, then refined by bisection to 1e-9 m. New
//! S1002: Sd 32.5 mm, Sh 28 mm, qR 10.8 mm (EN 13715 nominal values; the tests measure the
//! shipped tables independently). A worn flange shows a smaller Sd and qR (the active face
//! moves towards the flange back and steepens); EN 15313 gives the limits (for example
//! Sd >= 22 mm, qR >= 6.5 mm for most vehicles) and this module only measures.
//!
//! # Equivalent conicity
//! `tan gamma_e` of the wheelset's current left and right profiles on the undisplaced rails, for
//! the amplitude [`CONICITY_AMPLITUDE`] (3 mm, the value EN 15302 and the network statements
//! quote), by the EN 15302 Annex B method of [`crate::contact::conicity`] on the rolling-radius
//! difference tabulated every [`CONICITY_GRID`] (0.5 mm) over +-[`CONICITY_SPAN`] (8 mm, room
//! for the asymmetric motion of a worn pair). The difference is that of the two wheels' own
//! rolling radii, each from its rigid contact alone ([`rolling_radii`]), so a wheel's table is
//! recomputed only when its own profile changes.

use crate::contact::conicity::equivalent_conicity;
use crate::contact::geometry::WheelRailGeometry;
use crate::contact::profile::WheelProfile;
use crate::contact::{RailPose, WheelsetPose};
use crate::frame::Side;
use serde::{Deserialize, Serialize};

/// Height of the flange-thickness measuring point above the tread datum (m).
pub const SD_HEIGHT: f64 = 10e-3;
/// Depth of the qR measuring point below the flange tip (m).
pub const QR_DEPTH: f64 = 2e-3;
/// Amplitude of the equivalent conicity (m).
pub const CONICITY_AMPLITUDE: f64 = 3e-3;
/// Spacing of the rolling-radius-difference table of the conicity (m).
pub const CONICITY_GRID: f64 = 0.5e-3;
/// Half span of that table (m).
pub const CONICITY_SPAN: f64 = 8e-3;
/// Number of lateral positions of that table (`2 CONICITY_SPAN / CONICITY_GRID + 1`).
pub const CONICITY_POINTS: usize = 33;

/// EN 15313 flange dimensions of one wheel (m); NaN where the profile has no such point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FlangeDimensions {
    /// Flange thickness Sd.
    pub sd: f64,
    /// Flange height Sh.
    pub sh: f64,
    /// Flange slope qR.
    pub qr: f64,
}

impl Default for FlangeDimensions {
    fn default() -> Self {
        Self {
            sd: f64::NAN,
            sh: f64::NAN,
            qr: f64::NAN,
        }
    }
}

/// The point `s` of the active flange face, between the taping line and the tip `s_tip`, where
/// `r(s) = level`, nearest the tip (module doc); `None` if the face does not reach `level`.
fn active_face_crossing(w: &WheelProfile, s_tip: f64, level: f64) -> Option<f64> {
    let step = 1e-4;
    let mut hi = s_tip;
    if w.height(hi) < level {
        return None;
    }
    let s_min = w.range().0.max(0.0);
    loop {
        let lo = (hi - step).max(s_min);
        if w.height(lo) < level {
            // bracketed: r(lo) < level <= r(hi)
            let (mut a, mut b) = (lo, hi);
            while b - a > 1e-9 {
                let m = 0.5 * (a + b);
                if w.height(m) < level {
                    a = m;
                } else {
                    b = m;
                }
            }
            return Some(0.5 * (a + b));
        }
        if lo <= s_min {
            return None;
        }
        hi = lo;
    }
}

/// EN 15313 flange dimensions of `w` (module doc).
pub fn flange_dimensions(w: &WheelProfile) -> FlangeDimensions {
    let (lo, hi) = w.range();
    if !(lo <= 0.0 && hi > 0.0) {
        return FlangeDimensions::default();
    }
    let (s_tip, r_tip) = w.flange_tip();
    let r0 = w.height(0.0);
    let sh = r_tip - r0;
    let s_a = active_face_crossing(w, s_tip, r0 + SD_HEIGHT);
    let s_b = active_face_crossing(w, s_tip, r_tip - QR_DEPTH);
    FlangeDimensions {
        sd: s_a.map_or(f64::NAN, |s| w.flange_back() - s),
        sh,
        qr: match (s_a, s_b) {
            (Some(a), Some(b)) => b - a,
            _ => f64::NAN,
        },
    }
}

/// Lateral wheelset displacement of position `k` of the conicity's table (m).
fn conicity_y(k: usize) -> f64 {
    let n = (CONICITY_POINTS / 2) as i32;
    (k as i32 - n) as f64 * CONICITY_GRID
}

/// Rolling radius (m) of the `side` wheel with profile `profile` at each lateral position of
/// the conicity's table, into `out` (`CONICITY_POINTS` values): its rigid contact on the
/// undisplaced rail of `geom` with the wheelset displaced by `y` (positive left); NaN where the
/// wheel does not face its rail.
pub fn rolling_radii(
    geom: &WheelRailGeometry,
    side: Side,
    profile: &WheelProfile,
    out: &mut [f64],
) {
    for (k, r) in out.iter_mut().enumerate().take(CONICITY_POINTS) {
        let ws = WheelsetPose {
            y: conicity_y(k),
            ..Default::default()
        };
        *r = geom
            .rigid_contact(side, profile, &ws, &RailPose::default())
            .map_or(f64::NAN, |(c, _)| c.rolling_radius);
    }
}

/// Equivalent conicity of a wheel pair from the two wheels' rolling-radius tables
/// ([`rolling_radii`], left and right); NaN where the motion leaves the table or a wheel does
/// not face its rail.
pub fn conicity_of_radii(left: &[f64], right: &[f64]) -> f64 {
    let mut y = [0.0; CONICITY_POINTS];
    let mut dr = [f64::NAN; CONICITY_POINTS];
    for k in 0..CONICITY_POINTS {
        y[k] = conicity_y(k);
        if let (Some(l), Some(r)) = (left.get(k), right.get(k)) {
            dr[k] = l - r;
        }
    }
    equivalent_conicity(&y, &dr, CONICITY_AMPLITUDE)
}

/// Equivalent conicity of the wheel pair `left`, `right` on the undisplaced rails of `geom`
/// (module doc); NaN where the motion leaves the table or a wheel does not face its rail.
pub fn wheelset_conicity(
    geom: &WheelRailGeometry,
    left: &WheelProfile,
    right: &WheelProfile,
) -> f64 {
    let mut l = [0.0; CONICITY_POINTS];
    let mut r = [0.0; CONICITY_POINTS];
    rolling_radii(geom, Side::Left, left, &mut l);
    rolling_radii(geom, Side::Right, right, &mut r);
    conicity_of_radii(&l, &r)
}
