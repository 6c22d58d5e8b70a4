//! The importer on its own: archives that would unpack outside their directory are refused,
//! so are modelIdentifiers that are not C identifiers (a `../` or absolute one would load a
//! library from outside the FMU) and archives beyond the size limits (a zip bomb built
//! here), broken FMUs give typed errors, and the C logger shim formats any message and
//! never panics on odd statuses or NULL strings.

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

/// An archive whose description is Arm26's with another modelIdentifier, plus `extra`.
fn with_identifier(
    name: &str,
    id: &str,
    extra: impl FnOnce(&mut zip::ZipWriter<std::fs::File>),
) -> PathBuf {
    let path = tmp(name);
    let mut z = zip::ZipWriter::new(std::fs::File::create(&path).expect("create"));
    let o = zip::write::SimpleFileOptions::default();
    z.start_file("modelDescription.xml", o).expect("entry");
    let xml = arm26::master::fmu::package::MODEL_DESCRIPTION.replace(
        "modelIdentifier=\"Arm26\"",
        &format!("modelIdentifier=\"{id}\""),
    );
    z.write_all(xml.as_bytes()).expect("write");
    extra(&mut z);
    z.finish().expect("finish");
    path
}

#[test]
fn a_model_identifier_that_is_not_a_c_identifier_is_refused() {
    // a library outside the FMU that a path identifier would otherwise load
    let outside = tmp("outside.so");
    let fmu = common::load_fmu();
    std::fs::copy(fmu.dir().join("binaries/linux64/Arm26.so"), &outside).expect("copy the library");
    let stem = outside.with_extension("");
    for id in [
        "../../../outside".to_owned(),
        stem.to_string_lossy().into_owned(),
        "Arm 26".to_owned(),
        "9lives".to_owned(),
        String::new(),
    ] {
        let path = with_identifier("bad-id.fmu", &id, |_| {});
        match Fmu::load(&path) {
            Err(e @ ImportError::BadIdentifier(_)) => {
                assert!(e.to_string().contains("not a C identifier"), "{e}")
            }
            other => panic!("{id:?}: expected BadIdentifier, got {other:?}"),
        }
    }
    assert!(arm26::master::fmu::importer::is_c_identifier("Arm26"));
    assert!(arm26::master::fmu::importer::is_c_identifier("_x9"));
}

#[test]
fn zip_bombs_and_oversized_archives_are_refused_before_unpacking() {
    use arm26::master::fmu::importer::Limits;
    let o = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    // 64 MiB of zeros deflate to about 64 KB: over a 16 MiB limit
    let bomb = with_identifier("bomb.fmu", "Arm26", |z| {
        z.start_file("resources/zeros.bin", o).expect("entry");
        let block = vec![0u8; 1 << 20];
        for _ in 0..64 {
            z.write_all(&block).expect("write");
        }
    });
    assert!(std::fs::metadata(&bomb).expect("bomb").len() < 1 << 20);
    let small = Limits {
        max_unpacked_bytes: 16 << 20,
        ..Limits::default()
    };
    match Fmu::load_with(&bomb, &small) {
        Err(e @ ImportError::TooLarge(_)) => {
            assert!(e.to_string().contains("bytes unpacked"), "{e}")
        }
        other => panic!("expected TooLarge, got {other:?}"),
    }
    // too many entries
    let many = with_identifier("many.fmu", "Arm26", |z| {
        for k in 0..50 {
            z.start_file(format!("resources/{k}.txt"), o)
                .expect("entry");
        }
    });
    let few = Limits {
        max_entries: 20,
        ..Limits::default()
    };
    match Fmu::load_with(&many, &few) {
        Err(e @ ImportError::TooLarge(_)) => assert!(e.to_string().contains("entries"), "{e}"),
        other => panic!("expected TooLarge, got {other:?}"),
    }
    // a description larger than allowed
    let tiny = Limits {
        max_description_bytes: 1000,
        ..Limits::default()
    };
    match Fmu::load_with(&many, &tiny) {
        Err(e @ ImportError::TooLarge(_)) => {
            assert!(e.to_string().contains("modelDescription.xml"), "{e}")
        }
        other => panic!("expected TooLarge, got {other:?}"),
    }
    // the defaults load the real FMU
    assert!(Fmu::load_with(common::fmu_path(), &Limits::default()).is_ok());
}
