//! The ONE table of FMI variables: names, value references, types, causality, variability,
//! initial, start, units, descriptions, ranges and accessors.
//!
//! Both `modelDescription.xml` ([`crate::model_description`]) and the get/set dispatch of the
//! FMI shell ([`crate::fmi2`]) are generated from [`table`], so they cannot drift apart. The
//! GUID of the FMU is a hash of this table ([`guid`]), so any interface change changes it.
//!
//! # How to add a variable
//! Add one line to [`build_table`] in the right section:
//! - a parameter: `real(t, "vehicle.m_c", "kg", MIN, MAX, "description", |p| p.vehicle.m_c,
//!   |p, v| p.vehicle.m_c = v)` (likewise `integer`, `boolean`, `string`); its start value is
//!   taken from `Params::default()`; the range `[MIN, MAX]` is checked on every set and again
//!   at `fmi2ExitInitializationMode`;
//! - an output: `out(t, "wheelset[1].y", "m", "description", |o, ix| o.wheelset[ix.ws].y,
//!   VarIndex { ws: 0, ..VarIndex::default() })`; indexed outputs are added in loops over
//!   `ws` (0..4), `side` (0 left, 1 right) and `k` (wear grid point), with the 1-based index in
//!   the name, e.g.
//!   `for ws in 0..4 { out(t, &format!("wheelset[{}].y", ws + 1), "m", "...",
//!   |o, ix| o.wheelset[ix.ws].y, VarIndex { ws, ..Default::default() }); }`;
//!   `out_d` sets an explicit display unit (`"um"` for wear depths), `out_int` declares an
//!   Integer output (e.g. `contact_count`). A new unit goes into [`UNITS`].
//!
//! Then regenerate the XML: `make fmu` or `cargo run -p fmu_build -- xml` (a test fails if the
//! checked-in `modelDescription/modelDescription.xml` differs from the generated one).
//!
//! Value references are the 0-based position of the row in the table (unique over all types).
//!
//! Ranges are physical plausibility bounds chosen for this project (`docs/fmi-interface.md`;
//! the interface asks for "physical ranges": positive masses, stiffnesses, lengths; friction in
//! [0, 1.5]; positive speed and step). They are deliberately wide: they reject nonsense, not unusual designs.

use crate::params::Params;
use crate::simulation::{Outputs, Simulation};
use std::sync::OnceLock;

/// FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

impl VarType {
    /// The XML element name.
    pub fn as_str(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }
}

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

impl Causality {
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

/// FMI variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl Variability {
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// FMI `initial` attribute (`None` = attribute omitted).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Calculated,
    None,
}

impl Initial {
    pub fn as_str(self) -> Option<&'static str> {
        match self {
            Initial::Exact => Some("exact"),
            Initial::Calculated => Some("calculated"),
            Initial::None => None,
        }
    }
}

/// Index of an indexed output: wheelset `ws` (0..4), side `side` (0 left, 1 right), grid
/// point or body index `k` (0-based).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct VarIndex {
    pub ws: usize,
    pub side: usize,
    pub k: usize,
}

/// How a variable is read and written.
#[derive(Debug, Clone, Copy)]
pub enum Access {
    /// Real parameter with its physical range; `tune` applies a change during the run
    /// (tunable parameters only).
    RealParam {
        get: fn(&Params) -> f64,
        set: fn(&mut Params, f64),
        min: f64,
        max: f64,
        tune: Option<fn(&mut Simulation, f64)>,
    },
    IntParam {
        get: fn(&Params) -> i32,
        set: fn(&mut Params, i32),
        min: i32,
        max: i32,
    },
    BoolParam {
        get: fn(&Params) -> bool,
        set: fn(&mut Params, bool),
    },
    StringParam {
        get: fn(&Params) -> &str,
        set: fn(&mut Params, &str),
    },
    /// Axle torque input of wheelset `index` (0-based).
    Torque { index: usize },
    RealOutput {
        get: fn(&Outputs, VarIndex) -> f64,
        ix: VarIndex,
    },
    /// An output computed when it is read (the equivalent conicity: a sweep of rigid contact
    /// positions, milliseconds), from the current state: the FMI layer calls
    /// `Simulation::refresh_indicators` before `get`.
    OnDemandOutput {
        get: fn(&Outputs, VarIndex) -> f64,
        ix: VarIndex,
    },
    IntOutput {
        get: fn(&Outputs, VarIndex) -> i32,
        ix: VarIndex,
    },
}

/// One row of the variable table.
#[derive(Debug, Clone)]
pub struct VariableDef {
    pub name: String,
    pub value_reference: u32,
    pub var_type: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Initial,
    /// Unit (must appear in [`UNITS`]); `None` for dimensionless or non-Real variables.
    pub unit: Option<&'static str>,
    /// Default display unit.
    pub display_unit: Option<&'static str>,
    pub description: String,
    pub access: Access,
}

impl VariableDef {
    /// Start value as it appears in the XML (`None` = no start attribute), from the default
    /// parameters.
    pub fn start_string(&self) -> Option<String> {
        let p = Params::default();
        match self.access {
            Access::RealParam { get, .. } => Some(fmt_real(get(&p))),
            Access::IntParam { get, .. } => Some(get(&p).to_string()),
            Access::BoolParam { get, .. } => Some(get(&p).to_string()),
            Access::StringParam { get, .. } => Some(get(&p).to_string()),
            Access::Torque { .. } => Some(fmt_real(0.0)),
            Access::RealOutput { get, ix } if self.variability == Variability::Constant => {
                Some(fmt_real(get(&Outputs::default(), ix)))
            }
            Access::RealOutput { .. }
            | Access::OnDemandOutput { .. }
            | Access::IntOutput { .. } => None,
        }
    }

    /// `(min, max)` as XML strings for range-checked parameters.
    pub fn range_strings(&self) -> Option<(String, String)> {
        match self.access {
            Access::RealParam { min, max, .. } => Some((fmt_real(min), fmt_real(max))),
            Access::IntParam { min, max, .. } => Some((min.to_string(), max.to_string())),
            _ => None,
        }
    }

    /// Checks a Real value for this variable; the message names the variable and the range.
    pub fn check_real(&self, v: f64) -> Result<(), String> {
        if !v.is_finite() {
            return Err(format!("{} = {v}: value must be finite", self.name));
        }
        if let Access::RealParam { min, max, .. } = self.access {
            if !(v >= min && v <= max) {
                return Err(format!(
                    "{} = {v} is outside its range [{}, {}]",
                    self.name,
                    fmt_real(min),
                    fmt_real(max)
                ));
            }
        }
        Ok(())
    }

    /// Checks an Integer value for this variable.
    pub fn check_int(&self, v: i32) -> Result<(), String> {
        if let Access::IntParam { min, max, .. } = self.access {
            if !(min..=max).contains(&v) {
                return Err(format!(
                    "{} = {v} is outside its range [{min}, {max}]",
                    self.name
                ));
            }
        }
        Ok(())
    }
}

/// Shortest round-trip decimal form of a Real (Rust's `{:?}` for f64 is round-trip exact).
pub fn fmt_real(v: f64) -> String {
    // "1e-5" style is valid xs:double; "16.666666666666668" too.
    format!("{v:?}")
}

/// A unit of the model: name, SI base-unit exponents (kg, m, s, A, K, mol, cd, rad) and
/// display units `(name, factor, offset)` with `value_display = factor * value + offset`.
#[derive(Debug, Clone, Copy)]
pub struct UnitDef {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub rad: i32,
    pub display: &'static [(&'static str, f64)],
}

const fn unit(
    name: &'static str,
    kg: i32,
    m: i32,
    s: i32,
    rad: i32,
    display: &'static [(&'static str, f64)],
) -> UnitDef {
    UnitDef {
        name,
        kg,
        m,
        s,
        rad,
        display,
    }
}

