//! A train of `CARS` cars of one kind, one behind the other,
//! `train.carSpacing` apart (the distance between like wheels of
//! neighbouring cars): [`ForceInTrain`] of the force-in cars of
//! [`ForceInVehicle`] (`VehicleCRH2CForceIn`), [`RailInTrain`] of the
//! rail-in cars of [`VehicleFmu`] (`VehicleCRH2C`). The cars share their
//! parameters and are coupled only through the track: the couplers carry
//! no vertical force, as is usual in vertical vehicle–track dynamics. Each
//! car is the single-car model, unchanged, fed its own wheels' inputs (and
//! the common `track.time` of the force-in car), so a train of one car is
//! the single-car FMU and car k of a train is that FMU started (k - 1)
//! `train.carSpacing` behind.
//!
//! Variables: `wheel[i]` for i = 1..4 CARS at the single car's value
//! references (100 + 10 (i - 1) + k), `car[c].body.z`, `.a`, `.pitch` at
//! 3 (c - 1) + 1..3, the parameters as in the single car, `vehicle.startX`
//! being car 1's, `wheel[i].flat.depth` of the rail-in car for every
//! wheel of the train (1910 + i - 1), and `train.carSpacing` at 1900.

use fmi2::bytes::{Reader, Writer};
use fmi2::error::ModelFailure;
use fmi2::inputs::Inputs;
use fmi2::model::Fmu2Model;
use fmi2::variables::{parameter, Kind, Start, Variable, VariableTable};
use track_subgrade::vehicle::WHEELS;
use track_subgrade::vehicle_settings::{VehicleParam, VehicleSettings};

use track_subgrade::wheel_flat::FlatField;

use crate::force_in_model::ForceInVehicle;
use crate::model::VehicleFmu;
use crate::variables::{flat_variable, real_parameter_count, real_parameter_key, table_for};
use crate::variables::{wheel_variables, Binding, Interface, UNITS};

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
/// car i / 4 (0-based), and so is the depth of its flat; the other
/// parameters and `track.time` are shared. None for the body outputs,
/// which every car has.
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
        Binding::Flat(FlatField::Depth(i)) => Some(TrainBinding::Car(
            i / WHEELS,
            Binding::Flat(FlatField::Depth(i % WHEELS)),
        )),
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

/// The variable table of a train of `cars` cars with `interface`.
pub fn train_table(interface: Interface, cars: usize) -> VariableTable<TrainBinding> {
    let single = table_for(interface);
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
            Binding::Flat(FlatField::Length | FlatField::X) => {
                variables.push(relabel(v, TrainBinding::Shared(v.binding)));
            }
            // The wheels and their flats' depths are made below, for the
            // whole train.
            _ => {}
        }
    }
    for i in 0..WHEELS * cars {
        variables.extend(
            wheel_variables(i, interface)
                .iter()
                .filter_map(|v| Some(relabel(v, train_binding(v.binding)?))),
        );
    }
    if interface == Interface::RailIn {
        // Every car starts with the single car's flats.
        let flats = VehicleSettings::default().flats;
        let depths = (0..WHEELS * cars)
            .map(|i| flat_variable(FlatField::Depth(i), flats.get(FlatField::Depth(i % WHEELS))));
        variables.extend(depths.filter_map(|v| Some(relabel(&v, train_binding(v.binding)?))));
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
    VariableTable::from_variables(single.model, UNITS, variables)
}

/// A single-car model of this crate that a train is made of.
pub trait Car: Fmu2Model<Binding = Binding> {
    /// The car's interface, which gives its variable table.
    const INTERFACE: Interface;
    /// The saved-state tag of a train of these cars.
    const TRAIN_STATE_MAGIC: &'static [u8; 8];
    /// The car's wheel positions relative to its centre, m (wheel 1 first).
    fn wheel_offsets(&self) -> [f64; WHEELS];
}

impl Car for ForceInVehicle {
    const INTERFACE: Interface = Interface::ForceIn;
    const TRAIN_STATE_MAGIC: &'static [u8; 8] = b"VTFMUST\0";

    fn wheel_offsets(&self) -> [f64; WHEELS] {
        self.vehicle.settings.vehicle.wheel_offsets()
    }
}

