//! `cargo run --release -p fmu_build [-- --wheels N | --cars N] [--linux-only]`:
//! builds the track_fmu cdylib in release mode for N wheels (default 4),
//! for Linux x86-64 and, where the cross toolchains are installed, Linux
//! aarch64 and Windows (`--linux-only`: Linux x86-64 only); writes
//! modelDescription/modelDescription.xml (for the default wheel count, the
//! committed file) and packs `target/fmu/TrackSubgrade.fmu`
//! (`TrackSubgrade-<N>wheels.fmu` for other counts, and nothing else).
//! For the default wheel count, then builds the vehicle_fmu cdylib, writes
//! modelDescription/VehicleCRH2C/modelDescription.xml and packs
//! `target/fmu/VehicleCRH2C.fmu`, and builds `TrackSubgradeContact.fmu` and
//! `VehicleCRH2CForceIn.fmu`
//! (their modelDescription.xml under modelDescription/), and packs the two
//! systems `target/fmu/VehicleTrack.ssp` and `VehicleTrackContact.ssp`
//! (SSP 1.0), and the FMUs' compatibility information under
//! `target/fmu/compatibility` (see `compatibility`).
//!
//! `--cars N` (2, 4, 8 or 16) builds only the train pairs:
//! `TrackSubgradeContact-<4N>wheels.fmu`, `VehicleCRH2CForceIn-<N>cars.fmu`
//! and the system of the two, `VehicleTrackContact-<N>cars.ssp`; and
//! `TrackSubgrade-<4N>wheels.fmu` and `VehicleCRH2C-<N>cars.fmu`.
//!
//! Each FMU has an FMI 3.0 sibling of the same name under
//! `target/fmu/fmi3/`, with the same binaries (they export both versions'
//! functions) and its modelDescription.xml under
//! `modelDescription/fmi3/<model>/`.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use fmu_build::model_description::{self as md, Fmi};
use track_fmu::SUPPORTED_WHEELS;
use zip::write::SimpleFileOptions;

mod compatibility;
mod platform;
use platform::Platform;

const DEFAULT_WHEELS: usize = 4;
/// The train lengths `--cars` builds (the vehicle cdylibs' features), each
/// on a track of 4 wheels per car.
const TRAIN_CARS: [usize; 4] = [2, 4, 8, 16];

fn workspace_root() -> PathBuf {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    manifest.parent().unwrap_or(manifest).to_path_buf()
}

/// Command-line options.
struct Options {
    wheels: usize,
    /// `--cars N`: the train pair of N cars instead.
    cars: Option<usize>,
    platforms: Vec<Platform>,
    linux: platform::LinuxLink,
}

fn parse_options() -> Result<Options, String> {
    let mut options = Options {
        wheels: DEFAULT_WHEELS,
        cars: None,
        platforms: vec![Platform::Linux64, Platform::LinuxAarch64, Platform::Win64],
        linux: platform::LinuxLink::Native,
    };
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--wheels" => {
                let n = args.next().unwrap_or_default();
                let n: usize = n
                    .parse()
                    .map_err(|_| format!("--wheels {n}: not a number"))?;
                if !SUPPORTED_WHEELS.contains(&n) {
                    return Err(format!("--wheels {n}: supported are {SUPPORTED_WHEELS:?}"));
                }
                options.wheels = n;
            }
            "--cars" => {
                let n = args.next().unwrap_or_default();
                let n: usize = n.parse().map_err(|_| format!("--cars {n}: not a number"))?;
                if !TRAIN_CARS.contains(&n) {
                    return Err(format!("--cars {n}: supported are {TRAIN_CARS:?}"));
                }
                options.cars = Some(n);
            }
            "--linux-only" => options.platforms = vec![Platform::Linux64],
            _ => return Err("usage: fmu_build [--wheels N | --cars N] [--linux-only]".to_owned()),
        }
    }
    let (linux, reason) = platform::linux_link(&workspace_root());
    if let Some(reason) = reason {
        println!(
            "fmu_build: the Linux binaries need this machine's glibc or later, not {}: {reason}",
            platform::LINUX_GLIBC
        );
    }
    options.linux = linux;
    options
        .platforms
        .retain(|&p| match platform::unavailable(p, linux) {
            Some(reason) => {
                println!("fmu_build: no {p:?} binaries in the FMUs: {reason}");
                false
            }
            None => true,
        });
    Ok(options)
}

