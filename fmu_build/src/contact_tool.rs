//! `fmu_build contact`: the FMU's wheel/rail contact model, unchanged, evaluated for one
//! wheel/rail profile pair at given wheelset poses (a contact preprocessor; `docs/contact-tool.md`).
//!
//! # What is evaluated (the same library calls as the simulation's coupling)
//! The pair is set up as the FMU does it (`WheelRailGeometry::new` with the FMU's parameter
//! defaults, overridden by the options): rails inclined by `track.rail_inclination`, placed by
//! the gauge at `contact.gauge_depth`, taping lines from `contact.flange_back_spacing`. Per wheel
//! and pose, the per-wheel sequence of `coupling::WheelRail` on rigid, undisplaced rails without
//! irregularity: `WheelRailGeometry::search` (lobes and their penetrations), Zhai's normal force
//! `hertz::normal_force(delta, hertz::zhai_g(R, contact.hertz_conical))` per lobe (no contact
//! damping: a static problem), the Hertz ellipse `hertz::ellipse(N, k_wheel,long / 2,
//! (k_wheel,lat + k_rail,lat) / 2, E, nu)` and, for given creepages, `Fastsim::solve_forces`.
//! `tests` checks that this is bit for bit what the coupling computes at the same pose.
//!
//! # Pressing each wheel onto its rail
//! Each wheel is treated on its own (the frictionless normal problem of one wheel, as in a
//! per-wheel comparison with CONTACT): at the pose `(y, roll, yaw)` the wheelset is first moved
//! vertically until that wheel just touches its rail (`WheelRailGeometry::rigid_contact`); the
//! *approach* `d` is the further downward displacement of the wheelset from there (m, positive
//! pressing in). With a prescribed vertical load `P` the approach solves
//! `F_z(d) = sum_lobes N cos(delta) = P` by a bracketed Illinois (regula falsi) iteration with
//! bisection safeguard: bracket `[0, d_hi]`, `d_hi` doubled from 10 um until `F_z >= P` (at most
//! 20 mm, else the pose carries no load: error), stop at `|F_z - P| <= 1e-10 P` or a bracket
//! of 1e-15 m. Where the model's force jumps (a lobe's refined minimum switching inside a
//! conformal zone; 0.15 N at 120 kN at the 6.75 mm pose) the closer side of the bracketed jump
//! is kept and the residual reported (stderr and `load_residual_N`).
//!
//! # Sweep (`--sweep`): rigid wheelset on rigid rails
//! For each lateral shift `y` the wheelset (yaw 0) is placed at the height and roll where both
//! wheels just touch: per side `rigid_contact` gives the vertical displacement `dz` to touch at
//! a given roll; the roll solves `dz_L - dz_R = 0`, searched from roll 0 in steps of 0.1 mrad
//! towards lifting the wheel that must go up, then refined by the Illinois method in the first
//! bracket (the root of smallest roll) to `1e-12 m` (no root within 0.1 rad: error).
//! Reported: rolling radius difference `r_L - r_R`, roll, height, contact angles and contact positions on wheel and rail,
//! and beside them the rolling radius difference without roll
//! (`conicity::rolling_radius_difference`, the EN 15302 benchmark's convention, bit for bit);
//! the equivalent conicity (`conicity::equivalent_conicity`, EN 15302 Annex B) of both for the
//! given amplitudes. Plots: `python_tests/plot_contact_sweep.py` (matplotlib, as the other
//! plots of the project), run when a Python with matplotlib is found.
//!
//! Nothing is written when an input is bad or a pose fails: every result is computed first.

use crate::option_value;
use locotrackwear::contact::conicity::{equivalent_conicity, rolling_radius_difference};
use locotrackwear::contact::creepage::Creepage;
use locotrackwear::contact::fastsim::Fastsim;
use locotrackwear::contact::geometry::WheelRailGeometry;
use locotrackwear::contact::hertz::{self, HertzEllipse};
use locotrackwear::contact::profile::{RailProfile, WheelProfile};
use locotrackwear::contact::{ContactPoint, ContactSet, PressureLobes, RailPose, WheelsetPose};
use locotrackwear::coupling;
use locotrackwear::frame::Side;
use locotrackwear::params::Params;
use locotrackwear::params::{
    NORMAL_LAW_HERTZ, NORMAL_LAW_KIK_PIOTROWSKI, NORMAL_LAW_ZHAI, NORMAL_LAW_ZONE_STRIPS,
};
use serde::Serialize;
use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

/// Usage of the subcommand.
pub const USAGE: &str = "usage: fmu_build contact [--wheel NAME|FILE] [--rail NAME|FILE] \
[--inclination RAD|1:N] [--gauge M] [--flange-back M] [--gauge-depth M] [--r0 M] \
[--poses FILE | --y-mm Y,...] [--roll-mrad R] [--yaw-mrad Y] [--load-kN P | --approach-mm D] \
[--creep CX,CY,SPIN]... [--friction MU] [--hertz-conical] [--normal-law zhai|hertz|kik-piotrowski|zone-strips] [--sweep] [--sweep-range MIN,MAX,STEP] \
[--amplitudes-mm A,...] [--no-plots] [--out DIR]";

/// `--normal-law` names of `contact.normal_law` (the number is accepted too).
const NORMAL_LAWS: [(&str, i32); 4] = [
    ("zhai", NORMAL_LAW_ZHAI),
    ("hertz", NORMAL_LAW_HERTZ),
    ("kik-piotrowski", NORMAL_LAW_KIK_PIOTROWSKI),
    ("zone-strips", NORMAL_LAW_ZONE_STRIPS),
];

/// Largest approach tried when bracketing the load (m).
const MAX_APPROACH: f64 = 20e-3;
/// Relative tolerance of the load solve (iteration target) and the residual beyond which a
/// discontinuity of the model's force is reported.
const LOAD_TOL: f64 = 1e-10;
const LOAD_ACCEPT: f64 = 1e-6;

/// Options of the subcommand.
#[derive(Debug, Clone)]
pub struct Options {
    pub wheel: String,
    pub rail: String,
    pub inclination: f64,
    pub gauge: f64,
    pub flange_back: f64,
    pub gauge_depth: f64,
    pub r0: f64,
    pub poses: Vec<PoseSpec>,
    /// Prescribed approach (m) instead of the load.
    pub approach: Option<f64>,
    pub creep: Vec<[f64; 3]>,
    pub friction: f64,
    pub sweep: Option<[f64; 3]>,
    pub amplitudes: Vec<f64>,
    pub plots: bool,
    /// Zhai's conical-tread fit of G (`contact.hertz_conical`).
    pub hertz_conical: bool,
    /// `contact.normal_law` (0 Zhai, 1 Hertz, 2 Kik-Piotrowski, 3 zones with strip collocation).
    pub normal_law: i32,
    pub out: PathBuf,
    /// `--poses` source, for the report.
    pub poses_file: Option<String>,
}

/// One wheelset pose with its vertical load per wheel (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct PoseSpec {
    pub id: String,
    pub y: f64,
    pub roll: f64,
    pub yaw: f64,
    pub load: f64,
}

/// The FMU's static wheel load (N) with its default vehicle: `g m_total / 8`.
pub fn default_wheel_load(p: &Params) -> f64 {
    let v = &p.vehicle;
    v.g * (v.m_c + 2.0 * v.m_t + 4.0 * v.m_w + 4.0 * v.m_m) / 8.0
}

fn finite(v: f64, what: &str) -> Result<f64, String> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("{what}: {v} is not a finite number"))
    }
}

fn number(s: &str, what: &str) -> Result<f64, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("{what}: {s:?} is not a number"))?;
    finite(v, what)
}

fn numbers(s: &str, what: &str) -> Result<Vec<f64>, String> {
    s.split(',').map(|x| number(x, what)).collect()
}

/// `RAD` or `1:N` (N > 0), taken as `1/N` rad as the FMU's default (1:40 = 0.025).
fn inclination(s: &str) -> Result<f64, String> {
    if let Some(n) = s.trim().strip_prefix("1:") {
        let n = number(n, "--inclination")?;
        if n <= 0.0 {
            return Err(format!("--inclination: 1:{n} needs N > 0"));
        }
        Ok(1.0 / n)
    } else {
        number(s, "--inclination")
    }
}

