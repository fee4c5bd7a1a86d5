//! The FMI 3.0 functions of both models: every function in every state against the state
//! table of the standard (section 2.3, read with the masks of the Reference FMUs'
//! `fmi3Functions.c`), written out here independently of the FMU's code; the FMU-state
//! rules; the derivative functions against each other; and a random driver of the FMI 3.0
//! functions (as `fuzzing` drives the FMI 2.0 ones).
//!
//! The generic implementations of `wheelset_hunting::fmi3::api` are called directly: the
//! exported functions only forward to them (their C signatures are checked against the
//! standard's header by tests/python/test_fmi3.py), and so both models fit in one test.

use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::Mutex;

use wheelset_hunting::fmi2::fmu_state::serialize;
use wheelset_hunting::fmi2::instance::{Kind, Simulation, State};
use wheelset_hunting::fmi2::model::FmuModel;
use wheelset_hunting::fmi2::model_description::guid;
use wheelset_hunting::fmi2::types::fmi2Status;
use wheelset_hunting::fmi2::variables::{by_name, inputs, Causality};
use wheelset_hunting::fmi2::{frame, wheelset};
use wheelset_hunting::fmi3::api::*;
use wheelset_hunting::fmi3::model_description::TIME_REFERENCE;
use wheelset_hunting::fmi3::types::fmi3Status::*;
use wheelset_hunting::fmi3::types::*;

type Log = Mutex<Vec<(fmi3Status, String, String)>>;

unsafe extern "C" fn record(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    let log = &*(env as *const Log);
    let text = |s: *const c_char| CStr::from_ptr(s).to_string_lossy().into_owned();
    log.lock()
        .unwrap()
        .push((status, text(category), text(message)));
}

/// One FMI 3.0 instance of model `M` with its log.
struct Fmu<M: FmuModel> {
    c: fmi3Instance,
    log: Box<Log>,
    _model: std::marker::PhantomData<M>,
}

impl<M: FmuModel> Fmu<M> {
    fn instantiate(kind: Kind) -> Fmu<M> {
        Self::instantiate_with(kind, guid::<M>(), false).expect("instantiates")
    }

    fn instantiate_with(kind: Kind, token: &str, event_mode: bool) -> Result<Fmu<M>, String> {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let env = &*log as *const Log as *mut c_void;
        let name = CString::new("instance").unwrap();
        let token = CString::new(token).unwrap();
        let c = unsafe {
            match kind {
                Kind::CoSimulation => fmi3InstantiateCoSimulation::<M>(
                    name.as_ptr(),
                    token.as_ptr(),
                    std::ptr::null(),
                    false,
                    false,
                    event_mode,
                    false,
                    std::ptr::null(),
                    0,
                    env,
                    Some(record),
                    None,
                ),
                Kind::ModelExchange => fmi3InstantiateModelExchange::<M>(
                    name.as_ptr(),
                    token.as_ptr(),
                    std::ptr::null(),
                    false,
                    false,
                    env,
                    Some(record),
                ),
            }
        };
        if c.is_null() {
            return Err(log
                .lock()
                .unwrap()
                .last()
                .map(|m| m.2.clone())
                .unwrap_or_default());
        }
        Ok(Fmu {
            c,
            log,
            _model: std::marker::PhantomData,
        })
    }

    fn last_message(&self) -> String {
        self.log
            .lock()
            .unwrap()
            .last()
            .map(|m| m.2.clone())
            .unwrap_or_default()
    }

    fn init(&self) -> fmi3Status {
        unsafe { fmi3EnterInitializationMode::<M>(self.c, true, 1e-8, 0.0, false, 0.0) }
    }

    fn get(&self, vr: u32) -> (fmi3Status, f64) {
        let mut x = f64::NAN;
        let status = unsafe { fmi3GetFloat64::<M>(self.c, &vr, 1, &mut x, 1) };
        (status, x)
    }

