//! modelDescription.xml for FMI 3.0 Co-Simulation, from the same variable
//! tables and descriptions as the FMI 2.0 one (`model_description`, whose
//! per-FMU functions take the version). What
//! FMI 3.0 writes differently: the type is the element (`Float64`,
//! `Int32`, `Boolean`, `String`, with a String's start as a child), value
//! references are unique across types, the independent variable `time` is
//! declared (value reference [`fmi3::TIME_VR`]), the arrays over indexed
//! scalars (`fmi2::arrays`) follow the scalars, and the model structure
//! names value references rather than positions.

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;
use std::io;

use fmi2::arrays::ArrayVariable;
use fmi2::logger::CATEGORIES;
use fmi2::variables::{Causality, Initial, Kind, Start, VariableTable};

use crate::model_description::{
    causality, start_text, variability, write_units, DEFAULT_STEP, DEFAULT_STOP,
};

fn flag(b: bool) -> &'static str {
    if b {
        "true"
    } else {
        "false"
    }
}

/// The FMI 3.0 modelDescription.xml of the FMU with variable `table`.
/// Fails if the table takes the independent variable's name or value
/// reference, or gives two variables one value reference.
pub fn generate_for<B>(table: &VariableTable<B>, description: &str) -> io::Result<String> {
    check_references(table)?;
    let model_identifier = table.model;
    let token = table.guid();
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let generator = format!("fmu_build {}", env!("CARGO_PKG_VERSION"));
    w.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "3.0"),
            ("modelName", model_identifier),
            ("instantiationToken", token.as_str()),
            ("description", description),
            ("version", env!("CARGO_PKG_VERSION")),
            ("generationTool", generator.as_str()),
            ("variableNamingConvention", "structured"),
        ])
        .write_inner_content(|w| {
            w.create_element("CoSimulation")
                .with_attributes([
                    ("modelIdentifier", model_identifier),
                    ("canBeInstantiatedOnlyOncePerProcess", "false"),
                    ("canGetAndSetFMUState", "true"),
                    ("canSerializeFMUState", "true"),
                    (
                        "providesDirectionalDerivatives",
                        flag(table.provides_directional_derivative),
                    ),
                    ("providesAdjointDerivatives", "false"),
                    ("providesPerElementDependencies", "false"),
                    ("canHandleVariableCommunicationStepSize", "true"),
                    ("maxOutputDerivativeOrder", "0"),
                    ("providesIntermediateUpdate", "false"),
                    ("mightReturnEarlyFromDoStep", "false"),
                    ("canReturnEarlyAfterIntermediateUpdate", "false"),
                    ("hasEventMode", "false"),
                    ("providesEvaluateDiscreteStates", "false"),
                ])
                .write_empty()?;
            write_units(w, ["UnitDefinitions", "Unit", "BaseUnit"], table.units)?;
            w.create_element("LogCategories").write_inner_content(|w| {
                for (name, description) in CATEGORIES {
                    w.create_element("Category")
                        .with_attributes([("name", *name), ("description", *description)])
                        .write_empty()?;
                }
                Ok(())
            })?;
            let (stop, step) = (format!("{DEFAULT_STOP}"), format!("{DEFAULT_STEP}"));
            w.create_element("DefaultExperiment")
                .with_attributes([
                    ("startTime", "0"),
                    ("stopTime", stop.as_str()),
                    ("stepSize", step.as_str()),
                ])
                .write_empty()?;
            model_variables(w, table)?;
            model_structure(w, table)?;
            Ok(())
        })?;
    let mut text = String::from_utf8(w.into_inner()).map_err(io::Error::other)?;
    text.push('\n');
    Ok(text)
}

fn check_references<B>(table: &VariableTable<B>) -> io::Result<()> {
    let mut vrs = std::collections::BTreeSet::from([fmi3::TIME_VR]);
    let mut names = std::collections::BTreeSet::from(["time"]);
    let scalars = table.variables.iter().map(|v| (v.name.as_str(), v.vr));
    let arrays = table.arrays.iter().map(|a| (a.name.as_str(), a.vr));
    for (name, vr) in scalars.chain(arrays) {
        if !names.insert(name) || !vrs.insert(vr) {
            return Err(io::Error::other(format!(
                "{}: variable {name} (value reference {vr}) takes the name or value reference of another, or of the independent variable time (value reference {})",
                table.model,
                fmi3::TIME_VR
            )));
        }
    }
    Ok(())
}

