//! Regression tests of issue 9: each repeats a call sequence of a hostile master that once
//! misbehaved and asserts what the FMU does now. The numbers in the test names are the
//! defects' numbers in the issue. (Defects 1 and 2 are also run under valgrind, with both
//! FMU libraries loaded in one process: tests/c/hostile.c, tests/python/test_memory.py.)

/// The model under test (see `common`).
type Model = wheelset_hunting::fmus::wheelset::Values;
mod common;

use std::ffi::{c_char, c_void, CString};
use std::sync::atomic::{AtomicI32, AtomicPtr, AtomicUsize, Ordering};

use common::fmi2::*;
use common::{vr, Fmu};
use wheelset_hunting::fmi::base::{Kind, State, Status};
use wheelset_hunting::fmi::fmu_state::serialize;
use wheelset_hunting::fmi::guard;
use wheelset_hunting::fmi::model as variables;
use wheelset_hunting::fmi::model::FmuModel;
use wheelset_hunting::fmi::simulation::{Simulation, MAX_TOLERANCE, MIN_TOLERANCE};
use wheelset_hunting::fmi2::api;
use wheelset_hunting::fmus::{carbody, frame, vehicle};

use wheelset_hunting::fmi2::types::fmi2Status::*;
use wheelset_hunting::fmi2::types::*;

/// A started instance of another model `M` (the bogie frame, the carbody), through the
/// generic API (its exports would clash with the wheelset's in one binary; the exports only
/// forward to these functions).
fn other_instance<M: FmuModel>() -> fmi2Component {
    let name = c"other";
    let guid = CString::new(M::guid()).unwrap();
    let callbacks = fmi2CallbackFunctions::SILENT;
    unsafe {
        let c = api::fmi2Instantiate::<M>(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            fmi2False,
            fmi2False,
        );
        assert!(!c.is_null());
        assert_eq!(api::fmi2EnterInitializationMode::<M>(c), fmi2OK);
        assert_eq!(api::fmi2ExitInitializationMode::<M>(c), fmi2OK);
        c
    }
}

fn saved_states(fmu: &Fmu) -> usize {
    guard::inspect::<Model, _>(fmu.c, |i| i.saved.len()).expect("live")
}

/// The instance's whole state, as bytes: equal bytes, equal instance.
fn snapshot(fmu: &Fmu) -> Vec<u8> {
    guard::inspect::<Model, _>(fmu.c, |i| serialize(&i.sim)).expect("live")
}

#[test]
fn a_state_of_the_other_model_is_refused_unread() {
    state_of_another_model_is_refused_unread::<frame::Values>();
    state_of_another_model_is_refused_unread::<carbody::Values>();
    state_of_another_model_is_refused_unread::<vehicle::Values>();
}

fn state_of_another_model_is_refused_unread<M: FmuModel>() {
    let wheelset = Fmu::started(1e-8, 10.0, &[]);
    let other = other_instance::<M>();
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    unsafe {
        assert_eq!(api::fmi2GetFMUstate::<M>(other, &mut state), fmi2OK);
        assert_eq!(fmi2SetFMUstate(wheelset.c, state), fmi2Error);
        assert!(wheelset
            .last_message()
            .contains("not a live state of this instance"));
        let mut size = 0;
        assert_eq!(
            fmi2SerializedFMUstateSize(wheelset.c, state, &mut size),
            fmi2Error
        );
        let mut theirs = state;
        assert_eq!(fmi2FreeFMUstate(wheelset.c, &mut theirs), fmi2Error);
        assert_eq!(theirs, state, "a refused free leaves the handle alone");
        // The other model's own state still works for it.
        assert_eq!(api::fmi2SetFMUstate::<M>(other, state), fmi2OK);
        assert_eq!(api::fmi2FreeFMUstate::<M>(other, &mut state), fmi2OK);
        // A component of the other model is not dereferenced either.
        assert_eq!(fmi2DoStep(other, 0.0, 1e-3, fmi2True), fmi2Error);
        assert_eq!(api::fmi2DoStep::<M>(wheelset.c, 0.0, 1e-3, 1), fmi2Error);
        api::fmi2FreeInstance::<M>(other);
        // Freed: refused, and a second free is harmless.
        assert_eq!(api::fmi2DoStep::<M>(other, 0.0, 1e-3, 1), fmi2Error);
        api::fmi2FreeInstance::<M>(other);
    }
    assert_eq!(wheelset.step(0.0, 1e-3), fmi2OK);
}

