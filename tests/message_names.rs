//! Error messages name parameters by their FMI variable names (issue 12).
//!
//! 1. Every dotted name (`track.…`, `vehicle.…`, …) in a string literal of `src/` — the
//!    messages of parameter validation in every module, the FMI shell's own texts — is, after
//!    the FMI layer's mapping (`fmi2::names::to_fmi_names`, applied to every error message),
//!    a variable of the table or a group pattern `prefix.*` of existing variables.
//! 2. Through the C ABI, the message of a rejected track window names `track.window.length`.

mod common;

use common::*;
use locotrackwear::fmi2::names::{dotted_names, to_fmi_names, variable_for};
use locotrackwear::fmi2::types::*;
use locotrackwear::variables;
use std::path::{Path, PathBuf};

/// The string literals of a Rust source file with the line each starts on (a small lexer:
/// comments, char literals, lifetimes, escapes and raw strings are handled).
fn string_literals(src: &str) -> Vec<(usize, String)> {
    let c: Vec<char> = src.chars().collect();
    let mut out = Vec::new();
    let (mut i, mut line) = (0, 1);
    let bump = |ch: char, line: &mut usize| {
        if ch == '\n' {
            *line += 1
        }
    };
    while i < c.len() {
        let ch = c[i];
        if ch == '/' && c.get(i + 1) == Some(&'/') {
            while i < c.len() && c[i] != '\n' {
                i += 1;
            }
        } else if ch == '/' && c.get(i + 1) == Some(&'*') {
            i += 2;
            while i + 1 < c.len() && !(c[i] == '*' && c[i + 1] == '/') {
                bump(c[i], &mut line);
                i += 1;
            }
            i += 2;
        } else if ch == '\'' {
            if c.get(i + 1) == Some(&'\\') {
                i += 2;
                while i < c.len() && c[i] != '\'' {
                    i += 1;
                }
                i += 1;
            } else if c.get(i + 2) == Some(&'\'') {
                i += 3;
            } else {
                i += 1; // lifetime
            }
        } else if ch == 'r'
            && (c.get(i + 1) == Some(&'"') || c.get(i + 1) == Some(&'#'))
            && (i == 0 || !(c[i - 1].is_alphanumeric() || c[i - 1] == '_'))
        {
            let mut j = i + 1;
            let mut hashes = 0;
            while c.get(j) == Some(&'#') {
                hashes += 1;
                j += 1;
            }
            if c.get(j) != Some(&'"') {
                i += 1;
                continue;
            }
            let start_line = line;
            j += 1;
            let mut s = String::new();
            loop {
                if j >= c.len() {
                    break;
                }
                if c[j] == '"' && (0..hashes).all(|h| c.get(j + 1 + h) == Some(&'#')) {
                    j += 1 + hashes;
                    break;
                }
                bump(c[j], &mut line);
                s.push(c[j]);
                j += 1;
            }
            out.push((start_line, s));
            i = j;
        } else if ch == '"' {
            let start_line = line;
            let mut s = String::new();
            i += 1;
            while i < c.len() && c[i] != '"' {
                if c[i] == '\\' {
                    i += 1;
                    if c.get(i) == Some(&'\n') {
                        line += 1;
                        // a line continuation: skip the next line's leading blanks
                        while c.get(i + 1).is_some_and(|x| x.is_whitespace()) {
                            i += 1;
                            bump(c[i], &mut line);
                        }
                    } else {
                        s.push(' ');
                    }
                } else {
                    bump(c[i], &mut line);
                    s.push(c[i]);
                }
                i += 1;
            }
            i += 1;
            out.push((start_line, s));
        } else {
            bump(ch, &mut line);
            i += 1;
        }
    }
    out
}

