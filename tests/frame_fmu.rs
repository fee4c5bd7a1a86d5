//! The BogieFrame FMU through its exported C functions (the same source as its shared
//! library), against the closed-form response of its two decoupled linear modes, its energy
//! balance, and the refusals every FMU of this workspace owes a master. The FMI layer itself
//! (state machine, FMU states, fuzzing) is shared with the wheelset and tested there.

/// The model under test (see `common`).
type Model = wheelset_hunting::fmus::frame::Values;
mod common;
mod state_tables;

use std::ffi::c_char;
use std::sync::Mutex;

use common::fmi2::*;
use common::{recording_callbacks, vr, Fmu, Log};
use wheelset_hunting::fmi::base::Kind;
use wheelset_hunting::fmi::fmu_state::serialize;
use wheelset_hunting::fmi::simulation::Simulation;

use wheelset_hunting::fmi2::types::fmi2Status::*;
use wheelset_hunting::fmi2::types::*;
use wheelset_hunting::fmus::wheelset;

// The defaults of the frame (README, "bogie"), restated here: the closed forms use these.
const MASS: f64 = 2600.0;
const YAW_INERTIA: f64 = 1400.0;
const A: f64 = 1.25;
const KY2: f64 = 1.5e5;
const CY2: f64 = 2.0e4;
const KX2: f64 = 1.5e5;
const B2: f64 = 1.0;
/// A yaw damper, so that the yaw mode decays too.
const CX2: f64 = 1.0e4;

/// A Co-Simulation instance at tolerance 1e-10 with the yaw damper on, initialized with
/// `values`.
fn started(values: &[(&str, f64)]) -> Fmu {
    let mut all = vec![("cx2", CX2)];
    all.extend_from_slice(values);
    Fmu::started(1e-10, 100.0, &all)
}

/// Response from rest of `m*x'' + c*x' + k*x = f0 + rate*t` (underdamped), the textbook
/// solution: the particular part `(f0 + rate*t)/k - rate*c/k^2` plus the decaying
/// oscillation that starts the motion from rest.
fn oscillator(m: f64, c: f64, k: f64, f0: f64, rate: f64, t: f64) -> (f64, f64) {
    let w0 = (k / m).sqrt();
    let zeta = c / (2.0 * (k * m).sqrt());
    assert!(zeta < 1.0, "underdamped");
    let wd = w0 * (1.0 - zeta * zeta).sqrt();
    let sigma = zeta * w0;
    let (particular, particular_rate) = ((f0 + rate * t) / k - rate * c / (k * k), rate / k);
    let a = -(f0 / k - rate * c / (k * k));
    let b = (-rate / k + sigma * a) / wd;
    let decay = (-sigma * t).exp();
    let (s, co) = (wd * t).sin_cos();
    let x = particular + decay * (a * co + b * s);
    let v = particular_rate + decay * (-sigma * (a * co + b * s) + wd * (-a * s + b * co));
    (x, v)
}

/// [`started`] with constant reactions of the wheelsets: the front force and moment, the rear
/// force and moment.
fn loaded(front_force: f64, front_moment: f64, rear_force: f64, rear_moment: f64) -> Fmu {
    started(&[
        ("front_force_y", front_force),
        ("front_moment_z", front_moment),
        ("rear_force_y", rear_force),
        ("rear_moment_z", rear_moment),
    ])
}

/// The lateral mode: `m_f y'' + 2 cy2 y' + 2 ky2 y = F_front + F_rear`.
fn lateral(force: f64, rate: f64, t: f64) -> (f64, f64) {
    oscillator(MASS, 2.0 * CY2, 2.0 * KY2, force, rate, t)
}

/// The yaw mode: `I psi'' + 2 b2^2 cx2 psi' + 2 b2^2 kx2 psi = M_front + M_rear + a(F_front - F_rear)`.
fn yaw(moment: f64, rate: f64, t: f64) -> (f64, f64) {
    let arm = 2.0 * B2 * B2;
    oscillator(YAW_INERTIA, arm * CX2, arm * KX2, moment, rate, t)
}

