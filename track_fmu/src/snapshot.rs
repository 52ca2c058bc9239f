//! The track's part of a saved FMU state and its bytes.
//!
//! Payload layout (after the generic header, see `fmi2::serialize`):
//! Real, Integer, Boolean parameter values, each as count u32 + values in
//! the order of the FMU's parameters (the Integer ones end with
//! `solver.maxSubsteps`); `line.file` as length u32 + UTF-8 bytes, a u8
//! flag whether the features were read from it, and the features: zones
//! (start, length, residual, void depth f64, file line u64), support
//! knots (x, factor f64, file line u64), CA losses (start, length,
//! residual f64, file line u64), monitors (x f64, file line u64), weld
//! dips (x, length, depth f64, file line u64) and the measured profile's
//! points (x, z f64, file line u64), each list as count u32 +
//! items; the outputs (wheel positions, z, v, eta, then the
//! section, the window's start and the line file's sections) as count u32 + f64s; the substep f64
//! and substep count u64 of the compliance outputs; model flag u8 and, if
//! set, the window's start and length (slab periods, u64 each; 0 and 0 for
//! a track computed as a whole), model time f64 and displacement, velocity, acceleration as count
//! u64 + f64s. Every value is checked as a setter would check it.

use fmi2::bytes::{Reader, Writer};
use fmi2::policy::{StepPolicy, MAX_SUBSTEPS_NAME};
use track_subgrade::line::LineState;
use track_subgrade::model::{SectionResponse, TrackState};
use track_subgrade::params::{
    CaLoss, Features, Knot, Located, MudPumping, Origin, ProfilePoint, RailDip, TrackParams,
    BOOLEAN_PARAMETERS, INTEGER_PARAMETERS, REAL_PARAMETERS,
};

use crate::outputs::Outputs;
use crate::parameter_names::public;
use crate::variables::LINE_MONITORS;

/// Values of a section but the lifted length: all of a line file's
/// section, and the first of `monitor.*`.
const LINE_SECTION_VALUES: usize = 9;

/// The section's values, the window's start and the line file's sections'
/// values.
const SECTION_VALUES: usize = 11 + LINE_MONITORS * LINE_SECTION_VALUES;

fn line_section_values(s: &SectionResponse) -> [f64; LINE_SECTION_VALUES] {
    [
        s.rail_z,
        s.slab_z,
        s.slab_a,
        s.base_z,
        s.base_a,
        s.subgrade_z,
        s.subgrade_v,
        s.subgrade_a,
        s.contact_p,
    ]
}

fn line_section(v: &[f64]) -> SectionResponse {
    SectionResponse {
        rail_z: v[0],
        slab_z: v[1],
        slab_a: v[2],
        base_z: v[3],
        base_a: v[4],
        subgrade_z: v[5],
        subgrade_v: v[6],
        subgrade_a: v[7],
        contact_p: v[8],
        lifted_length: 0.0,
    }
}

/// Parameters, outputs and dynamic state of the track.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackSnapshot {
    /// Parameter values.
    pub params: TrackParams,
    /// `line.file` as set.
    pub line_file: String,
    /// Whether `params.features` were read from `line_file`.
    pub features_read: bool,
    /// `solver.maxSubsteps`.
    pub policy: StepPolicy,
    /// Output cache.
    pub outputs: Outputs,
    /// The model's dynamic state, once the model is built.
    pub model: Option<LineState>,
    /// Substep, s, and substep count the compliance outputs are for.
    pub next_step: (f64, u64),
}