/// Parses the poses file (`id,y_mm,roll_mrad,yaw_mrad,load_kN`, `#` comments, blank lines;
/// an empty `load_kN` takes `default_load`).
pub fn parse_poses(text: &str, default_load: f64) -> Result<Vec<PoseSpec>, String> {
    let mut header: Option<Vec<String>> = None;
    let mut out = Vec::new();
    for (k, raw) in text.lines().enumerate() {
        let line = k + 1;
        let s = raw.split('#').next().unwrap_or("").trim();
        if s.is_empty() {
            continue;
        }
        let cells: Vec<&str> = s.split(',').map(str::trim).collect();
        let Some(h) = &header else {
            let h: Vec<String> = cells.iter().map(|c| c.to_ascii_lowercase()).collect();
            let want = ["id", "y_mm", "roll_mrad", "yaw_mrad", "load_kn"];
            if h != want {
                return Err(format!(
                    "poses line {line}: header must be id,y_mm,roll_mrad,yaw_mrad,load_kN, got {s:?}"
                ));
            }
            header = Some(h);
            continue;
        };
        if cells.len() != h.len() {
            return Err(format!(
                "poses line {line}: {} fields, expected {}",
                cells.len(),
                h.len()
            ));
        }
        let num = |i: usize, empty: f64| -> Result<f64, String> {
            if cells[i].is_empty() {
                Ok(empty)
            } else {
                number(cells[i], &format!("poses line {line} {}", h[i]))
            }
        };
        let load = num(4, default_load * 1e-3)? * 1e3;
        if load <= 0.0 {
            return Err(format!("poses line {line}: load_kN must be positive"));
        }
        if cells[0].is_empty() {
            return Err(format!("poses line {line}: empty id"));
        }
        out.push(PoseSpec {
            id: cells[0].to_string(),
            y: num(1, 0.0)? * 1e-3,
            roll: num(2, 0.0)? * 1e-3,
            yaw: num(3, 0.0)? * 1e-3,
            load,
        });
    }
    if out.is_empty() {
        return Err("poses file has no pose".into());
    }
    Ok(out)
}

/// Parses the subcommand's arguments.
pub fn parse(args: &[String]) -> Result<Options, String> {
    let p = Params::default();
    let mut o = Options {
        wheel: p.contact.wheel_profile.clone(),
        rail: p.contact.rail_profile.clone(),
        inclination: p.track.rail_inclination,
        gauge: p.track.gauge,
        flange_back: p.contact.flange_back_spacing,
        gauge_depth: p.contact.gauge_depth,
        r0: p.vehicle.r0,
        poses: Vec::new(),
        approach: None,
        creep: Vec::new(),
        friction: p.contact.friction,
        sweep: None,
        amplitudes: vec![1e-3, 2e-3, 3e-3, 4e-3, 5e-3, 6e-3],
        plots: true,
        hertz_conical: p.contact.hertz_conical,
        normal_law: p.contact.normal_law,
        out: PathBuf::from("results/contact"),
        poses_file: None,
    };
    let (mut ys, mut roll, mut yaw, mut load) = (None, 0.0, 0.0, default_wheel_load(&p));
    let mut sweep = false;
    let mut range = [-10e-3, 10e-3, 0.1e-3];
    let mut i = 0;
    while i < args.len() {
        let a = args[i].as_str();
        if matches!(a, "--sweep" | "--no-plots" | "--hertz-conical") {
            match a {
                "--sweep" => sweep = true,
                "--no-plots" => o.plots = false,
                _ => o.hertz_conical = true,
            }
            i += 1;
            continue;
        }
        const VALUED: [&str; 20] = [
            "--wheel",
            "--rail",
            "--inclination",
            "--gauge",
            "--flange-back",
            "--gauge-depth",
            "--r0",
            "--poses",
            "--y-mm",
            "--roll-mrad",
            "--yaw-mrad",
            "--load-kN",
            "--load-kn",
            "--approach-mm",
            "--creep",
            "--friction",
            "--normal-law",
            "--sweep-range",
            "--amplitudes-mm",
            "--out",
        ];
        if !VALUED.contains(&a) {
            return Err(format!(
                "contact: unknown option {a} (`fmu_build contact --help` lists the options)"
            ));
        }
        let v = option_value(args, i)?.as_str();
        match a {
            "--wheel" => o.wheel = v.to_string(),
            "--rail" => o.rail = v.to_string(),
            "--inclination" => o.inclination = inclination(v)?,
            "--gauge" => o.gauge = number(v, a)?,
            "--flange-back" => o.flange_back = number(v, a)?,
            "--gauge-depth" => o.gauge_depth = number(v, a)?,
            "--r0" => o.r0 = number(v, a)?,
            "--poses" => o.poses_file = Some(v.to_string()),
            "--y-mm" => ys = Some(numbers(v, a)?.iter().map(|y| y * 1e-3).collect::<Vec<_>>()),
            "--roll-mrad" => roll = number(v, a)? * 1e-3,
            "--yaw-mrad" => yaw = number(v, a)? * 1e-3,
            "--load-kN" | "--load-kn" => {
                load = number(v, a)? * 1e3;
                if load <= 0.0 {
                    return Err(format!("{a} must be positive"));
                }
            }
            "--approach-mm" => {
                let d = number(v, a)? * 1e-3;
                if d <= 0.0 {
                    return Err(format!("{a} must be positive"));
                }
                o.approach = Some(d);
            }
            "--creep" => {
                let c = numbers(v, a)?;
                if c.len() != 3 {
                    return Err(format!("--creep needs CX,CY,SPIN, got {v:?}"));
                }
                o.creep.push([c[0], c[1], c[2]]);
            }
            "--normal-law" => {
                o.normal_law = NORMAL_LAWS
                    .iter()
                    .find(|(name, law)| *name == v || law.to_string() == v)
                    .map(|&(_, law)| law)
                    .ok_or_else(|| {
                        format!(
                            "--normal-law: unknown {v:?} (zhai, hertz, kik-piotrowski or \
                             zone-strips)"
                        )
                    })?;
            }
            "--friction" => {
                o.friction = number(v, a)?;
                if o.friction < 0.0 {
                    return Err("--friction must not be negative".into());
                }
            }
            "--sweep-range" => {
                let r = numbers(v, a)?;
                if r.len() != 3 || r[2] <= 0.0 || r[1] <= r[0] {
                    return Err(format!(
                        "--sweep-range needs MIN,MAX,STEP in mm with MIN < MAX, STEP > 0, got {v:?}"
                    ));
                }
                range = [r[0] * 1e-3, r[1] * 1e-3, r[2] * 1e-3];
                sweep = true;
            }
            "--amplitudes-mm" => {
                o.amplitudes = numbers(v, a)?.iter().map(|x| x * 1e-3).collect();
                if o.amplitudes.iter().any(|&x| x <= 0.0) {
                    return Err("--amplitudes-mm must be positive".into());
                }
            }
            "--out" => o.out = PathBuf::from(v),
            _ => unreachable!("every valued option is matched"),
        }
        i += 2;
    }
    if sweep {
        o.sweep = Some(range);
    }
    match (&o.poses_file, ys) {
        (Some(_), Some(_)) => return Err("give --poses or --y-mm, not both".into()),
        (Some(f), None) => {
            let text = fs::read_to_string(f).map_err(|e| format!("--poses {f}: {e}"))?;
            o.poses = parse_poses(&text, load).map_err(|e| format!("{f}: {e}"))?;
        }
        (None, Some(ys)) => {
            o.poses = ys
                .iter()
                .map(|&y| PoseSpec {
                    id: format!("y{}", fmt_num(y * 1e3)),
                    y,
                    roll,
                    yaw,
                    load,
                })
                .collect()
        }
        (None, None) if !sweep => {
            o.poses = vec![PoseSpec {
                id: "y0".into(),
                y: 0.0,
                roll,
                yaw,
                load,
            }]
        }
        (None, None) => {}
    }
    Ok(o)
}

fn fmt_num(v: f64) -> String {
    let s = format!("{v}");
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}

/// A profile by shipped name (`S1002`, `S1002_wheel.csv`, ...) or file path.
pub fn resolve_profile(name: &str, kind: &str, resources: &Path) -> Result<PathBuf, String> {
    let candidates = [
        name.to_string(),
        format!("{name}.csv"),
        format!("{name}_{kind}.csv"),
    ];
    if !name.contains('/') && !name.contains('\\') {
        for c in &candidates {
            let p = resources.join(c);
            if p.is_file() {
                return Ok(p);
            }
        }
    }
    let p = PathBuf::from(name);
    if p.is_file() {
        return Ok(p);
    }
    let mut shipped: Vec<String> = fs::read_dir(resources)
        .map(|d| {
            d.filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().to_string())
                .filter(|n| n.ends_with(&format!("_{kind}.csv")))
                .collect()
        })
        .unwrap_or_default();
    shipped.sort();
    Err(format!(
        "unknown {kind} profile {name:?} (shipped: {}; or the path of a CSV file)",
        shipped.join(", ")
    ))
}

