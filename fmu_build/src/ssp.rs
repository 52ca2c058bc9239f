//! SystemStructure.ssd (SSP 1.0) of the two shipped systems:
//! `VehicleTrack.ssp` (VehicleCRH2C on TrackSubgrade, the contact in the
//! vehicle) and `VehicleTrackContact.ssp` (VehicleCRH2CForceIn on
//! TrackSubgradeContact, the contact in the track), wheel by wheel.
//! Connectors and connections are taken from the variable tables (matched
//! by what each variable is bound to, not by spelling), so a system cannot
//! name a variable the FMUs lack.

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;
use std::io;

use fmi2::variables::{Causality, Unit, VariableTable};
use track_fmu::variables::{table as track_table, Binding as TrackBinding};
use vehicle_fmu::variables::{self as vehicle, Binding as VehicleBinding, Interface};

/// Element name of the track component.
pub const TRACK: &str = "track";
/// Element name of the vehicle component.
pub const VEHICLE: &str = "vehicle";
/// Stop time of the DefaultExperiment, s: the FMUs' own.
pub const STOP: f64 = crate::model_description::DEFAULT_STOP;

// libcosim matches elements by these literal prefixes (it resolves no
// namespaces), so the prefixes must stay ssd, ssc, ssv and osp.
const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
// libcosim reads its fixed step from this vendor annotation; SSP 1.0 itself
// has no element for a step size.
const NS_OSP: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";

/// What sets a shipped system apart: its name and the step its fixed-step
/// exchange is stable at. Every component gets only `solver.dt` = `step`
/// from the system; the case itself (track, defect, speed, start) keeps
/// the FMUs' defaults, which put the car 30 m before the monitoring
/// section of the 500 m track.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SystemKind {
    /// Name of the system and of the `.ssp` file (without extension).
    pub name: &'static str,
    /// What the system is.
    pub description: &'static str,
    /// `solver.dt` bound in both FMUs and the communication step, s.
    pub step: f64,
}

/// VehicleCRH2C on TrackSubgrade. Jacobi exchange (what fixed-step SSP
/// players do) is stable only with `solver.dt` = h = 2.5e-5 s
/// (docs/coupling.md, measured by study/explicit_limit.py).
pub const VEHICLE_TRACK: SystemKind = SystemKind {
    name: "VehicleTrack",
    description: "VehicleCRH2C car on the TrackSubgrade slab track, coupled wheel by wheel",
    step: 2.5e-5,
};

/// VehicleCRH2CForceIn on TrackSubgradeContact: with the contact in the
/// track, Jacobi exchange is stable at the default `solver.dt` = h = 1e-4 s
/// (docs/coupling.md).
pub const VEHICLE_TRACK_CONTACT: SystemKind = SystemKind {
    name: "VehicleTrackContact",
    description: "VehicleCRH2CForceIn car on the TrackSubgradeContact slab track, which solves the wheel-rail contact, coupled wheel by wheel",
    step: 1e-4,
};

/// Path of an FMU inside the `.ssp` archive, from its model identifier.
pub fn source(model_identifier: &str) -> String {
    format!("resources/{model_identifier}.fmu")
}

/// One connection, output `start` of element `from` to input `end` of `to`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Connection {
    /// Element whose output is read.
    pub from: &'static str,
    /// Output variable name.
    pub start: String,
    /// Element whose input is set.
    pub to: &'static str,
    /// Input variable name.
    pub end: String,
}

fn name_of<B: PartialEq + std::fmt::Debug>(
    table: &VariableTable<B>,
    binding: B,
) -> io::Result<String> {
    table
        .variables
        .iter()
        .find(|v| v.binding == binding)
        .map(|v| v.name.clone())
        .ok_or_else(|| {
            io::Error::other(format!("{}: no variable bound to {binding:?}", table.model))
        })
}

/// The number of wheels of a table: its variables bound to a wheel position.
fn wheel_count<B>(table: &VariableTable<B>, is_position: impl Fn(&B) -> bool) -> usize {
    table
        .variables
        .iter()
        .filter(|v| is_position(&v.binding))
        .count()
}

