//! SystemStructure.ssd (SSP 1.0) of the two shipped systems:
//! `VehicleTrack.ssp` (VehicleCRH2C on TrackSubgrade, the contact in the
//! vehicle) and `VehicleTrackContact.ssp` (VehicleCRH2CForceIn on
//! TrackSubgradeContact, the contact in the track), wheel by wheel; and
//! `VehicleTrackContact-<N>cars.ssp`, the same for a train of N cars.
//! Connectors and connections are taken from the variable tables (matched
//! by what each variable is bound to, not by spelling), so a system cannot
//! name a variable the FMUs lack.

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;
use std::io;

use fmi2::variables::{Causality, Kind, Start, Unit, VariableTable};
use track_fmu::variables::{table as track_table, Binding as TrackBinding};
use vehicle_fmu::train::{train_binding, train_table, TrainBinding, DEFAULT_CAR_SPACING};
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

/// What sets a shipped one-car system apart: its name and the step its
/// fixed-step exchange is stable at. Every component gets only
/// `solver.dt` = `step` from the system; the case itself (track, defect,
/// speed, start) keeps the FMUs' defaults, which put the car 30 m before
/// the monitoring section of the 500 m track.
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

/// How a vehicle table binds what a one-car binding means (wheel i
/// counting the wheels of the whole vehicle): itself in the one-car
/// table, car i / 4's wheel i mod 4 in a train's.
pub trait VehicleSide: PartialEq + std::fmt::Debug + Sized {
    /// This table's binding of `single`, if it has one.
    fn of(single: VehicleBinding) -> Option<Self>;
}

impl VehicleSide for VehicleBinding {
    fn of(single: VehicleBinding) -> Option<Self> {
        Some(single)
    }
}

impl VehicleSide for TrainBinding {
    fn of(single: VehicleBinding) -> Option<Self> {
        train_binding(single)
    }
}

/// The name of the vehicle variable bound to what `single` means.
fn vehicle_name<B: VehicleSide>(
    vehicle: &VariableTable<B>,
    single: VehicleBinding,
) -> io::Result<String> {
    let binding = B::of(single).ok_or_else(|| {
        io::Error::other(format!("{}: no variable for {single:?}", vehicle.model))
    })?;
    name_of(vehicle, binding)
}

fn vehicle_wheels<B: VehicleSide>(vehicle: &VariableTable<B>) -> usize {
    (0..)
        .take_while(|&w| {
            B::of(VehicleBinding::WheelX(w))
                .is_some_and(|b| vehicle.variables.iter().any(|v| v.binding == b))
        })
        .count()
}

/// A signal of wheel w: from the vehicle to the track or back.
enum Link {
    ToTrack(VehicleBinding, TrackBinding),
    ToVehicle(TrackBinding, VehicleBinding),
}

/// The connections of every wheel, from its links.
fn wheel_connections<B: VehicleSide>(
    track: &VariableTable<TrackBinding>,
    vehicle: &VariableTable<B>,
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
                    start: vehicle_name(vehicle, from)?,
                    to: TRACK,
                    end: name_of(track, to)?,
                },
                Link::ToVehicle(from, to) => Connection {
                    from: TRACK,
                    start: name_of(track, from)?,
                    to: VEHICLE,
                    end: vehicle_name(vehicle, to)?,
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
pub fn contact_connections<B: VehicleSide>(
    track: &VariableTable<TrackBinding>,
    vehicle: &VariableTable<B>,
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
        end: vehicle_name(vehicle, VehicleBinding::TrackTime)?,
    });
    Ok(all)
}

/// The SystemStructure.ssd of VehicleTrack.ssp: the vehicle on the track
/// FMU with as many wheels (4, the default build).
pub fn generate() -> io::Result<String> {
    let vehicle = vehicle::table();
    let track = track_table(vehicle_wheels(&vehicle));
    let links = connections(&track, &vehicle)?;
    let bound = [step_only(VEHICLE_TRACK.step), step_only(VEHICLE_TRACK.step)];
    generate_for(VEHICLE_TRACK.into(), &track, &vehicle, &links, &bound)
}

/// The SystemStructure.ssd of VehicleTrackContact.ssp.
pub fn generate_contact() -> io::Result<String> {
    let vehicle = vehicle::table_for(Interface::ForceIn);
    let track = track_fmu::contact_table(vehicle_wheels(&vehicle));
    let links = contact_connections(&track, &vehicle)?;
    let step = VEHICLE_TRACK_CONTACT.step;
    let bound = [step_only(step), step_only(step)];
    generate_for(
        VEHICLE_TRACK_CONTACT.into(),
        &track,
        &vehicle,
        &links,
        &bound,
    )
}

/// Name of the train system of `cars` cars and of its `.ssp` file.
pub fn train_system_name(cars: usize) -> String {
    format!("{}-{cars}cars", VEHICLE_TRACK_CONTACT.name)
}

