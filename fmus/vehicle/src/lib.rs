//! The shared library of the `VehicleHunting` FMU: the FMI 2.0 and FMI 3.0 entry points for
//! the vehicle model. Everything is in the `wheelset_hunting` crate; this crate only names
//! the model.

wheelset_hunting::export_fmu!(wheelset_hunting::fmus::vehicle::Values);
