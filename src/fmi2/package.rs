//! Writes `Arm26.fmu`: modelDescription.xml, binaries/linux64/Arm26.so and
//! documentation/index.html, from the compiled library.

use std::io::Write;
use std::path::{Path, PathBuf};

/// The compiled library next to `exe` (a program of this crate): `libarm26.so` beside it or
/// in `deps/`, where `cargo run`/`cargo test` leave the fresh build; the newer one.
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
            "cannot read the library {}: {e} (build it with cargo build --release)",
            lib.display()
        )
    })?;
    let xml = super::model_description_xml();
    let html = super::documentation::index_html();
    write_archive(
        out,
        &[
            ("modelDescription.xml", xml.as_bytes()),
            ("binaries/linux64/Arm26.so", &so),
            ("documentation/index.html", html.as_bytes()),
        ],
    )
}
