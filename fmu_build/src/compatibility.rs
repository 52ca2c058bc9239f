//! The FMUs' compatibility information, in the layout of the FMI
//! cross-check (`fmus/2.0/cs/linux64/<tool>/<version>/<Model>/`, and for
//! the FMI 3.0 FMUs `fmus/3.0/cs/x86_64-linux/...`): per FMU
//! the FMU itself, its inputs `<Model>_in.csv`, the reference result
//! `<Model>_ref.csv`, the options that reproduce it `<Model>_ref.opt` and
//! a ReadMe that names the importers it is tested with. The reference is
//! the exporting tool's own run: the FMU's model driven through the FMI
//! layer in this process (`fmi2::instance::Instance`), at the FMU's
//! default parameters, with each input set at every communication point to
//! its row of `<Model>_in.csv`. `tests/python/test_compatibility.py` runs
//! each importer on those files and writes `results/`.

use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

use fmi2::instance::Instance;
use fmi2::logger::Logger;
use fmi2::model::Fmu2Model;
use fmi2::state_machine::State;
use fmi2::types::fmi2CallbackFunctions;

/// The exporting tool's name and version in the layout.
pub const TOOL: &str = "track_subgrade";
const VERSION: &str = env!("CARGO_PKG_VERSION");
/// 250 km/h, m/s, and the paper's static wheel load, N.
const SPEED: f64 = 250.0 / 3.6;
const LOAD: f64 = 68.67e3;
/// The car's wheels behind the leading one, m.
const OFFSETS: [f64; 4] = [0.0, 2.5, 17.5, 20.0];

/// One FMU's reference case.
struct Case {
    model: &'static str,
    /// What the case does, for the ReadMe.
    story: &'static str,
    inputs: Vec<String>,
    /// The inputs' values at time t, in the order of `inputs`.
    input_at: fn(f64) -> Vec<f64>,
    outputs: Vec<String>,
    stop: f64,
    step: f64,
}

fn per_wheel(names: &[&str]) -> Vec<String> {
    (1..=4)
        .flat_map(|w| names.iter().map(move |n| format!("wheel[{w}].{n}")))
        .collect()
}

/// The leading wheel at 240 m at t = 0 on the default 500 m track, so that
/// the car passes the default monitoring section at 249.48 m.
fn wheel_x(w: usize, t: f64) -> f64 {
    240.0 - OFFSETS[w] + SPEED * t
}

fn cases() -> Vec<Case> {
    vec![
        Case {
            model: "TrackSubgrade",
            story: "the car's four static wheel loads (68.67 kN) at 250 km/h over the default \
                    500 m intact track, passing the monitoring section",
            inputs: per_wheel(&["x", "F"]),
            input_at: |t| (0..4).flat_map(|w| [wheel_x(w, t), LOAD]).collect(),
            outputs: [
                &per_wheel(&["z"])[..],
                &[
                    "monitor.rail.z".into(),
                    "monitor.slab.a".into(),
                    "monitor.subgrade.v".into(),
                ],
            ]
            .concat(),
            stop: 0.05,
            step: 1e-4,
        },
        Case {
            model: "TrackSubgradeContact",
            story: "four wheels held 0.9 mm down (about the static load) at 250 km/h over the \
                    default 500 m intact track: the Hertz contact solved with the rail",
            inputs: per_wheel(&["x", "zWheel", "vWheel", "aWheel"]),
            input_at: |t| {
                (0..4)
                    .flat_map(|w| [wheel_x(w, t), 0.9e-3, 0.0, 0.0])
                    .collect()
            },
            outputs: [&per_wheel(&["F"])[..], &per_wheel(&["z"])[..]].concat(),
            stop: 0.05,
            step: 1e-4,
        },
        Case {
            model: "VehicleCRH2C",
            story: "the car on a rail 0.75 mm down under every wheel; from t = 0.01 s the rail \
                    under the leading wheel stands 0.1 mm higher, and the car bounces and pitches",
            inputs: per_wheel(&["zRail", "eta"]),
            input_at: |t| {
                (0..4)
                    .flat_map(|w| {
                        let bump = if w == 0 && t >= 0.01 - 1e-9 {
                            -1e-4
                        } else {
                            0.0
                        };
                        [0.75e-3 + bump, 0.0]
                    })
                    .collect()
            },
            outputs: [
                &per_wheel(&["F"])[..],
                &["body.z".into(), "body.a".into(), "body.pitch".into()],
            ]
            .concat(),
            stop: 0.2,
            step: 1e-4,
        },
        Case {
            model: "VehicleCRH2CForceIn",
            story: "the car driven by its static wheel loads; from t = 0.01 s the leading wheel's \
                    force is 5 kN higher",
            inputs: per_wheel(&["F"]),
            input_at: |t| {
                (0..4)
                    .map(|w| LOAD + if w == 0 && t >= 0.01 - 1e-9 { 5e3 } else { 0.0 })
                    .collect()
            },
            outputs: [&per_wheel(&["z"])[..], &["body.a".into()]].concat(),
            stop: 0.2,
            step: 1e-4,
        },
    ]
}

