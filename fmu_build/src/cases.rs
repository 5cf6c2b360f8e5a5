//! `fmu_build cases`: the study cases of the model (`docs/solver.md`, "Study cases") run through
//! the plain Rust `Simulation` API, one summary row per case in `summary.csv`.
//!
//! Cases (ids as listed by `--list`):
//! - `c1-R<r>-<track>-<strategy>`: Table 3, R = 300 / 400 / 600 / 800 m with 142 / 106 / 71 /
//!   53 mm cant at 60 km/h; `c2-...`: Table 4, R = 1000 / 2000 / 3000 / 4000 m with 76 / 38 /
//!   25 / 19 mm at 80 km/h. Each on the 1090 m track (50 m tangent, 80 m transition, 800 m
//!   arc, 80 m transition, 80 m tangent), flexible (`flex`) and rigid (`rigid`) track, wear
//!   strategy `rev` (per_revolution) and `fixed`.
//! - `c3-R300-arc200-...`: the further curving case, R300 as above with a 200 m arc.
//! - `t-<v>`: tangent track at 80..135 km/h in 5 km/h steps (ride and safety indices), 1090 m
//!   of tangent (*our choice*: the same length as the curves), flexible track, per_revolution.
//!
//! Every run: constant speed, no traction, the Chinese mainline irregularities (defaults),
//! outputs sampled every 1 ms. Summary columns: maximum Q/P of any wheel (instantaneous, and
//! the 2 m sliding mean of EN 14363), maximum unloading ratio, maximum lateral wheel force Q,
//! maximum car body floor accelerations and the Sperling indices (floor above bogie 1; empty
//! when the record is shorter than the index needs), the total wear area of all wheels, the
//! largest wear depth and its wheel, the wall time and the real-time factor.
//!
//! Options: `--only ID[,ID...]` (default: all), `--length-scale F` (every layout section
//! scaled by `F`, for quick checks; 1 for the study), `--out DIR` (default `results/cases`),
//! `--list` (print the ids and exit).

use crate::accuracy::{max_sliding_mean, scale_layout};
use locotrackwear::params::Params;
use locotrackwear::ride::{sperling_index, RideDirection};
use locotrackwear::simulation::Simulation;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// One case: its id and parameters.
struct Case {
    id: String,
    params: Params,
}

/// Every case of the spec (see the module doc).
fn all_cases() -> Vec<Case> {
    let mut v = Vec::new();
    let curves: [(u32, f64, f64, f64, f64); 9] = [
        (1, 300.0, 0.142, 60.0, 800.0),
        (1, 400.0, 0.106, 60.0, 800.0),
        (1, 600.0, 0.071, 60.0, 800.0),
        (1, 800.0, 0.053, 60.0, 800.0),
        (2, 1000.0, 0.076, 80.0, 800.0),
        (2, 2000.0, 0.038, 80.0, 800.0),
        (2, 3000.0, 0.025, 80.0, 800.0),
        (2, 4000.0, 0.019, 80.0, 800.0),
        (3, 300.0, 0.142, 60.0, 200.0),
    ];
    for (group, radius, cant, kmh, arc) in curves {
        for flexible in [true, false] {
            for strategy in [1, 0] {
                let mut p = Params::default();
                p.layout.radius = radius;
                p.layout.superelevation = cant;
                p.layout.circular = arc;
                p.vehicle.speed = kmh / 3.6;
                p.track.flexible = flexible;
                p.wear.update_strategy = strategy;
                let arc_tag = if group == 3 { "-arc200" } else { "" };
                v.push(Case {
                    id: format!(
                        "c{group}-R{radius}{arc_tag}-{}-{}",
                        if flexible { "flex" } else { "rigid" },
                        if strategy == 1 { "rev" } else { "fixed" }
                    ),
                    params: p,
                });
            }
        }
    }
    for kmh in (80..=135).step_by(5) {
        let mut p = Params::default();
        p.layout.radius = 0.0;
        p.layout.superelevation = 0.0;
        p.vehicle.speed = kmh as f64 / 3.6;
        v.push(Case {
            id: format!("t-{kmh:03}"),
            params: p,
        });
    }
    v
}

