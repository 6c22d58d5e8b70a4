//! The multi-platform FMUs: `Arm26.fmu`, `Controller.fmu` and `Exoskeleton.fmu` with
//! binaries for `linux64` (glibc 2.17), `win64`, `darwin64` (universal x86_64 + arm64)
//! and `aarch64-linux` (glibc 2.17), as `arm26-fmu --all-platforms [--controller |
//! --exoskeleton]` packages them.
//!
//! `.ci/platforms` installs the cross tools, packages the three FMUs into a folder and runs
//! these tests with `ARM26_PLATFORM_FMUS=<that folder>` and `ARM26_PLATFORM_VENV=<a venv
//! with fmpy and fmutool>`. Without `ARM26_PLATFORM_FMUS` every test here says so and
//! passes (a plain `cargo test` needs no cross tools); with it, a missing binary, tool or
//! venv is a failure.
//!
//! - linux64: the highest GLIBC symbol version (`objdump -T`) is at most 2.17, only
//!   system libraries are needed, exactly the 34 fmi2 functions are exported, and
//!   `examples/c/reference_flexion.c` runs against the packaged `Arm26.so`;
//!   (and, for the Controller, `tests/platforms/controller_run.c` on fixed inputs with
//!   the reflex on, against the packaged `Controller.so` and its `resources/`);
//! - win64: the same C programs built with `x86_64-w64-mingw32-gcc` against the DLLs run
//!   under Wine (with the test-only `ProcessPrng` shim of `tests/platforms/processprng.c`)
//!   and agree with the linux64 runs to 1e-12 (rad; stimulation); the DLLs import system
//!   DLLs only and export exactly the 34 fmi2 functions;
//! - aarch64-linux: the C programs built with `aarch64-linux-gnu-gcc` run under
//!   `qemu-aarch64` and agree with linux64 to 1e-12;
//! - darwin64 (cannot run here): the Mach-O file, parsed here, is a universal binary of
//!   x86_64 and arm64, each exporting exactly the 34 `_fmi2` functions (export trie and
//!   symbol table) and linking only system libraries; the arm64 image's ad-hoc code
//!   signature (which macOS on arm64 requires) hashes the file as it is;
//! - `fmpy validate` and `fmutool -check -summary` accept the three FMUs, and fmutool
//!   lists the platforms.

mod common;
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// The folder holding the multi-platform `Arm26.fmu`, `Controller.fmu` and
/// `Exoskeleton.fmu`.
const FMUS_ENV: &str = "ARM26_PLATFORM_FMUS";
/// The venv with `fmpy` and `fmutool`.
const VENV_ENV: &str = "ARM26_PLATFORM_VENV";

/// The FMUs and their model identifiers.
const MODELS: [&str; 3] = ["Arm26", "Controller", "Exoskeleton"];

use common::FMI2_FUNCTIONS;

/// The folder of the FMUs, or `None` (with the reason printed) when the variable is unset.
fn fmus_dir() -> Option<PathBuf> {
    match std::env::var_os(FMUS_ENV) {
        Some(d) => Some(PathBuf::from(d)),
        None => {
            eprintln!(
                "skipped: {FMUS_ENV} is not set (run .ci/platforms, which builds the \
                 multi-platform FMUs with the cross tools and sets it)"
            );
            None
        }
    }
}

/// The entries of the FMU of `model`, read once.
fn fmu(model: &str) -> &'static BTreeMap<String, Vec<u8>> {
    static FMUS: [OnceLock<BTreeMap<String, Vec<u8>>>; 3] =
        [OnceLock::new(), OnceLock::new(), OnceLock::new()];
    let i = MODELS
        .iter()
        .position(|m| *m == model)
        .expect("a model of MODELS");
    FMUS[i].get_or_init(|| {
        let path = fmus_dir()
            .expect("checked by the caller")
            .join(format!("{model}.fmu"));
        let file = std::fs::File::open(&path)
            .unwrap_or_else(|e| panic!("cannot open {}: {e}", path.display()));
        let mut zip =
            zip::ZipArchive::new(file).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let mut entries = BTreeMap::new();
        for i in 0..zip.len() {
            let mut f = zip.by_index(i).expect("zip entry");
            let mut bytes = Vec::new();
            std::io::Read::read_to_end(&mut f, &mut bytes).expect("zip read");
            entries.insert(f.name().to_owned(), bytes);
        }
        entries
    })
}

/// The binary of `model` for the `binaries/` folder `platform`.
fn binary(model: &str, platform: &str) -> &'static [u8] {
    let ext = match platform {
        "win64" => "dll",
        "darwin64" => "dylib",
        _ => "so",
    };
    let name = format!("binaries/{platform}/{model}.{ext}");
    fmu(model)
        .get(&name)
        .unwrap_or_else(|| panic!("{model}.fmu has no {name}"))
}

/// A clean work folder for `tag` under `target/platforms-tests`.
fn work_dir(tag: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("target/platforms-tests")
        .join(tag);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("work dir");
    dir
}

/// Runs `cmd`; panics with its output unless it exits 0. Returns stdout and stderr.
fn run(cmd: &mut Command) -> (String, String) {
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("cannot run {cmd:?}: {e} (is the tool installed?)"));
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(
        out.status.success(),
        "{cmd:?} failed ({}):\n{stdout}\n{stderr}",
        out.status
    );
    (stdout, stderr)
}

/// Writes `bytes` to `path`.
fn write(path: &Path, bytes: &[u8]) {
    std::fs::write(path, bytes).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
}