#[test]
fn constant_reactions_give_the_closed_form_response() {
    let (ff, mf, fr, mr) = (1500.0, 400.0, -600.0, 250.0);
    let f = loaded(ff, mf, fr, mr);
    let h = 1e-3;
    let mut worst: f64 = 0.0;
    let y_scale = (ff + fr) / (2.0 * KY2);
    let psi_scale = (mf + mr + A * (ff - fr)) / (2.0 * B2 * B2 * KX2);
    for i in 0..2000 {
        assert_eq!(f.step(i as f64 * h, h), fmi2OK);
        let t = (i + 1) as f64 * h;
        let (y, yd) = lateral(ff + fr, 0.0, t);
        let (psi, psid) = yaw(mf + mr + A * (ff - fr), 0.0, t);
        let errors = [
            (f.get("y") - y) / y_scale,
            (f.get("yd") - yd) / (y_scale * 20.0),
            (f.get("psi") - psi) / psi_scale,
            (f.get("psid") - psid) / (psi_scale * 20.0),
            (f.get("front_y") - (y + A * psi)) / y_scale,
            (f.get("rear_y") - (y - A * psi)) / y_scale,
            (f.get("front_yd") - (yd + A * psid)) / (y_scale * 20.0),
            (f.get("rear_psid") - psid) / (psi_scale * 20.0),
        ];
        worst = errors.iter().fold(worst, |w, e| w.max(e.abs()));
    }
    println!("largest error relative to the static deflection: {worst:.2e}");
    assert!(worst < 1e-7, "{worst}");
    // After 2 s both modes have settled on the static deflection.
    assert!((f.get("y") / y_scale - 1.0).abs() < 1e-3);
    assert!((f.get("psi") / psi_scale - 1.0).abs() < 1e-3);
}

#[test]
fn ramped_reactions_follow_the_closed_form_response() {
    // fmi2SetRealInputDerivatives before each step: F_front = 2000 N/s * t.
    let rate = 2000.0;
    let f = started(&[]);
    let h = 5e-3;
    let mut worst: f64 = 0.0;
    for i in 0..400 {
        let status =
            unsafe { fmi2SetRealInputDerivatives(f.c, &vr("front_force_y"), 1, &1, &rate) };
        assert_eq!(status, fmi2OK);
        assert_eq!(f.step(i as f64 * h, h), fmi2OK);
        let t = (i + 1) as f64 * h;
        assert!((f.get("front_force_y") - rate * t).abs() < 1e-9 * rate);
        let (y, _) = lateral(0.0, rate, t);
        let (psi, _) = yaw(0.0, A * rate, t);
        let scale = rate / (2.0 * KY2);
        worst = worst
            .max(((f.get("y") - y) / scale).abs())
            .max(((f.get("psi") - psi) / scale).abs());
    }
    println!("largest error relative to rate/k: {worst:.2e}");
    assert!(worst < 1e-7, "{worst}");
}

#[test]
fn the_work_of_the_reactions_is_stored_or_dissipated() {
    let (ff, mf, fr, mr) = (1200.0, -300.0, 900.0, 100.0);
    let f = loaded(ff, mf, fr, mr);
    let h = 1e-3;
    for i in 0..800 {
        assert_eq!(f.step(i as f64 * h, h), fmi2OK);
    }
    // Constant loads: their work is load times displacement of the point where each acts.
    let work = ff * f.get("front_y") + fr * f.get("rear_y") + (mf + mr) * f.get("psi");
    let stored = 0.5 * MASS * f.get("yd").powi(2)
        + 0.5 * YAW_INERTIA * f.get("psid").powi(2)
        + KY2 * f.get("y").powi(2)
        + KX2 * (B2 * f.get("psi")).powi(2);
    let dissipated = f.get("E_diss");
    println!("work {work:.6e} J, stored {stored:.6e} J, dissipated {dissipated:.6e} J");
    assert!(dissipated > 0.1 * work);
    assert!(
        (work - stored - dissipated).abs() < 1e-8 * work,
        "{work} vs {}",
        stored + dissipated
    );
}

/// Below a carbody moving at constant lateral velocity `v` and yaw rate `w` (the inputs
/// `carbody_y`, `carbody_psi` ramped by their derivatives), with no wheelset reactions: the
/// power the carbody delivers is `-(F_c*v + M_c*w)`, and as the frame's momentum is the time
/// integral of `-F_c` (and its angular momentum that of `-M_c`), kinetic plus potential energy
/// plus what the dampers dissipated grows by `v*m*(yd - yd0) + w*I*(psid - psid0)` exactly.
#[test]
fn the_work_of_a_moving_carbody_is_stored_or_dissipated() {
    let (v, w) = (0.04, 0.003);
    let f = started(&[
        ("y0", 0.004),
        ("psi0", -0.001),
        ("carbody_yd", v),
        ("carbody_psid", w),
    ]);
    let energy = |f: &Fmu| {
        let stroke = f.get("y") - f.get("carbody_y");
        let twist = f.get("psi") - f.get("carbody_psi");
        0.5 * MASS * f.get("yd").powi(2)
            + 0.5 * YAW_INERTIA * f.get("psid").powi(2)
            + KY2 * stroke * stroke
            + KX2 * (B2 * twist).powi(2)
    };
    let (e0, yd0, psid0) = (energy(&f), f.get("yd"), f.get("psid"));
    let h = 1e-3;
    for i in 0..2000 {
        let refs = [vr("carbody_y"), vr("carbody_psi")];
        let status = unsafe {
            fmi2SetRealInputDerivatives(f.c, refs.as_ptr(), 2, [1, 1].as_ptr(), [v, w].as_ptr())
        };
        assert_eq!(status, fmi2OK);
        assert_eq!(f.step(i as f64 * h, h), fmi2OK);
    }
    assert!((f.get("carbody_y") - 2.0 * v).abs() < 1e-12);
    let work = v * MASS * (f.get("yd") - yd0) + w * YAW_INERTIA * (f.get("psid") - psid0);
    let (stored, dissipated) = (energy(&f) - e0, f.get("E_diss"));
    println!("work {work:.6e} J, stored {stored:.6e} J, dissipated {dissipated:.6e} J");
    assert!(
        work > 0.5 * e0 && dissipated > 0.1 * work,
        "the carbody did work"
    );
    assert!(
        (work - stored - dissipated).abs() < 1e-8 * work,
        "{work} vs {}",
        stored + dissipated
    );
}

