//! The vehicle FMU (`VehicleHunting`): the vehicle of [`crate::model::vehicle`] (a carbody
//! on two bogies of two wheelsets each) as one unit. Its variables are the bogie FMU's one
//! level deeper: each wheelset's under `front.lead.`, `front.trail.`, `rear.lead.`,
//! `rear.trail.`, each frame's under `front.frame.` and `rear.frame.`, the carbody's under
//! `carbody.`, from the same rows as the single FMUs'. The track under each wheelset is an
//! input (`front.lead.track_y`, ...): a master running the vehicle over one alignment feeds
//! each trailing wheelset the leading one's `2a/v` later and the rear bogie the front one's
//! `2L/v` later.

pub mod documentation;
pub mod icon;

use std::cell::OnceCell;

use serde::{Deserialize, Serialize};

use super::bogie::{wheelset_derivatives, wheelset_indicators, wheelset_outputs};
use super::carbody::{carbody_parameters, start_state as carbody_start_state, RollStart};
use super::frame::{frame_body_parameters, start_state as frame_start_state, CENTRED};
use super::wheelset::{contact_parameters, damper_parameters, wheelset_parameters};
use crate::fmi::model::{FmuModel, ModelInfo, Variable};
use crate::fmi::table::{self, ranges, start_values, units::*};
use crate::model::bogie::{Bogie, Position};
use crate::model::carbody::{self, CarBodyParams};
use crate::model::frame::FrameParams;
use crate::model::vehicle::{
    Tracks, Vehicle, VehicleGradient, VehicleJacobian, VehicleOnTrack, CARBODY, FRONT_BOGIE,
    FRONT_FRAME, FRONT_LEAD, FRONT_TRAIL, REAR_BOGIE, REAR_FRAME, REAR_LEAD, REAR_TRAIL,
    VEHICLE_LEN, VEHICLE_NOMINALS, VEHICLE_SWITCH_LEN, WHEELSETS,
};
use crate::model::{unit, InitialState, Outputs, TrackInput, WheelsetParams};

/// Everything a variable of the vehicle reads or writes. Its serialization (all but the
/// cache) is what an FMU state keeps.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Values {
    pub front_lead: WheelsetParams,
    pub front_trail: WheelsetParams,
    pub rear_lead: WheelsetParams,
    pub rear_trail: WheelsetParams,
    /// The frames as bodies (mass, yaw inertia, semi-wheelbase); their secondary suspension
    /// is the carbody's ([`Vehicle::new`]).
    pub front_frame: FrameParams,
    pub rear_frame: FrameParams,
    pub carbody: CarBodyParams,
    pub front_lead_init: InitialState,
    pub front_trail_init: InitialState,
    pub rear_lead_init: InitialState,
    pub rear_trail_init: InitialState,
    pub front_frame_init: InitialState,
    pub rear_frame_init: InitialState,
    pub carbody_init: InitialState,
    pub carbody_roll_init: RollStart,
    /// Forward speed [m/s].
    pub v: f64,
    pub front_lead_track: TrackInput,
    pub front_trail_track: TrackInput,
    pub rear_lead_track: TrackInput,
    pub rear_trail_track: TrackInput,
    /// Front bogie, rear bogie, carbody (see [`crate::model::vehicle`]).
    #[serde(with = "long_array")]
    pub x: [f64; VEHICLE_LEN],
    /// `v_crit_linear`, computed once per parameter set (some masters read every variable
    /// at every step, and the scan takes some milliseconds).
    #[serde(skip)]
    v_crit_linear: OnceCell<f64>,
}

/// The state vector in an FMU state: serde derives arrays up to 32 entries only, so the 37
/// states go as a sequence, and a sequence of another length is refused on reading.
mod long_array {
    use serde::{de::Error, Deserialize, Deserializer, Serialize, Serializer};

    pub fn serialize<S: Serializer, const N: usize>(x: &[f64; N], s: S) -> Result<S::Ok, S::Error> {
        x.as_slice().serialize(s)
    }