/// The C compiler flags of the example program (headers of this repository).
fn c_flags() -> Vec<String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    vec![
        "-std=c11".into(),
        "-O2".into(),
        format!("-I{}", root.join("include").display()),
        format!("-I{}", root.join("include/fmi2").display()),
        root.join("examples/c/reference_flexion.c")
            .display()
            .to_string(),
    ]
}

/// The rows (time, elbow angle, elbow flexor F_MTU, elbow constraint force) of a CSV the C
/// program wrote.
fn read_rows(csv: &Path) -> Vec<[f64; 4]> {
    let text = std::fs::read_to_string(csv).unwrap_or_else(|e| panic!("{}: {e}", csv.display()));
    let rows: Vec<[f64; 4]> = text
        .lines()
        .skip(1)
        .map(|l| {
            let v: Vec<f64> = l
                .trim()
                .split(',')
                .map(|x| {
                    x.parse()
                        .unwrap_or_else(|_| panic!("{}: bad row {l:?}", csv.display()))
                })
                .collect();
            [v[0], v[1], v[2], v[3]]
        })
        .collect();
    assert_eq!(rows.len(), 1000, "{}: 1000 steps expected", csv.display());
    rows
}

/// The C program's run against the packaged linux64 `Arm26.so` (built and run once).
fn linux64_rows() -> &'static [[f64; 4]] {
    static ROWS: OnceLock<Vec<[f64; 4]>> = OnceLock::new();
    ROWS.get_or_init(|| {
        let dir = work_dir("linux64-c");
        write(&dir.join("libarm26.so"), binary("Arm26", "linux64"));
        let exe = dir.join("reference_flexion");
        run(Command::new("cc")
            .args(c_flags())
            .arg(format!("-L{}", dir.display()))
            .arg("-larm26")
            .arg(format!("-Wl,-rpath,{}", dir.display()))
            .arg("-o")
            .arg(&exe));
        let csv = dir.join("flexion.csv");
        // the packaged library first: cargo's LD_LIBRARY_PATH may hold another libarm26.so
        let (stdout, _) = run(Command::new(&exe).arg(&csv).env("LD_LIBRARY_PATH", &dir));
        println!("linux64: {}", stdout.trim());
        read_rows(&csv)
    })
}

/// Compares the run `rows` of `platform` with linux64: at most 1e-12 rad apart in the
/// elbow angle; prints the differences and whether the runs are bit-identical.
fn compare_with_linux64(platform: &str, rows: &[[f64; 4]]) {
    let reference = linux64_rows();
    let mut max_angle = 0.0f64;
    let mut max_rel = [0.0f64; 2];
    let mut differing = 0;
    for (a, b) in rows.iter().zip(reference) {
        assert_eq!(a[0], b[0], "{platform}: time column differs");
        max_angle = max_angle.max((a[1] - b[1]).abs());
        for c in 0..2 {
            let scale = b[c + 2].abs().max(1.0);
            max_rel[c] = max_rel[c].max((a[c + 2] - b[c + 2]).abs() / scale);
        }
        if a.iter().zip(b).any(|(x, y)| x.to_bits() != y.to_bits()) {
            differing += 1;
        }
    }
    println!(
        "{platform} vs linux64: max |dangle| = {max_angle:e} rad, max rel. |dF_MTU| = {:e}, \
         max rel. |dconstraint| = {:e}; {}",
        max_rel[0],
        max_rel[1],
        if differing == 0 {
            "bit-identical (all 1000 rows, printed with 17 digits)".to_owned()
        } else {
            format!("NOT bit-identical: {differing} of 1000 rows differ")
        }
    );
    assert!(
        max_angle <= 1e-12,
        "{platform} and linux64 differ by {max_angle:e} rad in the elbow angle"
    );
    let last = rows[999][1].to_degrees();
    assert!((last - 89.2).abs() < 1.0, "{platform}: elbow at {last} deg");
}

/// `program` on `PATH`, else the first of `fallbacks` that exists.
fn find_program(program: &str, fallbacks: &[&str]) -> PathBuf {
    std::env::split_paths(&std::env::var_os("PATH").unwrap_or_default())
        .map(|d| d.join(program))
        .chain(fallbacks.iter().map(PathBuf::from))
        .find(|p| p.is_file())
        .unwrap_or_else(|| panic!("{program} not found (apt-get install the package that has it)"))
}

#[test]
fn every_fmu_ships_every_platform() {
    if fmus_dir().is_none() {
        return;
    }
    for model in MODELS {
        for platform in ["linux64", "win64", "darwin64", "aarch64-linux"] {
            let b = binary(model, platform);
            println!("{model}: binaries/{platform}: {} bytes", b.len());
        }
        assert!(fmu(model).contains_key("modelDescription.xml"));
    }
}

