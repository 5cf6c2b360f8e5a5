//! Nonlinear force laws of the locomotive suspension: the serial spring-damper with bilinear
//! damping and the bilinear lateral bump stop (`docs/locomotive.md`, "Suspension elements").
//!
//! # Serial spring-damper
//! A rubber joint of stiffness `k` in series with a damper of characteristic `c(v)`. With `l`
//! the distance of the attachment points, `l2` the damper length and `l0` the joint free length,
//! the joint force equals the damper force:
//!
//! ```text
//! F = k (l - l2 - l0) = c(v2),   v2 = dl2/dt
//! ```
//!
//! We work with deflections from the static equilibrium, so `l0` (and the static length) drop
//! out: `l` and `l2` below are deviations, and at equilibrium `l2 = l` (zero force). `F` is the
//! tension of the element (positive when it is stretched).
//!
//! The damper characteristic is piecewise linear and odd: `c(v) = c1 v` for `|v| <= v_knee`,
//! `c(v) = sign(v) (c1 v_knee + c2 (|v| - v_knee))` beyond. The state rate is its closed-form
//! inverse: with `F_knee = c1 v_knee`,
//! `v2 = F / c1` for `|F| <= F_knee`, else `v2 = sign(F) (v_knee + (|F| - F_knee) / c2)`.
//!
//! # Bump stop
//! `F = 0` for `|dy| < delta`, `F = K_ST (|dy| - delta) sign(dy)` otherwise (a restoring force of
//! that magnitude; the caller applies the sign convention of its element).

use serde::{Deserialize, Serialize};

/// Bilinear, symmetric damping characteristic with its rubber joint (one serial damper).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SerialDamper {
    /// Damping slope below the knee (N s/m).
    pub c1: f64,
    /// Damping slope beyond the knee (N s/m).
    pub c2: f64,
    /// Knee velocity (m/s).
    pub v_knee: f64,
    /// Rubber joint stiffness in series (N/m).
    pub k: f64,
}

impl SerialDamper {
    /// Checks the data: all values finite and positive.
    pub fn new(c1: f64, c2: f64, v_knee: f64, k: f64) -> Result<Self, String> {
        for (name, v) in [("c1", c1), ("c2", c2), ("v_knee", v_knee), ("k", k)] {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!(
                    "serial damper: {name} = {v} must be finite and > 0"
                ));
            }
        }
        Ok(Self { c1, c2, v_knee, k })
    }

    /// Damper force for the damper velocity `v` (N): the bilinear characteristic `c(v)`.
    #[inline]
    pub fn damping_force(&self, v: f64) -> f64 {
        let a = v.abs();
        let f = if a <= self.v_knee {
            self.c1 * a
        } else {
            self.c1 * self.v_knee + self.c2 * (a - self.v_knee)
        };
        f.copysign(v)
    }

    /// Damper velocity that carries the force `f` (closed-form inverse of `damping_force`).
    #[inline]
    pub fn velocity_for_force(&self, f: f64) -> f64 {
        let a = f.abs();
        let f_knee = self.c1 * self.v_knee;
        let v = if a <= f_knee {
            a / self.c1
        } else {
            self.v_knee + (a - f_knee) / self.c2
        };
        v.copysign(f)
    }

    /// Tension of the element (N) for the deflection `l` and damper state `l2` (both from
    /// equilibrium).
    #[inline]
    pub fn tension(&self, l: f64, l2: f64) -> f64 {
        self.k * (l - l2)
    }

    /// Returns `(tension, dl2/dt)` for deflection `l` and damper state `l2`.
    #[inline]
    pub fn evaluate(&self, l: f64, l2: f64) -> (f64, f64) {
        let f = self.tension(l, l2);
        (f, self.velocity_for_force(f))
    }
}

/// Bilinear bump stop: magnitude-signed force for the relative displacement `dy` (N), positive
/// along `dy` (the element pushes back with the opposite sign).
#[inline]
pub fn bump_stop_force(dy: f64, clearance: f64, k_st: f64) -> f64 {
    let a = dy.abs();
    if a < clearance {
        0.0
    } else {
        (k_st * (a - clearance)).copysign(dy)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_of_characteristic() {
        let d = SerialDamper::new(20e3, 5e3, 0.1, 10e6).unwrap();
        for i in -40..=40 {
            let v = i as f64 * 0.01;
            let f = d.damping_force(v);
            assert!((d.velocity_for_force(f) - v).abs() < 1e-12, "v = {v}");
        }
        // Continuity at the knee and slopes.
        assert!((d.damping_force(0.1) - 2000.0).abs() < 1e-9);
        assert!((d.damping_force(0.3) - (2000.0 + 5e3 * 0.2)).abs() < 1e-9);
        assert!((d.damping_force(-0.3) + 3000.0).abs() < 1e-9);
    }

    #[test]
    fn rejects_bad_data() {
        assert!(SerialDamper::new(0.0, 1.0, 0.1, 1.0).is_err());
        assert!(SerialDamper::new(1.0, f64::NAN, 0.1, 1.0).is_err());
    }

    #[test]
    fn bump_stop_bilinear() {
        assert_eq!(bump_stop_force(0.019, 0.02, 2e6), 0.0);
        assert_eq!(bump_stop_force(-0.019, 0.02, 2e6), 0.0);
        assert!((bump_stop_force(0.025, 0.02, 2e6) - 2e6 * 0.005).abs() < 1e-6);
        assert!((bump_stop_force(-0.03, 0.02, 2e6) + 2e6 * 0.01).abs() < 1e-6);
    }
}
