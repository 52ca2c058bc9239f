//! The track model as the outside world sees it: build from parameters,
//! equilibrate under the initial wheel loads, advance by one internal step,
//! read responses, save and restore the dynamic state.
//!
//! Wheel forces enter as consistent nodal loads of the Hermite rail element
//! under the wheel, and rail displacements are read with the same shape
//! functions, so load and response are reciprocal.

mod base_contact;
mod compliance;
mod contact;
mod dense;

pub use contact::ContactWheel;

use crate::assembly::{assemble, System};
use crate::elements::beam;
use crate::error::{Input, InputValid, ModelError, Valid};
use crate::factor::{Factor, Symbolic};
use crate::irregularity::Irregularity;
use crate::mesh::{Block, Mesh, NodeDofs};
use crate::newmark::{self, Kinematics, Newmark};
use crate::params::{TrackParam, TrackParams};
use base_contact::{BaseContact, Columns, Unknown};
use compliance::ComplianceCache;

/// A wheel acting on the rail.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelLoad {
    /// Position along the track, m.
    pub x: f64,
    /// Wheel-rail force on the rail, N, downward positive.
    pub force: f64,
}

/// Responses at the monitoring section `monitor.x` (z downward positive).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SectionResponse {
    /// Rail displacement, m.
    pub rail_z: f64,
    /// Slab top displacement, m.
    pub slab_z: f64,
    /// Slab top acceleration, m/s^2.
    pub slab_a: f64,
    /// Base top displacement, m.
    pub base_z: f64,
    /// Base top acceleration, m/s^2.
    pub base_a: f64,
    /// Top of the upper subgrade bed: displacement, m.
    pub subgrade_z: f64,
    /// Top of the upper subgrade bed: velocity, m/s.
    pub subgrade_v: f64,
    /// Top of the upper subgrade bed: acceleration, m/s^2.
    pub subgrade_a: f64,
    /// Base-subgrade contact pressure, Pa, compression positive: the
    /// change from the unloaded track with the bilateral contact, the
    /// whole pressure (self-weight included, never negative) with the
    /// unilateral one.
    pub contact_p: f64,
    /// Not a section value: the length of base-subgrade interface outside
    /// the mud-pumping zone that is out of contact, m (0 with the
    /// bilateral contact).
    pub lifted_length: f64,
}

/// The dynamic state of a model: enough to continue a run exactly.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackState {
    /// Simulation time, s.
    pub time: f64,
    /// Displacements of the free degrees of freedom, m or rad.
    pub displacement: Vec<f64>,
    /// Velocities, m/s or rad/s.
    pub velocity: Vec<f64>,
    /// Accelerations, m/s^2 or rad/s^2.
    pub acceleration: Vec<f64>,
}

/// Linear interpolation of a vertical nodal quantity along a node row.
#[derive(Debug, Clone, Copy)]
struct RowPoint {
    dofs: [Option<usize>; 2],
    weight: f64,
}

impl RowPoint {
    fn new(mesh: &Mesh, block: &Block, row: usize, x: f64) -> RowPoint {
        let g = mesh
            .interval(x)
            .clamp(block.first_column, block.first_column + block.columns - 2);
        let (x0, x1) = (mesh.x[g], mesh.x[g + 1]);
        let local = g - block.first_column;
        let z = |n: NodeDofs| n[1];
        RowPoint {
            dofs: [z(block.node(row, local)), z(block.node(row, local + 1))],
            weight: ((x - x0) / (x1 - x0)).clamp(0.0, 1.0),
        }
    }

    fn read(&self, values: &[f64]) -> f64 {
        let value = |d: Option<usize>| d.map_or(0.0, |i| values[i]);
        value(self.dofs[0]) * (1.0 - self.weight) + value(self.dofs[1]) * self.weight
    }
}

/// Where a monitoring section reads each response.
#[derive(Debug, Clone, Copy)]
struct Monitor {
    /// Position, m.
    x: f64,
    slab_top: RowPoint,
    base_top: RowPoint,
    base_bottom: RowPoint,
    soil_top: RowPoint,
    support: f64,
}

/// A built track model.
pub struct TrackModel {
    params: TrackParams,
    mesh: Mesh,
    system: System,
    symbolic: Symbolic,
    integrator: Newmark,
    state: Kinematics,
    time: f64,
    force: Vec<f64>,
    monitor: Monitor,
    /// The line file's monitoring sections.
    monitors: Vec<Monitor>,
    irregularity: Irregularity,
    compliance_cache: ComplianceCache,
    /// The trial state of a step with the contact, kept so that such a
    /// step allocates no model-sized vector.
    trial: Kinematics,
    /// The lists of a step with the contact.
    contact_work: contact::ContactWork,
    /// The unilateral base-subgrade contact, when `contact.unilateral`.
    base_contact: Option<BaseContact>,
}

