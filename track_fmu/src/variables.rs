//! The track FMU's variables. Value references are laid out so that they
//! stay stable when the wheel count or the parameter list changes length:
//! monitoring outputs 1..=11 (10: `contact.liftedLength`, 11:
//! `window.start`); the line file's sections `monitor[k].*` at
//! 20 + 10 (k - 1) + j (j as in 1..=9, k at most 4); wheel i (1-based) at 100 + 10 (i - 1) + k with
//! k = 0 x, 1 F, 2 z, 3 v, 4 eta; Real parameters 1000 + table index,
//! Integer parameters 2000 + index (then `solver.maxSubsteps`), Boolean
//! parameters 3000 + index, `line.file` 4000; compliance `wheel[i].compliance[j]` at
//! 500 + 10 (i - 1) + (j - 1) (only in builds of at most 8 wheels, so wheels
//! 41 to 64 of the larger builds take 500 to 734 instead).

use fmi2::policy::{StepPolicy, MAX_SUBSTEPS_DESCRIPTION, MAX_SUBSTEPS_NAME};
use fmi2::variables::{
    parameter, unit, Causality, Initial, Kind, Start, Unit, Variability, Variable, VariableTable,
};
use track_subgrade::params::{
    TrackParams, BOOLEAN_PARAMETERS, INTEGER_PARAMETERS, REAL_PARAMETERS,
};
use track_subgrade::wheel_flat::FlatField;

use crate::outputs::Outputs;
use crate::parameter_names::public;
use track_subgrade::model::SectionResponse;

/// Wheel count N of this build (cargo features `wheels-2`, `wheels-4`
/// (default), `wheels-6`, `wheels-8`, `wheels-16`, `wheels-32`,
/// `wheels-64`; a non-default choice wins over the default one so that
/// `--features wheels-6` alone also works).
pub const WHEELS: usize = if cfg!(feature = "wheels-64") {
    64
} else if cfg!(feature = "wheels-32") {
    32
} else if cfg!(feature = "wheels-16") {
    16
} else if cfg!(feature = "wheels-8") {
    8
} else if cfg!(feature = "wheels-6") {
    6
} else if cfg!(feature = "wheels-2") {
    2
} else {
    4
};

/// Wheel counts for which an FMU can be built.
pub const SUPPORTED_WHEELS: [usize; 7] = [2, 4, 6, 8, 16, 32, 64];

/// The largest wheel count whose FMU has the `wheel[i].compliance[j]`
/// outputs: N^2 of them would be 4 096 at 64 wheels, most of them between
/// wheels of different cars and next to nothing. Every build answers
/// fmi2GetDirectionalDerivative for any pair.
pub const COMPLIANCE_OUTPUT_WHEELS: usize = 8;

/// Every unit a variable may use.
pub const UNITS: &[Unit] = &[
    unit("1", 0, 0, 0),
    unit("m", 0, 1, 0),
    unit("m/s", 0, 1, -1),
    unit("m/s2", 0, 1, -2),
    unit("m4", 0, 4, 0),
    unit("s", 0, 0, 1),
    unit("Hz", 0, 0, -1),
    unit("1/s", 0, 0, -1),
    unit("N", 1, 1, -2),
    unit("N/m", 1, 0, -2),
    unit("m/N", -1, 0, 2),
    unit("N.s/m", 1, 0, -1),
    unit("N/m3", 1, -2, -2),
    unit("N.s/m3", 1, -2, -1),
    unit("Pa", 1, -1, -2),
    unit("kg/m", 1, -1, 0),
    unit("kg/m3", 1, -3, 0),
];

