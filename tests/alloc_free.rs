//! The per-step loop allocates nothing: a counting global allocator around `do_step` on the
//! default case (flexible track, contact, FASTSIM, online wear, window shifts), with the
//! explicit and with the implicit wheel/rail coupling, in every communication step without a
//! wheel revolution (the per-revolution profile update may allocate; it runs ~4 times per
//! second per wheel, the eight wheels at staggered phases).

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
fn step_loop_allocates_nothing_between_revolutions() {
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
    // 0.26 s .. 0.44 s: several window shifts (every 33 ms); the wheels' staggered
    // revolutions (one every ~30 ms, `simulation::revolution_phase`) fall in some steps, which
    // are left out
    let (mut checked, mut with_revolution) = (0, 0);
    for k in 0..180 {
        let revs = sim.revolutions();
        let before = ALLOCS.load(Ordering::Relaxed);
        sim.do_step(1e-3).unwrap();
        let after = ALLOCS.load(Ordering::Relaxed);
        if sim.revolutions() != revs {
            with_revolution += 1;
            continue;
        }
        checked += 1;
        assert_eq!(
            after - before,
            0,
            "{} allocations in communication step {k} (no revolution in it)",
            after - before
        );
    }
    assert!(
        checked >= 170 && with_revolution >= 4,
        "{checked} steps checked, {with_revolution} with a revolution"
    );
}
