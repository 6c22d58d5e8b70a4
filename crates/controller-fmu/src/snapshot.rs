//! The payload of a serialized FMU state (the export crate frames it with magic, version,
//! length and checksum). Values only, little endian: f64 as IEEE bits, u64, u8 flags.
//!
//! Layout: the parameters in table order (Reals, then the twelve Booleans, the reference
//! name as u64 length + UTF-8), the inputs (l_CE, v_CE), the stop time (flag, f64), k
//! (u64), the past-reference flag, the reference (flag; rows u64; per row time, λ × 6,
//! λ̇ × 6), the grid (flag; h, lag u64; flag; the `lag` errors of the delay line in their
//! ring order, length then velocity per muscle). A state is self-contained: restoring it
//! reads no file.
//!
//! [`deserialize`] refuses what a setter would (ranges, finite values, the reference
//! name), a reference that does not pass the file checks, and a grid or delay line that
//! [`grid_for`] would not build for these parameters; the delay line is rebuilt through
//! the model crate's reflex ([`Reflex::rebuild`]).

use crate::instance::{grid_for, reflex_on, Core, Errors, Grid, Reflex, MAX_STEPS};
use crate::reference::Reference;
use crate::variables::{check_all, Inputs, Params};
use arm26_model::model::N_MUSCLES;
use fmi2_export::State;
use std::ffi::CString;
use std::sync::Arc;

/// Magic of a serialized Controller state.
pub const MAGIC: [u8; 8] = *b"CTRLSTA1";
/// Format version of the payload.
pub const VERSION: u32 = 1;

fn f(out: &mut Vec<u8>, x: f64) {
    out.extend_from_slice(&x.to_le_bytes());
}
fn n(out: &mut Vec<u8>, x: u64) {
    out.extend_from_slice(&x.to_le_bytes());
}
fn fs(out: &mut Vec<u8>, xs: &[f64]) {
    xs.iter().for_each(|x| f(out, *x));
}

/// Writes the payload of `c`.
pub fn serialize(c: &Core, out: &mut Vec<u8>) {
    let p = &c.params;
    let o = &p.open;
    fs(out, &o.u0);
    fs(out, &o.u_dec);
    fs(out, &o.u_final);
    fs(
        out,
        &[
            o.u_acc,
            o.u_min,
            o.t1,
            o.t2,
            p.gains.kp,
            p.gains.kd,
            p.gains.delay,
        ],
    );
    fs(out, &p.l_opt);
    out.extend(o.agonists.iter().chain(&o.involved).map(|b| u8::from(*b)));
    let name = p.reference.as_bytes();
    n(out, name.len() as u64);
    out.extend_from_slice(name);
    fs(out, &c.inputs.l_ce);
    fs(out, &c.inputs.v_ce);
    out.push(u8::from(c.stop.is_some()));
    f(out, c.stop.unwrap_or(0.0));
    n(out, c.steps);
    out.push(u8::from(c.past_reference));
    out.push(u8::from(c.reference.is_some()));
    if let Some(r) = &c.reference {
        n(out, r.len() as u64);
        for k in 0..r.len() {
            f(out, r.time[k]);
            fs(out, &r.lambda[k]);
            fs(out, &r.lambda_dot[k]);
        }
    }
    out.push(u8::from(c.grid.is_some()));
    if let Some(g) = &c.grid {
        f(out, g.h);
        n(out, g.lag as u64);
        out.push(u8::from(g.reflex.is_some()));
        for e in g.reflex.iter().flat_map(|r| &r.recent) {
            for m in e {
                fs(out, m);
            }
        }
    }
}

