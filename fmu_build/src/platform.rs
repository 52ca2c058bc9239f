//! The platforms an FMU carries binaries for, and building the cdylibs for
//! them.
//!
//! - Linux x86-64 is always built: linked against glibc 2.17 with
//!   cargo-zigbuild and Zig (PyPI's `cargo-zigbuild` and `ziglang`, in the
//!   project's `.venv`),
//!   so that it loads on glibc 2.17 and later, or against this machine's
//!   glibc, with a plain message, where those are missing.
//! - Linux aarch64 is cross-built the same way, where Rust's
//!   `aarch64-unknown-linux-gnu` target and cargo-zigbuild are installed.
//!   FMI 2.0 names folders for x86 only; for other platforms FMI 2.0.4
//!   (section 2.3) asks for the platform tuples of FMI 3.0, so its folder
//!   is `binaries/aarch64-linux`.
//! - Windows x86-64 is cross-built with Rust's `x86_64-pc-windows-gnu`
//!   target and Debian's mingw-w64 when both are installed.
//!
//! A platform that cannot be built here is skipped with a plain message.

use std::path::{Path, PathBuf};
use std::process::Command;

/// A platform of the FMU's `binaries/` folder.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Platform {
    /// `binaries/linux64`, a `.so` for x86-64.
    Linux64,
    /// `binaries/aarch64-linux`, a `.so` for 64-bit Arm.
    LinuxAarch64,
    /// `binaries/win64`, a `.dll`.
    Win64,
}

/// The oldest glibc the Linux binaries load on, when linked with
/// cargo-zigbuild.
pub const LINUX_GLIBC: &str = "2.17";
const WINDOWS_LINKER: &str = "x86_64-w64-mingw32-gcc";

impl Platform {
    /// Path of the binary inside an FMU of FMI `version` (2 or 3) for
    /// model identifier `id`: FMI 2.0's folder names for x86, FMI 3.0's
    /// platform tuples otherwise.
    pub fn fmu_path(self, id: &str, version: u8) -> String {
        match (self, version) {
            (Platform::Linux64, 2) => format!("binaries/linux64/{id}.so"),
            (Platform::Linux64, _) => format!("binaries/x86_64-linux/{id}.so"),
            (Platform::LinuxAarch64, _) => format!("binaries/aarch64-linux/{id}.so"),
            (Platform::Win64, 2) => format!("binaries/win64/{id}.dll"),
            (Platform::Win64, _) => format!("binaries/x86_64-windows/{id}.dll"),
        }
    }

    /// Rust's target triple.
    fn target(self) -> &'static str {
        match self {
            Platform::Linux64 => "x86_64-unknown-linux-gnu",
            Platform::LinuxAarch64 => "aarch64-unknown-linux-gnu",
            Platform::Win64 => "x86_64-pc-windows-gnu",
        }
    }
}

/// How the Linux binaries are linked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LinuxLink {
    /// Against glibc [`LINUX_GLIBC`], with cargo-zigbuild.
    OldGlibc,
    /// Against this machine's glibc.
    Native,
}

/// `PATH` with the project's `.venv/bin` first, where `pip install` puts
/// `cargo-zigbuild` and the `python -m ziglang` it runs.
fn path_with_venv(root: &Path) -> std::ffi::OsString {
    let mut dirs = vec![root.join(".venv").join("bin")];
    if let Some(path) = std::env::var_os("PATH") {
        dirs.extend(std::env::split_paths(&path));
    }
    std::env::join_paths(dirs).unwrap_or_default()
}

fn cargo() -> String {
    std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned())
}

/// How the Linux binaries can be linked here, and why not against glibc
/// [`LINUX_GLIBC`] when they cannot.
pub fn linux_link(root: &Path) -> (LinuxLink, Option<String>) {
    let works = |program: &str, args: &[&str]| {
        Command::new(program)
            .args(args)
            .env("PATH", path_with_venv(root))
            .output()
            .is_ok_and(|o| o.status.success())
    };
    if !works(&cargo(), &["zigbuild", "--help"]) {
        return (
            LinuxLink::Native,
            Some(
                "cargo-zigbuild is not installed in .venv (pip install cargo-zigbuild)".to_owned(),
            ),
        );
    }
    if !works("python3", &["-m", "ziglang", "version"]) {
        return (
            LinuxLink::Native,
            Some("Zig is not installed in .venv (pip install ziglang)".to_owned()),
        );
    }
    (LinuxLink::OldGlibc, None)
}

