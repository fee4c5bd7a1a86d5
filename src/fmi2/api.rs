//! The FMI 2.0 functions (common, Co-Simulation and Model Exchange interfaces), generic over
//! the model; `exports.rs` exports them under the standard's names for one model. Each is a
//! thin shell: decode the C arguments, then call [`Instance`] through [`guard`].
#![allow(non_snake_case, non_upper_case_globals)]

use std::ffi::{c_char, CStr};

use super::fmu_state::{deserialize, serialize};
use super::guard::{self, c_array, c_array_mut, entry_point, guard, write_out};
use super::instance::{Allowed, Failure, Instance, Kind, Outcome, Scalar, State, States, Version};
use super::logging::{Callback, Category, Logger};
use super::model::FmuModel;
use super::model_description::guid;
use super::types::*;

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

/// A string argument, or a failure naming it if it is null or not UTF-8.
///
/// # Safety
/// If non-null, `s` must point to a NUL-terminated string.
pub(crate) unsafe fn c_str<'a>(s: fmi2String, what: &str) -> Result<&'a str, Failure> {
    if s.is_null() {
        return Err(Failure::rejected(format!("{what} is NULL")));
    }
    CStr::from_ptr(s)
        .to_str()
        .map_err(|_| Failure::rejected(format!("{what} is not valid UTF-8")))
}

pub(crate) fn unsupported(what: &str) -> Result<fmi2Status, Failure> {
    Err(Failure::rejected(format!(
        "{what} is not supported by this FMU (see the capability flags in modelDescription.xml)"
    )))
}

pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// Pointers as the FMI 2.0 standard demands; null pointers are rejected.
pub unsafe extern "C" fn fmi2Instantiate<M: FmuModel>(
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
            Callback::Fmi2(callbacks.logger),
            callbacks.componentEnvironment,
            &instance_name(instanceName),
            to_bool(loggingOn),
        ),
        kind,
    )
}

/// The instance name as given, or empty if it is NULL.
///
/// # Safety
/// If non-null, `name` points to a NUL-terminated string.
pub(crate) unsafe fn instance_name(name: fmi2String) -> String {
    if name.is_null() {
        String::new()
    } else {
        CStr::from_ptr(name).to_string_lossy().into_owned()
    }
}

