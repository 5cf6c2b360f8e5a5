//! Wheel/rail contact: profiles, online contact-point search, Hertz normal contact,
//! creepages and Kalker's FASTSIM. Physics only; no FFI types.
//!
//! Sign conventions: see [`crate::frame`]. This file holds the types shared by the submodules
//! and by the coupled simulation; each submodule documents its own equations.

pub mod conicity;
pub mod creepage;
pub mod fastsim;
#[cfg(target_arch = "x86_64")]
mod fastsim_avx;
pub mod geometry;
pub mod hertz;
pub mod kalker;
pub mod kik_piotrowski;
pub mod profile;
pub mod spline;

use serde::{Deserialize, Serialize};

/// Most contact points one wheel can have at once (tread, flange root, flange).
pub const MAX_CONTACTS: usize = 3;

/// Pose of a wheelset relative to the track frame (see [`crate::frame`]).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct WheelsetPose {
    /// Lateral displacement of the wheelset centre (m), positive left.
    pub y: f64,
    /// Vertical displacement (m), positive up; 0 = centred wheelset resting on undeformed rails
    /// with zero penetration (nominal profiles).
    pub z: f64,
    /// Roll angle (rad), positive lifts the left wheel.
    pub roll: f64,
    /// Yaw angle (rad) relative to the track frame, positive nose left.
    pub yaw: f64,
}

/// Displacement of one rail's cross-section at a wheel, in the track frame: the motion of the
/// rail's torsion centre plus the rotation about it. Irregularities are added as a rigid
/// shift of the section (dy, dz).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct RailPose {
    /// Lateral displacement (m), positive left.
    pub y: f64,
    /// Vertical displacement (m), positive up.
    pub z: f64,
    /// Roll about the track x axis (rad), positive lifts the left side of the section.
    pub roll: f64,
}

/// One contact point between a wheel and its rail.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct ContactPoint {
    /// Normal elastic compression at the contact (m), > 0 when in contact.
    pub penetration: f64,
    /// Contact angle delta (rad): angle of the contact normal from the track z axis, positive
    /// when the normal force on the wheel points towards the track centre (see `frame`).
    pub angle: f64,
    /// Wheel profile coordinate s_w of the contact (m), from the taping line, + towards flange.
    pub s_wheel: f64,
    /// Rail profile coordinate y_r of the contact (m), from the head axis, + towards gauge face.
    pub s_rail: f64,
    /// Rolling radius at the contact (m) (nominal radius + profile height at s_wheel).
    pub rolling_radius: f64,
    /// Contact point position relative to the wheelset centre, in the track frame (m):
    /// longitudinal (yaw moves it ahead of or behind the axle), lateral, vertical.
    pub x: f64,
    pub y: f64,
    pub z: f64,
    /// Contact point position relative to the rail's torsion centre (displaced rail), track
    /// frame (m): lateral and vertical lever arms for the rail moment and rail velocity.
    pub rail_lever_y: f64,
    pub rail_lever_z: f64,
    /// Principal curvatures (1/m), positive when convex:
    /// wheel along rolling (cos(delta) / rolling_radius), wheel across (profile curvature,
    /// negative in a concave flange root), rail across (profile curvature).
    pub curv_wheel_long: f64,
    pub curv_wheel_lat: f64,
    pub curv_rail_lat: f64,
    /// The Kik-Piotrowski patch at `penetration` (`contact.normal_law` 2 and 3 only; zeros
    /// otherwise): see [`kik_piotrowski`].
    pub semi_hertz: kik_piotrowski::SemiHertzPatch,
}

/// The pressure lobes of one wheel's Kik-Piotrowski zones
/// ([`geometry::WheelRailGeometry::search_with_lobes`]): per basin the normal load of its
/// strips and its load-weighted profile coordinates (m), in `s` order.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PressureLobes {
    pub count: usize,
    pub normal: [f64; geometry::MAX_CANDIDATES],
    pub s_rail: [f64; geometry::MAX_CANDIDATES],
    pub s_wheel: [f64; geometry::MAX_CANDIDATES],
}

/// The contact points of one wheel (fixed capacity, no allocation).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct ContactSet {
    pub count: usize,
    pub points: [ContactPoint; MAX_CONTACTS],
}

impl ContactSet {
    /// The contact points in use.
    pub fn as_slice(&self) -> &[ContactPoint] {
        &self.points[..self.count]
    }

    /// Removes all points.
    pub fn clear(&mut self) {
        self.count = 0;
    }

    /// Adds a point; returns false (and drops it) when full.
    pub fn push(&mut self, p: ContactPoint) -> bool {
        if self.count < MAX_CONTACTS {
            self.points[self.count] = p;
            self.count += 1;
            true
        } else {
            false
        }
    }
}
