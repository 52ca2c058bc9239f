//! The variable table of an FMU, generic over what a variable is bound to
//! in its model. Get/Set dispatch in the instance and the generated
//! modelDescription.xml both read it, so the two cannot disagree.

use super::arrays::{arrays_of, ArrayVariable};
use super::hash::Fnv1a;

/// FMI base type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// fmi2Real.
    Real,
    /// fmi2Integer.
    Integer,
    /// fmi2Boolean.
    Boolean,
    /// fmi2String.
    String,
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
    /// String start.
    String(&'static str),
}

/// One FMU variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable<B> {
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
    /// Unit name (one of the table's units); empty for Integer and Boolean.
    pub unit: &'static str,
    /// Meaning.
    pub description: String,
    /// Start value (parameters and inputs).
    pub start: Option<Start>,
    /// What the variable reads or writes.
    pub binding: B,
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

/// A unit from its name and exponents of kg, m, s.
pub const fn unit(name: &'static str, kg: i32, m: i32, s: i32) -> Unit {
    Unit { name, kg, m, s }
}

/// A fixed parameter with an exact start value.
#[allow(clippy::too_many_arguments)]
pub fn parameter<B>(
    name: &str,
    vr: usize,
    kind: Kind,
    unit: &'static str,
    description: &str,
    start: Start,
    binding: B,
) -> Variable<B> {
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

/// The variables of an FMU, sorted by value reference (the XML order).
#[derive(Debug, Clone)]
pub struct VariableTable<B> {
    /// `modelIdentifier` of the FMU.
    pub model: &'static str,
    /// The units the variables use, declared in UnitDefinitions.
    pub units: &'static [Unit],
    /// All variables, in value-reference order.
    pub variables: Vec<Variable<B>>,
    /// Per variable, its input slot (Real inputs only).
    input_slots: Vec<Option<usize>>,
    /// Whether fmi2GetDirectionalDerivative gives derivatives
    /// (`providesDirectionalDerivative`), see
    /// [`crate::model::Fmu2Model::partial_derivative`].
    pub provides_directional_derivative: bool,
    /// The Real output, if any, that gives the instance's current time, s:
    /// the time its other outputs hold for, answered by the instance.
    pub time_output: Option<u32>,
    /// The arrays FMI 3.0 declares over the scalars (see
    /// [`crate::arrays`]).
    pub arrays: Vec<ArrayVariable>,
}

impl<B> VariableTable<B> {
    /// A table of `variables` (sorted here by value reference).
    pub fn from_variables(
        model: &'static str,
        units: &'static [Unit],
        mut variables: Vec<Variable<B>>,
    ) -> Self {
        variables.sort_by_key(|v| v.vr);
        let mut next = 0;
        let input_slots = variables
            .iter()
            .map(|v| {
                let input = v.causality == Causality::Input && v.kind == Kind::Real;
                input.then(|| {
                    next += 1;
                    next - 1
                })
            })
            .collect();
        Self {
            model,
            units,
            arrays: arrays_of(&variables),
            variables,
            input_slots,
            provides_directional_derivative: false,
            time_output: None,
        }
    }

    /// The table of an FMU that provides directional derivatives.
    pub fn with_directional_derivatives(mut self) -> Self {
        self.provides_directional_derivative = true;
        self
    }

    /// The table of an FMU whose Real output `vr` gives its current time.
    pub fn with_time_output(mut self, vr: u32) -> Self {
        self.time_output = Some(vr);
        self
    }

    /// The variable with value reference `vr` and base type `kind`.
    pub fn find(&self, vr: u32, kind: Kind) -> Option<&Variable<B>> {
        let k = self.variables.binary_search_by_key(&vr, |v| v.vr).ok()?;
        let v = &self.variables[k];
        (v.kind == kind).then_some(v)
    }

    /// The input slot of `vr`: its index among the inputs in table order,
    /// where [`crate::inputs::Inputs`] keeps its value; `None` for anything
    /// but a Real input.
    pub fn input_slot(&self, vr: u32) -> Option<usize> {
        let k = self.variables.binary_search_by_key(&vr, |v| v.vr).ok()?;
        self.input_slots[k]
    }

    /// The variable called `name`.
    pub fn by_name(&self, name: &str) -> Option<&Variable<B>> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// Fingerprint of everything a host relies on (names, references,
    /// types, causalities, variabilities, units, start values): changes
    /// whenever the interface does, so it underlies the GUID and tags
    /// serialized states.
    pub fn fingerprint(&self) -> u64 {
        let mut h = Fnv1a::default();
        h.write_str(self.model);
        if self.provides_directional_derivative {
            h.write_str("providesDirectionalDerivative");
        }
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
