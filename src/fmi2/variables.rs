//! The one table of FMU variables. Get/Set dispatch in the instance and the
//! generated modelDescription.xml both read it, so the two cannot disagree.
//!
//! Value references are laid out so that they stay stable when the wheel
//! count or the parameter list changes length:
//! monitoring outputs 1..=9; wheel i (1-based) at 100 + 10 (i - 1) + k with
//! k = 0 x, 1 F, 2 z, 3 v, 4 eta; Real parameters 1000 + table index,
//! Integer parameters 2000 + index, Boolean parameters 3000 + index.
//! The table is sorted by value reference, the order of the XML.

use super::hash::Fnv1a;
use crate::model::SectionResponse;
use crate::params::{TrackParams, BOOLEAN_PARAMETERS, INTEGER_PARAMETERS, REAL_PARAMETERS};

/// Wheel count N of this build (cargo features `wheels-2`, `wheels-4`
/// (default), `wheels-6`, `wheels-8`; a non-default choice wins over the
/// default one so that `--features wheels-6` alone also works).
pub const WHEELS: usize = if cfg!(feature = "wheels-8") {
    8
} else if cfg!(feature = "wheels-6") {
    6
} else if cfg!(feature = "wheels-2") {
    2
} else {
    4
};

/// Wheel counts for which an FMU can be built.
pub const SUPPORTED_WHEELS: [usize; 4] = [2, 4, 6, 8];

/// FMI base type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// fmi2Real.
    Real,
    /// fmi2Integer.
    Integer,
    /// fmi2Boolean.
    Boolean,
}

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set before the end of initialization.
    Parameter,
    /// Set by the master.
    Input,
    /// Computed by the FMU.
    Output,
}

/// FMI variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Constant after initialization.
    Fixed,
    /// Changes continuously in time.
    Continuous,
}

/// FMI `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    /// Start value is used as given.
    Exact,
    /// Computed during initialization.
    Calculated,
    /// Attribute not written (inputs, for which the standard forbids it).
    Unspecified,
}

/// A start value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    /// Real start.
    Real(f64),
    /// Integer start.
    Integer(i32),
    /// Boolean start.
    Boolean(bool),
}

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
}

/// Name, unit and description of each monitoring output, in VR order 1..=9.
const MONITORS: [(Monitor, &str, &str, &str); 9] = [
    (Monitor::RailZ, "monitor.rail.z", "m", "Rail displacement at the monitoring section (downward positive)"),
    (Monitor::SlabZ, "monitor.slab.z", "m", "Slab top displacement at the monitoring section (downward positive)"),
    (Monitor::SlabA, "monitor.slab.a", "m/s2", "Slab top acceleration at the monitoring section (downward positive)"),
    (Monitor::BaseZ, "monitor.base.z", "m", "Concrete base top displacement at the monitoring section (downward positive)"),
    (Monitor::BaseA, "monitor.base.a", "m/s2", "Concrete base top acceleration at the monitoring section (downward positive)"),
    (Monitor::SubgradeZ, "monitor.subgrade.z", "m", "Displacement of the top of the upper subgrade bed at the monitoring section (downward positive)"),
    (Monitor::SubgradeV, "monitor.subgrade.v", "m/s", "Velocity of the top of the upper subgrade bed at the monitoring section (downward positive)"),
    (Monitor::SubgradeA, "monitor.subgrade.a", "m/s2", "Acceleration of the top of the upper subgrade bed at the monitoring section (downward positive)"),
    (Monitor::ContactP, "monitor.contact.p", "Pa", "Base-subgrade contact pressure at the monitoring section (compression positive)"),
];

