//! The wheelset FMU (`WheelsetHunting`): its values, its one variable table [`VARIABLES`]
//! and the glue from [`FmuModel`] to the model of [`crate::model::wheelset`].

use std::cell::OnceCell;
use std::sync::OnceLock;

use serde::{Deserialize, Serialize};

use super::model::{FmuModel, ModelInfo};
use super::variables::units::*;
use super::variables::{self, Variability, Variable};
use crate::integrator::{Dopri5, IntegrationError};
use crate::model::wheelset::{
    Gradient, InputRamp, Jacobian, E_DISS, INPUT_LEN, NOMINALS, PSI, PSID, SWITCH_LEN, Y, YD,
};
use crate::model::{linear, unit};
use crate::model::{
    FrameMotion, InitialState, Outputs, TrackInput, Wheelset, WheelsetParams, STATE_LEN,
};

/// Everything a variable reads or writes: parameters, inputs and the current state. Its
/// serialization (all but the cache) is what an FMU state keeps of the model.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Values {
    pub params: WheelsetParams,
    pub init: InitialState,
    pub frame: FrameMotion,
    /// Forward speed [m/s].
    pub v: f64,
    /// Lateral alignment of the track under the wheelset.
    pub track: TrackInput,
    /// `[y, yd, psi, psid, e_diss]`.
    pub x: [f64; STATE_LEN],
    #[serde(skip)]
    derived: OnceCell<Derived>,
}

/// Calculated parameters, computed once per parameter set (the eigenvalue scan costs
/// about a millisecond, and some masters read every variable at every step).
#[derive(Clone, Copy, Debug)]
struct Derived {
    v_crit_linear: f64,
    omega_c: f64,
    v_c_formula8: f64,
    v_c_formula8_approx: f64,
}

impl Default for Values {
    fn default() -> Self {
        let init = InitialState::default();
        Values {
            params: WheelsetParams::default(),
            init,
            frame: FrameMotion::default(),
            v: 83.33,
            track: TrackInput::default(),
            x: Wheelset::initial_state(&init),
            derived: OnceCell::new(),
        }
    }
}

impl Values {
    pub fn wheelset(&self) -> Wheelset {
        Wheelset {
            track: self.track,
            ..Wheelset::new(self.params, self.frame, self.v)
        }
    }

    pub fn outputs(&self) -> Outputs {
        self.wheelset().outputs(&self.x)
    }

    pub fn derivatives(&self) -> [f64; STATE_LEN] {
        self.wheelset().derivatives(&self.x)
    }

    fn derived(&self) -> Derived {
        *self.derived.get_or_init(|| Derived {
            v_crit_linear: linear::critical_speed(&self.params),
            omega_c: linear::omega_c_formula8(&self.params),
            v_c_formula8: linear::critical_speed_formula8(&self.params),
            v_c_formula8_approx: linear::critical_speed_formula8_approx(&self.params),
        })
    }
}

impl FmuModel for Values {
    const INFO: ModelInfo = ModelInfo {
        identifier: "WheelsetHunting",
        description: "Railway wheelset with elastic joints and linear or nonlinear \
                      (displacement-dependent) anti-hunting dampers, linear creep forces",
        default_stop_time: 20.0,
        default_step_size: 1e-3,
        documentation: super::documentation::WHEELSET,
    };
    /// One per switching function of the damper law (zero stroke and zero stroke rate of
    /// each damper), so that a Model Exchange solver restarts at each kink.
    const EVENT_INDICATORS: usize = SWITCH_LEN;

    type Solver = Dopri5<STATE_LEN>;
    type Jacobian = Jacobian;
    type Gradient = Gradient;