fn model_variables<B>(w: &mut Writer<Vec<u8>>, table: &VariableTable<B>) -> io::Result<()> {
    let time_vr = fmi3::TIME_VR.to_string();
    w.create_element("ModelVariables")
        .write_inner_content(|w| {
            w.create_element("Float64")
                .with_attributes([
                    ("name", "time"),
                    ("valueReference", time_vr.as_str()),
                    ("description", "Simulation time"),
                    ("causality", "independent"),
                    ("variability", "continuous"),
                    ("unit", "s"),
                ])
                .write_empty()?;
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
                if !v.unit.is_empty() {
                    attributes.push(("unit", v.unit));
                }
                let element = type_element(v.kind);
                let start = v.start.map(start_text);
                match (v.start, &start) {
                    // A String's start is a child element in FMI 3.0.
                    (Some(Start::String(_)), Some(text)) => {
                        w.create_element(element)
                            .with_attributes(attributes)
                            .write_inner_content(|w| {
                                w.create_element("Start")
                                    .with_attribute(("value", text.as_str()))
                                    .write_empty()?;
                                Ok(())
                            })?;
                    }
                    _ => {
                        if let Some(text) = &start {
                            attributes.push(("start", text.as_str()));
                        }
                        w.create_element(element)
                            .with_attributes(attributes)
                            .write_empty()?;
                    }
                }
            }
            for a in &table.arrays {
                array_variable(w, table, a)?;
            }
            Ok(())
        })?;
    Ok(())
}

fn type_element(kind: Kind) -> &'static str {
    match kind {
        Kind::Real => "Float64",
        Kind::Integer => "Int32",
        Kind::Boolean => "Boolean",
        Kind::String => "String",
    }
}

/// An array over scalars: the attributes of its first element, the
/// elements' start values in order, its length as a fixed Dimension.
fn array_variable<B>(
    w: &mut Writer<Vec<u8>>,
    table: &VariableTable<B>,
    a: &ArrayVariable,
) -> io::Result<()> {
    let first = &table.variables[a.first];
    let vr = a.vr.to_string();
    let mut attributes = vec![
        ("name", a.name.as_str()),
        ("valueReference", vr.as_str()),
        ("description", a.description.as_str()),
        ("causality", causality(first.causality)),
        ("variability", variability(first.variability)),
    ];
    match first.initial {
        Initial::Exact => attributes.push(("initial", "exact")),
        Initial::Calculated => attributes.push(("initial", "calculated")),
        Initial::Unspecified => {}
    }
    if !first.unit.is_empty() {
        attributes.push(("unit", first.unit));
    }
    let starts: Option<Vec<String>> = a
        .elements
        .iter()
        .map(|&vr| {
            table
                .variables
                .iter()
                .find(|v| v.vr == vr)?
                .start
                .map(start_text)
        })
        .collect();
    let start = starts.map(|s| s.join(" "));
    if let Some(text) = &start {
        attributes.push(("start", text.as_str()));
    }
    let length = a.elements.len().to_string();
    w.create_element(type_element(first.kind))
        .with_attributes(attributes)
        .write_inner_content(|w| {
            w.create_element("Dimension")
                .with_attribute(("start", length.as_str()))
                .write_empty()?;
            Ok(())
        })?;
    Ok(())
}

fn model_structure<B>(w: &mut Writer<Vec<u8>>, table: &VariableTable<B>) -> io::Result<()> {
    let scalars = table.variables.iter().map(|v| (v.causality, v.vr));
    let arrays = (table.arrays.iter()).map(|a| (table.variables[a.first].causality, a.vr));
    let outputs: Vec<String> = scalars
        .chain(arrays)
        .filter(|&(c, _)| c == Causality::Output)
        .map(|(_, vr)| vr.to_string())
        .collect();
    w.create_element("ModelStructure")
        .write_inner_content(|w| {
            // As in FMI 2.0: outputs are the state at the end of the last
            // step, so none depends on an input directly.
            for vr in &outputs {
                w.create_element("Output")
                    .with_attributes([("valueReference", vr.as_str()), ("dependencies", "")])
                    .write_empty()?;
            }
            for vr in &outputs {
                w.create_element("InitialUnknown")
                    .with_attribute(("valueReference", vr.as_str()))
                    .write_empty()?;
            }
            Ok(())
        })?;
    Ok(())
}
