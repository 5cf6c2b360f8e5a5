//! The 50-DOF Bo-Bo locomotive multibody model (`docs/locomotive.md`, `docs/solver.md`).
//!
//! # Bodies and DOFs
//! Eleven rigid bodies: car body (0), bogie frames (1 front, 2 rear), wheelsets (3..=6, front
//! to rear), axle-hung traction motors (7..=10, motor `i` on wheelset `i`). The 50-vector is
//! laid out by [`dof`]: car body and bogies `x, y, z, roll, pitch, yaw`; wheelsets
//! `x, y, z, roll, spin perturbation beta, yaw`; motors `z, pitch`. Signs follow
//! [`crate::frame`]: all rotations are right-handed small rotations about the frame axes (roll
//! positive lifts the left side, pitch positive lowers the front, yaw positive turns the nose
//! left). The displacement of a body-fixed point at `rho` from the CG is `u + rot x rho`; a
//! force `F` at `rho` gives the moment `rho x F` (virtual-work consistent, symmetric stiffness).
//!
//! # Reference configuration: displacements from static equilibrium
//! The DOFs are displacements from the static equilibrium on straight level track. The constant
//! spring forces of that equilibrium (preloads) are built in explicitly: each linear spring
//! exerts `F_B = F0_B - K d` on its second body (and `-F_B` on the first), with `d` the relative
//! displacement of the attachment points and `F0_B` the static force computed in closed form
//! ([`StaticForces`]). Gravity is applied to every body explicitly. So at `x = v = 0` on tangent
//! track, with every wheelset receiving [`Locomotive::static_wheelset_loads`] from the rails, all
//! accelerations are zero, and a uniform vertical shift of all bodies changes no suspension force.
//! The serial dampers carry no force at equilibrium (their states equal their deflections).
//!
//! Static forces (all wheelsets equal: both bogies carry their motors towards the bogie centre,
//! so the vehicle is symmetric fore and aft):
//! - motor: nose force `F_n = M_m g l_m / l_nose` (on the bogie), bearing `F_b = M_m g - F_n`
//!   (on the axle) — moment balance of the motor about its CG;
//! - secondary spring per side: `M_c g / 4`;
//! - primary spring per axle box: `P_p = (M_c g / 2 + M_t g + 2 F_n) / 4`;
//! - wheelset: `W = 2 P_p + F_b + M_w g`, split equally left/right (symmetric lateral
//!   geometry); the four sum to the total weight.
//!
//! # Trajectory coordinates
//! Each body's DOFs are relative to the track frame at its own track position `s_b = s + x_b`
//! ([`BodyFrame`], cant `theta`, curvature `kappa`). A body at rest in that frame moves on the
//! curve with the centripetal acceleration `V^2 kappa`, horizontal and pointing to `+y` for
//! `kappa > 0` (centre on the left). In the frame rolled by `theta` (left side up), the unit
//! horizontal-left vector is `cos(theta) e_y - sin(theta) e_z` and the unit up vector
//! `sin(theta) e_y + cos(theta) e_z`. Newton: `m (a_rel + V^2 kappa (cos e_y - sin e_z)) =
//! F - m g (sin e_y + cos e_z)`, so the d'Alembert (frame) loads on each body are
//!
//! ```text
//! lateral:  - m (V^2 kappa cos(theta) + g sin(theta))
//! normal:   - m (g cos(theta) - V^2 kappa sin(theta))
//! ```
//!
//! (the spec's "unbalanced force outward" and "normal" loads written with this crate's signs:
//! balanced cant is `tan(theta) = -V^2 kappa / g`, e.g. `kappa < 0`, `theta > 0` for a curve to
//! the right with the left rail outer). The frame yaws at `V kappa` and rolls at `theta_rate`;
//! to first order the rotational d'Alembert terms are `-I_z d(V kappa)/dt = -I_z V kappa_rate`
//! on every yaw DOF. The frame's roll acceleration `d^2 theta/dt^2` is zero inside clothoids
//! and arcs (it is an impulse at their ends) and is not supplied by [`BodyFrame`]: its terms
//! `-I_x theta_dd` and the lateral `m h theta_dd` are **neglected**. Coriolis terms
//! `2 Omega x v_rel` and centrifugal terms of the relative position (`V^2 kappa^2 h`) are
//! products of small quantities and are neglected.
//!
//! ## Track-following offsets between bodies
//! An element joins a point of body A (frame at `s_A`) and a point of body B (frame at `s_B`,
//! `ds = s_B - s_A`). Its relative displacement is evaluated in A's frame and includes the
//! position of B's frame relative to A's, to first order in the frame differences:
//! lateral offset of B's origin `y_off = ds^2 (2 kappa_A + kappa_B) / 6` (exact for a curvature
//! linear in `s`, i.e. arcs and clothoids; `kappa ds^2 / 2` in a steady curve), relative yaw
//! `dpsi = (kappa_A + kappa_B) ds / 2` (heading difference) and relative roll
//! `dtheta = theta_B - theta_A` (cant difference, about the centre line at rail level). A point
//! `p` of B (relative to B's frame origin: `(rho_x, rho_y, h_B + rho_z)`) is shifted by
//! `delta = (0, y_off, 0) + (dtheta, 0, dpsi) x p`. These are the geometric deflections of a
//! rigid vehicle following the curve (for instance the car body centre sits inside the arc by
//! `kappa l_c^2 / 2` when its pivots are on the track); the element forces they cause are real
//! (e.g. the secondary yaw moment on a bogie that is yawed by `kappa l_c` against the car
//! body). At balanced cant in a steady curve, once the bodies take their geometric
//! equilibrium positions (car body `kappa (l_c^2 + l_t^2) / 2`, bogies `kappa l_t^2 / 2` from
//! their frames), no suspension element carries a lateral force, no body rolls, and the
//! vertical forces are the tangent-track ones times `1 / cos(theta)` (the normal load at
//! balance); the only curve-induced forces are the yaw moments of the secondary and primary
//! longitudinal springs (`tests/vehicle.rs`). Consequently `x = 0` is *not* an equilibrium in
//! a curve; start a curve run from the equilibrium solved there.
//! **Neglected** (second order): the longitudinal chord terms (`kappa^2 ds^3 / 6`), the
//! components `y_off sin(theta)` / `dpsi sin(theta)` of the horizontal curve offsets normal to
//! a canted frame, and the rotation of force components between the two frames (an element's
//! force is applied to both bodies with the same components; the error is of order force times
//! the frame angle difference, about 1e-3 of the static loads).
//!
//! # Elements (attachment points relative to the body CGs; heights above rail top)
//! CG heights: car body `h_c`, bogie `h_t`, wheelset `R0`, motor `R0` *(assumed: motor CG at
//! axle height; the spec gives only its longitudinal offset)*.
//! - Secondary spring, per bogie side `sigma`: car body `(x_b, sigma d_s, h_s_top - h_c)` to
//!   bogie `(0, sigma d_s, h_s_bottom - h_t)`, stiffness `(K_sx, K_sy, K_sz)`.
//! - Secondary vertical damper per side: same heights, lateral `sigma d_sd`, vertical direction.
//! - Secondary lateral damper at each bogie end `e = +-1`: car body `(x_b + e l_sld, 0, ..)` to
//!   bogie `(e l_sld, 0, ..)` at the height [`H_SECONDARY_LATERAL`] *(assumed: mid-height of the
//!   secondary springs, 1.0 m)*, lateral direction.
//! - Lateral bump stop, one per bogie at the bogie centre, same height *(assumed)*; bilinear.
//! - Traction rod, one per bogie at the bogie centre at height `h_tr` on both bodies,
//!   longitudinal stiffness `K_tx`. *Reading of `K_ty`*: the rod is a longitudinal link with
//!   rubber joints; `K_ty` is the joints' stiffness transverse to the rod. In series with the
//!   rod's free swing about its end joints it gives no lateral stiffness between car body and
//!   bogie for small motions (a 50 MN/m lateral tie would short-circuit the 4 x 0.7 MN/m
//!   secondary lateral suspension), so it does not enter the model; it is validated only.
//! - Primary spring per axle box (wheelset `w`, side `sigma`): bogie `(a_w, sigma d_p,
//!   h_p_top - h_t)` to axle box `(0, sigma d_p, 0)` (axle height), `(K_px, K_py, K_pz)`. The
//!   axle boxes do not spin: the wheelset's spin DOF does not move them and receives no moment
//!   from them.
//! - Primary vertical damper per axle box at `sigma d_pd`, same heights.
//! - Motor `i`: CG at `l_m` from its axle towards the bogie centre; bearing on the axle (vertical
//!   `k_mb`) at the axle centre; nose link (vertical `K_mz`) at `l_nose` from the axle towards
//!   the bogie centre, to the bogie at axle height. Only the motor's z and pitch are DOFs (spec);
//!   its other motions and their inertia are not modelled.
//! - Drawbar on the car body x DOF: `F = -k_db x - c_db v` (the anchor moves exactly at V).
//! - Traction: `+T_i` on wheelset `i`'s spin DOF, `-T_i` on motor `i`'s pitch DOF. *Gear ratio
//!   reading*: the spec gives the axle torque; the reaction torque on the motor housing about
//!   its pitch axis is taken equal to it (ratio 1); through the nose link it loads the bogie.
//!
//! Serial dampers: see [`damper`] (`F = k (l - l2)`, `dl2/dt = c^-1(F)`, bilinear `c`). The
//! element coordinate `l` is the component along the damper axis of the relative displacement
//! `d` (B's point minus A's point, A the upper / car-body-side body), so a stretched vertical
//! damper has `l < 0`; `l2` follows the same sign.
//!
//! ## Two-point elements: a known property
//! Following the spec (and Zhai's formulation), an element's deflection is the difference of
//! the displacements of its two attachment points, and its force acts at each body's own
//! point. For points at different heights (secondary springs: 0.4 m apart, primary springs:
//! `h_p_top - R0`) this linear form is not invariant under a *common* small rotation `phi` of
//! both bodies (it reads a lateral deflection `phi x L0`), while a relative rotation is treated
//! correctly. In operation every body stays close to its own track frame (common rotations are
//! suspension angles, ~1e-3 rad, giving < 1 mm spurious shear), so this is accepted as the
//! spec's model; the alternative (deflection at B's point only) would change the lever arms
//! the spec's hand formulas use.
//!
//! # Wheelset gyroscopic terms
//! With the nominal spin `Omega = V / R0` about the axle, the angular momentum `I_wy Omega e_y`
//! is turned by the absolute yaw rate `psi_dot + V kappa` and roll rate `phi_dot + theta_rate`:
//! `I_wx phi_dd = M_x + I_wy Omega (psi_dot + V kappa)` and
//! `I_wz psi_dd = M_z - I_wy Omega (phi_dot + theta_rate)` (dominant terms only; the spin
//! perturbation rate is not added to `Omega`).

