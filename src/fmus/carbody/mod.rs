//! The carbody FMU (`CarBody`): its values, its one variable table [`VARIABLES`] and the glue
//! from [`FmuModel`] to the model of [`crate::model::carbody`].
//!
//! Coupling with two `BogieFrame` FMUs is displacement-displacement: each frame sends its
//! motion at its centre (`y`, `yd`, `psi`, `psid`) to `front_frame_*` or `rear_frame_*`, and
//! the carbody sends its motion at each pivot (`front_pivot_*`, `rear_pivot_*`) to that frame's
//! `carbody_*`. Each side computes the secondary spring and damper from both motions with
//! its own copy of the secondary parameters (`ky2`, `cy2`, `kx2`, `cx2`, `b2`, the same names
//! and defaults in both FMUs): no force crosses the connection, so neither side waits for
//! the other's force, and the two forces are equal and opposite whenever both see the same
//! motions and parameters (`front_frame_force_y` is minus that frame's `carbody_force_y`).

pub mod documentation;
pub mod icon;

use serde::{Deserialize, Serialize};

use crate::fmi::model::{FmuModel, ModelInfo, Terminal, Variable};
use crate::fmi::table::{self, ranges, start_values, units::*};
use crate::model::carbody::{
    CarBody, CarBodyJacobian, CarBodyParams, Gradient, E_DISS, NOMINALS, PHI, PHID, PSI, PSID,
    STATE_LEN, Y, YD,
};
use crate::model::frame::Position;
use crate::model::{unit, FrameMotion, InitialState};

/// Start values of the roll angle and rate.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RollStart {
    pub phi0: f64,
    pub phid0: f64,
}

/// Everything a variable of the carbody reads or writes.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Values {
    pub params: CarBodyParams,
    /// Start values of `y`, `yd`, `psi`, `psid`.
    pub init: InitialState,
    pub roll_init: RollStart,
    /// The front and the rear frame's motion (the inputs `front_frame_*`, `rear_frame_*`).
    pub front: FrameMotion,
    pub rear: FrameMotion,
    /// `[y, yd, psi, psid, phi, phid, E_diss]`.
    pub x: [f64; STATE_LEN],
}

/// Centred and at rest.
const CENTRED: InitialState = super::frame::CENTRED;

impl Default for Values {
    fn default() -> Self {
        let roll = RollStart::default();
        Values {
            params: CarBodyParams::default(),
            init: CENTRED,
            roll_init: roll,
            front: FrameMotion::default(),
            rear: FrameMotion::default(),
            x: start_state(&CENTRED, &roll),
        }
    }
}

/// The state at the start values, nothing dissipated.
pub(crate) fn start_state(init: &InitialState, roll: &RollStart) -> [f64; STATE_LEN] {
    [
        init.y0, init.yd0, init.psi0, init.psid0, roll.phi0, roll.phid0, 0.0,
    ]
}

/// Undamped natural frequencies [Hz] of the carbody on its secondary suspensions with the
/// frames held: `(lower sway, upper sway, yaw)`. Sway and roll share the 2x2 problem
/// `K - w^2*M` with `K = [[4*ky2, 4*ky2*h2], [4*ky2*h2, 4*ky2*h2^2 + 4*b2^2*kz2 - m*g*h2]]`,
/// `M = diag(m, I_cx)`; yaw is alone, `4*ky2*L^2 + 4*b2^2*kx2` over `I_cz`. NaN where the
/// body is statically unstable in roll.
pub fn natural_frequencies(p: &CarBodyParams) -> (f64, f64, f64) {
    let b2sq = p.b2 * p.b2;
    let k_yy = 4.0 * p.ky2;
    let k_yr = 4.0 * p.ky2 * p.h2;
    let k_rr = 4.0 * p.ky2 * p.h2 * p.h2 + 4.0 * b2sq * p.kz2 - p.mass * p.g * p.h2;
    let (a, d) = (k_yy / p.mass, k_rr / p.roll_inertia);
    let coupling = k_yr * k_yr / (p.mass * p.roll_inertia);
    let root = ((a - d) * (a - d) + 4.0 * coupling).sqrt();
    // The product of the two roots is a*d - coupling: the lower one from it, without the
    // cancellation of (a + d - root)/2.
    let upper = 0.5 * (a + d + root);
    let lower = (a * d - coupling) / upper;
    let yaw = (4.0 * p.ky2 * p.semi_pivot * p.semi_pivot + 4.0 * b2sq * p.kx2) / p.yaw_inertia;
    let hz = |w2: f64| w2.sqrt() / (2.0 * std::f64::consts::PI);
    let lower = if lower >= 0.0 { hz(lower) } else { f64::NAN };
    (lower, hz(upper), hz(yaw))
}

