//! The FMI 2.0 Error state through the C ABI (issue 12): after any call returned `fmi2Error`
//! only the calls the state table allows in `Error` are accepted; every other call returns
//! `fmi2Error` with a message naming the first error and both ways out (`fmi2Reset`,
//! `fmi2SetFMUstate` to a state saved before the error); after either recovery a run is
//! bit-identical to an undisturbed one. (`Fatal` is reached only through a panic: see
//! `fmi_panic.rs`.)

mod common;

use common::*;
use locotrackwear::fmi2::types::*;
use std::ffi::c_char;

const H: f64 = 0.001;
const N: usize = 12;

/// An undisturbed run of N steps of H from t = 0.
fn reference() -> Vec<u64> {
    bits(&Inst::initialised(None).run(0.0, H, N))
}

/// Puts an initialised instance (at FMU time `t`) in the Error state the way the issue found
/// it: `fmi2DoStep` at a communication point that does not match the FMU time.
fn wrong_communication_point(i: &Inst, t: f64) {
    i.log.clear();
    assert_eq!(i.step(t + 0.5, H), FMI2_ERROR);
    assert!(
        i.log.contains("does not match the FMU time"),
        "{}",
        i.log.all()
    );
    assert!(
        i.log
            .contains("fmi2DoStep returned fmi2Error: the instance is now in the Error state")
            && i.log.contains("fmi2Reset")
            && i.log.contains("fmi2SetFMUstate"),
        "{}",
        i.log.all()
    );
}

#[test]
fn do_step_at_the_right_point_is_refused_after_a_wrong_point() {
    let i = Inst::initialised(None);
    i.run(0.0, H, 3);
    wrong_communication_point(&i, 3.0 * H);
    // The issue: the next fmi2DoStep at the right point was accepted. Now it is refused, with
    // the first error and the ways out in the message, and the time did not move.
    i.log.clear();
    assert_eq!(i.step(3.0 * H, H), FMI2_ERROR);
    let m = i.log.all();
    assert!(
        m.contains("fmi2DoStep: not allowed in the Error state"),
        "{m}"
    );
    assert!(
        m.contains("does not match the FMU time"),
        "first error named: {m}"
    );
    assert!(
        m.contains("recover with fmi2Reset")
            && m.contains("fmi2SetFMUstate to an FMU state saved before the error"),
        "{m}"
    );
    let mut t = 0.0;
    assert_eq!(
        unsafe { (fmu().get_real_status)(i.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) },
        FMI2_OK
    );
    assert_eq!(t.to_bits(), (3.0 * H).to_bits());
    assert_eq!(i.probe_state(), "Error");
}