impl Car for VehicleFmu {
    const INTERFACE: Interface = Interface::RailIn;
    const TRAIN_STATE_MAGIC: &'static [u8; 8] = b"VRFMUST\0";

    fn wheel_offsets(&self) -> [f64; WHEELS] {
        self.settings.vehicle.wheel_offsets()
    }
}

/// A train of `CARS` force-in cars, `VehicleCRH2CForceIn` with a
/// `cars-N` feature.
pub type ForceInTrain<const CARS: usize> = Train<ForceInVehicle, CARS>;
/// A train of `CARS` rail-in cars, `VehicleCRH2C` with a `cars-N`
/// feature.
pub type RailInTrain<const CARS: usize> = Train<VehicleFmu, CARS>;

/// A train of `CARS` cars of kind `C`.
pub struct Train<C: Car, const CARS: usize> {
    cars: Vec<C>,
    /// Each car's inputs in its own slots, copied from the train's.
    car_inputs: Vec<Inputs>,
    /// Per car, the train's input slot of each of the car's input slots.
    input_slots: Vec<Vec<usize>>,
    /// `vehicle.startX` of car 1, m.
    start_x: f64,
    /// `train.carSpacing`, m.
    spacing: f64,
}

/// The train's part of a saved state, with cars' snapshots `S`.
#[derive(Debug, Clone, PartialEq)]
pub struct TrainSnapshot<S> {
    /// `vehicle.startX` of car 1, m.
    pub start_x: f64,
    /// `train.carSpacing`, m.
    pub spacing: f64,
    /// Each car's.
    pub cars: Vec<S>,
}

/// `failure` of car `car` (0-based), with the car named and its wheels'
/// variables by their names in the train.
fn in_car(car: usize, failure: ModelFailure) -> ModelFailure {
    let named = |m: String| format!("car {}: {}", car + 1, train_wheel_names(&m, car));
    match failure {
        ModelFailure::Invalid(m) => ModelFailure::Invalid(named(m)),
        ModelFailure::Diverged(m) => ModelFailure::Diverged(named(m)),
    }
}

/// `message` of car `car` (0-based) with each `wheel[i]` of the car
/// renamed to the train's `wheel[4 car + i]`.
fn train_wheel_names(message: &str, car: usize) -> String {
    let mut out = String::with_capacity(message.len());
    let mut rest = message;
    while let Some(at) = rest.find("wheel[") {
        let (before, after) = rest.split_at(at + "wheel[".len());
        out.push_str(before);
        let digits = after.bytes().take_while(u8::is_ascii_digit).count();
        match after[..digits].parse::<usize>() {
            Ok(i) if after[digits..].starts_with(']') => {
                out.push_str(&(WHEELS * car + i).to_string());
            }
            _ => out.push_str(&after[..digits]),
        }
        rest = &after[digits..];
    }
    out.push_str(rest);
    out
}

/// Per car of `cars`, the input slot in `train` of each of the car's input
/// slots in `single`: the train's input bound to that car's variable, or
/// else the shared one.
fn input_slots(
    single: &VariableTable<Binding>,
    train: &VariableTable<TrainBinding>,
    cars: usize,
) -> Vec<Vec<usize>> {
    let slot_of = |binding: TrainBinding| {
        let v = train.variables.iter().find(|v| v.binding == binding)?;
        train.input_slot(v.vr)
    };
    (0..cars)
        .map(|c| {
            (single.variables.iter())
                .filter(|v| single.input_slot(v.vr).is_some())
                .map(|v| {
                    slot_of(TrainBinding::Car(c, v.binding))
                        .or_else(|| slot_of(TrainBinding::Shared(v.binding)))
                        .expect("every input of a car is an input of the train")
                })
                .collect()
        })
        .collect()
}

impl<C: Car, const CARS: usize> Train<C, CARS> {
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
        for (inputs, slots) in self.car_inputs.iter_mut().zip(&self.input_slots) {
            for (s, &slot) in slots.iter().enumerate() {
                inputs.set(s, values[slot]);
                inputs.set_derivative(s, derivatives.map_or(0.0, |d| d[slot]));
            }
        }
    }

    /// `train.carSpacing` refused unless the cars' wheels keep their order.
    fn check_spacing(&self) -> Result<(), ModelFailure> {
        let offsets = self.cars[0].wheel_offsets();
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
        mut f: impl FnMut(&mut C, &Inputs) -> Result<(), ModelFailure>,
    ) -> Result<(), ModelFailure> {
        for (c, (car, inputs)) in self.cars.iter_mut().zip(&self.car_inputs).enumerate() {
            f(car, inputs).map_err(|e| in_car(c, e))?;
        }
        Ok(())
    }
}

