//! The wheelset FMU under the seeded random driver of `fuzzing` (`FUZZ_CALLS`, `FUZZ_SEED`),
//! and under its FMI 3.0 twin (`fuzzing::fmi3`).

/// The model under test (see `common`).
type Model = wheelset_hunting::fmus::wheelset::Values;
mod common;
mod fuzzing;

#[test]
fn random_call_sequences_never_crash_panic_or_leak() {
    fuzzing::random_call_sequences_never_crash_panic_or_leak();
}

#[test]
fn random_fmi3_call_sequences_never_panic() {
    fuzzing::fmi3::random_fmi3_call_sequences_never_panic();
}
