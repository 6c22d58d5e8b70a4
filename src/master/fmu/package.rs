//! Writes `Arm26.fmu`: modelDescription.xml, binaries/linux64/Arm26.so and
//! documentation/index.html, from the compiled library of `crates/arm26-fmu` and the
//! description and page generated from its variable table (committed in `fmu/`, checked
//! against the table by that crate's tests).
//!
//! `Controller.fmu` ([`write_controller_fmu`]): the committed
//! `crates/controller-fmu/fmu/modelDescription.xml`, the library `libcontroller.so` of
//! `crates/controller-fmu` as `binaries/linux64/Controller.so` (found beside the program:
//! [`find_library_named`], not built into it, so `cargo build` stays as it was) and the
//! resources the caller generates (`resources/reference.csv`, the spindle reference λ,
//! λ̇ of the control setting's reference flexion: see `arm26::master::ssp`).
//!
//! The multi-platform FMUs ([`Platform`], [`CrossBuild`], [`write_fmu_platforms`]):
//! binaries for `linux64` (x86_64, glibc 2.17), `win64`, `darwin64` (one universal
//! x86_64 + arm64 dylib) and `aarch64-linux` (glibc 2.17), cross-built from an x86_64
//! Linux machine with `cargo zigbuild` (Linux), the mingw-w64 linker (Windows) and
//! rustc's own `rust-lld` as ld64 against zig's `libSystem.tbd` (macOS: see
//! [`CrossBuild::build`]). FMI 2.0 standardizes only `win32`/`win64`/`linux32`/
//! `linux64`/`darwin32`/`darwin64` (32/64 meaning x86/x86_64); FMI 2.0.5 says any other
//! platform uses the FMI 3.0 platform tuple, hence `binaries/aarch64-linux`. (fmpy 0.3.32 loads an FMI 2.0
//! binary from `binaries/linux64` on ARM Linux too; an importer there that does so needs
//! the library path given, e.g. `FMU2Slave(libraryPath=...)`.)
//!
//! Every archive is assembled in memory and written with
//! [`crate::master::files::write_atomic`]: an interrupted packaging leaves the previous
//! file or none, never a truncated one.

use std::io::Write;
use std::path::{Path, PathBuf};

/// The model description of the FMU (`fmu/modelDescription.xml`).
pub const MODEL_DESCRIPTION: &str = include_str!("../../../fmu/modelDescription.xml");

/// The documentation page of the FMU (`fmu/documentation/index.html`).
pub const DOCUMENTATION: &str = include_str!("../../../fmu/documentation/index.html");

/// The model identifier of `Controller.fmu` (`binaries/<platform>/Controller.so`).
pub const CONTROLLER_MODEL_IDENTIFIER: &str = "Controller";

/// The model description of `Controller.fmu`, committed by its crate
/// (`crates/controller-fmu/fmu/modelDescription.xml`, drift-tested there).
pub const CONTROLLER_MODEL_DESCRIPTION: &str =
    include_str!("../../../crates/controller-fmu/fmu/modelDescription.xml");

/// The file cargo builds for `crates/controller-fmu` on Linux.
pub const CONTROLLER_LIBRARY: &str = "libcontroller.so";

/// The GUID of [`CONTROLLER_MODEL_DESCRIPTION`].
pub fn controller_guid() -> Result<String, String> {
    crate::master::fmu::description::parse(CONTROLLER_MODEL_DESCRIPTION)
        .map(|d| d.guid)
        .map_err(|e| format!("crates/controller-fmu/fmu/modelDescription.xml: {e}"))
}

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
    find_library_named(exe, "libarm26.so")
}

/// The library `file` of this workspace next to `exe`: beside it or in `deps/` (where
/// `cargo build` and `cargo test` leave a fresh build), the newer one; the path beside
/// `exe` when neither exists.
pub fn find_library_named(exe: &Path, file: &str) -> PathBuf {
    let dir = exe.parent().unwrap_or(Path::new("."));
    let candidates = [dir.join(file), dir.join("deps").join(file)];
    let modified = |p: &PathBuf| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    candidates
        .iter()
        .filter(|p| modified(p).is_some())
        .max_by_key(|p| modified(p))
        .cloned()
        .unwrap_or_else(|| candidates[0].clone())
}

/// The bytes of a zip archive with `entries` (name, bytes), deflated, forward slashes as
/// given (`what` names the archive in errors).
pub fn archive_bytes(what: &Path, entries: &[(&str, &[u8])]) -> Result<Vec<u8>, String> {
    let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    for (name, data) in entries {
        zip.start_file(*name, opts)
            .map_err(|e| format!("{}: {name}: {e}", what.display()))?;
        zip.write_all(data)
            .map_err(|e| format!("{}: {name}: {e}", what.display()))?;
    }
    let cursor = zip
        .finish()
        .map_err(|e| format!("{}: {e}", what.display()))?;
    Ok(cursor.into_inner())
}

/// Writes the archive `out` (creating its directory) with `entries` (name, bytes), deflated,
/// forward slashes as given, atomically: the one writer behind every `.fmu` and `.ssp` this
/// repository builds.
pub fn write_archive(out: &Path, entries: &[(&str, &[u8])]) -> Result<(), String> {
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let bytes = archive_bytes(out, entries)?;
    crate::master::files::write_atomic(out, &bytes, false)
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
    let bytes = fmu_bytes(so, out)?;
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    crate::master::files::write_atomic(out, &bytes, false)
}