#[test]
fn a_copied_handle_is_refused_after_the_free() {
    let fmu = Fmu::started(1e-8, 10.0, &[]);
    let mut state = fmu.get_state();
    let copy = state;
    unsafe {
        assert_eq!(fmi2FreeFMUstate(fmu.c, &mut state), fmi2OK);
        assert!(state.is_null());
        let mut stale = copy;
        assert_eq!(fmi2FreeFMUstate(fmu.c, &mut stale), fmi2Error);
        assert!(fmu.last_message().contains("not a live state"));
        assert_eq!(fmi2SetFMUstate(fmu.c, copy), fmi2Error);
        // A handle of another instance of the same model is not this instance's either.
        let other = Fmu::started(1e-8, 10.0, &[]);
        let mut theirs = other.get_state();
        assert_eq!(fmi2SetFMUstate(fmu.c, theirs), fmi2Error);
        assert_eq!(fmi2FreeFMUstate(other.c, &mut theirs), fmi2OK);
    }
    assert_eq!(saved_states(&fmu), 0);
    assert_eq!(fmu.step(0.0, 1e-3), fmi2OK);
}

#[test]
fn free_instance_frees_the_states_the_master_kept() {
    let fmu = Fmu::started(1e-8, 10.0, &[]);
    let states: Vec<_> = (0..5).map(|_| fmu.get_state()).collect();
    let bytes = fmu.serialize(states[0]);
    let (status, _restored) = fmu.deserialize(&bytes);
    assert_eq!(status, fmi2OK);
    // The instance holds all six; dropping `fmu` frees it and them (the byte count is
    // checked under valgrind, tests/python/test_memory.py).
    assert_eq!(saved_states(&fmu), 6);
}

/// A Co-Simulation simulation as a master would have it after two steps.
fn stepped_simulation() -> (Fmu, Simulation<Model>) {
    let fmu = Fmu::started(1e-8, 10.0, &[]);
    assert_eq!(fmu.step(0.0, 1e-3), fmi2OK);
    assert_eq!(fmu.step(1e-3, 1e-3), fmi2OK);
    let sim = guard::inspect::<Model, _>(fmu.c, |i| i.sim.clone()).unwrap();
    (fmu, sim)
}

