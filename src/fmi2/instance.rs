//! The FMU instance object behind an `fmi2Component`: state machine, logger, parameters,
//! inputs, the [`Simulation`], saved FMU states, and the get/set dispatch over the variable
//! table.
//!
//! Error policy: every `fmi2Error` moves the instance to the `Error` state (see the module
//! doc of [`crate::fmi2`] for the reasons and the calls allowed there). A refused value (NULL
//! argument, unknown value reference, wrong type, out of range, fixed parameter in step mode)
//! is not applied; the values of a multi-element set before it are. The bodies here only log
//! and return the status; the transition is made by the one wrapper `with_instance`.

use super::state_io::{self, SavedState};
use super::types::*;
use super::ModelState;
use crate::params::Params;
use crate::simulation::{Outputs, SimError, Simulation};
use crate::variables::{self, Access, VarType, VariableDef};
use std::cell::RefCell;
use std::ffi::{CStr, CString};
use std::path::PathBuf;

/// Log category indices (order of `model_description::LOG_CATEGORIES`).
pub const LOG_EVENTS: usize = 0;
pub const LOG_WARNING: usize = 1;
pub const LOG_ERROR: usize = 2;
pub const LOG_FATAL: usize = 3;
pub const LOG_ALL: usize = 4;

const CATEGORY_NAMES: [&CStr; 5] = [
    c"logEvents",
    c"logStatusWarning",
    c"logStatusError",
    c"logStatusFatal",
    c"logAll",
];

/// Absolute part of the communication-point tolerance (s).
pub const TIME_TOL_ABS: f64 = 1e-9;
/// Relative part of the communication-point tolerance.
pub const TIME_TOL_REL: f64 = 1e-9;

/// Escapes a message for use as a printf format string (`%` -> `%%`) and removes NUL bytes.
pub fn escape_printf(msg: &str) -> CString {
    let s: String = msg.replace('\0', "").replace('%', "%%");
    CString::new(s).unwrap_or_default()
}

/// Sends one message to an importer's logger (if any). The message is passed as the format
/// string, already escaped, with no variadic arguments.
pub(crate) fn log_raw(
    logger: Option<Fmi2CallbackLogger>,
    env: Fmi2ComponentEnvironment,
    name: &CStr,
    status: Fmi2Status,
    category: usize,
    msg: &str,
) {
    if let Some(f) = logger {
        let m = escape_printf(msg);
        // SAFETY: the importer promised a valid logger; all strings are NUL-terminated and
        // live for the duration of the call.
        unsafe {
            f(
                env,
                name.as_ptr(),
                status,
                CATEGORY_NAMES[category].as_ptr(),
                m.as_ptr(),
            )
        };
    }
}

/// One FMU instance.
#[derive(Debug)]
pub struct Instance {
    pub name: CString,
    pub logger: Option<Fmi2CallbackLogger>,
    pub env: Fmi2ComponentEnvironment,
    pub logging_on: bool,
    pub categories: [bool; 5],
    pub state: ModelState,
    pub resource_dir: PathBuf,
    pub params: Params,
    pub torque: [f64; 4],
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub sim: Option<Simulation>,
    /// True when `params` changed after `sim` was built (initialisation mode only).
    pub sim_stale: bool,
    /// Storage of the strings returned by the last `fmi2GetString` (valid until the next call).
    pub strings: Vec<CString>,
    /// FMU states allocated by this instance and not yet freed.
    pub saved: Vec<*mut SavedState>,
    /// The last error or fatal message logged (the cause recorded when entering `Error`).
    pub last_error: RefCell<String>,
    /// Why the instance entered the `Error` or `Fatal` state (None in the other states).
    pub error_cause: Option<String>,
}

impl Instance {
    /// A new instance in state `Instantiated` with default parameters.
    pub fn new(
        name: CString,
        logger: Option<Fmi2CallbackLogger>,
        env: Fmi2ComponentEnvironment,
        logging_on: bool,
        resource_dir: PathBuf,
    ) -> Self {
        Self {
            name,
            logger,
            env,
            logging_on,
            categories: [true; 5],
            state: ModelState::Instantiated,
            resource_dir,
            params: Params::default(),
            torque: [0.0; 4],
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
            sim: None,
            sim_stale: true,
            strings: Vec::new(),
            saved: Vec::new(),
            last_error: RefCell::new(String::new()),
            error_cause: None,
        }
    }

