//! FMI 2.0 glue around the models: the variable tables, `modelDescription.xml`, the state
//! machine, logging and the C entry points. Written once, generic over [`model::FmuModel`];
//! [`wheelset`] and [`frame`] are the two models' variable tables and adapters.

pub mod api;
pub mod bogie;
pub mod documentation;
pub mod fmu_state;
pub mod frame;
pub mod guard;
pub mod icon;
pub mod instance;
pub mod logging;
pub mod model;
pub mod model_description;
pub mod types;
pub mod variables;
pub mod wheelset;
