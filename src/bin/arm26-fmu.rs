//! Packages the FMUs of this repository and the SSPs that couple them.
//!
//! - `arm26-fmu [--out target/fmu/Arm26.fmu] [--library libarm26.so]`: `Arm26.fmu` from the
//!   library built into this program (`build.rs`; else the one beside it, or `--library
//!   FILE`) (modelDescription.xml, binaries/linux64/Arm26.so, documentation/index.html);
//!   the description and the page are the committed `fmu/` files, which the FMU crate's
//!   tests regenerate from its variable table.
//! - `arm26-fmu --controller [--out target/fmu/Controller.fmu] [--library
//!   libcontroller.so] [--params FILE] [--arm-library libarm26.so]`: `Controller.fmu`
//!   (`crates/controller-fmu`): its committed description, `binaries/linux64/Controller.so`
//!   from `libcontroller.so` beside this program or in `deps/` (`cargo build --release`
//!   at the workspace root builds it; it is not built into this program, so `cargo build`
//!   stays as lean as before), and `resources/reference.csv`, generated: the control
//!   setting's reference flexion (`params/control.json`, built in, or `--params`) run by
//!   the master through Arm26.fmu on the fixed 1 ms grid, its λ, λ̇ on the grid
//!   (`arm26::master::ssp::Setting`). The FMU written is loaded back and initialized with
//!   the setting's kp, so a stale library (another GUID) or a reference it cannot read is
//!   an error here.
//! - `arm26-fmu --exoskeleton [--out target/fmu/Exoskeleton.fmu] [--library
//!   libexo_fmu.so]`: `Exoskeleton.fmu` from the `exo_fmu` example (`cargo build --release
//!   --example exo_fmu`; default `examples/libexo_fmu.so` beside this program).
//! - `arm26-fmu --ssp [--out-dir target/ssp] [--params FILE] [--arm-library FILE]
//!   [--controller-library FILE] [--exoskeleton-library FILE]`: the SSP 1.0 packages
//!   `Arm26_Controller.ssp` (the reference flexion, closed loop 50 ms) and
//!   `Arm26_Controller_Exoskeleton.ssp` (plus the exoskeleton and the pulse of
//!   `examples/exoskeleton/couple.rs`), with the three FMUs packaged as above
//!   (`arm26::master::ssp`).
//! - `arm26-fmu --all-platforms | --platforms linux64,win64 [--controller [--params FILE]
//!   | --exoskeleton] [--out FILE.fmu] [--target-dir DIR]` cross-builds the library for
//!   every platform of [`arm26::master::fmu::package::Platform`] (linux64 on glibc 2.17,
//!   win64, darwin64 as one universal x86_64 + arm64 dylib, aarch64-linux on glibc 2.17)
//!   into `target/platforms` (`--target-dir DIR`) and packages all of them (Arm26.fmu, or
//!   Controller.fmu with its generated reference, or Exoskeleton.fmu). The tools: `cargo
//!   zigbuild` with zig (Linux, macOS), `x86_64-w64-mingw32-gcc` (Windows) and the rustup
//!   targets; a missing one is named with how to install it (`.ci/platforms` installs
//!   all).

use arm26::master::fmu::package::{self, Cdylib, CrossBuild, Platform};
use arm26::master::paper::control_setting::ControlParams;
use arm26::master::ssp::{self, Fmus, Setting};
use arm26::master::Fmu;
use std::path::{Path, PathBuf};
use std::sync::Arc;

#[path = "../../examples/exoskeleton/package.rs"]
mod exo_package;

