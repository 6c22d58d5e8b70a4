//! Packages `Arm26.fmu` from the release build of the library (`crates/arm26-fmu`).
//!
//! `cargo run --release --bin arm26-fmu [-- --out target/fmu/Arm26.fmu]` writes the FMU
//! from the library built into this program (`build.rs`; else the one beside it, or
//! `--library FILE`)
//! (modelDescription.xml, binaries/linux64/Arm26.so, documentation/index.html); the
//! description and the page are the committed `fmu/` files, which the FMU crate's tests
//! regenerate from its variable table.
//!
//! `cargo run --release --bin arm26-fmu -- --all-platforms [--out target/fmu/Arm26.fmu]`
//! cross-builds the library for every platform of
//! [`arm26::master::fmu::package::Platform`] (linux64 on glibc 2.17, win64, darwin64 as
//! one universal x86_64 + arm64 dylib, aarch64-linux on glibc 2.17) into
//! `target/platforms` (`--target-dir DIR`) and packages all of them; `--platforms
//! linux64,win64` picks some. `--exoskeleton` does the same for `Exoskeleton.fmu` (the
//! `exo_fmu` example; default output `target/fmu/Exoskeleton.fmu`). The tools: `cargo
//! zigbuild` with zig (Linux, macOS), `x86_64-w64-mingw32-gcc` (Windows) and the rustup
//! targets; a missing one is named with how to install it (`.ci/platforms` installs all).

use arm26::master::fmu::package::{self, Cdylib, CrossBuild, Platform};
use std::path::{Path, PathBuf};

#[path = "../../examples/exoskeleton/exo_description.rs"]
#[allow(dead_code)]
mod exo_description;

const USAGE: &str = "usage: arm26-fmu [--out FILE.fmu] [--library libarm26.so]
       arm26-fmu --all-platforms | --platforms LIST  [--exoskeleton] [--out FILE.fmu] [--target-dir DIR]

  without --all-platforms/--platforms: Arm26.fmu with binaries/linux64 from this build
  --all-platforms   cross-build and package linux64 (glibc 2.17), win64, darwin64
                    (universal x86_64 + arm64) and aarch64-linux (glibc 2.17)
  --platforms LIST  the same for some of them (comma-separated folder names)
  --exoskeleton     package Exoskeleton.fmu (the exo_fmu example) instead of Arm26.fmu
  --target-dir DIR  target directory of the cross builds (default target/platforms)";

fn main() {
    if let Err(e) = run() {
        eprintln!("arm26-fmu: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), String> {
    let mut out: Option<PathBuf> = None;
    let mut lib: Option<PathBuf> = None;
    let mut platforms: Option<Vec<Platform>> = None;
    let mut exoskeleton = false;
    let mut target_dir: Option<PathBuf> = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = |flag: &str| args.next().ok_or(format!("{flag} needs a value"));
        match a.as_str() {
            "--out" => out = Some(value("--out")?.into()),
            "--library" => lib = Some(value("--library")?.into()),
            "--target-dir" => target_dir = Some(value("--target-dir")?.into()),
            "--all-platforms" => platforms = Some(Platform::ALL.to_vec()),
            "--platforms" => {
                let list = value("--platforms")?;
                let picked = list
                    .split(',')
                    .map(|f| {
                        Platform::from_folder(f.trim()).ok_or(format!(
                            "unknown platform {f:?} (one of {})",
                            Platform::ALL.map(Platform::folder).join(", ")
                        ))
                    })
                    .collect::<Result<Vec<_>, _>>()?;
                platforms = Some(picked);
            }
            "--exoskeleton" => exoskeleton = true,
            "-h" | "--help" => {
                println!("{USAGE}");
                return Ok(());
            }
            other => return Err(format!("unknown argument {other:?} (see --help)")),
        }
    }
    let Some(platforms) = platforms else {
        if exoskeleton || target_dir.is_some() {
            return Err(
                "--exoskeleton and --target-dir go with --all-platforms or --platforms".into(),
            );
        }
        return linux_only(lib, out.unwrap_or_else(|| "target/fmu/Arm26.fmu".into()));
    };
    if lib.is_some() {
        return Err(
            "--library packages one linux64 binary: not with --all-platforms/--platforms".into(),
        );
    }
    let workspace = Path::new(env!("CARGO_MANIFEST_DIR"));
    let cross = CrossBuild::new(
        workspace,
        &target_dir.unwrap_or_else(|| workspace.join("target/platforms")),
    );
    cross.check_tools(&platforms)?;
    let (what, name) = if exoskeleton {
        (Cdylib::EXOSKELETON, exo_description::MODEL_IDENTIFIER)
    } else {
        (Cdylib::ARM26, "Arm26")
    };
    let out = out.unwrap_or_else(|| format!("target/fmu/{name}.fmu").into());
    let mut binaries = Vec::new();
    for &p in &platforms {
        let started = std::time::Instant::now();
        eprintln!(
            "arm26-fmu: building {name} for {} ({})",
            p.folder(),
            p.cargo_target()
        );
        let file = cross.build(p, what)?;
        let bytes =
            std::fs::read(&file).map_err(|e| format!("cannot read {}: {e}", file.display()))?;
        eprintln!(
            "arm26-fmu: {} -> {} ({} bytes, {:.1} s)",
            file.display(),
            p.entry(name),
            bytes.len(),
            started.elapsed().as_secs_f64()
        );
        binaries.push((p, bytes));
    }
    let guid = if exoskeleton {
        let xml = exo_description::model_description_xml();
        package::write_fmu_with(
            name,
            &[("modelDescription.xml", xml.as_bytes())],
            &binaries,
            &out,
        )?;
        exo_description::guid().to_owned()
    } else {
        package::write_fmu_platforms(&binaries, &out)?;
        package::guid()?
    };
    println!(
        "wrote {} (GUID {guid}; binaries/{})",
        out.display(),
        platforms
            .iter()
            .map(|p| p.folder())
            .collect::<Vec<_>>()
            .join(", binaries/")
    );
    Ok(())
}

/// The everyday packaging: `Arm26.fmu` with `binaries/linux64` only.
fn linux_only(lib: Option<PathBuf>, out: PathBuf) -> Result<(), String> {
    match lib {
        Some(l) => package::write_fmu(&l, &out)?,
        None => {
            let exe =
                std::env::current_exe().map_err(|e| format!("cannot locate this program: {e}"))?;
            package::write_fmu_bytes(&package::default_library(&exe)?, &out)?
        }
    }
    println!("wrote {} (GUID {})", out.display(), package::guid()?);
    Ok(())
}
