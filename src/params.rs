//! All model parameters, with the model's defaults (documented per subsystem in
//! `docs/locomotive.md`, `docs/track.md`, `docs/contact.md`, `docs/wear.md`, `docs/solver.md`).
//!
//! Data flows one way: `Params` -> assembled model -> state -> integrator -> outputs.
//! Every field is an FMI parameter (the FMI variable table in `crate::variables` maps the
//! names); SI units throughout. Values marked *(assumed)* in the docs are defaults a user may
//! replace. Range validation lives in the variable table (it names the FMI variable).

use serde::{Deserialize, Serialize};

/// Locomotive parameters: Table 1 of the seed plus the assumed geometry (`docs/locomotive.md`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VehicleParams {
    /// Constant forward speed V (m/s).
    pub speed: f64,
    /// Gravity (m/s^2).
    pub g: f64,
    /// Car body mass (kg).
    pub m_c: f64,
    /// Bogie frame mass (kg).
    pub m_t: f64,
    /// Wheelset mass (kg).
    pub m_w: f64,
    /// Motor mass (kg).
    pub m_m: f64,
    /// Car body roll, pitch, yaw inertia (kg m^2).
    pub i_cx: f64,
    pub i_cy: f64,
    pub i_cz: f64,
    /// Bogie frame inertias (kg m^2).
    pub i_tx: f64,
    pub i_ty: f64,
    pub i_tz: f64,
    /// Wheelset inertias (kg m^2); `i_wy` about the axle.
    pub i_wx: f64,
    pub i_wy: f64,
    pub i_wz: f64,
    /// Motor inertias (kg m^2); `i_my` used for pitch.
    pub i_mx: f64,
    pub i_my: f64,
    pub i_mz: f64,
    /// Primary stiffness per axle box (N/m).
    pub k_px: f64,
    pub k_py: f64,
    pub k_pz: f64,
    /// Secondary stiffness per bogie side (N/m).
    pub k_sx: f64,
    pub k_sy: f64,
    pub k_sz: f64,
    /// Motor nose suspension stiffness (N/m).
    pub k_mz: f64,
    /// Traction rod stiffness (N/m).
    pub k_tx: f64,
    pub k_ty: f64,
    /// Half bogie pivot spacing l_c (m): pivots at +-l_c.
    pub l_c: f64,
    /// Half bogie wheelbase l_t (m).
    pub l_t: f64,
    /// Nominal wheel rolling radius R0 (m).
    pub r0: f64,
    /// Lateral semi-distance of the nominal rolling circles b0 (m).
    pub b0: f64,
    /// Lateral semi-spacing of the primary springs (m).
    pub d_p: f64,
    /// Lateral semi-spacing of the primary vertical dampers (m).
    pub d_pd: f64,
    /// Lateral semi-spacing of the secondary springs (m).
    pub d_s: f64,
    /// Lateral semi-spacing of the secondary vertical dampers (m).
    pub d_sd: f64,
    /// Longitudinal offset of the secondary lateral dampers from the bogie centre (m).
    pub l_sld: f64,
    /// Height of car body CG above rail top (m).
    pub h_c: f64,
    /// Height of the secondary spring top above rail top (m).
    pub h_s_top: f64,
    /// Height of the bogie frame CG (m).
    pub h_t: f64,
    /// Height of the secondary spring bottom (m).
    pub h_s_bottom: f64,
    /// Height of the primary spring top (m).
    pub h_p_top: f64,
    /// Height of the traction rod (m).
    pub h_tr: f64,
    /// Motor CG longitudinal offset from its axle towards the bogie centre (m).
    pub l_m: f64,
    /// Nose link longitudinal offset from the axle towards the bogie centre (m).
    pub l_nose: f64,
    /// Motor suspension bearing on the axle, vertical stiffness (N/m).
    pub k_mb: f64,
    /// Primary vertical damper (per axle box): c1, c2 (N s/m), knee velocity (m/s), joint k (N/m).
    pub pd_c1: f64,
    pub pd_c2: f64,
    pub pd_v_knee: f64,
    pub pd_k: f64,
    /// Secondary vertical damper (per side).
    pub svd_c1: f64,
    pub svd_c2: f64,
    pub svd_v_knee: f64,
    pub svd_k: f64,
    /// Secondary lateral damper (per bogie end).
    pub sld_c1: f64,
    pub sld_c2: f64,
    pub sld_v_knee: f64,
    pub sld_k: f64,
    /// Lateral bump stop clearance (m) and stiffness (N/m).
    pub bump_clearance: f64,
    pub k_bump: f64,
    /// Drawbar stiffness (N/m) and damping (N s/m).
    pub k_db: f64,
    pub c_db: f64,
}