const USAGE: &str = "usage: arm26-fmu [--out FILE.fmu] [--library libarm26.so]
       arm26-fmu --controller [--out FILE.fmu] [--library libcontroller.so] [--params FILE] [--arm-library libarm26.so]
       arm26-fmu --exoskeleton [--out FILE.fmu] [--library libexo_fmu.so]
       arm26-fmu --ssp [--out-dir DIR] [--params FILE] [--arm-library FILE] [--controller-library FILE] [--exoskeleton-library FILE]
       arm26-fmu --all-platforms | --platforms LIST  [--controller [--params FILE] | --exoskeleton] [--out FILE.fmu] [--target-dir DIR]

  (nothing)         Arm26.fmu with binaries/linux64 from this build (default target/fmu/Arm26.fmu)
  --controller      Controller.fmu (crates/controller-fmu) with resources/reference.csv, the spindle
                    reference of the control setting's reference flexion run through Arm26.fmu
                    (default target/fmu/Controller.fmu; the library: libcontroller.so beside this
                    program, built by `cargo build --release`)
  --exoskeleton     Exoskeleton.fmu (the exo_fmu example; default target/fmu/Exoskeleton.fmu; the
                    library: examples/libexo_fmu.so beside this program)
  --ssp             Arm26_Controller.ssp and Arm26_Controller_Exoskeleton.ssp (SSP 1.0) into
                    --out-dir (default target/ssp)
  --params FILE     the control setting (default: the built-in params/control.json)
  --all-platforms   cross-build and package linux64 (glibc 2.17), win64, darwin64
                    (universal x86_64 + arm64) and aarch64-linux (glibc 2.17)
  --platforms LIST  the same for some of them (comma-separated folder names)
  --target-dir DIR  target directory of the cross builds (default target/platforms)";

/// What to package.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum What {
    Arm26,
    Controller,
    Exoskeleton,
    Ssp,
}

/// The command line.
#[derive(Debug, Default)]
struct Args {
    what: Option<What>,
    out: Option<PathBuf>,
    out_dir: Option<PathBuf>,
    library: Option<PathBuf>,
    arm_library: Option<PathBuf>,
    controller_library: Option<PathBuf>,
    exoskeleton_library: Option<PathBuf>,
    params: Option<PathBuf>,
    platforms: Option<Vec<Platform>>,
    target_dir: Option<PathBuf>,
}

fn main() {
    if let Err(e) = run() {
        eprintln!("arm26-fmu: {e}");
        std::process::exit(1);
    }
}

/// Parses the arguments; `None` for `--help`.
fn parse() -> Result<Option<Args>, String> {
    let mut a = Args::default();
    let mut args = std::env::args().skip(1);
    let pick = |a: &mut Args, w: What, flag: &str| match a.what {
        Some(other) if other != w => Err(format!(
            "{flag} cannot be combined with {} (see --help)",
            match other {
                What::Controller => "--controller",
                What::Exoskeleton => "--exoskeleton",
                What::Ssp => "--ssp",
                What::Arm26 => "Arm26",
            }
        )),
        _ => {
            a.what = Some(w);
            Ok(())
        }
    };
    while let Some(flag) = args.next() {
        let mut value = |f: &str| args.next().ok_or(format!("{f} needs a value"));
        match flag.as_str() {
            "--out" => a.out = Some(value("--out")?.into()),
            "--out-dir" => a.out_dir = Some(value("--out-dir")?.into()),
            "--library" => a.library = Some(value("--library")?.into()),
            "--arm-library" => a.arm_library = Some(value("--arm-library")?.into()),
            "--controller-library" => {
                a.controller_library = Some(value("--controller-library")?.into())
            }
            "--exoskeleton-library" => {
                a.exoskeleton_library = Some(value("--exoskeleton-library")?.into())
            }
            "--params" => a.params = Some(value("--params")?.into()),
            "--target-dir" => a.target_dir = Some(value("--target-dir")?.into()),
            "--all-platforms" => a.platforms = Some(Platform::ALL.to_vec()),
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
                a.platforms = Some(picked);
            }
            "--controller" => pick(&mut a, What::Controller, "--controller")?,
            "--exoskeleton" => pick(&mut a, What::Exoskeleton, "--exoskeleton")?,
            "--ssp" => pick(&mut a, What::Ssp, "--ssp")?,
            "-h" | "--help" => {
                println!("{USAGE}");
                return Ok(None);
            }
            other => return Err(format!("unknown argument {other:?} (see --help)")),
        }
    }
    let what = *a.what.get_or_insert(What::Arm26);
    let refuse = |given: bool, why: &str| {
        if given {
            Err(format!("{why} (see --help)"))
        } else {
            Ok(())
        }
    };
    let ssp = what == What::Ssp;
    let settled = matches!(what, What::Controller | What::Ssp);
    refuse(a.out_dir.is_some() && !ssp, "--out-dir is for --ssp")?;
    refuse(
        a.out.is_some() && ssp,
        "--out names one FMU: --ssp writes into --out-dir",
    )?;
    refuse(
        a.params.is_some() && !settled,
        "--params is for --controller and --ssp",
    )?;
    refuse(
        a.arm_library.is_some() && !settled,
        "--arm-library is for --controller and --ssp (Arm26.fmu alone: --library)",
    )?;
    refuse(
        a.controller_library.is_some() && !ssp,
        "--controller-library is for --ssp (with --controller: --library)",
    )?;
    refuse(
        a.exoskeleton_library.is_some() && !ssp,
        "--exoskeleton-library is for --ssp (with --exoskeleton: --library)",
    )?;
    refuse(
        a.library.is_some() && ssp,
        "--library names the library of one FMU: --ssp takes --arm-library, --controller-library and --exoskeleton-library",
    )?;
    refuse(
        a.target_dir.is_some() && a.platforms.is_none(),
        "--target-dir is for --all-platforms and --platforms",
    )?;
    if a.platforms.is_some() {
        refuse(
            a.library.is_some(),
            "--library packages a linux64 library as it is: not with --all-platforms/--platforms",
        )?;
        refuse(
            ssp,
            "--ssp packages the linux64 FMUs of this build: not with --all-platforms/--platforms",
        )?;
    }
    Ok(Some(a))
}