/// Every unit a variable may use (XML `UnitDefinitions`). Display-unit factors convert the SI
/// value to the display value.
pub const UNITS: &[UnitDef] = &[
    // dimensionless quantities (ratios, coefficients, creepages): FMI's unit "1"
    unit("1", 0, 0, 0, 0, &[]),
    unit("m", 0, 1, 0, 0, &[("mm", 1e3), ("um", 1e6)]),
    unit("m2", 0, 2, 0, 0, &[("mm2", 1e6)]),
    unit("m4", 0, 4, 0, 0, &[]),
    unit("s", 0, 0, 1, 0, &[("ms", 1e3)]),
    unit("kg", 1, 0, 0, 0, &[("t", 1e-3)]),
    unit("kg/m", 1, -1, 0, 0, &[]),
    unit("kg/m3", 1, -3, 0, 0, &[]),
    unit("kg.m2", 1, 2, 0, 0, &[]),
    unit("m/s", 0, 1, -1, 0, &[("km/h", 3.6)]),
    unit("m/s2", 0, 1, -2, 0, &[]),
    unit(
        "rad",
        0,
        0,
        0,
        1,
        &[("deg", 57.295_779_513_082_32), ("mrad", 1e3)],
    ),
    unit("rad/s", 0, 0, -1, 1, &[]),
    unit("1/m", 0, -1, 0, 0, &[]),
    unit("N", 1, 1, -2, 0, &[("kN", 1e-3)]),
    unit("N.m", 1, 2, -2, 0, &[("kN.m", 1e-3)]),
    unit("N/m", 1, 0, -2, 0, &[("MN/m", 1e-6)]),
    unit("N.s/m", 1, 0, -1, 0, &[("kN.s/m", 1e-3)]),
    unit("N.m2/rad", 1, 3, -2, -1, &[]),
    unit("Pa", 1, -1, -2, 0, &[("MPa", 1e-6)]),
    unit("Pa/m", 1, -2, -2, 0, &[]),
    unit("N.m/rad", 1, 2, -2, -1, &[("kN.m/rad", 1e-3)]),
    unit("N.m.s/rad", 1, 2, -1, -1, &[]),
];

/// Looks up a unit definition.
pub fn unit_def(name: &str) -> Option<&'static UnitDef> {
    UNITS.iter().find(|u| u.name == name)
}

fn default_display(unit: &str) -> Option<&'static str> {
    match unit {
        "N" => Some("kN"),
        "m/s" => Some("km/h"),
        _ => None,
    }
}

fn push(t: &mut Vec<VariableDef>, mut v: VariableDef) {
    v.value_reference = t.len() as u32;
    t.push(v);
}

#[allow(clippy::too_many_arguments)]
fn real_p(
    t: &mut Vec<VariableDef>,
    name: &str,
    unit: &'static str,
    min: f64,
    max: f64,
    description: &str,
    get: fn(&Params) -> f64,
    set: fn(&mut Params, f64),
    tune: Option<fn(&mut Simulation, f64)>,
) {
    let unit_opt = if unit.is_empty() { None } else { Some(unit) };
    push(
        t,
        VariableDef {
            name: name.into(),
            value_reference: 0,
            var_type: VarType::Real,
            causality: Causality::Parameter,
            variability: if tune.is_some() {
                Variability::Tunable
            } else {
                Variability::Fixed
            },
            initial: Initial::Exact,
            unit: unit_opt,
            display_unit: unit_opt.and_then(default_display),
            description: description.into(),
            access: Access::RealParam {
                get,
                set,
                min,
                max,
                tune,
            },
        },
    );
}

/// A fixed Real parameter.
#[allow(clippy::too_many_arguments)]
fn real(
    t: &mut Vec<VariableDef>,
    name: &str,
    unit: &'static str,
    min: f64,
    max: f64,
    description: &str,
    get: fn(&Params) -> f64,
    set: fn(&mut Params, f64),
) {
    real_p(t, name, unit, min, max, description, get, set, None);
}

#[allow(clippy::too_many_arguments)]
fn integer(
    t: &mut Vec<VariableDef>,
    name: &str,
    min: i32,
    max: i32,
    description: &str,
    get: fn(&Params) -> i32,
    set: fn(&mut Params, i32),
) {
    push(
        t,
        VariableDef {
            name: name.into(),
            value_reference: 0,
            var_type: VarType::Integer,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Initial::Exact,
            unit: None,
            display_unit: None,
            description: description.into(),
            access: Access::IntParam { get, set, min, max },
        },
    );
}

fn boolean(
    t: &mut Vec<VariableDef>,
    name: &str,
    description: &str,
    get: fn(&Params) -> bool,
    set: fn(&mut Params, bool),
) {
    push(
        t,
        VariableDef {
            name: name.into(),
            value_reference: 0,
            var_type: VarType::Boolean,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Initial::Exact,
            unit: None,
            display_unit: None,
            description: description.into(),
            access: Access::BoolParam { get, set },
        },
    );
}

fn string(
    t: &mut Vec<VariableDef>,
    name: &str,
    description: &str,
    get: fn(&Params) -> &str,
    set: fn(&mut Params, &str),
) {
    push(
        t,
        VariableDef {
            name: name.into(),
            value_reference: 0,
            var_type: VarType::String,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Initial::Exact,
            unit: None,
            display_unit: None,
            description: description.into(),
            access: Access::StringParam { get, set },
        },
    );
}

/// A continuous Real output.
fn out(
    t: &mut Vec<VariableDef>,
    name: &str,
    unit: &'static str,
    description: &str,
    get: fn(&Outputs, VarIndex) -> f64,
    ix: VarIndex,
) {
    out_access(t, name, unit, description, Access::RealOutput { get, ix });
}

/// A continuous Real output with its accessor `access` (`RealOutput` or `OnDemandOutput`).
fn out_access(
    t: &mut Vec<VariableDef>,
    name: &str,
    unit: &'static str,
    description: &str,
    access: Access,
) {
    let unit_opt = if unit.is_empty() { None } else { Some(unit) };
    push(
        t,
        VariableDef {
            name: name.into(),
            value_reference: 0,
            var_type: VarType::Real,
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: Initial::Calculated,
            unit: unit_opt,
            display_unit: unit_opt.and_then(default_display),
            description: description.into(),
            access,
        },
    );
}

/// A continuous Real output with an explicit display unit (e.g. `"um"` for wear depths,
/// `"mm"` for displacements); the display unit must be one of the unit's in [`UNITS`].
#[allow(dead_code)]
fn out_d(
    t: &mut Vec<VariableDef>,
    name: &str,
    unit: &'static str,
    display_unit: &'static str,
    description: &str,
    get: fn(&Outputs, VarIndex) -> f64,
    ix: VarIndex,
) {
    out(t, name, unit, description, get, ix);
    if let Some(v) = t.last_mut() {
        v.display_unit = Some(display_unit);
    }
}

/// A constant Real output (`wear.grid[k]`): its value is a pure function of the index, so the
/// start value in the XML is `get(&Outputs::default(), ix)`.
fn out_const(
    t: &mut Vec<VariableDef>,
    name: &str,
    unit: &'static str,
    display_unit: &'static str,
    description: &str,
    get: fn(&Outputs, VarIndex) -> f64,
    ix: VarIndex,
) {
    push(
        t,
        VariableDef {
            name: name.into(),
            value_reference: 0,
            var_type: VarType::Real,
            causality: Causality::Output,
            variability: Variability::Constant,
            initial: Initial::Exact,
            unit: Some(unit),
            display_unit: Some(display_unit),
            description: description.into(),
            access: Access::RealOutput { get, ix },
        },
    );
}

/// A discrete Integer output.
#[allow(dead_code)]
fn out_int(
    t: &mut Vec<VariableDef>,
    name: &str,
    description: &str,
    get: fn(&Outputs, VarIndex) -> i32,
    ix: VarIndex,
) {
    push(
        t,
        VariableDef {
            name: name.into(),
            value_reference: 0,
            var_type: VarType::Integer,
            causality: Causality::Output,
            variability: Variability::Discrete,
            initial: Initial::Calculated,
            unit: None,
            display_unit: None,
            description: description.into(),
            access: Access::IntOutput { get, ix },
        },
    );
}

const BIG: f64 = 1e12;

