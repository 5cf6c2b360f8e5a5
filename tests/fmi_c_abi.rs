//! FMI 2.0 C-ABI tests through the built shared library (see `common/mod.rs`: loaded with
//! `libc::dlopen`, not through the Rust API). Names and value references are looked up in the
//! variable table (the same table that generates modelDescription.xml). The Error state after
//! every `fmi2Error` is tested in `fmi_error_state.rs`.

mod common;

use common::*;
use locotrackwear::fmi2::types::*;
use std::ffi::{c_char, CStr, CString};

#[test]
fn only_fmi_symbols_are_exported() {
    let out = std::process::Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(so_path())
        .output()
        .expect("nm (binutils) is needed for this test");
    assert!(out.status.success());
    let mut syms: Vec<String> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2).map(str::to_string))
        .collect();
    syms.sort();
    // the 30 instance functions of tests/common and the four that take no instance
    let mut expected: Vec<String> = INSTANCE_FUNCTIONS
        .iter()
        .chain(&[
            "fmi2GetTypesPlatform",
            "fmi2GetVersion",
            "fmi2Instantiate",
            "fmi2FreeInstance",
        ])
        .map(|s| s.to_string())
        .collect();
    expected.sort();
    assert_eq!(expected.len(), 34);
    assert_eq!(syms, expected, "exported dynamic symbols");
    unsafe {
        let h = libc::dlopen(
            CString::new(so_path().to_string_lossy().as_bytes())
                .unwrap()
                .as_ptr(),
            libc::RTLD_NOW,
        );
        let v: unsafe extern "C" fn() -> *const c_char =
            std::mem::transmute(libc::dlsym(h, c"fmi2GetVersion".as_ptr()));
        assert_eq!(CStr::from_ptr(v()).to_str().unwrap(), "2.0");
        let p: unsafe extern "C" fn() -> *const c_char =
            std::mem::transmute(libc::dlsym(h, c"fmi2GetTypesPlatform".as_ptr()));
        assert_eq!(CStr::from_ptr(p()).to_str().unwrap(), "default");
    }
}

#[test]
fn instantiate_checks_arguments() {
    let f = fmu();
    let log = Log::default();
    let cb = callbacks(&log);
    let name = CString::new("x").unwrap();
    let bad_guid = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    let bad_uri = CString::new("http://example.com/res").unwrap();
    let missing = CString::new("file:///nonexistent/dir/xyz").unwrap();
    let empty = CString::new("").unwrap();
    unsafe {
        let inst = |n: Fmi2String, t, g: Fmi2String, r: Fmi2String, cb: *const _| {
            (f.instantiate)(n, t, g, r, cb, FMI2_FALSE, FMI2_FALSE)
        };
        let (n, g, r) = (name.as_ptr(), guid(), resource_uri());
        assert!(inst(
            n,
            FMI2_CO_SIMULATION,
            g.as_ptr(),
            r.as_ptr(),
            std::ptr::null()
        )
        .is_null());
        assert!(inst(n, FMI2_MODEL_EXCHANGE, g.as_ptr(), r.as_ptr(), &cb).is_null());
        assert!(log.contains("Co-Simulation"), "{}", log.last());
        assert!(inst(n, 7, g.as_ptr(), r.as_ptr(), &cb).is_null());
        assert!(inst(n, FMI2_CO_SIMULATION, bad_guid.as_ptr(), r.as_ptr(), &cb).is_null());
        assert!(log.contains("does not match"), "{}", log.last());
        assert!(inst(n, FMI2_CO_SIMULATION, std::ptr::null(), r.as_ptr(), &cb).is_null());
        assert!(inst(n, FMI2_CO_SIMULATION, g.as_ptr(), std::ptr::null(), &cb).is_null());
        assert!(inst(n, FMI2_CO_SIMULATION, g.as_ptr(), bad_uri.as_ptr(), &cb).is_null());
        assert!(inst(n, FMI2_CO_SIMULATION, g.as_ptr(), missing.as_ptr(), &cb).is_null());
        assert!(log.contains("not readable"), "{}", log.last());
        assert!(inst(
            std::ptr::null(),
            FMI2_CO_SIMULATION,
            g.as_ptr(),
            r.as_ptr(),
            &cb
        )
        .is_null());
        assert!(inst(
            empty.as_ptr(),
            FMI2_CO_SIMULATION,
            g.as_ptr(),
            r.as_ptr(),
            &cb
        )
        .is_null());
        // A NULL logger is accepted (silent FMU).
        let silent = Fmi2CallbackFunctions { logger: None, ..cb };
        let c = inst(n, FMI2_CO_SIMULATION, g.as_ptr(), r.as_ptr(), &silent);
        assert!(!c.is_null());
        assert_eq!((f.enter)(c), FMI2_OK);
        assert_eq!((f.enter)(c), FMI2_ERROR); // error without a logger: no crash
        (f.free)(c);
        (f.free)(std::ptr::null_mut());
    }
}

