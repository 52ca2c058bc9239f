//! The track's part of a saved FMU state and its bytes.
//!
//! Payload layout (after the generic header, see `fmi2::serialize`):
//! Real, Integer, Boolean parameter values, each as count u32 + values in
//! the order of the parameter tables; the four input vectors and the output
//! vector as count u32 + f64s; model flag u8 and, if set, model time f64 and
//! displacement, velocity, acceleration as count u64 + f64s.

use super::{Inputs, Outputs, TrackFmu};
use crate::fmi2::serialize::{Reader, Writer};
use crate::model::{SectionResponse, TrackModel, TrackState};
use crate::params::{TrackParams, BOOLEAN_PARAMETERS, INTEGER_PARAMETERS, REAL_PARAMETERS};

const SECTION_VALUES: usize = 9;

/// Parameters, inputs, outputs and dynamic state of the track.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackSnapshot {
    /// Parameter values.
    pub params: TrackParams,
    /// Wheel inputs and derivatives.
    pub inputs: Inputs,
    /// Output cache.
    pub outputs: Outputs,
    /// The model's dynamic state, once the model is built.
    pub model: Option<TrackState>,
}

impl TrackSnapshot {
    /// Appends the payload.
    pub fn write(&self, w: &mut Writer) {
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
    }

    /// Parses the payload of an FMU with `wheels` wheels.
    pub fn read(r: &mut Reader<'_>, wheels: usize) -> Result<Self, String> {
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
        Ok(Self {
            params,
            inputs: Inputs {
                x,
                force,
                dx,
                dforce,
            },
            outputs,
            model,
        })
    }
}

/// fmi2SetFMUstate for the track, all or nothing. The model is rebuilt only
/// when the saved parameters differ from those of the current model
/// (rebuilding means refactorizing), so iterating on one step stays cheap.
pub fn restore(fmu: &mut TrackFmu, saved: &TrackSnapshot) -> Result<(), String> {
    let mut rebuilt = None;
    if let Some(track_state) = &saved.model {
        let reuse = fmu
            .model
            .as_ref()
            .is_some_and(|m| *m.params() == saved.params);
        if reuse {
            if let Some(model) = fmu.model.as_mut() {
                model.restore(track_state).map_err(|e| e.to_string())?;
            }
        } else {
            let mut model = TrackModel::new(saved.params.clone())
                .map_err(|e| format!("the saved parameters do not build a model: {e}"))?;
            model.restore(track_state).map_err(|e| e.to_string())?;
            rebuilt = Some(model);
        }
    } else {
        fmu.model = None;
    }
    if rebuilt.is_some() {
        fmu.model = rebuilt;
    }
    fmu.params = saved.params.clone();
    fmu.inputs = saved.inputs.clone();
    fmu.outputs = saved.outputs.clone();
    Ok(())
}
