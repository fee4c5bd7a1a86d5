//! The vehicle FMU under the seeded random driver of `fuzzing` (`FUZZ_CALLS`, `FUZZ_SEED`),
//! alone in its test binary: the driver counts every allocation of the process.

/// The model under test (see `common`).
type Model = wheelset_hunting::fmus::vehicle::Values;
mod common;
mod fuzzing;

#[test]
fn random_call_sequences_never_crash_panic_or_leak() {
    fuzzing::random_call_sequences_never_crash_panic_or_leak();
}
