//! The per-step loop allocates nothing: a counting global allocator around `do_step` on the
//! default case (flexible track, contact, FASTSIM, online wear, window shifts), with the
//! explicit and with the implicit wheel/rail coupling, in every communication step, those
//! with a wheel's per-revolution profile update included (its work vectors and the wheel's
//! profile are reused once the first update has grown them; the eight wheels update at
//! staggered phases, ~4 times per second each).

use locotrackwear::params::{
    Params, COUPLING_EXPLICIT, COUPLING_IMPLICIT, NORMAL_LAW_HERTZ, NORMAL_LAW_KIK_PIOTROWSKI,
    NORMAL_LAW_ZONE_STRIPS,
};
use locotrackwear::simulation::Simulation;
use std::alloc::{GlobalAlloc, Layout, System};
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static ALLOCS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        ALLOCS.fetch_add(1, Ordering::Relaxed);
        System.alloc(l)
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        System.dealloc(p, l)
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        ALLOCS.fetch_add(1, Ordering::Relaxed);
        System.realloc(p, l, n)
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Both couplings with the default normal law, then the Hertz and the Kik-Piotrowski normal
/// laws (the latter samples strips and solves the lobes' interaction in every search). One
/// test: the allocation counter is global, so the cases must not run in parallel threads.
#[test]
fn step_loop_allocates_nothing() {
    for coupling in [COUPLING_EXPLICIT, COUPLING_IMPLICIT] {
        let mut p = Params::default();
        p.solver.coupling = coupling;
        allocation_free(p);
    }
    for law in [
        NORMAL_LAW_HERTZ,
        NORMAL_LAW_KIK_PIOTROWSKI,
        NORMAL_LAW_ZONE_STRIPS,
    ] {
        let mut p = Params::default();
        p.contact.normal_law = law;
        allocation_free(p);
    }
}

fn allocation_free(p: Params) {
    let res = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu_build/resources");
    let mut sim = Simulation::new(p, &res).unwrap();
    // run in past the first window shifts and the first revolution of every wheel (0.236 s)
    for _ in 0..260 {
        sim.do_step(1e-3).unwrap();
    }
    // 0.26 s .. 0.44 s: several window shifts (every 33 ms) and the wheels' staggered
    // revolutions with their profile updates (one every ~30 ms, `simulation::revolution_phase`)
    let mut with_revolution = 0;
    for k in 0..180 {
        let revs = sim.revolutions();
        let before = ALLOCS.load(Ordering::Relaxed);
        sim.do_step(1e-3).unwrap();
        let after = ALLOCS.load(Ordering::Relaxed);
        let revolution = sim.revolutions() != revs;
        with_revolution += usize::from(revolution);
        assert_eq!(
            after - before,
            0,
            "{} allocations in communication step {k} (a wheel revolution in it: {revolution})",
            after - before
        );
    }
    assert!(
        with_revolution >= 4,
        "{with_revolution} steps with a revolution"
    );
}
