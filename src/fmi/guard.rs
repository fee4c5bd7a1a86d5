//! The one gate every `extern "C"` entry point goes through: it finds the instance behind a
//! component pointer without trusting the pointer, refuses re-entrant and concurrent calls,
//! checks the call against the state machine, catches panics, logs failures and maps them to
//! a [`Status`], which each edition returns as its own C type.
//!
//! No component pointer is dereferenced unless `fmi2Instantiate` of this library returned it
//! for this model and `fmi2FreeInstance` has not been called on it: the live components are
//! kept in a process-wide registry (their addresses and model types; no simulation data),
//! so a freed, foreign or made-up pointer gets `fmi2Error` instead of undefined behaviour.
//!
//! While a call runs, the instance is held exclusively. A call that arrives meanwhile (from
//! the master's logger, which the FMU calls during the call, or from another thread) is
//! refused with `fmi2Error`; the re-entrant case is logged once. `fmi2FreeInstance` from
//! inside a callback is deferred until the running call returns.

use std::any::TypeId;
use std::cell::UnsafeCell;
use std::collections::BTreeMap;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, AtomicU8, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};

use super::base::{Allowed, Failure, Handle, Outcome, State, States, Status, Version};
use super::instance::Instance;
use super::logging::{Category, Logger};
use super::model::FmuModel;

/// What a component pointer points to: the instance and what is needed to refuse a call
/// without touching it.
pub struct Component<M: FmuModel> {
    /// [`IDLE`], [`BUSY`] or [`FREE_WHEN_DONE`].
    gate: AtomicU8,
    /// The thread that holds the gate (see [`thread_token`]).
    holder: AtomicUsize,
    /// Set while a refused re-entrant call is logged, so that a logger that calls back on
    /// every message cannot recurse without end.
    refusing: AtomicBool,
    /// The same logger as the instance's: a refused call logs through it while the running
    /// call holds the instance.
    logger: Arc<Logger>,
    instance: UnsafeCell<Instance<M>>,
}

const IDLE: u8 = 0;
const BUSY: u8 = 1;
/// Busy, and `fmi2FreeInstance` was called meanwhile: the running call frees the instance.
const FREE_WHEN_DONE: u8 = 2;

/// Addresses of the live components, with their model types (both FMUs' code may share one
/// process, and the Rust tests put both models into one binary) and the version of the
/// standard that made them.
static LIVE: Mutex<BTreeMap<usize, (TypeId, Version)>> = Mutex::new(BTreeMap::new());

fn live() -> MutexGuard<'static, BTreeMap<usize, (TypeId, Version)>> {
    // A panic never happens while the lock is held (only map operations run under it).
    LIVE.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// An address unique to the calling thread among the running threads.
fn thread_token() -> usize {
    thread_local!(static TOKEN: u8 = const { 0 });
    TOKEN.with(|t| t as *const u8 as usize)
}

/// The name of the entry point it is written in (`fmi2DoStep`), for its messages: no entry
/// point spells its own name.
macro_rules! entry_point {
    () => {{
        fn here() {}
        // Found once per entry point: the search costs more than some calls it names.
        static NAME: std::sync::OnceLock<&'static str> = std::sync::OnceLock::new();
        *NAME.get_or_init(|| $crate::fmi::guard::function_name(std::any::type_name_of_val(&here)))
    }};
}
pub(crate) use entry_point;