impl<C: Car, const CARS: usize> Fmu2Model for Train<C, CARS> {
    type Binding = TrainBinding;
    type Snapshot = TrainSnapshot<C::Snapshot>;
    type Checkpoint = Vec<C::Checkpoint>;

    const MODEL_IDENTIFIER: &'static str = C::MODEL_IDENTIFIER;
    const STATE_MAGIC: &'static [u8; 8] = C::TRAIN_STATE_MAGIC;

    fn table() -> VariableTable<TrainBinding> {
        train_table(C::INTERFACE, CARS)
    }

    fn new(table: &VariableTable<TrainBinding>) -> Self {
        let single = table_for(C::INTERFACE);
        let mut train = Self {
            cars: (0..CARS).map(|_| C::new(&single)).collect(),
            car_inputs: (0..CARS).map(|_| Inputs::new(&single)).collect(),
            input_slots: input_slots(&single, table, CARS),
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
            TrainBinding::Car(c, b) => self.cars[c].set_real(b, value),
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

    fn snapshot(&self) -> Self::Snapshot {
        TrainSnapshot {
            start_x: self.start_x,
            spacing: self.spacing,
            cars: self.cars.iter().map(|car| car.snapshot()).collect(),
        }
    }

    fn snapshot_has_model(snapshot: &Self::Snapshot) -> bool {
        snapshot.cars.first().is_some_and(C::snapshot_has_model)
    }

    fn restore(&mut self, saved: &Self::Snapshot) -> Result<(), ModelFailure> {
        if saved.cars.len() != CARS {
            return Err(ModelFailure::Invalid(format!(
                "the state holds {} cars, this FMU {CARS}",
                saved.cars.len()
            )));
        }
        // All or nothing: into copies first.
        let single = table_for(C::INTERFACE);
        let mut cars: Vec<C> = (0..CARS).map(|_| C::new(&single)).collect();
        for (c, (car, snapshot)) in cars.iter_mut().zip(&saved.cars).enumerate() {
            car.restore(snapshot).map_err(|e| in_car(c, e))?;
        }
        self.cars = cars;
        self.start_x = saved.start_x;
        self.spacing = saved.spacing;
        Ok(())
    }

    fn write_snapshot(snapshot: &Self::Snapshot, w: &mut Writer) {
        w.f64(snapshot.start_x);
        w.f64(snapshot.spacing);
        w.u32(snapshot.cars.len() as u32);
        for car in &snapshot.cars {
            C::write_snapshot(car, w);
        }
    }

    fn read_snapshot(
        r: &mut Reader<'_>,
        _table: &VariableTable<TrainBinding>,
    ) -> Result<Self::Snapshot, String> {
        let start_x = r.f64("vehicle.startX")?;
        let spacing = r.f64("train.carSpacing")?;
        if !(start_x.is_finite() && spacing.is_finite()) {
            return Err(format!(
                "vehicle.startX = {start_x} m or train.carSpacing = {spacing} m is not finite"
            ));
        }
        r.expect_len("cars", CARS)?;
        let single = table_for(C::INTERFACE);
        let cars = (0..CARS)
            .map(|_| C::read_snapshot(r, &single))
            .collect::<Result<_, _>>()?;
        Ok(TrainSnapshot {
            start_x,
            spacing,
            cars,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cars_wheels_take_their_numbers_in_the_train() {
        assert_eq!(
            train_wheel_names("wheel[2].flat.depth and wheel[4].F", 2),
            "wheel[10].flat.depth and wheel[12].F"
        );
        assert_eq!(
            train_wheel_names("wheel[x] wheel[3 wheel[", 1),
            "wheel[x] wheel[3 wheel["
        );
        assert_eq!(train_wheel_names("no wheel here", 5), "no wheel here");
    }
}