fn track_wheels(track: &VariableTable<TrackBinding>) -> usize {
    wheel_count(track, |b| matches!(b, TrackBinding::WheelX(_)))
}

fn vehicle_wheels(vehicle: &VariableTable<VehicleBinding>) -> usize {
    wheel_count(vehicle, |b| matches!(b, VehicleBinding::WheelX(_)))
}

/// A signal of wheel w: from the vehicle to the track or back.
enum Link {
    ToTrack(VehicleBinding, TrackBinding),
    ToVehicle(TrackBinding, VehicleBinding),
}

/// The connections of every wheel, from its links.
fn wheel_connections(
    track: &VariableTable<TrackBinding>,
    vehicle: &VariableTable<VehicleBinding>,
    links: impl Fn(usize) -> Vec<Link>,
) -> io::Result<Vec<Connection>> {
    let wheels = track_wheels(track);
    if wheels != vehicle_wheels(vehicle) {
        return Err(io::Error::other(format!(
            "the track has {} wheels, the vehicle {}",
            wheels,
            vehicle_wheels(vehicle)
        )));
    }
    let mut all = Vec::new();
    for w in 0..wheels {
        for link in links(w) {
            all.push(match link {
                Link::ToTrack(from, to) => Connection {
                    from: VEHICLE,
                    start: name_of(vehicle, from)?,
                    to: TRACK,
                    end: name_of(track, to)?,
                },
                Link::ToVehicle(from, to) => Connection {
                    from: TRACK,
                    start: name_of(track, from)?,
                    to: VEHICLE,
                    end: name_of(vehicle, to)?,
                },
            });
        }
    }
    Ok(all)
}

/// VehicleTrack: position and force from the vehicle to the track, rail
/// displacement and irregularity back.
pub fn connections(
    track: &VariableTable<TrackBinding>,
    vehicle: &VariableTable<VehicleBinding>,
) -> io::Result<Vec<Connection>> {
    wheel_connections(track, vehicle, |w| {
        vec![
            Link::ToTrack(VehicleBinding::WheelX(w), TrackBinding::WheelX(w)),
            Link::ToTrack(VehicleBinding::WheelForce(w), TrackBinding::WheelForce(w)),
            Link::ToVehicle(TrackBinding::WheelZ(w), VehicleBinding::RailZ(w)),
            Link::ToVehicle(TrackBinding::WheelEta(w), VehicleBinding::Eta(w)),
        ]
    })
}

/// VehicleTrackContact: position, wheel displacement, velocity and
/// acceleration from the vehicle to the track; force, and for the static
/// start rail displacement and irregularity, back; and the track's time,
/// which tells the vehicle whether the forces are of its step's start or
/// end.
pub fn contact_connections(
    track: &VariableTable<TrackBinding>,
    vehicle: &VariableTable<VehicleBinding>,
) -> io::Result<Vec<Connection>> {
    let mut all = wheel_connections(track, vehicle, |w| {
        vec![
            Link::ToTrack(VehicleBinding::WheelX(w), TrackBinding::WheelX(w)),
            Link::ToTrack(
                VehicleBinding::WheelZ(w),
                TrackBinding::WheelDisplacement(w),
            ),
            Link::ToTrack(VehicleBinding::WheelV(w), TrackBinding::WheelVelocity(w)),
            Link::ToTrack(
                VehicleBinding::WheelA(w),
                TrackBinding::WheelAcceleration(w),
            ),
            Link::ToVehicle(TrackBinding::ContactForce(w), VehicleBinding::WheelForce(w)),
            Link::ToVehicle(TrackBinding::WheelZ(w), VehicleBinding::RailZ(w)),
            Link::ToVehicle(TrackBinding::WheelEta(w), VehicleBinding::Eta(w)),
        ]
    })?;
    all.push(Connection {
        from: TRACK,
        start: name_of(track, TrackBinding::Time)?,
        to: VEHICLE,
        end: name_of(vehicle, VehicleBinding::TrackTime)?,
    });
    Ok(all)
}

