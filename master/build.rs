//! Builds the C logger shim (src/fmu/logger.c): the FMI 2.0 logger is C-variadic.

fn main() {
    println!("cargo:rerun-if-changed=src/fmu/logger.c");
    cc::Build::new()
        .file("src/fmu/logger.c")
        .warnings(true)
        .compile("mrsim_fmu_logger");
}
