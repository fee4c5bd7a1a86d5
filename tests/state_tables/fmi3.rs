//! The FMI 3.0 functions in every state against the state table of the standard (section
//! 2.3, read with the masks of the Reference FMUs' `fmi3Functions.c`), written out here
//! independently of the FMU's code, beside the FMI 2.0 table of [`super`].
#![allow(dead_code)]

use wheelset_hunting::fmi::base::Kind;
use wheelset_hunting::fmi::model::FmuModel;

use wheelset_hunting::fmi3::types::fmi3Status::*;
use wheelset_hunting::fmus::{frame, wheelset};

use crate::common::fmi3::*;

fn every_function_in_every_state<M: FmuModel>() {
    let mut wrong = vec![];
    let mut checked = 0;
    for (kind, states) in [
        (Kind::CoSimulation, CS_STATES),
        (Kind::ModelExchange, ME_STATES),
    ] {
        for (name, cs, me, call) in table::<M>() {
            let allowed = if kind == Kind::CoSimulation { cs } else { me };
            for state in states {
                let fmu = instance_in::<M>(kind, state);
                let expected = if allowed.split(' ').any(|s| s == state) {
                    fmi3OK
                } else {
                    fmi3Error
                };
                let got = call(&fmu);
                if got != expected {
                    wrong.push(format!(
                        "{name} in {state} ({kind:?}): {got:?}, expected {expected:?}; {}",
                        fmu.last_message()
                    ));
                } else if expected == fmi3Error && !fmu.last_message().contains(name) {
                    wrong.push(format!(
                        "{name} in {state} ({kind:?}): the refusal is not logged under its \
                         name: {:?}",
                        fmu.last_message()
                    ));
                }
                checked += 1;
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "{} of {checked} wrong:\n{}",
        wrong.len(),
        wrong.join("\n")
    );
    // Every function that takes an instance, in every state of both interfaces.
    assert_eq!(table::<M>().len(), 39);
    assert_eq!(checked, 2 * 6 * 39);
}

/// The table for the three models.
pub fn every_fmi3_function_in_every_state_returns_what_the_standard_demands() {
    every_function_in_every_state::<wheelset::Values>();
    every_function_in_every_state::<frame::Values>();
    every_function_in_every_state::<wheelset_hunting::fmus::bogie::Values>();
}
