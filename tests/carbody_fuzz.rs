//! The carbody FMU under the seeded random driver of `fuzzing` (`FUZZ_CALLS`, `FUZZ_SEED`).

/// The model under test (see `common`).
type Model = wheelset_hunting::fmus::carbody::Values;
mod common;
mod fuzzing;

#[test]
fn random_call_sequences_never_crash_panic_or_leak() {
    fuzzing::random_call_sequences_never_crash_panic_or_leak();
}
