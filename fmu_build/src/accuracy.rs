//! `fmu_build accuracy`: the accuracy table of the wheel/rail coupling (issue 10).
//!
//! `accuracy run [--step H] [--coupling explicit|implicit] [--rigid] [--fixed] [--guard]
//! [--stop-time T] [--length-scale F] [--mileage-factor F] [--wear-sample-interval S]
//! [--comm-step S] [--set NAME=VALUE] [--label L] [--out FILE.json]`
//! (options apply in order; `--guard` selects the shortened case of [`guard_params`]) runs one
//! case through the Rust
//! `Simulation` API (default case: R300, 1090 m, irregularities, online wear) with
//! communication steps of 1 ms (`--comm-step`; the metrics are sampled at the communication
//! points, and each communication step runs `ceil(S / h)` equal internal steps, so a nominal
//! 4e-4 s runs at 3.33e-4 s with 1 ms and at 4e-4 s with 2 ms; the 5e-4 s rigid default
//! divides both) and writes the metrics
//! below as JSON. `accuracy compare REF.json NEW.json...` prints one markdown table row per
//! metric with the relative difference of each NEW run against REF and whether it meets the
//! tolerance (exit status non-zero when one does not); it refuses runs of different
//! communication steps. Each file records the options that produced it (`options`);
//! `accuracy rerun [--jobs N] FILE.json...` runs each file's options again and writes it back
//! (so `fmu_build accuracy rerun --jobs 2 docs/accuracy/*.json` repeats the whole table), and
//! `accuracy tables DIR` regenerates every comparison table of `DIR` (a markdown file whose
//! first line is a header `| metric | REF | NEW | error | ...`) from the files with those
//! labels.
//!
//! Metrics, per wheel (8): final wear area; max wear depth and its place on the 1 mm wear
//! output grid; max Q; max of the 2 m sliding mean of Q/P (EN 14363 style); instantaneous max
//! Q/P; wheel-load range (P min, P max). Leading wheelset: max |elastic lateral displacement|
//! of either rail, max dynamic gauge widening, max |rail roll| (flexible track only).
//! Tolerances (issue 10): wear area 3 %, wear depth 5 % and +-1 mm, Q 5 %, 2 m Q/P 3 %,
//! instantaneous Q/P 10 %, P min / P max 3 %, rail lateral / gauge widening / roll 5 %.

use locotrackwear::frame::Side;
use locotrackwear::params::Params;
use locotrackwear::simulation::{Simulation, WEAR_GRID_START};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Default communication step of the accuracy runs (s).
const COMM_STEP: f64 = 1e-3;

fn default_comm_step() -> f64 {
    COMM_STEP
}

/// Metrics of one wheel.
#[derive(Debug, Clone, Default, Serialize, Deserialize, PartialEq)]
pub struct WheelMetrics {
    pub wear_area: f64,
    pub wear_depth_max: f64,
    /// Place of the max wear depth on the wear output grid (m, s_w).
    pub wear_depth_place: f64,
    pub q_max: f64,
    pub qp_2m_max: f64,
    pub qp_max: f64,
    pub p_min: f64,
    pub p_max: f64,
}

/// Metrics of one run.
#[derive(Debug, Clone, Default, Serialize, Deserialize, PartialEq)]
pub struct RunMetrics {
    pub label: String,
    pub step: f64,
    pub coupling: String,
    pub flexible: bool,
    pub update_strategy: i32,
    pub simulated_s: f64,
    /// Communication step (s): the metrics are sampled at the communication points (files
    /// written before the option existed: 1 ms).
    #[serde(default = "default_comm_step")]
    pub comm_step: f64,
    pub wall_s: f64,
    /// The `accuracy run` options that produced the run (without `--label` and `--out`), so
    /// that `accuracy rerun` repeats it exactly (files written before session 15: filled in
    /// from their settings).
    #[serde(default)]
    pub options: Vec<String>,
    pub wheels: Vec<WheelMetrics>,
    /// Leading wheelset: max |elastic lateral rail displacement| (either rail), max gauge
    /// widening, max |rail roll| (m, m, rad).
    pub rail_lat_max: f64,
    pub gauge_widening_max: f64,
    pub rail_roll_max: f64,
}

