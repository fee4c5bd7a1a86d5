//! The small vocabulary the rest of the layer speaks: which edition made an instance, for
//! which interface, the states of the state machines and where each function may be called,
//! the status a call ends with, and why a call failed. It imports nothing.

use std::ffi::c_void;

/// What a master holds of an instance or an FMU state: an address it got from the FMU, which
/// the FMU looks up and never trusts (`fmi2Component`, `fmi3Instance`, `fmi2FMUstate`, ...).
pub type Handle = *mut c_void;

/// The version of the standard whose functions created an instance: the other version's
/// functions refuse it (one library exports both, and each has its own state machine).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Version {
    Fmi2,
    Fmi3,
}

/// The interface an instance was created for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    ModelExchange,
    CoSimulation,
}

/// States of the FMI 2.0 state machines this FMU can be in. `stepInProgress` and
/// `stepCanceled` never occur: `fmi2DoStep` runs to completion before it returns. A panic
/// (a bug) leads to `Error`, not `Fatal`, so that the instance can still be reset and freed.
/// The FMI 3.0 state machine (without clocks, configuration and event mode in
/// Co-Simulation) has the same states under other names: Step Mode is `StepComplete`, and
/// the step-discarded state of the Reference FMUs is `StepFailed`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    Instantiated,
    InitializationMode,
    /// Co-Simulation, after a successful step.
    StepComplete,
    /// Co-Simulation, after a step that could not be completed (`fmi2Discard`).
    StepFailed,
    /// Model Exchange.
    EventMode,
    /// Model Exchange.
    ContinuousTimeMode,
    Terminated,
    Error,
}

impl State {
    /// The state as `edition`'s standard names it (FMI 2.0's state machine figures, FMI
    /// 3.0's modes).
    pub fn name(self, edition: Version) -> &'static str {
        use State::*;
        match (edition, self) {
            (_, Instantiated) => "Instantiated",
            (Version::Fmi2, InitializationMode) => "InitializationMode",
            (Version::Fmi2, StepComplete) => "StepComplete",
            (Version::Fmi2, StepFailed) => "StepFailed",
            (Version::Fmi2, EventMode) => "EventMode",
            (Version::Fmi2, ContinuousTimeMode) => "ContinuousTimeMode",
            (Version::Fmi3, InitializationMode) => "Initialization Mode",
            (Version::Fmi3, StepComplete) => "Step Mode",
            (Version::Fmi3, StepFailed) => "Step Mode after a discarded step",
            (Version::Fmi3, EventMode) => "Event Mode",
            (Version::Fmi3, ContinuousTimeMode) => "Continuous-Time Mode",
            (_, Terminated) => "Terminated",
            (_, Error) => "Error",
        }
    }

    pub const ALL: [State; 8] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepFailed,
        State::EventMode,
        State::ContinuousTimeMode,
        State::Terminated,
        State::Error,
    ];
}

/// A set of [`State`]s: where a function may be called.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct States(u16);

impl States {
    pub const fn of(states: &[State]) -> States {
        let mut bits = 0;
        let mut i = 0;
        while i < states.len() {
            bits |= 1 << states[i] as u16;
            i += 1;
        }
        States(bits)
    }

    pub const NONE: States = States(0);

    pub fn contains(self, state: State) -> bool {
        self.0 & (1 << state as u16) != 0
    }

    /// The states of the set as `edition`'s standard names them.
    pub fn names(self, edition: Version) -> String {
        State::ALL
            .into_iter()
            .filter(|s| self.contains(*s))
            .map(|s| s.name(edition))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// Where a function may be called, for each interface: the columns of the state tables of
/// the standard that apply.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Allowed {
    pub co_simulation: States,
    pub model_exchange: States,
    /// The functions of this version of the standard.
    pub version: Version,
}

impl Allowed {
    /// Every state of each interface's state machine.
    pub const EVERY_STATE: Allowed = {
        use State::*;
        Allowed {
            co_simulation: States::of(&[
                Instantiated,
                InitializationMode,
                StepComplete,
                StepFailed,
                Terminated,
                Error,
            ]),
            model_exchange: States::of(&[
                Instantiated,
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
                Terminated,
                Error,
            ]),
            version: Version::Fmi2,
        }
    };

    /// The same states, for a function of the FMI 3.0 API.
    pub const fn fmi3(self) -> Allowed {
        Allowed {
            version: Version::Fmi3,
            ..self
        }
    }

    /// `co_simulation` in Co-Simulation, `model_exchange` in Model Exchange.
    pub const fn new(co_simulation: States, model_exchange: States) -> Allowed {
        Allowed {
            co_simulation,
            model_exchange,
            version: Version::Fmi2,
        }
    }

    /// The same states for both interfaces.
    pub const fn both(states: States) -> Allowed {
        Allowed::new(states, states)
    }

    pub const fn co_simulation(states: States) -> Allowed {
        Allowed::new(states, States::NONE)
    }

    pub const fn model_exchange(states: States) -> Allowed {
        Allowed::new(States::NONE, states)
    }

    pub fn for_kind(self, kind: Kind) -> States {
        match kind {
            Kind::CoSimulation => self.co_simulation,
            Kind::ModelExchange => self.model_exchange,
        }
    }
}

/// Why a call did not succeed, and where it leaves the instance.
#[derive(Debug)]
pub struct Failure {
    pub status: Status,
    pub message: String,
    /// State to enter; `None` leaves the instance as it was before the call.
    pub next_state: Option<State>,
}

impl Failure {
    /// A rejected call: `fmi2Error`, and nothing changed.
    pub fn rejected(message: impl Into<String>) -> Failure {
        Failure {
            status: Status::Error,
            message: message.into(),
            next_state: None,
        }
    }
}

pub type Outcome = Result<Status, Failure>;

/// The status a call ends with: the first five of both editions' `Status` and
/// `fmi3Status`, which number them alike; each edition converts it to its own C type.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
}

/// 128-bit FNV-1a: not cryptographic, which a GUID need not be.
pub fn fnv1a_128(bytes: &[u8]) -> u128 {
    const OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
    const PRIME: u128 = 0x0000000001000000000000000000013b;
    bytes
        .iter()
        .fold(OFFSET, |h, &b| (h ^ b as u128).wrapping_mul(PRIME))
}