impl Values {
    pub fn carbody(&self) -> CarBody {
        CarBody {
            params: self.params,
            front: self.front,
            rear: self.rear,
        }
    }

    fn pivot(&self, at: Position) -> FrameMotion {
        self.carbody().pivot(&self.x, at)
    }

    fn derivatives_now(&self) -> [f64; STATE_LEN] {
        self.carbody().derivatives(&self.x)
    }
}

/// The connection to the frame of the bogie at `$side`: that frame's motion in, the pivot's
/// out (the members of the frame's `carbody` terminal).
macro_rules! side_terminal {
    ($side:literal) => {
        Terminal {
            name: $side,
            kind: super::SECONDARY_CONNECTION,
            description: concat!(
                "To the ",
                $side,
                " bogie frame (its carbody terminal): its motion in, the pivot's out"
            ),
            members: &[
                (concat!($side, "_frame_y"), "frame_y"),
                (concat!($side, "_frame_yd"), "frame_yd"),
                (concat!($side, "_frame_psi"), "frame_psi"),
                (concat!($side, "_frame_psid"), "frame_psid"),
                (concat!($side, "_pivot_y"), "carbody_y"),
                (concat!($side, "_pivot_yd"), "carbody_yd"),
                (concat!($side, "_pivot_psi"), "carbody_psi"),
                (concat!($side, "_pivot_psid"), "carbody_psid"),
            ],
        }
    };
}

impl FmuModel for Values {
    const INFO: ModelInfo = ModelInfo {
        identifier: "CarBody",
        description: "Carbody, lateral, yaw and roll, on the secondary suspensions of two \
                      bogies, for co-simulation with two BogieFrame FMUs",
        default_stop_time: 20.0,
        default_step_size: 1e-3,
        documentation: documentation::PAGE,
        icon: icon::SHAPES,
        terminals: &[side_terminal!("front"), side_terminal!("rear")],
    };
    // The secondary dampers are linear: nothing to switch.
    super::model_items! {
        table: VARIABLES, state: x[STATE_LEN], nominals: NOMINALS, switching: 0,
        system: CarBody, jacobian: CarBodyJacobian, gradient: Gradient,
    }

    /// Moving and rolling, between two moving frames, with yaw dampers (none by default), so
    /// that every term acts.
    fn generic_point() -> Values {
        let init = super::GENERIC_START;
        let roll_init = RollStart {
            phi0: 0.0015,
            phid0: -0.01,
        };
        let mut point = Values {
            init,
            roll_init,
            x: start_state(&init, &roll_init),
            front: FrameMotion {
                y: 0.0005,
                yd: 0.01,
                psi: -0.0002,
                psid: 0.004,
            },
            rear: FrameMotion {
                y: -0.0003,
                yd: -0.02,
                psi: 0.0004,
                psid: -0.006,
            },
            ..Values::default()
        };
        point.params.cx2 = 1e4;
        point
    }

    fn restart_state(&mut self) {
        self.x = start_state(&self.init, &self.roll_init);
    }

    fn system(&self) -> CarBody {
        self.carbody()
    }

    fn derivatives(&self, out: &mut [f64]) {
        out.copy_from_slice(&self.derivatives_now());
    }

    fn event_indicators(&self, _out: &mut [f64]) {}

    fn jacobian(&self) -> CarBodyJacobian {
        self.carbody().jacobian(&self.x)
    }
}

/// Every variable of the carbody, in the order of `ModelVariables`.
pub fn variables() -> &'static [Variable<Values>] {
    &VARIABLES
}

