//! What the FMI layer needs from a model, and nothing more. The wheelset ([`super::wheelset`])
//! and the bogie frame ([`super::frame`]) implement [`FmuModel`]; everything else in
//! [`super`] (state machine, checks, FMU states, `modelDescription.xml`, the C entry points)
//! is written once, generic over it.

use std::fmt::Debug;
use std::sync::OnceLock;

use serde::de::DeserializeOwned;
use serde::Serialize;

use super::variables::Variable;
use crate::integrator::{Dopri5, IntegrationError, Statistics};

/// The texts and numbers of `modelDescription.xml` and of the documentation that are not in
/// the variable table.
pub struct ModelInfo {
    /// `modelName` and `modelIdentifier`: the name of the shared library in the `.fmu`.
    pub identifier: &'static str,
    pub description: &'static str,
    /// `DefaultExperiment`: stop time and communication step [s].
    pub default_stop_time: f64,
    pub default_step_size: f64,
    /// Body of `documentation/index.html` before the variable table (HTML).
    pub documentation: &'static str,
}

/// The values of one model (parameters, inputs, continuous states), with its variable table
/// and its equations.
///
/// The continuous states are a slice of fixed length `nominals().len()`; the inputs are the
/// table's `input` variables, in table order. Serialization (`serde`) is what an FMU state
/// stores: every field that the outputs depend on.
pub trait FmuModel: Clone + Debug + Default + Serialize + DeserializeOwned + 'static {
    const INFO: ModelInfo;
    /// Number of event indicators (switching functions) for Model Exchange.
    const EVENT_INDICATORS: usize;

    /// The integrator with its step size and statistics, kept between steps.
    type Solver: Solver;
    /// The analytical Jacobian at the current point.
    type Jacobian;
    /// One row of it: partial derivatives by the states, then by the inputs.
    type Gradient: AsRef<[f64]>;

    /// The variable table, in the order of `ModelVariables`.
    fn variables() -> &'static [Variable<Self>];
    /// Where the GUID is kept once computed (a `static` of the model: a generic function's
    /// `static` would be shared by all models).
    fn guid_cell() -> &'static OnceLock<[u8; 38]>;
    /// Typical magnitudes of the continuous states (`fmi2GetNominalsOfContinuousStates`, and
    /// the absolute tolerances).
    fn nominals() -> &'static [f64];

    fn state(&self) -> &[f64];
    fn state_mut(&mut self) -> &mut [f64];
    /// Puts the states back to their start values (`enterInitializationMode`, and after a
    /// start value changed before the run).
    fn restart_state(&mut self);
    /// Forgets anything cached from the parameters after one changed.
    fn parameters_changed(&mut self) {}
    /// Checks what a single variable's range cannot: combinations and strict bounds.
    fn validate(&self) -> Result<(), String>;

    fn derivatives(&self, out: &mut [f64]);
    fn event_indicators(&self, out: &mut [f64]);
    fn jacobian(&self) -> Self::Jacobian;

    fn solver(tolerance: f64) -> Self::Solver;
    /// Integrates the states from `*t` to `target` with the inputs ramped from their current
    /// values at `rates` (one per input, all 0 for inputs held constant), and leaves the
    /// inputs at their value at the end. On failure `*t` is where the integration stopped.
    fn integrate(
        &mut self,
        solver: &mut Self::Solver,
        t: &mut f64,
        target: f64,
        rates: &[f64],
    ) -> Result<(), IntegrationError>;
}

/// What the FMI layer reads and restores of an integrator.
pub trait Solver: Clone + Debug {
    fn statistics(&self) -> Statistics;
    /// The step size the next call starts with.
    fn next_step(&self) -> f64;
    /// Continues with a step size and statistics from an FMU state.
    fn resume(&mut self, next_step: f64, statistics: Statistics);
}

impl<const N: usize> Solver for Dopri5<N> {
    fn statistics(&self) -> Statistics {
        self.stats
    }

    fn next_step(&self) -> f64 {
        self.next_step
    }

    fn resume(&mut self, next_step: f64, statistics: Statistics) {
        self.next_step = next_step;
        self.stats = statistics;
    }
}
