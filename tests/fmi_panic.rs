//! A panic inside any entry point never crosses the C ABI (issue 12). Needs the test-only
//! cargo feature `panic-hook` (`cargo test --release --features panic-hook --test fmi_panic`,
//! in `make test`): an instance named `panic-in:<function>` panics inside that function.
//!
//! For each of the 34 functions: `fmi2Instantiate` returns NULL and logs; `fmi2FreeInstance`
//! logs and still frees; the 30 other instance functions return `fmi2Error` with the panic's
//! message and leave the instance in the Error state (recoverable by `fmi2Reset`), except
//! `fmi2Reset` itself: `fmi2Fatal`, after which every call but `fmi2FreeInstance` fails; the
//! two platform functions only return static strings (no code that can panic). The process
//! goes on: a normal run afterwards gives the outputs of a run before the panics.
//!
//! (The panic message of each forced panic also appears on stderr, printed by the library's
//! default panic hook.)

mod common;

use common::*;
use locotrackwear::fmi2::types::*;
use std::ffi::{c_char, CString};

const H: f64 = 0.001;

/// Calls `name` on `i` with valid arguments (a state pointer `st` of `i`, a serialized state
/// `bytes`) and returns its status.
fn call(i: &Inst, name: &str, st: Fmi2FmuState, bytes: &[u8]) -> Fmi2Status {
    let f = fmu();
    let c = i.c;
    let p = vr("vehicle.position");
    let mu = vr("contact.friction");
    let modes = vr("track.modes.lateral");
    let en = vr("wear.enabled");
    let wp = vr("contact.wheel_profile");
    let (mut x, mut n) = (0.0f64, 0i32);
    let mut s: Fmi2String = std::ptr::null();
    let file = CString::new("S1002_wheel.csv").unwrap();
    unsafe {
        match name {
            "fmi2SetDebugLogging" => (f.set_debug)(c, FMI2_TRUE, 0, std::ptr::null()),
            "fmi2SetupExperiment" => (f.setup)(c, 0, 0.0, 0.0, 0, 0.0),
            "fmi2EnterInitializationMode" => (f.enter)(c),
            "fmi2ExitInitializationMode" => (f.exit)(c),
            "fmi2Terminate" => (f.terminate)(c),
            "fmi2Reset" => (f.reset)(c),
            "fmi2GetReal" => (f.get_real)(c, &p, 1, &mut x),
            "fmi2GetInteger" => (f.get_int)(c, &modes, 1, &mut n),
            "fmi2GetBoolean" => (f.get_bool)(c, &en, 1, &mut n),
            "fmi2GetString" => (f.get_str)(c, &wp, 1, &mut s),
            "fmi2SetReal" => (f.set_real)(c, &mu, 1, &0.25),
            "fmi2SetInteger" => (f.set_int)(c, &modes, 1, &60),
            "fmi2SetBoolean" => (f.set_bool)(c, &en, 1, &1),
            "fmi2SetString" => (f.set_str)(c, &wp, 1, &file.as_ptr()),
            "fmi2GetFMUstate" => {
                let mut t: Fmi2FmuState = std::ptr::null_mut();
                (f.get_state)(c, &mut t)
            }
            "fmi2SetFMUstate" => (f.set_state)(c, st),
            "fmi2FreeFMUstate" => {
                let mut t = st;
                (f.free_state)(c, &mut t)
            }
            "fmi2SerializedFMUstateSize" => {
                let mut k = 0usize;
                (f.ser_size)(c, st, &mut k)
            }
            "fmi2SerializeFMUstate" => {
                let mut b = vec![0u8; bytes.len()];
                (f.ser)(c, st, b.as_mut_ptr() as *mut c_char, b.len())
            }
            "fmi2DeSerializeFMUstate" => {
                let mut t: Fmi2FmuState = std::ptr::null_mut();
                (f.deser)(c, bytes.as_ptr() as *const c_char, bytes.len(), &mut t)
            }
            "fmi2GetDirectionalDerivative" => (f.dir_der)(c, &p, 1, &mu, 1, &1.0, &mut x),
            "fmi2SetRealInputDerivatives" => (f.in_der)(c, &mu, 1, &1, &0.0),
            "fmi2GetRealOutputDerivatives" => (f.out_der)(c, &p, 1, &1, &mut x),
            "fmi2DoStep" => (f.do_step)(c, 0.0, H, FMI2_TRUE),
            "fmi2CancelStep" => (f.cancel)(c),
            "fmi2GetStatus" => (f.get_status)(c, FMI2_DO_STEP_STATUS, &mut n),
            "fmi2GetRealStatus" => (f.get_real_status)(c, FMI2_LAST_SUCCESSFUL_TIME, &mut x),
            "fmi2GetIntegerStatus" => (f.get_int_status)(c, FMI2_DO_STEP_STATUS, &mut n),
            "fmi2GetBooleanStatus" => (f.get_bool_status)(c, FMI2_TERMINATED, &mut n),
            "fmi2GetStringStatus" => (f.get_str_status)(c, FMI2_PENDING_STATUS, &mut s),
            other => panic!("no such function {other}"),
        }
    }
}

