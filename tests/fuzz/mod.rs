//! The C-ABI fuzzer, shared by `tests/fuzz_abi.rs`: random sequences of the 34
//! FMI 2.0 CS functions of the real `Arm26.so` with random (valid, NULL, unknown, NaN/Inf,
//! huge) arguments, checked against an independent model of the standard's calling
//! sequence and the invariants of a well-behaved FMU.
//!
//! - `rng`: the seeded generator (SplitMix64 + xoshiro256**);
//! - `api`: raw function pointers and host callbacks (the importer's C logger shim);
//! - `model`: what a master reads from `modelDescription.xml`;
//! - `oracle`: the state machine of FMI 2.0 §4.2.4, statuses, known deviations;
//! - `driver`: generator, shadow model and checks.
#![allow(dead_code)]

pub mod api;
pub mod driver;
pub mod model;
pub mod oracle;
pub mod rng;

/// Every test of the fuzz binary holds this while it touches the FMU: the panic-hook
/// instances set an environment variable that fmi2Instantiate reads, which must not race
/// with another thread's fmi2Instantiate or process spawn.
pub static FMU_LOCK: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// An integer from the environment, or `default`.
pub fn env_u64(name: &str, default: u64) -> u64 {
    match std::env::var(name) {
        Ok(v) => {
            let v = v.trim().replace('_', "");
            let parsed = if let Some(hex) = v.strip_prefix("0x") {
                u64::from_str_radix(hex, 16).ok()
            } else {
                // "1000000" or "1e6"
                v.parse::<u64>()
                    .ok()
                    .or_else(|| v.parse::<f64>().ok().map(|x| x as u64))
            };
            parsed.unwrap_or_else(|| panic!("{name}={v:?} is not a number"))
        }
        Err(_) => default,
    }
}
