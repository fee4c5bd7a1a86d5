//! One FMU instance: its place in the FMI 2.0 state machines (Co-Simulation and Model
//! Exchange), its values, and the operations behind the C entry points, in safe Rust.

use std::sync::Arc;

use super::base::{Failure, Kind, Outcome, State, Status, Version};
use super::fmu_state::SavedStates;
use super::logging::{Category, Logger};
use super::model::{
    along, by_reference, input_index, inputs, Causality, FmuModel, Solver, ValueType, Variability,
    Variable,
};
use super::simulation::{
    rounding_slack, Simulation, DEFAULT_TOLERANCE, MAX_TOLERANCE, MIN_TOLERANCE,
};
use crate::integrator::IntegrationError;

/// Which product of the Jacobian a derivative function computes
/// ([`Instance::jacobian_product`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Product {
    Directional,
    Adjoint,
}

pub struct Instance<M: FmuModel> {
    /// The standard whose functions created it, and whose functions alone it accepts.
    pub version: Version,
    /// Shared with the component that holds this instance (see [`super::guard`]).
    pub logger: Arc<Logger>,
    pub sim: Simulation<M>,
    /// The FMU states handed out and not freed yet.
    pub saved: SavedStates<M>,
}

fn exact_length(what: &str, n: usize, expected: usize) -> Result<(), Failure> {
    if n == expected {
        Ok(())
    } else {
        Err(Failure::rejected(format!(
            "{what}: the model has {expected}, the call passed {n}"
        )))
    }
}

fn variable<M: FmuModel>(vr: u32) -> Result<&'static Variable<M>, Failure> {
    by_reference::<M>(vr).ok_or_else(|| Failure::rejected(format!("unknown value reference {vr}")))
}

/// A type of the FMI getters and setters that has variables here: `fmi2Real`/`fmi3Float64`
/// and `fmi2Integer`/`fmi3Int32`. The model keeps every value as an `f64`.
pub trait Scalar: Copy {
    const TYPE: ValueType;
    fn to_f64(self) -> f64;
    fn from_f64(x: f64) -> Self;
}

impl Scalar for f64 {
    const TYPE: ValueType = ValueType::Real;
    fn to_f64(self) -> f64 {
        self
    }
    fn from_f64(x: f64) -> f64 {
        x
    }
}

impl Scalar for i32 {
    const TYPE: ValueType = ValueType::Integer;
    fn to_f64(self) -> f64 {
        f64::from(self)
    }
    /// The table's Integers hold whole numbers within their range.
    fn from_f64(x: f64) -> i32 {
        x as i32
    }
}

impl<M: FmuModel> Instance<M> {
    pub fn new(logger: Logger, kind: Kind, version: Version) -> Instance<M> {
        Instance {
            version,
            logger: Arc::new(logger),
            sim: Simulation::new(kind),
            saved: SavedStates::default(),
        }
    }

    pub fn log(&self, status: Status, category: Category, message: &str) {
        self.logger.log(status, category, message);
    }

