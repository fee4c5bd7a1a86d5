//! The FMI 3.0 functions (common, Co-Simulation and Model Exchange interfaces), each written
//! once inside [`entry_points!`](crate::entry_points): generic over the model here, and
//! exported under the standard's names for one model by `export_fmi3!(Model)`. They share
//! the instance, the guard and the bodies of [`crate::fmi::calls`] with FMI 2.0; what is here
//! is what FMI 3.0 does differently: its arguments, its state table, and the functions FMI
//! 2.0 lacks.
//!
//! Where each function may be called follows the state machine of the standard (section
//! 2.3), with the masks of the Reference FMUs (`fmi3Functions.c`) as the reading of it, for
//! an FMU without clocks, structural parameters, intermediate update or event mode in
//! Co-Simulation. Getters also answer in the error state, for diagnosis, as in FMI 2.0.
#![allow(non_snake_case, non_upper_case_globals)]

use std::ffi::{c_char, CStr};

use super::model_description::TIME_REFERENCE;
use super::types::*;
use crate::fmi::base::{Allowed, Failure, Kind, Outcome, State, States, Status, Version};
use crate::fmi::calls::{
    completed_integrator_step, deserialize_state, free_fmu_state, get_fmu_state, get_values,
    instance_name, instantiate, no_values, no_variables_of_type, output_derivatives, read_array,
    scalars, serialize_state, serialized_size, set_debug_logging, set_fmu_state, set_values,
    unsupported, write_array,
};
use crate::fmi::guard::{self, c_array, c_array_mut, entry_point, guard, write_out};
use crate::fmi::instance::{Instance, Product};
use crate::fmi::logging::{Logger, MasterLogger, Sink};
use crate::fmi::model::{by_reference, FmuModel};
use crate::fmi::table::{initial_dependencies, run_time_dependencies};

use State::{
    ContinuousTimeMode as Cont, Error as E, EventMode as Ev, InitializationMode as Init,
    Instantiated as I, StepComplete as Step, StepFailed as Discarded, Terminated as T,
};

const ANY: Allowed = Allowed::EVERY_STATE.fmi3();
const ONLY_INSTANTIATED: Allowed = Allowed::both(States::of(&[I])).fmi3();
const ONLY_INITIALIZATION: Allowed = Allowed::both(States::of(&[Init])).fmi3();
const TERMINABLE: Allowed =
    Allowed::new(States::of(&[Step, Discarded]), States::of(&[Ev, Cont])).fmi3();
const WRITABLE: Allowed = Allowed::new(
    States::of(&[I, Init, Step]),
    States::of(&[I, Init, Ev, Cont]),
)
.fmi3();
const DERIVATIVES: Allowed = Allowed::new(
    States::of(&[Init, Step, Discarded, T, E]),
    States::of(&[Init, Ev, Cont, T, E]),
)
.fmi3();
const NEVER: Allowed = Allowed::both(States::NONE).fmi3();
// Co-Simulation only.
const STEPPING: Allowed = Allowed::co_simulation(States::of(&[Step])).fmi3();
const OUTPUT_DERIVATIVES: Allowed =
    Allowed::co_simulation(States::of(&[Step, Discarded, T, E])).fmi3();
// Model Exchange only.
const EVENT: Allowed = Allowed::model_exchange(States::of(&[Ev])).fmi3();
const CONTINUOUS: Allowed = Allowed::model_exchange(States::of(&[Cont])).fmi3();
const EVENT_OR_CONTINUOUS: Allowed = Allowed::model_exchange(States::of(&[Ev, Cont])).fmi3();
const ME_READABLE: Allowed = Allowed::model_exchange(States::of(&[Init, Ev, Cont, T, E])).fmi3();

/// `fmi3LogMessageCallback` takes the message as it is (FMI 3.0 has no format strings).
impl Sink for MasterLogger<fmi3LogMessageCallback> {
    fn send(&self, status: Status, _instance_name: &CStr, category: &CStr, message: &CStr) {
        let Some(log_message) = self.callback else {
            return;
        };
        // SAFETY: the master gave this callback for this instance; all strings are
        // NUL-terminated and outlive the call.
        unsafe {
            log_message(
                self.environment,
                status.into(),
                category.as_ptr(),
                message.as_ptr(),
            )
        }
    }
}

