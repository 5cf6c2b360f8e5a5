//! The repository stands on its own: no tracked file refers to data or documents outside the
//! project (the former sibling folder with the specification and the reference data, or an
//! absolute path of a development machine). Test data live in `tests/data/`, the model
//! documentation in `docs/`.
//!
//! The files are the tracked files (`git ls-files` in `CARGO_MANIFEST_DIR`, together with the
//! untracked files git does not ignore, so a new file is checked before it is committed);
//! without git or a `.git`, the directory tree is walked instead, skipping build output, the
//! Python virtual environment, caches, `.git` and `results/`. Files that are not UTF-8 text (images) are skipped.
//!
//! The forbidden patterns are assembled with `concat!` from pieces, so that this file does not
//! contain them verbatim and is scanned like every other file.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Text that must not occur in a tracked file, with the reason given in the failure message.
const PATTERNS: &[(&str, &str)] = &[
    (
        concat!("..", "/", "shared"),
        "relative path to a folder beside the repository",
    ),
    (
        concat!("shared", "/", "spec"),
        "specification folder outside the repository (cite docs/ instead)",
    ),
    (
        concat!("shared", "/", "data"),
        "data folder outside the repository (use tests/data/)",
    ),
    (concat!("/", "work", "/"), "absolute path of a machine"),
    (concat!("/", "root", "/"), "absolute path of a machine"),
    (concat!("/", "home", "/"), "absolute path of a machine"),
];

/// Directories (and the `.git` file of a worktree) never scanned by the directory walk (build
/// output, environments, caches, run results; none of them is tracked).
const SKIP_DIRS: &[&str] = &[
    "target",
    ".venv",
    ".git",
    "results",
    "__pycache__",
    ".pytest_cache",
];

/// One forbidden reference: file (relative to the repository root), 1-based line, pattern.
#[derive(Debug, PartialEq)]
struct Finding {
    file: String,
    line: usize,
    pattern: &'static str,
    reason: &'static str,
    text: String,
}

/// Every occurrence of a forbidden pattern in `text` (one finding per pattern and line).
fn find_references(file: &str, text: &str) -> Vec<Finding> {
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        for &(pattern, reason) in PATTERNS {
            if line.contains(pattern) {
                out.push(Finding {
                    file: file.to_string(),
                    line: i + 1,
                    pattern,
                    reason,
                    text: line.trim().chars().take(160).collect(),
                });
            }
        }
    }
    out
}

/// The tracked (and untracked, not ignored) files, relative to `root`, or `None` if git or the
/// repository is unavailable.
fn git_files(root: &Path) -> Option<Vec<PathBuf>> {
    let out = Command::new("git")
        .current_dir(root)
        .args([
            "ls-files",
            "-z",
            "--cached",
            "--others",
            "--exclude-standard",
        ])
        .output()
        .ok()?;
    if !out.status.success() {
        return None;
    }
    let files: Vec<PathBuf> = out
        .stdout
        .split(|&b| b == 0)
        .filter(|s| !s.is_empty())
        .map(|s| PathBuf::from(String::from_utf8_lossy(s).into_owned()))
        .collect();
    (!files.is_empty()).then_some(files)
}

/// Every file below `dir` (relative to `root`), skipping [`SKIP_DIRS`].
fn walk(root: &Path, dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let mut entries: Vec<_> = entries.filter_map(|e| e.ok()).collect();
    entries.sort_by_key(|e| e.file_name());
    for e in entries {
        let p = e.path();
        let Ok(kind) = e.file_type() else { continue };
        let name = e.file_name();
        if SKIP_DIRS.iter().any(|s| name == *s) {
            continue; // also `.git` as a file (a git worktree)
        }
        if kind.is_dir() {
            walk(root, &p, out);
        } else if kind.is_file() {
            out.push(p.strip_prefix(root).unwrap_or(&p).to_path_buf());
        }
    }
}

fn repository_files(root: &Path) -> (Vec<PathBuf>, &'static str) {
    match git_files(root) {
        Some(f) => (f, "git ls-files"),
        None => {
            let mut f = Vec::new();
            walk(root, root, &mut f);
            (f, "directory walk")
        }
    }
}

#[test]
fn no_tracked_file_refers_outside_the_project() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let (files, how) = repository_files(root);
    let mut scanned = 0;
    let mut findings = Vec::new();
    for rel in &files {
        let Ok(bytes) = std::fs::read(root.join(rel)) else {
            continue; // deleted in the work tree but still in the index
        };
        let Ok(text) = String::from_utf8(bytes) else {
            continue; // not text (figures)
        };
        scanned += 1;
        findings.extend(find_references(&rel.to_string_lossy(), &text));
    }
    // The scan saw the repository: the sources, the tests and this file are among the files.
    let names: Vec<String> = files
        .iter()
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    for must in [
        "README.md",
        "src/lib.rs",
        "tests/repo_stands_alone.rs",
        "tests/data/README.md",
    ] {
        assert!(
            names.iter().any(|n| n == must),
            "{must} not among the {} files of the {how}",
            names.len()
        );
    }
    assert!(scanned >= 50, "only {scanned} text files scanned ({how})");
    let report: Vec<String> = findings
        .iter()
        .map(|f| {
            format!(
                "{}:{}: `{}` ({}): {}",
                f.file, f.line, f.pattern, f.reason, f.text
            )
        })
        .collect();
    assert!(
        findings.is_empty(),
        "{} reference(s) outside the project ({scanned} files by {how}):\n{}",
        findings.len(),
        report.join("\n")
    );
}

/// The matcher finds each pattern with its line number and leaves ordinary text alone.
#[test]
fn matcher_flags_each_pattern_and_nothing_else() {
    for (k, &(pattern, _)) in PATTERNS.iter().enumerate() {
        let text = format!("first line\nsecond line\nsee `{pattern}x/y.md` here\nlast\n");
        let f = find_references("t.md", &text);
        assert_eq!(f.len(), 1, "pattern {k} `{pattern}`: {f:?}");
        assert_eq!((f[0].file.as_str(), f[0].line), ("t.md", 3));
        assert_eq!(f[0].pattern, pattern);
    }
    // a line with two different patterns gives two findings
    let two = format!("{} and {}", PATTERNS[1].0, PATTERNS[3].0);
    assert_eq!(find_references("t", &two).len(), 2);
    // ordinary text of this project is not flagged
    let clean = "the shared library binaries/linux64/LocoTrackWear.so\n\
                 see `docs/track.md` and `tests/data/en15302/RUIC519A.dat`\n\
                 ../a%d.csv is rejected; file:///tmp/a%20b/res\n\
                 shared by all strips; spec/05 is not a path here; homework/ rooted/\n";
    assert_eq!(find_references("t", clean), Vec::new());
}

/// Both ways of listing files find the sources (the walk is the fallback without git).
#[test]
fn directory_walk_finds_the_sources_and_skips_build_output() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    walk(root, root, &mut files);
    let names: Vec<String> = files
        .iter()
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    assert!(names.iter().any(|n| n == "src/lib.rs"));
    assert!(names.iter().any(|n| n == "tests/repo_stands_alone.rs"));
    for n in &names {
        assert!(
            !n.split('/').any(|c| SKIP_DIRS.contains(&c)),
            "{n} lies in a skipped directory"
        );
    }
}