/// The carbody's variable called `name`.
pub fn by_name(name: &str) -> Option<&'static Variable<Values>> {
    crate::fmi::model::by_name::<Values>(name)
}

/// The motion of the frame at `$side` in (`$field` of the values).
macro_rules! frame_inputs {
    ($model:ty; $side:literal $field:ident) => {
        table::table!(@rows $model;
            input (concat!($side, "_frame_y")) [$field.y] unit(M) within(ranges::LATERAL),
                concat!("Lateral displacement of the ", $side, " bogie frame's centre, below \
                    the pivot (that BogieFrame's y)");
            input (concat!($side, "_frame_yd")) [$field.yd] unit(M_S) within(ranges::LATERAL_RATE),
                concat!("Lateral velocity of the ", $side, " bogie frame (that BogieFrame's yd)");
            input (concat!($side, "_frame_psi")) [$field.psi] unit(RAD) within(ranges::ANGLE),
                concat!("Yaw angle of the ", $side, " bogie frame (that BogieFrame's psi)");
            input (concat!($side, "_frame_psid")) [$field.psid] unit(RAD_S)
                within(ranges::ANGULAR_RATE),
                concat!("Yaw rate of the ", $side, " bogie frame (that BogieFrame's psid)");
        )
    };
}

/// The carbody's motion at the pivot at `$side` (`+L` for the front, `-L` for the rear:
/// `$sign`), and the secondary suspension's force and moment on that frame.
macro_rules! side_outputs {
    ($model:ty; $side:literal $position:ident $pivot:ident $frame:ident $sign:literal) => {
        table::table!(@rows $model;
            output (concat!($side, "_pivot_y")) get(|v| v.pivot(Position::$position).y) unit(M)
                jacobian(|j| j.$pivot[0]) uses("L h2"),
                concat!("Lateral displacement of the carbody at the ", $side, " pivot, on the \
                    level of the secondary springs: y ", $sign, " L*psi + h2*phi (to that \
                    BogieFrame's carbody_y)");
            output (concat!($side, "_pivot_yd")) get(|v| v.pivot(Position::$position).yd)
                unit(M_S) jacobian(|j| j.$pivot[1]) uses("L h2"),
                concat!("Lateral velocity of the carbody at the ", $side, " pivot: yd ", $sign,
                    " L*psid + h2*phid (to that BogieFrame's carbody_yd)");
            output (concat!($side, "_pivot_psi")) get(|v| v.pivot(Position::$position).psi)
                unit(RAD) jacobian(|j| j.$pivot[2]),
                concat!("Yaw angle of the carbody, for the ", $side, " frame (to its carbody_psi)");
            output (concat!($side, "_pivot_psid")) get(|v| v.pivot(Position::$position).psid)
                unit(RAD_S) jacobian(|j| j.$pivot[3]),
                concat!("Yaw rate of the carbody, for the ", $side, " frame (to its carbody_psid)");
            output (concat!($side, "_frame_force_y"))
                get(|v| -v.carbody().secondary(&v.x, Position::$position).force_y) unit(FORCE)
                jacobian(|j| j.$frame[0]) uses("ky2 cy2 L h2"),
                concat!("Lateral force of the ", $side, " secondary suspension on the ", $side,
                    " frame, at its centre, positive along +y: minus that BogieFrame's \
                    carbody_force_y for the same motions");
            output (concat!($side, "_frame_moment_z"))
                get(|v| -v.carbody().secondary(&v.x, Position::$position).moment_z) unit(NM)
                jacobian(|j| j.$frame[1]) uses("kx2 cx2 b2"),
                concat!("Yaw moment of the ", $side, " secondary suspension on the ", $side,
                    " frame, positive about +z: minus that BogieFrame's carbody_moment_z");
        )
    };
}

