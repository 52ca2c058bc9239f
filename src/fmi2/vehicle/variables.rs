//! The vehicle FMU's variables. Value references: body outputs 1..=3;
//! wheel i (1-based) at 100 + 10 (i - 1) + k with k = 0 zRail, 1 eta
//! (inputs), 2 x, 3 F, 4 z (outputs); Real parameters 1000 + index in
//! [`PARAMETERS`]; the Integer parameter `solver.maxSubsteps` 2000.

use super::settings::VehicleSettings;
use crate::fmi2::variables::{
    parameter, unit, Causality, Initial, Kind, Start, Unit, Variability, Variable, VariableTable,
};
use crate::vehicle::WHEELS;

/// What a vehicle variable reads or writes; wheel indices are 0-based.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Binding {
    /// Index into [`PARAMETERS`].
    Parameter(usize),
    /// Integer parameter `solver.maxSubsteps`.
    MaxSubsteps,
    /// Input `wheel[i].zRail`.
    RailZ(usize),
    /// Input `wheel[i].eta`.
    Eta(usize),
    /// Output `wheel[i].x`.
    WheelX(usize),
    /// Output `wheel[i].F`.
    WheelForce(usize),
    /// Output `wheel[i].z`.
    WheelZ(usize),
    /// Output `body.z`.
    BodyZ,
    /// Output `body.a`.
    BodyA,
    /// Output `body.pitch`.
    BodyPitch,
}

/// Every unit a vehicle variable uses.
pub const UNITS: &[Unit] = &[
    unit("m", 0, 1, 0),
    unit("m/s", 0, 1, -1),
    unit("m/s2", 0, 1, -2),
    unit("rad", 0, 0, 0),
    unit("s", 0, 0, 1),
    unit("kg", 1, 0, 0),
    unit("kg.m2", 1, 2, 0),
    unit("N", 1, 1, -2),
    unit("N/m", 1, 0, -2),
    unit("N.s/m", 1, 0, -1),
];

/// A Real parameter of the vehicle FMU.
pub struct Parameter {
    /// Public (FMI) name, as in `VehicleParams::validate`.
    pub name: &'static str,
    /// SI unit.
    pub unit: &'static str,
    /// Meaning; values not in the paper say "assumed".
    pub description: &'static str,
    /// Reads the value.
    pub get: fn(&VehicleSettings) -> f64,
    /// Writes the value.
    pub set: fn(&mut VehicleSettings, f64),
}

macro_rules! param {
    ($name:literal, $unit:literal, $description:literal, $($field:ident).+) => {
        Parameter {
            name: $name,
            unit: $unit,
            description: $description,
            get: |s| s.$($field).+,
            set: |s, v| s.$($field).+ = v,
        }
    };
}

/// The Real parameters, in value-reference order.
pub const PARAMETERS: &[Parameter] = &[
    param!("vehicle.speed", "m/s", "Running speed (default 250 km/h)", speed),
    param!("vehicle.startX", "m", "Position of the car-body centre along the track at t = 0", start_x),
    param!("solver.dt", "s", "Internal time step; a communication step h is done in ceil(h / solver.dt) equal substeps", dt),
    param!("vehicle.bodyMass", "kg", "Car body mass carried by one rail (half of 41600 kg)", vehicle.body_mass),
    param!("vehicle.bodyPitchInertia", "kg.m2", "Car body pitch inertia, one rail (half of 2.08e6 kg m2; assumed, not in the paper)", vehicle.body_pitch_inertia),
    param!("vehicle.bogieMass", "kg", "Bogie mass, one rail (half of 3200 kg)", vehicle.bogie_mass),
    param!("vehicle.bogiePitchInertia", "kg.m2", "Bogie pitch inertia, one rail (half of 3.93e3 kg m2; assumed, not in the paper)", vehicle.bogie_pitch_inertia),
    param!("vehicle.wheelMass", "kg", "Wheelset mass, one rail (half of 2000 kg)", vehicle.wheel_mass),
    param!("vehicle.primary.k", "N/m", "Primary suspension stiffness per axle box", vehicle.primary_stiffness),
    param!("vehicle.primary.c", "N.s/m", "Primary suspension damping per axle box", vehicle.primary_damping),
    param!("vehicle.secondary.k", "N/m", "Secondary suspension stiffness per bogie side", vehicle.secondary_stiffness),
    param!("vehicle.secondary.c", "N.s/m", "Secondary suspension damping per bogie side", vehicle.secondary_damping),
    param!("vehicle.halfBogieDistance", "m", "Half distance between the bogie centres (assumed, not in the paper)", vehicle.half_bogie_distance),
    param!("vehicle.halfWheelbase", "m", "Half wheelbase of a bogie (assumed, not in the paper)", vehicle.half_wheelbase),
    param!("vehicle.wheelRadius", "m", "Wheel radius, sets the Hertz coefficient G = 4.57e-8 R^-0.149 m/N^(2/3) (assumed, not in the paper)", vehicle.wheel_radius),
];

