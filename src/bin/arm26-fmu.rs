//! Packages `Arm26.fmu` from the release build of the library.
//!
//! `cargo run --release --bin arm26-fmu [-- --out target/fmu/Arm26.fmu]` writes the FMU
//! (modelDescription.xml, binaries/linux64/Arm26.so, documentation/index.html);
//! `--write-description PATH` also writes the model description there (used to refresh
//! the committed `fmu/modelDescription.xml`).

use std::io::Write;
use std::path::{Path, PathBuf};

fn main() {
    if let Err(e) = run() {
        eprintln!("arm26-fmu: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), String> {
    let mut out = PathBuf::from("target/fmu/Arm26.fmu");
    let mut description: Option<PathBuf> = None;
    let mut lib: Option<PathBuf> = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = |flag: &str| {
            args.next()
                .map(PathBuf::from)
                .ok_or(format!("{flag} needs a path"))
        };
        match a.as_str() {
            "--out" => out = value("--out")?,
            "--write-description" => description = Some(value("--write-description")?),
            "--library" => lib = Some(value("--library")?),
            "-h" | "--help" => {
                println!("usage: arm26-fmu [--out FILE.fmu] [--library libarm26.so] [--write-description FILE.xml]");
                return Ok(());
            }
            other => return Err(format!("unknown argument {other:?} (see --help)")),
        }
    }
    let lib = match lib {
        Some(l) => l,
        None => {
            // next to this program, or in deps/ where `cargo test` and `cargo run` leave the
            // fresh build without copying it up: take the newer
            let exe =
                std::env::current_exe().map_err(|e| format!("cannot locate this program: {e}"))?;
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
    };
    let so = std::fs::read(&lib).map_err(|e| {
        format!(
            "cannot read the library {}: {e} (build it with cargo build --release)",
            lib.display()
        )
    })?;
    let xml = arm26::fmi2::model_description_xml();
    if let Some(p) = &description {
        std::fs::write(p, &xml).map_err(|e| format!("cannot write {}: {e}", p.display()))?;
    }
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let file =
        std::fs::File::create(&out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    let html = arm26::fmi2::documentation::index_html();
    let entries: [(&str, &[u8]); 3] = [
        ("modelDescription.xml", xml.as_bytes()),
        ("binaries/linux64/Arm26.so", &so),
        ("documentation/index.html", html.as_bytes()),
    ];
    for (name, data) in entries {
        zip.start_file(name, opts)
            .map_err(|e| format!("zip {name}: {e}"))?;
        zip.write_all(data)
            .map_err(|e| format!("zip {name}: {e}"))?;
    }
    zip.finish().map_err(|e| format!("zip: {e}"))?;
    println!("wrote {} (GUID {})", out.display(), arm26::fmi2::guid());
    Ok(())
}