/// The bytes of `Arm26.fmu` with the library `so` as `binaries/linux64/Arm26.so` (`what`
/// names it in errors).
pub fn fmu_bytes(so: &[u8], what: &Path) -> Result<Vec<u8>, String> {
    archive_bytes(
        what,
        &[
            ("modelDescription.xml", MODEL_DESCRIPTION.as_bytes()),
            ("binaries/linux64/Arm26.so", so),
            ("documentation/index.html", DOCUMENTATION.as_bytes()),
        ],
    )
}

/// A platform a multi-platform FMU ships a binary for: its folder under `binaries/`, its
/// library file and how it is cross-built from an x86_64 Linux machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Platform {
    /// `binaries/linux64`: x86_64 Linux, linked against glibc 2.17 (`cargo zigbuild`).
    Linux64,
    /// `binaries/win64`: x86_64 Windows (`cargo build` with the mingw-w64 linker).
    Win64,
    /// `binaries/darwin64`: one universal (x86_64 + arm64) macOS dylib, each architecture
    /// linked by `rust-lld` as ld64 (see [`CrossBuild::build`]) and merged here
    /// ([`universal_macho`]); FMI 2.0 importers load `darwin64` on both.
    Darwin64,
    /// `binaries/aarch64-linux`: 64-bit ARM Linux, glibc 2.17 (`cargo zigbuild`); the FMI
    /// 3.0 platform tuple, which FMI 2.0.5 prescribes for platforms FMI 2.0 does not name.
    Aarch64Linux,
}

impl Platform {
    /// Every platform, in the order they are built and packaged.
    pub const ALL: [Platform; 4] = [
        Platform::Linux64,
        Platform::Win64,
        Platform::Darwin64,
        Platform::Aarch64Linux,
    ];

    /// The folder under `binaries/`.
    pub fn folder(self) -> &'static str {
        match self {
            Platform::Linux64 => "linux64",
            Platform::Win64 => "win64",
            Platform::Darwin64 => "darwin64",
            Platform::Aarch64Linux => "aarch64-linux",
        }
    }

    /// The platform of a `binaries/` folder name ([`Platform::folder`]).
    pub fn from_folder(name: &str) -> Option<Platform> {
        Platform::ALL.into_iter().find(|p| p.folder() == name)
    }

    /// The shared-library extension FMI 2.0 gives the platform.
    pub fn extension(self) -> &'static str {
        match self {
            Platform::Linux64 | Platform::Aarch64Linux => "so",
            Platform::Win64 => "dll",
            Platform::Darwin64 => "dylib",
        }
    }

    /// The archive entry of the binary of `model_identifier`:
    /// `binaries/<folder>/<model_identifier>.<extension>`.
    pub fn entry(self, model_identifier: &str) -> String {
        format!(
            "binaries/{}/{model_identifier}.{}",
            self.folder(),
            self.extension()
        )
    }

    /// The `--target` handed to cargo (with `cargo zigbuild`'s glibc suffix on Linux;
    /// darwin64 builds each of [`Platform::rust_targets`] and names the merged file's
    /// folder `universal2-apple-darwin`, as cargo-zigbuild does).
    pub fn cargo_target(self) -> &'static str {
        match self {
            Platform::Linux64 => "x86_64-unknown-linux-gnu.2.17",
            Platform::Win64 => "x86_64-pc-windows-gnu",
            Platform::Darwin64 => "universal2-apple-darwin",
            Platform::Aarch64Linux => "aarch64-unknown-linux-gnu.2.17",
        }
    }

    /// The Rust targets (rustup) the build needs.
    pub fn rust_targets(self) -> &'static [&'static str] {
        match self {
            Platform::Linux64 => &["x86_64-unknown-linux-gnu"],
            Platform::Win64 => &["x86_64-pc-windows-gnu"],
            Platform::Darwin64 => &["x86_64-apple-darwin", "aarch64-apple-darwin"],
            Platform::Aarch64Linux => &["aarch64-unknown-linux-gnu"],
        }
    }

    /// Whether the build goes through cargo-zigbuild (else plain `cargo build`): `cargo
    /// zigbuild`, or `cargo-zigbuild rustc` for darwin64 (zig compiles the build
    /// scripts' C, `rust-lld` links: see [`CrossBuild::build`]).
    pub fn uses_zig(self) -> bool {
        self != Platform::Win64
    }

    /// The folder under the target directory where cargo leaves the build's output.
    fn output_triple(self) -> &'static str {
        let t = self.cargo_target();
        t.split_once(".2.").map_or(t, |(triple, _)| triple)
    }

    /// The file cargo writes for a cdylib whose library is `lib_name`.
    pub fn library_file(self, lib_name: &str) -> String {
        match self {
            Platform::Linux64 | Platform::Aarch64Linux => format!("lib{lib_name}.so"),
            Platform::Win64 => format!("{lib_name}.dll"),
            Platform::Darwin64 => format!("lib{lib_name}.dylib"),
        }
    }
}

