#![allow(dead_code)]
//! Shared harness of the C-ABI tests (`mod common;` in each test target): the FMU's 34
//! functions through the built shared library (`liblocotrackwear.so`, loaded with
//! `libc::dlopen`), not through the Rust API, a capturing logger and an instance wrapper. The library is the cdylib that cargo builds next
//! to this test binary (`target/<profile>/liblocotrackwear.so`; `cargo test --release` builds
//! it because the root package is selected). Names and value references are looked up in the
//! variable table (the same table that generates modelDescription.xml).
//!
//! The logger: FMI declares it variadic; stable Rust cannot define variadic functions, so the
//! test logger is a non-variadic `extern "C" fn` taking the five fixed arguments. That is sound
//! because the FMU calls the logger with the message already formatted and printf-escaped as
//! the format string and no variadic arguments; the logger reads only the fixed arguments.

use locotrackwear::fmi2::types::*;
use locotrackwear::variables;
use std::ffi::{c_char, c_void, CStr, CString};
use std::path::PathBuf;
use std::sync::{Mutex, OnceLock};

/// The 30 functions that take an instance, fmi2FreeInstance apart.
pub const INSTANCE_FUNCTIONS: [&str; 30] = [
    "fmi2SetDebugLogging",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// The FMI functions of the loaded library.
pub struct Fmu {
    pub instantiate: InstantiateFn,
    pub setup: SetupFn,
    pub enter: CompFn,
    pub exit: CompFn,
    pub terminate: CompFn,
    pub reset: CompFn,
    pub cancel: CompFn,
    pub free: FreeFn,
    pub do_step: DoStepFn,
    pub get_real: GetRealFn,
    pub set_real: SetRealFn,
    pub get_int: GetIntFn,
    pub set_int: SetIntFn,
    pub get_str: GetStrFn,
    pub set_str: SetStrFn,
    pub get_state: GetStateFn,
    pub set_state: SetStateFn,
    pub free_state: GetStateFn,
    pub ser_size: SerSizeFn,
    pub ser: SerFn,
    pub deser: DeSerFn,
    pub get_status: StatusFn,
    pub get_real_status: RealStatusFn,
    pub set_debug: DebugFn,
    pub types_platform: StrFn,
    pub version: StrFn,
    pub get_bool: GetIntFn,
    pub set_bool: SetIntFn,
    pub get_int_status: StatusFn,
    pub get_bool_status: StatusFn,
    pub get_str_status: StrStatusFn,
    pub dir_der: DirDerFn,
    pub in_der: InDerFn,
    pub out_der: OutDerFn,
}

// SAFETY: function pointers into a library that is never unloaded.
unsafe impl Send for Fmu {}
unsafe impl Sync for Fmu {}

/// The cdylib built by the same `cargo test` invocation: cargo writes it to
/// `target/<profile>/deps/liblocotrackwear.so`, next to this test executable (the copy in
/// `target/<profile>/` is only refreshed by `cargo build` and may be stale, so it is not used).
pub fn so_path() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let p = exe.parent().unwrap().join("liblocotrackwear.so");
    assert!(
        p.exists(),
        "{} not found: run `cargo test` from the workspace root (it builds the cdylib)",
        p.display()
    );
    p
}

/// Reinterprets a `dlsym` result as a function pointer of type `T`.
pub unsafe fn fn_ptr<T: Copy>(p: *mut c_void) -> T {
    assert_eq!(std::mem::size_of::<T>(), std::mem::size_of::<*mut c_void>());
    std::mem::transmute_copy(&p)
}

