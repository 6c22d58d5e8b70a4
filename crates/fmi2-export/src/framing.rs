//! The frame around a serialized FMU state, and the checksum used for it.
//!
//! Layout (little endian): the model's 8-byte magic, its format version (u32), the body
//! length (u64), the body, and the FNV-1a 64 checksum of the body (u64). The body is the
//! FMI state code (u8) followed by the model's payload. [`unframe`] refuses a wrong magic,
//! version, length or checksum before the model sees a byte.

use crate::state_machine::State;

/// Bytes of the frame around the payload: magic 8, version 4, length 8, state 1,
/// checksum 8.
pub const OVERHEAD: usize = 29;

/// Bytes before the body: magic 8, version 4, length 8.
const HEAD: usize = 20;

/// FNV-1a, 64 bit, from `basis` (the standard offset basis is `0xcbf2_9ce4_8422_2325`).
pub fn fnv1a(bytes: &[u8], basis: u64) -> u64 {
    bytes.iter().fold(basis, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// The standard FNV-1a 64 offset basis.
pub const FNV_BASIS: u64 = 0xcbf2_9ce4_8422_2325;

/// A GUID `{8-4-4-4-12}` fingerprinting `text` (two FNV-1a 64 hashes with different
/// bases): it changes whenever the text does.
pub fn guid_of(text: &str) -> String {
    let a = fnv1a(text.as_bytes(), FNV_BASIS);
    let b = fnv1a(text.as_bytes(), 0x8422_2325_cbf2_9ce4);
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

fn state_code(s: State) -> u8 {
    match s {
        State::Instantiated => 0,
        State::InitializationMode => 1,
        State::StepComplete => 2,
        State::StepFailed => 3,
        State::Terminated => 4,
        State::Fatal => 5,
    }
}

fn state_from(c: u8) -> Option<State> {
    Some(match c {
        0 => State::Instantiated,
        1 => State::InitializationMode,
        2 => State::StepComplete,
        3 => State::StepFailed,
        4 => State::Terminated,
        _ => return None,
    })
}

/// Frames `payload` saved in `state`.
pub fn frame(magic: &[u8; 8], version: u32, state: State, payload: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(payload.len() + OVERHEAD);
    out.extend_from_slice(magic);
    out.extend_from_slice(&version.to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64 + 1).to_le_bytes());
    let body_at = out.len();
    out.push(state_code(state));
    out.extend_from_slice(payload);
    let sum = fnv1a(&out[body_at..], FNV_BASIS);
    out.extend_from_slice(&sum.to_le_bytes());
    out
}

/// The state and payload of a framed buffer, or why it is refused.
pub fn unframe<'a>(
    magic: &[u8; 8],
    version: u32,
    bytes: &'a [u8],
) -> Result<(State, &'a [u8]), String> {
    if bytes.len() < OVERHEAD || &bytes[..8] != magic {
        return Err("not a state of this model (magic)".into());
    }
    let word = |at: usize, n: usize| {
        bytes[at..at + n]
            .iter()
            .rev()
            .fold(0u64, |v, b| (v << 8) | u64::from(*b))
    };
    let found = word(8, 4);
    if found != u64::from(version) {
        return Err(format!("format version {found}, expected {version}"));
    }
    let len = word(12, 8);
    if len != (bytes.len() - HEAD - 8) as u64 {
        return Err(format!(
            "payload length {len} does not match the buffer ({} bytes)",
            bytes.len()
        ));
    }
    let body = &bytes[HEAD..bytes.len() - 8];
    if word(bytes.len() - 8, 8) != fnv1a(body, FNV_BASIS) {
        return Err("checksum mismatch (corrupt buffer)".into());
    }
    let state = state_from(body[0]).ok_or("unknown FMI state")?;
    Ok((state, &body[1..]))
}

#[cfg(test)]
mod tests {
    use super::*;

    const M: &[u8; 8] = b"TESTSTAT";

    #[test]
    fn a_frame_round_trips_and_every_corruption_is_refused() {
        let f = frame(M, 3, State::StepComplete, b"payload");
        assert_eq!(f.len(), 7 + OVERHEAD);
        assert_eq!(
            unframe(M, 3, &f),
            Ok((State::StepComplete, &b"payload"[..]))
        );
        assert!(unframe(b"OTHERMAG", 3, &f).unwrap_err().contains("magic"));
        assert!(unframe(M, 4, &f).unwrap_err().contains("version"));
        assert!(unframe(M, 3, &f[..f.len() - 1])
            .unwrap_err()
            .contains("length"));
        for k in 20..f.len() {
            let mut g = f.clone();
            g[k] ^= 0x10;
            assert!(unframe(M, 3, &g).is_err(), "byte {k} flipped");
        }
        assert!(unframe(M, 3, &[]).is_err());
    }

    #[test]
    fn fnv1a_and_the_guid_are_the_published_ones() {
        // FNV-1a 64 of "a" (test vector of the FNV reference)
        assert_eq!(fnv1a(b"a", FNV_BASIS), 0xaf63_dc4c_8601_ec8c);
        let g = guid_of("x");
        assert_eq!(g.len(), 38);
        assert_ne!(g, guid_of("y"));
    }
}