/// Builds the variable table (call [`table`] for the cached copy). One row per line: kept
/// out of rustfmt so that the table stays readable.
#[rustfmt::skip]
pub fn build_table() -> Vec<VariableDef> {
    let mut t = Vec::with_capacity(256);
    let t = &mut t;

    // ---- vehicle (docs/locomotive.md: Table 1 and the assumed geometry) ----
    real(t, "vehicle.speed", "m/s", 0.1, 100.0, "Constant forward speed V", |p| p.vehicle.speed, |p, v| p.vehicle.speed = v);
    real(t, "vehicle.g", "m/s2", 0.1, 100.0, "Gravity", |p| p.vehicle.g, |p, v| p.vehicle.g = v);
    real(t, "vehicle.m_c", "kg", 1.0, 1e6, "Car body mass M_c", |p| p.vehicle.m_c, |p, v| p.vehicle.m_c = v);
    real(t, "vehicle.m_t", "kg", 1.0, 1e5, "Bogie frame mass M_t", |p| p.vehicle.m_t, |p, v| p.vehicle.m_t = v);
    real(t, "vehicle.m_w", "kg", 1.0, 1e5, "Wheelset mass M_w", |p| p.vehicle.m_w, |p, v| p.vehicle.m_w = v);
    real(t, "vehicle.m_m", "kg", 1.0, 1e5, "Traction motor mass M_m", |p| p.vehicle.m_m, |p, v| p.vehicle.m_m = v);
    real(t, "vehicle.i_cx", "kg.m2", 1.0, 1e8, "Car body roll inertia I_cx", |p| p.vehicle.i_cx, |p, v| p.vehicle.i_cx = v);
    real(t, "vehicle.i_cy", "kg.m2", 1.0, 1e8, "Car body pitch inertia I_cy", |p| p.vehicle.i_cy, |p, v| p.vehicle.i_cy = v);
    real(t, "vehicle.i_cz", "kg.m2", 1.0, 1e8, "Car body yaw inertia I_cz", |p| p.vehicle.i_cz, |p, v| p.vehicle.i_cz = v);
    real(t, "vehicle.i_tx", "kg.m2", 1.0, 1e7, "Bogie frame roll inertia I_tx", |p| p.vehicle.i_tx, |p, v| p.vehicle.i_tx = v);
    real(t, "vehicle.i_ty", "kg.m2", 1.0, 1e7, "Bogie frame pitch inertia I_ty", |p| p.vehicle.i_ty, |p, v| p.vehicle.i_ty = v);
    real(t, "vehicle.i_tz", "kg.m2", 1.0, 1e7, "Bogie frame yaw inertia I_tz", |p| p.vehicle.i_tz, |p, v| p.vehicle.i_tz = v);
    real(t, "vehicle.i_wx", "kg.m2", 1.0, 1e7, "Wheelset roll inertia I_wx", |p| p.vehicle.i_wx, |p, v| p.vehicle.i_wx = v);
    real(t, "vehicle.i_wy", "kg.m2", 1.0, 1e7, "Wheelset spin inertia I_wy (about the axle)", |p| p.vehicle.i_wy, |p, v| p.vehicle.i_wy = v);
    real(t, "vehicle.i_wz", "kg.m2", 1.0, 1e7, "Wheelset yaw inertia I_wz", |p| p.vehicle.i_wz, |p, v| p.vehicle.i_wz = v);
    real(t, "vehicle.i_mx", "kg.m2", 1.0, 1e7, "Motor roll inertia I_mx", |p| p.vehicle.i_mx, |p, v| p.vehicle.i_mx = v);
    real(t, "vehicle.i_my", "kg.m2", 1.0, 1e7, "Motor pitch inertia I_my", |p| p.vehicle.i_my, |p, v| p.vehicle.i_my = v);
    real(t, "vehicle.i_mz", "kg.m2", 1.0, 1e7, "Motor yaw inertia I_mz", |p| p.vehicle.i_mz, |p, v| p.vehicle.i_mz = v);
    real(t, "vehicle.k_px", "N/m", 1.0, BIG, "Primary longitudinal stiffness per axle box K_px", |p| p.vehicle.k_px, |p, v| p.vehicle.k_px = v);
    real(t, "vehicle.k_py", "N/m", 1.0, BIG, "Primary lateral stiffness per axle box K_py", |p| p.vehicle.k_py, |p, v| p.vehicle.k_py = v);
    real(t, "vehicle.k_pz", "N/m", 1.0, BIG, "Primary vertical stiffness per axle box K_pz", |p| p.vehicle.k_pz, |p, v| p.vehicle.k_pz = v);
    real(t, "vehicle.k_sx", "N/m", 1.0, BIG, "Secondary longitudinal stiffness per bogie side K_sx", |p| p.vehicle.k_sx, |p, v| p.vehicle.k_sx = v);
    real(t, "vehicle.k_sy", "N/m", 1.0, BIG, "Secondary lateral stiffness per bogie side K_sy", |p| p.vehicle.k_sy, |p, v| p.vehicle.k_sy = v);
    real(t, "vehicle.k_sz", "N/m", 1.0, BIG, "Secondary vertical stiffness per bogie side K_sz", |p| p.vehicle.k_sz, |p, v| p.vehicle.k_sz = v);
    real(t, "vehicle.k_mz", "N/m", 1.0, BIG, "Motor nose suspension stiffness K_mz", |p| p.vehicle.k_mz, |p, v| p.vehicle.k_mz = v);
    real(t, "vehicle.k_tx", "N/m", 1.0, BIG, "Traction rod longitudinal stiffness K_tx", |p| p.vehicle.k_tx, |p, v| p.vehicle.k_tx = v);
    real(t, "vehicle.k_ty", "N/m", 1.0, BIG, "Traction rod lateral stiffness K_ty", |p| p.vehicle.k_ty, |p, v| p.vehicle.k_ty = v);
    real(t, "vehicle.l_c", "m", 0.5, 20.0, "Half bogie pivot spacing l_c (assumed)", |p| p.vehicle.l_c, |p, v| p.vehicle.l_c = v);
    real(t, "vehicle.l_t", "m", 0.5, 5.0, "Half bogie wheelbase l_t (assumed)", |p| p.vehicle.l_t, |p, v| p.vehicle.l_t = v);
    real(t, "vehicle.r0", "m", 0.2, 1.5, "Nominal wheel rolling radius R0 (assumed)", |p| p.vehicle.r0, |p, v| p.vehicle.r0 = v);
    real(t, "vehicle.b0", "m", 0.5, 1.0, "Lateral semi-distance of the nominal rolling circles b0 (assumed)", |p| p.vehicle.b0, |p, v| p.vehicle.b0 = v);
    real(t, "vehicle.d_p", "m", 0.1, 3.0, "Lateral semi-spacing of the primary springs (assumed)", |p| p.vehicle.d_p, |p, v| p.vehicle.d_p = v);
    real(t, "vehicle.d_pd", "m", 0.1, 3.0, "Lateral semi-spacing of the primary vertical dampers (assumed)", |p| p.vehicle.d_pd, |p, v| p.vehicle.d_pd = v);
    real(t, "vehicle.d_s", "m", 0.1, 3.0, "Lateral semi-spacing of the secondary springs (assumed)", |p| p.vehicle.d_s, |p, v| p.vehicle.d_s = v);
    real(t, "vehicle.d_sd", "m", 0.1, 3.0, "Lateral semi-spacing of the secondary vertical dampers (assumed)", |p| p.vehicle.d_sd, |p, v| p.vehicle.d_sd = v);
    real(t, "vehicle.l_sld", "m", 0.0, 5.0, "Longitudinal offset of the secondary lateral dampers from the bogie centre (assumed)", |p| p.vehicle.l_sld, |p, v| p.vehicle.l_sld = v);
    real(t, "vehicle.h_c", "m", 0.1, 5.0, "Height of the car body CG above rail top (assumed)", |p| p.vehicle.h_c, |p, v| p.vehicle.h_c = v);
    real(t, "vehicle.h_s_top", "m", 0.1, 5.0, "Height of the secondary spring top above rail top (assumed)", |p| p.vehicle.h_s_top, |p, v| p.vehicle.h_s_top = v);
    real(t, "vehicle.h_t", "m", 0.1, 5.0, "Height of the bogie frame CG above rail top (assumed)", |p| p.vehicle.h_t, |p, v| p.vehicle.h_t = v);
    real(t, "vehicle.h_s_bottom", "m", 0.1, 5.0, "Height of the secondary spring bottom above rail top (assumed)", |p| p.vehicle.h_s_bottom, |p, v| p.vehicle.h_s_bottom = v);
    real(t, "vehicle.h_p_top", "m", 0.1, 5.0, "Height of the primary spring top above rail top (assumed)", |p| p.vehicle.h_p_top, |p, v| p.vehicle.h_p_top = v);
    real(t, "vehicle.h_tr", "m", 0.0, 5.0, "Height of the traction rod above rail top (assumed)", |p| p.vehicle.h_tr, |p, v| p.vehicle.h_tr = v);
    real(t, "vehicle.l_m", "m", 0.0, 3.0, "Motor CG longitudinal offset from its axle towards the bogie centre (assumed)", |p| p.vehicle.l_m, |p, v| p.vehicle.l_m = v);
    real(t, "vehicle.l_nose", "m", 0.0, 3.0, "Motor nose link offset from the axle towards the bogie centre (assumed)", |p| p.vehicle.l_nose, |p, v| p.vehicle.l_nose = v);
    real(t, "vehicle.k_mb", "N/m", 1.0, BIG, "Motor suspension bearing vertical stiffness (assumed)", |p| p.vehicle.k_mb, |p, v| p.vehicle.k_mb = v);
    real(t, "vehicle.pd_c1", "N.s/m", 0.0, 1e8, "Primary vertical damper: damping below the knee (assumed)", |p| p.vehicle.pd_c1, |p, v| p.vehicle.pd_c1 = v);
    real(t, "vehicle.pd_c2", "N.s/m", 0.0, 1e8, "Primary vertical damper: damping above the knee (assumed)", |p| p.vehicle.pd_c2, |p, v| p.vehicle.pd_c2 = v);
    real(t, "vehicle.pd_v_knee", "m/s", 1e-4, 10.0, "Primary vertical damper: knee velocity (assumed)", |p| p.vehicle.pd_v_knee, |p, v| p.vehicle.pd_v_knee = v);
    real(t, "vehicle.pd_k", "N/m", 1.0, BIG, "Primary vertical damper: joint stiffness (assumed)", |p| p.vehicle.pd_k, |p, v| p.vehicle.pd_k = v);
    real(t, "vehicle.svd_c1", "N.s/m", 0.0, 1e8, "Secondary vertical damper: damping below the knee (assumed)", |p| p.vehicle.svd_c1, |p, v| p.vehicle.svd_c1 = v);
    real(t, "vehicle.svd_c2", "N.s/m", 0.0, 1e8, "Secondary vertical damper: damping above the knee (assumed)", |p| p.vehicle.svd_c2, |p, v| p.vehicle.svd_c2 = v);
    real(t, "vehicle.svd_v_knee", "m/s", 1e-4, 10.0, "Secondary vertical damper: knee velocity (assumed)", |p| p.vehicle.svd_v_knee, |p, v| p.vehicle.svd_v_knee = v);
    real(t, "vehicle.svd_k", "N/m", 1.0, BIG, "Secondary vertical damper: joint stiffness (assumed)", |p| p.vehicle.svd_k, |p, v| p.vehicle.svd_k = v);
    real(t, "vehicle.sld_c1", "N.s/m", 0.0, 1e8, "Secondary lateral damper: damping below the knee (assumed)", |p| p.vehicle.sld_c1, |p, v| p.vehicle.sld_c1 = v);
    real(t, "vehicle.sld_c2", "N.s/m", 0.0, 1e8, "Secondary lateral damper: damping above the knee (assumed)", |p| p.vehicle.sld_c2, |p, v| p.vehicle.sld_c2 = v);
    real(t, "vehicle.sld_v_knee", "m/s", 1e-4, 10.0, "Secondary lateral damper: knee velocity (assumed)", |p| p.vehicle.sld_v_knee, |p, v| p.vehicle.sld_v_knee = v);
    real(t, "vehicle.sld_k", "N/m", 1.0, BIG, "Secondary lateral damper: joint stiffness (assumed)", |p| p.vehicle.sld_k, |p, v| p.vehicle.sld_k = v);
    real(t, "vehicle.bump_clearance", "m", 0.0, 0.5, "Lateral bump stop clearance delta (assumed)", |p| p.vehicle.bump_clearance, |p, v| p.vehicle.bump_clearance = v);
    real(t, "vehicle.k_bump", "N/m", 0.0, BIG, "Lateral bump stop stiffness K_ST (assumed)", |p| p.vehicle.k_bump, |p, v| p.vehicle.k_bump = v);
    real(t, "vehicle.k_db", "N/m", 1.0, BIG, "Drawbar stiffness k_db (assumed)", |p| p.vehicle.k_db, |p, v| p.vehicle.k_db = v);
    real(t, "vehicle.c_db", "N.s/m", 0.0, 1e9, "Drawbar damping c_db (assumed)", |p| p.vehicle.c_db, |p, v| p.vehicle.c_db = v);

    // ---- track (docs/track.md: Table 2 and the assumed values) ----
    boolean(t, "track.flexible", "Flexible ballasted track (true) or rigid track (false)", |p| p.track.flexible, |p, v| p.track.flexible = v);
    real(t, "track.e_r", "Pa", 1e9, 1e12, "Rail elastic modulus E_r", |p| p.track.e_r, |p, v| p.track.e_r = v);
    real(t, "track.nu_r", "1", 0.0, 0.499, "Rail Poisson ratio (G = E / (2 (1 + nu)))", |p| p.track.nu_r, |p, v| p.track.nu_r = v);
    real(t, "track.rho_r", "kg/m3", 100.0, 3e4, "Rail density rho_r", |p| p.track.rho_r, |p, v| p.track.rho_r = v);
    real(t, "track.i_r0", "m4", 1e-9, 1e-2, "Torsional (polar) inertia of the rail I_r0", |p| p.track.i_r0, |p, v| p.track.i_r0 = v);
    real(t, "track.i_y", "m4", 1e-9, 1e-2, "Rail second moment of area about y (vertical bending) I_y", |p| p.track.i_y, |p, v| p.track.i_y = v);
    real(t, "track.i_z", "m4", 1e-9, 1e-2, "Rail second moment of area about z (lateral bending) I_z", |p| p.track.i_z, |p, v| p.track.i_z = v);
    real(t, "track.m_r", "kg/m", 1.0, 1000.0, "Rail mass per unit length m_r", |p| p.track.m_r, |p, v| p.track.m_r = v);
    real(t, "track.gk_r", "N.m2/rad", 1.0, 1e9, "Rail torsional stiffness G_r K_r", |p| p.track.gk_r, |p, v| p.track.gk_r = v);
    real(t, "track.kappa_ry", "1", 0.01, 1.0, "Rail lateral bending shear coefficient kappa_ry", |p| p.track.kappa_ry, |p, v| p.track.kappa_ry = v);
    real(t, "track.kappa_rz", "1", 0.01, 1.0, "Rail vertical bending shear coefficient kappa_rz", |p| p.track.kappa_rz, |p, v| p.track.kappa_rz = v);
    real(t, "track.h_torsion_centre", "m", 0.0, 0.5, "Height of the rail torsion centre below the rail top (assumed)", |p| p.track.h_torsion_centre, |p, v| p.track.h_torsion_centre = v);
    real(t, "track.rail_height", "m", 0.01, 0.5, "Rail height", |p| p.track.rail_height, |p, v| p.track.rail_height = v);
    real(t, "track.foot_width", "m", 0.01, 0.5, "Rail foot width b_f", |p| p.track.foot_width, |p, v| p.track.foot_width = v);
    real(t, "track.m_s", "kg", 1.0, 1e4, "Sleeper mass (half) M_s", |p| p.track.m_s, |p, v| p.track.m_s = v);
    real(t, "track.sleeper_length", "m", 0.5, 10.0, "Sleeper length L_s (assumed)", |p| p.track.sleeper_length, |p, v| p.track.sleeper_length = v);
    real(t, "track.rail_seat", "m", 0.3, 2.0, "Rail seat lateral position from the track centre (assumed)", |p| p.track.rail_seat, |p, v| p.track.rail_seat = v);
    real(t, "track.k_pv", "N/m", 1.0, BIG, "Fastener vertical stiffness K_pv", |p| p.track.k_pv, |p, v| p.track.k_pv = v);
    real(t, "track.k_ph", "N/m", 1.0, BIG, "Fastener lateral stiffness K_ph", |p| p.track.k_ph, |p, v| p.track.k_ph = v);
    real(t, "track.c_pv", "N.s/m", 0.0, 1e9, "Fastener vertical damping C_pv", |p| p.track.c_pv, |p, v| p.track.c_pv = v);
    real(t, "track.c_ph", "N.s/m", 0.0, 1e9, "Fastener lateral damping C_ph", |p| p.track.c_ph, |p, v| p.track.c_ph = v);
    real(t, "track.l_s", "m", 0.1, 2.0, "Sleeper spacing l_s", |p| p.track.l_s, |p, v| p.track.l_s = v);
    real(t, "track.l_e", "m", 0.1, 5.0, "Effective support length of half sleeper l_e", |p| p.track.l_e, |p, v| p.track.l_e = v);
    real(t, "track.l_b", "m", 0.05, 2.0, "Sleeper width l_b", |p| p.track.l_b, |p, v| p.track.l_b = v);
    real(t, "track.rho_b", "kg/m3", 100.0, 1e4, "Ballast density rho_b", |p| p.track.rho_b, |p, v| p.track.rho_b = v);
    real(t, "track.e_b", "Pa", 1e5, 1e11, "Ballast elastic modulus E_b", |p| p.track.e_b, |p, v| p.track.e_b = v);
    real(t, "track.c_b", "N.s/m", 0.0, 1e9, "Ballast damping C_b", |p| p.track.c_b, |p, v| p.track.c_b = v);
    real(t, "track.k_w", "N/m", 0.0, BIG, "Ballast shear stiffness K_w", |p| p.track.k_w, |p, v| p.track.k_w = v);
    real(t, "track.c_w", "N.s/m", 0.0, 1e9, "Ballast shear damping C_w", |p| p.track.c_w, |p, v| p.track.c_w = v);
    real(t, "track.alpha", "rad", 0.01, 1.5, "Ballast stress distribution angle alpha", |p| p.track.alpha, |p, v| p.track.alpha = v);
    real(t, "track.h_b", "m", 0.01, 3.0, "Ballast thickness h_b", |p| p.track.h_b, |p, v| p.track.h_b = v);
    real(t, "track.e_f", "Pa/m", 1e5, 1e11, "Subgrade K30 modulus E_f", |p| p.track.e_f, |p, v| p.track.e_f = v);
    real(t, "track.c_f", "N.s/m", 0.0, 1e9, "Subgrade damping C_f", |p| p.track.c_f, |p, v| p.track.c_f = v);
    real(t, "track.k_bh", "N/m", 1.0, BIG, "Lateral ballast resistance stiffness K_bh (assumed)", |p| p.track.k_bh, |p, v| p.track.k_bh = v);
    real(t, "track.c_bh", "N.s/m", 0.0, 1e9, "Lateral ballast resistance damping C_bh (assumed)", |p| p.track.c_bh, |p, v| p.track.c_bh = v);
    real(t, "track.rail_inclination", "rad", 0.0, 0.1, "Rail inclination towards the track centre (0.025 = 1:40)", |p| p.track.rail_inclination, |p, v| p.track.rail_inclination = v);
    real(t, "track.gauge", "m", 0.6, 2.0, "Track gauge", |p| p.track.gauge, |p, v| p.track.gauge = v);
    real(t, "track.window.length", "m", 5.0, 500.0, "Tracking window length l_r", |p| p.track.window_length, |p, v| p.track.window_length = v);
    integer(t, "track.modes.lateral", 1, 1000, "Number of lateral rail bending modes N_L", |p| p.track.modes_lateral as i32, |p, v| p.track.modes_lateral = v as u32);
    integer(t, "track.modes.vertical", 1, 1000, "Number of vertical rail bending modes N_V", |p| p.track.modes_vertical as i32, |p, v| p.track.modes_vertical = v as u32);
    integer(t, "track.modes.torsion", 1, 1000, "Number of rail torsion modes N_T", |p| p.track.modes_torsion as i32, |p, v| p.track.modes_torsion = v as u32);

    // ---- layout ----
    real(t, "track.curve.radius", "m", 0.0, 1e6, "Curve radius R (0 = straight track; otherwise >= 50 m)", |p| p.layout.radius, |p, v| p.layout.radius = v);
    real(t, "track.curve.superelevation", "m", 0.0, 0.3, "Superelevation h of the circular arc (cant angle asin(h / 1.5 m))", |p| p.layout.superelevation, |p, v| p.layout.superelevation = v);
    integer(t, "track.curve.direction", -1, 1, "+1: left rail is the outer rail (curve to the right), -1: right rail outer (0 is rejected)", |p| p.layout.direction, |p, v| p.layout.direction = v);
    real(t, "track.layout.tangent_in", "m", 0.0, 1e5, "Length of the entry tangent", |p| p.layout.tangent_in, |p, v| p.layout.tangent_in = v);
    real(t, "track.layout.transition_in", "m", 0.0, 1e5, "Length of the entry transition (clothoid)", |p| p.layout.transition_in, |p, v| p.layout.transition_in = v);
    real(t, "track.layout.circular", "m", 0.0, 1e5, "Length of the circular arc", |p| p.layout.circular, |p, v| p.layout.circular = v);
    real(t, "track.layout.transition_out", "m", 0.0, 1e5, "Length of the exit transition (clothoid)", |p| p.layout.transition_out, |p, v| p.layout.transition_out = v);
    real(t, "track.layout.tangent_out", "m", 0.0, 1e5, "Length of the exit tangent", |p| p.layout.tangent_out, |p, v| p.layout.tangent_out = v);
    string(t, "track.layout.table", "Optional layout table (distance, curvature, cant) in resources/; empty = use the parameters", |p| &p.layout.table, |p, v| p.layout.table = v.to_string());

    // ---- irregularities ----
    boolean(t, "track.irregularity.enabled", "Random track irregularities on/off", |p| p.irregularity.enabled, |p, v| p.irregularity.enabled = v);
    integer(t, "track.irregularity.spectrum", 1, 2, "Irregularity spectrum: 1 Chinese mainline, 2 US FRA", |p| p.irregularity.spectrum, |p, v| p.irregularity.spectrum = v);
    integer(t, "track.irregularity.fra_class", 1, 6, "FRA track class 1..6 (spectrum 2)", |p| p.irregularity.fra_class, |p, v| p.irregularity.fra_class = v);
    integer(t, "track.irregularity.seed", i32::MIN, i32::MAX, "Seed of the random phases", |p| p.irregularity.seed, |p, v| p.irregularity.seed = v);
    real(t, "track.irregularity.scale", "1", 0.0, 100.0, "Amplitude scale factor", |p| p.irregularity.scale, |p, v| p.irregularity.scale = v);
    real(t, "track.irregularity.wavelength_min", "m", 0.1, 1000.0, "Shortest irregularity wavelength", |p| p.irregularity.wavelength_min, |p, v| p.irregularity.wavelength_min = v);
    real(t, "track.irregularity.wavelength_max", "m", 0.1, 1000.0, "Longest irregularity wavelength", |p| p.irregularity.wavelength_max, |p, v| p.irregularity.wavelength_max = v);

    // ---- contact ----
    real_p(t, "contact.friction", "1", 0.0, 1.5, "Wheel-rail friction coefficient (tunable)", |p| p.contact.friction, |p, v| p.contact.friction = v, Some(|s, v| s.set_friction(v)));
    string(t, "contact.wheel_profile", "Wheel profile file name in resources/", |p| &p.contact.wheel_profile, |p, v| p.contact.wheel_profile = v.to_string());
    string(t, "contact.rail_profile", "Rail profile file name in resources/", |p| &p.contact.rail_profile, |p, v| p.contact.rail_profile = v.to_string());
    real(t, "contact.flange_back_spacing", "m", 1.0, 2.0, "Flange-back spacing of the wheelset", |p| p.contact.flange_back_spacing, |p, v| p.contact.flange_back_spacing = v);
    real(t, "contact.gauge_depth", "m", 0.0, 0.05, "Depth below the rail top at which the gauge is measured", |p| p.contact.gauge_depth, |p, v| p.contact.gauge_depth = v);
    real(t, "contact.e", "Pa", 1e9, 1e12, "Young's modulus of wheel and rail steel", |p| p.contact.e, |p, v| p.contact.e = v);
    real(t, "contact.nu", "1", 0.0, 0.499, "Poisson ratio of wheel and rail steel", |p| p.contact.nu, |p, v| p.contact.nu = v);
    real(t, "contact.g_shear", "Pa", 1e9, 1e12, "Shear modulus of wheel and rail steel", |p| p.contact.g_shear, |p, v| p.contact.g_shear = v);
    real(t, "contact.normal_damping", "N.s/m", 0.0, 1e8, "Viscous damping of the normal contact per wheel, shared by its contacts by load (assumed; 0 = undamped Hertz)", |p| p.contact.normal_damping, |p, v| p.contact.normal_damping = v);
    boolean(t, "contact.hertz_conical", "Hertz constant: false = worn-shaped tread (3.86 R^-0.115), true = conical (4.57 R^-0.149)", |p| p.contact.hertz_conical, |p, v| p.contact.hertz_conical = v);
    integer(t, "contact.fastsim.nx", 2, 200, "FASTSIM cells along the rolling direction", |p| p.contact.fastsim_nx as i32, |p, v| p.contact.fastsim_nx = v as u32);
    integer(t, "contact.fastsim.ny", 2, 200, "FASTSIM strips across the rolling direction", |p| p.contact.fastsim_ny as i32, |p, v| p.contact.fastsim_ny = v as u32);

    // ---- wear ----
    boolean(t, "wear.enabled", "Online wheel wear on/off", |p| p.wear.enabled, |p, v| p.wear.enabled = v);
    integer(t, "wear.update_strategy", 0, 1, "Profile update strategy: 0 fixed profiles, 1 update once per wheel revolution", |p| p.wear.update_strategy, |p, v| p.wear.update_strategy = v);
    real(t, "wear.density", "kg/m3", 1000.0, 2e4, "Wheel steel density", |p| p.wear.density, |p, v| p.wear.density = v);
    real(t, "wear.filter_window", "m", 0.0, 0.05, "Moving-average filter window of the wear distribution", |p| p.wear.filter_window, |p, v| p.wear.filter_window = v);
    real_p(t, "wear.mileage_factor", "1", 0.0, 1e7, "Wear multiplication factor (tunable)", |p| p.wear.mileage_factor, |p, v| p.wear.mileage_factor = v, Some(|s, v| s.set_mileage_factor(v)));
    real(t, "wear.fine_grid", "m", 1e-6, 1e-3, "Spacing of the fine wear accumulation grid", |p| p.wear.fine_grid, |p, v| p.wear.fine_grid = v);

    // ---- solver ----
    real(t, "solver.step", "s", 0.0, 1e-2, "Internal integration step h; 0 (default) = chosen by the model: 5e-4 s on rigid track with the Kik-Piotrowski zones (contact.normal_law 2; 4e-4 s with the explicit coupling), 2e-4 s on flexible track (implicit coupling, rail modes no denser than the defaults) with either kind of zones (normal_law 2 or 3), else 1e-4 s (the largest steps within the accuracy table's tolerances); 1e-7 at least otherwise; above 1e-4 s the flexible track's large-step variant (fastener forcing held over the step, 50 Hz rail-velocity low-pass)", |p| p.solver.step, |p, v| p.solver.step = v);
    real(t, "solver.psi", "1", 0.0, 1.0, "Zhai's integration parameter psi", |p| p.solver.psi, |p, v| p.solver.psi = v);
    real(t, "solver.phi", "1", 0.0, 1.0, "Zhai's integration parameter phi", |p| p.solver.phi, |p, v| p.solver.phi = v);

    // ---- inputs ----
    for i in 0..4 {
        push(
            t,
            VariableDef {
                name: format!("traction.torque[{}]", i + 1),
                value_reference: 0,
                var_type: VarType::Real,
                causality: Causality::Input,
                variability: Variability::Continuous,
                initial: Initial::None,
                unit: Some("N.m"),
                display_unit: Some("kN.m"),
                description: format!("Axle torque on wheelset {} (positive = traction)", i + 1),
                access: Access::Torque { index: i },
            },
        );
    }

    // ---- outputs ----
    out(t, "vehicle.position", "m", "Distance of the car body centre along the track", |o, _| o.vehicle_position, VarIndex::default());
    for b in 0..2 {
        let ix = VarIndex { ws: b, ..VarIndex::default() };
        out(t, &format!("carbody.floor[{}].acc_y", b + 1), "m/s2", &format!("Car body floor lateral acceleration above bogie {} (track frame)", b + 1), |o, ix| o.carbody_floor_acc_y[ix.ws], ix);
        out(t, &format!("carbody.floor[{}].acc_z", b + 1), "m/s2", &format!("Car body floor vertical acceleration above bogie {} (track frame)", b + 1), |o, ix| o.carbody_floor_acc_z[ix.ws], ix);
    }
    for w in 0..4 {
        let n = w + 1;
        let ix = VarIndex { ws: w, ..VarIndex::default() };
        out_d(t, &format!("wheelset[{n}].y"), "m", "mm", "Wheelset lateral displacement relative to the track centre line (+ left)", |o, ix| o.wheelset[ix.ws].y, ix);
        out_d(t, &format!("wheelset[{n}].yaw"), "rad", "mrad", "Wheelset yaw angle relative to the track (+ nose left)", |o, ix| o.wheelset[ix.ws].yaw, ix);
        out(t, &format!("wheelset[{n}].angular_velocity"), "rad/s", "Wheelset spin speed", |o, ix| o.wheelset[ix.ws].angular_velocity, ix);
        out(t, &format!("wheelset[{n}].unloading_ratio"), "1", "Max over both wheels of (P_static - P)/P_static, 0 if none", |o, ix| o.wheelset[ix.ws].unloading_ratio, ix);
        out_d(t, &format!("wheelset[{n}].gauge_widening"), "m", "mm", "Dynamic gauge widening under the wheelset (0 on rigid track)", |o, ix| o.wheelset[ix.ws].gauge_widening, ix);
        for (si, s) in ["left", "right"].iter().enumerate() {
            let ix = VarIndex { ws: w, side: si, k: 0 };
            let p = format!("wheelset[{n}].{s}");
            out(t, &format!("{p}.P"), "N", "Vertical wheel-rail force (wheel on rail, track z, + down on the rail)", |o, ix| o.wheelset[ix.ws].wheel[ix.side].p, ix);
            out(t, &format!("{p}.Q"), "N", "Lateral wheel-rail force (wheel on rail, + towards the field side)", |o, ix| o.wheelset[ix.ws].wheel[ix.side].q, ix);
            out(t, &format!("{p}.derailment_coefficient"), "1", "Derailment coefficient Q/P", |o, ix| o.wheelset[ix.ws].wheel[ix.side].derailment_coefficient, ix);
            out(t, &format!("{p}.creep_force_long"), "N", "Total longitudinal creep force on the wheel (contact axes)", |o, ix| o.wheelset[ix.ws].wheel[ix.side].creep_force_long, ix);
            out(t, &format!("{p}.creep_force_lat"), "N", "Total lateral creep force on the wheel (contact axes)", |o, ix| o.wheelset[ix.ws].wheel[ix.side].creep_force_lat, ix);
            out(t, &format!("{p}.creepage_long"), "1", "Longitudinal creepage of the main contact", |o, ix| o.wheelset[ix.ws].wheel[ix.side].creepage_long, ix);
            out(t, &format!("{p}.creepage_lat"), "1", "Lateral creepage of the main contact", |o, ix| o.wheelset[ix.ws].wheel[ix.side].creepage_lat, ix);
            out(t, &format!("{p}.spin"), "1/m", "Spin creepage of the main contact", |o, ix| o.wheelset[ix.ws].wheel[ix.side].spin, ix);
            out_int(t, &format!("{p}.contact_count"), "Number of contact points of the wheel", |o, ix| o.wheelset[ix.ws].wheel[ix.side].contact_count, ix);
            out(t, &format!("{p}.normal_force"), "N", "Normal force of the main contact", |o, ix| o.wheelset[ix.ws].wheel[ix.side].normal_force, ix);
            out_d(t, &format!("{p}.contact_a"), "m", "mm", "Main contact: semi-axis along the rolling direction", |o, ix| o.wheelset[ix.ws].wheel[ix.side].contact_a, ix);
            out_d(t, &format!("{p}.contact_b"), "m", "mm", "Main contact: lateral semi-axis", |o, ix| o.wheelset[ix.ws].wheel[ix.side].contact_b, ix);
            out_d(t, &format!("{p}.contact_angle"), "rad", "deg", "Main contact: contact angle", |o, ix| o.wheelset[ix.ws].wheel[ix.side].contact_angle, ix);
            out_d(t, &format!("{p}.contact_position"), "m", "mm", "Main contact: wheel profile coordinate s_w (+ towards the flange)", |o, ix| o.wheelset[ix.ws].wheel[ix.side].contact_position, ix);
            out_d(t, &format!("{p}.rail_y"), "m", "mm", "Rail lateral displacement at the contact, total = rail_elastic_y + irregularity_y", |o, ix| o.wheelset[ix.ws].wheel[ix.side].rail_y, ix);
            out_d(t, &format!("{p}.rail_z"), "m", "mm", "Rail vertical displacement at the contact, total = rail_elastic_z + irregularity_z", |o, ix| o.wheelset[ix.ws].wheel[ix.side].rail_z, ix);
            out_d(t, &format!("{p}.rail_roll"), "rad", "mrad", "Rail roll at the contact (elastic only: the irregularities do not roll the rail; = rail_elastic_roll)", |o, ix| o.wheelset[ix.ws].wheel[ix.side].rail_roll, ix);
            out(t, &format!("{p}.wear_number"), "N", "Wear number T gamma summed over the wheel's contacts", |o, ix| o.wheelset[ix.ws].wheel[ix.side].wear_number, ix);
            out_d(t, &format!("{p}.wear_area"), "m2", "mm2", "Accumulated wear area of the wheel profile", |o, ix| o.wheelset[ix.ws].wheel[ix.side].wear_area, ix);
            out_d(t, &format!("{p}.wear_depth_max"), "m", "um", "Maximum accumulated wear depth", |o, ix| o.wheelset[ix.ws].wheel[ix.side].wear_depth_max, ix);
            for k in 0..crate::simulation::WEAR_GRID_POINTS {
                let ix = VarIndex { ws: w, side: si, k };
                out_d(t, &format!("{p}.wear_depth[{}]", k + 1), "m", "um", "Accumulated wear depth at wear.grid[k]", |o, ix| o.wheelset[ix.ws].wheel[ix.side].wear_depth.get(ix.k).copied().unwrap_or(0.0), ix);
            }
        }
    }
    for k in 0..crate::simulation::WEAR_GRID_POINTS {
        let ix = VarIndex { k, ..VarIndex::default() };
        out_const(t, &format!("wear.grid[{}]", k + 1), "m", "mm", "Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)", |_, ix| crate::simulation::wear_grid_point(ix.k), ix);
    }

    // ---- added later: appended so that the earlier value references stay ----
    integer(t, "solver.coupling", 0, 1, "Wheel/rail coupling: 0 explicit (reference), 1 implicit normal contact with the rail compliance of the step", |p| p.solver.coupling, |p, v| p.solver.coupling = v);
    real(t, "wear.sample_interval", "s", 0.0, 1.0, "Interval between wear samples (0 = every internal step); each sample is weighted by the time since the last", |p| p.wear.sample_interval, |p, v| p.wear.sample_interval = v);
    // maintenance indicators of the current (worn) profiles, updated with each profile update
    // (the conicity when it is read)
    for w in 0..4 {
        let n = w + 1;
        let ix = VarIndex { ws: w, ..VarIndex::default() };
        out_access(t, &format!("wheelset[{n}].equivalent_conicity"), "1", "Equivalent conicity (EN 15302, 3 mm amplitude) of the current wheel pair on the rails", Access::OnDemandOutput { get: |o, ix| o.wheelset[ix.ws].equivalent_conicity, ix });
        for (si, s) in ["left", "right"].iter().enumerate() {
            let ix = VarIndex { ws: w, side: si, k: 0 };
            let p = format!("wheelset[{n}].{s}");
            out_d(t, &format!("{p}.flange_thickness"), "m", "mm", "Flange thickness Sd of the current profile (EN 15313: 10 mm above the tread datum, from the flange back)", |o, ix| o.wheelset[ix.ws].wheel[ix.side].flange_thickness, ix);
            out_d(t, &format!("{p}.flange_height"), "m", "mm", "Flange height Sh of the current profile (EN 15313: flange tip above the tread datum)", |o, ix| o.wheelset[ix.ws].wheel[ix.side].flange_height, ix);
            out_d(t, &format!("{p}.flange_slope"), "m", "mm", "Flange slope qR of the current profile (EN 15313: from the Sd point to 2 mm below the flange tip)", |o, ix| o.wheelset[ix.ws].wheel[ix.side].flange_slope, ix);
        }
    }
    integer(t, "contact.normal_law", 0, 3, "Normal-force law: 2 (default) Kik-Piotrowski semi-Hertzian patch of each penetration zone from the gap across it, 0 Zhai's P = (delta/G)^1.5 with the empirical G(R) on the search's lobes (the paper), 1 the same with G of the contact's own Hertz ellipse (local curvatures), 3 the zones of 2 with each strip's pressure amplitude from the elastic approach at every strip (collocation: the lobe loads of conformal zones, about 1.5 times the cost per simulated second at the same model-chosen step)", |p| p.contact.normal_law, |p, v| p.contact.normal_law = v);
    // fastener roll restraint (docs/track.md, "Fastener roll restraint")
    real(t, "track.k_pr", "N.m/rad", 0.0, 1e9, "Fastener roll stiffness per rail seat (rail roll relative to the sleeper); default = K_pv b_f^2/12 of the Table 2 pad (assumed)", |p| p.track.k_pr, |p, v| p.track.k_pr = v);
    real(t, "track.c_pr", "N.m.s/rad", 0.0, 1e7, "Fastener roll damping per rail seat; default = C_pv b_f^2/12 of the Table 2 pad (assumed)", |p| p.track.c_pr, |p, v| p.track.c_pr = v);
    // the rail displacement at the contact split into the track's elastic motion and the
    // irregularity (rail_y = rail_elastic_y + irregularity_y, likewise z; rail_roll is elastic)
    for w in 0..4 {
        let n = w + 1;
        for (si, s) in ["left", "right"].iter().enumerate() {
            let ix = VarIndex { ws: w, side: si, k: 0 };
            let p = format!("wheelset[{n}].{s}");
            out_d(t, &format!("{p}.rail_elastic_y"), "m", "mm", "Elastic lateral rail displacement at the contact (track motion, + left; 0 on rigid track)", |o, ix| o.wheelset[ix.ws].wheel[ix.side].rail_elastic_y, ix);
            out_d(t, &format!("{p}.rail_elastic_z"), "m", "mm", "Elastic vertical rail displacement at the contact (track motion, + up; 0 on rigid track)", |o, ix| o.wheelset[ix.ws].wheel[ix.side].rail_elastic_z, ix);
            out_d(t, &format!("{p}.rail_elastic_roll"), "rad", "mrad", "Elastic rail roll at the contact (0 on rigid track)", |o, ix| o.wheelset[ix.ws].wheel[ix.side].rail_elastic_roll, ix);
            out_d(t, &format!("{p}.irregularity_y"), "m", "mm", "Track irregularity at the contact: lateral shift of this rail (alignment, + left; faded in over the first metres)", |o, ix| o.wheelset[ix.ws].wheel[ix.side].irregularity_y, ix);
            out_d(t, &format!("{p}.irregularity_z"), "m", "mm", "Track irregularity at the contact: vertical shift of this rail (level, + up; faded in over the first metres)", |o, ix| o.wheelset[ix.ws].wheel[ix.side].irregularity_z, ix);
        }
    }

    integer(t, "solver.search_interval", 0, 8, "Implicit coupling: a full contact search of each wheel at least every N internal steps (0, the default: the model chooses, 4 on flexible track with the Kik-Piotrowski zones of either kind, 2 on rigid track with contact.normal_law 2, else 1 = every step; the explicit coupling always searches every step); in between, with the zones, the gap is evaluated only at the last full search's minima and cols, unless the wheel has moved enough relative to the rail for a new minimum to penetrate (the wheels' full searches staggered over the steps)", |p| p.solver.search_interval, |p, v| p.solver.search_interval = v);

    std::mem::take(t)
}

