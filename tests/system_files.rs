//! The shipped system files (ssp/SystemStructure.ssd, ssp/OspSystemStructure.xml) against the
//! variables tables: every connector exists in its FMU with the right causality and type,
//! every connection goes from an output to an input of the same type, and both files make
//! the same connections. TankVehicle is checked against its table when this binary has it,
//! else against the interface names fixed in issue 6.
use quick_xml::events::Event;
use quick_xml::Reader;
use std::collections::BTreeSet;
use tankdyn::fmi::model::ModelInfo;
use tankdyn::fmi::variables::{Causality, VarType};
use tankdyn::packaging::{OSP_SYSTEM_STRUCTURE, SYSTEM_STRUCTURE_SSD};

fn attrs(e: &quick_xml::events::BytesStart<'_>) -> Vec<(String, String)> {
    e.attributes()
        .map(|a| {
            let a = a.unwrap();
            (String::from_utf8_lossy(a.key.as_ref()).into_owned(), a.unescape_value().unwrap().into_owned())
        })
        .collect()
}

fn attr(a: &[(String, String)], key: &str) -> String {
    a.iter().find(|(k, _)| k == key).map(|(_, v)| v.clone()).unwrap_or_else(|| panic!("attribute {key} missing in {a:?}"))
}

#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
struct Connector {
    component: String,
    name: String,
    kind: String,
    ty: String,
}

/// Connectors and connections (start component, start name, end component, end name) of the SSD.
fn parse_ssd() -> (Vec<Connector>, BTreeSet<(String, String, String, String)>, String) {
    let mut reader = Reader::from_str(SYSTEM_STRUCTURE_SSD);
    let (mut connectors, mut connections) = (Vec::new(), BTreeSet::new());
    let (mut component, mut current): (String, Option<Connector>) = (String::new(), None);
    let mut step = String::new();
    loop {
        match reader.read_event().unwrap() {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) => {
                let name = String::from_utf8_lossy(e.name().as_ref()).into_owned();
                let a = attrs(&e);
                match name.as_str() {
                    "ssd:Component" => component = attr(&a, "name"),
                    "ssd:Connector" => current = Some(Connector { component: component.clone(), name: attr(&a, "name"), kind: attr(&a, "kind"), ty: String::new() }),
                    "ssc:Real" | "ssc:Boolean" | "ssc:Integer" | "ssc:String" => {
                        if let Some(mut c) = current.take() {
                            c.ty = name.trim_start_matches("ssc:").to_string();
                            connectors.push(c);
                        }
                    }
                    "ssd:Connection" => {
                        connections.insert((attr(&a, "startElement"), attr(&a, "startConnector"), attr(&a, "endElement"), attr(&a, "endConnector")));
                    }
                    "osp:FixedStepAlgorithm" => step = attr(&a, "baseStepSize"),
                    _ => {}
                }
            }
            _ => {}
        }
    }
    (connectors, connections, step)
}

fn parse_osp() -> (BTreeSet<(String, String, String, String)>, Vec<(String, String)>, String) {
    let mut reader = Reader::from_str(OSP_SYSTEM_STRUCTURE);
    let mut connections = BTreeSet::new();
    let mut simulators = Vec::new();
    let mut pending: Vec<(String, String)> = Vec::new();
    let mut step = String::new();
    let mut in_step = false;
    loop {
        match reader.read_event().unwrap() {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) => {
                let a = attrs(&e);
                match e.name().as_ref() {
                    b"Simulator" => simulators.push((attr(&a, "name"), attr(&a, "source"))),
                    b"Variable" => {
                        pending.push((attr(&a, "simulator"), attr(&a, "name")));
                        if pending.len() == 2 {
                            connections.insert((pending[0].0.clone(), pending[0].1.clone(), pending[1].0.clone(), pending[1].1.clone()));
                            pending.clear();
                        }
                    }
                    b"BaseStepSize" => in_step = true,
                    _ => {}
                }
            }
            Event::Text(t) if in_step => {
                step = t.unescape().unwrap().trim().to_string();
                in_step = false;
            }
            _ => {}
        }
    }
    (connections, simulators, step)
}

