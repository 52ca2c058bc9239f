//! `VehicleCRH2CForceIn` for a train: `CARS` of the force-in cars of
//! [`ForceInVehicle`] one behind the other, `train.carSpacing` apart (the
//! distance between like wheels of neighbouring cars). The cars share
//! their parameters and are coupled only through the track: the couplers
//! carry no vertical force, as is usual in vertical vehicle–track
//! dynamics. Each car is the single-car model, unchanged, fed its own
//! wheels' inputs and the common `track.time`, so a train of one car is
//! `VehicleCRH2CForceIn` and car k of a train is that FMU started
//! (k - 1) `train.carSpacing` behind.
//!
//! Variables: `wheel[i]` for i = 1..4 CARS at the single car's value
//! references (100 + 10 (i - 1) + k), `car[c].body.z`, `.a`, `.pitch` at
//! 3 (c - 1) + 1..3, `track.time` and the parameters as in the single
//! car, `vehicle.startX` being car 1's, and `train.carSpacing` at 1900.

use fmi2::bytes::{Reader, Writer};
use fmi2::error::ModelFailure;
use fmi2::inputs::Inputs;
use fmi2::model::Fmu2Model;
use fmi2::variables::{parameter, Kind, Start, Variable, VariableTable};
use track_subgrade::vehicle::WHEELS;
use track_subgrade::vehicle_settings::{VehicleParam, VehicleSettings};

use crate::force_in_model::{ForceInSnapshot, ForceInVehicle};
use crate::variables::{real_parameter_count, real_parameter_key, table_for, Binding, Interface};
use crate::variables::{wheel_variables, UNITS};

/// Input slots of one car in its own table: zRail, eta and F per wheel,
/// then `track.time`.
const CAR_SLOTS: usize = 3 * WHEELS + 1;
/// Body outputs per car (z, a, pitch) at value references 1..=3 of car 1.
const BODY_OUTPUTS: u32 = 3;

/// Value reference of `train.carSpacing`.
pub const CAR_SPACING_VR: u32 = 1900;
/// Default `train.carSpacing`, m: the length of a CRH2C intermediate car
/// (25 m), chosen, not in the paper, which runs one car.
pub const DEFAULT_CAR_SPACING: f64 = 25.0;

/// What a train variable reads or writes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TrainBinding {
    /// A variable of car `.0` (0-based), by its single-car binding.
    Car(usize, Binding),
    /// A parameter or input every car shares, by its single-car binding.
    Shared(Binding),
    /// `train.carSpacing`, m.
    CarSpacing,
}

/// The train's binding of `binding`, a single car's binding whose wheel
/// index counts the wheels of the whole train: wheel i is wheel i mod 4 of
/// car i / 4 (0-based); parameters and `track.time` are shared. None for
/// the body outputs, which every car has.
pub fn train_binding(binding: Binding) -> Option<TrainBinding> {
    let on_car = |i: usize, local: fn(usize) -> Binding| {
        Some(TrainBinding::Car(i / WHEELS, local(i % WHEELS)))
    };
    match binding {
        Binding::RailZ(i) => on_car(i, Binding::RailZ),
        Binding::Eta(i) => on_car(i, Binding::Eta),
        Binding::WheelX(i) => on_car(i, Binding::WheelX),
        Binding::WheelForce(i) => on_car(i, Binding::WheelForce),
        Binding::WheelZ(i) => on_car(i, Binding::WheelZ),
        Binding::WheelV(i) => on_car(i, Binding::WheelV),
        Binding::WheelA(i) => on_car(i, Binding::WheelA),
        Binding::BodyZ | Binding::BodyA | Binding::BodyPitch => None,
        shared => Some(TrainBinding::Shared(shared)),
    }
}

/// The Real parameter index of `vehicle.startX`.
fn start_x_index() -> usize {
    (0..real_parameter_count())
        .find(|&k| real_parameter_key(k).0 == VehicleParam::StartX)
        .unwrap_or(usize::MAX)
}