impl Default for VehicleParams {
    fn default() -> Self {
        Self {
            speed: 60.0 / 3.6,
            g: 9.81,
            m_c: 61882.0,
            m_t: 4698.5,
            m_w: 3562.0,
            m_m: 1100.5,
            i_cx: 95970.0,
            i_cy: 1539900.0,
            i_cz: 1536740.0,
            i_tx: 2260.0,
            i_ty: 8480.0,
            i_tz: 10360.0,
            i_wx: 2064.0,
            i_wy: 573.0,
            i_wz: 2064.0,
            i_mx: 320.0,
            i_my: 350.0,
            i_mz: 320.0,
            k_px: 40.83e6,
            k_py: 4.83e6,
            k_pz: 2.91e6,
            k_sx: 0.6975e6,
            k_sy: 0.6975e6,
            k_sz: 1.671e6,
            k_mz: 95e6,
            k_tx: 50e6,
            k_ty: 50e6,
            l_c: 4.5,
            l_t: 1.4,
            r0: 0.625,
            b0: 0.7465,
            d_p: 1.0,
            d_pd: 1.0,
            d_s: 1.0,
            d_sd: 1.1,
            l_sld: 1.8,
            h_c: 1.90,
            h_s_top: 1.20,
            h_t: 0.80,
            h_s_bottom: 0.80,
            h_p_top: 0.80,
            h_tr: 0.45,
            l_m: 0.45,
            l_nose: 0.90,
            k_mb: 1.0e9,
            pd_c1: 20e3,
            pd_c2: 5e3,
            pd_v_knee: 0.10,
            pd_k: 10e6,
            svd_c1: 40e3,
            svd_c2: 10e3,
            svd_v_knee: 0.10,
            svd_k: 10e6,
            sld_c1: 60e3,
            sld_c2: 15e3,
            sld_v_knee: 0.10,
            sld_k: 10e6,
            bump_clearance: 0.020,
            k_bump: 2.0e6,
            k_db: 10e6,
            c_db: 200e3,
        }
    }
}