/// The cached variable table (immutable; built once per process).
pub fn table() -> &'static [VariableDef] {
    static TABLE: OnceLock<Vec<VariableDef>> = OnceLock::new();
    TABLE.get_or_init(build_table)
}

/// Finds a variable by name.
pub fn by_name(name: &str) -> Option<&'static VariableDef> {
    table().iter().find(|v| v.name == name)
}

/// Finds a variable by value reference.
pub fn by_vr(vr: u32) -> Option<&'static VariableDef> {
    table().get(vr as usize)
}

/// Cross-parameter checks that a single range cannot express. Returns the first problem.
pub fn validate_params(p: &Params) -> Result<(), String> {
    for v in table() {
        match v.access {
            Access::RealParam { get, .. } => v.check_real(get(p))?,
            Access::IntParam { get, .. } => v.check_int(get(p))?,
            Access::StringParam { get, .. } => check_string(v, get(p))?,
            _ => {}
        }
    }
    if p.layout.direction == 0 {
        return Err("track.curve.direction = 0: must be +1 or -1".into());
    }
    if p.layout.radius != 0.0 && p.layout.radius < 50.0 {
        return Err(format!(
            "track.curve.radius = {}: must be 0 (straight) or in [50, 1e6] m",
            p.layout.radius
        ));
    }
    if p.layout.total_length() <= 0.0 {
        return Err("track.layout.*: the total layout length must be > 0".into());
    }
    if p.irregularity.wavelength_min >= p.irregularity.wavelength_max {
        return Err(format!(
            "track.irregularity.wavelength_min = {} must be < track.irregularity.wavelength_max = {}",
            p.irregularity.wavelength_min, p.irregularity.wavelength_max
        ));
    }
    Ok(())
}

