//! Packages `Exoskeleton.fmu` (used through `#[path]` by `couple.rs`, the `arm26-fmu`
//! program (`--exoskeleton`, `--ssp`), `tests/exoskeleton.rs`, `tests/fmu_dependencies.rs`
//! and `tests/cosim_tools.rs`).
//!
//! - input: the cdylib of the `exo_fmu` example (`cargo build --release --example
//!   exo_fmu` puts it in `<target-dir>/release/examples/libexo_fmu.so`);
//! - output: the `.fmu` archive with `modelDescription.xml` from [`description`] and that
//!   library as `binaries/linux64/Exoskeleton.so`, written atomically by
//!   `arm26::master::fmu::package::write_archive` ([`package`]), or its bytes
//!   ([`fmu_bytes`], for an SSP).

#[path = "exo_description.rs"]
#[allow(dead_code)]
pub mod description;

use std::path::{Path, PathBuf};

/// File name of the cdylib cargo builds for the `exo_fmu` example (linux).
pub const CDYLIB_NAME: &str = "libexo_fmu.so";

/// Where cargo puts the exoskeleton cdylib for a profile directory such as
/// `target/release` (`<profile>/examples/libexo_fmu.so`).
pub fn cdylib_in(profile_dir: &Path) -> PathBuf {
    profile_dir.join("examples").join(CDYLIB_NAME)
}

/// Builds the `exo_fmu` cdylib with `cargo` (release, into `target_dir`, from the package
/// at `manifest_dir`) and packages it as `out` (the tests' way to get the FMU; a no-op
/// build when `cargo test --release` has built the example already). Returns the GUID.
#[allow(dead_code)]
pub fn build_and_package(
    cargo: &str,
    manifest_dir: &Path,
    target_dir: &Path,
    out: &Path,
) -> Result<String, String> {
    let built = std::process::Command::new(cargo)
        .args(["build", "--release", "--example", "exo_fmu", "--target-dir"])
        .arg(target_dir)
        .current_dir(manifest_dir)
        .output()
        .map_err(|e| format!("cannot run {cargo} build --example exo_fmu: {e}"))?;
    if !built.status.success() {
        return Err(format!(
            "cargo build --release --example exo_fmu failed:\n{}",
            String::from_utf8_lossy(&built.stderr)
        ));
    }
    package(&cdylib_in(&target_dir.join("release")), out)
}

/// The bytes of the exoskeleton library `so`; the error says how to build it.
pub fn read_binary(so: &Path) -> Result<Vec<u8>, String> {
    std::fs::read(so).map_err(|e| {
        format!(
            "cannot read the exoskeleton binary {}: {e} \
             (build it with `cargo build --release --example exo_fmu`)",
            so.display()
        )
    })
}

/// The bytes of `Exoskeleton.fmu` with the library `binary` (`what` names it in errors).
#[allow(dead_code)]
pub fn fmu_bytes(binary: &[u8], what: &Path) -> Result<Vec<u8>, String> {
    let xml = description::model_description_xml();
    let so_entry = format!("binaries/linux64/{}.so", description::MODEL_IDENTIFIER);
    arm26::master::fmu::package::archive_bytes(
        what,
        &[
            ("modelDescription.xml", xml.as_bytes()),
            (&so_entry, binary),
        ],
    )
}

/// Writes `out` (creating its directory): `modelDescription.xml` and the shared library
/// `so` as `binaries/linux64/Exoskeleton.so`. Returns the GUID written.
pub fn package(so: &Path, out: &Path) -> Result<String, String> {
    let binary = read_binary(so)?;
    let xml = description::model_description_xml();
    let so_entry = format!("binaries/linux64/{}.so", description::MODEL_IDENTIFIER);
    arm26::master::fmu::package::write_archive(
        out,
        &[
            ("modelDescription.xml", xml.as_bytes()),
            (&so_entry, &binary),
        ],
    )?;
    Ok(description::guid().to_owned())
}
