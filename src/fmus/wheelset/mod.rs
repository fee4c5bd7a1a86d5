//! The wheelset FMU (`WheelsetHunting`): its values, its one variable table [`VARIABLES`]
//! and the glue from [`FmuModel`] to the model of [`crate::model::wheelset`].

pub mod documentation;
pub mod icon;

use serde::{Deserialize, Serialize};
use std::cell::OnceCell;

use crate::fmi::model::{FmuModel, ModelInfo, Terminal, Variable};
use crate::fmi::table::{self, ranges, start_values, units::*};
use crate::model::wheelset::{Gradient, Jacobian, E_DISS, NOMINALS, PSI, PSID, SWITCH_LEN, Y, YD};
use crate::model::{linear, unit};
use crate::model::{
    Contact, CreepLaw, FrameMotion, InitialState, Outputs, TrackInput, Wheelset, WheelsetParams,
    STATE_LEN,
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

    /// The switching functions of the dampers (the event indicators).
    pub fn switching(&self) -> [f64; SWITCH_LEN] {
        self.wheelset().switching(&self.x)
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
                      (displacement-dependent) anti-hunting dampers; linear creep forces (the paper), or \
                      saturated creep and flange contact as options",
        default_stop_time: 20.0,
        default_step_size: 1e-3,
        documentation: documentation::PAGE,
        icon: icon::SHAPES,
        terminals: &[
            Terminal {
                name: "frame",
                kind: super::FRAME_CONNECTION,
                description: "To the bogie frame: its motion at the wheelset in, the \
                              suspension's reactions out",
                members: &[
                    ("frame_y", "y"),
                    ("frame_yd", "yd"),
                    ("frame_psi", "psi"),
                    ("frame_psid", "psid"),
                    ("frame_force_y", "force_y"),
                    ("frame_moment_z", "moment_z"),
                ],
            },
            Terminal {
                name: "track",
                kind: "wheelset_hunting.TrackAlignment",
                description: "The lateral alignment of the track under the wheelset",
                members: &[("track_y", "y"), ("track_yd", "yd")],
            },
        ],
    };
    // One event indicator per switching function of the damper law (zero stroke and zero
    // stroke rate of each damper) and of the contact, so that a Model Exchange solver
    // restarts at each kink.
    super::model_items! {
        table: VARIABLES, state: x[STATE_LEN], nominals: NOMINALS, switching: SWITCH_LEN,
        system: Wheelset, jacobian: Jacobian, gradient: Gradient,
    }

    /// Both dampers on a stroke away from the centre, where every term of eq. (4) acts, on a
    /// moving frame and an irregular track.
    fn generic_point() -> Values {
        let init = super::GENERIC_START;
        Values {
            init,
            x: Wheelset::initial_state(&init),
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
            // Saturated creep below the limit and the flange in contact (y - track_y = 1.3 mm
            // beyond a 1 mm clearance), so that their terms act too.
            params: WheelsetParams {
                contact: Contact {
                    creep_law: CreepLaw::Saturated,
                    mu: 0.3,
                    flange_stiffness: 1.823e7,
                    flange_clearance: 1e-3,
                },
                ..WheelsetParams::default()
            },
            ..Values::default()
        }
    }

    /// The start values `y0 .. psid0`, with no energy dissipated.
    fn restart_state(&mut self) {
        self.x = Wheelset::initial_state(&self.init);
    }

    /// The calculated parameters are computed again on the next read.
    fn parameters_changed(&mut self) {
        self.derived = OnceCell::new();
    }

    fn system(&self) -> Wheelset {
        self.wheelset()
    }

    fn derivatives(&self, out: &mut [f64]) {
        out.copy_from_slice(&Values::derivatives(self));
    }

    fn event_indicators(&self, out: &mut [f64]) {
        out.copy_from_slice(&self.switching());
    }

    fn jacobian(&self) -> Jacobian {
        self.wheelset().jacobian(&self.x)
    }
}

/// Every variable of the wheelset, in the order of `ModelVariables`.
pub fn variables() -> &'static [Variable<Values>] {
    &VARIABLES
}

/// The wheelset's variable with value reference `vr`.
pub fn by_reference(vr: u32) -> Option<&'static Variable<Values>> {
    crate::fmi::model::by_reference::<Values>(vr)
}

/// The wheelset's variable called `name`.
pub fn by_name(name: &str) -> Option<&'static Variable<Values>> {
    crate::fmi::model::by_name::<Values>(name)
}

/// The parameters of the linearised wheelset (the asymmetry `eps` of eq. (4) drops out).
const LINEAR_MODEL: &str = "m0 I0z b e r lambda Q chi kx ky damper_x.c damper_x.a \
    damper_x.alpha damper_x.beta damper_y.c damper_y.a damper_y.alpha damper_y.beta";