pub mod damper;

use crate::params::VehicleParams;
use damper::{bump_stop_force, SerialDamper};
use serde::{Deserialize, Serialize};

/// Number of vehicle DOFs.
pub const NDOF: usize = 50;
/// Number of bodies: 0 car body, 1-2 bogie frames, 3-6 wheelsets, 7-10 motors.
pub const NBODY: usize = 11;
/// Height above rail top of the secondary lateral dampers and the bump stops (m) *(assumed:
/// mid-height between `h_s_bottom` and `h_s_top` for the defaults, 1.0 m)*. Candidate for
/// `params.rs`.
pub const H_SECONDARY_LATERAL: f64 = 1.0;

/// Indices into the 50-vector of DOFs.
pub mod dof {
    /// Car body block start: x, y, z, roll, pitch, yaw.
    pub const CB: usize = 0;
    /// Offset within a 6-block: longitudinal.
    pub const X: usize = 0;
    /// Offset within a 6-block: lateral.
    pub const Y: usize = 1;
    /// Offset within a 6-block: vertical.
    pub const Z: usize = 2;
    /// Offset within a 6-block: roll.
    pub const ROLL: usize = 3;
    /// Offset within a 6-block: pitch (car body and bogies).
    pub const PITCH: usize = 4;
    /// Offset within a wheelset block: spin perturbation beta.
    pub const SPIN: usize = 4;
    /// Offset within a 6-block: yaw.
    pub const YAW: usize = 5;
    /// Offset within a motor block: vertical.
    pub const MOTOR_Z: usize = 0;
    /// Offset within a motor block: pitch.
    pub const MOTOR_PITCH: usize = 1;

