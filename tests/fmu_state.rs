//! FMU states: restoring gives bit-identical reruns, serialized bytes restore identically,
//! and damaged or foreign bytes are rejected with a message.

/// The model under test (see `common`).
type Model = wheelset_hunting::fmus::wheelset::Values;
mod common;

use common::fmi2::*;
use common::{Fmu, CONTACT_OPTIONS};
use wheelset_hunting::fmi2::types::fmi2Status::*;

const OUTPUTS: [&str; 6] = ["y", "psi", "Y", "Fy", "E_diss", "frame_moment_z"];

/// Steps from t0 for n steps of h, with a speed ramp from the master, recording outputs.
fn continue_run(fmu: &Fmu, t0: f64, h: f64, n: usize) -> Vec<Vec<f64>> {
    (0..n)
        .map(|i| {
            let t = t0 + i as f64 * h;
            assert_eq!(fmu.set("v", 83.33 - t), fmi2OK);
            assert_eq!(fmu.step(t, h), fmi2OK);
            fmu.get_many(&OUTPUTS)
        })
        .collect()
}

#[test]
fn restoring_a_state_repeats_the_run_bit_for_bit() {
    let fmu = Fmu::started(1e-8, 10.0, &[]);
    continue_run(&fmu, 0.0, 1e-3, 500);
    let state = fmu.get_state();
    let first = continue_run(&fmu, 0.5, 1e-3, 700);
    unsafe { assert_eq!(fmi2SetFMUstate(fmu.c, state), fmi2OK) };
    let second = continue_run(&fmu, 0.5, 1e-3, 700);
    assert_eq!(first, second);
    // The state object is reusable: GetFMUstate into it again, then free it.
    let mut reused = state;
    unsafe {
        assert_eq!(fmi2GetFMUstate(fmu.c, &mut reused), fmi2OK);
        assert_eq!(
            reused, state,
            "an existing state object is updated in place"
        );
        assert_eq!(fmi2FreeFMUstate(fmu.c, &mut reused), fmi2OK);
        assert!(reused.is_null());
        assert_eq!(
            fmi2FreeFMUstate(fmu.c, &mut reused),
            fmi2OK,
            "freeing NULL is a no-op"
        );
    }
}

/// With saturated creep and the flange on, both kinks of the contact (the flange's clearance
/// and the friction limit u = 3) are crossed in the replayed window, and the replay is
/// still bit for bit.
#[test]
fn restoring_a_state_repeats_the_run_bit_for_bit_with_the_contact_options() {
    // Without dampers: the wheelset hunts onto the flange.
    let undamped = ["damper_x.a", "damper_x.c", "damper_y.a", "damper_y.c"].map(|k| (k, 0.0));
    let fmu = Fmu::started(1e-8, 10.0, &[&CONTACT_OPTIONS[..], &undamped].concat());
    continue_run(&fmu, 0.0, 1e-3, 200);
    let state = fmu.get_state();
    let (mut flange, mut free, mut saturated, mut below) = (0, 0, 0, 0);
    let first: Vec<Vec<f64>> = (0..700)
        .map(|i| {
            let mut row = continue_run(&fmu, 0.2 + i as f64 * 1e-3, 1e-3, 1).remove(0);
            let force = fmu.get("flange_force");
            if force == 0.0 {
                free += 1;
            } else {
                flange += 1;
            }
            if fmu.get("switching.saturation") > 0.0 {
                saturated += 1;
            } else {
                below += 1;
            }
            row.push(force);
            row
        })
        .collect();
    assert!(
        flange > 10 && free > 10,
        "on the flange {flange}, off {free}"
    );
    assert!(
        saturated > 10 && below > 10,
        "u >= 3 {saturated}, below {below}"
    );
    unsafe { assert_eq!(fmi2SetFMUstate(fmu.c, state), fmi2OK) };
    let second: Vec<Vec<f64>> = (0..700)
        .map(|i| {
            let mut row = continue_run(&fmu, 0.2 + i as f64 * 1e-3, 1e-3, 1).remove(0);
            row.push(fmu.get("flange_force"));
            row
        })
        .collect();
    assert_eq!(first, second);
}

