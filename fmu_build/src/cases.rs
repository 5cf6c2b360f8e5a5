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
//! largest wear depth and its wheel, the maintenance indicators of the final profiles (the
//! smallest flange thickness Sd and flange slope qR of any wheel, the largest equivalent
//! conicity of any wheelset), the wall time and the real-time factor.
//!
//! Options: `--only ID[,ID...]` (default: all), `--length-scale F` (every layout section
//! scaled by `F`, for quick checks; 1 for the study), `--out DIR` (default `results/cases`),
//! `--jobs N` (cases run concurrently, one simulation per thread; default: the number of
//! cores), `--set NAME=VALUE` (repeatable: a parameter applied to every case after the case's
//! own, checked like `fmu_build run --set`), `--progress-every S` (plain progress lines when
//! stdout is not a terminal, default 10 s), `--list` (print the ids and exit).
//!
//! Parallel runs: `N` worker threads take the next case from the list until none is left; a
//! case that fails (a parameter rejected by the checks, an unstable step, even a panic) is
//! reported on stderr and in `failed.csv` and the others go on; the command exits non-zero
//! at the end when any failed. `summary.csv` holds the rows of the finished cases in the
//! order of the case list and is rewritten after every case, so a long study keeps what it
//! has. Progress: an indicatif bar over the simulated time of all selected cases (finished
//! plus the running ones), with the cases done, failed and running and the time left.
//!
//! Q/P is signed (Q of the wheel on the rail towards the field side, the flange climbing
//! direction, is positive), as in `fmu_build run`.

