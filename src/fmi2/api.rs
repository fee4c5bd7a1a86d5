//! The FMI 2.0 functions (common, Co-Simulation and Model Exchange interfaces), each written
//! once inside [`entry_points!`](crate::entry_points): generic over the model here
//! (`fmi2DoStep::<M>`), and exported under the standard's names for one model by
//! `export_fmi2!(Model)`. Each is a thin shell: decode the C arguments, then call the
//! [`Instance`] through [`guard`], mostly by a body both editions share ([`crate::fmi::calls`]).
#![allow(non_snake_case, non_upper_case_globals)]

use std::ffi::{c_char, CStr};

use super::types::*;
use crate::fmi::base::{Allowed, Failure, Kind, State, States, Status, Version};
use crate::fmi::calls::{
    completed_integrator_step, deserialize_state, free_fmu_state, get_fmu_state, get_values,
    instance_name, instantiate, no_values, output_derivatives, read_array, serialize_state,
    serialized_size, set_debug_logging, set_fmu_state, set_values, unsupported, write_array,
};
use crate::fmi::guard::{self, c_array, c_array_mut, entry_point, guard, write_out};
use crate::fmi::instance::{Instance, Product};
use crate::fmi::logging::{Logger, MasterLogger, Sink};
use crate::fmi::model::FmuModel;

use State::{
    ContinuousTimeMode as Cont, Error as E, EventMode as Ev, InitializationMode as Init,
    Instantiated as I, StepComplete as C, StepFailed as F, Terminated as T,
};

// Where each function may be called: the state tables of the standard for Co-Simulation
// (section 4.2.4) and Model Exchange (section 3.2.3), without stepInProgress and
// stepCanceled, which this FMU never enters.
const ANY: Allowed = Allowed::EVERY_STATE;
const ONLY_INSTANTIATED: Allowed = Allowed::both(States::of(&[I]));
const ONLY_INITIALIZATION: Allowed = Allowed::both(States::of(&[Init]));
const TERMINABLE: Allowed = Allowed::new(States::of(&[C, F]), States::of(&[Ev, Cont]));
const READABLE: Allowed = Allowed::new(
    States::of(&[Init, C, F, T, E]),
    States::of(&[Init, Ev, Cont, T, E]),
);
const WRITABLE: Allowed = Allowed::new(States::of(&[I, Init, C]), States::of(&[I, Init, Ev, Cont]));
// Co-Simulation only.
const STEPPING: Allowed = Allowed::co_simulation(States::of(&[C]));
const INPUT_DERIVATIVES: Allowed = Allowed::co_simulation(States::of(&[I, Init, C]));
const OUTPUT_DERIVATIVES: Allowed = Allowed::co_simulation(States::of(&[C, F, T, E]));
const STATUS: Allowed = Allowed::co_simulation(States::of(&[C, F, T]));
const NEVER: Allowed = Allowed::both(States::NONE);
// Model Exchange only.
const EVENT: Allowed = Allowed::model_exchange(States::of(&[Ev]));
const CONTINUOUS: Allowed = Allowed::model_exchange(States::of(&[Cont]));
const EVENT_OR_CONTINUOUS: Allowed = Allowed::model_exchange(States::of(&[Ev, Cont]));
const NOMINALS: Allowed = Allowed::model_exchange(States::of(&[I, Ev, Cont, T, E]));
const ME_READABLE: Allowed = Allowed::model_exchange(States::of(&[Init, Ev, Cont, T, E]));

pub(crate) fn to_bool(b: fmi2Boolean) -> bool {
    b != fmi2False
}

/// `fmi2CallbackLogger` is C-variadic: it is always called with the format `"%s"`, so no
/// message is ever read as a format.
impl Sink for MasterLogger<fmi2CallbackLogger> {
    fn send(&self, status: Status, instance_name: &CStr, category: &CStr, message: &CStr) {
        let Some(logger) = self.callback else { return };
        // SAFETY: the master gave this callback for this instance; all strings are
        // NUL-terminated and outlive the call.
        unsafe {
            logger(
                self.environment,
                instance_name.as_ptr(),
                status.into(),
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            )
        }
    }
}

