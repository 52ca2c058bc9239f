//! Saved FMU states (fmi2GetFMUstate) and their self-contained byte form
//! (fmi2SerializeFMUstate).
//!
//! Layout, little endian:
//! magic `b"TSFMUST\0"` | format version u32 | wheel count u32 |
//! interface fingerprint u64 | payload | FNV-1a-64 of everything before, u64.
//! Payload: phase u8, start time, time, last successful time (f64);
//! Real, Integer, Boolean parameter values, each as count u32 + values in
//! the order of the parameter tables; the four input vectors and the output
//! vector as count u32 + f64s; model flag u8 and, if set, model time f64 and
//! displacement, velocity, acceleration as count u64 + f64s.
//! Every count is checked against the bytes left before anything is
//! allocated, so garbage is rejected with a message and never crashes.

use super::hash::fnv1a;
use super::instance::{Inputs, Outputs};
use super::state_machine::State;
use crate::model::{SectionResponse, TrackState};
use crate::params::{TrackParams, BOOLEAN_PARAMETERS, INTEGER_PARAMETERS, REAL_PARAMETERS};

const MAGIC: &[u8; 8] = b"TSFMUST\0";
/// Format version; bump on any layout change.
pub const FORMAT_VERSION: u32 = 1;
const HEADER: usize = 8 + 4 + 4 + 8;
const SECTION_VALUES: usize = 9;

/// Everything needed to put an instance back where it was.
#[derive(Debug, Clone, PartialEq)]
pub struct SavedState {
    /// Wheel count of the instance the state came from.
    pub wheels: usize,
    /// Interface fingerprint of the instance the state came from.
    pub fingerprint: u64,
    /// State-machine state when saved.
    pub phase: State,
    /// Parameter values.
    pub params: TrackParams,
    /// Wheel inputs and derivatives.
    pub inputs: Inputs,
    /// Output cache.
    pub outputs: Outputs,
    /// Start time, s.
    pub start_time: f64,
    /// Communication time, s.
    pub time: f64,
    /// Last successful time, s.
    pub last_successful_time: f64,
    /// The model's dynamic state, once the model is built.
    pub model: Option<TrackState>,
}

fn phase_code(s: State) -> u8 {
    State::ALL.iter().position(|&p| p == s).unwrap_or(0) as u8
}

struct Writer(Vec<u8>);

impl Writer {
    fn u8(&mut self, v: u8) {
        self.0.push(v);
    }
    fn u32(&mut self, v: u32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn f64(&mut self, v: f64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn reals(&mut self, v: &[f64]) {
        self.u32(v.len() as u32);
        v.iter().for_each(|&x| self.f64(x));
    }
    fn long_reals(&mut self, v: &[f64]) {
        self.u64(v.len() as u64);
        v.iter().for_each(|&x| self.f64(x));
    }
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], String> {
        if self.bytes.len() - self.at < n {
            return Err(format!(
                "truncated at byte {} while reading {what}",
                self.at
            ));
        }
        let s = &self.bytes[self.at..self.at + n];
        self.at += n;
        Ok(s)
    }
    fn array<const N: usize>(&mut self, what: &str) -> Result<[u8; N], String> {
        let mut a = [0; N];
        a.copy_from_slice(self.take(N, what)?);
        Ok(a)
    }
    fn u8(&mut self, what: &str) -> Result<u8, String> {
        Ok(self.array::<1>(what)?[0])
    }
    fn u32(&mut self, what: &str) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.array(what)?))
    }
    fn u64(&mut self, what: &str) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.array(what)?))
    }
    fn f64(&mut self, what: &str) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.array(what)?))
    }
    fn count(&mut self, n: u64, item: usize, what: &str) -> Result<usize, String> {
        let left = (self.bytes.len() - self.at) as u64;
        if n.saturating_mul(item as u64) > left {
            return Err(format!(
                "{what}: {n} values announced, only {left} bytes left"
            ));
        }
        Ok(n as usize)
    }
    fn reals_n(&mut self, n: usize, what: &str) -> Result<Vec<f64>, String> {
        (0..n).map(|_| self.f64(what)).collect()
    }
    fn reals(&mut self, what: &str) -> Result<Vec<f64>, String> {
        let n = self.u32(what)?;
        let n = self.count(u64::from(n), 8, what)?;
        self.reals_n(n, what)
    }
    fn long_reals(&mut self, what: &str) -> Result<Vec<f64>, String> {
        let n = self.u64(what)?;
        let n = self.count(n, 8, what)?;
        self.reals_n(n, what)
    }
    fn expect_len(&mut self, what: &str, expected: usize) -> Result<(), String> {
        let n = self.u32(what)? as usize;
        if n != expected {
            return Err(format!("{what}: {n} values where this FMU has {expected}"));
        }
        Ok(())
    }
}

