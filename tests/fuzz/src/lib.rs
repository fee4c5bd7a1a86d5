//! What both fuzz targets share: the five models behind one dispatch, a logger that checks
//! how the FMU calls it, and a reader of the fuzzer's bytes.
//!
//! The five FMUs' code runs in one process, as the wheelset and frame FMUs do in every
//! bogie co-simulation: the generic functions of `wheelset_hunting::fmi2::api` (and `fmi3::api`) are what each
//! library's exports forward to.
#![allow(clippy::missing_safety_doc)]

use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::atomic::{AtomicPtr, Ordering};

use wheelset_hunting::fmi::model::FmuModel;
use wheelset_hunting::fmi2::types::*;
use wheelset_hunting::fmus::{bogie, carbody, frame, vehicle, wheelset};

pub type Wheelset = wheelset::Values;
pub type Frame = frame::Values;
pub type Bogie = bogie::Values;
pub type Carbody = carbody::Values;
pub type Vehicle = vehicle::Values;

/// The number of models behind [`dispatch!`].
pub const MODELS: u8 = 5;

/// Calls `wheelset_hunting::$edition::api::$function` for the model numbered `$model` (0:
/// wheelset, 1: bogie frame, 2: the monolithic bogie, 3: the carbody, else the vehicle): what [`dispatch!`] and
/// [`dispatch3!`] expand to.
#[macro_export]
macro_rules! dispatch_in {
    ($edition:ident, $model:expr, $function:ident($($arg:expr),* $(,)?)) => {
        match $model {
            0 => wheelset_hunting::$edition::api::$function::<$crate::Wheelset>($($arg),*),
            1 => wheelset_hunting::$edition::api::$function::<$crate::Frame>($($arg),*),
            2 => wheelset_hunting::$edition::api::$function::<$crate::Bogie>($($arg),*),
            3 => wheelset_hunting::$edition::api::$function::<$crate::Carbody>($($arg),*),
            _ => wheelset_hunting::$edition::api::$function::<$crate::Vehicle>($($arg),*),
        }
    };
}

/// Calls `fmi2::api::$function` for the model numbered `$model` (see [`dispatch_in!`]).
#[macro_export]
macro_rules! dispatch {
    ($($call:tt)*) => {
        $crate::dispatch_in!(fmi2, $($call)*)
    };
}

/// Calls `fmi3::api::$function` for the model numbered `$model`, as [`dispatch!`] does.
#[macro_export]
macro_rules! dispatch3 {
    ($($call:tt)*) => {
        $crate::dispatch_in!(fmi3, $($call)*)
    };
}

/// The component a re-entrant logger calls back into (null: it does not).
pub static CALL_BACK_INTO: AtomicPtr<c_void> = AtomicPtr::new(std::ptr::null_mut());

/// The logger: the format must be `"%s"` and no message may report a panic. It may call
/// back into an instance (see [`CALL_BACK_INTO`]), which must be refused, not break.
unsafe extern "C" fn checking_logger(
    _env: fmi2ComponentEnvironment,
    _instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    text: *const c_char,
) {
    assert_eq!(
        CStr::from_ptr(format).to_bytes(),
        b"%s",
        "a format that is not %s"
    );
    let text = CStr::from_ptr(text).to_string_lossy();
    assert!(!text.contains("panic"), "a panic reached the guard: {text}");
    assert!(!CStr::from_ptr(category).to_bytes().is_empty());
    assert!(!matches!(
        status,
        fmi2Status::fmi2Fatal | fmi2Status::fmi2Pending
    ));
    let c = CALL_BACK_INTO.swap(std::ptr::null_mut(), Ordering::SeqCst);
    if !c.is_null() {
        // Re-entry from the logger: both models' functions, on whatever this is.
        let mut y = 0.0;
        let vr = 0;
        // (Refused when `c` is the instance that is logging; anything legal otherwise.)
        check(dispatch!(0, fmi2GetReal(c, &vr, 1, &mut y)));
        check(dispatch!(1, fmi2DoStep(c, 0.0, 1e-3, 1)));
    }
}

/// The FMI 3.0 logger: no message may report a panic or be empty, and no status is Fatal.
unsafe extern "C" fn checking_logger3(
    _env: *mut c_void,
    status: wheelset_hunting::fmi3::types::fmi3Status,
    category: *const c_char,
    message: *const c_char,
) {
    let text = CStr::from_ptr(message).to_string_lossy();
    assert!(!text.contains("panic"), "a panic reached the guard: {text}");
    assert!(!CStr::from_ptr(category).to_bytes().is_empty());
    assert_ne!(status, wheelset_hunting::fmi3::types::fmi3Status::fmi3Fatal);
}

