//! The wheelset FMU against the state tables of the standard (`state_tables`).

/// The model under test (see `common`).
type Model = wheelset_hunting::fmi2::wheelset::Values;
mod common;
mod state_tables;

#[test]
fn every_function_in_every_state_returns_what_the_standard_demands() {
    state_tables::every_function_in_every_state_returns_what_the_standard_demands();
}