impl TrackSnapshot {
    /// Appends the payload.
    pub fn write(&self, w: &mut Writer) {
        let reals: Vec<f64> = REAL_PARAMETERS
            .iter()
            .map(|p| (p.get)(&self.params))
            .collect();
        w.reals(&reals);
        w.u32(INTEGER_PARAMETERS.len() as u32 + 1);
        INTEGER_PARAMETERS
            .iter()
            .for_each(|p| w.u32((p.get)(&self.params) as u32));
        w.u32(self.policy.max_substeps as u32);
        w.u32(BOOLEAN_PARAMETERS.len() as u32);
        BOOLEAN_PARAMETERS
            .iter()
            .for_each(|p| w.u8(u8::from((p.get)(&self.params))));
        w.u32(self.line_file.len() as u32);
        self.line_file.bytes().for_each(|b| w.u8(b));
        w.u8(u8::from(self.features_read));
        write_features(w, &self.params.features);
        let o = &self.outputs;
        let s = &o.section;
        let mut out = [o.x.as_slice(), &o.z, &o.v, &o.eta].concat();
        out.extend(line_section_values(s));
        out.extend([s.lifted_length, o.window_start]);
        for section in &o.monitors {
            out.extend(line_section_values(section));
        }
        w.reals(&out);
        w.f64(self.next_step.0);
        w.u64(self.next_step.1);
        match &self.model {
            None => w.u8(0),
            Some(m) => {
                w.u8(1);
                w.u64(m.window_start as u64);
                w.u64(m.window_periods as u64);
                w.f64(m.track.time);
                w.long_reals(&m.track.displacement);
                w.long_reals(&m.track.velocity);
                w.long_reals(&m.track.acceleration);
            }
        }
    }

    /// Parses the payload of an FMU with `wheels` wheels.
    pub fn read(r: &mut Reader<'_>, wheels: usize) -> Result<Self, String> {
        let mut params = TrackParams::default();
        r.expect_len("Real parameters", REAL_PARAMETERS.len())?;
        for p in REAL_PARAMETERS {
            let name = public(p.key).0;
            let value = r.f64(name)?;
            if !value.is_finite() {
                return Err(format!("{name} = {value} is not finite"));
            }
            (p.set)(&mut params, value);
        }
        r.expect_len("Integer parameters", INTEGER_PARAMETERS.len() + 1)?;
        for p in INTEGER_PARAMETERS {
            (p.set)(&mut params, r.u32(public(p.key).0)? as i32);
        }
        let policy = StepPolicy {
            max_substeps: r.u32(MAX_SUBSTEPS_NAME)? as i32,
        };
        r.expect_len("Boolean parameters", BOOLEAN_PARAMETERS.len())?;
        for p in BOOLEAN_PARAMETERS {
            (p.set)(&mut params, r.u8(public(p.key).0)? != 0);
        }
        let n = r.u32("line.file length")? as usize;
        let line_file = String::from_utf8(r.take(n, "line.file")?.to_vec())
            .map_err(|_| "line.file is not UTF-8".to_owned())?;
        let features_read = r.u8("features flag")? != 0;
        params.features = read_features(r, &line_file)?;
        let out = r.reals("outputs")?;
        if let Some(bad) = out.iter().find(|v| !v.is_finite()) {
            return Err(format!("outputs: {bad} is not finite"));
        }
        if out.len() != 4 * wheels + SECTION_VALUES {
            return Err(format!(
                "outputs: {} values, expected {}",
                out.len(),
                4 * wheels + SECTION_VALUES
            ));
        }
        let s = &out[4 * wheels..];
        let vector = |k: usize| out[k * wheels..(k + 1) * wheels].to_vec();
        let outputs = Outputs {
            x: vector(0),
            z: vector(1),
            v: vector(2),
            eta: vector(3),
            section: SectionResponse {
                lifted_length: s[LINE_SECTION_VALUES],
                ..line_section(&s[..LINE_SECTION_VALUES])
            },
            monitors: s[11..]
                .chunks(LINE_SECTION_VALUES)
                .map(line_section)
                .collect(),
            window_start: s[10],
        };
        let next_step = (r.f64("next substep")?, r.u64("next substep count")?);
        if !(next_step.0 > 0.0 && next_step.0.is_finite() && next_step.1 >= 1) {
            return Err(format!(
                "next step {next_step:?} is not a positive substep and count"
            ));
        }
        let model = match r.u8("model flag")? {
            0 => None,
            1 => Some(LineState {
                window_start: usize::try_from(r.u64("window start")?)
                    .map_err(|e| format!("window start: {e}"))?,
                window_periods: usize::try_from(r.u64("window periods")?)
                    .map_err(|e| format!("window periods: {e}"))?,
                track: TrackState {
                    time: r.f64("model time")?,
                    displacement: r.long_reals("displacements")?,
                    velocity: r.long_reals("velocities")?,
                    acceleration: r.long_reals("accelerations")?,
                },
            }),
            f => return Err(format!("model flag {f} is neither 0 nor 1")),
        };
        Ok(Self {
            params,
            line_file,
            features_read,
            policy,
            outputs,
            model,
            next_step,
        })
    }
}

