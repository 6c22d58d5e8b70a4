//! Running the real `arm26` binary as a process (tests/cli_safety.rs, tests/sweeps.rs).

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

/// A scratch folder `name` under the tests' temporary folder, emptied, with `tmp/` in it.
pub fn scratch(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(d.join("tmp")).expect("scratch");
    d
}

/// `arm26 ARGS` with TMPDIR inside `dir` (so its unpacked FMUs can be counted), output
/// captured.
pub fn arm26(dir: &Path, args: &[&str]) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_arm26"));
    c.args(args)
        .env("TMPDIR", dir.join("tmp"))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    c
}

/// Standard output and error of a finished process, as text.
pub fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}
