//! The bodies that the entry points of both editions share: each decodes the C arguments
//! of one kind of call (values, FMU states, arrays of Model Exchange, instantiation) and runs
//! it on the instance through [`guard`]. The editions' entry points differ in names, C types
//! and state tables, which they pass in (`(function, allowed)`); the status comes back as
//! the edition's own type (`S`).
#![allow(non_snake_case)]

use std::ffi::{c_char, CStr};

use super::base::{Allowed, Failure, Handle, Kind, Outcome, Status, Version};
use super::fmu_state::{deserialize, serialize};
use super::guard::{self, c_array, c_array_mut, guard, write_out};
use super::instance::{Instance, Scalar};
use super::logging::{Category, Logger};
use super::model::FmuModel;

/// A string argument, or a failure naming it if it is null or not UTF-8.
///
/// # Safety
/// If non-null, `s` must point to a NUL-terminated string.
pub(crate) unsafe fn c_str<'a>(s: *const c_char, what: &str) -> Result<&'a str, Failure> {
    if s.is_null() {
        return Err(Failure::rejected(format!("{what} is NULL")));
    }
    CStr::from_ptr(s)
        .to_str()
        .map_err(|_| Failure::rejected(format!("{what} is not valid UTF-8")))
}

pub(crate) fn unsupported(what: &str) -> Outcome {
    Err(Failure::rejected(format!(
        "{what} is not supported by this FMU (see the capability flags in modelDescription.xml)"
    )))
}

