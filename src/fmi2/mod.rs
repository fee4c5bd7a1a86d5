//! FMI 2.0 alone: its C types ([`types`]), its entry points ([`api`], exported for one model
//! by `export_fmi2!`) and its `modelDescription.xml` ([`model_description`]). Everything
//! else is the shared layer, [`crate::fmi`].

pub mod api;
pub mod model_description;
pub mod types;
