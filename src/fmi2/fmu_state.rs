//! FMU states: copies of a [`Simulation`] that a master can take, restore and serialize.
//!
//! Serialized layout (all integers little-endian):
//! `"WHSTATE\0"` (8 bytes) | format version (u32) | GUID of the model (38 bytes) |
//! payload length (u32) | payload (postcard encoding of [`Snapshot`]) | FNV-1a 128 checksum
//! of everything before it (16 bytes). No pointer and no raw struct memory is written, so a
//! state saved by one process can be restored by another.

use serde::{Deserialize, Serialize};

use super::instance::{Kind, Simulation, State};
use super::model::{FmuModel, Solver};
use super::model_description::{fnv1a_128, guid};
use super::types::fmi2Status;
use super::variables::inputs;
use crate::integrator::Statistics;

const MAGIC: &[u8; 8] = b"WHSTATE\0";
/// Bumped whenever [`Snapshot`] changes.
pub const FORMAT_VERSION: u32 = 3;
const GUID_LEN: usize = 38;
const HEADER_LEN: usize = 8 + 4 + GUID_LEN + 4;
const CHECKSUM_LEN: usize = 16;

/// The object behind an `fmi2FMUstate` pointer. The tag catches a pointer that is not one
/// of ours before it is used as one.
pub struct FmuState<M: FmuModel> {
    tag: u64,
    pub sim: Simulation<M>,
}

const TAG: u64 = 0x5748_5354_4154_4531;

impl<M: FmuModel> FmuState<M> {
    pub fn new(sim: Simulation<M>) -> FmuState<M> {
        FmuState {
            tag: Self::tag(),
            sim,
        }
    }

    /// Differs between models, so that a state of one model's library handed to another's
    /// (both can be loaded in one process) is refused.
    fn tag() -> u64 {
        TAG ^ fnv1a_128(M::INFO.identifier.as_bytes()) as u64
    }

    pub fn is_valid(&self) -> bool {
        self.tag == Self::tag()
    }

    /// Makes the object unrecognisable before it is freed.
    pub fn invalidate(&mut self) {
        self.tag = 0;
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
    last_step_status: u8,
    wants_to_terminate: bool,
    input_rates: Vec<f64>,
}

const KINDS: [Kind; 2] = [Kind::ModelExchange, Kind::CoSimulation];
const STATUSES: [fmi2Status; 6] = [
    fmi2Status::fmi2OK,
    fmi2Status::fmi2Warning,
    fmi2Status::fmi2Discard,
    fmi2Status::fmi2Error,
    fmi2Status::fmi2Fatal,
    fmi2Status::fmi2Pending,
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
            last_step_status: code(&STATUSES, &sim.last_step_status),
            wants_to_terminate: sim.wants_to_terminate,
            input_rates: sim.input_rates.clone(),
        }
    }
}

impl<M: FmuModel> Snapshot<M> {
    /// The simulation, after checking everything again as `fmi2SetReal` would: bytes that
    /// pass the checksum may still come from a damaged or forged file.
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
        if !(1e-14..1.0).contains(&self.tolerance) {
            return Err(format!("tolerance {} out of range", self.tolerance));
        }
        let mut solver = M::solver(self.tolerance);
        let [accepted, rejected, switching_points, evaluations] = self.stats;
        solver.resume(
            self.next_step,
            Statistics {
                accepted,
                rejected,
                switching_points,
                evaluations,
            },
        );
        Ok(Simulation {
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
        })
    }
}

/// The bytes of a state.
pub fn serialize<M: FmuModel>(sim: &Simulation<M>) -> Vec<u8> {
    let payload = postcard::to_stdvec(&Snapshot::from(sim)).expect("plain data serializes");
    let mut bytes = Vec::with_capacity(HEADER_LEN + payload.len() + CHECKSUM_LEN);
    bytes.extend_from_slice(MAGIC);
    bytes.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    bytes.extend_from_slice(guid::<M>().as_bytes());
    bytes.extend_from_slice(&(payload.len() as u32).to_le_bytes());
    bytes.extend_from_slice(&payload);
    let checksum = fnv1a_128(&bytes);
    bytes.extend_from_slice(&checksum.to_le_bytes());
    bytes
}

/// A state from bytes, or why the bytes are not a state of this model.
pub fn deserialize<M: FmuModel>(bytes: &[u8]) -> Result<Simulation<M>, String> {
    if bytes.len() < HEADER_LEN + CHECKSUM_LEN || &bytes[..8] != MAGIC {
        return Err("not a serialized state of this FMU (no WHSTATE header)".into());
    }
    let version = u32::from_le_bytes(bytes[8..12].try_into().unwrap());
    if version != FORMAT_VERSION {
        return Err(format!(
            "state format version {version}; this FMU reads version {FORMAT_VERSION}"
        ));
    }
    if &bytes[12..12 + GUID_LEN] != guid::<M>().as_bytes() {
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
    snapshot.into_simulation()
}
