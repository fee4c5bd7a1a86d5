//! What the FMI layer needs from a model, and nothing more: the trait [`FmuModel`], the rows
//! of its variable table ([`Variable`]) and the integrator adapter ([`Solver`]). The models of
//! [`crate::fmus`] implement it; everything else in [`super`] and in both editions (state
//! machine, checks, FMU states, `modelDescription.xml`, the C entry points) is written once,
//! generic over it. The trait and the rows name each other, so they share this module.

use std::fmt::Debug;

use serde::de::DeserializeOwned;
use serde::Serialize;

use super::base::Version;
use super::icon::Shape;
use crate::integrator::{self, IntegrationError, OdeSystem, Statistics, StepAhead};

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
    pub icon: &'static [Shape],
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
    /// The digest of the interface: the FMI 2.0 `guid`, the FMI 3.0 `instantiationToken`
    /// and the header of serialized FMU states. Computed above this layer
    /// ([`crate::fmus::guid`]), where both editions are known.
    fn guid() -> &'static str;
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
pub(crate) struct Ramp<'a, M> {
    pub(crate) start: &'a M,
    pub(crate) t0: f64,
    pub(crate) rates: &'a [f64],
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

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Continuous,
}

impl Causality {
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        }
    }
}

impl Variability {
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Continuous => "continuous",
        }
    }
}

/// The FMI type of a variable. The model reads and writes every value as an `f64`; the FMI
/// layer passes an Integer's whole numbers through it exactly (|n| < 2^53).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ValueType {
    Real,
    Integer,
}

impl ValueType {
    /// The element and the function names of `version`: `Real`/`Integer` in FMI 2.0,
    /// `Float64`/`Int32` in FMI 3.0.
    pub fn name(self, version: Version) -> &'static str {
        use Version::*;
        match (self, version) {
            (ValueType::Real, Fmi2) => "Real",
            (ValueType::Integer, Fmi2) => "Integer",
            (ValueType::Real, Fmi3) => "Float64",
            (ValueType::Integer, Fmi3) => "Int32",
        }
    }
}

pub type Getter<M> = fn(&M) -> f64;
/// The row of the model's Jacobian that belongs to an output or a state derivative.
pub type JacobianRow<M> = fn(&<M as FmuModel>::Jacobian) -> <M as FmuModel>::Gradient;
pub type Setter<M> = fn(&mut M, f64);
/// `(unit, display unit)`, both as declared in `UnitDefinitions`; `None`: dimensionless.
pub type Unit = Option<(&'static str, &'static str)>;

/// One variable: one row of a [`table!`].
pub struct Variable<M: FmuModel> {
    /// Derived from the row's position in its section of the table.
    pub vr: u32,
    pub name: &'static str,
    pub value_type: ValueType,
    pub causality: Causality,
    pub variability: Variability,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub description: &'static str,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub get: Getter<M>,
    /// `None` for outputs and calculated parameters.
    pub set: Option<Setter<M>>,
    /// For a continuous state (Model Exchange): its position in the state vector.
    pub state: Option<usize>,
    /// For a state derivative: the position of its state in the state vector.
    pub derivative_of: Option<usize>,
    /// For a start-value parameter (`y0`, ...): the position of its state.
    pub start_of: Option<usize>,
    /// For an event indicator (Model Exchange): its position among the indicators. FMI 3.0
    /// names each indicator's variable in `ModelStructure/EventIndicator`.
    pub event_indicator: Option<usize>,
    /// Outputs and state derivatives: their partial derivatives, from which their run-time
    /// dependencies (`ModelStructure/Outputs` and `/Derivatives`) are derived.
    pub jacobian: Option<JacobianRow<M>>,
    /// Outputs, state derivatives and calculated parameters: the parameters their value is a
    /// function of, space-separated; `name.*` stands for every variable under `name.`.
    /// With the Jacobian's states (through their start values) and inputs, they make the
    /// `InitialUnknowns` dependencies; the tests check them by perturbation.
    pub uses: &'static str,
}