pub fn fmu() -> &'static Fmu {
    static F: OnceLock<Fmu> = OnceLock::new();
    F.get_or_init(|| unsafe {
        let path = CString::new(so_path().to_string_lossy().as_bytes()).unwrap();
        let h = libc::dlopen(path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL);
        assert!(!h.is_null(), "dlopen failed");
        macro_rules! s {
            ($n:literal) => {{
                let c = CString::new($n).unwrap();
                let p = libc::dlsym(h, c.as_ptr());
                assert!(!p.is_null(), "missing symbol {}", $n);
                fn_ptr(p)
            }};
        }
        Fmu {
            instantiate: s!("fmi2Instantiate"),
            setup: s!("fmi2SetupExperiment"),
            enter: s!("fmi2EnterInitializationMode"),
            exit: s!("fmi2ExitInitializationMode"),
            terminate: s!("fmi2Terminate"),
            reset: s!("fmi2Reset"),
            cancel: s!("fmi2CancelStep"),
            free: s!("fmi2FreeInstance"),
            do_step: s!("fmi2DoStep"),
            get_real: s!("fmi2GetReal"),
            set_real: s!("fmi2SetReal"),
            get_int: s!("fmi2GetInteger"),
            set_int: s!("fmi2SetInteger"),
            get_str: s!("fmi2GetString"),
            set_str: s!("fmi2SetString"),
            get_state: s!("fmi2GetFMUstate"),
            set_state: s!("fmi2SetFMUstate"),
            free_state: s!("fmi2FreeFMUstate"),
            ser_size: s!("fmi2SerializedFMUstateSize"),
            ser: s!("fmi2SerializeFMUstate"),
            deser: s!("fmi2DeSerializeFMUstate"),
            get_status: s!("fmi2GetStatus"),
            get_real_status: s!("fmi2GetRealStatus"),
            set_debug: s!("fmi2SetDebugLogging"),
            types_platform: s!("fmi2GetTypesPlatform"),
            version: s!("fmi2GetVersion"),
            get_bool: s!("fmi2GetBoolean"),
            set_bool: s!("fmi2SetBoolean"),
            get_int_status: s!("fmi2GetIntegerStatus"),
            get_bool_status: s!("fmi2GetBooleanStatus"),
            get_str_status: s!("fmi2GetStringStatus"),
            dir_der: s!("fmi2GetDirectionalDerivative"),
            in_der: s!("fmi2SetRealInputDerivatives"),
            out_der: s!("fmi2GetRealOutputDerivatives"),
        }
    })
}

/// Messages received by the logger of one instance (the component environment points here).
#[derive(Default)]
pub struct Log(pub Mutex<Vec<(i32, String, String)>>);

impl Log {
    pub fn contains(&self, s: &str) -> bool {
        self.0.lock().unwrap().iter().any(|(_, _, m)| m.contains(s))
    }
    pub fn last(&self) -> String {
        self.0
            .lock()
            .unwrap()
            .last()
            .map(|x| x.2.clone())
            .unwrap_or_default()
    }
    /// Every message, one per line.
    pub fn all(&self) -> String {
        self.0
            .lock()
            .unwrap()
            .iter()
            .map(|x| x.2.as_str())
            .collect::<Vec<_>>()
            .join("\n")
    }
    pub fn clear(&self) {
        self.0.lock().unwrap().clear();
    }
}

pub extern "C" fn test_logger(
    env: *mut c_void,
    _name: *const c_char,
    status: Fmi2Status,
    category: *const c_char,
    message: *const c_char,
) {
    let log = unsafe { &*(env as *const Log) };
    let s = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    log.0
        .lock()
        .unwrap()
        .push((status, s(category), s(message)));
}

pub fn callbacks(log: &Log) -> Fmi2CallbackFunctions {
    Fmi2CallbackFunctions {
        // SAFETY: see the module doc: the FMU passes no variadic arguments.
        logger: Some(unsafe {
            std::mem::transmute::<
                extern "C" fn(*mut c_void, *const c_char, Fmi2Status, *const c_char, *const c_char),
                Fmi2CallbackLogger,
            >(test_logger)
        }),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: log as *const Log as *mut c_void,
    }
}

pub fn resource_uri() -> CString {
    let d = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu_build/resources");
    std::fs::create_dir_all(&d).unwrap();
    let s = d.to_string_lossy().replace('%', "%25").replace(' ', "%20");
    CString::new(format!("file://{s}")).unwrap()
}

pub fn guid() -> CString {
    CString::new(variables::guid()).unwrap()
}

