//! The FMI 3.0 `modelDescription.xml` and `terminalsAndIcons/terminalsAndIcons.xml`, written
//! with quick-xml from the same variable table as the FMI 2.0 description: FMI 3.0 only
//! spells it differently (`Float64` elements, dependencies by value reference, the
//! independent variable `time`, event indicators named by their variables).

use std::io;

use quick_xml::Writer;

use crate::fmi::base::Version;
use crate::fmi::description::{
    provenance, render, type_attributes, write_units_categories_experiment,
};
use crate::fmi::model::{by_name, Causality, FmuModel, Terminal, Variable};
use crate::fmi::table::{initial_dependencies, run_time_dependencies};

/// Value reference of the independent variable `time` (FMI 3.0 declares it; no table uses
/// this reference, which a test of `crate::fmus` checks).
pub const TIME_REFERENCE: u32 = 999;

/// The complete FMI 3.0 `modelDescription.xml`. Its `instantiationToken` is the GUID of the
/// FMI 2.0 edition: a digest of the same table, so both change together.
pub fn model_description<M: FmuModel>() -> String {
    model_description_dated::<M>(None)
}

/// With `generationDateAndTime`, as the FMI 2.0 edition's
/// `model_description_dated` (`generationDateAndTime` from the commit).
pub fn model_description_dated<M: FmuModel>(date: Option<&str>) -> String {
    render(|w| write_document::<M>(w, date))
}

fn write_document<M: FmuModel>(w: &mut Writer<Vec<u8>>, date: Option<&str>) -> io::Result<()> {
    let info = &M::INFO;
    w.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "3.0"),
            ("modelName", info.identifier),
            ("instantiationToken", M::guid()),
            ("description", info.description),
        ])
        .with_attributes(provenance(date))
        .with_attributes([("variableNamingConvention", "structured")])
        .write_inner_content(|w| {
            write_interfaces(w, info.identifier)?;
            write_units_categories_experiment::<M>(w)?;
            write_variables::<M>(w)?;
            write_structure::<M>(w)
        })?;
    Ok(())
}

/// Capabilities of both interfaces; each is implemented and tested.
const COMMON_CAPABILITIES: [(&str, &str); 6] = [
    ("needsExecutionTool", "false"),
    ("canBeInstantiatedOnlyOncePerProcess", "false"),
    ("canGetAndSetFMUState", "true"),
    ("canSerializeFMUState", "true"),
    ("providesDirectionalDerivatives", "true"),
    ("providesAdjointDerivatives", "true"),
];

fn write_interfaces(w: &mut Writer<Vec<u8>>, identifier: &str) -> io::Result<()> {
    w.create_element("ModelExchange")
        .with_attribute(("modelIdentifier", identifier))
        .with_attributes(COMMON_CAPABILITIES)
        // No discrete states: nothing to do at the end of an integrator step.
        .with_attribute(("needsCompletedIntegratorStep", "false"))
        .write_empty()?;
    w.create_element("CoSimulation")
        .with_attribute(("modelIdentifier", identifier))
        .with_attributes(COMMON_CAPABILITIES)
        .with_attributes([
            ("canHandleVariableCommunicationStepSize", "true"),
            ("maxOutputDerivativeOrder", "1"),
            ("hasEventMode", "false"),
        ])
        .write_empty()?;
    Ok(())
}

fn write_variables<M: FmuModel>(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    let time = TIME_REFERENCE.to_string();
    w.create_element("ModelVariables")
        .write_inner_content(|w| {
            w.create_element("Float64")
                .with_attributes([
                    ("name", "time"),
                    ("valueReference", time.as_str()),
                    ("causality", "independent"),
                    ("variability", "continuous"),
                    ("description", "Simulation time [s]"),
                ])
                .write_empty()?;
            for var in M::variables() {
                write_variable(w, var)?;
            }
            Ok(())
        })?;
    Ok(())
}

fn write_variable<M: FmuModel>(w: &mut Writer<Vec<u8>>, var: &Variable<M>) -> io::Result<()> {
    let mut attributes: Vec<(&str, String)> = vec![
        ("name", var.name.to_string()),
        ("valueReference", var.vr.to_string()),
        ("description", var.description.to_string()),
        ("causality", var.causality.as_str().to_string()),
        ("variability", var.variability.as_str().to_string()),
    ];
    attributes.extend(type_attributes(var));
    if let Some(k) = var.derivative_of {
        attributes.push(("derivative", state_reference::<M>(k).to_string()));
    }
    w.create_element(var.value_type.name(Version::Fmi3))
        .with_attributes(attributes.iter().map(|(k, v)| (*k, v.as_str())))
        .write_empty()?;
    Ok(())
}