    pub fn deserialize<'de, D: Deserializer<'de>, const N: usize>(
        d: D,
    ) -> Result<[f64; N], D::Error> {
        let values = Vec::<f64>::deserialize(d)?;
        let n = values.len();
        values
            .try_into()
            .map_err(|_| D::Error::invalid_length(n, &"the vehicle's number of states"))
    }
}

/// The start values in their places, nothing dissipated.
struct Starts<'a> {
    wheelsets: [&'a InitialState; 4],
    frames: [&'a InitialState; 2],
    carbody: &'a InitialState,
    roll: &'a RollStart,
}

fn start_state(s: &Starts) -> [f64; VEHICLE_LEN] {
    let mut x = [0.0; VEHICLE_LEN];
    let front = Bogie::initial_state(s.wheelsets[0], s.wheelsets[1]);
    let rear = Bogie::initial_state(s.wheelsets[2], s.wheelsets[3]);
    x[FRONT_BOGIE..FRONT_BOGIE + front.len()].copy_from_slice(&front);
    x[REAR_BOGIE..REAR_BOGIE + rear.len()].copy_from_slice(&rear);
    let f = frame_start_state(s.frames[0]);
    x[FRONT_FRAME..FRONT_FRAME + f.len()].copy_from_slice(&f);
    let r = frame_start_state(s.frames[1]);
    x[REAR_FRAME..REAR_FRAME + r.len()].copy_from_slice(&r);
    x[CARBODY..].copy_from_slice(&carbody_start_state(s.carbody, s.roll));
    x
}

impl Default for Values {
    fn default() -> Self {
        let mut values = Values {
            front_lead: WheelsetParams::default(),
            front_trail: WheelsetParams::default(),
            rear_lead: WheelsetParams::default(),
            rear_trail: WheelsetParams::default(),
            front_frame: FrameParams::default(),
            rear_frame: FrameParams::default(),
            carbody: CarBodyParams::default(),
            // The paper's start (y = 5 mm) at the leading wheelset, the rest centred.
            front_lead_init: InitialState::default(),
            front_trail_init: CENTRED,
            rear_lead_init: CENTRED,
            rear_trail_init: CENTRED,
            front_frame_init: CENTRED,
            rear_frame_init: CENTRED,
            carbody_init: CENTRED,
            carbody_roll_init: RollStart::default(),
            v: 30.0,
            front_lead_track: TrackInput::default(),
            front_trail_track: TrackInput::default(),
            rear_lead_track: TrackInput::default(),
            rear_trail_track: TrackInput::default(),
            x: [0.0; VEHICLE_LEN],
            v_crit_linear: OnceCell::new(),
        };
        values.restart_state();
        values
    }
}

impl Values {
    pub fn vehicle(&self) -> Vehicle {
        Vehicle::new(
            Bogie::with_wheelsets(self.front_lead, self.front_trail, self.front_frame, self.v),
            Bogie::with_wheelsets(self.rear_lead, self.rear_trail, self.rear_frame, self.v),
            self.carbody,
            self.v,
        )
    }

    pub fn tracks(&self) -> Tracks {
        [
            self.front_lead_track,
            self.front_trail_track,
            self.rear_lead_track,
            self.rear_trail_track,
        ]
    }

    fn derivatives_now(&self) -> [f64; VEHICLE_LEN] {
        self.vehicle().derivatives_on_track(&self.x, &self.tracks())
    }

    /// The switching functions of the wheelsets (the event indicators).
    fn switching(&self) -> [f64; VEHICLE_SWITCH_LEN] {
        self.vehicle().switching(&self.x)
    }

    /// The outputs of the wheelset at `wheelset` of the bogie at `bogie`, on its track.
    fn wheelset_outputs(&self, bogie: Position, wheelset: Position) -> Outputs {
        let vehicle = self.vehicle();
        let xb = Vehicle::bogie_state(&self.x, bogie);
        let mut ws = vehicle.bogie(bogie).wheelset_at(&xb, wheelset);
        ws.track = self.tracks()[Vehicle::axle(bogie, wheelset)];
        ws.outputs(&Bogie::wheelset_state(&xb, wheelset))
    }

    fn v_crit_linear(&self) -> f64 {
        *self
            .v_crit_linear
            .get_or_init(|| self.vehicle().critical_speed())
    }
}

impl FmuModel for Values {
    const INFO: ModelInfo = ModelInfo {
        identifier: "VehicleHunting",
        description: "Railway vehicle as one unit: a carbody (lateral, yaw, roll) on the \
                      secondary suspensions of two bogies, each a frame with two of the \
                      paper's wheelsets (their dampers and contact options): the reference \
                      for co-simulations of the CarBody, BogieFrame and wheelset FMUs",
        default_stop_time: 2.0,
        default_step_size: 1e-3,
        documentation: documentation::PAGE,
        icon: icon::SHAPES,
        terminals: &[],
    };
    super::model_items! {
        table: VARIABLES, state: x[VEHICLE_LEN], nominals: VEHICLE_NOMINALS,
        switching: VEHICLE_SWITCH_LEN,
        system: VehicleOnTrack, jacobian: VehicleJacobian, gradient: VehicleGradient,
    }

    /// The bogie FMU's generic point at the front bogie, its mirror image at the rear one
    /// (every damper stroking away from its centre, every wheelset with saturated creep and
    /// on its flange, every track displaced), the carbody moving and rolling, yaw dampers in
    /// the secondary suspension: every term acts.
    fn generic_point() -> Values {
        let bogie = super::bogie::Values::generic_point();
        let mirrored = |s: InitialState| InitialState {
            y0: -s.y0,
            yd0: -s.yd0,
            psi0: -s.psi0,
            psid0: -s.psid0,
        };
        let mirrored_track = |t: TrackInput| TrackInput { y: -t.y, yd: -t.yd };
        let mut point = Values {
            v: 70.0,
            front_lead: bogie.front,
            front_trail: bogie.rear,
            rear_lead: bogie.front,
            rear_trail: bogie.rear,
            front_lead_init: bogie.front_init,
            front_trail_init: bogie.rear_init,
            front_frame_init: bogie.frame_init,
            rear_lead_init: mirrored(bogie.front_init),
            rear_trail_init: mirrored(bogie.rear_init),
            rear_frame_init: mirrored(bogie.frame_init),
            front_lead_track: bogie.front_track,
            front_trail_track: bogie.rear_track,
            rear_lead_track: mirrored_track(bogie.front_track),
            rear_trail_track: mirrored_track(bogie.rear_track),
            carbody_init: InitialState {
                y0: 0.001,
                yd0: 0.02,
                psi0: -0.0003,
                // Not the frames' (0.004 and its mirror): the yaw dampers stroke.
                psid0: -0.003,
            },
            carbody_roll_init: RollStart {
                phi0: 0.0012,
                phid0: -0.015,
            },
            ..Values::default()
        };
        point.rear_lead.chi = 150.0;
        point.rear_frame.semi_wheelbase = 1.4;
        point.carbody.cx2 = 1e4;
        point.restart_state();
        point
    }

    fn restart_state(&mut self) {
        self.x = start_state(&Starts {
            wheelsets: [
                &self.front_lead_init,
                &self.front_trail_init,
                &self.rear_lead_init,
                &self.rear_trail_init,
            ],
            frames: [&self.front_frame_init, &self.rear_frame_init],
            carbody: &self.carbody_init,
            roll: &self.carbody_roll_init,
        });
    }

    /// The calculated parameter is computed again on the next read.
    fn parameters_changed(&mut self) {
        self.v_crit_linear = OnceCell::new();
    }

    fn system(&self) -> VehicleOnTrack {
        VehicleOnTrack {
            vehicle: self.vehicle(),
            tracks: self.tracks(),
        }
    }

    fn derivatives(&self, out: &mut [f64]) {
        out.copy_from_slice(&self.derivatives_now());
    }

    fn event_indicators(&self, out: &mut [f64]) {
        out.copy_from_slice(&self.switching());
    }

    fn jacobian(&self) -> VehicleJacobian {
        self.vehicle().jacobian_on_track(&self.x, &self.tracks())
    }
}

/// Every variable of the vehicle, in the order of `ModelVariables`.
pub fn variables() -> &'static [Variable<Values>] {
    &VARIABLES
}

