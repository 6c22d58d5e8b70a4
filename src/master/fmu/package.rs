//! Writes `Arm26.fmu`: modelDescription.xml, binaries/linux64/Arm26.so and
//! documentation/index.html, from the compiled library of `crates/arm26-fmu` and the
//! description and page generated from its variable table (committed in `fmu/`, checked
//! against the table by that crate's tests).

use std::io::Write;
use std::path::{Path, PathBuf};

/// The model description of the FMU (`fmu/modelDescription.xml`).
pub const MODEL_DESCRIPTION: &str = include_str!("../../../fmu/modelDescription.xml");

/// The documentation page of the FMU (`fmu/documentation/index.html`).
pub const DOCUMENTATION: &str = include_str!("../../../fmu/documentation/index.html");

/// The GUID of [`MODEL_DESCRIPTION`].
pub fn guid() -> Result<String, String> {
    crate::master::fmu::description::parse(MODEL_DESCRIPTION)
        .map(|d| d.guid)
        .map_err(|e| format!("fmu/modelDescription.xml: {e}"))
}

/// The FMU library built into this program (see `build.rs`), if the build could make it.
#[cfg(arm26_embedded)]
pub const EMBEDDED_LIBRARY: Option<&[u8]> = Some(include_bytes!(env!("ARM26_EMBEDDED_LIBRARY")));
/// The FMU library built into this program (see `build.rs`), if the build could make it.
#[cfg(not(arm26_embedded))]
pub const EMBEDDED_LIBRARY: Option<&[u8]> = None;

/// The library `Arm26.fmu` is packaged from when none is named: the one built into this
/// program, else the one beside the executable `exe` ([`find_library`]).
pub fn default_library(exe: &Path) -> Result<std::borrow::Cow<'static, [u8]>, String> {
    match EMBEDDED_LIBRARY {
        Some(b) => Ok(std::borrow::Cow::Borrowed(b)),
        None => {
            let lib = find_library(exe);
            std::fs::read(&lib).map(std::borrow::Cow::Owned).map_err(|e| {
                format!(
                    "cannot read the library {}: {e} (this program was built without its FMU library; build it with cargo build --release at the workspace root)",
                    lib.display()
                )
            })
        }
    }
}

/// The compiled library next to `exe` (a program of this workspace): `libarm26.so` beside
/// it or in `deps/`, where `cargo run`/`cargo test` leave the fresh build; the newer one.
pub fn find_library(exe: &Path) -> PathBuf {
    let dir = exe.parent().unwrap_or(Path::new("."));
    let candidates = [
        dir.join("libarm26.so"),
        dir.join("deps").join("libarm26.so"),
    ];
    let modified = |p: &PathBuf| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    candidates
        .iter()
        .filter(|p| modified(p).is_some())
        .max_by_key(|p| modified(p))
        .cloned()
        .unwrap_or_else(|| candidates[0].clone())
}

/// Writes the archive `out` (creating its directory) with `entries` (name, bytes), deflated,
/// forward slashes as given: the one writer behind every `.fmu` this repository builds.
pub fn write_archive(out: &Path, entries: &[(&str, &[u8])]) -> Result<(), String> {
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let file =
        std::fs::File::create(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    for (name, data) in entries {
        zip.start_file(*name, opts)
            .map_err(|e| format!("{}: {name}: {e}", out.display()))?;
        zip.write_all(data)
            .map_err(|e| format!("{}: {name}: {e}", out.display()))?;
    }
    zip.finish()
        .map_err(|e| format!("{}: {e}", out.display()))?;
    Ok(())
}

/// Packages the library at `lib` into the FMU `out`.
pub fn write_fmu(lib: &Path, out: &Path) -> Result<(), String> {
    let so = std::fs::read(lib).map_err(|e| {
        format!(
            "cannot read the library {}: {e} (build it with cargo build --release at the workspace root)",
            lib.display()
        )
    })?;
    write_fmu_bytes(&so, out)
}

/// Packages the library `so` (its bytes) into the FMU `out`.
pub fn write_fmu_bytes(so: &[u8], out: &Path) -> Result<(), String> {
    let xml = MODEL_DESCRIPTION;
    let html = DOCUMENTATION;
    write_archive(
        out,
        &[
            ("modelDescription.xml", xml.as_bytes()),
            ("binaries/linux64/Arm26.so", so),
            ("documentation/index.html", html.as_bytes()),
        ],
    )
}
