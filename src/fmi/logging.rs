//! Log categories and the call into the master's logger, whose C signature each edition
//! wraps in a [`Sink`].

use std::ffi::{c_void, CStr, CString};
use std::fmt::Debug;
use std::sync::atomic::{AtomicU8, Ordering};

use super::base::Status;

/// The log categories declared in `modelDescription.xml`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    StatusError,
    StatusWarning,
    Calls,
    Integrator,
}

impl Category {
    pub const ALL: [Category; 4] = [
        Category::StatusError,
        Category::StatusWarning,
        Category::Calls,
        Category::Integrator,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Category::StatusError => "logStatusError",
            Category::StatusWarning => "logStatusWarning",
            Category::Calls => "logCalls",
            Category::Integrator => "logIntegrator",
        }
    }

    pub fn description(self) -> &'static str {
        match self {
            Category::StatusError => "Why a call returned Error or Discard",
            Category::StatusWarning => "Why a call returned Warning",
            Category::Calls => "Every FMI function call, with its arguments",
            Category::Integrator => "Steps, rejections and switching points of each DoStep",
        }
    }

    pub fn from_name(name: &str) -> Option<Category> {
        Category::ALL.into_iter().find(|c| c.name() == name)
    }

    fn bit(self) -> u8 {
        1 << (self as u8)
    }
}

/// The master's logger with the instance's name and the categories switched on. Used through
/// shared references only (the categories are atomic): a call refused while another call of
/// the instance runs logs through it too (see [`super::guard`]).
#[derive(Debug)]
pub struct Logger {
    sink: Box<dyn Sink>,
    instance_name: CString,
    enabled: AtomicU8,
}

/// The master's logging function with its environment, as the edition that made the
/// instance calls it ([`MasterLogger`] holds both). The master's callback may be used from
/// whichever thread calls the FMU (the standard lets it), and the FMU calls it only from
/// inside such a call: hence `Send` and `Sync`.
pub trait Sink: Debug + Send + Sync {
    /// One message; all strings are NUL-terminated and outlive the call.
    fn send(&self, status: Status, instance_name: &CStr, category: &CStr, message: &CStr);
}

/// The master's logging function of an edition (`F`: its C function pointer type, an
/// `Option` as the standard's headers make it nullable) and the environment to pass it; each
/// edition implements [`Sink`] for its own `F`.
#[derive(Debug)]
pub struct MasterLogger<F> {
    pub callback: F,
    pub environment: *mut c_void,
}

// SAFETY: the callback and its environment are the master's, which the standard lets it use
// from whichever thread calls the FMU; the FMU calls it only from inside such a call.
unsafe impl<F> Send for MasterLogger<F> {}
unsafe impl<F> Sync for MasterLogger<F> {}

/// Text as a C string, with any interior NUL replaced so that nothing is lost silently.
pub fn c_text(text: &str) -> CString {
    CString::new(text.replace('\0', "\\0")).unwrap_or_default()
}

impl Logger {
    /// Errors and warnings are logged from the start; the other categories follow `loggingOn`.
    pub fn new(sink: Box<dyn Sink>, instance_name: &str, logging_on: bool) -> Logger {
        let logger = Logger {
            sink,
            instance_name: c_text(instance_name),
            enabled: AtomicU8::new(Category::StatusError.bit() | Category::StatusWarning.bit()),
        };
        if logging_on {
            logger.set_all(true);
        }
        logger
    }

    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("?")
    }

    pub fn set_all(&self, on: bool) {
        self.enabled
            .store(if on { u8::MAX } else { 0 }, Ordering::Relaxed);
    }

    pub fn set(&self, category: Category, on: bool) {
        if on {
            self.enabled.fetch_or(category.bit(), Ordering::Relaxed);
        } else {
            self.enabled.fetch_and(!category.bit(), Ordering::Relaxed);
        }
    }

    pub fn enabled(&self, category: Category) -> bool {
        self.enabled.load(Ordering::Relaxed) & category.bit() != 0
    }

    /// Sends `message` if `category` is on, as text: the edition's [`Sink`] never hands it
    /// to the master as a format string, whatever characters it holds (FMI 2.0 passes it
    /// through `"%s"`).
    pub fn log(&self, status: Status, category: Category, message: &str) {
        if !self.enabled(category) {
            return;
        }
        let category = c_text(category.name());
        let message = c_text(message);
        self.sink
            .send(status, &self.instance_name, &category, &message);
    }
}
