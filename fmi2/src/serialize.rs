//! Saved FMU states (fmi2GetFMUstate) and their self-contained byte form
//! (fmi2SerializeFMUstate), generic over the model.
//!
//! Layout, little endian:
//! magic (8 bytes, per model) | format version u32 | input count n u32 |
//! interface fingerprint u64 | phase u8 | start time, time, last successful
//! time (f64) | model payload | n input values, n input derivatives (f64) |
//! FNV-1a-64 of everything before, u64. The model writes and reads its
//! payload itself.
//! Every count is checked against the bytes left before anything is
//! allocated, so garbage is rejected with a message and never crashes.

use super::bytes::{Reader, Writer};
use super::error::CallError;
use super::hash::fnv1a;
use super::inputs::Inputs;
use super::instance::Instance;
use super::model::Fmu2Model;
use super::state_machine::State;
use super::variables::VariableTable;

/// Format version; bump on any layout change.
pub const FORMAT_VERSION: u32 = 11;
const HEADER: usize = 8 + 4 + 4 + 8;
/// Where the state machine's phase, one byte, sits in the bytes: right
/// after the header (magic, version, input count, fingerprint).
pub const PHASE_OFFSET: usize = HEADER;

/// Bytes of the checksum that ends the serialized state.
const CHECKSUM: usize = 8;

/// The serialized state `bytes` without the state machine's phase and the
/// checksum: what two states share when they differ in the phase alone (an
/// instance after a discarded step and one that did not take it).
pub fn without_phase_and_checksum(bytes: &[u8]) -> Vec<u8> {
    let body = &bytes[..bytes.len().saturating_sub(CHECKSUM)];
    let mut kept = body.to_vec();
    if kept.len() > PHASE_OFFSET {
        kept.remove(PHASE_OFFSET);
    }
    kept
}

/// Everything needed to put an instance back where it was.
#[derive(Debug, Clone, PartialEq)]
pub struct SavedState<M: Fmu2Model> {
    /// Interface fingerprint of the instance the state came from.
    pub fingerprint: u64,
    /// State-machine state when saved.
    pub phase: State,
    /// Start time, s.
    pub start_time: f64,
    /// Communication time, s.
    pub time: f64,
    /// Last successful time, s.
    pub last_successful_time: f64,
    /// Inputs and their derivatives.
    pub inputs: Inputs,
    /// Parameters, outputs and dynamic state of the model.
    pub model: M::Snapshot,
}

fn phase_code(s: State) -> u8 {
    State::ALL.iter().position(|&p| p == s).unwrap_or(0) as u8
}