/// The SystemStructure.ssd of VehicleTrack.ssp: the vehicle on the track
/// FMU with as many wheels (4, the default build).
pub fn generate() -> io::Result<String> {
    let vehicle = vehicle::table();
    let track = track_table(vehicle_wheels(&vehicle));
    let links = connections(&track, &vehicle)?;
    generate_for(VEHICLE_TRACK, &track, &vehicle, &links)
}

/// The SystemStructure.ssd of VehicleTrackContact.ssp.
pub fn generate_contact() -> io::Result<String> {
    let vehicle = vehicle::table_for(Interface::ForceIn);
    let track = track_fmu::contact_table(vehicle_wheels(&vehicle));
    let links = contact_connections(&track, &vehicle)?;
    generate_for(VEHICLE_TRACK_CONTACT, &track, &vehicle, &links)
}

fn generate_for(
    kind: SystemKind,
    track: &VariableTable<TrackBinding>,
    vehicle: &VariableTable<VehicleBinding>,
    links: &[Connection],
) -> io::Result<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let generator = format!("fmu_build {}", env!("CARGO_PKG_VERSION"));
    w.create_element("ssd:SystemStructureDescription")
        .with_attributes([
            ("xmlns:ssd", NS_SSD),
            ("xmlns:ssc", NS_SSC),
            ("xmlns:ssv", NS_SSV),
            ("xmlns:osp", NS_OSP),
            ("version", "1.0"),
            ("name", kind.name),
            ("generationTool", generator.as_str()),
        ])
        .write_inner_content(|w| {
            w.create_element("ssd:System")
                .with_attributes([("name", kind.name), ("description", kind.description)])
                .write_inner_content(|w| {
                    w.create_element("ssd:Elements").write_inner_content(|w| {
                        component(w, VEHICLE, vehicle, kind.step)?;
                        component(w, TRACK, track, kind.step)
                    })?;
                    w.create_element("ssd:Connections")
                        .write_inner_content(|w| {
                            for c in links {
                                w.create_element("ssd:Connection")
                                    .with_attributes([
                                        ("startElement", c.from),
                                        ("startConnector", c.start.as_str()),
                                        ("endElement", c.to),
                                        ("endConnector", c.end.as_str()),
                                    ])
                                    .write_empty()?;
                            }
                            Ok(())
                        })?;
                    Ok(())
                })?;
            units(w, track, vehicle)?;
            default_experiment(w, kind.step)
        })?;
    let mut text = String::from_utf8(w.into_inner()).map_err(io::Error::other)?;
    text.push('\n');
    Ok(text)
}

/// The parameter a component gets from the system.
const BOUND: &str = "solver.dt";

