//! The C entry points as a master sees them: the state machine, argument checks, atomic
//! setters, error reporting through the logger and independent instances.

/// The model under test (see `common`).
type Model = wheelset_hunting::fmus::wheelset::Values;
mod common;

use std::ffi::CString;

use common::fmi2::*;
use common::{guid, vr, Fmu};
use wheelset_hunting::fmi2::types::fmi2Status::*;
use wheelset_hunting::fmi2::types::*;

fn errors(fmu: &Fmu) -> Vec<String> {
    fmu.messages()
        .into_iter()
        .filter(|m| m.0 == fmi2Error || m.0 == fmi2Discard)
        .map(|m| m.2)
        .collect()
}

#[test]
fn platform_and_version() {
    unsafe {
        assert_eq!(
            std::ffi::CStr::from_ptr(fmi2GetTypesPlatform()).to_str(),
            Ok("default")
        );
        assert_eq!(
            std::ffi::CStr::from_ptr(fmi2GetVersion()).to_str(),
            Ok("2.0")
        );
    }
}

#[test]
fn instantiate_rejects_bad_arguments() {
    let name = CString::new("w").unwrap();
    let good = CString::new(guid()).unwrap();
    let wrong = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    let callbacks = fmi2CallbackFunctions::SILENT;
    unsafe {
        let null = std::ptr::null();
        let inst = |n, t, g, f| fmi2Instantiate(n, t, g, null, f, 0, 0);
        assert!(inst(name.as_ptr(), fmi2CoSimulation, wrong.as_ptr(), &callbacks).is_null());
        assert!(inst(name.as_ptr(), 7, good.as_ptr(), &callbacks).is_null());
        assert!(inst(null, fmi2CoSimulation, good.as_ptr(), &callbacks).is_null());
        assert!(inst(name.as_ptr(), fmi2CoSimulation, null, &callbacks).is_null());
        assert!(inst(name.as_ptr(), fmi2CoSimulation, good.as_ptr(), null as _).is_null());
        // Without a logger the FMU still works.
        let c = inst(name.as_ptr(), fmi2CoSimulation, good.as_ptr(), &callbacks);
        assert!(!c.is_null());
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), fmi2Error);
        fmi2FreeInstance(c);
        fmi2FreeInstance(std::ptr::null_mut());
    }
}

#[test]
fn null_component_is_an_error() {
    let null = std::ptr::null_mut();
    unsafe {
        assert_eq!(fmi2DoStep(null, 0.0, 0.1, 1), fmi2Error);
        assert_eq!(fmi2EnterInitializationMode(null), fmi2Error);
        assert_eq!(
            fmi2GetReal(null, std::ptr::null(), 0, std::ptr::null_mut()),
            fmi2Error
        );
    }
}

#[test]
fn calls_out_of_order_are_rejected_and_logged() {
    let fmu = Fmu::instantiate(false);
    unsafe {
        assert_eq!(fmu.step(0.0, 0.1), fmi2Error);
        assert!(
            fmu.last_message().contains("illegal call sequence"),
            "{}",
            fmu.last_message()
        );
        assert_eq!(fmi2ExitInitializationMode(fmu.c), fmi2Error);
        assert_eq!(fmi2Terminate(fmu.c), fmi2Error);
        let mut y = 0.0;
        assert_eq!(fmi2GetReal(fmu.c, &vr("y"), 1, &mut y), fmi2Error);
        // The rejected calls left it usable.
        assert_eq!(fmu.setup(1e-8, 1.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2OK);
        assert_eq!(fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 0, 0.0), fmi2Error);
        assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2Error);
        assert_eq!(fmu.get("y"), 0.005);
        assert_eq!(fmi2ExitInitializationMode(fmu.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(fmu.c), fmi2Error);
        assert_eq!(fmu.step(0.0, 0.5), fmi2OK);
        assert_eq!(fmi2Terminate(fmu.c), fmi2OK);
        assert_eq!(fmu.step(0.5, 0.5), fmi2Error);
        assert_eq!(fmu.set("v", 50.0), fmi2Error);
        let y_end = fmu.get("y");
        assert_ne!(y_end, 0.005);
        // Reset: as after instantiation, start values back.
        assert_eq!(fmi2Reset(fmu.c), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2OK);
        assert_eq!(fmu.get("y"), 0.005);
        assert_eq!(fmu.get("E_diss"), 0.0);
    }
    assert!(errors(&fmu).len() >= 8, "{:?}", errors(&fmu));
}

