//! What the FMI layer needs from a model, and nothing more. The wheelset ([`super::wheelset`])
//! and the bogie frame ([`super::frame`]) implement [`FmuModel`]; everything else in
//! [`super`] (state machine, checks, FMU states, `modelDescription.xml`, the C entry points)
//! is written once, generic over it.

use std::fmt::Debug;
use std::sync::OnceLock;

use serde::de::DeserializeOwned;
use serde::Serialize;

use super::variables::{inputs, JacobianRow, Variable};
use crate::integrator::{self, IntegrationError, OdeSystem, Statistics, StepAhead};
use crate::model::InitialState;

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
    /// The drawing of `model.png`.
    pub icon: &'static [super::icon::Shape],
    /// The connectors of FMI 3.0's `terminalsAndIcons.xml`.
    pub terminals: &'static [Terminal],
}

/// A connector of the model: the signals that go together to one other model, each a
/// variable of the table with its name inside the connector (`memberName`), which is the
/// same on both sides of a connection.
pub struct Terminal {
    pub name: &'static str,
    /// What it connects to: a terminal of the same kind on the other FMU.
    pub kind: &'static str,
    pub description: &'static str,
    /// `(variable, member name)`.
    pub members: &'static [(&'static str, &'static str)],
}

/// The `terminalKind` of the connection of a wheelset to the bogie frame.
pub const FRAME_CONNECTION: &str = "wheelset_hunting.FrameConnection";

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
    type Solver: Solver<Self>;
    /// The equations with the inputs held at their current values.
    type System;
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
    /// Values where every term of the equations acts, with the states at their start values:
    /// the non-zeros of the Jacobian there are its structural ones, from which the
    /// dependencies of `modelDescription.xml` are derived.
    fn generic_point() -> Self;

    fn state(&self) -> &[f64];
    fn state_mut(&mut self) -> &mut [f64];
    /// Puts the states back to their start values (`enterInitializationMode`, and after a
    /// start value changed before the run).
    fn restart_state(&mut self);
    /// Forgets anything cached from the parameters after one changed.
    fn parameters_changed(&mut self) {}

    /// Every parameter, start value and input in the range its row declares, then
    /// [`FmuModel::rules`].
    fn validate(&self) -> Result<(), String> {
        for var in Self::variables().iter().filter(|v| v.set.is_some()) {
            var.check_range((var.get)(self))?;
        }
        self.rules()
    }
    /// What a single variable's range cannot say: rules that span several values.
    fn rules(&self) -> Result<(), String> {
        Ok(())
    }

    fn system(&self) -> Self::System;
    fn derivatives(&self, out: &mut [f64]);
    fn event_indicators(&self, out: &mut [f64]);
    fn jacobian(&self) -> Self::Jacobian;

    /// The integrator for relative tolerance `tolerance`, absolute ones scaled by the
    /// nominals.
    fn solver(tolerance: f64) -> Self::Solver {
        Self::Solver::scaled(tolerance, Self::nominals())
    }
    /// Integrates the states from `*t` to `target` with the inputs ramped from their current
    /// values at `rates` (one per input, all 0 for inputs held constant), and leaves the
    /// inputs at their value at the end. Held inputs let the last step go on to `horizon`
    /// and be kept for the next call ([`Solver::advance`]). On failure `*t` is where the
    /// integration stopped.
    fn integrate(
        &mut self,
        solver: &mut Self::Solver,
        t: &mut f64,
        target: f64,
        rates: &[f64],
        horizon: f64,
    ) -> Result<(), IntegrationError> {
        solver.advance(self, t, target, rates, horizon)
    }

    /// The time derivative of an output, given by its Jacobian row `row`, along the motion
    /// with the inputs held: the row times the state derivatives. It is what
    /// `fmi2GetRealOutputDerivatives` returns when no input rate is set, offered also as a
    /// variable so that a master reads it with the output in one `fmi2GetReal` (to place
    /// the output's peaks between its samples, as the study does with Y).
    fn rate_with_inputs_held(&self, row: JacobianRow<Self>) -> f64 {
        let mut derivatives = vec![0.0; self.state().len()];
        self.derivatives(&mut derivatives);
        along(row(&self.jacobian()).as_ref(), &derivatives)
    }
}

/// `row * direction`, over the first `direction.len()` columns of the row (the states, then
/// the inputs): a directional derivative.
pub fn along(row: &[f64], direction: &[f64]) -> f64 {
    row.iter().zip(direction).map(|(a, b)| a * b).sum()
}

