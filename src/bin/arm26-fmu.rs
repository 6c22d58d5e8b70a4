//! Packages `Arm26.fmu` from the release build of the library (`crates/arm26-fmu`).
//!
//! `cargo run --release --bin arm26-fmu [-- --out target/fmu/Arm26.fmu]` writes the FMU
//! from the library built into this program (`build.rs`; else the one beside it, or
//! `--library FILE`)
//! (modelDescription.xml, binaries/linux64/Arm26.so, documentation/index.html); the
//! description and the page are the committed `fmu/` files, which the FMU crate's tests
//! regenerate from its variable table.

use std::path::PathBuf;

fn main() {
    if let Err(e) = run() {
        eprintln!("arm26-fmu: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), String> {
    let mut out = PathBuf::from("target/fmu/Arm26.fmu");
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
            "--library" => lib = Some(value("--library")?),
            "-h" | "--help" => {
                println!("usage: arm26-fmu [--out FILE.fmu] [--library libarm26.so]");
                return Ok(());
            }
            other => return Err(format!("unknown argument {other:?} (see --help)")),
        }
    }
    use arm26::master::fmu::package;
    match lib {
        Some(l) => package::write_fmu(&l, &out)?,
        None => {
            let exe =
                std::env::current_exe().map_err(|e| format!("cannot locate this program: {e}"))?;
            package::write_fmu_bytes(&package::default_library(&exe)?, &out)?
        }
    }
    println!(
        "wrote {} (GUID {})",
        out.display(),
        arm26::master::fmu::package::guid()?
    );
    Ok(())
}