/// Reads a payload front to back.
struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn take(&mut self, len: usize) -> Result<&[u8], String> {
        let end = self.at.checked_add(len).filter(|e| *e <= self.bytes.len());
        let end =
            end.ok_or_else(|| format!("payload ends at byte {} (truncated)", self.bytes.len()))?;
        let s = &self.bytes[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn u64(&mut self) -> Result<u64, String> {
        let b = self.take(8)?;
        Ok(u64::from_le_bytes(b.try_into().map_err(|_| "8 bytes")?))
    }
    fn f64(&mut self) -> Result<f64, String> {
        self.u64().map(f64::from_bits)
    }
    fn arr(&mut self) -> Result<[f64; N_MUSCLES], String> {
        let mut a = [0.0; N_MUSCLES];
        for x in &mut a {
            *x = self.f64()?;
        }
        Ok(a)
    }
    fn flag(&mut self) -> Result<bool, String> {
        match self.take(1)?[0] {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!("flag byte {b} at {} is not 0 or 1", self.at - 1)),
        }
    }
    /// A count of items of `size` bytes that the rest of the payload can hold.
    fn count(&mut self, size: usize) -> Result<usize, String> {
        let k = self.u64()?;
        let left = (self.bytes.len() - self.at) / size.max(1);
        usize::try_from(k)
            .ok()
            .filter(|k| *k <= left)
            .ok_or_else(|| format!("count {k} is more than the payload holds"))
    }
}

/// Rebuilds a saved state, refusing anything a setter or the file checks would; `state`
/// is the FMI state it was saved in.
pub fn deserialize(bytes: &[u8], state: State) -> Result<Core, String> {
    let mut r = Reader { bytes, at: 0 };
    let mut p = Params::default();
    p.open.u0 = r.arr()?;
    p.open.u_dec = r.arr()?;
    p.open.u_final = r.arr()?;
    p.open.u_acc = r.f64()?;
    p.open.u_min = r.f64()?;
    p.open.t1 = r.f64()?;
    p.open.t2 = r.f64()?;
    p.gains.kp = r.f64()?;
    p.gains.kd = r.f64()?;
    p.gains.delay = r.f64()?;
    p.l_opt = r.arr()?;
    for k in 0..2 * N_MUSCLES {
        let b = r.flag()?;
        if k < N_MUSCLES {
            p.open.agonists[k] = b;
        } else {
            p.open.involved[k - N_MUSCLES] = b;
        }
    }
    let len = r.count(1)?;
    let name = std::str::from_utf8(r.take(len)?).map_err(|_| "reference name is not UTF-8")?;
    p.reference = CString::new(name).map_err(|_| "reference name holds a NUL byte")?;
    let inputs = Inputs {
        l_ce: r.arr()?,
        v_ce: r.arr()?,
    };
    check_all(&p, &inputs)?;
    let has_stop = r.flag()?;
    let stop = r.f64()?;
    let stop = has_stop.then_some(stop);
    if stop.is_some_and(|s| s.is_nan() || s < 0.0) {
        return Err(format!("stop time {stop:?} is not >= 0"));
    }
    let steps = r.u64()?;
    if steps > MAX_STEPS {
        return Err(format!("{steps} steps, more than {MAX_STEPS}"));
    }
    let past_reference = r.flag()?;
    let reference = if r.flag()? {
        let rows = r.count(8 * (1 + 2 * N_MUSCLES))?;
        let mut data = Vec::with_capacity(rows);
        for _ in 0..rows {
            data.push((r.f64()?, r.arr()?, r.arr()?));
        }
        Some(Arc::new(
            Reference::from_rows(data).map_err(|e| format!("reference: {e}"))?,
        ))
    } else {
        None
    };
    let initialized = !matches!(state, State::Instantiated | State::InitializationMode);
    if reference.is_some() != (initialized && reflex_on(&p)) {
        return Err(format!(
            "a reference is {} but the reflex is {} and the state {state:?}",
            if reference.is_some() {
                "present"
            } else {
                "absent"
            },
            if reflex_on(&p) { "on" } else { "off" },
        ));
    }
    let grid = if r.flag()? {
        let h = r.f64()?;
        let lag = r.u64()?;
        let reflex = r.flag()?;
        let fresh: Grid = grid_for(&p, reference.as_deref(), h)?;
        if !initialized || fresh.lag as u64 != lag || fresh.reflex.is_some() != reflex {
            return Err(format!(
                "grid h = {h} s, lag {lag}, reflex {reflex} does not fit the parameters or state {state:?}"
            ));
        }
        let reflex = match fresh.reflex {
            Some(x) => {
                let mut recent: Vec<Errors> = Vec::with_capacity(fresh.lag);
                for _ in 0..fresh.lag {
                    let mut e = [[0.0; 2]; N_MUSCLES];
                    for m in &mut e {
                        *m = [r.f64()?, r.f64()?];
                    }
                    if e.iter().flatten().any(|x| !x.is_finite()) {
                        return Err("a spindle error is not finite".into());
                    }
                    recent.push(e);
                }
                Some(Reflex::rebuild(x.spindle, recent, steps))
            }
            None => None,
        };
        Some(Grid { reflex, ..fresh })
    } else {
        if steps != 0 {
            return Err(format!("{steps} steps without a grid"));
        }
        None
    };
    if r.at != bytes.len() {
        return Err(format!(
            "{} bytes after the end of the state",
            bytes.len() - r.at
        ));
    }
    let core = Core {
        params: p,
        inputs,
        stop,
        reference,
        grid,
        steps,
        past_reference,
    };
    if let Some(s) = core.stop {
        let t = core.time();
        if t > s && !crate::reference::same_time(t, s) {
            return Err(format!("time {t} s is past the stop time {s} s"));
        }
    }
    Ok(core)
}