    pub fn set_debug_logging(&self, on: bool, categories: &[String]) -> Outcome {
        if categories.is_empty() {
            self.logger.set_all(on);
            return Ok(Status::Ok);
        }
        let mut parsed = Vec::with_capacity(categories.len());
        for name in categories {
            match Category::from_name(name) {
                Some(c) => parsed.push(c),
                None => {
                    let known: Vec<&str> = Category::ALL.iter().map(|c| c.name()).collect();
                    return Err(Failure::rejected(format!(
                        "unknown log category \"{name}\"; the categories are {}",
                        known.join(", ")
                    )));
                }
            }
        }
        for c in parsed {
            self.logger.set(c, on);
        }
        Ok(Status::Ok)
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Outcome {
        if !start_time.is_finite() {
            return Err(Failure::rejected(format!(
                "startTime must be finite, got {start_time}"
            )));
        }
        if let Some(stop) = stop_time {
            if !(stop.is_finite() && stop >= start_time) {
                return Err(Failure::rejected(format!(
                    "stopTime must be finite and >= startTime = {start_time}, got {stop}"
                )));
            }
        }
        // Most masters abort on fmi2Error: a tolerance the integrator cannot use is replaced
        // by the nearest one it can, with a warning that says which.
        let asked = tolerance.unwrap_or(DEFAULT_TOLERANCE);
        let used = if asked.is_nan() {
            DEFAULT_TOLERANCE
        } else {
            asked.clamp(MIN_TOLERANCE, MAX_TOLERANCE)
        };
        let sim = &mut self.sim;
        sim.tolerance = used;
        sim.start_time = start_time;
        sim.time = start_time;
        sim.stop_time = stop_time;
        if used == asked {
            return Ok(Status::Ok);
        }
        self.log(
            Status::Warning,
            Category::StatusWarning,
            &format!(
                "tolerance {asked:e} is outside the supported range \
                 [{MIN_TOLERANCE:e}, {MAX_TOLERANCE:e}]; using {used:e}"
            ),
        );
        Ok(Status::Warning)
    }

    pub fn enter_initialization_mode(&mut self) -> Outcome {
        let sim = &mut self.sim;
        sim.time = sim.start_time;
        sim.values.restart_state();
        sim.state = State::InitializationMode;
        Ok(Status::Ok)
    }

    pub fn exit_initialization_mode(&mut self) -> Outcome {
        let sim = &mut self.sim;
        sim.values.validate().map_err(Failure::rejected)?;
        sim.solver = M::solver(sim.tolerance);
        sim.state = match sim.kind {
            Kind::CoSimulation => State::StepComplete,
            Kind::ModelExchange => State::EventMode,
        };
        Ok(Status::Ok)
    }

    pub fn terminate(&mut self) -> Outcome {
        self.sim.state = State::Terminated;
        Ok(Status::Ok)
    }

    /// Back to the state right after `fmi2Instantiate`: start values, no experiment.
    pub fn reset(&mut self) -> Outcome {
        self.sim = Simulation::new(self.sim.kind);
        Ok(Status::Ok)
    }

    /// The variable `vr`, which must be of type `T`: a getter or setter of another type is
    /// refused with the one that fits.
    fn typed<T: Scalar>(&self, vr: u32) -> Result<&'static Variable<M>, Failure> {
        let var = variable::<M>(vr)?;
        if var.value_type != T::TYPE {
            let (wanted, actual) = (
                T::TYPE.name(self.version),
                var.value_type.name(self.version),
            );
            return Err(Failure::rejected(format!(
                "{} is {} {actual} variable, not {wanted}: use the {actual} getters and setters",
                var.name,
                if var.value_type == ValueType::Integer {
                    "an"
                } else {
                    "a"
                },
            )));
        }
        Ok(var)
    }

    pub fn get<T: Scalar>(&self, references: &[u32], values: &mut [T]) -> Outcome {
        let mut status = Status::Ok;
        for (vr, out) in references.iter().zip(values.iter_mut()) {
            let var = self.typed::<T>(*vr)?;
            let value = (var.get)(&self.sim.values);
            *out = T::from_f64(value);
            if !value.is_finite() {
                status = status.max(self.not_finite(var, value)?);
            }
        }
        Ok(status)
    }

    /// A value that is not finite is never returned with OK. A calculated parameter's
    /// infinity or NaN has a meaning its description states (no critical speed up to the
    /// scan's end, no eigenvalues): a warning that says it. Anything else means the
    /// values in the instance give no solution: Discard in Model Exchange, where the
    /// master may retry with smaller steps, Error in Co-Simulation.
    fn not_finite(&self, var: &Variable<M>, value: f64) -> Outcome {
        if var.causality == Causality::CalculatedParameter {
            self.log(
                Status::Warning,
                Category::StatusWarning,
                &format!("{} is {value}: {}", var.name, var.description),
            );
            return Ok(Status::Warning);
        }
        Err(self.no_finite_value(&format!("{} is {value}", var.name)))
    }

    fn no_finite_value(&self, what: &str) -> Failure {
        Failure {
            status: match self.sim.kind {
                Kind::ModelExchange => Status::Discard,
                Kind::CoSimulation => Status::Error,
            },
            message: format!(
                "{what}: the parameters, inputs and states of this instance give no finite \
                 value"
            ),
            next_state: None,
        }
    }

    /// `out`, the values of `what`, are all finite ([`Instance::not_finite`]).
    fn all_finite(&self, what: &str, out: &[f64]) -> Outcome {
        match out.iter().position(|x| !x.is_finite()) {
            None => Ok(Status::Ok),
            Some(k) => Err(self.no_finite_value(&format!("{what} {k} is {}", out[k]))),
        }
    }