/// Largest mean of `x` over `window` consecutive samples (the whole record if shorter).
pub fn max_sliding_mean(x: &[f64], window: usize) -> f64 {
    if x.is_empty() {
        return f64::NAN;
    }
    let w = window.clamp(1, x.len());
    let mut sum: f64 = x[..w].iter().sum();
    let mut best = sum;
    for i in w..x.len() {
        sum += x[i] - x[i - w];
        best = best.max(sum);
    }
    best / w as f64
}

/// Place on the 1 mm wear output grid (m, s_w) and value of the largest wear depth
/// (`(WEAR_GRID_START, 0)` without wear).
pub fn wear_depth_peak(depth: &[f64]) -> (f64, f64) {
    let (k, d) = depth.iter().enumerate().fold(
        (0, 0.0),
        |(kb, db), (k, &d)| if d > db { (k, d) } else { (kb, db) },
    );
    (WEAR_GRID_START + k as f64 * 1e-3, d)
}

/// Runs `p` for `stop` seconds at communication steps of `comm` (s) and collects the metrics.
pub fn run_metrics(
    p: Params,
    stop: f64,
    comm: f64,
    resources: &Path,
    label: &str,
    progress: bool,
) -> Result<RunMetrics, String> {
    let speed = p.vehicle.speed;
    let mut m = RunMetrics {
        label: label.to_string(),
        step: p.internal_step(),
        coupling: coupling_name(&p).to_string(),
        flexible: p.track.flexible,
        update_strategy: p.wear.update_strategy,
        simulated_s: stop,
        comm_step: comm,
        wheels: vec![
            WheelMetrics {
                p_min: f64::INFINITY,
                ..WheelMetrics::default()
            };
            8
        ],
        ..RunMetrics::default()
    };
    let t0 = std::time::Instant::now();
    let mut sim = Simulation::new(p, resources).map_err(|e| e.to_string())?;
    let n = (stop / comm).round() as usize;
    let mut qp: Vec<Vec<f64>> = (0..8).map(|_| Vec::with_capacity(n)).collect();
    for k in 0..n {
        sim.do_step(comm)
            .map_err(|e| format!("{label}: t = {:.3}: {e}", sim.time()))?;
        let o = sim.outputs();
        for (w, ws) in o.wheelset.iter().enumerate() {
            for (s, wh) in ws.wheel.iter().enumerate() {
                let wm = &mut m.wheels[2 * w + s];
                wm.q_max = wm.q_max.max(wh.q);
                wm.qp_max = wm.qp_max.max(wh.derailment_coefficient);
                wm.p_min = wm.p_min.min(wh.p);
                wm.p_max = wm.p_max.max(wh.p);
                qp[2 * w + s].push(wh.derailment_coefficient);
            }
        }
        let l = sim.rail_elastic(0, Side::Left);
        let r = sim.rail_elastic(0, Side::Right);
        m.rail_lat_max = m.rail_lat_max.max(l.y.abs()).max(r.y.abs());
        m.gauge_widening_max = m.gauge_widening_max.max(o.wheelset[0].gauge_widening);
        m.rail_roll_max = m.rail_roll_max.max(l.roll.abs()).max(r.roll.abs());
        if progress && k % 5000 == 4999 {
            eprintln!(
                "{label}: {:.1} / {stop:.1} s simulated, {:.0} s wall",
                sim.time(),
                t0.elapsed().as_secs_f64()
            );
        }
    }
    let window = (2.0 / (speed * comm)).round() as usize;
    let o = sim.outputs();
    for (i, wm) in m.wheels.iter_mut().enumerate() {
        let wh = &o.wheelset[i / 2].wheel[i % 2];
        wm.wear_area = wh.wear_area;
        (wm.wear_depth_place, wm.wear_depth_max) = wear_depth_peak(&wh.wear_depth);
        wm.qp_2m_max = max_sliding_mean(&qp[i], window);
    }
    m.wall_s = t0.elapsed().as_secs_f64();
    Ok(m)
}