/// The variable table of a train of `cars` cars.
pub fn train_table(cars: usize) -> VariableTable<TrainBinding> {
    let single = table_for(Interface::ForceIn);
    let mut variables: Vec<Variable<TrainBinding>> = Vec::new();
    let relabel = |v: &Variable<Binding>, binding| Variable {
        name: v.name.clone(),
        vr: v.vr,
        kind: v.kind,
        causality: v.causality,
        variability: v.variability,
        initial: v.initial,
        unit: v.unit,
        description: v.description.clone(),
        start: v.start,
        binding,
    };
    for v in &single.variables {
        match v.binding {
            Binding::BodyZ | Binding::BodyA | Binding::BodyPitch => {
                variables.extend((0..cars).map(|c| {
                    let mut car = relabel(v, TrainBinding::Car(c, v.binding));
                    car.name = v.name.replacen("body", &format!("car[{}].body", c + 1), 1);
                    car.vr = v.vr + BODY_OUTPUTS * c as u32;
                    car.description = format!("Car {}: {}", c + 1, v.description);
                    car
                }));
            }
            Binding::Parameter(k) if k == start_x_index() => {
                let mut start = relabel(v, TrainBinding::Shared(v.binding));
                start.description = format!(
                    "{} of car 1, the leading car; car c's is (c - 1) train.carSpacing behind",
                    v.description
                );
                variables.push(start);
            }
            Binding::Parameter(_) | Binding::MaxSubsteps | Binding::TrackTime => {
                variables.push(relabel(v, TrainBinding::Shared(v.binding)));
            }
            // The wheels are made below, for the whole train.
            _ => {}
        }
    }
    for i in 0..WHEELS * cars {
        variables.extend(
            wheel_variables(i, Interface::ForceIn)
                .iter()
                .filter_map(|v| Some(relabel(v, train_binding(v.binding)?))),
        );
    }
    variables.push(parameter(
        "train.carSpacing",
        CAR_SPACING_VR as usize,
        Kind::Real,
        "m",
        "Distance between like wheels of neighbouring cars (the car length, 25 m for a CRH2C intermediate car; chosen, not in the paper); more than a car's wheel span",
        Start::Real(DEFAULT_CAR_SPACING),
        TrainBinding::CarSpacing,
    ));
    VariableTable::from_variables("VehicleCRH2CForceIn", UNITS, variables)
}

/// A train of `CARS` force-in cars.
pub struct ForceInTrain<const CARS: usize> {
    cars: Vec<ForceInVehicle>,
    /// Each car's inputs in its own slots, copied from the train's.
    car_inputs: Vec<Inputs>,
    /// `vehicle.startX` of car 1, m.
    start_x: f64,
    /// `train.carSpacing`, m.
    spacing: f64,
}

/// The train's part of a saved state.
#[derive(Debug, Clone, PartialEq)]
pub struct TrainSnapshot {
    /// `vehicle.startX` of car 1, m.
    pub start_x: f64,
    /// `train.carSpacing`, m.
    pub spacing: f64,
    /// Each car's.
    pub cars: Vec<ForceInSnapshot>,
}

/// `failure` with the car it happened in.
fn in_car(car: usize, failure: ModelFailure) -> ModelFailure {
    match failure {
        ModelFailure::Invalid(m) => ModelFailure::Invalid(format!("car {}: {m}", car + 1)),
        ModelFailure::Diverged(m) => ModelFailure::Diverged(format!("car {}: {m}", car + 1)),
    }
}

impl<const CARS: usize> ForceInTrain<CARS> {
    /// Puts car c `c` spacings behind car 1.
    fn place_cars(&mut self) {
        let k = start_x_index();
        for (c, car) in self.cars.iter_mut().enumerate() {
            car.set_real(
                Binding::Parameter(k),
                self.start_x - c as f64 * self.spacing,
            );
        }
    }

    /// Copies the train's input values (and derivatives, if given) into
    /// each car's slots.
    fn split(&mut self, values: &[f64], derivatives: Option<&[f64]>) {
        let time = (CAR_SLOTS - 1) * CARS;
        for (c, inputs) in self.car_inputs.iter_mut().enumerate() {
            for s in 0..CAR_SLOTS - 1 {
                let slot = (CAR_SLOTS - 1) * c + s;
                inputs.set(s, values[slot]);
                inputs.set_derivative(s, derivatives.map_or(0.0, |d| d[slot]));
            }
            inputs.set(CAR_SLOTS - 1, values[time]);
            inputs.set_derivative(CAR_SLOTS - 1, derivatives.map_or(0.0, |d| d[time]));
        }
    }