/// The GLIBC versions a Linux binary's dynamic symbols need, the libraries it needs and
/// the functions it exports (`objdump` for its architecture).
fn elf_facts(objdump: &str, so: &Path) -> (Vec<(u32, u32)>, Vec<String>, BTreeSet<String>) {
    let (symbols, _) = run(Command::new(objdump).arg("-T").arg(so));
    let mut versions: Vec<(u32, u32)> = symbols
        .split(|c: char| c.is_whitespace() || c == '(' || c == ')')
        .filter_map(|w| w.strip_prefix("GLIBC_"))
        .filter_map(|v| {
            let mut it = v.split('.').map(|x| x.parse::<u32>().ok());
            Some((it.next()??, it.next().flatten().unwrap_or(0)))
        })
        .collect();
    versions.sort();
    versions.dedup();
    let exports = symbols
        .lines()
        .filter(|l| l.contains(" g ") && !l.contains("*UND*"))
        .filter_map(|l| l.split_whitespace().last().map(str::to_owned))
        .collect();
    let (headers, _) = run(Command::new(objdump).arg("-p").arg(so));
    let needed = headers
        .lines()
        .filter_map(|l| l.trim().strip_prefix("NEEDED"))
        .map(|n| n.trim().to_owned())
        .collect();
    (versions, needed, exports)
}

#[test]
fn linux_binaries_need_glibc_2_17_at_most_and_export_the_fmi2_functions() {
    if fmus_dir().is_none() {
        return;
    }
    let dir = work_dir("glibc");
    let expected: BTreeSet<String> = FMI2_FUNCTIONS.iter().map(|s| s.to_string()).collect();
    for (platform, objdump) in [
        ("linux64", "objdump"),
        ("aarch64-linux", "aarch64-linux-gnu-objdump"),
    ] {
        for model in MODELS {
            let so = dir.join(format!("{model}-{platform}.so"));
            write(&so, binary(model, platform));
            let (versions, needed, exports) = elf_facts(objdump, &so);
            let highest = *versions.last().expect("GLIBC symbol versions");
            println!(
                "{model} {platform}: highest GLIBC_{}.{}; needs {}",
                highest.0,
                highest.1,
                needed.join(", ")
            );
            assert!(
                highest <= (2, 17),
                "{model} {platform} needs GLIBC_{}.{} (> 2.17)",
                highest.0,
                highest.1
            );
            for n in &needed {
                assert!(
                    [
                        "libc.so.6",
                        "libm.so.6",
                        "libpthread.so.0",
                        "libdl.so.2",
                        "librt.so.1",
                        "libgcc_s.so.1",
                        "ld-linux-x86-64.so.2",
                        "ld-linux-aarch64.so.1",
                    ]
                    .contains(&n.as_str()),
                    "{model} {platform} needs {n}, not a system library"
                );
            }
            assert_eq!(exports, expected, "{model} {platform}: dynamic exports");
        }
    }
}

#[test]
fn linux64_runs_the_c_example() {
    if fmus_dir().is_none() {
        return;
    }
    let rows = linux64_rows();
    let last = rows[999][1].to_degrees();
    assert!((last - 89.2).abs() < 1.0, "linux64: elbow at {last} deg");
}

/// The DLLs a Windows binary imports and the functions it exports
/// (`x86_64-w64-mingw32-objdump -p`).
fn pe_facts(dll: &Path) -> (Vec<String>, BTreeSet<String>) {
    let (text, _) = run(Command::new("x86_64-w64-mingw32-objdump")
        .arg("-p")
        .arg(dll));
    let imports = text
        .lines()
        .filter_map(|l| l.trim().strip_prefix("DLL Name:"))
        .map(|n| n.trim().to_owned())
        .collect();
    let exports = text
        .lines()
        .skip_while(|l| !l.contains("[Ordinal/Name Pointer] Table"))
        .skip(1)
        .take_while(|l| l.trim_start().starts_with('['))
        .filter_map(|l| l.split(']').nth(1).map(|n| n.trim().to_owned()))
        .collect();
    (imports, exports)
}

#[test]
fn win64_dlls_import_system_dlls_only_and_export_the_fmi2_functions() {
    if fmus_dir().is_none() {
        return;
    }
    let dir = work_dir("win64-pe");
    let expected: BTreeSet<String> = FMI2_FUNCTIONS.iter().map(|s| s.to_string()).collect();
    for model in MODELS {
        let dll = dir.join(format!("{model}.dll"));
        write(&dll, binary(model, "win64"));
        let (imports, exports) = pe_facts(&dll);
        println!("{model} win64: imports {}", imports.join(", "));
        for i in &imports {
            let l = i.to_ascii_lowercase();
            assert!(
                l.starts_with("api-ms-win-")
                    || [
                        "kernel32.dll",
                        "ntdll.dll",
                        "msvcrt.dll",
                        "ucrtbase.dll",
                        "advapi32.dll",
                        "bcrypt.dll",
                        "bcryptprimitives.dll",
                        "userenv.dll",
                        "ws2_32.dll",
                        "synchronization.dll",
                    ]
                    .contains(&l.as_str()),
                "{model} win64 imports {i}, not a system DLL"
            );
        }
        assert_eq!(exports, expected, "{model} win64: exports");
    }
}

/// Builds the test-only `bcryptprimitives.dll` into `dir`: Wine 8 has no `ProcessPrng`,
/// which Rust's std imports.
fn processprng_shim(dir: &Path) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    run(Command::new("x86_64-w64-mingw32-gcc")
        .args(["-shared", "-O2", "-o"])
        .arg(dir.join("bcryptprimitives.dll"))
        .arg(root.join("tests/platforms/processprng.c"))
        .arg("-ladvapi32"));
}