#[cfg(test)]
mod tests {
    use super::*;
    use arm26_model::control::ReflexGains;

    fn running() -> Core {
        let h = 1e-3;
        let mut c = Core::default();
        c.params.gains = ReflexGains {
            kp: 0.9,
            kd: -0.05,
            delay: 0.01,
        };
        c.params.reference = CString::new("runs/a.csv").unwrap_or_default();
        c.reference = Some(Arc::new(
            Reference::from_rows((0..30).map(|k| (k as f64 * h, [0.1; 6], [0.0; 6])))
                .expect("reference"),
        ));
        for k in 0..17 {
            c.inputs.l_ce = [0.1 + 1e-3 * k as f64; 6];
            c.step(k as f64 * h, h).expect("step");
        }
        c
    }

    fn bytes(c: &Core) -> Vec<u8> {
        let mut out = Vec::new();
        serialize(c, &mut out);
        out
    }

    #[test]
    fn a_state_round_trips_to_the_byte_and_continues_identically() {
        let c = running();
        let b = bytes(&c);
        let back = deserialize(&b, State::StepComplete).expect("deserialize");
        assert_eq!(bytes(&back), b);
        let (mut a, mut z) = (c, back);
        for k in 17..40 {
            assert_eq!(a.u(), z.u(), "k = {k}");
            a.inputs.v_ce = [0.01 * (k % 4) as f64; 6];
            z.inputs.v_ce = a.inputs.v_ce;
            a.step(k as f64 * 1e-3, 1e-3).expect("a");
            z.step(k as f64 * 1e-3, 1e-3).expect("z");
        }
        let fresh = Core::default();
        let b = bytes(&fresh);
        assert_eq!(
            bytes(&deserialize(&b, State::Instantiated).expect("fresh")),
            b
        );
    }

    #[test]
    fn corrupt_payloads_are_refused() {
        let c = running();
        let b = bytes(&c);
        for cut in [0, 10, b.len() / 2, b.len() - 1] {
            assert!(
                deserialize(&b[..cut], State::StepComplete).is_err(),
                "cut {cut}"
            );
        }
        let mut longer = b.clone();
        longer.push(0);
        assert!(deserialize(&longer, State::StepComplete)
            .unwrap_err()
            .contains("after the end"));
        // u0 of the first muscle = 2 (out of [0, 1])
        let mut bad = b.clone();
        bad[..8].copy_from_slice(&2.0f64.to_le_bytes());
        assert!(deserialize(&bad, State::StepComplete)
            .unwrap_err()
            .contains("<= 1"));
        // a running state restored as if before initialization
        assert!(deserialize(&b, State::InitializationMode).is_err());
    }
}
