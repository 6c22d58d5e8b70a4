//! Packages `Arm26.fmu` from the release build of the library (`crates/arm26-fmu`).
//!
//! `cargo run --release --bin arm26-fmu [-- --out target/fmu/Arm26.fmu]` writes the FMU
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
    let lib = match lib {
        Some(l) => l,
        None => arm26::master::fmu::package::find_library(
            &std::env::current_exe().map_err(|e| format!("cannot locate this program: {e}"))?,
        ),
    };
    arm26::master::fmu::package::write_fmu(&lib, &out)?;
    println!(
        "wrote {} (GUID {})",
        out.display(),
        arm26::master::fmu::package::guid()?
    );
    Ok(())
}
