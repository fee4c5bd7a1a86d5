//! An FMI 3.0 instance of any model for the tests (`Fmu<M>`), over the generic functions of
//! `wheelset_hunting::fmi3::api`, with its log; and instances put into each state of the
//! state machine, and the table of the FMI 3.0 calls with where the standard allows each
//! (checked by `state_tables::fmi3`, called at random by `fuzzing::fmi3`).
#![allow(dead_code)]

use std::ffi::{c_void, CString};
use std::sync::Mutex;

use wheelset_hunting::fmi::base::{Kind, State};
use wheelset_hunting::fmi::fmu_state::serialize;
use wheelset_hunting::fmi::model::FmuModel;
use wheelset_hunting::fmi::simulation::Simulation;

use wheelset_hunting::fmi::model::{inputs, Causality};
use wheelset_hunting::fmi3::api::*;
use wheelset_hunting::fmi3::types::fmi3Status::*;
use wheelset_hunting::fmi3::types::*;

use super::log::{push, text_of};

pub type Log = super::log::Log<fmi3Status>;

unsafe extern "C" fn record(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    push(env, status, text_of(category), text_of(message));
}

/// fmi3GetDirectionalDerivative and fmi3GetAdjointDerivative: (instance, unknowns, knowns,
/// seed, sensitivity), each array with its length.
pub type JacobianProduct = unsafe extern "C" fn(
    fmi3Instance,
    *const fmi3ValueReference,
    usize,
    *const fmi3ValueReference,
    usize,
    *const fmi3Float64,
    usize,
    *mut fmi3Float64,
    usize,
) -> fmi3Status;

/// A function that fills an array of Float64 of the length given.
pub type Fill = unsafe extern "C" fn(fmi3Instance, *mut fmi3Float64, usize) -> fmi3Status;

/// A function that gives a number.
pub type Count = unsafe extern "C" fn(fmi3Instance, *mut usize) -> fmi3Status;

/// One FMI 3.0 instance of model `M` with its log.
pub struct Fmu<M: FmuModel> {
    pub c: fmi3Instance,
    pub log: Box<Log>,
    _model: std::marker::PhantomData<M>,
}

impl<M: FmuModel> Fmu<M> {
    pub fn instantiate(kind: Kind) -> Fmu<M> {
        Self::instantiate_with(
            kind,
            <M as wheelset_hunting::fmi::model::FmuModel>::guid(),
            false,
        )
        .expect("instantiates")
    }