/// The body of the instantiation functions of both standards: checks the name and the
/// GUID or instantiation token (`token`: its argument's name and value) and registers a new
/// instance of `kind`, or logs why not through `logger` and returns NULL.
///
/// # Safety
/// The strings are NULL or NUL-terminated.
pub(crate) unsafe fn instantiate<M: FmuModel>(
    (function, version): (&'static str, Version),
    instanceName: fmi2String,
    (token_name, token): (&str, fmi2String),
    logger: Logger,
    kind: Result<Kind, String>,
) -> fmi2Component {
    guard::no_panic(|| {
        let fail = |message: String| {
            logger.log(
                fmi2Status::fmi2Error,
                Category::StatusError,
                &format!("{function}: {message}"),
            );
            std::ptr::null_mut()
        };
        if instanceName.is_null() || logger.instance_name().is_empty() {
            return fail("instanceName must be a non-empty string".into());
        }
        let kind = match kind {
            Ok(kind) => kind,
            Err(why) => return fail(why),
        };
        match c_str(token, token_name) {
            Ok(g) if g == guid::<M>() => {}
            Ok(g) => {
                return fail(format!(
                    "{token_name} {g} does not match this binary's {}: the modelDescription.xml \
                     belongs to another build",
                    guid::<M>()
                ))
            }
            Err(f) => return fail(f.message),
        }
        guard::register(Instance::<M>::new(logger, kind, version))
    })
    .unwrap_or(std::ptr::null_mut())
}

/// Frees the instance and every FMU state it handed out. A pointer that is not a live
/// instance (null, freed already, another FMU's) is ignored.
///
/// # Safety
/// None beyond the standard's: the pointer is looked up, not trusted.
pub unsafe extern "C" fn fmi2FreeInstance<M: FmuModel>(c: fmi2Component) {
    guard::free::<M>(c, Version::Fmi2)
}

/// # Safety
/// As for every function taking an instance.
pub unsafe extern "C" fn fmi2SetDebugLogging<M: FmuModel>(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    set_debug_logging::<M>(
        c,
        entry_point!(),
        ANY,
        to_bool(loggingOn),
        nCategories,
        categories,
    )
}

/// The body of `fmi2SetDebugLogging` and `fmi3SetDebugLogging`.
///
/// # Safety
/// `categories` holds `n` strings.
pub(crate) unsafe fn set_debug_logging<M: FmuModel>(
    c: fmi2Component,
    function: &'static str,
    allowed: Allowed,
    on: bool,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    guard::<M>(c, function, allowed, |inst| {
        let names = c_array(categories, n, "categories")?
            .iter()
            .map(|&s| c_str(s, "a category").map(str::to_owned))
            .collect::<Result<Vec<_>, _>>()?;
        inst.set_debug_logging(on, &names)
    })
}

/// # Safety
/// As for every function taking an instance.
pub unsafe extern "C" fn fmi2SetupExperiment<M: FmuModel>(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    guard::<M>(c, entry_point!(), ONLY_INSTANTIATED, |inst| {
        inst.setup_experiment(
            to_bool(toleranceDefined).then_some(tolerance),
            startTime,
            to_bool(stopTimeDefined).then_some(stopTime),
        )
    })
}

/// # Safety
/// As for every function taking an instance.
pub unsafe extern "C" fn fmi2EnterInitializationMode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    guard::<M>(c, entry_point!(), ONLY_INSTANTIATED, |inst| {
        inst.enter_initialization_mode()
    })
}

/// # Safety
/// As for every function taking an instance.
pub unsafe extern "C" fn fmi2ExitInitializationMode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    guard::<M>(c, entry_point!(), ONLY_INITIALIZATION, |inst| {
        inst.exit_initialization_mode()
    })
}

/// # Safety
/// As for every function taking an instance.
pub unsafe extern "C" fn fmi2Terminate<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    guard::<M>(c, entry_point!(), TERMINABLE, |inst| inst.terminate())
}

/// # Safety
/// As for every function taking an instance.
pub unsafe extern "C" fn fmi2Reset<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    guard::<M>(c, entry_point!(), ANY, |inst| inst.reset())
}

/// Body of the getters of the types with variables (Real, Integer; FMI 3.0 Float64, Int32);
/// the lengths are (references, values), which FMI 2.0 gives as one.
///
/// # Safety
/// `vr` holds `nvr` elements, `value` `n_values` (null is rejected).
pub(crate) unsafe fn get_values<M: FmuModel, T: Scalar>(
    c: fmi2Component,
    (function, allowed): (&'static str, Allowed),
    vr: *const fmi2ValueReference,
    (nvr, n_values): (usize, usize),
    value: *mut T,
) -> fmi2Status {
    guard::<M>(c, function, allowed, |inst| {
        scalars(nvr, n_values)?;
        let refs = c_array(vr, nvr, "vr")?;
        let out = c_array_mut(value, nvr, "value")?;
        inst.get(refs, out)
    })
}

/// Body of the setters of the types with variables, as [`get_values`].
///
/// # Safety
/// `vr` holds `nvr` elements, `value` `n_values` (null is rejected).
pub(crate) unsafe fn set_values<M: FmuModel, T: Scalar>(
    c: fmi2Component,
    (function, allowed): (&'static str, Allowed),
    vr: *const fmi2ValueReference,
    (nvr, n_values): (usize, usize),
    value: *const T,
) -> fmi2Status {
    guard::<M>(c, function, allowed, |inst| {
        scalars(nvr, n_values)?;
        let refs = c_array(vr, nvr, "vr")?;
        let values = c_array(value, nvr, "value")?;
        inst.set(refs, values)
    })
}

/// # Safety
/// `vr` and `value` must hold `nvr` elements (null is rejected).
pub unsafe extern "C" fn fmi2GetReal<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    get_values::<M, _>(c, (entry_point!(), READABLE), vr, (nvr, nvr), value)
}

/// # Safety
/// `vr` and `value` must hold `nvr` elements (null is rejected).
pub unsafe extern "C" fn fmi2SetReal<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    set_values::<M, _>(c, (entry_point!(), WRITABLE), vr, (nvr, nvr), value)
}

