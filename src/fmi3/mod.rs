//! FMI 3.0 alone: its C types ([`types`]), its entry points ([`api`], exported for one model
//! by `export_fmi3!`), its `modelDescription.xml` and `terminalsAndIcons.xml`
//! ([`model_description`]). The instances, the guard, the FMU states, the tables, the
//! models and the integrator are the shared layer's ([`crate::fmi`]), as for FMI 2.0. One
//! library exports the functions of both standards; an instance accepts only the functions of
//! the standard that made it.

pub mod api;
pub mod model_description;
pub mod types;