/// Runs the Windows program `exe` with `args` under Wine in `dir` (one Wine prefix for
/// all runs, `target/platforms-tests/wineprefix`, one run at a time); returns stdout.
fn wine(dir: &Path, exe: &Path, args: &[&str]) -> String {
    static ONE_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let prefix = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/platforms-tests/wineprefix");
    let wine = find_program("wine64", &["/usr/lib/wine/wine64", "/usr/bin/wine"]);
    let (stdout, _) = run(Command::new(&wine)
        .arg(exe)
        .args(args)
        .current_dir(dir)
        .env("WINEPREFIX", prefix)
        .env("WINEDEBUG", "-all")
        .env("WINEDLLOVERRIDES", "mscoree,mshtml=;bcryptprimitives=n,b")
        .env_remove("DISPLAY"));
    stdout
}

#[test]
fn win64_runs_the_c_example_under_wine_like_linux64() {
    if fmus_dir().is_none() {
        return;
    }
    let dir = work_dir("win64-c");
    write(&dir.join("arm26.dll"), binary("Arm26", "win64"));
    processprng_shim(&dir);
    let exe = dir.join("reference_flexion.exe");
    // mingw-w64's own printf: %.17g printed exactly as glibc does
    run(Command::new("x86_64-w64-mingw32-gcc")
        .arg("-D__USE_MINGW_ANSI_STDIO=1")
        .args(c_flags())
        .arg(format!("-L{}", dir.display()))
        .arg("-larm26")
        .arg("-o")
        .arg(&exe));
    let stdout = wine(&dir, &exe, &["flexion.csv"]);
    println!("win64 (wine): {}", stdout.trim());
    compare_with_linux64("win64", &read_rows(&dir.join("flexion.csv")));
}

#[test]
fn aarch64_linux_runs_the_c_example_under_qemu_like_linux64() {
    if fmus_dir().is_none() {
        return;
    }
    let dir = work_dir("aarch64-c");
    write(&dir.join("libarm26.so"), binary("Arm26", "aarch64-linux"));
    let exe = dir.join("reference_flexion");
    run(Command::new("aarch64-linux-gnu-gcc")
        .args(c_flags())
        .arg(format!("-L{}", dir.display()))
        .arg("-larm26")
        .arg(format!("-Wl,-rpath,{}", dir.display()))
        .arg("-o")
        .arg(&exe));
    let csv = dir.join("flexion.csv");
    let (stdout, _) = run(qemu(&exe).arg(&csv));
    println!("aarch64-linux (qemu): {}", stdout.trim());
    compare_with_linux64("aarch64-linux", &read_rows(&csv));
}

/// `qemu-aarch64` running the aarch64 program `exe` (the cross toolchain's libraries).
fn qemu(exe: &Path) -> Command {
    let mut cmd = Command::new("qemu-aarch64");
    cmd.args(["-L", "/usr/aarch64-linux-gnu"])
        .arg(exe)
        .env_remove("LD_LIBRARY_PATH");
    cmd
}

/// The controller's outputs: 3 x 6 (u, u_open, u_closed per muscle).
const CONTROLLER_OUTPUTS: usize = 18;

/// The compiler flags of `tests/platforms/controller_run.c`.
fn controller_c_flags() -> Vec<String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    vec![
        "-std=c11".into(),
        "-O2".into(),
        format!("-I{}", root.join("include/fmi2").display()),
        root.join("tests/platforms/controller_run.c")
            .display()
            .to_string(),
    ]
}

/// The GUID of the packaged `Controller.fmu` (its modelDescription.xml).
fn controller_guid() -> String {
    let xml = String::from_utf8_lossy(
        fmu("Controller")
            .get("modelDescription.xml")
            .expect("Controller.fmu has a modelDescription.xml"),
    )
    .into_owned();
    let at = xml.find("guid=\"").expect("a guid attribute") + "guid=\"".len();
    xml[at..at + xml[at..].find('"').expect("end of the guid")].to_owned()
}

/// Writes `Controller.fmu`'s `resources/` into `dir/resources`; returns that folder.
fn controller_resources(dir: &Path) -> PathBuf {
    let resources = dir.join("resources");
    for (name, bytes) in fmu("Controller") {
        if let Some(file) = name.strip_prefix("resources/") {
            if !file.is_empty() && !file.ends_with('/') {
                let path = resources.join(file);
                std::fs::create_dir_all(path.parent().expect("a folder")).expect("resources");
                write(&path, bytes);
            }
        }
    }
    assert!(
        resources.join("reference.csv").is_file(),
        "Controller.fmu has no resources/reference.csv"
    );
    resources
}

/// The rows (time, then the 18 outputs) of a CSV `controller_run` wrote.
fn read_controller_rows(csv: &Path) -> Vec<Vec<f64>> {
    let text = std::fs::read_to_string(csv).unwrap_or_else(|e| panic!("{}: {e}", csv.display()));
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| {
            l.trim()
                .split(',')
                .map(|x| {
                    x.parse()
                        .unwrap_or_else(|_| panic!("{}: bad row {l:?}", csv.display()))
                })
                .collect()
        })
        .collect();
    assert_eq!(rows.len(), 1000, "{}: 1000 steps expected", csv.display());
    assert!(rows.iter().all(|r| r.len() == 1 + CONTROLLER_OUTPUTS));
    rows
}