/// The parameters of one wheelset (eq. 1-3) but its dampers, named `$prefix` + name, in the
/// [`WheelsetParams`] field `$field` of the values: the wheelset FMU's (`""`, `params`) and
/// each wheelset's of a bogie. Its two dampers follow, each a [`damper_parameters`].
macro_rules! wheelset_parameters {
    ($model:ty; $prefix:literal $field:ident) => {{
        use $crate::fmi::table::{ranges, units::*};
        $crate::fmi::table::table!(@rows $model;
            parameter (concat!($prefix, "m0")) [$field.m0] unit(KG) within(ranges::MASS), "Wheelset mass";
            parameter (concat!($prefix, "I0z")) [$field.i0z] unit(KG_M2) within(ranges::INERTIA),
                "Central yaw moment of inertia of the wheelset";
            parameter (concat!($prefix, "b")) [$field.b] unit(M) within(ranges::LENGTH),
                "Lateral semi-spacing of the longitudinal springs and dampers, their yaw arm";
            parameter (concat!($prefix, "e")) [$field.e] unit(M) within(ranges::LENGTH),
                "Half the lateral distance between the wheel-rail contact points";
            parameter (concat!($prefix, "r")) [$field.r] unit(M) within(ranges::LENGTH), "Nominal rolling radius";
            parameter (concat!($prefix, "lambda")) [$field.lambda] within(ranges::CONICITY), "Equivalent conicity of the wheel treads";
            parameter (concat!($prefix, "Q")) [$field.q] unit(FORCE) within(ranges::AXLE_LOAD),
                "Axle load (the paper prints 75,000 kN; it is 75 kN)";
            parameter (concat!($prefix, "chi")) [$field.chi] tunable() within(ranges::CREEP),
                "Creep (pseudo-sliding) coefficient, equal lateral and longitudinal, eq. (1); \
                 the paper covers 50 to 400; tunable during the run (wet or dry rail)";
            parameter (concat!($prefix, "kx")) [$field.kx] unit(STIFFNESS) within(ranges::STIFFNESS),
                "Longitudinal stiffness of each elastic joint";
            parameter (concat!($prefix, "ky")) [$field.ky] unit(STIFFNESS) within(ranges::STIFFNESS),
                "Lateral stiffness of each elastic joint";
        )
    }};
}
pub(crate) use wheelset_parameters;

/// The five coefficients of eq. (4) of the damper `$damper` (`damper_x`, `damper_y`) of
/// the wheelset whose parameters are `$field`, acting in `$direction`.
macro_rules! damper_parameters {
    ($model:ty; $prefix:literal $field:ident $damper:ident $direction:literal) => {{
        use $crate::fmi::table::{ranges, units::*};
        $crate::fmi::table::table!(@rows $model;
            parameter (concat!($prefix, stringify!($damper), ".c")) [$field.$damper.c]
                unit(DAMPING) within(ranges::DAMPING),
                concat!("Linear viscous coefficient c of each ", $direction, " damper, eq. (4)");
            parameter (concat!($prefix, stringify!($damper), ".a")) [$field.$damper.a]
                within(ranges::DAMPER_COEFFICIENT),
                concat!("Coefficient a of the nonlinear term of each ", $direction,
                    " damper, eq. (4), in N*(s/m)^beta/m^alpha");
            parameter (concat!($prefix, stringify!($damper), ".alpha")) [$field.$damper.alpha]
                within(ranges::EXPONENT), concat!("Stroke exponent alpha of each ", $direction, " damper, eq. (4)");
            parameter (concat!($prefix, stringify!($damper), ".beta")) [$field.$damper.beta]
                within(ranges::EXPONENT),
                concat!("Stroke-rate exponent beta of each ", $direction, " damper, eq. (4)");
            parameter (concat!($prefix, stringify!($damper), ".eps")) [$field.$damper.eps]
                range(-1.0, 1.0),
                concat!("Asymmetry eps of each ", $direction, " damper, eq. (4): the nonlinear \
                    force is scaled by 1+eps on strokes away from centre, 1-eps towards it");
        )
    }};
}
pub(crate) use damper_parameters;