/// The model has no variables of type `kind`: any value reference is unknown to its functions.
pub(crate) fn no_variables_of_type(
    kind: &str,
    refs: &[fmi2ValueReference],
) -> Result<fmi2Status, Failure> {
    match refs.first() {
        None => Ok(fmi2Status::fmi2OK),
        Some(vr) => Err(Failure::rejected(format!(
            "unknown value reference {vr}: this FMU has no {kind} variables"
        ))),
    }
}

/// Body of the getters of the types this FMU has no variables of.
///
/// # Safety
/// `vr` and `value` hold `nvr` elements.
pub(crate) unsafe fn get_none<M: FmuModel, T>(
    c: fmi2Component,
    (function, allowed): (&'static str, Allowed),
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    kind: &str,
) -> fmi2Status {
    guard::<M>(c, function, allowed, |_| {
        c_array_mut(value, nvr, "value")?;
        no_variables_of_type(kind, c_array(vr, nvr, "vr")?)
    })
}

/// Body of the setters of the types this FMU has no variables of.
///
/// # Safety
/// `vr` and `value` hold `nvr` elements.
pub(crate) unsafe fn set_none<M: FmuModel, T>(
    c: fmi2Component,
    (function, allowed): (&'static str, Allowed),
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    kind: &str,
) -> fmi2Status {
    guard::<M>(c, function, allowed, |_| {
        c_array(value, nvr, "value")?;
        no_variables_of_type(kind, c_array(vr, nvr, "vr")?)
    })
}

/// # Safety
/// `vr` and `value` must hold `nvr` elements (null is rejected).
pub unsafe extern "C" fn fmi2GetInteger<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get_values::<M, _>(c, (entry_point!(), READABLE), vr, (nvr, nvr), value)
}

/// # Safety
/// `vr` and `value` must hold `nvr` elements (null is rejected).
pub unsafe extern "C" fn fmi2GetBoolean<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get_none::<M, _>(c, (entry_point!(), READABLE), vr, nvr, value, "Boolean")
}

/// # Safety
/// `vr` and `value` must hold `nvr` elements (null is rejected).
pub unsafe extern "C" fn fmi2GetString<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    get_none::<M, _>(c, (entry_point!(), READABLE), vr, nvr, value, "String")
}

/// # Safety
/// `vr` and `value` must hold `nvr` elements (null is rejected).
pub unsafe extern "C" fn fmi2SetInteger<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    set_values::<M, _>(c, (entry_point!(), WRITABLE), vr, (nvr, nvr), value)
}

/// # Safety
/// `vr` and `value` must hold `nvr` elements (null is rejected).
pub unsafe extern "C" fn fmi2SetBoolean<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set_none::<M, _>(c, (entry_point!(), WRITABLE), vr, nvr, value, "Boolean")
}

/// # Safety
/// `vr` and `value` must hold `nvr` elements (null is rejected).
pub unsafe extern "C" fn fmi2SetString<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    set_none::<M, _>(c, (entry_point!(), WRITABLE), vr, nvr, value, "String")
}

/// The handle slot `*FMUstate` of the master, read (never the state behind it).
///
/// # Safety
/// `FMUstate` must be null or valid for reads and writes.
pub(crate) unsafe fn handle_slot<'a>(
    FMUstate: *mut fmi2FMUstate,
) -> Result<&'a mut fmi2FMUstate, Failure> {
    if FMUstate.is_null() || !FMUstate.is_aligned() {
        return Err(Failure::rejected("FMUstate is NULL or misaligned"));
    }
    Ok(&mut *FMUstate)
}