impl SavedState {
    /// The serialized bytes.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut w = Writer(Vec::new());
        w.0.extend_from_slice(MAGIC);
        w.u32(FORMAT_VERSION);
        w.u32(self.wheels as u32);
        w.u64(self.fingerprint);
        w.u8(phase_code(self.phase));
        w.f64(self.start_time);
        w.f64(self.time);
        w.f64(self.last_successful_time);
        let reals: Vec<f64> = REAL_PARAMETERS
            .iter()
            .map(|p| (p.get)(&self.params))
            .collect();
        w.reals(&reals);
        w.u32(INTEGER_PARAMETERS.len() as u32);
        INTEGER_PARAMETERS
            .iter()
            .for_each(|p| w.u32((p.get)(&self.params) as u32));
        w.u32(BOOLEAN_PARAMETERS.len() as u32);
        BOOLEAN_PARAMETERS
            .iter()
            .for_each(|p| w.u8(u8::from((p.get)(&self.params))));
        let i = &self.inputs;
        for v in [&i.x, &i.force, &i.dx, &i.dforce] {
            w.reals(v);
        }
        let o = &self.outputs;
        let s = &o.section;
        let mut out = [o.z.as_slice(), &o.v, &o.eta].concat();
        out.extend([
            s.rail_z,
            s.slab_z,
            s.slab_a,
            s.base_z,
            s.base_a,
            s.subgrade_z,
            s.subgrade_v,
            s.subgrade_a,
            s.contact_p,
        ]);
        w.reals(&out);
        match &self.model {
            None => w.u8(0),
            Some(m) => {
                w.u8(1);
                w.f64(m.time);
                w.long_reals(&m.displacement);
                w.long_reals(&m.velocity);
                w.long_reals(&m.acceleration);
            }
        }
        let checksum = fnv1a(&w.0);
        w.u64(checksum);
        w.0
    }

    /// Parses serialized bytes made by an FMU with `wheels` wheels and
    /// interface `fingerprint`; any mismatch or damage is an error.
    pub fn from_bytes(bytes: &[u8], wheels: usize, fingerprint: u64) -> Result<Self, String> {
        if bytes.len() < HEADER + 8 {
            return Err(format!(
                "{} bytes is too short for a serialized state",
                bytes.len()
            ));
        }
        if &bytes[..8] != MAGIC {
            return Err("not a serialized TrackSubgrade state (bad magic tag)".to_owned());
        }
        let mut r = Reader { bytes, at: 8 };
        let version = r.u32("format version")?;
        if version != FORMAT_VERSION {
            return Err(format!(
                "format version {version}, this FMU reads version {FORMAT_VERSION}"
            ));
        }
        let (body, tail) = bytes.split_at(bytes.len() - 8);
        let mut sum = [0; 8];
        sum.copy_from_slice(tail);
        if fnv1a(body) != u64::from_le_bytes(sum) {
            return Err("checksum mismatch: the serialized state is damaged".to_owned());
        }
        let mut r = Reader {
            bytes: body,
            at: r.at,
        };
        let n = r.u32("wheel count")? as usize;
        if n != wheels {
            return Err(format!(
                "state of an FMU with {n} wheels, this one has {wheels}"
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
        let mut params = TrackParams::default();
        r.expect_len("Real parameters", REAL_PARAMETERS.len())?;
        for p in REAL_PARAMETERS {
            (p.set)(&mut params, r.f64(p.name)?);
        }
        r.expect_len("Integer parameters", INTEGER_PARAMETERS.len())?;
        for p in INTEGER_PARAMETERS {
            (p.set)(&mut params, r.u32(p.name)? as i32);
        }
        r.expect_len("Boolean parameters", BOOLEAN_PARAMETERS.len())?;
        for p in BOOLEAN_PARAMETERS {
            (p.set)(&mut params, r.u8(p.name)? != 0);
        }
        let mut vectors = Vec::with_capacity(4);
        for what in [
            "wheel positions",
            "wheel forces",
            "position derivatives",
            "force derivatives",
        ] {
            let v = r.reals(what)?;
            if v.len() != wheels {
                return Err(format!("{what}: {} values for {wheels} wheels", v.len()));
            }
            vectors.push(v);
        }
        let dforce = vectors.pop().unwrap_or_default();
        let dx = vectors.pop().unwrap_or_default();
        let force = vectors.pop().unwrap_or_default();
        let x = vectors.pop().unwrap_or_default();
        let out = r.reals("outputs")?;
        if out.len() != 3 * wheels + SECTION_VALUES {
            return Err(format!(
                "outputs: {} values, expected {}",
                out.len(),
                3 * wheels + SECTION_VALUES
            ));
        }
        let s = &out[3 * wheels..];
        let outputs = Outputs {
            z: out[..wheels].to_vec(),
            v: out[wheels..2 * wheels].to_vec(),
            eta: out[2 * wheels..3 * wheels].to_vec(),
            section: SectionResponse {
                rail_z: s[0],
                slab_z: s[1],
                slab_a: s[2],
                base_z: s[3],
                base_a: s[4],
                subgrade_z: s[5],
                subgrade_v: s[6],
                subgrade_a: s[7],
                contact_p: s[8],
            },
        };
        let model = match r.u8("model flag")? {
            0 => None,
            1 => Some(TrackState {
                time: r.f64("model time")?,
                displacement: r.long_reals("displacements")?,
                velocity: r.long_reals("velocities")?,
                acceleration: r.long_reals("accelerations")?,
            }),
            f => return Err(format!("model flag {f} is neither 0 nor 1")),
        };
        if r.at != body.len() {
            return Err(format!(
                "{} unexpected bytes after the state",
                body.len() - r.at
            ));
        }
        Ok(Self {
            wheels,
            fingerprint,
            phase,
            params,
            inputs: Inputs {
                x,
                force,
                dx,
                dforce,
            },
            outputs,
            start_time,
            time,
            last_successful_time,
            model,
        })
    }
}

impl super::instance::Instance {
    /// fmi2GetFMUstate.
    pub fn save(&self) -> SavedState {
        SavedState {
            wheels: self.table.wheels,
            fingerprint: self.table.fingerprint(),
            phase: self.state,
            params: self.params.clone(),
            inputs: self.inputs.clone(),
            outputs: self.outputs.clone(),
            start_time: self.start_time,
            time: self.time,
            last_successful_time: self.last_successful_time,
            model: self.model.as_ref().map(|m| m.state()),
        }
    }

    /// fmi2SetFMUstate: all or nothing. The model is rebuilt only when the
    /// saved parameters differ from those of the current model (rebuilding
    /// means refactorizing), so iterating on one step stays cheap. A state
    /// with a model resumes in stepComplete, also from the error state: that
    /// is how a master retries a failed step.
    pub fn load(&mut self, saved: &SavedState) -> Result<(), String> {
        if saved.wheels != self.table.wheels || saved.fingerprint != self.table.fingerprint() {
            return Err("the FMU state comes from an FMU with a different interface".to_owned());
        }
        let mut rebuilt = None;
        if let Some(track_state) = &saved.model {
            let reuse = self
                .model
                .as_ref()
                .is_some_and(|m| *m.params() == saved.params);
            if reuse {
                if let Some(model) = self.model.as_mut() {
                    model.restore(track_state).map_err(|e| e.to_string())?;
                }
            } else {
                let mut model = crate::model::TrackModel::new(saved.params.clone())
                    .map_err(|e| format!("the saved parameters do not build a model: {e}"))?;
                model.restore(track_state).map_err(|e| e.to_string())?;
                rebuilt = Some(model);
            }
            self.state = State::StepComplete;
        } else {
            self.model = None;
            self.state = match saved.phase {
                State::Instantiated => State::Instantiated,
                _ => State::InitializationMode,
            };
        }
        if rebuilt.is_some() {
            self.model = rebuilt;
        }
        self.params = saved.params.clone();
        self.inputs = saved.inputs.clone();
        self.outputs = saved.outputs.clone();
        self.start_time = saved.start_time;
        self.time = saved.time;
        self.last_successful_time = saved.last_successful_time;
        Ok(())
    }
}
