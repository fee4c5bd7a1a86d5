//! FMU states: copies of a [`Simulation`] that a master can take, restore and serialize.
//!
//! Serialized layout (all integers little-endian):
//! `"WHSTATE\0"` (8 bytes) | format version (u32) | GUID of the model (38 bytes) |
//! payload length (u32) | payload (postcard encoding of [`Snapshot`]) | FNV-1a 128 checksum
//! of everything before it (16 bytes). No pointer and no raw struct memory is written, so a
//! state saved by one process can be restored by another.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::base::{fnv1a_128, Allowed, Failure, Handle, Kind, State, Status, Version};
use super::model::{inputs, FmuModel, Solver};
use super::simulation::{rounding_slack, Simulation, MAX_TOLERANCE, MIN_TOLERANCE};
use crate::integrator::Statistics;

const MAGIC: &[u8; 8] = b"WHSTATE\0";
/// Bumped whenever [`Snapshot`] changes.
pub const FORMAT_VERSION: u32 = 4;
const GUID_LEN: usize = 38;
const HEADER_LEN: usize = 8 + 4 + GUID_LEN + 4;
const CHECKSUM_LEN: usize = 16;

/// The FMU states an instance handed out and has not freed. The master holds only their
/// handles (`Handle`, the address of the boxed copy); a handle is looked up here and
/// never dereferenced, so a freed, copied, foreign or made-up one is refused without reading
/// anything through it. The states go with the instance: `fmi2FreeInstance` frees those the
/// master did not.
#[derive(Debug)]
pub struct SavedStates<M: FmuModel> {
    live: BTreeMap<usize, Box<Simulation<M>>>,
}

impl<M: FmuModel> Default for SavedStates<M> {
    fn default() -> Self {
        SavedStates {
            live: BTreeMap::new(),
        }
    }
}

fn not_live(handle: Handle) -> Failure {
    Failure::rejected(format!(
        "FMUstate {handle:p} is not a live state of this instance (freed already, taken from \
         another instance or FMU, or never an FMU state); nothing was read through it"
    ))
}

impl<M: FmuModel> SavedStates<M> {
    /// The state behind a handle of this instance.
    pub fn get(&self, handle: Handle) -> Result<&Simulation<M>, Failure> {
        if handle.is_null() {
            return Err(Failure::rejected("FMUstate is NULL"));
        }
        self.live
            .get(&(handle as usize))
            .map(|b| &**b)
            .ok_or_else(|| not_live(handle))
    }

    /// Stores `sim` in the live state `*slot`, or in a new one if `*slot` is NULL (the
    /// contract of `fmi2GetFMUstate` and `fmi2DeSerializeFMUstate`).
    pub fn store(&mut self, slot: &mut Handle, sim: Simulation<M>) -> Result<(), Failure> {
        if slot.is_null() {
            let boxed = Box::new(sim);
            let handle = &*boxed as *const Simulation<M> as Handle;
            self.live.insert(handle as usize, boxed);
            *slot = handle;
        } else {
            **self
                .live
                .get_mut(&(*slot as usize))
                .ok_or_else(|| not_live(*slot))? = sim;
        }
        Ok(())
    }

    /// Frees the state `*slot` and sets `*slot` to NULL; NULL is a no-op.
    pub fn free(&mut self, slot: &mut Handle) -> Result<(), Failure> {
        if slot.is_null() {
            return Ok(());
        }
        self.live
            .remove(&(*slot as usize))
            .ok_or_else(|| not_live(*slot))?;
        *slot = std::ptr::null_mut();
        Ok(())
    }

    pub fn len(&self) -> usize {
        self.live.len()
    }

    pub fn is_empty(&self) -> bool {
        self.live.is_empty()
    }
}

#[derive(Serialize, Deserialize)]
#[serde(bound = "")]
struct Snapshot<M: FmuModel> {
    kind: u8,
    state: u8,
    values: M,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    tolerance: f64,
    next_step: f64,
    stats: [u64; 4],
    /// The integrator step kept beyond the last communication point
    /// (`StepAhead::to_numbers`).
    ahead: Option<Vec<f64>>,
    last_step_status: u8,
    wants_to_terminate: bool,
    input_rates: Vec<f64>,
}

const KINDS: [Kind; 2] = [Kind::ModelExchange, Kind::CoSimulation];
// The codes of the serialized format: 5 was fmi2Pending, which no step ends with.
const STATUSES: [Status; 5] = [
    Status::Ok,
    Status::Warning,
    Status::Discard,
    Status::Error,
    Status::Fatal,
];

fn code<T: PartialEq>(table: &[T], value: &T) -> u8 {
    table.iter().position(|t| t == value).unwrap_or(0) as u8
}

fn decode<T: Copy>(table: &[T], code: u8, what: &str) -> Result<T, String> {
    table
        .get(code as usize)
        .copied()
        .ok_or_else(|| format!("invalid {what} code {code}"))
}