#[test]
fn forged_states_with_a_valid_checksum_are_refused_and_change_nothing() {
    let (fmu, good) = stepped_simulation();
    let mut good_state = fmu.get_state();
    let before = snapshot(&fmu);
    type Forgery = fn(&mut Simulation<Model>);
    assert!(
        good.solver.0.ahead().is_some(),
        "the steps end inside a kept step"
    );
    let forgeries: [(&str, Forgery); 15] = [
        ("EventMode in Co-Simulation", |s| s.state = State::EventMode),
        ("ContinuousTimeMode in Co-Simulation", |s| {
            s.state = State::ContinuousTimeMode
        }),
        ("time before the start", |s| s.start_time = s.time + 1.0),
        ("time past the stop", |s| s.stop_time = Some(s.time / 2.0)),
        ("stop before the start", |s| {
            s.start_time = 0.0;
            s.time = 0.0;
            s.stop_time = Some(-1.0)
        }),
        ("Instantiated after steps", |s| {
            s.state = State::Instantiated
        }),
        ("more switching points than steps", |s| {
            s.solver.0.stats_mut().switching_points = s.solver.0.stats_mut().accepted + 1
        }),
        ("counters near overflow", |s| {
            s.solver.0.stats_mut().evaluations = u64::MAX;
            s.solver.0.stats_mut().accepted = u64::MAX - 1
        }),
        ("fewer evaluations than steps", |s| {
            s.solver.0.stats_mut().evaluations = 0
        }),
        ("terminated without a failed step", |s| {
            s.wants_to_terminate = true
        }),
        ("StepFailed without a failed step", |s| {
            s.state = State::StepFailed
        }),
        ("a fatal step status", |s| {
            s.last_step_status = Status::Fatal
        }),
        ("a kept step that ends elsewhere", |s| {
            let kept = s.solver.0.ahead_mut().unwrap();
            kept.t_out = 0.5 * (kept.t_out + kept.t1)
        }),
        ("a kept step from other states", |s| {
            s.solver.0.ahead_mut().unwrap().x_out[0] += 1e-9
        }),
        ("a kept step that is not finite", |s| {
            s.solver.0.ahead_mut().unwrap().dense.c[2][1] = f64::NAN
        }),
    ];
    for (what, forge) in forgeries {
        let mut sim = good.clone();
        forge(&mut sim);
        // serialize() writes a correct header and checksum: only the content is wrong.
        let bytes = serialize(&sim);
        let (status, made) = fmu.deserialize(&bytes);
        assert_eq!((status, made), (fmi2Error, std::ptr::null_mut()), "{what}");
        // Into an existing state: refused, and that state is unchanged.
        let kept = fmu.serialize(good_state);
        assert_eq!(
            fmu.deserialize_into(&bytes, &mut good_state),
            fmi2Error,
            "{what}"
        );
        assert_eq!(fmu.serialize(good_state), kept, "{what}");
        assert_eq!(snapshot(&fmu), before, "{what}: the instance changed");
    }
    // An ME state with input derivatives is forged too.
    let me = Fmu::instantiate_as(fmi2ModelExchange, false);
    let mut sim = Simulation::<Model>::new(Kind::ModelExchange);
    sim.input_rates[0] = 1.0;
    assert_eq!(me.deserialize(&serialize(&sim)).0, fmi2Error);
    // Everything still works: reset, a good state, reading, freeing, stepping.
    unsafe {
        assert_eq!(fmi2SetFMUstate(fmu.c, good_state), fmi2OK);
        assert_eq!(fmu.get_many(&["y", "psi"]).len(), 2);
        assert_eq!(fmi2FreeFMUstate(fmu.c, &mut good_state), fmi2OK);
        assert_eq!(fmu.step(2e-3, 1e-3), fmi2OK);
        assert_eq!(fmi2Reset(fmu.c), fmi2OK);
    }
    // And the genuine state of every kind and state still restores (tests/state_tables).
    let bytes = serialize(&good);
    assert_eq!(fmu.deserialize(&bytes).0, fmi2OK);
}

#[test]
fn a_ramp_that_would_leave_its_range_refuses_the_step() {
    let fmu = Fmu::started(1e-8, 10.0, &[]);
    assert_eq!(fmu.set("v", 3.0), fmi2OK);
    let (v, order, rate) = (vr("v"), 1, -4.0);
    unsafe {
        assert_eq!(
            fmi2SetRealInputDerivatives(fmu.c, &v, 1, &order, &rate),
            fmi2OK
        );
    }
    let before = snapshot(&fmu);
    assert_eq!(fmu.step(0.0, 1.0), fmi2Error);
    let message = fmu.last_message();
    assert!(
        message.contains("v ramps") && message.contains("-1"),
        "{message}"
    );
    assert_eq!(snapshot(&fmu), before, "a refused step changes nothing");
    // The ramp still applies, to a step it fits in: v ends at 3 - 4 * 0.25.
    assert_eq!(fmu.step(0.0, 0.25), fmi2OK);
    assert_eq!(fmu.get("v"), 2.0);
    // Nothing is left out of range: setting another input and the own state both work.
    assert_eq!(fmu.set("frame_y", 1e-3), fmi2OK);
    let state = fmu.get_state();
    assert_eq!(fmu.deserialize(&fmu.serialize(state)).0, fmi2OK);
}

#[test]
fn a_step_that_is_only_too_long_is_discarded_but_not_terminal() {
    let fmu = Fmu::started(1e-8, 1e7, &[]);
    let mut saved = fmu.get_state();
    assert_eq!(fmu.step(0.0, 1e6), fmi2Discard);
    let message = fmu.last_message();
    assert!(message.contains("shorter communication steps"), "{message}");
    let (mut terminated, mut reached) = (fmi2True, 0.0);
    unsafe {
        assert_eq!(
            fmi2GetBooleanStatus(fmu.c, fmi2Terminated, &mut terminated),
            fmi2OK
        );
        assert_eq!(
            fmi2GetRealStatus(fmu.c, fmi2LastSuccessfulTime, &mut reached),
            fmi2OK
        );
    }
    assert_eq!(terminated, fmi2False);
    assert!(reached > 0.0 && reached < 1e6, "{reached}");
    // As the message says: restore, and a shorter step succeeds.
    unsafe {
        assert_eq!(fmi2SetFMUstate(fmu.c, saved), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(fmu.c, &mut saved), fmi2OK);
    }
    assert_eq!(fmu.step(0.0, 1.0), fmi2OK);
}

