//! A fuzz harness of the C ABI (issue 12), a plain test target on stable Rust.
//!
//! Random call sequences over all 34 functions on one instance (freed and re-created now and
//! then), with random value references, sizes, NULL pointers, NaN/inf/huge values, random
//! strings (invalid UTF-8, `%`, directories), live, freed and bogus FMU-state pointers, and
//! random, truncated, bit-flipped, extended and re-signed (other GUID, other format version)
//! buffers for `fmi2DeSerializeFMUstate`; plus `fmi2Instantiate` with random arguments.
//!
//! Properties checked on every call, against a shadow model of the FMI 2.0 co-simulation state
//! machine written here from the standard (not the FMU's own table):
//! - no crash (the test process survives), no hang (a watchdog aborts after 120 s on one call),
//! - a call the state does not allow returns `fmi2Error`; an allowed call returns only a
//!   status that function can return (e.g. `fmi2DoStep`: OK or Error, never Pending);
//!   where the outcome is certain (NULL arguments, unknown value references, a stale state
//!   pointer, a corrupt buffer, a live state pointer) exactly that status,
//! - after `fmi2Error` the instance is in the Error state (the next calls show it),
//! - afterwards a valid run on a fresh instance, next to the fuzzed one, is bit-identical to a
//!   reference run made before.
//!
//! Default (in `make test`): seed 12, 4000 calls; `LTW_FUZZ_CASES=n` and `LTW_FUZZ_SEED=s` for
//! longer runs. Prints the number of calls and of distinct (function, status, state) paths.
//! Simulated time stays tiny: steps of at most 2 ms, parameters that make the model expensive
//! are only set to their defaults or to invalid values.

mod common;

use common::*;
use locotrackwear::fmi2::state_io;
use locotrackwear::fmi2::types::*;
use locotrackwear::params::Params;
use locotrackwear::variables::{self, Access, VarType};
use std::collections::BTreeSet;
use std::ffi::{c_char, CString};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

/// splitmix64.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn chance(&mut self, p: f64) -> bool {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64 * 1.0 < p
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn pick<'a, T>(&mut self, v: &'a [T]) -> &'a T {
        &v[self.below(v.len())]
    }
}

/// Shadow state (the FMU never enters StepInProgress/StepFailed/StepCanceled: no async step).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum S {
    Instantiated,
    Init,
    StepComplete,
    Terminated,
    Error,
}

use S::*;

/// Allowed states per function, from the FMI 2.0 co-simulation state table (section 4.2.4).
fn allowed(f: &str, s: S) -> bool {
    let all = true;
    match f {
        "fmi2SetDebugLogging"
        | "fmi2Reset"
        | "fmi2GetFMUstate"
        | "fmi2SetFMUstate"
        | "fmi2FreeFMUstate"
        | "fmi2SerializedFMUstateSize"
        | "fmi2SerializeFMUstate"
        | "fmi2DeSerializeFMUstate" => all,
        "fmi2SetupExperiment" | "fmi2EnterInitializationMode" => s == Instantiated,
        "fmi2ExitInitializationMode" => s == Init,
        "fmi2Terminate" | "fmi2DoStep" => s == StepComplete,
        "fmi2GetReal"
        | "fmi2GetInteger"
        | "fmi2GetBoolean"
        | "fmi2GetString"
        | "fmi2GetDirectionalDerivative" => matches!(s, Init | StepComplete | Terminated | Error),
        "fmi2SetReal"
        | "fmi2SetInteger"
        | "fmi2SetBoolean"
        | "fmi2SetString"
        | "fmi2SetRealInputDerivatives" => matches!(s, Instantiated | Init | StepComplete),
        "fmi2GetRealOutputDerivatives"
        | "fmi2GetStatus"
        | "fmi2GetRealStatus"
        | "fmi2GetIntegerStatus"
        | "fmi2GetBooleanStatus"
        | "fmi2GetStringStatus" => {
            matches!(s, StepComplete | Terminated | Error)
        }
        "fmi2CancelStep" => false,
        _ => panic!("{f}"),
    }
}