/// The parameters of the carbody and its two secondary suspensions, named `$prefix` + name,
/// in the [`CarBodyParams`] field `$field` of the values: the carbody FMU's (`""`, `params`)
/// and a vehicle's carbody's (`"carbody."`).
macro_rules! carbody_parameters {
    ($model:ty; $prefix:literal $field:ident) => {{
        use $crate::fmi::table::{ranges, units::*};
        $crate::fmi::table::table!(@rows $model;
            parameter (concat!($prefix, "mass")) [$field.mass] unit(KG) within(ranges::MASS),
                "Carbody mass m_c (Manchester benchmark vehicle 1: 32 t)";
            parameter (concat!($prefix, "roll_inertia")) [$field.roll_inertia] unit(KG_M2) within(ranges::INERTIA),
                "Roll moment of inertia I_cx of the carbody about its centre of gravity";
            parameter (concat!($prefix, "yaw_inertia")) [$field.yaw_inertia] unit(KG_M2) within(ranges::INERTIA),
                "Yaw moment of inertia I_cz of the carbody";
            parameter (concat!($prefix, "L")) [$field.semi_pivot] unit(M) within(ranges::LENGTH),
                "Half the distance between the bogie pivots: the front pivot sits at +L, the rear \
                 one at -L";
            parameter (concat!($prefix, "h2")) [$field.h2] unit(M) within(ranges::HEIGHT),
                "Height of the carbody's centre of gravity above the secondary springs (positive: \
                 the springs below it), the lever of the lateral secondary forces on roll";
            parameter (concat!($prefix, "ky2")) [$field.ky2] unit(STIFFNESS) within(ranges::STIFFNESS),
                "Lateral stiffness of each of the two secondary springs of each bogie (as the \
                 BogieFrame's ky2: set both alike)";
            parameter (concat!($prefix, "cy2")) [$field.cy2] unit(DAMPING) tunable() within(ranges::DAMPING),
                "Lateral coefficient of each of the two secondary dampers of each bogie (as the \
                 BogieFrame's cy2)";
            parameter (concat!($prefix, "kx2")) [$field.kx2] unit(STIFFNESS) within(ranges::STIFFNESS),
                "Longitudinal stiffness of each of the two secondary springs of each bogie, at \
                 +/-b2: yaw stiffness 2*b2^2*kx2 per bogie (as the BogieFrame's kx2)";
            parameter (concat!($prefix, "cx2")) [$field.cx2] unit(DAMPING) tunable() within(ranges::DAMPING),
                "Longitudinal coefficient of each of the two secondary (yaw) dampers of each \
                 bogie, at +/-b2 (as the BogieFrame's cx2)";
            parameter (concat!($prefix, "kz2")) [$field.kz2] unit(STIFFNESS) within(ranges::STIFFNESS),
                "Vertical stiffness of each of the two secondary springs of each bogie, at +/-b2: \
                 roll stiffness 2*b2^2*kz2 per bogie (Manchester benchmark: 430 kN/m)";
            parameter (concat!($prefix, "cz2")) [$field.cz2] unit(DAMPING) tunable() within(ranges::DAMPING),
                "Vertical coefficient of each of the two secondary dampers of each bogie, at \
                 +/-b2 (Manchester benchmark: 20 kN s/m)";
            parameter (concat!($prefix, "b2")) [$field.b2] unit(M) within(ranges::LENGTH),
                "Lateral semi-spacing of the secondary springs and dampers (as the BogieFrame's \
                 b2)";
            parameter (concat!($prefix, "g")) [$field.g] unit(ACCELERATION) within(ranges::GRAVITY),
                "Gravitational acceleration of the destabilising roll moment m_c*g*h2*phi of the \
                 weight on the secondary springs; 0 leaves it out";
        )
    }};
}
pub(crate) use carbody_parameters;