const HEADER: &str = "case,radius_m,superelevation_m,speed_kmh,track,strategy,length_m,\
max_qp,max_qp_2m,max_unloading,max_q_kN,max_floor_acc_z,max_floor_acc_y,sperling_z,\
sperling_y,wear_area_total_m2,max_wear_depth_m,max_wear_wheel,wall_s,rtf";

/// Runs one case; returns its summary row.
fn run_case(case: &Case, length_scale: f64, resources: &Path) -> Result<String, String> {
    let mut p = case.params.clone();
    scale_layout(&mut p.layout, length_scale);
    locotrackwear::variables::validate_params(&p)?;
    let length = p.layout.total_length();
    let speed = p.vehicle.speed;
    let t0 = std::time::Instant::now();
    let mut sim = Simulation::new(p.clone(), resources).map_err(|e| format!("{}: {e}", case.id))?;
    let n = (length / speed / 1e-3).floor() as usize;
    let mut qp_wheel: Vec<Vec<f64>> = (0..8).map(|_| Vec::with_capacity(n)).collect();
    let (mut max_qp, mut max_un, mut max_q): (f64, f64, f64) = (0.0, 0.0, 0.0);
    let (mut acc_z, mut acc_y) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for _ in 0..n {
        sim.do_step(1e-3).map_err(|e| format!("{}: {e}", case.id))?;
        let o = sim.outputs();
        // after the 10 m irregularity fade-in
        if o.vehicle_position < 10.0 {
            continue;
        }
        for (w, ws) in o.wheelset.iter().enumerate() {
            max_un = max_un.max(ws.unloading_ratio);
            for (s, wh) in ws.wheel.iter().enumerate() {
                let qp = wh.derailment_coefficient.abs();
                max_qp = max_qp.max(qp);
                max_q = max_q.max(wh.q.abs());
                qp_wheel[2 * w + s].push(qp);
            }
        }
        acc_z.push(o.carbody_floor_acc_z[0]);
        acc_y.push(o.carbody_floor_acc_y[0]);
    }
    let wall = t0.elapsed().as_secs_f64();
    let window = (2.0 / (speed * 1e-3)).round() as usize;
    let max_qp_2m = qp_wheel
        .iter()
        .map(|q| max_sliding_mean(q, window))
        .fold(f64::NAN, f64::max);
    let amax = |a: &[f64]| a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let sperling =
        |a: &[f64], d| sperling_index(a, 1e-3, d).map_or(String::new(), |w| format!("{w:.4}"));
    let o = sim.outputs();
    let mut area = 0.0;
    let (mut depth, mut depth_wheel) = (0.0, String::new());
    for (w, ws) in o.wheelset.iter().enumerate() {
        for (s, wh) in ws.wheel.iter().enumerate() {
            area += wh.wear_area;
            if wh.wear_depth_max > depth {
                depth = wh.wear_depth_max;
                depth_wheel = format!("ws{}_{}", w + 1, ["left", "right"][s]);
            }
        }
    }
    let sim_time = n as f64 * 1e-3;
    Ok(format!(
        "{},{},{},{:.1},{},{},{:.1},{:.5},{:.5},{:.5},{:.3},{:.4},{:.4},{},{},{:.6e},{:.6e},{},{:.1},{:.3}",
        case.id,
        p.layout.radius,
        p.layout.superelevation,
        speed * 3.6,
        if p.track.flexible { "flexible" } else { "rigid" },
        if p.wear.update_strategy == 1 { "per_revolution" } else { "fixed" },
        length,
        max_qp,
        max_qp_2m,
        max_un,
        max_q * 1e-3,
        amax(&acc_z),
        amax(&acc_y),
        sperling(&acc_z, RideDirection::Vertical),
        sperling(&acc_y, RideDirection::Lateral),
        area,
        depth,
        depth_wheel,
        wall,
        sim_time / wall.max(1e-9)
    ))
}

