//! The FMI 3.0 functions in every state against the state table of the standard (section
//! 2.3, read with the masks of the Reference FMUs' `fmi3Functions.c`), written out here
//! independently of the FMU's code, beside the FMI 2.0 table of [`super`].
#![allow(dead_code)]

use wheelset_hunting::fmi::base::Kind;
use wheelset_hunting::fmi::model::FmuModel;

use wheelset_hunting::fmi3::types::fmi3Status::*;
use wheelset_hunting::fmus::{carbody, frame, vehicle, wheelset};

use crate::common::fmi3::*;

fn every_function_in_every_state<M: FmuModel>() {
    let rows: Vec<_> = table::<M>()
        .into_iter()
        .map(|(name, cs, me, call)| (name, cs, me, call, fmi3OK))
        .collect();
    let checked = super::check_in_every_state(
        [
            (Kind::CoSimulation, "CoSimulation", CS_STATES),
            (Kind::ModelExchange, "ModelExchange", ME_STATES),
        ],
        &rows,
        instance_in::<M>,
        |call, fmu, _| call(fmu),
        |fmu| fmu.last_message(),
        fmi3Error,
    );
    // Every function that takes an instance, in every state of both interfaces.
    assert_eq!(table::<M>().len(), 39);
    assert_eq!(checked, 2 * 6 * 39);
}

/// The table for the five models.
pub fn every_fmi3_function_in_every_state_returns_what_the_standard_demands() {
    every_function_in_every_state::<wheelset::Values>();
    every_function_in_every_state::<frame::Values>();
    every_function_in_every_state::<wheelset_hunting::fmus::bogie::Values>();
    every_function_in_every_state::<carbody::Values>();
    every_function_in_every_state::<vehicle::Values>();
}