/// The logger of an instance made by FMI 3.0 functions.
///
/// # Safety
/// `instanceName` is NULL or NUL-terminated.
unsafe fn logger(
    instanceName: fmi3String,
    loggingOn: fmi3Boolean,
    environment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> Logger {
    let sink = MasterLogger {
        callback: logMessage,
        environment,
    };
    Logger::new(Box::new(sink), &instance_name(instanceName), loggingOn)
}

/// Reads one Float64: the independent variable `time`, or a variable of the table.
fn get_one<M: FmuModel>(inst: &Instance<M>, vr: u32, out: &mut f64) -> Outcome {
    if vr == TIME_REFERENCE {
        *out = inst.sim.time;
        return Ok(Status::Ok);
    }
    inst.get(std::slice::from_ref(&vr), std::slice::from_mut(out))
}

/// The getters and setters of the types this FMU has no variables of: every value
/// reference is unknown to them. One row per type, `get set C-type, "name";`, after the `$`
/// that [`entry_points!`](crate::entry_points) hands on; their exports are
/// `export_fmi3_absent_types!`.
macro_rules! absent_types {
    ($d:tt $($get:ident $set:ident $type:ty, $kind:literal;)*) => {
        crate::entry_points! { $d export_fmi3_absent_types, fmi3_absent_types, fmi3; $(
            /// # Safety
            /// `valueReferences` holds `nValueReferences` elements, `values` `nValues`.
            pub unsafe extern "C" fn $get(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *mut $type,
                nValues: usize,
            ) -> fmi3Status {
                no_values::<M, _, _>(
                    instance,
                    (entry_point!(), ANY),
                    valueReferences,
                    (nValueReferences, nValues),
                    values.cast_const(),
                    $kind,
                )
            }

            /// # Safety
            /// `valueReferences` holds `nValueReferences` elements, `values` `nValues`.
            pub unsafe extern "C" fn $set(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *const $type,
                nValues: usize,
            ) -> fmi3Status {
                no_values::<M, _, _>(
                    instance,
                    (entry_point!(), WRITABLE),
                    valueReferences,
                    (nValueReferences, nValues),
                    values,
                    $kind,
                )
            }
        )* }
    };
}

absent_types! { $
    fmi3GetFloat32 fmi3SetFloat32 fmi3Float32, "Float32";
    fmi3GetInt8 fmi3SetInt8 fmi3Int8, "Int8";
    fmi3GetUInt8 fmi3SetUInt8 fmi3UInt8, "UInt8";
    fmi3GetInt16 fmi3SetInt16 fmi3Int16, "Int16";
    fmi3GetUInt16 fmi3SetUInt16 fmi3UInt16, "UInt16";
    fmi3GetUInt32 fmi3SetUInt32 fmi3UInt32, "UInt32";
    fmi3GetInt64 fmi3SetInt64 fmi3Int64, "Int64";
    fmi3GetUInt64 fmi3SetUInt64 fmi3UInt64, "UInt64";
    fmi3GetBoolean fmi3SetBoolean fmi3Boolean, "Boolean";
    fmi3GetString fmi3SetString fmi3String, "String";
}

/// Exports the FMI 3.0 functions under the standard's names for one model.
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        $crate::export_fmi3_functions!($model);
        $crate::export_fmi3_absent_types!($model);
        $crate::export_fmi3_clocks!($model);
    };
}

/// The dependencies `ModelStructure` declares for `vr`, as value references: before
/// `fmi3ExitInitializationMode` those of an `InitialUnknown`, after it those of an
/// `Output`, a `ContinuousStateDerivative` or an `EventIndicator` (the standard's
/// "initial" and "runtime" dependencies).
fn dependencies<M: FmuModel>(vr: u32, state: State) -> Result<Vec<u32>, Failure> {
    let var = by_reference::<M>(vr)
        .ok_or_else(|| Failure::rejected(format!("unknown value reference {vr}")))?;
    let initial = matches!(state, State::Instantiated | State::InitializationMode);
    let found = if initial {
        if !var.is_initial_unknown() {
            return Err(Failure::rejected(format!(
                "{} is not an InitialUnknown: before fmi3ExitInitializationMode only those have \
                 dependencies in ModelStructure",
                var.name
            )));
        }
        initial_dependencies(var)
    } else {
        if var.jacobian.is_none() && var.event_indicator.is_none() {
            return Err(Failure::rejected(format!(
                "{} is neither an output, a state derivative nor an event indicator: after \
                 fmi3ExitInitializationMode ModelStructure lists no dependencies of it",
                var.name
            )));
        }
        run_time_dependencies(var)
    };
    let table = M::variables();
    Ok(found.into_iter().map(|i| table[i].vr).collect())
}

