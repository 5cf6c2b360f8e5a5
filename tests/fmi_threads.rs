//! Threads (issue 12): N = 8 and N = 32 instances, each instantiated, initialised and stepped
//! in its own thread at the same time, give exactly (bit for bit) the outputs of the same runs
//! done one after the other; one instance called from two threads in turn (never at once)
//! behaves like one thread. Runs are a few 1 ms steps each. The instances differ (axle torque
//! and friction per instance), so a mix-up between instances would show.

mod common;

use common::*;
use locotrackwear::fmi2::types::*;
use std::sync::mpsc;

const H: f64 = 0.001;
const STEPS: usize = 3;

/// Run number k: its own torque and friction, STEPS steps, every Real output after each step.
fn run(k: usize) -> Vec<u64> {
    let i = Inst::new();
    let f = fmu();
    unsafe {
        assert_eq!(
            (f.setup)(i.c, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0),
            FMI2_OK
        );
        assert_eq!(
            i.set_real(vr("contact.friction"), 0.2 + 0.01 * k as f64),
            FMI2_OK
        );
        assert_eq!((f.enter)(i.c), FMI2_OK);
        assert_eq!((f.exit)(i.c), FMI2_OK, "{}", i.log.last());
    }
    assert_eq!(
        i.set_real(vr("traction.torque[1]"), 500.0 * k as f64),
        FMI2_OK
    );
    bits(&i.run(0.0, H, STEPS))
}

#[test]
fn parallel_instances_match_sequential_runs() {
    let sequential: Vec<Vec<u64>> = (0..32).map(run).collect();
    // The runs do differ from one another.
    for k in 1..32 {
        assert_ne!(sequential[k], sequential[0], "run {k}");
    }
    for n in [8usize, 32] {
        let parallel: Vec<Vec<u64>> = std::thread::scope(|s| {
            let hs: Vec<_> = (0..n).map(|k| s.spawn(move || run(k))).collect();
            hs.into_iter().map(|h| h.join().unwrap()).collect()
        });
        for k in 0..n {
            assert_eq!(parallel[k], sequential[k], "N = {n}: instance {k}");
        }
        println!("threads: N = {n} parallel instances bit-identical to sequential runs");
    }
}

/// The instance handle moved between threads (the importer's promise: one call at a time).
struct Handle<'a>(&'a Inst);
// SAFETY: the two threads below use the instance strictly in turn (channel hand-over).
unsafe impl Send for Handle<'_> {}

#[test]
fn one_instance_from_two_threads_in_turn_is_like_one_thread() {
    let steps = 8;
    let want = bits(&Inst::initialised(None).run(0.0, H, steps));
    let i = Inst::initialised(None);
    let got: Vec<u64> = std::thread::scope(|s| {
        let (to_a, a_rx) = mpsc::channel::<Option<Handle>>();
        let (to_b, b_rx) = mpsc::channel::<Option<Handle>>();
        let (back, results) = mpsc::channel::<(usize, Vec<u64>, Handle)>();
        for (rx, parity) in [(a_rx, 0usize), (b_rx, 1)] {
            let back = back.clone();
            s.spawn(move || {
                let mut k = parity;
                while let Ok(Some(h)) = rx.recv() {
                    let out = bits(&h.0.run(k as f64 * H, H, 1));
                    back.send((k, out, h)).unwrap();
                    k += 2;
                }
            });
        }
        let mut all = Vec::new();
        let mut h = Handle(&i);
        for k in 0..steps {
            let to = if k % 2 == 0 { &to_a } else { &to_b };
            to.send(Some(h)).unwrap();
            let (kk, out, hh) = results.recv().unwrap();
            assert_eq!(kk, k);
            all.extend(out);
            h = hh;
        }
        to_a.send(None).unwrap();
        to_b.send(None).unwrap();
        all
    });
    assert_eq!(got, want);
}