#[test]
fn bad_values_are_rejected_atomically() {
    let fmu = Fmu::instantiate(false);
    for (name, value) in [
        ("v", 0.0),
        ("v", -83.33),
        ("v", f64::NAN),
        ("m0", 0.0),
        ("m0", -1.0),
        ("I0z", f64::INFINITY),
        ("r", 0.0),
        ("Q", -75e3),
        ("chi", -1.0),
        ("damper_y.eps", 1.5),
        ("damper_x.beta", -0.5),
        ("damper_x.a", -1.0),
        ("frame_y", f64::NEG_INFINITY),
    ] {
        let before = unsafe {
            let mut x = 0.0;
            fmi2EnterInitializationMode(fmu.c);
            fmi2GetReal(fmu.c, &vr(name), 1, &mut x);
            x
        };
        assert_eq!(fmu.set(name, value), fmi2Error, "{name} = {value}");
        assert!(fmu.last_message().contains(name), "{}", fmu.last_message());
        assert_eq!(fmu.get(name), before, "{name} changed");
    }
    unsafe {
        // All or nothing: a good value beside a bad one is not applied either.
        let refs = [vr("chi"), vr("v")];
        let values = [200.0, -1.0];
        assert_eq!(
            fmi2SetReal(fmu.c, refs.as_ptr(), 2, values.as_ptr()),
            fmi2Error
        );
        assert_eq!(fmu.get("chi"), 100.0);
        // Unknown references, outputs and calculated parameters.
        assert_eq!(fmi2SetReal(fmu.c, &9999, 1, &1.0), fmi2Error);
        assert!(fmu.last_message().contains("9999"));
        assert_eq!(fmu.set("y", 0.1), fmi2Error);
        assert_eq!(fmu.set("v_crit_linear", 1.0), fmi2Error);
        let mut x = 0.0;
        assert_eq!(fmi2GetReal(fmu.c, &4242, 1, &mut x), fmi2Error);
        // Null arrays with a length, and without.
        assert_eq!(fmi2GetReal(fmu.c, std::ptr::null(), 1, &mut x), fmi2Error);
        assert_eq!(
            fmi2GetReal(fmu.c, &vr("y"), 1, std::ptr::null_mut()),
            fmi2Error
        );
        assert_eq!(
            fmi2SetReal(fmu.c, std::ptr::null(), 0, std::ptr::null()),
            fmi2OK
        );
        // The model has no Integer, Boolean or String variables.
        let mut i = 0;
        assert_eq!(fmi2GetInteger(fmu.c, &vr("y"), 1, &mut i), fmi2Error);
        assert_eq!(
            fmi2GetInteger(fmu.c, std::ptr::null(), 0, std::ptr::null_mut()),
            fmi2OK
        );
        assert_eq!(fmi2SetBoolean(fmu.c, &0, 1, &1), fmi2Error);
        // Still usable.
        assert_eq!(fmi2ExitInitializationMode(fmu.c), fmi2OK);
        assert_eq!(fmu.step(0.0, 0.01), fmi2OK);
    }
}

