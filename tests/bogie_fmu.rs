//! The BogieHunting FMU through its exported C functions (the same source as its shared
//! library): the state tables of the standard and a bit-for-bit replay from an FMU state on a hunting run. Its results against
//! `bogie-reference` are checked in `src/fmi2/bogie.rs` and tests/python/test_bogie_fmu.py.

/// The model under test (see `common`).
type Model = wheelset_hunting::fmus::bogie::Values;
mod common;
mod state_tables;

use common::fmi2::*;
use common::Fmu;
use wheelset_hunting::fmi2::types::fmi2Status::*;

#[test]
fn every_function_in_every_state_returns_what_the_standard_demands() {
    state_tables::every_function_in_every_state_returns_what_the_standard_demands();
}

/// Above the bogie's linear critical speed, with saturated creep and the flange on the
/// front wheelset and a different creep coefficient at the rear: restoring a state repeats
/// the run bit for bit.
#[test]
fn restoring_a_state_repeats_a_hunting_run_bit_for_bit() {
    let fmu = Fmu::started(
        1e-8,
        10.0,
        &[
            ("v", 40.0),
            ("front.y0", 0.005),
            ("front.creep_law", 1.0),
            ("front.flange_stiffness", 1.823e7),
            ("front.flange_clearance", 2e-3),
            ("rear.chi", 200.0),
        ],
    );
    let outputs = [
        "front.y",
        "rear.y",
        "frame.y",
        "frame.psi",
        "front.flange_force",
    ];
    let run = |t0: f64, n: usize| -> Vec<Vec<f64>> {
        (0..n)
            .map(|i| {
                assert_eq!(fmu.step(t0 + i as f64 * 1e-3, 1e-3), fmi2OK);
                fmu.get_many(&outputs)
            })
            .collect()
    };
    // From the start, where the front wheelset (5 mm) is on its flange (2 mm).
    let state = fmu.get_state();
    let first = run(0.0, 500);
    unsafe { assert_eq!(fmi2SetFMUstate(fmu.c, state), fmi2OK) };
    assert_eq!(run(0.0, 500), first);
    assert!(
        first.iter().any(|row| row[4] != 0.0),
        "the front reaches its flange"
    );
}

/// `front.Y_rate` and `rear.Y_rate` are the time derivatives of `front.Y` and `rear.Y`: their
/// central differences in time, on a hunting run with the front wheelset on its flange
/// under saturated creep (the rear on linear creep).
#[test]
fn the_rates_of_the_wheelset_forces_are_their_central_differences_in_time() {
    let fmu = Fmu::started(
        1e-12,
        1.0,
        &[
            ("v", 40.0),
            ("front.y0", 0.005),
            ("front.creep_law", 1.0),
            ("front.flange_stiffness", 1.823e7),
            ("front.flange_clearance", 2e-3),
        ],
    );
    fmu.run(1e-3, 5, |_, _| {});
    assert_ne!(fmu.get("front.flange_force"), 0.0, "on the flange");
    let (t, dt) = (5e-3, 1e-5);
    let before = fmu.get_many(&["front.Y", "rear.Y"]);
    assert_eq!(fmu.step(t, dt), fmi2OK);
    let rates = fmu.get_many(&["front.Y_rate", "rear.Y_rate"]);
    assert_eq!(fmu.step(t + dt, dt), fmi2OK);
    let after = fmu.get_many(&["front.Y", "rear.Y"]);
    for k in 0..2 {
        let numeric = (after[k] - before[k]) / (2.0 * dt);
        assert!(
            (numeric - rates[k]).abs() <= 1e-4 * numeric.abs() && numeric.abs() > 1e3,
            "wheelset {k}: rate {}, central difference {numeric}",
            rates[k]
        );
    }
}