/// Every directional derivative, by every state and input (the wheelsets' reactions and
/// the carbody's motion), against central differences.
#[test]
fn directional_derivatives_match_central_differences() {
    let f = Fmu::continuous_time(&[("cx2", CX2)]);
    f.set_states(&[0.002, 0.03, -0.001, 0.02, 7.0]);
    for (name, value) in [
        ("front_force_y", 1000.0),
        ("front_moment_z", 50.0),
        ("rear_force_y", -400.0),
        ("rear_moment_z", 20.0),
        ("carbody_y", -0.0004),
        ("carbody_yd", 0.006),
        ("carbody_psi", 0.0003),
        ("carbody_psid", -0.002),
    ] {
        assert_eq!(f.set(name, value), fmi2OK);
    }
    common::directional_derivatives_match_central_differences(&f, 1e-6);
}

#[test]
fn model_exchange_gives_the_equations_and_the_jacobian() {
    let f = Fmu::instantiate_as(fmi2ModelExchange, false);
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(f.c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
            fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(f.c), fmi2OK);
        let mut info = std::mem::zeroed::<fmi2EventInfo>();
        assert_eq!(fmi2NewDiscreteStates(f.c, &mut info), fmi2OK);
        assert_eq!(fmi2EnterContinuousTimeMode(f.c), fmi2OK);
        let x = [0.002, 0.03, -0.001, 0.02, 7.0];
        assert_eq!(fmi2SetContinuousStates(f.c, x.as_ptr(), 5), fmi2OK);
        for (name, value) in [
            ("front_force_y", 1000.0),
            ("front_moment_z", 50.0),
            ("rear_force_y", -400.0),
            ("rear_moment_z", 20.0),
        ] {
            assert_eq!(f.set(name, value), fmi2OK);
        }
        let mut dx = [0.0; 5];
        assert_eq!(fmi2GetDerivatives(f.c, dx.as_mut_ptr(), 5), fmi2OK);
        let ydd = (600.0 - 2.0 * KY2 * x[0] - 2.0 * CY2 * x[1]) / MASS;
        let psidd = (70.0 + A * 1400.0 - 2.0 * B2 * B2 * KX2 * x[2]) / YAW_INERTIA;
        let power = 2.0 * CY2 * x[1] * x[1];
        for (got, want) in dx.iter().zip([x[1], ydd, x[3], psidd, power]) {
            assert!(
                (got - want).abs() <= 1e-12 * want.abs().max(1.0),
                "{got} vs {want}"
            );
        }
        // No event indicators; the nominals are those of the description.
        assert_eq!(fmi2GetEventIndicators(f.c, std::ptr::null_mut(), 0), fmi2OK);
        assert_eq!(fmi2GetEventIndicators(f.c, dx.as_mut_ptr(), 1), fmi2Error);
        let mut nominals = [0.0; 5];
        assert_eq!(
            fmi2GetNominalsOfContinuousStates(f.c, nominals.as_mut_ptr(), 5),
            fmi2OK
        );
        assert!(nominals.iter().all(|n| *n > 0.0));
        // Directional derivatives: d der(psid) / d front_force_y = a / I, d rear_y / d psi = -a.
        let mut out = 0.0;
        let status = fmi2GetDirectionalDerivative(
            f.c,
            &vr("der(psid)"),
            1,
            &vr("front_force_y"),
            1,
            &1.0,
            &mut out,
        );
        assert_eq!(status, fmi2OK);
        assert!((out - A / YAW_INERTIA).abs() < 1e-15);
        let status =
            fmi2GetDirectionalDerivative(f.c, &vr("rear_y"), 1, &vr("psi"), 1, &1.0, &mut out);
        assert_eq!(status, fmi2OK);
        assert_eq!(out, -A);
    }
}