/// A cdylib of this workspace to cross-build.
#[derive(Debug, Clone, Copy)]
pub enum Cdylib<'a> {
    /// The library `lib` of the workspace package `package` (`crates/arm26-fmu`: package
    /// `arm26-fmu`, library `arm26`).
    Package {
        /// The cargo package (`-p`).
        package: &'a str,
        /// Its library name (the file is `lib<lib>.so`, `<lib>.dll`, ...).
        lib: &'a str,
    },
    /// The cdylib `name` of the single source file `source` (relative to the workspace)
    /// whose one dependency is the export crate (`crates/fmi2-export`): the `exo_fmu`
    /// example. It is built from a manifest of its own written under the target directory
    /// (`<target-dir>/standalone/<name>/Cargo.toml`, with the workspace's `Cargo.lock`
    /// and `[profile.release]`), because the example itself needs the root package's
    /// `master` feature: the whole master and, through `build.rs`, the Arm26 library once
    /// more for every target, about 5 minutes a target on 2 cores instead of seconds.
    Standalone {
        /// The library name (the file is `lib<name>.so`, `<name>.dll`, ...).
        name: &'a str,
        /// The crate root, relative to the workspace.
        source: &'a str,
    },
}

impl Cdylib<'_> {
    /// The Arm26 FMU binary (`crates/arm26-fmu`).
    pub const ARM26: Cdylib<'static> = Cdylib::Package {
        package: "arm26-fmu",
        lib: "arm26",
    };
    /// The Controller FMU binary (`crates/controller-fmu`).
    pub const CONTROLLER: Cdylib<'static> = Cdylib::Package {
        package: "controller-fmu",
        lib: "controller",
    };
    /// The Exoskeleton FMU binary (the source of the `exo_fmu` example).
    pub const EXOSKELETON: Cdylib<'static> = Cdylib::Standalone {
        name: "exo_fmu",
        source: "examples/exoskeleton/exo_fmu.rs",
    };
}

/// Cross-builds the FMU binaries of the workspace at `workspace` into `target_dir` (a
/// target directory of their own, so the everyday builds are not disturbed).
#[derive(Debug, Clone)]
pub struct CrossBuild {
    /// The cargo program (`$CARGO` when run by cargo, else `cargo`).
    pub cargo: PathBuf,
    /// The workspace root (holding `Cargo.toml`).
    pub workspace: PathBuf,
    /// The target directory of the cross builds.
    pub target_dir: PathBuf,
}

/// `program` as found on `PATH` (a name with a `/` is taken as a path).
fn on_path(program: &str) -> Option<PathBuf> {
    if program.contains('/') {
        let p = PathBuf::from(program);
        return p.is_file().then_some(p);
    }
    std::env::split_paths(&std::env::var_os("PATH")?)
        .map(|d| d.join(program))
        .find(|p| p.is_file())
}