#[test]
fn null_component_and_pointers_and_unknown_vr() {
    let f = fmu();
    let null = std::ptr::null_mut();
    unsafe {
        assert_eq!((f.setup)(null, 0, 0.0, 0.0, 0, 0.0), FMI2_ERROR);
        assert_eq!((f.enter)(null), FMI2_ERROR);
        assert_eq!((f.exit)(null), FMI2_ERROR);
        assert_eq!((f.terminate)(null), FMI2_ERROR);
        assert_eq!((f.reset)(null), FMI2_ERROR);
        assert_eq!((f.do_step)(null, 0.0, 0.1, 0), FMI2_ERROR);
        let v = 0u32;
        let mut x = 0.0;
        assert_eq!((f.get_real)(null, &v, 1, &mut x), FMI2_ERROR);
        assert_eq!((f.set_debug)(null, 1, 0, std::ptr::null()), FMI2_ERROR);
        let mut st: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!((f.get_state)(null, &mut st), FMI2_ERROR);
    }
    // Each bad call on an instance in StepComplete: fmi2Error, a message, the Error state;
    // then back to the saved StepComplete state with fmi2SetFMUstate.
    let i = Inst::initialised(None);
    let st0 = i.get_state();
    let p = vr("vehicle.position");
    let int_vr = vr("track.modes.lateral");
    let wp = vr("contact.wheel_profile");
    let unknown = 1_000_000u32;
    let null_str = [std::ptr::null::<c_char>()];
    type BadCall<'a> = (&'a str, Box<dyn Fn() -> Fmi2Status + 'a>, &'a str);
    let mut x = 0.0;
    let xp = &mut x as *mut f64;
    let cases: Vec<BadCall> = unsafe {
        vec![
            (
                "get_real vr NULL",
                Box::new(|| (f.get_real)(i.c, std::ptr::null(), 1, xp)),
                "vr or value is NULL",
            ),
            (
                "get_real value NULL",
                Box::new(|| (f.get_real)(i.c, &p, 1, std::ptr::null_mut())),
                "vr or value is NULL",
            ),
            (
                "set_real vr NULL",
                Box::new(|| (f.set_real)(i.c, std::ptr::null(), 1, xp)),
                "vr or value is NULL",
            ),
            (
                "unknown vr",
                Box::new(|| (f.get_real)(i.c, &unknown, 1, xp)),
                "unknown value reference 1000000",
            ),
            (
                "Integer through GetReal",
                Box::new(|| (f.get_real)(i.c, &int_vr, 1, xp)),
                "is a Integer variable, not a Real",
            ),
            (
                "Real through GetInteger",
                Box::new(|| {
                    let mut n = 0i32;
                    (f.get_int)(i.c, &p, 1, &mut n)
                }),
                "not a Integer",
            ),
            (
                "Real through GetString",
                Box::new(|| {
                    let mut s: Fmi2String = std::ptr::null();
                    (f.get_str)(i.c, &p, 1, &mut s)
                }),
                "not a String",
            ),
            (
                "NULL string value",
                Box::new(|| (f.set_str)(i.c, &wp, 1, null_str.as_ptr())),
                "string value is NULL",
            ),
            (
                "set_state NULL",
                Box::new(|| (f.set_state)(i.c, std::ptr::null_mut())),
                "unknown FMU state",
            ),
            (
                "set_state bogus",
                Box::new(|| (f.set_state)(i.c, 0x1234usize as Fmi2FmuState)),
                "unknown FMU state",
            ),
            (
                "free_state bogus",
                Box::new(|| {
                    let mut b = 0x1234usize as Fmi2FmuState;
                    (f.free_state)(i.c, &mut b)
                }),
                "unknown FMU state",
            ),
            (
                "get_status NULL",
                Box::new(|| (f.get_status)(i.c, FMI2_DO_STEP_STATUS, std::ptr::null_mut())),
                "value is NULL",
            ),
        ]
    };
    for (what, call, needle) in cases {
        i.log.clear();
        assert_eq!(call(), FMI2_ERROR, "{what}");
        assert!(i.log.contains(needle), "{what}: {}", i.log.all());
        assert!(
            i.log.contains("now in the Error state"),
            "{what}: {}",
            i.log.all()
        );
        assert_eq!(i.probe_state(), "Error", "{what}");
        assert_eq!(unsafe { (f.set_state)(i.c, st0) }, FMI2_OK, "{what}");
    }
    // Recovered: the instance steps again.
    assert_eq!(i.step(0.0, 0.01), FMI2_OK, "{}", i.log.last());
}

