//! modelDescription.xml (FMI 2.0, Co-Simulation only) from the variable
//! table. The output is deterministic (no generation date), so the committed
//! file can be compared with a fresh generation by a test.

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;
use std::io;

use fmi2::logger::CATEGORIES;
use fmi2::variables::{Causality, Initial, Kind, Start, Unit, Variability, VariableTable};

/// Communication step of the DefaultExperiment, s.
pub const DEFAULT_STEP: f64 = 1e-3;
/// Stop time of the DefaultExperiment, s.
pub const DEFAULT_STOP: f64 = 1.0;

pub(crate) fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
    }
}

pub(crate) fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Continuous => "continuous",
    }
}

pub(crate) fn start_text(s: Start) -> String {
    match s {
        // Display of f64 is the shortest text that reads back exactly.
        Start::Real(x) => format!("{x}"),
        Start::Integer(i) => i.to_string(),
        Start::Boolean(b) => b.to_string(),
        Start::String(s) => s.to_owned(),
    }
}

/// The track FMU's description for `wheels` wheels.
pub fn track_description(wheels: usize) -> String {
    format!(
        "Slab track on a layered subgrade with a mud-pumping defect (2D finite elements, one rail, {wheels} wheels): wheel forces in, rail displacements out"
    )
}

/// TrackSubgradeContact.fmu's description for `wheels` wheels.
pub fn contact_description(wheels: usize) -> String {
    format!(
        "Slab track on a layered subgrade with a mud-pumping defect and the Hertz wheel-rail contact inside (2D finite elements, one rail, {wheels} wheels): wheel displacements in, wheel-rail forces out"
    )
}

/// VehicleCRH2C.fmu's description for a train of `cars` cars.
pub fn vehicle_description(cars: usize) -> String {
    let contact = "with Hertzian wheel-rail contact: rail displacement and irregularity in, wheel-rail forces out";
    if cars == 1 {
        format!("CRH2C car as a 10-DOF half car on one rail {contact}")
    } else {
        format!("A train of {cars} CRH2C cars, each a 10-DOF half car on one rail {contact}")
    }
}

/// VehicleCRH2CForceIn.fmu's description for a train of `cars` cars.
pub fn force_in_description(cars: usize) -> String {
    let driven = "driven by the wheel-rail forces of a track that solves the contact: wheel forces in, wheel motion out";
    if cars == 1 {
        format!("CRH2C car as a 10-DOF half car on one rail, {driven}")
    } else {
        format!("A train of {cars} CRH2C cars, each a 10-DOF half car on one rail, {driven}")
    }
}

/// The FMI version of a modelDescription.xml.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fmi {
    /// FMI 2.0 Co-Simulation (this module).
    V2,
    /// FMI 3.0 Co-Simulation (`model_description_fmi3`).
    V3,
}

impl Fmi {
    /// Both versions, in the order the build packs them.
    pub const BOTH: [Fmi; 2] = [Fmi::V2, Fmi::V3];
}

/// The modelDescription.xml of FMI `version` for `table`.
pub fn generate_in<B>(
    version: Fmi,
    table: &VariableTable<B>,
    description: &str,
) -> io::Result<String> {
    match version {
        Fmi::V2 => generate_for(table, description),
        Fmi::V3 => crate::model_description_fmi3::generate_for(table, description),
    }
}

/// The track FMU's modelDescription.xml for `wheels` wheels.
pub fn generate(wheels: usize, version: Fmi) -> io::Result<String> {
    let table = track_fmu::variables::table(wheels);
    generate_in(version, &table, &track_description(wheels))
}

/// The modelDescription.xml of TrackSubgradeContact.fmu for `wheels` wheels.
pub fn generate_contact(wheels: usize, version: Fmi) -> io::Result<String> {
    let table = track_fmu::contact_table(wheels);
    generate_in(version, &table, &contact_description(wheels))
}

/// The vehicle FMU's modelDescription.xml for a train of `cars` cars
/// (one: `VehicleCRH2C`).
pub fn generate_vehicle(cars: usize, version: Fmi) -> io::Result<String> {
    let description = vehicle_description(cars);
    if cars == 1 {
        generate_in(version, &vehicle_fmu::variables::table(), &description)
    } else {
        use vehicle_fmu::variables::Interface;
        let table = vehicle_fmu::train::train_table(Interface::RailIn, cars);
        generate_in(version, &table, &description)
    }
}

/// The force-in vehicle FMU's modelDescription.xml for a train of `cars`
/// cars (one: `VehicleCRH2CForceIn`).
pub fn generate_force_in_vehicle(cars: usize, version: Fmi) -> io::Result<String> {
    let description = force_in_description(cars);
    if cars == 1 {
        let table = vehicle_fmu::variables::table_for(vehicle_fmu::variables::Interface::ForceIn);
        generate_in(version, &table, &description)
    } else {
        generate_in(
            version,
            &vehicle_fmu::train::train_table(vehicle_fmu::variables::Interface::ForceIn, cars),
            &description,
        )
    }
}

