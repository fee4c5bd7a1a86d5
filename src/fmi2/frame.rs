//! The bogie-frame FMU (`BogieFrame`): its values, its one variable table [`VARIABLES`] and
//! the glue from [`FmuModel`] to the model of [`crate::model::frame`].

use std::sync::OnceLock;

use serde::{Deserialize, Serialize};

use super::model::{FmuModel, ModelInfo};
use super::variables::units::*;
use super::variables::{self, Variability, Variable};
use crate::integrator::{Dopri5, IntegrationError};
use crate::model::frame::{
    Frame, FrameGradient, FrameJacobian, FrameParams, FrameRamp, Position, Reaction, E_SECONDARY,
    FRAME_INPUT_LEN, FRAME_LEN, FRAME_NOMINALS, PSIDF, PSIF, YDF, YF,
};
use crate::model::{unit, FrameMotion, InitialState};

/// Everything a variable of the frame reads or writes.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Values {
    pub params: FrameParams,
    /// Start values of `y`, `yd`, `psi`, `psid`.
    pub init: InitialState,
    pub front: Reaction,
    pub rear: Reaction,
    /// `[y, yd, psi, psid, E_diss]`.
    pub x: [f64; FRAME_LEN],
}

const CENTRED: InitialState = InitialState {
    y0: 0.0,
    yd0: 0.0,
    psi0: 0.0,
    psid0: 0.0,
};

impl Default for Values {
    fn default() -> Self {
        Values {
            params: FrameParams::default(),
            init: CENTRED,
            front: Reaction::default(),
            rear: Reaction::default(),
            x: start_state(&CENTRED),
        }
    }
}

fn start_state(init: &InitialState) -> [f64; FRAME_LEN] {
    [init.y0, init.yd0, init.psi0, init.psid0, 0.0]
}

impl Values {
    pub fn frame(&self) -> Frame {
        Frame {
            params: self.params,
            front: self.front,
            rear: self.rear,
        }
    }

    fn motion(&self, at: Position) -> FrameMotion {
        self.frame().motion_at(&self.x, at)
    }

    /// Natural frequency [Hz] of a mode of the frame on its secondary springs alone,
    /// `sqrt(stiffness/inertia)/(2*pi)`.
    fn frequency(stiffness: f64, inertia: f64) -> f64 {
        (stiffness / inertia).sqrt() / (2.0 * std::f64::consts::PI)
    }
}

impl FmuModel for Values {
    const INFO: ModelInfo = ModelInfo {
        identifier: "BogieFrame",
        description: "Bogie frame, lateral and yaw, on a secondary suspension to a fixed \
                      carbody, loaded by the suspension reactions of two wheelsets",
        default_stop_time: 20.0,
        default_step_size: 1e-3,
        documentation: super::documentation::FRAME,
    };
    /// The secondary dampers are linear: nothing to switch.
    const EVENT_INDICATORS: usize = 0;

    type Solver = Dopri5<FRAME_LEN>;
    type Jacobian = FrameJacobian;
    type Gradient = FrameGradient;

    fn variables() -> &'static [Variable<Values>] {
        &VARIABLES
    }

    fn guid_cell() -> &'static OnceLock<[u8; 38]> {
        static GUID: OnceLock<[u8; 38]> = OnceLock::new();
        &GUID
    }

    fn nominals() -> &'static [f64] {
        &FRAME_NOMINALS
    }

    fn state(&self) -> &[f64] {
        &self.x
    }

    fn state_mut(&mut self) -> &mut [f64] {
        &mut self.x
    }

    fn restart_state(&mut self) {
        self.x = start_state(&self.init);
    }

    fn validate(&self) -> Result<(), String> {
        self.params.validate()
    }

    fn derivatives(&self, out: &mut [f64]) {
        out.copy_from_slice(&self.frame().derivatives(&self.x));
    }

    fn event_indicators(&self, _out: &mut [f64]) {}

    fn jacobian(&self) -> FrameJacobian {
        self.frame().jacobian(&self.x)
    }

    fn solver(tolerance: f64) -> Dopri5<FRAME_LEN> {
        Dopri5::scaled(tolerance, &FRAME_NOMINALS)
    }

    fn integrate(
        &mut self,
        solver: &mut Dopri5<FRAME_LEN>,
        t: &mut f64,
        target: f64,
        rates: &[f64],
    ) -> Result<(), IntegrationError> {
        let rates: [f64; FRAME_INPUT_LEN] = rates.try_into().expect("one rate per input");
        if rates == [0.0; FRAME_INPUT_LEN] {
            return solver.integrate(&self.frame(), t, &mut self.x, target);
        }
        let ramp = FrameRamp {
            start: self.frame(),
            t0: *t,
            rates,
        };
        let result = solver.integrate(&ramp, t, &mut self.x, target);
        let end = ramp.at(*t);
        self.front = end.front;
        self.rear = end.rear;
        result
    }
}