impl<M: FmuModel> Variable<M> {
    pub(crate) const fn new(
        name: &'static str,
        causality: Causality,
        variability: Variability,
        description: &'static str,
    ) -> Variable<M> {
        Variable {
            vr: 0,
            name,
            value_type: ValueType::Real,
            causality,
            variability,
            unit: None,
            display_unit: None,
            description,
            min: None,
            max: None,
            get: |_| f64::NAN,
            set: None,
            state: None,
            derivative_of: None,
            start_of: None,
            event_indicator: None,
            jacobian: None,
            uses: "",
        }
    }

    /// A fixed parameter (`.tunable()` makes it tunable).
    pub const fn parameter(name: &'static str, description: &'static str) -> Variable<M> {
        Variable::new(name, Causality::Parameter, Variability::Fixed, description)
    }

    pub const fn input(name: &'static str, description: &'static str) -> Variable<M> {
        Variable::new(name, Causality::Input, Variability::Continuous, description)
    }

    pub const fn output(name: &'static str, description: &'static str) -> Variable<M> {
        Variable::new(
            name,
            Causality::Output,
            Variability::Continuous,
            description,
        )
    }

    /// A fixed calculated parameter (`.tunable()` makes it tunable).
    pub const fn calculated(name: &'static str, description: &'static str) -> Variable<M> {
        Variable::new(
            name,
            Causality::CalculatedParameter,
            Variability::Fixed,
            description,
        )
    }

    /// A calculated variable that is neither an output nor a derivative; `.indicator(k)`
    /// makes it event indicator `k`.
    pub const fn local(name: &'static str, description: &'static str) -> Variable<M> {
        Variable::new(name, Causality::Local, Variability::Continuous, description)
    }

    /// Event indicator `index` of [`FmuModel::event_indicators`].
    pub const fn indicator(mut self, index: usize) -> Variable<M> {
        self.event_indicator = Some(index);
        self
    }

    /// A state derivative `der(...)`; `.of(k)` names its state.
    pub const fn derivative(name: &'static str, description: &'static str) -> Variable<M> {
        Variable::new(name, Causality::Local, Variability::Continuous, description)
    }

    /// Reads and writes one field of the values (a row's `[field.path]`).
    pub const fn access(mut self, get: Getter<M>, set: Setter<M>) -> Variable<M> {
        self.get = get;
        self.set = Some(set);
        self
    }

    /// Read-only: outputs, derivatives and calculated parameters.
    pub const fn get(mut self, get: Getter<M>) -> Variable<M> {
        self.get = get;
        self
    }

    /// An Integer (FMI 3.0: Int32) rather than a Real: a choice among numbered options.
    pub const fn integer(mut self) -> Variable<M> {
        self.value_type = ValueType::Integer;
        self
    }

    pub const fn unit(mut self, unit: Unit) -> Variable<M> {
        if let Some((u, d)) = unit {
            self.unit = Some(u);
            self.display_unit = if d.is_empty() { None } else { Some(d) };
        }
        self
    }

    pub const fn tunable(mut self) -> Variable<M> {
        self.variability = Variability::Tunable;
        self
    }

    /// Marks an output as continuous state `index`.
    pub const fn state(mut self, index: usize) -> Variable<M> {
        self.state = Some(index);
        self
    }

    /// A derivative of continuous state `index`.
    pub const fn of(mut self, index: usize) -> Variable<M> {
        self.derivative_of = Some(index);
        self
    }

    /// A start-value parameter of continuous state `index`.
    pub const fn start_of(mut self, index: usize) -> Variable<M> {
        self.start_of = Some(index);
        self
    }

    pub const fn jacobian(mut self, row: JacobianRow<M>) -> Variable<M> {
        self.jacobian = Some(row);
        self
    }