/// Checks a String parameter value: profile names must be plain file names (no directory
/// parts) because they are looked up in the FMU's resources folder.
pub fn check_string(v: &VariableDef, s: &str) -> Result<(), String> {
    let allow_empty = v.name == "track.layout.table";
    if s.is_empty() && !allow_empty {
        return Err(format!(
            "{}: must be a non-empty file name in resources/",
            v.name
        ));
    }
    if s.contains('/') || s.contains('\\') || s == ".." || s.contains('\0') {
        return Err(format!(
            "{} = \"{s}\": must be a plain file name in resources/ (no directories)",
            v.name
        ));
    }
    Ok(())
}

/// FNV-1a 128-bit hash.
pub fn fnv1a_128(bytes: &[u8]) -> u128 {
    const OFFSET: u128 = 0x6c62_272e_07bb_0142_62b8_2175_6295_c58d;
    const PRIME: u128 = 0x0000_0000_0100_0000_0000_0000_0000_013b;
    let mut h = OFFSET;
    for &b in bytes {
        h ^= b as u128;
        h = h.wrapping_mul(PRIME);
    }
    h
}

/// Canonical text of the interface (every attribute of every variable and unit) that the GUID
/// hashes.
pub fn canonical_text() -> String {
    let mut s = String::new();
    for v in table() {
        s.push_str(&format!(
            "{}|{}|{}|{}|{}|{:?}|{:?}|{:?}|{:?}|{:?}\n",
            v.name,
            v.value_reference,
            v.var_type.as_str(),
            v.causality.as_str(),
            v.variability.as_str(),
            v.initial.as_str(),
            v.start_string(),
            v.range_strings(),
            v.unit,
            v.display_unit
        ));
    }
    for u in UNITS {
        s.push_str(&format!("{u:?}\n"));
    }
    s
}