/// Every variable of the frame, in the order of `ModelVariables`.
pub fn variables() -> &'static [Variable<Values>] {
    &VARIABLES
}

/// The frame's variable called `name`.
pub fn by_name(name: &str) -> Option<&'static Variable<Values>> {
    variables::by_name::<Values>(name)
}

use Variability::{Fixed, Tunable};

/// A variable of this table (the closures of the table need their type named).
type Var = Variable<Values>;

const INPUTS: [&str; 4] = [
    "front_force_y",
    "front_moment_z",
    "rear_force_y",
    "rear_moment_z",
];

/// One output of the frame motion at a wheelset: `$field` of [`FrameMotion`], row `$row` of
/// the motion rows of [`FrameJacobian`].
macro_rules! motion_output {
    ($vr:expr, $name:literal, $at:ident, $side:ident, $field:ident, $row:expr, $unit:expr,
     $what:literal, $deps:expr, $initial:expr) => {
        Var::output(
            $vr,
            $name,
            $unit,
            $what,
            |v| v.motion(Position::$at).$field,
            $deps,
            $initial,
        )
        .jacobian(|j| j.$side[$row])
    };
}

/// `y0`, `yd0`, `psi0`, `psid0`.
const START_VARS: [Var; 4] = variables::start_values!(Var, 8);