/// (name, causality, type) of the TankVehicle interface fixed in issue 6.
fn tank_vehicle_interface() -> Vec<(String, Causality, VarType)> {
    let mut v: Vec<(String, Causality, VarType)> = vec![
        ("tractor.speed".into(), Causality::Output, VarType::Real),
        ("steer".into(), Causality::Input, VarType::Real),
        ("brake.treadle_pressure".into(), Causality::Input, VarType::Real),
    ];
    for k in 0..12 {
        v.push((format!("wheel.omega[{k}]"), Causality::Output, VarType::Real));
        v.push((format!("brake.pressure_cmd[{k}]"), Causality::Input, VarType::Real));
        v.push((format!("brake.override[{k}]"), Causality::Input, VarType::Boolean));
    }
    v
}

fn lookup(component: &str, name: &str) -> (Causality, VarType) {
    let model: Option<&ModelInfo> = match component {
        "abs" => Some(&tankdyn::fmi::abs_controller::INFO),
        "vehicle" => tankdyn::fmi::product_models().into_iter().find(|m| m.model_identifier == "TankVehicle"),
        other => panic!("unknown component {other}"),
    };
    match model {
        Some(info) => {
            let v = info.variable_by_name(name).unwrap_or_else(|| panic!("{component}.{name} is not a variable of {}", info.model_identifier));
            (v.causality, v.var_type())
        }
        None => {
            let (_, c, t) = tank_vehicle_interface().into_iter().find(|(n, _, _)| n == name).unwrap_or_else(|| panic!("vehicle.{name} is not in the TankVehicle interface"));
            (c, t)
        }
    }
}

#[test]
fn ssd_connectors_and_connections_match_the_fmus() {
    let (connectors, connections, step) = parse_ssd();
    assert_eq!(connectors.len(), 12 + 1 + 12 + 12 + 2 + 12 + 2 + 12 + 12, "{connectors:?}");
    for c in &connectors {
        let (causality, ty) = lookup(&c.component, &c.name);
        let kind = match causality {
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Parameter => "parameter",
            other => panic!("{other:?}"),
        };
        assert_eq!(c.kind, kind, "{c:?}");
        assert_eq!(c.ty, ty.name(), "{c:?}");
    }
    assert_eq!(connections.len(), 12 + 1 + 12 + 12);
    for (se, sc, ee, ec) in &connections {
        let (c0, t0) = lookup(se, sc);
        let (c1, t1) = lookup(ee, ec);
        assert_eq!((c0, c1), (Causality::Output, Causality::Input), "{se}.{sc} -> {ee}.{ec}");
        assert_eq!(t0, t1, "{se}.{sc} -> {ee}.{ec}");
        for (e, n) in [(se, sc), (ee, ec)] {
            assert!(connectors.iter().any(|c| &c.component == e && &c.name == n), "{e}.{n} has no connector");
        }
    }
    // every ABS output and every ABS wheel input is connected
    for k in 0..12 {
        assert!(connections.contains(&("vehicle".into(), format!("wheel.omega[{k}]"), "abs".into(), format!("wheel.omega[{k}]"))));
        assert!(connections.contains(&("abs".into(), format!("brake.override[{k}]"), "vehicle".into(), format!("brake.override[{k}]"))));
    }
    assert_eq!(step, "0.002");
}

#[test]
fn osp_system_structure_makes_the_same_connections() {
    let (_, ssd_connections, ssd_step) = parse_ssd();
    let (connections, simulators, step) = parse_osp();
    assert_eq!(connections, ssd_connections);
    assert_eq!(step, ssd_step);
    assert_eq!(simulators, vec![("vehicle".into(), "TankVehicle.fmu".into()), ("abs".into(), "AbsController.fmu".into())]);
}