fn rust_target_installed(target: &str) -> bool {
    Command::new("rustup")
        .args(["target", "list", "--installed"])
        .output()
        .is_ok_and(|o| {
            String::from_utf8_lossy(&o.stdout)
                .lines()
                .any(|l| l.trim() == target)
        })
}

/// Why `platform` cannot be built here (the Linux ones linked as `linux`
/// says), or `None` when it can.
pub fn unavailable(platform: Platform, linux: LinuxLink) -> Option<String> {
    let target = platform.target();
    match platform {
        Platform::Linux64 => None,
        _ if !rust_target_installed(target) => Some(format!(
            "the Rust target {target} is not installed (rustup target add {target})"
        )),
        Platform::LinuxAarch64 if linux != LinuxLink::OldGlibc => {
            Some("it is cross-linked with cargo-zigbuild, which is missing".to_owned())
        }
        Platform::LinuxAarch64 => None,
        Platform::Win64 => {
            let linker = Command::new(WINDOWS_LINKER).arg("--version").output();
            (!linker.is_ok_and(|o| o.status.success())).then(|| {
                format!("{WINDOWS_LINKER} is not installed (Debian: gcc-mingw-w64-x86-64)")
            })
        }
    }
}

/// Builds the cdylib of `package` for `platform` with `features` (none:
/// the defaults), a Linux one linked as `linux` says, and returns the path
/// of the library.
pub fn build(
    root: &Path,
    package: &str,
    features: Option<&str>,
    platform: Platform,
    linux: LinuxLink,
) -> Result<PathBuf, String> {
    let zig = platform != Platform::Win64 && linux == LinuxLink::OldGlibc;
    let mut command = Command::new(cargo());
    command.current_dir(root).args([
        if zig { "zigbuild" } else { "build" },
        "--release",
        "--lib",
        "-p",
        package,
    ]);
    if let Some(features) = features {
        command.args(["--no-default-features", "--features", features]);
    }
    let target = platform.target();
    let cross = zig || platform == Platform::Win64;
    if zig {
        command
            .arg("--target")
            .arg(format!("{target}.{LINUX_GLIBC}"))
            .env("PATH", path_with_venv(root));
    } else if cross {
        command.args(["--target", target]);
    }
    // One codegen unit: the shipped binaries come out smaller (the FMUs
    // must stay under 2 MB with all three platforms), at the cost of a
    // longer build of them alone; their own target directories keep it
    // away from the host's release builds.
    command.env("CARGO_PROFILE_RELEASE_CODEGEN_UNITS", "1");
    if platform == Platform::LinuxAarch64 {
        // This machine's binutils strip x86 binaries only: rustc strips
        // this one as it links.
        command
            .env("CARGO_PROFILE_RELEASE_DEBUG", "false")
            .env("CARGO_PROFILE_RELEASE_STRIP", "symbols");
    }
    let status = command
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err(format!(
            "cargo build of {package} for {platform:?} failed: {status}"
        ));
    }
    let dir = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let dir = if dir.is_absolute() {
        dir
    } else {
        root.join(dir)
    };
    let dir = if cross { dir.join(target) } else { dir }.join("release");
    Ok(match platform {
        Platform::Win64 => dir.join(format!("{package}.dll")),
        _ => dir.join(format!("lib{package}.so")),
    })
}

/// The library at `library` without debug information and local symbols,
/// as an FMU ships it (its exported functions stay); the built file keeps
/// both, under `target/`, for debuggers and profilers. (The aarch64 one is
/// built stripped.)
pub fn stripped(library: &Path, platform: Platform) -> Result<Vec<u8>, String> {
    // binutils' strip for each platform (Debian: binutils, and
    // binutils-mingw-w64-x86-64, which the mingw-w64 compiler pulls in).
    let tool = match platform {
        Platform::Linux64 => "strip",
        Platform::Win64 => "x86_64-w64-mingw32-strip",
        Platform::LinuxAarch64 => {
            return std::fs::read(library).map_err(|e| format!("{}: {e}", library.display()))
        }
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
