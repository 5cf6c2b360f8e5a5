//! `fmu_build`: packager and native runner of the LocoTrackWear FMU.
//!
//! Subcommands (run from anywhere inside the workspace; paths are relative to the workspace
//! root, target directory = `$CARGO_TARGET_DIR` or `<root>/target`):
//! - `xml`: writes `modelDescription/modelDescription.xml`, generated from the variable table;
//! - `fmu`: `cargo build --profile fmu-release --lib` of the root crate (LTO, stripped),
//!   regenerates the checked-in XML, and zips
//!   `target/fmu/LocoTrackWear.fmu` with `modelDescription.xml`,
//!   `binaries/linux64/LocoTrackWear.so` (copied from `target/fmu-release/liblocotrackwear.so`),
//!   `resources/` (copied from `fmu_build/resources/`) and `documentation/index.html`
//!   (generated from `docs/*.md` and the variable table, with the figures the pages show, see
//!   [`documentation`]); the zip is deterministic (fixed time stamps, sorted entries);
//! - `doc [--docs DIR] [--out DIR]`: writes the FMU's `documentation/` (index.html and the
//!   figures it shows) to DIR (default `target/fmu/documentation/`) from the pages in `--docs`
//!   (default `docs/`), to preview it without packaging (other files in DIR are left alone);
//! - `run [--fmu PATH] [--stop-time T] [--step H] [--every N] [--out CSV]`: unpacks the FMU to
//!   `target/fmu/LocoTrackWear/`, loads the packaged `.so` with `dlopen`, runs the default case
//!   through the FMI 2.0 C ABI (instantiate, setup, init, `fmi2DoStep` with step H until T) and
//!   writes every output every N steps to the CSV (default `results/default_run.csv`, full
//!   default stop time = layout length / speed, H = 0.001 s, N = 10).

mod accuracy;
mod cases;
mod documentation;
mod study;

use locotrackwear::fmi2::types::*;
use locotrackwear::model_description;
use locotrackwear::variables::{self, Causality, VarType};
use std::ffi::{c_char, c_void, CStr, CString};
use std::fs;
use std::io::{BufWriter, Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

const USAGE: &str = "usage: fmu_build <xml | fmu | doc [--docs DIR] [--out DIR] | run [--fmu PATH] [--stop-time T] [--step H] [--every N] [--out CSV] | study [--stop-time T] [--rigid] [--fixed] [--mileage-factor F] [--out DIR] | cases [--list] [--only ID,...] [--length-scale F] [--out DIR]>";

/// The profile directory shipped in the FMU's resources.
fn resources_dir() -> PathBuf {
    root().join("fmu_build").join("resources")
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("fmu_build lives inside the workspace")
        .to_path_buf()
}

fn target_dir() -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(d) if !d.is_empty() => {
            let p = PathBuf::from(d);
            if p.is_absolute() {
                p
            } else {
                root().join(p)
            }
        }
        _ => root().join("target"),
    }
}

fn fmu_path() -> PathBuf {
    target_dir().join("fmu").join("LocoTrackWear.fmu")
}

fn write_xml() -> Result<String, String> {
    let xml = model_description::generate()?;
    let dir = root().join("modelDescription");
    fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let path = dir.join("modelDescription.xml");
    let old = fs::read_to_string(&path).unwrap_or_default();
    if old != xml {
        fs::write(&path, &xml).map_err(|e| format!("{}: {e}", path.display()))?;
        eprintln!("fmu_build: wrote {}", path.display());
    }
    Ok(xml)
}