impl Monitor {
    /// The output's value in a section response.
    pub fn value(self, s: &SectionResponse) -> f64 {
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
    /// Index into [`BOOLEAN_PARAMETERS`].
    BooleanParameter(usize),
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
}

/// One FMU variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Structured name, public API.
    pub name: String,
    /// Value reference.
    pub vr: u32,
    /// Base type.
    pub kind: Kind,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial` attribute.
    pub initial: Initial,
    /// Unit name (see [`UNITS`]); empty for Integer and Boolean.
    pub unit: &'static str,
    /// Meaning.
    pub description: String,
    /// Start value (parameters and inputs).
    pub start: Option<Start>,
    /// What the variable reads or writes.
    pub binding: Binding,
}

/// A unit and its SI base-unit exponents.
#[derive(Debug, Clone, Copy)]
pub struct Unit {
    /// Unit name as used in `unit=` attributes.
    pub name: &'static str,
    /// Exponent of kg.
    pub kg: i32,
    /// Exponent of m.
    pub m: i32,
    /// Exponent of s.
    pub s: i32,
}

const fn unit(name: &'static str, kg: i32, m: i32, s: i32) -> Unit {
    Unit { name, kg, m, s }
}

/// Every unit a variable may use.
pub const UNITS: &[Unit] = &[
    unit("1", 0, 0, 0),
    unit("m", 0, 1, 0),
    unit("m/s", 0, 1, -1),
    unit("m/s2", 0, 1, -2),
    unit("m4", 0, 4, 0),
    unit("s", 0, 0, 1),
    unit("Hz", 0, 0, -1),
    unit("N", 1, 1, -2),
    unit("N/m", 1, 0, -2),
    unit("N.s/m", 1, 0, -1),
    unit("N/m3", 1, -2, -2),
    unit("N.s/m3", 1, -2, -1),
    unit("Pa", 1, -1, -2),
    unit("kg/m", 1, -1, 0),
    unit("kg/m3", 1, -3, 0),
];

/// Value reference of wheel `i` (0-based) quantity `k` (0 x .. 4 eta).
const fn wheel_vr(i: usize, k: usize) -> u32 {
    (100 + 10 * i + k) as u32
}

fn wheel_variables(i: usize) -> [Variable; 5] {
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
    [
        input(0, "x", "m", format!("Position of wheel {n} along the track"), Binding::WheelX(i)),
        input(1, "F", "N", format!("Wheel-rail force of wheel {n} on the rail (downward positive)"), Binding::WheelForce(i)),
        output(2, "z", "m", format!("Rail displacement under wheel {n} (downward positive)"), Binding::WheelZ(i)),
        output(3, "v", "m/s", format!("Rail velocity under wheel {n} (downward positive)"), Binding::WheelV(i)),
        output(4, "eta", "m", format!("Vertical track irregularity under wheel {n} (0 when irregularity.enabled is false)"), Binding::WheelEta(i)),
    ]
}

fn parameter(
    name: &str,
    vr: usize,
    kind: Kind,
    unit: &'static str,
    description: &str,
    start: Start,
    binding: Binding,
) -> Variable {
    Variable {
        name: name.to_owned(),
        vr: vr as u32,
        kind,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Initial::Exact,
        unit,
        description: description.to_owned(),
        start: Some(start),
        binding,
    }
}

/// The variable table of an FMU with `wheels` wheels, sorted by value
/// reference.
#[derive(Debug, Clone)]
pub struct VariableTable {
    /// The wheel count N.
    pub wheels: usize,
    /// All variables, in value-reference order.
    pub variables: Vec<Variable>,
}

impl VariableTable {
    /// Builds the table; parameter start values are the defaults of
    /// [`TrackParams`].
    pub fn new(wheels: usize) -> Self {
        let defaults = TrackParams::default();
        let mut variables: Vec<Variable> = MONITORS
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
            .collect();
        variables.extend((0..wheels).flat_map(wheel_variables));
        variables.extend(REAL_PARAMETERS.iter().enumerate().map(|(k, p)| {
            let start = Start::Real((p.get)(&defaults));
            parameter(
                p.name,
                1000 + k,
                Kind::Real,
                p.unit,
                p.description,
                start,
                Binding::RealParameter(k),
            )
        }));
        variables.extend(INTEGER_PARAMETERS.iter().enumerate().map(|(k, p)| {
            let start = Start::Integer((p.get)(&defaults));
            parameter(
                p.name,
                2000 + k,
                Kind::Integer,
                "",
                p.description,
                start,
                Binding::IntegerParameter(k),
            )
        }));
        variables.extend(BOOLEAN_PARAMETERS.iter().enumerate().map(|(k, p)| {
            let start = Start::Boolean((p.get)(&defaults));
            parameter(
                p.name,
                3000 + k,
                Kind::Boolean,
                "",
                p.description,
                start,
                Binding::BooleanParameter(k),
            )
        }));
        variables.sort_by_key(|v| v.vr);
        Self { wheels, variables }
    }

    /// The variable with value reference `vr` and base type `kind`.
    pub fn find(&self, vr: u32, kind: Kind) -> Option<&Variable> {
        let k = self.variables.binary_search_by_key(&vr, |v| v.vr).ok()?;
        let v = &self.variables[k];
        (v.kind == kind).then_some(v)
    }

    /// The variable called `name`.
    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// Fingerprint of everything a host relies on (names, references,
    /// types, causalities, variabilities, units, start values): changes
    /// whenever the interface does, so it underlies the GUID and tags
    /// serialized states.
    pub fn fingerprint(&self) -> u64 {
        let mut h = Fnv1a::default();
        h.write_str("TrackSubgrade");
        h.write(&(self.wheels as u64).to_le_bytes());
        for v in &self.variables {
            h.write_str(&v.name);
            h.write(&v.vr.to_le_bytes());
            h.write_str(&format!(
                "{:?}{:?}{:?}{:?}",
                v.kind, v.causality, v.variability, v.initial
            ));
            h.write_str(v.unit);
            h.write_str(&format!("{:?}", v.start));
        }
        h.finish()
    }

    /// The GUID of the FMU, `{8-4-4-4-12}` hex, derived from
    /// [`Self::fingerprint`] so that an interface change cannot keep an old
    /// GUID by oversight.
    pub fn guid(&self) -> String {
        let a = self.fingerprint();
        let mut h = Fnv1a::default();
        h.write(&a.to_le_bytes());
        h.write_str("guid");
        let b = h.finish();
        format!(
            "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
            a >> 32,
            (a >> 16) & 0xffff,
            a & 0xffff,
            b >> 48,
            b & 0xffff_ffff_ffff
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn references_and_names_are_unique_and_sorted() {
        for wheels in SUPPORTED_WHEELS {
            let t = VariableTable::new(wheels);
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
        let t = VariableTable::new(8);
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
        let g4 = VariableTable::new(4).guid();
        assert_eq!(g4.len(), 38);
        assert_eq!(g4, VariableTable::new(4).guid());
        assert_ne!(g4, VariableTable::new(2).guid());
    }

    #[test]
    fn find_checks_the_type() {
        let t = VariableTable::new(WHEELS);
        let x = t.by_name("wheel[1].x").map(|v| v.vr);
        assert_eq!(x, Some(100));
        assert!(t.find(100, Kind::Real).is_some());
        assert!(t.find(100, Kind::Integer).is_none());
        assert!(t.find(99, Kind::Real).is_none());
    }
}