impl<M: Fmu2Model> SavedState<M> {
    /// The serialized bytes.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut w = Writer(Vec::new());
        w.0.extend_from_slice(M::STATE_MAGIC);
        w.u32(FORMAT_VERSION);
        w.u32(self.inputs.values().len() as u32);
        w.u64(self.fingerprint);
        w.u8(phase_code(self.phase));
        w.f64(self.start_time);
        w.f64(self.time);
        w.f64(self.last_successful_time);
        M::write_snapshot(&self.model, &mut w);
        self.inputs.values().iter().for_each(|&u| w.f64(u));
        self.inputs.derivatives().iter().for_each(|&du| w.f64(du));
        let checksum = fnv1a(&w.0);
        w.u64(checksum);
        w.0
    }

    /// Parses serialized bytes made by an FMU with `table`'s interface; any
    /// mismatch or damage is an error.
    pub fn from_bytes(bytes: &[u8], table: &VariableTable<M::Binding>) -> Result<Self, String> {
        let fingerprint = table.fingerprint();
        if bytes.len() < HEADER + 8 {
            return Err(format!(
                "{} bytes is too short for a serialized state",
                bytes.len()
            ));
        }
        if &bytes[..8] != M::STATE_MAGIC {
            return Err(format!(
                "not a serialized {} state (bad magic tag)",
                M::MODEL_IDENTIFIER
            ));
        }
        let mut r = Reader::new(bytes, 8);
        let version = r.u32("format version")?;
        if version != FORMAT_VERSION {
            return Err(format!(
                "format version {version}, this FMU reads version {FORMAT_VERSION}"
            ));
        }
        let (body, tail) = bytes.split_at(bytes.len() - CHECKSUM);
        let mut sum = [0; CHECKSUM];
        sum.copy_from_slice(tail);
        if fnv1a(body) != u64::from_le_bytes(sum) {
            return Err("checksum mismatch: the serialized state is damaged".to_owned());
        }
        let mut r = Reader::new(body, r.position());
        let expected = Inputs::new(table).values().len();
        let n = r.u32("input count")? as usize;
        if n != expected {
            return Err(format!(
                "state of an FMU with {n} inputs, this one has {expected}"
            ));
        }
        if r.u64("fingerprint")? != fingerprint {
            return Err(
                "state of an FMU with a different interface (fingerprint mismatch)".to_owned(),
            );
        }
        let code = r.u8("phase")? as usize;
        let phase = *State::ALL
            .get(code)
            .ok_or_else(|| format!("unknown phase code {code}"))?;
        let start_time = r.f64("start time")?;
        let time = r.f64("time")?;
        let last_successful_time = r.f64("last successful time")?;
        for (name, t) in [
            ("start time", start_time),
            ("time", time),
            ("last successful time", last_successful_time),
        ] {
            if !t.is_finite() {
                return Err(format!("{name} = {t} in the state is not finite"));
            }
        }
        let model = M::read_snapshot(&mut r, table)?;
        let values = r.reals_n(n, "input values")?;
        let derivatives = r.reals_n(n, "input derivatives")?;
        for (what, v) in [
            ("input values", &values),
            ("input derivatives", &derivatives),
        ] {
            if let Some(bad) = v.iter().find(|x| !x.is_finite()) {
                return Err(format!("{what}: {bad} is not finite"));
            }
        }
        let inputs = Inputs::from_parts(values, derivatives)
            .ok_or("input values and derivatives differ in length")?;
        if r.position() != body.len() {
            return Err(format!(
                "{} unexpected bytes after the state",
                body.len() - r.position()
            ));
        }
        Ok(Self {
            fingerprint,
            phase,
            start_time,
            time,
            last_successful_time,
            inputs,
            model,
        })
    }
}

impl<M: Fmu2Model> Instance<M> {
    /// fmi2GetFMUstate.
    pub fn save(&self) -> SavedState<M> {
        SavedState {
            fingerprint: self.table.fingerprint(),
            phase: self.state,
            start_time: self.start_time,
            time: self.time,
            last_successful_time: self.last_successful_time,
            inputs: self.inputs.clone(),
            model: self.fmu.snapshot(),
        }
    }

    /// fmi2SetFMUstate: all or nothing. A state with a built model resumes
    /// in stepComplete, also from the error state: that is how a master
    /// retries a failed step.
    pub fn load(&mut self, saved: &SavedState<M>) -> Result<(), CallError> {
        if saved.fingerprint != self.table.fingerprint() {
            return Err("the FMU state comes from an FMU with a different interface".into());
        }
        self.fmu
            .restore(&saved.model)
            .map_err(|e| CallError::Refused(e.message().to_owned()))?;
        self.inputs = saved.inputs.clone();
        self.state = if M::snapshot_has_model(&saved.model) {
            State::StepComplete
        } else {
            match saved.phase {
                State::Instantiated => State::Instantiated,
                _ => State::InitializationMode,
            }
        };
        self.start_time = saved.start_time;
        self.time = saved.time;
        self.last_successful_time = saved.last_successful_time;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Of 40 numbered bytes, the phase's (at 24) and the last eight go.
    #[test]
    fn the_phase_and_the_checksum_are_left_out() {
        let bytes: Vec<u8> = (0..40).collect();
        let kept = without_phase_and_checksum(&bytes);
        let expected: Vec<u8> = (0..32).filter(|&b| b != PHASE_OFFSET as u8).collect();
        assert_eq!(kept, expected);
    }
}