table::table! {
    /// The carbody's variables, a `static` that the compiler builds, never allocated.
    static VARIABLES: [Values];
    from 0 { carbody_parameters!("" params) }
    from 20 { start_values!("" init 0) }
    from 24 {
        parameter "phi0" [roll_init.phi0] unit(RAD) within(ranges::ANGLE) start_of(PHI),
            "Start value of the roll angle phi";
        parameter "phid0" [roll_init.phid0] unit(RAD_S) within(ranges::ANGULAR_RATE)
            start_of(PHID), "Start value of the roll rate phid";
    }
    from 30 { frame_inputs!("front" front) }
    from 34 { frame_inputs!("rear" rear) }
    from 40 {
        output "y" get(|v| v.x[Y]) unit(M) state(Y) jacobian(|_| unit(Y)),
            "Lateral displacement y_c of the carbody's centre of gravity";
        output "yd" get(|v| v.x[YD]) unit(M_S) state(YD) jacobian(|_| unit(YD)),
            "Lateral velocity of the carbody's centre of gravity";
        output "psi" get(|v| v.x[PSI]) unit(RAD) state(PSI) jacobian(|_| unit(PSI)),
            "Yaw angle psi_c of the carbody";
        output "psid" get(|v| v.x[PSID]) unit(RAD_S) state(PSID) jacobian(|_| unit(PSID)),
            "Yaw rate of the carbody";
        output "phi" get(|v| v.x[PHI]) unit(RAD) state(PHI) jacobian(|_| unit(PHI)),
            "Roll angle phi_c of the carbody, about +x (forward)";
        output "phid" get(|v| v.x[PHID]) unit(RAD_S) state(PHID) jacobian(|_| unit(PHID)),
            "Roll rate of the carbody";
        output "E_diss" get(|v| v.x[E_DISS]) unit(J) state(E_DISS) jacobian(|_| unit(E_DISS)),
            "Energy dissipated in both secondary suspensions' dampers since the start";
    }
    from 50 { side_outputs!("front" Front front_pivot front_frame "+") }
    from 56 { side_outputs!("rear" Rear rear_pivot rear_frame "-") }
    from 70 {
        derivative "der(y)" get(|v| v.derivatives_now()[Y]) of(Y) unit(M_S)
            jacobian(|j| j.derivatives[Y]), "Time derivative of y";
        derivative "der(yd)" get(|v| v.derivatives_now()[YD]) of(YD) unit(ACCELERATION)
            jacobian(|j| j.derivatives[YD]) uses("mass ky2 cy2 h2"),
            "Lateral acceleration of the carbody";
        derivative "der(psi)" get(|v| v.derivatives_now()[PSI]) of(PSI) unit(RAD_S)
            jacobian(|j| j.derivatives[PSI]), "Time derivative of psi";
        derivative "der(psid)" get(|v| v.derivatives_now()[PSID]) of(PSID)
            unit(ANGULAR_ACCELERATION) jacobian(|j| j.derivatives[PSID])
            uses("yaw_inertia L ky2 cy2 kx2 cx2 b2"), "Yaw acceleration of the carbody";
        derivative "der(phi)" get(|v| v.derivatives_now()[PHI]) of(PHI) unit(RAD_S)
            jacobian(|j| j.derivatives[PHI]), "Time derivative of phi";
        derivative "der(phid)" get(|v| v.derivatives_now()[PHID]) of(PHID)
            unit(ANGULAR_ACCELERATION) jacobian(|j| j.derivatives[PHID])
            uses("mass roll_inertia h2 ky2 cy2 kz2 cz2 b2 g"), "Roll acceleration of the carbody";
        derivative "der(E_diss)" get(|v| v.derivatives_now()[E_DISS]) of(E_DISS) unit(POWER)
            jacobian(|j| j.derivatives[E_DISS]) uses("L h2 cy2 cx2 cz2 b2"),
            "Power dissipated in both secondary suspensions' dampers";
    }
    from 80 {
        calculated "lower_sway_frequency" get(|v| natural_frequencies(&v.params).0)
            unit(FREQUENCY) uses("mass roll_inertia h2 ky2 kz2 b2 g"),
            "Undamped natural frequency of the lower sway mode (sway and roll in phase, \
             about a roll centre below the body), frames held; NaN if the body is statically \
             unstable in roll";
        calculated "upper_sway_frequency" get(|v| natural_frequencies(&v.params).1)
            unit(FREQUENCY) uses("mass roll_inertia h2 ky2 kz2 b2 g"),
            "Undamped natural frequency of the upper sway mode (roll about a centre above the \
             body), frames held";
        calculated "yaw_frequency" get(|v| natural_frequencies(&v.params).2) unit(FREQUENCY)
            uses("yaw_inertia L ky2 kx2 b2"),
            "Undamped natural frequency of the carbody's yaw mode, frames held, \
             sqrt((4*ky2*L^2 + 4*b2^2*kx2)/yaw_inertia)/(2*pi)";
    }
}
