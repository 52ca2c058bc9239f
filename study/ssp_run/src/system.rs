//! What a system structure description (SSP 1.0, `SystemStructure.ssd`)
//! says that a fixed-step master needs: its FMU components, the values
//! their parameter bindings give, the connections between them and the
//! base step of the OSP fixed-step algorithm. Everything else in the file
//! (units, connectors' declarations, geometry) is read past.

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;
use quick_xml::XmlVersion;

/// A value a parameter binding gives, as the file writes it.
#[derive(Debug, Clone, PartialEq)]
pub enum Bound {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// One FMU of the system.
#[derive(Debug, Clone, PartialEq)]
pub struct Component {
    pub name: String,
    /// The FMU's path inside the SSP archive.
    pub source: String,
    /// (variable, value) of its parameter bindings, in file order.
    pub bindings: Vec<(String, Bound)>,
}

/// One connection: an output of one component into an input of another.
#[derive(Debug, Clone, PartialEq)]
pub struct Connection {
    pub from: (String, String),
    pub to: (String, String),
}

/// The system as a master runs it.
#[derive(Debug, Clone, PartialEq)]
pub struct System {
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    /// The OSP fixed-step algorithm's base step, s, if the file gives one.
    pub base_step: Option<f64>,
    /// The default experiment's start, s (0 where the file gives none).
    pub start_time: f64,
}

fn attribute(e: &BytesStart, name: &str) -> Result<Option<String>, String> {
    for a in e.attributes() {
        let a = a.map_err(|err| format!("an attribute of <{}>: {err}", tag(e)))?;
        if a.key.local_name().as_ref() == name {
            let value = a
                .normalized_value(XmlVersion::Implicit1_0)
                .map_err(|err| format!("attribute {name} of <{}>: {err}", tag(e)))?;
            return Ok(Some(value.into_owned()));
        }
    }
    Ok(None)
}

fn required(e: &BytesStart, name: &str) -> Result<String, String> {
    attribute(e, name)?.ok_or_else(|| format!("<{}> has no attribute {name}", tag(e)))
}

fn tag(e: &BytesStart) -> String {
    e.local_name().as_ref().to_owned()
}

fn number<T: std::str::FromStr>(e: &BytesStart, name: &str) -> Result<T, String> {
    let text = required(e, name)?;
    text.parse()
        .map_err(|_| format!("<{} {name}=\"{text}\">: not a number", tag(e)))
}

/// An xs:boolean: true, false, 1 or 0.
pub fn boolean(text: &str) -> Option<bool> {
    match text {
        "true" | "1" => Some(true),
        "false" | "0" => Some(false),
        _ => None,
    }
}

fn bound(e: &BytesStart) -> Result<Option<Bound>, String> {
    Ok(match tag(e).as_str() {
        "Real" => Some(Bound::Real(number(e, "value")?)),
        "Integer" => Some(Bound::Integer(number(e, "value")?)),
        "Boolean" => {
            let text = required(e, "value")?;
            let b = boolean(&text)
                .ok_or_else(|| format!("<Boolean value=\"{text}\">: not true, false, 1 or 0"))?;
            Some(Bound::Boolean(b))
        }
        _ => None,
    })
}

impl System {
    /// Reads the description `text`; an error names the element at fault.
    pub fn parse(text: &str) -> Result<System, String> {
        let mut reader = Reader::from_str(text);
        let mut system = System {
            components: Vec::new(),
            connections: Vec::new(),
            base_step: None,
            start_time: 0.0,
        };
        // The parameter whose value element comes next, inside a component.
        let mut parameter: Option<String> = None;
        loop {
            let event = reader
                .read_event()
                .map_err(|e| format!("at byte {}: {e}", reader.buffer_position()))?;
            let (e, opens) = match &event {
                Event::Start(e) => (e, true),
                Event::Empty(e) => (e, false),
                Event::End(e) if e.local_name().as_ref() == "Component" => {
                    parameter = None;
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            match tag(e).as_str() {
                "Component" => {
                    system.components.push(Component {
                        name: required(e, "name")?,
                        source: required(e, "source")?,
                        bindings: Vec::new(),
                    });
                    if !opens {
                        parameter = None;
                    }
                }
                "Parameter" => parameter = Some(required(e, "name")?),
                "Connection" => system.connections.push(Connection {
                    from: (required(e, "startElement")?, required(e, "startConnector")?),
                    to: (required(e, "endElement")?, required(e, "endConnector")?),
                }),
                "FixedStepAlgorithm" => system.base_step = Some(number(e, "baseStepSize")?),
                "DefaultExperiment" => {
                    if let Some(start) = attribute(e, "startTime")? {
                        system.start_time = start.parse().map_err(|_| {
                            format!("<DefaultExperiment startTime=\"{start}\">: not a number")
                        })?;
                    }
                }
                // Connectors declare their type with the same elements,
                // without a value: only a parameter's element holds one.
                _ if parameter.is_some() => {
                    if let Some(value) = bound(e)? {
                        let name = parameter.take().unwrap_or_default();
                        let component = system
                            .components
                            .last_mut()
                            .ok_or_else(|| format!("parameter {name} outside a component"))?;
                        component.bindings.push((name, value));
                    }
                }
                _ => {}
            }
        }
        system.check()?;
        Ok(system)
    }

    /// Every connection joins two components of the system.
    fn check(&self) -> Result<(), String> {
        for c in &self.connections {
            for (element, connector) in [&c.from, &c.to] {
                if !self.components.iter().any(|k| &k.name == element) {
                    return Err(format!(
                        "connection {element}.{connector}: no component {element} in the system"
                    ));
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SSD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="s" xmlns:ssv="v" xmlns:osp="o" version="1.0" name="S">
  <ssd:System name="S">
    <ssd:Elements>
      <ssd:Component name="car" source="resources/Car.fmu">
        <ssd:Connectors><ssd:Connector name="wheel[1].x" kind="output"><ssc:Real unit="m"/></ssd:Connector></ssd:Connectors>
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
            <ssv:Parameter name="solver.dt"><ssv:Real value="0.0001"/></ssv:Parameter>
            <ssv:Parameter name="cars"><ssv:Integer value="2"/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="track" source="resources/Track.fmu">
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="q"><ssv:Parameters>
            <ssv:Parameter name="window.enabled"><ssv:Boolean value="true"/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="car" startConnector="wheel[1].x" endElement="track" endConnector="wheel[1].x"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0.5" stopTime="1">
    <ssd:Annotations><ssc:Annotation type="com.opensimulationplatform"><osp:Algorithm>
      <osp:FixedStepAlgorithm baseStepSize="0.0002" numWorkerThreads="0"/>
    </osp:Algorithm></ssc:Annotation></ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>"#;

    #[test]
    fn reads_components_bindings_connections_and_the_step() {
        let s = System::parse(SSD).expect("a valid description");
        assert_eq!(s.components.len(), 2);
        assert_eq!(s.components[0].source, "resources/Car.fmu");
        assert_eq!(
            s.components[0].bindings,
            vec![
                ("solver.dt".to_owned(), Bound::Real(1e-4)),
                ("cars".to_owned(), Bound::Integer(2)),
            ]
        );
        assert_eq!(
            s.components[1].bindings,
            vec![("window.enabled".to_owned(), Bound::Boolean(true))]
        );
        assert_eq!(
            s.connections,
            vec![Connection {
                from: ("car".into(), "wheel[1].x".into()),
                to: ("track".into(), "wheel[1].x".into()),
            }]
        );
        assert_eq!(s.base_step, Some(2e-4));
        assert_eq!(s.start_time, 0.5);
    }

    #[test]
    fn a_connection_to_an_unknown_component_is_named() {
        let text = SSD.replace(r#"endElement="track""#, r#"endElement="rail""#);
        let err = System::parse(&text).expect_err("no component rail");
        assert!(err.contains("rail.wheel[1].x"), "{err}");
    }

    #[test]
    fn a_value_that_is_not_a_number_is_named() {
        let text = SSD.replace(r#"value="0.0001""#, r#"value="fast""#);
        let err = System::parse(&text).expect_err("not a number");
        assert!(err.contains("fast"), "{err}");
    }
}
