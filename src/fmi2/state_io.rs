//! Pointer-free, versioned byte format of a saved FMU state (`fmi2SerializeFMUstate`).
//!
//! Layout (all integers little endian):
//!
//! | offset | size | field |
//! | --- | --- | --- |
//! | 0 | 8 | magic `b"LTWSTATE"` |
//! | 8 | 4 | format version ([`FORMAT_VERSION`]) |
//! | 12 | 2 | GUID length g |
//! | 14 | g | GUID (UTF-8), must equal the FMU's GUID |
//! | 14+g | 8 | payload length n |
//! | 22+g | 8 | FNV-1a 64 checksum of every byte before it (header) and of the payload |
//! | 30+g | n | payload: bincode (fixed-int encoding) of [`SavedState`] |
//!
//! Decoding checks every field, the exact total length and the checksum before the payload is
//! touched, then decodes the payload with a byte limit and rejects trailing bytes, so a
//! truncated, bit-flipped or foreign buffer is rejected without reading out of bounds. (FNV-1a
//! detects every single-byte change: each step `h -> (h ^ b) * p` is a bijection of `h`.)

use super::ModelState;
use crate::params::Params;
use crate::simulation::Simulation;
use bincode::Options;
use serde::{Deserialize, Serialize};

/// Magic bytes at the start of a serialized state.
pub const MAGIC: &[u8; 8] = b"LTWSTATE";
/// Version of the byte format; bump it whenever [`SavedState`] or any serialized type changes.
pub const FORMAT_VERSION: u32 = 9;
/// Largest payload accepted (bytes); guards against absurd length fields.
pub const MAX_PAYLOAD: u64 = 1 << 32;

/// Everything an instance needs to resume exactly where it was saved.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct SavedState {
    /// Mode of the state machine at save time (one of the `ModelState` bits).
    pub mode: u32,
    pub params: Params,
    pub torque: [f64; 4],
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub sim: Option<Simulation>,
}

impl SavedState {
    /// The saved state-machine mode.
    pub fn model_state(&self) -> Option<ModelState> {
        ModelState::from_bits(self.mode)
    }
}

/// FNV-1a 64-bit hash, continued from `h`.
pub fn fnv1a_64(mut h: u64, bytes: &[u8]) -> u64 {
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// FNV-1a 64 offset basis.
pub const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;

fn options() -> impl Options {
    bincode::DefaultOptions::new()
        .with_fixint_encoding()
        .with_little_endian()
        .reject_trailing_bytes()
}

/// Encodes a saved state.
pub fn encode(state: &SavedState, guid: &str) -> Result<Vec<u8>, String> {
    let payload = options()
        .serialize(state)
        .map_err(|e| format!("cannot serialize the FMU state: {e}"))?;
    let g = guid.as_bytes();
    if g.len() > u16::MAX as usize {
        return Err("GUID too long".into());
    }
    let mut out = Vec::with_capacity(30 + g.len() + payload.len());
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(g.len() as u16).to_le_bytes());
    out.extend_from_slice(g);
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    let h = fnv1a_64(fnv1a_64(FNV_OFFSET, &out), &payload);
    out.extend_from_slice(&h.to_le_bytes());
    out.extend_from_slice(&payload);
    Ok(out)
}

fn take<'a>(buf: &'a [u8], pos: &mut usize, n: usize, what: &str) -> Result<&'a [u8], String> {
    let end = pos
        .checked_add(n)
        .filter(|&e| e <= buf.len())
        .ok_or_else(|| format!("serialized FMU state truncated (reading {what})"))?;
    let s = &buf[*pos..end];
    *pos = end;
    Ok(s)
}

/// Decodes and verifies a serialized state.
pub fn decode(buf: &[u8], guid: &str) -> Result<SavedState, String> {
    let mut pos = 0;
    if take(buf, &mut pos, 8, "magic")? != MAGIC {
        return Err("not a LocoTrackWear FMU state (bad magic)".into());
    }
    let ver = u32::from_le_bytes(take(buf, &mut pos, 4, "version")?.try_into().unwrap());
    if ver != FORMAT_VERSION {
        return Err(format!(
            "serialized FMU state has format version {ver}, this FMU reads version {FORMAT_VERSION}"
        ));
    }
    let glen = u16::from_le_bytes(take(buf, &mut pos, 2, "GUID length")?.try_into().unwrap());
    let g = take(buf, &mut pos, glen as usize, "GUID")?;
    if g != guid.as_bytes() {
        return Err(format!(
            "serialized FMU state belongs to another FMU (GUID {}, expected {guid})",
            String::from_utf8_lossy(g)
        ));
    }
    let n = u64::from_le_bytes(take(buf, &mut pos, 8, "length")?.try_into().unwrap());
    let header_end = pos;
    let sum = u64::from_le_bytes(take(buf, &mut pos, 8, "checksum")?.try_into().unwrap());
    if n > MAX_PAYLOAD || pos as u64 + n != buf.len() as u64 {
        return Err(format!(
            "serialized FMU state has a wrong length: payload {n} bytes declared, {} present",
            buf.len() - pos
        ));
    }
    let payload = &buf[pos..];
    let h = fnv1a_64(fnv1a_64(FNV_OFFSET, &buf[..header_end]), payload);
    if h != sum {
        return Err("serialized FMU state is corrupt (checksum mismatch)".into());
    }
    let st: SavedState = options()
        .with_limit(n)
        .deserialize(payload)
        .map_err(|e| format!("serialized FMU state payload is invalid: {e}"))?;
    if st.model_state().is_none() {
        return Err(format!(
            "serialized FMU state has an invalid mode {}",
            st.mode
        ));
    }
    Ok(st)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> SavedState {
        SavedState {
            mode: ModelState::StepComplete.bits(),
            params: Params::default(),
            torque: [1.0, 2.0, 3.0, 4.0],
            start_time: 0.0,
            stop_time: Some(10.0),
            tolerance: None,
            sim: None,
        }
    }

    #[test]
    fn roundtrip_and_every_single_bit_flip_rejected() {
        let g = "{guid}";
        let b = encode(&sample(), g).unwrap();
        let s = decode(&b, g).unwrap();
        assert_eq!(s.torque, [1.0, 2.0, 3.0, 4.0]);
        assert_eq!(s.params, Params::default());
        for i in 0..b.len() {
            for bit in 0..8 {
                let mut c = b.clone();
                c[i] ^= 1 << bit;
                assert!(
                    decode(&c, g).is_err(),
                    "flip at byte {i} bit {bit} accepted"
                );
            }
        }
        for n in 0..b.len() {
            assert!(decode(&b[..n], g).is_err(), "truncation to {n} accepted");
        }
        assert!(decode(&b, "{other}").is_err());
        let mut longer = b.clone();
        longer.push(0);
        assert!(decode(&longer, g).is_err());
    }
}