/// The modelDescription.xml of the FMU with variable `table`.
pub fn generate_for<B>(table: &VariableTable<B>, description: &str) -> io::Result<String> {
    let model_identifier = table.model;
    let guid = table.guid();
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let generator = format!("fmu_build {}", env!("CARGO_PKG_VERSION"));
    w.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "2.0"),
            ("modelName", model_identifier),
            ("guid", guid.as_str()),
            ("description", description),
            ("version", env!("CARGO_PKG_VERSION")),
            ("generationTool", generator.as_str()),
            ("variableNamingConvention", "structured"),
            ("numberOfEventIndicators", "0"),
        ])
        .write_inner_content(|w| {
            w.create_element("CoSimulation")
                .with_attributes([
                    ("modelIdentifier", model_identifier),
                    ("canHandleVariableCommunicationStepSize", "true"),
                    ("canInterpolateInputs", "true"),
                    ("maxOutputDerivativeOrder", "0"),
                    ("canGetAndSetFMUstate", "true"),
                    ("canSerializeFMUstate", "true"),
                    (
                        "providesDirectionalDerivative",
                        if table.provides_directional_derivative {
                            "true"
                        } else {
                            "false"
                        },
                    ),
                    ("canNotUseMemoryManagementFunctions", "true"),
                ])
                .write_empty()?;
            unit_definitions(w, table)?;
            w.create_element("LogCategories").write_inner_content(|w| {
                for (name, description) in CATEGORIES {
                    w.create_element("Category")
                        .with_attributes([("name", *name), ("description", *description)])
                        .write_empty()?;
                }
                Ok(())
            })?;
            w.create_element("DefaultExperiment")
                .with_attributes(
                    [
                        ("startTime", "0".to_owned()),
                        ("stopTime", format!("{DEFAULT_STOP}")),
                        ("stepSize", format!("{DEFAULT_STEP}")),
                    ]
                    .iter()
                    .map(|(k, v)| (*k, v.as_str())),
                )
                .write_empty()?;
            model_variables(w, table)?;
            model_structure(w, table)?;
            Ok(())
        })?;
    let mut text = String::from_utf8(w.into_inner()).map_err(io::Error::other)?;
    text.push('\n');
    Ok(text)
}

fn unit_definitions<B>(w: &mut Writer<Vec<u8>>, table: &VariableTable<B>) -> io::Result<()> {
    write_units(w, ["UnitDefinitions", "Unit", "BaseUnit"], table.units)
}

/// Writes `units` with their SI exponents as `tags` = [container, unit,
/// base unit] elements: FMI 2.0 and SSP 1.0 (with its prefixes) use the
/// same structure under different names.
pub fn write_units<'a>(
    w: &mut Writer<Vec<u8>>,
    tags: [&str; 3],
    units: impl IntoIterator<Item = &'a Unit>,
) -> io::Result<()> {
    let [container, unit, base] = tags;
    w.create_element(container).write_inner_content(|w| {
        for u in units {
            let exponents: Vec<(&str, String)> = [("kg", u.kg), ("m", u.m), ("s", u.s)]
                .into_iter()
                .filter(|&(_, e)| e != 0)
                .map(|(k, e)| (k, e.to_string()))
                .collect();
            w.create_element(unit)
                .with_attribute(("name", u.name))
                .write_inner_content(|w| {
                    w.create_element(base)
                        .with_attributes(exponents.iter().map(|(k, v)| (*k, v.as_str())))
                        .write_empty()?;
                    Ok(())
                })?;
        }
        Ok(())
    })?;
    Ok(())
}

fn model_variables<B>(w: &mut Writer<Vec<u8>>, table: &VariableTable<B>) -> io::Result<()> {
    w.create_element("ModelVariables")
        .write_inner_content(|w| {
            for v in &table.variables {
                let vr = v.vr.to_string();
                let mut attributes = vec![
                    ("name", v.name.as_str()),
                    ("valueReference", vr.as_str()),
                    ("description", v.description.as_str()),
                    ("causality", causality(v.causality)),
                    ("variability", variability(v.variability)),
                ];
                match v.initial {
                    Initial::Exact => attributes.push(("initial", "exact")),
                    Initial::Calculated => attributes.push(("initial", "calculated")),
                    Initial::Unspecified => {}
                }
                let start = v.start.map(start_text);
                w.create_element("ScalarVariable")
                    .with_attributes(attributes)
                    .write_inner_content(|w| {
                        let element = match v.kind {
                            Kind::Real => "Real",
                            Kind::Integer => "Integer",
                            Kind::Boolean => "Boolean",
                            Kind::String => "String",
                        };
                        let mut type_attributes = Vec::new();
                        if let Some(s) = &start {
                            type_attributes.push(("start", s.as_str()));
                        }
                        if !v.unit.is_empty() {
                            type_attributes.push(("unit", v.unit));
                        }
                        w.create_element(element)
                            .with_attributes(type_attributes)
                            .write_empty()?;
                        Ok(())
                    })?;
            }
            Ok(())
        })?;
    Ok(())
}

fn model_structure<B>(w: &mut Writer<Vec<u8>>, table: &VariableTable<B>) -> io::Result<()> {
    // Indices are 1-based positions in ModelVariables.
    let index_of = |c: Causality| -> Vec<String> {
        table
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == c)
            .map(|(k, _)| (k + 1).to_string())
            .collect()
    };
    let outputs = index_of(Causality::Output);
    // Outputs are the state at the end of the last step: an input set now
    // acts only through the next step, so no output depends on an input
    // directly, and a master sees no algebraic loop between the FMUs.
    let inputs = String::new();
    w.create_element("ModelStructure")
        .write_inner_content(|w| {
            w.create_element("Outputs").write_inner_content(|w| {
                for k in &outputs {
                    w.create_element("Unknown")
                        .with_attributes([("index", k.as_str()), ("dependencies", inputs.as_str())])
                        .write_empty()?;
                }
                Ok(())
            })?;
            // No dependencies attribute: an initial output depends on all
            // parameters and inputs, which is the meaning of its absence.
            w.create_element("InitialUnknowns")
                .write_inner_content(|w| {
                    for k in &outputs {
                        w.create_element("Unknown")
                            .with_attribute(("index", k.as_str()))
                            .write_empty()?;
                    }
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(())
}