    /// Bogie `b` (0 front, 1 rear) block start.
    #[inline]
    pub fn bogie(b: usize) -> usize {
        6 + 6 * b
    }
    /// Wheelset `w` (0..4, front to rear) block start.
    #[inline]
    pub fn wheelset(w: usize) -> usize {
        18 + 6 * w
    }
    /// Motor `m` (0..4) block start: z, pitch.
    #[inline]
    pub fn motor(m: usize) -> usize {
        42 + 2 * m
    }
}

/// Track frame at a body's own track position `s_b = s + x_b`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct BodyFrame {
    /// Signed curvature (1/m), > 0 turning left.
    pub kappa: f64,
    /// Cant angle (rad), > 0 left rail higher.
    pub theta: f64,
    /// d theta / dt = V d theta / ds (rad/s).
    pub theta_rate: f64,
    /// d kappa / dt (1/(m s)).
    pub kappa_rate: f64,
    /// d theta / ds (rad/m).
    pub dtheta_ds: f64,
    /// d kappa / ds (1/m^2).
    pub dkappa_ds: f64,
}

/// Resultant of the wheel-rail contact forces on a wheelset, in its track frame (N), and the
/// moment about the wheelset centre (N m): `m[0]` roll, `m[1]` about the axle (spin), `m[2]` yaw.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct WheelsetLoad {
    pub f: [f64; 3],
    pub m: [f64; 3],
}

/// Closed-form static forces of the suspension at equilibrium on tangent track (N).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StaticForces {
    /// Primary spring, per axle box (compression).
    pub primary_box: f64,
    /// Secondary spring, per bogie side (compression).
    pub secondary_side: f64,
    /// Motor nose link (carries the motor, compression).
    pub motor_nose: f64,
    /// Motor bearing on the axle.
    pub motor_bearing: f64,
    /// Vertical load from the rails on each wheelset (both wheels).
    pub wheelset: f64,
}