    /// `train.carSpacing` refused unless the cars' wheels keep their order.
    fn check_spacing(&self) -> Result<(), ModelFailure> {
        let offsets = self.cars[0].vehicle.settings.vehicle.wheel_offsets();
        let span = offsets[0] - offsets[WHEELS - 1];
        if self.spacing.is_finite() && self.spacing > span {
            return Ok(());
        }
        Err(ModelFailure::Invalid(format!(
            "train.carSpacing = {} m: valid range ({span}, inf) m, more than a car's wheel span (2 (vehicle.halfBogieDistance + vehicle.halfWheelbase))",
            self.spacing
        )))
    }

    fn each_car(
        &mut self,
        mut f: impl FnMut(&mut ForceInVehicle, &Inputs) -> Result<(), ModelFailure>,
    ) -> Result<(), ModelFailure> {
        for (c, (car, inputs)) in self.cars.iter_mut().zip(&self.car_inputs).enumerate() {
            f(car, inputs).map_err(|e| in_car(c, e))?;
        }
        Ok(())
    }
}

impl<const CARS: usize> Fmu2Model for ForceInTrain<CARS> {
    type Binding = TrainBinding;
    type Snapshot = TrainSnapshot;
    type Checkpoint = Vec<<ForceInVehicle as Fmu2Model>::Checkpoint>;

    const MODEL_IDENTIFIER: &'static str = "VehicleCRH2CForceIn";
    const STATE_MAGIC: &'static [u8; 8] = b"VTFMUST\0";

    fn table() -> VariableTable<TrainBinding> {
        train_table(CARS)
    }

    fn new(_table: &VariableTable<TrainBinding>) -> Self {
        let single = table_for(Interface::ForceIn);
        let mut train = Self {
            cars: (0..CARS).map(|_| ForceInVehicle::new(&single)).collect(),
            car_inputs: (0..CARS).map(|_| Inputs::new(&single)).collect(),
            start_x: VehicleSettings::default().start_x,
            spacing: DEFAULT_CAR_SPACING,
        };
        train.place_cars();
        train
    }

    fn get_real(&mut self, binding: TrainBinding) -> Option<f64> {
        match binding {
            TrainBinding::Car(c, b) => self.cars[c].get_real(b),
            TrainBinding::Shared(Binding::Parameter(k)) if k == start_x_index() => {
                Some(self.start_x)
            }
            TrainBinding::Shared(b) => self.cars[0].get_real(b),
            TrainBinding::CarSpacing => Some(self.spacing),
        }
    }

    fn get_integer(&self, binding: TrainBinding) -> Option<i32> {
        match binding {
            TrainBinding::Shared(b) => self.cars[0].get_integer(b),
            _ => None,
        }
    }

    fn get_boolean(&self, _binding: TrainBinding) -> Option<bool> {
        None
    }

    fn set_real(&mut self, binding: TrainBinding, value: f64) {
        match binding {
            TrainBinding::Shared(Binding::Parameter(k)) if k == start_x_index() => {
                self.start_x = value;
                self.place_cars();
            }
            TrainBinding::Shared(b) => self.cars.iter_mut().for_each(|car| car.set_real(b, value)),
            TrainBinding::CarSpacing => {
                self.spacing = value;
                self.place_cars();
            }
            TrainBinding::Car(..) => {}
        }
    }

    fn set_integer(&mut self, binding: TrainBinding, value: i32) {
        if let TrainBinding::Shared(b) = binding {
            self.cars
                .iter_mut()
                .for_each(|car| car.set_integer(b, value));
        }
    }

    fn set_boolean(&mut self, _binding: TrainBinding, _value: bool) {}

    fn dt(&self) -> f64 {
        self.cars[0].dt()
    }

    fn max_substeps(&self) -> u64 {
        self.cars[0].max_substeps()
    }

    fn initial_outputs(&mut self, inputs: &[f64]) -> Result<(), ModelFailure> {
        self.check_spacing()?;
        self.split(inputs, None);
        self.each_car(|car, inputs| car.initial_outputs(inputs.values()))
    }