#[test]
fn a_far_target_does_not_raise_the_minimum_step() {
    let fmu = Fmu::started(1e-8, 1.0, &[]);
    unsafe { assert_eq!(fmi2Reset(fmu.c), fmi2OK) };
    // No stop time, so that the step to 1e300 is legal.
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(fmu.c, fmi2True, 1e-8, 0.0, fmi2False, 0.0),
            fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(fmu.c), fmi2OK);
    }
    assert_eq!(fmu.step(0.0, 1e300), fmi2Discard);
    let message = fmu.last_message();
    assert!(!message.contains("step size fell"), "{message}");
    let mut reached = 0.0;
    unsafe {
        assert_eq!(
            fmi2GetRealStatus(fmu.c, fmi2LastSuccessfulTime, &mut reached),
            fmi2OK
        )
    };
    // It went as far as the step budget allows, not 0.018 s.
    assert!(reached > 1.0, "stopped at {reached} s: {message}");
}

/// Far from t = 0 a double cannot hold a short step: at 1e15 s it resolves 0.125 s, so a
/// step of 1 ms would leave the time where it was while returning OK (as it did). It is
/// refused with the resolution in the message, and nothing moves; near 0 the same step runs.
#[test]
fn a_step_below_the_resolution_of_the_time_is_refused() {
    let fmu = Fmu::started(1e-8, 1.0, &[]);
    for (start, accepted) in [(1e15, false), (1e6, true)] {
        unsafe {
            assert_eq!(fmi2Reset(fmu.c), fmi2OK);
            assert_eq!(
                fmi2SetupExperiment(fmu.c, fmi2True, 1e-8, start, fmi2False, 0.0),
                fmi2OK
            );
            assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(fmu.c), fmi2OK);
        }
        let y_before = fmu.get("y");
        let status = fmu.step(start, 1e-3);
        let mut time = f64::NAN;
        unsafe {
            assert_eq!(
                fmi2GetRealStatus(fmu.c, fmi2LastSuccessfulTime, &mut time),
                fmi2OK
            )
        };
        if accepted {
            assert_eq!(status, fmi2OK, "{}", fmu.last_message());
            assert_eq!(time, start + 1e-3);
            assert_ne!(fmu.get("y"), y_before);
        } else {
            assert_eq!(status, fmi2Error);
            assert!(
                fmu.last_message().contains("resolves only"),
                "{}",
                fmu.last_message()
            );
            assert_eq!((time, fmu.get("y")), (start, y_before), "nothing moved");
        }
    }
}

#[test]
fn an_unusable_tolerance_is_clamped_with_a_warning() {
    for (asked, used) in [
        (0.0, MIN_TOLERANCE),
        (-1.0, MIN_TOLERANCE),
        (1e-15, MIN_TOLERANCE),
        (f64::NEG_INFINITY, MIN_TOLERANCE),
        (2.0, MAX_TOLERANCE),
        (f64::INFINITY, MAX_TOLERANCE),
        (f64::NAN, 1e-8),
    ] {
        let fmu = Fmu::instantiate(false);
        let status = unsafe { fmi2SetupExperiment(fmu.c, fmi2True, asked, 0.0, fmi2False, 0.0) };
        assert_eq!(status, fmi2Warning, "tolerance {asked}");
        let (level, category, text) = fmu.messages().last().cloned().unwrap();
        assert_eq!(
            (level, category.as_str()),
            (fmi2Warning, "logStatusWarning")
        );
        assert!(text.contains(&format!("using {used:e}")), "{text}");
        let tolerance = guard::inspect::<Model, _>(fmu.c, |i| i.sim.tolerance).unwrap();
        assert_eq!(tolerance, used);
        unsafe {
            assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(fmu.c), fmi2OK);
        }
        assert_eq!(fmu.step(0.0, 1e-3), fmi2OK, "tolerance {asked}");
    }
    // A supported one is taken as it is, without a word.
    let fmu = Fmu::instantiate(false);
    let status = unsafe { fmi2SetupExperiment(fmu.c, fmi2True, 1e-6, 0.0, fmi2False, 0.0) };
    assert_eq!((status, fmu.messages().len()), (fmi2OK, 0));
}

