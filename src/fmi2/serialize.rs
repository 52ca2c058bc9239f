//! Saved FMU states (fmi2GetFMUstate) and their self-contained byte form
//! (fmi2SerializeFMUstate), generic over the model.
//!
//! Layout, little endian:
//! magic (8 bytes, per model) | format version u32 | wheel count u32 |
//! interface fingerprint u64 | phase u8 | start time, time, last
//! successful time (f64) | model payload | FNV-1a-64 of everything before,
//! u64. The model writes and reads its payload itself (see
//! `track::snapshot`, `vehicle::snapshot`).
//! Every count is checked against the bytes left before anything is
//! allocated, so garbage is rejected with a message and never crashes.

use super::hash::fnv1a;
use super::instance::Instance;
use super::model::Fmu2Model;
use super::state_machine::State;
use super::track::TrackFmu;
use super::variables::VariableTable;

/// Format version; bump on any layout change.
pub const FORMAT_VERSION: u32 = 2;
const HEADER: usize = 8 + 4 + 4 + 8;

/// Everything needed to put an instance back where it was.
#[derive(Debug, Clone, PartialEq)]
pub struct SavedState<M: Fmu2Model = TrackFmu> {
    /// Wheel count of the instance the state came from.
    pub wheels: usize,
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
    /// Parameters, inputs, outputs and dynamic state of the model.
    pub model: M::Snapshot,
}

fn phase_code(s: State) -> u8 {
    State::ALL.iter().position(|&p| p == s).unwrap_or(0) as u8
}

/// Appends little-endian values to a byte buffer.
pub struct Writer(pub Vec<u8>);

impl Writer {
    /// A byte.
    pub fn u8(&mut self, v: u8) {
        self.0.push(v);
    }
    /// A u32.
    pub fn u32(&mut self, v: u32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    /// A u64.
    pub fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    /// An f64.
    pub fn f64(&mut self, v: f64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    /// A u32 count and that many f64s.
    pub fn reals(&mut self, v: &[f64]) {
        self.u32(v.len() as u32);
        v.iter().for_each(|&x| self.f64(x));
    }
    /// A u64 count and that many f64s.
    pub fn long_reals(&mut self, v: &[f64]) {
        self.u64(v.len() as u64);
        v.iter().for_each(|&x| self.f64(x));
    }
}

/// Reads little-endian values, every read checked against the bytes left.
pub struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    /// The next `n` bytes.
    pub fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], String> {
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
    /// The next `N` bytes.
    pub fn array<const N: usize>(&mut self, what: &str) -> Result<[u8; N], String> {
        let mut a = [0; N];
        a.copy_from_slice(self.take(N, what)?);
        Ok(a)
    }
    /// A byte.
    pub fn u8(&mut self, what: &str) -> Result<u8, String> {
        Ok(self.array::<1>(what)?[0])
    }
    /// A u32.
    pub fn u32(&mut self, what: &str) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.array(what)?))
    }
    /// A u64.
    pub fn u64(&mut self, what: &str) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.array(what)?))
    }
    /// An f64.
    pub fn f64(&mut self, what: &str) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.array(what)?))
    }
    /// Checks that `n` items of `item` bytes fit in what is left.
    pub fn count(&mut self, n: u64, item: usize, what: &str) -> Result<usize, String> {
        let left = (self.bytes.len() - self.at) as u64;
        if n.saturating_mul(item as u64) > left {
            return Err(format!(
                "{what}: {n} values announced, only {left} bytes left"
            ));
        }
        Ok(n as usize)
    }
    /// `n` f64s.
    pub fn reals_n(&mut self, n: usize, what: &str) -> Result<Vec<f64>, String> {
        (0..n).map(|_| self.f64(what)).collect()
    }
    /// A u32 count and that many f64s.
    pub fn reals(&mut self, what: &str) -> Result<Vec<f64>, String> {
        let n = self.u32(what)?;
        let n = self.count(u64::from(n), 8, what)?;
        self.reals_n(n, what)
    }
    /// A u64 count and that many f64s.
    pub fn long_reals(&mut self, what: &str) -> Result<Vec<f64>, String> {
        let n = self.u64(what)?;
        let n = self.count(n, 8, what)?;
        self.reals_n(n, what)
    }
    /// A u32 count that must equal `expected`.
    pub fn expect_len(&mut self, what: &str, expected: usize) -> Result<(), String> {
        let n = self.u32(what)? as usize;
        if n != expected {
            return Err(format!("{what}: {n} values where this FMU has {expected}"));
        }
        Ok(())
    }
}

impl<M: Fmu2Model> SavedState<M> {
    /// The serialized bytes.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut w = Writer(Vec::new());
        w.0.extend_from_slice(M::STATE_MAGIC);
        w.u32(FORMAT_VERSION);
        w.u32(self.wheels as u32);
        w.u64(self.fingerprint);
        w.u8(phase_code(self.phase));
        w.f64(self.start_time);
        w.f64(self.time);
        w.f64(self.last_successful_time);
        M::write_snapshot(&self.model, &mut w);
        let checksum = fnv1a(&w.0);
        w.u64(checksum);
        w.0
    }

    /// Parses serialized bytes made by an FMU with `table`'s interface; any
    /// mismatch or damage is an error.
    pub fn from_bytes(bytes: &[u8], table: &VariableTable<M::Binding>) -> Result<Self, String> {
        let (wheels, fingerprint) = (table.wheels, table.fingerprint());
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
            start_time,
            time,
            last_successful_time,
            model,
        })
    }
}

impl<M: Fmu2Model> Instance<M> {
    /// fmi2GetFMUstate.
    pub fn save(&self) -> SavedState<M> {
        SavedState {
            wheels: self.table.wheels,
            fingerprint: self.table.fingerprint(),
            phase: self.state,
            start_time: self.start_time,
            time: self.time,
            last_successful_time: self.last_successful_time,
            model: self.fmu.snapshot(),
        }
    }

    /// fmi2SetFMUstate: all or nothing. A state with a built model resumes
    /// in stepComplete, also from the error state: that is how a master
    /// retries a failed step.
    pub fn load(&mut self, saved: &SavedState<M>) -> Result<(), String> {
        if saved.wheels != self.table.wheels || saved.fingerprint != self.table.fingerprint() {
            return Err("the FMU state comes from an FMU with a different interface".to_owned());
        }
        self.fmu.restore(&saved.model)?;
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