/// A monitoring-section output.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Monitor {
    /// `monitor.rail.z`.
    RailZ,
    /// `monitor.slab.z`.
    SlabZ,
    /// `monitor.slab.a`.
    SlabA,
    /// `monitor.base.z`.
    BaseZ,
    /// `monitor.base.a`.
    BaseA,
    /// `monitor.subgrade.z`.
    SubgradeZ,
    /// `monitor.subgrade.v`.
    SubgradeV,
    /// `monitor.subgrade.a`.
    SubgradeA,
    /// `monitor.contact.p`.
    ContactP,
    /// `contact.liftedLength`.
    LiftedLength,
    /// `window.start`.
    WindowStart,
}

/// Name, unit and description of each monitoring output, in VR order 1..=11.
const MONITORS: [(Monitor, &str, &str, &str); 11] = [
    (Monitor::RailZ, "monitor.rail.z", "m", "Rail displacement at the monitoring section (downward positive)"),
    (Monitor::SlabZ, "monitor.slab.z", "m", "Slab top displacement at the monitoring section (downward positive)"),
    (Monitor::SlabA, "monitor.slab.a", "m/s2", "Slab top acceleration at the monitoring section (downward positive)"),
    (Monitor::BaseZ, "monitor.base.z", "m", "Concrete base top displacement at the monitoring section (downward positive)"),
    (Monitor::BaseA, "monitor.base.a", "m/s2", "Concrete base top acceleration at the monitoring section (downward positive)"),
    (Monitor::SubgradeZ, "monitor.subgrade.z", "m", "Displacement of the top of the upper subgrade bed at the monitoring section (downward positive)"),
    (Monitor::SubgradeV, "monitor.subgrade.v", "m/s", "Velocity of the top of the upper subgrade bed at the monitoring section (downward positive)"),
    (Monitor::SubgradeA, "monitor.subgrade.a", "m/s2", "Acceleration of the top of the upper subgrade bed at the monitoring section (downward positive)"),
    (Monitor::ContactP, "monitor.contact.p", "Pa", "Base-subgrade contact pressure at the monitoring section (compression positive): the change from the unloaded track with the bilateral contact, the whole pressure with the unilateral one"),
    (Monitor::LiftedLength, "contact.liftedLength", "m", "Length of base-subgrade interface outside the mud-pumping zone that is out of contact (always 0 with the bilateral contact)"),
    (Monitor::WindowStart, "window.start", "m", "Where the moving window starts on the line, window.enabled; 0 for a track computed as a whole. The monitoring outputs read 0 while the window does not hold monitor.x"),
];

/// Monitoring sections of the line file with outputs `monitor[k].*`.
pub const LINE_MONITORS: usize = 4;

/// The section outputs of a line file's monitor `monitor[k].*`: those of
/// `monitor.*` but the lifted length and the window's start, which are not
/// values at a section.
const LINE_MONITOR_OUTPUTS: usize = 9;

/// The outputs `monitor[k].*` (k = 1..=[`LINE_MONITORS`]) at value
/// references 20 + 10 (k - 1) + j.
pub(crate) fn line_monitor_variables() -> Vec<Variable<Binding>> {
    (0..LINE_MONITORS)
        .flat_map(|k| {
            MONITORS[..LINE_MONITOR_OUTPUTS]
                .iter()
                .enumerate()
                .map(move |(j, &(m, name, unit, description))| Variable {
                    name: name.replacen("monitor.", &format!("monitor[{}].", k + 1), 1),
                    vr: (20 + 10 * k + j) as u32,
                    kind: Kind::Real,
                    causality: Causality::Output,
                    variability: Variability::Continuous,
                    initial: Initial::Calculated,
                    unit,
                    description: format!(
                        "{} of the line file: the file's monitor line {} (0 without it, or while the window does not hold it)",
                        description.replace("the monitoring section", "a monitoring section"),
                        k + 1
                    ),
                    start: None,
                    binding: Binding::LineMonitor(k, m),
                })
        })
        .collect()
}

impl Monitor {
    /// The output's value in the outputs `o`.
    pub fn value(self, o: &Outputs) -> f64 {
        match self {
            Monitor::WindowStart => o.window_start,
            Monitor::LiftedLength => o.section.lifted_length,
            _ => self.at(&o.section),
        }
    }

