//! Micro-benchmark of the online contact search: ns per call per wheel.
//!
//! Plain `fn main` (harness = false): times `WheelRailGeometry::search` with
//! `std::time::Instant` over many calls on the default S1002 / UIC60 pair, for a tread-only case,
//! a two-point (tread + flange root) case and a yawed, rolled wheelset on a displaced rail, and prints
//! the time per call per wheel (the thread's CPU time of the fastest of 10 batches, and the
//! mean wall time), with the lobe search (`contact.normal_law` 0 and 1), the
//! Kik-Piotrowski zones (2) and the zones with strip collocation (3), the ratios measured in
//! the same run. Run with
//! `cargo bench --bench contact_search`.

use locotrackwear::contact::geometry::WheelRailGeometry;
use locotrackwear::contact::profile::{RailProfile, WheelProfile};
use locotrackwear::contact::{ContactSet, RailPose, WheelsetPose};
use locotrackwear::frame::Side;
use locotrackwear::params::{
    ContactParams, TrackParams, NORMAL_LAW_KIK_PIOTROWSKI, NORMAL_LAW_ZHAI, NORMAL_LAW_ZONE_STRIPS,
};
use std::hint::black_box;
use std::path::PathBuf;
use std::time::Instant;

/// CPU time of the calling thread (s).
fn thread_cpu_seconds() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid timespec for clock_gettime to fill
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

fn main() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu_build/resources");
    let w = WheelProfile::from_csv_file(&dir.join("S1002_wheel.csv")).expect("wheel table");
    let r = RailProfile::from_csv_file(&dir.join("UIC60_rail.csv")).expect("rail table");
    // the paper's lobe search (laws 0 and 1); the default law's zones are `kp` below
    let g = WheelRailGeometry::new(
        r,
        &w,
        &ContactParams {
            normal_law: NORMAL_LAW_ZHAI,
            ..ContactParams::default()
        },
        &TrackParams::default(),
        0.625,
    )
    .expect("geometry");
    // two-point case: left wheel at the tread / flange-root jump (y = 5.02 mm), lowered to
    // about 50 um penetration
    let two = {
        let ws = WheelsetPose {
            y: 5.021e-3,
            ..Default::default()
        };
        let (_, dz) = g
            .rigid_contact(Side::Left, &w, &ws, &RailPose::default())
            .expect("contact");
        WheelsetPose { z: dz - 6e-5, ..ws }
    };
    // yawed and rolled wheelset on a displaced, rolled rail, lowered to ~50 um
    let rail_displaced = RailPose {
        y: 0.5e-3,
        z: -2e-5,
        roll: 1e-3,
    };
    let yawed = {
        let ws = WheelsetPose {
            y: 3e-3,
            z: 0.0,
            roll: 2e-3,
            yaw: 5e-3,
        };
        let (_, dz) = g
            .rigid_contact(Side::Left, &w, &ws, &rail_displaced)
            .expect("contact");
        WheelsetPose { z: dz - 6e-5, ..ws }
    };
    let cases = [
        (
            "tread, centred",
            WheelsetPose {
                z: -6e-5,
                ..Default::default()
            },
            RailPose::default(),
        ),
        ("tread + flange root, y = 5.02 mm", two, RailPose::default()),
        (
            "yaw 5 mrad, roll 2 mrad, rail displaced",
            yawed,
            rail_displaced,
        ),
    ];
    // the same pair with another normal-force law
    let with_law = |normal_law: i32| {
        WheelRailGeometry::new(
            g.rail().clone(),
            &w,
            &ContactParams {
                normal_law,
                ..ContactParams::default()
            },
            &TrackParams::default(),
            0.625,
        )
        .expect("geometry")
    };
    let kp = with_law(NORMAL_LAW_KIK_PIOTROWSKI);
    let strips = with_law(NORMAL_LAW_ZONE_STRIPS);
    let env = |name: &str| {
        std::env::var(name)
            .ok()
            .and_then(|v| v.parse::<usize>().ok())
    };
    let (calls, only) = (env("CONTACT_SEARCH_CALLS"), env("CONTACT_SEARCH_CASE"));
    let mut out = ContactSet::default();
    let mut zhai_ns = [0.0; 3];
    let mut kp_ns = [0.0; 3];
    let all = cases.iter().chain(cases.iter()).chain(cases.iter());
    for (case, (name, ws, rp)) in all.enumerate() {
        let (g, law) = match case / 3 {
            0 => (&g, ", lobe search"),
            1 => (&kp, ", Kik-Piotrowski zones"),
            _ => (&strips, ", zones with strip collocation"),
        };
        let (ws, rp) = (*ws, *rp);
        // 10 batches of 20 000 calls: the fastest batch by the thread's CPU time (robust
        // against other processes on a loaded machine), and the mean wall time over all
        // (CONTACT_SEARCH_CALLS=n: one batch of n calls after n warm-up calls, and
        // CONTACT_SEARCH_CASE=i: only case i, for counting instructions under valgrind)
        if only.is_some_and(|c| c != case) {
            continue;
        }
        let (batches, n, warm) = calls.map_or((10, 20_000, 1000), |n| (1, n, n));
        for _ in 0..warm {
            g.search(Side::Left, &w, black_box(&ws), &rp, &mut out);
        }
        let t0 = Instant::now();
        let mut count = 0usize;
        let mut best = f64::INFINITY;
        for _ in 0..batches {
            let c0 = thread_cpu_seconds();
            for i in 0..n {
                let mut p = ws;
                p.y += (i % 7) as f64 * 1e-8; // defeat any caching by the optimiser
                g.search(Side::Left, &w, black_box(&p), black_box(&rp), &mut out);
                count += out.count;
            }
            best = best.min(thread_cpu_seconds() - c0);
        }
        let wall = t0.elapsed().as_secs_f64() / (batches * n) as f64 * 1e9;
        let ns = best / n as f64 * 1e9;
        let n = batches * n;
        let ratio = match case / 3 {
            0 => {
                zhai_ns[case] = ns;
                String::new()
            }
            1 => {
                kp_ns[case - 3] = ns;
                format!(", {:.2}x the lobe search", ns / zhai_ns[case - 3])
            }
            _ => format!(", {:.2}x the zones", ns / kp_ns[case - 6]),
        };
        println!(
            "contact search [{name}{law}]: {ns:.0} ns per call per wheel (CPU, best batch; wall \
             mean {wall:.0} ns; {:.2} contacts per wheel){ratio}",
            count as f64 / n as f64
        );
    }
    // calibration: one profile evaluation (a few ns on an idle core); if this is much larger
    // the machine is loaded and the numbers above scale with it
    let t0 = Instant::now();
    let mut acc = 0.0;
    let m = 10_000_000;
    for i in 0..m {
        acc += w.height(black_box(-0.05 + (i % 1000) as f64 * 1e-4));
    }
    println!(
        "calibration: {:.1} ns per profile evaluation ({acc:.3})",
        t0.elapsed().as_secs_f64() / m as f64 * 1e9
    );
}
