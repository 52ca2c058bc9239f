//! Compiles the C test logger that the integration tests hand to the FMU.
//!
//! The FMI logger is a C variadic function; stable Rust can call one but not
//! define one, so the tests use a few lines of C that format the message with
//! `vsnprintf` exactly as a real host does. The archive is linked into test
//! targets only (`rustc-link-arg-tests`): the shipped cdylib never sees it.

fn main() {
    let source = "tests/support/logger.c";
    println!("cargo:rerun-if-changed={source}");
    println!("cargo:rerun-if-changed=build.rs");
    let out_dir = std::env::var("OUT_DIR").unwrap_or_else(|_| ".".to_owned());
    cc::Build::new()
        .file(source)
        .cargo_metadata(false)
        .compile("fmi2_test_logger");
    println!("cargo:rustc-link-arg-tests={out_dir}/libfmi2_test_logger.a");
}