fn coupling_name(p: &Params) -> &'static str {
    locotrackwear::params::coupling_name(p.solver.coupling)
}

/// One compared quantity: name, reference value, new value, relative tolerance (or absolute
/// tolerance in m for places), whether the comparison is absolute.
struct Row {
    name: String,
    reference: f64,
    value: f64,
    tol: f64,
    absolute: bool,
}

impl Row {
    fn error(&self) -> f64 {
        if self.absolute {
            (self.value - self.reference).abs()
        } else if self.reference.abs() > 0.0 {
            (self.value - self.reference).abs() / self.reference.abs()
        } else {
            self.value.abs()
        }
    }
    fn ok(&self) -> bool {
        self.error() <= self.tol * (1.0 + 1e-9)
    }
}

pub const WHEEL_NAMES: [&str; 8] = [
    "ws1 L", "ws1 R", "ws2 L", "ws2 R", "ws3 L", "ws3 R", "ws4 L", "ws4 R",
];

fn rows(r: &RunMetrics, n: &RunMetrics) -> Vec<Row> {
    let mut v = Vec::new();
    let mut push = |name: String, a: f64, b: f64, tol: f64, absolute: bool| {
        v.push(Row {
            name,
            reference: a,
            value: b,
            tol,
            absolute,
        })
    };
    for (i, (a, b)) in r.wheels.iter().zip(&n.wheels).enumerate() {
        let w = WHEEL_NAMES[i];
        // wear too small to matter (below 1 % of the largest wheel's) is compared absolutely
        // against 3 % of the largest: a relative error of a near-zero area means nothing
        let area_scale = r.wheels.iter().map(|x| x.wear_area).fold(0.0, f64::max);
        if a.wear_area >= 0.01 * area_scale {
            push(
                format!("{w} wear area"),
                a.wear_area,
                b.wear_area,
                0.03,
                false,
            );
            push(
                format!("{w} max wear depth"),
                a.wear_depth_max,
                b.wear_depth_max,
                0.05,
                false,
            );
            push(
                format!("{w} place of max depth (m)"),
                a.wear_depth_place,
                b.wear_depth_place,
                1.0e-3,
                true,
            );
        }
        push(format!("{w} max Q"), a.q_max, b.q_max, 0.05, false);
        push(
            format!("{w} max Q/P 2 m"),
            a.qp_2m_max,
            b.qp_2m_max,
            0.03,
            false,
        );
        push(format!("{w} max Q/P"), a.qp_max, b.qp_max, 0.10, false);
        push(format!("{w} P min"), a.p_min, b.p_min, 0.03, false);
        push(format!("{w} P max"), a.p_max, b.p_max, 0.03, false);
    }
    if r.flexible {
        push(
            "ws1 max rail lateral".into(),
            r.rail_lat_max,
            n.rail_lat_max,
            0.05,
            false,
        );
        push(
            "ws1 max gauge widening".into(),
            r.gauge_widening_max,
            n.gauge_widening_max,
            0.05,
            false,
        );
        push(
            "ws1 max rail roll".into(),
            r.rail_roll_max,
            n.rail_roll_max,
            0.05,
            false,
        );
    }
    v
}

/// Compares `new` against `reference`: the failing rows (empty when every tolerance holds).
pub fn failures(reference: &RunMetrics, new: &RunMetrics) -> Vec<String> {
    rows(reference, new)
        .iter()
        .filter(|r| !r.ok())
        .map(|r| {
            format!(
                "{}: {:.6e} against {:.6e} (error {:.4}, tolerance {})",
                r.name,
                r.value,
                r.reference,
                r.error(),
                r.tol
            )
        })
        .collect()
}