/// What the re-entrant logger below saw and did.
struct Reentry {
    component: AtomicPtr<c_void>,
    calls: AtomicUsize,
    last_status: AtomicI32,
    /// 0: read y from inside the callback; 1: free the instance from inside it.
    action: AtomicI32,
    refusals: AtomicUsize,
}

/// A logger that calls back into the FMU from inside every message.
unsafe extern "C" fn reentrant_logger(
    env: fmi2ComponentEnvironment,
    _instance: fmi2String,
    _status: fmi2Status,
    _category: fmi2String,
    _format: fmi2String,
    text: *const c_char,
) {
    let r = &*(env as *const Reentry);
    let text = std::ffi::CStr::from_ptr(text).to_string_lossy();
    if text.contains("not re-entrant") {
        r.refusals.fetch_add(1, Ordering::SeqCst);
    }
    let c = r.component.load(Ordering::SeqCst);
    if c.is_null() || r.calls.fetch_add(1, Ordering::SeqCst) > 1000 {
        return;
    }
    let status = if r.action.load(Ordering::SeqCst) == 0 {
        let mut y = 0.0;
        fmi2GetReal(c, &vr("y"), 1, &mut y)
    } else {
        fmi2FreeInstance(c);
        fmi2OK
    };
    r.last_status.store(status as i32, Ordering::SeqCst);
}

fn reentrant_instance(r: &Reentry) -> fmi2Component {
    let callbacks = fmi2CallbackFunctions {
        logger: common::as_variadic(reentrant_logger),
        componentEnvironment: r as *const Reentry as *mut c_void,
        ..fmi2CallbackFunctions::SILENT
    };
    // Logging on: every call is logged, so the logger runs inside every call.
    let c = common::instantiate_c(
        c"reentrant",
        fmi2CoSimulation,
        common::guid(),
        &callbacks,
        true,
    );
    assert!(!c.is_null());
    r.component.store(c, Ordering::SeqCst);
    c
}

#[test]
fn a_logger_that_calls_back_is_refused_not_aliased() {
    let r = Reentry {
        component: AtomicPtr::new(std::ptr::null_mut()),
        calls: AtomicUsize::new(0),
        last_status: AtomicI32::new(-1),
        action: AtomicI32::new(0),
        refusals: AtomicUsize::new(0),
    };
    let c = reentrant_instance(&r);
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(c, fmi2True, 1e-8, 0.0, fmi2False, 0.0),
            fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        assert_eq!(fmi2DoStep(c, 0.0, 1e-3, fmi2True), fmi2OK);
    }
    // The calls from inside the logger were refused, and each refusal logged once (the
    // logger's call during that refusal is refused without a message: no recursion).
    assert_eq!(r.last_status.load(Ordering::SeqCst), fmi2Error as i32);
    let calls = r.calls.load(Ordering::SeqCst);
    assert!((8..100).contains(&calls), "{calls} logger calls");
    assert_eq!(
        r.refusals.load(Ordering::SeqCst) * 2,
        calls,
        "{calls} calls"
    );
    // The outer calls worked, and the instance is whole.
    r.component.store(std::ptr::null_mut(), Ordering::SeqCst);
    let mut y = f64::NAN;
    unsafe {
        assert_eq!(fmi2GetReal(c, &vr("y"), 1, &mut y), fmi2OK);
        assert!(y.is_finite());
        fmi2FreeInstance(c);
    }

    // A logger that frees the instance from inside a call: the free waits for the call.
    r.action.store(1, Ordering::SeqCst);
    r.calls.store(0, Ordering::SeqCst);
    let c = reentrant_instance(&r);
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(c, fmi2True, 1e-8, 0.0, fmi2False, 0.0),
            fmi2OK
        );
        // Freed now: further calls are refused instead of touching freed memory.
        r.component.store(std::ptr::null_mut(), Ordering::SeqCst);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Error);
        fmi2FreeInstance(c);
    }
}