    fn variables() -> &'static [Variable<Values>] {
        &VARIABLES
    }

    fn guid_cell() -> &'static OnceLock<[u8; 38]> {
        static GUID: OnceLock<[u8; 38]> = OnceLock::new();
        &GUID
    }

    fn nominals() -> &'static [f64] {
        &NOMINALS
    }

    fn state(&self) -> &[f64] {
        &self.x
    }

    fn state_mut(&mut self) -> &mut [f64] {
        &mut self.x
    }

    /// The start values `y0 .. psid0`, with no energy dissipated.
    fn restart_state(&mut self) {
        self.x = Wheelset::initial_state(&self.init);
    }

    /// The calculated parameters are computed again on the next read.
    fn parameters_changed(&mut self) {
        self.derived = OnceCell::new();
    }

    fn validate(&self) -> Result<(), String> {
        self.params.validate()?;
        if !(self.v.is_finite() && self.v > 0.0) {
            return Err(format!("v must be finite and > 0, got {}", self.v));
        }
        Ok(())
    }

    fn derivatives(&self, out: &mut [f64]) {
        out.copy_from_slice(&Values::derivatives(self));
    }

    fn event_indicators(&self, out: &mut [f64]) {
        out.copy_from_slice(&self.wheelset().switching(&self.x));
    }

    fn jacobian(&self) -> Jacobian {
        self.wheelset().jacobian(&self.x)
    }

    fn solver(tolerance: f64) -> Dopri5<STATE_LEN> {
        Dopri5::scaled(tolerance, &NOMINALS)
    }

    fn integrate(
        &mut self,
        solver: &mut Dopri5<STATE_LEN>,
        t: &mut f64,
        target: f64,
        rates: &[f64],
    ) -> Result<(), IntegrationError> {
        let rates: [f64; INPUT_LEN] = rates.try_into().expect("one rate per input");
        if rates == [0.0; INPUT_LEN] {
            return solver.integrate(&self.wheelset(), t, &mut self.x, target);
        }
        let ramp = InputRamp {
            start: self.wheelset(),
            t0: *t,
            rates,
        };
        let result = solver.integrate(&ramp, t, &mut self.x, target);
        let end = ramp.at(*t);
        self.frame = end.frame;
        self.v = end.v;
        self.track = end.track;
        result
    }
}

use Variability::{Fixed, Tunable};

/// A variable of this table (the closures of the table need their type named).
type Var = Variable<Values>;

const DAMPER_X: [&str; 5] = [
    "damper_x.c",
    "damper_x.a",
    "damper_x.alpha",
    "damper_x.beta",
    "damper_x.eps",
];
const DAMPER_Y: [&str; 5] = [
    "damper_y.c",
    "damper_y.a",
    "damper_y.alpha",
    "damper_y.beta",
    "damper_y.eps",
];

/// One coefficient of a damper law, eq. (4).
macro_rules! damper_coefficient {
    ($vr:expr, $name:expr, $damper:ident . $field:ident, $unit:expr, $what:expr) => {
        Var::parameter(
            $vr,
            $name,
            Fixed,
            $unit,
            $what,
            |v| v.params.$damper.$field,
            |v, x| v.params.$damper.$field = x,
        )
    };
}

/// The five coefficients of one damper (longitudinal `damper_x` or lateral `damper_y`).
macro_rules! damper_parameters {
    ($first_vr:expr, $names:expr, $damper:ident, $side:literal) => {
        [
            damper_coefficient!(
                $first_vr,
                $names[0],
                $damper.c,
                DAMPING,
                concat!(
                    "Linear viscous coefficient c of each ",
                    $side,
                    " damper, eq. (4)"
                )
            )
            .min(0.0),
            damper_coefficient!(
                $first_vr + 1,
                $names[1],
                $damper.a,
                DIMENSIONLESS,
                concat!(
                    "Coefficient a of the nonlinear term of each ",
                    $side,
                    " damper, eq. (4), in N*(s/m)^beta/m^alpha"
                )
            )
            .min(0.0),
            damper_coefficient!(
                $first_vr + 2,
                $names[2],
                $damper.alpha,
                DIMENSIONLESS,
                concat!("Stroke exponent alpha of each ", $side, " damper, eq. (4)")
            )
            .min(0.0),
            damper_coefficient!(
                $first_vr + 3,
                $names[3],
                $damper.beta,
                DIMENSIONLESS,
                concat!(
                    "Stroke-rate exponent beta of each ",
                    $side,
                    " damper, eq. (4)"
                )
            )
            .min(0.0),
            damper_coefficient!(
                $first_vr + 4,
                $names[4],
                $damper.eps,
                DIMENSIONLESS,
                concat!(
                    "Asymmetry eps of each ",
                    $side,
                    " damper, eq. (4): the nonlinear ",
                    "force is scaled by 1+eps on strokes away from centre, 1-eps towards it"
                )
            )
            .range(Some(-1.0), Some(1.0)),
        ]
    };
}