/// The binaries of `package` for every platform, stripped.
fn binaries(
    root: &Path,
    package: &str,
    features: Option<&str>,
    options: &Options,
) -> Result<Vec<(Platform, Vec<u8>)>, String> {
    options
        .platforms
        .iter()
        .map(|&p| {
            let library = platform::build(root, package, features, p, options.linux)?;
            Ok((p, platform::stripped(&library, p)?))
        })
        .collect()
}

/// What an FMU holds besides its binaries and modelDescription.xml, the
/// same in both FMI versions.
struct Extras {
    html: String,
    png: Vec<u8>,
}

/// Packs the FMI 2.0 FMU `target/fmu/<file>` and its FMI 3.0 sibling
/// `target/fmu/fmi3/<file>` around one set of binaries (each exports both
/// versions' functions) under each version's platform folders; writes
/// the two modelDescription.xml under `committed` (FMI 2.0) and
/// `modelDescription/fmi3/<id>` (FMI 3.0) when given. Returns the two
/// FMUs' paths.
fn pack_both(
    root: &Path,
    id: &str,
    file: &str,
    binaries: &[(Platform, Vec<u8>)],
    xml: [std::io::Result<String>; 2],
    extras: Extras,
    committed: Option<&str>,
) -> Result<[PathBuf; 2], String> {
    let [xml2, xml3] = xml.map(|x| x.map_err(|e| format!("{id}: modelDescription.xml: {e}")));
    let (xml2, xml3) = (xml2?, xml3?);
    if let Some(dir) = committed {
        write_committed(root, dir, &xml2)?;
        write_committed(root, &format!("modelDescription/fmi3/{id}"), &xml3)?;
    }
    let out = output_dir(root)?;
    let fmi3_dir = out.join("fmi3");
    fs::create_dir_all(&fmi3_dir).map_err(|e| format!("{}: {e}", fmi3_dir.display()))?;
    let mut packed = Vec::new();
    for (version, xml, dir) in [(2, xml2, out), (3, xml3, fmi3_dir)] {
        let mut files: Vec<(String, Vec<u8>)> = binaries
            .iter()
            .map(|(p, bytes)| (p.fmu_path(id, version), bytes.clone()))
            .collect();
        files.push(("modelDescription.xml".to_owned(), xml.into_bytes()));
        files.push((
            "documentation/index.html".to_owned(),
            extras.html.clone().into_bytes(),
        ));
        files.push(("model.png".to_owned(), extras.png.clone()));
        let fmu = dir.join(file);
        pack(&fmu, &files)?;
        packed.push(fmu);
    }
    let [two, three]: [PathBuf; 2] = packed.try_into().map_err(|_| "two FMUs".to_owned())?;
    Ok([two, three])
}

