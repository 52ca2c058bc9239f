//! The Real inputs of an instance and their first time derivatives, owned
//! by the instance for every model.
//!
//! Within a communication step from t, an input is u(t + tau) = u(t) +
//! u' tau, with u' set by fmi2SetRealInputDerivatives (else 0). After a
//! successful step the inputs take their end values and the derivatives are
//! cleared, so a master that sets nothing new continues without a jump.

use crate::variables::{Causality, Kind, Start, VariableTable};

/// Input values and derivatives, indexed by input slot (the inputs in the
/// order of the variable table, see [`VariableTable::input_slot`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Inputs {
    values: Vec<f64>,
    derivatives: Vec<f64>,
}

impl Inputs {
    /// The inputs of `table` at their start values, derivatives 0.
    pub fn new<B>(table: &VariableTable<B>) -> Self {
        let values: Vec<f64> = table
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Input && v.kind == Kind::Real)
            .map(|v| match v.start {
                Some(Start::Real(s)) => s,
                _ => 0.0,
            })
            .collect();
        let n = values.len();
        Self {
            values,
            derivatives: vec![0.0; n],
        }
    }

    /// Inputs with these values and derivatives (a restored state); `None`
    /// when the lengths differ.
    pub fn from_parts(values: Vec<f64>, derivatives: Vec<f64>) -> Option<Self> {
        (values.len() == derivatives.len()).then_some(Self {
            values,
            derivatives,
        })
    }

    /// Current values, in the inputs' units.
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// Current derivatives, in the inputs' units per s.
    pub fn derivatives(&self) -> &[f64] {
        &self.derivatives
    }

    /// Sets the value of input `slot`.
    pub fn set(&mut self, slot: usize, value: f64) {
        self.values[slot] = value;
    }

    /// Sets the derivative of input `slot`, unit of the input per s.
    pub fn set_derivative(&mut self, slot: usize, value: f64) {
        self.derivatives[slot] = value;
    }

    /// Input `slot` `tau` s after the start of the step.
    pub fn value_at(&self, slot: usize, tau: f64) -> f64 {
        self.values[slot] + self.derivatives[slot] * tau
    }

    /// After a successful step of `h` s: end values, derivatives cleared.
    pub fn advance(&mut self, h: f64) {
        for (u, du) in self.values.iter_mut().zip(self.derivatives.iter_mut()) {
            *u += *du * h;
            *du = 0.0;
        }
    }
}