    /// Sets all values or none: every value is checked, then the whole set is checked
    /// together, and only then is anything changed.
    pub fn set<T: Scalar>(&mut self, references: &[u32], values: &[T]) -> Outcome {
        let state = self.sim.state;
        let before_start = matches!(state, State::Instantiated | State::InitializationMode);
        let mut candidate = self.sim.values.clone();
        let mut parameter_changed = false;
        let mut changed = false;
        for (vr, value) in references.iter().zip(values) {
            let var = self.typed::<T>(*vr)?;
            let value = &value.to_f64();
            let setter = var.set.ok_or_else(|| {
                let causality = var.causality.as_str();
                let article = if causality.starts_with(['a', 'e', 'i', 'o', 'u']) {
                    "an"
                } else {
                    "a"
                };
                Failure::rejected(format!(
                    "{} is {article} {causality} and cannot be set",
                    var.name
                ))
            })?;
            let is_input = var.causality == Causality::Input;
            let settable_now = before_start
                || is_input
                || (var.variability == Variability::Tunable && state != State::ContinuousTimeMode);
            if !settable_now {
                return Err(Failure::rejected(format!(
                    "{} is a {} parameter: it cannot be set in state {state:?}",
                    var.name,
                    var.variability.as_str()
                )));
            }
            var.check_range(*value).map_err(Failure::rejected)?;
            changed |= (var.get)(&candidate).to_bits() != value.to_bits();
            setter(&mut candidate, *value);
            parameter_changed |= var.causality == Causality::Parameter;
        }
        candidate.validate().map_err(Failure::rejected)?;
        if parameter_changed {
            candidate.parameters_changed();
        }
        if before_start {
            candidate.restart_state();
        }
        self.sim.values = candidate;
        // A step kept beyond the last communication point was taken with the old values; a
        // master that sets the same values again (every step, for inputs that do not move)
        // changes nothing, and the next step goes on from it.
        if changed {
            self.sim.solver.forget_ahead();
        }
        Ok(Status::Ok)
    }

    /// Integrates from `current` to `current + step`, with the inputs extrapolated by the
    /// rates of `fmi2SetRealInputDerivatives` (which then apply no longer).
    pub fn do_step(&mut self, current: f64, step: f64) -> Outcome {
        if !(step.is_finite() && step > 0.0) {
            return Err(Failure::rejected(format!(
                "communicationStepSize must be finite and > 0, got {step}"
            )));
        }
        let sim = &self.sim;
        let slack = rounding_slack(step, sim.time.abs());
        if !current.is_finite() || (current - sim.time).abs() > slack {
            return Err(Failure::rejected(format!(
                "currentCommunicationPoint = {current} s does not match the FMU's time {} s",
                sim.time
            )));
        }
        let target = current + step;
        // A double holds the time to about eps*|t|: far from 0 a short step would not move it
        // (or move it by another amount), and the master's clock would drift from the FMU's.
        let resolution = f64::EPSILON * sim.time.abs();
        if target <= sim.time || resolution > 1e-3 * step {
            return Err(Failure::rejected(format!(
                "the step of {step} s cannot be taken at t = {} s: the time there resolves only \
                 {resolution:.1e} s; take steps of at least {:.1e} s or start nearer t = 0",
                sim.time,
                1e3 * resolution
            )));
        }
        if let Some(stop) = sim.stop_time {
            if target > stop + slack {
                return Err(Failure::rejected(format!(
                    "the step to {target} s goes past stopTime = {stop} s"
                )));
            }
        }
        let dt = target - sim.time;
        self.check_ramp(dt, step)?;
        let sim = &mut self.sim;
        let before = sim.solver.statistics();
        let mut t = sim.time;
        // The last internal step may go past the target, up to the stop time, and is kept
        // for the next step (see Instance::set for when it is forgotten).
        let horizon = sim.stop_time.unwrap_or(f64::INFINITY);
        let result =
            sim.values
                .integrate(&mut sim.solver, &mut t, target, &sim.input_rates, horizon);
        sim.input_rates.fill(0.0);
        sim.time = if result.is_ok() { target } else { t };
        if self.logger.enabled(Category::Integrator) {
            let s = self.sim.solver.statistics();
            self.log(
                Status::Ok,
                Category::Integrator,
                &format!(
                    "step to t = {} s: {} steps accepted, {} rejected, {} switching points, next step {:e} s",
                    self.sim.time,
                    s.accepted - before.accepted,
                    s.rejected - before.rejected,
                    s.switching_points - before.switching_points,
                    self.sim.solver.next_step()
                ),
            );
        }
        let sim = &mut self.sim;
        match result {
            Ok(()) => {
                sim.last_step_status = Status::Ok;
                Ok(Status::Ok)
            }
            Err(e @ IntegrationError::NonFinite { .. }) => {
                sim.last_step_status = Status::Error;
                Err(Failure {
                    status: Status::Error,
                    message: format!("{e}; the last finite state is kept, reset the instance"),
                    next_state: Some(State::Error),
                })
            }
            Err(e) => {
                // The step budget of one call is a limit of this call only: a shorter step
                // from a restored state gets further. A step size that fell below the
                // resolution of the time is a limit of the model at that point.
                let terminal = matches!(e, IntegrationError::StepTooSmall { .. });
                sim.last_step_status = Status::Discard;
                sim.wants_to_terminate = terminal;
                let advice = if terminal {
                    "the model cannot be integrated past this point (fmi2Terminated is true)"
                } else {
                    "restore a state saved before the step (fmi2SetFMUstate) and repeat it with \
                     shorter communication steps (fmi2Terminated is false)"
                };
                Err(Failure {
                    status: Status::Discard,
                    message: format!("{e}; the step ended at t = {} s: {advice}", sim.time),
                    next_state: Some(State::StepFailed),
                })
            }
        }
    }

