//! `fmucheck LIB GUID RESOURCE_URI STEPS VR_FILE`: loads the FMU binary LIB with the operating
//! system's loader (`dlopen` / `LoadLibraryA`), instantiates it (no logger), runs STEPS
//! communication steps of 1 ms from t = 0 and prints, for every value reference in VR_FILE (one
//! per line, Real outputs), `vr bits value` with the value's IEEE bits in hex. Exit status 1
//! with a message on any failure. No dependencies: it is built for the Windows target and run
//! under Wine to test the packaged DLL against the Linux library (`python_tests`).

use std::ffi::{c_char, c_int, c_void, CString};

type Component = *mut c_void;

#[repr(C)]
struct Callbacks {
    logger: *const c_void,
    allocate_memory: *const c_void,
    free_memory: *const c_void,
    step_finished: *const c_void,
    component_environment: *mut c_void,
}

type InstantiateFn = unsafe extern "C" fn(
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const Callbacks,
    c_int,
    c_int,
) -> Component;
type SetupFn = unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> c_int;
type CompFn = unsafe extern "C" fn(Component) -> c_int;
type DoStepFn = unsafe extern "C" fn(Component, f64, f64, c_int) -> c_int;
type GetRealFn = unsafe extern "C" fn(Component, *const u32, usize, *mut f64) -> c_int;
type FreeFn = unsafe extern "C" fn(Component);

#[cfg(unix)]
mod os {
    use std::ffi::{c_char, c_int, c_void};
    #[cfg_attr(target_os = "linux", link(name = "dl"))]
    extern "C" {
        fn dlopen(file: *const c_char, mode: c_int) -> *mut c_void;
        fn dlsym(handle: *mut c_void, name: *const c_char) -> *mut c_void;
    }
    pub unsafe fn open(path: *const c_char) -> *mut c_void {
        dlopen(path, 2) // RTLD_NOW
    }
    pub unsafe fn sym(h: *mut c_void, name: *const c_char) -> *mut c_void {
        dlsym(h, name)
    }
}

#[cfg(windows)]
mod os {
    use std::ffi::{c_char, c_void};
    #[link(name = "kernel32")]
    extern "system" {
        fn LoadLibraryA(name: *const c_char) -> *mut c_void;
        fn GetProcAddress(module: *mut c_void, name: *const c_char) -> *mut c_void;
    }
    pub unsafe fn open(path: *const c_char) -> *mut c_void {
        LoadLibraryA(path)
    }
    pub unsafe fn sym(h: *mut c_void, name: *const c_char) -> *mut c_void {
        GetProcAddress(h, name)
    }
}

fn fail(msg: String) -> ! {
    eprintln!("fmucheck: {msg}");
    std::process::exit(1)
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    if a.len() != 6 {
        fail("usage: fmucheck LIB GUID RESOURCE_URI STEPS VR_FILE".into());
    }
    let steps: usize = a[4].parse().unwrap_or_else(|e| fail(format!("STEPS: {e}")));
    let vrs: Vec<u32> = std::fs::read_to_string(&a[5])
        .unwrap_or_else(|e| fail(format!("{}: {e}", a[5])))
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| l.trim().parse().unwrap_or_else(|e| fail(format!("VR {l}: {e}"))))
        .collect();
    let c = |s: &str| CString::new(s).unwrap();
    // SAFETY: FMI 2.0 calls with valid arguments on a library that exports them (checked).
    unsafe {
        let lib = os::open(c(&a[1]).as_ptr());
        if lib.is_null() {
            fail(format!("cannot load {}", a[1]));
        }
        let sym = |name: &str| {
            let p = os::sym(lib, c(name).as_ptr());
            if p.is_null() {
                fail(format!("{name} not exported"));
            }
            p
        };
        let instantiate: InstantiateFn = std::mem::transmute(sym("fmi2Instantiate"));
        let setup: SetupFn = std::mem::transmute(sym("fmi2SetupExperiment"));
        let enter: CompFn = std::mem::transmute(sym("fmi2EnterInitializationMode"));
        let exit: CompFn = std::mem::transmute(sym("fmi2ExitInitializationMode"));
        let do_step: DoStepFn = std::mem::transmute(sym("fmi2DoStep"));
        let get_real: GetRealFn = std::mem::transmute(sym("fmi2GetReal"));
        let free: FreeFn = std::mem::transmute(sym("fmi2FreeInstance"));
        let cb = Callbacks {
            logger: std::ptr::null(),
            allocate_memory: std::ptr::null(),
            free_memory: std::ptr::null(),
            step_finished: std::ptr::null(),
            component_environment: std::ptr::null_mut(),
        };
        let inst = instantiate(
            c("fmucheck").as_ptr(),
            1, // fmi2CoSimulation
            c(&a[2]).as_ptr(),
            c(&a[3]).as_ptr(),
            &cb,
            0,
            0,
        );
        if inst.is_null() {
            fail("fmi2Instantiate returned NULL".into());
        }
        let ok = |s: c_int, what: &str| {
            if s != 0 {
                fail(format!("{what} returned status {s}"));
            }
        };
        ok(setup(inst, 0, 0.0, 0.0, 0, 0.0), "fmi2SetupExperiment");
        ok(enter(inst), "fmi2EnterInitializationMode");
        ok(exit(inst), "fmi2ExitInitializationMode");
        for k in 0..steps {
            ok(do_step(inst, k as f64 * 1e-3, 1e-3, 1), "fmi2DoStep");
        }
        let mut v = vec![0.0; vrs.len()];
        ok(get_real(inst, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()), "fmi2GetReal");
        for (r, x) in vrs.iter().zip(&v) {
            println!("{r} {:016x} {x:e}", x.to_bits());
        }
        free(inst);
    }
}
