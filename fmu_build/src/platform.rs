//! The platforms an FMU carries binaries for, and building the cdylibs for
//! them. Linux x86-64 is always built; Windows x86-64 is cross-built with
//! Rust's `x86_64-pc-windows-gnu` target and Debian's mingw-w64 when both
//! are installed, and skipped with a plain message otherwise.

use std::path::{Path, PathBuf};
use std::process::Command;

/// A platform of the FMI 2.0 `binaries/` folder.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Platform {
    /// `binaries/linux64`, a `.so`.
    Linux64,
    /// `binaries/win64`, a `.dll`.
    Win64,
}

const WINDOWS_TARGET: &str = "x86_64-pc-windows-gnu";
const WINDOWS_LINKER: &str = "x86_64-w64-mingw32-gcc";
/// binutils' strip for each platform (Debian: binutils, and
/// binutils-mingw-w64-x86-64, which the mingw-w64 compiler pulls in).
const LINUX_STRIP: &str = "strip";
const WINDOWS_STRIP: &str = "x86_64-w64-mingw32-strip";

impl Platform {
    /// Path of the binary inside the FMU for model identifier `id`.
    pub fn fmu_path(self, id: &str) -> String {
        match self {
            Platform::Linux64 => format!("binaries/linux64/{id}.so"),
            Platform::Win64 => format!("binaries/win64/{id}.dll"),
        }
    }
}

/// The library at `library` without debug information and local symbols,
/// as an FMU ships it (its exported functions stay); the built file keeps
/// both, under `target/`, for debuggers and profilers.
pub fn stripped(library: &Path, platform: Platform) -> Result<Vec<u8>, String> {
    let tool = match platform {
        Platform::Linux64 => LINUX_STRIP,
        Platform::Win64 => WINDOWS_STRIP,
    };
    let mut out = library.as_os_str().to_owned();
    out.push(".stripped");
    let out = PathBuf::from(out);
    let status = Command::new(tool)
        .arg("--strip-unneeded")
        .arg("-o")
        .arg(&out)
        .arg(library)
        .status()
        .map_err(|e| format!("cannot run {tool} (Debian: binutils): {e}"))?;
    if !status.success() {
        return Err(format!("{tool} {} failed: {status}", library.display()));
    }
    std::fs::read(&out).map_err(|e| format!("{}: {e}", out.display()))
}

/// Why Windows binaries cannot be built here, or `None` when they can.
pub fn windows_unavailable() -> Option<String> {
    let installed = Command::new("rustup")
        .args(["target", "list", "--installed"])
        .output()
        .ok()
        .map(|o| {
            String::from_utf8_lossy(&o.stdout)
                .lines()
                .any(|l| l.trim() == WINDOWS_TARGET)
        });
    if installed != Some(true) {
        return Some(format!(
            "the Rust target {WINDOWS_TARGET} is not installed (rustup target add {WINDOWS_TARGET})"
        ));
    }
    let linker = Command::new(WINDOWS_LINKER).arg("--version").output();
    if !linker.map(|o| o.status.success()).unwrap_or(false) {
        return Some(format!(
            "{WINDOWS_LINKER} is not installed (Debian: gcc-mingw-w64-x86-64)"
        ));
    }
    None
}

/// Builds the cdylib of `package` for `platform` with `features` (none:
/// the defaults) and returns the path of the library.
pub fn build(
    root: &Path,
    package: &str,
    features: Option<&str>,
    platform: Platform,
) -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    let mut command = Command::new(cargo);
    command
        .current_dir(root)
        .args(["build", "--release", "--lib", "-p", package]);
    if let Some(features) = features {
        command.args(["--no-default-features", "--features", features]);
    }
    if platform == Platform::Win64 {
        command.args(["--target", WINDOWS_TARGET]);
    }
    let status = command
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err(format!(
            "cargo build of {package} for {platform:?} failed: {status}"
        ));
    }
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let target = if target.is_absolute() {
        target
    } else {
        root.join(target)
    };
    Ok(match platform {
        Platform::Linux64 => target.join("release").join(format!("lib{package}.so")),
        Platform::Win64 => target
            .join(WINDOWS_TARGET)
            .join("release")
            .join(format!("{package}.dll")),
    })
}
