//! `cargo run --release -p fmu_build [-- --wheels N]`: builds the
//! track_fmu cdylib in release mode for N wheels (default 4), writes
//! modelDescription/modelDescription.xml (for the default wheel count, the
//! committed file) and packs `target/fmu/TrackSubgrade.fmu`
//! (`TrackSubgrade-<N>wheels.fmu` for other counts). Then builds the
//! vehicle_fmu cdylib, writes modelDescription/VehicleCRH2C/modelDescription.xml
//! and packs `target/fmu/VehicleCRH2C.fmu`.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

use track_subgrade::fmi2::variables::SUPPORTED_WHEELS;
use zip::write::SimpleFileOptions;

const DEFAULT_WHEELS: usize = 4;

fn workspace_root() -> PathBuf {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    manifest.parent().unwrap_or(manifest).to_path_buf()
}

fn parse_wheels() -> Result<usize, String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.as_slice() {
        [] => Ok(DEFAULT_WHEELS),
        [flag, n] if flag == "--wheels" => {
            let n: usize = n
                .parse()
                .map_err(|_| format!("--wheels {n}: not a number"))?;
            if SUPPORTED_WHEELS.contains(&n) {
                Ok(n)
            } else {
                Err(format!("--wheels {n}: supported are {SUPPORTED_WHEELS:?}"))
            }
        }
        _ => Err("usage: fmu_build [--wheels N]".to_owned()),
    }
}

/// Builds the cdylib of `package` and returns the path of the shared
/// library; `wheels` applies to the track only.
fn build_library(root: &Path, package: &str, wheels: usize) -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    let mut command = Command::new(cargo);
    command
        .current_dir(root)
        .args(["build", "--release", "--lib", "-p", package]);
    // `wheels-4` is the default feature; other counts replace it.
    if package == "track_fmu" && wheels != DEFAULT_WHEELS {
        command.args([
            "--no-default-features",
            "--features",
            &format!("wheels-{wheels}"),
        ]);
    }
    let status = command
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build failed: {status}"));
    }
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let target = if target.is_absolute() {
        target
    } else {
        root.join(target)
    };
    Ok(target.join("release").join(format!("lib{package}.so")))
}

fn pack(fmu: &Path, files: &[(&str, Vec<u8>)]) -> Result<(), String> {
    let file = fs::File::create(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    // The model reads no resources yet; the folder is there so that the
    // resource location a host passes points at something that exists.
    zip.add_directory("resources/", SimpleFileOptions::default())
        .map_err(|e| format!("resources/: {e}"))?;
    for (name, bytes) in files {
        let options = SimpleFileOptions::default().unix_permissions(0o644);
        zip.start_file(*name, options)
            .map_err(|e| format!("{name}: {e}"))?;
        zip.write_all(bytes).map_err(|e| format!("{name}: {e}"))?;
    }
    zip.finish()
        .map_err(|e| format!("{}: {e}", fmu.display()))?;
    Ok(())
}

fn write_committed(root: &Path, dir: &str, xml: &str) -> Result<(), String> {
    let dir = root.join(dir);
    fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    fs::write(dir.join("modelDescription.xml"), xml).map_err(|e| e.to_string())
}

fn track(root: &Path, wheels: usize) -> Result<PathBuf, String> {
    let library = build_library(root, "track_fmu", wheels)?;
    let binary = fs::read(&library).map_err(|e| format!("{}: {e}", library.display()))?;
    let xml = fmu_build::model_description::generate(wheels).map_err(|e| e.to_string())?;
    if wheels == DEFAULT_WHEELS {
        write_committed(root, "modelDescription", &xml)?;
    }
    let html = fmu_build::documentation::generate(wheels);
    let out = root.join("target").join("fmu");
    fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let name = if wheels == DEFAULT_WHEELS {
        "TrackSubgrade.fmu".to_owned()
    } else {
        format!("TrackSubgrade-{wheels}wheels.fmu")
    };
    let fmu = out.join(name);
    pack(
        &fmu,
        &[
            ("modelDescription.xml", xml.into_bytes()),
            ("binaries/linux64/TrackSubgrade.so", binary),
            ("documentation/index.html", html.into_bytes()),
        ],
    )?;
    Ok(fmu)
}

fn vehicle(root: &Path) -> Result<PathBuf, String> {
    let library = build_library(root, "vehicle_fmu", DEFAULT_WHEELS)?;
    let binary = fs::read(&library).map_err(|e| format!("{}: {e}", library.display()))?;
    let xml = fmu_build::model_description::generate_vehicle().map_err(|e| e.to_string())?;
    write_committed(root, "modelDescription/VehicleCRH2C", &xml)?;
    let html = fmu_build::vehicle_documentation::generate();
    let out = root.join("target").join("fmu");
    fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let fmu = out.join("VehicleCRH2C.fmu");
    pack(
        &fmu,
        &[
            ("modelDescription.xml", xml.into_bytes()),
            ("binaries/linux64/VehicleCRH2C.so", binary),
            ("documentation/index.html", html.into_bytes()),
        ],
    )?;
    Ok(fmu)
}

fn run() -> Result<Vec<PathBuf>, String> {
    let wheels = parse_wheels()?;
    let root = workspace_root();
    Ok(vec![track(&root, wheels)?, vehicle(&root)?])
}

fn main() -> ExitCode {
    match run() {
        Ok(fmus) => {
            for fmu in fmus {
                println!("wrote {}", fmu.display());
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("fmu_build: {e}");
            ExitCode::FAILURE
        }
    }
}