/// The contact parameters beyond the paper (saturated creep, the flange) of one wheelset, as
/// [`wheelset_parameters`].
macro_rules! contact_parameters {
    ($model:ty; $prefix:literal $field:ident) => {{
        use $crate::fmi::table::{ranges, units::*};
        $crate::fmi::table::table!(@rows $model;
            parameter (concat!($prefix, "mu")) [$field.contact.mu] within(ranges::FRICTION),
                "Friction coefficient of the saturated creep law";
            parameter (concat!($prefix, "flange_stiffness")) [$field.contact.flange_stiffness] unit(STIFFNESS) within(ranges::STIFFNESS),
                "Lateral stiffness k0 of the flange contact; 0: no flange (the paper); the classic \
                 single-wheelset value is 1.823e7 N/m";
            parameter (concat!($prefix, "flange_clearance")) [$field.contact.flange_clearance] unit(M) within(ranges::CLEARANCE),
                "Lateral clearance delta before the flange touches";
            parameter (concat!($prefix, "creep_law")) integer() range(0.0, 1.0)
                access(|v| f64::from(v.$field.contact.creep_law as i32),
                       |v, x| v.$field.contact.creep_law =
                           $crate::model::CreepLaw::from_number(x as i32).unwrap_or_default()),
                "Creep law: 0 = linear, eq. (1) (the paper); 1 = saturated, Johnson-Vermeulen on \
                 each wheel with normal load Q/2: T = chi*Q*xi*phi(u)/u, u = chi*Q*|xi|/(mu*Q/2), \
                 phi = u - u^2/3 + u^3/27 below u = 3 and 1 above";
        )
    }};
}
pub(crate) use contact_parameters;