/// Rail, fastener, sleeper and ballast parameters: Table 2 plus the assumed values of
/// `docs/track.md` (per rail seat unless stated).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrackParams {
    /// `track.flexible`: flexible ballasted track (true) or rigid track (false).
    pub flexible: bool,
    /// Rail elastic modulus (Pa).
    pub e_r: f64,
    /// Rail Poisson ratio (G = E / (2 (1 + nu))).
    pub nu_r: f64,
    /// Rail density (kg/m^3).
    pub rho_r: f64,
    /// Torsional (polar) inertia of the rail I_0 (m^4).
    pub i_r0: f64,
    /// Second moment of area about y (vertical bending) (m^4).
    pub i_y: f64,
    /// Second moment of area about z (lateral bending) (m^4).
    pub i_z: f64,
    /// Rail mass per unit length (kg/m).
    pub m_r: f64,
    /// Rail torsional stiffness G K (N m^2/rad).
    pub gk_r: f64,
    /// Shear coefficients, lateral and vertical bending.
    pub kappa_ry: f64,
    pub kappa_rz: f64,
    /// Height of the rail torsion centre below the rail top (m) *(assumed)*.
    pub h_torsion_centre: f64,
    /// Rail height (m).
    pub rail_height: f64,
    /// Rail foot width b_f (m).
    pub foot_width: f64,
    /// Sleeper mass, half (kg).
    pub m_s: f64,
    /// Sleeper length (m) *(assumed)*.
    pub sleeper_length: f64,
    /// Rail seat lateral position from the track centre (m) *(assumed)*.
    pub rail_seat: f64,
    /// Fastener stiffness and damping, vertical and lateral.
    pub k_pv: f64,
    pub k_ph: f64,
    pub c_pv: f64,
    pub c_ph: f64,
    /// Fastener roll stiffness `k_pr` (N m/rad) and damping `c_pr` (N m s/rad) per rail seat:
    /// the moment resisting the rail's roll relative to the sleeper (pad and clips), besides
    /// the lateral fastener's lever arm. Default: the uniform-pad value `K_pv b_f^2 / 12`
    /// (`C_pv b_f^2 / 12`) of the Table 2 pad, 1.21875e5 N m/rad and 140.625 N m s/rad
    /// *(assumed, docs/track.md "Fastener roll restraint")*.
    pub k_pr: f64,
    pub c_pr: f64,
    /// Sleeper spacing (m).
    pub l_s: f64,
    /// Effective support length of half sleeper (m).
    pub l_e: f64,
    /// Sleeper width (m).
    pub l_b: f64,
    /// Ballast density (kg/m^3).
    pub rho_b: f64,
    /// Ballast elastic modulus (Pa).
    pub e_b: f64,
    /// Ballast damping (N s/m).
    pub c_b: f64,
    /// Ballast shear stiffness (N/m) and damping (N s/m).
    pub k_w: f64,
    pub c_w: f64,
    /// Ballast stress distribution angle (rad).
    pub alpha: f64,
    /// Ballast thickness (m).
    pub h_b: f64,
    /// Subgrade K30 modulus (Pa/m).
    pub e_f: f64,
    /// Subgrade damping (N s/m).
    pub c_f: f64,
    /// Lateral ballast resistance, sleeper to ground (N/m, N s/m) *(assumed)*.
    pub k_bh: f64,
    pub c_bh: f64,
    /// Rail inclination (rad), applied to upright rail profiles.
    pub rail_inclination: f64,
    /// Track gauge (m).
    pub gauge: f64,
    /// Tracking window length l_r (m).
    pub window_length: f64,
    /// Number of rail modes: lateral, vertical, torsion. Defaults 60 / 80 / 60: with the
    /// explicit wheel/rail coupling at h = 1e-4 s, flange contact on the R300 arc stays bounded
    /// with these counts and diverges with 100 per family (not re-measured at the 5e-5 s
    /// default step) (the rail's local modal mass at a
    /// point, m_r l_r / (2 N), gets too small for the flange contact stiffness; measured in the
    /// coupled run). 80 vertical modes still resolve the pinned-pinned wavelength 2 l_s
    /// (mode 73 of a 40 m window). The track module's convergence study (40 m window, static
    /// deflection against 300 modes): vertical 50 modes 5.5 % stiff, 75 modes 3.1 %, 100 modes
    /// 2.2 %; lateral (against 200) 50 modes 5.6 %, 100 modes 1.7 %; torsion converges like
    /// 1/N (against the independent solution of `tests/rail_restraint.rs`, static curving load:
    /// 60 torsion modes 6.2 % and the cap of 70 5.5 % short in roll, 60 lateral modes 3.4 % short
    /// in lateral displacement). The defaults therefore give up about
    /// 3 % (vertical) and 5 % (lateral) of static track flexibility for a stable coupling; use
    /// more modes together with a smaller `solver.step`.
    pub modes_lateral: u32,
    pub modes_vertical: u32,
    pub modes_torsion: u32,
}

impl Default for TrackParams {
    fn default() -> Self {
        Self {
            flexible: true,
            e_r: 2.059e11,
            nu_r: 0.3,
            rho_r: 7.86e3,
            i_r0: 3.741e-5,
            i_y: 3.217e-5,
            i_z: 5.24e-6,
            m_r: 60.64,
            gk_r: 1.9587e5,
            kappa_ry: 0.4057,
            kappa_rz: 0.5329,
            h_torsion_centre: 0.082,
            rail_height: 0.176,
            foot_width: 0.150,
            m_s: 125.5,
            sleeper_length: 2.5,
            rail_seat: 0.7525,
            k_pv: 6.5e7,
            k_ph: 2.0e7,
            c_pv: 7.5e4,
            c_ph: 5.0e4,
            // K_pv b_f^2 / 12 and C_pv b_f^2 / 12 with K_pv = 6.5e7 N/m, C_pv = 7.5e4 N s/m,
            // b_f = 0.150 m
            k_pr: 1.21875e5,
            c_pr: 140.625,
            l_s: 0.545,
            l_e: 0.95,
            l_b: 0.273,
            rho_b: 1.8e3,
            e_b: 1.1e8,
            c_b: 5.88e4,
            k_w: 7.84e7,
            c_w: 8.0e4,
            alpha: 35f64.to_radians(),
            h_b: 0.45,
            e_f: 9.0e7,
            c_f: 3.115e4,
            k_bh: 5.0e7,
            c_bh: 4.0e4,
            rail_inclination: 0.025,
            gauge: 1.435,
            window_length: 40.0,
            modes_lateral: 60,
            modes_vertical: 80,
            modes_torsion: 60,
        }
    }
}