/// Whether `cmd` runs and exits 0 (output discarded).
fn runs(cmd: &mut std::process::Command) -> bool {
    cmd.stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

/// The mingw-w64 C compiler and linker of the Windows build.
pub const MINGW_GCC: &str = "x86_64-w64-mingw32-gcc";

impl CrossBuild {
    /// Cross builds of `workspace` into `target_dir`, with `$CARGO` (else `cargo`).
    /// A relative `target_dir` is taken from the current directory (the builds run in
    /// the target directory itself, where a relative path would mean another folder).
    pub fn new(workspace: &Path, target_dir: &Path) -> CrossBuild {
        let target_dir = if target_dir.is_absolute() {
            target_dir.to_path_buf()
        } else {
            std::env::current_dir()
                .map_or_else(|_| target_dir.to_path_buf(), |d| d.join(target_dir))
        };
        CrossBuild {
            cargo: std::env::var_os("CARGO").map_or_else(|| PathBuf::from("cargo"), PathBuf::from),
            workspace: workspace.to_path_buf(),
            target_dir,
        }
    }

    /// Checks that every tool the builds of `platforms` need is there; the error names
    /// each missing one and how to install it.
    pub fn check_tools(&self, platforms: &[Platform]) -> Result<(), String> {
        let mut missing = Vec::new();
        let sysroot =
            std::process::Command::new(std::env::var_os("RUSTC").unwrap_or_else(|| "rustc".into()))
                .args(["--print", "sysroot"])
                .current_dir(&self.workspace)
                .output()
                .ok()
                .filter(|o| o.status.success())
                .map(|o| PathBuf::from(String::from_utf8_lossy(&o.stdout).trim()));
        let mut targets: Vec<&str> = platforms
            .iter()
            .flat_map(|p| p.rust_targets().iter().copied())
            .collect();
        targets.dedup();
        match &sysroot {
            None => missing.push("rustc (cannot run `rustc --print sysroot`)".to_owned()),
            Some(root) => {
                for t in targets {
                    if !root.join("lib/rustlib").join(t).join("lib").is_dir() {
                        missing.push(format!(
                            "the Rust standard library for {t} (install: rustup target add {t})"
                        ));
                    }
                }
            }
        }
        if platforms.iter().any(|p| p.uses_zig())
            && !runs(
                std::process::Command::new(&self.cargo)
                    .args(["zigbuild", "--help"])
                    .current_dir(&self.workspace),
            )
        {
            missing.push(
                "cargo-zigbuild (install: cargo install cargo-zigbuild --locked, or pip install cargo-zigbuild into a venv on PATH)".to_owned(),
            );
        }
        if platforms.iter().any(|p| p.uses_zig()) {
            let zig_bin = std::env::var("CARGO_ZIGBUILD_ZIG_PATH").unwrap_or_else(|_| "zig".into());
            let python =
                std::env::var("CARGO_ZIGBUILD_PYTHON_PATH").unwrap_or_else(|_| "python3".into());
            let zig = runs(std::process::Command::new(&zig_bin).arg("version"))
                || runs(std::process::Command::new(&python).args(["-m", "ziglang", "version"]));
            if !zig {
                missing.push(
                    "zig, for cargo zigbuild: neither `zig` on PATH (or CARGO_ZIGBUILD_ZIG_PATH) \
                     nor `python3 -m ziglang` works (install: python3 -m venv /tmp/zig && \
                     /tmp/zig/bin/pip install ziglang, then put /tmp/zig/bin first on PATH)"
                        .to_owned(),
                );
            }
        }
        if platforms.contains(&Platform::Darwin64) {
            // run as itself (`cargo-zigbuild rustc`): `cargo zigbuild` has no `rustc`
            if on_path("cargo-zigbuild").is_none() {
                missing.push(
                    "cargo-zigbuild on PATH, for the darwin64 build (`cargo-zigbuild rustc`)"
                        .to_owned(),
                );
            }
            let lld = sysroot.as_deref().and_then(rust_lld);
            if lld.is_none() {
                missing.push(
                    "rust-lld, rustc's own lld, for the darwin64 link (it comes with rustup's \
                     toolchains: lib/rustlib/<host>/bin/rust-lld under `rustc --print sysroot`)"
                        .to_owned(),
                );
            }
        }
        if platforms.contains(&Platform::Win64) && on_path(&self.mingw_linker()).is_none() {
            missing.push(format!(
                "{} for the win64 build (install: apt-get install gcc-mingw-w64-x86-64)",
                self.mingw_linker()
            ));
        }
        if missing.is_empty() {
            Ok(())
        } else {
            Err(format!(
                "missing tools for the cross builds:\n  - {}",
                missing.join("\n  - ")
            ))
        }
    }

    /// The linker of the win64 build: `CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER`, else
    /// [`MINGW_GCC`].
    fn mingw_linker(&self) -> String {
        std::env::var("CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER")
            .unwrap_or_else(|_| MINGW_GCC.into())
    }

    /// Writes the manifest of [`Cdylib::Standalone`] `name` (and the workspace's lock
    /// file beside it, so it builds with the same dependency versions); returns its path.
    fn standalone_manifest(&self, name: &str, source: &str) -> Result<PathBuf, String> {
        let root_manifest = self.workspace.join("Cargo.toml");
        let root = std::fs::read_to_string(&root_manifest)
            .map_err(|e| format!("cannot read {}: {e}", root_manifest.display()))?;
        let field = |key: &str| {
            root.lines()
                .find_map(|l| l.strip_prefix(key)?.trim_start().strip_prefix('='))
                .map(|v| v.trim().to_owned())
        };
        let version = field("version").unwrap_or_else(|| "\"0.0.0\"".into());
        let edition = field("edition").unwrap_or_else(|| "\"2021\"".into());
        // the release profile of the workspace, verbatim
        let profile: String = root
            .lines()
            .skip_while(|l| l.trim() != "[profile.release]")
            .enumerate()
            .take_while(|(i, l)| *i == 0 || !l.trim_start().starts_with('['))
            .map(|(_, l)| format!("{l}\n"))
            .collect();
        let toml_path = |p: &Path| format!("{:?}", p.display().to_string());
        let manifest = format!(
            "# written by arm26::master::fmu::package::CrossBuild: the cdylib of {source}\n\
             # with the export crate as its one dependency (see Cdylib::Standalone)\n\
             [package]\nname = \"{name}\"\nversion = {version}\nedition = {edition}\npublish = false\n\n\
             [lib]\nname = \"{name}\"\npath = {}\ncrate-type = [\"cdylib\"]\n\n\
             [dependencies]\nfmi2-export = {{ path = {} }}\n\n\
             [workspace]\n\n{profile}",
            toml_path(&self.workspace.join(source)),
            toml_path(&self.workspace.join("crates/fmi2-export")),
        );
        let dir = self.target_dir.join("standalone").join(name);
        std::fs::create_dir_all(&dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        let path = dir.join("Cargo.toml");
        if std::fs::read_to_string(&path).ok().as_deref() != Some(manifest.as_str()) {
            std::fs::write(&path, &manifest)
                .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        }
        let lock = self.workspace.join("Cargo.lock");
        if lock.is_file() {
            std::fs::copy(&lock, dir.join("Cargo.lock"))
                .map_err(|e| format!("cannot copy {}: {e}", lock.display()))?;
        }
        Ok(path)
    }

    /// The cargo command `subcommand` (`build`, `zigbuild`, `rustc`) of `what` for the
    /// Rust target `target`, release, in the cross builds' target directory; and the
    /// library name of `what`.
    fn cargo_command<'a>(
        &self,
        program: &Path,
        subcommand: &str,
        target: &str,
        what: Cdylib<'a>,
    ) -> Result<(std::process::Command, &'a str), String> {
        let mut cmd = std::process::Command::new(program);
        cmd.arg(subcommand)
            .args(["--release", "--target", target])
            .arg("--target-dir")
            .arg(&self.target_dir)
            // run in the target directory: cargo-zigbuild 0.24.1 (PyPI) left an empty `a.o`
            // in its current directory; the manifest paths are absolute, and the target
            // directory is inside the workspace by default, so the cargo configuration found
            // is the same
            .current_dir(&self.target_dir);
        std::fs::create_dir_all(&self.target_dir)
            .map_err(|e| format!("cannot create {}: {e}", self.target_dir.display()))?;
        let lib = match what {
            Cdylib::Package { package, lib } => {
                cmd.arg("--manifest-path")
                    .arg(self.workspace.join("Cargo.toml"))
                    .args(["-p", package]);
                lib
            }
            Cdylib::Standalone { name, source } => {
                cmd.arg("--manifest-path")
                    .arg(self.standalone_manifest(name, source)?);
                name
            }
        };
        Ok((cmd, lib))
    }

    /// Builds `what` (release) for `platform`; returns the path of the library built.
    ///
    /// darwin64: each architecture is built by `cargo-zigbuild rustc` (zig compiles the C
    /// of the build scripts) and linked by rustc's own `rust-lld` as ld64 (`-- -C
    /// linker=rust-lld -C linker-flavor=ld64.lld`, after zig's linker: the last wins) against
    /// [`CrossBuild::apple_sdk`], a library folder with zig's `libSystem.tbd`; the two
    /// dylibs are merged into one universal file ([`universal_macho`]). Not zig's Mach-O
    /// linker (0.17.1), which drops rustc's `-exported_symbols_list` and exports what it
    /// synthesizes (`__mh_dylib_header`, `___dso_handle`): lld honours the list, so the
    /// dylib exports the 34 fmi2 functions and nothing else, as Apple's ld would, and
    /// signs the arm64 image ad hoc as Apple's ld does.
    pub fn build(&self, platform: Platform, what: Cdylib) -> Result<PathBuf, String> {
        if platform == Platform::Darwin64 {
            return self.build_darwin(what);
        }
        let (mut cmd, lib) = self.cargo_command(
            &self.cargo,
            if platform.uses_zig() {
                "zigbuild"
            } else {
                "build"
            },
            platform.cargo_target(),
            what,
        )?;
        if platform == Platform::Win64 {
            cmd.env(
                "CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER",
                self.mingw_linker(),
            );
        }
        run_build(&mut cmd, platform.folder(), lib)?;
        self.built_file(
            platform.output_triple(),
            &platform.library_file(lib),
            platform,
            lib,
        )
    }

    /// `<target dir>/<triple>/release/<file>`, if the build left it.
    fn built_file(
        &self,
        triple: &str,
        file: &str,
        platform: Platform,
        lib: &str,
    ) -> Result<PathBuf, String> {
        let path = self.target_dir.join(triple).join("release").join(file);
        if path.is_file() {
            Ok(path)
        } else {
            Err(format!(
                "the {} build of {lib} left no {}",
                platform.folder(),
                path.display()
            ))
        }
    }

    /// The darwin64 build of [`CrossBuild::build`].
    fn build_darwin(&self, what: Cdylib) -> Result<PathBuf, String> {
        let platform = Platform::Darwin64;
        let sdk = self.apple_sdk()?;
        // zig cc, run by cc-rs in a build script (whose directory is its package's), leaves
        // an empty `a.o` there (cargo-zigbuild 0.24.1, zig 0.17.1): removed if it was not
        // there before
        let stray = self.workspace.join("a.o");
        let stray_before = stray.exists();
        let mut images = Vec::new();
        let mut lib_name = "";
        for target in platform.rust_targets() {
            let (mut cmd, lib) =
                self.cargo_command(Path::new("cargo-zigbuild"), "rustc", target, what)?;
            lib_name = lib;
            let file = platform.library_file(lib);
            // the flags reach the cdylib's own link only (`rustc`), not the dependencies
            // (as RUSTFLAGS would, rebuilding them all)
            cmd.args(["--lib", "--", "-C", "linker=rust-lld"])
                .args(["-C", "linker-flavor=ld64.lld"])
                .args(["-C", "link-arg=-install_name"])
                .arg("-C")
                .arg(format!("link-arg=@rpath/{file}"))
                // rustc hands `-syslibroot $SDKROOT` to ld64 (and zig cc finds no headers
                // there, so it keeps its own)
                .env("SDKROOT", &sdk);
            run_build(&mut cmd, platform.folder(), lib)?;
            let path = self.built_file(target, &file, platform, lib)?;
            images.push(
                std::fs::read(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?,
            );
        }
        if !stray_before && std::fs::metadata(&stray).is_ok_and(|m| m.is_file() && m.len() == 0) {
            let _ = std::fs::remove_file(&stray);
        }
        let fat = universal_macho(&images)?;
        let dir = self
            .target_dir
            .join(platform.output_triple())
            .join("release");
        std::fs::create_dir_all(&dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        let out = dir.join(platform.library_file(lib_name));
        std::fs::write(&out, fat).map_err(|e| format!("cannot write {}: {e}", out.display()))?;
        Ok(out)
    }

    /// The library folder the darwin64 link takes as its SDK (`<target dir>/apple-sdk`,
    /// written here): `usr/lib/libSystem.tbd` from zig's (`lib/libc/darwin`), and
    /// `libc.tbd`, `libm.tbd` the same, as in Apple's SDKs. zig's stub names the arm64
    /// symbols for `arm64e` (and `arm64e.x1`, which lld does not know): they are
    /// relabelled `arm64` ([`tbd_for_lld`]), the same symbols of the same libSystem.
    pub fn apple_sdk(&self) -> Result<PathBuf, String> {
        std::fs::create_dir_all(&self.target_dir)
            .map_err(|e| format!("cannot create {}: {e}", self.target_dir.display()))?;
        let zig_lib = zig_lib_dir(&self.target_dir).ok_or_else(|| {
            "cannot find zig's lib folder (`zig env`, or `python3 -m ziglang env`): the darwin64 \
             link takes libSystem.tbd from it"
                .to_owned()
        })?;
        let stub = zig_lib.join("libc/darwin/libSystem.tbd");
        let text = std::fs::read_to_string(&stub)
            .map_err(|e| format!("cannot read zig's {}: {e}", stub.display()))?;
        let sdk = self.target_dir.join("apple-sdk");
        let lib = sdk.join("usr/lib");
        // empty: zig cc looks for frameworks there when SDKROOT is set
        let frameworks = sdk.join("System/Library/Frameworks");
        for dir in [&lib, &frameworks] {
            std::fs::create_dir_all(dir)
                .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        }
        let tbd = tbd_for_lld(&text);
        for name in ["libSystem.tbd", "libc.tbd", "libm.tbd"] {
            let path = lib.join(name);
            if std::fs::read_to_string(&path).ok().as_deref() != Some(tbd.as_str()) {
                std::fs::write(&path, &tbd)
                    .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
            }
        }
        Ok(sdk)
    }
}

/// Runs the build `cmd` of `lib` for the platform folder `folder`.
fn run_build(cmd: &mut std::process::Command, folder: &str, lib: &str) -> Result<(), String> {
    let status = cmd
        .status()
        .map_err(|e| format!("cannot run {}: {e}", Path::new(cmd.get_program()).display()))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!(
            "the {folder} build of {lib} failed ({status}): {cmd:?}"
        ))
    }
}

/// `rust-lld` of the toolchain at `sysroot` (`lib/rustlib/<host>/bin/rust-lld`), which
/// rustc finds itself when told `-C linker=rust-lld`.
fn rust_lld(sysroot: &Path) -> Option<PathBuf> {
    std::fs::read_dir(sysroot.join("lib/rustlib"))
        .ok()?
        .filter_map(Result::ok)
        .map(|e| e.path().join("bin/rust-lld"))
        .find(|p| p.is_file())
}

/// zig's `lib` folder, from `zig env` (`CARGO_ZIGBUILD_ZIG_PATH`, else `zig` on `PATH`),
/// else `python3 -m ziglang env` (as cargo-zigbuild finds zig), run in `cwd`; a relative
/// answer is taken from `cwd`.
fn zig_lib_dir(cwd: &Path) -> Option<PathBuf> {
    let zig = std::env::var("CARGO_ZIGBUILD_ZIG_PATH").unwrap_or_else(|_| "zig".into());
    let python = std::env::var("CARGO_ZIGBUILD_PYTHON_PATH").unwrap_or_else(|_| "python3".into());
    let mut zig_env = std::process::Command::new(zig);
    zig_env.arg("env");
    let mut python_env = std::process::Command::new(python);
    python_env.args(["-m", "ziglang", "env"]);
    [zig_env, python_env].into_iter().find_map(|mut cmd| {
        let out = cmd.current_dir(cwd).output().ok()?;
        if !out.status.success() {
            return None;
        }
        let dir = PathBuf::from(zig_env_lib_dir(&String::from_utf8_lossy(&out.stdout))?);
        let dir = if dir.is_absolute() {
            dir
        } else {
            cwd.join(dir)
        };
        dir.join("libc/darwin/libSystem.tbd")
            .is_file()
            .then_some(dir)
    })
}

/// The `lib_dir` of `zig env`'s output: ZON (`.lib_dir = "..."`, zig 0.14 on) or JSON
/// (`"lib_dir": "..."`, before).
fn zig_env_lib_dir(text: &str) -> Option<String> {
    let rest = &text[text.find("lib_dir")? + "lib_dir".len()..];
    // past the key's closing quote (JSON), the `:` or `=` and the blanks
    let rest = rest.strip_prefix('"').unwrap_or(rest);
    let rest = rest.trim_start_matches(|c: char| c == ':' || c == '=' || c.is_whitespace());
    let value = rest.strip_prefix('"')?;
    Some(value[..value.find('"')?].replace("\\\\", "\\"))
}

/// zig's `libSystem.tbd` for lld: in every `targets: [ ... ]` list, `arm64e-<os>` becomes
/// `arm64-<os>` (zig's stub lists most symbols for `arm64e` only) and `arm64e.x1-<os>`,
/// an architecture lld's TAPI reader refuses, is dropped; each target once.
pub fn tbd_for_lld(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(at) = rest.find("targets:") {
        let after = at + "targets:".len();
        out.push_str(&rest[..after]);
        rest = &rest[after..];
        let open = rest.find('[');
        let close = rest.find(']');
        let (Some(open), Some(close)) = (open, close) else {
            break;
        };
        if open > close || !rest[..open].trim().is_empty() {
            continue;
        }
        let mut targets: Vec<String> = Vec::new();
        for t in rest[open + 1..close].split(',').map(str::trim) {
            if t.is_empty() || t.starts_with("arm64e.") {
                continue;
            }
            let t = t
                .strip_prefix("arm64e-")
                .map_or_else(|| t.to_owned(), |os| format!("arm64-{os}"));
            if !targets.contains(&t) {
                targets.push(t);
            }
        }
        out.push_str(&rest[..open]);
        out.push_str("[ ");
        out.push_str(&targets.join(", "));
        out.push_str(" ]");
        rest = &rest[close + 1..];
    }
    out.push_str(rest);
    out
}

/// One universal (fat) Mach-O file of the 64-bit little-endian images `images`, as `lipo
/// -create` writes it: the big-endian `fat_header`, one `fat_arch` per image (its CPU type
/// and subtype from its header) and each image at a 16 KiB boundary (2^14, the arm64
/// page; x86_64 needs 4 KiB). Two images of the same CPU type are refused.
pub fn universal_macho(images: &[Vec<u8>]) -> Result<Vec<u8>, String> {
    const ALIGN: u32 = 14;
    let mut out = Vec::new();
    out.extend_from_slice(&0xcafe_babe_u32.to_be_bytes());
    out.extend_from_slice(&(images.len() as u32).to_be_bytes());
    let mut offset = (8 + 20 * images.len()).next_multiple_of(1 << ALIGN);
    let mut cpus = Vec::new();
    for image in images {
        if image.len() < 32 || image[..4] != 0xfeed_facf_u32.to_le_bytes() {
            return Err("not a 64-bit little-endian Mach-O image".into());
        }
        let cpu = u32::from_le_bytes(image[4..8].try_into().expect("4 bytes"));
        let subtype = u32::from_le_bytes(image[8..12].try_into().expect("4 bytes"));
        if cpus.contains(&cpu) {
            return Err(format!("two images of CPU type {cpu:#x}"));
        }
        cpus.push(cpu);
        let size = u32::try_from(image.len()).map_err(|_| "image over 4 GiB".to_owned())?;
        let at = u32::try_from(offset).map_err(|_| "file over 4 GiB".to_owned())?;
        for v in [cpu, subtype, at, size, ALIGN] {
            out.extend_from_slice(&v.to_be_bytes());
        }
        offset = (offset + image.len()).next_multiple_of(1 << ALIGN);
    }
    for image in images {
        out.resize(out.len().next_multiple_of(1 << ALIGN), 0);
        out.extend_from_slice(image);
    }
    Ok(out)
}

/// Writes the FMU `out`: `files` (name, bytes: the model description, documentation, ...)
/// and each binary of `binaries` as `binaries/<platform>/<model_identifier>.<ext>`.
pub fn write_fmu_with(
    model_identifier: &str,
    files: &[(&str, &[u8])],
    binaries: &[(Platform, Vec<u8>)],
    out: &Path,
) -> Result<(), String> {
    write_archive(
        out,
        &fmu_entries(model_identifier, files, binaries).borrowed(),
    )
}

/// The entries of an FMU: `files`, then each binary at its platform's place.
struct Entries(Vec<(String, Vec<u8>)>);

impl Entries {
    fn borrowed(&self) -> Vec<(&str, &[u8])> {
        self.0
            .iter()
            .map(|(n, b)| (n.as_str(), b.as_slice()))
            .collect()
    }
}

fn fmu_entries(
    model_identifier: &str,
    files: &[(&str, &[u8])],
    binaries: &[(Platform, Vec<u8>)],
) -> Entries {
    let mut entries: Vec<(String, Vec<u8>)> = files
        .iter()
        .map(|(n, b)| ((*n).to_owned(), b.to_vec()))
        .collect();
    entries.extend(
        binaries
            .iter()
            .map(|(p, b)| (p.entry(model_identifier), b.clone())),
    );
    Entries(entries)
}

/// Packages `Arm26.fmu` (`out`) with a binary for each platform of `binaries`.
pub fn write_fmu_platforms(binaries: &[(Platform, Vec<u8>)], out: &Path) -> Result<(), String> {
    write_fmu_with(
        "Arm26",
        &[
            ("modelDescription.xml", MODEL_DESCRIPTION.as_bytes()),
            ("documentation/index.html", DOCUMENTATION.as_bytes()),
        ],
        binaries,
        out,
    )
}

/// Packages `Controller.fmu` (`out`): its committed description, a binary for each
/// platform of `binaries` and `resources` (name inside `resources/`, bytes; a name with a
/// folder, `..` or a backslash is refused).
pub fn write_controller_fmu(
    binaries: &[(Platform, Vec<u8>)],
    resources: &[(&str, &[u8])],
    out: &Path,
) -> Result<(), String> {
    let bytes = controller_fmu_bytes(binaries, resources, out)?;
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    crate::master::files::write_atomic(out, &bytes, false)
}

/// The bytes of `Controller.fmu` ([`write_controller_fmu`]; `what` names it in errors).
pub fn controller_fmu_bytes(
    binaries: &[(Platform, Vec<u8>)],
    resources: &[(&str, &[u8])],
    what: &Path,
) -> Result<Vec<u8>, String> {
    let names = resources
        .iter()
        .map(|(name, _)| {
            let plain = !name.is_empty()
                && *name != "."
                && *name != ".."
                && !name.contains(['/', '\\', '\0']);
            if plain {
                Ok(format!("resources/{name}"))
            } else {
                Err(format!(
                    "Controller.fmu: resource name {name:?} must be a plain file name"
                ))
            }
        })
        .collect::<Result<Vec<_>, _>>()?;
    let mut files: Vec<(&str, &[u8])> = vec![(
        "modelDescription.xml",
        CONTROLLER_MODEL_DESCRIPTION.as_bytes(),
    )];
    files.extend(
        names
            .iter()
            .zip(resources)
            .map(|(n, (_, b))| (n.as_str(), *b)),
    );
    archive_bytes(
        what,
        &fmu_entries(CONTROLLER_MODEL_IDENTIFIER, &files, binaries).borrowed(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn controller_fmu_holds_description_binary_and_resources() {
        let dir = tempfile::tempdir().expect("tempdir");
        let out = dir.path().join("sub").join("Controller.fmu");
        write_controller_fmu(
            &[(Platform::Linux64, b"not a library".to_vec())],
            &[("reference.csv", b"time\n")],
            &out,
        )
        .expect("written");
        let file = std::fs::File::open(&out).expect("open");
        let mut zip = zip::ZipArchive::new(file).expect("a zip");
        let mut names: Vec<String> = zip.file_names().map(str::to_owned).collect();
        names.sort();
        assert_eq!(
            names,
            [
                "binaries/linux64/Controller.so",
                "modelDescription.xml",
                "resources/reference.csv"
            ]
        );
        let mut xml = String::new();
        std::io::Read::read_to_string(
            &mut zip.by_name("modelDescription.xml").expect("entry"),
            &mut xml,
        )
        .expect("read");
        assert_eq!(xml, CONTROLLER_MODEL_DESCRIPTION);
        assert!(controller_guid().expect("guid").starts_with('{'));
        // no temporary file is left beside it
        let left: Vec<_> = std::fs::read_dir(out.parent().expect("dir"))
            .expect("list")
            .map(|e| e.expect("entry").file_name())
            .collect();
        assert_eq!(left.len(), 1, "{left:?}");
        for bad in ["../x.csv", "a/b.csv", "", ".."] {
            let e = write_controller_fmu(&[], &[(bad, b"")], &out).expect_err(bad);
            assert!(e.contains(&format!("{bad:?}")), "{e}");
        }
    }

    #[test]
    fn platform_folders_and_targets() {
        assert_eq!(
            Platform::Linux64.entry("Arm26"),
            "binaries/linux64/Arm26.so"
        );
        assert_eq!(Platform::Win64.entry("Arm26"), "binaries/win64/Arm26.dll");
        assert_eq!(
            Platform::Darwin64.entry("Arm26"),
            "binaries/darwin64/Arm26.dylib"
        );
        assert_eq!(
            Platform::Aarch64Linux.entry("Arm26"),
            "binaries/aarch64-linux/Arm26.so"
        );
        assert_eq!(
            Platform::Linux64.output_triple(),
            "x86_64-unknown-linux-gnu"
        );
        assert_eq!(
            Platform::Aarch64Linux.output_triple(),
            "aarch64-unknown-linux-gnu"
        );
        assert_eq!(
            Platform::Darwin64.output_triple(),
            "universal2-apple-darwin"
        );
        assert_eq!(Platform::Win64.library_file("arm26"), "arm26.dll");
        for p in Platform::ALL {
            assert_eq!(Platform::from_folder(p.folder()), Some(p));
        }
    }

    #[test]
    fn zig_stub_relabelled_for_lld() {
        let zig = "--- !tapi-tbd\ntargets:         [ x86_64-macos, arm64e-macos, arm64e.x1-macos,\n                   arm64-macos, arm64e-maccatalyst ]\ninstall-name: '/usr/lib/libSystem.B.dylib'\nexports:\n  - targets: [ arm64e-macos ]\n    symbols: [ _malloc, '$ld$hide$os10.10$_x' ]\n...\n";
        assert_eq!(
            tbd_for_lld(zig),
            "--- !tapi-tbd\ntargets:         [ x86_64-macos, arm64-macos, arm64-maccatalyst ]\ninstall-name: '/usr/lib/libSystem.B.dylib'\nexports:\n  - targets: [ arm64-macos ]\n    symbols: [ _malloc, '$ld$hide$os10.10$_x' ]\n...\n"
        );
        assert_eq!(tbd_for_lld("no lists"), "no lists");
    }

    #[test]
    fn zig_env_names_its_lib_folder() {
        let zon = ".{\n    .zig_exe = \"/z/zig\",\n    .lib_dir = \"z/lib\",\n    .std_dir = \"z/lib/std\",\n}";
        assert_eq!(zig_env_lib_dir(zon).as_deref(), Some("z/lib"));
        let json = "{\n \"zig_exe\": \"/z/zig\",\n \"lib_dir\": \"/z/lib\",\n \"std_dir\": \"/z/lib/std\"\n}";
        assert_eq!(zig_env_lib_dir(json).as_deref(), Some("/z/lib"));
        assert_eq!(zig_env_lib_dir("nothing"), None);
    }

    #[test]
    fn universal_file_of_two_images() {
        let image = |cpu: u32, len: usize| {
            let mut b = vec![0u8; len];
            b[..4].copy_from_slice(&0xfeed_facf_u32.to_le_bytes());
            b[4..8].copy_from_slice(&cpu.to_le_bytes());
            b[8..12].copy_from_slice(&3u32.to_le_bytes());
            b[len - 1] = 0xee;
            b
        };
        let (x86, arm) = (image(0x0100_0007, 20_000), image(0x0100_000c, 100));
        let fat = universal_macho(&[x86.clone(), arm.clone()]).expect("fat");
        let be = |at: usize| u32::from_be_bytes(fat[at..at + 4].try_into().expect("4"));
        assert_eq!((be(0), be(4)), (0xcafe_babe, 2));
        // {cputype, cpusubtype, offset, size, align}
        assert_eq!(
            [be(8), be(12), be(16), be(20), be(24)],
            [0x0100_0007, 3, 16384, 20_000, 14]
        );
        assert_eq!(
            [be(28), be(32), be(36), be(40), be(44)],
            [0x0100_000c, 3, 49152, 100, 14]
        );
        assert_eq!(&fat[16384..36384], &x86[..]);
        assert_eq!(&fat[49152..], &arm[..]);
        assert!(universal_macho(&[x86.clone(), x86]).is_err());
        assert!(universal_macho(&[vec![0; 40]]).is_err());
    }
}
