//! Every exported function in every state of both FMI 2.0 state machines, on a fresh
//! instance each time, against the state tables of the standard (Co-Simulation section
//! 4.2.4, Model Exchange section 3.2.3), written out here independently of the FMU's code.
//! Generic over the test crate's `Model`: `tests/state_machine.rs` runs it on the wheelset,
//! `tests/frame_fmu.rs` on the bogie frame.

pub mod fmi3;

use std::ffi::c_char;

use wheelset_hunting::fmi::base::{Kind, State, Status};
use wheelset_hunting::fmi::fmu_state::serialize;
use wheelset_hunting::fmi::model::FmuModel;
use wheelset_hunting::fmi::model::{inputs, Causality};
use wheelset_hunting::fmi::simulation::Simulation;
use wheelset_hunting::fmi2::types::fmi2Status::*;
use wheelset_hunting::fmi2::types::*;

use crate::common::fmi2::*;
use crate::common::Fmu;
use crate::Model;

/// Value reference of the model's first input.
fn an_input() -> u32 {
    inputs::<Model>().next().expect("the model has inputs").vr
}

/// A value of the first input inside its range, the middle of it.
fn an_input_value() -> f64 {
    let input = inputs::<Model>().next().expect("the model has inputs");
    0.5 * (input.min.unwrap() + input.max.unwrap())
}

/// Value reference of the model's first output.
fn an_output() -> u32 {
    Model::variables()
        .iter()
        .find(|v| v.causality == Causality::Output)
        .expect("the model has outputs")
        .vr
}

fn state_count() -> usize {
    Model::nominals().len()
}

/// The states, by the codes the table below uses.
const CS_STATES: [&str; 6] = ["I", "Init", "C", "F", "T", "E"];
const ME_STATES: [&str; 6] = ["I", "Init", "Ev", "Cont", "T", "E"];

/// Brings a fresh instance of `kind` into the state `code`.
fn instance_in(kind: fmi2Type, code: &str) -> Fmu {
    let fmu = Fmu::instantiate_as(kind, false);
    let init = |fmu: &Fmu| unsafe {
        assert_eq!(fmi2SetupExperiment(fmu.c, 1, 1e-8, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2OK);
    };
    let stepping = |fmu: &Fmu| unsafe {
        init(fmu);
        assert_eq!(fmi2ExitInitializationMode(fmu.c), fmi2OK);
    };
    // States reached only through a failure are restored from a state made for them, as a
    // master restores one with fmi2SetFMUstate.
    let restored = |fmu: &Fmu, state: State| {
        let mut sim = Simulation::<Model>::new(if kind == fmi2CoSimulation {
            Kind::CoSimulation
        } else {
            Kind::ModelExchange
        });
        sim.state = state;
        if state == State::StepFailed {
            // As a discarded step leaves it (a consistent state; others are refused).
            sim.last_step_status = Status::Discard;
        }
        let (status, object) = fmu.deserialize(&serialize(&sim));
        assert_eq!(status, fmi2OK);
        let mut object = object;
        unsafe {
            assert_eq!(fmi2SetFMUstate(fmu.c, object), fmi2OK);
            assert_eq!(fmi2FreeFMUstate(fmu.c, &mut object), fmi2OK);
        }
    };
    unsafe {
        match code {
            "I" => {}
            "Init" => init(&fmu),
            "C" | "Ev" => stepping(&fmu),
            "Cont" => {
                stepping(&fmu);
                assert_eq!(fmi2EnterContinuousTimeMode(fmu.c), fmi2OK);
            }
            "F" => restored(&fmu, State::StepFailed),
            "T" => {
                stepping(&fmu);
                assert_eq!(fmi2Terminate(fmu.c), fmi2OK);
            }
            // (How a real error gets there: tests/fmi_api.rs.)
            "E" => restored(&fmu, State::Error),
            other => panic!("no state {other}"),
        }
    }
    fmu
}

/// `call` on a state object of the instance itself and its bytes (FMU states belong to the
/// instance that made them; another instance's handle is refused, tests/fmu_state.rs); the
/// state is freed after unless `call` freed it.
fn on_own_state(
    fmu: &Fmu,
    call: impl FnOnce(&mut fmi2FMUstate, &[u8]) -> fmi2Status,
) -> fmi2Status {
    let mut state = fmu.get_state();
    let bytes = fmu.serialize(state);
    let status = call(&mut state, &bytes);
    free_if_any(fmu, &mut state);
    status
}

/// Frees the FMU state `*s` unless it is null: what a call may have left, refused or not.
fn free_if_any(f: &Fmu, s: &mut fmi2FMUstate) {
    if !s.is_null() {
        unsafe { fmi2FreeFMUstate(f.c, s) };
    }
}

/// `get`, one of the fmi2Get*Status functions, of `kind` into a value that starts as `start`.
fn status_of<T>(
    f: &Fmu,
    get: unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut T) -> fmi2Status,
    kind: fmi2StatusKind,
    start: T,
) -> fmi2Status {
    let mut value = start;
    unsafe { get(f.c, kind, &mut value) }
}

