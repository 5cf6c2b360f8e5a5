//! `fmu_build`: packager and native runner of the LocoTrackWear FMU.
//!
//! Subcommands (run from anywhere inside the workspace; paths are relative to the workspace
//! root, target directory = `$CARGO_TARGET_DIR` or `<root>/target`):
//! - `xml`: writes `modelDescription/modelDescription.xml`, generated from the variable table;
//! - `fmu`: `cargo build --profile fmu-release --lib` of the root crate (LTO, stripped),
//!   regenerates the checked-in XML, and zips
//!   `target/fmu/LocoTrackWear.fmu` with `modelDescription.xml`,
//!   `binaries/linux64/LocoTrackWear.so` (the glibc-2.17 build of [`cross`], else the host
//!   build `target/fmu-release/liblocotrackwear.so`), the other platforms of [`cross`],
//!   `resources/` (copied from `fmu_build/resources/`) and `documentation/index.html`
//!   (generated from `docs/*.md` and the variable table, with the figures the pages show, see
//!   [`documentation`]); the zip is deterministic (fixed time stamps, sorted entries);
//! - `doc [--docs DIR] [--out DIR]`: writes the FMU's `documentation/` (index.html and the
//!   figures it shows) to DIR (default `target/fmu/documentation/`) from the pages in `--docs`
//!   (default `docs/`), to preview it without packaging (other files in DIR are left alone);
//! - `run ...`: unpacks the FMU, loads the packaged `.so` with `dlopen` and runs a case
//!   through the FMI 2.0 C ABI with `--set NAME=VALUE` parameters, a progress display, a
//!   summary table and a results folder (default `results/default_run/`), see [`run`];
//! - `study`, `cases`, `accuracy`: runs through the plain Rust `Simulation` API, see
//!   [`study`], [`cases`], [`accuracy`];
//! - `contact ...`: the FMU's wheel/rail contact model for one profile pair at given wheelset
//!   poses (prescribed load or approach) and the rigid-wheelset contact-geometry sweep, see
//!   [`contact_tool`] and `docs/contact-tool.md`;
//! - `crosscheck ...`: the fmi-cross-check style reference result of the DefaultExperiment
//!   (`results/cross-check/`), see [`crosscheck`].

mod accuracy;
mod capi;
mod cases;
mod contact_tool;
mod cross;
mod crosscheck;
mod documentation;
mod run;
mod study;

use locotrackwear::model_description;
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

const USAGE: &str = "usage: fmu_build <xml | fmu | doc [--docs DIR] [--out DIR] | run [--fmu PATH] [--stop-time T] [--step H] [--every N] [--set NAME=VALUE]... [--out-dir DIR] [--outputs PATTERN,...] [--all-outputs] [--progress-every S] | study [--stop-time T] [--rigid] [--fixed] [--mileage-factor F] [--out DIR] | cases [--list] [--only ID,...] [--length-scale F] [--jobs N] [--set NAME=VALUE]... [--progress-every S] [--out DIR] | accuracy run|compare|rerun|tables ... | crosscheck [--fmu PATH] [--stop-time T] [--interval S] [--out DIR] | contact [--help] ...>";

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
pub const FMU_PROFILE: &str = "fmu-release";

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
    let mut binaries = vec![("binaries/linux64/LocoTrackWear.so".to_string(), so_bytes)];
    let mut notes = Vec::new();
    for p in &cross::PLATFORMS {
        let name = format!("binaries/{}/{}", p.folder, p.file);
        match cross::build(p, &root(), &target_dir(), FMU_PROFILE) {
            Ok(bytes) => {
                notes.push(format!("{}: built for {}", p.folder, p.target));
                match binaries.iter_mut().find(|(n, _)| *n == name) {
                    Some(b) => b.1 = bytes, // the glibc-2.17 build replaces the host's
                    None => binaries.push((name, bytes)),
                }
            }
            Err(why) => {
                let why = if binaries.iter().any(|(n, _)| *n == name) {
                    format!("{why}; the host build is packaged instead")
                } else {
                    why
                };
                eprintln!("fmu_build: not packaged: {why}");
                notes.push(why);
            }
        }
    }
    write_archive(&out, &xml, &binaries, &resources, &doc)?;
    let status = target_dir().join("fmu").join("platforms.txt");
    fs::write(&status, notes.join("\n") + "\n")
        .map_err(|e| format!("{}: {e}", status.display()))?;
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
    binaries: &[(String, Vec<u8>)],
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
    let mut dirs: Vec<String> = vec!["binaries/".into()];
    for (name, _) in binaries {
        if let Some(i) = name.rfind('/') {
            dirs.push(format!("{}/", &name[..i]));
        }
    }
    dirs.extend(["resources/".to_string(), "documentation/".to_string()]);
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
    for (name, bytes) in binaries {
        zip.start_file(name.as_str(), opts.unix_permissions(0o755))
            .map_err(zerr)?;
        zip.write_all(bytes).map_err(|e| e.to_string())?;
    }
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