fn vr<M: Fmu2Model>(inst: &Instance<M>, name: &str) -> Result<u32, String> {
    inst.table
        .by_name(name)
        .map(|v| v.vr)
        .ok_or_else(|| format!("no variable {name}"))
}

fn row(t: f64, values: &[f64]) -> String {
    let mut line = format!("{t:e}");
    for v in values {
        let _ = write!(line, ",{v:e}");
    }
    line.push('\n');
    line
}

/// The case run through `M`'s FMI layer: the inputs' and the reference
/// result's CSV text.
fn reference<M: Fmu2Model>(case: &Case) -> Result<(String, String), String> {
    let fail = |e: fmi2::error::CallError| format!("{}: {e:?}", case.model);
    let logger = Logger::new(fmi2CallbackFunctions::silent(), case.model, false);
    let mut inst = Instance::<M>::new(logger, None);
    inst.setup_experiment(0.0).map_err(fail)?;
    inst.state = State::InitializationMode;
    let inputs: Vec<u32> = case
        .inputs
        .iter()
        .map(|n| vr(&inst, n))
        .collect::<Result<_, _>>()?;
    let outputs: Vec<u32> = case
        .outputs
        .iter()
        .map(|n| vr(&inst, n))
        .collect::<Result<_, _>>()?;
    let steps = (case.stop / case.step).round() as usize;
    let mut in_csv = format!("time,{}\n", case.inputs.join(","));
    let mut ref_csv = format!("time,{}\n", case.outputs.join(","));
    let read = |inst: &mut Instance<M>| -> Result<Vec<f64>, String> {
        outputs
            .iter()
            .map(|&r| inst.get_real(r).map_err(fail))
            .collect()
    };
    for k in 0..=steps {
        let t = k as f64 * case.step;
        let values = (case.input_at)(t);
        in_csv.push_str(&row(t, &values));
        if k == 0 {
            inst.set_reals(&inputs, &values).map_err(fail)?;
            inst.exit_initialization().map_err(fail)?;
        }
        ref_csv.push_str(&row(t, &read(&mut inst)?));
        if k < steps {
            // The step from t holds the inputs of its start, as an
            // importer that sets them at each communication point does.
            inst.set_reals(&inputs, &values).map_err(fail)?;
            inst.do_step(t, case.step).map_err(fail)?;
        }
    }
    Ok((in_csv, ref_csv))
}

/// The importers the tests run on FMUs of FMI `fmi` ("2.0" or "3.0")
/// with results under `platform`, with their versions as
/// `requirements.txt` and `tests/rust_importer/Cargo.toml` pin them.
/// libcosim and fmu-runner import FMI 2.0 only.
fn importers(root: &Path, fmi: &str, platform: &str) -> Result<String, String> {
    let read = |file: &str| {
        let path = root.join(file);
        fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))
    };
    let (pins, crates) = (
        read("requirements.txt")?,
        read("tests/rust_importer/Cargo.toml")?,
    );
    let version = |package: &str| {
        pins.lines()
            .find_map(|l| l.strip_prefix(&format!("{package}==")))
            .or_else(|| {
                crates
                    .lines()
                    .find_map(|l| l.strip_prefix(&format!("{package} = \"=")))
                    .map(|v| v.trim_end_matches('"'))
            })
            .map(str::to_owned)
            .ok_or_else(|| {
                format!("{package} is pinned in neither requirements.txt nor tests/rust_importer")
            })
    };
    let results = format!("results/{fmi}/cs/{platform}");
    let fmpy = version("fmpy")?;
    let mut text = format!(
        "- FMPy {fmpy} (`fmpy.simulate_fmu` with the inputs file, in \
         `tests/python/test_compatibility.py`), results under `{results}/FMPy/{fmpy}/`\n"
    );
    if fmi == "2.0" {
        let (libcosim, runner) = (version("libcosimpy")?, version("fmu-runner")?);
        let _ = write!(
            text,
            "- libcosim through libcosimpy {libcosim} (the inputs set at every step, in \
             `tests/python/test_compatibility.py`), results under \
             `{results}/libcosim/{libcosim}/`\n\
             - fmu-runner {runner} (the Rust crate, in `tests/rust_importer`), results under \
             `{results}/fmu-runner/{runner}/`\n"
        );
    }
    Ok(text)
}

