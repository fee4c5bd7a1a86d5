//! A railway wheelset with elastic joints and anti-hunting dampers, as an FMI 2.0
//! Co-Simulation unit.
//!
//! The crate has three layers that know nothing of the layer above them:
//! - [`model`]: the physics of the paper (creep forces, damper law, equations of motion,
//!   linearisation); pure functions of parameters, inputs and state.
//! - [`integrator`]: an adaptive embedded Runge-Kutta method with dense output and location
//!   of the points where the right-hand side is not smooth; it knows nothing of wheelsets.
//! - [`fmi2`]: the FMI 2.0 glue: variable table, modelDescription, state machine, logging and
//!   the `extern "C"` entry points.

pub mod fmi2;
pub mod fmi3;
pub mod integrator;
pub mod model;
