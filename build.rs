//! Compiles the importer's variadic FMI logger (src/master/fmu/logger.c).
fn main() {
    println!("cargo:rerun-if-changed=src/master/fmu/logger.c");
    cc::Build::new()
        .file("src/master/fmu/logger.c")
        .warnings(true)
        .extra_warnings(true)
        .compile("arm26_master_logger");
}
