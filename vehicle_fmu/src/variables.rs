//! The vehicle FMUs' variables. Value references: body outputs 1..=3;
//! wheel i (1-based) at 100 + 10 (i - 1) + k with k = 0 zRail, 1 eta
//! (inputs), 2 x, 3 F, 4 z (outputs), and in the force-in vehicle k = 3 F
//! an input and k = 5 v, 6 a outputs, and its input `track.time` at 900;
//! Real parameters 1000 + k, the run
//! settings first, then the half-car data; in the rail-in vehicle the
//! wheel flats' at 1901, 1902 and 1910 + i - 1, as in the contact track;
//! the Integer parameter `solver.maxSubsteps` 2000.

use fmi2::policy::{StepPolicy, MAX_SUBSTEPS_DESCRIPTION, MAX_SUBSTEPS_NAME};
use fmi2::variables::{
    parameter, unit, Causality, Initial, Kind, Start, Unit, Variability, Variable, VariableTable,
};
use track_subgrade::vehicle::WHEELS;
use track_subgrade::vehicle_settings::{VehicleParam, VehicleSettings, VEHICLE_DATA, VEHICLE_RUN};
use track_subgrade::wheel_flat::FlatField;

/// What a vehicle variable reads or writes; wheel indices are 0-based.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Binding {
    /// Real parameter k (value reference 1000 + k).
    Parameter(usize),
    /// Integer parameter `solver.maxSubsteps`.
    MaxSubsteps,
    /// Input `wheel[i].zRail`.
    RailZ(usize),
    /// Input `wheel[i].eta`.
    Eta(usize),
    /// Output `wheel[i].x`.
    WheelX(usize),
    /// Output `wheel[i].F` (an input of the force-in vehicle).
    WheelForce(usize),
    /// Output `wheel[i].z`.
    WheelZ(usize),
    /// Output `wheel[i].v` of the force-in vehicle.
    WheelV(usize),
    /// Output `wheel[i].a` of the force-in vehicle.
    WheelA(usize),
    /// Input `track.time` of the force-in vehicle.
    TrackTime,
    /// Output `body.z`.
    BodyZ,
    /// Output `body.a`.
    BodyA,
    /// Output `body.pitch`.
    BodyPitch,
    /// A wheel-flat parameter of the rail-in vehicle.
    Flat(FlatField),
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

/// Public name and description of each vehicle parameter.
pub fn public(key: VehicleParam) -> (&'static str, &'static str) {
    use VehicleParam::*;
    match key {
        Speed => ("vehicle.speed", "Running speed (default 250 km/h)"),
        StartX => ("vehicle.startX", "Position of the car-body centre along the track at t = 0"),
        Dt => ("solver.dt", "Internal time step; a communication step h is done in ceil(h / solver.dt) equal substeps"),
        BodyMass => ("vehicle.bodyMass", "Car body mass carried by one rail (half of 41600 kg)"),
        BodyPitchInertia => ("vehicle.bodyPitchInertia", "Car body pitch inertia, one rail (half of 2.08e6 kg m2; assumed, not in the paper)"),
        BogieMass => ("vehicle.bogieMass", "Bogie mass, one rail (half of 3200 kg)"),
        BogiePitchInertia => ("vehicle.bogiePitchInertia", "Bogie pitch inertia, one rail (half of 3.93e3 kg m2; assumed, not in the paper)"),
        WheelMass => ("vehicle.wheelMass", "Wheelset mass, one rail (half of 2000 kg)"),
        PrimaryK => ("vehicle.primary.k", "Primary suspension stiffness per axle box"),
        PrimaryC => ("vehicle.primary.c", "Primary suspension damping per axle box"),
        SecondaryK => ("vehicle.secondary.k", "Secondary suspension stiffness per bogie side"),
        SecondaryC => ("vehicle.secondary.c", "Secondary suspension damping per bogie side"),
        HalfBogieDistance => ("vehicle.halfBogieDistance", "Half distance between the bogie centres (assumed, not in the paper)"),
        HalfWheelbase => ("vehicle.halfWheelbase", "Half wheelbase of a bogie (assumed, not in the paper)"),
        WheelRadius => ("vehicle.wheelRadius", "Wheel radius, sets the Hertz coefficient G = 4.57e-8 R^-0.149 m/N^(2/3) (assumed, not in the paper)"),
    }
}