fn real(
    name: String,
    vr: u32,
    causality: Causality,
    unit: &'static str,
    description: String,
    binding: Binding,
) -> Variable<Binding> {
    let input = causality == Causality::Input;
    Variable {
        name,
        vr,
        kind: Kind::Real,
        causality,
        variability: Variability::Continuous,
        initial: if input {
            Initial::Unspecified
        } else {
            Initial::Calculated
        },
        unit,
        description,
        start: input.then_some(Start::Real(0.0)),
        binding,
    }
}

fn wheel_variables(i: usize) -> [Variable<Binding>; 5] {
    let n = i + 1;
    let vr = |k: usize| (100 + 10 * i + k) as u32;
    let name = |suffix: &str| format!("wheel[{n}].{suffix}");
    [
        real(name("zRail"), vr(0), Causality::Input, "m", format!("Rail displacement under wheel {n} (downward positive)"), Binding::RailZ(i)),
        real(name("eta"), vr(1), Causality::Input, "m", format!("Vertical track irregularity under wheel {n} (downward positive); the rail top is zRail + eta"), Binding::Eta(i)),
        real(name("x"), vr(2), Causality::Output, "m", format!("Position of wheel {n} along the track (wheel 1 leads)"), Binding::WheelX(i)),
        real(name("F"), vr(3), Causality::Output, "N", format!("Wheel-rail force of wheel {n} on the rail (downward positive), Hertzian"), Binding::WheelForce(i)),
        real(name("z"), vr(4), Causality::Output, "m", format!("Displacement of wheelset {n} (downward positive, from the unloaded vehicle)"), Binding::WheelZ(i)),
    ]
}

/// The vehicle FMU's table.
pub fn table() -> VariableTable<Binding> {
    let defaults = VehicleSettings::default();
    let mut variables = vec![
        real("body.z".into(), 1, Causality::Output, "m", "Car body vertical displacement at its centre (downward positive, from the unloaded vehicle)".into(), Binding::BodyZ),
        real("body.a".into(), 2, Causality::Output, "m/s2", "Car body vertical acceleration at its centre (downward positive)".into(), Binding::BodyA),
        real("body.pitch".into(), 3, Causality::Output, "rad", "Car body pitch angle (positive nose down)".into(), Binding::BodyPitch),
    ];
    variables.extend((0..WHEELS).flat_map(wheel_variables));
    variables.extend(PARAMETERS.iter().enumerate().map(|(k, p)| {
        parameter(
            p.name,
            1000 + k,
            Kind::Real,
            p.unit,
            p.description,
            Start::Real((p.get)(&defaults)),
            Binding::Parameter(k),
        )
    }));
    variables.push(parameter(
        "solver.maxSubsteps",
        2000,
        Kind::Integer,
        "",
        "Largest number of substeps in one communication step; a longer step is refused before it starts",
        Start::Integer(defaults.max_substeps),
        Binding::MaxSubsteps,
    ));
    VariableTable::from_variables("VehicleCRH2C", WHEELS, UNITS, variables)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_references_are_unique_and_units_declared() {
        let t = table();
        assert!(t.variables.windows(2).all(|w| w[0].vr < w[1].vr));
        let mut names: Vec<_> = t.variables.iter().map(|v| v.name.as_str()).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), t.variables.len());
        for v in &t.variables {
            let dimensionless = v.unit.is_empty();
            assert!(
                dimensionless || UNITS.iter().any(|u| u.name == v.unit),
                "{}",
                v.name
            );
        }
        assert_ne!(
            t.guid(),
            crate::fmi2::variables::VariableTable::new(4).guid()
        );
    }
}
