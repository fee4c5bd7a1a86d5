//! Prints the `modelDescription.xml` of one of the FMUs of this build, with `html` its
//! `documentation/index.html`, with `png` its `model.png` (all used by `scripts/build_fmu.sh`).
//!
//! ```text
//! model-description [WheelsetHunting|BogieFrame] [html|png]
//! ```

use std::io::Write;

use wheelset_hunting::fmi2::model::FmuModel;
use wheelset_hunting::fmi2::{documentation, frame, icon, model_description, wheelset};

fn print<M: FmuModel>(what: Option<&str>) {
    let bytes = match what {
        Some("html") => documentation::documentation_html::<M>().into_bytes(),
        Some("png") => icon::png(M::INFO.icon),
        _ => model_description::model_description::<M>().into_bytes(),
    };
    std::io::stdout()
        .write_all(&bytes)
        .expect("stdout is writable");
}

fn main() {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let what = match args.last().map(String::as_str) {
        Some(kind @ ("html" | "png")) => {
            let kind = kind.to_string();
            args.pop();
            Some(kind)
        }
        _ => None,
    };
    match args.first().map(String::as_str) {
        None | Some("WheelsetHunting") => print::<wheelset::Values>(what.as_deref()),
        Some("BogieFrame") => print::<frame::Values>(what.as_deref()),
        Some(other) => {
            eprintln!(
                "usage: model-description [WheelsetHunting|BogieFrame] [html|png]  (unknown model {other:?})"
            );
            std::process::exit(2);
        }
    }
}
