//! Prints the `modelDescription.xml` of one of the FMUs of this build, with `html` its
//! `documentation/index.html`, with `png` its `model.png`, with `fmi3` its FMI 3.0
//! `modelDescription.xml`, with `terminals` its FMI 3.0 `terminalsAndIcons.xml` (all used by
//! `scripts/build_fmu.sh`).
//!
//! ```text
//! model-description [WheelsetHunting|BogieFrame|BogieHunting|CarBody|VehicleHunting] [html|png|fmi3|terminals]
//! ```
//! With `SOURCE_DATE_EPOCH` set (scripts/build_fmu.sh sets it to the commit's time), the
//! descriptions carry it as `generationDateAndTime`.

use std::io::Write;

use wheelset_hunting::fmi::model::FmuModel;
use wheelset_hunting::fmi::{description, documentation, icon};
use wheelset_hunting::fmi2::model_description;
use wheelset_hunting::fmi3;
use wheelset_hunting::fmus::{bogie, carbody, frame, vehicle, wheelset};

fn print<M: FmuModel>(what: Option<&str>) {
    let date = std::env::var("SOURCE_DATE_EPOCH").ok().map(|text| {
        let seconds = text.trim().parse().unwrap_or_else(|_| {
            eprintln!("model-description: SOURCE_DATE_EPOCH is not a count of seconds: {text:?}");
            std::process::exit(2);
        });
        description::generation_date(seconds)
    });
    let date = date.as_deref();
    let bytes = match what {
        Some("html") => documentation::documentation_html::<M>().into_bytes(),
        Some("png") => icon::png(M::INFO.icon),
        Some("fmi3") => fmi3::model_description::model_description_dated::<M>(date).into_bytes(),
        Some("terminals") => fmi3::model_description::terminals_and_icons::<M>().into_bytes(),
        _ => model_description::model_description_dated::<M>(date).into_bytes(),
    };
    std::io::stdout()
        .write_all(&bytes)
        .expect("stdout is writable");
}

fn main() {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let what = match args.last().map(String::as_str) {
        Some(kind @ ("html" | "png" | "fmi3" | "terminals")) => {
            let kind = kind.to_string();
            args.pop();
            Some(kind)
        }
        _ => None,
    };
    match args.first().map(String::as_str) {
        None | Some("WheelsetHunting") => print::<wheelset::Values>(what.as_deref()),
        Some("BogieFrame") => print::<frame::Values>(what.as_deref()),
        Some("BogieHunting") => print::<bogie::Values>(what.as_deref()),
        Some("CarBody") => print::<carbody::Values>(what.as_deref()),
        Some("VehicleHunting") => print::<vehicle::Values>(what.as_deref()),
        Some(other) => {
            eprintln!(
                "usage: model-description [WheelsetHunting|BogieFrame|BogieHunting|CarBody|VehicleHunting] [html|png|fmi3|terminals]  (unknown model {other:?})"
            );
            std::process::exit(2);
        }
    }
}