/// Track layout: tangent / clothoid transition / arc / transition / tangent.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LayoutParams {
    /// Curve radius R (m); 0 means straight track.
    pub radius: f64,
    /// Superelevation h of the circular arc (m); cant angle `asin(h / 1.5)`.
    pub superelevation: f64,
    /// +1: left rail is the outer rail (curve to the right); -1: right rail outer.
    pub direction: i32,
    pub tangent_in: f64,
    pub transition_in: f64,
    pub circular: f64,
    pub transition_out: f64,
    pub tangent_out: f64,
    /// Optional user layout table (resource file name; empty = use the parameters above).
    pub table: String,
}

impl Default for LayoutParams {
    fn default() -> Self {
        Self {
            radius: 300.0,
            superelevation: 0.142,
            direction: 1,
            tangent_in: 50.0,
            transition_in: 80.0,
            circular: 800.0,
            transition_out: 80.0,
            tangent_out: 80.0,
            table: String::new(),
        }
    }
}

impl LayoutParams {
    /// Total layout length (m).
    pub fn total_length(&self) -> f64 {
        self.tangent_in
            + self.transition_in
            + self.circular
            + self.transition_out
            + self.tangent_out
    }

    /// Scales every section length by `f` (quick, shortened runs of a study case).
    pub fn scale(&mut self, f: f64) {
        for x in [
            &mut self.tangent_in,
            &mut self.transition_in,
            &mut self.circular,
            &mut self.transition_out,
            &mut self.tangent_out,
        ] {
            *x *= f;
        }
    }
}

/// Random track irregularities.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IrregularityParams {
    pub enabled: bool,
    /// 1: Chinese trunk line, 2: US FRA.
    pub spectrum: i32,
    /// FRA class 1..6.
    pub fra_class: i32,
    pub seed: i32,
    /// Amplitude scale factor.
    pub scale: f64,
    /// Wavelength band (m).
    pub wavelength_min: f64,
    pub wavelength_max: f64,
}

impl Default for IrregularityParams {
    fn default() -> Self {
        Self {
            enabled: true,
            spectrum: 1,
            fra_class: 6,
            seed: 1,
            scale: 1.0,
            wavelength_min: 1.0,
            wavelength_max: 120.0,
        }
    }
}

/// Wheel/rail contact parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ContactParams {
    /// Friction coefficient (tunable).
    pub friction: f64,
    /// Wheel and rail profile file names in the FMU's resources.
    pub wheel_profile: String,
    pub rail_profile: String,
    /// Flange-back spacing (m).
    pub flange_back_spacing: f64,
    /// Depth below the rail top at which the gauge is measured (m).
    pub gauge_depth: f64,
    /// Young's modulus (Pa), Poisson ratio and shear modulus (Pa) of wheel and rail steel.
    pub e: f64,
    pub nu: f64,
    pub g_shear: f64,
    /// Viscous damping of the normal contact (N s/m) *(assumed)*: adds `-c v_n` to the Hertz
    /// force (see `simulation` module docs).
    pub normal_damping: f64,
    /// Hertz constant variant: false = worn-shaped tread (3.86 R^-0.115), true = conical (4.57 R^-0.149).
    pub hertz_conical: bool,
    /// Normal-force law: [`NORMAL_LAW_KIK_PIOTROWSKI`] (the default: one semi-Hertzian patch
    /// per penetration zone from the undeformed gap across it; `crate::contact::geometry`,
    /// `crate::contact::kik_piotrowski`; chosen by the comparison with CONTACT, approach within
    /// 11 % where Zhai's law is off by up to 37 %, docs/validation/contact.md) or
    /// [`NORMAL_LAW_ZHAI`] (the paper's `P = (delta/G)^1.5` with Zhai's empirical `G(R)` on
    /// the lobes of the search) or [`NORMAL_LAW_HERTZ`] (the same form with the constant of the
    /// contact's own Hertz ellipse, from its local curvatures; `crate::contact::hertz`) or
    /// [`NORMAL_LAW_ZONE_STRIPS`] (the zones with a pressure amplitude per strip by collocation
    /// of the elastic approach at every strip: the load split of conformal zones closer to
    /// CONTACT's, at a higher cost).
    pub normal_law: i32,
    /// FASTSIM grid: cells along the rolling direction, strips across.
    pub fastsim_nx: u32,
    pub fastsim_ny: u32,
}

