//! The importer on its own: archives that would unpack outside their directory are refused,
//! broken FMUs give typed errors, and the C logger shim formats any message and never
//! panics on odd statuses or NULL strings.

mod common;
use arm26::master::fmu::log::{arm26_master_logger, LogEnv};
use arm26::master::{Fmu, ImportError};
use std::ffi::c_void;
use std::io::Write;
use std::path::PathBuf;

fn tmp(name: &str) -> PathBuf {
    let d =
        PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("importer-{}", std::process::id()));
    std::fs::create_dir_all(&d).expect("dir");
    d.join(name)
}

/// An archive with one extra entry added by `f`.
fn archive(name: &str, f: impl FnOnce(&mut zip::ZipWriter<std::fs::File>)) -> PathBuf {
    let path = tmp(name);
    let mut z = zip::ZipWriter::new(std::fs::File::create(&path).expect("create"));
    let o = zip::write::SimpleFileOptions::default();
    z.start_file("modelDescription.xml", o).expect("entry");
    z.write_all(arm26::master::fmu::package::MODEL_DESCRIPTION.as_bytes())
        .expect("write");
    f(&mut z);
    z.finish().expect("finish");
    path
}

#[test]
fn entries_outside_the_unpack_directory_are_refused() {
    let o = zip::write::SimpleFileOptions::default();
    let evil = tmp("escaped.txt");
    let _ = std::fs::remove_file(&evil);
    let cases = [
        archive("dotdot.fmu", |z| {
            z.start_file("../escaped.txt", o).expect("entry");
            z.write_all(b"x").expect("write");
        }),
        archive("absolute.fmu", |z| {
            z.start_file(evil.to_string_lossy(), o).expect("entry");
            z.write_all(b"x").expect("write");
        }),
        archive("link.fmu", |z| {
            z.add_symlink("binaries", "/etc", o).expect("link");
        }),
    ];
    for path in cases {
        match Fmu::load(&path) {
            Err(ImportError::UnsafeEntry(e)) => assert!(!e.is_empty()),
            other => panic!("{}: expected UnsafeEntry, got {other:?}", path.display()),
        }
    }
    assert!(!evil.exists(), "an entry escaped the unpack directory");
}

#[test]
fn broken_fmus_give_typed_errors() {
    let not_zip = tmp("not-a-zip.fmu");
    std::fs::write(&not_zip, b"hello").expect("write");
    assert!(matches!(Fmu::load(&not_zip), Err(ImportError::Zip(..))));
    assert!(matches!(
        Fmu::load(tmp("missing.fmu")),
        Err(ImportError::Io(..))
    ));
    // description only, no binary
    let no_binary = archive("no-binary.fmu", |_| {});
    match Fmu::load(&no_binary) {
        Err(e @ ImportError::Library(..)) => assert!(e.to_string().contains("Arm26.so")),
        other => panic!("{other:?}"),
    }
    let fmu = common::load_fmu();
    assert!(matches!(
        fmu.real("no.such.variable"),
        Err(ImportError::UnknownVariable(_))
    ));
    assert!(matches!(
        fmu.real("muscles_active"),
        Err(ImportError::WrongType(..))
    ));
}

#[test]
fn the_logger_shim_formats_and_survives_odd_input() {
    let env = LogEnv::new(false);
    let e = (&*env as *const LogEnv) as *mut c_void;
    let long = "y".repeat(5000);
    let long_c = std::ffi::CString::new(long.clone()).expect("cstring");
    // SAFETY: the shim is called as an FMU would call it; all pointers are valid or NULL
    unsafe {
        arm26_master_logger(
            e,
            c"inst".as_ptr(),
            1,
            c"logStatusWarning".as_ptr(),
            c"%s = %d%%".as_ptr(),
            c"u".as_ptr(),
            42i32,
        );
        arm26_master_logger(
            e,
            std::ptr::null(),
            99,
            std::ptr::null(),
            c"no category".as_ptr(),
        );
        arm26_master_logger(e, std::ptr::null(), -7, std::ptr::null(), std::ptr::null());
        arm26_master_logger(
            e,
            c"inst".as_ptr(),
            3,
            c"x".as_ptr(),
            c"%s".as_ptr(),
            long_c.as_ptr(),
        );
        arm26_master_logger(
            std::ptr::null_mut(),
            std::ptr::null(),
            0,
            std::ptr::null(),
            c"dropped".as_ptr(),
        );
    }
    let got = env.take();
    assert_eq!(got.len(), 4);
    assert_eq!(
        (
            got[0].status,
            got[0].category.as_str(),
            got[0].text.as_str()
        ),
        (1, "logStatusWarning", "u = 42%")
    );
    assert_eq!(
        (
            got[1].status,
            got[1].category.as_str(),
            got[1].text.as_str()
        ),
        (99, "", "no category")
    );
    assert_eq!((got[2].status, got[2].text.as_str()), (-7, ""));
    assert_eq!(got[3].text, long, "long messages are not truncated");
}