/// What a suspension element is (for diagnostics and outputs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ElementKind {
    /// Secondary flexicoil spring of bogie `bogie`, side index 0 left / 1 right.
    SecondarySpring { bogie: usize, side: usize },
    /// Secondary vertical serial damper.
    SecondaryVerticalDamper { bogie: usize, side: usize },
    /// Secondary lateral serial damper, end 0 front / 1 rear of the bogie.
    SecondaryLateralDamper { bogie: usize, end: usize },
    /// Lateral bump stop.
    BumpStop { bogie: usize },
    /// Traction rod (longitudinal).
    TractionRod { bogie: usize },
    /// Primary spring of wheelset `wheelset`, side 0 left / 1 right.
    PrimarySpring { wheelset: usize, side: usize },
    /// Primary vertical serial damper.
    PrimaryDamper { wheelset: usize, side: usize },
    /// Motor nose suspension to the bogie.
    MotorNose { motor: usize },
    /// Motor bearing on the axle.
    MotorBearing { motor: usize },
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
enum Law {
    /// Linear 3-D spring with stiffness per axis and static force on body B.
    Spring { k: [f64; 3], f0: [f64; 3] },
    /// Serial spring-damper along `axis`, state index `state`.
    Damper {
        axis: usize,
        d: SerialDamper,
        state: usize,
    },
    /// Lateral bilinear bump stop.
    BumpStop { clearance: f64, k: f64 },
}

/// One suspension element between body `a` and body `b`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct Element {
    kind: ElementKind,
    a: usize,
    b: usize,
    /// Attachment on A relative to A's CG.
    pa: [f64; 3],
    /// Attachment on B relative to B's CG.
    pb: [f64; 3],
    law: Law,
}

/// The locomotive: parameters and derived geometry (no state).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Locomotive {
    p: VehicleParams,
    offsets: [f64; NBODY],
    heights: [f64; NBODY],
    /// Mass diagonal (length NDOF; a Vec because serde has no impl for [f64; 50]).
    mass: Vec<f64>,
    elements: Vec<Element>,
    n_dampers: usize,
    statics: StaticForces,
}

#[inline]
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Translation and small rotation of body `body` from the DOF vector.
#[inline]
fn body_motion(x: &[f64], body: usize) -> ([f64; 3], [f64; 3]) {
    match body {
        0..=2 => {
            let i = if body == 0 {
                dof::CB
            } else {
                dof::bogie(body - 1)
            };
            ([x[i], x[i + 1], x[i + 2]], [x[i + 3], x[i + 4], x[i + 5]])
        }
        3..=6 => {
            let i = dof::wheelset(body - 3);
            // Axle boxes do not spin: no pitch rotation for attachment points.
            ([x[i], x[i + 1], x[i + 2]], [x[i + 3], 0.0, x[i + 5]])
        }
        _ => {
            let i = dof::motor(body - 7);
            ([0.0, 0.0, x[i]], [0.0, x[i + 1], 0.0])
        }
    }
}

/// Adds the force `f` acting at `rho` (from the CG) on body `body` to the generalised forces.
#[inline]
fn apply(gf: &mut [f64], body: usize, rho: [f64; 3], f: [f64; 3]) {
    let m = cross(rho, f);
    match body {
        0..=2 => {
            let i = if body == 0 {
                dof::CB
            } else {
                dof::bogie(body - 1)
            };
            for k in 0..3 {
                gf[i + k] += f[k];
                gf[i + 3 + k] += m[k];
            }
        }
        3..=6 => {
            let i = dof::wheelset(body - 3);
            gf[i] += f[0];
            gf[i + 1] += f[1];
            gf[i + 2] += f[2];
            gf[i + dof::ROLL] += m[0];
            gf[i + dof::YAW] += m[2];
        }
        _ => {
            let i = dof::motor(body - 7);
            gf[i + dof::MOTOR_Z] += f[2];
            gf[i + dof::MOTOR_PITCH] += m[1];
        }
    }
}

fn check_pos(name: &str, v: f64) -> Result<(), String> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(format!(
            "vehicle parameter {name} = {v} must be finite and > 0"
        ))
    }
}