fn collect_files(dir: &Path, rel: &str, out: &mut Vec<(String, PathBuf)>) -> Result<(), String> {
    if !dir.exists() {
        return Ok(());
    }
    let mut entries: Vec<_> = fs::read_dir(dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(|e| e.ok())
        .collect();
    entries.sort_by_key(|e| e.file_name());
    for e in entries {
        let name = e.file_name().to_string_lossy().to_string();
        let p = e.path();
        let r = format!("{rel}{name}");
        if p.is_dir() {
            collect_files(&p, &format!("{r}/"), out)?;
        } else {
            out.push((r, p));
        }
    }
    Ok(())
}

/// Cargo profile of the packaged library (`Cargo.toml`: release + LTO, stripped).
const FMU_PROFILE: &str = "fmu-release";

/// The commit time of the sources as `YYYY-MM-DDThh:mm:ssZ` (the packaged XML's
/// `generationDateAndTime`), or `None` outside a git checkout.
fn commit_time() -> Option<String> {
    let out = Command::new("git")
        .current_dir(root())
        .env("TZ", "UTC")
        .args([
            "log",
            "-1",
            "--format=%cd",
            "--date=format-local:%Y-%m-%dT%H:%M:%SZ",
        ])
        .output()
        .ok()?;
    let s = String::from_utf8(out.stdout).ok()?.trim().to_string();
    (out.status.success() && !s.is_empty()).then_some(s)
}

fn build_fmu() -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(&cargo)
        .current_dir(root())
        .args([
            "build",
            "--profile",
            FMU_PROFILE,
            "--lib",
            "-p",
            "locotrackwear",
        ])
        .status()
        .map_err(|e| format!("cannot run {cargo}: {e}"))?;
    if !status.success() {
        return Err(format!(
            "cargo build --profile {FMU_PROFILE} --lib failed: {status}"
        ));
    }
    let so = target_dir().join(FMU_PROFILE).join("liblocotrackwear.so");
    let so_bytes = fs::read(&so).map_err(|e| format!("{}: {e}", so.display()))?;
    write_xml()?;
    let date = commit_time();
    if date.is_none() {
        eprintln!(
            "fmu_build: not a git checkout, modelDescription.xml without generationDateAndTime"
        );
    }
    let xml = model_description::generate_at(date.as_deref())?;

    let res_dir = root().join("fmu_build").join("resources");
    let mut resources = Vec::new();
    collect_files(&res_dir, "resources/", &mut resources)?;
    let doc = documentation::build(&root().join("docs"))?;

    let out = fmu_path();
    write_archive(&out, &xml, &so_bytes, &resources, &doc)?;
    eprintln!(
        "fmu_build: wrote {} ({} resource files; documentation/index.html from {} docs pages, {} figures)",
        out.display(),
        resources.len(),
        doc.pages.len(),
        doc.files.len()
    );
    Ok(out)
}