/// Every variable of the wheelset, in the order of `ModelVariables`.
pub fn variables() -> &'static [Variable<Values>] {
    &VARIABLES
}

/// The wheelset's variable with value reference `vr`.
pub fn by_reference(vr: u32) -> Option<&'static Variable<Values>> {
    variables::by_reference::<Values>(vr)
}

/// The wheelset's variable called `name`.
pub fn by_name(name: &str) -> Option<&'static Variable<Values>> {
    variables::by_name::<Values>(name)
}

const LINEAR_MODEL: &[&str] = &[
    "m0",
    "I0z",
    "b",
    "e",
    "r",
    "lambda",
    "Q",
    "chi",
    "kx",
    "ky",
    DAMPER_X[0],
    DAMPER_X[1],
    DAMPER_X[2],
    DAMPER_X[3],
    DAMPER_X[4],
    DAMPER_Y[0],
    DAMPER_Y[1],
    DAMPER_Y[2],
    DAMPER_Y[3],
    DAMPER_Y[4],
];

const DAMPER_X_VARS: [Variable<Values>; 5] =
    damper_parameters!(10, DAMPER_X, damper_x, "longitudinal");
const DAMPER_Y_VARS: [Variable<Values>; 5] = damper_parameters!(15, DAMPER_Y, damper_y, "lateral");

/// `y0`, `yd0`, `psi0`, `psid0`.
const START_VARS: [Var; 4] = variables::start_values!(Var, 20);