/// The table itself: a `static`, so that it is built by the compiler and never allocated.
static VARIABLES: [Variable<Values>; 36] = [
    Var::parameter(
        0,
        "mass",
        Fixed,
        KG,
        "Frame mass m_f (must be > 0)",
        |v| v.params.mass,
        |v, x| v.params.mass = x,
    )
    .positive(),
    Var::parameter(
        1,
        "yaw_inertia",
        Fixed,
        KG_M2,
        "Yaw moment of inertia I_fz of the frame (must be > 0)",
        |v| v.params.yaw_inertia,
        |v, x| v.params.yaw_inertia = x,
    )
    .positive(),
    Var::parameter(
        2,
        "a",
        Fixed,
        LENGTH,
        "Semi-wheelbase: the front wheelset sits at +a, the rear one at -a (must be > 0)",
        |v| v.params.semi_wheelbase,
        |v, x| v.params.semi_wheelbase = x,
    )
    .positive(),
    Var::parameter(
        3,
        "ky2",
        Fixed,
        STIFFNESS,
        "Lateral stiffness of each of the two secondary springs",
        |v| v.params.ky2,
        |v, x| v.params.ky2 = x,
    )
    .min(0.0),
    Var::parameter(
        4,
        "cy2",
        Tunable,
        DAMPING,
        "Lateral coefficient of each of the two secondary dampers",
        |v| v.params.cy2,
        |v, x| v.params.cy2 = x,
    )
    .min(0.0),
    Var::parameter(
        5,
        "kx2",
        Fixed,
        STIFFNESS,
        "Longitudinal stiffness of each of the two secondary springs, at +/-b2: yaw \
         stiffness 2*b2^2*kx2",
        |v| v.params.kx2,
        |v, x| v.params.kx2 = x,
    )
    .min(0.0),
    Var::parameter(
        6,
        "cx2",
        Tunable,
        DAMPING,
        "Longitudinal coefficient of each of the two secondary (yaw) dampers, at +/-b2",
        |v| v.params.cx2,
        |v, x| v.params.cx2 = x,
    )
    .min(0.0),
    Var::parameter(
        7,
        "b2",
        Fixed,
        LENGTH,
        "Lateral semi-spacing of the secondary springs and dampers (must be > 0)",
        |v| v.params.b2,
        |v, x| v.params.b2 = x,
    )
    .positive(),
    START_VARS[0],
    START_VARS[1],
    START_VARS[2],
    START_VARS[3],
    Var::input(
        12,
        INPUTS[0],
        N,
        "Lateral force of the front wheelset's primary suspension on the frame, at +a \
         (the wheelset FMU's frame_force_y)",
        |v| v.front.force_y,
        |v, x| v.front.force_y = x,
    ),
    Var::input(
        13,
        INPUTS[1],
        NM,
        "Yaw moment of the front wheelset's primary suspension on the frame (the wheelset \
         FMU's frame_moment_z)",
        |v| v.front.moment_z,
        |v, x| v.front.moment_z = x,
    ),
    Var::input(
        14,
        INPUTS[2],
        N,
        "Lateral force of the rear wheelset's primary suspension on the frame, at -a",
        |v| v.rear.force_y,
        |v, x| v.rear.force_y = x,
    ),
    Var::input(
        15,
        INPUTS[3],
        NM,
        "Yaw moment of the rear wheelset's primary suspension on the frame",
        |v| v.rear.moment_z,
        |v, x| v.rear.moment_z = x,
    ),
    Var::output(
        16,
        "y",
        M,
        "Lateral displacement y_f of the frame centre",
        |v| v.x[YF],
        &["y"],
        &["y0"],
    )
    .jacobian(|_| unit(YF))
    .state(YF),
    Var::output(
        17,
        "yd",
        M_S,
        "Lateral velocity of the frame centre",
        |v| v.x[YDF],
        &["yd"],
        &["yd0"],
    )
    .jacobian(|_| unit(YDF))
    .state(YDF),
    Var::output(
        18,
        "psi",
        RAD,
        "Yaw angle psi_f of the frame",
        |v| v.x[PSIF],
        &["psi"],
        &["psi0"],
    )
    .jacobian(|_| unit(PSIF))
    .state(PSIF),
    Var::output(
        19,
        "psid",
        RAD_S,
        "Yaw rate of the frame",
        |v| v.x[PSIDF],
        &["psid"],
        &["psid0"],
    )
    .jacobian(|_| unit(PSIDF))
    .state(PSIDF),
    Var::output(
        20,
        "E_diss",
        J,
        "Energy dissipated in the secondary dampers since the start",
        |v| v.x[E_SECONDARY],
        &["E_diss"],
        &[],
    )
    .jacobian(|_| unit(E_SECONDARY))
    .state(E_SECONDARY),
    motion_output!(
        21,
        "front_y",
        Front,
        front,
        y,
        0,
        M,
        "Lateral displacement of the frame at the front wheelset, y + a*psi (to its frame_y)",
        &["y", "psi"],
        &["a", "y0", "psi0"]
    ),
    motion_output!(
        22,
        "front_yd",
        Front,
        front,
        yd,
        1,
        M_S,
        "Lateral velocity of the frame at the front wheelset, yd + a*psid (to its frame_yd)",
        &["yd", "psid"],
        &["a", "yd0", "psid0"]
    ),
    motion_output!(
        23,
        "front_psi",
        Front,
        front,
        psi,
        2,
        RAD,
        "Yaw angle of the frame, for the front wheelset (to its frame_psi)",
        &["psi"],
        &["psi0"]
    ),
    motion_output!(
        24,
        "front_psid",
        Front,
        front,
        psid,
        3,
        RAD_S,
        "Yaw rate of the frame, for the front wheelset (to its frame_psid)",
        &["psid"],
        &["psid0"]
    ),
    motion_output!(
        25,
        "rear_y",
        Rear,
        rear,
        y,
        0,
        M,
        "Lateral displacement of the frame at the rear wheelset, y - a*psi (to its frame_y)",
        &["y", "psi"],
        &["a", "y0", "psi0"]
    ),
    motion_output!(
        26,
        "rear_yd",
        Rear,
        rear,
        yd,
        1,
        M_S,
        "Lateral velocity of the frame at the rear wheelset, yd - a*psid (to its frame_yd)",
        &["yd", "psid"],
        &["a", "yd0", "psid0"]
    ),
    motion_output!(
        27,
        "rear_psi",
        Rear,
        rear,
        psi,
        2,
        RAD,
        "Yaw angle of the frame, for the rear wheelset (to its frame_psi)",
        &["psi"],
        &["psi0"]
    ),
    motion_output!(
        28,
        "rear_psid",
        Rear,
        rear,
        psid,
        3,
        RAD_S,
        "Yaw rate of the frame, for the rear wheelset (to its frame_psid)",
        &["psid"],
        &["psid0"]
    ),
    Var::derivative(
        29,
        "der(y)",
        YF,
        M_S,
        "Time derivative of y",
        |v| v.frame().derivatives(&v.x)[YF],
        &["yd"],
        &["yd0"],
    )
    .jacobian(|j| j.derivatives[YF]),
    Var::derivative(
        30,
        "der(yd)",
        YDF,
        ACCELERATION,
        "Lateral acceleration of the frame",
        |v| v.frame().derivatives(&v.x)[YDF],
        &["y", "yd", "front_force_y", "rear_force_y"],
        &[
            "mass",
            "ky2",
            "cy2",
            "y0",
            "yd0",
            "front_force_y",
            "rear_force_y",
        ],
    )
    .jacobian(|j| j.derivatives[YDF]),
    Var::derivative(
        31,
        "der(psi)",
        PSIF,
        RAD_S,
        "Time derivative of psi",
        |v| v.frame().derivatives(&v.x)[PSIF],
        &["psid"],
        &["psid0"],
    )
    .jacobian(|j| j.derivatives[PSIF]),
    Var::derivative(
        32,
        "der(psid)",
        PSIDF,
        ANGULAR_ACCELERATION,
        "Yaw acceleration of the frame",
        |v| v.frame().derivatives(&v.x)[PSIDF],
        &[
            "psi",
            "psid",
            "front_force_y",
            "front_moment_z",
            "rear_force_y",
            "rear_moment_z",
        ],
        &[
            "yaw_inertia",
            "a",
            "kx2",
            "cx2",
            "b2",
            "psi0",
            "psid0",
            "front_force_y",
            "front_moment_z",
            "rear_force_y",
            "rear_moment_z",
        ],
    )
    .jacobian(|j| j.derivatives[PSIDF]),
    Var::derivative(
        33,
        "der(E_diss)",
        E_SECONDARY,
        POWER,
        "Power dissipated in the secondary dampers",
        |v| v.frame().derivatives(&v.x)[E_SECONDARY],
        &["yd", "psid"],
        &["cy2", "cx2", "b2", "yd0", "psid0"],
    )
    .jacobian(|j| j.derivatives[E_SECONDARY]),
    Var::calculated(
        34,
        "lateral_frequency",
        Fixed,
        FREQUENCY,
        "Natural frequency of the frame's lateral mode on the secondary springs alone, \
         sqrt(2*ky2/mass)/(2*pi)",
        |v| Values::frequency(2.0 * v.params.ky2, v.params.mass),
        &["mass", "ky2"],
    ),
    Var::calculated(
        35,
        "yaw_frequency",
        Fixed,
        FREQUENCY,
        "Natural frequency of the frame's yaw mode on the secondary springs alone, \
         sqrt(2*b2^2*kx2/yaw_inertia)/(2*pi)",
        |v| {
            Values::frequency(
                2.0 * v.params.b2.powi(2) * v.params.kx2,
                v.params.yaw_inertia,
            )
        },
        &["yaw_inertia", "kx2", "b2"],
    ),
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::variables::{checks, inputs};

    #[test]
    fn the_table_is_consistent() {
        // Yaw dampers on, so that every declared dependency has a non-zero partial.
        let mut point = Values {
            x: [0.002, 0.03, 0.001, 0.02, 5.0],
            front: Reaction {
                force_y: 1200.0,
                moment_z: -300.0,
            },
            rear: Reaction {
                force_y: -800.0,
                moment_z: 150.0,
            },
            ..Values::default()
        };
        point.params.cx2 = 1e4;
        checks::table_is_consistent::<Values>(&point);
    }

    #[test]
    fn inputs_are_in_the_order_of_the_ramp() {
        let names: Vec<&str> = inputs::<Values>().map(|v| v.name).collect();
        assert_eq!(names, INPUTS);
        // FrameRamp::at reads the rates in this order: a ramp of one input moves only it.
        for (k, var) in inputs::<Values>().enumerate() {
            let mut rates = [0.0; FRAME_INPUT_LEN];
            rates[k] = 2.0;
            let start = Values::default();
            let ramp = FrameRamp {
                start: start.frame(),
                t0: 1.0,
                rates,
            };
            let end = Values {
                front: ramp.at(1.5).front,
                rear: ramp.at(1.5).rear,
                ..start.clone()
            };
            for (j, other) in inputs::<Values>().enumerate() {
                let expected = if j == k { 1.0 } else { 0.0 };
                assert_eq!((other.get)(&end), expected, "ramp of {}", var.name);
            }
        }
    }
}