/// Runs the cases selected by `args`; `resources` is the profile directory.
pub fn cases(args: &[String], resources: &Path) -> Result<(), String> {
    let mut only: Option<Vec<String>> = None;
    let mut scale: f64 = 1.0;
    let mut out = PathBuf::from("results/cases");
    let mut list = false;
    let mut i = 0;
    let value = |i: usize| crate::option_value(args, i);
    while i < args.len() {
        match args[i].as_str() {
            "--only" => {
                only = Some(value(i)?.split(',').map(str::to_string).collect());
                i += 1;
            }
            "--length-scale" => {
                scale = value(i)?
                    .parse()
                    .map_err(|e| format!("--length-scale: {e}"))?;
                i += 1;
            }
            "--out" => {
                out = PathBuf::from(value(i)?);
                i += 1;
            }
            "--list" => list = true,
            other => return Err(format!("cases: unknown option {other}")),
        }
        i += 1;
    }
    if !(scale > 0.0 && scale.is_finite()) {
        return Err(format!("cases: length scale {scale} must be positive"));
    }
    let all = all_cases();
    if list {
        for c in &all {
            println!("{}", c.id);
        }
        return Ok(());
    }
    let selected: Vec<&Case> = match &only {
        None => all.iter().collect(),
        Some(ids) => {
            let mut v = Vec::new();
            for id in ids {
                let c = all
                    .iter()
                    .find(|c| &c.id == id)
                    .ok_or_else(|| format!("cases: unknown case {id} (see --list)"))?;
                v.push(c);
            }
            v
        }
    };
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut summary = String::from(HEADER);
    summary.push('\n');
    let path = out.join("summary.csv");
    for c in selected {
        let row = run_case(c, scale, resources)?;
        println!("{row}");
        let _ = writeln!(summary, "{row}");
        // written after every case, so a long study keeps what it has
        std::fs::write(&path, &summary).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    eprintln!("cases: wrote {}", path.display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_case_list_is_the_spec_s() {
        let all = all_cases();
        // 9 curves x 2 tracks x 2 strategies + 12 tangent speeds
        assert_eq!(all.len(), 9 * 4 + 12);
        let r300 = all.iter().find(|c| c.id == "c1-R300-flex-rev").unwrap();
        assert_eq!(
            r300.params,
            Params::default(),
            "the R300 case is the default"
        );
        let t = all.iter().find(|c| c.id == "t-135").unwrap();
        assert!((t.params.vehicle.speed * 3.6 - 135.0).abs() < 1e-12);
        assert_eq!(t.params.layout.radius, 0.0);
        let c3 = all
            .iter()
            .find(|c| c.id == "c3-R300-arc200-rigid-fixed")
            .unwrap();
        assert_eq!(c3.params.layout.circular, 200.0);
        assert!(!c3.params.track.flexible && c3.params.wear.update_strategy == 0);
    }

    #[test]
    fn a_shortened_case_writes_its_summary_row() {
        let dir = std::env::temp_dir().join(format!("ltw_cases_{}", std::process::id()));
        let res = Path::new(env!("CARGO_MANIFEST_DIR")).join("resources");
        let args: Vec<String> = [
            "--only",
            "c2-R4000-rigid-fixed",
            "--length-scale",
            "0.05",
            "--out",
        ]
        .iter()
        .map(|s| s.to_string())
        .chain(std::iter::once(dir.display().to_string()))
        .collect();
        cases(&args, &res).unwrap();
        let text = std::fs::read_to_string(dir.join("summary.csv")).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 2);
        let head: Vec<&str> = lines[0].split(',').collect();
        let row: Vec<&str> = lines[1].split(',').collect();
        assert_eq!(head.len(), row.len());
        assert_eq!(row[0], "c2-R4000-rigid-fixed");
        // 54.5 m of track: Q/P, unloading and wear are finite and positive
        let col = |name: &str| -> f64 {
            row[head.iter().position(|h| *h == name).unwrap()]
                .parse()
                .unwrap()
        };
        assert!((col("length_m") - 54.5).abs() < 1e-9);
        for name in ["max_qp", "max_qp_2m", "max_unloading", "wear_area_total_m2"] {
            let v = col(name);
            assert!(v.is_finite() && v > 0.0, "{name} = {v}");
        }
        assert!(col("max_qp_2m") <= col("max_qp"));
        std::fs::remove_dir_all(&dir).ok();
        assert!(cases(&["--only".into(), "nope".into()], &res).is_err());
        assert!(cases(&["--bogus".into()], &res).is_err());
    }
}
