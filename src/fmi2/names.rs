//! FMI variable names in messages.
//!
//! The model modules name parameters in their messages by their FMI names; as a safety net for
//! a message that uses a Rust field path instead (`track.window_length` for the variable
//! `track.window.length`), every error message that reaches the importer goes through
//! [`to_fmi_names`], which replaces each dotted name that is not a variable but
//! equals exactly one variable up to `.` versus `_` by that variable's name. Names that already
//! are variables, group patterns such as `track.layout.*` and other words are left alone.
//! `tests/message_names.rs` checks every dotted name in a string literal of `src/` against the
//! variable table after this mapping.

use crate::variables;
use std::collections::HashMap;
use std::sync::OnceLock;

/// First segments of the FMI variable names.
pub const PREFIXES: [&str; 8] = [
    "vehicle", "track", "contact", "wear", "solver", "traction", "wheelset", "carbody",
];

fn is_name_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || matches!(c, '_' | '.' | '[' | ']')
}

fn key(name: &str) -> String {
    name.replace('.', "_")
}

/// Variables by their name with `.` replaced by `_` (only keys that belong to one variable).
fn by_key() -> &'static HashMap<String, &'static str> {
    static MAP: OnceLock<HashMap<String, &'static str>> = OnceLock::new();
    MAP.get_or_init(|| {
        let mut count: HashMap<String, usize> = HashMap::new();
        for v in variables::table() {
            *count.entry(key(&v.name)).or_default() += 1;
        }
        variables::table()
            .iter()
            .filter(|v| count[&key(&v.name)] == 1)
            .map(|v| (key(&v.name), v.name.as_str()))
            .collect()
    })
}

/// The FMI variable a dotted name stands for: itself if it is a variable, else the one
/// variable equal to it up to `.`/`_`, else None.
pub fn variable_for(name: &str) -> Option<&'static str> {
    if let Some(v) = variables::by_name(name) {
        return Some(v.name.as_str());
    }
    by_key().get(&key(name)).copied()
}

/// The dotted names in `text` that start with one of [`PREFIXES`], with their byte ranges
/// (a trailing `.` is not part of a name).
pub fn dotted_names(text: &str) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let b: Vec<(usize, char)> = text.char_indices().collect();
    let mut k = 0;
    while k < b.len() {
        if !is_name_char(b[k].1) {
            k += 1;
            continue;
        }
        let start = b[k].0;
        while k < b.len() && is_name_char(b[k].1) {
            k += 1;
        }
        let end = if k < b.len() { b[k].0 } else { text.len() };
        let word = text[start..end].trim_end_matches('.');
        let first = word.split('.').next().unwrap_or("");
        let first = first.split('[').next().unwrap_or("");
        if word.contains('.') && PREFIXES.contains(&first) {
            out.push((start, start + word.len()));
        }
    }
    out
}

/// `msg` with every dotted name replaced by its FMI variable name where that differs.
pub fn to_fmi_names(msg: &str) -> String {
    let mut out = String::with_capacity(msg.len());
    let mut last = 0;
    for (a, b) in dotted_names(msg) {
        let w = &msg[a..b];
        if let Some(v) = variable_for(w) {
            if v != w {
                out.push_str(&msg[last..a]);
                out.push_str(v);
                last = b;
            }
        }
    }
    out.push_str(&msg[last..]);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn field_paths_become_variable_names() {
        assert_eq!(
            to_fmi_names("track.window_length = 3 m must be at least 6 sleeper spacings"),
            "track.window.length = 3 m must be at least 6 sleeper spacings"
        );
        assert_eq!(
            to_fmi_names("track.modes_lateral = 0 must lie in 1..=2000."),
            "track.modes.lateral = 0 must lie in 1..=2000."
        );
        // Real names, groups, file names and numbers are kept.
        for m in [
            "track.l_e must exceed track.l_b",
            "track.layout.*: the total layout length must be > 0",
            "contact.wheel_profile = \"S1002_wheel.csv\": cannot read",
            "value 1.5 of traction.torque[1]",
        ] {
            assert_eq!(to_fmi_names(m), m);
        }
    }
}