use crate::accuracy::max_sliding_mean;
use crate::run::{apply_settings, parse_setting, Setting};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use locotrackwear::params::Params;
use locotrackwear::ride::{sperling_index, RideDirection};
use locotrackwear::simulation::Simulation;
use std::fmt::Write as _;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// One case: its id and parameters.
#[derive(Debug, Clone)]
pub struct Case {
    pub id: String,
    pub params: Params,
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
sperling_y,wear_area_total_m2,max_wear_depth_m,max_wear_wheel,min_sd_mm,min_qr_mm,\
max_conicity,wall_s,rtf";

/// Communication step of the study cases (s).
const STEP: f64 = 1e-3;

/// The parameters a case runs with: its own, the layout scaled, then `sets`; checked.
fn case_params(case: &Case, length_scale: f64, sets: &[Setting]) -> Result<Params, String> {
    let mut p = case.params.clone();
    p.layout.scale(length_scale);
    apply_settings(sets, &mut p)?;
    locotrackwear::variables::validate_params(&p)?;
    Ok(p)
}

/// Number of communication steps of a case.
fn case_steps(p: &Params) -> u64 {
    (p.layout.total_length() / p.vehicle.speed / STEP).floor() as u64
}

/// Runs one case with parameters `p` (from [`case_params`]); returns its summary row.
/// `done` counts the communication steps taken (for the progress display).
fn run_case(id: &str, p: Params, resources: &Path, done: &AtomicU64) -> Result<String, String> {
    let length = p.layout.total_length();
    let speed = p.vehicle.speed;
    let t0 = std::time::Instant::now();
    let mut sim = Simulation::new(p.clone(), resources).map_err(|e| e.to_string())?;
    for w in sim.warnings() {
        eprintln!("case {id}: warning: {w}");
    }
    let n = case_steps(&p) as usize;
    let mut qp_wheel: Vec<Vec<f64>> = (0..8).map(|_| Vec::with_capacity(n)).collect();
    let (mut max_qp, mut max_un, mut max_q): (f64, f64, f64) = (0.0, 0.0, 0.0);
    let (mut acc_z, mut acc_y) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for k in 0..n {
        sim.do_step(STEP)
            .map_err(|e| format!("t = {:.3} s: {e}", sim.time()))?;
        done.store(k as u64 + 1, Ordering::Relaxed);
        let o = sim.outputs();
        // after the 10 m irregularity fade-in
        if o.vehicle_position < 10.0 {
            continue;
        }
        for (w, ws) in o.wheelset.iter().enumerate() {
            max_un = max_un.max(ws.unloading_ratio);
            for (s, wh) in ws.wheel.iter().enumerate() {
                let qp = wh.derailment_coefficient;
                max_qp = max_qp.max(qp);
                max_q = max_q.max(wh.q.abs());
                qp_wheel[2 * w + s].push(qp);
            }
        }
        acc_z.push(o.carbody_floor_acc_z[0]);
        acc_y.push(o.carbody_floor_acc_y[0]);
    }
    let wall = t0.elapsed().as_secs_f64();
    let window = (2.0 / (speed * STEP)).round() as usize;
    let max_qp_2m = qp_wheel
        .iter()
        .map(|q| max_sliding_mean(q, window))
        .fold(f64::NAN, f64::max);
    let amax = |a: &[f64]| a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let sperling =
        |a: &[f64], d| sperling_index(a, STEP, d).map_or(String::new(), |w| format!("{w:.4}"));
    sim.refresh_indicators();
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
    // maintenance indicators of the final profiles: the thinnest flange, the smallest qR,
    // the largest equivalent conicity
    let wheels = || o.wheelset.iter().flat_map(|ws| ws.wheel.iter());
    let min_sd = wheels()
        .map(|w| w.flange_thickness)
        .fold(f64::INFINITY, f64::min);
    let min_qr = wheels()
        .map(|w| w.flange_slope)
        .fold(f64::INFINITY, f64::min);
    let max_con = o
        .wheelset
        .iter()
        .map(|ws| ws.equivalent_conicity)
        .fold(f64::NEG_INFINITY, f64::max);
    let sim_time = n as f64 * STEP;
    Ok(format!(
        "{},{},{},{:.1},{},{},{:.1},{:.5},{:.5},{:.5},{:.3},{:.4},{:.4},{},{},{:.6e},{:.6e},{},{:.4},{:.4},{:.5},{:.1},{:.3}",
        id,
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
        min_sd * 1e3,
        min_qr * 1e3,
        max_con,
        wall,
        sim_time / wall.max(1e-9)
    ))
}

/// Outcome of one case: its summary row or its error.
pub type CaseResult = Result<String, String>;

/// Progress display of a parallel study: a bar over the simulated steps of all cases.
struct StudyProgress {
    bar: Option<ProgressBar>,
    every: Duration,
    last: Instant,
    total: u64,
}

impl StudyProgress {
    fn new(total: u64, every: f64, terminal: bool) -> Self {
        let bar = terminal.then(|| {
            let b = ProgressBar::with_draw_target(Some(total.max(1)), ProgressDrawTarget::stdout());
            b.set_style(
                ProgressStyle::with_template(
                    "[{bar:20.cyan/blue}] {percent:>3}% left {eta} {wide_msg}",
                )
                .expect("valid template")
                .progress_chars("=> "),
            );
            b
        });
        Self {
            bar,
            every: Duration::from_secs_f64(every),
            last: Instant::now(),
            total,
        }
    }

    fn update(&mut self, steps: u64, text: &str, start: Instant) {
        match &self.bar {
            Some(b) => {
                b.set_position(steps);
                b.set_message(text.to_string());
            }
            None => {
                if self.last.elapsed() >= self.every {
                    self.last = Instant::now();
                    let wall = start.elapsed().as_secs_f64();
                    let f = steps as f64 / self.total.max(1) as f64;
                    let left = if f > 0.0 {
                        wall * (1.0 - f) / f
                    } else {
                        f64::NAN
                    };
                    println!("cases: {:.1} % | {text} | left {left:.0} s", 100.0 * f);
                }
            }
        }
    }

    /// Prints a line (a finished or failed case) without breaking the bar.
    fn println(&self, line: &str) {
        match &self.bar {
            Some(b) => b.println(line),
            None => println!("{line}"),
        }
    }

    fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}

/// Runs `selected` on `jobs` threads (one simulation per thread), each case with the layout
/// scaled by `scale` and `sets` applied; calls `on_done(index, result)` from the calling thread
/// as cases finish. A failing or panicking case gives an `Err` and the others go on.
pub fn run_parallel(
    selected: &[Case],
    scale: f64,
    sets: &[Setting],
    resources: &Path,
    jobs: usize,
    progress_every: f64,
    mut on_done: impl FnMut(usize, &CaseResult),
) -> Vec<CaseResult> {
    let params: Vec<Result<Params, String>> = selected
        .iter()
        .map(|c| case_params(c, scale, sets))
        .collect();
    let steps: Vec<u64> = params
        .iter()
        .map(|p| p.as_ref().map_or(0, case_steps))
        .collect();
    let total: u64 = steps.iter().sum();
    let done: Vec<AtomicU64> = selected.iter().map(|_| AtomicU64::new(0)).collect();
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<CaseResult>>> = Mutex::new(vec![None; selected.len()]);
    let (tx, rx) = std::sync::mpsc::channel::<usize>();
    let jobs = jobs.clamp(1, selected.len().max(1));
    let start = Instant::now();
    let terminal = std::io::stdout().is_terminal();
    let mut progress = StudyProgress::new(total, progress_every, terminal);
    std::thread::scope(|scope| {
        for _ in 0..jobs {
            let tx = tx.clone();
            let (next, results, done, params) = (&next, &results, &done, &params);
            scope.spawn(move || loop {
                let i = next.fetch_add(1, Ordering::SeqCst);
                if i >= selected.len() {
                    break;
                }
                let id = &selected[i].id;
                let r = match &params[i] {
                    Err(e) => Err(e.clone()),
                    Ok(p) => {
                        let p = p.clone();
                        std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                            run_case(id, p, resources, &done[i])
                        }))
                        .unwrap_or_else(|e| {
                            let msg = e
                                .downcast_ref::<String>()
                                .cloned()
                                .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
                                .unwrap_or_else(|| "unknown panic".into());
                            Err(format!("panicked: {msg}"))
                        })
                    }
                };
                results.lock().unwrap()[i] = Some(r);
                let _ = tx.send(i);
            });
        }
        drop(tx);
        let mut finished = 0;
        let mut failed = 0;
        loop {
            match rx.recv_timeout(Duration::from_millis(200)) {
                Ok(i) => {
                    finished += 1;
                    let r = results.lock().unwrap()[i].clone().expect("stored");
                    match &r {
                        Ok(row) => progress.println(row),
                        Err(e) => {
                            failed += 1;
                            progress.println(&format!("cases: {} FAILED: {e}", selected[i].id));
                        }
                    }
                    on_done(i, &r);
                }
                Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {}
                Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => break,
            }
            let sim: u64 = (0..selected.len())
                .map(|i| {
                    if results.lock().unwrap()[i].is_some() {
                        steps[i]
                    } else {
                        done[i].load(Ordering::Relaxed)
                    }
                })
                .sum();
            let running: Vec<&str> = (0..selected.len())
                .filter(|&i| {
                    done[i].load(Ordering::Relaxed) > 0 && results.lock().unwrap()[i].is_none()
                })
                .map(|i| selected[i].id.as_str())
                .collect();
            let text = format!(
                "{finished}/{} cases done, {failed} failed, {jobs} jobs | running: {}",
                selected.len(),
                running.join(" ")
            );
            progress.update(sim, &text, start);
        }
    });
    progress.finish();
    results
        .into_inner()
        .unwrap()
        .into_iter()
        .map(|r| r.expect("every case ran"))
        .collect()
}

