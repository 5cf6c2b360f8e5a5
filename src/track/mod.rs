//! Track: flexible ballasted track (modal Timoshenko rails, sleepers, ballast) in a tracking
//! window, rigid track, track layout and random irregularities. Physics only; no FFI types.
//!
//! Sign conventions: see [`crate::frame`]. This file holds the types shared by the submodules
//! and by the coupled simulation.

pub mod flexible;
pub mod irregularity;
pub mod layout;
pub mod rigid;
pub mod timoshenko;

use crate::frame::Side;
use serde::{Deserialize, Serialize};

/// Elastic motion of a rail cross-section at a point, at its torsion centre, in the track frame.
/// Zero on rigid track. Irregularities are not included (they are added by the caller).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct RailKinematics {
    /// Lateral, vertical displacement (m) and roll (rad).
    pub y: f64,
    pub z: f64,
    pub roll: f64,
    /// Their rates (m/s, rad/s).
    pub vy: f64,
    pub vz: f64,
    pub roll_rate: f64,
}

/// Point compliance of one step at the four wheel positions (implicit wheel loads, see
/// `track::flexible`): `disp[f][i][j]` is the displacement of family f (0 lateral m/N,
/// 1 vertical m/N, 2 roll rad/(N m)) at t_{n+1} at wheel i per unit load at wheel j at
/// t_{n+1}; `vel` the same for the velocity. The same on both rails; zero on rigid track.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PointCompliance {
    pub disp: [[[f64; 4]; 4]; 3],
    pub vel: [[[f64; 4]; 4]; 3],
}

/// Load of one wheel on its rail, in the track frame (equal and opposite to the rail's force on
/// the wheel).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WheelRailLoad {
    pub side: Side,
    /// Position along the track (m, the same abscissa as the vehicle position).
    pub s: f64,
    /// Lateral and vertical force on the rail (N), positive left / up.
    pub fy: f64,
    pub fz: f64,
    /// Moment on the rail about its torsion-centre axis (track x) (N m).
    pub mx: f64,
}