/// Copies the instance into `*FMUstate`: a new state if it is NULL, else the live state of
/// this instance it names (anything else is refused and left alone).
///
/// # Safety
/// As for every function taking an instance; `FMUstate` is valid for reads and writes.
pub unsafe extern "C" fn fmi2GetFMUstate<M: FmuModel>(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    get_fmu_state::<M>(c, (entry_point!(), ANY), FMUstate)
}

/// # Safety
/// As for every function taking an instance; `FMUstate` is a handle, looked up, not trusted.
pub unsafe extern "C" fn fmi2SetFMUstate<M: FmuModel>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
) -> fmi2Status {
    set_fmu_state::<M>(c, (entry_point!(), ANY), FMUstate)
}

/// # Safety
/// As for every function taking an instance; `FMUstate` is valid for reads and writes.
pub unsafe extern "C" fn fmi2FreeFMUstate<M: FmuModel>(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    free_fmu_state::<M>(c, (entry_point!(), ANY), FMUstate)
}

/// # Safety
/// As for every function taking an instance.
pub unsafe extern "C" fn fmi2SerializedFMUstateSize<M: FmuModel>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    serialized_size::<M>(c, (entry_point!(), ANY), FMUstate, size)
}

/// # Safety
/// As for every function taking an instance; `serializedState` holds `size` bytes.
pub unsafe extern "C" fn fmi2SerializeFMUstate<M: FmuModel>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    serialize_state::<M>(
        c,
        (entry_point!(), ANY),
        FMUstate,
        serializedState as *mut u8,
        size,
    )
}

