//! The packaged FMU: the archive has the required entries (the committed description and
//! page, which the arm26-fmu crate's tests check against the variable table), and the
//! binary exports exactly the 34 FMI 2.0 CS functions and depends on system libraries only.

mod common;
use std::io::Read;

#[test]
fn the_archive_holds_description_binary_and_documentation() {
    let file = std::fs::File::open(common::fmu_path()).expect("fmu");
    let mut zip = zip::ZipArchive::new(file).expect("zip");
    let mut names: Vec<String> = zip.file_names().map(str::to_owned).collect();
    names.sort();
    assert_eq!(
        names,
        [
            "binaries/linux64/Arm26.so",
            "documentation/index.html",
            "modelDescription.xml"
        ]
    );
    let mut xml = String::new();
    zip.by_name("modelDescription.xml")
        .expect("entry")
        .read_to_string(&mut xml)
        .expect("read");
    assert_eq!(xml, arm26::master::fmu::package::MODEL_DESCRIPTION);
    let mut html = String::new();
    zip.by_name("documentation/index.html")
        .expect("doc")
        .read_to_string(&mut html)
        .expect("read");
    for must in [
        "flexion positive",
        "elbow.external_torque",
        "Elbow_flexor.F_MTU",
        "glibc",
    ] {
        assert!(html.contains(must), "documentation lacks {must:?}");
    }
}

/// A copy of the packaged binary, named per caller: the tests of this file run on parallel
/// threads of one process, and a shared name let one test truncate the copy while the
/// other's `nm` read it (an empty symbol list on a CI run).
fn unpacked_binary(tag: &str) -> std::path::PathBuf {
    let fmu = common::load_fmu();
    let so = fmu.dir().join("binaries/linux64/Arm26.so");
    // keep a copy: the unpack directory goes with `fmu`
    let copy = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("Arm26-{}-{tag}.so", std::process::id()));
    std::fs::copy(&so, &copy).expect("copy");
    copy
}

#[test]
fn binary_exports_exactly_the_34_fmi2_functions() {
    let so = unpacked_binary("nm");
    let out = std::process::Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(&so)
        .output()
        .expect("nm (binutils)");
    assert!(
        out.status.success(),
        "nm failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    let mut syms: Vec<&str> = text
        .lines()
        .filter(|l| l.contains(" T "))
        .filter_map(|l| l.split_whitespace().last())
        .collect();
    syms.sort_unstable();
    let mut expected = common::FMI2_FUNCTIONS.to_vec();
    expected.sort_unstable();
    assert_eq!(syms, expected, "exported text symbols");
}

#[test]
fn binary_depends_on_system_libraries_only() {
    let so = unpacked_binary("ldd");
    let out = std::process::Command::new("ldd")
        .arg(&so)
        .output()
        .expect("ldd");
    assert!(
        out.status.success(),
        "ldd failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("libc.so"), "ldd lists no libc:\n{text}");
    for line in text.lines() {
        let lib = line.split_whitespace().next().unwrap_or("");
        let ok = [
            "linux-vdso",
            "libc.so",
            "libm.so",
            "libgcc_s.so",
            "ld-linux",
            "/lib64/ld-linux",
        ]
        .iter()
        .any(|s| lib.contains(s));
        assert!(ok, "unexpected dependency: {line}");
    }
    let out = std::process::Command::new("objdump")
        .arg("-T")
        .arg(&so)
        .output()
        .expect("objdump");
    assert!(
        out.status.success(),
        "objdump failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    let mut versions: Vec<(u32, u32)> = text
        .split("GLIBC_")
        .skip(1)
        .filter_map(|s| {
            let v: String = s
                .chars()
                .take_while(|c| c.is_ascii_digit() || *c == '.')
                .collect();
            let mut it = v.split('.').map(|x| x.parse::<u32>().unwrap_or(0));
            Some((it.next()?, it.next().unwrap_or(0)))
        })
        .collect();
    versions.sort_unstable();
    assert!(!versions.is_empty(), "objdump -T lists no GLIBC symbol");
    let max = versions.last().copied().unwrap_or((0, 0));
    eprintln!("highest GLIBC symbol version: {}.{}", max.0, max.1);
    assert!(
        max <= (2, 34),
        "needs glibc {}.{} (> 2.34, the README's promise)",
        max.0,
        max.1
    );
}
