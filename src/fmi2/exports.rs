// The exported FMI 2.0 functions of one FMU, for the model type `Model` that the including
// crate defines: `type Model = ...; include!(".../src/fmi2/exports.rs");`. Written once for
// both FMUs (fmus/wheelset, fmus/bogie_frame) and the Rust tests; each function only hands
// its arguments to the generic implementation in `wheelset_hunting::fmi2::api`. The safety
// contract of each is that of the standard, stated at that implementation.
//
// An `include!`d file rather than a macro: cbindgen reads it as it is to write
// include/wheelset_hunting.h, and rustfmt formats it (scripts/test.sh checks it).

use std::ffi::c_char;

use wheelset_hunting::fmi2::api;
#[allow(unused_imports)]
use wheelset_hunting::fmi2::types::*;

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    api::fmi2GetTypesPlatform()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    api::fmi2GetVersion()
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    api::fmi2Instantiate::<Model>(
        instanceName,
        fmuType,
        fmuGUID,
        fmuResourceLocation,
        functions,
        visible,
        loggingOn,
    )
}

/// Frees the instance and every FMU state it handed out that the master has not freed. A
/// pointer that is not a live instance of this FMU (NULL, freed already, another FMU's) is
/// ignored. Called from inside a callback of the instance, it takes effect when the running
/// call returns.
///
/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    api::fmi2FreeInstance::<Model>(c)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    api::fmi2SetDebugLogging::<Model>(c, loggingOn, nCategories, categories)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    api::fmi2SetupExperiment::<Model>(
        c,
        toleranceDefined,
        tolerance,
        startTime,
        stopTimeDefined,
        stopTime,
    )
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    api::fmi2EnterInitializationMode::<Model>(c)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    api::fmi2ExitInitializationMode::<Model>(c)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    api::fmi2Terminate::<Model>(c)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    api::fmi2Reset::<Model>(c)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    api::fmi2GetReal::<Model>(c, vr, nvr, value)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    api::fmi2SetReal::<Model>(c, vr, nvr, value)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    api::fmi2GetInteger::<Model>(c, vr, nvr, value)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    api::fmi2GetBoolean::<Model>(c, vr, nvr, value)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    api::fmi2GetString::<Model>(c, vr, nvr, value)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    api::fmi2SetInteger::<Model>(c, vr, nvr, value)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    api::fmi2SetBoolean::<Model>(c, vr, nvr, value)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    api::fmi2SetString::<Model>(c, vr, nvr, value)
}

/// FMU states belong to the instance that made them. `*FMUstate` must be NULL (a new state is
/// made) or a live state of this instance (it is overwritten); anything else gets fmi2Error
/// and is neither read nor written.
///
/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    api::fmi2GetFMUstate::<Model>(c, FMUstate)
}

/// `FMUstate` must be a live state of this instance; any other pointer (freed, copied after a
/// free, another instance's or FMU's) gets fmi2Error and nothing is read through it. States
/// travel between instances and processes as bytes (fmi2SerializeFMUstate).
///
/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    api::fmi2SetFMUstate::<Model>(c, FMUstate)
}

/// Frees a live state of this instance and sets `*FMUstate` to NULL; NULL is a no-op; any
/// other pointer gets fmi2Error and is left as it is.
///
/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    api::fmi2FreeFMUstate::<Model>(c, FMUstate)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    api::fmi2SerializedFMUstateSize::<Model>(c, FMUstate, size)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    api::fmi2SerializeFMUstate::<Model>(c, FMUstate, serializedState, size)
}

/// Checks the bytes (header, GUID, checksum, and every field for consistency with this
/// instance's interface) before anything is stored. `*FMUstate` must be NULL (a new state is
/// made) or a live state of this instance (it is overwritten); anything else gets fmi2Error
/// and is neither read nor written. A refusal changes nothing.
///
/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    api::fmi2DeSerializeFMUstate::<Model>(c, serializedState, size, FMUstate)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    api::fmi2GetDirectionalDerivative::<Model>(
        c,
        vUnknown_ref,
        nUnknown,
        vKnown_ref,
        nKnown,
        dvKnown,
        dvUnknown,
    )
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    api::fmi2SetRealInputDerivatives::<Model>(c, vr, nvr, order, value)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    api::fmi2GetRealOutputDerivatives::<Model>(c, vr, nvr, order, value)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    api::fmi2DoStep::<Model>(
        c,
        currentCommunicationPoint,
        communicationStepSize,
        noSetFMUStatePriorToCurrentPoint,
    )
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    api::fmi2CancelStep::<Model>(c)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    api::fmi2GetStatus::<Model>(c, s, value)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    api::fmi2GetRealStatus::<Model>(c, s, value)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    api::fmi2GetIntegerStatus::<Model>(c, s, value)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    api::fmi2GetBooleanStatus::<Model>(c, s, value)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    api::fmi2GetStringStatus::<Model>(c, s, value)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    api::fmi2EnterEventMode::<Model>(c)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: fmi2Component,
    eventInfo: *mut fmi2EventInfo,
) -> fmi2Status {
    api::fmi2NewDiscreteStates::<Model>(c, eventInfo)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    api::fmi2EnterContinuousTimeMode::<Model>(c)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    api::fmi2CompletedIntegratorStep::<Model>(
        c,
        noSetFMUStatePriorToCurrentPoint,
        enterEventMode,
        terminateSimulation,
    )
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    api::fmi2SetTime::<Model>(c, time)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    api::fmi2SetContinuousStates::<Model>(c, x, nx)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    api::fmi2GetDerivatives::<Model>(c, derivatives, nx)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: fmi2Component,
    eventIndicators: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    api::fmi2GetEventIndicators::<Model>(c, eventIndicators, ni)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    api::fmi2GetContinuousStates::<Model>(c, x, nx)
}

/// # Safety
/// The FMI 2.0 standard's contract for the caller; see `wheelset_hunting::fmi2::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    api::fmi2GetNominalsOfContinuousStates::<Model>(c, x_nominal, nx)
}