/// Decodes and checks the bytes, then stores the state in `*FMUstate`: a new state if it is
/// NULL, else the live state of this instance it names. Bytes or a slot that are refused
/// leave everything as it was.
///
/// # Safety
/// As for every function taking an instance; `serializedState` holds `size` bytes.
pub unsafe extern "C" fn fmi2DeSerializeFMUstate<M: FmuModel>(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    deserialize_state::<M>(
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
/// `FMUstate` is valid for reads and writes.
pub(crate) unsafe fn get_fmu_state<M: FmuModel>(
    c: fmi2Component,
    (function, allowed): (&'static str, Allowed),
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guard::<M>(c, function, allowed, |inst| {
        let slot = handle_slot(FMUstate)?;
        let sim = inst.sim.clone();
        inst.saved.store(slot, sim)?;
        Ok(fmi2Status::fmi2OK)
    })
}

/// # Safety
/// None: `FMUstate` is a handle, looked up, not trusted.
pub(crate) unsafe fn set_fmu_state<M: FmuModel>(
    c: fmi2Component,
    (function, allowed): (&'static str, Allowed),
    FMUstate: fmi2FMUstate,
) -> fmi2Status {
    guard::<M>(c, function, allowed, |inst| {
        // Every live state was taken from this instance, or checked on deserialization
        // against its interface: it can be set as it is.
        inst.sim = inst.saved.get(FMUstate)?.clone();
        Ok(fmi2Status::fmi2OK)
    })
}

/// # Safety
/// `FMUstate` is valid for reads and writes.
pub(crate) unsafe fn free_fmu_state<M: FmuModel>(
    c: fmi2Component,
    (function, allowed): (&'static str, Allowed),
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guard::<M>(c, function, allowed, |inst| {
        inst.saved.free(handle_slot(FMUstate)?)?;
        Ok(fmi2Status::fmi2OK)
    })
}

/// # Safety
/// `size` is valid for writes.
pub(crate) unsafe fn serialized_size<M: FmuModel>(
    c: fmi2Component,
    (function, allowed): (&'static str, Allowed),
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    guard::<M>(c, function, allowed, |inst| {
        let bytes = serialize(inst.saved.get(FMUstate)?);
        write_out(size, bytes.len(), "size")?;
        Ok(fmi2Status::fmi2OK)
    })
}

/// # Safety
/// `serializedState` holds `size` bytes.
pub(crate) unsafe fn serialize_state<M: FmuModel>(
    c: fmi2Component,
    (function, allowed): (&'static str, Allowed),
    FMUstate: fmi2FMUstate,
    serializedState: *mut u8,
    size: usize,
) -> fmi2Status {
    guard::<M>(c, function, allowed, |inst| {
        let bytes = serialize(inst.saved.get(FMUstate)?);
        if size < bytes.len() {
            return Err(Failure::rejected(format!(
                "the buffer holds {size} bytes, the state needs {} (SerializedFMUstateSize)",
                bytes.len()
            )));
        }
        let out = c_array_mut(serializedState, bytes.len(), "serializedState")?;
        out.copy_from_slice(&bytes);
        Ok(fmi2Status::fmi2OK)
    })
}

/// # Safety
/// `serializedState` holds `size` bytes; `FMUstate` is valid for reads and writes.
pub(crate) unsafe fn deserialize_state<M: FmuModel>(
    c: fmi2Component,
    (function, allowed): (&'static str, Allowed),
    serializedState: *const u8,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guard::<M>(c, function, allowed, |inst| {
        let slot = handle_slot(FMUstate)?;
        let bytes = c_array(serializedState, size, "serializedState")?;
        let sim = deserialize::<M>(bytes, inst.sim.kind).map_err(Failure::rejected)?;
        inst.saved.store(slot, sim)?;
        Ok(fmi2Status::fmi2OK)
    })
}

/// # Safety
/// As for every function taking an instance; arrays hold the lengths given.
pub unsafe extern "C" fn fmi2GetDirectionalDerivative<M: FmuModel>(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    guard::<M>(c, entry_point!(), READABLE, |inst| {
        let unknowns = c_array(vUnknown_ref, nUnknown, "vUnknown_ref")?;
        let knowns = c_array(vKnown_ref, nKnown, "vKnown_ref")?;
        let seed = c_array(dvKnown, nKnown, "dvKnown")?;
        let out = c_array_mut(dvUnknown, nUnknown, "dvUnknown")?;
        inst.directional_derivative(unknowns, knowns, seed, out)
    })
}

/// # Safety
/// As for every function taking an instance.
pub unsafe extern "C" fn fmi2SetRealInputDerivatives<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    guard::<M>(c, entry_point!(), INPUT_DERIVATIVES, |inst| {
        let refs = c_array(vr, nvr, "vr")?;
        let orders = c_array(order, nvr, "order")?;
        let values = c_array(value, nvr, "value")?;
        inst.set_input_derivatives(refs, orders, values)
    })
}

/// # Safety
/// As for every function taking an instance; arrays hold `nvr` elements.
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    output_derivatives::<M>(
        c,
        (entry_point!(), OUTPUT_DERIVATIVES),
        vr,
        (nvr, nvr),
        order,
        value,
    )
}

/// FMI 3.0 passes the length of the value array apart from that of the references: every
/// variable of this FMU is a scalar, so the two must agree.
pub(crate) fn scalars(n_references: usize, n_values: usize) -> Result<(), Failure> {
    if n_references == n_values {
        Ok(())
    } else {
        Err(Failure::rejected(format!(
            "nValues = {n_values} but nValueReferences = {n_references}: every variable of \
             this FMU is a scalar"
        )))
    }
}

/// The body of `fmi2GetRealOutputDerivatives` and `fmi3GetOutputDerivatives`; the lengths
/// are (references, values), which FMI 2.0 gives as one.
///
/// # Safety
/// `vr` and `order` hold `nvr` elements, `value` `n_values`.
pub(crate) unsafe fn output_derivatives<M: FmuModel>(
    c: fmi2Component,
    (function, allowed): (&'static str, Allowed),
    vr: *const fmi2ValueReference,
    (nvr, n_values): (usize, usize),
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    guard::<M>(c, function, allowed, |inst| {
        scalars(nvr, n_values)?;
        let refs = c_array(vr, nvr, "vr")?;
        let orders = c_array(order, nvr, "order")?;
        let out = c_array_mut(value, n_values, "value")?;
        inst.get_output_derivatives(refs, orders, out)
    })
}

/// # Safety
/// As for every function taking an instance.
pub unsafe extern "C" fn fmi2DoStep<M: FmuModel>(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    guard::<M>(c, entry_point!(), STEPPING, |inst| {
        inst.do_step(currentCommunicationPoint, communicationStepSize)
    })
}

/// # Safety
/// As for every function taking an instance.
pub unsafe extern "C" fn fmi2CancelStep<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    // Allowed only in stepInProgress, which this synchronous FMU never enters.
    guard::<M>(c, entry_point!(), NEVER, |_| unsupported(entry_point!()))
}

fn status_not_available(kind: fmi2StatusKind) -> Result<fmi2Status, Failure> {
    Err(Failure {
        status: fmi2Status::fmi2Discard,
        message: format!("status kind {kind} is not available from this function"),
        next_state: None,
    })
}

/// # Safety
/// `value` must be valid for writes (null is rejected).
pub unsafe extern "C" fn fmi2GetStatus<M: FmuModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    guard::<M>(c, entry_point!(), STATUS, |inst| match s {
        fmi2DoStepStatus => {
            write_out(value, inst.sim.last_step_status, "value")?;
            Ok(fmi2Status::fmi2OK)
        }
        other => status_not_available(other),
    })
}

/// # Safety
/// `value` must be valid for writes (null is rejected).
pub unsafe extern "C" fn fmi2GetRealStatus<M: FmuModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    guard::<M>(c, entry_point!(), STATUS, |inst| match s {
        fmi2LastSuccessfulTime => {
            write_out(value, inst.sim.time, "value")?;
            Ok(fmi2Status::fmi2OK)
        }
        other => status_not_available(other),
    })
}

/// # Safety
/// `value` must be valid for writes (null is rejected).
pub unsafe extern "C" fn fmi2GetIntegerStatus<M: FmuModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    let _ = value;
    guard::<M>(c, entry_point!(), STATUS, |_| status_not_available(s))
}

/// # Safety
/// `value` must be valid for writes (null is rejected).
pub unsafe extern "C" fn fmi2GetBooleanStatus<M: FmuModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guard::<M>(c, entry_point!(), STATUS, |inst| match s {
        fmi2Terminated => {
            let terminated = if inst.sim.wants_to_terminate {
                fmi2True
            } else {
                fmi2False
            };
            write_out(value, terminated, "value")?;
            Ok(fmi2Status::fmi2OK)
        }
        other => status_not_available(other),
    })
}

/// # Safety
/// `value` must be valid for writes (null is rejected).
pub unsafe extern "C" fn fmi2GetStringStatus<M: FmuModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    let _ = value;
    guard::<M>(c, entry_point!(), STATUS, |_| status_not_available(s))
}

// Model Exchange.

/// # Safety
/// As for every function taking an instance.
pub unsafe extern "C" fn fmi2EnterEventMode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    guard::<M>(c, entry_point!(), EVENT_OR_CONTINUOUS, |inst| {
        inst.enter_mode(State::EventMode)
    })
}