/// Markdown table: metric, reference, then per new run value and error (pass/FAIL).
pub fn table(reference: &RunMetrics, new: &[RunMetrics]) -> String {
    let mut s = format!("| metric | {} |", reference.label);
    let mut sep = String::from("| --- | --- |");
    for n in new {
        s += &format!(" {} | error |", n.label);
        sep += " --- | --- |";
    }
    s += "\n";
    s += &sep;
    s += "\n";
    let all: Vec<Vec<Row>> = new.iter().map(|n| rows(reference, n)).collect();
    for (k, r0) in all[0].iter().enumerate() {
        s += &format!("| {} | {:.5e} |", r0.name, r0.reference);
        for rs in &all {
            let r = &rs[k];
            let e = if r.absolute {
                format!("{:.1} mm", r.error() * 1e3)
            } else {
                format!("{:.2} %", 100.0 * r.error())
            };
            s += &format!(
                " {:.5e} | {e}{} |",
                r.value,
                if r.ok() { "" } else { " FAIL" }
            );
        }
        s += "\n";
    }
    let fails: usize = all
        .iter()
        .map(|rs| rs.iter().filter(|r| !r.ok()).count())
        .sum();
    s += &format!(
        "\n{} comparisons, {fails} outside tolerance; wall time: {} {:.0} s",
        all.iter().map(|r| r.len()).sum::<usize>(),
        reference.label,
        reference.wall_s
    );
    for n in new {
        s += &format!(", {} {:.0} s", n.label, n.wall_s);
    }
    s += "\n";
    s
}

/// `fmu_build accuracy ...`
pub fn accuracy(args: &[String], resources: &Path) -> Result<(), String> {
    match args.first().map(String::as_str) {
        Some("run") => {
            let (m, out) = run_options(&args[1..], resources, true)?;
            write_run(&m, out.as_deref())
        }
        Some("rerun") => rerun(&args[1..], resources),
        Some("tables") => tables(&args[1..]),
        Some("compare") => {
            if args.len() < 3 {
                return Err("accuracy compare REF.json NEW.json [NEW.json...]".into());
            }
            let read = |f: &String| -> Result<RunMetrics, String> {
                let t = std::fs::read_to_string(f).map_err(|e| format!("{f}: {e}"))?;
                serde_json::from_str(&t).map_err(|e| format!("{f}: {e}"))
            };
            let r = read(&args[1])?;
            let news = args[2..].iter().map(read).collect::<Result<Vec<_>, _>>()?;
            if let Some(n) = news.iter().find(|n| n.comm_step != r.comm_step) {
                return Err(format!(
                    "accuracy compare: {} has communication step {} s, the reference {} s",
                    n.label, n.comm_step, r.comm_step
                ));
            }
            print!("{}", table(&r, &news));
            let n: usize = news.iter().map(|n| failures(&r, n).len()).sum();
            if n > 0 {
                return Err(format!(
                    "accuracy compare: {n} comparisons outside tolerance"
                ));
            }
            Ok(())
        }
        _ => Err(
            "usage: accuracy run [options] | accuracy compare REF.json NEW.json... | \
                  accuracy rerun [--jobs N] FILE.json... | accuracy tables DIR"
                .into(),
        ),
    }
}