impl ContactParams {
    /// Whether the normal contact comes from whole penetration zones (the Kik-Piotrowski laws,
    /// [`NORMAL_LAW_KIK_PIOTROWSKI`] and [`NORMAL_LAW_ZONE_STRIPS`]).
    pub fn uses_zones(&self) -> bool {
        matches!(
            self.normal_law,
            NORMAL_LAW_KIK_PIOTROWSKI | NORMAL_LAW_ZONE_STRIPS
        )
    }
}

impl Default for ContactParams {
    fn default() -> Self {
        Self {
            friction: 0.3,
            wheel_profile: "S1002_wheel.csv".into(),
            rail_profile: "UIC60_rail.csv".into(),
            flange_back_spacing: 1.360,
            gauge_depth: 0.014,
            e: 2.1e11,
            nu: 0.28,
            g_shear: 8.2e10,
            normal_damping: 1.0e5,
            hertz_conical: false,
            normal_law: NORMAL_LAW_KIK_PIOTROWSKI,
            fastsim_nx: 50,
            fastsim_ny: 16,
        }
    }
}

/// Wear model parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WearParams {
    pub enabled: bool,
    /// 0 fixed, 1 per revolution.
    pub update_strategy: i32,
    /// Wheel steel density (kg/m^3).
    pub density: f64,
    /// Moving-average filter window (m).
    pub filter_window: f64,
    /// Wear multiplication factor (tunable).
    pub mileage_factor: f64,
    /// Fine accumulation grid spacing (m).
    pub fine_grid: f64,
    /// Interval between the wear samples (s): the wear is accumulated from the contact field
    /// of one internal step in every interval, weighted by the time since the last sample;
    /// 0 = every internal step. Default 5e-3 s (within 0.3 % of every-step sampling on 3 s of
    /// curving, 0.15 % on 6 s; `docs/wear.md`).
    pub sample_interval: f64,
}

impl Default for WearParams {
    fn default() -> Self {
        Self {
            enabled: true,
            update_strategy: 1,
            density: 7800.0,
            filter_window: 0.002,
            mileage_factor: 1.0,
            fine_grid: 1e-4,
            sample_interval: 5e-3,
        }
    }
}

/// Solver parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SolverParams {
    /// Internal integration step h (s); 0 (the default) chooses it ([`Params::internal_step`]):
    /// with the Kik-Piotrowski zones [`AUTO_STEP_RIGID`] (5e-4 s; explicit coupling 4e-4 s) on
    /// rigid track and [`AUTO_STEP_FLEXIBLE`] (2e-4 s,
    /// the large-step variant, [`LARGE_STEP`]) on flexible track with the implicit coupling
    /// and rail modes no denser than the defaults', else 1e-4 s. Shortened R300 case with a
    /// worn root (`fmu_build accuracy run --guard`, against the explicit coupling at 1.25e-5 s,
    /// all 67 metrics of the accuracy table) and the full default case: implicit 2e-4 s,
    /// 1e-4 s and 5e-5 s within every tolerance on flexible track; 3e-4 s diverges in the
    /// track. Rigid track: the implicit coupling (with its implicit wheelset spin) within
    /// every tolerance up to 5e-4 s at 1 ms communication steps (`docs/solver.md`). With the
    /// paper's lobe search (`contact.normal_law = 0`) flexible
    /// track needs 5e-5 s (at 1e-4 s the contact alternates between root and flank, max Q
    /// 196 kN against 62 kN).
    pub step: f64,
    /// Zhai's parameters.
    pub psi: f64,
    pub phi: f64,
    /// Wheel/rail coupling: [`COUPLING_EXPLICIT`] (the rail sees the contact forces of the
    /// last steps, extrapolated) or [`COUPLING_IMPLICIT`] (the normal contact is solved
    /// together with the rail's response over the step; `crate::coupling`).
    pub coupling: i32,
    /// With the implicit coupling, a full contact search of each wheel at least every
    /// `search_interval` internal steps (1: every step; the explicit coupling, the reference,
    /// always searches in full); in between, with the Kik-Piotrowski zones, the gap is
    /// evaluated at the last full search's minima and cols only, unless the wheel has moved
    /// enough for a new minimum to penetrate
    /// ([`crate::contact::geometry::WheelRailGeometry::search_tracked`]), the wheels' full
    /// searches staggered over the steps. Range 0 to 8; default 0: the model chooses
    /// ([`Params::search_interval`]).
    pub search_interval: i32,
}