/// # Safety
/// As for every function taking an instance; `eventInfo` is valid for writes.
pub unsafe extern "C" fn fmi2NewDiscreteStates<M: FmuModel>(
    c: fmi2Component,
    eventInfo: *mut fmi2EventInfo,
) -> fmi2Status {
    // No discrete states and no time events: nothing changes at an event.
    guard::<M>(c, entry_point!(), EVENT, |_| {
        write_out(eventInfo, fmi2EventInfo::default(), "eventInfo")?;
        Ok(fmi2Status::fmi2OK)
    })
}

/// # Safety
/// As for every function taking an instance.
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    guard::<M>(c, entry_point!(), EVENT, |inst| {
        inst.enter_mode(State::ContinuousTimeMode)
    })
}

/// # Safety
/// As for every function taking an instance; the out-pointers are valid for writes.
pub unsafe extern "C" fn fmi2CompletedIntegratorStep<M: FmuModel>(
    c: fmi2Component,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    guard::<M>(c, entry_point!(), CONTINUOUS, |_| {
        write_out(enterEventMode, fmi2False, "enterEventMode")?;
        write_out(terminateSimulation, fmi2False, "terminateSimulation")?;
        Ok(fmi2Status::fmi2OK)
    })
}

/// # Safety
/// As for every function taking an instance.
pub unsafe extern "C" fn fmi2SetTime<M: FmuModel>(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    guard::<M>(c, entry_point!(), EVENT_OR_CONTINUOUS, |inst| {
        inst.set_time(time)
    })
}

