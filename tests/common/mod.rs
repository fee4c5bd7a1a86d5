//! A small safe master over the exported C functions, for the Rust tests: it calls the FMU
//! exactly as a C master would (through the `extern "C"` entry points) and keeps the log.
//! The model is the `Model` type of the test crate that declares `mod common`: its entry
//! points are compiled into that test binary from the same source as its shared library.
#![allow(dead_code)]

use std::ffi::{c_char, CStr, CString};
use std::sync::Mutex;

pub mod fmi3;
mod log;
#[allow(unused_imports)]
pub use log::{as_variadic, recording_callbacks, Log};

use wheelset_hunting::fmi::model as variables;
use wheelset_hunting::fmi::model::FmuModel;
use wheelset_hunting::fmi2::types::*;

use crate::Model;

// The exported functions of the model's FMU, as its shared library exports them.
wheelset_hunting::export_fmi2!(crate::Model);
use fmi2::*;

/// The value of attribute `name` in the text of one XML element (`name="value"`), as the
/// tests read the generated descriptions.
pub fn xml_attribute<'a>(element: &'a str, name: &str) -> Option<&'a str> {
    let from = element.find(&format!(" {name}=\""))? + name.len() + 3;
    let to = element[from..].find('"')? + from;
    Some(&element[from..to])
}

/// The model's GUID.
pub fn guid() -> &'static str {
    Model::guid()
}

/// The contact options beyond the paper, all on: saturated creep on a low-adhesion rail
/// (mu = 0.03, so that hunting reaches the friction limit) and a flange close enough (2 mm)
/// that an undamped wheelset hunts onto it.
pub const CONTACT_OPTIONS: [(&str, f64); 4] = [
    ("creep_law", 1.0),
    ("mu", 0.03),
    ("flange_stiffness", 1.823e7),
    ("flange_clearance", 2e-3),
];

/// fmi2Instantiate of the model as `kind`, named `name`, with `guid` and `callbacks`, no
/// resource location and not visible, logging on or off: the instance or null.
pub fn instantiate_c(
    name: &CStr,
    kind: fmi2Type,
    guid: &str,
    callbacks: &fmi2CallbackFunctions,
    logging_on: bool,
) -> fmi2Component {
    let guid = CString::new(guid).unwrap();
    unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            kind,
            guid.as_ptr(),
            std::ptr::null(),
            callbacks,
            fmi2False,
            logging_on as fmi2Boolean,
        )
    }
}

pub struct Fmu {
    pub c: fmi2Component,
    pub log: Box<Log>,
}