/// The items of an [`FmuModel`] impl that every model writes the same way: its table
/// `$table`, the cell of its GUID, and its state vector, the field `$state`.
macro_rules! table_and_state {
    ($table:ident, $state:ident) => {
        fn variables() -> &'static [$crate::fmi2::variables::Variable<Self>] {
            &$table
        }

        fn guid_cell() -> &'static std::sync::OnceLock<[u8; 38]> {
            static GUID: std::sync::OnceLock<[u8; 38]> = std::sync::OnceLock::new();
            &GUID
        }

        fn state(&self) -> &[f64] {
            &self.$state
        }

        fn state_mut(&mut self) -> &mut [f64] {
            &mut self.$state
        }
    };
}
pub(crate) use table_and_state;

/// Start values of a generic point ([`FmuModel::generic_point`]): every state away from zero.
pub const GENERIC_START: InitialState = InitialState {
    y0: 0.002,
    yd0: 0.03,
    psi0: 0.001,
    psid0: 0.02,
};

/// What the FMI layer reads and restores of an integrator, and how it advances a model.
pub trait Solver<M>: Clone + Debug {
    /// Relative tolerance `rel_tol`; absolute tolerances `rel_tol` times the nominals.
    fn scaled(rel_tol: f64, nominals: &[f64]) -> Self;
    /// The pair in use, for the log.
    fn name(&self) -> &'static str;
    fn statistics(&self) -> Statistics;
    /// The step size the next call starts with.
    fn next_step(&self) -> f64;
    /// The step kept beyond the last communication point, as numbers
    /// ([`StepAhead::to_numbers`]), for a serialized FMU state.
    fn ahead(&self) -> Option<Vec<f64>>;
    /// Where the kept step says the last call stopped: `(time, states)`.
    fn ahead_end(&self) -> Option<(f64, Vec<f64>)>;
    /// Continues with a step size, statistics and kept step from an FMU state.
    fn resume(
        &mut self,
        next_step: f64,
        statistics: Statistics,
        ahead: Option<&[f64]>,
    ) -> Result<(), String>;
    /// Forgets the kept step: a value changed, the next step starts from the current state.
    fn forget_ahead(&mut self);
    /// [`FmuModel::integrate`].
    fn advance(
        &mut self,
        values: &mut M,
        t: &mut f64,
        target: f64,
        rates: &[f64],
        horizon: f64,
    ) -> Result<(), IntegrationError>;
}

/// The integrator of [`crate::integrator`] (the pair picked from the tolerance) for a model
/// of `N` states and `S` switching functions (the switching count is part of the type so that
/// one implementation serves every model).
#[derive(Clone, Debug)]
pub struct Integrator<const N: usize, const S: usize>(pub integrator::Integrator<N>);

/// A model whose inputs change linearly in time from `t0`: `u(t) = u(t0) + rate*(t - t0)`,
/// each input through its row of the table. A master that knows the slope of its signals
/// gets a smoother coupling this way than with inputs held over a step.
struct Ramp<'a, M> {
    start: &'a M,
    t0: f64,
    rates: &'a [f64],
}

impl<M: FmuModel> Ramp<'_, M> {
    /// Sets the inputs of `values` to their value at time `t`.
    fn apply(&self, values: &mut M, t: f64) {
        let dt = t - self.t0;
        for (input, rate) in inputs::<M>().zip(self.rates) {
            (input.set.expect("inputs are writable"))(values, (input.get)(self.start) + rate * dt);
        }
    }

    fn at(&self, t: f64) -> M::System {
        let mut values = self.start.clone();
        self.apply(&mut values, t);
        values.system()
    }
}

impl<M: FmuModel, const N: usize, const S: usize> OdeSystem<N, S> for Ramp<'_, M>
where
    M::System: OdeSystem<N, S>,
{
    fn derivatives(&self, t: f64, x: &[f64; N]) -> [f64; N] {
        self.at(t).derivatives(t, x)
    }

    fn switching(&self, t: f64, x: &[f64; N]) -> [f64; S] {
        self.at(t).switching(t, x)
    }

    fn starts_fractional_power(&self, j: usize) -> bool {
        self.start.system().starts_fractional_power(j)
    }
}