/// `a[k].b[i]` -> `a[1].b[1]` (a single-letter index is the docs' notation for any index).
fn index_placeholders_as_1(name: &str) -> String {
    let c: Vec<char> = name.chars().collect();
    let mut out = String::new();
    let mut k = 0;
    while k < c.len() {
        if c[k] == '[' && k + 2 < c.len() && c[k + 1].is_ascii_lowercase() && c[k + 2] == ']' {
            out.push_str("[1]");
            k += 3;
        } else {
            out.push(c[k]);
            k += 1;
        }
    }
    out
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

#[test]
fn lexer_finds_literals_not_comments() {
    let src = "// \"no\"\nlet a = 'x'; let b = '\"'; fn f<'a>() {}\n/* \"no\" */ let s = \"yes \\\"q\\\" track.l_s\";\nlet r = r#\"raw \"x\" contact.e\"#;";
    let l = string_literals(src);
    assert_eq!(l.len(), 2, "{l:?}");
    assert_eq!(l[0], (3, "yes  q  track.l_s".to_string()));
    assert_eq!(l[1], (4, "raw \"x\" contact.e".to_string()));
}

#[test]
fn every_dotted_name_in_a_source_literal_is_a_variable() {
    let mut files = Vec::new();
    rust_files(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
        &mut files,
    );
    files.sort();
    let mut bad = Vec::new();
    let mut checked = std::collections::BTreeSet::new();
    let mut mapped = std::collections::BTreeMap::new();
    // the mapping's own unit tests feed it Rust field paths on purpose
    let mapping = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/fmi2/names.rs");
    for f in files.iter().filter(|f| **f != mapping) {
        let src = std::fs::read_to_string(f).unwrap();
        for (line, lit) in string_literals(&src) {
            for (a, b) in dotted_names(&lit) {
                let name = &lit[a..b];
                // A name built from a format placeholder (`wheelset[{}].{}.P`) is a template.
                let before = lit[..a].chars().next_back();
                let after = lit[b..].chars().next();
                if before == Some('}') || matches!(after, Some('{') | Some('}')) {
                    continue;
                }
                // Group patterns: `track.layout.*`.
                if lit[b..].starts_with(".*") {
                    let prefix = format!("{name}.");
                    if !variables::table()
                        .iter()
                        .any(|v| v.name.starts_with(&prefix))
                    {
                        bad.push(format!(
                            "{}:{line}: {name}.* matches no variable",
                            f.display()
                        ));
                    }
                    continue;
                }
                checked.insert(name.to_string());
                // Index notation of the docs: `wear.grid[k]` stands for `wear.grid[1]`...
                let name = &index_placeholders_as_1(name);
                match variable_for(name) {
                    Some(v) if v != name => {
                        mapped.insert(name.to_string(), v);
                    }
                    Some(_) => {}
                    None => bad.push(format!("{}:{line}: {name} is not a variable", f.display())),
                }
            }
        }
    }
    println!(
        "{} distinct dotted names in {} files; mapped by the FMI layer: {mapped:?}",
        checked.len(),
        files.len()
    );
    assert!(
        bad.is_empty(),
        "names that are not FMI variables:\n{}",
        bad.join("\n")
    );
    // The scan sees the parameter validation of the model modules (not just the table), and
    // those name the variables themselves (the FMI layer's mapping is only a safety net).
    for n in [
        "track.window.length",
        "track.modes.lateral",
        "wear.fine_grid",
        "track.nu_r",
    ] {
        assert!(checked.contains(n), "{n} not found by the scan");
    }
    assert!(
        mapped.is_empty(),
        "source messages with Rust field paths: {mapped:?}"
    );
    // Every mapped message text names the variable.
    assert_eq!(
        to_fmi_names("track.modes_torsion = 0 must lie in 1..=2000"),
        "track.modes.torsion = 0 must lie in 1..=2000"
    );
}

#[test]
fn rejected_window_message_names_the_variable() {
    let f = fmu();
    let i = Inst::new();
    // Each value within its range, but the window is shorter than 6 sleeper spacings: rejected
    // when the track model is built at fmi2ExitInitializationMode.
    assert_eq!(i.set_real(vr("track.l_s"), 2.0), FMI2_OK);
    assert_eq!(i.set_real(vr("track.window.length"), 5.0), FMI2_OK);
    unsafe {
        assert_eq!((f.enter)(i.c), FMI2_OK);
        assert_eq!((f.exit)(i.c), FMI2_ERROR);
    }
    let m = i.log.all();
    assert!(m.contains("track.window.length = 5"), "{m}");
    assert!(!m.contains("window_length"), "{m}");
}
