//! FMI 2.0 C types (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`) in Rust, with Rust-style
//! names (`Fmi2Status` for `fmi2Status`...). Enumerations are passed as `c_int` and checked,
//! so an out-of-range value from the importer is an error, not undefined behaviour.

use std::ffi::{c_char, c_int, c_uint, c_void};

pub type Fmi2Component = *mut c_void;
pub type Fmi2ComponentEnvironment = *mut c_void;
pub type Fmi2FmuState = *mut c_void;
pub type Fmi2ValueReference = c_uint;
pub type Fmi2Real = f64;
pub type Fmi2Integer = c_int;
pub type Fmi2Boolean = c_int;
pub type Fmi2Char = c_char;
pub type Fmi2String = *const Fmi2Char;
pub type Fmi2Byte = c_char;

/// `fmi2Status` (a C enum).
pub type Fmi2Status = c_int;
pub const FMI2_OK: Fmi2Status = 0;
pub const FMI2_WARNING: Fmi2Status = 1;
pub const FMI2_DISCARD: Fmi2Status = 2;
pub const FMI2_ERROR: Fmi2Status = 3;
pub const FMI2_FATAL: Fmi2Status = 4;
pub const FMI2_PENDING: Fmi2Status = 5;

/// `fmi2Type`.
pub type Fmi2Type = c_int;
pub const FMI2_MODEL_EXCHANGE: Fmi2Type = 0;
pub const FMI2_CO_SIMULATION: Fmi2Type = 1;

/// `fmi2StatusKind`.
pub type Fmi2StatusKind = c_int;
pub const FMI2_DO_STEP_STATUS: Fmi2StatusKind = 0;
pub const FMI2_PENDING_STATUS: Fmi2StatusKind = 1;
pub const FMI2_LAST_SUCCESSFUL_TIME: Fmi2StatusKind = 2;
pub const FMI2_TERMINATED: Fmi2StatusKind = 3;

pub const FMI2_TRUE: Fmi2Boolean = 1;
pub const FMI2_FALSE: Fmi2Boolean = 0;

/// `fmi2CallbackLogger`: `void (*)(fmi2ComponentEnvironment, fmi2String instanceName,
/// fmi2Status, fmi2String category, fmi2String message, ...)`. The FMU always calls it with a
/// fully formatted, printf-escaped message as the format string and no variadic arguments.
pub type Fmi2CallbackLogger = unsafe extern "C" fn(
    Fmi2ComponentEnvironment,
    Fmi2String,
    Fmi2Status,
    Fmi2String,
    Fmi2String,
    ...
);
pub type Fmi2CallbackAllocateMemory = unsafe extern "C" fn(usize, usize) -> *mut c_void;
pub type Fmi2CallbackFreeMemory = unsafe extern "C" fn(*mut c_void);
pub type Fmi2StepFinished = unsafe extern "C" fn(Fmi2ComponentEnvironment, Fmi2Status);

/// `fmi2CallbackFunctions` (function pointers may be NULL: `Option` of a fn pointer has the
/// same layout as a nullable C function pointer).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct Fmi2CallbackFunctions {
    pub logger: Option<Fmi2CallbackLogger>,
    pub allocate_memory: Option<Fmi2CallbackAllocateMemory>,
    pub free_memory: Option<Fmi2CallbackFreeMemory>,
    pub step_finished: Option<Fmi2StepFinished>,
    pub component_environment: Fmi2ComponentEnvironment,
}

// ---- Function-pointer types of the entry points (fmi2FunctionTypes.h), for code that loads
// the library (the C-ABI tests, `fmu_build`'s runner) ----

pub type InstantiateFn = unsafe extern "C" fn(
    Fmi2String,
    Fmi2Type,
    Fmi2String,
    Fmi2String,
    *const Fmi2CallbackFunctions,
    Fmi2Boolean,
    Fmi2Boolean,
) -> Fmi2Component;
pub type SetupFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2Boolean, f64, f64, Fmi2Boolean, f64) -> Fmi2Status;
pub type CompFn = unsafe extern "C" fn(Fmi2Component) -> Fmi2Status;
pub type FreeFn = unsafe extern "C" fn(Fmi2Component);
pub type DoStepFn = unsafe extern "C" fn(Fmi2Component, f64, f64, Fmi2Boolean) -> Fmi2Status;
pub type GetRealFn = unsafe extern "C" fn(Fmi2Component, *const u32, usize, *mut f64) -> Fmi2Status;
pub type SetRealFn =
    unsafe extern "C" fn(Fmi2Component, *const u32, usize, *const f64) -> Fmi2Status;
pub type GetIntFn = unsafe extern "C" fn(Fmi2Component, *const u32, usize, *mut i32) -> Fmi2Status;
pub type SetIntFn =
    unsafe extern "C" fn(Fmi2Component, *const u32, usize, *const i32) -> Fmi2Status;
pub type GetStrFn =
    unsafe extern "C" fn(Fmi2Component, *const u32, usize, *mut Fmi2String) -> Fmi2Status;
pub type SetStrFn =
    unsafe extern "C" fn(Fmi2Component, *const u32, usize, *const Fmi2String) -> Fmi2Status;
pub type GetStateFn = unsafe extern "C" fn(Fmi2Component, *mut Fmi2FmuState) -> Fmi2Status;
pub type SetStateFn = unsafe extern "C" fn(Fmi2Component, Fmi2FmuState) -> Fmi2Status;
pub type SerSizeFn = unsafe extern "C" fn(Fmi2Component, Fmi2FmuState, *mut usize) -> Fmi2Status;
pub type SerFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2FmuState, *mut c_char, usize) -> Fmi2Status;
pub type DeSerFn =
    unsafe extern "C" fn(Fmi2Component, *const c_char, usize, *mut Fmi2FmuState) -> Fmi2Status;
pub type StatusFn = unsafe extern "C" fn(Fmi2Component, Fmi2StatusKind, *mut i32) -> Fmi2Status;
pub type RealStatusFn = unsafe extern "C" fn(Fmi2Component, Fmi2StatusKind, *mut f64) -> Fmi2Status;
pub type DebugFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2Boolean, usize, *const Fmi2String) -> Fmi2Status;
pub type StrFn = unsafe extern "C" fn() -> *const c_char;
pub type StrStatusFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2StatusKind, *mut Fmi2String) -> Fmi2Status;
pub type DirDerFn = unsafe extern "C" fn(
    Fmi2Component,
    *const u32,
    usize,
    *const u32,
    usize,
    *const f64,
    *mut f64,
) -> Fmi2Status;
pub type InDerFn =
    unsafe extern "C" fn(Fmi2Component, *const u32, usize, *const i32, *const f64) -> Fmi2Status;
pub type OutDerFn =
    unsafe extern "C" fn(Fmi2Component, *const u32, usize, *const i32, *mut f64) -> Fmi2Status;