    pub const fn uses(mut self, parameters: &'static str) -> Variable<M> {
        self.uses = parameters;
        self
    }

    pub const fn range(mut self, min: f64, max: f64) -> Variable<M> {
        self.min = Some(min);
        self.max = Some(max);
        self
    }

    /// The physical range of a settable variable ([`crate::fmi::table::ranges`]).
    pub const fn within(self, (min, max): (f64, f64)) -> Variable<M> {
        self.range(min, max)
    }

    /// Column of this variable in a row of the Jacobian ([`FmuModel::Gradient`]): states
    /// first, then inputs.
    pub fn jacobian_column(&self) -> Option<usize> {
        self.state
            .or_else(|| input_index(self).map(|i| M::nominals().len() + i))
    }

    /// Whether it is an `InitialUnknown`: outputs and state derivatives (all
    /// initial="calculated") and calculated parameters.
    pub fn is_initial_unknown(&self) -> bool {
        matches!(
            self.causality,
            Causality::Output | Causality::CalculatedParameter
        ) || self.derivative_of.is_some()
    }

    /// Parameters and inputs have a start value: their default.
    pub fn start(&self) -> Option<f64> {
        self.set.map(|_| (self.get)(&M::default()))
    }

    /// `value` as the description writes it: a Real in full precision, an Integer as a whole
    /// number.
    pub fn format(&self, value: f64) -> String {
        match self.value_type {
            ValueType::Real => format!("{value:?}"),
            ValueType::Integer => format!("{}", value as i64),
        }
    }

    /// Whether `value` lies in the declared range. A zero where the start value is not zero
    /// is what a master sends that ignores start values: the message says what to do.
    pub fn check_range(&self, value: f64) -> Result<(), String> {
        let bound = if !value.is_finite() {
            "finite".to_string()
        } else if let Some(min) = self.min.filter(|&min| value < min) {
            format!(">= {}", short(min))
        } else if let Some(max) = self.max.filter(|&max| value > max) {
            format!("<= {}", short(max))
        } else {
            return Ok(());
        };
        let hint = match self.start() {
            Some(start) if value == 0.0 && start != 0.0 => {
                format!(": give {} a start value (this FMU's is {start})", self.name)
            }
            _ => String::new(),
        };
        Err(format!(
            "{} must be {bound} (got {}){hint}",
            self.name,
            short(value)
        ))
    }
}

/// A number as a message shows it: as written when that is short, else in exponent form
/// (1e-300, not three hundred zeros).
fn short(x: f64) -> String {
    let plain = x.to_string();
    if plain.len() <= 12 {
        plain
    } else {
        format!("{x:e}")
    }
}

// Clone and Copy by hand: a derive would demand them of the model type, which a table of
// function pointers does not need.
impl<M: FmuModel> Clone for Variable<M> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<M: FmuModel> Copy for Variable<M> {}

/// The variable with value reference `vr`.
pub fn by_reference<M: FmuModel>(vr: u32) -> Option<&'static Variable<M>> {
    // Some fifty entries: a scan is as fast as an index, and needs no allocation that would
    // outlive an unloaded library.
    M::variables().iter().find(|v| v.vr == vr)
}

/// The variable called `name`.
pub fn by_name<M: FmuModel>(name: &str) -> Option<&'static Variable<M>> {
    M::variables().iter().find(|v| v.name == name)
}

/// The inputs, in the order of the table: the order of the input rates of
/// `fmi2SetRealInputDerivatives`, of the input ramp and of the input columns of the Jacobian.
pub fn inputs<M: FmuModel>() -> impl Iterator<Item = &'static Variable<M>> {
    M::variables()
        .iter()
        .filter(|v| v.causality == Causality::Input)
}

/// Position of an input among the inputs.
pub fn input_index<M: FmuModel>(var: &Variable<M>) -> Option<usize> {
    if var.causality != Causality::Input {
        return None;
    }
    inputs::<M>().position(|v| v.vr == var.vr)
}