/// Runs the cases selected by `args`; `resources` is the profile directory.
pub fn cases(args: &[String], resources: &Path) -> Result<(), String> {
    let mut only: Option<Vec<String>> = None;
    let mut scale: f64 = 1.0;
    let mut out = PathBuf::from("results/cases");
    let mut list = false;
    let mut jobs = std::thread::available_parallelism().map_or(1, |n| n.get());
    let mut sets = Vec::new();
    let mut progress_every: f64 = 10.0;
    let mut i = 0;
    let value = |i: usize| crate::option_value(args, i);
    while i < args.len() {
        match args[i].as_str() {
            "--only" => {
                only = Some(value(i)?.split(',').map(str::to_string).collect());
                i += 1;
            }
            "--length-scale" => {
                scale = crate::parsed_value(args, i)?;
                i += 1;
            }
            "--out" => {
                out = PathBuf::from(value(i)?);
                i += 1;
            }
            "--jobs" => {
                jobs = crate::parsed_value(args, i)?;
                if jobs == 0 {
                    return Err("cases: --jobs must be >= 1".into());
                }
                i += 1;
            }
            "--set" => {
                sets.push(parse_setting(value(i)?)?);
                i += 1;
            }
            "--progress-every" => {
                progress_every = crate::parsed_value(args, i)?;
                if !(progress_every.is_finite() && progress_every > 0.0) {
                    return Err("cases: --progress-every must be > 0".into());
                }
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
    let selected: Vec<Case> = match &only {
        None => all,
        Some(ids) => {
            let mut v = Vec::new();
            for id in ids {
                let c = all
                    .iter()
                    .find(|c| &c.id == id)
                    .ok_or_else(|| format!("cases: unknown case {id} (see --list)"))?;
                v.push(c.clone());
            }
            v
        }
    };
    run_study(
        &selected,
        scale,
        &sets,
        resources,
        jobs,
        progress_every,
        &out,
    )
}

/// Runs `selected` in parallel and writes `summary.csv` (rows in case order, rewritten after
/// every finished case) and, when a case failed, `failed.csv`; `Err` when any case failed.
pub fn run_study(
    selected: &[Case],
    scale: f64,
    sets: &[Setting],
    resources: &Path,
    jobs: usize,
    progress_every: f64,
    out: &Path,
) -> Result<(), String> {
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let path = out.join("summary.csv");
    let failed_path = out.join("failed.csv");
    let _ = std::fs::remove_file(&failed_path);
    let mut rows: Vec<Option<String>> = vec![None; selected.len()];
    let mut write_err = None;
    let t0 = Instant::now();
    let results = run_parallel(
        selected,
        scale,
        sets,
        resources,
        jobs,
        progress_every,
        |i, r| {
            if let Ok(row) = r {
                rows[i] = Some(row.clone());
                let mut summary = String::from(HEADER);
                summary.push('\n');
                for row in rows.iter().flatten() {
                    let _ = writeln!(summary, "{row}");
                }
                if let Err(e) = std::fs::write(&path, &summary) {
                    write_err = Some(format!("{}: {e}", path.display()));
                }
            }
        },
    );
    if let Some(e) = write_err {
        return Err(e);
    }
    let failed: Vec<(usize, &String)> = results
        .iter()
        .enumerate()
        .filter_map(|(i, r)| r.as_ref().err().map(|e| (i, e)))
        .collect();
    if rows.iter().all(Option::is_none) {
        // no case finished: the header only (no stale rows of an earlier study)
        std::fs::write(&path, format!("{HEADER}\n"))
            .map_err(|e| format!("{}: {e}", path.display()))?;
    }
    eprintln!(
        "cases: {} of {} cases finished in {:.0} s wall on {} jobs; wrote {}",
        selected.len() - failed.len(),
        selected.len(),
        t0.elapsed().as_secs_f64(),
        jobs.clamp(1, selected.len().max(1)),
        path.display()
    );
    if failed.is_empty() {
        return Ok(());
    }
    let mut text = String::from("case,error\n");
    for (i, e) in &failed {
        let _ = writeln!(text, "{},\"{}\"", selected[*i].id, e.replace('"', "'"));
    }
    std::fs::write(&failed_path, text).map_err(|e| format!("{}: {e}", failed_path.display()))?;
    Err(format!(
        "cases: {} of {} cases failed ({}; see {})",
        failed.len(),
        selected.len(),
        failed
            .iter()
            .map(|(i, _)| selected[*i].id.as_str())
            .collect::<Vec<_>>()
            .join(", "),
        failed_path.display()
    ))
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

    /// The threaded runner on shortened cases: every good case gives a finite row (in case
    /// order, whatever order the threads finish in), the bad one is reported in `failed.csv`
    /// and the error, and does not stop the others.
    #[test]
    fn parallel_cases_report_a_failing_case_without_stopping_the_others() {
        let dir = std::env::temp_dir().join(format!("ltw_cases_par_{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let res = Path::new(env!("CARGO_MANIFEST_DIR")).join("resources");
        let all = all_cases();
        let pick = |id: &str| all.iter().find(|c| c.id == id).unwrap().clone();
        let mut bad = pick("c2-R4000-rigid-fixed");
        bad.id = "bad-mass".into();
        bad.params.vehicle.m_c = -1.0;
        let selected = vec![
            pick("c1-R300-rigid-fixed"),
            bad,
            pick("c2-R1000-rigid-fixed"),
        ];
        let e = run_study(&selected, 0.03, &[], &res, 2, 1.0, &dir).unwrap_err();
        assert!(
            e.contains("1 of 3 cases failed") && e.contains("bad-mass"),
            "{e}"
        );
        let failed = std::fs::read_to_string(dir.join("failed.csv")).unwrap();
        assert!(
            failed.lines().nth(1).unwrap().starts_with("bad-mass,"),
            "{failed}"
        );
        assert!(failed.contains("vehicle.m_c"), "{failed}");
        let text = std::fs::read_to_string(dir.join("summary.csv")).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 3, "{text}");
        let head: Vec<&str> = lines[0].split(',').collect();
        assert_eq!(head.len(), HEADER.split(',').count());
        let ids: Vec<&str> = lines[1..]
            .iter()
            .map(|l| l.split(',').next().unwrap())
            .collect();
        assert_eq!(ids, ["c1-R300-rigid-fixed", "c2-R1000-rigid-fixed"]);
        for l in &lines[1..] {
            let row: Vec<&str> = l.split(',').collect();
            assert_eq!(row.len(), head.len());
            for name in [
                "length_m",
                "max_qp",
                "max_qp_2m",
                "max_unloading",
                "max_q_kN",
                "wear_area_total_m2",
                "min_sd_mm",
                "min_qr_mm",
                "max_conicity",
                "wall_s",
                "rtf",
            ] {
                let v: f64 = row[head.iter().position(|h| *h == name).unwrap()]
                    .parse()
                    .unwrap();
                assert!(v.is_finite() && v > 0.0, "{name} = {v} in {l}");
            }
        }
        // the same case alone on one thread gives the same row (no state shared between the
        // threads), up to the wall time and real-time factor
        let alone = dir.join("alone");
        run_study(&selected[2..], 0.03, &[], &res, 1, 1.0, &alone).unwrap();
        let text1 = std::fs::read_to_string(alone.join("summary.csv")).unwrap();
        let strip = |l: &str| -> Vec<String> {
            let mut v: Vec<String> = l.split(',').map(String::from).collect();
            v.truncate(v.len() - 2);
            v
        };
        assert_eq!(strip(text1.lines().nth(1).unwrap()), strip(lines[2]));
        // a bad --set for every case is an error before anything runs
        assert!(cases(&["--set".into(), "vehicle.m_c=-1".into()], &res).is_err());
        assert!(cases(&["--jobs".into(), "0".into()], &res).is_err());
        std::fs::remove_dir_all(&dir).ok();
    }
}
