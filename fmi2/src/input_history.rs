//! The inputs at the last communication point, for models that extrapolate
//! an input a plain master passes without a derivative. Such a master sets
//! values only, at the start of each step: an input that moves along a
//! line (a wheel position at constant speed) or that comes one step late
//! (a force from a partner stepped at the same time) is then better taken
//! along the line through its last two values than held.

use crate::bytes::{Reader, Writer};
use crate::inputs::Inputs;

/// Input values at the end of the last step and that step's length. For an
/// input the master passes without a derivative, the end value is the value
/// it set for that step.
#[derive(Debug, Clone, PartialEq)]
pub struct InputHistory {
    /// Input values at the end of the last step, by input slot.
    pub values: Vec<f64>,
    /// Length of the last step, s.
    pub step: f64,
}

impl InputHistory {
    /// The history after a step of `h` s that ended with `values`.
    pub fn after_step(values: &[f64], h: f64) -> Self {
        Self {
            values: values.to_vec(),
            step: h,
        }
    }

    /// Makes `history` that after a step of `h` s that ended with
    /// `values`, reusing its buffer: no allocation once a step was made.
    pub fn record(history: &mut Option<Self>, values: &[f64], h: f64) {
        match history {
            Some(last) if last.values.len() == values.len() => {
                last.values.copy_from_slice(values);
                last.step = h;
            }
            _ => *history = Some(Self::after_step(values, h)),
        }
    }

    /// Input `slot` `tau` s into the step: along its derivative where the
    /// master set one, else along the line through its value of the last
    /// step (`history`) and its value now, else held.
    pub fn extrapolate(history: Option<&Self>, inputs: &Inputs, slot: usize, tau: f64) -> f64 {
        let (u, du) = (inputs.values()[slot], inputs.derivatives()[slot]);
        match history {
            _ if du != 0.0 => u + du * tau,
            Some(h) => u + (u - h.values[slot]) * tau / h.step,
            None => u,
        }
    }

    /// Appends an optional history: flag u8, then the values and the step.
    pub fn write(history: Option<&Self>, w: &mut Writer) {
        match history {
            None => w.u8(0),
            Some(h) => {
                w.u8(1);
                w.reals(&h.values);
                w.f64(h.step);
            }
        }
    }

    /// Parses what [`InputHistory::write`] wrote, for `slots` inputs; the
    /// values must be finite and the step positive.
    pub fn read(r: &mut Reader<'_>, slots: usize) -> Result<Option<Self>, String> {
        match r.u8("input history flag")? {
            0 => Ok(None),
            1 => {
                let values = r.reals("last step's inputs")?;
                let step = r.f64("last step's length")?;
                if values.len() != slots {
                    return Err(format!(
                        "last step's inputs: {} values for {slots} inputs",
                        values.len()
                    ));
                }
                if values.iter().any(|v| !v.is_finite()) || !(step > 0.0 && step.is_finite()) {
                    return Err(format!(
                        "last step: inputs {values:?} and length {step} s must be finite, the length positive"
                    ));
                }
                Ok(Some(Self { values, step }))
            }
            f => Err(format!("input history flag {f} is neither 0 nor 1")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bytes::Reader;

    fn inputs(values: &[f64], derivatives: &[f64]) -> Inputs {
        Inputs::from_parts(values.to_vec(), derivatives.to_vec()).expect("same lengths")
    }

    #[test]
    fn a_derivative_wins_then_the_line_then_the_value() {
        let now = inputs(&[2.0, 5.0], &[0.0, 10.0]);
        let last = InputHistory::after_step(&[1.0, 0.0], 0.5);
        // Slot 0 has no derivative: the line through 1 and 2 over 0.5 s.
        assert_eq!(InputHistory::extrapolate(Some(&last), &now, 0, 0.25), 2.5);
        assert_eq!(InputHistory::extrapolate(Some(&last), &now, 1, 0.25), 7.5);
        assert_eq!(InputHistory::extrapolate(None, &now, 0, 0.25), 2.0);
    }

    #[test]
    fn recording_replaces_the_last_step() {
        let mut history = None;
        InputHistory::record(&mut history, &[1.0, 2.0], 1e-4);
        InputHistory::record(&mut history, &[3.0, 4.0], 2e-4);
        assert_eq!(history, Some(InputHistory::after_step(&[3.0, 4.0], 2e-4)));
    }

    #[test]
    fn bytes_round_trip_and_bad_ones_are_refused() {
        let last = InputHistory::after_step(&[1.0, -3.0], 1e-4);
        for history in [None, Some(&last)] {
            let mut w = Writer(Vec::new());
            InputHistory::write(history, &mut w);
            let mut r = Reader::new(&w.0, 0);
            assert_eq!(
                InputHistory::read(&mut r, 2).expect("read").as_ref(),
                history
            );
        }
        let mut w = Writer(Vec::new());
        InputHistory::write(
            Some(&InputHistory::after_step(&[f64::NAN, 0.0], 1e-4)),
            &mut w,
        );
        assert!(InputHistory::read(&mut Reader::new(&w.0, 0), 2).is_err());
        assert!(InputHistory::read(&mut Reader::new(&w.0, 0), 3).is_err());
    }
}