/// The vehicle's variable called `name`.
pub fn by_name(name: &str) -> Option<&'static Variable<Values>> {
    crate::fmi::model::by_name::<Values>(name)
}

/// The track under the wheelset `$prefix` (the field `$field` of the values).
macro_rules! track_inputs {
    ($model:ty; $prefix:literal $field:ident $note:literal) => {
        table::table!(@rows $model;
            input (concat!($prefix, "track_y")) [$field.y] unit(M) within(ranges::LATERAL),
                concat!("Lateral alignment of the track under the ", $prefix, " wheelset", $note);
            input (concat!($prefix, "track_yd")) [$field.yd] unit(M_S) within(ranges::LATERAL_RATE),
                concat!("Time rate of ", $prefix, "track_y");
        )
    };
}

/// The states of the frame at `$at`, named `$prefix` + the frame FMU's names.
macro_rules! frame_outputs {
    ($model:ty; $prefix:literal $at:ident) => {
        table::table!(@rows $model;
            output (concat!($prefix, "y")) get(|v| v.x[$at]) unit(M) state($at)
                jacobian(|_| unit($at)), "Lateral displacement of the frame centre";
            output (concat!($prefix, "yd")) get(|v| v.x[$at + 1]) unit(M_S) state($at + 1)
                jacobian(|_| unit($at + 1)), "Lateral velocity of the frame centre";
            output (concat!($prefix, "psi")) get(|v| v.x[$at + 2]) unit(RAD) state($at + 2)
                jacobian(|_| unit($at + 2)), "Yaw angle of the frame";
            output (concat!($prefix, "psid")) get(|v| v.x[$at + 3]) unit(RAD_S) state($at + 3)
                jacobian(|_| unit($at + 3)), "Yaw rate of the frame";
            output (concat!($prefix, "E_diss")) get(|v| v.x[$at + 4]) unit(J) state($at + 4)
                jacobian(|_| unit($at + 4)),
                "Energy dissipated in this bogie's secondary dampers (as the frame FMU's E_diss)";
        )
    };
}