    /// True when a message of this category would reach the logger (warnings, errors and
    /// fatal messages always: a function returning fmi2Warning has reported why).
    pub fn wants(&self, category: usize) -> bool {
        self.logger.is_some()
            && (category == LOG_WARNING
                || category == LOG_ERROR
                || category == LOG_FATAL
                || (self.logging_on && (self.categories[category] || self.categories[LOG_ALL])))
    }

    /// Logs a message (warnings, errors and fatal always, others when enabled).
    /// Error and fatal messages name parameters by their FMI variable names
    /// ([`super::names::to_fmi_names`]) and are kept as the last error.
    pub fn log(&self, status: Fmi2Status, category: usize, msg: &str) {
        if status == FMI2_ERROR || status == FMI2_FATAL {
            let msg = super::names::to_fmi_names(msg);
            if self.wants(category) {
                log_raw(self.logger, self.env, &self.name, status, category, &msg);
            }
            *self.last_error.borrow_mut() = msg;
        } else if self.wants(category) {
            log_raw(self.logger, self.env, &self.name, status, category, msg);
        }
    }

    pub fn log_error(&self, msg: &str) {
        self.log(FMI2_ERROR, LOG_ERROR, msg);
    }

    pub fn log_event(&self, msg: &str) {
        self.log(FMI2_OK, LOG_EVENTS, msg);
    }

    /// Back to `Instantiated` with default start values (fmi2Reset). Logger settings and
    /// saved FMU states (owned by the importer) are kept.
    pub fn reset(&mut self) {
        self.state = ModelState::Instantiated;
        self.params = Params::default();
        self.torque = [0.0; 4];
        self.start_time = 0.0;
        self.stop_time = None;
        self.tolerance = None;
        self.sim = None;
        self.sim_stale = true;
        self.strings.clear();
        self.error_cause = None;
    }

    /// Current model time (s): start time plus the simulation's step-count time.
    pub fn time(&self) -> f64 {
        self.start_time + self.sim.as_ref().map_or(0.0, |s| s.time())
    }

    /// Builds the simulation from the current parameters if needed (validating them first).
    pub fn ensure_sim(&mut self) -> Result<(), String> {
        if self.sim.is_some() && !self.sim_stale {
            return Ok(());
        }
        variables::validate_params(&self.params)?;
        self.check_resources()?;
        let mut sim = Simulation::new(self.params.clone(), &self.resource_dir)
            .map_err(|e| format!("building the simulation failed: {e}"))?;
        for (i, &t) in self.torque.iter().enumerate() {
            sim.set_torque(i, t);
        }
        self.sim = Some(sim);
        self.sim_stale = false;
        Ok(())
    }

    /// Checks that the resource files named by the parameters (profiles, optional layout
    /// table) exist and are readable in the resource directory, so that a missing file is a
    /// clear initialisation error naming the parameter and the path.
    fn check_resources(&self) -> Result<(), String> {
        let files = [
            ("contact.wheel_profile", &self.params.contact.wheel_profile),
            ("contact.rail_profile", &self.params.contact.rail_profile),
            ("track.layout.table", &self.params.layout.table),
        ];
        for (name, file) in files {
            if file.is_empty() {
                continue;
            }
            let p = self.resource_dir.join(file);
            if let Err(e) = std::fs::File::open(&p) {
                return Err(format!(
                    "{name} = \"{file}\": cannot read resource file {}: {e}",
                    p.display()
                ));
            }
        }
        Ok(())
    }

    fn outputs(&mut self) -> Result<&Outputs, String> {
        if self.state == ModelState::InitializationMode {
            self.ensure_sim()?;
        }
        match &self.sim {
            Some(s) => Ok(s.outputs()),
            None => Err("outputs are not available: the simulation was not initialised".into()),
        }
    }

