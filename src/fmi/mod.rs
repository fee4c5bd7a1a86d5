//! The layer both FMI editions share, generic over [`model::FmuModel`] and free of any
//! edition's C types: an instance and its state machine ([`instance`]), the one gate every
//! entry point goes through ([`guard`]), the bodies the editions' entry points share
//! ([`calls`]), the variable tables ([`model`], [`table`]), FMU states ([`fmu_state`]),
//! logging, and what both descriptions, the documentation page and the icon are made of.
//!
//! Inside the layer the modules import each other in one direction only, from the bottom:
//! `base` (nothing) <- `icon`, `logging` <- `model` <- `table`, `simulation` <- `fmu_state`
//! <- `instance` <- `guard` <- `calls`; `description` and `documentation` read `model`,
//! `table` and `simulation`. `ARCHITECTURE.md` has the rules between the layers.

pub mod base;
pub mod calls;
pub mod description;
pub mod documentation;
pub mod export;
pub mod fmu_state;
pub mod guard;
pub mod icon;
pub mod instance;
pub mod logging;
pub mod model;
pub mod simulation;
pub mod table;