    /// Refuses a step over which an input ramp of `fmi2SetRealInputDerivatives` would leave
    /// the input's range (or make the model's values invalid): the inputs at the end of the
    /// step are those the ramp reaches after `dt`, and a ramp is monotonic, so the end is
    /// where it is furthest out. Nothing changes; the rates still apply to the next step.
    fn check_ramp(&self, dt: f64, step: f64) -> Result<(), Failure> {
        let rates = &self.sim.input_rates;
        if rates.iter().all(|&r| r == 0.0) {
            return Ok(());
        }
        let mut end = self.sim.values.clone();
        for (var, &rate) in inputs::<M>().zip(rates).filter(|(_, &r)| r != 0.0) {
            let start = (var.get)(&end);
            // The same arithmetic as the models' input ramps.
            let value = start + rate * dt;
            let set = var.set.expect("inputs are settable");
            if let Err(why) = var.check_range(value).and_then(|()| {
                set(&mut end, value);
                end.validate()
            }) {
                return Err(Failure::rejected(format!(
                    "the step of {step} s is refused: {} ramps at {rate:e} per s from {start} \
                     to {value}, and {why}; take a shorter step or set another derivative",
                    var.name
                )));
            }
        }
        Ok(())
    }

    /// `fmi2SetRealInputDerivatives`: first derivatives of inputs for the next step.
    pub fn set_input_derivatives(
        &mut self,
        references: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Outcome {
        let mut rates = self.sim.input_rates.clone();
        for ((vr, order), value) in references.iter().zip(orders).zip(values) {
            let var = variable::<M>(*vr)?;
            let index = input_index(var)
                .ok_or_else(|| Failure::rejected(format!("{} is not an input", var.name)))?;
            if *order != 1 {
                return Err(Failure::rejected(format!(
                    "derivative order {order} of {}: only order 1 is supported",
                    var.name
                )));
            }
            if !value.is_finite() {
                return Err(Failure::rejected(format!(
                    "the derivative of {} must be finite, got {value}",
                    var.name
                )));
            }
            rates[index] = *value;
        }
        self.sim.input_rates = rates;
        Ok(Status::Ok)
    }

    /// `fmi2GetRealOutputDerivatives`: first time derivatives of outputs, by the chain rule
    /// through the Jacobian with the state derivatives and the input rates.
    pub fn get_output_derivatives(
        &self,
        references: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Outcome {
        let values = &self.sim.values;
        let jacobian = values.jacobian();
        let mut direction = vec![0.0; values.state().len()];
        values.derivatives(&mut direction);
        direction.extend_from_slice(&self.sim.input_rates);
        for ((vr, order), value) in references.iter().zip(orders).zip(out.iter_mut()) {
            let var = variable::<M>(*vr)?;
            let row = match (var.causality, var.jacobian) {
                (Causality::Output, Some(row)) => row(&jacobian),
                _ => return Err(Failure::rejected(format!("{} is not an output", var.name))),
            };
            if *order != 1 {
                return Err(Failure::rejected(format!(
                    "derivative order {order} of {}: maxOutputDerivativeOrder is 1",
                    var.name
                )));
            }
            *value = along(row.as_ref(), &direction);
        }
        self.all_finite("output derivative", out)
    }

    /// The block of the analytical Jacobian with a row per unknown (outputs, state
    /// derivatives) and a column per known (states, inputs).
    fn jacobian_block(&self, unknowns: &[u32], knowns: &[u32]) -> Result<Vec<Vec<f64>>, Failure> {
        let jacobian = self.sim.values.jacobian();
        let mut columns = Vec::with_capacity(knowns.len());
        for vr in knowns {
            let var = variable::<M>(*vr)?;
            columns.push(var.jacobian_column().ok_or_else(|| {
                Failure::rejected(format!("{} is neither a state nor an input", var.name))
            })?);
        }
        let mut block = Vec::with_capacity(unknowns.len());
        for vr in unknowns {
            let var = variable::<M>(*vr)?;
            let row = var.jacobian.ok_or_else(|| {
                Failure::rejected(format!(
                    "{} is neither an output nor a state derivative",
                    var.name
                ))
            })?(&jacobian);
            block.push(columns.iter().map(|&k| row.as_ref()[k]).collect());
        }
        Ok(block)
    }

    /// A product of the block of the analytical Jacobian of `unknowns` (outputs, state
    /// derivatives) by `knowns` (states, inputs) with `seed`: `J * seed`, one value per
    /// unknown (`fmi2GetDirectionalDerivative`, `fmi3GetDirectionalDerivative`), or
    /// `seed^T * J`, one value per known (`fmi3GetAdjointDerivative`).
    pub fn jacobian_product(
        &self,
        product: Product,
        (unknowns, knowns): (&[u32], &[u32]),
        seed: &[f64],
        out: &mut [f64],
    ) -> Outcome {
        if let Some(k) = seed.iter().position(|x| !x.is_finite()) {
            return Err(Failure::rejected(format!("seed {k} is {}", seed[k])));
        }
        let block = self.jacobian_block(unknowns, knowns)?;
        match product {
            Product::Directional => {
                for (row, value) in block.iter().zip(out.iter_mut()) {
                    *value = row.iter().zip(seed).map(|(a, s)| a * s).sum();
                }
            }
            Product::Adjoint => {
                for (k, value) in out.iter_mut().enumerate() {
                    *value = block.iter().zip(seed).map(|(row, s)| row[k] * s).sum();
                }
            }
        }
        self.all_finite("sensitivity", out)
    }

    // Model Exchange.

    pub fn set_time(&mut self, time: f64) -> Outcome {
        if !time.is_finite() {
            return Err(Failure::rejected(format!(
                "time must be finite, got {time}"
            )));
        }
        self.sim.time = time;
        Ok(Status::Ok)
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Outcome {
        exact_length("continuous states", x.len(), M::nominals().len())?;
        if let Some(bad) = x.iter().position(|v| !v.is_finite()) {
            return Err(Failure::rejected(format!(
                "continuous state {bad} must be finite, got {}",
                x[bad]
            )));
        }
        self.sim.values.state_mut().copy_from_slice(x);
        Ok(Status::Ok)
    }

    pub fn get_continuous_states(&self, out: &mut [f64]) -> Outcome {
        exact_length("continuous states", out.len(), M::nominals().len())?;
        out.copy_from_slice(self.sim.values.state());
        Ok(Status::Ok)
    }

    pub fn get_derivatives(&self, out: &mut [f64]) -> Outcome {
        exact_length("derivatives", out.len(), M::nominals().len())?;
        self.sim.values.derivatives(out);
        self.all_finite("state derivative", out)
    }

    pub fn get_event_indicators(&self, out: &mut [f64]) -> Outcome {
        exact_length("event indicators", out.len(), M::EVENT_INDICATORS)?;
        self.sim.values.event_indicators(out);
        self.all_finite("event indicator", out)
    }

    pub fn get_nominals(&self, out: &mut [f64]) -> Outcome {
        exact_length("continuous states", out.len(), M::nominals().len())?;
        out.copy_from_slice(M::nominals());
        Ok(Status::Ok)
    }

    pub fn enter_mode(&mut self, state: State) -> Outcome {
        self.sim.state = state;
        Ok(Status::Ok)
    }
}