/// `controller_run` against the packaged linux64 `Controller.so` (built and run once).
fn linux64_controller_rows() -> &'static [Vec<f64>] {
    static ROWS: OnceLock<Vec<Vec<f64>>> = OnceLock::new();
    ROWS.get_or_init(|| {
        let dir = work_dir("linux64-controller");
        write(
            &dir.join("libcontroller.so"),
            binary("Controller", "linux64"),
        );
        let resources = controller_resources(&dir);
        let exe = dir.join("controller_run");
        run(Command::new("cc")
            .args(controller_c_flags())
            .arg(format!("-L{}", dir.display()))
            .arg("-lcontroller")
            .arg(format!("-Wl,-rpath,{}", dir.display()))
            .arg("-o")
            .arg(&exe));
        let csv = dir.join("controller.csv");
        let uri = format!("file://{}", resources.display());
        let (stdout, _) = run(Command::new(&exe)
            .arg(controller_guid())
            .arg(&uri)
            .arg(&csv)
            .env("LD_LIBRARY_PATH", &dir));
        println!("Controller linux64: {}", stdout.trim());
        let rows = read_controller_rows(&csv);
        // the reflex acted: u_closed is not 0 throughout
        assert!(
            rows.iter()
                .any(|r| r[1 + 2 * 6..].iter().any(|u| u.abs() > 1e-3)),
            "Controller linux64: the reflex never acted"
        );
        rows
    })
}

/// Compares the controller's run `rows` on `platform` with linux64: every output at most
/// 1e-12 apart; prints the difference and whether the runs are bit-identical.
fn compare_controller_with_linux64(platform: &str, rows: &[Vec<f64>]) {
    let reference = linux64_controller_rows();
    let mut max = 0.0f64;
    let mut differing = 0;
    for (a, b) in rows.iter().zip(reference) {
        assert_eq!(a[0], b[0], "Controller {platform}: time column differs");
        for (x, y) in a[1..].iter().zip(&b[1..]) {
            max = max.max((x - y).abs());
        }
        if a.iter().zip(b).any(|(x, y)| x.to_bits() != y.to_bits()) {
            differing += 1;
        }
    }
    println!(
        "Controller {platform} vs linux64: max |du| over the 18 outputs = {max:e}; {}",
        if differing == 0 {
            "bit-identical (all 1000 rows, printed with 17 digits)".to_owned()
        } else {
            format!("NOT bit-identical: {differing} of 1000 rows differ")
        }
    );
    assert!(
        max <= 1e-12,
        "Controller {platform} and linux64 differ by {max:e}"
    );
}

#[test]
fn linux64_runs_the_controller() {
    if fmus_dir().is_none() {
        return;
    }
    assert_eq!(linux64_controller_rows().len(), 1000);
}

#[test]
fn win64_controller_under_wine_like_linux64() {
    if fmus_dir().is_none() {
        return;
    }
    let dir = work_dir("win64-controller");
    write(&dir.join("controller.dll"), binary("Controller", "win64"));
    let resources = controller_resources(&dir);
    processprng_shim(&dir);
    let exe = dir.join("controller_run.exe");
    run(Command::new("x86_64-w64-mingw32-gcc")
        .arg("-D__USE_MINGW_ANSI_STDIO=1")
        .args(controller_c_flags())
        .arg(format!("-L{}", dir.display()))
        .arg("-lcontroller")
        .arg("-o")
        .arg(&exe));
    // the URI a Windows importer writes: Wine's drive Z: is the root of this file system
    let uri = format!("file:///Z:{}", resources.display());
    let stdout = wine(&dir, &exe, &[&controller_guid(), &uri, "controller.csv"]);
    println!("Controller win64 (wine): {}", stdout.trim());
    compare_controller_with_linux64("win64", &read_controller_rows(&dir.join("controller.csv")));
}

#[test]
fn aarch64_linux_controller_under_qemu_like_linux64() {
    if fmus_dir().is_none() {
        return;
    }
    let dir = work_dir("aarch64-controller");
    write(
        &dir.join("libcontroller.so"),
        binary("Controller", "aarch64-linux"),
    );
    let resources = controller_resources(&dir);
    let exe = dir.join("controller_run");
    run(Command::new("aarch64-linux-gnu-gcc")
        .args(controller_c_flags())
        .arg(format!("-L{}", dir.display()))
        .arg("-lcontroller")
        .arg(format!("-Wl,-rpath,{}", dir.display()))
        .arg("-o")
        .arg(&exe));
    let csv = dir.join("controller.csv");
    let uri = format!("file://{}", resources.display());
    let (stdout, _) = run(qemu(&exe).arg(controller_guid()).arg(&uri).arg(&csv));
    println!("Controller aarch64-linux (qemu): {}", stdout.trim());
    compare_controller_with_linux64("aarch64-linux", &read_controller_rows(&csv));
}

/// What one architecture of a Mach-O file says of itself.
#[derive(Debug)]
struct MachO {
    /// `cputype` of the header.
    cpu: u32,
    /// The names in the export trie (what dyld resolves).
    trie_exports: BTreeSet<String>,
    /// The external defined symbols of the symbol table.
    symtab_exports: BTreeSet<String>,
    /// The libraries it loads (`LC_LOAD_DYLIB` and kin).
    dylibs: Vec<String>,
    /// Its own install name (`LC_ID_DYLIB`).
    install_name: Option<String>,
    /// What its code signature (`LC_CODE_SIGNATURE`) says, if it has one: checked
    /// ([`check_code_signature`]).
    signature: Option<Result<String, String>>,
}

/// `CPU_TYPE_X86_64`.
const CPU_X86_64: u32 = 0x0100_0007;
/// `CPU_TYPE_ARM64`.
const CPU_ARM64: u32 = 0x0100_000c;

fn be32(b: &[u8], at: usize) -> u32 {
    u32::from_be_bytes(b[at..at + 4].try_into().expect("4 bytes"))
}