/// Zips `files` (path inside, bytes) into `archive`: an FMU or the SSP.
fn pack(archive: &Path, files: &[(String, Vec<u8>)]) -> Result<(), String> {
    let file = fs::File::create(archive).map_err(|e| format!("{}: {e}", archive.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    // An FMU's model reads no resources yet; the folder is there so that
    // the resource location a host passes points at something that exists.
    // In the SSP it holds the FMUs.
    zip.add_directory("resources/", SimpleFileOptions::default())
        .map_err(|e| format!("resources/: {e}"))?;
    for (name, bytes) in files {
        // The highest deflate level: an FMU travels by mail and through
        // upload limits (tests/python/test_fmu_size.py), and packing runs
        // once per build.
        let options = SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .compression_level(Some(9))
            .unix_permissions(0o644);
        zip.start_file(name.as_str(), options)
            .map_err(|e| format!("{name}: {e}"))?;
        zip.write_all(bytes).map_err(|e| format!("{name}: {e}"))?;
    }
    zip.finish()
        .map_err(|e| format!("{}: {e}", archive.display()))?;
    Ok(())
}

fn write_committed(root: &Path, dir: &str, xml: &str) -> Result<(), String> {
    let dir = root.join(dir);
    fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    fs::write(dir.join("modelDescription.xml"), xml).map_err(|e| e.to_string())
}

/// TrackSubgrade.fmu for `wheels` wheels (`TrackSubgrade-<wheels>wheels.fmu`
/// but for the default four).
fn track(root: &Path, options: &Options, wheels: usize) -> Result<[PathBuf; 2], String> {
    // `wheels-4` is the default feature; other counts replace it.
    let features = (wheels != DEFAULT_WHEELS).then(|| format!("wheels-{wheels}"));
    let bins = binaries(root, "track_fmu_cdylib", features.as_deref(), options)?;
    let extras = Extras {
        html: fmu_build::documentation::generate(wheels),
        png: fmu_build::model_png::track(false),
    };
    let (file, committed) = if wheels == DEFAULT_WHEELS {
        ("TrackSubgrade.fmu".to_owned(), Some("modelDescription"))
    } else {
        (format!("TrackSubgrade-{wheels}wheels.fmu"), None)
    };
    let xml = Fmi::BOTH.map(|v| md::generate(wheels, v));
    pack_both(root, "TrackSubgrade", &file, &bins, xml, extras, committed)
}

/// TrackSubgradeContact.fmu: the track with the wheel–rail contact inside,
/// for `wheels` wheels (`TrackSubgradeContact-<wheels>wheels.fmu` but for
/// the default four).
fn contact_track(root: &Path, options: &Options, wheels: usize) -> Result<[PathBuf; 2], String> {
    let features = (wheels != DEFAULT_WHEELS).then(|| format!("wheels-{wheels}"));
    let bins = binaries(root, "track_contact_cdylib", features.as_deref(), options)?;
    let extras = Extras {
        html: fmu_build::documentation::generate_contact(),
        png: fmu_build::model_png::track(true),
    };
    let xml = Fmi::BOTH.map(|v| md::generate_contact(wheels, v));
    let (file, committed) = if wheels == DEFAULT_WHEELS {
        (
            "TrackSubgradeContact.fmu".to_owned(),
            Some("modelDescription/TrackSubgradeContact"),
        )
    } else {
        (format!("TrackSubgradeContact-{wheels}wheels.fmu"), None)
    };
    pack_both(
        root,
        "TrackSubgradeContact",
        &file,
        &bins,
        xml,
        extras,
        committed,
    )
}

/// VehicleCRH2C.fmu: the half car on the rail, the companion of
/// TrackSubgrade.fmu; for more than one car the train
/// `VehicleCRH2C-<cars>cars.fmu`.
fn vehicle(root: &Path, options: &Options, cars: usize) -> Result<[PathBuf; 2], String> {
    let features = (cars > 1).then(|| format!("cars-{cars}"));
    let bins = binaries(root, "vehicle_fmu_cdylib", features.as_deref(), options)?;
    let extras = Extras {
        html: fmu_build::vehicle_documentation::generate(),
        png: fmu_build::model_png::vehicle(false),
    };
    let xml = Fmi::BOTH.map(|v| md::generate_vehicle(cars, v));
    let (file, committed) = if cars == 1 {
        (
            "VehicleCRH2C.fmu".to_owned(),
            Some("modelDescription/VehicleCRH2C"),
        )
    } else {
        (format!("VehicleCRH2C-{cars}cars.fmu"), None)
    };
    pack_both(root, "VehicleCRH2C", &file, &bins, xml, extras, committed)
}

/// VehicleCRH2CForceIn.fmu: the half car driven by wheel forces, the
/// companion of TrackSubgradeContact.fmu; for more than one car the train
/// `VehicleCRH2CForceIn-<cars>cars.fmu`.
fn force_in_vehicle(root: &Path, options: &Options, cars: usize) -> Result<[PathBuf; 2], String> {
    let features = (cars > 1).then(|| format!("cars-{cars}"));
    let bins = binaries(
        root,
        "vehicle_force_in_cdylib",
        features.as_deref(),
        options,
    )?;
    let extras = Extras {
        html: fmu_build::vehicle_documentation::generate_force_in(),
        png: fmu_build::model_png::vehicle(true),
    };
    let xml = Fmi::BOTH.map(|v| md::generate_force_in_vehicle(cars, v));
    let (file, committed) = if cars == 1 {
        (
            "VehicleCRH2CForceIn.fmu".to_owned(),
            Some("modelDescription/VehicleCRH2CForceIn"),
        )
    } else {
        (format!("VehicleCRH2CForceIn-{cars}cars.fmu"), None)
    };
    pack_both(
        root,
        "VehicleCRH2CForceIn",
        &file,
        &bins,
        xml,
        extras,
        committed,
    )
}

/// An SSP archive: SystemStructure.ssd at the root, the FMUs (model
/// identifier, packed file) where its components' `source` attributes
/// point.
fn system(
    root: &Path,
    name: &str,
    ssd: std::io::Result<String>,
    fmus: [(&str, &Path); 2],
) -> Result<PathBuf, String> {
    use fmu_build::ssp;
    let ssd = ssd.map_err(|e| format!("{name}: SystemStructure.ssd: {e}"))?;
    let mut files = vec![("SystemStructure.ssd".to_owned(), ssd.into_bytes())];
    for (id, fmu) in fmus {
        let bytes = fs::read(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
        files.push((ssp::source(id), bytes));
    }
    let out = output_dir(root)?.join(format!("{name}.ssp"));
    pack(&out, &files)?;
    Ok(out)
}

fn output_dir(root: &Path) -> Result<PathBuf, String> {
    let out = root.join("target").join("fmu");
    fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    Ok(out)
}

/// The train pairs for `cars` cars: `TrackSubgradeContact-<4 cars>wheels.fmu`
/// and `VehicleCRH2CForceIn-<cars>cars.fmu`, with their FMI 3.0 siblings,
/// and the system of the two, `VehicleTrackContact-<cars>cars.ssp`; and
/// `TrackSubgrade-<4 cars>wheels.fmu` and `VehicleCRH2C-<cars>cars.fmu`,
/// with theirs.
fn train(root: &Path, options: &Options, cars: usize) -> Result<Vec<PathBuf>, String> {
    use fmu_build::ssp;
    let [contact, contact3] = contact_track(root, options, 4 * cars)?;
    let [force_in, force_in3] = force_in_vehicle(root, options, cars)?;
    let pair = system(
        root,
        &ssp::train_system_name(cars),
        ssp::generate_train(cars),
        [
            ("TrackSubgradeContact", &contact),
            ("VehicleCRH2CForceIn", &force_in),
        ],
    )?;
    let [rail_in_track, rail_in_track3] = track(root, options, 4 * cars)?;
    let [rail_in, rail_in3] = vehicle(root, options, cars)?;
    Ok(vec![
        contact,
        force_in,
        contact3,
        force_in3,
        pair,
        rail_in_track,
        rail_in,
        rail_in_track3,
        rail_in3,
    ])
}

fn run() -> Result<Vec<PathBuf>, String> {
    let options = parse_options()?;
    let root = workspace_root();
    if let Some(cars) = options.cars {
        return train(&root, &options, cars);
    }
    let [track, track3] = track(&root, &options, options.wheels)?;
    // The vehicles and systems have four wheels: a track of another wheel
    // count is built alone, next to them.
    if options.wheels != DEFAULT_WHEELS {
        return Ok(vec![track, track3]);
    }
    let [vehicle, vehicle3] = vehicle(&root, &options, 1)?;
    use fmu_build::ssp;
    let [contact, contact3] = contact_track(&root, &options, DEFAULT_WHEELS)?;
    let [force_in, force_in3] = force_in_vehicle(&root, &options, 1)?;
    let pair = system(
        &root,
        ssp::VEHICLE_TRACK.name,
        ssp::generate(),
        [("TrackSubgrade", &track), ("VehicleCRH2C", &vehicle)],
    )?;
    let contact_pair = system(
        &root,
        ssp::VEHICLE_TRACK_CONTACT.name,
        ssp::generate_contact(),
        [
            ("TrackSubgradeContact", &contact),
            ("VehicleCRH2CForceIn", &force_in),
        ],
    )?;
    let compatibility = compatibility::write_all(
        &root,
        &output_dir(&root)?,
        &[
            ("TrackSubgrade", &track),
            ("TrackSubgradeContact", &contact),
            ("VehicleCRH2C", &vehicle),
            ("VehicleCRH2CForceIn", &force_in),
        ],
        &[
            ("TrackSubgrade", &track3),
            ("TrackSubgradeContact", &contact3),
            ("VehicleCRH2C", &vehicle3),
            ("VehicleCRH2CForceIn", &force_in3),
        ],
    )?;
    Ok(vec![
        track,
        contact,
        vehicle,
        force_in,
        track3,
        contact3,
        vehicle3,
        force_in3,
        pair,
        contact_pair,
        compatibility,
    ])
}

fn main() -> ExitCode {
    match run() {
        Ok(fmus) => {
            for fmu in fmus {
                match fs::metadata(&fmu) {
                    Ok(m) if m.is_dir() => println!("wrote {}/", fmu.display()),
                    Ok(m) => println!("wrote {} ({:.2} MB)", fmu.display(), m.len() as f64 / 1e6),
                    Err(_) => println!("wrote {}", fmu.display()),
                }
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("fmu_build: {e}");
            ExitCode::FAILURE
        }
    }
}