    /// The output's value at the section `s`.
    pub fn at(self, s: &SectionResponse) -> f64 {
        match self {
            Monitor::RailZ => s.rail_z,
            Monitor::SlabZ => s.slab_z,
            Monitor::SlabA => s.slab_a,
            Monitor::BaseZ => s.base_z,
            Monitor::BaseA => s.base_a,
            Monitor::SubgradeZ => s.subgrade_z,
            Monitor::SubgradeV => s.subgrade_v,
            Monitor::SubgradeA => s.subgrade_a,
            Monitor::ContactP => s.contact_p,
            Monitor::LiftedLength => s.lifted_length,
            // Not a value at a section: `value` answers it.
            Monitor::WindowStart => 0.0,
        }
    }
}

/// What a variable reads or writes; wheel indices are 0-based.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Binding {
    /// Index into [`REAL_PARAMETERS`].
    RealParameter(usize),
    /// Index into [`INTEGER_PARAMETERS`].
    IntegerParameter(usize),
    /// `solver.maxSubsteps`.
    MaxSubsteps,
    /// Index into [`BOOLEAN_PARAMETERS`].
    BooleanParameter(usize),
    /// String parameter `line.file`.
    LineFile,
    /// Input `wheel[i].x`.
    WheelX(usize),
    /// Input `wheel[i].F`.
    WheelForce(usize),
    /// Output `wheel[i].z`.
    WheelZ(usize),
    /// Output `wheel[i].v`.
    WheelV(usize),
    /// Output `wheel[i].eta`.
    WheelEta(usize),
    /// A monitoring-section output.
    Monitor(Monitor),
    /// Output `monitor[k].*` (k 0-based) of the line file's sections.
    LineMonitor(usize, Monitor),
    /// Output `wheel[i].compliance[j]`.
    Compliance(usize, usize),
    /// Input `wheel[i].zWheel` of the contact FMU.
    WheelDisplacement(usize),
    /// Input `wheel[i].vWheel` of the contact FMU.
    WheelVelocity(usize),
    /// Input `wheel[i].aWheel` of the contact FMU.
    WheelAcceleration(usize),
    /// Output `wheel[i].F` of the contact FMU.
    ContactForce(usize),
    /// Output `track.time` of the contact FMU, answered by the instance
    /// (see [`fmi2::variables::VariableTable::with_time_output`]).
    Time,
    /// Parameter `wheel.radius` of the contact FMU.
    WheelRadius,
    /// A wheel-flat parameter of the contact FMU.
    Flat(FlatField),
}

/// Value reference of wheel `i` (0-based) quantity `k` (0 x .. 4 eta).
pub(crate) const fn wheel_vr(i: usize, k: usize) -> u32 {
    (100 + 10 * i + k) as u32
}

/// How the track meets the wheels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    /// `TrackSubgrade`: wheel forces in.
    ForceIn,
    /// `TrackSubgradeContact`: wheel displacements in, contact forces out.
    Contact,
}

