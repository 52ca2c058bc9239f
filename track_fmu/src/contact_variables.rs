//! The variables of `TrackSubgradeContact`, the track with the wheel–rail
//! contact inside: value references as the force-in track's (monitoring
//! outputs 1..=9, wheel i at 100 + 10 (i - 1) + k, parameters from 1000),
//! with k = 1 the contact force `wheel[i].F` (an output here) and k = 5 the
//! wheel displacement `wheel[i].zWheel` (an input); `wheel.radius` at 1900.

use fmi2::variables::{parameter, Kind, Start, VariableTable};

use crate::variables::{
    monitor_variables, parameter_variables, wheel_variables, Binding, Interface, UNITS,
};

/// Default wheel radius, m: the vehicle FMU's, an assumption (the paper
/// gives the Hertz law, not the radius).
pub const DEFAULT_WHEEL_RADIUS: f64 = 0.43;

/// The contact track's table for `wheels` wheels.
pub fn contact_table(wheels: usize) -> VariableTable<Binding> {
    let mut variables = monitor_variables();
    variables.extend((0..wheels).flat_map(|i| wheel_variables(i, Interface::Contact)));
    variables.extend(parameter_variables());
    variables.push(parameter(
        "wheel.radius",
        1900,
        Kind::Real,
        "m",
        "Wheel radius, sets the Hertz coefficient G = 4.57e-8 R^-0.149 m/N^(2/3) of the contact (assumed, not in the paper)",
        Start::Real(DEFAULT_WHEEL_RADIUS),
        Binding::WheelRadius,
    ));
    VariableTable::from_variables("TrackSubgradeContact", UNITS, variables)
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2::variables::Causality;

    #[test]
    fn forces_are_outputs_and_wheel_displacements_inputs() {
        let t = contact_table(4);
        assert!(t.variables.windows(2).all(|w| w[0].vr < w[1].vr));
        let f = t.by_name("wheel[2].F").expect("F");
        assert_eq!((f.vr, f.causality), (111, Causality::Output));
        let z = t.by_name("wheel[2].zWheel").expect("zWheel");
        assert_eq!((z.vr, z.causality), (115, Causality::Input));
        // Inputs in slot order: x, zWheel, vWheel, aWheel per wheel.
        assert_eq!(t.input_slot(115), Some(5));
        let a = t.by_name("wheel[2].aWheel").expect("aWheel");
        assert_eq!((a.vr, t.input_slot(a.vr)), (117, Some(7)));
        assert_ne!(t.guid(), crate::variables::table(4).guid());
    }
}