/// The state derivatives of the frame at `$at` (`$prefix`), whose wheelsets are `$lead` and
/// `$trail` (prefixes), below the carbody's secondary suspension.
macro_rules! frame_derivatives {
    ($model:ty; $prefix:literal $at:ident $lead:literal $trail:literal) => {
        table::table!(@rows $model;
            derivative (concat!("der(", $prefix, "y)")) get(|v| v.derivatives_now()[$at])
                of($at) unit(M_S) jacobian(|j| j.derivatives[$at]),
                concat!("Time derivative of ", $prefix, "y");
            derivative (concat!("der(", $prefix, "yd)")) get(|v| v.derivatives_now()[$at + 1])
                of($at + 1) unit(ACCELERATION) jacobian(|j| j.derivatives[$at + 1])
                uses(concat!($prefix, "mass ", $prefix, "a carbody.ky2 carbody.cy2 carbody.L \
                    carbody.h2 ", $lead, "ky ", $lead, "damper_y.* ", $trail, "ky ", $trail,
                    "damper_y.*")),
                "Lateral acceleration of the frame";
            derivative (concat!("der(", $prefix, "psi)")) get(|v| v.derivatives_now()[$at + 2])
                of($at + 2) unit(RAD_S) jacobian(|j| j.derivatives[$at + 2]),
                concat!("Time derivative of ", $prefix, "psi");
            derivative (concat!("der(", $prefix, "psid)")) get(|v| v.derivatives_now()[$at + 3])
                of($at + 3) unit(ANGULAR_ACCELERATION) jacobian(|j| j.derivatives[$at + 3])
                uses(concat!($prefix, "yaw_inertia ", $prefix, "a carbody.kx2 carbody.cx2 \
                    carbody.b2 ", $lead, "b ", $lead, "kx ", $lead, "ky ", $lead, "damper_x.* ",
                    $lead, "damper_y.* ", $trail, "b ", $trail, "kx ", $trail, "ky ", $trail,
                    "damper_x.* ", $trail, "damper_y.*")),
                "Yaw acceleration of the frame";
            derivative (concat!("der(", $prefix, "E_diss)"))
                get(|v| v.derivatives_now()[$at + 4]) of($at + 4) unit(POWER)
                jacobian(|j| j.derivatives[$at + 4])
                uses("carbody.cy2 carbody.cx2 carbody.b2 carbody.L carbody.h2"),
                "Power dissipated in this bogie's secondary dampers";
        )
    };
}