/// The SystemStructure.ssd of `VehicleTrackContact-<cars>cars.ssp`: the
/// train's force-in vehicle on the contact track with its 4 `cars`
/// wheels, at the one-car system's step. A train does not fit the default
/// case (the 500 m track with the car 30 m before its middle), so the
/// system lengthens the line by the train's length L = (cars - 1)
/// `train.carSpacing`, moves the zone, the monitoring section and the
/// leading car's start by L, so that the last car starts where the one
/// car does and the leading car meets the section as the one car does,
/// and computes the line on the moving window, lengthened by L rounded
/// up to whole slab periods (docs/performance.md times trains on such
/// windows).
pub fn generate_train(cars: usize) -> io::Result<String> {
    let vehicle = train_table(Interface::ForceIn, cars);
    let track = track_fmu::contact_table(vehicle_wheels(&vehicle));
    let links = contact_connections(&track, &vehicle)?;
    let step = VEHICLE_TRACK_CONTACT.step;
    let train_length = DEFAULT_CAR_SPACING * (cars - 1) as f64;
    let period = real_start(&track, "slab.length")? + real_start(&track, "slab.gap")?;
    let window = real_start(&track, "window.length")? + (train_length / period).ceil() * period;
    let moved = |name| -> io::Result<(&'static str, Bound)> {
        Ok((name, Bound::Real(real_start(&track, name)? + train_length)))
    };
    let track_bound = vec![
        ("solver.dt", Bound::Real(step)),
        moved("track.length")?,
        ("window.enabled", Bound::Boolean(true)),
        ("window.length", Bound::Real(window)),
        moved("mudPumping.start")?,
        moved("monitor.x")?,
    ];
    let vehicle_bound = vec![
        ("solver.dt", Bound::Real(step)),
        (
            "vehicle.startX",
            Bound::Real(real_start(&vehicle, "vehicle.startX")? + train_length),
        ),
        ("train.carSpacing", Bound::Real(DEFAULT_CAR_SPACING)),
    ];
    let name = train_system_name(cars);
    let description = format!(
        "VehicleCRH2CForceIn train of {cars} cars on the TrackSubgradeContact slab track, \
         which solves the wheel-rail contact, coupled wheel by wheel, the line computed on \
         a window that follows the train"
    );
    generate_for(
        System {
            name: &name,
            description: &description,
            step,
        },
        &track,
        &vehicle,
        &links,
        &[vehicle_bound, track_bound],
    )
}

/// The start value the FMU declares for Real variable `name`.
fn real_start<B>(table: &VariableTable<B>, name: &str) -> io::Result<f64> {
    match table.by_name(name).and_then(|v| v.start) {
        Some(Start::Real(x)) => Ok(x),
        _ => Err(io::Error::other(format!(
            "{}: no Real start for {name}",
            table.model
        ))),
    }
}

/// A parameter value a system binds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Bound {
    /// A Real parameter's value.
    Real(f64),
    /// A Boolean parameter's value.
    Boolean(bool),
}

/// Name, description and step of the system being written.
struct System<'a> {
    name: &'a str,
    description: &'a str,
    step: f64,
}

impl From<SystemKind> for System<'static> {
    fn from(kind: SystemKind) -> Self {
        System {
            name: kind.name,
            description: kind.description,
            step: kind.step,
        }
    }
}

/// The one parameter a one-car system binds: `solver.dt` = `step` s.
fn step_only(step: f64) -> Vec<(&'static str, Bound)> {
    vec![(STEP_PARAMETER, Bound::Real(step))]
}