/// Public name of a vehicle parameter.
pub fn parameter_name(key: VehicleParam) -> &'static str {
    public(key).0
}

/// Number of Real parameters: the run settings, then the half-car data.
pub fn real_parameter_count() -> usize {
    VEHICLE_RUN.real.len() + VEHICLE_DATA.real.len()
}

/// Key and unit of Real parameter `k` (value reference 1000 + k).
pub fn real_parameter_key(k: usize) -> (VehicleParam, &'static str) {
    match VEHICLE_RUN.real.get(k) {
        Some(p) => (p.key, p.unit),
        None => {
            let p = &VEHICLE_DATA.real[k - VEHICLE_RUN.real.len()];
            (p.key, p.unit)
        }
    }
}

/// Reads Real parameter `k`.
pub fn real_parameter(k: usize, s: &VehicleSettings) -> f64 {
    match VEHICLE_RUN.real.get(k) {
        Some(p) => (p.get)(s),
        None => (VEHICLE_DATA.real[k - VEHICLE_RUN.real.len()].get)(&s.vehicle),
    }
}

/// Writes Real parameter `k`.
pub fn set_real_parameter(k: usize, s: &mut VehicleSettings, value: f64) {
    match VEHICLE_RUN.real.get(k) {
        Some(p) => (p.set)(s, value),
        None => (VEHICLE_DATA.real[k - VEHICLE_RUN.real.len()].set)(&mut s.vehicle, value),
    }
}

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

/// Value reference of the force-in vehicle's input `track.time`.
pub const TRACK_TIME_VR: u32 = 900;

/// Start value of `track.time`, s: the input is not connected.
pub const TRACK_TIME_UNSET: f64 = -1.0;

/// Which side of the wheel–rail contact a vehicle FMU takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    /// `VehicleCRH2C`: the rail in, the Hertz contact inside, forces out.
    RailIn,
    /// `VehicleCRH2CForceIn`: the forces of a track that holds the
    /// contact in, wheel motion out.
    ForceIn,
}

pub(crate) fn wheel_variables(i: usize, interface: Interface) -> Vec<Variable<Binding>> {
    let n = i + 1;
    let vr = |k: usize| (100 + 10 * i + k) as u32;
    let name = |suffix: &str| format!("wheel[{n}].{suffix}");
    let x = real(
        name("x"),
        vr(2),
        Causality::Output,
        "m",
        format!("Position of wheel {n} along the track (wheel 1 leads)"),
        Binding::WheelX(i),
    );
    let z = real(
        name("z"),
        vr(4),
        Causality::Output,
        "m",
        format!("Displacement of wheelset {n} (downward positive, from the unloaded vehicle)"),
        Binding::WheelZ(i),
    );
    match interface {
        Interface::RailIn => vec![
            real(name("zRail"), vr(0), Causality::Input, "m", format!("Rail displacement under wheel {n} (downward positive)"), Binding::RailZ(i)),
            real(name("eta"), vr(1), Causality::Input, "m", format!("Vertical track irregularity under wheel {n} (downward positive); the rail top is zRail + eta"), Binding::Eta(i)),
            x,
            real(name("F"), vr(3), Causality::Output, "N", format!("Wheel-rail force of wheel {n} on the rail (downward positive), Hertzian"), Binding::WheelForce(i)),
            z,
        ],
        Interface::ForceIn => vec![
            real(name("zRail"), vr(0), Causality::Input, "m", format!("Rail displacement under wheel {n} (downward positive), read only for the static state before the first step"), Binding::RailZ(i)),
            real(name("eta"), vr(1), Causality::Input, "m", format!("Vertical track irregularity under wheel {n} (downward positive), read only for the static state before the first step"), Binding::Eta(i)),
            x,
            real(name("F"), vr(3), Causality::Input, "N", format!("Wheel-rail force of wheel {n} on the rail (downward positive): over a step it follows its input derivative, or else the line through its values at the last two communication points"), Binding::WheelForce(i)),
            z,
            real(name("v"), vr(5), Causality::Output, "m/s", format!("Vertical velocity of wheelset {n} (downward positive)"), Binding::WheelV(i)),
            real(name("a"), vr(6), Causality::Output, "m/s2", format!("Vertical acceleration of wheelset {n} (downward positive)"), Binding::WheelA(i)),
        ],
    }
}

