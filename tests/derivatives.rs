//! Derivative information against independent references: the analytical directional
//! derivatives against central finite differences, the input extrapolation against a
//! finely stepped reference, and the output derivatives against differences in time.

/// The model under test (see `common`).
type Model = wheelset_hunting::fmus::wheelset::Values;
mod common;

use common::fmi2::*;
use common::{vr, Fmu, CONTACT_OPTIONS};
use wheelset_hunting::fmi2::types::fmi2Status::*;
use wheelset_hunting::fmi2::types::*;

const STATES: [&str; 5] = ["y", "yd", "psi", "psid", "E_diss"];
const INPUTS: [&str; 7] = [
    "frame_y",
    "frame_yd",
    "frame_psi",
    "frame_psid",
    "v",
    "track_y",
    "track_yd",
];
const UNKNOWNS: [&str; 18] = [
    "der(y)",
    "der(yd)",
    "der(psi)",
    "der(psid)",
    "der(E_diss)",
    "y",
    "yd",
    "psi",
    "psid",
    "Tx",
    "Ty",
    "Y",
    "Fx",
    "Fy",
    "frame_force_y",
    "frame_moment_z",
    "E_diss",
    "flange_force",
];

/// A Model Exchange instance in continuous-time mode at state `x`, frame moving, with the
/// parameters `options`.
fn model_exchange_at(x: [f64; 5], options: &[(&str, f64)]) -> Fmu {
    let fmu = Fmu::instantiate_as(fmi2ModelExchange, false);
    for (name, value) in options {
        assert_eq!(fmu.set(name, *value), fmi2OK, "{name}");
    }
    unsafe {
        assert_eq!(fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(fmu.c), fmi2OK);
        let mut info = fmi2EventInfo::default();
        assert_eq!(fmi2NewDiscreteStates(fmu.c, &mut info), fmi2OK);
        assert_eq!(fmi2EnterContinuousTimeMode(fmu.c), fmi2OK);
        assert_eq!(fmi2SetContinuousStates(fmu.c, x.as_ptr(), 5), fmi2OK);
    }
    for (name, value) in INPUTS
        .iter()
        .zip([0.0005, 0.01, -0.0002, 0.004, 70.0, 0.0007, -0.02])
    {
        assert_eq!(fmu.set(name, value), fmi2OK);
    }
    fmu
}

fn unknowns(fmu: &Fmu) -> Vec<f64> {
    fmu.get_many(&UNKNOWNS)
}

fn set_known(fmu: &Fmu, name: &str, value: f64) {
    if let Some(k) = STATES.iter().position(|s| *s == name) {
        let mut x = [0.0; 5];
        unsafe {
            assert_eq!(fmi2GetContinuousStates(fmu.c, x.as_mut_ptr(), 5), fmi2OK);
            x[k] = value;
            assert_eq!(fmi2SetContinuousStates(fmu.c, x.as_ptr(), 5), fmi2OK);
        }
    } else {
        assert_eq!(fmu.set(name, value), fmi2OK);
    }
}

/// The paper's model, and the contact options: a flange at 2 mm beyond track_y = 0.7 mm, so
/// that the points below are on the flange on either side and off it, and saturated creep
/// with mu = 0.03 (every point beyond the friction limit) or 0.3 (every point below it).
#[test]
fn directional_derivatives_match_central_differences() {
    let mut below_the_limit = CONTACT_OPTIONS;
    below_the_limit[1] = ("mu", 0.3);
    for options in [&[][..], &CONTACT_OPTIONS[..], &below_the_limit[..]] {
        directional_derivatives_match_at(options);
    }
}