/// Statuses an allowed call of `f` may return.
fn possible(f: &str) -> &'static [Fmi2Status] {
    match f {
        "fmi2GetStatus" | "fmi2GetIntegerStatus" | "fmi2GetStringStatus" => {
            &[FMI2_DISCARD, FMI2_ERROR]
        }
        "fmi2CancelStep"
        | "fmi2GetDirectionalDerivative"
        | "fmi2SetRealInputDerivatives"
        | "fmi2GetRealOutputDerivatives" => &[FMI2_ERROR],
        _ => &[FMI2_OK, FMI2_ERROR],
    }
}

/// The fuzzed functions: every one that takes an instance (`common`).
const FUNCTIONS: [&str; 30] = INSTANCE_FUNCTIONS;

/// Parameters that may take any value of their range here (cheap to build and run); all
/// others are set only to their default or to an invalid value.
const FREE_PARAMS: [&str; 9] = [
    "contact.friction",
    "wear.mileage_factor",
    "solver.coupling",
    "track.irregularity.seed",
    "track.flexible",
    "track.irregularity.enabled",
    "wear.enabled",
    "contact.hertz_conical",
    "track.curve.direction",
];

fn special_real(r: &mut Rng) -> f64 {
    *r.pick(&[
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::MAX,
        -f64::MAX,
        1e300,
        -1e300,
        f64::MIN_POSITIVE,
        -0.0,
        0.0,
        -1.0,
        1e-320,
    ])
}

fn random_string(r: &mut Rng) -> Vec<u8> {
    match r.below(6) {
        0 => b"S1002_wheel.csv".to_vec(),
        1 => b"UIC60_rail.csv".to_vec(),
        2 => r
            .pick(&[
                &b""[..],
                b"../etc/passwd",
                b"a%d%s%n.csv",
                b"dir/x.csv",
                b"..",
            ])
            .to_vec(),
        3 => r
            .pick(&[&b"logEvents"[..], b"logAll", b"logStatusError", b"nope"])
            .to_vec(),
        _ => (0..r.below(24)).map(|_| 1 + r.below(255) as u8).collect(),
    }
}

/// One live FMU-state pointer of the fuzzed instance and the mode it restores.
struct Saved {
    p: Fmi2FmuState,
    mode: S,
}

struct Fuzz {
    r: Rng,
    i: Inst,
    s: S,
    saved: Vec<Saved>,
    freed: Vec<Fmi2FmuState>,
    buffers: Vec<(Vec<u8>, S)>,
    paths: BTreeSet<(&'static str, Fmi2Status, S)>,
    calls: u64,
}

impl Fuzz {
    fn vr(&mut self, ty: Option<VarType>) -> u32 {
        let t = variables::table();
        match self.r.below(10) {
            0 => self.r.next() as u32,
            1 => t.len() as u32 + self.r.below(3) as u32,
            2..=4 => self.r.below(t.len()) as u32,
            _ => {
                let cands: Vec<u32> = t
                    .iter()
                    .filter(|v| ty.is_none_or(|ty| v.var_type == ty))
                    .map(|v| v.value_reference)
                    .collect();
                *self.r.pick(&cands)
            }
        }
    }

    /// A value for Real variable `vr`.
    fn real_for(&mut self, vr: u32) -> f64 {
        let Some(v) = variables::by_vr(vr) else {
            return special_real(&mut self.r);
        };
        if self.r.chance(0.3) {
            return special_real(&mut self.r);
        }
        match v.access {
            Access::RealParam { get, min, max, .. } => {
                if FREE_PARAMS.contains(&v.name.as_str()) {
                    let hi = if v.name == "wear.mileage_factor" {
                        1e3
                    } else {
                        max
                    };
                    min + self.r.unit() * (hi - min)
                } else if self.r.chance(0.5) {
                    get(&Params::default())
                } else {
                    max * 10.0 + 1.0
                }
            }
            Access::Torque { .. } => (self.r.unit() - 0.5) * 2e5,
            _ => self.r.unit(),
        }
    }