impl TrackModel {
    /// Validates the parameters, meshes, assembles and factorizes.
    pub fn new(params: TrackParams) -> Result<Self, ModelError> {
        Self::build(params, None)
    }

    /// [`TrackModel::new`] on the node columns `columns` (m, from 0 to
    /// `track.length`, holding every slab end and fastener) instead of
    /// those the mesh generator would place: a window of a line takes the
    /// line's.
    pub fn on_columns(params: TrackParams, columns: Vec<f64>) -> Result<Self, ModelError> {
        Self::build(params, Some(columns))
    }

    fn build(params: TrackParams, columns: Option<Vec<f64>>) -> Result<Self, ModelError> {
        params.validate()?;
        let mesh = match columns {
            Some(x) => Mesh::on_columns(&params, x)?,
            None => Mesh::generate(&params)?,
        };
        let system = assemble(&mesh, &params)?;
        let symbolic = Symbolic::analyse(&system.pattern)?;
        let integrator = Newmark::new(&system, &symbolic, params.dt)?;
        let x = params.monitor_x;
        let on_slab = |x: f64| {
            mesh.slab_at(x)
                .ok_or_else(|| ModelError::track(TrackParam::MonitorX, x, Valid::OnASlab))
        };
        let base_bottom = mesh.base.rows() - 1;
        let monitor_at = |x: f64, slab: usize| Monitor {
            x,
            slab_top: RowPoint::new(&mesh, &mesh.slabs[slab], 0, x),
            base_top: RowPoint::new(&mesh, &mesh.base, 0, x),
            base_bottom: RowPoint::new(&mesh, &mesh.base, base_bottom, x),
            soil_top: RowPoint::new(&mesh, &mesh.soil, 0, x),
            support: params.support_factor(x),
        };
        let monitor = monitor_at(x, on_slab(x)?);
        let monitors = params
            .features
            .monitors
            .iter()
            .map(|m| on_slab(m.item).map(|slab| monitor_at(m.item, slab)))
            .collect::<Result<Vec<_>, _>>()?;
        let irregularity = Irregularity::of(&params);
        let n = mesh.dof_count;
        let base_contact = if params.contact_unilateral {
            Some(settle_self_weight(&params, &mesh, &system, &symbolic)?)
        } else {
            None
        };
        Ok(Self {
            params,
            mesh,
            system,
            symbolic,
            integrator,
            state: Kinematics::zeros(n),
            time: 0.0,
            force: vec![0.0; n],
            monitor,
            monitors,
            irregularity,
            compliance_cache: ComplianceCache::default(),
            trial: Kinematics::zeros(n),
            contact_work: contact::ContactWork::default(),
            base_contact,
        })
    }

    /// With the unilateral contact, what its springs' potential energy
    /// adds to 1/2 u^T K u at the current state, J (0 with the bilateral
    /// contact): with it, 1/2 v^T M v + 1/2 u^T K u + this is the track's
    /// mechanical energy measured from the self-weight equilibrium.
    pub fn contact_potential_excess(&self) -> f64 {
        self.base_contact
            .as_ref()
            .map_or(0.0, |c| c.potential_excess(&self.state.u))
    }

    /// Whether the base-subgrade contact is unilateral.
    pub fn contact_is_unilateral(&self) -> bool {
        self.base_contact.is_some()
    }

    /// The parameters the model was built with.
    pub fn params(&self) -> &TrackParams {
        &self.params
    }

    /// The mesh.
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    /// The assembled matrices.
    pub fn system(&self) -> &System {
        &self.system
    }

    /// Number of free degrees of freedom.
    pub fn dof_count(&self) -> usize {
        self.mesh.dof_count
    }

    /// Factorizations of the effective matrix since the model was built.
    pub fn factorizations(&self) -> usize {
        self.integrator.factorizations()
    }

    /// Stored values of the Cholesky factor of the effective matrix (with
    /// the explicit soil, of its reduced system).
    pub fn factor_nnz(&self) -> usize {
        self.integrator.factor_nnz(&self.symbolic)
    }

    /// Values a solve with that factor reads: more than
    /// [`TrackModel::factor_nnz`], for the tiles' zeros.
    pub fn solve_values(&self) -> usize {
        self.integrator.solve_values(&self.symbolic)
    }