table::table! {
    /// The wheelset's variables, a `static` that the compiler builds, never allocated.
    static VARIABLES: [Values];
    from 0 { wheelset_parameters!("" params) }
    from 10 { damper_parameters!("" params damper_x "longitudinal") }
    from 15 { damper_parameters!("" params damper_y "lateral") }
    from 20 { start_values!("" init 0) }
    from 30 {
        input "frame_y" [frame.y] unit(M) within(ranges::LATERAL),
            "Lateral displacement of the bogie frame at the wheelset";
        input "frame_yd" [frame.yd] unit(M_S) within(ranges::LATERAL_RATE), "Lateral velocity of the bogie frame";
        input "frame_psi" [frame.psi] unit(RAD) within(ranges::ANGLE), "Yaw angle of the bogie frame";
        input "frame_psid" [frame.psid] unit(RAD_S) within(ranges::ANGULAR_RATE), "Yaw rate of the bogie frame";
        input "v" [v] unit(SPEED) within(ranges::SPEED), "Forward speed of the vehicle";
        input "track_y" [track.y] unit(M) within(ranges::LATERAL),
            "Lateral alignment irregularity of the track under the wheelset; the conicity term \
             of eq. (1) sees y - track_y";
        input "track_yd" [track.yd] unit(M_S) within(ranges::LATERAL_RATE),
            "Time rate of track_y (v times the rail's yaw). It does not enter the creep forces: \
             the rail's lateral velocity and its yaw cancel in the lateral creepage";
    }
    from 40 {
        output "y" get(|v| v.x[Y]) unit(M) state(Y) jacobian(|_| unit(Y)),
            "Lateral displacement of the wheelset centre from the track centreline";
        output "yd" get(|v| v.x[YD]) unit(M_S) state(YD) jacobian(|_| unit(YD)),
            "Lateral velocity of the wheelset";
        output "psi" get(|v| v.x[PSI]) unit(RAD) state(PSI) jacobian(|_| unit(PSI)),
            "Yaw angle of the wheelset relative to the track";
        output "psid" get(|v| v.x[PSID]) unit(RAD_S) state(PSID) jacobian(|_| unit(PSID)),
            "Yaw rate of the wheelset";
        output "Tx" get(|v| v.outputs().creep.tx) unit(FORCE) jacobian(|j| j.tx)
            uses("e r lambda Q chi creep_law mu"), "Longitudinal creep force on one wheel, eq. (1)";
        output "Ty" get(|v| v.outputs().creep.ty) unit(FORCE) jacobian(|j| j.ty) uses("e r lambda Q chi creep_law mu"),
            "Lateral creep force on one wheel, eq. (1)";
        output "Y" get(|v| v.outputs().lateral_force) unit(FORCE)
            jacobian(Jacobian::lateral_force) uses("e r lambda Q chi creep_law mu"),
            "Total lateral wheel-rail force of the wheelset, 2*Ty";
        output "Fx" get(|v| v.outputs().fx) unit(FORCE) jacobian(|j| j.fx) uses("b damper_x.*"),
            "Force of one longitudinal damper, eq. (4), stroke b*(psi - frame_psi)";
        output "Fy" get(|v| v.outputs().fy) unit(FORCE) jacobian(|j| j.fy) uses("damper_y.*"),
            "Force of one lateral damper, eq. (4), stroke y - frame_y";
        output "frame_force_y" get(|v| v.outputs().frame_force_y) unit(FORCE)
            jacobian(|j| j.frame_force_y) uses("ky damper_y.*"),
            "Lateral force of the suspension (springs and dampers, both sides) on the frame";
        output "frame_moment_z" get(|v| v.outputs().frame_moment_z) unit(NM)
            jacobian(|j| j.frame_moment_z) uses("b kx damper_x.*"),
            "Yaw moment of the suspension (springs and dampers, both sides) on the frame";
        output "E_diss" get(|v| v.x[E_DISS]) unit(J) state(E_DISS) jacobian(|_| unit(E_DISS)),
            "Energy dissipated by all four dampers since the start";
        derivative "der(y)" get(|v| v.derivatives()[Y]) of(Y) unit(M_S)
            jacobian(|j| j.derivatives[Y]), "Time derivative of y";
        derivative "der(yd)" get(|v| v.derivatives()[YD]) of(YD) unit(ACCELERATION)
            jacobian(|j| j.derivatives[YD])
            uses("m0 e r lambda Q chi creep_law mu ky damper_y.* flange_stiffness flange_clearance"),
            "Time derivative of yd, eq. (3)";
        derivative "der(psi)" get(|v| v.derivatives()[PSI]) of(PSI) unit(RAD_S)
            jacobian(|j| j.derivatives[PSI]), "Time derivative of psi";
        derivative "der(psid)" get(|v| v.derivatives()[PSID]) of(PSID)
            unit(ANGULAR_ACCELERATION) jacobian(|j| j.derivatives[PSID])
            uses("I0z b e r lambda Q chi creep_law mu kx damper_x.*"), "Time derivative of psid, eq. (3)";
        derivative "der(E_diss)" get(|v| v.derivatives()[E_DISS]) of(E_DISS) unit(POWER)
            jacobian(|j| j.derivatives[E_DISS]) uses("b damper_x.* damper_y.*"),
            "Power dissipated by all four dampers";
    }
    from 60 {
        calculated "v_crit_linear" get(|v| v.derived().v_crit_linear) tunable() unit(SPEED)
            uses(LINEAR_MODEL),
            "Critical speed of the linearised system: lowest speed with an eigenvalue of the \
             state matrix in the right half-plane (inf if none up to 2000 m/s, NaN if the \
             eigenvalues cannot be computed for the parameters)";
        calculated "omega_c" get(|v| v.derived().omega_c) unit(PULSATION) uses("m0 b e kx ky"),
            "Critical pulsation of the undamped wheelset, eq. (8), with I0z = m0*e^2";
        calculated "v_c_formula8" get(|v| v.derived().v_c_formula8) tunable() unit(SPEED)
            uses("m0 b e r lambda Q chi kx ky"),
            "Critical speed of the undamped wheelset by eq. (8), full form";
        calculated "v_c_formula8_approx" get(|v| v.derived().v_c_formula8_approx) unit(SPEED)
            uses("m0 b e r lambda kx ky"),
            "Critical speed of the undamped wheelset by eq. (8), approximate form \
             omega_c*sqrt(e*r/lambda)";
    }
    from 70 {
        local "switching.damper_y_stroke" get(|v| v.switching()[0]) unit(M) indicator(0),
            "Event indicator: the stroke y - frame_y of the lateral dampers, where eq. (4) \
             switches (1 if their nonlinear term a is 0)";
        local "switching.damper_y_rate" get(|v| v.switching()[1]) unit(M_S) indicator(1),
            "Event indicator: the stroke rate of the lateral dampers (1 if a is 0)";
        local "switching.damper_x_stroke" get(|v| v.switching()[2]) unit(M) indicator(2),
            "Event indicator: the stroke b*(psi - frame_psi) of the longitudinal dampers, \
             where eq. (4) switches (1 if their nonlinear term a is 0)";
        local "switching.damper_x_rate" get(|v| v.switching()[3]) unit(M_S) indicator(3),
            "Event indicator: the stroke rate of the longitudinal dampers (1 if a is 0)";
        local "switching.flange" get(|v| v.switching()[4]) unit(M) indicator(4),
            "Event indicator: |y - track_y| - flange_clearance, where the flange force starts \
             (1 without flange, flange_stiffness = 0)";
        local "switching.saturation" get(|v| v.switching()[5]) indicator(5),
            "Event indicator: u - 3, where the Johnson-Vermeulen cubic reaches the friction \
             limit (1 under the linear creep law)";
    }
    from 80 { contact_parameters!("" params) }
    from 90 {
        output "flange_force" get(|v| v.outputs().flange_force) unit(FORCE)
            jacobian(|j| j.flange_force) uses("flange_stiffness flange_clearance"),
            "Lateral force of the flange on the wheelset: -k0*(|y_r| - delta)*sgn(y_r) beyond \
             the clearance, y_r = y - track_y";
        local "Y_rate" get(|v| v.rate_with_inputs_held(Jacobian::lateral_force)) unit(FORCE_RATE),
            "Time derivative of Y with the inputs held (fmi2GetRealOutputDerivatives of Y when \
             no input rate is set), read with Y to place its peaks between samples";
    }
}