    fn var(vr: u32, ty: VarType) -> Result<&'static VariableDef, String> {
        let v = variables::by_vr(vr).ok_or_else(|| format!("unknown value reference {vr}"))?;
        if v.var_type != ty {
            return Err(format!(
                "value reference {vr} ({}) is a {} variable, not a {}",
                v.name,
                v.var_type.as_str(),
                ty.as_str()
            ));
        }
        Ok(v)
    }

    /// Whether parameters (non-tunable) may be set now.
    fn before_init_done(&self) -> bool {
        matches!(
            self.state,
            ModelState::Instantiated | ModelState::InitializationMode
        )
    }

    fn fixed_refused(v: &VariableDef) -> String {
        format!(
            "{} is a fixed parameter: it can only be set before fmi2ExitInitializationMode \
             (tunable: contact.friction, wear.mileage_factor)",
            v.name
        )
    }

    pub fn get_real(&mut self, vr: u32) -> Result<f64, String> {
        let v = Self::var(vr, VarType::Real)?;
        match v.access {
            Access::RealParam { get, .. } => Ok(get(&self.params)),
            Access::Torque { index } => Ok(self.torque[index]),
            Access::RealOutput { get, ix } => Ok(get(self.outputs()?, ix)),
            Access::OnDemandOutput { get, ix } => {
                // builds the simulation in initialization mode, or reports that there is none
                self.outputs()?;
                let sim = self
                    .sim
                    .as_mut()
                    .ok_or("the simulation was not initialised")?;
                sim.refresh_indicators();
                Ok(get(sim.outputs(), ix))
            }
            _ => Err(format!("{}: no Real accessor", v.name)),
        }
    }

    pub fn set_real(&mut self, vr: u32, x: f64) -> Result<(), String> {
        let v = Self::var(vr, VarType::Real)?;
        match v.access {
            Access::RealParam { set, tune, .. } => {
                v.check_real(x)?;
                if self.before_init_done() {
                    set(&mut self.params, x);
                    self.sim_stale = true;
                    Ok(())
                } else if let Some(tune) = tune {
                    set(&mut self.params, x);
                    if let Some(sim) = self.sim.as_mut() {
                        tune(sim, x);
                    }
                    Ok(())
                } else {
                    Err(Self::fixed_refused(v))
                }
            }
            Access::Torque { index } => {
                if !x.is_finite() {
                    return Err(format!("{} = {x}: value must be finite", v.name));
                }
                self.torque[index] = x;
                if let Some(sim) = self.sim.as_mut() {
                    sim.set_torque(index, x);
                }
                Ok(())
            }
            _ => Err(format!("{} is an output and cannot be set", v.name)),
        }
    }

    pub fn get_integer(&mut self, vr: u32) -> Result<i32, String> {
        let v = Self::var(vr, VarType::Integer)?;
        match v.access {
            Access::IntParam { get, .. } => Ok(get(&self.params)),
            Access::IntOutput { get, ix } => Ok(get(self.outputs()?, ix)),
            _ => Err(format!("{}: no Integer accessor", v.name)),
        }
    }

    pub fn set_integer(&mut self, vr: u32, x: i32) -> Result<(), String> {
        let v = Self::var(vr, VarType::Integer)?;
        match v.access {
            Access::IntParam { set, .. } => {
                v.check_int(x)?;
                if !self.before_init_done() {
                    return Err(Self::fixed_refused(v));
                }
                set(&mut self.params, x);
                self.sim_stale = true;
                Ok(())
            }
            _ => Err(format!("{} is an output and cannot be set", v.name)),
        }
    }

    pub fn get_boolean(&mut self, vr: u32) -> Result<bool, String> {
        let v = Self::var(vr, VarType::Boolean)?;
        match v.access {
            Access::BoolParam { get, .. } => Ok(get(&self.params)),
            _ => Err(format!("{}: no Boolean accessor", v.name)),
        }
    }

    pub fn set_boolean(&mut self, vr: u32, x: bool) -> Result<(), String> {
        let v = Self::var(vr, VarType::Boolean)?;
        match v.access {
            Access::BoolParam { set, .. } => {
                if !self.before_init_done() {
                    return Err(Self::fixed_refused(v));
                }
                set(&mut self.params, x);
                self.sim_stale = true;
                Ok(())
            }
            _ => Err(format!("{} cannot be set", v.name)),
        }
    }

    pub fn get_string(&mut self, vr: u32) -> Result<CString, String> {
        let v = Self::var(vr, VarType::String)?;
        match v.access {
            Access::StringParam { get, .. } => {
                CString::new(get(&self.params)).map_err(|_| format!("{}: contains NUL", v.name))
            }
            _ => Err(format!("{}: no String accessor", v.name)),
        }
    }

    pub fn set_string(&mut self, vr: u32, x: &str) -> Result<(), String> {
        let v = Self::var(vr, VarType::String)?;
        match v.access {
            Access::StringParam { set, .. } => {
                variables::check_string(v, x)?;
                if !self.before_init_done() {
                    return Err(Self::fixed_refused(v));
                }
                set(&mut self.params, x);
                self.sim_stale = true;
                Ok(())
            }
            _ => Err(format!("{} cannot be set", v.name)),
        }
    }

    /// fmi2DoStep body (state already checked to be StepComplete).
    pub fn do_step(&mut self, cp: f64, h: f64) -> Fmi2Status {
        if !(h > 0.0 && h.is_finite()) {
            self.log_error(&format!(
                "fmi2DoStep: communicationStepSize = {h} must be finite and > 0"
            ));
            return FMI2_ERROR;
        }
        let now = self.time();
        let tol = TIME_TOL_ABS + TIME_TOL_REL * now.abs().max(cp.abs());
        if !cp.is_finite() || (cp - now).abs() > tol {
            self.log_error(&format!(
                "fmi2DoStep: currentCommunicationPoint = {cp} does not match the FMU time {now} \
                 (tolerance {tol:e} s)"
            ));
            return FMI2_ERROR;
        }
        if let Some(stop) = self.stop_time {
            if now + h > stop + TIME_TOL_ABS + TIME_TOL_REL * stop.abs() {
                self.log_error(&format!(
                    "fmi2DoStep: step to {} goes past stopTime = {stop}",
                    now + h
                ));
                return FMI2_ERROR;
            }
        }
        let Some(sim) = self.sim.as_mut() else {
            self.log_error("fmi2DoStep: no simulation (internal error)");
            return FMI2_ERROR;
        };
        match sim.do_step(h) {
            Ok(()) => {
                if self.wants(LOG_EVENTS) {
                    self.log_event(&format!("fmi2DoStep: t = {} -> {}", now, self.time()));
                }
                FMI2_OK
            }
            Err(e) => {
                let what = match e {
                    SimError::Unstable(_) => "the simulation became unstable",
                    _ => "the step failed",
                };
                self.log_error(&format!("fmi2DoStep at t = {now}: {what}: {e}"));
                FMI2_ERROR
            }
        }
    }

    /// Snapshot of everything needed to resume.
    pub fn snapshot(&self) -> SavedState {
        SavedState {
            mode: self.state.bits(),
            params: self.params.clone(),
            torque: self.torque,
            start_time: self.start_time,
            stop_time: self.stop_time,
            tolerance: self.tolerance,
            sim: if self.sim_stale {
                None
            } else {
                self.sim.clone()
            },
        }
    }

    /// Restores a snapshot (the state machine returns to the saved mode).
    pub fn restore(&mut self, s: &SavedState) -> Result<(), String> {
        let mode = s
            .model_state()
            .ok_or_else(|| format!("FMU state has an invalid mode {}", s.mode))?;
        if matches!(
            mode,
            ModelState::StartAndEnd | ModelState::StepInProgress | ModelState::Fatal
        ) {
            return Err(format!(
                "FMU state has the mode {mode:?}, which cannot be restored"
            ));
        }
        variables::validate_params(&s.params)?;
        if matches!(
            mode,
            ModelState::StepComplete | ModelState::Terminated | ModelState::StepFailed
        ) && s.sim.is_none()
        {
            return Err("FMU state has no simulation although initialisation was done".into());
        }
        self.state = mode;
        self.params = s.params.clone();
        self.torque = s.torque;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.tolerance = s.tolerance;
        self.sim = s.sim.clone();
        self.sim_stale = self.sim.is_none();
        if mode != ModelState::Error {
            self.error_cause = None;
        }
        Ok(())
    }

    /// True when `p` is an FMU state allocated by this instance and not freed.
    pub fn owns(&self, p: *mut SavedState) -> bool {
        !p.is_null() && self.saved.contains(&p)
    }

    /// Serializes the state `p` (must be owned).
    pub(crate) fn serialize(&self, p: *mut SavedState) -> Result<Vec<u8>, String> {
        if !self.owns(p) {
            return Err("unknown FMU state (not created by this instance or already freed)".into());
        }
        // SAFETY: `p` is one of our live boxes.
        state_io::encode(unsafe { &*p }, variables::guid())
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        for p in self.saved.drain(..) {
            // SAFETY: every pointer in `saved` came from Box::into_raw and was not freed.
            drop(unsafe { Box::from_raw(p) });
        }
    }
}
