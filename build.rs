//! Compiles the importer's variadic FMI logger (src/master/logger.c).
fn main() {
    println!("cargo:rerun-if-changed=src/master/logger.c");
    cc::Build::new()
        .file("src/master/logger.c")
        .warnings(true)
        .extra_warnings(true)
        .compile("arm26_master_logger");
}