/// The GUID: FNV-1a 128 of [`canonical_text`], formatted `{8-4-4-4-12}`.
pub fn guid() -> &'static str {
    static GUID: OnceLock<String> = OnceLock::new();
    GUID.get_or_init(|| {
        let h = fnv1a_128(canonical_text().as_bytes());
        let x = format!("{h:032x}");
        format!(
            "{{{}-{}-{}-{}-{}}}",
            &x[0..8],
            &x[8..12],
            &x[12..16],
            &x[16..20],
            &x[20..32]
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_unique_and_vr_is_position() {
        let t = table();
        for (i, v) in t.iter().enumerate() {
            assert_eq!(v.value_reference as usize, i);
            assert!(
                t.iter().filter(|w| w.name == v.name).count() == 1,
                "{}",
                v.name
            );
            if let Some(u) = v.unit {
                assert!(unit_def(u).is_some(), "unit {u} of {} not defined", v.name);
            }
            if let (Some(u), Some(d)) = (v.unit, v.display_unit) {
                assert!(unit_def(u).unwrap().display.iter().any(|x| x.0 == d));
            }
        }
    }

    #[test]
    fn defaults_are_valid_and_setters_roundtrip() {
        let p = Params::default();
        validate_params(&p).unwrap();
        let mut q = Params::default();
        for v in table() {
            match v.access {
                Access::RealParam {
                    get, set, min, max, ..
                } => {
                    let x = 0.5 * (min + max);
                    set(&mut q, x);
                    assert_eq!(get(&q), x, "{}", v.name);
                }
                Access::IntParam { get, set, max, .. } => {
                    set(&mut q, max);
                    assert_eq!(get(&q), max, "{}", v.name);
                }
                Access::BoolParam { get, set } => {
                    let b = !get(&q);
                    set(&mut q, b);
                    assert_eq!(get(&q), b, "{}", v.name);
                }
                Access::StringParam { get, set } => {
                    set(&mut q, "x.csv");
                    assert_eq!(get(&q), "x.csv", "{}", v.name);
                }
                _ => {}
            }
        }
    }

    #[test]
    fn every_params_field_has_a_variable() {
        // Changing every parameter through the table must reach every field of Params: after
        // setting all to non-default values, no sub-struct equals its default.
        let mut q = Params::default();
        let mut n = 0;
        for v in table() {
            match v.access {
                Access::RealParam {
                    get, set, min, max, ..
                } => {
                    let d = get(&q);
                    set(&mut q, if d == max { min } else { max });
                    n += 1;
                }
                Access::IntParam { get, set, min, max } => {
                    let d = get(&q);
                    set(&mut q, if d == max { min } else { max });
                    n += 1;
                }
                Access::BoolParam { get, set } => {
                    let d = get(&q);
                    set(&mut q, !d);
                    n += 1;
                }
                Access::StringParam { get, set } => {
                    let d = get(&q).to_string();
                    set(&mut q, &format!("{d}x"));
                    n += 1;
                }
                _ => {}
            }
        }
        // Serialize with bincode and compare field by field is overkill; count fields instead:
        // the Debug representation of a Params lists `name: value` per field.
        let dbg = format!("{:#?}", Params::default());
        let fields = dbg
            .lines()
            .filter(|l| {
                l.trim_end().ends_with(',') && l.contains(": ") && !l.trim_end().ends_with("{,")
            })
            .count();
        assert_eq!(
            n, fields,
            "number of parameters in the table vs fields of Params"
        );
        let dq = format!("{q:#?}");
        let dd = format!("{:#?}", Params::default());
        let diff = dq.lines().zip(dd.lines()).filter(|(a, b)| a != b).count();
        assert_eq!(
            diff, fields,
            "every field of Params must be changed through the table"
        );
    }

    #[test]
    fn range_message_names_variable_and_range() {
        let v = by_name("contact.friction").unwrap();
        let e = v.check_real(2.0).unwrap_err();
        assert!(
            e.contains("contact.friction") && e.contains("[0.0, 1.5]"),
            "{e}"
        );
        assert!(v.check_real(f64::NAN).is_err());
    }

    #[test]
    fn guid_is_stable_format() {
        let g = guid();
        assert_eq!(g.len(), 38);
        assert!(g.starts_with('{') && g.ends_with('}'));
    }
}
