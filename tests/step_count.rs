//! A regression guard on the integrator's work (issue 13): the default case through the C
//! API (20 s at 1 ms communication steps, tolerance 1e-8, the paper's 300 km/h and
//! displacement-dependent dampers) takes the number of steps and evaluations measured when
//! the integrator was last changed, within 5%. A change of the algorithm that costs more
//! shows up here as a failure, not as noise in a timing. Update the figures, with the reason,
//! when a change is meant to move them (`cargo bench --bench native` prints them too).

type Model = wheelset_hunting::fmus::wheelset::Values;
mod common;

use common::Fmu;
use wheelset_hunting::fmi::guard;
use wheelset_hunting::fmi2::types::fmi2Status;

/// Measured on 2026-12-16 (Dopri5, steps across communication points, a short first step
/// after a switching point where the damper law starts with |x|^1.1 (`AFTER_SWITCH`), the
/// powers skipped where eq. 4's asymmetry factor is 0): 20,145 accepted and 876 rejected
/// steps, 1,711 switching points, 136,439 evaluations. (Before: 26,071 steps and 168,356
/// evaluations, growing after every switching point from the step shortened to it.)
const STEPS: f64 = 21_021.0;
const EVALUATIONS: f64 = 136_439.0;

#[test]
fn the_default_case_takes_the_measured_number_of_steps() {
    let fmu = Fmu::started(1e-8, 20.0, &[]);
    for k in 0..20_000 {
        assert_eq!(fmu.step(k as f64 * 1e-3, 1e-3), fmi2Status::fmi2OK);
    }
    let stats = guard::inspect::<Model, _>(fmu.c, |i| i.sim.solver.0.stats()).unwrap();
    let steps = (stats.accepted + stats.rejected) as f64;
    let evaluations = stats.evaluations as f64;
    eprintln!("default case: {stats:?}");
    assert!((steps / STEPS - 1.0).abs() <= 0.05, "{stats:?}");
    assert!((evaluations / EVALUATIONS - 1.0).abs() <= 0.05, "{stats:?}");
    // The dampers' kinks are located (about a hundred a second), not stepped over.
    assert!(stats.switching_points > 1000, "{stats:?}");
    // The result is the paper's bounded hunting (an amplitude far below the 5 mm start).
    assert!(fmu.get("y").abs() < 3e-3);
}