/// Every one of the 34 functions in the Error state: the table's allowed calls run, all others
/// are refused with the recovery message, and the instance stays in Error throughout.
#[test]
fn error_state_allows_exactly_the_table_and_stays() {
    let f = fmu();
    let i = Inst::initialised(None);
    i.run(0.0, H, 2);
    let saved = i.get_state();
    wrong_communication_point(&i, 2.0 * H);
    let c = i.c;
    let p = vr("vehicle.position");
    let mu = vr("contact.friction");
    let modes = vr("track.modes.lateral");
    let en = vr("wear.enabled");
    let wp = vr("contact.wheel_profile");
    let name = c"x.csv".as_ptr();
    let (mut x, mut n, mut st) = (0.0f64, 0i32, 0i32);
    let (xp, np, stp) = (&mut x as *mut f64, &mut n as *mut i32, &mut st as *mut i32);
    let mut sp: Fmi2String = std::ptr::null();
    let spp = &mut sp as *mut Fmi2String;
    let mut size = 0usize;
    let sizep = &mut size as *mut usize;
    let mut buf = vec![0u8; 1 << 24];
    let bufp = buf.as_mut_ptr() as *mut c_char;
    type Case<'a> = (&'a str, Fmi2Status, Box<dyn Fn() -> Fmi2Status + 'a>);
    let allowed: Vec<Case> = unsafe {
        vec![
            (
                "fmi2GetReal",
                FMI2_OK,
                Box::new(|| (f.get_real)(c, &p, 1, xp)),
            ),
            (
                "fmi2GetInteger",
                FMI2_OK,
                Box::new(|| (f.get_int)(c, &modes, 1, np)),
            ),
            (
                "fmi2GetBoolean",
                FMI2_OK,
                Box::new(|| (f.get_bool)(c, &en, 1, np)),
            ),
            (
                "fmi2GetString",
                FMI2_OK,
                Box::new(|| (f.get_str)(c, &wp, 1, spp)),
            ),
            (
                "fmi2GetStatus",
                FMI2_DISCARD,
                Box::new(|| (f.get_status)(c, FMI2_DO_STEP_STATUS, stp)),
            ),
            (
                "fmi2GetRealStatus",
                FMI2_OK,
                Box::new(|| (f.get_real_status)(c, FMI2_LAST_SUCCESSFUL_TIME, xp)),
            ),
            (
                "fmi2GetIntegerStatus",
                FMI2_DISCARD,
                Box::new(|| (f.get_int_status)(c, FMI2_DO_STEP_STATUS, np)),
            ),
            (
                "fmi2GetBooleanStatus",
                FMI2_OK,
                Box::new(|| (f.get_bool_status)(c, FMI2_TERMINATED, np)),
            ),
            (
                "fmi2GetStringStatus",
                FMI2_DISCARD,
                Box::new(|| (f.get_str_status)(c, FMI2_PENDING_STATUS, spp)),
            ),
            (
                "fmi2SetDebugLogging",
                FMI2_OK,
                Box::new(|| (f.set_debug)(c, FMI2_FALSE, 0, std::ptr::null())),
            ),
            (
                "fmi2SerializedFMUstateSize",
                FMI2_OK,
                Box::new(|| (f.ser_size)(c, saved, sizep)),
            ),
            (
                "fmi2SerializeFMUstate",
                FMI2_OK,
                Box::new(|| (f.ser)(c, saved, bufp, 1 << 24)),
            ),
            (
                "fmi2GetFMUstate",
                FMI2_OK,
                Box::new(|| {
                    let mut s: Fmi2FmuState = std::ptr::null_mut();
                    let r = (f.get_state)(c, &mut s);
                    (f.free_state)(c, &mut s);
                    r
                }),
            ),
            // Allowed by the table, but not provided: fmi2Error, the state stays Error.
            (
                "fmi2GetDirectionalDerivative",
                FMI2_ERROR,
                Box::new(|| (f.dir_der)(c, &p, 1, &p, 1, xp, xp)),
            ),
            (
                "fmi2GetRealOutputDerivatives",
                FMI2_ERROR,
                Box::new(|| (f.out_der)(c, &p, 1, &1, xp)),
            ),
        ]
    };
    for (what, want, call) in &allowed {
        i.log.clear();
        assert_eq!(call(), *want, "{what}: {}", i.log.all());
        assert!(!i.log.contains("not allowed in the Error state"), "{what}");
        assert_eq!(i.probe_state(), "Error", "{what}");
    }
    type Refused<'a> = (&'a str, Box<dyn Fn() -> Fmi2Status + 'a>);
    let refused: Vec<Refused> = unsafe {
        vec![
            (
                "fmi2SetupExperiment",
                Box::new(|| (f.setup)(c, 0, 0.0, 0.0, 0, 0.0)),
            ),
            ("fmi2EnterInitializationMode", Box::new(|| (f.enter)(c))),
            ("fmi2ExitInitializationMode", Box::new(|| (f.exit)(c))),
            ("fmi2Terminate", Box::new(|| (f.terminate)(c))),
            ("fmi2DoStep", Box::new(|| (f.do_step)(c, 2.0 * H, H, 0))),
            ("fmi2CancelStep", Box::new(|| (f.cancel)(c))),
            ("fmi2SetReal", Box::new(|| (f.set_real)(c, &mu, 1, &0.2))),
            (
                "fmi2SetInteger",
                Box::new(|| (f.set_int)(c, &modes, 1, &10)),
            ),
            ("fmi2SetBoolean", Box::new(|| (f.set_bool)(c, &en, 1, &0))),
            ("fmi2SetString", Box::new(|| (f.set_str)(c, &wp, 1, &name))),
            (
                "fmi2SetRealInputDerivatives",
                Box::new(|| (f.in_der)(c, &mu, 1, &1, &0.0)),
            ),
        ]
    };
    for (what, call) in &refused {
        i.log.clear();
        assert_eq!(call(), FMI2_ERROR, "{what}");
        let m = i.log.all();
        assert!(
            m.contains(&format!("{what}: not allowed in the Error state"))
                && m.contains("does not match the FMU time")
                && m.contains("fmi2Reset")
                && m.contains("fmi2SetFMUstate"),
            "{what}: {m}"
        );
        assert_eq!(i.probe_state(), "Error", "{what}");
    }
    // The refused set was not applied.
    assert_eq!(i.get_real(mu), (FMI2_OK, 0.3));
    // The platform functions need no instance.
    unsafe {
        assert!(!(f.types_platform)().is_null() && !(f.version)().is_null());
        // fmi2SetFMUstate to the state saved before the error, then fmi2Reset: both recover.
        assert_eq!((f.set_state)(c, saved), FMI2_OK);
        assert_eq!(i.step(2.0 * H, H), FMI2_OK, "{}", i.log.last());
        wrong_communication_point(&i, 3.0 * H);
        assert_eq!((f.reset)(c), FMI2_OK);
        assert_eq!((f.enter)(c), FMI2_OK);
    }
    // fmi2FreeInstance in the Error state: by Drop of a second instance in Error.
    let j = Inst::initialised(None);
    wrong_communication_point(&j, 0.0);
    drop(j);
}