impl<M: FmuModel> From<&Simulation<M>> for Snapshot<M> {
    fn from(sim: &Simulation<M>) -> Snapshot<M> {
        let s = sim.solver.statistics();
        Snapshot {
            kind: code(&KINDS, &sim.kind),
            state: code(&State::ALL, &sim.state),
            values: sim.values.clone(),
            time: sim.time,
            start_time: sim.start_time,
            stop_time: sim.stop_time,
            tolerance: sim.tolerance,
            next_step: sim.solver.next_step(),
            stats: [s.accepted, s.rejected, s.switching_points, s.evaluations],
            ahead: sim.solver.ahead(),
            last_step_status: code(&STATUSES, &sim.last_step_status),
            wants_to_terminate: sim.wants_to_terminate,
            input_rates: sim.input_rates.clone(),
        }
    }
}

impl<M: FmuModel> Snapshot<M> {
    /// The simulation, after checking every field again: bytes that pass the checksum may
    /// still come from a damaged or forged file, and nothing of them may reach the instance
    /// unless the whole is a state this FMU could have been in.
    fn into_simulation(self) -> Result<Simulation<M>, String> {
        let values = self.values;
        for var in M::variables().iter().filter(|v| v.set.is_some()) {
            var.check_range((var.get)(&values))?;
        }
        values.validate()?;
        if self.input_rates.len() != inputs::<M>().count() {
            return Err(format!(
                "{} input rates for {} inputs",
                self.input_rates.len(),
                inputs::<M>().count()
            ));
        }
        let finite = values
            .state()
            .iter()
            .chain(&self.input_rates)
            .chain([&self.time, &self.start_time, &self.next_step])
            .all(|v| v.is_finite());
        if !finite || self.stop_time.is_some_and(|t| !t.is_finite()) || self.next_step < 0.0 {
            return Err("non-finite state, time or step size".into());
        }
        if !(MIN_TOLERANCE..=MAX_TOLERANCE).contains(&self.tolerance) {
            return Err(format!("tolerance {} out of range", self.tolerance));
        }
        let [accepted, rejected, switching_points, evaluations] = self.stats;
        let statistics = Statistics {
            accepted,
            rejected,
            switching_points,
            evaluations,
        };
        let mut solver = M::solver(self.tolerance);
        solver.resume(self.next_step, statistics, self.ahead.as_deref())?;
        let sim = Simulation {
            kind: decode(&KINDS, self.kind, "interface")?,
            state: decode(&State::ALL, self.state, "state")?,
            values,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            tolerance: self.tolerance,
            solver,
            last_step_status: decode(&STATUSES, self.last_step_status, "status")?,
            wants_to_terminate: self.wants_to_terminate,
            input_rates: self.input_rates,
        };
        sim.check_consistent()?;
        Ok(sim)
    }
}

/// Counters above this cannot come from a run (2^53: a step a nanosecond for 285 years), and
/// they stay far from overflow.
const MAX_COUNT: u64 = 1 << 53;

impl<M: FmuModel> Simulation<M> {
    /// What the state machine and the integrator guarantee of every state they produce.
    fn check_consistent(&self) -> Result<(), String> {
        use State::*;
        if !Allowed::EVERY_STATE
            .for_kind(self.kind)
            .contains(self.state)
        {
            return Err(format!(
                "state {:?} does not exist in the {:?} interface",
                self.state, self.kind
            ));
        }
        let s = self.solver.statistics();
        let before_run = matches!(self.state, Instantiated | InitializationMode);
        if before_run && (self.time != self.start_time || s != Statistics::default()) {
            return Err(format!(
                "in state {:?} the time must be the start time and no step taken",
                self.state
            ));
        }
        // Co-Simulation time only moves forward from the start, by steps that end at the
        // latest at the stop time; a Model Exchange master sets the time itself.
        let co_simulation = self.kind == Kind::CoSimulation;
        if co_simulation && self.time < self.start_time {
            return Err(format!(
                "time {} s before the start time {} s",
                self.time, self.start_time
            ));
        }
        if let Some(stop) = self.stop_time.filter(|_| co_simulation) {
            // fmi2DoStep accepts a step that ends past stopTime by its rounding slack, and no
            // step is longer than the time run since the start.
            let slack = rounding_slack(
                self.time - self.start_time,
                self.time.abs().max(self.start_time.abs()),
            );
            if stop < self.start_time || self.time > stop + slack {
                return Err(format!(
                    "stop time {stop} s outside [start time {} s, time {} s]",
                    self.start_time, self.time
                ));
            }
        }
        if let Some((t_out, x_out)) = self.solver.ahead_end() {
            if !co_simulation || t_out != self.time || x_out != self.values.state() {
                return Err(format!(
                    "the kept integrator step ends at t = {t_out} s, not at the state's time \
                     {} s and states",
                    self.time
                ));
            }
        }
        let counts = [s.accepted, s.rejected, s.switching_points, s.evaluations];
        if counts.iter().any(|&n| n > MAX_COUNT)
            || s.switching_points > s.accepted
            || s.evaluations < s.accepted + s.rejected
        {
            return Err(format!("impossible integrator counters {s:?}"));
        }
        let ran_ok = matches!(self.last_step_status, Status::Ok);
        let step_failed = matches!(self.last_step_status, Status::Discard | Status::Error);
        match self.kind {
            Kind::ModelExchange => {
                if !ran_ok || self.wants_to_terminate {
                    return Err("a Model Exchange state with a step status".into());
                }
                if self.input_rates.iter().any(|&r| r != 0.0) {
                    return Err("a Model Exchange state with input derivatives".into());
                }
            }
            Kind::CoSimulation => {
                if !(ran_ok || step_failed) {
                    return Err(format!(
                        "last step status {:?} is not one fmi2DoStep returns",
                        self.last_step_status
                    ));
                }
                if self.state == StepFailed && self.last_step_status != Status::Discard {
                    return Err("state StepFailed without a discarded step".into());
                }
                if self.wants_to_terminate && self.last_step_status != Status::Discard {
                    return Err("terminated without a discarded step".into());
                }
            }
        }
        Ok(())
    }
}