#[test]
fn calls_from_two_threads_never_share_the_instance() {
    // The standard forbids concurrent calls on one instance; a master that makes them gets
    // fmi2Error for the call that finds the instance busy, never a data race.
    let fmu = Fmu::started(1e-8, 100.0, &[]);
    let c = fmu.c as usize;
    let stepping = std::thread::spawn(move || {
        let c = c as fmi2Component;
        let mut statuses = [0usize; 6];
        for i in 0..2000 {
            let status = unsafe { fmi2DoStep(c, i as f64 * 1e-3, 1e-3, fmi2True) };
            statuses[status as usize] += 1;
            if status != fmi2OK {
                break;
            }
        }
        statuses
    });
    for _ in 0..20_000 {
        let mut y = 0.0;
        let status = unsafe { fmi2GetReal(fmu.c, &vr("y"), 1, &mut y) };
        assert!(status == fmi2OK || status == fmi2Error);
    }
    let statuses = stepping.join().unwrap();
    assert_eq!(
        statuses[fmi2OK as usize] + statuses[fmi2Error as usize],
        statuses.iter().sum()
    );
}

#[test]
fn deserialize_writes_only_into_a_live_state_of_this_instance() {
    let fmu = Fmu::started(1e-8, 10.0, &[]);
    let mut early = fmu.get_state();
    let early_bytes = fmu.serialize(early);
    assert_eq!(fmu.step(0.0, 1e-3), fmi2OK);
    let mut late = fmu.get_state();
    let late_bytes = fmu.serialize(late);
    let deserialize_into =
        |slot: &mut fmi2FMUstate, bytes: &[u8]| fmu.deserialize_into(bytes, slot);
    // A live state of this instance is overwritten in place.
    let handle = late;
    assert_eq!(deserialize_into(&mut late, &early_bytes), fmi2OK);
    assert_eq!(late, handle);
    assert_eq!(fmu.serialize(late), early_bytes);
    // Memory that is not one: refused, neither it nor the slot is written.
    let mut memory = [0x5au8; 256];
    let mut slot = memory.as_mut_ptr() as fmi2FMUstate;
    assert_eq!(deserialize_into(&mut slot, &late_bytes), fmi2Error);
    assert_eq!(
        (slot, memory),
        (memory.as_mut_ptr() as fmi2FMUstate, [0x5au8; 256])
    );
    // A freed handle: refused.
    let mut stale = early;
    unsafe { assert_eq!(fmi2FreeFMUstate(fmu.c, &mut early), fmi2OK) };
    assert_eq!(deserialize_into(&mut stale, &late_bytes), fmi2Error);
    assert!(fmu.last_message().contains("not a live state"));
    // fmi2GetFMUstate keeps the same contract.
    let mut slot = memory.as_mut_ptr() as fmi2FMUstate;
    unsafe { assert_eq!(fmi2GetFMUstate(fmu.c, &mut slot), fmi2Error) };
    assert_eq!(memory, [0x5au8; 256]);
    unsafe { assert_eq!(fmi2FreeFMUstate(fmu.c, &mut late), fmi2OK) };
    assert_eq!(saved_states(&fmu), 0);
}

/// Issue 26, defect 3: values that passed a bare "> 0" or ">= 0" and gave NaN at once, or
/// made the first step fail, are refused where they are set, with the range they left; the
/// range is the description's `min` and `max`.
#[test]
fn values_outside_their_physical_range_are_refused_where_they_are_set() {
    let xml = wheelset_hunting::fmi2::model_description::model_description::<Model>();
    for (name, value, bound) in [
        ("mu", 1e-320, ">= 0.01"),
        ("damper_y.alpha", 1e300, "<= 4"),
        ("v", 1e-300, ">= 1"),
        ("Q", 1e307, "<= 10000000"),
        ("chi", 1e300, "<= 10000"),
        ("m0", 1e-300, ">= 1"),
        ("flange_stiffness", 1e300, "<= 1e18"),
        ("frame_y", 1e308, "<= 1"),
    ] {
        let fmu = Fmu::instantiate(false);
        assert_eq!(fmu.set(name, value), fmi2Error, "{name} = {value}");
        let message = fmu.last_message();
        assert!(
            message.contains(&format!("{name} must be {bound}")),
            "{message}"
        );
        // The instance keeps its default and initializes.
        assert_eq!(fmu.setup(1e-8, 1.0), fmi2OK);
        unsafe {
            assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(fmu.c), fmi2OK);
        }
        let var = variables::by_name::<Model>(name).unwrap();
        let row = xml
            .lines()
            .find(|l| l.contains(&format!("name=\"{name}\"")))
            .unwrap();
        let next = xml.lines().skip_while(|l| *l != row).nth(1).unwrap();
        let attribute = |key| -> f64 { common::xml_attribute(next, key).unwrap().parse().unwrap() };
        assert_eq!(
            (attribute("min"), attribute("max")),
            (var.min.unwrap(), var.max.unwrap())
        );
    }
}

