//! Builds of the FMU library for the FMI platforms beyond the host's own (issue 14):
//! - `linux64` against the glibc 2.17 baseline (`x86_64-unknown-linux-gnu.2.17` with
//!   cargo-zigbuild and zig, both from PyPI into `.venv`), so that the library loads on
//!   RHEL/Rocky 7 and 8, Ubuntu 18.04+ and Debian 9+; it replaces the host build in the package;
//! - `win64` (`x86_64-pc-windows-gnu`, linked by MinGW-w64's `x86_64-w64-mingw32-gcc` from the
//!   Debian package `gcc-mingw-w64-x86-64`; the DLL imports only Windows system DLLs);
//! - `darwin64`: a universal binary for x86_64 and arm64 Macs (`universal2-apple-darwin` with
//!   cargo-zigbuild, which links against zig's macOS stubs without an SDK and merges the two).
//!
//! Every platform uses the cargo profile of the Linux library (`FMU_PROFILE` of `main.rs`). A
//! platform whose Rust target, linker or zig is not installed is skipped with the reason
//! (`make cross-tools` installs them); `make fmu` then packages the others and writes every
//! reason to `target/fmu/platforms.txt`, which the tests read to say why they skip.

use std::path::{Path, PathBuf};
use std::process::Command;

/// How a platform is built.
pub enum Tool {
    /// `cargo build --target` with this linker.
    Cargo { linker: &'static str },
    /// `cargo zigbuild --target` (zig as the linker).
    ZigBuild,
}

/// One FMI platform built for another target.
pub struct Platform {
    /// Folder under `binaries/` (FMI 2.0 platform name).
    pub folder: &'static str,
    /// File name in that folder (model identifier + the platform's extension).
    pub file: &'static str,
    /// Target given to cargo (a Rust triple, with zigbuild's glibc suffix or `universal2`).
    pub target: &'static str,
    /// Rust standard libraries the target needs.
    pub std_targets: &'static [&'static str],
    /// Directory of the output under the target dir (`<dir>/<profile>/<artifact>`).
    pub out_dir: &'static str,
    pub artifact: &'static str,
    pub tool: Tool,
}

/// The platforms built besides the host library, in package order.
pub const PLATFORMS: [Platform; 3] = [
    Platform {
        folder: "linux64",
        file: "LocoTrackWear.so",
        target: "x86_64-unknown-linux-gnu.2.17",
        std_targets: &["x86_64-unknown-linux-gnu"],
        out_dir: "x86_64-unknown-linux-gnu",
        artifact: "liblocotrackwear.so",
        tool: Tool::ZigBuild,
    },
    Platform {
        folder: "win64",
        file: "LocoTrackWear.dll",
        target: "x86_64-pc-windows-gnu",
        std_targets: &["x86_64-pc-windows-gnu"],
        out_dir: "x86_64-pc-windows-gnu",
        artifact: "locotrackwear.dll",
        tool: Tool::Cargo {
            linker: "x86_64-w64-mingw32-gcc",
        },
    },
    Platform {
        folder: "darwin64",
        file: "LocoTrackWear.dylib",
        target: "universal2-apple-darwin",
        std_targets: &["x86_64-apple-darwin", "aarch64-apple-darwin"],
        out_dir: "universal2-apple-darwin",
        artifact: "liblocotrackwear.dylib",
        tool: Tool::ZigBuild,
    },
];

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

fn runs(program: &str, arg: &str, path: &str) -> bool {
    Command::new(program)
        .arg(arg)
        .env("PATH", path)
        .output()
        .is_ok_and(|o| o.status.success())
}

/// `PATH` with the project's `.venv/bin` (where `make cross-tools` puts zig and
/// cargo-zigbuild) in front.
fn tool_path(root: &Path) -> String {
    let venv: PathBuf = root.join(".venv").join("bin");
    match std::env::var("PATH") {
        Ok(p) => format!("{}:{p}", venv.display()),
        Err(_) => venv.display().to_string(),
    }
}

/// Builds `p` and returns the library's bytes, or the reason it was not built.
pub fn build(
    p: &Platform,
    root: &Path,
    target_dir: &Path,
    profile: &str,
) -> Result<Vec<u8>, String> {
    for t in p.std_targets {
        if !target_installed(t) {
            return Err(format!(
                "{}: Rust target {t} not installed (`make cross-tools` or `rustup target add {t}`)",
                p.folder
            ));
        }
    }
    let path = tool_path(root);
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(&cargo);
    cmd.current_dir(root).env("PATH", &path);
    match p.tool {
        Tool::Cargo { linker } => {
            if !runs(linker, "--version", &path) {
                return Err(format!(
                    "{}: linker {linker} not found (`make cross-tools` installs it)",
                    p.folder
                ));
            }
            let key = format!(
                "CARGO_TARGET_{}_LINKER",
                p.target.to_uppercase().replace('-', "_")
            );
            cmd.env(key, linker).arg("build");
        }
        Tool::ZigBuild => {
            if !runs("cargo-zigbuild", "--version", &path) {
                return Err(format!(
                    "{}: cargo-zigbuild not found (`make cross-tools` installs it and zig into .venv)",
                    p.folder
                ));
            }
            cmd.arg("zigbuild");
        }
    }
    let status = cmd
        .args([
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
    let lib = target_dir.join(p.out_dir).join(profile).join(p.artifact);
    std::fs::read(&lib).map_err(|e| format!("{}: {}: {e}", p.folder, lib.display()))
}