fn directional_derivatives_match_at(options: &[(&str, f64)]) {
    // Points on both sides of each damper's centre and direction of motion, away from the
    // switching surfaces where the law has no derivative.
    for x in [
        [0.004, 0.03, 0.001, 0.02, 5.0],
        [-0.003, 0.02, 0.0015, -0.01, 1.0],
        [0.001, -0.04, -0.002, 0.03, 0.0],
    ] {
        let fmu = model_exchange_at(x, options);
        if !options.is_empty() {
            let flange = fmu.get("flange_force");
            assert_eq!(flange == 0.0, x[0] == 0.001, "{x:?}: flange force {flange}");
            let beyond = fmu.get("switching.saturation") > 0.0;
            assert_eq!(beyond, fmu.get("mu") < 0.1, "{x:?}: u - 3 beyond the limit");
        }
        let unknown_refs: Vec<u32> = UNKNOWNS.iter().map(|n| vr(n)).collect();
        for known in STATES.iter().chain(&INPUTS) {
            let mut analytic = vec![0.0; UNKNOWNS.len()];
            let status = unsafe {
                fmi2GetDirectionalDerivative(
                    fmu.c,
                    unknown_refs.as_ptr(),
                    unknown_refs.len(),
                    &vr(known),
                    1,
                    &1.0,
                    analytic.as_mut_ptr(),
                )
            };
            assert_eq!(status, fmi2OK, "{}", fmu.last_message());
            let x0 = fmu.get(known);
            let h = 1e-6 * x0.abs().max(1e-3);
            set_known(&fmu, known, x0 + h);
            let plus = unknowns(&fmu);
            set_known(&fmu, known, x0 - h);
            let minus = unknowns(&fmu);
            set_known(&fmu, known, x0);
            for (i, name) in UNKNOWNS.iter().enumerate() {
                let numeric = (plus[i] - minus[i]) / (2.0 * h);
                let scale = numeric.abs().max(analytic[i].abs()).max(1e-6);
                assert!(
                    (numeric - analytic[i]).abs() <= 1e-5 * scale,
                    "d {name} / d {known} at {x:?} with {options:?}: analytic {}, central \
                     difference {numeric}",
                    analytic[i]
                );
            }
        }
    }
}

#[test]
fn directional_derivative_rejects_what_has_none() {
    let fmu = model_exchange_at([0.002, 0.03, 0.001, 0.02, 5.0], &[]);
    let mut out = 0.0;
    unsafe {
        // Known that is a parameter, unknown that is an input.
        let status = fmi2GetDirectionalDerivative(fmu.c, &vr("y"), 1, &vr("m0"), 1, &1.0, &mut out);
        assert_eq!(status, fmi2Error);
        assert!(fmu.last_message().contains("neither a state nor an input"));
        let status = fmi2GetDirectionalDerivative(fmu.c, &vr("v"), 1, &vr("y"), 1, &1.0, &mut out);
        assert_eq!(status, fmi2Error);
        let status = fmi2GetDirectionalDerivative(
            fmu.c,
            &vr("y"),
            1,
            &vr("y"),
            1,
            std::ptr::null(),
            &mut out,
        );
        assert_eq!(status, fmi2Error);
    }
}

/// One step of 0.1 s with a ramp of frame_y and v given by their derivatives, against 10,000
/// steps of 1e-5 s with the inputs set to their ramp value at each step's midpoint.
#[test]
fn input_derivatives_extrapolate_the_inputs_within_the_step() {
    let (frame_rate, speed_rate) = (0.02, -5.0);
    let ramped = Fmu::started(1e-11, 1.0, &[]);
    unsafe {
        let refs = [vr("frame_y"), vr("v")];
        let status = fmi2SetRealInputDerivatives(
            ramped.c,
            refs.as_ptr(),
            2,
            [1, 1].as_ptr(),
            [frame_rate, speed_rate].as_ptr(),
        );
        assert_eq!(status, fmi2OK);
    }
    assert_eq!(ramped.step(0.0, 0.1), fmi2OK);
    let reference = Fmu::started(1e-11, 1.0, &[]);
    let h = 1e-5;
    for i in 0..10_000 {
        let mid = (i as f64 + 0.5) * h;
        assert_eq!(reference.set("frame_y", frame_rate * mid), fmi2OK);
        assert_eq!(reference.set("v", 83.33 + speed_rate * mid), fmi2OK);
        assert_eq!(reference.step(i as f64 * h, h), fmi2OK);
    }
    let a = ramped.get_many(&["y", "psi", "yd"]);
    let b = reference.get_many(&["y", "psi", "yd"]);
    for k in 0..3 {
        assert!(
            (a[k] - b[k]).abs() < 1e-6 * b[k].abs().max(1e-4),
            "{a:?} vs {b:?}"
        );
    }
    // Where the ramp brought the inputs by the end of the step.
    assert!((ramped.get("frame_y") - frame_rate * 0.1).abs() < 1e-15);
    assert!((ramped.get("v") - (83.33 + speed_rate * 0.1)).abs() < 1e-12);
    // A ramp without the derivatives differs: the test can tell.
    let held = Fmu::started(1e-11, 1.0, &[]);
    assert_eq!(held.step(0.0, 0.1), fmi2OK);
    assert!((held.get("y") - b[0]).abs() > 1e-3 * b[0].abs());
}