/// The control setting: `--params`, else the built-in one.
fn control_setting(a: &Args) -> Result<ControlParams, String> {
    match &a.params {
        Some(p) => ControlParams::load(p),
        None => ControlParams::builtin(),
    }
}

/// This program's path.
fn exe() -> Result<PathBuf, String> {
    std::env::current_exe().map_err(|e| format!("cannot locate this program: {e}"))
}

/// The bytes of a library: `given`, else `default` (its error says how to build it, or
/// which `flag` names another).
fn read_library(
    given: Option<&Path>,
    default: PathBuf,
    build: &str,
    flag: &str,
) -> Result<Vec<u8>, String> {
    let path = given.map_or(default, Path::to_path_buf);
    std::fs::read(&path).map_err(|e| {
        let hint = if given.is_some() {
            format!("the file given with {flag}")
        } else {
            format!("build it with `{build}`, or name it with {flag}")
        };
        format!("cannot read the library {}: {e} ({hint})", path.display())
    })
}

/// The Arm26 library: `given`, else the one built into this program or beside it.
fn arm_library(given: Option<&Path>) -> Result<Vec<u8>, String> {
    match given {
        Some(p) => read_library(Some(p), p.to_path_buf(), "", "--arm-library"),
        None => Ok(package::default_library(&exe()?)?.into_owned()),
    }
}

/// The Controller library: `given` (with `flag`), else `libcontroller.so` beside this
/// program.
fn controller_library(given: Option<&Path>, flag: &str) -> Result<Vec<u8>, String> {
    read_library(
        given,
        package::find_library_named(&exe()?, package::CONTROLLER_LIBRARY),
        "cargo build --release -p controller-fmu",
        flag,
    )
}

/// The Exoskeleton library: `given`, else `examples/libexo_fmu.so` beside this program.
fn exoskeleton_library(given: Option<&Path>) -> Result<Vec<u8>, String> {
    let exe = exe()?;
    read_library(
        given,
        exo_package::cdylib_in(exe.parent().unwrap_or(Path::new("."))),
        "cargo build --release --example exo_fmu",
        "--exoskeleton-library",
    )
}

