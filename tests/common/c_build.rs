//! Building the repository's C sources against `include/arm26.h`, the official
//! `fmi2Functions.h` and the binary of the real `Arm26.fmu` (tests/c_programs.rs with the
//! sanitizers, tests/valgrind_c.rs without).

use std::path::{Path, PathBuf};
use std::process::Command;

/// A fresh directory `<tag>-<pid>` holding `libarm26.so` = the FMU's
/// `binaries/linux64/Arm26.so`.
pub fn lib_dir(tag: &str) -> PathBuf {
    let fmu = super::load_fmu();
    let dir =
        PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    std::fs::copy(
        fmu.dir().join("binaries/linux64/Arm26.so"),
        dir.join("libarm26.so"),
    )
    .expect("copy");
    dir
}

/// Compiles `src` (relative to the repository) with `-std=c11 -Wall -Wextra -Wpedantic
/// -Werror` plus `flags`, linked to `lib/libarm26.so`, into `exe`; panics with the
/// compiler's output on failure.
pub fn build(src: &str, lib: &Path, exe: &Path, flags: &[&str]) {
    let root = env!("CARGO_MANIFEST_DIR");
    let out = Command::new("cc")
        .args(["-std=c11", "-Wall", "-Wextra", "-Wpedantic", "-Werror"])
        .args(flags)
        .arg(format!("-I{root}/include"))
        .arg(format!("-I{root}/include/fmi2"))
        .arg(format!("{root}/{src}"))
        .arg(format!("-L{}", lib.display()))
        .arg("-larm26")
        .arg(format!("-Wl,-rpath,{}", lib.display()))
        .arg("-o")
        .arg(exe)
        .output()
        .expect("cc");
    assert!(
        out.status.success(),
        "compiling {src} failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