fn le32(b: &[u8], at: usize) -> u32 {
    u32::from_le_bytes(b[at..at + 4].try_into().expect("4 bytes"))
}

/// The NUL-terminated string at `at`.
fn c_str(b: &[u8], at: usize) -> String {
    let end = b[at..]
        .iter()
        .position(|&c| c == 0)
        .map_or(b.len(), |n| at + n);
    String::from_utf8_lossy(&b[at..end]).into_owned()
}

/// The ULEB128 number at `*at` (advanced past it).
fn uleb(b: &[u8], at: &mut usize) -> u64 {
    let (mut v, mut shift) = (0u64, 0);
    loop {
        let byte = b[*at];
        *at += 1;
        v |= u64::from(byte & 0x7f) << shift;
        shift += 7;
        if byte & 0x80 == 0 {
            return v;
        }
    }
}

/// The names of the export trie `trie`, from the node at `node` with the prefix `prefix`.
fn trie_names(trie: &[u8], node: usize, prefix: &str, names: &mut BTreeSet<String>, depth: u32) {
    assert!(depth < 256, "export trie too deep (a loop?)");
    let mut at = node;
    let terminal = uleb(trie, &mut at) as usize;
    if terminal > 0 {
        names.insert(prefix.to_owned());
    }
    at += terminal;
    let children = trie[at];
    at += 1;
    for _ in 0..children {
        let edge = c_str(trie, at);
        at += edge.len() + 1;
        let child = uleb(trie, &mut at) as usize;
        trie_names(trie, child, &format!("{prefix}{edge}"), names, depth + 1);
    }
}

/// Parses one 64-bit little-endian Mach-O image.
fn parse_macho(b: &[u8]) -> MachO {
    assert_eq!(le32(b, 0), 0xfeed_facf, "not a 64-bit Mach-O image");
    let cpu = le32(b, 4);
    let ncmds = le32(b, 16);
    let mut at = 32;
    let mut m = MachO {
        cpu,
        trie_exports: BTreeSet::new(),
        symtab_exports: BTreeSet::new(),
        dylibs: Vec::new(),
        install_name: None,
        signature: None,
    };
    for _ in 0..ncmds {
        let (cmd, size) = (le32(b, at), le32(b, at + 4) as usize);
        match cmd {
            // LC_SYMTAB: nlist_64 entries {strx u32, type u8, sect u8, desc u16, value u64}
            0x2 => {
                let (symoff, nsyms, stroff) = (
                    le32(b, at + 8) as usize,
                    le32(b, at + 12) as usize,
                    le32(b, at + 16) as usize,
                );
                for i in 0..nsyms {
                    let e = symoff + 16 * i;
                    let ty = b[e + 4];
                    // N_EXT, N_SECT, no N_STAB, no N_PEXT
                    if ty & 0xe0 == 0 && ty & 0x0e == 0x0e && ty & 0x01 != 0 && ty & 0x10 == 0 {
                        m.symtab_exports
                            .insert(c_str(b, stroff + le32(b, e) as usize));
                    }
                }
            }
            // LC_LOAD_DYLIB, LC_LOAD_WEAK_DYLIB, LC_REEXPORT_DYLIB, LC_LAZY_LOAD_DYLIB,
            // LC_LOAD_UPWARD_DYLIB
            0xc | 0x8000_0018 | 0x8000_001f | 0x20 | 0x8000_0023 => {
                m.dylibs.push(c_str(b, at + le32(b, at + 8) as usize));
            }
            // LC_ID_DYLIB
            0xd => m.install_name = Some(c_str(b, at + le32(b, at + 8) as usize)),
            // LC_CODE_SIGNATURE: linkedit_data_command {dataoff, datasize}
            0x1d => {
                let (off, len) = (le32(b, at + 8) as usize, le32(b, at + 12) as usize);
                m.signature = Some(check_code_signature(b, off, len));
            }
            // LC_DYLD_INFO(_ONLY): export_off, export_size at +40, +44
            0x22 | 0x8000_0022 => {
                let (off, len) = (le32(b, at + 40) as usize, le32(b, at + 44) as usize);
                if len > 0 {
                    trie_names(&b[off..off + len], 0, "", &mut m.trie_exports, 0);
                }
            }
            // LC_DYLD_EXPORTS_TRIE: linkedit_data_command {dataoff, datasize}
            0x8000_0033 => {
                let (off, len) = (le32(b, at + 8) as usize, le32(b, at + 12) as usize);
                if len > 0 {
                    trie_names(&b[off..off + len], 0, "", &mut m.trie_exports, 0);
                }
            }
            _ => {}
        }
        at += size;
    }
    m
}