/// The GUID (FMI 3.0: instantiation token) of model `model`.
fn model_guid(model: u8) -> CString {
    CString::new(match model {
        0 => Wheelset::guid(),
        1 => Frame::guid(),
        2 => Bogie::guid(),
        3 => Carbody::guid(),
        _ => Vehicle::guid(),
    })
    .unwrap()
}

/// A new instance of model `model` (below [`MODELS`]) and interface `kind`, made by the
/// FMI 3.0 functions.
pub fn instantiate3(model: u8, kind: fmi2Type, logging: bool) -> fmi2Component {
    let token = model_guid(model);
    let (name, null) = (c"fuzz3".as_ptr(), std::ptr::null_mut());
    let c = unsafe {
        if kind == fmi2CoSimulation {
            dispatch3!(
                model,
                fmi3InstantiateCoSimulation(
                    name,
                    token.as_ptr(),
                    std::ptr::null(),
                    false,
                    logging,
                    false,
                    false,
                    std::ptr::null(),
                    0,
                    null,
                    Some(checking_logger3),
                    None,
                )
            )
        } else {
            dispatch3!(
                model,
                fmi3InstantiateModelExchange(
                    name,
                    token.as_ptr(),
                    std::ptr::null(),
                    false,
                    logging,
                    null,
                    Some(checking_logger3),
                )
            )
        }
    };
    assert!(!c.is_null(), "a valid instantiation failed");
    c
}

pub fn callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        // SAFETY: on x86-64 (where the fuzzer runs) the six arguments of a call with the
        // format "%s" travel in the same registers as for this fixed-arity function.
        logger: Some(unsafe {
            std::mem::transmute::<
                unsafe extern "C" fn(_, _, _, _, _, *const c_char),
                unsafe extern "C" fn(_, _, _, _, _, ...),
            >(checking_logger)
        }),
        ..fmi2CallbackFunctions::SILENT
    }
}

/// A new instance of model `model` (below [`MODELS`]) and interface `kind`.
pub fn instantiate(model: u8, kind: fmi2Type, logging: bool) -> fmi2Component {
    let guid = model_guid(model);
    let callbacks = callbacks();
    let c = unsafe {
        dispatch!(
            model,
            fmi2Instantiate(
                c"fuzz".as_ptr(),
                kind,
                guid.as_ptr(),
                std::ptr::null(),
                &callbacks,
                fmi2False,
                logging as fmi2Boolean,
            )
        )
    };
    assert!(!c.is_null(), "a valid instantiation failed");
    c
}

/// `fmi2DeSerializeFMUstate` of model `model` into the slot `*slot` (NULL: a new state),
/// checked as every call is.
///
/// # Safety
/// `c` may be anything (it is looked up); `slot` is a valid slot.
pub unsafe fn deserialize_into(
    model: u8,
    c: fmi2Component,
    bytes: &[u8],
    slot: &mut fmi2FMUstate,
) -> fmi2Status {
    check(dispatch!(
        model,
        fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), slot)
    ))
}

/// Asserts what every call may return.
pub fn check(status: fmi2Status) -> fmi2Status {
    assert!(
        !matches!(status, fmi2Status::fmi2Fatal | fmi2Status::fmi2Pending),
        "{status:?}"
    );
    status
}

/// The fuzzer's bytes, read as choices; zeros once they run out.
pub struct Bytes<'a>(pub &'a [u8]);

impl Bytes<'_> {
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    pub fn byte(&mut self) -> u8 {
        match self.0.split_first() {
            Some((&b, rest)) => {
                self.0 = rest;
                b
            }
            None => 0,
        }
    }

    pub fn below(&mut self, n: usize) -> usize {
        self.byte() as usize % n.max(1)
    }

    pub fn take(&mut self, n: usize) -> &[u8] {
        let n = n.min(self.0.len());
        let (head, rest) = self.0.split_at(n);
        self.0 = rest;
        head
    }

    /// A real: from a table of the values that break things, or raw bits.
    pub fn real(&mut self) -> f64 {
        const TABLE: [f64; 16] = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            1e-3,
            5e-3,
            0.3,
            83.33,
            1e4,
            1e8,
            1e300,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            1e-310,
            f64::MAX,
        ];
        let k = self.byte();
        if k < 240 {
            TABLE[k as usize % TABLE.len()]
        } else {
            let mut raw = [0u8; 8];
            let bits = self.take(8);
            raw[..bits.len()].copy_from_slice(bits);
            f64::from_le_bytes(raw)
        }
    }
}