#[test]
fn a_serialized_state_restores_in_another_instance_identically() {
    let source = Fmu::started(1e-8, 10.0, &[("chi", 150.0)]);
    continue_run(&source, 0.0, 1e-3, 300);
    let state = source.get_state();
    let bytes = source.serialize(state);
    let expected = continue_run(&source, 0.3, 1e-3, 400);

    // A fresh instance, still in Instantiated: the state brings everything, chi included.
    let target = Fmu::instantiate(false);
    let (status, restored) = target.deserialize(&bytes);
    assert_eq!(status, fmi2OK, "{}", target.last_message());
    unsafe { assert_eq!(fmi2SetFMUstate(target.c, restored), fmi2OK) };
    assert_eq!(target.get("chi"), 150.0);
    assert_eq!(continue_run(&target, 0.3, 1e-3, 400), expected);
    let mut restored = restored;
    let mut state = state;
    unsafe {
        assert_eq!(fmi2FreeFMUstate(target.c, &mut restored), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(source.c, &mut state), fmi2OK);
    }
}

#[test]
fn damaged_or_foreign_bytes_are_rejected() {
    let fmu = Fmu::started(1e-8, 10.0, &[]);
    continue_run(&fmu, 0.0, 1e-3, 10);
    let state = fmu.get_state();
    let bytes = fmu.serialize(state);
    let mut cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("empty", vec![], "header"),
        ("truncated", bytes[..bytes.len() - 1].to_vec(), "truncated"),
        (
            "padded",
            [bytes.clone(), vec![0]].concat(),
            "truncated or padded",
        ),
        (
            "foreign",
            b"this is not a state of any FMU at all, only some text".to_vec(),
            "header",
        ),
        ("header only", bytes[..54].to_vec(), "header"),
    ];
    for position in [8, 20, 60, bytes.len() / 2, bytes.len() - 3] {
        let mut altered = bytes.clone();
        altered[position] ^= 0x40;
        cases.push(("altered", altered, ""));
    }
    let mut version = bytes.clone();
    version[8] = 99;
    cases.push(("future version", version, "version"));
    for (what, damaged, reason) in cases {
        let (status, object) = fmu.deserialize(&damaged);
        assert_eq!(status, fmi2Error, "{what}");
        assert!(object.is_null(), "{what}: no state is made");
        assert!(
            fmu.last_message().contains(reason),
            "{what}: {}",
            fmu.last_message()
        );
    }
    // A buffer too small for the state, and NULL states.
    unsafe {
        let mut small = [0 as std::ffi::c_char; 10];
        assert_eq!(
            fmi2SerializeFMUstate(fmu.c, state, small.as_mut_ptr(), 10),
            fmi2Error
        );
        assert_eq!(fmi2SetFMUstate(fmu.c, std::ptr::null_mut()), fmi2Error);
        let mut size = 0;
        assert_eq!(
            fmi2SerializedFMUstateSize(fmu.c, std::ptr::null_mut(), &mut size),
            fmi2Error
        );
        // A pointer to something that is not a state.
        let mut not_a_state = [0u64; 64];
        assert_eq!(
            fmi2SetFMUstate(fmu.c, not_a_state.as_mut_ptr() as _),
            fmi2Error
        );
    }
    // Nothing was broken.
    assert_eq!(fmu.step(0.01, 1e-3), fmi2OK);
    let mut state = state;
    unsafe { assert_eq!(fmi2FreeFMUstate(fmu.c, &mut state), fmi2OK) };
}

#[test]
fn a_state_of_another_instance_or_interface_is_refused() {
    let cs = Fmu::started(1e-8, 1.0, &[]);
    let me = Fmu::instantiate_as(wheelset_hunting::fmi2::types::fmi2ModelExchange, false);
    let mut state = cs.get_state();
    // The handle belongs to the other instance: not looked at.
    unsafe { assert_eq!(fmi2SetFMUstate(me.c, state), fmi2Error) };
    assert!(me
        .last_message()
        .contains("not a live state of this instance"));
    // Its bytes travel, but a Co-Simulation state does not fit a Model Exchange instance.
    let bytes = cs.serialize(state);
    let (status, copy) = me.deserialize(&bytes);
    assert_eq!((status, copy), (fmi2Error, std::ptr::null_mut()));
    assert!(
        me.last_message().contains("CoSimulation"),
        "{}",
        me.last_message()
    );
    unsafe { assert_eq!(fmi2FreeFMUstate(cs.c, &mut state), fmi2OK) };
}