fn status_not_available(kind: fmi2StatusKind) -> Result<Status, Failure> {
    Err(Failure {
        status: Status::Discard,
        message: format!("status kind {kind} is not available from this function"),
        next_state: None,
    })
}

crate::entry_points! { $ export_fmi2, fmi2, fmi2;
    /// # Safety
    /// None: it takes no argument.
    pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
        c"default".as_ptr()
    }

    /// # Safety
    /// None: it takes no argument.
    pub unsafe extern "C" fn fmi2GetVersion() -> *const c_char {
        c"2.0".as_ptr()
    }

    /// # Safety
    /// Pointers as the FMI 2.0 standard demands; null pointers are rejected.
    pub unsafe extern "C" fn fmi2Instantiate(
        instanceName: fmi2String,
        fmuType: fmi2Type,
        fmuGUID: fmi2String,
        fmuResourceLocation: fmi2String,
        functions: *const fmi2CallbackFunctions,
        visible: fmi2Boolean,
        loggingOn: fmi2Boolean,
    ) -> fmi2Component {
        let _ = (fmuResourceLocation, visible);
        if functions.is_null() || !functions.is_aligned() {
            return std::ptr::null_mut();
        }
        let callbacks = *functions;
        let kind = match fmuType {
            fmi2ModelExchange => Ok(Kind::ModelExchange),
            fmi2CoSimulation => Ok(Kind::CoSimulation),
            other => Err(format!(
                "fmuType {other} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"
            )),
        };
        instantiate::<M>(
            (entry_point!(), Version::Fmi2),
            instanceName,
            ("fmuGUID", fmuGUID),
            Logger::new(
                Box::new(MasterLogger {
                    callback: callbacks.logger,
                    environment: callbacks.componentEnvironment,
                }),
                &instance_name(instanceName),
                to_bool(loggingOn),
            ),
            kind,
        )
    }

    /// Frees the instance and every FMU state it handed out that the master has not freed. A
    /// pointer that is not a live instance of this FMU (NULL, freed already, another FMU's) is
    /// ignored. Called from inside a callback of the instance, it takes effect when the running
    /// call returns.
    ///
    /// # Safety
    /// None beyond the standard's: the pointer is looked up, not trusted.
    pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
        guard::free::<M>(c, Version::Fmi2)
    }

    /// # Safety
    /// As for every function taking an instance.
    pub unsafe extern "C" fn fmi2SetDebugLogging(
        c: fmi2Component,
        loggingOn: fmi2Boolean,
        nCategories: usize,
        categories: *const fmi2String,
    ) -> fmi2Status {
        set_debug_logging::<M, _>(
            c,
            (entry_point!(), ANY),
            to_bool(loggingOn),
            nCategories,
            categories,
        )
    }

    /// # Safety
    /// As for every function taking an instance.
    pub unsafe extern "C" fn fmi2SetupExperiment(
        c: fmi2Component,
        toleranceDefined: fmi2Boolean,
        tolerance: fmi2Real,
        startTime: fmi2Real,
        stopTimeDefined: fmi2Boolean,
        stopTime: fmi2Real,
    ) -> fmi2Status {
        guard::<M, _>(c, entry_point!(), ONLY_INSTANTIATED, |inst| {
            inst.setup_experiment(
                to_bool(toleranceDefined).then_some(tolerance),
                startTime,
                to_bool(stopTimeDefined).then_some(stopTime),
            )
        })
    }

    /// # Safety
    /// As for every function taking an instance.
    pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
        guard::<M, _>(c, entry_point!(), ONLY_INSTANTIATED, |inst| {
            inst.enter_initialization_mode()
        })
    }

    /// # Safety
    /// As for every function taking an instance.
    pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
        guard::<M, _>(c, entry_point!(), ONLY_INITIALIZATION, |inst| {
            inst.exit_initialization_mode()
        })
    }

    /// # Safety
    /// As for every function taking an instance.
    pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
        guard::<M, _>(c, entry_point!(), TERMINABLE, |inst| inst.terminate())
    }

    /// # Safety
    /// As for every function taking an instance.
    pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
        guard::<M, _>(c, entry_point!(), ANY, |inst| inst.reset())
    }

    /// # Safety
    /// `vr` and `value` must hold `nvr` elements (null is rejected).
    pub unsafe extern "C" fn fmi2GetReal(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        nvr: usize,
        value: *mut fmi2Real,
    ) -> fmi2Status {
        get_values::<M, _, _>(c, (entry_point!(), READABLE), vr, (nvr, nvr), value)
    }

    /// # Safety
    /// `vr` and `value` must hold `nvr` elements (null is rejected).
    pub unsafe extern "C" fn fmi2SetReal(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        nvr: usize,
        value: *const fmi2Real,
    ) -> fmi2Status {
        set_values::<M, _, _>(c, (entry_point!(), WRITABLE), vr, (nvr, nvr), value)
    }

    /// # Safety
    /// `vr` and `value` must hold `nvr` elements (null is rejected).
    pub unsafe extern "C" fn fmi2GetInteger(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        nvr: usize,
        value: *mut fmi2Integer,
    ) -> fmi2Status {
        get_values::<M, _, _>(c, (entry_point!(), READABLE), vr, (nvr, nvr), value)
    }

    /// # Safety
    /// `vr` and `value` must hold `nvr` elements (null is rejected).
    pub unsafe extern "C" fn fmi2GetBoolean(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        nvr: usize,
        value: *mut fmi2Boolean,
    ) -> fmi2Status {
        let call = (entry_point!(), READABLE);
        no_values::<M, _, _>(c, call, vr, (nvr, nvr), value.cast_const(), "Boolean")
    }

    /// # Safety
    /// `vr` and `value` must hold `nvr` elements (null is rejected).
    pub unsafe extern "C" fn fmi2GetString(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        nvr: usize,
        value: *mut fmi2String,
    ) -> fmi2Status {
        let call = (entry_point!(), READABLE);
        no_values::<M, _, _>(c, call, vr, (nvr, nvr), value.cast_const(), "String")
    }

    /// # Safety
    /// `vr` and `value` must hold `nvr` elements (null is rejected).
    pub unsafe extern "C" fn fmi2SetInteger(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        nvr: usize,
        value: *const fmi2Integer,
    ) -> fmi2Status {
        set_values::<M, _, _>(c, (entry_point!(), WRITABLE), vr, (nvr, nvr), value)
    }

    /// # Safety
    /// `vr` and `value` must hold `nvr` elements (null is rejected).
    pub unsafe extern "C" fn fmi2SetBoolean(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        nvr: usize,
        value: *const fmi2Boolean,
    ) -> fmi2Status {
        let call = (entry_point!(), WRITABLE);
        no_values::<M, _, _>(c, call, vr, (nvr, nvr), value, "Boolean")
    }

    /// # Safety
    /// `vr` and `value` must hold `nvr` elements (null is rejected).
    pub unsafe extern "C" fn fmi2SetString(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        nvr: usize,
        value: *const fmi2String,
    ) -> fmi2Status {
        let call = (entry_point!(), WRITABLE);
        no_values::<M, _, _>(c, call, vr, (nvr, nvr), value, "String")
    }

    /// FMU states belong to the instance that made them. `*FMUstate` must be NULL (a new state is
    /// made) or a live state of this instance (it is overwritten); anything else gets fmi2Error
    /// and is neither read nor written.
    ///
    /// # Safety
    /// As for every function taking an instance; `FMUstate` is valid for reads and writes.
    pub unsafe extern "C" fn fmi2GetFMUstate(
        c: fmi2Component,
        FMUstate: *mut fmi2FMUstate,
    ) -> fmi2Status {
        get_fmu_state::<M, _>(c, (entry_point!(), ANY), FMUstate)
    }

    /// # Safety
    /// As for every function taking an instance; `FMUstate` is a handle, looked up, not trusted.
    pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
        set_fmu_state::<M, _>(c, (entry_point!(), ANY), FMUstate)
    }

    /// Frees a live state of this instance and sets `*FMUstate` to NULL; NULL is a no-op; any
    /// other pointer gets fmi2Error and is left as it is.
    ///
    /// # Safety
    /// As for every function taking an instance; `FMUstate` is valid for reads and writes.
    pub unsafe extern "C" fn fmi2FreeFMUstate(
        c: fmi2Component,
        FMUstate: *mut fmi2FMUstate,
    ) -> fmi2Status {
        free_fmu_state::<M, _>(c, (entry_point!(), ANY), FMUstate)
    }

    /// # Safety
    /// As for every function taking an instance.
    pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
        c: fmi2Component,
        FMUstate: fmi2FMUstate,
        size: *mut usize,
    ) -> fmi2Status {
        serialized_size::<M, _>(c, (entry_point!(), ANY), FMUstate, size)
    }

    /// # Safety
    /// As for every function taking an instance; `serializedState` holds `size` bytes.
    pub unsafe extern "C" fn fmi2SerializeFMUstate(
        c: fmi2Component,
        FMUstate: fmi2FMUstate,
        serializedState: *mut fmi2Byte,
        size: usize,
    ) -> fmi2Status {
        serialize_state::<M, _>(
            c,
            (entry_point!(), ANY),
            FMUstate,
            serializedState as *mut u8,
            size,
        )
    }

    /// Checks the bytes (header, GUID, checksum, and every field for consistency with this
    /// instance's interface) before anything is stored. `*FMUstate` must be NULL (a new state is
    /// made) or a live state of this instance (it is overwritten); anything else gets fmi2Error
    /// and is neither read nor written. A refusal changes nothing.
    ///
    /// # Safety
    /// As for every function taking an instance; `serializedState` holds `size` bytes.
    pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
        c: fmi2Component,
        serializedState: *const fmi2Byte,
        size: usize,
        FMUstate: *mut fmi2FMUstate,
    ) -> fmi2Status {
        deserialize_state::<M, _>(
            c,
            (entry_point!(), ANY),
            serializedState as *const u8,
            size,
            FMUstate,
        )
    }

    // The bodies of the FMU-state functions of both standards, which differ only in names.
    // `call` is the entry point's name and where it may be called.

    /// # Safety
    /// As for every function taking an instance; arrays hold the lengths given.
    pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
        c: fmi2Component,
        vUnknown_ref: *const fmi2ValueReference,
        nUnknown: usize,
        vKnown_ref: *const fmi2ValueReference,
        nKnown: usize,
        dvKnown: *const fmi2Real,
        dvUnknown: *mut fmi2Real,
    ) -> fmi2Status {
        guard::<M, _>(c, entry_point!(), READABLE, |inst| {
            let unknowns = c_array(vUnknown_ref, nUnknown, "vUnknown_ref")?;
            let knowns = c_array(vKnown_ref, nKnown, "vKnown_ref")?;
            let seed = c_array(dvKnown, nKnown, "dvKnown")?;
            let out = c_array_mut(dvUnknown, nUnknown, "dvUnknown")?;
            inst.jacobian_product(Product::Directional, (unknowns, knowns), seed, out)
        })
    }

    /// # Safety
    /// As for every function taking an instance.
    pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        nvr: usize,
        order: *const fmi2Integer,
        value: *const fmi2Real,
    ) -> fmi2Status {
        guard::<M, _>(c, entry_point!(), INPUT_DERIVATIVES, |inst| {
            let refs = c_array(vr, nvr, "vr")?;
            let orders = c_array(order, nvr, "order")?;
            let values = c_array(value, nvr, "value")?;
            inst.set_input_derivatives(refs, orders, values)
        })
    }

    /// # Safety
    /// As for every function taking an instance; arrays hold `nvr` elements.
    pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        nvr: usize,
        order: *const fmi2Integer,
        value: *mut fmi2Real,
    ) -> fmi2Status {
        output_derivatives::<M, _>(
            c,
            (entry_point!(), OUTPUT_DERIVATIVES),
            vr,
            (nvr, nvr),
            order,
            value,
        )
    }

    /// # Safety
    /// As for every function taking an instance.
    pub unsafe extern "C" fn fmi2DoStep(
        c: fmi2Component,
        currentCommunicationPoint: fmi2Real,
        communicationStepSize: fmi2Real,
        noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    ) -> fmi2Status {
        let _ = noSetFMUStatePriorToCurrentPoint;
        guard::<M, _>(c, entry_point!(), STEPPING, |inst| {
            inst.do_step(currentCommunicationPoint, communicationStepSize)
        })
    }

    /// # Safety
    /// As for every function taking an instance.
    pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
        // Allowed only in stepInProgress, which this synchronous FMU never enters.
        guard::<M, _>(c, entry_point!(), NEVER, |_| unsupported(entry_point!()))
    }

    /// # Safety
    /// `value` must be valid for writes (null is rejected).
    pub unsafe extern "C" fn fmi2GetStatus(
        c: fmi2Component,
        s: fmi2StatusKind,
        value: *mut fmi2Status,
    ) -> fmi2Status {
        guard::<M, _>(c, entry_point!(), STATUS, |inst| match s {
            fmi2DoStepStatus => {
                write_out(value, inst.sim.last_step_status.into(), "value")?;
                Ok(Status::Ok)
            }
            other => status_not_available(other),
        })
    }

    /// # Safety
    /// `value` must be valid for writes (null is rejected).
    pub unsafe extern "C" fn fmi2GetRealStatus(
        c: fmi2Component,
        s: fmi2StatusKind,
        value: *mut fmi2Real,
    ) -> fmi2Status {
        guard::<M, _>(c, entry_point!(), STATUS, |inst| match s {
            fmi2LastSuccessfulTime => {
                write_out(value, inst.sim.time, "value")?;
                Ok(Status::Ok)
            }
            other => status_not_available(other),
        })
    }

    /// # Safety
    /// `value` must be valid for writes (null is rejected).
    pub unsafe extern "C" fn fmi2GetIntegerStatus(
        c: fmi2Component,
        s: fmi2StatusKind,
        value: *mut fmi2Integer,
    ) -> fmi2Status {
        let _ = value;
        guard::<M, _>(c, entry_point!(), STATUS, |_| status_not_available(s))
    }

    /// # Safety
    /// `value` must be valid for writes (null is rejected).
    pub unsafe extern "C" fn fmi2GetBooleanStatus(
        c: fmi2Component,
        s: fmi2StatusKind,
        value: *mut fmi2Boolean,
    ) -> fmi2Status {
        guard::<M, _>(c, entry_point!(), STATUS, |inst| match s {
            fmi2Terminated => {
                let terminated = if inst.sim.wants_to_terminate {
                    fmi2True
                } else {
                    fmi2False
                };
                write_out(value, terminated, "value")?;
                Ok(Status::Ok)
            }
            other => status_not_available(other),
        })
    }

    /// # Safety
    /// `value` must be valid for writes (null is rejected).
    pub unsafe extern "C" fn fmi2GetStringStatus(
        c: fmi2Component,
        s: fmi2StatusKind,
        value: *mut fmi2String,
    ) -> fmi2Status {
        let _ = value;
        guard::<M, _>(c, entry_point!(), STATUS, |_| status_not_available(s))
    }

    // Model Exchange.

    /// # Safety
    /// As for every function taking an instance.
    pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
        guard::<M, _>(c, entry_point!(), EVENT_OR_CONTINUOUS, |inst| {
            inst.enter_mode(State::EventMode)
        })
    }

    /// # Safety
    /// As for every function taking an instance; `eventInfo` is valid for writes.
    pub unsafe extern "C" fn fmi2NewDiscreteStates(
        c: fmi2Component,
        eventInfo: *mut fmi2EventInfo,
    ) -> fmi2Status {
        // No discrete states and no time events: nothing changes at an event.
        guard::<M, _>(c, entry_point!(), EVENT, |_| {
            write_out(eventInfo, fmi2EventInfo::default(), "eventInfo")?;
            Ok(Status::Ok)
        })
    }

    /// # Safety
    /// As for every function taking an instance.
    pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
        guard::<M, _>(c, entry_point!(), EVENT, |inst| {
            inst.enter_mode(State::ContinuousTimeMode)
        })
    }

    /// # Safety
    /// As for every function taking an instance; the out-pointers are valid for writes.
    pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
        c: fmi2Component,
        noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
        enterEventMode: *mut fmi2Boolean,
        terminateSimulation: *mut fmi2Boolean,
    ) -> fmi2Status {
        let _ = noSetFMUStatePriorToCurrentPoint;
        let call = (entry_point!(), CONTINUOUS);
        completed_integrator_step::<M, _, _>(c, call, enterEventMode, terminateSimulation, fmi2False)
    }

    /// # Safety
    /// As for every function taking an instance.
    pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
        guard::<M, _>(c, entry_point!(), EVENT_OR_CONTINUOUS, |inst| {
            inst.set_time(time)
        })
    }

    /// # Safety
    /// As for every function taking an instance; `x` holds `nx` values.
    pub unsafe extern "C" fn fmi2SetContinuousStates(
        c: fmi2Component,
        x: *const fmi2Real,
        nx: usize,
    ) -> fmi2Status {
        write_array::<M, _>(
            c,
            (entry_point!(), CONTINUOUS),
            x,
            nx,
            Instance::set_continuous_states,
        )
    }

    /// # Safety
    /// As for every function taking an instance; `derivatives` holds `nx` values.
    pub unsafe extern "C" fn fmi2GetDerivatives(
        c: fmi2Component,
        derivatives: *mut fmi2Real,
        nx: usize,
    ) -> fmi2Status {
        read_array::<M, _>(
            c,
            (entry_point!(), ME_READABLE),
            derivatives,
            nx,
            Instance::get_derivatives,
        )
    }

    /// # Safety
    /// As for every function taking an instance; `eventIndicators` holds `ni` values.
    pub unsafe extern "C" fn fmi2GetEventIndicators(
        c: fmi2Component,
        eventIndicators: *mut fmi2Real,
        ni: usize,
    ) -> fmi2Status {
        read_array::<M, _>(
            c,
            (entry_point!(), ME_READABLE),
            eventIndicators,
            ni,
            Instance::get_event_indicators,
        )
    }

    /// # Safety
    /// As for every function taking an instance; `x` holds `nx` values.
    pub unsafe extern "C" fn fmi2GetContinuousStates(
        c: fmi2Component,
        x: *mut fmi2Real,
        nx: usize,
    ) -> fmi2Status {
        read_array::<M, _>(
            c,
            (entry_point!(), ME_READABLE),
            x,
            nx,
            Instance::get_continuous_states,
        )
    }

    /// # Safety
    /// As for every function taking an instance; `x_nominal` holds `nx` values.
    pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
        c: fmi2Component,
        x_nominal: *mut fmi2Real,
        nx: usize,
    ) -> fmi2Status {
        read_array::<M, _>(
            c,
            (entry_point!(), NOMINALS),
            x_nominal,
            nx,
            Instance::get_nominals,
        )
    }
}
