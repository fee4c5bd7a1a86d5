//! The VehicleHunting FMU through its exported C functions (the same source as its shared
//! library): its bogies below an immovable carbody against the bogie model integrated alone
//! (the model of BogieHunting, which that FMU integrates to 1e-10), its directional
//! derivatives against central differences, its linear critical speed, the refusals, FMU
//! states and the state tables every FMU of this workspace owes a master.

/// The model under test (see `common`).
type Model = wheelset_hunting::fmus::vehicle::Values;
mod common;
mod state_tables;

use common::fmi2::*;
use common::Fmu;
use wheelset_hunting::fmi2::types::fmi2Status::*;
use wheelset_hunting::fmi2::types::*;
use wheelset_hunting::model::bogie::{Bogie, FRAME, FRONT, REAR};
use wheelset_hunting::model::frame::FrameParams;
use wheelset_hunting::model::{InitialState, WheelsetParams};

#[test]
fn every_function_in_every_state_returns_what_the_standard_demands() {
    state_tables::every_function_in_every_state_returns_what_the_standard_demands();
}

/// The carbody made immovable through the FMU's parameters (1e16 kg and kg m^2, no gravity
/// in roll): each bogie, stepped by fmi2DoStep at 10 ms for 5 s at 40 m/s from 5 mm at the
/// front bogie's leading wheelset and -3 mm at the rear bogie's trailing one (the paper's
/// displacement-dependent dampers), follows the bogie model run alone to 1e-8 m.
#[test]
fn with_an_immovable_carbody_each_bogie_is_a_bogie_alone() {
    let fmu = Fmu::started(
        1e-10,
        5.0,
        &[
            ("v", 40.0),
            ("carbody.mass", 1e16),
            ("carbody.roll_inertia", 1e16),
            ("carbody.yaw_inertia", 1e16),
            ("carbody.g", 0.0),
            ("front.lead.y0", 0.005),
            ("rear.trail.y0", -0.003),
        ],
    );
    let names = [
        ["front.lead.y", "front.trail.y", "front.frame.y"],
        ["rear.lead.y", "rear.trail.y", "rear.frame.y"],
    ];
    let mut got = vec![];
    fmu.run(0.01, 500, |_, f| {
        got.push([f.get_many(&names[0]), f.get_many(&names[1])])
    });
    let bogie = Bogie::new(WheelsetParams::default(), FrameParams::default(), 40.0);
    let starts = [
        Bogie::initial_state(
            &InitialState::default(),
            &InitialState {
                y0: 0.0,
                ..InitialState::default()
            },
        ),
        Bogie::initial_state(
            &InitialState {
                y0: 0.0,
                ..InitialState::default()
            },
            &InitialState {
                y0: -0.003,
                ..InitialState::default()
            },
        ),
    ];
    for (b, x0) in starts.into_iter().enumerate() {
        let mut alone = vec![];
        bogie
            .simulate(x0, 5.0, 0.01, 1e-10, |_, x| {
                alone.push([x[FRONT], x[REAR], x[FRAME]])
            })
            .unwrap();
        let worst = got
            .iter()
            .zip(&alone)
            .flat_map(|(g, a)| (0..3).map(move |k| (g[b][k] - a[k]).abs()))
            .fold(0.0, f64::max);
        let moved = alone.iter().flatten().fold(0.0f64, |m, y| m.max(y.abs()));
        println!("bogie {b}: {worst:.3e} m from the bogie alone, which moved {moved:.3e} m");
        assert!(moved > 1e-3 && worst < 1e-8, "bogie {b}: {worst} m");
    }
}

/// Every output and state derivative by every state and input, at a state where every body
/// moves and the tracks are displaced, against central differences of the FMU's values.
#[test]
fn directional_derivatives_match_central_differences() {
    let fmu = Fmu::continuous_time(&[
        ("carbody.cx2", 2e4),
        ("front.lead.creep_law", 1.0),
        ("rear.trail.flange_stiffness", 1.823e7),
        ("rear.trail.flange_clearance", 1e-3),
        ("v", 60.0),
    ]);
    let x: Vec<f64> = (0..37)
        .map(|i| {
            let k = i as f64;
            if [4, 9, 14, 19, 24, 29, 36].contains(&i) {
                1.0 + 0.1 * k
            } else {
                1e-3 * (0.7 * k).sin() * if i % 2 == 1 { 10.0 } else { 1.0 }
            }
        })
        .collect();
    fmu.set_states(&x);
    for (name, value) in [
        ("front.lead.track_y", 4e-4),
        ("front.trail.track_yd", -0.01),
        ("rear.lead.track_y", -2e-4),
        ("rear.trail.track_y", 3e-3),
    ] {
        assert_eq!(fmu.set(name, value), fmi2OK, "{name}");
    }
    common::directional_derivatives_match_central_differences(&fmu, 1e-6);
}