/// The variables of wheel `i` (0-based).
pub(crate) fn wheel_variables(i: usize, interface: Interface) -> Vec<Variable<Binding>> {
    let n = i + 1;
    let input = |k, suffix: &str, unit, description: String, binding| Variable {
        name: format!("wheel[{n}].{suffix}"),
        vr: wheel_vr(i, k),
        kind: Kind::Real,
        causality: Causality::Input,
        variability: Variability::Continuous,
        initial: Initial::Unspecified,
        unit,
        description,
        start: Some(Start::Real(0.0)),
        binding,
    };
    let output = |k, suffix: &str, unit, description: String, binding| Variable {
        name: format!("wheel[{n}].{suffix}"),
        vr: wheel_vr(i, k),
        kind: Kind::Real,
        causality: Causality::Output,
        variability: Variability::Continuous,
        initial: Initial::Calculated,
        unit,
        description,
        start: None,
        binding,
    };
    let force = match interface {
        Interface::ForceIn => input(1, "F", "N", format!("Wheel-rail force of wheel {n} on the rail (downward positive)"), Binding::WheelForce(i)),
        Interface::Contact => output(1, "F", "N", format!("Wheel-rail force of wheel {n} on the rail (downward positive): the Hertz contact of wheel[{n}].zWheel with the rail, solved with it in every substep"), Binding::ContactForce(i)),
    };
    let mut variables = vec![
        input(0, "x", "m", format!("Position of wheel {n} along the track"), Binding::WheelX(i)),
        force,
        output(2, "z", "m", format!("Rail displacement under wheel {n} (downward positive)"), Binding::WheelZ(i)),
        output(3, "v", "m/s", format!("Rail velocity at the position of wheel {n}, taken at fixed x (downward positive; the rate the moving wheel sees adds speed times the rail slope)"), Binding::WheelV(i)),
        output(4, "eta", "m", format!("Vertical track irregularity under wheel {n} (downward positive): the random profile when irregularity.enabled, plus the weld dips of line.file; 0 without either"), Binding::WheelEta(i)),
    ];
    if interface == Interface::Contact {
        variables.push(input(5, "zWheel", "m", format!("Vertical displacement of wheel {n} at the start of the step (downward positive, measured like the rail's): the contact compression is zWheel - z - eta"), Binding::WheelDisplacement(i)));
        variables.push(input(
            6,
            "vWheel",
            "m/s",
            format!("Vertical velocity of wheel {n} at the start of the step (downward positive)"),
            Binding::WheelVelocity(i),
        ));
        variables.push(input(7, "aWheel", "m/s2", format!("Vertical acceleration of wheel {n} at the start of the step (downward positive): over the step the wheel is at zWheel + vWheel t + aWheel t^2 / 2 (+ j t^3 / 6 with the input derivative j of aWheel)"), Binding::WheelAcceleration(i)));
    }
    variables
}

/// `wheel[i].compliance[j]` (0-based i, j).
fn compliance_variable(i: usize, j: usize) -> Variable<Binding> {
    let (n, m) = (i + 1, j + 1);
    Variable {
        name: format!("wheel[{n}].compliance[{m}]"),
        vr: (500 + 10 * i + j) as u32,
        kind: Kind::Real,
        causality: Causality::Output,
        variability: Variability::Continuous,
        initial: Initial::Calculated,
        unit: "m/N",
        description: format!(
            "Change of wheel[{n}].z at the end of the next step per newton of wheel[{m}].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)"
        ),
        start: None,
        binding: Binding::Compliance(i, j),
    }
}

/// The monitoring-section outputs and `window.start`, value references
/// 1..=11.
pub(crate) fn monitor_variables() -> Vec<Variable<Binding>> {
    MONITORS
        .iter()
        .enumerate()
        .map(|(k, &(m, name, unit, description))| Variable {
            name: name.to_owned(),
            vr: k as u32 + 1,
            kind: Kind::Real,
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: Initial::Calculated,
            unit,
            description: description.to_owned(),
            start: None,
            binding: Binding::Monitor(m),
        })
        .chain(line_monitor_variables())
        .collect()
}

