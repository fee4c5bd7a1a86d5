//! `modelDescription.xml`, written with quick-xml from the variable table.

use std::io;

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;

use super::instance::Version;
use super::logging::Category;
use super::model::FmuModel;
use super::variables::{initial_dependencies, run_time_dependencies, Causality, Variable};

/// `DefaultExperiment` of every model: the start time and the tolerance (the stop time and
/// the step are the model's, [`super::model::ModelInfo`]).
pub const DEFAULT_START_TIME: f64 = 0.0;
pub const DEFAULT_TOLERANCE: f64 = 1e-8;

/// A unit as SI base-unit exponents `(kg, m, s, rad)`, with display units and their factors
/// (`value_display = factor * value`).
struct UnitDefinition {
    name: &'static str,
    exponents: [i32; 4],
    display: &'static [(&'static str, f64)],
}

const DEG_PER_RAD: f64 = 180.0 / std::f64::consts::PI;

const UNITS: &[UnitDefinition] = &[
    UnitDefinition {
        name: "kg",
        exponents: [1, 0, 0, 0],
        display: &[],
    },
    UnitDefinition {
        name: "kg.m2",
        exponents: [1, 2, 0, 0],
        display: &[],
    },
    UnitDefinition {
        name: "m",
        exponents: [0, 1, 0, 0],
        display: &[("mm", 1e3)],
    },
    UnitDefinition {
        name: "m/s",
        exponents: [0, 1, -1, 0],
        display: &[("km/h", 3.6), ("mm/s", 1e3)],
    },
    UnitDefinition {
        name: "rad",
        exponents: [0, 0, 0, 1],
        display: &[("mrad", 1e3), ("deg", DEG_PER_RAD)],
    },
    UnitDefinition {
        name: "rad/s",
        exponents: [0, 0, -1, 1],
        display: &[("mrad/s", 1e3), ("deg/s", DEG_PER_RAD)],
    },
    UnitDefinition {
        name: "N",
        exponents: [1, 1, -2, 0],
        display: &[("kN", 1e-3)],
    },
    UnitDefinition {
        name: "N/s",
        exponents: [1, 1, -3, 0],
        display: &[("kN/s", 1e-3)],
    },
    UnitDefinition {
        name: "N.m",
        exponents: [1, 2, -2, 0],
        display: &[("kN.m", 1e-3)],
    },
    UnitDefinition {
        name: "N/m",
        exponents: [1, 0, -2, 0],
        display: &[("kN/mm", 1e-6)],
    },
    UnitDefinition {
        name: "N.s/m",
        exponents: [1, 0, -1, 0],
        display: &[],
    },
    UnitDefinition {
        name: "J",
        exponents: [1, 2, -2, 0],
        display: &[("kJ", 1e-3)],
    },
    UnitDefinition {
        name: "W",
        exponents: [1, 2, -3, 0],
        display: &[("kW", 1e-3)],
    },
    UnitDefinition {
        name: "m/s2",
        exponents: [0, 1, -2, 0],
        display: &[],
    },
    UnitDefinition {
        name: "rad/s2",
        exponents: [0, 0, -2, 1],
        display: &[],
    },
    UnitDefinition {
        name: "Hz",
        exponents: [0, 0, -1, 0],
        display: &[],
    },
];

/// Whether `unit` is declared and `display` (if any) is one of its display units.
pub fn unit_is_declared(unit: &str, display: Option<&str>) -> bool {
    UNITS.iter().any(|u| {
        u.name == unit && display.is_none_or(|d| u.display.iter().any(|(name, _)| *name == d))
    })
}

