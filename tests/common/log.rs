//! A logger callback that records what an FMU logs, for the Rust tests of both FMUs.
#![allow(dead_code)]

use std::ffi::{c_char, c_void, CStr};
use std::sync::Mutex;

use wheelset_hunting::fmi2::types::*;

/// Messages logged by one instance: (status, category, text); `S` is the edition's status.
pub type Log<S = fmi2Status> = Mutex<Vec<(S, String, String)>>;

/// A C string the FMU passed, as text.
pub(super) unsafe fn text_of(s: *const c_char) -> String {
    CStr::from_ptr(s).to_string_lossy().into_owned()
}

/// Records a message into the [`Log`] behind `env` (the instance environment).
pub(super) unsafe fn push<S>(env: *mut c_void, status: S, category: String, text: String) {
    let log = &*(env as *const Log<S>);
    log.lock().unwrap().push((status, category, text));
}

/// Logger that records the message. It reads the fifth argument as the format and the sixth
/// as its single `%s` argument, which is how the FMU must call it. Stable Rust cannot define
/// a C-variadic function, so this fixed-arity one stands in for it, as ctypes masters (fmpy)
/// do: on x86-64 the first six arguments travel in the same registers either way.
unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    _instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    text: *const c_char,
) {
    let format = text_of(format);
    let text = if format == "%s" {
        text_of(text)
    } else {
        format!("FORMAT IS NOT %s: {format}")
    };
    push(env, status, text_of(category), text);
}

/// A logger of the form of [`record`]: the five fixed arguments and the one `%s` argument.
pub type FixedLogger = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    *const c_char,
);

/// `logger` as the variadic callback of the standard (see `record` for why this holds).
pub fn as_variadic(logger: FixedLogger) -> fmi2CallbackLogger {
    // SAFETY: see `record`.
    Some(unsafe {
        std::mem::transmute::<FixedLogger, unsafe extern "C" fn(_, _, _, _, _, ...)>(logger)
    })
}

/// Callbacks that log into `log` (which must outlive the instance).
pub fn recording_callbacks(log: &Log) -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: as_variadic(record),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: log as *const Log as *mut c_void,
    }
}