/// The body of both derivative functions: `seed` has one value per known (directional) or
/// per unknown (adjoint), `sensitivity` one per unknown or per known.
///
/// # Safety
/// The arrays hold the lengths given.
#[allow(clippy::too_many_arguments)]
unsafe fn jacobian_product<M: FmuModel>(
    instance: fmi3Instance,
    function: &'static str,
    (unknowns, nUnknowns): (*const fmi3ValueReference, usize),
    (knowns, nKnowns): (*const fmi3ValueReference, usize),
    (seed, nSeed): (*const fmi3Float64, usize),
    (sensitivity, nSensitivity): (*mut fmi3Float64, usize),
    (n_seed, n_sensitivity): (usize, usize),
    product: Product,
) -> fmi3Status {
    guard::<M, _>(instance, function, DERIVATIVES, |inst| {
        if (nSeed, nSensitivity) != (n_seed, n_sensitivity) {
            return Err(Failure::rejected(format!(
                "nSeed = {nSeed} and nSensitivity = {nSensitivity}; with {nUnknowns} unknowns \
                 and {nKnowns} knowns (all scalars) they must be {n_seed} and {n_sensitivity}"
            )));
        }
        let unknowns = c_array(unknowns, nUnknowns, "unknowns")?;
        let knowns = c_array(knowns, nKnowns, "knowns")?;
        let seed = c_array(seed, nSeed, "seed")?;
        let out = c_array_mut(sensitivity, nSensitivity, "sensitivity")?;
        inst.jacobian_product(product, (unknowns, knowns), seed, out)
    })
}

/// The clock functions: this FMU has no clocks, so any value reference is unknown.
///
/// # Safety
/// `valueReferences` holds `nValueReferences` elements.
unsafe fn no_clocks<M: FmuModel>(
    instance: fmi3Instance,
    function: &'static str,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
) -> fmi3Status {
    guard::<M, _>(instance, function, ANY, |_| {
        no_variables_of_type(
            "Clock",
            c_array(valueReferences, nValueReferences, "valueReferences")?,
        )
    })
}

/// The interval and shift functions of clocks, which this FMU has not: each takes the clocks'
/// references, then the arguments of its row (unread), and refuses any reference
/// ([`no_clocks`]). One row per function, `name(arguments);`, after the `$` that
/// [`entry_points!`](crate::entry_points) hands on; their exports are `export_fmi3_clocks!`.
macro_rules! clock_functions {
    ($d:tt $($name:ident($($extra:tt)*);)*) => {
        crate::entry_points! { $d export_fmi3_clocks, fmi3_clocks, fmi3; $(
            /// # Safety
            /// `valueReferences` holds `nValueReferences` elements.
            #[allow(unused_variables)]
            pub unsafe extern "C" fn $name(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                $($extra)*
            ) -> fmi3Status {
                no_clocks::<M>(instance, entry_point!(), valueReferences, nValueReferences)
            }
        )* }
    };
}

clock_functions! { $
    fmi3GetIntervalDecimal(intervals: *mut fmi3Float64, qualifiers: *mut fmi3IntervalQualifier);
    fmi3GetIntervalFraction(
        counters: *mut fmi3UInt64,
        resolutions: *mut fmi3UInt64,
        qualifiers: *mut fmi3IntervalQualifier
    );
    fmi3GetShiftDecimal(shifts: *mut fmi3Float64);
    fmi3GetShiftFraction(counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64);
    fmi3SetIntervalDecimal(intervals: *const fmi3Float64);
    fmi3SetIntervalFraction(counters: *const fmi3UInt64, resolutions: *const fmi3UInt64);
    fmi3SetShiftDecimal(shifts: *const fmi3Float64);
    fmi3SetShiftFraction(counters: *const fmi3UInt64, resolutions: *const fmi3UInt64);
}