/// The bytes of a state.
pub fn serialize<M: FmuModel>(sim: &Simulation<M>) -> Vec<u8> {
    seal::<M>(&postcard::to_stdvec(&Snapshot::from(sim)).expect("plain data serializes"))
}

/// `payload` with this model's header and checksum: serialized state bytes whose content is
/// `payload` as it is (for tests and the fuzzer, which forge contents).
pub fn seal<M: FmuModel>(payload: &[u8]) -> Vec<u8> {
    let mut bytes = Vec::with_capacity(HEADER_LEN + payload.len() + CHECKSUM_LEN);
    bytes.extend_from_slice(MAGIC);
    bytes.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    bytes.extend_from_slice(M::guid().as_bytes());
    bytes.extend_from_slice(&(payload.len() as u32).to_le_bytes());
    bytes.extend_from_slice(payload);
    let checksum = fnv1a_128(&bytes);
    bytes.extend_from_slice(&checksum.to_le_bytes());
    bytes
}

/// The payload of serialized state bytes (no check beyond the header's length).
pub fn payload(bytes: &[u8]) -> Option<&[u8]> {
    bytes.get(HEADER_LEN..bytes.len().checked_sub(CHECKSUM_LEN)?)
}

/// A state from bytes for an instance of interface `kind` made by the functions of
/// `edition`, or why the bytes are not one.
pub fn deserialize<M: FmuModel>(
    bytes: &[u8],
    (kind, edition): (Kind, Version),
) -> Result<Simulation<M>, String> {
    if bytes.len() < HEADER_LEN + CHECKSUM_LEN || &bytes[..8] != MAGIC {
        return Err("not a serialized state of this FMU (no WHSTATE header)".into());
    }
    let version = u32::from_le_bytes(bytes[8..12].try_into().unwrap());
    if version != FORMAT_VERSION {
        return Err(format!(
            "state format version {version}; this FMU reads version {FORMAT_VERSION}"
        ));
    }
    if &bytes[12..12 + GUID_LEN] != M::guid().as_bytes() {
        return Err("the state belongs to another model or build (GUID differs)".into());
    }
    let length = u32::from_le_bytes(bytes[12 + GUID_LEN..HEADER_LEN].try_into().unwrap()) as usize;
    if bytes.len() != HEADER_LEN + length + CHECKSUM_LEN {
        return Err(format!(
            "{} bytes where the header announces {}: truncated or padded",
            bytes.len(),
            HEADER_LEN + length + CHECKSUM_LEN
        ));
    }
    let (body, checksum) = bytes.split_at(HEADER_LEN + length);
    if fnv1a_128(body) != u128::from_le_bytes(checksum.try_into().unwrap()) {
        return Err("checksum mismatch: the state was altered".into());
    }
    let snapshot: Snapshot<M> =
        postcard::from_bytes(&body[HEADER_LEN..]).map_err(|e| format!("undecodable state: {e}"))?;
    let sim = snapshot.into_simulation()?;
    if sim.kind != kind {
        return Err(format!(
            "the state was taken from a {:?} instance, this one is {kind:?}",
            sim.kind
        ));
    }
    // Input derivatives are FMI 2.0's (fmi2SetRealInputDerivatives): an FMI 3.0 instance has
    // no function to read or clear them, so its steps would ramp inputs for good.
    if edition == Version::Fmi3 && sim.input_rates.iter().any(|&r| r != 0.0) {
        return Err(
            "the state carries input derivatives (fmi2SetRealInputDerivatives), which \
                    an FMI 3.0 instance can neither hold nor clear: serialize it without them"
                .into(),
        );
    }
    Ok(sim)
}
