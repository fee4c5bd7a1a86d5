//! The bogie-frame FMU (`BogieFrame`): its values, its one variable table [`VARIABLES`] and
//! the glue from [`FmuModel`] to the model of [`crate::model::frame`].

pub mod documentation;
pub mod icon;

use serde::{Deserialize, Serialize};

use crate::fmi::model::{FmuModel, ModelInfo, Terminal, Variable};
use crate::fmi::table::{self, ranges, start_values, units::*};
use crate::model::frame::{
    Frame, FrameGradient, FrameJacobian, FrameParams, Position, Reaction, E_SECONDARY, FRAME_LEN,
    FRAME_NOMINALS, PSIDF, PSIF, YDF, YF,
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
    /// The carbody's motion at the pivot (the inputs `carbody_*`).
    pub carbody: FrameMotion,
    /// `[y, yd, psi, psid, E_diss]`.
    pub x: [f64; FRAME_LEN],
}

/// The frame centred and at rest: its start values unless set (also the bogie FMU's).
pub(crate) const CENTRED: InitialState = InitialState {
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
            carbody: FrameMotion::default(),
            x: start_state(&CENTRED),
        }
    }
}

/// The frame's state at its start values, nothing dissipated.
pub(crate) fn start_state(init: &InitialState) -> [f64; FRAME_LEN] {
    [init.y0, init.yd0, init.psi0, init.psid0, 0.0]
}