fn write_features(w: &mut Writer, f: &Features) {
    w.u32(f.zones.len() as u32);
    for z in &f.zones {
        let i = &z.item;
        [i.start, i.length, i.residual, i.void_depth]
            .iter()
            .for_each(|&v| w.f64(v));
        w.u64(z.origin.line as u64);
    }
    w.u32(f.support.len() as u32);
    for k in &f.support {
        [k.item.x, k.item.factor].iter().for_each(|&v| w.f64(v));
        w.u64(k.origin.line as u64);
    }
    w.u32(f.ca_losses.len() as u32);
    for c in &f.ca_losses {
        [c.item.start, c.item.length, c.item.residual]
            .iter()
            .for_each(|&v| w.f64(v));
        w.u64(c.origin.line as u64);
    }
    w.u32(f.monitors.len() as u32);
    for m in &f.monitors {
        w.f64(m.item);
        w.u64(m.origin.line as u64);
    }
    w.u32(f.dips.len() as u32);
    for d in &f.dips {
        [d.item.x, d.item.length, d.item.depth]
            .iter()
            .for_each(|&v| w.f64(v));
        w.u64(d.origin.line as u64);
    }
    w.u32(f.profile.len() as u32);
    for p in &f.profile {
        w.f64(p.item.x);
        w.f64(p.item.z);
        w.u64(p.origin.line as u64);
    }
}

/// The features of a payload, read from `file`; their values are checked
/// with the other parameters when a model is built on them.
fn read_features(r: &mut Reader<'_>, file: &str) -> Result<Features, String> {
    fn list<T>(
        r: &mut Reader<'_>,
        file: &str,
        what: &str,
        values: usize,
        item: impl Fn(&[f64]) -> T,
    ) -> Result<Vec<Located<T>>, String> {
        let announced = r.u32(what)? as u64;
        let n = r.count(announced, values * 8 + 8, what)?;
        (0..n)
            .map(|_| {
                let v = (0..values)
                    .map(|_| r.f64(what))
                    .collect::<Result<Vec<_>, _>>()?;
                if let Some(bad) = v.iter().find(|x| !x.is_finite()) {
                    return Err(format!("{what}: {bad} is not finite"));
                }
                let line = usize::try_from(r.u64(what)?).map_err(|e| format!("{what}: {e}"))?;
                Ok(Located {
                    item: item(&v),
                    origin: Origin {
                        file: file.to_owned(),
                        line,
                    },
                })
            })
            .collect()
    }
    Ok(Features {
        zones: list(r, file, "mud-pumping zones", 4, |v| MudPumping {
            start: v[0],
            length: v[1],
            residual: v[2],
            void_depth: v[3],
        })?,
        support: list(r, file, "support knots", 2, |v| Knot {
            x: v[0],
            factor: v[1],
        })?,
        ca_losses: list(r, file, "CA losses", 3, |v| CaLoss {
            start: v[0],
            length: v[1],
            residual: v[2],
        })?,
        monitors: list(r, file, "monitors", 1, |v| v[0])?,
        dips: list(r, file, "weld dips", 3, |v| RailDip {
            x: v[0],
            length: v[1],
            depth: v[2],
        })?,
        profile: list(r, file, "profile points", 2, |v| ProfilePoint {
            x: v[0],
            z: v[1],
        })?,
    })
}