#[test]
fn after_initialization_only_inputs_and_tunable_parameters_change() {
    let fmu = Fmu::started(1e-8, 10.0, &[]);
    assert_eq!(fmu.set("m0", 1600.0), fmi2Error);
    assert!(fmu.last_message().contains("fixed parameter"));
    assert_eq!(fmu.set("y0", 0.0), fmi2Error);
    assert_eq!(fmu.get("m0"), 1500.0);
    let v_crit = fmu.get("v_crit_linear");
    assert_eq!(fmu.set("chi", 300.0), fmi2OK);
    assert_ne!(
        fmu.get("v_crit_linear"),
        v_crit,
        "calculated parameters follow chi"
    );
    assert_eq!(fmu.set("v", 40.0), fmi2OK);
    assert_eq!(fmu.set("frame_y", 0.001), fmi2OK);
    assert_eq!(fmu.step(0.0, 0.1), fmi2OK);
}

#[test]
fn do_step_checks_its_arguments() {
    let fmu = Fmu::started(1e-8, 1.0, &[]);
    assert_eq!(fmu.step(0.0, 0.0), fmi2Error);
    assert_eq!(fmu.step(0.0, -0.1), fmi2Error);
    assert_eq!(fmu.step(0.0, f64::NAN), fmi2Error);
    assert_eq!(fmu.step(0.3, 0.1), fmi2Error);
    assert!(
        fmu.last_message().contains("does not match"),
        "{}",
        fmu.last_message()
    );
    assert_eq!(fmu.step(0.0, 2.0), fmi2Error);
    assert!(fmu.last_message().contains("stopTime"));
    // A master's accumulated rounding is accepted.
    let mut t = 0.0;
    for _ in 0..10 {
        assert_eq!(fmu.step(t, 0.1), fmi2OK, "t = {t}");
        t += 0.1;
    }
    assert!((t - 1.0).abs() < 1e-12 && t != 1.0);
    let mut last = 0.0;
    unsafe {
        assert_eq!(
            fmi2GetRealStatus(fmu.c, fmi2LastSuccessfulTime, &mut last),
            fmi2OK
        );
        let mut status = fmi2Fatal;
        assert_eq!(fmi2GetStatus(fmu.c, fmi2DoStepStatus, &mut status), fmi2OK);
        assert_eq!(status, fmi2OK);
        let mut terminated = 1;
        assert_eq!(
            fmi2GetBooleanStatus(fmu.c, fmi2Terminated, &mut terminated),
            fmi2OK
        );
        assert_eq!(terminated, fmi2False);
        assert_eq!(
            fmi2GetRealStatus(fmu.c, fmi2Terminated, &mut last),
            fmi2Discard
        );
        assert_eq!(
            fmi2GetRealStatus(fmu.c, fmi2LastSuccessfulTime, std::ptr::null_mut()),
            fmi2Error
        );
    }
    assert!((last - 1.0).abs() < 1e-12);
}

#[test]
fn a_solution_that_stops_being_finite_is_an_error_and_reset_recovers() {
    // Far above the critical speed, without dampers or flange, the linear hunting motion
    // grows without bound until it overflows (every value is inside its range).
    let fmu = Fmu::started(
        1e-8,
        1e4,
        &[
            ("v", 300.0),
            ("y0", 0.01),
            ("damper_y.c", 0.0),
            ("damper_y.a", 0.0),
            ("damper_x.c", 0.0),
            ("damper_x.a", 0.0),
        ],
    );
    assert_eq!(fmu.step(0.0, 1e4), fmi2Error);
    assert!(
        fmu.last_message().contains("finite"),
        "{}",
        fmu.last_message()
    );
    assert_eq!(
        fmu.step(0.0, 0.01),
        fmi2Error,
        "the instance is in the error state"
    );
    assert!(
        fmu.get("y").is_finite(),
        "getters still answer, with the last finite state"
    );
    unsafe {
        assert_eq!(fmi2Reset(fmu.c), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(fmu.c), fmi2OK);
    }
    assert_eq!(fmu.step(0.0, 0.01), fmi2OK);
}