    fn build(&mut self, start_time: f64, inputs: &[f64]) -> Result<String, ModelFailure> {
        let context = "the vehicle model could not be initialized: ";
        self.check_spacing()
            .map_err(|e| ModelFailure::Invalid(format!("{context}{e}")))?;
        self.split(inputs, None);
        let mut built = Vec::with_capacity(CARS);
        self.each_car(|car, inputs| {
            built.push(car.build(start_time, inputs.values())?);
            Ok(())
        })?;
        Ok(format!(
            "train of {CARS} cars built, {} m apart; car 1: {}",
            self.spacing, built[0]
        ))
    }

    fn checkpoint(&self) -> Option<Self::Checkpoint> {
        self.cars.iter().map(|car| car.checkpoint()).collect()
    }

    fn rollback(&mut self, checkpoint: &Self::Checkpoint) -> Result<(), ModelFailure> {
        for (c, (car, saved)) in self.cars.iter_mut().zip(checkpoint).enumerate() {
            car.rollback(saved).map_err(|e| in_car(c, e))?;
        }
        Ok(())
    }

    fn begin_step(&mut self, t: f64, h: f64, inputs: &Inputs) -> Result<(), ModelFailure> {
        self.split(inputs.values(), Some(inputs.derivatives()));
        self.each_car(|car, inputs| car.begin_step(t, h, inputs))
    }

    fn substep(&mut self, _inputs: &Inputs, tau: f64, h: f64) -> Result<(), ModelFailure> {
        // The cars' inputs were copied in begin_step; the instance changes
        // none within the step.
        self.each_car(|car, inputs| car.substep(inputs, tau, h))
    }

    fn finish_step(&mut self, inputs: &[f64], h: f64, substeps: u64) -> Option<String> {
        self.split(inputs, None);
        let warnings: Vec<String> = (self.cars.iter_mut().zip(&self.car_inputs).enumerate())
            .filter_map(|(c, (car, inputs))| {
                let warning = car.finish_step(inputs.values(), h, substeps)?;
                Some(format!("car {}: {warning}", c + 1))
            })
            .collect();
        (!warnings.is_empty()).then(|| warnings.join("; "))
    }

    fn snapshot(&self) -> TrainSnapshot {
        TrainSnapshot {
            start_x: self.start_x,
            spacing: self.spacing,
            cars: self.cars.iter().map(|car| car.snapshot()).collect(),
        }
    }

    fn snapshot_has_model(snapshot: &TrainSnapshot) -> bool {
        snapshot
            .cars
            .first()
            .is_some_and(ForceInVehicle::snapshot_has_model)
    }

    fn restore(&mut self, saved: &TrainSnapshot) -> Result<(), ModelFailure> {
        if saved.cars.len() != CARS {
            return Err(ModelFailure::Invalid(format!(
                "the state holds {} cars, this FMU {CARS}",
                saved.cars.len()
            )));
        }
        // All or nothing: into copies first.
        let single = table_for(Interface::ForceIn);
        let mut cars: Vec<ForceInVehicle> =
            (0..CARS).map(|_| ForceInVehicle::new(&single)).collect();
        for (c, (car, snapshot)) in cars.iter_mut().zip(&saved.cars).enumerate() {
            car.restore(snapshot).map_err(|e| in_car(c, e))?;
        }
        self.cars = cars;
        self.start_x = saved.start_x;
        self.spacing = saved.spacing;
        Ok(())
    }

    fn write_snapshot(snapshot: &TrainSnapshot, w: &mut Writer) {
        w.f64(snapshot.start_x);
        w.f64(snapshot.spacing);
        w.u32(snapshot.cars.len() as u32);
        for car in &snapshot.cars {
            ForceInVehicle::write_snapshot(car, w);
        }
    }

    fn read_snapshot(
        r: &mut Reader<'_>,
        _table: &VariableTable<TrainBinding>,
    ) -> Result<TrainSnapshot, String> {
        let start_x = r.f64("vehicle.startX")?;
        let spacing = r.f64("train.carSpacing")?;
        if !(start_x.is_finite() && spacing.is_finite()) {
            return Err(format!(
                "vehicle.startX = {start_x} m or train.carSpacing = {spacing} m is not finite"
            ));
        }
        r.expect_len("cars", CARS)?;
        let single = table_for(Interface::ForceIn);
        let cars = (0..CARS)
            .map(|_| ForceInVehicle::read_snapshot(r, &single))
            .collect::<Result<_, _>>()?;
        Ok(TrainSnapshot {
            start_x,
            spacing,
            cars,
        })
    }
}