    pub fn instantiate_with(kind: Kind, token: &str, event_mode: bool) -> Result<Fmu<M>, String> {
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

    pub fn last_message(&self) -> String {
        self.log
            .lock()
            .unwrap()
            .last()
            .map(|m| m.2.clone())
            .unwrap_or_default()
    }

    pub fn init(&self) -> fmi3Status {
        unsafe { fmi3EnterInitializationMode::<M>(self.c, true, 1e-8, 0.0, false, 0.0) }
    }

    pub fn get(&self, vr: u32) -> (fmi3Status, f64) {
        let mut x = f64::NAN;
        let status = unsafe { fmi3GetFloat64::<M>(self.c, &vr, 1, &mut x, 1) };
        (status, x)
    }

    pub fn step(&self, t: f64, h: f64) -> fmi3Status {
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

    /// `product`, fmi3GetDirectionalDerivative or fmi3GetAdjointDerivative, of the `unknowns`
    /// in the `knowns` with `seed` into `out`, each passed with its own length.
    pub fn jacobian_product(
        &self,
        product: JacobianProduct,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> fmi3Status {
        unsafe {
            product(
                self.c,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                seed.len(),
                out.as_mut_ptr(),
                out.len(),
            )
        }
    }

    /// `get`, a function that fills an array of Float64 (the continuous states, their
    /// derivatives or nominals, the event indicators), into an array of `n`.
    pub fn fill(&self, get: Fill, n: usize) -> fmi3Status {
        let mut values = vec![0.0; n];
        unsafe { get(self.c, values.as_mut_ptr(), values.len()) }
    }

    /// `get`, fmi3GetNumberOfContinuousStates or fmi3GetNumberOfEventIndicators, which must
    /// give `n`.
    pub fn count(&self, get: Count, n: usize) -> fmi3Status {
        let mut got = usize::MAX;
        let status = unsafe { get(self.c, &mut got) };
        assert_eq!(got, n);
        status
    }

    pub fn get_state(&self) -> fmi3FMUState {
        let mut s: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(unsafe { fmi3GetFMUState::<M>(self.c, &mut s) }, fmi3OK);
        s
    }

    pub fn serialize(&self, state: fmi3FMUState) -> Vec<u8> {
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

    pub fn free_state(&self, mut state: fmi3FMUState) {
        assert_eq!(unsafe { fmi3FreeFMUState::<M>(self.c, &mut state) }, fmi3OK);
        assert!(state.is_null());
    }

    /// Sets the instance to `sim` through a deserialized FMU state.
    pub fn restore(&self, sim: &Simulation<M>) {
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

pub fn first_input<M: FmuModel>() -> u32 {
    inputs::<M>().next().unwrap().vr
}

pub fn first_output<M: FmuModel>() -> u32 {
    M::variables()
        .iter()
        .find(|v| v.causality == Causality::Output)
        .unwrap()
        .vr
}

pub fn first_derivative<M: FmuModel>() -> u32 {
    M::variables()
        .iter()
        .find(|v| v.derivative_of.is_some())
        .unwrap()
        .vr
}

pub const CS_STATES: [&str; 6] = ["I", "Init", "S", "D", "T", "E"];
pub const ME_STATES: [&str; 6] = ["I", "Init", "Ev", "Cont", "T", "E"];

/// A fresh instance of `kind` in the state `code`: Step Mode (`S`), step discarded (`D`),
/// Event Mode (`Ev`), Continuous-Time Mode (`Cont`), ...
pub fn instance_in<M: FmuModel>(kind: Kind, code: &str) -> Fmu<M> {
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
            sim.last_step_status = wheelset_hunting::fmi::base::Status::Discard;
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

pub type Call<M> = fn(&Fmu<M>) -> fmi3Status;

pub const ALL_CS: &str = "I Init S D T E";
pub const ALL_ME: &str = "I Init Ev Cont T E";
pub const NONE: &str = "";

/// (function, states where it may be called in CS, in ME, a call with valid arguments). An
/// allowed call returns fmi3OK, any other fmi3Error.
pub fn table<M: FmuModel>() -> Vec<(&'static str, &'static str, &'static str, Call<M>)> {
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
            |f| {
                let (unknown, known) = (first_derivative::<M>(), first_input::<M>());
                f.jacobian_product(
                    fmi3GetDirectionalDerivative::<M>,
                    &[unknown],
                    &[known],
                    &[1.0],
                    &mut [0.0],
                )
            },
        ),
        (
            "fmi3GetAdjointDerivative",
            "Init S D T E",
            "Init Ev Cont T E",
            |f| {
                let (unknown, known) = (first_derivative::<M>(), first_input::<M>());
                f.jacobian_product(
                    fmi3GetAdjointDerivative::<M>,
                    &[unknown],
                    &[known],
                    &[1.0],
                    &mut [0.0],
                )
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
            |f| f.fill(fmi3GetContinuousStateDerivatives::<M>, M::nominals().len()),
        ),
        ("fmi3GetEventIndicators", NONE, "Init Ev Cont T E", |f| {
            f.fill(fmi3GetEventIndicators::<M>, M::EVENT_INDICATORS)
        }),
        ("fmi3GetContinuousStates", NONE, "Init Ev Cont T E", |f| {
            f.fill(fmi3GetContinuousStates::<M>, M::nominals().len())
        }),
        (
            "fmi3GetNominalsOfContinuousStates",
            NONE,
            "Init Ev Cont T E",
            |f| f.fill(fmi3GetNominalsOfContinuousStates::<M>, M::nominals().len()),
        ),
        ("fmi3GetNumberOfEventIndicators", ALL_CS, ALL_ME, |f| {
            f.count(fmi3GetNumberOfEventIndicators::<M>, M::EVENT_INDICATORS)
        }),
        ("fmi3GetNumberOfContinuousStates", ALL_CS, ALL_ME, |f| {
            f.count(fmi3GetNumberOfContinuousStates::<M>, M::nominals().len())
        }),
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