/// The table itself: a `static`, so that it is built by the compiler and never allocated.
static VARIABLES: [Variable<Values>; 52] = [
    Var::parameter(
        0,
        "m0",
        Fixed,
        KG,
        "Wheelset mass (must be > 0)",
        |v| v.params.m0,
        |v, x| v.params.m0 = x,
    )
    .positive(),
    Var::parameter(
        1,
        "I0z",
        Fixed,
        KG_M2,
        "Central yaw moment of inertia of the wheelset (must be > 0)",
        |v| v.params.i0z,
        |v, x| v.params.i0z = x,
    )
    .positive(),
    Var::parameter(
        2,
        "b",
        Fixed,
        LENGTH,
        "Lateral semi-spacing of the longitudinal springs and dampers, their yaw arm (> 0)",
        |v| v.params.b,
        |v, x| v.params.b = x,
    )
    .positive(),
    Var::parameter(
        3,
        "e",
        Fixed,
        LENGTH,
        "Half the lateral distance between the wheel-rail contact points (> 0)",
        |v| v.params.e,
        |v, x| v.params.e = x,
    )
    .positive(),
    Var::parameter(
        4,
        "r",
        Fixed,
        LENGTH,
        "Nominal rolling radius (> 0)",
        |v| v.params.r,
        |v, x| v.params.r = x,
    )
    .positive(),
    Var::parameter(
        5,
        "lambda",
        Fixed,
        DIMENSIONLESS,
        "Equivalent conicity of the wheel treads",
        |v| v.params.lambda,
        |v, x| v.params.lambda = x,
    )
    .min(0.0),
    Var::parameter(
        6,
        "Q",
        Fixed,
        FORCE,
        "Axle load (the paper prints 75,000 kN; it is 75 kN) (> 0)",
        |v| v.params.q,
        |v, x| v.params.q = x,
    )
    .positive(),
    Var::parameter(
        7,
        "chi",
        Tunable,
        DIMENSIONLESS,
        "Creep (pseudo-sliding) coefficient, equal lateral and longitudinal, eq. (1); \
             the paper covers 50 to 400; tunable during the run (wet or dry rail)",
        |v| v.params.chi,
        |v, x| v.params.chi = x,
    )
    .min(0.0),
    Var::parameter(
        8,
        "kx",
        Fixed,
        STIFFNESS,
        "Longitudinal stiffness of each elastic joint",
        |v| v.params.kx,
        |v, x| v.params.kx = x,
    )
    .min(0.0),
    Var::parameter(
        9,
        "ky",
        Fixed,
        STIFFNESS,
        "Lateral stiffness of each elastic joint",
        |v| v.params.ky,
        |v, x| v.params.ky = x,
    )
    .min(0.0),
    DAMPER_X_VARS[0],
    DAMPER_X_VARS[1],
    DAMPER_X_VARS[2],
    DAMPER_X_VARS[3],
    DAMPER_X_VARS[4],
    DAMPER_Y_VARS[0],
    DAMPER_Y_VARS[1],
    DAMPER_Y_VARS[2],
    DAMPER_Y_VARS[3],
    DAMPER_Y_VARS[4],
    START_VARS[0],
    START_VARS[1],
    START_VARS[2],
    START_VARS[3],
    Var::input(
        30,
        "frame_y",
        M,
        "Lateral displacement of the bogie frame at the wheelset",
        |v| v.frame.y,
        |v, x| v.frame.y = x,
    ),
    Var::input(
        31,
        "frame_yd",
        M_S,
        "Lateral velocity of the bogie frame",
        |v| v.frame.yd,
        |v, x| v.frame.yd = x,
    ),
    Var::input(
        32,
        "frame_psi",
        RAD,
        "Yaw angle of the bogie frame",
        |v| v.frame.psi,
        |v, x| v.frame.psi = x,
    ),
    Var::input(
        33,
        "frame_psid",
        RAD_S,
        "Yaw rate of the bogie frame",
        |v| v.frame.psid,
        |v, x| v.frame.psid = x,
    ),
    Var::input(
        34,
        "v",
        SPEED,
        "Forward speed of the vehicle (must be > 0)",
        |v| v.v,
        |v, x| v.v = x,
    )
    .positive(),
    Var::input(
        35,
        "track_y",
        M,
        "Lateral alignment irregularity of the track under the wheelset; the conicity term \
             of eq. (1) sees y - track_y",
        |v| v.track.y,
        |v, x| v.track.y = x,
    ),
    Var::input(
        36,
        "track_yd",
        M_S,
        "Time rate of track_y (v times the rail's yaw). It does not enter the creep forces: \
             the rail's lateral velocity and its yaw cancel in the lateral creepage",
        |v| v.track.yd,
        |v, x| v.track.yd = x,
    ),
    Var::output(
        40,
        "y",
        M,
        "Lateral displacement of the wheelset centre from the track centreline",
        |v| v.x[Y],
        &["y"],
        &["y0"],
    )
    .jacobian(|_| unit(Y))
    .state(Y),
    Var::output(
        41,
        "yd",
        M_S,
        "Lateral velocity of the wheelset",
        |v| v.x[YD],
        &["yd"],
        &["yd0"],
    )
    .jacobian(|_| unit(YD))
    .state(YD),
    Var::output(
        42,
        "psi",
        RAD,
        "Yaw angle of the wheelset relative to the track",
        |v| v.x[PSI],
        &["psi"],
        &["psi0"],
    )
    .jacobian(|_| unit(PSI))
    .state(PSI),
    Var::output(
        43,
        "psid",
        RAD_S,
        "Yaw rate of the wheelset",
        |v| v.x[PSID],
        &["psid"],
        &["psid0"],
    )
    .jacobian(|_| unit(PSID))
    .state(PSID),
    Var::output(
        44,
        "Tx",
        N,
        "Longitudinal creep force on one wheel, eq. (1)",
        |v| v.outputs().creep.tx,
        &["y", "psid", "v", "track_y"],
        &[
            "e", "r", "lambda", "Q", "chi", "y0", "psid0", "v", "track_y",
        ],
    )
    .jacobian(|j| j.tx),
    Var::output(
        45,
        "Ty",
        N,
        "Lateral creep force on one wheel, eq. (1)",
        |v| v.outputs().creep.ty,
        &["yd", "psi", "v"],
        &["Q", "chi", "yd0", "psi0", "v"],
    )
    .jacobian(|j| j.ty),
    Var::output(
        46,
        "Y",
        N,
        "Total lateral wheel-rail force of the wheelset, 2*Ty",
        |v| v.outputs().lateral_force,
        &["yd", "psi", "v"],
        &["Q", "chi", "yd0", "psi0", "v"],
    )
    .jacobian(|j| j.ty.map(|g| 2.0 * g)),
    Var::output(
        47,
        "Fx",
        N,
        "Force of one longitudinal damper, eq. (4), stroke b*(psi - frame_psi)",
        |v| v.outputs().fx,
        &["psi", "psid", "frame_psi", "frame_psid"],
        &[
            "b",
            DAMPER_X[0],
            DAMPER_X[1],
            DAMPER_X[2],
            DAMPER_X[3],
            DAMPER_X[4],
            "psi0",
            "psid0",
            "frame_psi",
            "frame_psid",
        ],
    )
    .jacobian(|j| j.fx),
    Var::output(
        48,
        "Fy",
        N,
        "Force of one lateral damper, eq. (4), stroke y - frame_y",
        |v| v.outputs().fy,
        &["y", "yd", "frame_y", "frame_yd"],
        &[
            DAMPER_Y[0],
            DAMPER_Y[1],
            DAMPER_Y[2],
            DAMPER_Y[3],
            DAMPER_Y[4],
            "y0",
            "yd0",
            "frame_y",
            "frame_yd",
        ],
    )
    .jacobian(|j| j.fy),
    Var::output(
        49,
        "frame_force_y",
        N,
        "Lateral force of the suspension (springs and dampers, both sides) on the frame",
        |v| v.outputs().frame_force_y,
        &["y", "yd", "frame_y", "frame_yd"],
        &[
            "ky",
            DAMPER_Y[0],
            DAMPER_Y[1],
            DAMPER_Y[2],
            DAMPER_Y[3],
            DAMPER_Y[4],
            "y0",
            "yd0",
            "frame_y",
            "frame_yd",
        ],
    )
    .jacobian(|j| j.frame_force_y),
    Var::output(
        50,
        "frame_moment_z",
        NM,
        "Yaw moment of the suspension (springs and dampers, both sides) on the frame",
        |v| v.outputs().frame_moment_z,
        &["psi", "psid", "frame_psi", "frame_psid"],
        &[
            "b",
            "kx",
            DAMPER_X[0],
            DAMPER_X[1],
            DAMPER_X[2],
            DAMPER_X[3],
            DAMPER_X[4],
            "psi0",
            "psid0",
            "frame_psi",
            "frame_psid",
        ],
    )
    .jacobian(|j| j.frame_moment_z),
    Var::output(
        51,
        "E_diss",
        J,
        "Energy dissipated by all four dampers since the start",
        |v| v.x[E_DISS],
        &["E_diss"],
        &[],
    )
    .jacobian(|_| unit(E_DISS))
    .state(E_DISS),
    Var::derivative(
        52,
        "der(y)",
        Y,
        M_S,
        "Time derivative of y",
        |v| v.derivatives()[Y],
        &["yd"],
        &["yd0"],
    )
    .jacobian(|j| j.derivatives[Y]),
    Var::derivative(
        53,
        "der(yd)",
        YD,
        ACCELERATION,
        "Time derivative of yd, eq. (3)",
        |v| v.derivatives()[YD],
        &["y", "yd", "psi", "frame_y", "frame_yd", "v"],
        &[
            "m0",
            "Q",
            "chi",
            "ky",
            DAMPER_Y[0],
            DAMPER_Y[1],
            DAMPER_Y[2],
            DAMPER_Y[3],
            DAMPER_Y[4],
            "y0",
            "yd0",
            "psi0",
            "frame_y",
            "frame_yd",
            "v",
        ],
    )
    .jacobian(|j| j.derivatives[YD]),
    Var::derivative(
        54,
        "der(psi)",
        PSI,
        RAD_S,
        "Time derivative of psi",
        |v| v.derivatives()[PSI],
        &["psid"],
        &["psid0"],
    )
    .jacobian(|j| j.derivatives[PSI]),
    Var::derivative(
        55,
        "der(psid)",
        PSID,
        ANGULAR_ACCELERATION,
        "Time derivative of psid, eq. (3)",
        |v| v.derivatives()[PSID],
        &[
            "y",
            "psi",
            "psid",
            "frame_psi",
            "frame_psid",
            "v",
            "track_y",
        ],
        &[
            "I0z",
            "b",
            "e",
            "r",
            "lambda",
            "Q",
            "chi",
            "kx",
            DAMPER_X[0],
            DAMPER_X[1],
            DAMPER_X[2],
            DAMPER_X[3],
            DAMPER_X[4],
            "y0",
            "psi0",
            "psid0",
            "frame_psi",
            "frame_psid",
            "v",
            "track_y",
        ],
    )
    .jacobian(|j| j.derivatives[PSID]),
    Var::derivative(
        56,
        "der(E_diss)",
        E_DISS,
        POWER,
        "Power dissipated by all four dampers",
        |v| v.derivatives()[E_DISS],
        &[
            "y",
            "yd",
            "psi",
            "psid",
            "frame_y",
            "frame_yd",
            "frame_psi",
            "frame_psid",
        ],
        &[
            "b",
            DAMPER_X[0],
            DAMPER_X[1],
            DAMPER_X[2],
            DAMPER_X[3],
            DAMPER_X[4],
            DAMPER_Y[0],
            DAMPER_Y[1],
            DAMPER_Y[2],
            DAMPER_Y[3],
            DAMPER_Y[4],
            "y0",
            "yd0",
            "psi0",
            "psid0",
            "frame_y",
            "frame_yd",
            "frame_psi",
            "frame_psid",
        ],
    )
    .jacobian(|j| j.derivatives[E_DISS]),
    Var::calculated(
        60,
        "v_crit_linear",
        Tunable,
        SPEED,
        "Critical speed of the linearised system: lowest speed with an eigenvalue of the \
             state matrix in the right half-plane (inf if none up to 2000 m/s, NaN if the \
             eigenvalues cannot be computed for the parameters)",
        |v| v.derived().v_crit_linear,
        LINEAR_MODEL,
    ),
    Var::calculated(
        61,
        "omega_c",
        Fixed,
        PULSATION,
        "Critical pulsation of the undamped wheelset, eq. (8), with I0z = m0*e^2",
        |v| v.derived().omega_c,
        &["m0", "b", "e", "kx", "ky"],
    ),
    Var::calculated(
        62,
        "v_c_formula8",
        Tunable,
        SPEED,
        "Critical speed of the undamped wheelset by eq. (8), full form",
        |v| v.derived().v_c_formula8,
        &["m0", "b", "e", "r", "lambda", "Q", "chi", "kx", "ky"],
    ),
    Var::calculated(
        63,
        "v_c_formula8_approx",
        Fixed,
        SPEED,
        "Critical speed of the undamped wheelset by eq. (8), approximate form \
             omega_c*sqrt(e*r/lambda)",
        |v| v.derived().v_c_formula8_approx,
        &["m0", "b", "e", "r", "lambda", "kx", "ky"],
    ),
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::variables::{checks, Causality};

    /// Both dampers on a stroke away from the centre, where every term of eq. (4) acts.
    fn generic_point() -> Values {
        Values {
            x: [0.002, 0.03, 0.001, 0.02, 5.0],
            frame: FrameMotion {
                y: 0.0005,
                yd: 0.01,
                psi: -0.0002,
                psid: 0.004,
            },
            track: TrackInput {
                y: 0.0007,
                yd: -0.02,
            },
            ..Values::default()
        }
    }

    #[test]
    fn the_table_is_consistent() {
        checks::table_is_consistent::<Values>(&generic_point());
    }

    #[test]
    fn inputs_are_in_the_order_of_the_input_ramp() {
        let names: Vec<&str> = variables()
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .map(|v| v.name)
            .collect();
        assert_eq!(
            names,
            [
                "frame_y",
                "frame_yd",
                "frame_psi",
                "frame_psid",
                "v",
                "track_y",
                "track_yd"
            ]
        );
        let every_output_has_a_row = variables()
            .iter()
            .filter(|v| v.causality == Causality::Output || v.derivative_of.is_some())
            .all(|v| v.jacobian.is_some());
        assert!(every_output_has_a_row);
    }
}
