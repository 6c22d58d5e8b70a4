//! Build script of the `arm26` package:
//! 1. compiles the importer's variadic FMI logger (`src/master/fmu/logger.c`);
//! 2. with the `master` feature (the CLI), builds the FMU binary of `crates/arm26-fmu`
//!    (release, for the same target) in a target directory of its own and hands its path
//!    to the compiler as `ARM26_EMBEDDED_LIBRARY`, so the `arm26` program carries the
//!    library it packages `Arm26.fmu` from: a copied or `cargo install`ed binary needs no
//!    `libarm26.so` beside it. If that build fails, the program is built without it (a
//!    warning says so) and finds the library beside itself as before.
//!
//! The nested build runs with the environment cargo gives build scripts cleaned of what
//! belongs to this package's compilation (its features, flags and wrappers), and shares
//! the outer build's jobserver, so the two never run more jobs than asked for.

use std::path::{Path, PathBuf};
use std::process::Command;

fn main() {
    println!("cargo:rerun-if-changed=src/master/fmu/logger.c");
    cc::Build::new()
        .file("src/master/fmu/logger.c")
        .warnings(true)
        .extra_warnings(true)
        .compile("arm26_master_logger");
    println!("cargo:rustc-check-cfg=cfg(arm26_embedded)");
    if std::env::var_os("CARGO_FEATURE_MASTER").is_some() {
        match embedded_library() {
            Ok(lib) => {
                println!("cargo:rustc-env=ARM26_EMBEDDED_LIBRARY={}", lib.display());
                println!("cargo:rustc-cfg=arm26_embedded");
            }
            Err(e) => println!(
                "cargo:warning=arm26: the FMU library is not embedded ({e}); the program will look for it beside itself"
            ),
        }
    }
}

/// Builds `crates/arm26-fmu` and returns the path of its cdylib.
fn embedded_library() -> Result<PathBuf, String> {
    let var = |k: &str| std::env::var(k).map_err(|_| format!("{k} is not set"));
    let root = PathBuf::from(var("CARGO_MANIFEST_DIR")?);
    for p in [
        "crates/arm26-fmu/src",
        "crates/arm26-fmu/Cargo.toml",
        "crates/fmi2-export/src",
        "crates/fmi2-export/Cargo.toml",
        "src/model",
        "src/solver",
        "src/control",
        "src/simulation.rs",
        "src/reference.rs",
        "src/lib.rs",
        "Cargo.toml",
        "Cargo.lock",
    ] {
        println!("cargo:rerun-if-changed={}", root.join(p).display());
    }
    // OUT_DIR is <target>/[<triple>/]<profile>/build/arm26-<hash>/out
    let out = PathBuf::from(var("OUT_DIR")?);
    let target_dir = out
        .ancestors()
        .find(|a| a.join("CACHEDIR.TAG").exists())
        .map(Path::to_path_buf)
        .or_else(|| out.ancestors().nth(5).map(Path::to_path_buf))
        .ok_or("cannot find the target directory")?;
    let nested = target_dir.join("fmu-embedded");
    let target = var("TARGET")?;
    let host = var("HOST")?;
    let mut cmd = Command::new(var("CARGO")?);
    cmd.arg("build")
        .arg("--release")
        .arg("--quiet")
        .args(["-p", "arm26-fmu"])
        .arg("--manifest-path")
        .arg(root.join("Cargo.toml"))
        .arg("--target-dir")
        .arg(&nested);
    if target != host {
        cmd.args(["--target", &target]);
    }
    for (k, _) in std::env::vars_os() {
        let k = k.to_string_lossy().into_owned();
        let ours = k.starts_with("CARGO_FEATURE_")
            || k.starts_with("CARGO_CFG_")
            || k.starts_with("CARGO_PKG_")
            || k.starts_with("CARGO_MANIFEST_")
            || k.starts_with("DEP_");
        let flags = matches!(
            k.as_str(),
            "RUSTC_WORKSPACE_WRAPPER"
                | "RUSTC_WRAPPER"
                | "CARGO_ENCODED_RUSTFLAGS"
                | "RUSTFLAGS"
                | "CARGO_TARGET_DIR"
                | "CARGO_BUILD_TARGET_DIR"
                | "CARGO_PRIMARY_PACKAGE"
                | "OUT_DIR"
                | "TARGET"
                | "HOST"
                | "PROFILE"
                | "OPT_LEVEL"
                | "DEBUG"
                | "NUM_JOBS"
                | "RUSTC_LINKER"
                | "CLIPPY_ARGS"
                | "CLIPPY_CONF_DIR"
        );
        if ours || flags {
            cmd.env_remove(&k);
        }
    }
    let status = cmd.status().map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build -p arm26-fmu: {status}"));
    }
    let os = var("CARGO_CFG_TARGET_OS")?;
    let file = match os.as_str() {
        "windows" => "arm26.dll",
        "macos" | "ios" => "libarm26.dylib",
        _ => "libarm26.so",
    };
    let dir = if target != host {
        nested.join(&target).join("release")
    } else {
        nested.join("release")
    };
    let lib = dir.join(file);
    if lib.exists() {
        Ok(lib)
    } else {
        Err(format!("{} was not built", lib.display()))
    }
}