/// Runs one case from `accuracy run`'s options (`args`, without the subcommand); returns its
/// metrics, with the options recorded, and the `--out` file if given.
fn run_options(
    args: &[String],
    resources: &Path,
    progress: bool,
) -> Result<(RunMetrics, Option<String>), String> {
    let mut p = Params::default();
    let mut stop = None;
    let mut scale = 1.0;
    let mut out = None;
    let mut label = None;
    let mut comm = COMM_STEP;
    let mut i = 0;
    let value = |i: usize| crate::option_value(args, i);
    while i < args.len() {
        match args[i].as_str() {
            "--comm-step" => {
                comm = crate::parsed_value(args, i)?;
                if !(comm > 0.0 && comm <= 0.1) {
                    return Err(format!("--comm-step: {comm} is not in (0, 0.1] s"));
                }
                i += 1;
            }
            "--step" => {
                p.solver.step = crate::parsed_value(args, i)?;
                i += 1;
            }
            "--wear-sample-interval" => {
                p.wear.sample_interval = crate::parsed_value(args, i)?;
                i += 1;
            }
            "--coupling" => {
                p.solver.coupling = locotrackwear::params::coupling_from_name(value(i)?)
                    .ok_or_else(|| format!("--coupling: unknown {}", value(i).unwrap()))?;
                i += 1;
            }
            "--stop-time" => {
                stop = Some(crate::parsed_value(args, i)?);
                i += 1;
            }
            "--length-scale" => {
                scale = crate::parsed_value(args, i)?;
                i += 1;
            }
            "--mileage-factor" => {
                p.wear.mileage_factor = crate::parsed_value(args, i)?;
                i += 1;
            }
            "--out" => {
                out = Some(value(i)?.to_string());
                i += 1;
            }
            "--label" => {
                label = Some(value(i)?.to_string());
                i += 1;
            }
            "--set" => {
                let set = crate::run::parse_setting(value(i)?)?;
                crate::run::apply_settings(&[set], &mut p)?;
                i += 1;
            }
            "--rigid" => p.track.flexible = false,
            "--fixed" => p.wear.update_strategy = 0,
            "--guard" => {
                let (step, coupling) = (p.solver.step, p.solver.coupling);
                p = guard_params();
                p.solver.step = step;
                p.solver.coupling = coupling;
                stop = stop.or(Some(GUARD_STOP_TIME));
            }
            other => return Err(format!("accuracy run: unknown option {other}")),
        }
        i += 1;
    }
    p.layout.scale(scale);
    locotrackwear::variables::validate_params(&p)?;
    let stop = stop.unwrap_or(p.layout.total_length() / p.vehicle.speed);
    let label = label.unwrap_or_else(|| {
        format!(
            "{}-{:e}-{}-{}",
            coupling_name(&p),
            p.internal_step(),
            if p.track.flexible { "flex" } else { "rigid" },
            if p.wear.update_strategy == 1 {
                "rev"
            } else {
                "fixed"
            }
        )
    });
    let mut m = run_metrics(p, stop, comm, resources, &label, progress)?;
    m.options = recorded_options(args);
    Ok((m, out))
}

/// `args` without `--label` and `--out` and their values.
fn recorded_options(args: &[String]) -> Vec<String> {
    let mut v = Vec::new();
    let mut i = 0;
    while i < args.len() {
        if args[i] == "--label" || args[i] == "--out" {
            i += 2;
            continue;
        }
        v.push(args[i].clone());
        i += 1;
    }
    v
}

/// Writes `m` as JSON to `out` (creating its folder), or prints it.
fn write_run(m: &RunMetrics, out: Option<&str>) -> Result<(), String> {
    let json = serde_json::to_string_pretty(m).map_err(|e| e.to_string())?;
    match out {
        Some(f) => {
            if let Some(d) = Path::new(f).parent() {
                std::fs::create_dir_all(d).map_err(|e| format!("{}: {e}", d.display()))?;
            }
            std::fs::write(f, json).map_err(|e| format!("{f}: {e}"))?;
            println!("accuracy: {}: {:.0} s wall; wrote {f}", m.label, m.wall_s);
        }
        None => println!("{json}"),
    }
    Ok(())
}

fn read_run(f: &str) -> Result<RunMetrics, String> {
    let t = std::fs::read_to_string(f).map_err(|e| format!("{f}: {e}"))?;
    serde_json::from_str(&t).map_err(|e| format!("{f}: {e}"))
}