/// `contact.normal_law`: Zhai's empirical Hertz constant `G(R)` (the paper's law).
pub const NORMAL_LAW_ZHAI: i32 = 0;
/// `contact.normal_law`: the Hertz constant of the contact's own ellipse (local curvatures).
pub const NORMAL_LAW_HERTZ: i32 = 1;
/// `contact.normal_law`: Kik-Piotrowski semi-Hertzian patch of each penetration zone from the
/// gap across it (the default).
pub const NORMAL_LAW_KIK_PIOTROWSKI: i32 = 2;
/// `contact.normal_law`: the Kik-Piotrowski zones with every strip's pressure amplitude from
/// the elastic approach at every strip (collocation; the lobe loads of conformal zones).
pub const NORMAL_LAW_ZONE_STRIPS: i32 = 3;

/// `solver.coupling`: explicit wheel/rail coupling (the reference scheme).
pub const COUPLING_EXPLICIT: i32 = 0;
/// `solver.coupling`: implicit wheel/rail coupling (the default).
pub const COUPLING_IMPLICIT: i32 = 1;

/// Name of a `solver.coupling` value (`explicit`, `implicit`).
pub fn coupling_name(c: i32) -> &'static str {
    match c {
        COUPLING_EXPLICIT => "explicit",
        _ => "implicit",
    }
}

/// The `solver.coupling` value of a name (`explicit`, `implicit`).
pub fn coupling_from_name(name: &str) -> Option<i32> {
    match name {
        "explicit" => Some(COUPLING_EXPLICIT),
        "implicit" => Some(COUPLING_IMPLICIT),
        _ => None,
    }
}

impl Default for SolverParams {
    fn default() -> Self {
        Self {
            step: 0.0,
            psi: 0.5,
            phi: 0.5,
            coupling: COUPLING_IMPLICIT,
            search_interval: 0,
        }
    }
}

/// All parameters of one simulation.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Params {
    pub vehicle: VehicleParams,
    pub track: TrackParams,
    pub layout: LayoutParams,
    pub irregularity: IrregularityParams,
    pub contact: ContactParams,
    pub wear: WearParams,
    pub solver: SolverParams,
}

/// The internal step `solver.step = 0` chooses where neither [`AUTO_STEP_RIGID`] nor
/// [`AUTO_STEP_FLEXIBLE`] applies (s).
pub const AUTO_STEP: f64 = 1e-4;
/// The internal step `solver.step = 0` chooses on rigid track with the Kik-Piotrowski zones
/// and the implicit coupling (s): the largest step of the rigid track's accuracy table within
/// every tolerance at 1 ms communication steps (1e-3 s misses, `docs/solver.md`). The
/// implicit coupling takes the wheelset spin on its creep forces implicitly
/// (`crate::zhai::damp_implicitly`); without that the wear areas missed at this step.
pub const AUTO_STEP_RIGID: f64 = 5e-4;
/// The same with the explicit coupling (s), which integrates the spin explicitly: the step
/// measured within every tolerance before the implicit spin step.
pub const AUTO_STEP_RIGID_EXPLICIT: f64 = 4e-4;
/// The internal step `solver.step = 0` chooses on flexible track with the Kik-Piotrowski zones
/// and the implicit coupling, where the rail modes are no denser than the defaults'
/// ([`TrackParams::within_default_mode_density`]) (s): a large step (see [`LARGE_STEP`]),
/// within every tolerance of the accuracy table.
pub const AUTO_STEP_FLEXIBLE: f64 = 2e-4;
/// The search interval `solver.search_interval = 0` chooses on flexible track with the
/// Kik-Piotrowski zones (either kind) and the implicit coupling: within every tolerance of
/// the accuracy table there, as 2 and 8 are (8 saves little more; `docs/solver.md`).
pub const AUTO_SEARCH_INTERVAL_FLEXIBLE: i32 = 4;
/// The search interval `solver.search_interval = 0` chooses on rigid track with the
/// Kik-Piotrowski zones (one amplitude per basin) and the implicit coupling: within every
/// tolerance of the accuracy table at the rigid track's 5e-4 s since the implicit creep
/// damping of the wheelsets (4 misses the leading wheel's P min; `docs/solver.md`).
pub const AUTO_SEARCH_INTERVAL_RIGID: i32 = 2;

