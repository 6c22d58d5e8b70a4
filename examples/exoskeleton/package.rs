//! Packages `Exoskeleton.fmu` (used through `#[path]` by `couple.rs` and
//! `tests/exoskeleton.rs`): `modelDescription.xml` from [`description`] and the cdylib of
//! the `exo_fmu` example as `binaries/linux64/Exoskeleton.so`.
//!
//! Build the binary first: `cargo build --release --example exo_fmu`; it lands in
//! `<target-dir>/release/examples/libexo_fmu.so`.

#[path = "exo_description.rs"]
#[allow(dead_code)]
pub mod description;

use std::io::Write;
use std::path::{Path, PathBuf};

/// File name of the cdylib cargo builds for the `exo_fmu` example (linux).
pub const CDYLIB_NAME: &str = "libexo_fmu.so";

/// Where cargo puts the exoskeleton cdylib for a profile directory such as
/// `target/release` (`<profile>/examples/libexo_fmu.so`).
pub fn cdylib_in(profile_dir: &Path) -> PathBuf {
    profile_dir.join("examples").join(CDYLIB_NAME)
}

/// Writes `out` (creating its directory): `modelDescription.xml` and the shared library
/// `so` as `binaries/linux64/Exoskeleton.so`. Returns the GUID written.
pub fn package(so: &Path, out: &Path) -> Result<String, String> {
    let binary = std::fs::read(so).map_err(|e| {
        format!(
            "cannot read the exoskeleton binary {}: {e} \
             (build it with `cargo build --release --example exo_fmu`)",
            so.display()
        )
    })?;
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let file =
        std::fs::File::create(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    let xml = description::model_description_xml();
    let so_entry = format!("binaries/linux64/{}.so", description::MODEL_IDENTIFIER);
    let entries: [(&str, &[u8]); 2] = [
        ("modelDescription.xml", xml.as_bytes()),
        (&so_entry, &binary),
    ];
    for (name, data) in entries {
        zip.start_file(name, opts)
            .map_err(|e| format!("{}: zip {name}: {e}", out.display()))?;
        zip.write_all(data)
            .map_err(|e| format!("{}: zip {name}: {e}", out.display()))?;
    }
    zip.finish()
        .map_err(|e| format!("{}: zip: {e}", out.display()))?;
    Ok(description::guid())
}