#[test]
fn recovery_by_reset_then_run_is_bit_identical() {
    let f = fmu();
    let want = reference();
    let i = Inst::initialised(None);
    i.run(0.0, H, 5);
    wrong_communication_point(&i, 5.0 * H);
    unsafe {
        assert_eq!((f.reset)(i.c), FMI2_OK);
        assert_eq!(
            (f.setup)(i.c, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0),
            FMI2_OK
        );
        assert_eq!((f.enter)(i.c), FMI2_OK);
        assert_eq!((f.exit)(i.c), FMI2_OK, "{}", i.log.last());
    }
    assert_eq!(bits(&i.run(0.0, H, N)), want);
}

#[test]
fn recovery_by_set_fmu_state_saved_before_the_error_is_bit_identical() {
    let f = fmu();
    let want = reference();
    let k = 4;
    let i = Inst::initialised(None);
    let head = i.run(0.0, H, k);
    let saved = i.get_state();
    let bytes = i.serialize_state(saved);
    // Disturbed: more steps, then the error.
    i.run(k as f64 * H, H, 3);
    wrong_communication_point(&i, (k + 3) as f64 * H);
    // A state saved in the Error state restores the Error state.
    let in_error = i.get_state();
    unsafe {
        assert_eq!((f.set_state)(i.c, saved), FMI2_OK, "{}", i.log.last());
        let mut got = head.clone();
        got.extend(i.run(k as f64 * H, H, N - k));
        assert_eq!(bits(&got), want);
        assert_eq!((f.set_state)(i.c, in_error), FMI2_OK);
        assert_eq!(i.probe_state(), "Error");
        // The serialized form of the state saved before the error, deserialized in the Error
        // state, recovers too.
        let mut st: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(
            (f.deser)(i.c, bytes.as_ptr() as *const c_char, bytes.len(), &mut st),
            FMI2_OK,
            "{}",
            i.log.last()
        );
        assert_eq!((f.set_state)(i.c, st), FMI2_OK);
        let mut got = head;
        got.extend(i.run(k as f64 * H, H, N - k));
        assert_eq!(bits(&got), want);
    }
}

#[test]
fn failed_recovery_keeps_the_error_state() {
    let f = fmu();
    let i = Inst::initialised(None);
    wrong_communication_point(&i, 0.0);
    unsafe {
        // Unknown state pointer, a corrupt buffer: still Error, message names the problem.
        i.log.clear();
        assert_eq!((f.set_state)(i.c, 0x40usize as Fmi2FmuState), FMI2_ERROR);
        assert!(i.log.contains("unknown FMU state"), "{}", i.log.all());
        assert_eq!(i.probe_state(), "Error");
        let junk = [7u8; 64];
        let mut st: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(
            (f.deser)(i.c, junk.as_ptr() as *const c_char, junk.len(), &mut st),
            FMI2_ERROR
        );
        assert_eq!(i.probe_state(), "Error");
        // The first error is still the one named.
        i.log.clear();
        assert_eq!((f.terminate)(i.c), FMI2_ERROR);
        assert!(
            i.log.contains("does not match the FMU time"),
            "{}",
            i.log.all()
        );
    }
}

#[test]
fn error_from_another_state_needs_recovery_too() {
    // An illegal call in Instantiated and a refused value in InitializationMode both put the
    // instance in Error; fmi2Reset brings it back to Instantiated.
    let f = fmu();
    let i = Inst::new();
    unsafe {
        assert_eq!((f.terminate)(i.c), FMI2_ERROR);
        assert_eq!(i.probe_state(), "Error");
        assert_eq!((f.enter)(i.c), FMI2_ERROR);
        assert_eq!((f.reset)(i.c), FMI2_OK);
        assert_eq!((f.enter)(i.c), FMI2_OK);
        assert_eq!(i.set_real(vr("contact.friction"), -1.0), FMI2_ERROR);
        assert_eq!(i.probe_state(), "Error");
        assert_eq!((f.exit)(i.c), FMI2_ERROR);
        assert!(i.log.contains("contact.friction = -1"), "{}", i.log.all());
        assert_eq!((f.reset)(i.c), FMI2_OK);
        assert_eq!((f.enter)(i.c), FMI2_OK);
        assert_eq!((f.exit)(i.c), FMI2_OK, "{}", i.log.last());
    }
}
