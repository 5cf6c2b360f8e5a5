//! Cross builds of the FMU library for the FMI platforms besides linux64 (issue 14): today
//! `win64` (`x86_64-pc-windows-gnu`, linked by MinGW-w64's `x86_64-w64-mingw32-gcc` from the
//! Debian package `gcc-mingw-w64-x86-64`; the DLL imports only Windows system DLLs).
//!
//! Each platform is built with the same cargo profile as the Linux library
//! ([`crate::FMU_PROFILE`]). A platform whose Rust target or linker is not installed is
//! skipped with the reason (`make cross-tools` installs them); `make fmu` then packages the
//! others and writes every reason to `target/fmu/platforms.txt`, which the tests read to say
//! why they skip.

use std::path::Path;
use std::process::Command;

/// One FMI platform built by cross compilation.
pub struct Platform {
    /// Folder under `binaries/` (FMI 2.0 platform name).
    pub folder: &'static str,
    /// File name in that folder (model identifier + the platform's extension).
    pub file: &'static str,
    /// Rust target triple.
    pub target: &'static str,
    /// Linker program the target needs.
    pub linker: &'static str,
    /// The library cargo writes (`target/<triple>/<profile>/<name>`).
    pub artifact: &'static str,
}

/// The platforms built besides linux64.
pub const PLATFORMS: [Platform; 1] = [Platform {
    folder: "win64",
    file: "LocoTrackWear.dll",
    target: "x86_64-pc-windows-gnu",
    linker: "x86_64-w64-mingw32-gcc",
    artifact: "locotrackwear.dll",
}];

/// Whether the Rust standard library of `target` is installed.
fn target_installed(target: &str) -> bool {
    let out = Command::new("rustc").args(["--print", "sysroot"]).output();
    match out {
        Ok(o) if o.status.success() => {
            let sysroot = String::from_utf8_lossy(&o.stdout).trim().to_string();
            Path::new(&sysroot)
                .join("lib/rustlib")
                .join(target)
                .join("lib")
                .is_dir()
        }
        _ => false,
    }
}

fn linker_found(linker: &str) -> bool {
    Command::new(linker)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

/// Builds `p` and returns the library's bytes, or the reason it was not built.
pub fn build(
    p: &Platform,
    root: &Path,
    target_dir: &Path,
    profile: &str,
) -> Result<Vec<u8>, String> {
    if !target_installed(p.target) {
        return Err(format!(
            "{}: Rust target {} not installed (`make cross-tools` or `rustup target add {}`)",
            p.folder, p.target, p.target
        ));
    }
    if !linker_found(p.linker) {
        return Err(format!(
            "{}: linker {} not found (`make cross-tools` installs it)",
            p.folder, p.linker
        ));
    }
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let env_key = format!(
        "CARGO_TARGET_{}_LINKER",
        p.target.to_uppercase().replace('-', "_")
    );
    let status = Command::new(&cargo)
        .current_dir(root)
        .env(env_key, p.linker)
        .args([
            "build",
            "--profile",
            profile,
            "--lib",
            "-p",
            "locotrackwear",
            "--target",
            p.target,
        ])
        .status()
        .map_err(|e| format!("{}: cannot run {cargo}: {e}", p.folder))?;
    if !status.success() {
        return Err(format!(
            "{}: cargo build --target {} failed: {status}",
            p.folder, p.target
        ));
    }
    let lib = target_dir.join(p.target).join(profile).join(p.artifact);
    std::fs::read(&lib).map_err(|e| format!("{}: {}: {e}", p.folder, lib.display()))
}