    fn int_for(&mut self, vr: u32) -> i32 {
        match variables::by_vr(vr).map(|v| (v.name.as_str(), &v.access)) {
            Some((name, Access::IntParam { get, min, max, .. })) => {
                if FREE_PARAMS.contains(&name) {
                    *min + self.r.below((*max - *min) as usize + 1) as i32
                } else if self.r.chance(0.5) {
                    get(&Params::default())
                } else {
                    *self.r.pick(&[i32::MIN, i32::MAX, *max + 1, *min - 1])
                }
            }
            _ => self.r.next() as i32,
        }
    }

    fn state_ptr(&mut self) -> Fmi2FmuState {
        match self.r.below(8) {
            0 => std::ptr::null_mut(),
            1 => (self.r.next() as usize & !7 | 8) as Fmi2FmuState, // never dereferenced
            2 if !self.freed.is_empty() => *self.r.pick(&self.freed),
            _ if !self.saved.is_empty() => self.saved[self.r.below(self.saved.len())].p,
            _ => std::ptr::null_mut(),
        }
    }

    fn live(&self, p: Fmi2FmuState) -> Option<usize> {
        self.saved.iter().position(|s| s.p == p)
    }

    /// A buffer for fmi2DeSerializeFMUstate and whether it must be accepted (with its mode).
    fn buffer(&mut self) -> (Vec<u8>, Option<S>) {
        if self.buffers.is_empty() || self.r.chance(0.1) {
            let n = self.r.below(300);
            let mut b: Vec<u8> = (0..n).map(|_| self.r.next() as u8).collect();
            if self.r.chance(0.5) && b.len() >= 8 {
                b[..8].copy_from_slice(state_io::MAGIC);
            }
            return (b, None);
        }
        let k = self.r.below(self.buffers.len());
        let (mut b, mode) = self.buffers[k].clone();
        match self.r.below(7) {
            0 | 1 => (b, Some(mode)),
            2 => {
                b.truncate(self.r.below(b.len()));
                (b, None)
            }
            3 => {
                for _ in 0..1 + self.r.below(3) {
                    let i = self.r.below(b.len());
                    b[i] ^= 1 << self.r.below(8);
                }
                (b, None)
            }
            4 => {
                b.extend((0..1 + self.r.below(9)).map(|_| self.r.next() as u8));
                (b, None)
            }
            5 => {
                // Another format version, correctly signed.
                let v = state_io::FORMAT_VERSION + 1 + self.r.below(5) as u32;
                b[8..12].copy_from_slice(&v.to_le_bytes());
                fix_checksum(&mut b);
                (b, None)
            }
            _ => {
                // Another GUID (same length), correctly signed.
                let i = 15 + self.r.below(8);
                b[i] = if b[i] == b'0' { b'1' } else { b'0' };
                fix_checksum(&mut b);
                (b, None)
            }
        }
    }