/// # Safety
/// As for every function taking an instance; `x` holds `nx` values.
pub unsafe extern "C" fn fmi2SetContinuousStates<M: FmuModel>(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    write_array::<M>(
        c,
        (entry_point!(), CONTINUOUS),
        x,
        nx,
        Instance::set_continuous_states,
    )
}

/// # Safety
/// As for every function taking an instance; `derivatives` holds `nx` values.
pub unsafe extern "C" fn fmi2GetDerivatives<M: FmuModel>(
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    read_array::<M>(
        c,
        (entry_point!(), ME_READABLE),
        derivatives,
        nx,
        Instance::get_derivatives,
    )
}

/// # Safety
/// As for every function taking an instance; `eventIndicators` holds `ni` values.
pub unsafe extern "C" fn fmi2GetEventIndicators<M: FmuModel>(
    c: fmi2Component,
    eventIndicators: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    read_array::<M>(
        c,
        (entry_point!(), ME_READABLE),
        eventIndicators,
        ni,
        Instance::get_event_indicators,
    )
}

/// # Safety
/// As for every function taking an instance; `x` holds `nx` values.
pub unsafe extern "C" fn fmi2GetContinuousStates<M: FmuModel>(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    read_array::<M>(
        c,
        (entry_point!(), ME_READABLE),
        x,
        nx,
        Instance::get_continuous_states,
    )
}

/// # Safety
/// As for every function taking an instance; `x_nominal` holds `nx` values.
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates<M: FmuModel>(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    read_array::<M>(
        c,
        (entry_point!(), NOMINALS),
        x_nominal,
        nx,
        Instance::get_nominals,
    )
}

/// The body of the Model Exchange functions that fill an array of the master's: the
/// derivatives, event indicators, states and nominals, in both standards.
///
/// # Safety
/// `out` holds `n` values.
pub(crate) unsafe fn read_array<M: FmuModel>(
    c: fmi2Component,
    (function, allowed): (&'static str, Allowed),
    out: *mut fmi2Real,
    n: usize,
    read: fn(&Instance<M>, &mut [f64]) -> Outcome,
) -> fmi2Status {
    guard::<M>(c, function, allowed, |inst| {
        read(inst, c_array_mut(out, n, "the array")?)
    })
}

/// The body of `fmi2SetContinuousStates` and `fmi3SetContinuousStates`.
///
/// # Safety
/// `values` holds `n` values.
pub(crate) unsafe fn write_array<M: FmuModel>(
    c: fmi2Component,
    (function, allowed): (&'static str, Allowed),
    values: *const fmi2Real,
    n: usize,
    write: fn(&mut Instance<M>, &[f64]) -> Outcome,
) -> fmi2Status {
    guard::<M>(c, function, allowed, |inst| {
        write(inst, c_array(values, n, "the array")?)
    })
}