/// `bound` holds the vehicle's parameter values, then the track's.
fn generate_for<B>(
    system: System,
    track: &VariableTable<TrackBinding>,
    vehicle: &VariableTable<B>,
    links: &[Connection],
    bound: &[Vec<(&'static str, Bound)>; 2],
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
            ("name", system.name),
            ("generationTool", generator.as_str()),
        ])
        .write_inner_content(|w| {
            w.create_element("ssd:System")
                .with_attributes([("name", system.name), ("description", system.description)])
                .write_inner_content(|w| {
                    w.create_element("ssd:Elements").write_inner_content(|w| {
                        component(w, VEHICLE, vehicle, &bound[0])?;
                        component(w, TRACK, track, &bound[1])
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
            default_experiment(w, system.step)
        })?;
    let mut text = String::from_utf8(w.into_inner()).map_err(io::Error::other)?;
    text.push('\n');
    Ok(text)
}

/// The parameter every component gets from the system.
const STEP_PARAMETER: &str = "solver.dt";

/// A component with a connector for every input and output of its FMU (a
/// partner can observe any of them) and the system's parameter binding,
/// which must set `solver.dt` and only parameters of the kind the FMU
/// declares.
fn component<B>(
    w: &mut Writer<Vec<u8>>,
    name: &str,
    table: &VariableTable<B>,
    bound: &[(&'static str, Bound)],
) -> io::Result<()> {
    if !bound.iter().any(|(p, _)| *p == STEP_PARAMETER) {
        return Err(io::Error::other(format!(
            "{}: {STEP_PARAMETER} is not bound",
            table.model
        )));
    }
    for (parameter, value) in bound {
        let v = table.by_name(parameter);
        let kind = match value {
            Bound::Real(_) => Kind::Real,
            Bound::Boolean(_) => Kind::Boolean,
        };
        if v.map(|v| (v.causality, v.kind)) != Some((Causality::Parameter, kind)) {
            return Err(io::Error::other(format!(
                "{}: no {kind:?} parameter {parameter}",
                table.model
            )));
        }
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
                                .write_inner_content(|w| parameter_set(w, name, bound))?;
                            Ok(())
                        })?;
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(())
}

fn parameter_set(
    w: &mut Writer<Vec<u8>>,
    component: &str,
    bound: &[(&'static str, Bound)],
) -> io::Result<()> {
    let set_name = format!("{component}.coupling");
    w.create_element("ssv:ParameterSet")
        .with_attributes([("version", "1.0"), ("name", set_name.as_str())])
        .write_inner_content(|w| {
            w.create_element("ssv:Parameters")
                .write_inner_content(|w| {
                    for (parameter, value) in bound {
                        let (element, text) = match value {
                            Bound::Real(x) => ("ssv:Real", format!("{x}")),
                            Bound::Boolean(b) => ("ssv:Boolean", format!("{b}")),
                        };
                        w.create_element("ssv:Parameter")
                            .with_attribute(("name", *parameter))
                            .write_inner_content(|w| {
                                w.create_element(element)
                                    .with_attribute(("value", text.as_str()))
                                    .write_empty()?;
                                Ok(())
                            })?;
                    }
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
                                // The track takes nearly all of a step, so
                                // stepping the two FMUs on worker threads
                                // gains nothing and costs a hand-over per
                                // step: with no workers libcosim steps them
                                // on the thread that runs the execution.
                                w.create_element("osp:FixedStepAlgorithm")
                                    .with_attributes([
                                        ("baseStepSize", step.as_str()),
                                        ("numWorkerThreads", "0"),
                                    ])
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
        assert!(ssd.contains(
            "<osp:FixedStepAlgorithm baseStepSize=\"0.000025\" numWorkerThreads=\"0\"/>"
        ));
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
        assert_every_input_fed_once(&track, &vehicle, &links);
        assert!(links.contains(&Connection {
            from: VEHICLE,
            start: "wheel[2].v".to_owned(),
            to: TRACK,
            end: "wheel[2].vWheel".to_owned(),
        }));
        let ssd = generate_contact().expect("ssd");
        assert_eq!(ssd.matches("<ssv:Real value=\"0.0001\"/>").count(), 2);
        assert!(ssd
            .contains("<osp:FixedStepAlgorithm baseStepSize=\"0.0001\" numWorkerThreads=\"0\"/>"));
        assert!(ssd.contains("source=\"resources/TrackSubgradeContact.fmu\""));
        assert!(ssd.contains("source=\"resources/VehicleCRH2CForceIn.fmu\""));
    }

    /// The train's system connects each of its 4 N wheels to the track's
    /// wheel of the same number, and moves the case by the train's length.
    #[test]
    fn in_the_train_system_every_input_is_fed_by_one_output() {
        let vehicle = train_table(Interface::ForceIn, 2);
        let track = track_fmu::contact_table(8);
        let links = contact_connections(&track, &vehicle).expect("connections");
        assert_eq!(links.len(), 7 * 8 + 1);
        assert_every_input_fed_once(&track, &vehicle, &links);
        assert!(links.contains(&Connection {
            from: TRACK,
            start: "wheel[8].F".to_owned(),
            to: VEHICLE,
            end: "wheel[8].F".to_owned(),
        }));
        let ssd = generate_train(2).expect("ssd");
        let flat: String = ssd.split_whitespace().collect::<Vec<_>>().join(" ");
        for (parameter, value) in [
            ("track.length", "<ssv:Real value=\"525\"/>"),
            ("window.enabled", "<ssv:Boolean value=\"true\"/>"),
            ("window.length", "<ssv:Real value=\"126\"/>"),
            ("vehicle.startX", "<ssv:Real value=\"244.48\"/>"),
        ] {
            let bound = format!("<ssv:Parameter name=\"{parameter}\"> {value}");
            assert!(flat.contains(&bound), "{bound}");
        }
        assert!(ssd.contains("name=\"VehicleTrackContact-2cars\""));
        // Only parameters the FMUs declare, of their kind, are bound.
        let track_bound = [
            ("track.length", Bound::Boolean(true)),
            (STEP_PARAMETER, Bound::Real(1e-4)),
        ];
        let mut w = Writer::new(Vec::new());
        assert!(component(&mut w, TRACK, &track, &track_bound).is_err());
        assert!(component(&mut w, TRACK, &track, &[("track.length", Bound::Real(1.0))]).is_err());
    }

    fn assert_every_input_fed_once<B>(
        track: &VariableTable<TrackBinding>,
        vehicle: &VariableTable<B>,
        links: &[Connection],
    ) {
        for (element, table_inputs) in [(TRACK, inputs_of(track)), (VEHICLE, inputs_of(vehicle))] {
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
