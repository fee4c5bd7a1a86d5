//! The FMI 2.0 `modelDescription.xml`, written with quick-xml from the variable table.

use std::io;

use quick_xml::events::Event;
use quick_xml::Writer;

use crate::fmi::base::Version;
use crate::fmi::description::{
    self, provenance, type_attributes, write_units_categories_experiment,
};
use crate::fmi::model::{Causality, FmuModel, Variable};
use crate::fmi::table::{initial_dependencies, run_time_dependencies};

/// The complete `modelDescription.xml`, without a generation date (the committed copy).
pub fn model_description<M: FmuModel>() -> String {
    render::<M>(M::guid(), None)
}

/// The description with an empty `guid`, of which the GUID is the digest
/// ([`crate::fmus::guid`]).
pub fn without_guid<M: FmuModel>() -> String {
    render::<M>("", None)
}

/// The `modelDescription.xml` of a build, with `generationDateAndTime` (an `xs:dateTime`
/// such as `2026-12-16T10:00:00Z`, from the commit: [`generation_date`]). The date is not
/// part of the GUID's digest: a rebuild of the same interface keeps its GUID.
pub fn model_description_dated<M: FmuModel>(date: Option<&str>) -> String {
    render::<M>(M::guid(), date)
}

fn render<M: FmuModel>(guid: &str, date: Option<&str>) -> String {
    description::render(|w| write_document::<M>(w, guid, date))
}

fn write_document<M: FmuModel>(
    w: &mut Writer<Vec<u8>>,
    guid: &str,
    date: Option<&str>,
) -> io::Result<()> {
    let info = &M::INFO;
    let event_indicators = M::EVENT_INDICATORS.to_string();
    w.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "2.0"),
            ("modelName", info.identifier),
            ("guid", guid),
            ("description", info.description),
        ])
        .with_attributes(provenance(date))
        .with_attributes([
            ("variableNamingConvention", "structured"),
            ("numberOfEventIndicators", event_indicators.as_str()),
        ])
        .write_inner_content(|w| {
            write_model_exchange(w, info.identifier)?;
            write_co_simulation(w, info.identifier)?;
            write_units_categories_experiment::<M>(w)?;
            write_variables::<M>(w)?;
            write_structure::<M>(w)
        })?;
    Ok(())
}

/// Capabilities common to both interfaces; each is implemented and tested.
const COMMON_CAPABILITIES: [(&str, &str); 6] = [
    ("needsExecutionTool", "false"),
    ("canBeInstantiatedOnlyOncePerProcess", "false"),
    ("canNotUseMemoryManagementFunctions", "true"),
    ("canGetAndSetFMUstate", "true"),
    ("canSerializeFMUstate", "true"),
    ("providesDirectionalDerivative", "true"),
];

fn write_model_exchange(w: &mut Writer<Vec<u8>>, identifier: &str) -> io::Result<()> {
    w.create_element("ModelExchange")
        .with_attribute(("modelIdentifier", identifier))
        // No discrete states: nothing to do at the end of an integrator step.
        .with_attribute(("completedIntegratorStepNotNeeded", "true"))
        .with_attributes(COMMON_CAPABILITIES)
        .write_empty()?;
    Ok(())
}

fn write_co_simulation(w: &mut Writer<Vec<u8>>, identifier: &str) -> io::Result<()> {
    w.create_element("CoSimulation")
        .with_attribute(("modelIdentifier", identifier))
        .with_attributes([
            ("canHandleVariableCommunicationStepSize", "true"),
            ("canInterpolateInputs", "true"),
            ("maxOutputDerivativeOrder", "1"),
            ("canRunAsynchronuously", "false"),
        ])
        .with_attributes(COMMON_CAPABILITIES)
        .write_empty()?;
    Ok(())
}

fn write_variables<M: FmuModel>(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    w.create_element("ModelVariables")
        .write_inner_content(|w| {
            for (index, var) in M::variables().iter().enumerate() {
                w.write_event(Event::Comment(quick_xml::events::BytesText::new(&format!(
                    " index {} ",
                    index + 1
                ))))?;
                write_variable(w, var)?;
            }
            Ok(())
        })?;
    Ok(())
}

fn write_variable<M: FmuModel>(w: &mut Writer<Vec<u8>>, var: &Variable<M>) -> io::Result<()> {
    let vr = var.vr.to_string();
    w.create_element("ScalarVariable")
        .with_attributes([
            ("name", var.name),
            ("valueReference", vr.as_str()),
            ("description", var.description),
            ("causality", var.causality.as_str()),
            ("variability", var.variability.as_str()),
        ])
        .write_inner_content(|w| {
            let mut attributes = type_attributes(var);
            if let Some(k) = var.derivative_of {
                attributes.push(("derivative", state_variable_index::<M>(k).to_string()));
            }
            w.create_element(var.value_type.name(Version::Fmi2))
                .with_attributes(attributes.iter().map(|(k, v)| (*k, v.as_str())))
                .write_empty()?;
            Ok(())
        })?;
    Ok(())
}

/// 1-based position in `ModelVariables` of continuous state `k`.
fn state_variable_index<M: FmuModel>(k: usize) -> usize {
    M::variables()
        .iter()
        .position(|v| v.state == Some(k))
        .expect("every state has a variable")
        + 1
}

/// One `Unknown` at 1-based `index`, with the table positions `deps` of its dependencies
/// (in table order).
fn write_unknown(w: &mut Writer<Vec<u8>>, index: usize, deps: &[usize]) -> io::Result<()> {
    let indices: Vec<usize> = deps.iter().map(|d| d + 1).collect();
    let list = |item: &dyn Fn(usize) -> String| {
        indices
            .iter()
            .map(|&i| item(i))
            .collect::<Vec<_>>()
            .join(" ")
    };
    let index = index.to_string();
    let dependencies = list(&|i| i.to_string());
    let kinds = list(&|_| "dependent".to_string());
    w.create_element("Unknown")
        .with_attributes([
            ("index", index.as_str()),
            ("dependencies", dependencies.as_str()),
            ("dependenciesKind", kinds.as_str()),
        ])
        .write_empty()?;
    Ok(())
}

fn write_structure<M: FmuModel>(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    let indexed = || M::variables().iter().enumerate().map(|(i, v)| (i + 1, v));
    w.create_element("ModelStructure")
        .write_inner_content(|w| {
            w.create_element("Outputs").write_inner_content(|w| {
                for (index, var) in indexed().filter(|(_, v)| v.causality == Causality::Output) {
                    write_unknown(w, index, &run_time_dependencies(var))?;
                }
                Ok(())
            })?;
            w.create_element("Derivatives").write_inner_content(|w| {
                for (index, var) in indexed().filter(|(_, v)| v.derivative_of.is_some()) {
                    write_unknown(w, index, &run_time_dependencies(var))?;
                }
                Ok(())
            })?;
            w.create_element("InitialUnknowns")
                .write_inner_content(|w| {
                    for (index, var) in indexed().filter(|(_, v)| v.is_initial_unknown()) {
                        write_unknown(w, index, &initial_dependencies(var))?;
                    }
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(())
}
