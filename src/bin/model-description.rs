//! Prints the `modelDescription.xml` of one of the FMUs of this build, or with `html` its
//! `documentation/index.html` (both used by `scripts/build_fmu.sh`).
//!
//! ```text
//! model-description [WheelsetHunting|BogieFrame] [html]
//! ```

use wheelset_hunting::fmi2::model::FmuModel;
use wheelset_hunting::fmi2::{documentation, frame, model_description, wheelset};

fn print<M: FmuModel>(html: bool) {
    if html {
        print!("{}", documentation::documentation_html::<M>());
    } else {
        print!("{}", model_description::model_description::<M>());
    }
}

fn main() {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let html = args.last().is_some_and(|a| a == "html");
    if html {
        args.pop();
    }
    match args.first().map(String::as_str) {
        None | Some("WheelsetHunting") => print::<wheelset::Values>(html),
        Some("BogieFrame") => print::<frame::Values>(html),
        Some(other) => {
            eprintln!(
                "usage: model-description [WheelsetHunting|BogieFrame] [html]  (unknown model {other:?})"
            );
            std::process::exit(2);
        }
    }
}
