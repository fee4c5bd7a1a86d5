// The exported FMI 3.0 functions of one FMU, for the model type `Model` that the including
// crate defines, as `exports.rs` of FMI 2.0 does: both files are included into the same
// library, which so serves both editions. Each function only hands its arguments to the
// generic implementation in `wheelset_hunting::fmi3::api`; the safety contract of each is
// that of the standard, stated at that implementation.

use wheelset_hunting::fmi3::api as api3;
#[allow(unused_imports)]
use wheelset_hunting::fmi3::types::*;

#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const std::ffi::c_char {
    api3::fmi3GetVersion()
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    api3::fmi3SetDebugLogging::<Model>(instance, loggingOn, nCategories, categories)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    api3::fmi3InstantiateModelExchange::<Model>(
        instanceName,
        instantiationToken,
        resourcePath,
        visible,
        loggingOn,
        instanceEnvironment,
        logMessage,
    )
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[allow(clippy::too_many_arguments)]
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    earlyReturnAllowed: fmi3Boolean,
    requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    api3::fmi3InstantiateCoSimulation::<Model>(
        instanceName,
        instantiationToken,
        resourcePath,
        visible,
        loggingOn,
        eventModeUsed,
        earlyReturnAllowed,
        requiredIntermediateVariables,
        nRequiredIntermediateVariables,
        instanceEnvironment,
        logMessage,
        intermediateUpdate,
    )
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[allow(clippy::too_many_arguments)]
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    clockUpdate: fmi3ClockUpdateCallback,
    lockPreemption: fmi3LockPreemptionCallback,
    unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    api3::fmi3InstantiateScheduledExecution::<Model>(
        instanceName,
        instantiationToken,
        resourcePath,
        visible,
        loggingOn,
        instanceEnvironment,
        logMessage,
        clockUpdate,
        lockPreemption,
        unlockPreemption,
    )
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    api3::fmi3FreeInstance::<Model>(instance)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    api3::fmi3EnterInitializationMode::<Model>(
        instance,
        toleranceDefined,
        tolerance,
        startTime,
        stopTimeDefined,
        stopTime,
    )
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    api3::fmi3ExitInitializationMode::<Model>(instance)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
    api3::fmi3EnterEventMode::<Model>(instance)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    api3::fmi3Terminate::<Model>(instance)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    api3::fmi3Reset::<Model>(instance)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3GetFloat64::<Model>(instance, valueReferences, nValueReferences, values, nValues)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3SetFloat64::<Model>(instance, valueReferences, nValueReferences, values, nValues)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *mut usize,
    values: *mut fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3GetBinary::<Model>(
        instance,
        valueReferences,
        nValueReferences,
        valueSizes,
        values,
        nValues,
    )
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *const usize,
    values: *const fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3SetBinary::<Model>(
        instance,
        valueReferences,
        nValueReferences,
        valueSizes,
        values,
        nValues,
    )
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Clock,
) -> fmi3Status {
    api3::fmi3GetClock::<Model>(instance, valueReferences, nValueReferences, values)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Clock,
) -> fmi3Status {
    api3::fmi3SetClock::<Model>(instance, valueReferences, nValueReferences, values)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    instance: fmi3Instance,
    valueReference: fmi3ValueReference,
    nDependencies: *mut usize,
) -> fmi3Status {
    api3::fmi3GetNumberOfVariableDependencies::<Model>(instance, valueReference, nDependencies)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    instance: fmi3Instance,
    dependent: fmi3ValueReference,
    elementIndicesOfDependent: *mut usize,
    independents: *mut fmi3ValueReference,
    elementIndicesOfIndependents: *mut usize,
    dependencyKinds: *mut fmi3DependencyKind,
    nDependencies: usize,
) -> fmi3Status {
    api3::fmi3GetVariableDependencies::<Model>(
        instance,
        dependent,
        elementIndicesOfDependent,
        independents,
        elementIndicesOfIndependents,
        dependencyKinds,
        nDependencies,
    )
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    api3::fmi3GetFMUState::<Model>(instance, FMUState)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
) -> fmi3Status {
    api3::fmi3SetFMUState::<Model>(instance, FMUState)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    api3::fmi3FreeFMUState::<Model>(instance, FMUState)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    api3::fmi3SerializedFMUStateSize::<Model>(instance, FMUState, size)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    api3::fmi3SerializeFMUState::<Model>(instance, FMUState, serializedState, size)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    api3::fmi3DeserializeFMUState::<Model>(instance, serializedState, size, FMUState)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[allow(clippy::too_many_arguments)]
#[no_mangle]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> fmi3Status {
    api3::fmi3GetDirectionalDerivative::<Model>(
        instance,
        unknowns,
        nUnknowns,
        knowns,
        nKnowns,
        seed,
        nSeed,
        sensitivity,
        nSensitivity,
    )
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[allow(clippy::too_many_arguments)]
#[no_mangle]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> fmi3Status {
    api3::fmi3GetAdjointDerivative::<Model>(
        instance,
        unknowns,
        nUnknowns,
        knowns,
        nKnowns,
        seed,
        nSeed,
        sensitivity,
        nSensitivity,
    )
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    api3::fmi3EnterConfigurationMode::<Model>(instance)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    api3::fmi3ExitConfigurationMode::<Model>(instance)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetIntervalDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    intervals: *mut fmi3Float64,
    qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status {
    api3::fmi3GetIntervalDecimal::<Model>(
        instance,
        valueReferences,
        nValueReferences,
        intervals,
        qualifiers,
    )
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetIntervalFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *mut fmi3UInt64,
    resolutions: *mut fmi3UInt64,
    qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status {
    api3::fmi3GetIntervalFraction::<Model>(
        instance,
        valueReferences,
        nValueReferences,
        counters,
        resolutions,
        qualifiers,
    )
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetShiftDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    shifts: *mut fmi3Float64,
) -> fmi3Status {
    api3::fmi3GetShiftDecimal::<Model>(instance, valueReferences, nValueReferences, shifts)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetShiftFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *mut fmi3UInt64,
    resolutions: *mut fmi3UInt64,
) -> fmi3Status {
    api3::fmi3GetShiftFraction::<Model>(
        instance,
        valueReferences,
        nValueReferences,
        counters,
        resolutions,
    )
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetIntervalDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    intervals: *const fmi3Float64,
) -> fmi3Status {
    api3::fmi3SetIntervalDecimal::<Model>(instance, valueReferences, nValueReferences, intervals)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetIntervalFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *const fmi3UInt64,
    resolutions: *const fmi3UInt64,
) -> fmi3Status {
    api3::fmi3SetIntervalFraction::<Model>(
        instance,
        valueReferences,
        nValueReferences,
        counters,
        resolutions,
    )
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetShiftDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    shifts: *const fmi3Float64,
) -> fmi3Status {
    api3::fmi3SetShiftDecimal::<Model>(instance, valueReferences, nValueReferences, shifts)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetShiftFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *const fmi3UInt64,
    resolutions: *const fmi3UInt64,
) -> fmi3Status {
    api3::fmi3SetShiftFraction::<Model>(
        instance,
        valueReferences,
        nValueReferences,
        counters,
        resolutions,
    )
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(instance: fmi3Instance) -> fmi3Status {
    api3::fmi3EvaluateDiscreteStates::<Model>(instance)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    instance: fmi3Instance,
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut fmi3Float64,
) -> fmi3Status {
    api3::fmi3UpdateDiscreteStates::<Model>(
        instance,
        discreteStatesNeedUpdate,
        terminateSimulation,
        nominalsOfContinuousStatesChanged,
        valuesOfContinuousStatesChanged,
        nextEventTimeDefined,
        nextEventTime,
    )
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status {
    api3::fmi3EnterContinuousTimeMode::<Model>(instance)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    instance: fmi3Instance,
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    api3::fmi3CompletedIntegratorStep::<Model>(
        instance,
        noSetFMUStatePriorToCurrentPoint,
        enterEventMode,
        terminateSimulation,
    )
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    api3::fmi3SetTime::<Model>(instance, time)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *const fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    api3::fmi3SetContinuousStates::<Model>(instance, continuousStates, nContinuousStates)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    instance: fmi3Instance,
    derivatives: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    api3::fmi3GetContinuousStateDerivatives::<Model>(instance, derivatives, nContinuousStates)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetEventIndicators(
    instance: fmi3Instance,
    eventIndicators: *mut fmi3Float64,
    nEventIndicators: usize,
) -> fmi3Status {
    api3::fmi3GetEventIndicators::<Model>(instance, eventIndicators, nEventIndicators)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    api3::fmi3GetContinuousStates::<Model>(instance, continuousStates, nContinuousStates)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    instance: fmi3Instance,
    nominals: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    api3::fmi3GetNominalsOfContinuousStates::<Model>(instance, nominals, nContinuousStates)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
    instance: fmi3Instance,
    nEventIndicators: *mut usize,
) -> fmi3Status {
    api3::fmi3GetNumberOfEventIndicators::<Model>(instance, nEventIndicators)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
    instance: fmi3Instance,
    nContinuousStates: *mut usize,
) -> fmi3Status {
    api3::fmi3GetNumberOfContinuousStates::<Model>(instance, nContinuousStates)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status {
    api3::fmi3EnterStepMode::<Model>(instance)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3GetOutputDerivatives::<Model>(
        instance,
        valueReferences,
        nValueReferences,
        orders,
        values,
        nValues,
    )
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[allow(clippy::too_many_arguments)]
#[no_mangle]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    api3::fmi3DoStep::<Model>(
        instance,
        currentCommunicationPoint,
        communicationStepSize,
        noSetFMUStatePriorToCurrentPoint,
        eventHandlingNeeded,
        terminateSimulation,
        earlyReturn,
        lastSuccessfulTime,
    )
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float32,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3GetFloat32::<Model>(instance, valueReferences, nValueReferences, values, nValues)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float32,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3SetFloat32::<Model>(instance, valueReferences, nValueReferences, values, nValues)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int8,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3GetInt8::<Model>(instance, valueReferences, nValueReferences, values, nValues)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int8,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3SetInt8::<Model>(instance, valueReferences, nValueReferences, values, nValues)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt8,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3GetUInt8::<Model>(instance, valueReferences, nValueReferences, values, nValues)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt8,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3SetUInt8::<Model>(instance, valueReferences, nValueReferences, values, nValues)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int16,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3GetInt16::<Model>(instance, valueReferences, nValueReferences, values, nValues)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int16,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3SetInt16::<Model>(instance, valueReferences, nValueReferences, values, nValues)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt16,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3GetUInt16::<Model>(instance, valueReferences, nValueReferences, values, nValues)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt16,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3SetUInt16::<Model>(instance, valueReferences, nValueReferences, values, nValues)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3GetInt32::<Model>(instance, valueReferences, nValueReferences, values, nValues)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3SetInt32::<Model>(instance, valueReferences, nValueReferences, values, nValues)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt32,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3GetUInt32::<Model>(instance, valueReferences, nValueReferences, values, nValues)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt32,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3SetUInt32::<Model>(instance, valueReferences, nValueReferences, values, nValues)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int64,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3GetInt64::<Model>(instance, valueReferences, nValueReferences, values, nValues)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int64,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3SetInt64::<Model>(instance, valueReferences, nValueReferences, values, nValues)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt64,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3GetUInt64::<Model>(instance, valueReferences, nValueReferences, values, nValues)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt64,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3SetUInt64::<Model>(instance, valueReferences, nValueReferences, values, nValues)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3GetBoolean::<Model>(instance, valueReferences, nValueReferences, values, nValues)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3SetBoolean::<Model>(instance, valueReferences, nValueReferences, values, nValues)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3String,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3GetString::<Model>(instance, valueReferences, nValueReferences, values, nValues)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3String,
    nValues: usize,
) -> fmi3Status {
    api3::fmi3SetString::<Model>(instance, valueReferences, nValueReferences, values, nValues)
}

/// # Safety
/// The FMI 3.0 standard's contract for the caller; see `wheelset_hunting::fmi3::api`.
#[no_mangle]
pub unsafe extern "C" fn fmi3ActivateModelPartition(
    instance: fmi3Instance,
    clockReference: fmi3ValueReference,
    activationTime: fmi3Float64,
) -> fmi3Status {
    api3::fmi3ActivateModelPartition::<Model>(instance, clockReference, activationTime)
}