pub fn vr(name: &str) -> u32 {
    variables::by_name::<Model>(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

impl Fmu {
    /// Instantiates a Co-Simulation instance with logging on or off.
    pub fn instantiate(logging_on: bool) -> Fmu {
        Fmu::instantiate_as(fmi2CoSimulation, logging_on)
    }

    /// Instantiates for `kind` (`fmi2CoSimulation` or `fmi2ModelExchange`).
    pub fn instantiate_as(kind: fmi2Type, logging_on: bool) -> Fmu {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let callbacks = recording_callbacks(&log);
        let name = CString::new(Model::INFO.identifier).unwrap();
        let c = instantiate_c(&name, kind, guid(), &callbacks, logging_on);
        assert!(
            !c.is_null(),
            "instantiation failed: {:?}",
            log.lock().unwrap()
        );
        Fmu { c, log }
    }

    /// Instantiated, set up with `tolerance` from 0 to `stop`, start values set, initialized.
    pub fn started(tolerance: f64, stop: f64, start_values: &[(&str, f64)]) -> Fmu {
        let fmu = Fmu::instantiate(false);
        assert_eq!(fmu.setup(tolerance, stop), fmi2Status::fmi2OK);
        for (name, value) in start_values {
            assert_eq!(
                fmu.set(name, *value),
                fmi2Status::fmi2OK,
                "{name} = {value}"
            );
        }
        unsafe {
            assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2Status::fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(fmu.c), fmi2Status::fmi2OK);
        }
        fmu
    }

    pub fn setup(&self, tolerance: f64, stop: f64) -> fmi2Status {
        unsafe { fmi2SetupExperiment(self.c, fmi2True, tolerance, 0.0, fmi2True, stop) }
    }

    /// Sets a Real, or an Integer (`creep_law`) through fmi2SetInteger.
    pub fn set(&self, name: &str, value: f64) -> fmi2Status {
        unsafe {
            match variables::by_name::<Model>(name).map(|v| v.value_type) {
                Some(variables::ValueType::Integer) => {
                    fmi2SetInteger(self.c, &vr(name), 1, &(value as i32))
                }
                _ => fmi2SetReal(self.c, &vr(name), 1, &value),
            }
        }
    }

    pub fn get(&self, name: &str) -> f64 {
        let mut value = f64::NAN;
        let status = unsafe { fmi2GetReal(self.c, &vr(name), 1, &mut value) };
        assert_eq!(status, fmi2Status::fmi2OK, "get {name}");
        value
    }

    pub fn get_many(&self, names: &[&str]) -> Vec<f64> {
        let refs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
        let mut values = vec![f64::NAN; refs.len()];
        let status = unsafe { fmi2GetReal(self.c, refs.as_ptr(), refs.len(), values.as_mut_ptr()) };
        assert_eq!(status, fmi2Status::fmi2OK);
        values
    }

    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, fmi2True) }
    }

    /// Steps from 0 to `n*h`, calling `sample(t, fmu)` at t = 0 and after every step.
    pub fn run(&self, h: f64, n: usize, mut sample: impl FnMut(f64, &Fmu)) {
        sample(0.0, self);
        for i in 0..n {
            let t = i as f64 * h;
            assert_eq!(self.step(t, h), fmi2Status::fmi2OK, "step at t = {t}");
            sample((i + 1) as f64 * h, self);
        }
    }

    /// Takes an FMU state.
    pub fn get_state(&self) -> fmi2FMUstate {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            unsafe { fmi2GetFMUstate(self.c, &mut state) },
            fmi2Status::fmi2OK
        );
        state
    }

    /// The serialized bytes of an FMU state.
    pub fn serialize(&self, state: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0;
        unsafe {
            assert_eq!(
                fmi2SerializedFMUstateSize(self.c, state, &mut size),
                fmi2Status::fmi2OK
            );
            let mut bytes = vec![0u8; size];
            let status =
                fmi2SerializeFMUstate(self.c, state, bytes.as_mut_ptr() as *mut c_char, size);
            assert_eq!(status, fmi2Status::fmi2OK);
            bytes
        }
    }

    /// Deserializes bytes into a new FMU state (null on failure) and the status.
    pub fn deserialize(&self, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        let status = self.deserialize_into(bytes, &mut state);
        (status, state)
    }

    /// Deserializes bytes into the slot `*state` (NULL: a new state).
    pub fn deserialize_into(&self, bytes: &[u8], state: &mut fmi2FMUstate) -> fmi2Status {
        unsafe {
            fmi2DeSerializeFMUstate(self.c, bytes.as_ptr() as *const c_char, bytes.len(), state)
        }
    }

    pub fn messages(&self) -> Vec<(fmi2Status, String, String)> {
        self.log.lock().unwrap().clone()
    }

    pub fn last_message(&self) -> String {
        self.messages()
            .last()
            .map(|m| m.2.clone())
            .unwrap_or_default()
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) }
    }
}

