//! `fmu_build study`: runs one case through the plain Rust `Simulation` API (not the C ABI) and
//! writes what a wear study needs at the end of the run: the time series of the main outputs
//! and, per wheel, the final wheel profile (original and current/worn) with the accumulated
//! wear depth.
//!
//! Options: `--stop-time T` (s, default: the whole default track), `--rigid`, `--fixed`
//! (wear strategy fixed instead of per_revolution), `--mileage-factor F`, `--out DIR`
//! (default `results/study`).

use locotrackwear::frame::Side;
use locotrackwear::params::Params;
use locotrackwear::simulation::Simulation;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Runs the study described by `args`; `resources` is the profile directory.
pub fn study(args: &[String], resources: &Path) -> Result<(), String> {
    let mut p = Params::default();
    let mut stop = p.layout.total_length() / p.vehicle.speed;
    let mut out = PathBuf::from("results/study");
    let mut i = 0;
    let value = |i: usize| crate::option_value(args, i);
    while i < args.len() {
        match args[i].as_str() {
            "--stop-time" => {
                stop = crate::parsed_value(args, i)?;
                i += 1;
            }
            "--mileage-factor" => {
                p.wear.mileage_factor = crate::parsed_value(args, i)?;
                i += 1;
            }
            "--out" => {
                out = PathBuf::from(value(i)?);
                i += 1;
            }
            "--rigid" => p.track.flexible = false,
            "--fixed" => p.wear.update_strategy = 0,
            other => return Err(format!("study: unknown option {other}")),
        }
        i += 1;
    }
    if !(stop > 0.0 && stop.is_finite()) {
        return Err(format!("study: stop time {stop} must be positive"));
    }
    locotrackwear::variables::validate_params(&p)?;
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let t0 = std::time::Instant::now();
    let mut sim = Simulation::new(p, resources).map_err(|e| e.to_string())?;
    for w in sim.warnings() {
        eprintln!("study: warning: {w}");
    }
    let t_init = t0.elapsed().as_secs_f64();
    let original: Vec<_> = (0..8)
        .map(|k| sim.wheel_profile(k / 2, Side::BOTH[k % 2]).clone())
        .collect();
    let mut series = String::from("time_s,position_m");
    for w in 1..=4 {
        for s in ["left", "right"] {
            write!(
                series,
                ",ws{w}_{s}_P_N,ws{w}_{s}_Q_N,ws{w}_{s}_wear_area_m2"
            )
            .unwrap();
        }
    }
    series.push('\n');
    let n = (stop / 1e-3).round() as usize;
    let t1 = std::time::Instant::now();
    for k in 0..n {
        sim.do_step(1e-3).map_err(|e| e.to_string())?;
        if k % 10 == 9 {
            let o = sim.outputs();
            write!(series, "{:.3},{:.4}", sim.time(), o.vehicle_position).unwrap();
            for ws in &o.wheelset {
                for wh in &ws.wheel {
                    write!(series, ",{:.2},{:.2},{:.6e}", wh.p, wh.q, wh.wear_area).unwrap();
                }
            }
            series.push('\n');
        }
    }
    let wall = t1.elapsed().as_secs_f64();
    std::fs::write(out.join("outputs.csv"), series).map_err(|e| e.to_string())?;
    for (k, orig) in original.iter().enumerate() {
        let (ws, side) = (k / 2, Side::BOTH[k % 2]);
        let worn = sim.wheel_profile(ws, side);
        let (s_pts, r0_pts) = orig.points();
        let mut csv = String::from(
            "# wheel profile at the end of the study: s_w from the taping line (+ towards the flange)\n\
             s_w_mm,r_original_mm,r_worn_mm,wear_depth_um\n",
        );
        for (s, r0) in s_pts.iter().zip(r0_pts) {
            let depth = sim.wear().depth_at(k, *s);
            writeln!(
                csv,
                "{:.4},{:.6},{:.6},{:.6}",
                s * 1e3,
                r0 * 1e3,
                worn.height(*s) * 1e3,
                depth * 1e6
            )
            .unwrap();
        }
        let name = format!("worn_profile_ws{}_{}.csv", ws + 1, side.name());
        std::fs::write(out.join(name), csv).map_err(|e| e.to_string())?;
    }
    println!(
        "study: {stop} s simulated in {wall:.1} s (real-time factor {:.2}), initial equilibrium {t_init:.2} s; wrote {}",
        stop / wall,
        out.display()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn study_writes_outputs_and_worn_profiles() {
        let dir = std::env::temp_dir().join(format!("ltw_study_{}", std::process::id()));
        let args: Vec<String> = ["--stop-time", "0.05", "--rigid", "--out"]
            .iter()
            .map(|s| s.to_string())
            .chain(std::iter::once(dir.display().to_string()))
            .collect();
        let res = Path::new(env!("CARGO_MANIFEST_DIR")).join("resources");
        study(&args, &res).unwrap();
        let series = std::fs::read_to_string(dir.join("outputs.csv")).unwrap();
        assert_eq!(series.lines().count(), 1 + 5); // header + one row per 10 ms
        for w in 1..=4 {
            for s in ["left", "right"] {
                let p = dir.join(format!("worn_profile_ws{w}_{s}.csv"));
                let text = std::fs::read_to_string(&p).unwrap();
                let rows: Vec<Vec<f64>> = text
                    .lines()
                    .skip(2)
                    .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
                    .collect();
                assert!(rows.len() > 100);
                // worn radius never above the original, depth never negative
                for r in &rows {
                    assert!(r[2] <= r[1] + 1e-9 && r[3] >= 0.0, "{r:?}");
                }
            }
        }
        std::fs::remove_dir_all(&dir).ok();
        assert!(study(&["--bogus".to_string()], &res).is_err());
    }
}