impl Locomotive {
    /// Builds the model from the parameters; checks them.
    pub fn new(p: &VehicleParams) -> Result<Locomotive, String> {
        let positive = [
            ("g", p.g),
            ("m_c", p.m_c),
            ("m_t", p.m_t),
            ("m_w", p.m_w),
            ("m_m", p.m_m),
            ("i_cx", p.i_cx),
            ("i_cy", p.i_cy),
            ("i_cz", p.i_cz),
            ("i_tx", p.i_tx),
            ("i_ty", p.i_ty),
            ("i_tz", p.i_tz),
            ("i_wx", p.i_wx),
            ("i_wy", p.i_wy),
            ("i_wz", p.i_wz),
            ("i_my", p.i_my),
            ("k_px", p.k_px),
            ("k_py", p.k_py),
            ("k_pz", p.k_pz),
            ("k_sx", p.k_sx),
            ("k_sy", p.k_sy),
            ("k_sz", p.k_sz),
            ("k_mz", p.k_mz),
            ("k_tx", p.k_tx),
            ("k_ty", p.k_ty),
            ("l_c", p.l_c),
            ("l_t", p.l_t),
            ("r0", p.r0),
            ("b0", p.b0),
            ("d_p", p.d_p),
            ("d_pd", p.d_pd),
            ("d_s", p.d_s),
            ("d_sd", p.d_sd),
            ("l_sld", p.l_sld),
            ("h_c", p.h_c),
            ("h_t", p.h_t),
            ("l_nose", p.l_nose),
            ("k_mb", p.k_mb),
            ("k_bump", p.k_bump),
            ("k_db", p.k_db),
        ];
        for (n, v) in positive {
            check_pos(n, v)?;
        }
        for (n, v) in [
            ("speed", p.speed),
            ("l_m", p.l_m),
            ("bump_clearance", p.bump_clearance),
            ("c_db", p.c_db),
            ("h_s_top", p.h_s_top),
            ("h_s_bottom", p.h_s_bottom),
            ("h_p_top", p.h_p_top),
            ("h_tr", p.h_tr),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!(
                    "vehicle parameter {n} = {v} must be finite and >= 0"
                ));
            }
        }
        if p.l_c <= p.l_t {
            return Err(format!(
                "vehicle parameter l_c = {} must exceed l_t = {} (bogies must not overlap)",
                p.l_c, p.l_t
            ));
        }
        let pd = SerialDamper::new(p.pd_c1, p.pd_c2, p.pd_v_knee, p.pd_k)
            .map_err(|e| format!("primary damper: {e}"))?;
        let svd = SerialDamper::new(p.svd_c1, p.svd_c2, p.svd_v_knee, p.svd_k)
            .map_err(|e| format!("secondary vertical damper: {e}"))?;
        let sld = SerialDamper::new(p.sld_c1, p.sld_c2, p.sld_v_knee, p.sld_k)
            .map_err(|e| format!("secondary lateral damper: {e}"))?;

        // Geometry.
        let xb = [p.l_c, -p.l_c];
        let aw = |w: usize| if w.is_multiple_of(2) { p.l_t } else { -p.l_t };
        let mut offsets = [0.0; NBODY];
        let mut heights = [0.0; NBODY];
        heights[0] = p.h_c;
        for b in 0..2 {
            offsets[1 + b] = xb[b];
            heights[1 + b] = p.h_t;
        }
        for w in 0..4 {
            let a = aw(w);
            offsets[3 + w] = xb[w / 2] + a;
            heights[3 + w] = p.r0;
            offsets[7 + w] = xb[w / 2] + a - a.signum() * p.l_m;
            heights[7 + w] = p.r0;
        }

        // Mass diagonal.
        let mut mass = vec![0.0; NDOF];
        mass[..6].copy_from_slice(&[p.m_c, p.m_c, p.m_c, p.i_cx, p.i_cy, p.i_cz]);
        for b in 0..2 {
            let i = dof::bogie(b);
            mass[i..i + 6].copy_from_slice(&[p.m_t, p.m_t, p.m_t, p.i_tx, p.i_ty, p.i_tz]);
        }
        for w in 0..4 {
            let i = dof::wheelset(w);
            mass[i..i + 6].copy_from_slice(&[p.m_w, p.m_w, p.m_w, p.i_wx, p.i_wy, p.i_wz]);
            let m = dof::motor(w);
            mass[m] = p.m_m;
            mass[m + 1] = p.i_my;
        }

        // Static forces (closed form, see module docs).
        let g = p.g;
        let motor_nose = p.m_m * g * p.l_m / p.l_nose;
        let motor_bearing = p.m_m * g - motor_nose;
        let secondary_side = p.m_c * g / 4.0;
        let primary_box = (p.m_c * g / 2.0 + p.m_t * g + 2.0 * motor_nose) / 4.0;
        let wheelset = 2.0 * primary_box + motor_bearing + p.m_w * g;
        let statics = StaticForces {
            primary_box,
            secondary_side,
            motor_nose,
            motor_bearing,
            wheelset,
        };

        let mut el = Vec::with_capacity(48);
        let mut nd = 0usize;
        let sides = [1.0, -1.0];
        let hl = H_SECONDARY_LATERAL;
        for (b, &x_b) in xb.iter().enumerate() {
            let bogie = 1 + b;
            for (si, &sg) in sides.iter().enumerate() {
                el.push(Element {
                    kind: ElementKind::SecondarySpring { bogie: b, side: si },
                    a: 0,
                    b: bogie,
                    pa: [x_b, sg * p.d_s, p.h_s_top - p.h_c],
                    pb: [0.0, sg * p.d_s, p.h_s_bottom - p.h_t],
                    law: Law::Spring {
                        k: [p.k_sx, p.k_sy, p.k_sz],
                        f0: [0.0, 0.0, -secondary_side],
                    },
                });
                el.push(Element {
                    kind: ElementKind::SecondaryVerticalDamper { bogie: b, side: si },
                    a: 0,
                    b: bogie,
                    pa: [x_b, sg * p.d_sd, p.h_s_top - p.h_c],
                    pb: [0.0, sg * p.d_sd, p.h_s_bottom - p.h_t],
                    law: Law::Damper {
                        axis: 2,
                        d: svd,
                        state: nd,
                    },
                });
                nd += 1;
            }
            for (ei, &e) in sides.iter().enumerate() {
                el.push(Element {
                    kind: ElementKind::SecondaryLateralDamper { bogie: b, end: ei },
                    a: 0,
                    b: bogie,
                    pa: [x_b + e * p.l_sld, 0.0, hl - p.h_c],
                    pb: [e * p.l_sld, 0.0, hl - p.h_t],
                    law: Law::Damper {
                        axis: 1,
                        d: sld,
                        state: nd,
                    },
                });
                nd += 1;
            }
            el.push(Element {
                kind: ElementKind::BumpStop { bogie: b },
                a: 0,
                b: bogie,
                pa: [x_b, 0.0, hl - p.h_c],
                pb: [0.0, 0.0, hl - p.h_t],
                law: Law::BumpStop {
                    clearance: p.bump_clearance,
                    k: p.k_bump,
                },
            });
            el.push(Element {
                kind: ElementKind::TractionRod { bogie: b },
                a: 0,
                b: bogie,
                pa: [x_b, 0.0, p.h_tr - p.h_c],
                pb: [0.0, 0.0, p.h_tr - p.h_t],
                law: Law::Spring {
                    k: [p.k_tx, 0.0, 0.0],
                    f0: [0.0; 3],
                },
            });
        }
        for w in 0..4 {
            let bogie = 1 + w / 2;
            let ws = 3 + w;
            let motor = 7 + w;
            let a = aw(w);
            for (si, &sg) in sides.iter().enumerate() {
                el.push(Element {
                    kind: ElementKind::PrimarySpring {
                        wheelset: w,
                        side: si,
                    },
                    a: bogie,
                    b: ws,
                    pa: [a, sg * p.d_p, p.h_p_top - p.h_t],
                    pb: [0.0, sg * p.d_p, 0.0],
                    law: Law::Spring {
                        k: [p.k_px, p.k_py, p.k_pz],
                        f0: [0.0, 0.0, -primary_box],
                    },
                });
                el.push(Element {
                    kind: ElementKind::PrimaryDamper {
                        wheelset: w,
                        side: si,
                    },
                    a: bogie,
                    b: ws,
                    pa: [a, sg * p.d_pd, p.h_p_top - p.h_t],
                    pb: [0.0, sg * p.d_pd, 0.0],
                    law: Law::Damper {
                        axis: 2,
                        d: pd,
                        state: nd,
                    },
                });
                nd += 1;
            }
            let towards = -a.signum(); // direction from the axle towards the bogie centre
            el.push(Element {
                kind: ElementKind::MotorNose { motor: w },
                a: bogie,
                b: motor,
                pa: [a + towards * p.l_nose, 0.0, p.r0 - p.h_t],
                pb: [towards * (p.l_nose - p.l_m), 0.0, 0.0],
                law: Law::Spring {
                    k: [0.0, 0.0, p.k_mz],
                    f0: [0.0, 0.0, motor_nose],
                },
            });
            el.push(Element {
                kind: ElementKind::MotorBearing { motor: w },
                a: ws,
                b: motor,
                pa: [0.0; 3],
                pb: [-towards * p.l_m, 0.0, 0.0],
                law: Law::Spring {
                    k: [0.0, 0.0, p.k_mb],
                    f0: [0.0, 0.0, motor_bearing],
                },
            });
        }

        Ok(Locomotive {
            p: p.clone(),
            offsets,
            heights,
            mass,
            elements: el,
            n_dampers: nd,
            statics,
        })
    }

    /// The parameters the model was built from.
    pub fn params(&self) -> &VehicleParams {
        &self.p
    }

    /// Nominal longitudinal position of each body's centre relative to the car body centre (m):
    /// bogies `+-l_c`, wheelsets at `+-l_c +-l_t`, motors offset `l_m` from their axle towards
    /// the bogie centre.
    pub fn body_offsets(&self) -> [f64; NBODY] {
        self.offsets
    }

    /// Nominal CG height of each body above the rail top (m); motors assumed at axle height.
    pub fn body_heights(&self) -> [f64; NBODY] {
        self.heights
    }

    /// Diagonal of the mass matrix (kg, kg m^2), DOF order of [`dof`].
    pub fn mass_diagonal(&self) -> [f64; NDOF] {
        let mut m = [0.0; NDOF];
        m.copy_from_slice(&self.mass);
        m
    }

    /// Number of serial damper states `l2`.
    pub fn n_dampers(&self) -> usize {
        self.n_dampers
    }

    /// Number of suspension elements.
    pub fn n_elements(&self) -> usize {
        self.elements.len()
    }

    /// Kind of element `i` (`None` if out of range).
    pub fn element_kind(&self, i: usize) -> Option<ElementKind> {
        self.elements.get(i).map(|e| e.kind)
    }

    /// Closed-form static suspension forces and wheelset load on tangent track.
    pub fn static_forces(&self) -> StaticForces {
        self.statics
    }

    /// Static deflections (m) of a primary spring (per axle box) and a secondary spring (per
    /// side): static force over vertical stiffness.
    pub fn static_deflections(&self) -> (f64, f64) {
        (
            self.statics.primary_box / self.p.k_pz,
            self.statics.secondary_side / self.p.k_sz,
        )
    }

    /// Damper states at static equilibrium (zero damper force) for the zero-displacement state.
    pub fn initial_damper_states(&self, out: &mut [f64]) {
        for v in out.iter_mut().take(self.n_dampers) {
            *v = 0.0;
        }
    }

    /// Damper states that make every damper force zero for the displacements `x` and frames
    /// `frames` (the relaxed, quasi-static state: `l2 = l`).
    pub fn relaxed_damper_states(&self, x: &[f64], frames: &[BodyFrame; NBODY], out: &mut [f64]) {
        for e in &self.elements {
            if let Law::Damper { axis, state, .. } = e.law {
                out[state] = self.deflection(e, x, frames)[axis];
            }
        }
    }

    /// Static vertical load each wheelset must receive from the rails at equilibrium on tangent
    /// track (N), sum of both wheels; split it equally between left and right (the lateral
    /// geometry is symmetric). All four are equal because the vehicle is symmetric fore and aft
    /// (see module docs for the formula).
    pub fn static_wheelset_loads(&self) -> [f64; 4] {
        [self.statics.wheelset; 4]
    }

    /// Relative displacement of B's attachment point against A's, in A's frame, including the
    /// track-following offsets of B's frame (module docs).
    #[inline]
    fn deflection(&self, e: &Element, x: &[f64], frames: &[BodyFrame; NBODY]) -> [f64; 3] {
        let (ua, ra) = body_motion(x, e.a);
        let (ub, rb) = body_motion(x, e.b);
        let da = cross(ra, e.pa);
        let db = cross(rb, e.pb);
        let fa = &frames[e.a];
        let fb = &frames[e.b];
        let ds = self.offsets[e.b] - self.offsets[e.a];
        let y_off = ds * ds * (2.0 * fa.kappa + fb.kappa) / 6.0;
        let dpsi = 0.5 * (fa.kappa + fb.kappa) * ds;
        let dth = fb.theta - fa.theta;
        let p = [e.pb[0], e.pb[1], self.heights[e.b] + e.pb[2]];
        let delta = [-dpsi * p[1], y_off + dpsi * p[0] - dth * p[2], dth * p[1]];
        [
            ub[0] + db[0] + delta[0] - ua[0] - da[0],
            ub[1] + db[1] + delta[1] - ua[1] - da[1],
            ub[2] + db[2] + delta[2] - ua[2] - da[2],
        ]
    }

    /// Force on body B of element `e` (N, A's frame components) and, for a damper, its state
    /// rate.
    #[inline]
    fn element_force(
        &self,
        e: &Element,
        x: &[f64],
        l2: &[f64],
        frames: &[BodyFrame; NBODY],
    ) -> ([f64; 3], Option<(usize, f64)>) {
        let d = self.deflection(e, x, frames);
        match e.law {
            Law::Spring { k, f0 } => (
                [
                    f0[0] - k[0] * d[0],
                    f0[1] - k[1] * d[1],
                    f0[2] - k[2] * d[2],
                ],
                None,
            ),
            Law::Damper {
                axis,
                d: dmp,
                state,
            } => {
                let (t, rate) = dmp.evaluate(d[axis], l2[state]);
                let mut f = [0.0; 3];
                f[axis] = -t;
                (f, Some((state, rate)))
            }
            Law::BumpStop { clearance, k } => {
                ([0.0, -bump_stop_force(d[1], clearance, k), 0.0], None)
            }
        }
    }

    /// Force on the second body of every element (N, first body's frame components), in element
    /// order ([`Locomotive::element_kind`]); `out.len() >= n_elements()`. For springs the force
    /// includes the static preload (e.g. a primary spring at equilibrium gives
    /// `[0, 0, -primary_box]`: it pushes the wheelset down).
    pub fn element_forces(
        &self,
        x: &[f64],
        l2: &[f64],
        frames: &[BodyFrame; NBODY],
        out: &mut [[f64; 3]],
    ) {
        for (e, o) in self.elements.iter().zip(out.iter_mut()) {
            *o = self.element_force(e, x, l2, frames).0;
        }
    }

    /// Accelerations of all 50 DOFs and rates of the damper states. `x`, `v`: DOF displacements
    /// and velocities (relative to the trajectory frames, from static equilibrium); `l2`: damper
    /// states; `frames`: the track frame of each body; `loads`: contact resultants; `torque`:
    /// axle torques (N m, + traction). Drawbar force from the car body x DOF. No allocation.
    #[allow(clippy::too_many_arguments)]
    pub fn accelerations(
        &self,
        x: &[f64],
        v: &[f64],
        l2: &[f64],
        frames: &[BodyFrame; NBODY],
        loads: &[WheelsetLoad; 4],
        torque: &[f64; 4],
        acc: &mut [f64],
        l2_rate: &mut [f64],
    ) {
        debug_assert!(x.len() >= NDOF && v.len() >= NDOF && acc.len() >= NDOF);
        debug_assert!(l2.len() >= self.n_dampers && l2_rate.len() >= self.n_dampers);
        let p = &self.p;
        let gf = &mut acc[..NDOF];
        gf.iter_mut().for_each(|a| *a = 0.0);

        for e in &self.elements {
            let (f, rate) = self.element_force(e, x, l2, frames);
            apply(gf, e.b, e.pb, f);
            apply(gf, e.a, e.pa, [-f[0], -f[1], -f[2]]);
            if let Some((s, r)) = rate {
                l2_rate[s] = r;
            }
        }

        let vv = p.speed;
        // Frame (gravity + centripetal) loads and yaw d'Alembert terms.
        for (body, fr) in frames.iter().enumerate() {
            let (s, c) = fr.theta.sin_cos();
            let ay = vv * vv * fr.kappa * c + p.g * s;
            let az = p.g * c - vv * vv * fr.kappa * s;
            let yaw_dd = vv * fr.kappa_rate;
            match body {
                0..=6 => {
                    let i = match body {
                        0 => dof::CB,
                        1 | 2 => dof::bogie(body - 1),
                        _ => dof::wheelset(body - 3),
                    };
                    gf[i + dof::Y] -= self.mass[i + dof::Y] * ay;
                    gf[i + dof::Z] -= self.mass[i + dof::Z] * az;
                    gf[i + dof::YAW] -= self.mass[i + dof::YAW] * yaw_dd;
                }
                _ => {
                    let i = dof::motor(body - 7);
                    gf[i + dof::MOTOR_Z] -= self.mass[i + dof::MOTOR_Z] * az;
                }
            }
        }

        // Drawbar.
        gf[dof::CB + dof::X] -= p.k_db * x[dof::CB + dof::X] + p.c_db * v[dof::CB + dof::X];

        // Wheelsets: contact loads, traction, gyroscopic terms.
        let omega = vv / p.r0;
        for w in 0..4 {
            let i = dof::wheelset(w);
            let fr = &frames[3 + w];
            let l = &loads[w];
            gf[i] += l.f[0];
            gf[i + 1] += l.f[1];
            gf[i + 2] += l.f[2];
            gf[i + dof::ROLL] += l.m[0] + p.i_wy * omega * (v[i + dof::YAW] + vv * fr.kappa);
            gf[i + dof::SPIN] += l.m[1] + torque[w];
            gf[i + dof::YAW] += l.m[2] - p.i_wy * omega * (v[i + dof::ROLL] + fr.theta_rate);
            gf[dof::motor(w) + dof::MOTOR_PITCH] -= torque[w];
        }

        for (a, m) in gf.iter_mut().zip(self.mass.iter()) {
            *a /= m;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dof_layout_covers_all_fifty_once() {
        let mut seen = [0u32; NDOF];
        for i in 0..6 {
            seen[dof::CB + i] += 1;
        }
        for b in 0..2 {
            for i in 0..6 {
                seen[dof::bogie(b) + i] += 1;
            }
        }
        for w in 0..4 {
            for i in 0..6 {
                seen[dof::wheelset(w) + i] += 1;
            }
            seen[dof::motor(w) + dof::MOTOR_Z] += 1;
            seen[dof::motor(w) + dof::MOTOR_PITCH] += 1;
        }
        assert!(seen.iter().all(|&n| n == 1));
    }

    #[test]
    fn geometry_and_element_count() {
        let p = VehicleParams::default();
        let l = Locomotive::new(&p).unwrap();
        let o = l.body_offsets();
        // Bogies at +-l_c, wheelsets at +-l_c +-l_t (front to rear), motors l_m inboard.
        let exp = [
            0.0,
            4.5,
            -4.5,
            5.9,
            3.1,
            -3.1,
            -5.9,
            5.9 - 0.45,
            3.1 + 0.45,
            -3.1 - 0.45,
            -5.9 + 0.45,
        ];
        for (a, b) in o.iter().zip(exp.iter()) {
            assert!((a - b).abs() < 1e-12, "{o:?}");
        }
        // 4 secondary springs, 4 vertical + 4 lateral secondary dampers, 2 bump stops, 2 rods,
        // 8 primary springs, 8 primary dampers, 4 noses, 4 bearings.
        assert_eq!(l.n_elements(), 40);
        assert_eq!(l.n_dampers(), 16);
    }
}