#[test]
fn calls_in_wrong_state_return_error() {
    let f = fmu();
    let p = vr("vehicle.position");
    let m_c = vr("vehicle.m_c");
    let mu = vr("contact.friction");
    let i = Inst::new();
    // One saved state per mode: each illegal call below starts from one of them (an illegal
    // call puts the instance in the Error state; fmi2SetFMUstate brings it back).
    let s_inst = i.get_state();
    unsafe { assert_eq!((f.enter)(i.c), FMI2_OK) };
    let s_init = i.get_state();
    unsafe { assert_eq!((f.exit)(i.c), FMI2_OK) };
    let s_step = i.get_state();
    unsafe { assert_eq!((f.terminate)(i.c), FMI2_OK) };
    let s_term = i.get_state();
    let (mut x, mut st) = (0.0, 0);
    let (xp, stp) = (&mut x as *mut f64, &mut st as *mut i32);
    type Illegal<'a> = (
        Fmi2FmuState,
        &'a str,
        &'a str,
        Box<dyn Fn() -> Fmi2Status + 'a>,
    );
    let c = i.c;
    let illegal: Vec<Illegal> = unsafe {
        vec![
            (
                s_inst,
                "Instantiated",
                "get",
                Box::new(|| (f.get_real)(c, &p, 1, xp)),
            ),
            (s_inst, "Instantiated", "exit", Box::new(|| (f.exit)(c))),
            (
                s_inst,
                "Instantiated",
                "step",
                Box::new(|| (f.do_step)(c, 0.0, 1e-3, 1)),
            ),
            (
                s_inst,
                "Instantiated",
                "terminate",
                Box::new(|| (f.terminate)(c)),
            ),
            (s_inst, "Instantiated", "cancel", Box::new(|| (f.cancel)(c))),
            (
                s_inst,
                "Instantiated",
                "status",
                Box::new(|| (f.get_status)(c, FMI2_DO_STEP_STATUS, stp)),
            ),
            (
                s_init,
                "InitializationMode",
                "setup",
                Box::new(|| (f.setup)(c, 0, 0.0, 0.0, 0, 0.0)),
            ),
            (
                s_init,
                "InitializationMode",
                "enter",
                Box::new(|| (f.enter)(c)),
            ),
            (
                s_init,
                "InitializationMode",
                "step",
                Box::new(|| (f.do_step)(c, 0.0, 1e-3, 1)),
            ),
            (
                s_init,
                "InitializationMode",
                "terminate",
                Box::new(|| (f.terminate)(c)),
            ),
            (s_step, "StepComplete", "exit", Box::new(|| (f.exit)(c))),
            (s_step, "StepComplete", "enter", Box::new(|| (f.enter)(c))),
            (
                s_step,
                "StepComplete",
                "setup",
                Box::new(|| (f.setup)(c, 0, 0.0, 0.0, 0, 0.0)),
            ),
            (s_step, "StepComplete", "cancel", Box::new(|| (f.cancel)(c))),
            (
                s_term,
                "Terminated",
                "step",
                Box::new(|| (f.do_step)(c, 0.0, 1e-3, 1)),
            ),
            (
                s_term,
                "Terminated",
                "set tunable",
                Box::new(|| (f.set_real)(c, &mu, 1, &0.2)),
            ),
            (
                s_term,
                "Terminated",
                "terminate",
                Box::new(|| (f.terminate)(c)),
            ),
        ]
    };
    unsafe {
        for (saved, state, what, call) in &illegal {
            assert_eq!((f.set_state)(c, *saved), FMI2_OK, "{state} {what}");
            i.log.clear();
            assert_eq!(call(), FMI2_ERROR, "{state} {what}");
            assert!(
                i.log.contains(&format!("illegal call in state {state}")),
                "{state} {what}: {}",
                i.log.all()
            );
            assert_eq!(i.probe_state(), "Error", "{state} {what}");
        }
        // The legal calls of each state.
        assert_eq!((f.set_state)(c, s_init), FMI2_OK);
        assert_eq!((f.get_real)(c, &p, 1, xp), FMI2_OK);
        assert_eq!((f.set_state)(c, s_step), FMI2_OK);
        assert_eq!((f.get_status)(c, FMI2_DO_STEP_STATUS, stp), FMI2_DISCARD);
        i.log.clear();
        assert_eq!(i.set_real(m_c, 50000.0), FMI2_ERROR, "fixed parameter");
        assert!(
            i.log.contains("vehicle.m_c is a fixed parameter"),
            "{}",
            i.log.all()
        );
        assert_eq!((f.set_state)(c, s_term), FMI2_OK);
        assert_eq!((f.get_real)(c, &p, 1, xp), FMI2_OK);
        // Reset returns to Instantiated with default start values.
        assert_eq!((f.reset)(c), FMI2_OK);
        assert_eq!((f.enter)(c), FMI2_OK);
        assert_eq!(i.get_real(m_c), (FMI2_OK, 61882.0));
    }
}