/// Internal steps above this (s) run the flexible track's large-step variant: the fastener
/// forces drive the rail modes as a zero-order hold over the step (instead of the linear
/// extrapolation of t_{n-1}, t_n) and the rail velocities in the creepages pass a 50 Hz
/// low-pass (instead of 150 Hz); see `docs/solver.md`. At and below it nothing changes.
pub const LARGE_STEP: f64 = 1e-4;

/// Whether the internal step `h` (s) is a large step ([`LARGE_STEP`]; a relative 1e-9 above
/// it, so that 1e-4 s computed as a sum or quotient is not one).
pub fn is_large_step(h: f64) -> bool {
    h > LARGE_STEP * (1.0 + 1e-9)
}

impl TrackParams {
    /// Whether every family's rail modes are at most as dense along the window as the
    /// defaults' (60 lateral, 80 vertical, 60 torsion modes on 40 m): the range in which
    /// [`AUTO_STEP_FLEXIBLE`] was measured stable (a denser basis has lighter local rail modes
    /// on the explicit fastener forcing; 100 vertical modes on 40 m, or the default counts on
    /// a 20 m window, diverge at 2e-4 s).
    pub fn within_default_mode_density(&self) -> bool {
        let d = TrackParams::default();
        let density = |n: u32, l: f64| n as f64 / l;
        [
            (self.modes_lateral, d.modes_lateral),
            (self.modes_vertical, d.modes_vertical),
            (self.modes_torsion, d.modes_torsion),
        ]
        .iter()
        .all(|&(n, nd)| {
            density(n, self.window_length) <= density(nd, d.window_length) * (1.0 + 1e-12)
        })
    }
}

impl Params {
    /// The internal integration step (s): `solver.step`, or where that is 0 the largest step
    /// measured within every tolerance of the accuracy table (`docs/solver.md`):
    /// [`AUTO_STEP_RIGID`] on rigid track with the Kik-Piotrowski zones (one amplitude per
    /// basin, [`NORMAL_LAW_KIK_PIOTROWSKI`]; strip collocation was not measured there; with
    /// the explicit coupling [`AUTO_STEP_RIGID_EXPLICIT`]),
    /// [`AUTO_STEP_FLEXIBLE`] on flexible track with either kind of zones, the implicit
    /// coupling and rail modes no denser than the defaults', else [`AUTO_STEP`].
    pub fn internal_step(&self) -> f64 {
        // rigid track's large step was measured with one amplitude per basin (law 2) only;
        // flexible track's with both kinds of zones
        let zones = self.contact.normal_law == NORMAL_LAW_KIK_PIOTROWSKI;
        if self.solver.step != 0.0 {
            self.solver.step
        } else if !self.track.flexible && zones {
            if self.solver.coupling == COUPLING_IMPLICIT {
                AUTO_STEP_RIGID
            } else {
                AUTO_STEP_RIGID_EXPLICIT
            }
        } else if self.track.flexible
            && self.contact.uses_zones()
            && self.solver.coupling == COUPLING_IMPLICIT
            && self.track.within_default_mode_density()
        {
            AUTO_STEP_FLEXIBLE
        } else {
            AUTO_STEP
        }
    }