/// Value reference of the variable of continuous state `k`.
fn state_reference<M: FmuModel>(k: usize) -> u32 {
    M::variables()
        .iter()
        .find(|v| v.state == Some(k))
        .expect("every state has a variable")
        .vr
}

/// One element of `ModelStructure` for `var`, with the table positions `deps` of its
/// dependencies, written as value references.
fn write_unknown<M: FmuModel>(
    w: &mut Writer<Vec<u8>>,
    element: &str,
    var: &Variable<M>,
    deps: &[usize],
) -> io::Result<()> {
    let table = M::variables();
    let vr = var.vr.to_string();
    let dependencies = deps
        .iter()
        .map(|&d| table[d].vr.to_string())
        .collect::<Vec<_>>()
        .join(" ");
    let kinds = vec!["dependent"; deps.len()].join(" ");
    w.create_element(element)
        .with_attributes([
            ("valueReference", vr.as_str()),
            ("dependencies", dependencies.as_str()),
            ("dependenciesKind", kinds.as_str()),
        ])
        .write_empty()?;
    Ok(())
}

fn write_structure<M: FmuModel>(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    let vars = M::variables();
    w.create_element("ModelStructure")
        .write_inner_content(|w| {
            for var in vars.iter().filter(|v| v.causality == Causality::Output) {
                write_unknown(w, "Output", var, &run_time_dependencies(var))?;
            }
            for var in vars.iter().filter(|v| v.derivative_of.is_some()) {
                write_unknown(
                    w,
                    "ContinuousStateDerivative",
                    var,
                    &run_time_dependencies(var),
                )?;
            }
            for var in vars.iter().filter(|v| v.is_initial_unknown()) {
                write_unknown(w, "InitialUnknown", var, &initial_dependencies(var))?;
            }
            let mut indicators: Vec<&Variable<M>> = vars
                .iter()
                .filter(|v| v.event_indicator.is_some())
                .collect();
            indicators.sort_by_key(|v| v.event_indicator);
            for var in indicators {
                write_unknown(w, "EventIndicator", var, &run_time_dependencies(var))?;
            }
            Ok(())
        })?;
    Ok(())
}

/// `terminalsAndIcons/terminalsAndIcons.xml`: the model's terminals ([`crate::fmi::model::ModelInfo`]), each
/// a bus of signals that a master connects to the terminal of the same `terminalKind` of
/// another FMU member by member (`matchingRule="plug"`: by member name, all of them).
pub fn terminals_and_icons<M: FmuModel>() -> String {
    render(|w| {
        w.create_element("fmiTerminalsAndIcons")
            .with_attribute(("fmiVersion", "3.0"))
            .write_inner_content(|w| {
                // The schema wants one Terminal at least in a Terminals element: a model
                // without terminals (the vehicle as one unit) writes none.
                if !M::INFO.terminals.is_empty() {
                    w.create_element("Terminals").write_inner_content(|w| {
                        for terminal in M::INFO.terminals {
                            write_terminal::<M>(w, terminal)?;
                        }
                        Ok(())
                    })?;
                }
                Ok(())
            })?;
        Ok(())
    })
}

fn write_terminal<M: FmuModel>(w: &mut Writer<Vec<u8>>, terminal: &Terminal) -> io::Result<()> {
    w.create_element("Terminal")
        .with_attributes([
            ("name", terminal.name),
            ("matchingRule", "plug"),
            ("terminalKind", terminal.kind),
            ("description", terminal.description),
        ])
        .write_inner_content(|w| {
            for (variable, member) in terminal.members {
                assert!(
                    by_name::<M>(variable).is_some(),
                    "terminal {}: no variable {variable}",
                    terminal.name
                );
                w.create_element("TerminalMemberVariable")
                    .with_attributes([
                        ("variableName", *variable),
                        ("memberName", *member),
                        ("variableKind", "signal"),
                    ])
                    .write_empty()?;
            }
            Ok(())
        })?;
    Ok(())
}