/// Checks the code signature at `off..off + len` of the Mach-O image `b`: a superblob
/// whose CodeDirectory (SHA-256) hashes every page of the image up to the signature, as
/// the bytes are now. Returns the CodeDirectory's flags and identifier, or what is wrong.
fn check_code_signature(b: &[u8], off: usize, len: usize) -> Result<String, String> {
    let blob = b
        .get(off..off + len)
        .ok_or("the signature is beyond the file")?;
    if be32(blob, 0) != 0xfade_0cc0 {
        return Err(format!("superblob magic {:#x}", be32(blob, 0)));
    }
    let count = be32(blob, 8) as usize;
    let cd_at = (0..count)
        .map(|i| be32(blob, 16 + 8 * i) as usize)
        .find(|&o| be32(blob, o) == 0xfade_0c02)
        .ok_or("no CodeDirectory")?;
    let cd = &blob[cd_at..];
    let (flags, hash_off, ident_off) = (be32(cd, 12), be32(cd, 16), be32(cd, 20));
    let (n_code, code_limit) = (be32(cd, 28) as usize, be32(cd, 32) as usize);
    let (hash_size, hash_type, page_shift) = (cd[36] as usize, cd[37], cd[39]);
    if hash_type != 2 || hash_size != 32 {
        return Err(format!(
            "hash type {hash_type} of {hash_size} bytes, not SHA-256"
        ));
    }
    if code_limit != off {
        return Err(format!(
            "the signature covers {code_limit} bytes, the code ends at {off}"
        ));
    }
    let page = 1usize << page_shift;
    if n_code != code_limit.div_ceil(page) {
        return Err(format!(
            "{n_code} page hashes for {code_limit} bytes of {page}-byte pages"
        ));
    }
    for k in 0..n_code {
        let start = k * page;
        let want = &cd[hash_off as usize + k * 32..][..32];
        if sha256(&b[start..code_limit.min(start + page)]) != want {
            return Err(format!("page {k} of {n_code} does not match its hash"));
        }
    }
    Ok(format!(
        "CodeDirectory flags {flags:#x}, identifier {:?}, {n_code} pages of {page} bytes hashed \
         and matching",
        c_str(cd, ident_off as usize)
    ))
}

/// SHA-256 of `data` (FIPS 180-4), for [`check_code_signature`].
fn sha256(data: &[u8]) -> [u8; 32] {
    const K: [u32; 64] = [
        0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4,
        0xab1c5ed5, 0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe,
        0x9bdc06a7, 0xc19bf174, 0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f,
        0x4a7484aa, 0x5cb0a9dc, 0x76f988da, 0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7,
        0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967, 0x27b70a85, 0x2e1b2138, 0x4d2c6dfc,
        0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85, 0xa2bfe8a1, 0xa81a664b,
        0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070, 0x19a4c116,
        0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
        0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7,
        0xc67178f2,
    ];
    let mut h: [u32; 8] = [
        0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab,
        0x5be0cd19,
    ];
    let mut msg = data.to_vec();
    msg.push(0x80);
    while msg.len() % 64 != 56 {
        msg.push(0);
    }
    msg.extend_from_slice(&((data.len() as u64) * 8).to_be_bytes());
    for block in msg.chunks(64) {
        let mut w = [0u32; 64];
        for i in 0..16 {
            w[i] = u32::from_be_bytes(block[4 * i..4 * i + 4].try_into().expect("4 bytes"));
        }
        for i in 16..64 {
            let s0 = w[i - 15].rotate_right(7) ^ w[i - 15].rotate_right(18) ^ (w[i - 15] >> 3);
            let s1 = w[i - 2].rotate_right(17) ^ w[i - 2].rotate_right(19) ^ (w[i - 2] >> 10);
            w[i] = w[i - 16]
                .wrapping_add(s0)
                .wrapping_add(w[i - 7])
                .wrapping_add(s1);
        }
        let mut v = h;
        for i in 0..64 {
            let s1 = v[4].rotate_right(6) ^ v[4].rotate_right(11) ^ v[4].rotate_right(25);
            let ch = (v[4] & v[5]) ^ (!v[4] & v[6]);
            let t1 = v[7]
                .wrapping_add(s1)
                .wrapping_add(ch)
                .wrapping_add(K[i])
                .wrapping_add(w[i]);
            let s0 = v[0].rotate_right(2) ^ v[0].rotate_right(13) ^ v[0].rotate_right(22);
            let maj = (v[0] & v[1]) ^ (v[0] & v[2]) ^ (v[1] & v[2]);
            let t2 = s0.wrapping_add(maj);
            v = [
                t1.wrapping_add(t2),
                v[0],
                v[1],
                v[2],
                v[3].wrapping_add(t1),
                v[4],
                v[5],
                v[6],
            ];
        }
        for (x, y) in h.iter_mut().zip(v) {
            *x = x.wrapping_add(y);
        }
    }
    let mut out = [0u8; 32];
    for (i, x) in h.iter().enumerate() {
        out[4 * i..4 * i + 4].copy_from_slice(&x.to_be_bytes());
    }
    out
}

#[test]
fn sha256_of_known_messages() {
    let hex = |d: [u8; 32]| d.iter().map(|b| format!("{b:02x}")).collect::<String>();
    assert_eq!(
        hex(sha256(b"")),
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"
    );
    assert_eq!(
        hex(sha256(b"abc")),
        "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
    );
    // two blocks
    assert_eq!(
        hex(sha256(
            b"abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"
        )),
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1"
    );
}

/// Parses a universal (fat) Mach-O file: one [`MachO`] per architecture.
fn parse_fat(b: &[u8]) -> Vec<MachO> {
    assert_eq!(be32(b, 0), 0xcafe_babe, "not a universal (fat) Mach-O file");
    let n = be32(b, 4) as usize;
    (0..n)
        .map(|i| {
            // fat_arch {cputype, cpusubtype, offset, size, align}, big-endian
            let e = 8 + 20 * i;
            let (cpu, off, size) = (
                be32(b, e),
                be32(b, e + 8) as usize,
                be32(b, e + 12) as usize,
            );
            let m = parse_macho(&b[off..off + size]);
            assert_eq!(m.cpu, cpu, "fat header and image disagree on the CPU");
            m
        })
        .collect()
}