#[test]
fn error_state_after_failed_initialisation() {
    let f = fmu();
    let i = Inst::new();
    unsafe {
        // Each value in range, but min wavelength > max wavelength: rejected at exit.
        assert_eq!(
            i.set_real(vr("track.irregularity.wavelength_min"), 200.0),
            FMI2_OK
        );
        assert_eq!((f.enter)(i.c), FMI2_OK);
        assert_eq!((f.exit)(i.c), FMI2_ERROR);
        assert!(i.log.contains("wavelength_min"), "{}", i.log.last());
        // Error state: only get, status, state, reset, free.
        assert_eq!(i.step(0.0, 0.001), FMI2_ERROR);
        assert_eq!(i.set_real(vr("contact.friction"), 0.2), FMI2_ERROR);
        assert_eq!((f.exit)(i.c), FMI2_ERROR);
        assert_eq!((f.terminate)(i.c), FMI2_ERROR);
        assert_eq!(i.get_real(vr("contact.friction")), (FMI2_OK, 0.3));
        assert_eq!((f.reset)(i.c), FMI2_OK);
        assert_eq!((f.enter)(i.c), FMI2_OK);
        assert_eq!(
            (f.exit)(i.c),
            FMI2_OK,
            "defaults after reset: {}",
            i.log.last()
        );
    }
}

#[test]
fn missing_resource_file_is_an_initialisation_error() {
    let f = fmu();
    let i = Inst::new();
    let name = CString::new("missing_wheel.csv").unwrap();
    let wp = vr("contact.wheel_profile");
    unsafe {
        assert_eq!((f.set_str)(i.c, &wp, 1, &name.as_ptr()), FMI2_OK);
        assert_eq!((f.enter)(i.c), FMI2_OK);
        assert_eq!((f.exit)(i.c), FMI2_ERROR);
    }
    assert!(
        i.log.contains("contact.wheel_profile") && i.log.contains("missing_wheel.csv"),
        "{}",
        i.log.last()
    );
}