/// `accuracy rerun [--jobs N] FILE.json...`: runs each file's recorded options again (its
/// label kept) and writes the result back to the file, `N` runs at a time (default 1); the
/// longest recorded runs first.
fn rerun(args: &[String], resources: &Path) -> Result<(), String> {
    let mut jobs = 1usize;
    let mut files = Vec::new();
    let mut i = 0;
    while i < args.len() {
        if args[i] == "--jobs" {
            jobs = crate::parsed_value(args, i)?;
            i += 2;
            continue;
        }
        files.push(args[i].clone());
        i += 1;
    }
    if files.is_empty() || jobs == 0 {
        return Err("accuracy rerun [--jobs N] FILE.json...".into());
    }
    let mut runs = Vec::new();
    for f in &files {
        let m = read_run(f)?;
        if m.options.is_empty() {
            return Err(format!("{f}: no recorded options"));
        }
        runs.push((f.clone(), m));
    }
    runs.sort_by(|a, b| b.1.wall_s.total_cmp(&a.1.wall_s));
    let next = std::sync::atomic::AtomicUsize::new(0);
    let errors = std::sync::Mutex::new(Vec::new());
    std::thread::scope(|scope| {
        for _ in 0..jobs.min(runs.len()) {
            scope.spawn(|| loop {
                let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let Some((f, old)) = runs.get(k) else {
                    break;
                };
                let mut opts = old.options.clone();
                opts.extend(["--label".to_string(), old.label.clone()]);
                let r =
                    run_options(&opts, resources, false).and_then(|(m, _)| write_run(&m, Some(f)));
                if let Err(e) = r {
                    errors.lock().map(|mut v| v.push(format!("{f}: {e}"))).ok();
                }
            });
        }
    });
    let errors = errors.into_inner().unwrap_or_default();
    if errors.is_empty() {
        Ok(())
    } else {
        Err(errors.join("\n"))
    }
}

/// `accuracy tables DIR`: regenerates every table in `DIR` (a markdown file whose first line
/// is a comparison header, `| metric | REF | NEW | error | ...`) from the JSON files of `DIR`
/// with those labels, the first the reference; prints each file's count of comparisons
/// outside tolerance.
fn tables(args: &[String]) -> Result<(), String> {
    let [dir] = args else {
        return Err("accuracy tables DIR".into());
    };
    let mut by_label = std::collections::BTreeMap::new();
    let mut mds = Vec::new();
    let entries = std::fs::read_dir(dir).map_err(|e| format!("{dir}: {e}"))?;
    for e in entries {
        let path = e.map_err(|e| e.to_string())?.path();
        match path.extension().and_then(|x| x.to_str()) {
            Some("json") => {
                let m = read_run(&path.to_string_lossy())?;
                if let Some(other) = by_label.insert(m.label.clone(), m) {
                    return Err(format!("{dir}: label {} appears twice", other.label));
                }
            }
            Some("md") => mds.push(path),
            _ => {}
        }
    }
    mds.sort();
    for md in mds {
        let text = std::fs::read_to_string(&md).map_err(|e| format!("{}: {e}", md.display()))?;
        let head = text.lines().next().unwrap_or("");
        if !head.starts_with("| metric |") {
            continue;
        }
        let labels: Vec<&str> = head
            .trim_matches('|')
            .split('|')
            .map(str::trim)
            .skip(1)
            .filter(|c| *c != "error")
            .collect();
        let runs = labels
            .iter()
            .map(|l| {
                by_label
                    .get(*l)
                    .cloned()
                    .ok_or_else(|| format!("{}: no run labelled {l}", md.display()))
            })
            .collect::<Result<Vec<_>, _>>()?;
        let Some((r, news)) = runs.split_first() else {
            continue;
        };
        std::fs::write(&md, table(r, news)).map_err(|e| format!("{}: {e}", md.display()))?;
        let n: usize = news.iter().map(|n| failures(r, n).len()).sum();
        println!("{}: {n} outside tolerance", md.display());
    }
    Ok(())
}

/// The shortened guard case of `make test`: R300 with 142 mm cant, 10 m tangent (the whole
/// vehicle starts on it, in its static equilibrium: with 5 m the leading wheelset started on
/// the cant ramp, out of lateral equilibrium, and the start-up jolt set the second wheelset's
/// P min), 40 m
/// transition (3.6 mm/m cant gradient), 50 m of arc at 60 km/h, run for
/// [`GUARD_STOP_TIME`] (the leading wheelset stays inside the arc), flexible track,
/// irregularities, `per_revolution` wear with a mileage factor of 50, so that the flange root
/// of the leading outer wheel is worn (tens of um) while it runs in flange contact.
pub fn guard_params() -> Params {
    let mut p = Params::default();
    let l = &mut p.layout;
    l.tangent_in = 10.0;
    l.transition_in = 40.0;
    l.circular = 50.0;
    l.transition_out = 0.0;
    l.tangent_out = 0.0;
    p.wear.mileage_factor = 50.0;
    p
}

