//! A minimal model for the layer's own tests: one input u, one output y
//! that integrates it (dy/dt = u), one parameter `dt`. It shows what a model
//! of the layer needs and nothing else.

use crate::bytes::{Reader, Writer};
use crate::error::ModelFailure;
use crate::inputs::Inputs;
use crate::model::Fmu2Model;
use crate::variables::{
    parameter, unit, Causality, Initial, Kind, Start, Unit, Variability, Variable, VariableTable,
};

/// What a variable of the counter is bound to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Binding {
    /// The input u.
    U,
    /// The output y.
    Y,
    /// The parameter dt.
    Dt,
}

/// The integrator y' = u.
#[derive(Debug, Clone, PartialEq)]
pub struct Counter {
    dt: f64,
    y: f64,
    built: bool,
}

const UNITS: &[Unit] = &[unit("1", 0, 0, 0), unit("s", 0, 0, 1)];

fn real(name: &str, vr: u32, causality: Causality, binding: Binding) -> Variable<Binding> {
    Variable {
        name: name.to_owned(),
        vr,
        kind: Kind::Real,
        causality,
        variability: Variability::Continuous,
        initial: if causality == Causality::Input {
            Initial::Unspecified
        } else {
            Initial::Calculated
        },
        unit: "1",
        description: name.to_owned(),
        start: (causality == Causality::Input).then_some(Start::Real(0.0)),
        binding,
    }
}

impl Fmu2Model for Counter {
    type Binding = Binding;
    type Snapshot = Counter;
    type Checkpoint = f64;

    const MODEL_IDENTIFIER: &'static str = "Counter";
    const STATE_MAGIC: &'static [u8; 8] = b"COUNTER\0";

    fn table() -> VariableTable<Binding> {
        VariableTable::from_variables(
            "Counter",
            UNITS,
            vec![
                real("u", 1, Causality::Input, Binding::U),
                real("y", 2, Causality::Output, Binding::Y),
                parameter(
                    "dt",
                    3,
                    Kind::Real,
                    "s",
                    "step",
                    Start::Real(0.1),
                    Binding::Dt,
                ),
            ],
        )
    }

    fn new(_table: &VariableTable<Binding>) -> Self {
        Self {
            dt: 0.1,
            y: 0.0,
            built: false,
        }
    }

    fn get_real(&mut self, binding: Binding) -> Option<f64> {
        match binding {
            Binding::Y => Some(self.y),
            Binding::Dt => Some(self.dt),
            Binding::U => None,
        }
    }

    fn get_integer(&self, _binding: Binding) -> Option<i32> {
        None
    }

    fn get_boolean(&self, _binding: Binding) -> Option<bool> {
        None
    }

    fn set_real(&mut self, binding: Binding, value: f64) {
        if binding == Binding::Dt {
            self.dt = value;
        }
    }

    fn set_integer(&mut self, _binding: Binding, _value: i32) {}

    fn set_boolean(&mut self, _binding: Binding, _value: bool) {}

    fn dt(&self) -> f64 {
        self.dt
    }

    fn max_substeps(&self) -> u64 {
        1000
    }

    fn initial_outputs(&mut self, _inputs: &[f64]) -> Result<(), ModelFailure> {
        Ok(())
    }

    fn build(&mut self, _start_time: f64, _inputs: &[f64]) -> Result<String, ModelFailure> {
        if self.dt.is_nan() || self.dt <= 0.0 {
            return Err(ModelFailure::Invalid(format!(
                "dt = {} is not positive",
                self.dt
            )));
        }
        self.built = true;
        Ok("built".to_owned())
    }

    fn checkpoint(&self) -> Option<f64> {
        self.built.then_some(self.y)
    }

    fn rollback(&mut self, checkpoint: &f64) -> Result<(), ModelFailure> {
        self.y = *checkpoint;
        Ok(())
    }

    fn substep(&mut self, inputs: &Inputs, tau: f64, h: f64) -> Result<(), ModelFailure> {
        self.y += inputs.value_at(0, tau) * h;
        if self.y.abs() > 1e6 {
            return Err(ModelFailure::Diverged(format!("y = {} beyond 1e6", self.y)));
        }
        Ok(())
    }

    fn finish_step(&mut self, _inputs: &[f64], _h: f64, _substeps: u64) -> Option<String> {
        None
    }

    fn snapshot(&self) -> Counter {
        self.clone()
    }

    fn snapshot_has_model(snapshot: &Counter) -> bool {
        snapshot.built
    }

    fn restore(&mut self, snapshot: &Counter) -> Result<(), ModelFailure> {
        *self = snapshot.clone();
        Ok(())
    }

    fn write_snapshot(snapshot: &Counter, w: &mut Writer) {
        w.f64(snapshot.dt);
        w.f64(snapshot.y);
        w.u8(u8::from(snapshot.built));
    }

    fn read_snapshot(
        r: &mut Reader<'_>,
        _table: &VariableTable<Binding>,
    ) -> Result<Counter, String> {
        Ok(Counter {
            dt: r.f64("dt")?,
            y: r.f64("y")?,
            built: r.u8("built")? != 0,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::CallError;
    use crate::instance::Instance;
    use crate::logger::Logger;
    use crate::state_machine::State;
    use crate::types::fmi2CallbackFunctions;

    fn instance() -> Instance<Counter> {
        let callbacks = fmi2CallbackFunctions::silent();
        let mut inst = Instance::new(Logger::new(callbacks, "t", false), None);
        inst.state = State::InitializationMode;
        inst.exit_initialization().unwrap();
        inst
    }

    #[test]
    fn inputs_vary_linearly_within_a_step_and_hold_their_end_value() {
        let mut inst = instance();
        inst.set_reals(&[1], &[1.0]).unwrap();
        inst.set_input_derivatives(&[1], &[1], &[2.0]).unwrap();
        // 10 substeps of 0.1 s; u = 1 + 2 tau at their ends.
        inst.do_step(0.0, 1.0).unwrap();
        let expected: f64 = (1..=10).map(|k| (1.0 + 2.0 * 0.1 * k as f64) * 0.1).sum();
        assert!((inst.get_real(2).unwrap() - expected).abs() < 1e-12);
        assert_eq!(inst.get_real(1).unwrap(), 3.0);
        inst.do_step(1.0, 1.0).unwrap();
        assert!((inst.get_real(2).unwrap() - expected - 3.0).abs() < 1e-12);
    }

    #[test]
    fn a_diverged_step_is_discarded_and_rolled_back() {
        let mut inst = instance();
        inst.set_reals(&[1], &[1e8]).unwrap();
        let e = inst.do_step(0.0, 0.1).unwrap_err();
        assert!(matches!(e, CallError::Discarded(_)), "{e:?}");
        assert_eq!(inst.get_real(2).unwrap(), 0.0);
    }

    #[test]
    fn a_saved_state_round_trips_through_bytes() {
        let mut inst = instance();
        inst.set_reals(&[1], &[0.5]).unwrap();
        inst.do_step(0.0, 0.3).unwrap();
        let saved = inst.save();
        let bytes = saved.to_bytes();
        let back =
            crate::serialize::SavedState::<Counter>::from_bytes(&bytes, &inst.table).unwrap();
        assert_eq!(back, saved);
        let mut damaged = bytes.clone();
        damaged[30] ^= 1;
        assert!(
            crate::serialize::SavedState::<Counter>::from_bytes(&damaged, &inst.table).is_err()
        );
    }
}