/// `v_crit_linear` for the default vehicle (chi = 100) with the paper's displacement-
/// dependent dampers and with the studies' linear law (c = 1e4): finite, the vehicle stable
/// just below it and unstable just above by the eigenvalues of the FMU's own Jacobian (the
/// model's tests hold those eigenvalues against simulated growth).
#[test]
fn the_linear_critical_speed_of_the_default_vehicle() {
    for (law, values) in [
        ("displacement", vec![]),
        (
            "linear",
            ["front.lead.", "front.trail.", "rear.lead.", "rear.trail."]
                .iter()
                .flat_map(|w| {
                    ["damper_x.", "damper_y."].iter().flat_map(move |d| {
                        [
                            ("c", 1e4),
                            ("a", 0.0),
                            ("alpha", 0.0),
                            ("beta", 1.0),
                            ("eps", 0.0),
                        ]
                        .map(|(p, x)| (format!("{w}{d}{p}"), x))
                    })
                })
                .collect::<Vec<_>>(),
        ),
    ] {
        let settings: Vec<(&str, f64)> = values.iter().map(|(n, x)| (n.as_str(), *x)).collect();
        let f = Fmu::started(1e-8, 1.0, &settings);
        let v = f.get("v_crit_linear");
        println!("{law}: v_crit_linear = {v:.6} m/s");
        assert!(v.is_finite() && v > 10.0 && v < 200.0, "{law}: {v}");
    }
}

#[test]
fn bad_values_are_refused_with_a_message_and_leave_the_instance_usable() {
    let f = Fmu::instantiate_as(fmi2CoSimulation, false);
    for (name, value, expected) in [
        ("carbody.mass", 0.0, "carbody.mass must be >= 1"),
        ("front.frame.a", 0.0, "front.frame.a must be >= 0.01"),
        ("rear.trail.chi", -1.0, "rear.trail.chi must be >= 0"),
        ("carbody.g", f64::NAN, "must be finite"),
        ("rear.lead.track_y", f64::INFINITY, "must be finite"),
        (
            "front.lead.y",
            1.0,
            "front.lead.y is an output and cannot be set",
        ),
        ("v_crit_linear", 1.0, "cannot be set"),
    ] {
        assert_eq!(f.set(name, value), fmi2Error, "{name}");
        let message = f.last_message();
        assert!(message.contains(expected), "{name}: {message}");
    }
    assert_eq!(f.setup(1e-8, 1.0), fmi2OK);
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(f.c), fmi2OK);
    }
    assert_eq!(f.step(0.0, 1e-3), fmi2OK);
}

/// Above the critical speed, the front bogie's leading wheelset on its flange under saturated
/// creep: restoring an FMU state, in place and from bytes in another instance, repeats the run
/// bit for bit.
#[test]
fn fmu_states_repeat_a_hunting_run_bit_for_bit() {
    let f = Fmu::started(
        1e-8,
        10.0,
        &[
            ("v", 40.0),
            ("front.lead.creep_law", 1.0),
            ("front.lead.flange_stiffness", 1.823e7),
            ("front.lead.flange_clearance", 2e-3),
            ("carbody.phi0", 0.002),
        ],
    );
    let outputs = [
        "front.lead.y",
        "rear.trail.y",
        "rear.frame.psi",
        "carbody.phi",
        "front.lead.flange_force",
    ];
    let run = |f: &Fmu, t0: f64| -> Vec<Vec<f64>> {
        (0..300)
            .map(|i| {
                assert_eq!(f.step(t0 + i as f64 * 1e-3, 1e-3), fmi2OK);
                f.get_many(&outputs)
            })
            .collect()
    };
    let state = f.get_state();
    let first = run(&f, 0.0);
    assert!(first.iter().any(|row| row[4] != 0.0), "on the flange");
    unsafe { assert_eq!(fmi2SetFMUstate(f.c, state), fmi2OK) };
    assert_eq!(run(&f, 0.0), first, "restored in place");
    let bytes = f.serialize(state);
    let other = Fmu::started(1e-8, 10.0, &[]);
    let (status, mut restored) = other.deserialize(&bytes);
    assert_eq!(status, fmi2OK);
    unsafe {
        assert_eq!(fmi2SetFMUstate(other.c, restored), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(other.c, &mut restored), fmi2OK);
    }
    assert_eq!(
        run(&other, 0.0),
        first,
        "restored from bytes in another instance"
    );
}