/// `get`, a function that fills an array of Reals (the continuous states, their derivatives
/// or nominals, the event indicators), into an array of `n`.
fn fill(
    f: &Fmu,
    get: unsafe extern "C" fn(fmi2Component, *mut fmi2Real, usize) -> fmi2Status,
    n: usize,
) -> fmi2Status {
    let mut values = vec![0.0; n];
    unsafe { get(f.c, values.as_mut_ptr(), values.len()) }
}

type Call = fn(&Fmu, fmi2Type) -> fmi2Status;

/// (function, states where the standard allows it for CS, for ME, the call with valid
/// arguments, the status when allowed).
fn table() -> Vec<(&'static str, &'static str, &'static str, Call, fmi2Status)> {
    const ALL_CS: &str = "I Init C F T E";
    const ALL_ME: &str = "I Init Ev Cont T E";
    vec![
        (
            "fmi2SetDebugLogging",
            ALL_CS,
            ALL_ME,
            |f, _| unsafe { fmi2SetDebugLogging(f.c, 1, 0, std::ptr::null()) },
            fmi2OK,
        ),
        (
            "fmi2SetupExperiment",
            "I",
            "I",
            |f, _| unsafe { fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0) },
            fmi2OK,
        ),
        (
            "fmi2EnterInitializationMode",
            "I",
            "I",
            |f, _| unsafe { fmi2EnterInitializationMode(f.c) },
            fmi2OK,
        ),
        (
            "fmi2ExitInitializationMode",
            "Init",
            "Init",
            |f, _| unsafe { fmi2ExitInitializationMode(f.c) },
            fmi2OK,
        ),
        (
            "fmi2Terminate",
            "C F",
            "Ev Cont",
            |f, _| unsafe { fmi2Terminate(f.c) },
            fmi2OK,
        ),
        (
            "fmi2Reset",
            ALL_CS,
            ALL_ME,
            |f, _| unsafe { fmi2Reset(f.c) },
            fmi2OK,
        ),
        (
            "fmi2GetReal",
            "Init C F T E",
            "Init Ev Cont T E",
            |f, _| unsafe {
                let mut x = 0.0;
                fmi2GetReal(f.c, &an_output(), 1, &mut x)
            },
            fmi2OK,
        ),
        (
            "fmi2SetReal",
            "I Init C",
            "I Init Ev Cont",
            |f, _| unsafe { fmi2SetReal(f.c, &an_input(), 1, &an_input_value()) },
            fmi2OK,
        ),
        (
            "fmi2GetInteger",
            "Init C F T E",
            "Init Ev Cont T E",
            |f, _| unsafe { fmi2GetInteger(f.c, std::ptr::null(), 0, std::ptr::null_mut()) },
            fmi2OK,
        ),
        (
            "fmi2SetBoolean",
            "I Init C",
            "I Init Ev Cont",
            |f, _| unsafe { fmi2SetBoolean(f.c, std::ptr::null(), 0, std::ptr::null()) },
            fmi2OK,
        ),
        (
            "fmi2GetFMUstate",
            ALL_CS,
            ALL_ME,
            |f, _| unsafe {
                let mut s: fmi2FMUstate = std::ptr::null_mut();
                let status = fmi2GetFMUstate(f.c, &mut s);
                free_if_any(f, &mut s);
                status
            },
            fmi2OK,
        ),
        (
            "fmi2SetFMUstate",
            ALL_CS,
            ALL_ME,
            |f, _| on_own_state(f, |s, _| unsafe { fmi2SetFMUstate(f.c, *s) }),
            fmi2OK,
        ),
        (
            "fmi2FreeFMUstate",
            ALL_CS,
            ALL_ME,
            |f, _| on_own_state(f, |s, _| unsafe { fmi2FreeFMUstate(f.c, s) }),
            fmi2OK,
        ),
        (
            "fmi2SerializedFMUstateSize",
            ALL_CS,
            ALL_ME,
            |f, _| {
                on_own_state(f, |s, _| unsafe {
                    let mut size = 0;
                    fmi2SerializedFMUstateSize(f.c, *s, &mut size)
                })
            },
            fmi2OK,
        ),
        (
            "fmi2SerializeFMUstate",
            ALL_CS,
            ALL_ME,
            |f, _| {
                on_own_state(f, |s, bytes| unsafe {
                    let mut buffer = vec![0 as c_char; bytes.len()];
                    fmi2SerializeFMUstate(f.c, *s, buffer.as_mut_ptr(), buffer.len())
                })
            },
            fmi2OK,
        ),
        (
            "fmi2DeSerializeFMUstate",
            ALL_CS,
            ALL_ME,
            |f, _| {
                on_own_state(f, |_, bytes| unsafe {
                    let mut made: fmi2FMUstate = std::ptr::null_mut();
                    let status = fmi2DeSerializeFMUstate(
                        f.c,
                        bytes.as_ptr() as *const c_char,
                        bytes.len(),
                        &mut made,
                    );
                    free_if_any(f, &mut made);
                    status
                })
            },
            fmi2OK,
        ),
        (
            "fmi2GetDirectionalDerivative",
            "Init C F T E",
            "Init Ev Cont T E",
            |f, _| unsafe {
                let mut dv = 0.0;
                fmi2GetDirectionalDerivative(f.c, &an_output(), 1, &an_input(), 1, &1.0, &mut dv)
            },
            fmi2OK,
        ),
        (
            "fmi2SetRealInputDerivatives",
            "I Init C",
            "",
            |f, _| unsafe { fmi2SetRealInputDerivatives(f.c, &an_input(), 1, &1, &0.5) },
            fmi2OK,
        ),
        (
            "fmi2GetRealOutputDerivatives",
            "C F T E",
            "",
            |f, _| unsafe {
                let mut d = 0.0;
                fmi2GetRealOutputDerivatives(f.c, &an_output(), 1, &1, &mut d)
            },
            fmi2OK,
        ),
        (
            "fmi2DoStep",
            "C",
            "",
            |f, _| unsafe { fmi2DoStep(f.c, 0.0, 1e-3, 1) },
            fmi2OK,
        ),
        (
            "fmi2CancelStep",
            "",
            "",
            |f, _| unsafe { fmi2CancelStep(f.c) },
            fmi2OK,
        ),
        (
            "fmi2GetStatus",
            "C F T",
            "",
            |f, _| status_of(f, fmi2GetStatus, fmi2DoStepStatus, fmi2Fatal),
            fmi2OK,
        ),
        (
            "fmi2GetRealStatus",
            "C F T",
            "",
            |f, _| status_of(f, fmi2GetRealStatus, fmi2LastSuccessfulTime, 0.0),
            fmi2OK,
        ),
        (
            "fmi2GetIntegerStatus",
            "C F T",
            "",
            |f, _| status_of(f, fmi2GetIntegerStatus, fmi2DoStepStatus, 0),
            fmi2Discard,
        ),
        (
            "fmi2GetBooleanStatus",
            "C F T",
            "",
            |f, _| status_of(f, fmi2GetBooleanStatus, fmi2Terminated, 0),
            fmi2OK,
        ),
        (
            "fmi2GetStringStatus",
            "C F T",
            "",
            |f, _| status_of(f, fmi2GetStringStatus, fmi2PendingStatus, std::ptr::null()),
            fmi2Discard,
        ),
        (
            "fmi2EnterEventMode",
            "",
            "Ev Cont",
            |f, _| unsafe { fmi2EnterEventMode(f.c) },
            fmi2OK,
        ),
        (
            "fmi2NewDiscreteStates",
            "",
            "Ev",
            |f, _| unsafe {
                let mut info = fmi2EventInfo::default();
                fmi2NewDiscreteStates(f.c, &mut info)
            },
            fmi2OK,
        ),
        (
            "fmi2EnterContinuousTimeMode",
            "",
            "Ev",
            |f, _| unsafe { fmi2EnterContinuousTimeMode(f.c) },
            fmi2OK,
        ),
        (
            "fmi2CompletedIntegratorStep",
            "",
            "Cont",
            |f, _| unsafe {
                let (mut enter, mut stop) = (1, 1);
                fmi2CompletedIntegratorStep(f.c, 1, &mut enter, &mut stop)
            },
            fmi2OK,
        ),
        (
            "fmi2SetTime",
            "",
            "Ev Cont",
            |f, _| unsafe { fmi2SetTime(f.c, 0.25) },
            fmi2OK,
        ),
        (
            "fmi2SetContinuousStates",
            "",
            "Cont",
            |f, _| unsafe {
                {
                    let mut x = vec![0.0; state_count()];
                    x[0] = 0.001;
                    fmi2SetContinuousStates(f.c, x.as_ptr(), x.len())
                }
            },
            fmi2OK,
        ),
        (
            "fmi2GetDerivatives",
            "",
            "Init Ev Cont T E",
            |f, _| fill(f, fmi2GetDerivatives, state_count()),
            fmi2OK,
        ),
        (
            "fmi2GetEventIndicators",
            "",
            "Init Ev Cont T E",
            |f, _| fill(f, fmi2GetEventIndicators, Model::EVENT_INDICATORS),
            fmi2OK,
        ),
        (
            "fmi2GetContinuousStates",
            "",
            "Init Ev Cont T E",
            |f, _| fill(f, fmi2GetContinuousStates, state_count()),
            fmi2OK,
        ),
        (
            "fmi2GetNominalsOfContinuousStates",
            "",
            "I Ev Cont T E",
            |f, _| fill(f, fmi2GetNominalsOfContinuousStates, state_count()),
            fmi2OK,
        ),
    ]
}