/// The profile pair placed on the track, with the parameters used.
pub struct Pair {
    pub params: Params,
    pub wheel: WheelProfile,
    pub geometry: WheelRailGeometry,
    pub wheel_name: String,
    pub rail_name: String,
}

/// Loads the profiles and places them (`WheelRailGeometry::new`, as the FMU does).
pub fn load_pair(o: &Options, resources: &Path) -> Result<Pair, String> {
    let wp = resolve_profile(&o.wheel, "wheel", resources)?;
    let rp = resolve_profile(&o.rail, "rail", resources)?;
    let wheel = WheelProfile::from_csv_file(&wp).map_err(|e| format!("{}: {e}", wp.display()))?;
    let rail = RailProfile::from_csv_file(&rp).map_err(|e| format!("{}: {e}", rp.display()))?;
    let mut params = Params::default();
    params.track.rail_inclination = o.inclination;
    params.track.gauge = o.gauge;
    params.track.flexible = false;
    params.contact.flange_back_spacing = o.flange_back;
    params.contact.gauge_depth = o.gauge_depth;
    params.contact.friction = o.friction;
    params.contact.hertz_conical = o.hertz_conical;
    params.contact.normal_law = o.normal_law;
    params.vehicle.r0 = o.r0;
    let geometry = WheelRailGeometry::new(rail, &wheel, &params.contact, &params.track, o.r0)?;
    let name = |p: &Path| {
        p.file_name()
            .map_or_else(String::new, |n| n.to_string_lossy().to_string())
    };
    Ok(Pair {
        params,
        wheel,
        geometry,
        wheel_name: name(&wp),
        rail_name: name(&rp),
    })
}

/// One lobe with its normal force and ellipse.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lobe {
    pub point: ContactPoint,
    pub normal: f64,
    pub ellipse: HertzEllipse,
}

/// The normal force of a searched contact by the coupling's law (`coupling::normal_law_g`,
/// `contact.normal_law`; Zhai's G at the nominal radius when the contact has no rolling
/// radius) without contact damping.
pub fn normal_force(p: &Params, cp: &ContactPoint) -> f64 {
    let nominal = hertz::zhai_g(p.vehicle.r0, p.contact.hertz_conical);
    hertz::normal_force(cp.penetration, coupling::normal_law_g(cp, p, nominal))
}

/// The patch of a contact with normal force `normal` (the coupling's `contact_ellipse`).
pub fn contact_ellipse(p: &Params, cp: &ContactPoint, normal: f64) -> HertzEllipse {
    coupling::contact_ellipse(cp, normal, p)
}

/// The loaded lobes of one wheel at wheelset pose `ws` (undisplaced rigid rails).
pub fn lobes_at(pair: &Pair, side: Side, ws: &WheelsetPose) -> Vec<Lobe> {
    let mut set = ContactSet::default();
    pair.geometry
        .search(side, &pair.wheel, ws, &RailPose::default(), &mut set);
    set.as_slice()
        .iter()
        .filter_map(|cp| {
            let n = normal_force(&pair.params, cp);
            (n > 0.0).then(|| Lobe {
                point: *cp,
                normal: n,
                ellipse: contact_ellipse(&pair.params, cp, n),
            })
        })
        .collect()
}

/// Vertical force of the rail on the wheel (N) of `lobes` (frictionless: `N cos(delta)`).
pub fn vertical(lobes: &[Lobe]) -> f64 {
    lobes.iter().map(|l| l.normal * l.point.angle.cos()).sum()
}

/// One wheel pressed onto its rail.
#[derive(Debug, Clone, PartialEq)]
pub struct WheelSolution {
    pub side: Side,
    /// Vertical wheelset displacement (m, from the reference height) at first touch.
    pub z_touch: f64,
    pub approach: f64,
    pub lobes: Vec<Lobe>,
    /// Vertical force minus the prescribed load (N; 0 with a prescribed approach) and the
    /// width of the final bracket of the approach (m).
    pub residual: f64,
    pub bracket: f64,
}

impl WheelSolution {
    /// The wheelset pose of the solution.
    pub fn pose(&self, ps: &PoseSpec) -> WheelsetPose {
        WheelsetPose {
            y: ps.y,
            z: self.z_touch - self.approach,
            roll: ps.roll,
            yaw: ps.yaw,
        }
    }
}

/// Presses wheel `side` at pose `ps` onto its rail: by `approach` (m) when given, else until
/// the vertical force equals `ps.load` (module doc).
pub fn press(
    pair: &Pair,
    side: Side,
    ps: &PoseSpec,
    approach: Option<f64>,
) -> Result<WheelSolution, String> {
    let ws0 = WheelsetPose {
        y: ps.y,
        z: 0.0,
        roll: ps.roll,
        yaw: ps.yaw,
    };
    let who = format!("pose {}, {} wheel", ps.id, side.name());
    let (_, z_touch) = pair
        .geometry
        .rigid_contact(side, &pair.wheel, &ws0, &RailPose::default())
        .filter(|(_, dz)| dz.is_finite())
        .ok_or_else(|| format!("{who}: the wheel does not face its rail (no contact)"))?;
    let at = |d: f64| {
        let ws = WheelsetPose {
            z: z_touch - d,
            ..ws0
        };
        lobes_at(pair, side, &ws)
    };
    let solution = |d: f64, lobes: Vec<Lobe>| WheelSolution {
        side,
        z_touch,
        approach: d,
        lobes,
        residual: 0.0,
        bracket: 0.0,
    };
    if let Some(d) = approach {
        let lobes = at(d);
        if lobes.is_empty() {
            return Err(format!("{who}: no contact at approach {} mm", d * 1e3));
        }
        return Ok(solution(d, lobes));
    }
    let load = ps.load;
    let f = |d: f64| vertical(&at(d)) - load;
    let (mut lo, mut flo) = (0.0, -load);
    let mut hi = 1e-5;
    let mut fhi = f(hi);
    while fhi < 0.0 {
        lo = hi;
        flo = fhi;
        hi *= 2.0;
        if hi > MAX_APPROACH {
            return Err(format!(
                "{who}: no contact carries {} kN within {} mm of approach",
                load * 1e-3,
                MAX_APPROACH * 1e3
            ));
        }
        fhi = f(hi);
    }
    // Illinois (modified regula falsi) with bisection safeguard
    let (mut best, mut fbest) = if fhi.abs() < flo.abs() {
        (hi, fhi)
    } else {
        (lo, flo)
    };
    let mut side_kept = 0i32;
    for _ in 0..200 {
        if fbest.abs() <= LOAD_TOL * load || hi - lo <= 1e-15 {
            break;
        }
        let mut x = lo - flo * (hi - lo) / (fhi - flo);
        if !(x > lo && x < hi) {
            x = 0.5 * (lo + hi);
        }
        let fx = f(x);
        if fx.abs() < fbest.abs() {
            best = x;
            fbest = fx;
        }
        if fx < 0.0 {
            lo = x;
            flo = fx;
            if side_kept == -1 {
                fhi *= 0.5;
            }
            side_kept = -1;
        } else {
            hi = x;
            fhi = fx;
            if side_kept == 1 {
                flo *= 0.5;
            }
            side_kept = 1;
        }
    }
    let lobes = at(best);
    let residual = vertical(&lobes) - load;
    let mut sol = solution(best, lobes);
    sol.residual = residual;
    sol.bracket = hi - lo;
    if residual.abs() > LOAD_ACCEPT * load {
        // the model's force is discontinuous here, bracketed to round-off: kept, reported
        eprintln!(
            "fmu_build: {who}: the vertical force jumps by {:.3e} N across {} kN at approach \
             {:.9} mm (model discontinuity; closest {:.6} kN kept)",
            fhi - flo,
            load * 1e-3,
            best * 1e3,
            (residual + load) * 1e-3
        );
    }
    Ok(sol)
}

/// FASTSIM forces of one lobe for creepages `c = (cx, cy, spin)` (the coupling's call).
pub fn creep_forces(p: &Params, fs: &mut Fastsim, lobe: &Lobe, c: [f64; 3]) -> [f64; 3] {
    let cr = Creepage {
        xi_x: c[0],
        xi_y: c[1],
        phi: c[2],
    };
    let s = fs.solve_forces(
        lobe.ellipse.a,
        lobe.ellipse.b,
        &cr,
        lobe.normal,
        p.contact.friction,
        p.contact.g_shear,
        p.contact.nu,
    );
    [s.fx, s.fy, s.mz]
}

// ---------------------------------------------------------------- result format (schema)

