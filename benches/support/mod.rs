//! Shared by the benchmarks: the real `Arm26.fmu`, packaged by the project's own packaging
//! command from the library built for this run.

/// Packages `Arm26.fmu` into the temp directory (`tag` keeps concurrent benches apart).
pub fn package(tag: &str) -> std::path::PathBuf {
    let out = std::env::temp_dir().join(format!("arm26-{tag}-{}.fmu", std::process::id()));
    let ok = std::process::Command::new(env!("CARGO_BIN_EXE_arm26-fmu"))
        .arg("--out")
        .arg(&out)
        .stdout(std::process::Stdio::null())
        .status()
        .map(|s| s.success())
        .unwrap_or(false);
    assert!(ok, "packaging Arm26.fmu failed");
    out
}
