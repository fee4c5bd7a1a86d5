//! The wheelset FMU against the FMI 2.0 state tables of the standard (`state_tables`), and
//! the five models against the FMI 3.0 ones (`state_tables::fmi3`).

/// The model under test (see `common`).
type Model = wheelset_hunting::fmus::wheelset::Values;
mod common;
mod state_tables;

#[test]
fn every_function_in_every_state_returns_what_the_standard_demands() {
    state_tables::every_function_in_every_state_returns_what_the_standard_demands();
}

#[test]
fn every_fmi3_function_in_every_state_returns_what_the_standard_demands() {
    state_tables::fmi3::every_fmi3_function_in_every_state_returns_what_the_standard_demands();
}