fn write(path: &Path, text: &str) -> Result<(), String> {
    fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))
}

/// Writes the compatibility information of the FMI 2.0 FMUs `fmus` and
/// the FMI 3.0 FMUs `fmus3` (model identifier, packed file) under
/// `<out>/compatibility`; one reference run serves both versions. Returns
/// the directory.
pub fn write_all(
    root: &Path,
    out: &Path,
    fmus: &[(&str, &Path)],
    fmus3: &[(&str, &Path)],
) -> Result<PathBuf, String> {
    let dir = out.join("compatibility");
    let versions = [("2.0", "linux64", fmus), ("3.0", "x86_64-linux", fmus3)];
    for case in cases() {
        let (in_csv, ref_csv) = match case.model {
            "TrackSubgrade" => reference::<track_fmu::TrackFmu>(&case)?,
            "TrackSubgradeContact" => reference::<track_fmu::ContactFmu>(&case)?,
            "VehicleCRH2C" => reference::<vehicle_fmu::VehicleFmu>(&case)?,
            _ => reference::<vehicle_fmu::ForceInVehicle>(&case)?,
        };
        for (fmi, platform, packed) in versions {
            let Some((_, fmu)) = packed.iter().find(|(id, _)| *id == case.model) else {
                continue;
            };
            let tested = importers(root, fmi, platform)?;
            let model_dir = dir
                .join(format!("fmus/{fmi}/cs/{platform}"))
                .join(TOOL)
                .join(VERSION)
                .join(case.model);
            write_folder(&model_dir, &case, fmu, &in_csv, &ref_csv, &tested)?;
        }
    }
    Ok(dir)
}

/// One FMU's folder: the FMU, inputs, reference, options and ReadMe.
fn write_folder(
    model_dir: &Path,
    case: &Case,
    fmu: &Path,
    in_csv: &str,
    ref_csv: &str,
    tested: &str,
) -> Result<(), String> {
    fs::create_dir_all(model_dir).map_err(|e| format!("{}: {e}", model_dir.display()))?;
    let file = |suffix: &str| model_dir.join(format!("{}{suffix}", case.model));
    fs::copy(fmu, file(".fmu")).map_err(|e| format!("{}: {e}", fmu.display()))?;
    write(&file("_in.csv"), in_csv)?;
    write(&file("_ref.csv"), ref_csv)?;
    write(
        &file("_ref.opt"),
        &format!(
            "StartTime, 0.0\nStopTime, {}\nStepSize, {:e}\nRelTol, 1e-4\n",
            case.stop, case.step
        ),
    )?;
    write(
        &model_dir.join("ReadMe.md"),
        &format!(
            "# {model}\n\n\
             Exported by {TOOL} {VERSION} (`cargo run --release -p fmu_build`).\n\n\
             The reference case: {story}, from 0 to {stop} s in communication steps of \
             {step:e} s, every parameter at its default. Each input is set at every \
             communication point to its row of `{model}_in.csv` (the rows are the \
             communication points); `{model}_ref.csv` holds the outputs there, from the \
             exporting tool's own run of the FMU's model.\n\n\
             Importers it is tested with (each run is checked against the reference to 1e-9 \
             of each output's peak, and in `tests/python/test_compatibility.py` with FMPy's \
             cross-check rule too):\n\n\
             {tested}",
            model = case.model,
            story = case.story,
            stop = case.stop,
            step = case.step,
        ),
    )
}