crate::entry_points! { $ export_fmi3_functions, fmi3, fmi3;
    /// # Safety
    /// None: it takes no argument.
    pub unsafe extern "C" fn fmi3GetVersion() -> *const c_char {
        c"3.0".as_ptr()
    }

    /// # Safety
    /// As for every function taking an instance; `categories` holds `nCategories` strings.
    pub unsafe extern "C" fn fmi3SetDebugLogging(
        instance: fmi3Instance,
        loggingOn: fmi3Boolean,
        nCategories: usize,
        categories: *const fmi3String,
    ) -> fmi3Status {
        set_debug_logging::<M, _>(
            instance,
            (entry_point!(), ANY),
            loggingOn,
            nCategories,
            categories,
        )
    }

    /// # Safety
    /// The strings are NULL or NUL-terminated; `logMessage` is NULL or a function of the master.
    pub unsafe extern "C" fn fmi3InstantiateModelExchange(
        instanceName: fmi3String,
        instantiationToken: fmi3String,
        resourcePath: fmi3String,
        visible: fmi3Boolean,
        loggingOn: fmi3Boolean,
        instanceEnvironment: fmi3InstanceEnvironment,
        logMessage: fmi3LogMessageCallback,
    ) -> fmi3Instance {
        let _ = (resourcePath, visible);
        instantiate::<M>(
            (entry_point!(), Version::Fmi3),
            instanceName,
            ("instantiationToken", instantiationToken),
            logger(instanceName, loggingOn, instanceEnvironment, logMessage),
            Ok(Kind::ModelExchange),
        )
    }

    /// # Safety
    /// The strings are NULL or NUL-terminated; `logMessage` is NULL or a function of the master.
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
        // No early return and no intermediate update (providesIntermediateUpdate="false"): the
        // FMU never calls intermediateUpdate, and no variable is available during a step.
        let _ = (
            resourcePath,
            visible,
            earlyReturnAllowed,
            intermediateUpdate,
        );
        let _ = (
            requiredIntermediateVariables,
            nRequiredIntermediateVariables,
        );
        let kind = if eventModeUsed {
            Err(
                "eventModeUsed is true, but this FMU has no Event Mode in Co-Simulation \
                 (hasEventMode=\"false\"): instantiate it with eventModeUsed = false"
                    .to_string(),
            )
        } else {
            Ok(Kind::CoSimulation)
        };
        instantiate::<M>(
            (entry_point!(), Version::Fmi3),
            instanceName,
            ("instantiationToken", instantiationToken),
            logger(instanceName, loggingOn, instanceEnvironment, logMessage),
            kind,
        )
    }

    /// Scheduled Execution is not an interface of this FMU: the call is logged and NULL returned.
    ///
    /// # Safety
    /// The strings are NULL or NUL-terminated; `logMessage` is NULL or a function of the master.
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
        let _ = (
            resourcePath,
            visible,
            clockUpdate,
            lockPreemption,
            unlockPreemption,
        );
        instantiate::<M>(
            (entry_point!(), Version::Fmi3),
            instanceName,
            ("instantiationToken", instantiationToken),
            logger(instanceName, loggingOn, instanceEnvironment, logMessage),
            Err(
                "Scheduled Execution is not an interface of this FMU (see modelDescription.xml)"
                    .to_string(),
            ),
        )
    }

    /// # Safety
    /// None beyond the standard's: the pointer is looked up, not trusted.
    pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
        guard::free::<M>(instance, Version::Fmi3)
    }

    /// `fmi2SetupExperiment` and `fmi2EnterInitializationMode` in one call.
    ///
    /// # Safety
    /// As for every function taking an instance.
    pub unsafe extern "C" fn fmi3EnterInitializationMode(
        instance: fmi3Instance,
        toleranceDefined: fmi3Boolean,
        tolerance: fmi3Float64,
        startTime: fmi3Float64,
        stopTimeDefined: fmi3Boolean,
        stopTime: fmi3Float64,
    ) -> fmi3Status {
        guard::<M, _>(instance, entry_point!(), ONLY_INSTANTIATED, |inst| {
            let setup = inst.setup_experiment(
                toleranceDefined.then_some(tolerance),
                startTime,
                stopTimeDefined.then_some(stopTime),
            )?;
            inst.enter_initialization_mode()?;
            Ok(setup)
        })
    }

    /// # Safety
    /// As for every function taking an instance.
    pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
        guard::<M, _>(instance, entry_point!(), ONLY_INITIALIZATION, |inst| {
            inst.exit_initialization_mode()
        })
    }

    /// # Safety
    /// As for every function taking an instance.
    pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
        guard::<M, _>(instance, entry_point!(), CONTINUOUS, |inst| {
            inst.enter_mode(State::EventMode)
        })
    }

    /// # Safety
    /// As for every function taking an instance.
    pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
        guard::<M, _>(instance, entry_point!(), TERMINABLE, |inst| {
            inst.terminate()
        })
    }

    /// # Safety
    /// As for every function taking an instance.
    pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
        guard::<M, _>(instance, entry_point!(), ANY, |inst| inst.reset())
    }

    /// # Safety
    /// `valueReferences` holds `nValueReferences` elements, `values` `nValues`.
    pub unsafe extern "C" fn fmi3GetFloat64(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3Float64,
        nValues: usize,
    ) -> fmi3Status {
        guard::<M, _>(instance, entry_point!(), ANY, |inst| {
            scalars(nValueReferences, nValues)?;
            let refs = c_array(valueReferences, nValueReferences, "valueReferences")?;
            let out = c_array_mut(values, nValues, "values")?;
            let mut status = Status::Ok;
            for (vr, value) in refs.iter().zip(out.iter_mut()) {
                status = status.max(get_one(inst, *vr, value)?);
            }
            Ok(status)
        })
    }

    /// # Safety
    /// `valueReferences` holds `nValueReferences` elements, `values` `nValues`.
    pub unsafe extern "C" fn fmi3SetFloat64(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3Float64,
        nValues: usize,
    ) -> fmi3Status {
        guard::<M, _>(instance, entry_point!(), WRITABLE, |inst| {
            scalars(nValueReferences, nValues)?;
            let refs = c_array(valueReferences, nValueReferences, "valueReferences")?;
            if refs.contains(&TIME_REFERENCE) {
                return Err(Failure::rejected(
                    "time is the independent variable: the master sets it with fmi3SetTime \
                     (Model Exchange) or advances it with fmi3DoStep",
                ));
            }
            inst.set(refs, c_array(values, nValues, "values")?)
        })
    }

    /// # Safety
    /// `valueReferences` holds `nValueReferences` elements, `values` `nValues`.
    pub unsafe extern "C" fn fmi3GetInt32(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3Int32,
        nValues: usize,
    ) -> fmi3Status {
        get_values::<M, _, _>(
            instance,
            (entry_point!(), ANY),
            valueReferences,
            (nValueReferences, nValues),
            values,
        )
    }

    /// # Safety
    /// `valueReferences` holds `nValueReferences` elements, `values` `nValues`.
    pub unsafe extern "C" fn fmi3SetInt32(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3Int32,
        nValues: usize,
    ) -> fmi3Status {
        set_values::<M, _, _>(
            instance,
            (entry_point!(), WRITABLE),
            valueReferences,
            (nValueReferences, nValues),
            values,
        )
    }

    /// # Safety
    /// The arrays hold `nValueReferences` elements, `values` `nValues`.
    pub unsafe extern "C" fn fmi3GetBinary(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        valueSizes: *mut usize,
        values: *mut fmi3Binary,
        nValues: usize,
    ) -> fmi3Status {
        let _ = valueSizes;
        no_values::<M, _, _>(
            instance,
            (entry_point!(), ANY),
            valueReferences,
            (nValueReferences, nValues),
            values.cast_const(),
            "Binary",
        )
    }

    /// # Safety
    /// The arrays hold `nValueReferences` elements, `values` `nValues`.
    pub unsafe extern "C" fn fmi3SetBinary(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        valueSizes: *const usize,
        values: *const fmi3Binary,
        nValues: usize,
    ) -> fmi3Status {
        let _ = valueSizes;
        no_values::<M, _, _>(
            instance,
            (entry_point!(), WRITABLE),
            valueReferences,
            (nValueReferences, nValues),
            values,
            "Binary",
        )
    }

    /// # Safety
    /// The arrays hold `nValueReferences` elements.
    pub unsafe extern "C" fn fmi3GetClock(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3Clock,
    ) -> fmi3Status {
        no_values::<M, _, _>(
            instance,
            (entry_point!(), ANY),
            valueReferences,
            (nValueReferences, nValueReferences),
            values.cast_const(),
            "Clock",
        )
    }

    /// # Safety
    /// The arrays hold `nValueReferences` elements.
    pub unsafe extern "C" fn fmi3SetClock(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3Clock,
    ) -> fmi3Status {
        no_values::<M, _, _>(
            instance,
            (entry_point!(), ANY),
            valueReferences,
            (nValueReferences, nValueReferences),
            values,
            "Clock",
        )
    }

    /// # Safety
    /// `nDependencies` is valid for writes.
    pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
        instance: fmi3Instance,
        valueReference: fmi3ValueReference,
        nDependencies: *mut usize,
    ) -> fmi3Status {
        guard::<M, _>(instance, entry_point!(), ANY, |inst| {
            write_out(
                nDependencies,
                dependencies::<M>(valueReference, inst.sim.state)?.len(),
                "nDependencies",
            )?;
            Ok(Status::Ok)
        })
    }

    /// # Safety
    /// The arrays hold `nDependencies` elements.
    pub unsafe extern "C" fn fmi3GetVariableDependencies(
        instance: fmi3Instance,
        dependent: fmi3ValueReference,
        elementIndicesOfDependent: *mut usize,
        independents: *mut fmi3ValueReference,
        elementIndicesOfIndependents: *mut usize,
        dependencyKinds: *mut fmi3DependencyKind,
        nDependencies: usize,
    ) -> fmi3Status {
        guard::<M, _>(instance, entry_point!(), ANY, |inst| {
            let found = dependencies::<M>(dependent, inst.sim.state)?;
            if found.len() != nDependencies {
                return Err(Failure::rejected(format!(
                    "the variable has {} dependencies (fmi3GetNumberOfVariableDependencies), \
                     nDependencies is {nDependencies}",
                    found.len()
                )));
            }
            // Scalars: element index 0 stands for the whole variable.
            c_array_mut(
                elementIndicesOfDependent,
                nDependencies,
                "elementIndicesOfDependent",
            )?
            .fill(0);
            c_array_mut(independents, nDependencies, "independents")?.copy_from_slice(&found);
            c_array_mut(
                elementIndicesOfIndependents,
                nDependencies,
                "elementIndicesOfIndependents",
            )?
            .fill(0);
            c_array_mut(dependencyKinds, nDependencies, "dependencyKinds")?.fill(fmi3Dependent);
            Ok(Status::Ok)
        })
    }

    /// FMU states belong to the instance that made them; see `fmi2GetFMUstate`.
    ///
    /// # Safety
    /// `FMUState` is valid for reads and writes.
    pub unsafe extern "C" fn fmi3GetFMUState(
        instance: fmi3Instance,
        FMUState: *mut fmi3FMUState,
    ) -> fmi3Status {
        get_fmu_state::<M, _>(instance, (entry_point!(), ANY), FMUState)
    }

    /// # Safety
    /// None: `FMUState` is a handle, looked up, not trusted.
    pub unsafe extern "C" fn fmi3SetFMUState(
        instance: fmi3Instance,
        FMUState: fmi3FMUState,
    ) -> fmi3Status {
        set_fmu_state::<M, _>(instance, (entry_point!(), ANY), FMUState)
    }

    /// # Safety
    /// `FMUState` is valid for reads and writes.
    pub unsafe extern "C" fn fmi3FreeFMUState(
        instance: fmi3Instance,
        FMUState: *mut fmi3FMUState,
    ) -> fmi3Status {
        free_fmu_state::<M, _>(instance, (entry_point!(), ANY), FMUState)
    }

    /// # Safety
    /// `size` is valid for writes.
    pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
        instance: fmi3Instance,
        FMUState: fmi3FMUState,
        size: *mut usize,
    ) -> fmi3Status {
        serialized_size::<M, _>(instance, (entry_point!(), ANY), FMUState, size)
    }

    /// # Safety
    /// `serializedState` holds `size` bytes.
    pub unsafe extern "C" fn fmi3SerializeFMUState(
        instance: fmi3Instance,
        FMUState: fmi3FMUState,
        serializedState: *mut fmi3Byte,
        size: usize,
    ) -> fmi3Status {
        serialize_state::<M, _>(
            instance,
            (entry_point!(), ANY),
            FMUState,
            serializedState,
            size,
        )
    }

    /// The bytes are checked as in `fmi2DeSerializeFMUstate` before anything is stored.
    ///
    /// # Safety
    /// `serializedState` holds `size` bytes; `FMUState` is valid for reads and writes.
    pub unsafe extern "C" fn fmi3DeserializeFMUState(
        instance: fmi3Instance,
        serializedState: *const fmi3Byte,
        size: usize,
        FMUState: *mut fmi3FMUState,
    ) -> fmi3Status {
        deserialize_state::<M, _>(
            instance,
            (entry_point!(), ANY),
            serializedState,
            size,
            FMUState,
        )
    }

    /// `sensitivity = J * seed`, from the analytical Jacobian.
    ///
    /// # Safety
    /// The arrays hold the lengths given.
    #[allow(clippy::too_many_arguments)]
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
        jacobian_product::<M>(
            instance,
            entry_point!(),
            (unknowns, nUnknowns),
            (knowns, nKnowns),
            (seed, nSeed),
            (sensitivity, nSensitivity),
            (nKnowns, nUnknowns),
            Product::Directional,
        )
    }

    /// `sensitivity = seed^T * J`: the transposed Jacobian, one value per known.
    ///
    /// # Safety
    /// The arrays hold the lengths given.
    #[allow(clippy::too_many_arguments)]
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
        jacobian_product::<M>(
            instance,
            entry_point!(),
            (unknowns, nUnknowns),
            (knowns, nKnowns),
            (seed, nSeed),
            (sensitivity, nSensitivity),
            (nUnknowns, nKnowns),
            Product::Adjoint,
        )
    }

    /// The FMU has no structural parameters: there is no Configuration Mode to enter.
    ///
    /// # Safety
    /// As for every function taking an instance.
    pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> fmi3Status {
        guard::<M, _>(instance, entry_point!(), NEVER, |_| {
            unsupported(entry_point!())
        })
    }

    /// # Safety
    /// As for every function taking an instance.
    pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> fmi3Status {
        guard::<M, _>(instance, entry_point!(), NEVER, |_| {
            unsupported(entry_point!())
        })
    }

    /// `providesEvaluateDiscreteStates="false"`: no discrete states to evaluate.
    ///
    /// # Safety
    /// As for every function taking an instance.
    pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(instance: fmi3Instance) -> fmi3Status {
        guard::<M, _>(instance, entry_point!(), NEVER, |_| {
            unsupported(entry_point!())
        })
    }

    /// No discrete states and no time events: nothing changes at an event.
    ///
    /// # Safety
    /// The out-pointers are valid for writes.
    pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
        instance: fmi3Instance,
        discreteStatesNeedUpdate: *mut fmi3Boolean,
        terminateSimulation: *mut fmi3Boolean,
        nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
        valuesOfContinuousStatesChanged: *mut fmi3Boolean,
        nextEventTimeDefined: *mut fmi3Boolean,
        nextEventTime: *mut fmi3Float64,
    ) -> fmi3Status {
        guard::<M, _>(instance, entry_point!(), EVENT, |_| {
            for (flag, what) in [
                (discreteStatesNeedUpdate, "discreteStatesNeedUpdate"),
                (terminateSimulation, "terminateSimulation"),
                (
                    nominalsOfContinuousStatesChanged,
                    "nominalsOfContinuousStatesChanged",
                ),
                (
                    valuesOfContinuousStatesChanged,
                    "valuesOfContinuousStatesChanged",
                ),
                (nextEventTimeDefined, "nextEventTimeDefined"),
            ] {
                write_out(flag, false, what)?;
            }
            write_out(nextEventTime, 0.0, "nextEventTime")?;
            Ok(Status::Ok)
        })
    }

    // Model Exchange.

    /// # Safety
    /// As for every function taking an instance.
    pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status {
        guard::<M, _>(instance, entry_point!(), EVENT, |inst| {
            inst.enter_mode(State::ContinuousTimeMode)
        })
    }

    /// # Safety
    /// The out-pointers are valid for writes.
    pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
        instance: fmi3Instance,
        noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
        enterEventMode: *mut fmi3Boolean,
        terminateSimulation: *mut fmi3Boolean,
    ) -> fmi3Status {
        let _ = noSetFMUStatePriorToCurrentPoint;
        let call = (entry_point!(), CONTINUOUS);
        completed_integrator_step::<M, _, _>(instance, call, enterEventMode, terminateSimulation, false)
    }

    /// # Safety
    /// As for every function taking an instance.
    pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status {
        guard::<M, _>(instance, entry_point!(), EVENT_OR_CONTINUOUS, |inst| {
            inst.set_time(time)
        })
    }

    /// # Safety
    /// `continuousStates` holds `nContinuousStates` values.
    pub unsafe extern "C" fn fmi3SetContinuousStates(
        instance: fmi3Instance,
        continuousStates: *const fmi3Float64,
        nContinuousStates: usize,
    ) -> fmi3Status {
        write_array::<M, _>(
            instance,
            (entry_point!(), CONTINUOUS),
            continuousStates,
            nContinuousStates,
            Instance::set_continuous_states,
        )
    }

    /// # Safety
    /// `derivatives` holds `nContinuousStates` values.
    pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
        instance: fmi3Instance,
        derivatives: *mut fmi3Float64,
        nContinuousStates: usize,
    ) -> fmi3Status {
        read_array::<M, _>(
            instance,
            (entry_point!(), ME_READABLE),
            derivatives,
            nContinuousStates,
            Instance::get_derivatives,
        )
    }

    /// # Safety
    /// `eventIndicators` holds `nEventIndicators` values.
    pub unsafe extern "C" fn fmi3GetEventIndicators(
        instance: fmi3Instance,
        eventIndicators: *mut fmi3Float64,
        nEventIndicators: usize,
    ) -> fmi3Status {
        read_array::<M, _>(
            instance,
            (entry_point!(), ME_READABLE),
            eventIndicators,
            nEventIndicators,
            Instance::get_event_indicators,
        )
    }

    /// # Safety
    /// `continuousStates` holds `nContinuousStates` values.
    pub unsafe extern "C" fn fmi3GetContinuousStates(
        instance: fmi3Instance,
        continuousStates: *mut fmi3Float64,
        nContinuousStates: usize,
    ) -> fmi3Status {
        read_array::<M, _>(
            instance,
            (entry_point!(), ME_READABLE),
            continuousStates,
            nContinuousStates,
            Instance::get_continuous_states,
        )
    }

    /// # Safety
    /// `nominals` holds `nContinuousStates` values.
    pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
        instance: fmi3Instance,
        nominals: *mut fmi3Float64,
        nContinuousStates: usize,
    ) -> fmi3Status {
        read_array::<M, _>(
            instance,
            (entry_point!(), ME_READABLE),
            nominals,
            nContinuousStates,
            Instance::get_nominals,
        )
    }

    /// # Safety
    /// `nEventIndicators` is valid for writes.
    pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
        instance: fmi3Instance,
        nEventIndicators: *mut usize,
    ) -> fmi3Status {
        guard::<M, _>(instance, entry_point!(), ANY, |_| {
            write_out(nEventIndicators, M::EVENT_INDICATORS, "nEventIndicators")?;
            Ok(Status::Ok)
        })
    }

    /// # Safety
    /// `nContinuousStates` is valid for writes.
    pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
        instance: fmi3Instance,
        nContinuousStates: *mut usize,
    ) -> fmi3Status {
        guard::<M, _>(instance, entry_point!(), ANY, |_| {
            write_out(nContinuousStates, M::nominals().len(), "nContinuousStates")?;
            Ok(Status::Ok)
        })
    }

    // Co-Simulation.

    /// Without Event Mode in Co-Simulation, `fmi3ExitInitializationMode` enters Step Mode
    /// itself: there is no mode to leave for it.
    ///
    /// # Safety
    /// As for every function taking an instance.
    pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status {
        guard::<M, _>(instance, entry_point!(), NEVER, |_| {
            unsupported(entry_point!())
        })
    }

    /// # Safety
    /// The arrays hold `nValueReferences` elements, `values` `nValues`.
    pub unsafe extern "C" fn fmi3GetOutputDerivatives(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        orders: *const fmi3Int32,
        values: *mut fmi3Float64,
        nValues: usize,
    ) -> fmi3Status {
        output_derivatives::<M, _>(
            instance,
            (entry_point!(), OUTPUT_DERIVATIVES),
            valueReferences,
            (nValueReferences, nValues),
            orders,
            values,
        )
    }

    /// Integrates to `currentCommunicationPoint + communicationStepSize` (any step size: the
    /// FMU handles variable communication steps). A step that cannot be completed returns
    /// `fmi3Discard` with `lastSuccessfulTime` where it stopped; the out-arguments are written
    /// whatever the outcome, once the arguments are accepted.
    ///
    /// # Safety
    /// The out-pointers are valid for writes.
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
        let _ = noSetFMUStatePriorToCurrentPoint;
        guard::<M, _>(instance, entry_point!(), STEPPING, |inst| {
            // Checked before the step, so that a bad pointer leaves the instance as it was.
            for (flag, what) in [
                (eventHandlingNeeded, "eventHandlingNeeded"),
                (terminateSimulation, "terminateSimulation"),
                (earlyReturn, "earlyReturn"),
            ] {
                write_out(flag, false, what)?;
            }
            write_out(lastSuccessfulTime, inst.sim.time, "lastSuccessfulTime")?;
            let result = inst.do_step(currentCommunicationPoint, communicationStepSize);
            write_out(
                terminateSimulation,
                inst.sim.wants_to_terminate,
                "terminateSimulation",
            )?;
            write_out(lastSuccessfulTime, inst.sim.time, "lastSuccessfulTime")?;
            result
        })
    }

    // Scheduled Execution.

    /// No instance of this FMU is ever in Scheduled Execution: refused in every state.
    ///
    /// # Safety
    /// As for every function taking an instance.
    pub unsafe extern "C" fn fmi3ActivateModelPartition(
        instance: fmi3Instance,
        clockReference: fmi3ValueReference,
        activationTime: fmi3Float64,
    ) -> fmi3Status {
        let _ = (clockReference, activationTime);
        guard::<M, _>(instance, entry_point!(), NEVER, |_| {
            unsupported(entry_point!())
        })
    }
}