/// The GUID: a digest of the model description itself, so any change of the interface
/// gives a new GUID and a master can never pair a binary with a foreign description.
pub fn guid<M: FmuModel>() -> &'static str {
    // Kept inline (no heap), so that unloading the library leaves nothing allocated.
    let bytes = M::guid_cell().get_or_init(|| {
        let hex = format!("{:032x}", fnv1a_128(render::<M>("", None).as_bytes()));
        let text = format!(
            "{{{}-{}-{}-{}-{}}}",
            &hex[0..8],
            &hex[8..12],
            &hex[12..16],
            &hex[16..20],
            &hex[20..32]
        );
        text.as_bytes()
            .try_into()
            .expect("a braced GUID has 38 characters")
    });
    std::str::from_utf8(bytes).expect("hex digits are ASCII")
}

/// The complete `modelDescription.xml`, without a generation date (the committed copy).
pub fn model_description<M: FmuModel>() -> String {
    render::<M>(guid::<M>(), None)
}

/// The `modelDescription.xml` of a build, with `generationDateAndTime` (an `xs:dateTime`
/// such as `2026-12-16T10:00:00Z`, from the commit: [`generation_date`]). The date is not
/// part of the GUID's digest: a rebuild of the same interface keeps its GUID.
pub fn model_description_dated<M: FmuModel>(date: Option<&str>) -> String {
    render::<M>(guid::<M>(), date)
}

/// `seconds` since 1970 (`SOURCE_DATE_EPOCH`) as an `xs:dateTime` in UTC.
pub fn generation_date(seconds: u64) -> String {
    let (days, rest) = (seconds / 86_400, seconds % 86_400);
    // Civil date from the day count (Gregorian, era of 400 years = 146,097 days).
    let z = days as i64 + 719_468;
    let era = z.div_euclid(146_097);
    let day_of_era = z - era * 146_097;
    let year_of_era =
        (day_of_era - day_of_era / 1460 + day_of_era / 36_524 - day_of_era / 146_096) / 365;
    let day_of_year = day_of_era - (365 * year_of_era + year_of_era / 4 - year_of_era / 100);
    let month_index = (5 * day_of_year + 2) / 153;
    let day = day_of_year - (153 * month_index + 2) / 5 + 1;
    let month = if month_index < 10 {
        month_index + 3
    } else {
        month_index - 9
    };
    let year = year_of_era + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02}T{:02}:{:02}:{:02}Z",
        rest / 3600,
        rest % 3600 / 60,
        rest % 60
    )
}

/// The root element's attributes that both editions share after their first ones: version,
/// generation tool and, for a build, date.
pub(crate) fn provenance(date: Option<&str>) -> Vec<(&'static str, &str)> {
    let mut attributes = vec![
        ("version", env!("CARGO_PKG_VERSION")),
        (
            "generationTool",
            concat!("wheelset_hunting ", env!("CARGO_PKG_VERSION")),
        ),
    ];
    if let Some(date) = date {
        attributes.push(("generationDateAndTime", date));
    }
    attributes
}

/// 128-bit FNV-1a: not cryptographic, which a GUID need not be.
pub(crate) fn fnv1a_128(bytes: &[u8]) -> u128 {
    const OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
    const PRIME: u128 = 0x0000000001000000000000000000013b;
    bytes
        .iter()
        .fold(OFFSET, |h, &b| (h ^ b as u128).wrapping_mul(PRIME))
}

pub(crate) fn number(x: f64) -> String {
    format!("{x:?}")
}

fn render<M: FmuModel>(guid: &str, date: Option<&str>) -> String {
    let mut writer = Writer::new_with_indent(Vec::new(), b' ', 2);
    write_document::<M>(&mut writer, guid, date).expect("writing to a Vec cannot fail");
    let mut text = String::from_utf8(writer.into_inner()).expect("quick-xml writes UTF-8");
    text.push('\n');
    text
}

fn write_document<M: FmuModel>(
    w: &mut Writer<Vec<u8>>,
    guid: &str,
    date: Option<&str>,
) -> io::Result<()> {
    let info = &M::INFO;
    let event_indicators = M::EVENT_INDICATORS.to_string();
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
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
            write_units(w)?;
            write_log_categories(w)?;
            write_default_experiment::<M>(w)?;
            write_variables::<M>(w)?;
            write_structure::<M>(w)
        })?;
    Ok(())
}