/// Writes the .fmu zip: `modelDescription.xml`, the binary, `resources/` and
/// `documentation/` (`index.html` and the figures it shows). Deterministic: fixed time stamps,
/// entries in a fixed order.
fn write_archive(
    out: &Path,
    xml: &str,
    so_bytes: &[u8],
    resources: &[(String, PathBuf)],
    doc: &documentation::Documentation,
) -> Result<(), String> {
    if let Some(dir) = out.parent() {
        fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    let file = fs::File::create(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default())
        .unix_permissions(0o644);
    let zerr = |e: zip::result::ZipError| format!("zip: {e}");
    zip.start_file("modelDescription.xml", opts).map_err(zerr)?;
    zip.write_all(xml.as_bytes()).map_err(|e| e.to_string())?;
    // directories: the fixed ones, then every folder that holds a documentation file
    let mut dirs: Vec<String> = [
        "binaries/",
        "binaries/linux64/",
        "resources/",
        "documentation/",
    ]
    .map(String::from)
    .to_vec();
    for (name, _) in &doc.files {
        let mut d = name.as_str();
        let mut sub = Vec::new();
        while let Some(i) = d.rfind('/') {
            d = &d[..i];
            if d == "documentation" {
                break;
            }
            sub.push(format!("{d}/"));
        }
        for s in sub.into_iter().rev() {
            if !dirs.contains(&s) {
                dirs.push(s);
            }
        }
    }
    for d in &dirs {
        zip.add_directory(d.as_str(), opts).map_err(zerr)?;
    }
    zip.start_file(
        "binaries/linux64/LocoTrackWear.so",
        opts.unix_permissions(0o755),
    )
    .map_err(zerr)?;
    zip.write_all(so_bytes).map_err(|e| e.to_string())?;
    let mut add_file = |name: &str, path: &Path| -> Result<(), String> {
        let bytes = fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
        zip.start_file(name, opts).map_err(zerr)?;
        zip.write_all(&bytes).map_err(|e| e.to_string())
    };
    for (name, path) in resources {
        add_file(name, path)?;
    }
    for (name, path) in &doc.files {
        add_file(name, path)?;
    }
    zip.start_file("documentation/index.html", opts)
        .map_err(zerr)?;
    zip.write_all(doc.index_html.as_bytes())
        .map_err(|e| e.to_string())?;
    zip.finish().map_err(zerr)?;
    Ok(())
}

/// `fmu_build doc`: the FMU's `documentation/` folder written to disk.
fn write_documentation(args: &[String]) -> Result<(), String> {
    let mut docs = root().join("docs");
    let mut out = target_dir().join("fmu").join("documentation");
    let mut i = 0;
    while i < args.len() {
        match args[i].as_str() {
            "--docs" => docs = PathBuf::from(option_value(args, i)?),
            "--out" => out = PathBuf::from(option_value(args, i)?),
            a => return Err(format!("unknown option {a}\n{USAGE}")),
        }
        i += 2;
    }
    let doc = documentation::build(&docs)?;
    // writes (over) index.html and the figures; nothing else in DIR is touched
    let index = out.join("index.html");
    fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    fs::write(&index, &doc.index_html).map_err(|e| format!("{}: {e}", index.display()))?;
    for (name, path) in &doc.files {
        let rel = name.strip_prefix("documentation/").unwrap_or(name);
        let dest = out.join(rel);
        fs::create_dir_all(dest.parent().unwrap()).map_err(|e| e.to_string())?;
        fs::copy(path, &dest)
            .map_err(|e| format!("{} -> {}: {e}", path.display(), dest.display()))?;
    }
    eprintln!(
        "fmu_build: wrote {} ({} pages, {} figures)",
        index.display(),
        doc.pages.len(),
        doc.files.len()
    );
    Ok(())
}

/// Logger passed to the FMU. FMI declares the logger variadic; the FMU calls it with a
/// pre-formatted, printf-escaped message as the format string and NO variadic arguments, so
/// this non-variadic function reads only the fixed arguments (documented ABI use).
extern "C" fn logger(
    _env: *mut c_void,
    name: *const c_char,
    status: Fmi2Status,
    category: *const c_char,
    message: *const c_char,
) {
    let s = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            // SAFETY: the FMU passes NUL-terminated strings.
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    eprintln!(
        "[{}] {} {}: {}",
        s(name),
        status,
        s(category),
        s(message).replace("%%", "%")
    );
}

struct Lib {
    handle: *mut c_void,
}

impl Lib {
    fn open(path: &Path) -> Result<Self, String> {
        let c = CString::new(path.to_string_lossy().as_bytes()).map_err(|e| e.to_string())?;
        // SAFETY: dlopen with a valid path string.
        let handle = unsafe { libc::dlopen(c.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        if handle.is_null() {
            // SAFETY: dlerror returns a static string or NULL.
            let e = unsafe { libc::dlerror() };
            let msg = if e.is_null() {
                "unknown".into()
            } else {
                unsafe { CStr::from_ptr(e) }.to_string_lossy().into_owned()
            };
            return Err(format!("dlopen {}: {msg}", path.display()));
        }
        Ok(Self { handle })
    }

    fn sym(&self, name: &str) -> Result<*mut c_void, String> {
        let c = CString::new(name).unwrap();
        // SAFETY: valid handle and name.
        let p = unsafe { libc::dlsym(self.handle, c.as_ptr()) };
        if p.is_null() {
            Err(format!("symbol {name} not found"))
        } else {
            Ok(p)
        }
    }
}

impl Drop for Lib {
    fn drop(&mut self) {
        // SAFETY: handle from dlopen.
        unsafe { libc::dlclose(self.handle) };
    }
}

macro_rules! sym {
    ($lib:expr, $name:literal, $ty:ty) => {{
        let p = $lib.sym($name)?;
        // SAFETY: the symbol has the FMI 2.0 signature `$ty`.
        unsafe { std::mem::transmute::<*mut c_void, $ty>(p) }
    }};
}

type InstantiateFn = unsafe extern "C" fn(
    Fmi2String,
    Fmi2Type,
    Fmi2String,
    Fmi2String,
    *const Fmi2CallbackFunctions,
    Fmi2Boolean,
    Fmi2Boolean,
) -> Fmi2Component;
type SetupFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2Boolean, f64, f64, Fmi2Boolean, f64) -> Fmi2Status;
type CompFn = unsafe extern "C" fn(Fmi2Component) -> Fmi2Status;
type FreeFn = unsafe extern "C" fn(Fmi2Component);
type DoStepFn = unsafe extern "C" fn(Fmi2Component, f64, f64, Fmi2Boolean) -> Fmi2Status;
type GetRealFn = unsafe extern "C" fn(Fmi2Component, *const u32, usize, *mut f64) -> Fmi2Status;
type GetIntFn = unsafe extern "C" fn(Fmi2Component, *const u32, usize, *mut i32) -> Fmi2Status;

/// The value following option `args[i]` (subcommand option parsing).
pub(crate) fn option_value(args: &[String], i: usize) -> Result<&String, String> {
    args.get(i + 1)
        .ok_or_else(|| format!("{} needs a value", args[i]))
}

struct RunOpts {
    fmu: PathBuf,
    stop_time: f64,
    step: f64,
    every: u64,
    out: PathBuf,
}

fn parse_run_opts(args: &[String]) -> Result<RunOpts, String> {
    let mut o = RunOpts {
        fmu: fmu_path(),
        stop_time: model_description::default_stop_time(),
        step: model_description::DEFAULT_STEP_SIZE,
        every: 10,
        out: root().join("results").join("default_run.csv"),
    };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut val = || it.next().ok_or(format!("{a} needs a value"));
        let num = |s: &String| s.parse::<f64>().map_err(|e| format!("{a} {s}: {e}"));
        match a.as_str() {
            "--fmu" => o.fmu = PathBuf::from(val()?),
            "--stop-time" => o.stop_time = num(val()?)?,
            "--step" => o.step = num(val()?)?,
            "--every" => o.every = val()?.parse().map_err(|e| format!("--every: {e}"))?,
            "--out" => o.out = PathBuf::from(val()?),
            _ => return Err(format!("unknown option {a}\n{USAGE}")),
        }
    }
    if !(o.stop_time > 0.0 && o.stop_time.is_finite() && o.step > 0.0 && o.every > 0) {
        return Err("--stop-time and --step must be > 0, --every >= 1".into());
    }
    Ok(o)
}

fn unpack(fmu: &Path, dir: &Path) -> Result<(), String> {
    let f = fs::File::open(fmu).map_err(|e| format!("{}: {e} (run `make fmu`)", fmu.display()))?;
    let mut z = zip::ZipArchive::new(f).map_err(|e| format!("{}: {e}", fmu.display()))?;
    if dir.exists() {
        fs::remove_dir_all(dir).map_err(|e| e.to_string())?;
    }
    for i in 0..z.len() {
        let mut e = z.by_index(i).map_err(|e| e.to_string())?;
        let Some(rel) = e.enclosed_name() else {
            return Err(format!("unsafe path in FMU: {}", e.name()));
        };
        let p = dir.join(rel);
        if e.is_dir() {
            fs::create_dir_all(&p).map_err(|e| e.to_string())?;
        } else {
            fs::create_dir_all(p.parent().unwrap()).map_err(|e| e.to_string())?;
            let mut buf = Vec::new();
            e.read_to_end(&mut buf).map_err(|e| e.to_string())?;
            fs::write(&p, buf).map_err(|e| e.to_string())?;
        }
    }
    Ok(())
}

fn file_uri(p: &Path) -> String {
    let mut s = String::from("file://");
    for b in p.to_string_lossy().bytes() {
        if b.is_ascii_alphanumeric() || b"/-_.~".contains(&b) {
            s.push(b as char);
        } else {
            s.push_str(&format!("%{b:02X}"));
        }
    }
    s
}

fn run(args: &[String]) -> Result<(), String> {
    let o = parse_run_opts(args)?;
    let dir = target_dir().join("fmu").join("LocoTrackWear");
    unpack(&o.fmu, &dir)?;
    let lib = Lib::open(&dir.join("binaries/linux64/LocoTrackWear.so"))?;
    let instantiate = sym!(lib, "fmi2Instantiate", InstantiateFn);
    let setup = sym!(lib, "fmi2SetupExperiment", SetupFn);
    let enter = sym!(lib, "fmi2EnterInitializationMode", CompFn);
    let exit = sym!(lib, "fmi2ExitInitializationMode", CompFn);
    let terminate = sym!(lib, "fmi2Terminate", CompFn);
    let free = sym!(lib, "fmi2FreeInstance", FreeFn);
    let do_step = sym!(lib, "fmi2DoStep", DoStepFn);
    let get_real = sym!(lib, "fmi2GetReal", GetRealFn);
    let get_int = sym!(lib, "fmi2GetInteger", GetIntFn);

    let outputs: Vec<_> = variables::table()
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    let real_vr: Vec<u32> = outputs
        .iter()
        .filter(|v| v.var_type == VarType::Real)
        .map(|v| v.value_reference)
        .collect();
    let int_vr: Vec<u32> = outputs
        .iter()
        .filter(|v| v.var_type == VarType::Integer)
        .map(|v| v.value_reference)
        .collect();

    let callbacks = Fmi2CallbackFunctions {
        // SAFETY: see `logger`: called with no variadic arguments.
        logger: Some(unsafe {
            std::mem::transmute::<
                extern "C" fn(*mut c_void, *const c_char, Fmi2Status, *const c_char, *const c_char),
                Fmi2CallbackLogger,
            >(logger)
        }),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    };
    let name = CString::new("fmu_build_run").unwrap();
    let guid = CString::new(variables::guid()).unwrap();
    let uri = CString::new(file_uri(&dir.join("resources"))).unwrap();
    let check = |s: Fmi2Status, what: &str| {
        if s == FMI2_OK {
            Ok(())
        } else {
            Err(format!("{what} returned status {s}"))
        }
    };
    // SAFETY: FMI 2.0 calls with valid arguments on the loaded library.
    unsafe {
        let c = instantiate(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            uri.as_ptr(),
            &callbacks,
            FMI2_FALSE,
            FMI2_FALSE,
        );
        if c.is_null() {
            return Err("fmi2Instantiate failed".into());
        }
        let result = (|| -> Result<(), String> {
            check(
                setup(c, FMI2_FALSE, 0.0, 0.0, FMI2_TRUE, o.stop_time),
                "fmi2SetupExperiment",
            )?;
            check(enter(c), "fmi2EnterInitializationMode")?;
            check(exit(c), "fmi2ExitInitializationMode")?;
            if let Some(p) = o.out.parent() {
                fs::create_dir_all(p).map_err(|e| e.to_string())?;
            }
            let f = fs::File::create(&o.out).map_err(|e| format!("{}: {e}", o.out.display()))?;
            let mut w = BufWriter::new(f);
            let mut header = String::from("time");
            for v in outputs.iter().filter(|v| v.var_type == VarType::Real) {
                header.push(',');
                header.push_str(&v.name);
            }
            for v in outputs.iter().filter(|v| v.var_type == VarType::Integer) {
                header.push(',');
                header.push_str(&v.name);
            }
            writeln!(w, "{header}").map_err(|e| e.to_string())?;
            let mut rv = vec![0.0; real_vr.len()];
            let mut iv = vec![0i32; int_vr.len()];
            let n_steps = (o.stop_time / o.step * (1.0 - 1e-12)).ceil() as u64;
            let wall = std::time::Instant::now();
            for k in 0..=n_steps {
                let t = (k as f64 * o.step).min(o.stop_time);
                if k % o.every == 0 || k == n_steps {
                    check(
                        get_real(c, real_vr.as_ptr(), real_vr.len(), rv.as_mut_ptr()),
                        "fmi2GetReal",
                    )?;
                    check(
                        get_int(c, int_vr.as_ptr(), int_vr.len(), iv.as_mut_ptr()),
                        "fmi2GetInteger",
                    )?;
                    let mut line = format!("{t:.6}");
                    for x in &rv {
                        line.push_str(&format!(",{x:e}"));
                    }
                    for x in &iv {
                        line.push_str(&format!(",{x}"));
                    }
                    writeln!(w, "{line}").map_err(|e| e.to_string())?;
                }
                if k == n_steps {
                    break;
                }
                let h = ((k + 1) as f64 * o.step).min(o.stop_time) - t;
                check(
                    do_step(c, t, h, FMI2_TRUE),
                    &format!("fmi2DoStep at t = {t}"),
                )?;
            }
            w.flush().map_err(|e| e.to_string())?;
            let el = wall.elapsed().as_secs_f64();
            eprintln!(
                "fmu_build: simulated {:.3} s in {el:.2} s wall ({:.2}x real time); wrote {}",
                o.stop_time,
                o.stop_time / el.max(1e-9),
                o.out.display()
            );
            check(terminate(c), "fmi2Terminate")
        })();
        free(c);
        result
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let r = match args.first().map(String::as_str) {
        Some("xml") => write_xml().map(|_| ()),
        Some("fmu") => build_fmu().map(|_| ()),
        Some("doc") => write_documentation(&args[1..]),
        Some("run") => run(&args[1..]),
        Some("study") => study::study(&args[1..], &resources_dir()),
        Some("cases") => cases::cases(&args[1..], &resources_dir()),
        Some("accuracy") => accuracy::accuracy(&args[1..], &resources_dir()),
        _ => Err(USAGE.to_string()),
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmu_build: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_uri_round_trips_through_the_fmu_parser() {
        let p = Path::new("/tmp/a b/c%d/r\u{e9}s");
        let uri = file_uri(p);
        assert_eq!(uri, "file:///tmp/a%20b/c%25d/r%C3%A9s");
        let back = locotrackwear::fmi2::parse_resource_uri(&uri).unwrap();
        assert_eq!(back, p);
    }

    /// The archive carries `documentation/index.html` (the generated page, with the variable
    /// table) and every file the page links to, beside the model description and resources.
    #[test]
    fn archive_carries_the_documentation_and_its_figures() {
        let dir = std::env::temp_dir().join(format!("fmu_build-archive-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        let docs = dir.join("docs");
        fs::create_dir_all(docs.join("figures")).unwrap();
        fs::write(docs.join("figures/f.png"), b"\x89PNG figure").unwrap();
        fs::write(docs.join("track.md"), "# Track\n\n![f](figures/f.png)\n").unwrap();
        let doc = documentation::build(&docs).unwrap();
        let mut resources = Vec::new();
        collect_files(&resources_dir(), "resources/", &mut resources).unwrap();
        let out = dir.join("t.fmu");
        write_archive(&out, "<xml/>", b"ELF", &resources, &doc).unwrap();

        let mut z = zip::ZipArchive::new(fs::File::open(&out).unwrap()).unwrap();
        let mut read = |name: &str| {
            let mut e = z
                .by_name(name)
                .unwrap_or_else(|_| panic!("{name} not in the FMU"));
            let mut b = Vec::new();
            e.read_to_end(&mut b).unwrap();
            b
        };
        let index = String::from_utf8(read("documentation/index.html")).unwrap();
        assert_eq!(index, doc.index_html);
        assert!(index.contains("src=\"figures/f.png\""));
        assert_eq!(read("documentation/figures/f.png"), b"\x89PNG figure");
        assert_eq!(read("modelDescription.xml"), b"<xml/>");
        assert_eq!(read("binaries/linux64/LocoTrackWear.so"), b"ELF");
        for (name, path) in &resources {
            assert_eq!(read(name), fs::read(path).unwrap(), "{name}");
        }
        let names: Vec<String> = z.file_names().map(String::from).collect();
        assert!(
            names.contains(&"documentation/figures/".to_string()),
            "{names:?}"
        );
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn doc_subcommand_writes_the_documentation_folder() {
        let dir = std::env::temp_dir().join(format!("fmu_build-docsub-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        let docs = dir.join("docs");
        fs::create_dir_all(docs.join("figures")).unwrap();
        fs::write(docs.join("figures/g.png"), b"png").unwrap();
        fs::write(docs.join("wear.md"), "# Wear\n\n![g](figures/g.png)\n").unwrap();
        let out = dir.join("out");
        fs::create_dir_all(&out).unwrap();
        fs::write(out.join("stale.html"), "old").unwrap();
        let args: Vec<String> = [
            "--docs",
            docs.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]
        .map(String::from)
        .to_vec();
        write_documentation(&args).unwrap();
        let index = fs::read_to_string(out.join("index.html")).unwrap();
        assert!(index.contains("id=\"page-wear\"") && index.contains("src=\"figures/g.png\""));
        assert_eq!(fs::read(out.join("figures/g.png")).unwrap(), b"png");
        assert_eq!(fs::read_to_string(out.join("stale.html")).unwrap(), "old");
        assert!(write_documentation(&["--bogus".to_string()]).is_err());
        assert!(write_documentation(&["--out".to_string()]).is_err());
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn run_options_default_to_the_full_default_case() {
        let o = parse_run_opts(&[]).unwrap();
        assert!((o.stop_time - 65.4).abs() < 1e-9);
        assert_eq!(o.step, 0.001);
        let o = parse_run_opts(&[
            "--stop-time".into(),
            "2".into(),
            "--every".into(),
            "5".into(),
        ])
        .unwrap();
        assert_eq!((o.stop_time, o.every), (2.0, 5));
        assert!(parse_run_opts(&["--step".into(), "-1".into()]).is_err());
        assert!(parse_run_opts(&["--bogus".into()]).is_err());
    }
}