/// A component with a connector for every input and output of its FMU (a
/// partner can observe any of them) and the system's parameter binding.
fn component<B>(
    w: &mut Writer<Vec<u8>>,
    name: &str,
    table: &VariableTable<B>,
    step: f64,
) -> io::Result<()> {
    let v = table.by_name(BOUND);
    if v.map(|v| v.causality) != Some(Causality::Parameter) {
        return Err(io::Error::other(format!(
            "{}: no parameter {BOUND}",
            table.model
        )));
    }
    let source = source(table.model);
    w.create_element("ssd:Component")
        .with_attributes([
            ("name", name),
            ("type", "application/x-fmu-sharedlibrary"),
            ("source", source.as_str()),
        ])
        .write_inner_content(|w| {
            w.create_element("ssd:Connectors")
                .write_inner_content(|w| {
                    for v in &table.variables {
                        let kind = match v.causality {
                            Causality::Input => "input",
                            Causality::Output => "output",
                            Causality::Parameter => continue,
                        };
                        w.create_element("ssd:Connector")
                            .with_attributes([("name", v.name.as_str()), ("kind", kind)])
                            .write_inner_content(|w| {
                                let real = w.create_element("ssc:Real");
                                let real = if v.unit.is_empty() {
                                    real
                                } else {
                                    real.with_attribute(("unit", v.unit))
                                };
                                real.write_empty()?;
                                Ok(())
                            })?;
                    }
                    Ok(())
                })?;
            w.create_element("ssd:ParameterBindings")
                .write_inner_content(|w| {
                    w.create_element("ssd:ParameterBinding")
                        .write_inner_content(|w| {
                            w.create_element("ssd:ParameterValues")
                                .write_inner_content(|w| parameter_set(w, name, step))?;
                            Ok(())
                        })?;
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(())
}

fn parameter_set(w: &mut Writer<Vec<u8>>, component: &str, step: f64) -> io::Result<()> {
    let set_name = format!("{component}.coupling");
    w.create_element("ssv:ParameterSet")
        .with_attributes([("version", "1.0"), ("name", set_name.as_str())])
        .write_inner_content(|w| {
            w.create_element("ssv:Parameters")
                .write_inner_content(|w| {
                    let value = format!("{step}");
                    w.create_element("ssv:Parameter")
                        .with_attribute(("name", BOUND))
                        .write_inner_content(|w| {
                            w.create_element("ssv:Real")
                                .with_attribute(("value", value.as_str()))
                                .write_empty()?;
                            Ok(())
                        })?;
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(())
}

fn signal_units<B>(table: &VariableTable<B>) -> impl Iterator<Item = &'static str> + '_ {
    table
        .variables
        .iter()
        .filter(|v| v.causality != Causality::Parameter && !v.unit.is_empty())
        .map(|v| v.unit)
}

/// The units the connectors name, with their SI exponents, from the
/// tables' own unit definitions.
fn units<A, B>(
    w: &mut Writer<Vec<u8>>,
    track: &VariableTable<A>,
    vehicle: &VariableTable<B>,
) -> io::Result<()> {
    let mut used: Vec<Unit> = Vec::new();
    let names = signal_units(track).map(|n| (n, track.units));
    for (name, defined) in names.chain(signal_units(vehicle).map(|n| (n, vehicle.units))) {
        if used.iter().any(|u| u.name == name) {
            continue;
        }
        let unit = defined
            .iter()
            .find(|u| u.name == name)
            .ok_or_else(|| io::Error::other(format!("unit {name} is not defined")))?;
        used.push(*unit);
    }
    crate::model_description::write_units(w, ["ssd:Units", "ssc:Unit", "ssc:BaseUnit"], &used)
}

fn default_experiment(w: &mut Writer<Vec<u8>>, step: f64) -> io::Result<()> {
    let stop = format!("{STOP}");
    let step = format!("{step}");
    w.create_element("ssd:DefaultExperiment")
        .with_attributes([("startTime", "0"), ("stopTime", stop.as_str())])
        .write_inner_content(|w| {
            w.create_element("ssd:Annotations")
                .write_inner_content(|w| {
                    w.create_element("ssc:Annotation")
                        .with_attribute(("type", "com.opensimulationplatform"))
                        .write_inner_content(|w| {
                            w.create_element("osp:Algorithm").write_inner_content(|w| {
                                w.create_element("osp:FixedStepAlgorithm")
                                    .with_attribute(("baseStepSize", step.as_str()))
                                    .write_empty()?;
                                Ok(())
                            })?;
                            Ok(())
                        })?;
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn causality<B>(table: &VariableTable<B>, name: &str) -> Option<Causality> {
        table.by_name(name).map(|v| v.causality)
    }

    #[test]
    fn every_input_is_fed_by_one_output_of_the_other_fmu() {
        let (track, vehicle) = (track_table(4), vehicle::table());
        let links = connections(&track, &vehicle).expect("connections");
        assert_eq!(links.len(), 16);
        for c in &links {
            let (from, to) = match c.from {
                VEHICLE => (causality(&vehicle, &c.start), causality(&track, &c.end)),
                _ => (causality(&track, &c.start), causality(&vehicle, &c.end)),
            };
            assert_eq!(
                (from, to),
                (Some(Causality::Output), Some(Causality::Input)),
                "{c:?}"
            );
        }
        // A plain master (fmpy's SSP player) needs every input connected,
        // and an input may have only one source.
        for (element, table) in [
            (
                TRACK,
                track
                    .variables
                    .iter()
                    .map(|v| (&v.name, v.causality))
                    .collect::<Vec<_>>(),
            ),
            (
                VEHICLE,
                vehicle
                    .variables
                    .iter()
                    .map(|v| (&v.name, v.causality))
                    .collect(),
            ),
        ] {
            for (name, c) in table {
                if c == Causality::Input {
                    let feeds = links
                        .iter()
                        .filter(|l| l.to == element && &l.end == name)
                        .count();
                    assert_eq!(feeds, 1, "{element}.{name}");
                }
            }
        }
        assert!(links.contains(&Connection {
            from: TRACK,
            start: "wheel[3].z".to_owned(),
            to: VEHICLE,
            end: "wheel[3].zRail".to_owned(),
        }));
    }

    #[test]
    fn a_track_with_other_wheels_is_refused() {
        assert!(connections(&track_table(2), &vehicle::table()).is_err());
    }

    #[test]
    fn the_description_binds_the_step_in_both_and_names_the_fmus() {
        let ssd = generate().expect("ssd");
        assert_eq!(ssd.matches("<ssv:Parameter name=\"solver.dt\">").count(), 2);
        assert_eq!(ssd.matches("<ssv:Real value=\"0.000025\"/>").count(), 2);
        assert!(ssd.contains("<osp:FixedStepAlgorithm baseStepSize=\"0.000025\"/>"));
        assert!(ssd.contains("source=\"resources/TrackSubgrade.fmu\""));
        assert!(ssd.contains("source=\"resources/VehicleCRH2C.fmu\""));
        assert_eq!(ssd.matches("<ssd:Connection ").count(), 16);
    }

    #[test]
    fn in_the_contact_system_every_input_is_fed_by_one_output() {
        let vehicle = vehicle::table_for(Interface::ForceIn);
        let track = track_fmu::contact_table(4);
        let links = contact_connections(&track, &vehicle).expect("connections");
        assert_eq!(links.len(), 29);
        for (element, table_inputs) in [(TRACK, inputs_of(&track)), (VEHICLE, inputs_of(&vehicle))]
        {
            for name in table_inputs {
                let feeds: Vec<_> = links
                    .iter()
                    .filter(|l| l.to == element && l.end == name)
                    .collect();
                assert_eq!(feeds.len(), 1, "{element}.{name}");
                let (from, source) = match element {
                    TRACK => (
                        VEHICLE,
                        &vehicle.by_name(&feeds[0].start).map(|v| v.causality),
                    ),
                    _ => (TRACK, &track.by_name(&feeds[0].start).map(|v| v.causality)),
                };
                assert_eq!((feeds[0].from, *source), (from, Some(Causality::Output)));
            }
        }
        assert!(links.contains(&Connection {
            from: VEHICLE,
            start: "wheel[2].v".to_owned(),
            to: TRACK,
            end: "wheel[2].vWheel".to_owned(),
        }));
        let ssd = generate_contact().expect("ssd");
        assert_eq!(ssd.matches("<ssv:Real value=\"0.0001\"/>").count(), 2);
        assert!(ssd.contains("<osp:FixedStepAlgorithm baseStepSize=\"0.0001\"/>"));
        assert!(ssd.contains("source=\"resources/TrackSubgradeContact.fmu\""));
        assert!(ssd.contains("source=\"resources/VehicleCRH2CForceIn.fmu\""));
    }

    fn inputs_of<B>(table: &VariableTable<B>) -> Vec<String> {
        table
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .map(|v| v.name.clone())
            .collect()
    }
}