/// `DefaultExperiment`, the same in both editions.
pub(crate) fn write_default_experiment<M: FmuModel>(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    let info = &M::INFO;
    w.create_element("DefaultExperiment")
        .with_attributes([
            ("startTime", number(DEFAULT_START_TIME).as_str()),
            ("stopTime", number(info.default_stop_time).as_str()),
            ("tolerance", number(DEFAULT_TOLERANCE).as_str()),
            ("stepSize", number(info.default_step_size).as_str()),
        ])
        .write_empty()?;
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

pub(crate) fn write_units(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    const BASE: [&str; 4] = ["kg", "m", "s", "rad"];
    w.create_element("UnitDefinitions")
        .write_inner_content(|w| {
            for unit in UNITS {
                w.create_element("Unit")
                    .with_attribute(("name", unit.name))
                    .write_inner_content(|w| {
                        let exponents: Vec<(&str, String)> = BASE
                            .iter()
                            .zip(unit.exponents)
                            .filter(|(_, e)| *e != 0)
                            .map(|(b, e)| (*b, e.to_string()))
                            .collect();
                        w.create_element("BaseUnit")
                            .with_attributes(exponents.iter().map(|(b, e)| (*b, e.as_str())))
                            .write_empty()?;
                        for (name, factor) in unit.display {
                            w.create_element("DisplayUnit")
                                .with_attributes([
                                    ("name", *name),
                                    ("factor", number(*factor).as_str()),
                                ])
                                .write_empty()?;
                        }
                        Ok(())
                    })?;
            }
            Ok(())
        })?;
    Ok(())
}

pub(crate) fn write_log_categories(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    w.create_element("LogCategories").write_inner_content(|w| {
        for category in Category::ALL {
            w.create_element("Category")
                .with_attributes([
                    ("name", category.name()),
                    ("description", category.description()),
                ])
                .write_empty()?;
        }
        Ok(())
    })?;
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
            let mut attributes: Vec<(&str, String)> = vec![];
            if let Some(unit) = var.unit {
                attributes.push(("unit", unit.to_string()));
            }
            if let Some(display) = var.display_unit {
                attributes.push(("displayUnit", display.to_string()));
            }
            if let Some(min) = var.min {
                attributes.push(("min", var.format(min)));
            }
            if let Some(max) = var.max {
                attributes.push(("max", var.format(max)));
            }
            if let Some(start) = var.start() {
                attributes.push(("start", var.format(start)));
            }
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Against GNU `date -u -d @SECONDS +%FT%TZ`: the epoch, leap days in a year divisible
    /// by 400 and by 4, and 2100, which is not a leap year.
    #[test]
    fn the_generation_date_is_the_utc_calendar_date() {
        for (seconds, date) in [
            (0, "1970-01-01T00:00:00Z"),
            (951_782_400, "2000-02-29T00:00:00Z"),
            (1_709_208_000, "2024-02-29T12:00:00Z"),
            (1_797_417_600, "2026-12-16T10:40:00Z"),
            (4_107_542_399, "2100-02-28T23:59:59Z"),
        ] {
            assert_eq!(generation_date(seconds), date);
        }
    }

    /// A build's description differs from the committed one by the date alone, and the
    /// GUID does not see it.
    #[test]
    fn the_date_is_one_attribute_and_not_in_the_guid() {
        use crate::fmi2::wheelset::Values;
        let plain = model_description::<Values>();
        let dated = model_description_dated::<Values>(Some("2026-12-16T10:40:00Z"));
        assert_eq!(
            dated.replace(" generationDateAndTime=\"2026-12-16T10:40:00Z\"", ""),
            plain
        );
        let dated3 = crate::fmi3::model_description::model_description_dated::<Values>(Some("x"));
        assert!(dated3.contains(" generationDateAndTime=\"x\""));
        assert!(dated.contains(guid::<Values>()));
    }
}