/// The track's parameters (and `solver.maxSubsteps`); start values are the
/// defaults of [`TrackParams`].
pub(crate) fn parameter_variables() -> Vec<Variable<Binding>> {
    let defaults = TrackParams::default();
    let mut variables = Vec::new();
    variables.extend(REAL_PARAMETERS.iter().enumerate().map(|(k, p)| {
        let start = Start::Real((p.get)(&defaults));
        let (name, description) = public(p.key);
        parameter(
            name,
            1000 + k,
            Kind::Real,
            p.unit,
            description,
            start,
            Binding::RealParameter(k),
        )
    }));
    variables.extend(INTEGER_PARAMETERS.iter().enumerate().map(|(k, p)| {
        let start = Start::Integer((p.get)(&defaults));
        let (name, description) = public(p.key);
        parameter(
            name,
            2000 + k,
            Kind::Integer,
            "",
            description,
            start,
            Binding::IntegerParameter(k),
        )
    }));
    variables.push(parameter(
        MAX_SUBSTEPS_NAME,
        2000 + INTEGER_PARAMETERS.len(),
        Kind::Integer,
        "",
        MAX_SUBSTEPS_DESCRIPTION,
        Start::Integer(StepPolicy::default().max_substeps),
        Binding::MaxSubsteps,
    ));
    variables.extend(BOOLEAN_PARAMETERS.iter().enumerate().map(|(k, p)| {
        let start = Start::Boolean((p.get)(&defaults));
        let (name, description) = public(p.key);
        parameter(
            name,
            3000 + k,
            Kind::Boolean,
            "",
            description,
            start,
            Binding::BooleanParameter(k),
        )
    }));
    variables.push(parameter(
        LINE_FILE_NAME,
        4000,
        Kind::String,
        "",
        LINE_FILE_DESCRIPTION,
        Start::String(""),
        Binding::LineFile,
    ));
    variables
}

/// Public name of the line file parameter.
pub const LINE_FILE_NAME: &str = "line.file";

const LINE_FILE_DESCRIPTION: &str = "Line file with more mud-pumping zones, support changes and lost CA mortar placed along the track (docs/line-file.md); a relative path is looked up in the FMU's resources, then the working directory; empty for none";

/// The track FMU's table for `wheels` wheels.
pub fn table(wheels: usize) -> VariableTable<Binding> {
    let mut variables = monitor_variables();
    variables.extend((0..wheels).flat_map(|i| wheel_variables(i, Interface::ForceIn)));
    if wheels <= COMPLIANCE_OUTPUT_WHEELS {
        variables
            .extend((0..wheels).flat_map(|i| (0..wheels).map(move |j| compliance_variable(i, j))));
    }
    variables.extend(parameter_variables());
    VariableTable::from_variables("TrackSubgrade", UNITS, variables).with_directional_derivatives()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn references_and_names_are_unique_and_sorted() {
        for wheels in SUPPORTED_WHEELS {
            let t = table(wheels);
            assert!(t.variables.windows(2).all(|w| w[0].vr < w[1].vr));
            let mut names: Vec<_> = t.variables.iter().map(|v| v.name.as_str()).collect();
            names.sort_unstable();
            names.dedup();
            assert_eq!(names.len(), t.variables.len());
            assert!(t
                .variables
                .iter()
                .all(|v| v.vr < 1000 || v.causality == Causality::Parameter));
        }
    }

    #[test]
    fn every_unit_is_declared() {
        let t = table(8);
        for v in &t.variables {
            assert!(
                (v.kind != Kind::Real) == v.unit.is_empty(),
                "{}: Real variables and only they carry a unit",
                v.name
            );
            if v.kind == Kind::Real {
                assert!(
                    UNITS.iter().any(|u| u.name == v.unit),
                    "{} uses {}",
                    v.name,
                    v.unit
                );
            }
        }
    }

    #[test]
    fn guid_depends_on_interface() {
        let g4 = table(4).guid();
        assert_eq!(g4.len(), 38);
        assert_eq!(g4, table(4).guid());
        assert_ne!(g4, table(2).guid());
    }

    #[test]
    fn find_checks_the_type() {
        let t = table(WHEELS);
        let x = t.by_name("wheel[1].x").map(|v| v.vr);
        assert_eq!(x, Some(100));
        assert!(t.find(100, Kind::Real).is_some());
        assert!(t.find(100, Kind::Integer).is_none());
        assert!(t.find(99, Kind::Real).is_none());
    }
}