/// The parameter of wheel-flat `field`, m, starting at `start` m.
pub(crate) fn flat_variable(field: FlatField, start: f64) -> Variable<Binding> {
    parameter(
        &field.name(),
        field.value_reference(),
        Kind::Real,
        "m",
        &field.description(),
        Start::Real(start),
        Binding::Flat(field),
    )
}

/// The table of `VehicleCRH2C`.
pub fn table() -> VariableTable<Binding> {
    table_for(Interface::RailIn)
}

/// The table of the vehicle FMU with `interface`.
pub fn table_for(interface: Interface) -> VariableTable<Binding> {
    let defaults = VehicleSettings::default();
    let mut variables = vec![
        real("body.z".into(), 1, Causality::Output, "m", "Car body vertical displacement at its centre (downward positive, from the unloaded vehicle)".into(), Binding::BodyZ),
        real("body.a".into(), 2, Causality::Output, "m/s2", "Car body vertical acceleration at its centre (downward positive)".into(), Binding::BodyA),
        real("body.pitch".into(), 3, Causality::Output, "rad", "Car body pitch angle (positive nose down)".into(), Binding::BodyPitch),
    ];
    variables.extend((0..WHEELS).flat_map(|i| wheel_variables(i, interface)));
    if interface == Interface::ForceIn {
        let mut time = real(
            "track.time".into(),
            TRACK_TIME_VR,
            Causality::Input,
            "s",
            "Time the wheel[i].F inputs hold for: connect the contact track's track.time. Equal to the step's start t (a Jacobi master), the forces are extrapolated over the step; equal to its end t + h (a Gauss-Seidel master that steps the track first), they go along the line from the last step's values to these; at its start value -1, not connected, as at t".into(),
            Binding::TrackTime,
        );
        time.start = Some(Start::Real(TRACK_TIME_UNSET));
        variables.push(time);
    }
    variables.extend((0..real_parameter_count()).map(|k| {
        let (key, unit) = real_parameter_key(k);
        let (name, description) = public(key);
        parameter(
            name,
            1000 + k,
            Kind::Real,
            unit,
            description,
            Start::Real(real_parameter(k, &defaults)),
            Binding::Parameter(k),
        )
    }));
    if interface == Interface::RailIn {
        variables.extend(
            FlatField::all(WHEELS).map(|field| flat_variable(field, defaults.flats.get(field))),
        );
    }
    variables.push(parameter(
        MAX_SUBSTEPS_NAME,
        2000,
        Kind::Integer,
        "",
        MAX_SUBSTEPS_DESCRIPTION,
        Start::Integer(StepPolicy::default().max_substeps),
        Binding::MaxSubsteps,
    ));
    let model = match interface {
        Interface::RailIn => "VehicleCRH2C",
        Interface::ForceIn => "VehicleCRH2CForceIn",
    };
    VariableTable::from_variables(model, UNITS, variables)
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
        // 15 Real parameters, the flats' 2 + 4 and solver.maxSubsteps; the
        // force-in vehicle has no flats.
        assert_eq!(t.variables.iter().filter(|v| v.vr >= 1000).count(), 22);
        let force_in = table_for(Interface::ForceIn);
        assert_eq!(
            force_in.variables.iter().filter(|v| v.vr >= 1000).count(),
            16
        );
    }
}