/// The parameters the linearisation of the vehicle depends on (each wheelset's but the
/// dampers' asymmetry and the contact options, each frame's, the carbody's).
const LINEAR_MODEL: &str = "front.lead.m0 front.lead.I0z front.lead.b front.lead.e \
    front.lead.r front.lead.lambda front.lead.Q front.lead.chi front.lead.kx front.lead.ky \
    front.lead.damper_x.c front.lead.damper_x.a front.lead.damper_x.alpha \
    front.lead.damper_x.beta front.lead.damper_y.c front.lead.damper_y.a \
    front.lead.damper_y.alpha front.lead.damper_y.beta \
    front.trail.m0 front.trail.I0z front.trail.b front.trail.e \
    front.trail.r front.trail.lambda front.trail.Q front.trail.chi front.trail.kx front.trail.ky \
    front.trail.damper_x.c front.trail.damper_x.a front.trail.damper_x.alpha \
    front.trail.damper_x.beta front.trail.damper_y.c front.trail.damper_y.a \
    front.trail.damper_y.alpha front.trail.damper_y.beta \
    rear.lead.m0 rear.lead.I0z rear.lead.b rear.lead.e \
    rear.lead.r rear.lead.lambda rear.lead.Q rear.lead.chi rear.lead.kx rear.lead.ky \
    rear.lead.damper_x.c rear.lead.damper_x.a rear.lead.damper_x.alpha \
    rear.lead.damper_x.beta rear.lead.damper_y.c rear.lead.damper_y.a \
    rear.lead.damper_y.alpha rear.lead.damper_y.beta \
    rear.trail.m0 rear.trail.I0z rear.trail.b rear.trail.e \
    rear.trail.r rear.trail.lambda rear.trail.Q rear.trail.chi rear.trail.kx rear.trail.ky \
    rear.trail.damper_x.c rear.trail.damper_x.a rear.trail.damper_x.alpha \
    rear.trail.damper_x.beta rear.trail.damper_y.c rear.trail.damper_y.a \
    rear.trail.damper_y.alpha rear.trail.damper_y.beta \
    front.frame.mass front.frame.yaw_inertia front.frame.a \
    rear.frame.mass rear.frame.yaw_inertia rear.frame.a \
    carbody.mass carbody.roll_inertia carbody.yaw_inertia carbody.L carbody.h2 carbody.ky2 \
    carbody.cy2 carbody.kx2 carbody.cx2 carbody.kz2 carbody.cz2 carbody.b2 carbody.g";