impl Fmu {
    /// A Model Exchange instance in continuous-time mode, `values` set before initialization.
    pub fn continuous_time(values: &[(&str, f64)]) -> Fmu {
        let fmu = Fmu::instantiate_as(fmi2ModelExchange, false);
        for (name, value) in values {
            assert_eq!(fmu.set(name, *value), fmi2Status::fmi2OK, "{name}");
        }
        unsafe {
            assert_eq!(
                fmi2SetupExperiment(fmu.c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
                fmi2Status::fmi2OK
            );
            assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2Status::fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(fmu.c), fmi2Status::fmi2OK);
            let mut info = std::mem::zeroed::<fmi2EventInfo>();
            assert_eq!(fmi2NewDiscreteStates(fmu.c, &mut info), fmi2Status::fmi2OK);
            assert_eq!(fmi2EnterContinuousTimeMode(fmu.c), fmi2Status::fmi2OK);
        }
        fmu
    }

    pub fn states(&self) -> Vec<f64> {
        let mut x = vec![0.0; Model::nominals().len()];
        let status = unsafe { fmi2GetContinuousStates(self.c, x.as_mut_ptr(), x.len()) };
        assert_eq!(status, fmi2Status::fmi2OK);
        x
    }

    pub fn set_states(&self, x: &[f64]) {
        let status = unsafe { fmi2SetContinuousStates(self.c, x.as_ptr(), x.len()) };
        assert_eq!(status, fmi2Status::fmi2OK, "{}", self.last_message());
    }

    /// fmi2GetDirectionalDerivative of `unknowns` along the unit seed of `known`.
    pub fn directional(&self, unknowns: &[u32], known: u32) -> Vec<f64> {
        let mut out = vec![f64::NAN; unknowns.len()];
        let status = unsafe {
            fmi2GetDirectionalDerivative(
                self.c,
                unknowns.as_ptr(),
                unknowns.len(),
                &known,
                1,
                &1.0,
                out.as_mut_ptr(),
            )
        };
        assert_eq!(status, fmi2Status::fmi2OK, "{}", self.last_message());
        out
    }
}

/// In continuous-time mode: the directional derivative of every output and state derivative
/// by every state and every input, against central differences of the values the FMU
/// returns (relative step 1e-6, agreement to `tolerance` of the larger of both, beyond the
/// rounding error of the difference).
pub fn directional_derivatives_match_central_differences(fmu: &Fmu, tolerance: f64) {
    let vars = Model::variables();
    let unknowns: Vec<&variables::Variable<Model>> =
        vars.iter().filter(|v| v.jacobian.is_some()).collect();
    let unknown_refs: Vec<u32> = unknowns.iter().map(|v| v.vr).collect();
    let read = || {
        let mut values = vec![f64::NAN; unknown_refs.len()];
        let status = unsafe {
            fmi2GetReal(
                fmu.c,
                unknown_refs.as_ptr(),
                unknown_refs.len(),
                values.as_mut_ptr(),
            )
        };
        assert_eq!(status, fmi2Status::fmi2OK);
        values
    };
    for known in vars.iter().filter(|v| v.jacobian_column().is_some()) {
        let analytic = fmu.directional(&unknown_refs, known.vr);
        let set = |value: f64| match known.state {
            Some(k) => {
                let mut x = fmu.states();
                x[k] = value;
                fmu.set_states(&x);
            }
            None => assert_eq!(fmu.set(known.name, value), fmi2Status::fmi2OK),
        };
        let x0 = fmu.get(known.name);
        let h = 1e-6 * x0.abs().max(1e-3);
        set(x0 + h);
        let plus = read();
        set(x0 - h);
        let minus = read();
        set(x0);
        for (i, unknown) in unknowns.iter().enumerate() {
            let numeric = (plus[i] - minus[i]) / (2.0 * h);
            let scale = numeric.abs().max(analytic[i].abs());
            let rounding = 1e-13 * plus[i].abs().max(minus[i].abs()) / h;
            assert!(
                (numeric - analytic[i]).abs() <= tolerance * scale + rounding,
                "d {} / d {}: analytic {}, central difference {numeric}",
                unknown.name,
                known.name,
                analytic[i]
            );
        }
    }
}