/// The value following option `args[i]` (subcommand option parsing).
pub(crate) fn option_value(args: &[String], i: usize) -> Result<&String, String> {
    args.get(i + 1)
        .ok_or_else(|| format!("{} needs a value", args[i]))
}

/// The value after option `args[i]`, parsed (`"--step: invalid float literal"` on an error).
pub(crate) fn parsed_value<T>(args: &[String], i: usize) -> Result<T, String>
where
    T: std::str::FromStr,
    T::Err: std::fmt::Display,
{
    option_value(args, i)?
        .parse()
        .map_err(|e| format!("{}: {e}", args[i]))
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let r = match args.first().map(String::as_str) {
        Some("xml") => write_xml().map(|_| ()),
        Some("fmu") => build_fmu().map(|_| ()),
        Some("doc") => write_documentation(&args[1..]),
        Some("run") => run::run(&args[1..]),
        Some("study") => study::study(&args[1..], &resources_dir()),
        Some("cases") => cases::cases(&args[1..], &resources_dir()),
        Some("contact") => contact_tool::run(&args[1..], &resources_dir(), &root()),
        Some("accuracy") => accuracy::accuracy(&args[1..], &resources_dir()),
        Some("crosscheck") => crosscheck::parse(&args[1..], fmu_path()).and_then(|o| {
            let work = target_dir().join("fmu").join("crosscheck");
            let dir = crosscheck::run(&o, &work)?;
            eprintln!(
                "fmu_build: wrote the cross-check result set to {}",
                dir.display()
            );
            Ok(())
        }),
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
    use std::io::Read;

    /// A short cross-check result set: the layout, the quoted CSV header of the signals, one
    /// row per output interval with finite values, the options file.
    #[test]
    fn crosscheck_writes_the_result_set() {
        let fmu = run::tests::test_fmu();
        let dir = std::env::temp_dir().join(format!("fmu_build-cc-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        let args: Vec<String> = ["--stop-time", "0.05", "--interval", "0.01", "--out"]
            .iter()
            .map(|s| s.to_string())
            .chain([dir.join("out").display().to_string()])
            .collect();
        let o = crosscheck::parse(&args, fmu.clone()).unwrap();
        let res = crosscheck::run(&o, &dir.join("work")).unwrap();
        assert!(res.ends_with("fmus/2.0/cs/linux64/LocoTrackWear/0.1.0/LocoTrackWear"));
        let csv = fs::read_to_string(res.join("LocoTrackWear_ref.csv")).unwrap();
        let mut lines = csv.lines();
        let header = lines.next().unwrap();
        assert!(
            header.starts_with("\"time\",\"vehicle.position\","),
            "{header}"
        );
        let rows: Vec<Vec<f64>> = lines
            .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
            .collect();
        assert_eq!(rows.len(), 6, "t = 0, 0.01 .. 0.05");
        for (k, r) in rows.iter().enumerate() {
            assert_eq!(r.len(), 1 + crosscheck::SIGNALS.len());
            assert!((r[0] - k as f64 * 0.01).abs() < 1e-12);
            assert!(r.iter().all(|x| x.is_finite()));
        }
        // vehicle.position = V t, P near the static wheel load
        assert!((rows[5][1] - 60.0 / 3.6 * 0.05).abs() < 1e-9);
        assert!(rows[5][3] > 5e4 && rows[5][3] < 1.5e5, "P {}", rows[5][3]);
        let opt = fs::read_to_string(res.join("LocoTrackWear_ref.opt")).unwrap();
        assert_eq!(
            opt,
            "StartTime, 0.0\nStopTime, 0.05\nStepSize, 0.001\nRelTol, 0.0001\n"
        );
        assert!(res.join("LocoTrackWear.fmu").exists());
        assert!(fs::read_to_string(res.join("ReadMe.md"))
            .unwrap()
            .contains("`wheelset[1].left.P`"));
        assert!(crosscheck::parse(&["--interval".into(), "0.0015".into()], fmu).is_err());
        let _ = fs::remove_dir_all(&dir);
    }

    #[test]
    fn file_uri_round_trips_through_the_fmu_parser() {
        let p = Path::new("/tmp/a b/c%d/r\u{e9}s");
        let uri = capi::file_uri(p);
        assert_eq!(uri, "file:///tmp/a%20b/c%25d/r%C3%A9s");
        let back = locotrackwear::fmi2::parse_resource_uri(&uri).unwrap();
        assert_eq!(back, p);
        // a relative path (`make run`'s `--out-dir results/default_run`) becomes absolute, not
        // a host name
        let rel = Path::new("results/x");
        let uri = capi::file_uri(rel);
        let back = locotrackwear::fmi2::parse_resource_uri(&uri).unwrap();
        assert_eq!(back, std::env::current_dir().unwrap().join(rel));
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
        let bins = [(
            "binaries/linux64/LocoTrackWear.so".to_string(),
            b"ELF".to_vec(),
        )];
        write_archive(&out, "<xml/>", &bins, &resources, &doc).unwrap();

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
}