table::table! {
    /// The vehicle's variables.
    static VARIABLES: [Values];
    from 0 { wheelset_parameters!("front.lead." front_lead) }
    from 10 { damper_parameters!("front.lead." front_lead damper_x "longitudinal") }
    from 15 { damper_parameters!("front.lead." front_lead damper_y "lateral") }
    from 20 { contact_parameters!("front.lead." front_lead) }
    from 30 { wheelset_parameters!("front.trail." front_trail) }
    from 40 { damper_parameters!("front.trail." front_trail damper_x "longitudinal") }
    from 45 { damper_parameters!("front.trail." front_trail damper_y "lateral") }
    from 50 { contact_parameters!("front.trail." front_trail) }
    from 60 { wheelset_parameters!("rear.lead." rear_lead) }
    from 70 { damper_parameters!("rear.lead." rear_lead damper_x "longitudinal") }
    from 75 { damper_parameters!("rear.lead." rear_lead damper_y "lateral") }
    from 80 { contact_parameters!("rear.lead." rear_lead) }
    from 90 { wheelset_parameters!("rear.trail." rear_trail) }
    from 100 { damper_parameters!("rear.trail." rear_trail damper_x "longitudinal") }
    from 105 { damper_parameters!("rear.trail." rear_trail damper_y "lateral") }
    from 110 { contact_parameters!("rear.trail." rear_trail) }
    from 120 { frame_body_parameters!("front.frame." front_frame) }
    from 125 { frame_body_parameters!("rear.frame." rear_frame) }
    from 130 { carbody_parameters!("carbody." carbody) }
    from 150 { start_values!("front.lead." front_lead_init FRONT_LEAD) }
    from 154 { start_values!("front.trail." front_trail_init FRONT_TRAIL) }
    from 158 { start_values!("rear.lead." rear_lead_init REAR_LEAD) }
    from 162 { start_values!("rear.trail." rear_trail_init REAR_TRAIL) }
    from 166 { start_values!("front.frame." front_frame_init FRONT_FRAME) }
    from 170 { start_values!("rear.frame." rear_frame_init REAR_FRAME) }
    from 174 { start_values!("carbody." carbody_init CARBODY) }
    from 178 {
        parameter "carbody.phi0" [carbody_roll_init.phi0] unit(RAD) within(ranges::ANGLE)
            start_of(CARBODY + carbody::PHI), "Start value of the carbody's roll angle phi";
        parameter "carbody.phid0" [carbody_roll_init.phid0] unit(RAD_S)
            within(ranges::ANGULAR_RATE) start_of(CARBODY + carbody::PHID),
            "Start value of the carbody's roll rate phid";
    }
    from 185 { track_inputs!("front.lead." front_lead_track "") }
    from 187 { track_inputs!("front.trail." front_trail_track " (the leading one's 2a/v earlier on one alignment)") }
    from 189 { track_inputs!("rear.lead." rear_lead_track " (the front bogie's leading one's 2L/v earlier on one alignment)") }
    from 191 { track_inputs!("rear.trail." rear_trail_track " (the rear bogie's leading one's 2a/v earlier on one alignment)") }
    from 193 {
        input "v" [v] unit(SPEED) within(ranges::SPEED), "Forward speed of the vehicle";
    }
    from 200 { wheelset_outputs!("front.lead." "front bogie's leading" FRONT_LEAD (Position::Front, Position::Front) (front.lead)) }
    from 207 { wheelset_outputs!("front.trail." "front bogie's trailing" FRONT_TRAIL (Position::Front, Position::Rear) (front.trail)) }
    from 214 { wheelset_outputs!("rear.lead." "rear bogie's leading" REAR_LEAD (Position::Rear, Position::Front) (rear.lead)) }
    from 221 { wheelset_outputs!("rear.trail." "rear bogie's trailing" REAR_TRAIL (Position::Rear, Position::Rear) (rear.trail)) }
    from 230 { frame_outputs!("front.frame." FRONT_FRAME) }
    from 235 { frame_outputs!("rear.frame." REAR_FRAME) }
    from 240 {
        output "carbody.y" get(|v| v.x[CARBODY + carbody::Y]) unit(M) state(CARBODY + carbody::Y)
            jacobian(|_| unit(CARBODY + carbody::Y)),
            "Lateral displacement y_c of the carbody's centre of gravity";
        output "carbody.yd" get(|v| v.x[CARBODY + carbody::YD]) unit(M_S)
            state(CARBODY + carbody::YD) jacobian(|_| unit(CARBODY + carbody::YD)),
            "Lateral velocity of the carbody's centre of gravity";
        output "carbody.psi" get(|v| v.x[CARBODY + carbody::PSI]) unit(RAD)
            state(CARBODY + carbody::PSI) jacobian(|_| unit(CARBODY + carbody::PSI)),
            "Yaw angle psi_c of the carbody";
        output "carbody.psid" get(|v| v.x[CARBODY + carbody::PSID]) unit(RAD_S)
            state(CARBODY + carbody::PSID) jacobian(|_| unit(CARBODY + carbody::PSID)),
            "Yaw rate of the carbody";
        output "carbody.phi" get(|v| v.x[CARBODY + carbody::PHI]) unit(RAD)
            state(CARBODY + carbody::PHI) jacobian(|_| unit(CARBODY + carbody::PHI)),
            "Roll angle phi_c of the carbody, about +x (forward)";
        output "carbody.phid" get(|v| v.x[CARBODY + carbody::PHID]) unit(RAD_S)
            state(CARBODY + carbody::PHID) jacobian(|_| unit(CARBODY + carbody::PHID)),
            "Roll rate of the carbody";
        output "carbody.E_diss" get(|v| v.x[CARBODY + carbody::E_DISS]) unit(J)
            state(CARBODY + carbody::E_DISS) jacobian(|_| unit(CARBODY + carbody::E_DISS)),
            "Energy dissipated in both secondary suspensions' dampers (as the CarBody FMU's \
             E_diss: the lateral and yaw ones also in front.frame.E_diss and \
             rear.frame.E_diss)";
        output "E_diss" get(|v| Vehicle::dissipated(&v.x)) unit(J)
            jacobian(|_| total_dissipation()),
            "Energy dissipated by every damper of the vehicle, each once: the four wheelsets' \
             E_diss plus carbody.E_diss";
    }
    from 250 { wheelset_derivatives!("front.lead." "front bogie's leading" FRONT_LEAD "front.frame.") }
    from 255 { wheelset_derivatives!("front.trail." "front bogie's trailing" FRONT_TRAIL "front.frame.") }
    from 260 { wheelset_derivatives!("rear.lead." "rear bogie's leading" REAR_LEAD "rear.frame.") }
    from 265 { wheelset_derivatives!("rear.trail." "rear bogie's trailing" REAR_TRAIL "rear.frame.") }
    from 270 { frame_derivatives!("front.frame." FRONT_FRAME "front.lead." "front.trail.") }
    from 275 { frame_derivatives!("rear.frame." REAR_FRAME "rear.lead." "rear.trail.") }
    from 280 {
        derivative "der(carbody.y)" get(|v| v.derivatives_now()[CARBODY + carbody::Y])
            of(CARBODY + carbody::Y) unit(M_S) jacobian(|j| j.derivatives[CARBODY + carbody::Y]),
            "Time derivative of carbody.y";
        derivative "der(carbody.yd)" get(|v| v.derivatives_now()[CARBODY + carbody::YD])
            of(CARBODY + carbody::YD) unit(ACCELERATION)
            jacobian(|j| j.derivatives[CARBODY + carbody::YD])
            uses("carbody.mass carbody.ky2 carbody.cy2 carbody.h2"),
            "Lateral acceleration of the carbody";
        derivative "der(carbody.psi)" get(|v| v.derivatives_now()[CARBODY + carbody::PSI])
            of(CARBODY + carbody::PSI) unit(RAD_S)
            jacobian(|j| j.derivatives[CARBODY + carbody::PSI]), "Time derivative of carbody.psi";
        derivative "der(carbody.psid)" get(|v| v.derivatives_now()[CARBODY + carbody::PSID])
            of(CARBODY + carbody::PSID) unit(ANGULAR_ACCELERATION)
            jacobian(|j| j.derivatives[CARBODY + carbody::PSID])
            uses("carbody.yaw_inertia carbody.L carbody.ky2 carbody.cy2 carbody.kx2 carbody.cx2 carbody.b2"),
            "Yaw acceleration of the carbody";
        derivative "der(carbody.phi)" get(|v| v.derivatives_now()[CARBODY + carbody::PHI])
            of(CARBODY + carbody::PHI) unit(RAD_S)
            jacobian(|j| j.derivatives[CARBODY + carbody::PHI]), "Time derivative of carbody.phi";
        derivative "der(carbody.phid)" get(|v| v.derivatives_now()[CARBODY + carbody::PHID])
            of(CARBODY + carbody::PHID) unit(ANGULAR_ACCELERATION)
            jacobian(|j| j.derivatives[CARBODY + carbody::PHID])
            uses("carbody.mass carbody.roll_inertia carbody.h2 carbody.ky2 carbody.cy2 carbody.kz2 carbody.cz2 carbody.b2 carbody.g"),
            "Roll acceleration of the carbody";
        derivative "der(carbody.E_diss)" get(|v| v.derivatives_now()[CARBODY + carbody::E_DISS])
            of(CARBODY + carbody::E_DISS) unit(POWER)
            jacobian(|j| j.derivatives[CARBODY + carbody::E_DISS])
            uses("carbody.L carbody.h2 carbody.cy2 carbody.cx2 carbody.cz2 carbody.b2"),
            "Power dissipated in both secondary suspensions' dampers";
    }
    from 300 { wheelset_indicators!("front.lead" 0) }
    from 306 { wheelset_indicators!("front.trail" 6) }
    from 312 { wheelset_indicators!("rear.lead" 12) }
    from 318 { wheelset_indicators!("rear.trail" 18) }
    from 330 {
        local "front.lead.Y_rate" get(|v| v.rate_with_inputs_held(|j| j.front.lead.lateral_force))
            unit(FORCE_RATE), "Time derivative of front.lead.Y with the inputs held (as the wheelset FMU's Y_rate)";
        local "front.trail.Y_rate" get(|v| v.rate_with_inputs_held(|j| j.front.trail.lateral_force))
            unit(FORCE_RATE), "Time derivative of front.trail.Y with the inputs held";
        local "rear.lead.Y_rate" get(|v| v.rate_with_inputs_held(|j| j.rear.lead.lateral_force))
            unit(FORCE_RATE), "Time derivative of rear.lead.Y with the inputs held";
        local "rear.trail.Y_rate" get(|v| v.rate_with_inputs_held(|j| j.rear.trail.lateral_force))
            unit(FORCE_RATE), "Time derivative of rear.trail.Y with the inputs held";
    }
    from 340 {
        calculated "v_crit_linear" get(|v| v.v_crit_linear()) tunable() unit(SPEED)
            uses(LINEAR_MODEL),
            "Critical speed of the vehicle linearised about the centre (the dampers with their \
             slope at rest, linear creep, no flange): lowest speed with an eigenvalue of the \
             state matrix of the 30 mechanical states in the right half-plane (inf if none up \
             to 2000 m/s, NaN if the eigenvalues cannot be computed for the parameters)";
    }
}

/// The row of `E_diss`: the four wheelsets' quadratures and the carbody's.
fn total_dissipation() -> VehicleGradient {
    let mut row = [0.0; crate::model::vehicle::VEHICLE_KNOWNS];
    for o in WHEELSETS {
        row[o + crate::model::wheelset::E_DISS] = 1.0;
    }
    row[CARBODY + carbody::E_DISS] = 1.0;
    row
}
