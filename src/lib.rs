//! A railway wheelset with elastic joints and anti-hunting dampers, a bogie frame and a
//! monolithic bogie, as FMI 2.0 and FMI 3.0 units (Co-Simulation and Model Exchange).
//!
//! The layers, each knowing nothing of those above it (`ARCHITECTURE.md` has the rules):
//! - [`model`]: the physics of the paper (creep forces, damper law, equations of motion,
//!   linearisation); pure functions of parameters, inputs and state.
//! - [`integrator`]: adaptive embedded Runge-Kutta methods with dense output and location of
//!   the points where the right-hand side is not smooth; they know nothing of wheelsets.
//! - [`fmi`]: what both FMI editions share, generic over a model: instance and state machine,
//!   the guard, variable tables, FMU states, logging.
//! - [`fmi2`] and [`fmi3`]: each edition alone (its C types, entry points and description
//!   writer); neither imports the other.
//! - [`fmus`]: the three models as FMUs (each one's table, page and icon in its folder), and
//!   [`export_fmu!`], which makes a cdylib one of them.

pub mod fmi;
pub mod fmi2;
pub mod fmi3;
pub mod fmus;
pub mod integrator;
pub mod model;

/// Exports the FMI 2.0 and FMI 3.0 entry points of one model from the cdylib that calls it,
/// once: `wheelset_hunting::export_fmu!(wheelset_hunting::fmus::wheelset::Values);`.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        $crate::export_fmi2!($model);
        $crate::export_fmi3!($model);
    };
}