/// The check: every function of the table in every state of both interfaces.
pub fn every_function_in_every_state_returns_what_the_standard_demands() {
    let checked = check_in_every_state(
        [
            (fmi2CoSimulation, "CS", CS_STATES),
            (fmi2ModelExchange, "ME", ME_STATES),
        ],
        &table(),
        instance_in,
        |call, fmu, kind| call(fmu, kind),
        |fmu| fmu.last_message(),
        fmi2Error,
    );
    assert_eq!(checked, 2 * 6 * table().len());
}

/// A state table checked (of either edition): each row (function, states where the standard
/// allows it for CS, for ME, the call, the status when allowed) called on a fresh instance in
/// every state of both interfaces (`interfaces`: the interface, its name in the report, its
/// states; CS first). Where the row does not allow the state the call must return `error`
/// and log the refusal under the function's name. Panics with all that is wrong; gives how
/// many calls were checked.
fn check_in_every_state<K: Copy, F, C, S: Copy + PartialEq + std::fmt::Debug>(
    interfaces: [(K, &str, [&str; 6]); 2],
    rows: &[(&str, &str, &str, C, S)],
    instance_in: impl Fn(K, &str) -> F,
    call: impl Fn(&C, &F, K) -> S,
    last_message: impl Fn(&F) -> String,
    error: S,
) -> usize {
    let mut checked = 0;
    let mut wrong = vec![];
    for (i, (kind, interface, states)) in interfaces.into_iter().enumerate() {
        for (name, cs_allowed, me_allowed, row, when_allowed) in rows {
            let allowed = if i == 0 { cs_allowed } else { me_allowed };
            for state in states {
                let fmu = instance_in(kind, state);
                let expected = if allowed.split(' ').any(|s| s == state) {
                    *when_allowed
                } else {
                    error
                };
                let got = call(row, &fmu, kind);
                if got != expected {
                    wrong.push(format!(
                        "{name} in {state} ({interface}): {got:?}, expected {expected:?}; {}",
                        last_message(&fmu)
                    ));
                } else if expected == error && !last_message(&fmu).contains(name) {
                    wrong.push(format!(
                        "{name} in {state} ({interface}): the refusal is not logged under its \
                         name: {:?}",
                        last_message(&fmu)
                    ));
                }
                checked += 1;
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "{} of {checked} wrong:\n{}",
        wrong.len(),
        wrong.join("\n")
    );
    checked
}