/// The function's own name in a path such as `crate::api::fmi2DoStep::{{closure}}::here`.
pub fn function_name(path: &'static str) -> &'static str {
    path.rsplit("::")
        .find(|part| !matches!(*part, "here" | "{{closure}}"))
        .unwrap_or(path)
}

/// The one panic boundary of the FMU: runs `f`, and if it panics (a bug) returns `None`, so
/// that no panic crosses the C ABI. Every entry point goes through it.
pub fn no_panic<R>(f: impl FnOnce() -> R) -> Option<R> {
    catch_unwind(AssertUnwindSafe(f)).ok()
}

// The only casts between `Handle` and `Component`: the address a component is
// registered under, and the way back from it.

/// The pointer a new component is handed out as.
fn handle<M: FmuModel>(component: Box<Component<M>>) -> Handle {
    Box::into_raw(component) as Handle
}

/// The key of a component pointer in [`LIVE`].
fn address(component: Handle) -> usize {
    component as usize
}

/// The component behind a pointer, to be dereferenced only while it is registered in
/// [`LIVE`] for model `M` (the registry is checked before every call).
fn component<M: FmuModel>(component: Handle) -> *const Component<M> {
    component as *const Component<M>
}

/// Frees a component.
///
/// # Safety
/// `component` came from [`register`], is no longer registered, and nothing refers to it.
unsafe fn destroy<M: FmuModel>(component: *const Component<M>) {
    no_panic(|| drop(Box::from_raw(component as *mut Component<M>)));
}

/// Registers a new instance and returns its component pointer.
pub fn register<M: FmuModel>(instance: Instance<M>) -> Handle {
    let logger = instance.logger.clone();
    let version = instance.version;
    let component = handle(Box::new(Component {
        gate: AtomicU8::new(IDLE),
        holder: AtomicUsize::new(0),
        refusing: AtomicBool::new(false),
        logger,
        instance: UnsafeCell::new(instance),
    }));
    live().insert(address(component), (TypeId::of::<M>(), version));
    component
}

/// `fmi2FreeInstance`, `fmi3FreeInstance`: unregisters the component and frees it with all
/// it holds, now or, if a call is running on it, when that call returns. Anything not live,
/// or made by the other version's functions, is ignored.
pub fn free<M: FmuModel>(component: Handle, version: Version) {
    let free_now = {
        let mut live = live();
        if live.get(&address(component)) != Some(&(TypeId::of::<M>(), version)) {
            return;
        }
        live.remove(&address(component));
        if live.is_empty() {
            // An emptied BTreeMap keeps its root node; a new one holds no memory, so that
            // nothing is left behind when the master unloads the library (dlclose).
            *live = BTreeMap::new();
        }
        // SAFETY: it was live until now, and only this function frees it.
        let c = unsafe { &*self::component::<M>(component) };
        // Nobody can enter any more; either nobody is inside, or the one inside frees it.
        c.gate
            .compare_exchange(BUSY, FREE_WHEN_DONE, Ordering::AcqRel, Ordering::Acquire)
            .is_err()
    };
    if free_now {
        // SAFETY: unregistered and idle: no other reference exists or can be made.
        unsafe { destroy(self::component::<M>(component)) };
    }
}

/// Why a call cannot enter.
enum Refusal<'a, M: FmuModel> {
    /// Null, freed, never ours, or of the other model.
    NotLive,
    /// Re-entered from a callback of a call that runs on this thread.
    Reentrant(&'a Component<M>),
    /// Another thread is inside.
    Concurrent,
}

/// Takes the gate of a live component.
fn enter<'a, M: FmuModel>(component: Handle) -> Result<*const Component<M>, Refusal<'a, M>> {
    let live = live();
    if live.get(&address(component)).map(|(model, _)| model) != Some(&TypeId::of::<M>()) {
        return Err(Refusal::NotLive);
    }
    // SAFETY: registered, hence a live `Component<M>` that only `free` (which takes the same
    // lock) can free; only shared references to it are ever formed.
    let c = unsafe { &*self::component::<M>(component) };
    let me = thread_token();
    if c.gate
        .compare_exchange(IDLE, BUSY, Ordering::AcqRel, Ordering::Acquire)
        .is_ok()
    {
        c.holder.store(me, Ordering::Release);
        Ok(c as *const Component<M>)
    } else if c.holder.load(Ordering::Acquire) == me {
        // The running call is further up this thread's stack: the component outlives this one.
        Err(Refusal::Reentrant(c))
    } else {
        Err(Refusal::Concurrent)
    }
}

/// Releases the gate, or frees the component if `fmi2FreeInstance` came meanwhile. A raw
/// pointer, not a reference: the memory may be freed here.
///
/// # Safety
/// `component` came from a successful [`enter`], and no reference into it outlives this call.
unsafe fn leave<M: FmuModel>(component: *const Component<M>) {
    let released = (*component)
        .gate
        .compare_exchange(BUSY, IDLE, Ordering::AcqRel, Ordering::Acquire)
        .is_ok();
    if !released {
        // FREE_WHEN_DONE: unregistered already; this is the last use.
        destroy(component);
    }
}

/// Runs `body` on the instance behind `component` if it is live, free and in one of `allowed`.
///
/// A component that is not live gets `fmi2Error` (there is no logger to tell). A failure is
/// logged under `logStatusError` and may move the instance to another state. A panic, which
/// would be a bug, is caught here and leaves the instance in `Error`, from which it can be
/// reset.
pub fn guard<M: FmuModel, S: From<Status>>(
    component: Handle,
    function: &'static str,
    allowed: Allowed,
    body: impl FnOnce(&mut Instance<M>) -> Outcome,
) -> S {
    let c = match enter::<M>(component) {
        Ok(c) => c,
        Err(Refusal::Reentrant(c)) => {
            if !c.refusing.swap(true, Ordering::AcqRel) {
                c.logger.log(
                    Status::Error,
                    Category::StatusError,
                    &format!(
                        "{function}: called from a callback (the logger) while another call of \
                         this instance runs; the FMU is not re-entrant, the call is refused"
                    ),
                );
                c.refusing.store(false, Ordering::Release);
            }
            return Status::Error.into();
        }
        Err(Refusal::NotLive | Refusal::Concurrent) => return Status::Error.into(),
    };
    // SAFETY: the gate is ours: no other reference to the instance exists until `leave`.
    let status = run(
        unsafe { &mut *(*c).instance.get() },
        function,
        allowed,
        body,
    );
    unsafe { leave(c) };
    status.into()
}

fn run<M: FmuModel>(
    instance: &mut Instance<M>,
    function: &'static str,
    allowed: Allowed,
    body: impl FnOnce(&mut Instance<M>) -> Outcome,
) -> Status {
    let result = no_panic(|| {
        if allowed.version != instance.version {
            return Err(Failure::rejected(format!(
                "the instance was created by the {:?} API: call its functions, not {:?}'s",
                instance.version, allowed.version
            )));
        }
        let states = allowed.for_kind(instance.sim.kind);
        if !states.contains(instance.sim.state) {
            return Err(Failure::rejected(if states == States::NONE {
                format!(
                    "not available in the {:?} interface of this FMU (see the capabilities \
                     in modelDescription.xml)",
                    instance.sim.kind
                )
            } else {
                format!(
                    "illegal call sequence: not allowed in state {} (allowed in: {})",
                    instance.sim.state.name(instance.version),
                    states.names(instance.version)
                )
            }));
        }
        if instance.logger.enabled(Category::Calls) {
            instance.log(Status::Ok, Category::Calls, function);
        }
        body(instance)
    });
    match result {
        Some(Ok(status)) => status,
        Some(Err(failure)) => {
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
        None => {
            instance.sim.state = State::Error;
            instance.log(
                Status::Error,
                Category::StatusError,
                &format!("{function}: internal error (panic); reset or free the instance"),
            );
            Status::Error
        }
    }
}

/// Reads the instance behind `component` if it is live and idle (for tests and tools that
/// look inside: the integrator's statistics, the saved states).
pub fn inspect<M: FmuModel, R>(component: Handle, f: impl FnOnce(&Instance<M>) -> R) -> Option<R> {
    let c = enter::<M>(component).ok()?;
    // SAFETY: as in `guard`.
    let result = no_panic(|| f(unsafe { &*(*c).instance.get() }));
    unsafe { leave(c) };
    result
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

#[cfg(test)]
mod tests {
    #[test]
    #[allow(non_snake_case)]
    fn an_entry_point_knows_its_name_inside_closures_too() {
        fn fmi2DoStep() -> [&'static str; 2] {
            let inside = || entry_point!();
            [entry_point!(), inside()]
        }
        assert_eq!(fmi2DoStep(), ["fmi2DoStep", "fmi2DoStep"]);
    }
}