#[test]
fn output_derivatives_match_central_differences_in_time() {
    let names = ["y", "yd", "Tx", "Ty", "Fx", "Fy", "frame_force_y", "E_diss"];
    let refs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    let fmu = Fmu::started(1e-12, 5.0, &[("frame_yd", 0.0)]);
    let dt = 1e-5;
    fmu.run(1e-3, 123, |_, _| {});
    let t = 0.123;
    let before = fmu.get_many(&names);
    assert_eq!(fmu.step(t, dt), fmi2OK);
    let mut analytic = vec![0.0; names.len()];
    let orders = vec![1; names.len()];
    let status = unsafe {
        fmi2GetRealOutputDerivatives(
            fmu.c,
            refs.as_ptr(),
            refs.len(),
            orders.as_ptr(),
            analytic.as_mut_ptr(),
        )
    };
    assert_eq!(status, fmi2OK);
    assert_eq!(fmu.step(t + dt, dt), fmi2OK);
    let after = fmu.get_many(&names);
    for (i, name) in names.iter().enumerate() {
        let numeric = (after[i] - before[i]) / (2.0 * dt);
        assert!(
            (numeric - analytic[i]).abs() <= 1e-4 * numeric.abs().max(1e-3),
            "d{name}/dt: analytic {}, central difference {numeric}",
            analytic[i]
        );
    }
}

/// The local `Y_rate`, read in the same `fmi2GetReal` as Y, is Y's output derivative: the
/// central difference of Y in time, and the same number as `fmi2GetRealOutputDerivatives`
/// (no input rate set). Checked on the paper's motion and on saturated creep in flange
/// contact (y0 = 8 mm, clearance 2 mm), where Y is no longer linear in the states.
#[test]
fn the_rate_of_y_is_its_central_difference_in_time() {
    let contact = [&CONTACT_OPTIONS[..], &[("y0", 8e-3)]].concat();
    for options in [&[][..], &contact[..]] {
        let fmu = Fmu::started(1e-12, 5.0, options);
        let dt = 1e-5;
        // 1 ms steps to 0.1 s (on the flange: to 10 ms, while y still presses on it).
        let until = if options.is_empty() { 100 } else { 10 };
        fmu.run(1e-3, until, |_, _| {});
        let t = until as f64 * 1e-3;
        assert_eq!(fmu.get("flange_force") != 0.0, !options.is_empty());
        let before = fmu.get("Y");
        assert_eq!(fmu.step(t, dt), fmi2OK);
        let [y, rate] = fmu.get_many(&["Y", "Y_rate"])[..] else {
            unreachable!()
        };
        let mut derivative = 0.0;
        let status =
            unsafe { fmi2GetRealOutputDerivatives(fmu.c, &vr("Y"), 1, &1, &mut derivative) };
        assert_eq!(status, fmi2OK);
        assert_eq!(rate, derivative);
        assert_eq!(fmu.step(t + dt, dt), fmi2OK);
        let numeric = (fmu.get("Y") - before) / (2.0 * dt);
        assert!(
            (numeric - rate).abs() <= 1e-4 * numeric.abs(),
            "dY/dt: Y_rate {rate}, central difference {numeric} (Y = {y}, {options:?})"
        );
        assert!(numeric.abs() > 1e3, "Y moves: {numeric} N/s");
    }
}