#[test]
fn logging_uses_percent_s_and_honours_categories() {
    let fmu = Fmu::instantiate(true);
    let hostile = CString::new("log%s%n%x").unwrap();
    let categories = [hostile.as_ptr()];
    unsafe {
        assert_eq!(
            fmi2SetDebugLogging(fmu.c, 1, 1, categories.as_ptr()),
            fmi2Error
        );
    }
    // The logger saw the format "%s" (it records anything else as a failure) and the text
    // unformatted.
    let last = fmu.last_message();
    assert!(last.contains("\"log%s%n%x\""), "{last}");
    assert!(fmu
        .messages()
        .iter()
        .all(|m| !m.2.starts_with("FORMAT IS NOT")));
    // logCalls was on (loggingOn = true): every call is logged.
    assert!(fmu.messages().iter().any(|m| m.1 == "logCalls"));
    // Switching off logStatusError silences errors.
    let name = CString::new("logStatusError").unwrap();
    let n;
    unsafe {
        assert_eq!(fmi2SetDebugLogging(fmu.c, 0, 0, std::ptr::null()), fmi2OK);
        n = fmu.messages().len();
        assert_eq!(fmu.step(0.0, 1.0), fmi2Error);
        assert_eq!(fmu.messages().len(), n);
        assert_eq!(
            fmi2SetDebugLogging(fmu.c, 1, 1, [name.as_ptr()].as_ptr()),
            fmi2OK
        );
        assert_eq!(fmu.step(0.0, 1.0), fmi2Error);
    }
    let after: Vec<_> = fmu.messages()[n..].to_vec();
    assert_eq!(after.len(), 1, "{after:?}");
    assert_eq!(after[0].1, "logStatusError");
}

#[test]
fn unsupported_requests_return_error_with_a_message() {
    let fmu = Fmu::started(1e-8, 1.0, &[]);
    unsafe {
        let (mut dv, k, u) = (0.0, vr("v"), vr("y"));
        assert_eq!(
            fmi2SetRealInputDerivatives(fmu.c, &k, 1, &2, &1.0),
            fmi2Error
        );
        assert!(
            fmu.last_message().contains("only order 1"),
            "{}",
            fmu.last_message()
        );
        assert_eq!(
            fmi2GetRealOutputDerivatives(fmu.c, &u, 1, &2, &mut dv),
            fmi2Error
        );
        assert!(fmu.last_message().contains("maxOutputDerivativeOrder"));
        assert_eq!(
            fmi2SetRealInputDerivatives(fmu.c, &u, 1, &1, &1.0),
            fmi2Error
        );
        assert!(fmu.last_message().contains("not an input"));
        // Asynchronous steps do not exist here, so there is never a step to cancel.
        assert_eq!(fmi2CancelStep(fmu.c), fmi2Error);
        // Model Exchange calls on a Co-Simulation instance.
        let mut x = [0.0; 5];
        assert_eq!(fmi2GetContinuousStates(fmu.c, x.as_mut_ptr(), 5), fmi2Error);
        assert_eq!(fmi2SetTime(fmu.c, 0.5), fmi2Error);
    }
    // None of these broke the instance.
    assert_eq!(fmu.step(0.0, 0.1), fmi2OK);
}

fn run_default(seconds: f64) -> Vec<f64> {
    let fmu = Fmu::started(1e-8, seconds, &[]);
    let mut out = vec![];
    fmu.run(1e-3, (seconds * 1e3) as usize, |_, f| out.push(f.get("y")));
    out
}

#[test]
fn eight_instances_in_threads_match_a_sequential_run_bit_for_bit() {
    let reference = run_default(1.0);
    let threads: Vec<_> = (0..4)
        .map(|_| std::thread::spawn(|| run_default(1.0)))
        .collect();
    for t in threads {
        assert_eq!(t.join().unwrap(), reference);
    }
}