    /// Values of each column the contact keeps to add a wheel's response:
    /// the dofs a rail load moves within a step (all of them, or with the
    /// explicit soil the reduced system's) but the column's negligible
    /// ends; the most of any column kept so far, or before the first all
    /// those dofs.
    pub fn kept_column_length(&self) -> usize {
        match self.compliance_cache.longest_kept {
            0 => (self.integrator.responding_dofs()).map_or(self.mesh.dof_count, <[u32]>::len),
            longest => longest,
        }
    }

    /// The explicit soil's stable step, s (None with the soil implicit).
    pub fn stable_step(&self) -> Option<f64> {
        self.integrator.stable_step()
    }

    /// The factor's layout: "envelope" or "supernodal".
    pub fn factor_layout(&self) -> &'static str {
        self.integrator.factor_layout(&self.symbolic)
    }

    /// The step size of the effective matrix in use, s.
    pub fn step_size(&self) -> f64 {
        self.integrator.dt()
    }

    /// Simulation time, s.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Builds the load vector of `wheels`; a wheel off the track must carry
    /// no force.
    fn load(&mut self, wheels: &[WheelLoad]) -> Result<(), ModelError> {
        check_wheels(wheels, self.params.track_length)?;
        self.force.fill(0.0);
        for w in wheels.iter().filter(|w| w.force != 0.0) {
            let (dofs, n) = self.rail_interpolation(w.x);
            for (d, ni) in dofs.iter().zip(n.iter()) {
                if let Some(d) = d {
                    self.force[*d] += w.force * ni;
                }
            }
        }
        if let Some(contact) = &self.base_contact {
            contact.add_settled_load(&mut self.force);
        }
        Ok(())
    }

    /// Rail dofs (w1, theta1, w2, theta2) around `x` and their shape values.
    fn rail_interpolation(&self, x: f64) -> ([Option<usize>; 4], nalgebra::SVector<f64, 4>) {
        let e = self.mesh.rail_element(x);
        let (x0, x1) = (self.mesh.rail_x[e], self.mesh.rail_x[e + 1]);
        let (a, b) = (self.mesh.rail_dofs[e], self.mesh.rail_dofs[e + 1]);
        let xi = ((x - x0) / (x1 - x0)).clamp(0.0, 1.0);
        ([a[0], a[1], b[0], b[1]], beam::shape(xi, x1 - x0))
    }

    fn rail_value(&self, x: f64, values: &[f64]) -> f64 {
        if !(x >= 0.0 && x <= self.params.track_length) {
            return 0.0;
        }
        let (dofs, n) = self.rail_interpolation(x);
        dofs.iter()
            .zip(n.iter())
            .map(|(d, ni)| d.map_or(0.0, |i| values[i] * ni))
            .sum()
    }

    /// Solves the static equilibrium K u = f under `wheels` and makes it the
    /// current state, with zero velocity and acceleration.
    pub fn equilibrate(&mut self, wheels: &[WheelLoad]) -> Result<(), ModelError> {
        self.load(wheels)?;
        let mut stiffness =
            Factor::new(&self.symbolic, &self.system.pattern, &self.system.stiffness)?;
        let mut u = self.force.clone();
        stiffness.solve_in_place(&self.symbolic, &mut u);
        if let Some(contact) = &mut self.base_contact {
            settle_static(contact, &self.symbolic, &mut stiffness, &mut u)?;
        }
        if let Some(cause) = newmark::out_of_bounds(&u, self.params.displacement_limit) {
            return Err(ModelError::Unsupported { cause });
        }
        self.state.u = u;
        self.state.v.fill(0.0);
        self.state.a.fill(0.0);
        Ok(())
    }

    /// Advances one internal step of `dt` s; `wheels` are the loads at the end
    /// of the step. A wheel outside [0, track.length] must carry zero force.
    /// On error the state is left as it was before the call.
    pub fn step(&mut self, dt: f64, wheels: &[WheelLoad]) -> Result<(), ModelError> {
        if !(dt > 0.0 && dt.is_finite()) {
            return Err(ModelError::input(Input::StepSize, dt, InputValid::Positive));
        }
        self.load(wheels)?;
        self.integrator.set_dt(&self.system, &self.symbolic, dt)?;
        if self.base_contact.is_some() {
            return self.step_unilateral();
        }
        self.integrator
            .step(
                &self.symbolic,
                &mut self.state,
                &self.force,
                self.params.displacement_limit,
            )
            .map_err(|cause| ModelError::Diverged {
                time: self.time + dt,
                cause,
            })?;
        self.time += dt;
        Ok(())
    }

    /// [`TrackModel::step`] with the unilateral contact: the free step into
    /// the trial state, then the contact's forces on it.
    fn step_unilateral(&mut self) -> Result<(), ModelError> {
        let dt = self.integrator.dt();
        let time = self.time + dt;
        let diverged = |cause| ModelError::Diverged { time, cause };
        let mut trial = std::mem::replace(&mut self.trial, Kinematics::zeros(0));
        let result = self
            .integrator
            .step_from(
                &self.symbolic,
                &self.state,
                &mut trial,
                &self.force,
                f64::INFINITY,
            )
            .map_err(diverged)
            .and_then(|()| {
                let Some(contact) = self.base_contact.as_mut() else {
                    return Ok(());
                };
                let (to_u, to_v) = (newmark::BETA * dt * dt, newmark::GAMMA * dt);
                let mut columns = contact.take_columns(dt);
                let (integrator, symbolic) = (&mut self.integrator, &self.symbolic);
                let settled = contact.settle(
                    &trial.u,
                    Some(&trial.v),
                    Unknown { to_u, to_v },
                    &mut columns,
                    &mut |x| integrator.solve(symbolic, x),
                );
                if settled.is_ok() {
                    let Kinematics { u, v, a } = &mut trial;
                    contact.apply(&columns, &mut [(a, 1.0), (u, to_u), (v, to_v)]);
                }
                contact.put_columns(columns);
                settled.map_err(diverged)?;
                match newmark::out_of_bounds(&trial.u, self.params.displacement_limit) {
                    Some(cause) => Err(diverged(cause)),
                    None => Ok(()),
                }
            });
        if result.is_ok() {
            std::mem::swap(&mut self.state, &mut trial);
            self.time = time;
        }
        self.trial = trial;
        result
    }

    /// Makes the effective matrix for internal step `dt` s ready (done
    /// automatically by [`TrackModel::step`] when the step changes).
    pub fn prepare_step(&mut self, dt: f64) -> Result<(), ModelError> {
        self.integrator.set_dt(&self.system, &self.symbolic, dt)
    }

    /// Rail displacement at `x` m, m (0 outside the track).
    pub fn rail_displacement(&self, x: f64) -> f64 {
        self.rail_value(x, &self.state.u)
    }

    /// Rail velocity at `x` m, m/s (0 outside the track).
    pub fn rail_velocity(&self, x: f64) -> f64 {
        self.rail_value(x, &self.state.v)
    }

    /// Rail acceleration at `x` m, m/s^2 (0 outside the track).
    pub fn rail_acceleration(&self, x: f64) -> f64 {
        self.rail_value(x, &self.state.a)
    }

    /// Vertical track irregularity at `x` m, m: the random profile (when
    /// enabled) and the weld dips of the line file.
    pub fn irregularity(&self, x: f64) -> f64 {
        self.irregularity.at(x) + self.params.features.rail_top_at(x)
    }

    /// Responses at the monitoring section.
    pub fn section(&self) -> SectionResponse {
        self.section_of(&self.monitor)
    }

    /// Responses at the `k`-th (0-based) monitoring section of the line
    /// file, if there is one.
    pub fn monitor_section(&self, k: usize) -> Option<SectionResponse> {
        self.monitors.get(k).map(|m| self.section_of(m))
    }

    fn section_of(&self, m: &Monitor) -> SectionResponse {
        let s = &self.state;
        SectionResponse {
            rail_z: self.rail_displacement(m.x),
            slab_z: m.slab_top.read(&s.u),
            slab_a: m.slab_top.read(&s.a),
            base_z: m.base_top.read(&s.u),
            base_a: m.base_top.read(&s.a),
            subgrade_z: m.soil_top.read(&s.u),
            subgrade_v: m.soil_top.read(&s.v),
            subgrade_a: m.soil_top.read(&s.a),
            contact_p: match &self.base_contact {
                Some(contact) => contact.pressure(&self.mesh, m.x, &s.u, &s.v),
                None => self.contact_pressure_between(&m.base_bottom, &m.soil_top, m.support),
            },
            lifted_length: self
                .base_contact
                .as_ref()
                .map_or(0.0, |c| c.summary(&s.u, &s.v).lifted_length),
        }
    }

    /// Base-subgrade contact pressure at `x` m, Pa, compression positive:
    /// H(x) (k (z_base - z_subgrade) + c (v_base - v_subgrade)), eq. 11,
    /// with the bilateral contact; with the unilateral one the whole
    /// pressure of the node springs, interpolated between the nodes.
    pub fn contact_pressure(&self, x: f64) -> f64 {
        if let Some(contact) = &self.base_contact {
            return contact.pressure(&self.mesh, x, &self.state.u, &self.state.v);
        }
        let base_bottom = RowPoint::new(&self.mesh, &self.mesh.base, self.mesh.base.rows() - 1, x);
        let soil_top = RowPoint::new(&self.mesh, &self.mesh.soil, 0, x);
        self.contact_pressure_between(&base_bottom, &soil_top, self.params.support_factor(x))
    }

    fn contact_pressure_between(&self, base: &RowPoint, soil: &RowPoint, support: f64) -> f64 {
        let s = &self.state;
        let contact = &self.params.contact;
        let gap = base.read(&s.u) - soil.read(&s.u);
        let gap_rate = base.read(&s.v) - soil.read(&s.v);
        support * (contact.stiffness * gap + contact.damping * gap_rate)
    }

    /// A copy of the dynamic state.
    pub fn state(&self) -> TrackState {
        TrackState {
            time: self.time,
            displacement: self.state.u.clone(),
            velocity: self.state.v.clone(),
            acceleration: self.state.a.clone(),
        }
    }

    /// Restores a state taken from a model with the same parameters; fails
    /// when the vector lengths do not match or a value is not finite.
    pub fn restore(&mut self, state: &TrackState) -> Result<(), ModelError> {
        let n = self.mesh.dof_count;
        for (name, v) in [
            ("state displacement", &state.displacement),
            ("state velocity", &state.velocity),
            ("state acceleration", &state.acceleration),
        ] {
            if v.len() != n {
                return Err(ModelError::InvalidState(format!(
                    "{name}: {} values where the model has {n} degrees of freedom",
                    v.len()
                )));
            }
            if let Some(bad) = v.iter().find(|x| !x.is_finite()) {
                return Err(ModelError::InvalidState(format!(
                    "{name} {bad} is not finite"
                )));
            }
        }
        if !state.time.is_finite() {
            return Err(ModelError::InvalidState(format!(
                "state time {} is not finite",
                state.time
            )));
        }
        self.time = state.time;
        self.state.u.copy_from_slice(&state.displacement);
        self.state.v.copy_from_slice(&state.velocity);
        self.state.a.copy_from_slice(&state.acceleration);
        Ok(())
    }
}