/// Simulated time of the guard case (s): the car body centre travels 90 m, the leading
/// wheelset (5.7 m ahead) stays 4 m short of the end of the arc.
pub const GUARD_STOP_TIME: f64 = 90.0 / (60.0 / 3.6);

#[cfg(test)]
mod tests {
    use super::*;

    fn resources() -> std::path::PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("resources")
    }

    /// `accuracy run` records its options (without `--label`, `--out`), `accuracy rerun`
    /// repeats a file from them bit for bit (wall time aside), and `accuracy tables`
    /// regenerates a table from its header's labels.
    #[test]
    fn rerun_repeats_a_run_from_its_recorded_options_and_tables_regenerate() {
        let dir = std::env::temp_dir().join(format!("ltw_accuracy_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = |name: &str| dir.join(name).to_string_lossy().into_owned();
        let args = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        let (a, b) = (f("a.json"), f("b.json"));
        let short = ["--guard", "--rigid", "--stop-time", "0.05"];
        let mut run_a = args(&short);
        run_a.extend(args(&["--step", "5e-4", "--label", "A", "--out", &a]));
        accuracy(&[vec!["run".to_string()], run_a].concat(), &resources()).unwrap();
        let mut run_b = args(&short);
        run_b.extend(args(&[
            "--step",
            "1e-4",
            "--set",
            "solver.search_interval=1",
        ]));
        run_b.extend(args(&["--label", "B", "--out", &b]));
        accuracy(&[vec!["run".to_string()], run_b].concat(), &resources()).unwrap();
        let before = read_run(&b).unwrap();
        assert_eq!(
            before.options,
            args(&[
                "--guard",
                "--rigid",
                "--stop-time",
                "0.05",
                "--step",
                "1e-4",
                "--set",
                "solver.search_interval=1"
            ])
        );
        accuracy(&args(&["rerun", "--jobs", "2", &a, &b]), &resources()).unwrap();
        let after = read_run(&b).unwrap();
        assert_eq!(after.label, "B");
        let strip = |m: &RunMetrics| RunMetrics {
            wall_s: 0.0,
            ..m.clone()
        };
        assert_eq!(strip(&before), strip(&after));
        let md = f("t-table.md");
        std::fs::write(&md, "| metric | A | B | error |\n").unwrap();
        accuracy(&args(&["tables", &dir.to_string_lossy()]), &resources()).unwrap();
        let want = table(&read_run(&a).unwrap(), &[after]);
        assert_eq!(std::fs::read_to_string(&md).unwrap(), want);
        // a file without recorded options is refused
        let mut old = read_run(&a).unwrap();
        old.options.clear();
        std::fs::write(&a, serde_json::to_string(&old).unwrap()).unwrap();
        let e = accuracy(&args(&["rerun", &a]), &resources()).unwrap_err();
        assert!(e.contains("no recorded options"), "{e}");
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn sliding_mean_of_a_step() {
        let x = [0.0, 0.0, 1.0, 1.0, 1.0, 0.0];
        assert_eq!(max_sliding_mean(&x, 3), 1.0);
        assert!((max_sliding_mean(&x, 4) - 0.75).abs() < 1e-15);
        assert_eq!(max_sliding_mean(&x, 100), 0.5);
    }

    #[test]
    fn a_changed_metric_fails_its_tolerance() {
        let mut r = RunMetrics {
            flexible: true,
            wheels: vec![
                WheelMetrics {
                    wear_area: 1e-6,
                    wear_depth_max: 1e-5,
                    wear_depth_place: 0.03,
                    q_max: 5e4,
                    qp_2m_max: 0.5,
                    qp_max: 0.8,
                    p_min: 9e4,
                    p_max: 1.3e5,
                };
                8
            ],
            rail_lat_max: 1e-3,
            gauge_widening_max: 2e-3,
            rail_roll_max: 5e-3,
            ..RunMetrics::default()
        };
        assert!(failures(&r, &r).is_empty());
        let mut n = r.clone();
        n.wheels[3].q_max *= 1.06;
        n.wheels[0].wear_depth_place += 2e-3;
        n.rail_roll_max *= 0.94;
        let f = failures(&r, &n);
        assert_eq!(f.len(), 3, "{f:?}");
        assert!(f[0].starts_with("ws1 L place") && f[1].starts_with("ws2 R max Q"));
        r.wheels[3].q_max *= 1.04;
        assert_eq!(failures(&r, &n).len(), 2);
    }

    /// The metrics of a reference run and a run at default settings, on two threads; prints
    /// their table.
    fn reference_and_default(
        (pr, lr): (Params, &str),
        (pd, ld): (Params, &str),
        stop: f64,
    ) -> (RunMetrics, RunMetrics) {
        let (r, d) = std::thread::scope(|s| {
            let r = s.spawn(|| run_metrics(pr, stop, COMM_STEP, &resources(), lr, false));
            let d = s.spawn(|| run_metrics(pd, stop, COMM_STEP, &resources(), ld, false));
            (r.join().unwrap(), d.join().unwrap())
        });
        let (r, d) = (r.unwrap(), d.unwrap());
        println!("{}", table(&r, std::slice::from_ref(&d)));
        (r, d)
    }

    /// Issue 10's guard: the implicit coupling at its default step gives the converged answer
    /// of the explicit coupling (h = 1.25e-5 s) on a short R300 case with a worn flange root
    /// in flange contact on flexible track, within the tolerances of the accuracy table.
    #[test]
    fn implicit_default_matches_converged_explicit_on_worn_flange_root() {
        let p = guard_params();
        let mut pe = p.clone();
        pe.solver.coupling = locotrackwear::params::COUPLING_EXPLICIT;
        pe.solver.step = 1.25e-5;
        let mut pi = p;
        pi.solver.coupling = locotrackwear::params::COUPLING_IMPLICIT;
        pi.solver.step = Params::default().solver.step; // 0: the model chooses
        assert_eq!(Params::default().solver.coupling, pi.solver.coupling);
        let (e, i) = reference_and_default(
            (pe, "explicit-1.25e-5"),
            (pi, "implicit-default"),
            GUARD_STOP_TIME,
        );
        // the case does what it is for: flange contact of the leading outer wheel and a worn
        // flange root (deepest wear beyond s_w = 25 mm)
        let lead = &e.wheels[0];
        assert!(lead.qp_max > 0.4, "no flange contact: Q/P {}", lead.qp_max);
        assert!(
            lead.wear_depth_place > 0.025 && lead.wear_depth_max > 5e-6,
            "flange root not worn: {} m deep at {} m",
            lead.wear_depth_max,
            lead.wear_depth_place
        );
        let f = failures(&e, &i);
        assert!(
            f.is_empty(),
            "implicit coupling off the converged answer:\n{}",
            f.join("\n")
        );
    }

    /// The step the model chooses on rigid track (`solver.step = 0`: 5e-4 s with the zones)
    /// gives the converged answer (h = 1.25e-5 s) of the same guard case on rigid track.
    #[test]
    fn rigid_default_step_matches_converged_answer() {
        let mut p = guard_params();
        p.track.flexible = false;
        let mut pr = p.clone();
        pr.solver.step = 1.25e-5;
        let pd = p;
        assert_eq!(pd.solver.step, 0.0);
        assert_eq!(pd.internal_step(), locotrackwear::params::AUTO_STEP_RIGID);
        let (r, d) = reference_and_default(
            (pr, "rigid-1.25e-5"),
            (pd, "rigid-default"),
            GUARD_STOP_TIME,
        );
        assert!(r.wheels[0].qp_max > 0.4, "no flange contact");
        let f = failures(&r, &d);
        assert!(
            f.is_empty(),
            "rigid track at the default step off the converged answer:\n{}",
            f.join("\n")
        );
    }
}
