//! FMI 3.0 glue around the same models, tables and instances as [`crate::fmi2`]: only what
//! the standards spell differently is here (the C types, the entry points and their state
//! tables, `modelDescription.xml` and `terminalsAndIcons.xml`). One library exports the
//! functions of both standards; an instance accepts only the functions of the standard that
//! made it.

pub mod api;
pub mod model_description;
pub mod types;