#[test]
fn nan_and_out_of_range_parameters_rejected_with_message() {
    let f = fmu();
    let i = Inst::new();
    let mu = vr("contact.friction");
    let wp = vr("contact.wheel_profile");
    let s0 = i.get_state();
    // Every rejection: fmi2Error with the message, the Error state, the value not applied
    // (read back in the Error state); then back to the saved state.
    let rejected = |call: &dyn Fn() -> Fmi2Status, needle: &str| unsafe {
        i.log.clear();
        assert_eq!(call(), FMI2_ERROR, "{needle}");
        assert!(i.log.contains(needle), "{needle}: log {:?}", i.log.all());
        assert_eq!(i.get_real(mu), (FMI2_OK, 0.3), "{needle}");
        let mut s: Fmi2String = std::ptr::null();
        assert_eq!((f.get_str)(i.c, &wp, 1, &mut s), FMI2_OK);
        assert_eq!(CStr::from_ptr(s).to_str().unwrap(), "S1002_wheel.csv");
        assert_eq!(i.probe_state(), "Error", "{needle}");
        assert_eq!((f.set_state)(i.c, s0), FMI2_OK);
    };
    for (name, bad, needle) in [
        ("contact.friction", f64::NAN, "contact.friction = NaN"),
        ("contact.friction", 2.0, "outside its range [0.0, 1.5]"),
        ("contact.friction", f64::INFINITY, "must be finite"),
        ("vehicle.m_c", -1.0, "vehicle.m_c = -1"),
        ("vehicle.speed", 0.0, "vehicle.speed = 0"),
        ("solver.step", -1e-4, "solver.step = -0.0001"),
        ("traction.torque[1]", f64::NAN, "traction.torque[1] = NaN"),
    ] {
        rejected(&|| i.set_real(vr(name), bad), needle);
    }
    let modes = vr("track.modes.lateral");
    let dir = vr("track.curve.direction");
    // A file name with '%' and a directory: rejected, and the '%' reaches the logger escaped
    // for printf.
    let bad = CString::new("../a%d.csv").unwrap();
    unsafe {
        rejected(
            &|| (f.set_int)(i.c, &modes, 1, &0),
            "track.modes.lateral = 0 is outside its range",
        );
        rejected(&|| (f.set_int)(i.c, &dir, 1, &2), "track.curve.direction");
        rejected(&|| (f.set_str)(i.c, &wp, 1, &bad.as_ptr()), "../a%%d.csv");
        // After the recoveries the defaults initialise.
        assert_eq!((f.enter)(i.c), FMI2_OK);
        assert_eq!((f.exit)(i.c), FMI2_OK, "{}", i.log.last());
    }
}

#[test]
fn tunable_parameters_in_step_mode() {
    let i = Inst::initialised(None);
    let mu = vr("contact.friction");
    let mf = vr("wear.mileage_factor");
    assert_eq!(i.step(0.0, 0.01), FMI2_OK);
    assert_eq!(i.set_real(mu, 0.25), FMI2_OK);
    assert_eq!(i.get_real(mu), (FMI2_OK, 0.25));
    assert_eq!(i.set_real(mf, 100.0), FMI2_OK);
    let before = i.get_state();
    assert_eq!(
        i.set_real(mu, 1.6),
        FMI2_ERROR,
        "range still checked in step mode"
    );
    assert_eq!(i.get_real(mu), (FMI2_OK, 0.25), "not applied");
    assert_eq!(i.probe_state(), "Error");
    assert_eq!(unsafe { (fmu().set_state)(i.c, before) }, FMI2_OK);
    assert_eq!(i.set_real(vr("traction.torque[2]"), 1.0e4), FMI2_OK);
    assert_eq!(i.get_real(vr("traction.torque[2]")), (FMI2_OK, 1.0e4));
    assert_eq!(i.step(0.01, 0.01), FMI2_OK);
}

#[test]
fn do_step_checks_time_and_step() {
    let f = fmu();
    let i = Inst::initialised(Some(0.05));
    let s0 = i.get_state();
    for (cp, h, needle) in [
        (0.0, 0.0, "communicationStepSize = 0 must be finite and > 0"),
        (0.0, -0.01, "communicationStepSize = -0.01"),
        (0.0, f64::NAN, "communicationStepSize = NaN"),
        (0.001, 0.01, "does not match the FMU time 0"),
        (0.0, 0.06, "past stopTime = 0.05"),
    ] {
        i.log.clear();
        assert_eq!(i.step(cp, h), FMI2_ERROR, "{needle}");
        assert!(i.log.contains(needle), "{needle}: {}", i.log.all());
        assert_eq!(i.probe_state(), "Error", "{needle}");
        assert_eq!(unsafe { (f.set_state)(i.c, s0) }, FMI2_OK);
    }
    // 50 accumulated steps of 1 ms reach the stop time within the tolerance.
    let mut t = 0.0;
    for _ in 0..50 {
        assert_eq!(i.step(t, 0.001), FMI2_OK, "t = {t}: {}", i.log.last());
        t += 0.001;
    }
    let mut tl = 0.0;
    unsafe {
        assert_eq!(
            (f.get_real_status)(i.c, FMI2_LAST_SUCCESSFUL_TIME, &mut tl),
            FMI2_OK
        );
    }
    assert!((tl - 0.05).abs() < 1e-12, "{tl}");
    // vehicle.position = V t at the end (independent: V from the default parameter).
    let (s, x) = i.get_real(vr("vehicle.position"));
    assert_eq!(s, FMI2_OK);
    assert!((x - 60.0 / 3.6 * 0.05).abs() < 1e-9, "{x}");
    assert_eq!(i.step(t, 0.001), FMI2_ERROR);
}

