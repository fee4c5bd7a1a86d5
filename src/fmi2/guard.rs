//! The one gate every `extern "C"` entry point goes through: null check, state check,
//! `catch_unwind`, logging of failures and mapping to an `fmi2Status`.

use std::panic::{catch_unwind, AssertUnwindSafe};

use super::instance::{Allowed, Failure, Instance, Outcome, State, States};
use super::logging::Category;
use super::model::FmuModel;
use super::types::{fmi2Component, fmi2Status};

/// Runs `body` on the instance behind `component` if the instance is in one of `allowed`.
///
/// A null component gives `fmi2Error` (there is no logger to tell). A failure is logged under
/// `logStatusError` and may move the instance to another state. A panic, which would be a
/// bug, is caught here and leaves the instance in `Error`, from which it can be reset.
pub fn guard<M: FmuModel>(
    component: fmi2Component,
    function: &'static str,
    allowed: Allowed,
    body: impl FnOnce(&mut Instance<M>) -> Outcome,
) -> fmi2Status {
    if component.is_null() {
        return fmi2Status::fmi2Error;
    }
    // SAFETY: a non-null component is a pointer that fmi2Instantiate returned (the standard
    // forbids anything else) and that fmi2FreeInstance has not freed yet.
    let instance = unsafe { &mut *(component as *mut Instance<M>) };
    let result = catch_unwind(AssertUnwindSafe(|| {
        let states = allowed.for_kind(instance.sim.kind);
        if !states.contains(instance.sim.state) {
            return Err(Failure::rejected(if states == States::NONE {
                format!(
                    "illegal call sequence: not a function of the {:?} interface",
                    instance.sim.kind
                )
            } else {
                format!(
                    "illegal call sequence: not allowed in state {:?} (allowed in: {})",
                    instance.sim.state,
                    states.names()
                )
            }));
        }
        if instance.logger.enabled(Category::Calls) {
            instance.log(fmi2Status::fmi2OK, Category::Calls, function);
        }
        body(instance)
    }));
    match result {
        Ok(Ok(status)) => status,
        Ok(Err(failure)) => {
            if let Some(state) = failure.next_state {
                instance.sim.state = state;
            }
            instance.log(
                failure.status,
                Category::StatusError,
                &format!("{function}: {}", failure.message),
            );
            failure.status
        }
        Err(_) => {
            instance.sim.state = State::Error;
            instance.log(
                fmi2Status::fmi2Error,
                Category::StatusError,
                &format!("{function}: internal error (panic); reset or free the instance"),
            );
            fmi2Status::fmi2Error
        }
    }
}

/// A slice from a C array, rejecting a null or misaligned pointer when `n > 0`.
///
/// # Safety
/// If non-null and aligned, `ptr` must point to `n` valid elements, as the standard demands.
pub unsafe fn c_array<'a, T>(ptr: *const T, n: usize, what: &str) -> Result<&'a [T], Failure> {
    if n == 0 {
        return Ok(&[]);
    }
    check_pointer(ptr, n, what)?;
    Ok(std::slice::from_raw_parts(ptr, n))
}

/// Mutable counterpart of [`c_array`].
///
/// # Safety
/// As for [`c_array`].
pub unsafe fn c_array_mut<'a, T>(
    ptr: *mut T,
    n: usize,
    what: &str,
) -> Result<&'a mut [T], Failure> {
    if n == 0 {
        return Ok(&mut []);
    }
    check_pointer(ptr, n, what)?;
    Ok(std::slice::from_raw_parts_mut(ptr, n))
}

fn check_pointer<T>(ptr: *const T, n: usize, what: &str) -> Result<(), Failure> {
    if ptr.is_null() {
        return Err(Failure::rejected(format!(
            "{what} is NULL while its length is {n}"
        )));
    }
    if !ptr.is_aligned() {
        return Err(Failure::rejected(format!("{what} is not aligned")));
    }
    if n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return Err(Failure::rejected(format!("{what}: impossible length {n}")));
    }
    Ok(())
}

/// Writes through an out-pointer, rejecting null.
///
/// # Safety
/// If non-null, `ptr` must be valid for writes.
pub unsafe fn write_out<T>(ptr: *mut T, value: T, what: &str) -> Result<(), Failure> {
    if ptr.is_null() || !ptr.is_aligned() {
        return Err(Failure::rejected(format!("{what} is NULL or misaligned")));
    }
    ptr.write(value);
    Ok(())
}