/// Checks that every wheel force is finite and every wheel position is
/// finite and, where the wheel carries a force, on [0, `length`] m.
pub fn check_wheels(wheels: &[WheelLoad], length: f64) -> Result<(), ModelError> {
    for (i, w) in wheels.iter().enumerate() {
        if !w.force.is_finite() {
            return Err(ModelError::input(
                Input::WheelForce(i),
                w.force,
                InputValid::Finite,
            ));
        }
        let on_track = w.x >= 0.0 && w.x <= length;
        if !w.x.is_finite() || (!on_track && w.force != 0.0) {
            return Err(ModelError::input(
                Input::WheelPosition(i),
                w.x,
                InputValid::OnTrackWhileLoaded { length },
            ));
        }
    }
    Ok(())
}

/// The unilateral contact of a new model, settled under the self-weight of
/// rail, slabs and base in the unloaded geometry.
fn settle_self_weight(
    params: &TrackParams,
    mesh: &Mesh,
    system: &System,
    symbolic: &Symbolic,
) -> Result<BaseContact, ModelError> {
    let mut contact = BaseContact::new(mesh, params);
    let mut stiffness = Factor::new(symbolic, &system.pattern, &system.stiffness)?;
    let mut u = BaseContact::self_weight(mesh, &system.mass, &system.pattern);
    stiffness.solve_in_place(symbolic, &mut u);
    settle_static(&mut contact, symbolic, &mut stiffness, &mut u)?;
    if let Some(cause) = newmark::out_of_bounds(&u, params.displacement_limit) {
        return Err(ModelError::Unsupported { cause });
    }
    contact.take_reference(&u, params.mud_pumping.void_depth);
    Ok(contact)
}

/// Adds to the static solution `u` (of the stiffness matrix factorized in
/// `stiffness`) the forces of the unilateral contact's switched springs.
fn settle_static(
    contact: &mut BaseContact,
    symbolic: &Symbolic,
    stiffness: &mut Factor,
    u: &mut [f64],
) -> Result<(), ModelError> {
    let mut columns = Columns::for_key(0.0);
    let unknown = Unknown {
        to_u: 1.0,
        to_v: 0.0,
    };
    contact
        .settle(u, None, unknown, &mut columns, &mut |x| {
            stiffness.solve_in_place(symbolic, x)
        })
        .map_err(|cause| ModelError::Unsupported { cause })?;
    contact.apply(&columns, &mut [(u, 1.0)]);
    Ok(())
}
