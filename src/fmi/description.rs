//! What the `modelDescription.xml` of both editions share: the unit definitions, the log
//! categories, the default experiment, the root element's provenance and the number format.

use std::io;

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;

use super::logging::Category;
use super::model::{FmuModel, Variable};
use super::simulation::{DEFAULT_START_TIME, DEFAULT_TOLERANCE};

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
pub fn provenance(date: Option<&str>) -> Vec<(&'static str, &str)> {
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

pub fn number(x: f64) -> String {
    format!("{x:?}")
}

/// `DefaultExperiment`, the same in both editions.
pub fn write_default_experiment<M: FmuModel>(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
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

pub fn write_units(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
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

pub fn write_log_categories(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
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

/// The attributes of a variable's type element that both editions write alike, in their
/// order: `unit`, `displayUnit`, `min`, `max`, `start` (each where the row has it).
pub fn type_attributes<M: FmuModel>(var: &Variable<M>) -> Vec<(&'static str, String)> {
    [
        ("unit", var.unit.map(str::to_string)),
        ("displayUnit", var.display_unit.map(str::to_string)),
        ("min", var.min.map(|x| var.format(x))),
        ("max", var.max.map(|x| var.format(x))),
        ("start", var.start().map(|x| var.format(x))),
    ]
    .into_iter()
    .filter_map(|(key, value)| Some((key, value?)))
    .collect()
}

/// A description as text: the XML declaration, what `write` writes, a final newline.
pub fn render(write: impl FnOnce(&mut Writer<Vec<u8>>) -> io::Result<()>) -> String {
    let mut writer = Writer::new_with_indent(Vec::new(), b' ', 2);
    writer
        .write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))
        .and_then(|()| write(&mut writer))
        .expect("writing to a Vec cannot fail");
    let mut text = String::from_utf8(writer.into_inner()).expect("quick-xml writes UTF-8");
    text.push('\n');
    text
}

/// The elements both editions write between the interfaces and the variables:
/// `UnitDefinitions`, `LogCategories`, `DefaultExperiment`.
pub fn write_units_categories_experiment<M: FmuModel>(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    write_units(w)?;
    write_log_categories(w)?;
    write_default_experiment::<M>(w)
}

#[cfg(test)]
mod tests {
    use super::generation_date;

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
}