#[allow(non_snake_case)]
#[derive(Debug, Clone, Serialize)]
pub struct CreepJson {
    pub cx: f64,
    pub cy: f64,
    pub spin_1pm: f64,
    pub fx_N: f64,
    pub fy_N: f64,
    pub mz_Nm: f64,
}

#[allow(non_snake_case)]
#[derive(Debug, Clone, Serialize)]
pub struct LobeJson {
    pub s_wheel_m: f64,
    pub y_rail_m: f64,
    pub contact_angle_rad: f64,
    pub rolling_radius_m: f64,
    pub penetration_m: f64,
    pub normal_N: f64,
    pub a_m: f64,
    pub b_m: f64,
    pub area_m2: f64,
    pub peak_pressure_Pa: f64,
    /// Extras: Hertz approach of the ellipse, contact point relative to the wheelset centre.
    pub hertz_approach_m: f64,
    pub y_m: f64,
    pub z_m: f64,
    pub creep: Vec<CreepJson>,
}

#[allow(non_snake_case)]
#[derive(Debug, Clone, Serialize)]
pub struct WheelJson {
    pub side: &'static str,
    pub approach_m: f64,
    pub vertical_N: f64,
    pub normal_N: f64,
    pub lateral_N: f64,
    pub z_touch_m: f64,
    pub wheelset_z_m: f64,
    pub load_residual_N: f64,
    pub lobes: Vec<LobeJson>,
    /// The Kik-Piotrowski zones' pressure lobes (normal load of each basin's strips before
    /// the hand-over between contacts; empty with the other laws).
    pub pressure_lobes: Vec<PressureLobeJson>,
    pub creep: Vec<CreepJson>,
}

#[allow(non_snake_case)]
#[derive(Debug, Clone, Serialize)]
pub struct PressureLobeJson {
    pub s_wheel_m: f64,
    pub y_rail_m: f64,
    pub normal_N: f64,
}

/// The pressure lobes of wheel `side` at pose `ws` (undisplaced rigid rails).
pub fn pressure_lobes_at(pair: &Pair, side: Side, ws: &WheelsetPose) -> Vec<PressureLobeJson> {
    let (mut set, mut pl) = (ContactSet::default(), PressureLobes::default());
    pair.geometry.search_with_lobes(
        side,
        &pair.wheel,
        ws,
        &RailPose::default(),
        &mut set,
        &mut pl,
    );
    (0..pl.count)
        .map(|k| PressureLobeJson {
            s_wheel_m: pl.s_wheel[k],
            y_rail_m: pl.s_rail[k],
            normal_N: pl.normal[k],
        })
        .collect()
}

#[allow(non_snake_case)]
#[derive(Debug, Clone, Serialize)]
pub struct PoseJson {
    pub id: String,
    pub y_mm: f64,
    pub roll_mrad: f64,
    pub yaw_mrad: f64,
    pub load_kN: Option<f64>,
    pub approach_mm: Option<f64>,
    pub wheels: Vec<WheelJson>,
}