#[test]
fn debug_logging_categories() {
    let f = fmu();
    let i = Inst::initialised(None);
    unsafe {
        let cats = [c"logEvents".as_ptr()];
        assert_eq!((f.set_debug)(i.c, FMI2_TRUE, 1, cats.as_ptr()), FMI2_OK);
        i.log.clear();
        assert_eq!(i.step(0.0, 0.001), FMI2_OK);
        assert!(i.log.contains("fmi2DoStep: t = 0"), "{}", i.log.last());
        assert_eq!((f.set_debug)(i.c, FMI2_FALSE, 0, std::ptr::null()), FMI2_OK);
        i.log.clear();
        assert_eq!(i.step(0.001, 0.001), FMI2_OK);
        assert!(i.log.0.lock().unwrap().is_empty(), "logging off: no events");
        // Errors are reported even with logging off.
        assert_eq!(i.step(5.0, 0.001), FMI2_ERROR);
        assert!(i.log.contains("does not match"));
        let bad = [c"noSuchCategory".as_ptr()];
        assert_eq!((f.set_debug)(i.c, FMI2_TRUE, 1, bad.as_ptr()), FMI2_ERROR);
    }
}

#[test]
fn state_get_set_and_serialize_are_bit_identical() {
    let f = fmu();
    let h = 0.001;
    let a = Inst::initialised(None);
    a.run(0.0, h, 20);
    let mut st: Fmi2FmuState = std::ptr::null_mut();
    unsafe {
        assert_eq!((f.get_state)(a.c, &mut st), FMI2_OK);
    }
    let first = a.run(0.02, h, 20);
    unsafe {
        assert_eq!((f.set_state)(a.c, st), FMI2_OK);
    }
    let again = a.run(0.02, h, 20);
    assert_eq!(
        first.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        again.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
    let bytes = a.serialize_state(st);
    let b = Inst::new();
    let mut st_b: Fmi2FmuState = std::ptr::null_mut();
    unsafe {
        assert_eq!(
            (f.deser)(b.c, bytes.as_ptr() as *const c_char, bytes.len(), &mut st_b),
            FMI2_OK,
            "{}",
            b.log.last()
        );
        assert_eq!((f.set_state)(b.c, st_b), FMI2_OK, "{}", b.log.last());
    }
    let fresh = b.run(0.02, h, 20);
    assert_eq!(
        first.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        fresh.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
    unsafe {
        assert_eq!((f.free_state)(a.c, &mut st), FMI2_OK);
        assert!(st.is_null());
        assert_eq!((f.free_state)(b.c, &mut st_b), FMI2_OK);
    }
}

#[test]
fn corrupt_serialized_states_rejected() {
    let f = fmu();
    let a = Inst::initialised(None);
    a.run(0.0, 0.001, 5);
    let mut st: Fmi2FmuState = std::ptr::null_mut();
    unsafe { assert_eq!((f.get_state)(a.c, &mut st), FMI2_OK) };
    let good = a.serialize_state(st);
    let b = Inst::new();
    let try_buf = |buf: &[u8]| unsafe {
        let mut s: Fmi2FmuState = std::ptr::null_mut();
        let r = (f.deser)(b.c, buf.as_ptr() as *const c_char, buf.len(), &mut s);
        if r == FMI2_OK {
            (f.free_state)(b.c, &mut s);
        }
        r
    };
    assert_eq!(try_buf(&good), FMI2_OK);
    // Truncations at every length (including empty).
    for n in 0..good.len() {
        assert_eq!(try_buf(&good[..n]), FMI2_ERROR, "truncated to {n}");
    }
    // Single bit flips spread over the buffer (header and payload).
    let stride = (good.len() / 97).max(1);
    for pos in (0..good.len()).step_by(stride) {
        for bit in [0, 3, 7] {
            let mut c = good.clone();
            c[pos] ^= 1 << bit;
            assert_eq!(try_buf(&c), FMI2_ERROR, "bit {bit} of byte {pos} flipped");
        }
    }
    // Foreign buffers: pseudo-random bytes (deterministic LCG), another magic, extra bytes.
    let mut x = 12345u64;
    let junk: Vec<u8> = (0..good.len())
        .map(|_| {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (x >> 56) as u8
        })
        .collect();
    assert_eq!(try_buf(&junk), FMI2_ERROR);
    let mut other = good.clone();
    other[..8].copy_from_slice(b"FMUSTATE");
    assert_eq!(try_buf(&other), FMI2_ERROR);
    let mut longer = good.clone();
    longer.extend_from_slice(&[0; 16]);
    assert_eq!(try_buf(&longer), FMI2_ERROR);
    assert!(b.log.contains("checksum") && b.log.contains("truncated"));
    unsafe {
        assert_eq!(
            (f.deser)(b.c, std::ptr::null(), 10, &mut std::ptr::null_mut()),
            FMI2_ERROR
        );
        // Buffer too small for fmi2SerializeFMUstate.
        let mut small = vec![0u8; 4];
        assert_eq!(
            (f.ser)(a.c, st, small.as_mut_ptr() as *mut c_char, 4),
            FMI2_ERROR
        );
        (f.free_state)(a.c, &mut st);
    }
}

#[test]
fn two_instances_in_threads_match_sequential_runs() {
    let run = || {
        let i = Inst::initialised(None);
        i.run(0.0, 0.001, 50)
    };
    let seq1 = run();
    let seq2 = run();
    let (t1, t2) = std::thread::scope(|s| {
        let a = s.spawn(run);
        let b = s.spawn(run);
        (a.join().unwrap(), b.join().unwrap())
    });
    assert_eq!(bits(&seq1), bits(&seq2));
    assert_eq!(bits(&seq1), bits(&t1));
    assert_eq!(bits(&seq1), bits(&t2));
}

/// The equivalent conicity is computed when it is read (`Access::OnDemandOutput`): after the
/// first profile updates (every wheel completes a revolution in the first 0.25 s) the value
/// `fmi2GetReal` returns is bit for bit the conicity of the current worn profiles, as the
/// Rust API's `refresh_indicators` computes it on an identical run, and not the value of the
/// profiles before (the same run read before the updates).
#[test]
fn conicity_output_is_that_of_the_current_profiles_when_read() {
    use locotrackwear::params::Params;
    use locotrackwear::simulation::Simulation;
    let i = Inst::named("conicity");
    let f = fmu();
    let flexible = vr("track.flexible");
    let mileage = vr("wear.mileage_factor");
    let con = vr("wheelset[1].equivalent_conicity");
    unsafe {
        assert_eq!((f.set_bool)(i.c, &flexible, 1, &FMI2_FALSE), FMI2_OK);
        assert_eq!(i.set_real(mileage, 3000.0), FMI2_OK);
        assert_eq!(
            (f.setup)(i.c, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0),
            FMI2_OK
        );
        assert_eq!((f.enter)(i.c), FMI2_OK);
        assert_eq!((f.exit)(i.c), FMI2_OK, "{}", i.log.last());
    }
    let (s, before) = i.get_real(con);
    assert_eq!(s, FMI2_OK);
    for k in 0..300 {
        assert_eq!(i.step(k as f64 * 1e-3, 1e-3), FMI2_OK, "{}", i.log.last());
    }
    let (s, after) = i.get_real(con);
    assert_eq!(s, FMI2_OK);
    let mut p = Params::default();
    p.track.flexible = false;
    p.wear.mileage_factor = 3000.0;
    let res = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu_build/resources");
    let mut sim = Simulation::new(p, &res).unwrap();
    sim.refresh_indicators();
    let new = sim.outputs().wheelset[0].equivalent_conicity;
    for _ in 0..300 {
        sim.do_step(1e-3).unwrap();
    }
    assert!(
        sim.revolutions().iter().all(|&n| n >= 1),
        "{:?}",
        sim.revolutions()
    );
    let stale = sim.outputs().wheelset[0].equivalent_conicity;
    sim.refresh_indicators();
    let current = sim.outputs().wheelset[0].equivalent_conicity;
    assert!(new > 0.05 && current > 0.05, "conicity {new} / {current}");
    assert_eq!(before.to_bits(), new.to_bits(), "at the start");
    assert_eq!(
        after.to_bits(),
        current.to_bits(),
        "after the profile updates"
    );
    assert_ne!(
        current.to_bits(),
        new.to_bits(),
        "the worn pair's conicity differs"
    );
    assert_eq!(
        stale.to_bits(),
        new.to_bits(),
        "do_step leaves it to the reader"
    );
}