#[test]
fn bad_calls_are_refused_with_a_message_and_leave_the_instance_usable() {
    let f = Fmu::instantiate_as(fmi2CoSimulation, false);
    assert_eq!(f.step(0.0, 1e-3), fmi2Error);
    assert!(f.last_message().contains("illegal call sequence"));
    for (name, value, expected) in [
        ("mass", 0.0, "mass must be >= 1"),
        ("a", -1.0, "a must be >= 0.01"),
        ("ky2", f64::NAN, "must be finite"),
        ("front_force_y", f64::INFINITY, "must be finite"),
        ("front_y", 1.0, "front_y is an output and cannot be set"),
        ("lateral_frequency", 1.0, "cannot be set"),
    ] {
        assert_eq!(f.set(name, value), fmi2Error, "{name}");
        assert!(
            f.last_message().contains(expected),
            "{name}: {}",
            f.last_message()
        );
    }
    let mut value = 0.0;
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(f.c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
            fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
        assert_eq!(fmi2GetReal(f.c, &999, 1, &mut value), fmi2Error);
        assert!(f.last_message().contains("unknown value reference 999"));
        assert_eq!(fmi2ExitInitializationMode(f.c), fmi2OK);
    }
    // Nothing of the refused calls was applied.
    assert_eq!(f.get("mass"), MASS);
    assert_eq!(f.get("front_force_y"), 0.0);
    let expected = (2.0 * KY2 / MASS).sqrt() / (2.0 * std::f64::consts::PI);
    assert!((f.get("lateral_frequency") - expected).abs() < 1e-12);
    assert_eq!(f.step(0.0, 1e-3), fmi2OK);

    // The wheelset's GUID is not the frame's: a master that pairs them gets no instance.
    let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
    let callbacks = recording_callbacks(&log);
    let wrong = <wheelset::Values as wheelset_hunting::fmi::model::FmuModel>::guid();
    let c = common::instantiate_c(c"x", fmi2CoSimulation, wrong, &callbacks, false);
    assert!(c.is_null());
    assert!(log.lock().unwrap()[0].2.contains("does not match"));
}

#[test]
fn fmu_states_repeat_the_run_and_states_of_the_wheelset_are_refused() {
    let f = started(&[("front_force_y", 800.0), ("rear_moment_z", -90.0)]);
    let h = 1e-3;
    for i in 0..300 {
        assert_eq!(f.step(i as f64 * h, h), fmi2OK);
    }
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    let mut size = 0;
    let bytes = unsafe {
        assert_eq!(fmi2GetFMUstate(f.c, &mut state), fmi2OK);
        assert_eq!(fmi2SerializedFMUstateSize(f.c, state, &mut size), fmi2OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(
            fmi2SerializeFMUstate(f.c, state, bytes.as_mut_ptr() as *mut c_char, size),
            fmi2OK
        );
        bytes
    };
    let run = |f: &Fmu| -> Vec<f64> {
        (300..600)
            .map(|i| {
                assert_eq!(f.step(i as f64 * h, h), fmi2OK);
                f.get("front_y")
            })
            .collect()
    };
    let first = run(&f);
    unsafe {
        assert_eq!(fmi2SetFMUstate(f.c, state), fmi2OK);
    }
    assert_eq!(run(&f), first, "restored in place");

    let other = Fmu::instantiate_as(fmi2CoSimulation, false);
    let mut restored: fmi2FMUstate = std::ptr::null_mut();
    unsafe {
        let status = fmi2DeSerializeFMUstate(
            other.c,
            bytes.as_ptr() as *const c_char,
            size,
            &mut restored,
        );
        assert_eq!(status, fmi2OK);
        assert_eq!(fmi2SetFMUstate(other.c, restored), fmi2OK);
    }
    assert_eq!(
        run(&other),
        first,
        "restored from bytes in another instance"
    );

    // The bytes of a wheelset state are refused by the frame, by GUID.
    let wheelset_bytes = serialize(&Simulation::<wheelset::Values>::new(Kind::CoSimulation));
    let (status, foreign) = other.deserialize(&wheelset_bytes);
    assert_eq!(status, fmi2Error);
    assert!(foreign.is_null());
    assert!(
        other.last_message().contains("GUID"),
        "{}",
        other.last_message()
    );
    unsafe {
        assert_eq!(fmi2FreeFMUstate(f.c, &mut state), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(other.c, &mut restored), fmi2OK);
    }
}

#[test]
fn every_function_in_every_state_returns_what_the_standard_demands() {
    state_tables::every_function_in_every_state_returns_what_the_standard_demands();
}
