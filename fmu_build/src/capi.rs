//! The FMU loaded through its FMI 2.0 C ABI: `dlopen` of the packaged `.so`, the entry points
//! `fmu_build run` calls, and unpacking of the `.fmu` archive.

use locotrackwear::fmi2::types::*;
use std::ffi::{c_char, c_void, CStr, CString};
use std::fs;
use std::io::Read;
use std::path::Path;

/// Logger passed to the FMU. FMI declares the logger variadic; the FMU calls it with a
/// pre-formatted, printf-escaped message as the format string and NO variadic arguments, so
/// this non-variadic function reads only the fixed arguments (documented ABI use).
extern "C" fn logger(
    _env: *mut c_void,
    name: *const c_char,
    status: Fmi2Status,
    category: *const c_char,
    message: *const c_char,
) {
    let s = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            // SAFETY: the FMU passes NUL-terminated strings.
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    eprintln!(
        "[{}] {} {}: {}",
        s(name),
        status,
        s(category),
        s(message).replace("%%", "%")
    );
}

/// The callbacks handed to `fmi2Instantiate` (logger only).
pub fn callbacks() -> Fmi2CallbackFunctions {
    Fmi2CallbackFunctions {
        // SAFETY: see `logger`: called with no variadic arguments.
        logger: Some(unsafe {
            std::mem::transmute::<
                extern "C" fn(*mut c_void, *const c_char, Fmi2Status, *const c_char, *const c_char),
                Fmi2CallbackLogger,
            >(logger)
        }),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    }
}

struct Lib {
    handle: *mut c_void,
}

impl Lib {
    fn open(path: &Path) -> Result<Self, String> {
        let c = CString::new(path.to_string_lossy().as_bytes()).map_err(|e| e.to_string())?;
        // SAFETY: dlopen with a valid path string.
        let handle = unsafe { libc::dlopen(c.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        if handle.is_null() {
            // SAFETY: dlerror returns a static string or NULL.
            let e = unsafe { libc::dlerror() };
            let msg = if e.is_null() {
                "unknown".into()
            } else {
                unsafe { CStr::from_ptr(e) }.to_string_lossy().into_owned()
            };
            return Err(format!("dlopen {}: {msg}", path.display()));
        }
        Ok(Self { handle })
    }

    fn sym(&self, name: &str) -> Result<*mut c_void, String> {
        let c = CString::new(name).unwrap();
        // SAFETY: valid handle and name.
        let p = unsafe { libc::dlsym(self.handle, c.as_ptr()) };
        if p.is_null() {
            Err(format!("symbol {name} not found"))
        } else {
            Ok(p)
        }
    }
}

impl Drop for Lib {
    fn drop(&mut self) {
        // SAFETY: handle from dlopen.
        unsafe { libc::dlclose(self.handle) };
    }
}

macro_rules! sym {
    ($lib:expr, $name:literal, $ty:ty) => {{
        let p = $lib.sym($name)?;
        // SAFETY: the symbol has the FMI 2.0 signature `$ty`.
        unsafe { std::mem::transmute::<*mut c_void, $ty>(p) }
    }};
}

/// The loaded FMU binary and the entry points the runner uses.
pub struct Fmu {
    _lib: Lib,
    pub instantiate: InstantiateFn,
    pub setup: SetupFn,
    pub enter: CompFn,
    pub exit: CompFn,
    pub terminate: CompFn,
    pub free: FreeFn,
    pub do_step: DoStepFn,
    pub get_real: GetRealFn,
    pub get_int: GetIntFn,
    pub set_real: SetRealFn,
    pub set_int: SetIntFn,
    /// fmi2SetBoolean (fmi2Boolean is a C int, the same signature as fmi2SetInteger).
    pub set_bool: SetIntFn,
    pub set_string: SetStrFn,
}

impl Fmu {
    /// `dlopen`s the FMU binary `so` and resolves the entry points.
    pub fn load(so: &Path) -> Result<Self, String> {
        let lib = Lib::open(so)?;
        Ok(Self {
            instantiate: sym!(lib, "fmi2Instantiate", InstantiateFn),
            setup: sym!(lib, "fmi2SetupExperiment", SetupFn),
            enter: sym!(lib, "fmi2EnterInitializationMode", CompFn),
            exit: sym!(lib, "fmi2ExitInitializationMode", CompFn),
            terminate: sym!(lib, "fmi2Terminate", CompFn),
            free: sym!(lib, "fmi2FreeInstance", FreeFn),
            do_step: sym!(lib, "fmi2DoStep", DoStepFn),
            get_real: sym!(lib, "fmi2GetReal", GetRealFn),
            get_int: sym!(lib, "fmi2GetInteger", GetIntFn),
            set_real: sym!(lib, "fmi2SetReal", SetRealFn),
            set_int: sym!(lib, "fmi2SetInteger", SetIntFn),
            set_bool: sym!(lib, "fmi2SetBoolean", SetIntFn),
            set_string: sym!(lib, "fmi2SetString", SetStrFn),
            _lib: lib,
        })
    }
}

/// `Ok` for fmi2OK and fmi2Warning (the FMU logged the warning; the computation continues),
/// otherwise an error naming the call.
pub fn check(s: Fmi2Status, what: &str) -> Result<(), String> {
    if s == FMI2_OK || s == FMI2_WARNING {
        Ok(())
    } else {
        Err(format!("{what} returned status {s}"))
    }
}

/// Unpacks the `.fmu` archive `fmu` into `dir` (replacing it).
pub fn unpack(fmu: &Path, dir: &Path) -> Result<(), String> {
    let f = fs::File::open(fmu).map_err(|e| format!("{}: {e} (run `make fmu`)", fmu.display()))?;
    let mut z = zip::ZipArchive::new(f).map_err(|e| format!("{}: {e}", fmu.display()))?;
    if dir.exists() {
        fs::remove_dir_all(dir).map_err(|e| e.to_string())?;
    }
    for i in 0..z.len() {
        let mut e = z.by_index(i).map_err(|e| e.to_string())?;
        let Some(rel) = e.enclosed_name() else {
            return Err(format!("unsafe path in FMU: {}", e.name()));
        };
        let p = dir.join(rel);
        if e.is_dir() {
            fs::create_dir_all(&p).map_err(|e| e.to_string())?;
        } else {
            fs::create_dir_all(p.parent().unwrap()).map_err(|e| e.to_string())?;
            let mut buf = Vec::new();
            e.read_to_end(&mut buf).map_err(|e| e.to_string())?;
            fs::write(&p, buf).map_err(|e| e.to_string())?;
        }
    }
    Ok(())
}

/// `file://` URI of a local path (percent-encoded), as fmi2Instantiate expects. A relative
/// path is made absolute first: `file://results/...` would name the host `results`.
pub fn file_uri(p: &Path) -> String {
    let abs = std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf());
    let mut s = String::from("file://");
    for b in abs.to_string_lossy().bytes() {
        if b.is_ascii_alphanumeric() || b"/-_.~".contains(&b) {
            s.push(b as char);
        } else {
            s.push_str(&format!("%{b:02X}"));
        }
    }
    s
}
