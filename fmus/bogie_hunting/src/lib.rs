//! The shared library of the `BogieHunting` FMU: the FMI 2.0 and FMI 3.0 entry points for the
//! monolithic bogie. Everything is in the `wheelset_hunting` crate; this crate only names the
//! model.
#![allow(non_snake_case)]

type Model = wheelset_hunting::fmi2::bogie::Values;

include!("../../../src/fmi2/exports.rs");
include!("../../../src/fmi3/exports.rs");