#[test]
fn darwin64_is_universal_with_the_fmi2_exports_and_system_libraries_only() {
    if fmus_dir().is_none() {
        return;
    }
    let expected: BTreeSet<String> = FMI2_FUNCTIONS.iter().map(|s| format!("_{s}")).collect();
    for model in MODELS {
        let slices = parse_fat(binary(model, "darwin64"));
        let cpus: BTreeSet<u32> = slices.iter().map(|m| m.cpu).collect();
        assert_eq!(
            cpus,
            BTreeSet::from([CPU_X86_64, CPU_ARM64]),
            "{model} darwin64: architectures"
        );
        assert_eq!(slices.len(), 2, "{model} darwin64: two architectures");
        for m in &slices {
            let arch = if m.cpu == CPU_ARM64 {
                "arm64"
            } else {
                "x86_64"
            };
            println!("{model} darwin64 {arch}: links {}", m.dylibs.join(", "));
            // exactly the fmi2 functions: rust-lld honours rustc's export list, and keeps
            // what it synthesizes (`__mh_dylib_header`, `___dso_handle`) private, as
            // Apple's ld does
            for (what, exports) in [
                ("export trie", &m.trie_exports),
                ("symbol table", &m.symtab_exports),
            ] {
                let others: Vec<&String> = exports.difference(&expected).collect();
                println!(
                    "{model} darwin64 {arch}: {what}: {} of the 34 _fmi2 functions, {} other \
                     symbols {others:?}",
                    exports.intersection(&expected).count(),
                    others.len()
                );
                assert_eq!(exports, &expected, "{model} {arch}: the {what}");
            }
            println!(
                "{model} darwin64 {arch}: install name {:?}",
                m.install_name.as_deref().unwrap_or("none")
            );
            match (&m.signature, m.cpu) {
                (Some(Ok(what)), _) => println!("{model} darwin64 {arch}: code signature: {what}"),
                (Some(Err(e)), _) => panic!("{model} {arch}: code signature: {e}"),
                // macOS on arm64 loads no unsigned code
                (None, CPU_ARM64) => panic!("{model} arm64: no code signature"),
                (None, _) => println!("{model} darwin64 {arch}: no code signature"),
            }
            assert!(
                !m.dylibs.is_empty(),
                "{model} {arch}: links no library at all"
            );
            for d in &m.dylibs {
                assert!(
                    d.starts_with("/usr/lib/") || d.starts_with("/System/Library/"),
                    "{model} {arch} links {d}, not a system library"
                );
            }
        }
    }
    // a second opinion where llvm-objdump is installed
    if Command::new("llvm-objdump")
        .arg("--version")
        .output()
        .is_ok()
    {
        let dir = work_dir("darwin64");
        let dylib = dir.join("Arm26.dylib");
        write(&dylib, binary("Arm26", "darwin64"));
        let (text, _) = run(Command::new("llvm-objdump")
            .args(["--macho", "--exports-trie", "--arch=all"])
            .arg(&dylib));
        for f in FMI2_FUNCTIONS {
            assert_eq!(
                text.matches(&format!(" _{f}\n")).count()
                    + text.matches(&format!(" _{f}\r\n")).count(),
                2,
                "llvm-objdump: _{f} in both architectures:\n{text}"
            );
        }
        println!("llvm-objdump agrees: the 34 _fmi2 exports in both architectures");
    }
}

#[test]
fn fmpy_and_fmutool_accept_the_multi_platform_fmus() {
    let Some(dir) = fmus_dir() else {
        return;
    };
    let venv = PathBuf::from(std::env::var_os(VENV_ENV).unwrap_or_else(|| {
        panic!("{VENV_ENV} is not set: the venv with fmpy and fmutool (.ci/platforms makes it)")
    }));
    for model in MODELS {
        let path = dir.join(format!("{model}.fmu"));
        let (stdout, _) = run(Command::new(venv.join("bin/fmpy"))
            .arg("validate")
            .arg(&path));
        assert!(
            stdout.contains("No problems found"),
            "fmpy validate {model}:\n{stdout}"
        );
        let out = Command::new(venv.join("bin/fmutool"))
            .arg("-input")
            .arg(&path)
            .args(["-summary", "-check"])
            .output()
            .expect("run fmutool");
        let text = String::from_utf8_lossy(&out.stdout).into_owned()
            + &String::from_utf8_lossy(&out.stderr);
        assert!(out.status.success(), "fmutool {model}:\n{text}");
        assert!(
            text.contains("No semantic error"),
            "fmutool -check {model}:\n{text}"
        );
        let listed: Vec<&str> = text
            .lines()
            .skip_while(|l| !l.contains("Supported platforms"))
            .skip(1)
            .map_while(|l| l.split("| |  - ").nth(1))
            .map(str::trim)
            .collect();
        println!("{model}: fmpy validate: no problems; fmutool -check: no semantic error; fmutool lists platforms {listed:?}");
        for p in ["linux64", "win64", "darwin64"] {
            assert!(
                listed.contains(&p),
                "fmutool does not list {p} for {model}:\n{text}"
            );
        }
        let (info, _) = run(Command::new(venv.join("bin/fmpy")).arg("info").arg(&path));
        if let Some(l) = info
            .lines()
            .find(|l| l.trim_start().starts_with("Platforms"))
        {
            println!("{model}: fmpy info: {}", l.trim());
        }
    }
}