    fn step(&self, t: f64, h: f64) -> fmi3Status {
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
        let status = unsafe {
            fmi3DoStep::<M>(
                self.c,
                t,
                h,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        if status == fmi3OK {
            assert!(!event && !terminate && !early);
            assert_eq!(last, t + h);
        }
        status
    }

    fn get_state(&self) -> fmi3FMUState {
        let mut s: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(unsafe { fmi3GetFMUState::<M>(self.c, &mut s) }, fmi3OK);
        s
    }

    fn serialize(&self, state: fmi3FMUState) -> Vec<u8> {
        let mut size = 0;
        unsafe {
            assert_eq!(
                fmi3SerializedFMUStateSize::<M>(self.c, state, &mut size),
                fmi3OK
            );
            let mut bytes = vec![0u8; size];
            assert_eq!(
                fmi3SerializeFMUState::<M>(self.c, state, bytes.as_mut_ptr(), size),
                fmi3OK
            );
            bytes
        }
    }

    fn free_state(&self, mut state: fmi3FMUState) {
        assert_eq!(unsafe { fmi3FreeFMUState::<M>(self.c, &mut state) }, fmi3OK);
        assert!(state.is_null());
    }

    /// Sets the instance to `sim` through a deserialized FMU state.
    fn restore(&self, sim: &Simulation<M>) {
        let bytes = serialize(sim);
        let mut state: fmi3FMUState = std::ptr::null_mut();
        unsafe {
            assert_eq!(
                fmi3DeserializeFMUState::<M>(self.c, bytes.as_ptr(), bytes.len(), &mut state),
                fmi3OK
            );
            assert_eq!(fmi3SetFMUState::<M>(self.c, state), fmi3OK);
        }
        self.free_state(state);
    }
}

impl<M: FmuModel> Drop for Fmu<M> {
    fn drop(&mut self) {
        unsafe { fmi3FreeInstance::<M>(self.c) }
    }
}

fn first_input<M: FmuModel>() -> u32 {
    inputs::<M>().next().unwrap().vr
}

fn first_output<M: FmuModel>() -> u32 {
    M::variables()
        .iter()
        .find(|v| v.causality == Causality::Output)
        .unwrap()
        .vr
}

fn first_derivative<M: FmuModel>() -> u32 {
    M::variables()
        .iter()
        .find(|v| v.derivative_of.is_some())
        .unwrap()
        .vr
}

const CS_STATES: [&str; 6] = ["I", "Init", "S", "D", "T", "E"];
const ME_STATES: [&str; 6] = ["I", "Init", "Ev", "Cont", "T", "E"];

/// A fresh instance of `kind` in the state `code`: Step Mode (`S`), step discarded (`D`),
/// Event Mode (`Ev`), Continuous-Time Mode (`Cont`), ...
fn instance_in<M: FmuModel>(kind: Kind, code: &str) -> Fmu<M> {
    let fmu = Fmu::<M>::instantiate(kind);
    let running = |fmu: &Fmu<M>| unsafe {
        assert_eq!(fmu.init(), fmi3OK);
        assert_eq!(fmi3ExitInitializationMode::<M>(fmu.c), fmi3OK);
    };
    // States reached only through a failure are restored from a state made for them.
    let restored = |fmu: &Fmu<M>, state: State| {
        let mut sim = Simulation::<M>::new(kind);
        sim.state = state;
        if state == State::StepFailed {
            sim.last_step_status = fmi2Status::fmi2Discard;
        }
        fmu.restore(&sim);
    };
    unsafe {
        match code {
            "I" => {}
            "Init" => assert_eq!(fmu.init(), fmi3OK),
            "S" | "Ev" => running(&fmu),
            "Cont" => {
                running(&fmu);
                assert_eq!(fmi3EnterContinuousTimeMode::<M>(fmu.c), fmi3OK);
            }
            "D" => restored(&fmu, State::StepFailed),
            "T" => {
                running(&fmu);
                assert_eq!(fmi3Terminate::<M>(fmu.c), fmi3OK);
            }
            "E" => restored(&fmu, State::Error),
            other => panic!("no state {other}"),
        }
    }
    fmu
}

type Call<M> = fn(&Fmu<M>) -> fmi3Status;

const ALL_CS: &str = "I Init S D T E";
const ALL_ME: &str = "I Init Ev Cont T E";
const NONE: &str = "";

/// (function, states where it may be called in CS, in ME, a call with valid arguments). An
/// allowed call returns fmi3OK, any other fmi3Error.
fn table<M: FmuModel>() -> Vec<(&'static str, &'static str, &'static str, Call<M>)> {
    let mut rows: Vec<(&'static str, &'static str, &'static str, Call<M>)> = vec![
        ("fmi3SetDebugLogging", ALL_CS, ALL_ME, |f| unsafe {
            fmi3SetDebugLogging::<M>(f.c, true, 0, std::ptr::null())
        }),
        ("fmi3EnterInitializationMode", "I", "I", |f| f.init()),
        ("fmi3ExitInitializationMode", "Init", "Init", |f| unsafe {
            fmi3ExitInitializationMode::<M>(f.c)
        }),
        // Co-Simulation without Event Mode (hasEventMode="false").
        ("fmi3EnterEventMode", NONE, "Cont", |f| unsafe {
            fmi3EnterEventMode::<M>(f.c)
        }),
        ("fmi3Terminate", "S D", "Ev Cont", |f| unsafe {
            fmi3Terminate::<M>(f.c)
        }),
        ("fmi3Reset", ALL_CS, ALL_ME, |f| unsafe {
            fmi3Reset::<M>(f.c)
        }),
        ("fmi3GetFloat64", ALL_CS, ALL_ME, |f| {
            f.get(first_output::<M>()).0
        }),
        ("fmi3SetFloat64", "I Init S", "I Init Ev Cont", |f| unsafe {
            let vr = first_input::<M>();
            fmi3SetFloat64::<M>(f.c, &vr, 1, &0.0, 1)
        }),
        ("fmi3GetInt32", ALL_CS, ALL_ME, |f| unsafe {
            fmi3GetInt32::<M>(f.c, std::ptr::null(), 0, std::ptr::null_mut(), 0)
        }),
        ("fmi3SetBoolean", "I Init S", "I Init Ev Cont", |f| unsafe {
            fmi3SetBoolean::<M>(f.c, std::ptr::null(), 0, std::ptr::null(), 0)
        }),
        ("fmi3GetClock", ALL_CS, ALL_ME, |f| unsafe {
            fmi3GetClock::<M>(f.c, std::ptr::null(), 0, std::ptr::null_mut())
        }),
        (
            "fmi3GetNumberOfVariableDependencies",
            ALL_CS,
            ALL_ME,
            |f| unsafe {
                let mut n = 0;
                fmi3GetNumberOfVariableDependencies::<M>(f.c, first_output::<M>(), &mut n)
            },
        ),
        ("fmi3GetFMUState", ALL_CS, ALL_ME, |f| unsafe {
            let mut s: fmi3FMUState = std::ptr::null_mut();
            let status = fmi3GetFMUState::<M>(f.c, &mut s);
            if !s.is_null() {
                fmi3FreeFMUState::<M>(f.c, &mut s);
            }
            status
        }),
        ("fmi3SetFMUState", ALL_CS, ALL_ME, |f| unsafe {
            let mut s = f.get_state();
            let status = fmi3SetFMUState::<M>(f.c, s);
            fmi3FreeFMUState::<M>(f.c, &mut s);
            status
        }),
        ("fmi3FreeFMUState", ALL_CS, ALL_ME, |f| unsafe {
            let mut s = f.get_state();
            fmi3FreeFMUState::<M>(f.c, &mut s)
        }),
        ("fmi3SerializedFMUStateSize", ALL_CS, ALL_ME, |f| unsafe {
            let mut s = f.get_state();
            let mut size = 0;
            let status = fmi3SerializedFMUStateSize::<M>(f.c, s, &mut size);
            fmi3FreeFMUState::<M>(f.c, &mut s);
            status
        }),
        ("fmi3DeserializeFMUState", ALL_CS, ALL_ME, |f| unsafe {
            let mut s = f.get_state();
            let bytes = f.serialize(s);
            let mut copy: fmi3FMUState = std::ptr::null_mut();
            let status = fmi3DeserializeFMUState::<M>(f.c, bytes.as_ptr(), bytes.len(), &mut copy);
            fmi3FreeFMUState::<M>(f.c, &mut s);
            fmi3FreeFMUState::<M>(f.c, &mut copy);
            status
        }),
        (
            "fmi3GetDirectionalDerivative",
            "Init S D T E",
            "Init Ev Cont T E",
            |f| unsafe {
                let (unknown, known) = (first_derivative::<M>(), first_input::<M>());
                let mut out = 0.0;
                fmi3GetDirectionalDerivative::<M>(f.c, &unknown, 1, &known, 1, &1.0, 1, &mut out, 1)
            },
        ),
        (
            "fmi3GetAdjointDerivative",
            "Init S D T E",
            "Init Ev Cont T E",
            |f| unsafe {
                let (unknown, known) = (first_derivative::<M>(), first_input::<M>());
                let mut out = 0.0;
                fmi3GetAdjointDerivative::<M>(f.c, &unknown, 1, &known, 1, &1.0, 1, &mut out, 1)
            },
        ),
        // No structural parameters, no clocks' partitions, no discrete states to evaluate.
        ("fmi3EnterConfigurationMode", NONE, NONE, |f| unsafe {
            fmi3EnterConfigurationMode::<M>(f.c)
        }),
        ("fmi3ExitConfigurationMode", NONE, NONE, |f| unsafe {
            fmi3ExitConfigurationMode::<M>(f.c)
        }),
        ("fmi3GetIntervalDecimal", ALL_CS, ALL_ME, |f| unsafe {
            fmi3GetIntervalDecimal::<M>(
                f.c,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
                std::ptr::null_mut(),
            )
        }),
        ("fmi3EvaluateDiscreteStates", NONE, NONE, |f| unsafe {
            fmi3EvaluateDiscreteStates::<M>(f.c)
        }),
        ("fmi3UpdateDiscreteStates", NONE, "Ev", |f| unsafe {
            let mut flags = [true; 5];
            let mut next = f64::NAN;
            let [a, b, c, d, e] = &mut flags;
            let status = fmi3UpdateDiscreteStates::<M>(f.c, a, b, c, d, e, &mut next);
            if status == fmi3OK {
                assert_eq!(flags, [false; 5]);
            }
            status
        }),
        ("fmi3EnterContinuousTimeMode", NONE, "Ev", |f| unsafe {
            fmi3EnterContinuousTimeMode::<M>(f.c)
        }),
        ("fmi3CompletedIntegratorStep", NONE, "Cont", |f| unsafe {
            let (mut event, mut terminate) = (true, true);
            fmi3CompletedIntegratorStep::<M>(f.c, true, &mut event, &mut terminate)
        }),
        ("fmi3SetTime", NONE, "Ev Cont", |f| unsafe {
            fmi3SetTime::<M>(f.c, 0.0)
        }),
        ("fmi3SetContinuousStates", NONE, "Cont", |f| unsafe {
            let x = vec![0.0; M::nominals().len()];
            fmi3SetContinuousStates::<M>(f.c, x.as_ptr(), x.len())
        }),
        (
            "fmi3GetContinuousStateDerivatives",
            NONE,
            "Init Ev Cont T E",
            |f| unsafe {
                let mut x = vec![0.0; M::nominals().len()];
                fmi3GetContinuousStateDerivatives::<M>(f.c, x.as_mut_ptr(), x.len())
            },
        ),
        (
            "fmi3GetEventIndicators",
            NONE,
            "Init Ev Cont T E",
            |f| unsafe {
                let mut z = vec![0.0; M::EVENT_INDICATORS];
                fmi3GetEventIndicators::<M>(f.c, z.as_mut_ptr(), z.len())
            },
        ),
        (
            "fmi3GetContinuousStates",
            NONE,
            "Init Ev Cont T E",
            |f| unsafe {
                let mut x = vec![0.0; M::nominals().len()];
                fmi3GetContinuousStates::<M>(f.c, x.as_mut_ptr(), x.len())
            },
        ),
        (
            "fmi3GetNominalsOfContinuousStates",
            NONE,
            "Init Ev Cont T E",
            |f| unsafe {
                let mut x = vec![0.0; M::nominals().len()];
                fmi3GetNominalsOfContinuousStates::<M>(f.c, x.as_mut_ptr(), x.len())
            },
        ),
        (
            "fmi3GetNumberOfEventIndicators",
            ALL_CS,
            ALL_ME,
            |f| unsafe {
                let mut n = usize::MAX;
                let status = fmi3GetNumberOfEventIndicators::<M>(f.c, &mut n);
                assert_eq!(n, M::EVENT_INDICATORS);
                status
            },
        ),
        (
            "fmi3GetNumberOfContinuousStates",
            ALL_CS,
            ALL_ME,
            |f| unsafe {
                let mut n = usize::MAX;
                let status = fmi3GetNumberOfContinuousStates::<M>(f.c, &mut n);
                assert_eq!(n, M::nominals().len());
                status
            },
        ),
        ("fmi3EnterStepMode", NONE, NONE, |f| unsafe {
            fmi3EnterStepMode::<M>(f.c)
        }),
        ("fmi3GetOutputDerivatives", "S D T E", NONE, |f| unsafe {
            let vr = first_output::<M>();
            let mut out = 0.0;
            fmi3GetOutputDerivatives::<M>(f.c, &vr, 1, &1, &mut out, 1)
        }),
        ("fmi3DoStep", "S", NONE, |f| f.step(0.0, 1e-3)),
        ("fmi3ActivateModelPartition", NONE, NONE, |f| unsafe {
            fmi3ActivateModelPartition::<M>(f.c, 0, 0.0)
        }),
    ];
    rows.push(("fmi3SerializeFMUState", ALL_CS, ALL_ME, |f| unsafe {
        let mut s = f.get_state();
        let mut buffer = vec![0u8; 1 << 16];
        let status = fmi3SerializeFMUState::<M>(f.c, s, buffer.as_mut_ptr(), buffer.len());
        fmi3FreeFMUState::<M>(f.c, &mut s);
        status
    }));
    rows
}

fn every_function_in_every_state<M: FmuModel>() {
    let mut wrong = vec![];
    let mut checked = 0;
    for (kind, states) in [
        (Kind::CoSimulation, CS_STATES),
        (Kind::ModelExchange, ME_STATES),
    ] {
        for (name, cs, me, call) in table::<M>() {
            let allowed = if kind == Kind::CoSimulation { cs } else { me };
            for state in states {
                let fmu = instance_in::<M>(kind, state);
                let expected = if allowed.split(' ').any(|s| s == state) {
                    fmi3OK
                } else {
                    fmi3Error
                };
                let got = call(&fmu);
                if got != expected {
                    wrong.push(format!(
                        "{name} in {state} ({kind:?}): {got:?}, expected {expected:?}; {}",
                        fmu.last_message()
                    ));
                } else if expected == fmi3Error && !fmu.last_message().contains(name) {
                    wrong.push(format!(
                        "{name} in {state} ({kind:?}): the refusal is not logged under its \
                         name: {:?}",
                        fmu.last_message()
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
    // Every function that takes an instance, in every state of both interfaces.
    assert_eq!(table::<M>().len(), 39);
    assert_eq!(checked, 2 * 6 * 39);
}

#[test]
fn every_fmi3_function_in_every_state_returns_what_the_standard_demands() {
    every_function_in_every_state::<wheelset::Values>();
    every_function_in_every_state::<frame::Values>();
    every_function_in_every_state::<wheelset_hunting::fmi2::bogie::Values>();
}

#[test]
fn instances_of_one_standard_refuse_the_other_standards_functions() {
    use wheelset_hunting::fmi2::api as fmi2;
    let fmu = instance_in::<wheelset::Values>(Kind::CoSimulation, "S");
    // The FMI 2.0 functions see a live component of another standard: refused and logged.
    let status = unsafe { fmi2::fmi2Terminate::<wheelset::Values>(fmu.c) };
    assert_eq!(status, fmi2Status::fmi2Error);
    assert!(
        fmu.last_message().contains("Fmi3"),
        "{}",
        fmu.last_message()
    );
    // fmi2FreeInstance ignores it: it is still live for the FMI 3.0 functions.
    unsafe { fmi2::fmi2FreeInstance::<wheelset::Values>(fmu.c) };
    assert_eq!(fmu.step(0.0, 1e-3), fmi3OK);
}

#[test]
fn instantiation_checks_its_token_and_refuses_event_mode() {
    type W = wheelset::Values;
    let message = Fmu::<W>::instantiate_with(Kind::CoSimulation, "{not-ours}", false)
        .err()
        .expect("refused");
    assert!(
        message.contains("instantiationToken {not-ours} does not match"),
        "{message}"
    );
    let message = Fmu::<W>::instantiate_with(Kind::CoSimulation, guid::<W>(), true)
        .err()
        .expect("refused");
    assert!(message.contains("hasEventMode"), "{message}");
    // The frame's token is not the wheelset's.
    assert!(
        Fmu::<frame::Values>::instantiate_with(Kind::CoSimulation, guid::<W>(), false).is_err()
    );
}

#[test]
fn time_is_the_independent_variable() {
    type W = wheelset::Values;
    let fmu = instance_in::<W>(Kind::CoSimulation, "S");
    assert_eq!(fmu.get(TIME_REFERENCE), (fmi3OK, 0.0));
    assert_eq!(fmu.step(0.0, 0.25), fmi3OK);
    assert_eq!(fmu.get(TIME_REFERENCE), (fmi3OK, 0.25));
    let status = unsafe { fmi3SetFloat64::<W>(fmu.c, &TIME_REFERENCE, 1, &1.0, 1) };
    assert_eq!(status, fmi3Error);
    assert!(fmu.last_message().contains("independent"));
    // Values and references must have the same length: all variables are scalars.
    let vr = [by_name::<W>("y").unwrap().vr; 2];
    let mut out = [0.0; 3];
    let status = unsafe { fmi3GetFloat64::<W>(fmu.c, vr.as_ptr(), 2, out.as_mut_ptr(), 3) };
    assert_eq!(status, fmi3Error);
    assert!(
        fmu.last_message().contains("nValues = 3"),
        "{}",
        fmu.last_message()
    );
}

/// `creep_law` is an Int32 in FMI 3.0: fmi3Get/SetInt32 reach it, the Float64 functions
/// refuse it, and the Int32 functions refuse the Float64 variables.
#[test]
fn creep_law_is_an_int32() {
    type W = wheelset::Values;
    let fmu = instance_in::<W>(Kind::CoSimulation, "Init");
    let law = by_name::<W>("creep_law").unwrap().vr;
    let mut n = -1;
    unsafe {
        assert_eq!(fmi3GetInt32::<W>(fmu.c, &law, 1, &mut n, 1), fmi3OK);
        assert_eq!(n, 0);
        assert_eq!(fmi3SetInt32::<W>(fmu.c, &law, 1, &1, 1), fmi3OK);
        assert_eq!(fmi3GetInt32::<W>(fmu.c, &law, 1, &mut n, 1), fmi3OK);
        assert_eq!(n, 1);
        assert_eq!(fmi3SetInt32::<W>(fmu.c, &law, 1, &5, 1), fmi3Error);
        assert_eq!(fmi3SetInt32::<W>(fmu.c, &law, 1, &0, 2), fmi3Error);
        assert!(fmu.last_message().contains("nValues = 2"));
        assert_eq!(fmu.get(law).0, fmi3Error);
        assert!(
            fmu.last_message()
                .contains("creep_law is an Int32 variable, not Float64"),
            "{}",
            fmu.last_message()
        );
        let y = by_name::<W>("y").unwrap().vr;
        assert_eq!(fmi3GetInt32::<W>(fmu.c, &y, 1, &mut n, 1), fmi3Error);
        assert!(fmu
            .last_message()
            .contains("y is a Float64 variable, not Int32"));
        assert_eq!(
            fmi3GetInt32::<W>(fmu.c, &TIME_REFERENCE, 1, &mut n, 1),
            fmi3Error
        );
    }
}

/// The adjoint derivatives are the transposed directional ones, and both are the Jacobian
/// of the model, checked by finite differences of the outputs in the inputs.
#[test]
fn adjoint_derivatives_are_the_transposed_directional_ones() {
    type W = wheelset::Values;
    let fmu = instance_in::<W>(Kind::CoSimulation, "S");
    let inputs: Vec<u32> = ["frame_y", "frame_yd", "frame_psi", "frame_psid", "track_y"]
        .iter()
        .map(|n| by_name::<W>(n).unwrap().vr)
        .collect();
    let knowns: Vec<u32> = ["y", "yd", "psi", "psid"]
        .iter()
        .map(|n| by_name::<W>(n).unwrap().vr)
        .chain(inputs.iter().copied())
        .collect();
    let unknowns: Vec<u32> = [
        "Fy",
        "Fx",
        "frame_force_y",
        "frame_moment_z",
        "der(yd)",
        "der(psid)",
    ]
    .iter()
    .map(|n| by_name::<W>(n).unwrap().vr)
    .collect();
    // Away from the centre, where eq. (4) is smooth.
    for (name, value) in [("frame_y", 1e-3), ("frame_psi", -2e-4), ("frame_yd", 0.01)] {
        let vr = by_name::<W>(name).unwrap().vr;
        assert_eq!(
            unsafe { fmi3SetFloat64::<W>(fmu.c, &vr, 1, &value, 1) },
            fmi3OK
        );
    }
    let (nu, nk) = (unknowns.len(), knowns.len());
    let mut by_columns = vec![vec![0.0; nk]; nu];
    for k in 0..nk {
        let mut seed = vec![0.0; nk];
        seed[k] = 1.0;
        let mut column = vec![0.0; nu];
        let status = unsafe {
            fmi3GetDirectionalDerivative::<W>(
                fmu.c,
                unknowns.as_ptr(),
                nu,
                knowns.as_ptr(),
                nk,
                seed.as_ptr(),
                nk,
                column.as_mut_ptr(),
                nu,
            )
        };
        assert_eq!(status, fmi3OK);
        for u in 0..nu {
            by_columns[u][k] = column[u];
        }
    }
    for (u, row_of_j) in by_columns.iter().enumerate() {
        let mut seed = vec![0.0; nu];
        seed[u] = 1.0;
        let mut row = vec![0.0; nk];
        let status = unsafe {
            fmi3GetAdjointDerivative::<W>(
                fmu.c,
                unknowns.as_ptr(),
                nu,
                knowns.as_ptr(),
                nk,
                seed.as_ptr(),
                nu,
                row.as_mut_ptr(),
                nk,
            )
        };
        assert_eq!(status, fmi3OK);
        assert_eq!(&row, row_of_j, "row {u}");
    }
    // Mismatched lengths are refused: the adjoint seed has one value per unknown.
    let mut out = vec![0.0; nk];
    let status = unsafe {
        fmi3GetAdjointDerivative::<W>(
            fmu.c,
            unknowns.as_ptr(),
            nu,
            knowns.as_ptr(),
            nk,
            out.as_ptr(),
            nk,
            out.as_mut_ptr(),
            nk,
        )
    };
    assert_eq!(status, fmi3Error);
    // Against central differences in the inputs (outputs depend on them directly).
    let read = |fmu: &Fmu<W>| -> Vec<f64> { unknowns.iter().map(|&vr| fmu.get(vr).1).collect() };
    for (k, &vr) in knowns.iter().enumerate().skip(4) {
        let x = fmu.get(vr).1;
        let h = 1e-7;
        let set = |value: f64| unsafe { fmi3SetFloat64::<W>(fmu.c, &vr, 1, &value, 1) };
        assert_eq!(set(x + h), fmi3OK);
        let up = read(&fmu);
        assert_eq!(set(x - h), fmi3OK);
        let down = read(&fmu);
        assert_eq!(set(x), fmi3OK);
        for u in 0..nu {
            let fd = (up[u] - down[u]) / (2.0 * h);
            let exact = by_columns[u][k];
            assert!(
                // The truncation error of the differences, where eq. (4) curves.
                (fd - exact).abs() <= 1e-4 * exact.abs().max(1.0),
                "d unknown {u} / d known {k}: {fd} by differences, {exact} analytical"
            );
        }
    }
}

/// `fmi3GetVariableDependencies` gives the run-time dependencies of `ModelStructure`.
#[test]
fn variable_dependencies_are_those_of_the_model_structure() {
    type W = wheelset::Values;
    let fmu = instance_in::<W>(Kind::CoSimulation, "S");
    let xml = wheelset_hunting::fmi3::model_description::model_description::<W>();
    let fy = by_name::<W>("Fy").unwrap().vr;
    let mut n = 0;
    assert_eq!(
        unsafe { fmi3GetNumberOfVariableDependencies::<W>(fmu.c, fy, &mut n) },
        fmi3OK
    );
    let (mut dependent, mut independents, mut elements, mut kinds) =
        (vec![9; n], vec![0u32; n], vec![9; n], vec![0; n]);
    let status = unsafe {
        fmi3GetVariableDependencies::<W>(
            fmu.c,
            fy,
            dependent.as_mut_ptr(),
            independents.as_mut_ptr(),
            elements.as_mut_ptr(),
            kinds.as_mut_ptr(),
            n,
        )
    };
    assert_eq!(status, fmi3OK);
    let listed = independents
        .iter()
        .map(u32::to_string)
        .collect::<Vec<_>>()
        .join(" ");
    assert!(
        xml.contains(&format!(
            "<Output valueReference=\"{fy}\" dependencies=\"{listed}\""
        )),
        "{listed}"
    );
    assert_eq!(dependent, vec![0; n]);
    assert_eq!(kinds, vec![fmi3Dependent; n]);
    // A parameter has no run-time dependencies to ask for.
    let m0 = by_name::<W>("m0").unwrap().vr;
    assert_eq!(
        unsafe { fmi3GetNumberOfVariableDependencies::<W>(fmu.c, m0, &mut n) },
        fmi3Error
    );
}

/// A seeded random driver of the FMI 3.0 functions, in the way `fuzzing` drives the FMI 2.0
/// ones: random calls with random arguments on instances of both interfaces; nothing may
/// panic (the guard would log "internal error") and a clean run must work afterwards.
#[test]
fn random_fmi3_call_sequences_never_panic() {
    type W = wheelset::Values;
    let calls: usize = std::env::var("FUZZ_CALLS")
        .ok()
        .and_then(|n| n.parse().ok())
        .unwrap_or(20_000);
    let mut seed: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut next = move || {
        seed ^= seed >> 12;
        seed ^= seed << 25;
        seed ^= seed >> 27;
        seed.wrapping_mul(0x2545_f491_4f6c_dd1d)
    };
    let numbers = [
        0.0,
        -1.0,
        1e-3,
        0.5,
        83.3,
        f64::NAN,
        f64::INFINITY,
        -1e300,
        5e-324,
    ];
    let vrs: Vec<u32> = W::variables()
        .iter()
        .map(|v| v.vr)
        .chain([TIME_REFERENCE, 12345, u32::MAX])
        .collect();
    let table = table::<W>();
    for round in 0..calls / 200 {
        let kind = if round % 2 == 0 {
            Kind::CoSimulation
        } else {
            Kind::ModelExchange
        };
        let fmu = Fmu::<W>::instantiate(kind);
        let mut t = 0.0;
        for _ in 0..200 {
            let r = next();
            let pick = |k: u64| (r >> (8 * k)) as usize;
            let vr = vrs[pick(1) % vrs.len()];
            let x = numbers[pick(2) % numbers.len()];
            unsafe {
                match r % 8 {
                    0 => {
                        (table[pick(3) % table.len()].3)(&fmu);
                    }
                    1 => {
                        fmi3SetFloat64::<W>(fmu.c, &vr, 1, &x, 1);
                    }
                    2 => {
                        fmu.get(vr);
                    }
                    3 => {
                        let h = [1e-3, 0.1, x][pick(3) % 3];
                        if fmu.step(t, h) == fmi3OK {
                            t += h;
                        }
                    }
                    4 => {
                        fmi3EnterInitializationMode::<W>(fmu.c, pick(3) % 2 == 0, x, 0.0, false, x);
                    }
                    5 => {
                        let n = pick(3) % 4;
                        let values = vec![x; n];
                        fmi3SetContinuousStates::<W>(fmu.c, values.as_ptr(), n);
                    }
                    6 => {
                        // Damaged serialized states.
                        let mut s: fmi3FMUState = std::ptr::null_mut();
                        if fmi3GetFMUState::<W>(fmu.c, &mut s) == fmi3OK {
                            let mut bytes = fmu.serialize(s);
                            let i = pick(3) % bytes.len();
                            bytes[i] ^= 1 << (pick(4) % 8);
                            let mut copy = s;
                            fmi3DeserializeFMUState::<W>(
                                fmu.c,
                                bytes.as_ptr(),
                                bytes.len(),
                                &mut copy,
                            );
                            fmi3SetFMUState::<W>(fmu.c, s);
                            fmi3FreeFMUState::<W>(fmu.c, &mut s);
                        }
                    }
                    _ => {
                        fmi3Reset::<W>(fmu.c);
                        t = 0.0;
                    }
                }
            }
        }
        let log = fmu.log.lock().unwrap();
        assert!(
            log.iter().all(|(_, _, m)| !m.contains("internal error")),
            "a call panicked"
        );
    }
    // A clean run after all that.
    let fmu = instance_in::<W>(Kind::CoSimulation, "S");
    for k in 0..100 {
        assert_eq!(fmu.step(k as f64 * 1e-3, 1e-3), fmi3OK);
    }
}