/// The setting of the control parameters, computed through Arm26.fmu (`arm_fmu`, its bytes):
/// the FMU is written to a temporary folder and loaded from there.
fn setting(arm_fmu: &[u8], params: &ControlParams) -> Result<Setting, String> {
    let dir = tempfile::tempdir().map_err(|e| format!("cannot create a temporary folder: {e}"))?;
    let path = dir.path().join("Arm26.fmu");
    std::fs::write(&path, arm_fmu).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    let arm = Fmu::load(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    eprintln!("arm26-fmu: running the reference flexion of the control setting through Arm26.fmu");
    Setting::compute(&arm, params).map_err(|e| format!("the reference flexion: {e}"))
}

/// Loads the Controller.fmu at `path` and initializes it with the setting's gains (so it
/// reads its reference): the library matches the description, the reference parses.
fn verify_controller(path: &Path, s: &Setting) -> Result<(), String> {
    let ctx = |e: &dyn std::fmt::Display| format!("checking {}: {e}", path.display());
    let fmu: Arc<Fmu> = Fmu::load(path).map_err(|e| ctx(&e))?;
    let kp = fmu.real("kp").map_err(|e| ctx(&e))?;
    let kd = fmu.real("kd").map_err(|e| ctx(&e))?;
    let delay = fmu.real("delay").map_err(|e| ctx(&e))?;
    let mut i = fmu
        .instantiate("check", false, false)
        .map_err(|e| ctx(&format!("{e} (is libcontroller.so older than crates/controller-fmu/fmu/modelDescription.xml? rebuild it with `cargo build --release -p controller-fmu`)")))?;
    i.setup_experiment(None, 0.0, Some(s.params.duration))
        .map_err(|e| ctx(&e))?;
    i.enter_initialization_mode().map_err(|e| ctx(&e))?;
    i.set_real(&[kp, kd, delay], &[s.gains.kp, s.gains.kd, s.gains.delay])
        .map_err(|e| ctx(&e))?;
    i.exit_initialization_mode().map_err(|e| ctx(&e))?;
    i.terminate().map_err(|e| ctx(&e))?;
    Ok(())
}

fn run() -> Result<(), String> {
    let Some(a) = parse()? else {
        return Ok(());
    };
    let what = a.what.unwrap_or(What::Arm26);
    if let Some(platforms) = a.platforms.clone() {
        return cross(&a, what, &platforms);
    }
    let default_out = |name: &str| -> PathBuf { format!("target/fmu/{name}.fmu").into() };
    match what {
        What::Arm26 => {
            let out = a.out.clone().unwrap_or_else(|| default_out("Arm26"));
            match &a.library {
                Some(l) => package::write_fmu(l, &out)?,
                None => package::write_fmu_bytes(&package::default_library(&exe()?)?, &out)?,
            }
            println!("wrote {} (GUID {})", out.display(), package::guid()?);
        }
        What::Exoskeleton => {
            let out = a.out.clone().unwrap_or_else(|| default_out("Exoskeleton"));
            let so = match &a.library {
                Some(l) => l.clone(),
                None => exo_package::cdylib_in(exe()?.parent().unwrap_or(Path::new("."))),
            };
            let guid = exo_package::package(&so, &out)?;
            println!("wrote {} (GUID {guid})", out.display());
        }
        What::Controller => {
            let out = a.out.clone().unwrap_or_else(|| default_out("Controller"));
            let params = control_setting(&a)?;
            let arm = package::fmu_bytes(
                &arm_library(a.arm_library.as_deref())?,
                Path::new("Arm26.fmu"),
            )?;
            let lib = controller_library(a.library.as_deref(), "--library")?;
            let s = setting(&arm, &params)?;
            let csv = s.reference_csv();
            package::write_controller_fmu(
                &[(Platform::Linux64, lib)],
                &[("reference.csv", csv.as_bytes())],
                &out,
            )?;
            verify_controller(&out, &s)?;
            println!(
                "wrote {} (GUID {}; resources/reference.csv: {} grid points of {} s)",
                out.display(),
                package::controller_guid()?,
                s.reference.lambda.len(),
                s.params.dt
            );
        }
        What::Ssp => {
            let dir = a.out_dir.clone().unwrap_or_else(|| "target/ssp".into());
            let params = control_setting(&a)?;
            let arm = package::fmu_bytes(
                &arm_library(a.arm_library.as_deref())?,
                Path::new("Arm26.fmu"),
            )?;
            let ctrl_lib =
                controller_library(a.controller_library.as_deref(), "--controller-library")?;
            let exo_lib = exoskeleton_library(a.exoskeleton_library.as_deref())?;
            let s = setting(&arm, &params)?;
            let csv = s.reference_csv();
            let controller = package::controller_fmu_bytes(
                &[(Platform::Linux64, ctrl_lib)],
                &[("reference.csv", csv.as_bytes())],
                Path::new("Controller.fmu"),
            )?;
            {
                let tmp = tempfile::tempdir()
                    .map_err(|e| format!("cannot create a temporary folder: {e}"))?;
                let path = tmp.path().join("Controller.fmu");
                std::fs::write(&path, &controller)
                    .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
                verify_controller(&path, &s)?;
            }
            let fmus = Fmus {
                arm,
                controller,
                exoskeleton: Some(exo_package::fmu_bytes(
                    &exo_lib,
                    Path::new("Exoskeleton.fmu"),
                )?),
            };
            for system in [
                ssp::arm_controller(&s, &fmus)?,
                ssp::arm_controller_exoskeleton(&s, &fmus)?,
            ] {
                let out = dir.join(format!("{}.ssp", system.name));
                ssp::write_ssp(&system, &out)?;
                println!(
                    "wrote {} ({} components, {} connections)",
                    out.display(),
                    system.components.len(),
                    system.connections.len()
                );
            }
        }
    }
    Ok(())
}

/// The cross builds: every platform of `platforms`, packaged into one FMU.
fn cross(a: &Args, what: What, platforms: &[Platform]) -> Result<(), String> {
    let workspace = Path::new(env!("CARGO_MANIFEST_DIR"));
    let cross = CrossBuild::new(
        workspace,
        &a.target_dir
            .clone()
            .unwrap_or_else(|| workspace.join("target/platforms")),
    );
    cross.check_tools(platforms)?;
    let (cdylib, name) = match what {
        What::Exoskeleton => (
            Cdylib::EXOSKELETON,
            exo_package::description::MODEL_IDENTIFIER,
        ),
        What::Controller => (Cdylib::CONTROLLER, package::CONTROLLER_MODEL_IDENTIFIER),
        _ => (Cdylib::ARM26, "Arm26"),
    };
    let out = a
        .out
        .clone()
        .unwrap_or_else(|| format!("target/fmu/{name}.fmu").into());
    // the controller's reference first: a bad control setting fails before the builds
    let controller_setting = match what {
        What::Controller => {
            let arm = package::fmu_bytes(
                &arm_library(a.arm_library.as_deref())?,
                Path::new("Arm26.fmu"),
            )?;
            Some(setting(&arm, &control_setting(a)?)?)
        }
        _ => None,
    };
    let mut binaries = Vec::new();
    for &p in platforms {
        let started = std::time::Instant::now();
        eprintln!(
            "arm26-fmu: building {name} for {} ({})",
            p.folder(),
            p.cargo_target()
        );
        let file = cross.build(p, cdylib)?;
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
    let guid = match (what, &controller_setting) {
        (What::Exoskeleton, _) => {
            let xml = exo_package::description::model_description_xml();
            package::write_fmu_with(
                name,
                &[("modelDescription.xml", xml.as_bytes())],
                &binaries,
                &out,
            )?;
            exo_package::description::guid().to_owned()
        }
        (What::Controller, Some(s)) => {
            let csv = s.reference_csv();
            package::write_controller_fmu(&binaries, &[("reference.csv", csv.as_bytes())], &out)?;
            if platforms.contains(&Platform::Linux64)
                && cfg!(all(target_os = "linux", target_arch = "x86_64"))
            {
                verify_controller(&out, s)?;
            }
            package::controller_guid()?
        }
        _ => {
            package::write_fmu_platforms(&binaries, &out)?;
            package::guid()?
        }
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