/// Issue 26, defect 3: a getter or derivative never returns a value that is not finite with
/// OK. States far out of any motion (Model Exchange lets the master set them) make the creep
/// forces overflow: Discard, which tells the master to retry with a smaller step.
#[test]
fn no_value_that_is_not_finite_is_returned_with_ok() {
    let fmu = Fmu::instantiate_as(fmi2ModelExchange, false);
    unsafe {
        assert_eq!(fmu.setup(1e-8, 1.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(fmu.c), fmi2OK);
        assert_eq!(fmi2EnterContinuousTimeMode(fmu.c), fmi2OK);
        let states = [1e307, 1e307, 1e307, 1e307, 0.0];
        assert_eq!(fmi2SetContinuousStates(fmu.c, states.as_ptr(), 5), fmi2OK);
        let mut derivatives = [0.0; 5];
        assert_eq!(
            fmi2GetDerivatives(fmu.c, derivatives.as_mut_ptr(), 5),
            fmi2Discard
        );
        assert!(derivatives.iter().any(|x| !x.is_finite()));
        assert!(
            fmu.last_message().contains("no finite value"),
            "{}",
            fmu.last_message()
        );
        let mut y_force = 0.0;
        assert_eq!(fmi2GetReal(fmu.c, &vr("Y"), 1, &mut y_force), fmi2Discard);
        assert!(
            fmu.last_message().contains("Y is"),
            "{}",
            fmu.last_message()
        );
        // Back inside, the same instance answers with OK.
        let states = [1e-3, 0.0, 0.0, 0.0, 0.0];
        assert_eq!(fmi2SetContinuousStates(fmu.c, states.as_ptr(), 5), fmi2OK);
        assert_eq!(
            fmi2GetDerivatives(fmu.c, derivatives.as_mut_ptr(), 5),
            fmi2OK
        );
        assert_eq!(fmi2GetReal(fmu.c, &vr("Y"), 1, &mut y_force), fmi2OK);
    }
}

/// Issue 26, defect 3: a calculated parameter whose inf has a meaning (no critical speed: a
/// cylindrical tread, lambda = 0, has no kinematic coupling) comes with a warning that says
/// it, never with OK; in both editions.
#[test]
fn an_infinite_critical_speed_comes_with_a_warning() {
    let fmu = Fmu::started(1e-8, 1.0, &[("lambda", 0.0)]);
    let mut v_crit = 0.0;
    let status = unsafe { fmi2GetReal(fmu.c, &vr("v_crit_linear"), 1, &mut v_crit) };
    assert_eq!((status, v_crit), (fmi2Warning, f64::INFINITY));
    assert!(
        fmu.last_message().contains("v_crit_linear is inf"),
        "{}",
        fmu.last_message()
    );

    use wheelset_hunting::fmi3::api::{fmi3GetFloat64, fmi3SetFloat64};
    use wheelset_hunting::fmi3::types::fmi3Status;
    let fmu3 = common::fmi3::Fmu::<Model>::instantiate(Kind::CoSimulation);
    let (lambda, v_crit_vr) = (vr("lambda"), vr("v_crit_linear"));
    let status = unsafe {
        fmi3SetFloat64::<Model>(fmu3.c, &lambda, 1, &0.0, 1);
        fmi3GetFloat64::<Model>(fmu3.c, &v_crit_vr, 1, &mut v_crit, 1)
    };
    assert_eq!((status, v_crit), (fmi3Status::fmi3Warning, f64::INFINITY));
}