/// An instance armed to panic in `name`, brought (without calling `name`) to a state where
/// `name` is allowed, with a saved state of its own and that state serialized.
fn armed(name: &str) -> (Inst, Fmi2FmuState, Vec<u8>) {
    let f = fmu();
    let i = Inst::named(&format!("panic-in:{name}"));
    let (mut st, mut bytes) = (std::ptr::null_mut(), Vec::new());
    unsafe {
        if name != "fmi2GetFMUstate" {
            st = i.get_state();
            if name == "fmi2SerializeFMUstate" {
                let mut n = 0usize;
                assert_eq!((f.ser_size)(i.c, st, &mut n), FMI2_OK);
                bytes = vec![0u8; n];
            } else if name != "fmi2SerializedFMUstateSize" {
                bytes = i.serialize_state(st);
            }
        }
        if name == "fmi2SetupExperiment" || name == "fmi2EnterInitializationMode" {
            return (i, st, bytes);
        }
        assert_eq!((f.enter)(i.c), FMI2_OK);
        if name != "fmi2ExitInitializationMode" {
            assert_eq!((f.exit)(i.c), FMI2_OK, "{}", i.log.last());
        }
    }
    (i, st, bytes)
}

#[test]
fn a_panic_in_any_entry_point_is_an_error_with_a_message() {
    let before = Inst::initialised(None).run(0.0, H, 5);
    let mut n = 0;
    for name in INSTANCE_FUNCTIONS {
        if name == "fmi2Reset" {
            continue;
        }
        let (i, st, bytes) = armed(name);
        i.log.clear();
        assert_eq!(call(&i, name, st, &bytes), FMI2_ERROR, "{name}");
        let m = i.log.all();
        assert!(
            m.contains(&format!(
                "{name}: internal error (panic: test panic hook: forced panic in {name})"
            )),
            "{name}: {m}"
        );
        assert!(m.contains("now in the Error state"), "{name}: {m}");
        assert_eq!(i.probe_state(), "Error", "{name}");
        // fmi2Reset recovers (the hook is armed for another function).
        assert_eq!(unsafe { (fmu().reset)(i.c) }, FMI2_OK, "{name}");
        let next = if name == "fmi2EnterInitializationMode" {
            "fmi2SetupExperiment"
        } else {
            "fmi2EnterInitializationMode"
        };
        assert_eq!(
            call(&i, next, st, &bytes),
            FMI2_OK,
            "{name}: {}",
            i.log.last()
        );
        n += 1;
    }
    assert_eq!(n, 29);
    // The process goes on, and a run gives the same outputs as before the panics.
    let after = Inst::initialised(None).run(0.0, H, 5);
    assert_eq!(bits(&before), bits(&after));
}

#[test]
fn a_panic_in_reset_is_fatal_and_only_free_is_left() {
    let f = fmu();
    let (i, st, bytes) = armed("fmi2Reset");
    i.log.clear();
    assert_eq!(unsafe { (f.reset)(i.c) }, FMI2_FATAL);
    let m = i.log.all();
    assert!(
        m.contains("fmi2Reset: internal error (panic: test panic hook: forced panic in fmi2Reset)")
            && m.contains("Fatal state"),
        "{m}"
    );
    let fatal: Vec<_> = i.log.0.lock().unwrap().iter().map(|e| e.0).collect();
    assert!(
        fatal.contains(&FMI2_FATAL),
        "a message with status fmi2Fatal"
    );
    for name in INSTANCE_FUNCTIONS {
        i.log.clear();
        let s = call(&i, name, st, &bytes);
        if name == "fmi2Reset" {
            // The armed function panics again: fmi2Fatal again.
            assert_eq!(s, FMI2_FATAL);
            assert!(i.log.contains("fmi2Reset: internal error (panic"));
            continue;
        }
        assert_eq!(s, FMI2_ERROR, "{name} in Fatal");
        let m = i.log.all();
        assert!(
            m.contains(&format!(
                "{name}: not allowed: the instance is in the Fatal state"
            )) && m.contains("only fmi2FreeInstance is possible"),
            "{name}: {m}"
        );
    }
    assert_eq!(i.probe_state(), "Fatal");
    // Drop frees it (fmi2FreeInstance is allowed in Fatal).
}

#[test]
fn a_panic_in_instantiate_returns_null_with_a_message() {
    let log = Log::default();
    let cb = callbacks(&log);
    let name = CString::new("panic-in:fmi2Instantiate").unwrap();
    let c = unsafe {
        (fmu().instantiate)(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid().as_ptr(),
            resource_uri().as_ptr(),
            &cb,
            FMI2_FALSE,
            FMI2_FALSE,
        )
    };
    assert!(c.is_null());
    assert!(
        log.contains(
            "fmi2Instantiate: internal error (panic: test panic hook: forced panic in fmi2Instantiate); no instance created"
        ),
        "{}",
        log.all()
    );
}

#[test]
fn a_panic_in_free_instance_is_logged_and_the_instance_freed() {
    let mut i = Inst::initialised_named("panic-in:fmi2FreeInstance", None);
    let _st = i.get_state();
    i.log.clear();
    unsafe { (fmu().free)(i.c) };
    assert!(
        i.log.contains(
            "fmi2FreeInstance: internal error (panic: test panic hook: forced panic in fmi2FreeInstance); the instance is freed anyway"
        ),
        "{}",
        i.log.all()
    );
    i.c = std::ptr::null_mut(); // already freed (Drop frees NULL: a no-op)
}

#[test]
fn platform_functions_need_no_guard() {
    let f = fmu();
    unsafe {
        assert_eq!(
            std::ffi::CStr::from_ptr((f.types_platform)()).to_str(),
            Ok("default")
        );
        assert_eq!(std::ffi::CStr::from_ptr((f.version)()).to_str(), Ok("2.0"));
    }
}