    /// One random call on the fuzzed instance.
    fn step(&mut self) {
        let f = fmu();
        // Half the time a call that the shadow state allows, and now and then the call that
        // leads on (Enter, Exit, DoStep, Reset / SetFMUstate out of Error), so that the deeper
        // states are reached.
        let name: &'static str = if self.r.chance(0.15) {
            match self.s {
                Instantiated => "fmi2EnterInitializationMode",
                Init => "fmi2ExitInitializationMode",
                StepComplete => "fmi2DoStep",
                Terminated => "fmi2Reset",
                Error => ["fmi2Reset", "fmi2SetFMUstate"][self.r.below(2)],
            }
        } else {
            loop {
                let n = *self.r.pick(&FUNCTIONS);
                if self.r.chance(0.5) || allowed(n, self.s) {
                    break n;
                }
            }
        };
        let c = self.i.c;
        let before = self.s;
        let mut exact: Option<Fmi2Status> = None;
        let mut on_ok: Box<dyn FnMut(&mut Fuzz)> = Box::new(|_| {});
        let nvr = *self.r.pick(&[0usize, 1, 1, 2, 3, 7]);
        let null_vr = self.r.chance(0.05);
        let null_val = self.r.chance(0.05);
        let ty = match name {
            "fmi2GetReal" | "fmi2SetReal" => Some(VarType::Real),
            "fmi2GetInteger" | "fmi2SetInteger" => Some(VarType::Integer),
            "fmi2GetBoolean" | "fmi2SetBoolean" => Some(VarType::Boolean),
            "fmi2GetString" | "fmi2SetString" => Some(VarType::String),
            _ => None,
        };
        let vrs: Vec<u32> = (0..nvr).map(|_| self.vr(ty)).collect();
        if ty.is_some() && nvr > 0 {
            if null_vr || null_val {
                exact = Some(FMI2_ERROR);
            } else if vrs
                .iter()
                .any(|&v| variables::by_vr(v).is_none_or(|d| Some(d.var_type) != ty))
            {
                // The first unknown or mistyped reference fails the call (any earlier one may
                // fail too).
                exact = Some(FMI2_ERROR);
            }
        }
        let vp = if null_vr {
            std::ptr::null()
        } else {
            vrs.as_ptr()
        };
        let status = unsafe {
            match name {
                "fmi2SetDebugLogging" => {
                    let cats: Vec<CString> = (0..self.r.below(3))
                        .map(|_| CString::new(random_string(&mut self.r)).unwrap())
                        .collect();
                    let ptrs: Vec<*const c_char> = cats.iter().map(|s| s.as_ptr()).collect();
                    let on = self.r.below(3) as i32;
                    if self.r.chance(0.1) {
                        // NULL categories with nCategories > 0.
                        exact = Some(FMI2_ERROR);
                        (f.set_debug)(c, on, 1 + self.r.below(2), std::ptr::null())
                    } else {
                        if ptrs.is_empty() {
                            exact = Some(FMI2_OK);
                        }
                        (f.set_debug)(c, on, ptrs.len(), ptrs.as_ptr())
                    }
                }
                "fmi2SetupExperiment" => {
                    let pick = |r: &mut Rng| if r.chance(0.2) { special_real(r) } else { 0.0 };
                    let (t0, stop, tol) = (pick(&mut self.r), pick(&mut self.r), pick(&mut self.r));
                    let stop = if self.r.chance(0.5) {
                        0.02 + self.r.unit()
                    } else {
                        stop
                    };
                    (f.setup)(
                        c,
                        self.r.below(2) as i32,
                        tol,
                        t0,
                        self.r.below(2) as i32,
                        stop,
                    )
                }
                "fmi2EnterInitializationMode" => {
                    on_ok = Box::new(|z| z.s = Init);
                    exact = Some(FMI2_OK);
                    (f.enter)(c)
                }
                "fmi2ExitInitializationMode" => {
                    on_ok = Box::new(|z| z.s = StepComplete);
                    (f.exit)(c)
                }
                "fmi2Terminate" => {
                    on_ok = Box::new(|z| z.s = Terminated);
                    exact = Some(FMI2_OK);
                    (f.terminate)(c)
                }
                "fmi2Reset" => {
                    on_ok = Box::new(|z| z.s = Instantiated);
                    exact = Some(FMI2_OK);
                    (f.reset)(c)
                }
                "fmi2GetReal" => {
                    let mut out = vec![0.0; nvr];
                    let op = if null_val {
                        std::ptr::null_mut()
                    } else {
                        out.as_mut_ptr()
                    };
                    (f.get_real)(c, vp, nvr, op)
                }
                "fmi2GetInteger" | "fmi2GetBoolean" => {
                    let mut out = vec![0i32; nvr];
                    let op = if null_val {
                        std::ptr::null_mut()
                    } else {
                        out.as_mut_ptr()
                    };
                    let g = if name == "fmi2GetInteger" {
                        f.get_int
                    } else {
                        f.get_bool
                    };
                    g(c, vp, nvr, op)
                }
                "fmi2GetString" => {
                    let mut out = vec![std::ptr::null(); nvr];
                    let op = if null_val {
                        std::ptr::null_mut()
                    } else {
                        out.as_mut_ptr()
                    };
                    let s = (f.get_str)(c, vp, nvr, op);
                    if s == FMI2_OK {
                        for p in out {
                            assert!(!p.is_null());
                            let _ = std::ffi::CStr::from_ptr(p).to_bytes().len();
                        }
                    }
                    s
                }
                "fmi2SetReal" => {
                    let vals: Vec<f64> = vrs.iter().map(|&v| self.real_for(v)).collect();
                    let p = if null_val {
                        std::ptr::null()
                    } else {
                        vals.as_ptr()
                    };
                    (f.set_real)(c, vp, nvr, p)
                }
                "fmi2SetInteger" => {
                    let vals: Vec<i32> = vrs.iter().map(|&v| self.int_for(v)).collect();
                    let p = if null_val {
                        std::ptr::null()
                    } else {
                        vals.as_ptr()
                    };
                    (f.set_int)(c, vp, nvr, p)
                }
                "fmi2SetBoolean" => {
                    let vals: Vec<i32> = (0..nvr).map(|_| *self.r.pick(&[0, 1, 2, -1])).collect();
                    let p = if null_val {
                        std::ptr::null()
                    } else {
                        vals.as_ptr()
                    };
                    (f.set_bool)(c, vp, nvr, p)
                }
                "fmi2SetString" => {
                    let strs: Vec<CString> = (0..nvr)
                        .map(|_| CString::new(random_string(&mut self.r)).unwrap())
                        .collect();
                    let mut ptrs: Vec<*const c_char> = strs.iter().map(|s| s.as_ptr()).collect();
                    if nvr > 0 && self.r.chance(0.1) {
                        ptrs[0] = std::ptr::null();
                        exact = Some(FMI2_ERROR);
                    }
                    let p = if null_val {
                        std::ptr::null()
                    } else {
                        ptrs.as_ptr()
                    };
                    (f.set_str)(c, vp, nvr, p)
                }
                "fmi2GetFMUstate" => {
                    let null_arg = self.r.chance(0.05);
                    let mut st = if self.r.chance(0.7) {
                        std::ptr::null_mut()
                    } else {
                        self.state_ptr()
                    };
                    let old = st;
                    exact = Some(
                        if null_arg || (!old.is_null() && self.live(old).is_none()) {
                            FMI2_ERROR
                        } else {
                            FMI2_OK
                        },
                    );
                    let s = (f.get_state)(
                        c,
                        if null_arg {
                            std::ptr::null_mut()
                        } else {
                            &mut st
                        },
                    );
                    if s == FMI2_OK {
                        let mode = self.s;
                        match self.live(old) {
                            Some(k) => {
                                assert_eq!(st, old);
                                self.saved[k].mode = mode;
                            }
                            None => self.saved.push(Saved { p: st, mode }),
                        }
                    }
                    s
                }
                "fmi2SetFMUstate" => {
                    let p = self.state_ptr();
                    let k = self.live(p);
                    exact = Some(if k.is_some() { FMI2_OK } else { FMI2_ERROR });
                    if let Some(k) = k {
                        let mode = self.saved[k].mode;
                        on_ok = Box::new(move |z| z.s = mode);
                    }
                    (f.set_state)(c, p)
                }
                "fmi2FreeFMUstate" => {
                    let null_arg = self.r.chance(0.05);
                    let mut p = self.state_ptr();
                    let old = p;
                    exact = Some(
                        if null_arg || !(old.is_null() || self.live(old).is_some()) {
                            FMI2_ERROR
                        } else {
                            FMI2_OK
                        },
                    );
                    let s = (f.free_state)(
                        c,
                        if null_arg {
                            std::ptr::null_mut()
                        } else {
                            &mut p
                        },
                    );
                    if s == FMI2_OK && !old.is_null() {
                        assert!(p.is_null());
                        let k = self.live(old).unwrap();
                        self.saved.swap_remove(k);
                        self.freed.push(old);
                    }
                    s
                }
                "fmi2SerializedFMUstateSize" | "fmi2SerializeFMUstate" => {
                    let p = self.state_ptr();
                    let k = self.live(p);
                    let mut n = 0usize;
                    let s1 = (f.ser_size)(c, p, &mut n);
                    if name == "fmi2SerializedFMUstateSize" {
                        exact = Some(if k.is_some() { FMI2_OK } else { FMI2_ERROR });
                        s1
                    } else {
                        let s1_ok = s1 == FMI2_OK;
                        if !s1_ok {
                            n = 64;
                        }
                        // Right size, too small, or larger than needed.
                        let len = match self.r.below(4) {
                            0 => n / 2,
                            1 => n + 16,
                            _ => n,
                        };
                        let mut b = vec![0u8; len];
                        exact = Some(if k.is_some() && len >= n && s1_ok {
                            FMI2_OK
                        } else {
                            FMI2_ERROR
                        });
                        let s = (f.ser)(c, p, b.as_mut_ptr() as *mut c_char, len);
                        if s == FMI2_OK {
                            b.truncate(n);
                            let mode = self.saved[k.unwrap()].mode;
                            if self.buffers.len() < 3 {
                                self.buffers.push((b, mode));
                            } else {
                                let j = self.r.below(3);
                                self.buffers[j] = (b, mode);
                            }
                        }
                        s
                    }
                }
                "fmi2DeSerializeFMUstate" => {
                    let (b, good) = self.buffer();
                    let null_bytes = self.r.chance(0.05);
                    let mut st = if self.r.chance(0.7) {
                        std::ptr::null_mut()
                    } else {
                        self.state_ptr()
                    };
                    let old = st;
                    exact = Some(if good.is_some() && !null_bytes {
                        FMI2_OK
                    } else {
                        FMI2_ERROR
                    });
                    let bp = if null_bytes {
                        std::ptr::null()
                    } else {
                        b.as_ptr() as *const c_char
                    };
                    let s = (f.deser)(c, bp, b.len(), &mut st);
                    if s == FMI2_OK {
                        let mode = good.unwrap();
                        match self.live(old) {
                            Some(k) => {
                                assert_eq!(st, old);
                                self.saved[k].mode = mode;
                            }
                            None => self.saved.push(Saved { p: st, mode }),
                        }
                    }
                    s
                }
                "fmi2GetDirectionalDerivative" => {
                    let mut out = vec![0.0; nvr];
                    let dv = vec![1.0; nvr];
                    (f.dir_der)(c, vp, nvr, vp, nvr, dv.as_ptr(), out.as_mut_ptr())
                }
                "fmi2SetRealInputDerivatives" => {
                    let ord = vec![1i32; nvr];
                    let dv = vec![0.0; nvr];
                    (f.in_der)(c, vp, nvr, ord.as_ptr(), dv.as_ptr())
                }
                "fmi2GetRealOutputDerivatives" => {
                    let ord = vec![1i32; nvr];
                    let mut out = vec![0.0; nvr];
                    (f.out_der)(c, vp, nvr, ord.as_ptr(), out.as_mut_ptr())
                }
                "fmi2DoStep" => {
                    // Usually at the FMU's time, as an importer would.
                    let mut now = 0.0;
                    if before == StepComplete {
                        assert_eq!(
                            (f.get_real_status)(c, FMI2_LAST_SUCCESSFUL_TIME, &mut now),
                            FMI2_OK
                        );
                    }
                    let cp = match self.r.below(8) {
                        0 => special_real(&mut self.r),
                        1 => now + 0.5,
                        _ => now,
                    };
                    let h = match self.r.below(8) {
                        0 => special_real(&mut self.r),
                        1 => -1e-3,
                        _ => 1e-4 + self.r.unit() * 1.9e-3,
                    };
                    let s = (f.do_step)(c, cp, h, self.r.below(2) as i32);
                    if s == FMI2_OK {
                        assert!(h > 0.0 && h <= 2e-3, "accepted step {h}");
                        // Outputs after an accepted step are finite.
                        let outs = real_outputs();
                        let mut v = vec![0.0; outs.len()];
                        assert_eq!(
                            (f.get_real)(c, outs.as_ptr(), outs.len(), v.as_mut_ptr()),
                            FMI2_OK
                        );
                        assert!(
                            v.iter().all(|x| x.is_finite()),
                            "non-finite output after fmi2OK"
                        );
                    }
                    s
                }
                "fmi2CancelStep" => (f.cancel)(c),
                "fmi2GetStatus" | "fmi2GetIntegerStatus" | "fmi2GetBooleanStatus" => {
                    let kind = self.r.below(6) as i32 - 1;
                    let mut v = 0i32;
                    let p = if self.r.chance(0.1) {
                        std::ptr::null_mut()
                    } else {
                        &mut v as *mut i32
                    };
                    let g = match name {
                        "fmi2GetStatus" => f.get_status,
                        "fmi2GetIntegerStatus" => f.get_int_status,
                        _ => f.get_bool_status,
                    };
                    g(c, kind, p)
                }
                "fmi2GetRealStatus" => {
                    let kind = self.r.below(6) as i32 - 1;
                    let mut v = 0.0;
                    let p = if self.r.chance(0.1) {
                        std::ptr::null_mut()
                    } else {
                        &mut v as *mut f64
                    };
                    (f.get_real_status)(c, kind, p)
                }
                "fmi2GetStringStatus" => {
                    let mut v: Fmi2String = std::ptr::null();
                    let p = if self.r.chance(0.1) {
                        std::ptr::null_mut()
                    } else {
                        &mut v as *mut Fmi2String
                    };
                    (f.get_str_status)(c, self.r.below(6) as i32 - 1, p)
                }
                _ => unreachable!(),
            }
        };
        self.calls += 1;
        // The properties.
        let ctx = || {
            format!(
                "call {} {name} in {before:?}: status {status}; log: {}",
                self.calls,
                self.i.log.last()
            )
        };
        if !allowed(name, before) {
            assert_eq!(status, FMI2_ERROR, "{}", ctx());
        } else {
            assert!(possible(name).contains(&status), "{}", ctx());
            if let Some(e) = exact {
                assert_eq!(status, e, "{}", ctx());
            }
        }
        self.paths.insert((name, status, before));
        if status == FMI2_ERROR {
            self.s = Error;
        } else if allowed(name, before) {
            on_ok(self);
        }
        self.i.log.clear();
    }

