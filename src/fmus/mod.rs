//! The five models as FMUs: each model's FMI side in one folder (its values, its one
//! variable table, its documentation page and its icon), and what binds a model to both
//! editions: its GUID, and [`export_fmu!`](crate::export_fmu), which gives a cdylib the
//! entry points of FMI 2.0 and FMI 3.0 for it.
//!
//! This is the top of the crate: it may use the shared layer ([`crate::fmi`]) and both
//! editions; nothing below it names a model.

use std::sync::OnceLock;

use crate::fmi::base::fnv1a_128;
use crate::fmi::model::FmuModel;
use crate::model::InitialState;

pub mod bogie;
pub mod carbody;
pub mod frame;
pub mod vehicle;
pub mod wheelset;

#[cfg(test)]
mod tests;

/// The `terminalKind` of the connection of a wheelset to the bogie frame.
pub const FRAME_CONNECTION: &str = "wheelset_hunting.FrameConnection";
/// The `terminalKind` of the connection of a bogie frame to the carbody (the secondary
/// suspension between them).
pub const SECONDARY_CONNECTION: &str = "wheelset_hunting.SecondaryConnection";

/// The GUID of model `M`, kept in `cell`: the digest of its FMI 2.0 description written
/// with an empty `guid`, so that any change of the interface gives a new GUID and a master
/// can never pair a binary with a foreign description. FMI 3.0's `instantiationToken` and
/// the header of serialized FMU states are the same string ([`FmuModel::guid`]).
pub fn guid<M: FmuModel>(cell: &'static OnceLock<[u8; 38]>) -> &'static str {
    // Kept inline (no heap), so that unloading the library leaves nothing allocated.
    let bytes = cell.get_or_init(|| {
        let description = crate::fmi2::model_description::without_guid::<M>();
        let hex = format!("{:032x}", fnv1a_128(description.as_bytes()));
        let text = format!(
            "{{{}-{}-{}-{}-{}}}",
            &hex[0..8],
            &hex[8..12],
            &hex[12..16],
            &hex[16..20],
            &hex[20..32]
        );
        text.as_bytes()
            .try_into()
            .expect("a braced GUID has 38 characters")
    });
    std::str::from_utf8(bytes).expect("hex digits are ASCII")
}

/// The items of an [`FmuModel`] impl that every model writes the same way: its table, its
/// GUID (a `static` of each model: a generic function's `static` would be shared by all
/// models), its state vector (a field of the values, `$states` long), its nominals, its
/// switching functions (the event indicators, `$switching`), the integrator for both, and
/// the types of its equations, Jacobian and Jacobian rows.
macro_rules! model_items {
    (table: $table:ident, state: $state:ident[$states:expr], nominals: $nominals:expr,
     switching: $switching:expr,
     system: $system:ty, jacobian: $jacobian:ty, gradient: $gradient:ty $(,)?) => {
        const EVENT_INDICATORS: usize = $switching;

        type Solver = $crate::fmi::model::Integrator<$states, $switching>;
        type System = $system;
        type Jacobian = $jacobian;
        type Gradient = $gradient;

        fn variables() -> &'static [$crate::fmi::model::Variable<Self>] {
            &$table
        }

        fn guid() -> &'static str {
            static GUID: std::sync::OnceLock<[u8; 38]> = std::sync::OnceLock::new();
            $crate::fmus::guid::<Self>(&GUID)
        }

        fn nominals() -> &'static [f64] {
            &$nominals
        }

        fn state(&self) -> &[f64] {
            &self.$state
        }

        fn state_mut(&mut self) -> &mut [f64] {
            &mut self.$state
        }
    };
}
pub(crate) use model_items;

/// Start values of a generic point ([`FmuModel::generic_point`]): every state away from zero.
pub const GENERIC_START: InitialState = InitialState {
    y0: 0.002,
    yd0: 0.03,
    psi0: 0.001,
    psid0: 0.02,
};
