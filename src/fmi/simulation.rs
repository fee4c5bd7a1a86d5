//! What an FMU state captures ([`Simulation`]: the whole instance but its logger) and the
//! experiment's numbers that both editions share.

use super::base::{Kind, State, Status};
use super::model::{inputs, FmuModel};

/// The start time and relative tolerance of `DefaultExperiment`, used until the master sets
/// its own.
pub const DEFAULT_START_TIME: f64 = 0.0;
pub const DEFAULT_TOLERANCE: f64 = 1e-8;

/// Everything that an FMU state (`fmi2GetFMUstate`) captures: the whole instance but its
/// logger. Restoring it and repeating the same calls repeats the same results bit for bit.
#[derive(Clone, Debug)]
pub struct Simulation<M: FmuModel> {
    pub kind: Kind,
    pub state: State,
    pub values: M,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: f64,
    pub solver: M::Solver,
    pub last_step_status: Status,
    /// Set when a step failed for good: `fmi2GetBooleanStatus(fmi2Terminated)` says so.
    pub wants_to_terminate: bool,
    /// Time derivatives of the inputs, in table order, for the next `fmi2DoStep`
    /// (`fmi2SetRealInputDerivatives`).
    pub input_rates: Vec<f64>,
}

impl<M: FmuModel> Simulation<M> {
    pub fn new(kind: Kind) -> Simulation<M> {
        Simulation {
            kind,
            state: State::Instantiated,
            values: M::default(),
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            tolerance: DEFAULT_TOLERANCE,
            solver: M::solver(DEFAULT_TOLERANCE),
            last_step_status: Status::Ok,
            wants_to_terminate: false,
            input_rates: vec![0.0; inputs::<M>().count()],
        }
    }
}

/// The range of relative tolerances the integrator supports: below it double precision
/// cannot deliver, above it the error control means nothing. `fmi2SetupExperiment` clamps
/// to it.
pub const MIN_TOLERANCE: f64 = 1e-14;
pub const MAX_TOLERANCE: f64 = 0.1;

/// How far a communication point may miss the FMU's time, or a step end pass the stop
/// time: masters accumulate t += h and drift by a few ulps, which is accepted relative to
/// the step and to the magnitude of the time.
pub fn rounding_slack(step: f64, time_magnitude: f64) -> f64 {
    1e-6 * step + 1e3 * f64::EPSILON * time_magnitude.max(1.0)
}