    /// The contact search interval in internal steps: `solver.search_interval`, or where
    /// that is 0 [`AUTO_SEARCH_INTERVAL_FLEXIBLE`] on flexible track with either kind of
    /// Kik-Piotrowski zones and the implicit coupling, [`AUTO_SEARCH_INTERVAL_RIGID`] on rigid
    /// track with one amplitude per basin and the implicit coupling, else 1 (every step). The
    /// explicit coupling always searches every step.
    pub fn search_interval(&self) -> u64 {
        if self.solver.coupling != COUPLING_IMPLICIT {
            1
        } else if self.solver.search_interval > 0 {
            self.solver.search_interval as u64
        } else if self.track.flexible && self.contact.uses_zones() {
            AUTO_SEARCH_INTERVAL_FLEXIBLE as u64
        } else if !self.track.flexible && self.contact.normal_law == NORMAL_LAW_KIK_PIOTROWSKI {
            AUTO_SEARCH_INTERVAL_RIGID as u64
        } else {
            1
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_model_chooses_the_step_by_track_coupling_and_mode_density() {
        let p = Params::default();
        assert_eq!(p.solver.step, 0.0);
        assert_eq!(p.internal_step(), AUTO_STEP_FLEXIBLE);
        assert!(is_large_step(AUTO_STEP_FLEXIBLE) && is_large_step(AUTO_STEP_RIGID));
        assert!(!is_large_step(AUTO_STEP) && !is_large_step(0.5e-4 + 0.5e-4));
        let with = |f: &dyn Fn(&mut Params)| {
            let mut q = Params::default();
            f(&mut q);
            q.internal_step()
        };
        assert_eq!(with(&|q| q.track.flexible = false), AUTO_STEP_RIGID);
        assert_eq!(
            with(&|q| {
                q.track.flexible = false;
                q.solver.coupling = COUPLING_EXPLICIT;
            }),
            AUTO_STEP_RIGID_EXPLICIT
        );
        assert_eq!(with(&|q| q.solver.coupling = COUPLING_EXPLICIT), AUTO_STEP);
        assert_eq!(with(&|q| q.contact.normal_law = NORMAL_LAW_ZHAI), AUTO_STEP);
        // strip collocation: the flexible track's large step too, not rigid track's
        assert_eq!(
            with(&|q| q.contact.normal_law = NORMAL_LAW_ZONE_STRIPS),
            AUTO_STEP_FLEXIBLE
        );
        assert_eq!(
            with(&|q| {
                q.contact.normal_law = NORMAL_LAW_ZONE_STRIPS;
                q.track.flexible = false;
            }),
            AUTO_STEP
        );
        // denser rail modes than the defaults' (measured unstable at 2e-4 s): 1e-4 s
        assert_eq!(with(&|q| q.track.modes_vertical = 100), AUTO_STEP);
        assert_eq!(with(&|q| q.track.window_length = 20.0), AUTO_STEP);
        // the same density on a longer window, or fewer modes: the large step
        assert_eq!(
            with(&|q| {
                q.track.window_length = 60.0;
                q.track.modes_lateral = 90;
                q.track.modes_vertical = 120;
                q.track.modes_torsion = 90;
            }),
            AUTO_STEP_FLEXIBLE
        );
        assert_eq!(with(&|q| q.track.modes_torsion = 40), AUTO_STEP_FLEXIBLE);
        assert_eq!(with(&|q| q.solver.step = 5e-5), 5e-5);
    }

    #[test]
    fn the_model_chooses_the_search_interval_by_track_coupling_and_law() {
        let with = |f: &dyn Fn(&mut Params)| {
            let mut q = Params::default();
            f(&mut q);
            q.search_interval()
        };
        assert_eq!(Params::default().solver.search_interval, 0);
        assert_eq!(with(&|_| ()), AUTO_SEARCH_INTERVAL_FLEXIBLE as u64);
        assert_eq!(
            with(&|q| q.track.flexible = false),
            AUTO_SEARCH_INTERVAL_RIGID as u64
        );
        assert_eq!(
            with(&|q| {
                q.track.flexible = false;
                q.contact.normal_law = NORMAL_LAW_ZONE_STRIPS;
            }),
            1
        );
        assert_eq!(with(&|q| q.solver.coupling = COUPLING_EXPLICIT), 1);
        assert_eq!(
            with(&|q| q.contact.normal_law = NORMAL_LAW_ZONE_STRIPS),
            AUTO_SEARCH_INTERVAL_FLEXIBLE as u64
        );
        assert_eq!(with(&|q| q.contact.normal_law = NORMAL_LAW_ZHAI), 1);
        assert_eq!(with(&|q| q.solver.search_interval = 2), 2);
        assert_eq!(
            with(&|q| {
                q.solver.search_interval = 3;
                q.track.flexible = false;
            }),
            3
        );
        // the explicit coupling (the reference) searches every step whatever is set
        assert_eq!(
            with(&|q| {
                q.solver.search_interval = 3;
                q.solver.coupling = COUPLING_EXPLICIT;
            }),
            1
        );
    }
}