pub fn vr(name: &str) -> u32 {
    variables::by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

/// Value references of every Real output.
pub fn real_outputs() -> Vec<u32> {
    variables::table()
        .iter()
        .filter(|v| {
            v.causality == variables::Causality::Output && v.var_type == variables::VarType::Real
        })
        .map(|v| v.value_reference)
        .collect()
}

/// Bit patterns of a run's outputs (for exact comparison, NaN-safe).
pub fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// An instance with its own log, freed on drop.
pub struct Inst {
    pub c: Fmi2Component,
    pub log: Box<Log>,
    pub _cb: Box<Fmi2CallbackFunctions>,
    pub name: String,
}

impl Default for Inst {
    fn default() -> Self {
        Self::new()
    }
}

impl Inst {
    pub fn new() -> Self {
        Self::named("test")
    }

    /// An instance with this `instanceName`.
    pub fn named(name: &str) -> Self {
        let log = Box::<Log>::default();
        let cb = Box::new(callbacks(&log));
        let name = CString::new(name).unwrap();
        let c = unsafe {
            (fmu().instantiate)(
                name.as_ptr(),
                FMI2_CO_SIMULATION,
                guid().as_ptr(),
                resource_uri().as_ptr(),
                &*cb,
                FMI2_FALSE,
                FMI2_FALSE,
            )
        };
        assert!(!c.is_null(), "fmi2Instantiate failed: {}", log.last());
        Self {
            c,
            log,
            _cb: cb,
            name: name.to_string_lossy().into_owned(),
        }
    }

    pub fn initialised(stop: Option<f64>) -> Self {
        Self::initialised_named("test", stop)
    }

    /// Instantiated, set up (start 0, optional stop time), initialised: state StepComplete.
    pub fn initialised_named(name: &str, stop: Option<f64>) -> Self {
        let i = Self::named(name);
        let f = fmu();
        unsafe {
            let (d, t) = stop.map_or((FMI2_FALSE, 0.0), |t| (FMI2_TRUE, t));
            assert_eq!((f.setup)(i.c, FMI2_FALSE, 0.0, 0.0, d, t), FMI2_OK);
            assert_eq!((f.enter)(i.c), FMI2_OK);
            assert_eq!((f.exit)(i.c), FMI2_OK, "{}", i.log.last());
        }
        i
    }

    pub fn get_real(&self, vr: u32) -> (Fmi2Status, f64) {
        let mut v = f64::NAN;
        let s = unsafe { (fmu().get_real)(self.c, &vr, 1, &mut v) };
        (s, v)
    }

    pub fn set_real(&self, vr: u32, v: f64) -> Fmi2Status {
        unsafe { (fmu().set_real)(self.c, &vr, 1, &v) }
    }

    pub fn step(&self, t: f64, h: f64) -> Fmi2Status {
        unsafe { (fmu().do_step)(self.c, t, h, FMI2_TRUE) }
    }

    /// Runs n steps of h from t0 and returns every Real output after each step.
    pub fn run(&self, t0: f64, h: f64, n: usize) -> Vec<f64> {
        let outs = real_outputs();
        let mut all = Vec::new();
        let mut buf = vec![0.0; outs.len()];
        for k in 0..n {
            assert_eq!(
                self.step(t0 + k as f64 * h, h),
                FMI2_OK,
                "{}",
                self.log.last()
            );
            let s =
                unsafe { (fmu().get_real)(self.c, outs.as_ptr(), outs.len(), buf.as_mut_ptr()) };
            assert_eq!(s, FMI2_OK);
            all.extend_from_slice(&buf);
        }
        all
    }

    /// The state as the FMU reports it, probed with `fmi2CancelStep` (never legal here): in
    /// `Error` and `Fatal` the refusal names the state and nothing changes; in any other state
    /// the probe itself is an error, so this is for instances believed to be in `Error` or
    /// `Fatal` (it returns the reported state name, e.g. "Error", "Fatal", "StepComplete").
    pub fn probe_state(&self) -> String {
        self.log.clear();
        // (fmi2Terminate for an instance armed to panic in fmi2CancelStep: fmi_panic.rs.)
        let probe = if self.name == "panic-in:fmi2CancelStep" {
            fmu().terminate
        } else {
            fmu().cancel
        };
        assert_eq!(unsafe { probe(self.c) }, FMI2_ERROR, "{}", self.log.all());
        let m = self.log.all();
        if m.contains("not allowed in the Error state") {
            "Error".into()
        } else if m.contains("Fatal state") {
            "Fatal".into()
        } else if let Some(i) = m.find("illegal call in state ") {
            m[i + 22..]
                .split_whitespace()
                .next()
                .unwrap_or("")
                .to_string()
        } else {
            panic!("unexpected refusal message: {m}")
        }
    }

    /// Saves the current FMU state (a new state pointer).
    pub fn get_state(&self) -> Fmi2FmuState {
        let mut st: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(
            unsafe { (fmu().get_state)(self.c, &mut st) },
            FMI2_OK,
            "{}",
            self.log.last()
        );
        st
    }

    pub fn serialize_state(&self, st: Fmi2FmuState) -> Vec<u8> {
        let f = fmu();
        let mut n = 0usize;
        unsafe {
            assert_eq!((f.ser_size)(self.c, st, &mut n), FMI2_OK);
            let mut b = vec![0u8; n];
            assert_eq!(
                (f.ser)(self.c, st, b.as_mut_ptr() as *mut c_char, n),
                FMI2_OK
            );
            b
        }
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        unsafe { (fmu().free)(self.c) };
    }
}

/// Re-signs a serialized state after editing its header (fixes the checksum).
pub fn fix_checksum(b: &mut [u8]) {
    let g = u16::from_le_bytes([b[12], b[13]]) as usize;
    let header_end = 22 + g;
    let h = locotrackwear::fmi2::state_io::fnv1a_64(
        locotrackwear::fmi2::state_io::fnv1a_64(
            locotrackwear::fmi2::state_io::FNV_OFFSET,
            &b[..header_end],
        ),
        &b[header_end + 8..],
    );
    b[header_end..header_end + 8].copy_from_slice(&h.to_le_bytes());
}
