//! `ssp_run`: a system file (SSP) run by a compiled fixed-step master, the
//! rolled study's runs without an interpreter between the steps.
//!
//! ```sh
//! cargo build --release -p ssp_run
//! target/release/ssp_run SYSTEM.ssp --steps N --out FILE \
//!     [--set COMPONENT.VARIABLE=VALUE]... [--record COMPONENT.VARIABLE]... [--step H]
//! ```
//!
//! The components step from t to t + h in the file's order, then every
//! connection carries its output into its input: libcosim's fixed-step
//! algorithm with a Jacobi exchange. h is the OSP `FixedStepAlgorithm`'s
//! `baseStepSize` (`--step` where the file gives none, or to override
//! it). The system's parameter bindings are set first, then each `--set`,
//! read by the variable's own type (Real, Integer, Boolean: true, false, 1
//! or 0). In the initialization the connections are exchanged 16 times.
//!
//! Writes `FILE`: per step, its end time, s, then each recorded signal
//! in the order given, as little-endian 64-bit floats; prints the steps
//! and h. The FMUs' own messages (an invalid parameter's name, value and
//! range) go to stderr as they come; an error of the master's names the
//! component and call it concerns and exits with status 1.

mod master;
mod messages;
mod system;

use std::io::Write;
use std::path::{Path, PathBuf};

use fmu_runner::{fmi2Type, Fmu, FmuLibrary};

use master::Start;
use system::System;

struct Options {
    ssp: PathBuf,
    steps: usize,
    out: PathBuf,
    step: Option<f64>,
    starts: Vec<((String, String), Start)>,
    recorded: Vec<(String, String)>,
}

/// "component.variable" split at its first dot: variable names have dots.
fn split(full: &str, flag: &str) -> Result<(String, String), String> {
    full.split_once('.')
        .map(|(c, v)| (c.to_owned(), v.to_owned()))
        .ok_or_else(|| format!("{flag} {full}: not COMPONENT.VARIABLE"))
}

fn options(args: impl Iterator<Item = String>) -> Result<Options, String> {
    let mut args = args.peekable();
    let ssp = args
        .next()
        .ok_or("usage: ssp_run SYSTEM.ssp --steps N --out FILE [--set C.V=X]... [--record C.V]... [--step H]")?;
    let (mut steps, mut out, mut step) = (None, None, None);
    let (mut starts, mut recorded) = (Vec::new(), Vec::new());
    while let Some(flag) = args.next() {
        let value = args.next().ok_or_else(|| format!("{flag} needs a value"))?;
        match flag.as_str() {
            "--steps" => {
                steps = Some(value.parse::<usize>().map_err(|_| {
                    format!("--steps {value}: not a whole number of steps, 0 or more")
                })?)
            }
            "--out" => out = Some(PathBuf::from(value)),
            "--step" => {
                let h: f64 = value
                    .parse()
                    .map_err(|_| format!("--step {value}: not a number of seconds"))?;
                if !(h > 0.0 && h.is_finite()) {
                    return Err(format!(
                        "--step {value}: the step must be finite and above 0 s"
                    ));
                }
                step = Some(h);
            }
            "--set" => {
                let (name, x) = value
                    .split_once('=')
                    .ok_or_else(|| format!("--set {value}: not COMPONENT.VARIABLE=VALUE"))?;
                starts.push((split(name, "--set")?, Start::Text(x.to_owned())));
            }
            "--record" => recorded.push(split(&value, "--record")?),
            other => return Err(format!("unknown argument {other}")),
        }
    }
    Ok(Options {
        ssp: PathBuf::from(ssp),
        steps: steps.ok_or("--steps is missing")?,
        out: out.ok_or("--out is missing")?,
        step,
        starts,
        recorded,
    })
}

/// The system description and each component's FMU, unpacked into `dir`
/// and loaded, in the system's order.
fn open(ssp: &Path, dir: &Path) -> Result<(System, Vec<FmuLibrary>), String> {
    let at = |e: &dyn std::fmt::Display| format!("{}: {e}", ssp.display());
    let file = std::fs::File::open(ssp).map_err(|e| at(&e))?;
    let mut archive = zip::ZipArchive::new(file).map_err(|e| at(&e))?;
    let text = std::io::read_to_string(
        archive
            .by_name("SystemStructure.ssd")
            .map_err(|e| at(&format!("SystemStructure.ssd: {e}")))?,
    )
    .map_err(|e| at(&e))?;
    let system = System::parse(&text).map_err(|e| at(&format!("SystemStructure.ssd: {e}")))?;
    let mut libs = Vec::new();
    for c in &system.components {
        let path = dir.join(format!("{}.fmu", c.name));
        let mut entry = archive
            .by_name(&c.source)
            .map_err(|e| at(&format!("component {}: {}: {e}", c.name, c.source)))?;
        let mut fmu = std::fs::File::create(&path).map_err(|e| at(&e))?;
        std::io::copy(&mut entry, &mut fmu).map_err(|e| at(&e))?;
        let lib = Fmu::unpack(&path)
            .map_err(|e| {
                at(&format!(
                    "component {}: unpacking {}: {e:?}",
                    c.name, c.source
                ))
            })?
            .load(fmi2Type::fmi2CoSimulation)
            .map_err(|e| {
                at(&format!(
                    "component {}: loading {}: {e:?}",
                    c.name, c.source
                ))
            })?;
        libs.push(lib);
    }
    Ok((system, libs))
}

fn run(o: Options) -> Result<(), String> {
    let dir = tempfile::tempdir().map_err(|e| format!("a temporary directory: {e}"))?;
    let (system, libs) = open(&o.ssp, dir.path())?;
    let h = o.step.or(system.base_step).ok_or_else(|| {
        format!(
            "{}: the system gives no FixedStepAlgorithm baseStepSize: give --step",
            o.ssp.display()
        )
    })?;
    let rows = master::run(&system, &libs, &o.starts, &o.recorded, h, o.steps)?;
    let write = || -> std::io::Result<()> {
        let mut out = std::io::BufWriter::new(std::fs::File::create(&o.out)?);
        rows.iter()
            .try_for_each(|x| out.write_all(&x.to_le_bytes()))?;
        out.flush()
    };
    write().map_err(|e| format!("--out {}: {e}", o.out.display()))?;
    println!(
        "{} steps of {h} s, {} signals recorded",
        o.steps,
        o.recorded.len()
    );
    Ok(())
}

fn main() {
    messages::show_on_stderr();
    if let Err(e) = options(std::env::args().skip(1)).and_then(run) {
        eprintln!("ssp_run: {e}");
        std::process::exit(1);
    }
}