impl<M: FmuModel, const N: usize, const S: usize> Solver<M> for Integrator<N, S>
where
    M::System: OdeSystem<N, S>,
{
    fn scaled(rel_tol: f64, nominals: &[f64]) -> Self {
        Integrator(integrator::Integrator::scaled(
            rel_tol,
            nominals.try_into().expect("one nominal per state"),
        ))
    }

    fn name(&self) -> &'static str {
        self.0.name()
    }

    fn statistics(&self) -> Statistics {
        self.0.stats()
    }

    fn next_step(&self) -> f64 {
        self.0.next_step()
    }

    fn ahead(&self) -> Option<Vec<f64>> {
        self.0.ahead().map(StepAhead::to_numbers)
    }

    fn ahead_end(&self) -> Option<(f64, Vec<f64>)> {
        self.0.ahead().map(|a| (a.t_out, a.x_out.to_vec()))
    }

    fn resume(
        &mut self,
        next_step: f64,
        statistics: Statistics,
        ahead: Option<&[f64]>,
    ) -> Result<(), String> {
        let ahead = ahead.map(StepAhead::from_numbers).transpose()?;
        if ahead.is_some_and(|kept| kept.dense.len != self.0.dense_len()) {
            return Err("kept integrator step of the other pair".into());
        }
        self.0.resume(next_step, statistics, ahead);
        Ok(())
    }

    fn forget_ahead(&mut self) {
        self.0.forget_ahead();
    }

    fn advance(
        &mut self,
        values: &mut M,
        t: &mut f64,
        target: f64,
        rates: &[f64],
        horizon: f64,
    ) -> Result<(), IntegrationError> {
        let mut x: [f64; N] = values.state().try_into().expect("N states");
        let result = if rates.iter().all(|&r| r == 0.0) {
            self.0.advance(&values.system(), t, &mut x, target, horizon)
        } else {
            // The ramp ends at the target: nothing beyond it is kept, nor used.
            let start = values.clone();
            let ramp = Ramp {
                start: &start,
                t0: *t,
                rates,
            };
            let result = self.0.integrate(&ramp, t, &mut x, target);
            ramp.apply(values, *t);
            result
        };
        values.state_mut().copy_from_slice(&x);
        result
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::{frame, wheelset};

    /// A ramp of one input moves that input alone, by its rate times the interval, and
    /// leaves the model's inputs at their end values; all rates zero is the held path.
    fn one_input_ramps_alone<M: FmuModel>() {
        let count = inputs::<M>().count();
        for (k, ramped) in inputs::<M>().enumerate() {
            let start = M::generic_point();
            let mut values = start.clone();
            let mut rates = vec![0.0; count];
            rates[k] = 2.0;
            let mut solver = M::solver(1e-8);
            let mut t = 1.0;
            values
                .integrate(&mut solver, &mut t, 1.5, &rates, f64::INFINITY)
                .unwrap();
            assert_eq!(t, 1.5);
            for (j, input) in inputs::<M>().enumerate() {
                let moved = if j == k { 1.0 } else { 0.0 };
                let expected = (input.get)(&start) + moved;
                assert_eq!((input.get)(&values), expected, "ramp of {}", ramped.name);
            }
            assert_ne!(values.state(), start.state(), "the states moved");
        }
    }

    #[test]
    fn the_input_ramp_moves_each_input_alone_in_both_models() {
        one_input_ramps_alone::<wheelset::Values>();
        one_input_ramps_alone::<frame::Values>();
    }

    /// The ramp with zero slopes is the system with its inputs held, to the bit.
    #[test]
    fn a_flat_ramp_is_the_held_system() {
        let values = wheelset::Values::generic_point();
        let zero = [0.0; 7];
        let flat = Ramp {
            start: &values,
            t0: 0.25,
            rates: &zero,
        };
        let run = |system: &dyn Fn(&mut integrator::Dopri5<5>, &mut f64, &mut [f64; 5])| {
            let mut solver = integrator::Dopri5::scaled(1e-8, &crate::model::wheelset::NOMINALS);
            let (mut t, mut x) = (0.25, values.x);
            system(&mut solver, &mut t, &mut x);
            x
        };
        let held = run(&|s, t, x| s.integrate(&values.system(), t, x, 2.0).unwrap());
        let ramped = run(&|s, t, x| s.integrate(&flat, t, x, 2.0).unwrap());
        assert_eq!(held, ramped);
        assert_ne!(held, values.x);
    }
}
