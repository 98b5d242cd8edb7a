//! `modelDescription.xml` generated from a model's [`ModelInfo`] (its variables table): the
//! same table drives the glue's get/set dispatch, so the XML and the binary cannot disagree.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

use super::model::ModelInfo;
use super::variables::{Causality, Initial, Kind, Unit, Variability, Variable};
use std::fmt::Write;

/// XML attribute escaping.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for ch in s.chars() {
        match ch {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

/// Shortest text that reads back as the same f64 (xs:double).
pub fn real_text(x: f64) -> String {
    format!("{x:?}").replace("inf", "INF")
}

/// The XML name of a causality.
pub fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

/// The XML name of a variability.
pub fn variability_name(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

/// The XML name of an `initial` value.
pub fn initial_name(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

/// The distinct units used by the variables, in order of first use.
pub fn units_used(info: &ModelInfo) -> Vec<&'static Unit> {
    let mut units: Vec<&'static Unit> = Vec::new();
    for v in info.variables {
        if let Some(u) = v.unit() {
            if !units.iter().any(|known| known.name == u.name) {
                units.push(u);
            }
        }
    }
    units
}

/// 1-based indices (ModelVariables order) of the outputs.
fn output_indices(info: &ModelInfo) -> Vec<usize> {
    info.variables.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).map(|(i, _)| i + 1).collect()
}

fn input_indices(info: &ModelInfo) -> Vec<usize> {
    info.variables.iter().enumerate().filter(|(_, v)| v.causality == Causality::Input).map(|(i, _)| i + 1).collect()
}

/// Variables that are initial unknowns of a co-simulation FMU (FMI 2.0 section 2.2.8):
/// outputs with initial approx/calculated and calculated parameters.
fn initial_unknown_indices(info: &ModelInfo) -> Vec<usize> {
    info.variables
        .iter()
        .enumerate()
        .filter(|(_, v)| match v.causality {
            Causality::Output => v.initial != Some(Initial::Exact),
            Causality::CalculatedParameter => true,
            _ => false,
        })
        .map(|(i, _)| i + 1)
        .collect()
}

fn join(indices: &[usize]) -> String {
    indices.iter().map(|i| i.to_string()).collect::<Vec<_>>().join(" ")
}

fn write_variable(xml: &mut String, index: usize, v: &Variable) {
    let _ = writeln!(xml, "    <!-- {index} -->");
    let _ = write!(
        xml,
        "    <ScalarVariable name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{}\" variability=\"{}\"",
        escape(v.name),
        v.value_reference,
        escape(v.description),
        causality_name(v.causality),
        variability_name(v.variability)
    );
    if let Some(i) = v.initial {
        let _ = write!(xml, " initial=\"{}\"", initial_name(i));
    }
    xml.push_str(">\n");
    match v.kind {
        Kind::Real { start, unit, display_unit, min, max } => {
            xml.push_str("      <Real");
            if let Some(u) = unit {
                let _ = write!(xml, " unit=\"{}\"", escape(u.name));
            }
            if let Some(d) = display_unit {
                let _ = write!(xml, " displayUnit=\"{}\"", escape(d));
            }
            if let Some(x) = min {
                let _ = write!(xml, " min=\"{}\"", real_text(x));
            }
            if let Some(x) = max {
                let _ = write!(xml, " max=\"{}\"", real_text(x));
            }
            if let Some(x) = start {
                let _ = write!(xml, " start=\"{}\"", real_text(x));
            }
            xml.push_str("/>\n");
        }
        Kind::Integer { start, min, max } => {
            xml.push_str("      <Integer");
            if let Some(x) = min {
                let _ = write!(xml, " min=\"{x}\"");
            }
            if let Some(x) = max {
                let _ = write!(xml, " max=\"{x}\"");
            }
            if let Some(x) = start {
                let _ = write!(xml, " start=\"{x}\"");
            }
            xml.push_str("/>\n");
        }
        Kind::Boolean { start } => {
            xml.push_str("      <Boolean");
            if let Some(x) = start {
                let _ = write!(xml, " start=\"{x}\"");
            }
            xml.push_str("/>\n");
        }
        Kind::String { start } => {
            xml.push_str("      <String");
            if let Some(x) = start {
                let _ = write!(xml, " start=\"{}\"", escape(x));
            }
            xml.push_str("/>\n");
        }
    }
    xml.push_str("    </ScalarVariable>\n");
}

/// The complete `modelDescription.xml` text of a model.
pub fn model_description_xml(info: &ModelInfo) -> String {
    let mut xml = String::new();
    xml.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        xml,
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{}\" guid=\"{}\" description=\"{}\" generationTool=\"tankdyn {}\" variableNamingConvention=\"structured\">",
        escape(info.model_name),
        escape(info.guid),
        escape(info.description),
        env!("CARGO_PKG_VERSION")
    );
    // The optional capabilities come from a fresh instance (they do not depend on values).
    let caps = (info.create)().capabilities();
    let _ = writeln!(
        xml,
        "  <CoSimulation modelIdentifier=\"{}\" needsExecutionTool=\"false\" canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"{}\" maxOutputDerivativeOrder=\"{}\" canRunAsynchronuously=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"{}\" canSerializeFMUstate=\"{}\" providesDirectionalDerivative=\"false\"/>",
        escape(info.model_identifier),
        caps.interpolation_step.is_some(),
        caps.output_derivatives as u8,
        caps.fmu_state,
        caps.fmu_state
    );
    let units = units_used(info);
    if !units.is_empty() {
        xml.push_str("  <UnitDefinitions>\n");
        for u in units {
            let _ = writeln!(xml, "    <Unit name=\"{}\">", escape(u.name));
            let b = u.base;
            let mut base = String::new();
            for (name, exp) in [("kg", b.kg), ("m", b.m), ("s", b.s), ("A", b.a), ("K", b.k), ("mol", b.mol), ("cd", b.cd), ("rad", b.rad)] {
                if exp != 0 {
                    let _ = write!(base, " {name}=\"{exp}\"");
                }
            }
            let _ = writeln!(xml, "      <BaseUnit{base}/>");
            for d in u.display_units {
                let _ = write!(xml, "      <DisplayUnit name=\"{}\" factor=\"{}\"", escape(d.name), real_text(d.factor));
                if d.offset != 0.0 {
                    let _ = write!(xml, " offset=\"{}\"", real_text(d.offset));
                }
                xml.push_str("/>\n");
            }
            xml.push_str("    </Unit>\n");
        }
        xml.push_str("  </UnitDefinitions>\n");
    }
    xml.push_str("  <LogCategories>\n");
    for c in info.log_categories {
        let _ = writeln!(xml, "    <Category name=\"{}\" description=\"{}\"/>", escape(c.name), escape(c.description));
    }
    xml.push_str("  </LogCategories>\n");
    let d = info.default_experiment;
    let _ = writeln!(
        xml,
        "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" stepSize=\"{}\"/>",
        real_text(d.start_time),
        real_text(d.stop_time),
        real_text(d.step_size)
    );
    xml.push_str("  <ModelVariables>\n");
    for (i, v) in info.variables.iter().enumerate() {
        write_variable(&mut xml, i + 1, v);
    }
    xml.push_str("  </ModelVariables>\n");
    xml.push_str("  <ModelStructure>\n");
    let outputs = output_indices(info);
    let inputs = join(&input_indices(info));
    if !outputs.is_empty() {
        xml.push_str("    <Outputs>\n");
        for i in &outputs {
            // Direct feedthrough: every output is a function of the held inputs.
            let _ = writeln!(xml, "      <Unknown index=\"{i}\" dependencies=\"{inputs}\"/>");
        }
        xml.push_str("    </Outputs>\n");
    }
    let initial = initial_unknown_indices(info);
    if !initial.is_empty() {
        xml.push_str("    <InitialUnknowns>\n");
        for i in &initial {
            // No dependencies attribute: depends on all knowns (parameters and inputs).
            let _ = writeln!(xml, "      <Unknown index=\"{i}\"/>");
        }
        xml.push_str("    </InitialUnknowns>\n");
    }
    xml.push_str("  </ModelStructure>\n");
    xml.push_str("</fmiModelDescription>\n");
    xml
}