impl Values {
    pub fn frame(&self) -> Frame {
        Frame {
            params: self.params,
            front: self.front,
            rear: self.rear,
            carbody: self.carbody,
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

/// The connection to the wheelset on one `side`: the frame's motion there out, the
/// wheelset's reactions in.
macro_rules! side_terminal {
    ($side:literal) => {
        Terminal {
            name: $side,
            kind: super::FRAME_CONNECTION,
            description: concat!("To the ", $side, " wheelset"),
            members: &[
                (concat!($side, "_y"), "y"),
                (concat!($side, "_yd"), "yd"),
                (concat!($side, "_psi"), "psi"),
                (concat!($side, "_psid"), "psid"),
                (concat!($side, "_force_y"), "force_y"),
                (concat!($side, "_moment_z"), "moment_z"),
            ],
        }
    };
}

impl FmuModel for Values {
    const INFO: ModelInfo = ModelInfo {
        identifier: "BogieFrame",
        description: "Bogie frame, lateral and yaw, on a secondary suspension to a carbody \
                      (fixed, or moving by its inputs), loaded by the suspension reactions of \
                      two wheelsets",
        default_stop_time: 20.0,
        default_step_size: 1e-3,
        documentation: documentation::PAGE,
        icon: icon::SHAPES,
        terminals: &[
            side_terminal!("front"),
            side_terminal!("rear"),
            Terminal {
                name: "carbody",
                kind: super::SECONDARY_CONNECTION,
                description: "To the carbody (a CarBody FMU's front or rear terminal): the \
                              frame's motion at the pivot out, the carbody's there in",
                members: &[
                    ("y", "frame_y"),
                    ("yd", "frame_yd"),
                    ("psi", "frame_psi"),
                    ("psid", "frame_psid"),
                    ("carbody_y", "carbody_y"),
                    ("carbody_yd", "carbody_yd"),
                    ("carbody_psi", "carbody_psi"),
                    ("carbody_psid", "carbody_psid"),
                ],
            },
        ],
    };
    // The secondary dampers are linear: nothing to switch.
    super::model_items! {
        table: VARIABLES, state: x[FRAME_LEN], nominals: FRAME_NOMINALS, switching: 0,
        system: Frame, jacobian: FrameJacobian, gradient: FrameGradient,
    }

    /// Moving, loaded by both wheelsets, below a moving carbody, with yaw dampers (none by
    /// default), so that every term acts.
    fn generic_point() -> Values {
        let init = super::GENERIC_START;
        let loaded = Frame::loaded(FrameParams {
            cx2: 1e4,
            ..FrameParams::default()
        });
        Values {
            init,
            x: start_state(&init),
            params: loaded.params,
            front: loaded.front,
            rear: loaded.rear,
            carbody: loaded.carbody,
        }
    }

    fn restart_state(&mut self) {
        self.x = start_state(&self.init);
    }

    fn system(&self) -> Frame {
        self.frame()
    }

    fn derivatives(&self, out: &mut [f64]) {
        out.copy_from_slice(&self.frame().derivatives(&self.x));
    }

    fn event_indicators(&self, _out: &mut [f64]) {}

    fn jacobian(&self) -> FrameJacobian {
        self.frame().jacobian(&self.x)
    }
}

/// Every variable of the frame, in the order of `ModelVariables`.
pub fn variables() -> &'static [Variable<Values>] {
    &VARIABLES
}

/// The frame's variable called `name`.
pub fn by_name(name: &str) -> Option<&'static Variable<Values>> {
    crate::fmi::model::by_name::<Values>(name)
}

/// The parameters of the bogie frame as a body, named `$prefix` + name, in the
/// [`FrameParams`] field `$field` of the values: the frame FMU's (`""`, `params`), the
/// frame's of a bogie and those of each of a vehicle's frames (whose secondary suspension is
/// the carbody's).
macro_rules! frame_body_parameters {
    ($model:ty; $prefix:literal $field:ident) => {{
        use $crate::fmi::table::{ranges, units::*};
        $crate::fmi::table::table!(@rows $model;
            parameter (concat!($prefix, "mass")) [$field.mass] unit(KG) within(ranges::MASS), "Frame mass m_f";
            parameter (concat!($prefix, "yaw_inertia")) [$field.yaw_inertia] unit(KG_M2) within(ranges::INERTIA),
                "Yaw moment of inertia I_fz of the frame";
            parameter (concat!($prefix, "a")) [$field.semi_wheelbase] unit(M) within(ranges::LENGTH),
                "Semi-wheelbase: the front wheelset sits at +a, the rear one at -a";
        )
    }};
}
pub(crate) use frame_body_parameters;

/// The parameters of the frame's secondary suspension, as [`frame_body_parameters`] (they
/// follow its three rows in the frame's and the bogie's tables).
macro_rules! secondary_parameters {
    ($model:ty; $prefix:literal $field:ident) => {{
        use $crate::fmi::table::{ranges, units::*};
        $crate::fmi::table::table!(@rows $model;
            parameter (concat!($prefix, "ky2")) [$field.ky2] unit(STIFFNESS) within(ranges::STIFFNESS),
                "Lateral stiffness of each of the two secondary springs";
            parameter (concat!($prefix, "cy2")) [$field.cy2] unit(DAMPING) tunable() within(ranges::DAMPING),
                "Lateral coefficient of each of the two secondary dampers";
            parameter (concat!($prefix, "kx2")) [$field.kx2] unit(STIFFNESS) within(ranges::STIFFNESS),
                "Longitudinal stiffness of each of the two secondary springs, at +/-b2: yaw \
                 stiffness 2*b2^2*kx2";
            parameter (concat!($prefix, "cx2")) [$field.cx2] unit(DAMPING) tunable() within(ranges::DAMPING),
                "Longitudinal coefficient of each of the two secondary (yaw) dampers, at +/-b2";
            parameter (concat!($prefix, "b2")) [$field.b2] unit(M) within(ranges::LENGTH),
                "Lateral semi-spacing of the secondary springs and dampers";
        )
    }};
}
pub(crate) use secondary_parameters;

/// The frame's motion at the wheelset on side `$side` (`+a` ahead for the front, `-a` for the
/// rear: `$sign`), the inputs `frame_*` of that wheelset FMU.
macro_rules! side_motion {
    ($model:ty; $side:literal $position:ident $jacobian:ident $sign:literal) => {
        table::table!(@rows $model;
            output (concat!($side, "_y")) get(|v| v.motion(Position::$position).y) unit(M)
                jacobian(|j| j.$jacobian[0]) uses("a"),
                concat!("Lateral displacement of the frame at the ", $side, " wheelset, y ",
                    $sign, " a*psi (to its frame_y)");
            output (concat!($side, "_yd")) get(|v| v.motion(Position::$position).yd) unit(M_S)
                jacobian(|j| j.$jacobian[1]) uses("a"),
                concat!("Lateral velocity of the frame at the ", $side, " wheelset, yd ",
                    $sign, " a*psid (to its frame_yd)");
            output (concat!($side, "_psi")) get(|v| v.motion(Position::$position).psi)
                unit(RAD) jacobian(|j| j.$jacobian[2]),
                concat!("Yaw angle of the frame, for the ", $side, " wheelset (to its frame_psi)");
            output (concat!($side, "_psid")) get(|v| v.motion(Position::$position).psid)
                unit(RAD_S) jacobian(|j| j.$jacobian[3]),
                concat!("Yaw rate of the frame, for the ", $side, " wheelset (to its frame_psid)");
        )
    };
}

table::table! {
    /// The bogie frame's variables, a `static` that the compiler builds, never allocated.
    static VARIABLES: [Values];
    from 0 { frame_body_parameters!("" params) }
    from 3 { secondary_parameters!("" params) }
    from 8 { start_values!("" init 0) }
    from 12 {
        input "front_force_y" [front.force_y] unit(FORCE) within(ranges::FORCE),
            "Lateral force of the front wheelset's primary suspension on the frame, at +a \
             (the wheelset FMU's frame_force_y)";
        input "front_moment_z" [front.moment_z] unit(NM) within(ranges::FORCE),
            "Yaw moment of the front wheelset's primary suspension on the frame (the wheelset \
             FMU's frame_moment_z)";
        input "rear_force_y" [rear.force_y] unit(FORCE) within(ranges::FORCE),
            "Lateral force of the rear wheelset's primary suspension on the frame, at -a";
        input "rear_moment_z" [rear.moment_z] unit(NM) within(ranges::FORCE),
            "Yaw moment of the rear wheelset's primary suspension on the frame";
        output "y" get(|v| v.x[YF]) unit(M) state(YF) jacobian(|_| unit(YF)),
            "Lateral displacement y_f of the frame centre";
        output "yd" get(|v| v.x[YDF]) unit(M_S) state(YDF) jacobian(|_| unit(YDF)),
            "Lateral velocity of the frame centre";
        output "psi" get(|v| v.x[PSIF]) unit(RAD) state(PSIF) jacobian(|_| unit(PSIF)),
            "Yaw angle psi_f of the frame";
        output "psid" get(|v| v.x[PSIDF]) unit(RAD_S) state(PSIDF) jacobian(|_| unit(PSIDF)),
            "Yaw rate of the frame";
        output "E_diss" get(|v| v.x[E_SECONDARY]) unit(J) state(E_SECONDARY)
            jacobian(|_| unit(E_SECONDARY)),
            "Energy dissipated in the secondary dampers since the start";
    }
    from 21 { side_motion!("front" Front front "+") }
    from 25 { side_motion!("rear" Rear rear "-") }
    from 29 {
        derivative "der(y)" get(|v| v.frame().derivatives(&v.x)[YF]) of(YF) unit(M_S)
            jacobian(|j| j.derivatives[YF]), "Time derivative of y";
        derivative "der(yd)" get(|v| v.frame().derivatives(&v.x)[YDF]) of(YDF)
            unit(ACCELERATION) jacobian(|j| j.derivatives[YDF]) uses("mass ky2 cy2"),
            "Lateral acceleration of the frame";
        derivative "der(psi)" get(|v| v.frame().derivatives(&v.x)[PSIF]) of(PSIF) unit(RAD_S)
            jacobian(|j| j.derivatives[PSIF]), "Time derivative of psi";
        derivative "der(psid)" get(|v| v.frame().derivatives(&v.x)[PSIDF]) of(PSIDF)
            unit(ANGULAR_ACCELERATION) jacobian(|j| j.derivatives[PSIDF])
            uses("yaw_inertia a kx2 cx2 b2"), "Yaw acceleration of the frame";
        derivative "der(E_diss)" get(|v| v.frame().derivatives(&v.x)[E_SECONDARY])
            of(E_SECONDARY) unit(POWER) jacobian(|j| j.derivatives[E_SECONDARY])
            uses("cy2 cx2 b2"), "Power dissipated in the secondary dampers";
        calculated "lateral_frequency"
            get(|v| Values::frequency(2.0 * v.params.ky2, v.params.mass)) unit(FREQUENCY)
            uses("mass ky2"),
            "Natural frequency of the frame's lateral mode on the secondary springs alone, \
             sqrt(2*ky2/mass)/(2*pi)";
        calculated "yaw_frequency"
            get(|v| Values::frequency(2.0 * v.params.b2.powi(2) * v.params.kx2,
                                      v.params.yaw_inertia))
            unit(FREQUENCY) uses("yaw_inertia kx2 b2"),
            "Natural frequency of the frame's yaw mode on the secondary springs alone, \
             sqrt(2*b2^2*kx2/yaw_inertia)/(2*pi)";
    }
    from 40 {
        input "carbody_y" [carbody.y] unit(M) within(ranges::LATERAL),
            "Lateral displacement of the carbody at the pivot above the frame centre, the \
             other end of the secondary springs (0: fixed carbody; a CarBody FMU's \
             front_pivot_y or rear_pivot_y)";
        input "carbody_yd" [carbody.yd] unit(M_S) within(ranges::LATERAL_RATE),
            "Lateral velocity of the carbody at the pivot (the other end of the secondary \
             lateral dampers)";
        input "carbody_psi" [carbody.psi] unit(RAD) within(ranges::ANGLE),
            "Yaw angle of the carbody (the other end of the secondary longitudinal springs)";
        input "carbody_psid" [carbody.psid] unit(RAD_S) within(ranges::ANGULAR_RATE),
            "Yaw rate of the carbody (the other end of the secondary yaw dampers)";
        output "carbody_force_y" get(|v| v.frame().carbody_force_y(&v.x)) unit(FORCE)
            jacobian(|j| j.carbody[0]) uses("ky2 cy2"),
            "Lateral force of the secondary suspension on the carbody, at the pivot, positive \
             along +y: 2*ky2*(y - carbody_y) + 2*cy2*(yd - carbody_yd); the frame feels its \
             opposite";
        output "carbody_moment_z" get(|v| v.frame().carbody_moment_z(&v.x)) unit(NM)
            jacobian(|j| j.carbody[1]) uses("kx2 cx2 b2"),
            "Yaw moment of the secondary suspension on the carbody, about the pivot, positive \
             about +z: 2*b2^2*(kx2*(psi - carbody_psi) + cx2*(psid - carbody_psid)); the frame \
             feels its opposite";
    }
}
