//! FMU states across processes (issue 12): a state serialized in this process is deserialized
//! in a freshly started process (this test binary re-executed with `LTW_STATE_CHILD` set, so
//! the library is `dlopen`ed anew, with its own variable table, GUID and allocator), which
//! continues bit-identically to the run that saved it; a state re-signed with another GUID or
//! another format version is refused there with a message naming both values.

mod common;

use common::*;
use locotrackwear::fmi2::state_io::FORMAT_VERSION;
use locotrackwear::fmi2::types::*;
use locotrackwear::variables;
use std::ffi::c_char;
use std::path::{Path, PathBuf};

const H: f64 = 0.001;
const K: usize = 6; // steps before the state is saved
const N: usize = 8; // steps after it

fn write_bits(p: &Path, v: &[f64]) {
    let s: Vec<String> = bits(v).iter().map(|b| format!("{b:016x}")).collect();
    std::fs::write(p, s.join("\n")).unwrap();
}

fn read_bits(p: &Path) -> Vec<u64> {
    std::fs::read_to_string(p)
        .unwrap()
        .lines()
        .map(|l| u64::from_str_radix(l, 16).unwrap())
        .collect()
}

/// The child: deserializes `state.bin`, continues N steps and writes `child.out`; tries the
/// foreign buffers and writes their log messages to `foreign.log`.
#[test]
fn child_process_entry() {
    let Ok(dir) = std::env::var("LTW_STATE_CHILD") else {
        return; // run normally: nothing to do
    };
    let dir = PathBuf::from(dir);
    let f = fmu();
    let bytes = std::fs::read(dir.join("state.bin")).unwrap();
    let i = Inst::new();
    let mut st: Fmi2FmuState = std::ptr::null_mut();
    unsafe {
        assert_eq!(
            (f.deser)(i.c, bytes.as_ptr() as *const c_char, bytes.len(), &mut st),
            FMI2_OK,
            "{}",
            i.log.all()
        );
        assert_eq!((f.set_state)(i.c, st), FMI2_OK, "{}", i.log.all());
    }
    write_bits(&dir.join("child.out"), &i.run(K as f64 * H, H, N));
    let mut msgs = Vec::new();
    for name in ["other_guid.bin", "other_version.bin"] {
        let b = std::fs::read(dir.join(name)).unwrap();
        let j = Inst::new();
        let mut s: Fmi2FmuState = std::ptr::null_mut();
        let r = unsafe { (f.deser)(j.c, b.as_ptr() as *const c_char, b.len(), &mut s) };
        msgs.push(format!("{name} {r} {}", j.log.all().replace('\n', " | ")));
    }
    std::fs::write(dir.join("foreign.log"), msgs.join("\n")).unwrap();
}

#[test]
fn state_serialized_here_continues_bit_identically_in_a_fresh_process() {
    let dir = std::env::temp_dir().join(format!("ltw_state_process_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = fmu();
    let a = Inst::initialised(None);
    // Non-default inputs and a tuned parameter, so that they must travel with the state.
    assert_eq!(a.set_real(vr("traction.torque[1]"), 2.0e3), FMI2_OK);
    assert_eq!(a.set_real(vr("contact.friction"), 0.25), FMI2_OK);
    a.run(0.0, H, K);
    let st = a.get_state();
    let bytes = a.serialize_state(st);
    std::fs::write(dir.join("state.bin"), &bytes).unwrap();
    let want = bits(&a.run(K as f64 * H, H, N));
    // Foreign buffers: the same state re-signed with another GUID (same length) and with
    // another format version.
    let guid = variables::guid();
    let mut og = guid.as_bytes().to_vec();
    og[1] = if og[1] == b'0' { b'1' } else { b'0' };
    let other_guid = String::from_utf8(og).unwrap();
    assert_ne!(other_guid, guid);
    let mut g = bytes.clone();
    g[14..14 + guid.len()].copy_from_slice(other_guid.as_bytes());
    fix_checksum(&mut g);
    std::fs::write(dir.join("other_guid.bin"), &g).unwrap();
    let mut v = bytes.clone();
    v[8..12].copy_from_slice(&(FORMAT_VERSION + 7).to_le_bytes());
    fix_checksum(&mut v);
    std::fs::write(dir.join("other_version.bin"), &v).unwrap();
    unsafe {
        let mut st = st;
        assert_eq!((f.free_state)(a.c, &mut st), FMI2_OK);
    }

    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "child_process_entry",
            "--nocapture",
            "--test-threads=1",
        ])
        .env("LTW_STATE_CHILD", &dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "child failed:\n{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let got = read_bits(&dir.join("child.out"));
    assert_eq!(got.len(), want.len());
    assert_eq!(got, want, "continuation in the other process differs");
    let log = std::fs::read_to_string(dir.join("foreign.log")).unwrap();
    let lines: Vec<&str> = log.lines().collect();
    assert!(lines[0].starts_with("other_guid.bin 3 "), "{log}");
    assert!(
        lines[0].contains(&other_guid) && lines[0].contains(guid),
        "message names both GUIDs: {log}"
    );
    assert!(lines[1].starts_with("other_version.bin 3 "), "{log}");
    assert!(
        lines[1].contains(&format!("format version {}", FORMAT_VERSION + 7))
            && lines[1].contains(&format!("reads version {FORMAT_VERSION}")),
        "message names both versions: {log}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