/// `creep_law` is the one Integer: it goes through fmi2Get/SetInteger only, within its range,
/// and selects the creep law. The saturated creep force at the start (y0 only, so that the
/// creepage is xi_x = lambda*y0/r) is the linear one times phi(u)/u of the Johnson-Vermeulen
/// cubic, u = chi*Q*xi/(mu*Q/2), computed here from the FMU's parameters.
#[test]
fn creep_law_is_an_integer_parameter_that_selects_the_law() {
    let fmu = Fmu::instantiate(true);
    let law = vr("creep_law");
    unsafe {
        assert_eq!(fmu.setup(1e-8, 1.0), fmi2OK);
        assert_eq!(fmu.set("y0", 0.004), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2OK);
        let mut n = -1;
        assert_eq!(fmi2GetInteger(fmu.c, &law, 1, &mut n), fmi2OK);
        assert_eq!(n, 0, "the paper's linear law by default");
        assert_eq!(fmi2SetInteger(fmu.c, &law, 1, &2), fmi2Error);
        assert!(fmu.last_message().contains("creep_law must be <= 1"));
        assert_eq!(fmi2SetInteger(fmu.c, &law, 1, &-1), fmi2Error);
        let mut x = 0.0;
        assert_eq!(fmi2GetReal(fmu.c, &law, 1, &mut x), fmi2Error);
        assert!(
            fmu.last_message()
                .contains("creep_law is an Integer variable, not Real"),
            "{}",
            fmu.last_message()
        );
        assert_eq!(fmi2SetReal(fmu.c, &law, 1, &1.0), fmi2Error);
        assert_eq!(fmi2GetInteger(fmu.c, &vr("y"), 1, &mut n), fmi2Error);
        assert!(fmu
            .last_message()
            .contains("y is a Real variable, not Integer"));
        assert_eq!(fmi2SetInteger(fmu.c, &vr("chi"), 1, &100), fmi2Error);
        assert_eq!(fmi2GetInteger(fmu.c, &4242, 1, &mut n), fmi2Error);

        let linear = fmu.get("Tx");
        assert_eq!(fmi2SetInteger(fmu.c, &law, 1, &1), fmi2OK);
        assert_eq!(fmi2GetInteger(fmu.c, &law, 1, &mut n), fmi2OK);
        assert_eq!(n, 1);
        let saturated = fmu.get("Tx");
        let [lambda, r, chi, q, mu] = fmu.get_many(&["lambda", "r", "chi", "Q", "mu"])[..] else {
            unreachable!()
        };
        let xi = lambda * 0.004 / r;
        let u = chi * q * xi / (mu * q / 2.0);
        assert!(u > 0.1 && u < 3.0, "u = {u}");
        let phi = u - u * u / 3.0 + u.powi(3) / 27.0;
        assert!(
            (saturated / linear - phi / u).abs() < 1e-12,
            "{saturated} / {linear}"
        );
        assert_eq!(fmi2ExitInitializationMode(fmu.c), fmi2OK);
        // A fixed parameter: not after initialization.
        assert_eq!(fmi2SetInteger(fmu.c, &law, 1, &0), fmi2Error);
        assert!(fmu.last_message().contains("fixed parameter"));
        // An FMU state keeps it.
        let state = fmu.get_state();
        let bytes = fmu.serialize(state);
        assert_eq!(fmi2Reset(fmu.c), fmi2OK);
        assert_eq!(fmu.setup(1e-8, 1.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2OK);
        assert_eq!(fmi2GetInteger(fmu.c, &law, 1, &mut n), fmi2OK);
        assert_eq!(n, 0);
        let (status, restored) = fmu.deserialize(&bytes);
        assert_eq!(status, fmi2OK);
        assert_eq!(fmi2SetFMUstate(fmu.c, restored), fmi2OK);
        assert_eq!(fmi2GetInteger(fmu.c, &law, 1, &mut n), fmi2OK);
        assert_eq!(n, 1);
    }
}