/// The instance name as given, or empty if it is NULL.
///
/// # Safety
/// If non-null, `name` points to a NUL-terminated string.
pub(crate) unsafe fn instance_name(name: *const c_char) -> String {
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
    instanceName: *const c_char,
    (token_name, token): (&str, *const c_char),
    logger: Logger,
    kind: Result<Kind, String>,
) -> Handle {
    guard::no_panic(|| {
        let fail = |message: String| {
            logger.log(
                Status::Error,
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
            Ok(g) if g == M::guid() => {}
            Ok(g) => {
                return fail(format!(
                    "{token_name} {g} does not match this binary's {}: the modelDescription.xml \
                     belongs to another build",
                    M::guid()
                ))
            }
            Err(f) => return fail(f.message),
        }
        guard::register(Instance::<M>::new(logger, kind, version))
    })
    .unwrap_or(std::ptr::null_mut())
}

/// The body of `fmi2SetDebugLogging` and `fmi3SetDebugLogging`.
///
/// # Safety
/// `categories` holds `n` strings.
pub(crate) unsafe fn set_debug_logging<M: FmuModel, S: From<Status>>(
    c: Handle,
    (function, allowed): (&'static str, Allowed),
    on: bool,
    n: usize,
    categories: *const *const c_char,
) -> S {
    guard::<M, _>(c, function, allowed, |inst| {
        let names = c_array(categories, n, "categories")?
            .iter()
            .map(|&s| c_str(s, "a category").map(str::to_owned))
            .collect::<Result<Vec<_>, _>>()?;
        inst.set_debug_logging(on, &names)
    })
}

/// Body of the getters of the types with variables (Real, Integer; FMI 3.0 Float64, Int32);
/// the lengths are (references, values), which FMI 2.0 gives as one.
///
/// # Safety
/// `vr` holds `nvr` elements, `value` `n_values` (null is rejected).
pub(crate) unsafe fn get_values<M: FmuModel, T: Scalar, S: From<Status>>(
    c: Handle,
    (function, allowed): (&'static str, Allowed),
    vr: *const u32,
    (nvr, n_values): (usize, usize),
    value: *mut T,
) -> S {
    guard::<M, _>(c, function, allowed, |inst| {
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
pub(crate) unsafe fn set_values<M: FmuModel, T: Scalar, S: From<Status>>(
    c: Handle,
    (function, allowed): (&'static str, Allowed),
    vr: *const u32,
    (nvr, n_values): (usize, usize),
    value: *const T,
) -> S {
    guard::<M, _>(c, function, allowed, |inst| {
        scalars(nvr, n_values)?;
        let refs = c_array(vr, nvr, "vr")?;
        let values = c_array(value, nvr, "value")?;
        inst.set(refs, values)
    })
}

/// The model has no variables of type `kind`: any value reference is unknown to its functions.
pub(crate) fn no_variables_of_type(kind: &str, refs: &[u32]) -> Outcome {
    match refs.first() {
        None => Ok(Status::Ok),
        Some(vr) => Err(Failure::rejected(format!(
            "unknown value reference {vr}: this FMU has no {kind} variables"
        ))),
    }
}

/// Body of the getters and setters of the types this FMU has no variables of: the
/// arguments are checked as for a real call (a getter's values are only checked, never
/// written), then any reference is refused. The lengths are (references, values), which
/// FMI 2.0 gives as one.
///
/// # Safety
/// `vr` holds `nvr` elements, `value` `n_values`.
pub(crate) unsafe fn no_values<M: FmuModel, T, S: From<Status>>(
    c: Handle,
    (function, allowed): (&'static str, Allowed),
    vr: *const u32,
    (nvr, n_values): (usize, usize),
    value: *const T,
    kind: &str,
) -> S {
    guard::<M, _>(c, function, allowed, |_| {
        scalars(nvr, n_values)?;
        c_array(value, n_values, "value")?;
        no_variables_of_type(kind, c_array(vr, nvr, "vr")?)
    })
}

/// The handle slot `*FMUstate` of the master, read (never the state behind it).
///
/// # Safety
/// `FMUstate` must be null or valid for reads and writes.
pub(crate) unsafe fn handle_slot<'a>(FMUstate: *mut Handle) -> Result<&'a mut Handle, Failure> {
    if FMUstate.is_null() || !FMUstate.is_aligned() {
        return Err(Failure::rejected("FMUstate is NULL or misaligned"));
    }
    Ok(&mut *FMUstate)
}

/// # Safety
/// `FMUstate` is valid for reads and writes.
pub(crate) unsafe fn get_fmu_state<M: FmuModel, S: From<Status>>(
    c: Handle,
    (function, allowed): (&'static str, Allowed),
    FMUstate: *mut Handle,
) -> S {
    guard::<M, _>(c, function, allowed, |inst| {
        let slot = handle_slot(FMUstate)?;
        let sim = inst.sim.clone();
        inst.saved.store(slot, sim)?;
        Ok(Status::Ok)
    })
}

/// # Safety
/// None: `FMUstate` is a handle, looked up, not trusted.
pub(crate) unsafe fn set_fmu_state<M: FmuModel, S: From<Status>>(
    c: Handle,
    (function, allowed): (&'static str, Allowed),
    FMUstate: Handle,
) -> S {
    guard::<M, _>(c, function, allowed, |inst| {
        // Every live state was taken from this instance, or checked on deserialization
        // against its interface: it can be set as it is.
        inst.sim = inst.saved.get(FMUstate)?.clone();
        Ok(Status::Ok)
    })
}

/// # Safety
/// `FMUstate` is valid for reads and writes.
pub(crate) unsafe fn free_fmu_state<M: FmuModel, S: From<Status>>(
    c: Handle,
    (function, allowed): (&'static str, Allowed),
    FMUstate: *mut Handle,
) -> S {
    guard::<M, _>(c, function, allowed, |inst| {
        inst.saved.free(handle_slot(FMUstate)?)?;
        Ok(Status::Ok)
    })
}

/// # Safety
/// `size` is valid for writes.
pub(crate) unsafe fn serialized_size<M: FmuModel, S: From<Status>>(
    c: Handle,
    (function, allowed): (&'static str, Allowed),
    FMUstate: Handle,
    size: *mut usize,
) -> S {
    guard::<M, _>(c, function, allowed, |inst| {
        let bytes = serialize(inst.saved.get(FMUstate)?);
        write_out(size, bytes.len(), "size")?;
        Ok(Status::Ok)
    })
}

/// # Safety
/// `serializedState` holds `size` bytes.
pub(crate) unsafe fn serialize_state<M: FmuModel, S: From<Status>>(
    c: Handle,
    (function, allowed): (&'static str, Allowed),
    FMUstate: Handle,
    serializedState: *mut u8,
    size: usize,
) -> S {
    guard::<M, _>(c, function, allowed, |inst| {
        let bytes = serialize(inst.saved.get(FMUstate)?);
        if size < bytes.len() {
            return Err(Failure::rejected(format!(
                "the buffer holds {size} bytes, the state needs {} (SerializedFMUstateSize)",
                bytes.len()
            )));
        }
        let out = c_array_mut(serializedState, bytes.len(), "serializedState")?;
        out.copy_from_slice(&bytes);
        Ok(Status::Ok)
    })
}

/// # Safety
/// `serializedState` holds `size` bytes; `FMUstate` is valid for reads and writes.
pub(crate) unsafe fn deserialize_state<M: FmuModel, S: From<Status>>(
    c: Handle,
    (function, allowed): (&'static str, Allowed),
    serializedState: *const u8,
    size: usize,
    FMUstate: *mut Handle,
) -> S {
    guard::<M, _>(c, function, allowed, |inst| {
        let slot = handle_slot(FMUstate)?;
        let bytes = c_array(serializedState, size, "serializedState")?;
        let sim =
            deserialize::<M>(bytes, (inst.sim.kind, inst.version)).map_err(Failure::rejected)?;
        inst.saved.store(slot, sim)?;
        Ok(Status::Ok)
    })
}

/// The body of `fmi2GetRealOutputDerivatives` and `fmi3GetOutputDerivatives`; the lengths
/// are (references, values), which FMI 2.0 gives as one.
///
/// # Safety
/// `vr` and `order` hold `nvr` elements, `value` `n_values`.
pub(crate) unsafe fn output_derivatives<M: FmuModel, S: From<Status>>(
    c: Handle,
    (function, allowed): (&'static str, Allowed),
    vr: *const u32,
    (nvr, n_values): (usize, usize),
    order: *const i32,
    value: *mut f64,
) -> S {
    guard::<M, _>(c, function, allowed, |inst| {
        scalars(nvr, n_values)?;
        let refs = c_array(vr, nvr, "vr")?;
        let orders = c_array(order, nvr, "order")?;
        let out = c_array_mut(value, n_values, "value")?;
        inst.get_output_derivatives(refs, orders, out)
    })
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

/// The body of the Model Exchange functions that fill an array of the master's: the
/// derivatives, event indicators, states and nominals, in both standards.
///
/// # Safety
/// `out` holds `n` values.
pub(crate) unsafe fn read_array<M: FmuModel, S: From<Status>>(
    c: Handle,
    (function, allowed): (&'static str, Allowed),
    out: *mut f64,
    n: usize,
    read: fn(&Instance<M>, &mut [f64]) -> Outcome,
) -> S {
    guard::<M, _>(c, function, allowed, |inst| {
        read(inst, c_array_mut(out, n, "the array")?)
    })
}

/// The body of `fmi2SetContinuousStates` and `fmi3SetContinuousStates`.
///
/// # Safety
/// `values` holds `n` values.
pub(crate) unsafe fn write_array<M: FmuModel, S: From<Status>>(
    c: Handle,
    (function, allowed): (&'static str, Allowed),
    values: *const f64,
    n: usize,
    write: fn(&mut Instance<M>, &[f64]) -> Outcome,
) -> S {
    guard::<M, _>(c, function, allowed, |inst| {
        write(inst, c_array(values, n, "the array")?)
    })
}

/// The body of `fmi2CompletedIntegratorStep` and `fmi3CompletedIntegratorStep`: without
/// discrete states an integrator step asks for neither an event nor the end (`no`, the
/// edition's false).
///
/// # Safety
/// The out-pointers are valid for writes.
pub(crate) unsafe fn completed_integrator_step<M: FmuModel, B: Copy, S: From<Status>>(
    c: Handle,
    (function, allowed): (&'static str, Allowed),
    enter_event_mode: *mut B,
    terminate_simulation: *mut B,
    no: B,
) -> S {
    guard::<M, _>(c, function, allowed, |_| {
        write_out(enter_event_mode, no, "enterEventMode")?;
        write_out(terminate_simulation, no, "terminateSimulation")?;
        Ok(Status::Ok)
    })
}
