//! Memory (issue 12), each in a child process (this test binary re-executed with
//! `LTW_MEM_CHILD` set) so that nothing else runs in it:
//! - under valgrind memcheck: a bounded run (`LTW_VALGRIND_STEPS`, default 20 steps of 1 ms =
//!   400 internal steps, with states saved, serialized, restored) and 1000
//!   instantiate/free cycles report no invalid access and no definite or indirect leak. The
//!   test is skipped, with the reason printed, when valgrind is not installed;
//! - the resident memory of one instance, and that it does not grow with the run length
//!   (flat between 700 and 1000 steps of 1 ms, after the warm-up; `LTW_RSS_STEPS=a,b,...` in
//!   the child for other marks: measured flat within 12 kB from 700 to 1900 steps).

mod common;

use common::*;
use locotrackwear::fmi2::types::*;
use std::process::Command;

const H: f64 = 0.001;

fn rss_kb() -> u64 {
    let s = std::fs::read_to_string("/proc/self/status").unwrap();
    s.lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .unwrap()
}

/// The child's work, selected by `LTW_MEM_CHILD` (does nothing in a normal test run).
#[test]
fn memory_child_entry() {
    let Ok(mode) = std::env::var("LTW_MEM_CHILD") else {
        return;
    };
    let f = fmu();
    match mode.as_str() {
        "valgrind" => {
            let steps: usize = std::env::var("LTW_VALGRIND_STEPS")
                .ok()
                .and_then(|s| s.parse().ok())
                .unwrap_or(20);
            {
                let i = Inst::initialised(None);
                let half = steps / 2;
                i.run(0.0, H, half);
                let st = i.get_state();
                let bytes = i.serialize_state(st);
                let a = i.run(half as f64 * H, H, steps - half);
                unsafe {
                    assert_eq!((f.set_state)(i.c, st), FMI2_OK);
                    let mut st2: Fmi2FmuState = std::ptr::null_mut();
                    assert_eq!(
                        (f.deser)(i.c, bytes.as_ptr() as *const _, bytes.len(), &mut st2),
                        FMI2_OK
                    );
                    assert_eq!((f.set_state)(i.c, st2), FMI2_OK);
                }
                let b = i.run(half as f64 * H, H, steps - half);
                assert_eq!(bits(&a), bits(&b));
                // An error and the recovery, and a state left for fmi2FreeInstance to free.
                assert_eq!(i.step(99.0, H), FMI2_ERROR);
                assert_eq!(unsafe { (f.reset)(i.c) }, FMI2_OK);
                let _left = i.get_state();
            }
            for k in 0..1000 {
                let i = Inst::new();
                if k % 100 == 0 {
                    let mut st = i.get_state();
                    let _ = i.serialize_state(st);
                    if k % 200 == 0 {
                        unsafe { assert_eq!((f.free_state)(i.c, &mut st), FMI2_OK) };
                    }
                }
            }
            println!("memcheck child: {steps} steps and 1000 instantiate/free cycles done");
        }
        "rss" => {
            // RSS_STEPS: the step counts at which the resident memory is read.
            let marks: Vec<usize> = std::env::var("LTW_RSS_STEPS")
                .unwrap_or_else(|_| "100,700,1000".into())
                .split(',')
                .map(|s| s.parse().unwrap())
                .collect();
            let base = rss_kb();
            let i = Inst::new();
            let inst = rss_kb();
            unsafe {
                assert_eq!((f.enter)(i.c), FMI2_OK);
                assert_eq!((f.exit)(i.c), FMI2_OK);
            }
            let init = rss_kb();
            let mut line = format!("rss_kb base={base} instantiated={inst} initialised={init}");
            let mut done = 0;
            for m in marks {
                i.run(done as f64 * H, H, m - done);
                done = m;
                line += &format!(" steps{m}={}", rss_kb());
            }
            println!("\n{line}");
        }
        m => panic!("unknown LTW_MEM_CHILD {m}"),
    }
}

fn child(mode: &str, wrapper: Option<&[&str]>) -> std::process::Output {
    let exe = std::env::current_exe().unwrap();
    let mut cmd = match wrapper {
        Some(w) => {
            let mut c = Command::new(w[0]);
            c.args(&w[1..]).arg(&exe);
            c
        }
        None => Command::new(&exe),
    };
    cmd.args([
        "--exact",
        "memory_child_entry",
        "--nocapture",
        "--test-threads=1",
    ])
    .env("LTW_MEM_CHILD", mode)
    .output()
    .unwrap()
}

#[test]
fn valgrind_memcheck_bounded_run_and_instantiate_free_cycles() {
    let have = Command::new("valgrind").arg("--version").output();
    if !have.is_ok_and(|o| o.status.success()) {
        println!("SKIPPED: valgrind is not installed (apt-get install valgrind to run this test)");
        return;
    }
    let out = child(
        "valgrind",
        Some(&[
            "valgrind",
            "--tool=memcheck",
            "--leak-check=full",
            "--show-leak-kinds=definite,indirect",
            "--errors-for-leak-kinds=definite,indirect",
            "--error-exitcode=99",
        ]),
    );
    let err = String::from_utf8_lossy(&out.stderr);
    let so = String::from_utf8_lossy(&out.stdout);
    let summary: Vec<&str> = err
        .lines()
        .filter(|l| {
            l.contains("ERROR SUMMARY")
                || l.contains("definitely lost")
                || l.contains("indirectly lost")
                || l.contains("in use at exit")
        })
        .collect();
    println!("valgrind: {}", summary.join(" | "));
    assert!(
        out.status.success(),
        "valgrind child failed ({:?}):\n{so}\n{err}",
        out.status
    );
    assert!(so.contains("1000 instantiate/free cycles done"), "{so}");
    assert!(err.contains("ERROR SUMMARY: 0 errors"), "{err}");
    assert!(
        err.contains("All heap blocks were freed")
            || (err.contains("definitely lost: 0 bytes")
                && err.contains("indirectly lost: 0 bytes")),
        "{err}"
    );
}

#[test]
fn resident_memory_of_one_instance_does_not_grow_with_run_length() {
    let out = child("rss", None);
    let so = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{so}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let line = so
        .lines()
        .find(|l| l.starts_with("rss_kb "))
        .expect("rss line");
    let kb: std::collections::BTreeMap<&str, i64> = line
        .split_whitespace()
        .skip(1)
        .map(|kv| {
            let (k, v) = kv.split_once('=').unwrap();
            (k, v.parse().unwrap())
        })
        .collect();
    let base = kb["base"];
    println!(
        "resident memory: process {base} kB; one instance: instantiated +{} kB, initialised +{} \
         kB, after 100 / 700 / 1000 steps of 1 ms +{} / +{} / +{} kB",
        kb["instantiated"] - base,
        kb["initialised"] - base,
        kb["steps100"] - base,
        kb["steps700"] - base,
        kb["steps1000"] - base
    );
    assert!(
        kb["initialised"] > kb["instantiated"],
        "initialisation builds the model"
    );
    // After the warm-up (first wear updates, window shifts) the resident memory is flat.
    let growth = kb["steps1000"] - kb["steps700"];
    assert!(
        growth < 256,
        "resident memory grew by {growth} kB between 700 and 1000 steps"
    );
}