#[derive(Debug, Clone, Serialize)]
pub struct ProfilesJson {
    pub wheel: String,
    pub rail: String,
    pub inclination: f64,
    pub gauge_m: f64,
    pub flange_back_m: f64,
    pub gauge_depth_m: f64,
    pub r0_m: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct ModelJson {
    pub normal_law: &'static str,
    pub hertz_conical: bool,
    pub e_pa: f64,
    pub nu: f64,
    pub g_shear_pa: f64,
    pub friction: f64,
    pub fastsim_nx: u32,
    pub fastsim_ny: u32,
}

#[derive(Debug, Clone, Serialize)]
pub struct ResultJson {
    pub tool: &'static str,
    pub profiles: ProfilesJson,
    pub model: ModelJson,
    pub poses: Vec<PoseJson>,
}

fn profiles_json(pair: &Pair) -> ProfilesJson {
    ProfilesJson {
        wheel: pair.wheel_name.clone(),
        rail: pair.rail_name.clone(),
        inclination: pair.params.track.rail_inclination,
        gauge_m: pair.params.track.gauge,
        flange_back_m: pair.params.contact.flange_back_spacing,
        gauge_depth_m: pair.params.contact.gauge_depth,
        r0_m: pair.params.vehicle.r0,
    }
}

/// Peak pressure `3 N / (2 pi a b)` (Pa) of a Hertz ellipse, 0 when empty.
pub fn peak_pressure(normal: f64, e: &HertzEllipse) -> f64 {
    if e.a > 0.0 && e.b > 0.0 {
        3.0 * normal / (2.0 * std::f64::consts::PI * e.a * e.b)
    } else {
        0.0
    }
}

/// Evaluates every pose (both wheels) into the result format. Errors on the first failing
/// pose.
pub fn evaluate(pair: &Pair, o: &Options) -> Result<ResultJson, String> {
    let p = &pair.params;
    let mut fs = Fastsim::new(p.contact.fastsim_nx as usize, p.contact.fastsim_ny as usize);
    let mut poses = Vec::new();
    for ps in &o.poses {
        let mut wheels = Vec::new();
        for side in Side::BOTH {
            let sol = press(pair, side, ps, o.approach)?;
            let mut lobes = Vec::new();
            let mut total = vec![[0.0; 3]; o.creep.len()];
            for l in &sol.lobes {
                let mut creep = Vec::new();
                for (k, &c) in o.creep.iter().enumerate() {
                    let f = creep_forces(p, &mut fs, l, c);
                    for i in 0..3 {
                        total[k][i] += f[i];
                    }
                    creep.push(creep_json(c, f));
                }
                let e = l.ellipse;
                lobes.push(LobeJson {
                    s_wheel_m: l.point.s_wheel,
                    y_rail_m: l.point.s_rail,
                    contact_angle_rad: l.point.angle,
                    rolling_radius_m: l.point.rolling_radius,
                    penetration_m: l.point.penetration,
                    normal_N: l.normal,
                    a_m: e.a,
                    b_m: e.b,
                    area_m2: std::f64::consts::PI * e.a * e.b,
                    peak_pressure_Pa: peak_pressure(l.normal, &e),
                    hertz_approach_m: e.approach,
                    y_m: l.point.y,
                    z_m: l.point.z,
                    creep,
                });
            }
            let creep = o
                .creep
                .iter()
                .zip(&total)
                .map(|(&c, &f)| creep_json(c, f))
                .collect();
            let sg = side.sigma();
            wheels.push(WheelJson {
                side: side.name(),
                approach_m: sol.approach,
                vertical_N: vertical(&sol.lobes),
                normal_N: sol.lobes.iter().map(|l| l.normal).sum(),
                lateral_N: sol
                    .lobes
                    .iter()
                    .map(|l| -sg * l.normal * l.point.angle.sin())
                    .sum(),
                z_touch_m: sol.z_touch,
                wheelset_z_m: sol.pose(ps).z,
                load_residual_N: sol.residual,
                lobes,
                pressure_lobes: pressure_lobes_at(pair, side, &sol.pose(ps)),
                creep,
            });
        }
        poses.push(PoseJson {
            id: ps.id.clone(),
            y_mm: ps.y * 1e3,
            roll_mrad: ps.roll * 1e3,
            yaw_mrad: ps.yaw * 1e3,
            load_kN: o.approach.is_none().then_some(ps.load * 1e-3),
            approach_mm: o.approach.map(|d| d * 1e3),
            wheels,
        });
    }
    Ok(ResultJson {
        tool: "LocoTrackWear fmu_build contact",
        profiles: profiles_json(pair),
        model: ModelJson {
            normal_law: NORMAL_LAWS
                .iter()
                .find(|(_, law)| *law == p.contact.normal_law)
                .map_or("zhai", |&(name, _)| name),
            hertz_conical: p.contact.hertz_conical,
            e_pa: p.contact.e,
            nu: p.contact.nu,
            g_shear_pa: p.contact.g_shear,
            friction: p.contact.friction,
            fastsim_nx: p.contact.fastsim_nx,
            fastsim_ny: p.contact.fastsim_ny,
        },
        poses,
    })
}

fn creep_json(c: [f64; 3], f: [f64; 3]) -> CreepJson {
    CreepJson {
        cx: c[0],
        cy: c[1],
        spin_1pm: c[2],
        fx_N: f[0],
        fy_N: f[1],
        mz_Nm: f[2],
    }
}

/// Lobe table (one row per lobe): CSV text.
pub fn lobes_csv(r: &ResultJson) -> String {
    let mut s = String::from(
        "id,y_mm,roll_mrad,yaw_mrad,load_kN,side,approach_mm,vertical_kN,normal_kN,lateral_kN,\
lobe,s_wheel_mm,y_rail_mm,contact_angle_rad,rolling_radius_m,penetration_mm,lobe_normal_kN,\
a_mm,b_mm,area_mm2,peak_pressure_MPa,hertz_approach_mm\n",
    );
    for p in &r.poses {
        for w in &p.wheels {
            for (k, l) in w.lobes.iter().enumerate() {
                writeln!(
                    s,
                    "{},{},{},{},{},{},{:.9},{:.9},{:.9},{:.9},{},{:.9},{:.9},{:.9},{:.9},{:.9},{:.9},{:.9},{:.9},{:.9},{:.9},{:.9}",
                    p.id,
                    p.y_mm,
                    p.roll_mrad,
                    p.yaw_mrad,
                    p.load_kN.map_or(String::new(), |v| v.to_string()),
                    w.side,
                    w.approach_m * 1e3,
                    w.vertical_N * 1e-3,
                    w.normal_N * 1e-3,
                    w.lateral_N * 1e-3,
                    k + 1,
                    l.s_wheel_m * 1e3,
                    l.y_rail_m * 1e3,
                    l.contact_angle_rad,
                    l.rolling_radius_m,
                    l.penetration_m * 1e3,
                    l.normal_N * 1e-3,
                    l.a_m * 1e3,
                    l.b_m * 1e3,
                    l.area_m2 * 1e6,
                    l.peak_pressure_Pa * 1e-6,
                    l.hertz_approach_m * 1e3,
                )
                .unwrap();
            }
        }
    }
    s
}

/// Creep table (one row per wheel, lobe and creepage; lobe `total` = sum over the lobes).
pub fn creep_csv(r: &ResultJson) -> String {
    let mut s = String::from("id,side,lobe,cx,cy,spin_1pm,fx_N,fy_N,mz_Nm\n");
    for p in &r.poses {
        for w in &p.wheels {
            let rows = w
                .lobes
                .iter()
                .enumerate()
                .flat_map(|(k, l)| l.creep.iter().map(move |c| ((k + 1).to_string(), c)))
                .chain(w.creep.iter().map(|c| ("total".to_string(), c)));
            for (lobe, c) in rows {
                writeln!(
                    s,
                    "{},{},{},{},{},{},{:.6},{:.6},{:.6}",
                    p.id, w.side, lobe, c.cx, c.cy, c.spin_1pm, c.fx_N, c.fy_N, c.mz_Nm
                )
                .unwrap();
            }
        }
    }
    s
}

/// The short stdout table.
pub fn table(r: &ResultJson) -> String {
    let mut s = format!(
        "{} on {}, inclination {:.5} rad, gauge {} m\n{:<10} {:<5} {:>9} {:>9} {:>4} {:>8} {:>8} {:>7} {:>8} {:>6} {:>6} {:>8}\n",
        r.profiles.wheel,
        r.profiles.rail,
        r.profiles.inclination,
        r.profiles.gauge_m,
        "pose",
        "side",
        "appr_um",
        "Fz_kN",
        "lobe",
        "s_w_mm",
        "y_r_mm",
        "ang_deg",
        "N_kN",
        "a_mm",
        "b_mm",
        "p0_MPa"
    );
    for p in &r.poses {
        for w in &p.wheels {
            for (k, l) in w.lobes.iter().enumerate() {
                let (id, side, ap, fz) = if k == 0 {
                    (
                        p.id.as_str(),
                        w.side,
                        format!("{:.2}", w.approach_m * 1e6),
                        format!("{:.3}", w.vertical_N * 1e-3),
                    )
                } else {
                    ("", "", String::new(), String::new())
                };
                writeln!(
                    s,
                    "{:<10} {:<5} {:>9} {:>9} {:>4} {:>8.3} {:>8.3} {:>7.2} {:>8.3} {:>6.2} {:>6.2} {:>8.0}",
                    id,
                    side,
                    ap,
                    fz,
                    k + 1,
                    l.s_wheel_m * 1e3,
                    l.y_rail_m * 1e3,
                    l.contact_angle_rad.to_degrees(),
                    l.normal_N * 1e-3,
                    l.a_m * 1e3,
                    l.b_m * 1e3,
                    l.peak_pressure_Pa * 1e-6
                )
                .unwrap();
            }
        }
    }
    s
}

// ---------------------------------------------------------------- sweep

/// One row of the rigid-wheelset contact-geometry table (SI).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SweepRow {
    pub y_m: f64,
    pub delta_r_m: f64,
    pub roll_rad: f64,
    pub z_m: f64,
    pub rolling_radius_left_m: f64,
    pub rolling_radius_right_m: f64,
    pub contact_angle_left_rad: f64,
    pub contact_angle_right_rad: f64,
    pub s_wheel_left_m: f64,
    pub s_wheel_right_m: f64,
    pub y_rail_left_m: f64,
    pub y_rail_right_m: f64,
    pub delta_r_noroll_m: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct ConicityRow {
    pub amplitude_m: f64,
    /// `None` (null) where the motion leaves the table.
    pub tan_gamma_e: Option<f64>,
    pub tan_gamma_e_noroll: Option<f64>,
}

#[derive(Debug, Clone, Serialize)]
pub struct SweepJson {
    pub tool: &'static str,
    pub profiles: ProfilesJson,
    pub rows: Vec<SweepRow>,
    pub conicity: Vec<ConicityRow>,
}

/// The rigid wheelset at lateral shift `y` (module doc): both wheels touching, roll solved.
pub fn rigid_row(pair: &Pair, y: f64) -> Result<SweepRow, String> {
    let g = &pair.geometry;
    let rp = RailPose::default();
    let mut ws = WheelsetPose {
        y,
        ..Default::default()
    };
    let touch = |ws: &WheelsetPose, side| {
        g.rigid_contact(side, &pair.wheel, ws, &rp)
            .filter(|(_, dz)| dz.is_finite())
            .ok_or_else(|| {
                format!(
                    "sweep y = {} mm: the {} wheel does not face its rail",
                    y * 1e3,
                    Side::name(side)
                )
            })
    };
    // h(roll) = dz_L - dz_R = 0: from roll 0, steps of 0.1 mrad towards lifting the wheel that
    // needs to go up (sign of h) until h changes sign (the root of smallest roll), then the
    // Illinois method inside that bracket
    let mut eval = |roll: f64| -> Result<_, String> {
        ws.roll = roll;
        let (l, dzl) = touch(&ws, Side::Left)?;
        let (r, dzr) = touch(&ws, Side::Right)?;
        Ok((dzl - dzr, (l, r, 0.5 * (dzl + dzr))))
    };
    let (h0, b0) = eval(0.0)?;
    let mut res = (0.0, h0, b0);
    let dir = h0.signum();
    let (mut x0, mut f0) = (0.0, h0);
    let mut bracket = None;
    if h0.abs() >= 1e-12 {
        for k in 1..=1000 {
            let x1 = dir * k as f64 * 1e-4;
            let (f1, b1) = eval(x1)?;
            if f1.abs() < res.1.abs() {
                res = (x1, f1, b1);
            }
            if f1.signum() != f0.signum() {
                bracket = Some((x0, f0, x1, f1));
                break;
            }
            (x0, f0) = (x1, f1);
        }
    }
    if let Some((mut a, mut fa, mut b, mut fb)) = bracket {
        let mut kept = 0i32;
        for _ in 0..200 {
            if res.1.abs() < 1e-12 || (b - a).abs() < 1e-15 {
                break;
            }
            let mut x = a - fa * (b - a) / (fb - fa);
            if !(x - a.min(b) > 0.0 && a.max(b) - x > 0.0) {
                x = 0.5 * (a + b);
            }
            let (fx, bx) = eval(x)?;
            if fx.abs() < res.1.abs() {
                res = (x, fx, bx);
            }
            if fx.signum() == fa.signum() {
                (a, fa) = (x, fx);
                if kept == -1 {
                    fb *= 0.5;
                }
                kept = -1;
            } else {
                (b, fb) = (x, fx);
                if kept == 1 {
                    fa *= 0.5;
                }
                kept = 1;
            }
        }
    }
    if res.1.abs() >= 1e-9 {
        return Err(format!(
            "sweep y = {} mm: no roll angle puts both wheels on their rails (closest height \
             difference {:.3e} m at roll {:.6} mrad)",
            y * 1e3,
            res.1,
            res.0 * 1e3
        ));
    }
    ws.roll = res.0;
    let (l, r, z) = res.2;
    Ok(SweepRow {
        y_m: y,
        delta_r_m: l.rolling_radius - r.rolling_radius,
        roll_rad: ws.roll,
        z_m: z,
        rolling_radius_left_m: l.rolling_radius,
        rolling_radius_right_m: r.rolling_radius,
        contact_angle_left_rad: l.angle,
        contact_angle_right_rad: r.angle,
        s_wheel_left_m: l.s_wheel,
        s_wheel_right_m: r.s_wheel,
        y_rail_left_m: l.s_rail,
        y_rail_right_m: r.s_rail,
        delta_r_noroll_m: rolling_radius_difference(g, &pair.wheel, &pair.wheel, y),
    })
}

/// The sweep over `[min, max]` step `step` (m) with the conicity at `amplitudes`.
pub fn sweep(pair: &Pair, range: [f64; 3], amplitudes: &[f64]) -> Result<SweepJson, String> {
    let n = ((range[1] - range[0]) / range[2] + 1e-9).floor() as usize;
    if n > 100_000 {
        return Err("--sweep-range: more than 100000 points".into());
    }
    let rows = (0..=n)
        .map(|i| rigid_row(pair, range[0] + i as f64 * range[2]))
        .collect::<Result<Vec<_>, _>>()?;
    let ys: Vec<f64> = rows.iter().map(|r| r.y_m).collect();
    let dr: Vec<f64> = rows.iter().map(|r| r.delta_r_m).collect();
    let dr0: Vec<f64> = rows.iter().map(|r| r.delta_r_noroll_m).collect();
    let some = |v: f64| v.is_finite().then_some(v);
    let conicity = amplitudes
        .iter()
        .map(|&a| ConicityRow {
            amplitude_m: a,
            tan_gamma_e: some(equivalent_conicity(&ys, &dr, a)),
            tan_gamma_e_noroll: some(equivalent_conicity(&ys, &dr0, a)),
        })
        .collect();
    Ok(SweepJson {
        tool: "LocoTrackWear fmu_build contact --sweep",
        profiles: profiles_json(pair),
        rows,
        conicity,
    })
}

/// Sweep table as CSV (mm, mrad, rad).
pub fn sweep_csv(s: &SweepJson) -> String {
    let mut t = String::from(
        "y_mm,delta_r_mm,roll_mrad,z_mm,rolling_radius_left_mm,rolling_radius_right_mm,\
contact_angle_left_rad,contact_angle_right_rad,s_wheel_left_mm,s_wheel_right_mm,\
y_rail_left_mm,y_rail_right_mm,delta_r_noroll_mm\n",
    );
    for r in &s.rows {
        writeln!(
            t,
            "{:.4},{:.9},{:.9},{:.9},{:.9},{:.9},{:.9},{:.9},{:.9},{:.9},{:.9},{:.9},{:.9}",
            r.y_m * 1e3,
            r.delta_r_m * 1e3,
            r.roll_rad * 1e3,
            r.z_m * 1e3,
            r.rolling_radius_left_m * 1e3,
            r.rolling_radius_right_m * 1e3,
            r.contact_angle_left_rad,
            r.contact_angle_right_rad,
            r.s_wheel_left_m * 1e3,
            r.s_wheel_right_m * 1e3,
            r.y_rail_left_m * 1e3,
            r.y_rail_right_m * 1e3,
            r.delta_r_noroll_m * 1e3,
        )
        .unwrap();
    }
    t
}

/// Conicity table as CSV (empty cell where the motion leaves the table).
pub fn conicity_csv(s: &SweepJson) -> String {
    let mut t = String::from("amplitude_mm,tan_gamma_e,tan_gamma_e_noroll\n");
    let f = |v: Option<f64>| v.map_or(String::new(), |v| format!("{v:.6}"));
    for c in &s.conicity {
        writeln!(
            t,
            "{},{},{}",
            c.amplitude_m * 1e3,
            f(c.tan_gamma_e),
            f(c.tan_gamma_e_noroll)
        )
        .unwrap();
    }
    t
}

// ---------------------------------------------------------------- driver

/// Writes `files` (name, text) into `dir`, each through a temporary file renamed into place.
fn write_all(dir: &Path, files: &[(&str, String)]) -> Result<(), String> {
    fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    for (name, text) in files {
        let path = dir.join(name);
        let tmp = dir.join(format!(".{name}.tmp"));
        fs::write(&tmp, text).map_err(|e| format!("{}: {e}", tmp.display()))?;
        fs::rename(&tmp, &path).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    Ok(())
}

/// Runs the plot script on the sweep in `dir` (a Python with matplotlib: `.venv` of the
/// workspace, else `python3`); returns a note on failure.
fn plot(root: &Path, dir: &Path) -> Result<(), String> {
    let script = root.join("python_tests").join("plot_contact_sweep.py");
    let venv = root.join(".venv").join("bin").join("python");
    let python = if venv.is_file() {
        venv
    } else {
        PathBuf::from("python3")
    };
    let out = std::process::Command::new(&python)
        .arg(&script)
        .arg(dir)
        .output()
        .map_err(|e| format!("{}: {e}", python.display()))?;
    if out.status.success() {
        Ok(())
    } else {
        let err = String::from_utf8_lossy(&out.stderr);
        Err(err.lines().last().unwrap_or("failed").to_string())
    }
}

/// `fmu_build contact ...`.
pub fn run(args: &[String], resources: &Path, root: &Path) -> Result<(), String> {
    if args.iter().any(|a| a == "--help" || a == "-h") {
        println!("{USAGE}\n(options, outputs and conventions: docs/contact-tool.md)");
        return Ok(());
    }
    let o = parse(args)?;
    let pair = load_pair(&o, resources)?;
    // everything is computed before anything is written
    let result = if o.poses.is_empty() {
        None
    } else {
        Some(evaluate(&pair, &o)?)
    };
    let sw = match o.sweep {
        Some(r) => Some(sweep(&pair, r, &o.amplitudes)?),
        None => None,
    };
    let mut files: Vec<(&str, String)> = Vec::new();
    if let Some(r) = &result {
        files.push(("contact.json", json(r)?));
        files.push(("contact_lobes.csv", lobes_csv(r)));
        if !o.creep.is_empty() {
            files.push(("contact_creep.csv", creep_csv(r)));
        }
    }
    if let Some(s) = &sw {
        files.push(("sweep.json", json(s)?));
        files.push(("sweep.csv", sweep_csv(s)));
        files.push(("sweep_conicity.csv", conicity_csv(s)));
    }
    write_all(&o.out, &files)?;
    if let Some(r) = &result {
        print!("{}", table(r));
    }
    if let Some(s) = &sw {
        println!(
            "equivalent conicity (EN 15302 Annex B), amplitude mm: tan gamma_e (without roll)"
        );
        for c in &s.conicity {
            let f = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.4}"));
            println!(
                "  {:>5}: {} ({})",
                c.amplitude_m * 1e3,
                f(c.tan_gamma_e),
                f(c.tan_gamma_e_noroll)
            );
        }
        if o.plots {
            match plot(root, &o.out) {
                Ok(()) => eprintln!(
                    "fmu_build: wrote {}",
                    o.out.join("sweep_geometry.png").display()
                ),
                Err(e) => eprintln!(
                    "fmu_build: sweep plots not written ({e}); `make venv`, then \
                     .venv/bin/python python_tests/plot_contact_sweep.py {}",
                    o.out.display()
                ),
            }
        }
    }
    eprintln!(
        "fmu_build: wrote {} ({})",
        o.out.display(),
        files.iter().map(|f| f.0).collect::<Vec<_>>().join(", ")
    );
    Ok(())
}

/// Pretty JSON of a result.
fn json<T: Serialize>(v: &T) -> Result<String, String> {
    serde_json::to_string_pretty(v)
        .map(|s| s + "\n")
        .map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;
    use locotrackwear::coupling::{wheel_index, VehicleState, WheelRail};
    use locotrackwear::track::irregularity::Irregularity;
    use locotrackwear::track::rigid::Track;
    use locotrackwear::vehicle::{dof, BodyFrame, NBODY, NDOF};
    use std::f64::consts::PI;

    fn resources() -> PathBuf {
        crate::resources_dir()
    }

    fn default_pair() -> (Options, Pair) {
        let o = parse(&[]).unwrap();
        let pair = load_pair(&o, &resources()).unwrap();
        (o, pair)
    }

    /// The default pair with the paper's law (Zhai's `G`) on the lobes of the search.
    fn zhai_pair() -> (Options, Pair) {
        let o = parse(&["--normal-law".into(), "zhai".into()]).unwrap();
        let pair = load_pair(&o, &resources()).unwrap();
        (o, pair)
    }

    fn validation_poses() -> Vec<PoseSpec> {
        let f = crate::root().join("fmu_build/validation/contact_poses.csv");
        parse_poses(&fs::read_to_string(f).unwrap(), 110e3).unwrap()
    }

    /// The coupling of the simulation (rigid track, no irregularity, no contact damping) at
    /// wheelset 0 in `pose`, everything else at rest: the contacts of both wheels.
    fn coupling_contacts(
        pair: &Pair,
        pose: &WheelsetPose,
    ) -> [locotrackwear::coupling::WheelContact; 2] {
        let mut p = pair.params.clone();
        p.contact.normal_damping = 0.0;
        p.irregularity.enabled = false;
        let mut wr = WheelRail::new(&p, pair.geometry.clone(), pair.wheel.clone());
        let mut track = Track::new(&p.track, 0.0).unwrap();
        let irr = Irregularity::new(&p.irregularity, -100.0, 100.0).unwrap();
        let mut x = vec![0.0; NDOF];
        let v = vec![0.0; NDOF];
        let i0 = dof::wheelset(0);
        x[i0 + dof::Y] = pose.y;
        x[i0 + dof::Z] = pose.z;
        x[i0 + dof::ROLL] = pose.roll;
        x[i0 + dof::YAW] = pose.yaw;
        let vs = VehicleState {
            x: &x,
            v: &v,
            z_ref: &[0.0; 4],
            offsets: &[0.0; NBODY],
            frames: &[BodyFrame::default(); NBODY],
            s_centre: 0.0,
        };
        wr.forces(&p, &vs, &irr, &mut track, None, &mut None);
        [
            *wr.wheel(wheel_index(0, Side::Left)),
            *wr.wheel(wheel_index(0, Side::Right)),
        ]
    }

    /// The hand-over between the zones' contacts conserves the load: at every validation pose
    /// the pressure lobes sum to the contacts' normal forces, and with the lobe search (no
    /// zones) there are none.
    #[test]
    fn pressure_lobes_sum_to_the_contacts_load() {
        let (_, pair) = default_pair();
        let (_, zhai) = zhai_pair();
        for ps in validation_poses() {
            for side in Side::BOTH {
                let sol = press(&pair, side, &ps, None).unwrap();
                let ws = sol.pose(&ps);
                let lobes = pressure_lobes_at(&pair, side, &ws);
                let total: f64 = lobes.iter().map(|l| l.normal_N).sum();
                let contacts: f64 = sol.lobes.iter().map(|l| l.normal).sum();
                assert!(!lobes.is_empty(), "{}: no pressure lobe", ps.id);
                assert!(
                    (total / contacts - 1.0).abs() < 1e-9,
                    "{} {side:?}: lobes {total} N, contacts {contacts} N",
                    ps.id
                );
                assert!(pressure_lobes_at(&zhai, side, &ws).is_empty());
            }
        }
    }

    /// Same code path as the simulation: at the solved pose of every validation pose (and with
    /// roll and yaw added), the lobes, normal forces, ellipses and FASTSIM forces (at the
    /// coupling's own creepages) are bit for bit those of `coupling::WheelRail::forces`.
    #[test]
    fn normal_force_is_the_couplings_bit_for_bit() {
        let (_, pair) = default_pair();
        let mut fs = Fastsim::new(
            pair.params.contact.fastsim_nx as usize,
            pair.params.contact.fastsim_ny as usize,
        );
        let mut checked = 0;
        for (k, mut ps) in validation_poses().into_iter().enumerate() {
            if k % 2 == 1 {
                ps.roll = 1e-3;
                ps.yaw = -3e-3;
            }
            for side in Side::BOTH {
                let sol = press(&pair, side, &ps, None).unwrap();
                let pose = sol.pose(&ps);
                let wc = coupling_contacts(&pair, &pose)[side.index()];
                assert_eq!(wc.count, sol.lobes.len(), "{} {side:?}", ps.id);
                for (c, l) in wc.contacts[..wc.count].iter().zip(&sol.lobes) {
                    assert_eq!(c.point, l.point);
                    assert_eq!(c.normal.to_bits(), l.normal.to_bits(), "{}", ps.id);
                    assert_eq!(c.a.to_bits(), l.ellipse.a.to_bits());
                    assert_eq!(c.b.to_bits(), l.ellipse.b.to_bits());
                    let f = creep_forces(&pair.params, &mut fs, l, [c.xi_x, c.xi_y, c.phi]);
                    assert!(c.fx != 0.0 || c.fy != 0.0, "creepages at rest are not zero");
                    assert_eq!(
                        [f[0].to_bits(), f[1].to_bits(), f[2].to_bits()],
                        [c.fx.to_bits(), c.fy.to_bits(), c.mz.to_bits()]
                    );
                    checked += 1;
                }
            }
        }
        println!("lobes checked: {checked}");
        assert!(checked >= 28, "{checked}");
    }

    /// The prescribed load is met to 1e-6 relative; where the model's force jumps (a contact
    /// point switching inside a conformal zone) the jump must be bracketed to round-off.
    #[test]
    fn prescribed_load_is_met() {
        for (zhai, (_, pair)) in [(false, default_pair()), (true, zhai_pair())] {
            prescribed_load_is_met_with(zhai, &pair);
        }
    }

    fn prescribed_load_is_met_with(zhai: bool, pair: &Pair) {
        let (mut met, mut jumps) = (0, 0);
        for ps in validation_poses() {
            for side in Side::BOTH {
                let sol = press(pair, side, &ps, None).unwrap();
                let fz = vertical(&sol.lobes);
                assert_eq!(fz - ps.load, sol.residual);
                if (fz - ps.load).abs() <= 1e-6 * ps.load {
                    met += 1;
                } else {
                    assert!(sol.bracket <= 1e-15, "{} {side:?}: {fz}", ps.id);
                    assert!((fz - ps.load).abs() <= 1e-5 * ps.load);
                    jumps += 1;
                }
                if !zhai {
                    continue;
                }
                // the vertical force of the lobes, recomputed from Zhai's law
                let g = |r: f64| 3.86e-8 * r.powf(-0.115);
                let fz2: f64 = sol
                    .lobes
                    .iter()
                    .map(|l| {
                        (l.point.penetration / g(l.point.rolling_radius)).powf(1.5)
                            * l.point.angle.cos()
                    })
                    .sum();
                assert!((fz2 - fz).abs() <= 1e-12 * fz);
            }
        }
        println!("load met to 1e-6: {met} wheels, bracketed jumps: {jumps}");
        assert!(met >= 26, "{met}");
        // prescribed approach: the same state as the load solve at that approach
        let ps = &validation_poses()[3];
        let a = press(pair, Side::Left, ps, None).unwrap();
        let b = press(pair, Side::Left, ps, Some(a.approach)).unwrap();
        assert_eq!(a.lobes, b.lobes);
    }

    /// Centred wheelset: left and right the same; a shift y on the left wheel is the shift -y
    /// on the right wheel (mirror symmetry of the pair).
    #[test]
    fn centred_wheelset_is_symmetric() {
        for (zhai, (_, pair)) in [(false, default_pair()), (true, zhai_pair())] {
            centred_wheelset_is_symmetric_with(zhai, &pair);
        }
    }

    fn centred_wheelset_is_symmetric_with(zhai: bool, pair: &Pair) {
        let c110 = validation_poses()
            .into_iter()
            .find(|p| p.id == "c110")
            .unwrap();
        let l = press(pair, Side::Left, &c110, None).unwrap();
        let r = press(pair, Side::Right, &c110, None).unwrap();
        // the lobe search: two tread lobes; the Kik-Piotrowski zones: the tread's contact and
        // the conformal band's (which hands nearly all its load to the tread's)
        assert_eq!(l.lobes.len(), 2, "tread lobes");
        if !zhai {
            assert!(l.lobes[1].normal < 0.1 * l.lobes[0].normal, "{:?}", l.lobes);
        }
        assert_eq!(l.lobes.len(), r.lobes.len());
        let close = |a: f64, b: f64, tol: f64| (a - b).abs() <= tol;
        assert!(close(l.approach, r.approach, 1e-12));
        for (a, b) in l.lobes.iter().zip(&r.lobes) {
            assert!(close(a.normal, b.normal, 1e-6 * a.normal));
            assert!(close(a.point.s_wheel, b.point.s_wheel, 1e-9));
            assert!(close(a.point.s_rail, b.point.s_rail, 1e-9));
            assert!(close(a.point.angle, b.point.angle, 1e-9));
            assert!(close(a.point.y, -b.point.y, 1e-9));
            assert!(close(a.ellipse.a, b.ellipse.a, 1e-9));
            assert!(close(a.ellipse.b, b.ellipse.b, 1e-9));
        }
        let y5 = validation_poses()
            .into_iter()
            .find(|p| p.id == "y5.1")
            .unwrap();
        let m = PoseSpec {
            y: -y5.y,
            ..y5.clone()
        };
        let l = press(pair, Side::Left, &y5, None).unwrap();
        let r = press(pair, Side::Right, &m, None).unwrap();
        assert!(!l.lobes.is_empty(), "tread and flange root");
        assert_eq!(l.lobes.len(), r.lobes.len());
        assert!(close(l.approach, r.approach, 1e-12));
        for (a, b) in l.lobes.iter().zip(&r.lobes) {
            assert!(close(a.normal, b.normal, 1e-6 * a.normal));
            assert!(close(a.point.s_wheel, b.point.s_wheel, 1e-9));
        }
    }

    /// K(e), E(e) by composite Simpson quadrature (independent of the library's AGM).
    fn ke_quad(m: f64) -> (f64, f64) {
        let n = 20000;
        let h = (PI / 2.0) / n as f64;
        let (mut k, mut e) = (0.0, 0.0);
        for i in 0..=n {
            let th = i as f64 * h;
            let w = if i == 0 || i == n {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            let d = (1.0 - m * th.sin().powi(2)).sqrt();
            k += w / d;
            e += w * d;
        }
        (k * h / 3.0, e * h / 3.0)
    }

    /// Single-lobe contacts (3 and 6 mm shifts, the right wheels of the flange poses): the
    /// reported ellipse satisfies Hertz's equations (Johnson ch. 4) with the lobe's own
    /// curvatures, K and E by quadrature; the peak pressure is 3N/(2 pi a b), checked as the
    /// pressure p0 sqrt(1 - x^2/a^2 - y^2/b^2) integrating to N (midpoint rule).
    #[test]
    fn single_lobe_matches_hertz() {
        let (o0, pair) = zhai_pair();
        let p = &pair.params.contact;
        let e_star = p.e / (2.0 * (1.0 - p.nu * p.nu));
        let o = Options {
            poses: validation_poses(),
            ..o0
        };
        let r = evaluate(&pair, &o).unwrap();
        let mut checked = 0;
        for (ps, pj) in o.poses.iter().zip(&r.poses) {
            for side in Side::BOTH {
                let sol = press(&pair, side, ps, None).unwrap();
                if sol.lobes.len() != 1 {
                    continue;
                }
                let l = sol.lobes[0];
                let ca = 0.5 * l.point.curv_wheel_long;
                let cb = 0.5 * (l.point.curv_wheel_lat + l.point.curv_rail_lat);
                let (a1, b1) = (ca.min(cb), ca.max(cb));
                if b1 / a1 >= hertz::MAX_CURVATURE_RATIO || a1 <= 0.0 {
                    continue; // clamped: Hertz does not apply
                }
                let (major, minor) = if ca <= cb {
                    (l.ellipse.a, l.ellipse.b)
                } else {
                    (l.ellipse.b, l.ellipse.a)
                };
                let k = minor / major;
                let m = 1.0 - k * k;
                let (kk, ee) = ke_quad(m);
                let ratio = (ee / (k * k) - kk) / (kk - ee);
                assert!((ratio - b1 / a1).abs() < 1e-6 * b1 / a1, "{}", ps.id);
                let c3 = 3.0 * l.normal * (kk - ee) / (2.0 * PI * e_star * m * a1);
                assert!((c3.cbrt() - major).abs() < 1e-6 * major);
                let lj = &pj.wheels[side.index()].lobes[0];
                let p0 = lj.peak_pressure_Pa;
                let n = 400;
                let mut force = 0.0;
                for i in 0..n {
                    for j in 0..n {
                        let x = -1.0 + (i as f64 + 0.5) * 2.0 / n as f64;
                        let y = -1.0 + (j as f64 + 0.5) * 2.0 / n as f64;
                        let q = 1.0 - x * x - y * y;
                        if q > 0.0 {
                            force +=
                                p0 * q.sqrt() * l.ellipse.a * l.ellipse.b * 4.0 / (n * n) as f64;
                        }
                    }
                }
                assert!(
                    (force - l.normal).abs() < 1e-4 * l.normal,
                    "{force} {}",
                    l.normal
                );
                assert_eq!(lj.area_m2, PI * l.ellipse.a * l.ellipse.b);
                checked += 1;
            }
        }
        assert!(checked >= 10, "{checked}");
    }

    /// The sweep: its no-roll column is `conicity::rolling_radius_difference` bit for bit; at
    /// every row both wheels of the rolled wheelset touch their rails (library `min_gap`), the
    /// reported rolling radii are r0 + r(s_w), and the table is odd in y.
    #[test]
    fn sweep_agrees_with_conicity_and_touches() {
        let (_, pair) = default_pair();
        let s = sweep(&pair, [-8e-3, 8e-3, 0.2e-3], &[2e-3, 3e-3]).unwrap();
        assert_eq!(s.rows.len(), 81);
        for r in &s.rows {
            let d0 = rolling_radius_difference(&pair.geometry, &pair.wheel, &pair.wheel, r.y_m);
            assert_eq!(d0.to_bits(), r.delta_r_noroll_m.to_bits());
            let ws = WheelsetPose {
                y: r.y_m,
                z: r.z_m,
                roll: r.roll_rad,
                yaw: 0.0,
            };
            for side in Side::BOTH {
                let g = pair
                    .geometry
                    .min_gap(side, &pair.wheel, &ws, &RailPose::default());
                assert!(g.abs() < 1e-9, "y {} {side:?}: gap {g}", r.y_m);
            }
            let r0 = pair.geometry.nominal_radius();
            assert!(
                (r.rolling_radius_left_m - r0 - pair.wheel.height(r.s_wheel_left_m)).abs() < 1e-12
            );
            assert!(
                (r.delta_r_m - (r.rolling_radius_left_m - r.rolling_radius_right_m)).abs() < 1e-15
            );
        }
        let n = s.rows.len();
        for i in 0..n {
            let (a, b) = (&s.rows[i], &s.rows[n - 1 - i]);
            assert!((a.y_m + b.y_m).abs() < 1e-12);
            assert!((a.delta_r_m + b.delta_r_m).abs() < 1e-9, "y {}", a.y_m);
            assert!((a.roll_rad + b.roll_rad).abs() < 1e-9);
        }
        // without roll, the conicity is that of the project's own Delta r table
        let ys: Vec<f64> = s.rows.iter().map(|r| r.y_m).collect();
        let dr: Vec<f64> = s.rows.iter().map(|r| r.delta_r_noroll_m).collect();
        assert_eq!(
            s.conicity[1].tan_gamma_e_noroll,
            Some(equivalent_conicity(&ys, &dr, 3e-3))
        );
    }

    #[test]
    fn options_and_poses_file() {
        let ps = parse_poses(
            "# c\nid,y_mm,roll_mrad,yaw_mrad,load_kN\n\na,1.5,0.5,,\nb,-2,0,1,80 # x\n",
            110e3,
        )
        .unwrap();
        assert_eq!(ps.len(), 2);
        assert_eq!(
            (ps[0].y, ps[0].roll, ps[0].yaw, ps[0].load),
            (1.5e-3, 0.5e-3, 0.0, 110e3)
        );
        assert_eq!((ps[1].yaw, ps[1].load), (1e-3, 80e3));
        assert!(parse_poses("id,y\n", 1.0).is_err());
        assert!(parse_poses("id,y_mm,roll_mrad,yaw_mrad,load_kN\na,nan,0,0,1\n", 1.0).is_err());
        assert!(parse_poses("id,y_mm,roll_mrad,yaw_mrad,load_kN\na,0,0,0,-1\n", 1.0).is_err());
        let a = |v: &[&str]| parse(&v.iter().map(|s| s.to_string()).collect::<Vec<_>>());
        let o = a(&[
            "--y-mm",
            "1,2",
            "--inclination",
            "1:20",
            "--creep",
            "0.001,0,0",
        ])
        .unwrap();
        assert_eq!(o.poses.len(), 2);
        assert_eq!(o.poses[1].y, 2e-3);
        assert_eq!(o.inclination, 0.05);
        assert!(a(&["--y-mm", "NaN"]).is_err());
        assert!(a(&["--creep", "1,2"]).is_err());
        assert!(a(&["--bogus", "1"]).is_err());
        assert!(resolve_profile("S1002", "wheel", &resources()).is_ok());
        assert!(resolve_profile("UIC60", "rail", &resources()).is_ok());
        assert!(resolve_profile("XYZ", "wheel", &resources()).is_err());
        assert!((default_wheel_load(&Params::default()) - 110.28e3).abs() < 10.0);
    }
}