    /// Frees the fuzzed instance (in whatever state) and makes a new one.
    fn renew(&mut self) {
        // The old instance's states become foreign pointers for the new one (refused, never
        // dereferenced).
        self.freed.extend(self.saved.drain(..).map(|s| s.p));
        self.paths.insert(("fmi2FreeInstance", FMI2_OK, self.s));
        self.i = Inst::new();
        self.s = Instantiated;
    }
}

/// `fmi2Instantiate` with random arguments: NULL unless all are valid, never a crash.
fn fuzz_instantiate(r: &mut Rng, paths: &mut BTreeSet<(&'static str, Fmi2Status, S)>) -> u64 {
    let f = fmu();
    let log = Log::default();
    let cb = callbacks(&log);
    let silent = Fmi2CallbackFunctions { logger: None, ..cb };
    let good_guid = guid();
    let good_res = resource_uri();
    let mut n = 0;
    for _ in 0..200 {
        let name = CString::new(if r.chance(0.7) {
            b"fz".to_vec()
        } else {
            random_string(r)
        })
        .unwrap();
        let g = if r.chance(0.6) {
            good_guid.clone()
        } else {
            CString::new(random_string(r)).unwrap()
        };
        let res = if r.chance(0.6) {
            good_res.clone()
        } else {
            CString::new(random_string(r)).unwrap()
        };
        let ty = *r.pick(&[
            FMI2_CO_SIMULATION,
            FMI2_CO_SIMULATION,
            FMI2_MODEL_EXCHANGE,
            7,
            -1,
        ]);
        let nulls = r.below(8);
        let pn = if nulls == 0 {
            std::ptr::null()
        } else {
            name.as_ptr()
        };
        let pg = if nulls == 1 {
            std::ptr::null()
        } else {
            g.as_ptr()
        };
        let pr = if nulls == 2 {
            std::ptr::null()
        } else {
            res.as_ptr()
        };
        let pcb: *const Fmi2CallbackFunctions = match nulls {
            3 => std::ptr::null(),
            4 => &silent,
            _ => &cb,
        };
        let valid = nulls > 3
            && !name.as_bytes().is_empty()
            && std::str::from_utf8(name.as_bytes()).is_ok()
            && g == good_guid
            && res == good_res
            && ty == FMI2_CO_SIMULATION;
        let c =
            unsafe { (f.instantiate)(pn, ty, pg, pr, pcb, r.below(2) as i32, r.below(2) as i32) };
        assert_eq!(!c.is_null(), valid, "fmi2Instantiate: {}", log.last());
        paths.insert((
            "fmi2Instantiate",
            if c.is_null() { FMI2_ERROR } else { FMI2_OK },
            Instantiated,
        ));
        unsafe { (f.free)(c) };
        n += 1;
    }
    n
}

#[test]
fn fuzz_the_c_abi() {
    let cases: u64 = std::env::var("LTW_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(4000);
    let seed: u64 = std::env::var("LTW_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(12);
    let reference = bits(&Inst::initialised(None).run(0.0, 1e-3, 10));

    // Watchdog: abort (with the last call) if one call takes more than 120 s.
    let progress = Arc::new(AtomicU64::new(0));
    let done = Arc::new(AtomicU64::new(0));
    {
        let (progress, done) = (progress.clone(), done.clone());
        std::thread::spawn(move || {
            let (mut last, mut since) = (u64::MAX, std::time::Instant::now());
            while done.load(Ordering::Relaxed) == 0 {
                std::thread::sleep(std::time::Duration::from_millis(200));
                let p = progress.load(Ordering::Relaxed);
                if p != last {
                    (last, since) = (p, std::time::Instant::now());
                } else if since.elapsed().as_secs() > 120 {
                    eprintln!("fuzz: call {p} hangs (> 120 s)");
                    std::process::abort();
                }
            }
        });
    }

    let mut z = Fuzz {
        r: Rng(seed),
        i: Inst::new(),
        s: Instantiated,
        saved: Vec::new(),
        freed: Vec::new(),
        buffers: Vec::new(),
        paths: BTreeSet::new(),
        calls: 0,
    };
    let t0 = std::time::Instant::now();
    let mut renewals = 0;
    while z.calls < cases {
        progress.store(z.calls, Ordering::Relaxed);
        if z.r.chance(0.002) {
            z.renew();
            renewals += 1;
        }
        z.step();
    }
    let mut r2 = Rng(seed ^ 0xdead_beef);
    let inst_calls = fuzz_instantiate(&mut r2, &mut z.paths);
    progress.store(u64::MAX, Ordering::Relaxed);

    // Platform functions.
    unsafe {
        assert!(!(fmu().types_platform)().is_null() && !(fmu().version)().is_null());
    }

    // A valid run on a fresh instance, next to the fuzzed one, is bit-identical.
    let fresh = bits(&Inst::initialised(None).run(0.0, 1e-3, 10));
    assert_eq!(
        fresh, reference,
        "run after fuzzing differs from the reference run"
    );
    done.store(1, Ordering::Relaxed);

    let functions: BTreeSet<&str> = z.paths.iter().map(|p| p.0).collect();
    println!(
        "fuzz: seed {seed}, {} calls on the instance + {inst_calls} fmi2Instantiate + 2 platform \
         calls in {:.1} s ({renewals} free/instantiate renewals); {} distinct (function, status, \
         state) paths over {} functions",
        z.calls,
        t0.elapsed().as_secs_f64(),
        z.paths.len(),
        functions.len() + 2
    );
    // Every function was called, and the deeper states were reached.
    assert_eq!(functions.len(), 32, "{functions:?}");
    for s in [Init, StepComplete, Terminated, Error] {
        assert!(
            z.paths.iter().any(|p| p.2 == s),
            "state {s:?} never reached"
        );
    }
    assert!(z.paths.contains(&("fmi2DoStep", FMI2_OK, StepComplete)));
    assert!(z
        .paths
        .iter()
        .any(|p| p.0 == "fmi2DeSerializeFMUstate" && p.1 == FMI2_OK));
    assert!(z
        .paths
        .iter()
        .any(|p| p.0 == "fmi2SetFMUstate" && p.1 == FMI2_OK && p.2 == Error));
}
