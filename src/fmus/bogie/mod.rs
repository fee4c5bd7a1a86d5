//! The monolithic bogie FMU (`BogieHunting`): the bogie of
//! [`crate::model::bogie`] (two wheelsets on a frame) as one unit, with each wheelset's
//! parameters under `front.` and `rear.` and the frame's under `frame.`, from the same rows
//! as the wheelset and frame FMUs. The track under each wheelset is an input
//! (`front.track_y`, `rear.track_y`, ...): a master that runs the bogie over one alignment
//! feeds the rear wheelset the front one's `2a/v` later, as `bogie-reference` does.

pub mod documentation;

use serde::{Deserialize, Serialize};

use super::frame::{
    frame_body_parameters, secondary_parameters, start_state as frame_start_state, CENTRED,
};
use super::wheelset::{contact_parameters, damper_parameters, wheelset_parameters};
use crate::fmi::model::{FmuModel, ModelInfo, Variable};
use crate::fmi::table::{self, ranges, start_values, units::*};
use crate::integrator::OdeSystem;
use crate::model::bogie::{
    Bogie, BogieGradient, BogieJacobian, Position, BOGIE_LEN, BOGIE_NOMINALS, BOGIE_SWITCH_LEN,
    FRAME, FRONT, REAR,
};
use crate::model::frame::FrameParams;
use crate::model::{unit, InitialState, TrackInput, WheelsetParams};

/// Everything a variable of the bogie reads or writes.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Values {
    pub front: WheelsetParams,
    pub rear: WheelsetParams,
    pub frame: FrameParams,
    pub front_init: InitialState,
    pub rear_init: InitialState,
    /// The frame's start values (`y0 .. psid0` of its centre).
    pub frame_init: InitialState,
    /// Forward speed [m/s].
    pub v: f64,
    pub front_track: TrackInput,
    pub rear_track: TrackInput,
    /// Front wheelset, rear wheelset, frame (see [`crate::model::bogie`]).
    pub x: [f64; BOGIE_LEN],
}

impl Default for Values {
    fn default() -> Self {
        let front_init = InitialState::default();
        let rear_init = InitialState {
            y0: 0.0,
            ..InitialState::default()
        };
        Values {
            front: WheelsetParams::default(),
            rear: WheelsetParams::default(),
            frame: FrameParams::default(),
            front_init,
            rear_init,
            frame_init: CENTRED,
            v: 30.0,
            front_track: TrackInput::default(),
            rear_track: TrackInput::default(),
            x: start_state(&front_init, &rear_init, &CENTRED),
        }
    }
}

/// The start state: both wheelsets and the frame at their start values, nothing dissipated.
fn start_state(
    front: &InitialState,
    rear: &InitialState,
    frame: &InitialState,
) -> [f64; BOGIE_LEN] {
    let mut x = Bogie::initial_state(front, rear);
    x[FRAME..].copy_from_slice(&frame_start_state(frame));
    x
}

/// The bogie with the track under each wheelset held (the input ramp moves it within a
/// step): the system the integrator solves.
#[derive(Clone, Copy, Debug)]
pub struct BogieOnInputs {
    pub bogie: Bogie,
    pub front: TrackInput,
    pub rear: TrackInput,
}

impl OdeSystem<BOGIE_LEN, BOGIE_SWITCH_LEN> for BogieOnInputs {
    fn derivatives(&self, _t: f64, x: &[f64; BOGIE_LEN]) -> [f64; BOGIE_LEN] {
        self.bogie.derivatives_on_track(x, self.front, self.rear)
    }

    fn switching(&self, _t: f64, x: &[f64; BOGIE_LEN]) -> [f64; BOGIE_SWITCH_LEN] {
        self.bogie.switching(x)
    }

    fn starts_fractional_power(&self, j: usize) -> bool {
        self.bogie.starts_fractional_power(j)
    }
}

impl Values {
    pub fn bogie(&self) -> Bogie {
        Bogie::with_wheelsets(self.front, self.rear, self.frame, self.v)
    }

    fn on_inputs(&self) -> BogieOnInputs {
        BogieOnInputs {
            bogie: self.bogie(),
            front: self.front_track,
            rear: self.rear_track,
        }
    }

    fn derivatives_now(&self) -> [f64; BOGIE_LEN] {
        self.bogie()
            .derivatives_on_track(&self.x, self.front_track, self.rear_track)
    }

    /// The switching functions of the wheelsets (the event indicators).
    fn switching(&self) -> [f64; BOGIE_SWITCH_LEN] {
        self.bogie().switching(&self.x)
    }

    /// The outputs of the wheelset at `at`, on its track.
    fn wheelset_outputs(&self, at: Position) -> crate::model::Outputs {
        let bogie = self.bogie();
        let mut ws = bogie.wheelset_at(&self.x, at);
        ws.track = match at {
            Position::Front => self.front_track,
            Position::Rear => self.rear_track,
        };
        ws.outputs(&Bogie::wheelset_state(&self.x, at))
    }
}

impl FmuModel for Values {
    const INFO: ModelInfo = ModelInfo {
        identifier: "BogieHunting",
        description: "Bogie of two wheelsets (the paper's, with their dampers and contact \
                      options) on a frame with secondary suspension, as one unit: the \
                      reference for co-simulations of the wheelset and frame FMUs",
        default_stop_time: 2.0,
        default_step_size: 1e-3,
        documentation: documentation::PAGE,
        icon: super::frame::icon::SHAPES,
        terminals: &[],
    };
    super::model_items! {
        table: VARIABLES, state: x[BOGIE_LEN], nominals: BOGIE_NOMINALS, switching: BOGIE_SWITCH_LEN,
        system: BogieOnInputs, jacobian: BogieJacobian, gradient: BogieGradient,
    }

    fn generic_point() -> Values {
        let mut point = Values {
            v: 70.0,
            ..Values::default()
        };
        point.front_init = super::GENERIC_START;
        // Moving away from the centre, where every term of eq. (4) acts (eps = 1 cancels the
        // nonlinear term towards it).
        point.rear_init = InitialState {
            y0: -0.001,
            yd0: -0.03,
            ..super::GENERIC_START
        };
        point.frame.cx2 = 1e4;
        point.frame_init = InitialState {
            y0: 0.0005,
            yd0: 0.01,
            psi0: -0.0002,
            psid0: 0.004,
        };
        point.front.contact.creep_law = crate::model::CreepLaw::Saturated;
        point.front.contact.flange_stiffness = 1.823e7;
        point.front.contact.flange_clearance = 1e-3;
        point.rear.contact.creep_law = crate::model::CreepLaw::Saturated;
        point.rear.chi = 180.0;
        // The rear on its flange on the other side: y - track_y = -0.6 mm beyond 0.4 mm.
        point.rear.contact.flange_stiffness = 1.823e7;
        point.rear.contact.flange_clearance = 4e-4;
        point.front_track = TrackInput {
            y: 0.0007,
            yd: -0.02,
        };
        point.rear_track = TrackInput {
            y: -0.0004,
            yd: 0.01,
        };
        point.restart_state();
        point
    }

    fn restart_state(&mut self) {
        self.x = start_state(&self.front_init, &self.rear_init, &self.frame_init);
    }

    fn system(&self) -> BogieOnInputs {
        self.on_inputs()
    }

    fn derivatives(&self, out: &mut [f64]) {
        out.copy_from_slice(&self.derivatives_now());
    }

    fn event_indicators(&self, out: &mut [f64]) {
        out.copy_from_slice(&self.bogie().switching(&self.x));
    }

    fn jacobian(&self) -> BogieJacobian {
        self.bogie()
            .jacobian_on_track(&self.x, self.front_track, self.rear_track)
    }
}

/// The outputs of the wheelset at `$at` (its first state; `$position`, the argument of the
/// values' `wheelset_outputs` that names it; `$jacobian`, the path of its rows in the
/// Jacobian), named `$prefix` + the wheelset FMU's names: the bogie's and the vehicle's.
macro_rules! wheelset_outputs {
    ($model:ty; $prefix:literal $which:literal $at:ident ($($position:tt)+) ($($jacobian:tt)+)) => {
        table::table!(@rows $model;
            output (concat!($prefix, "y")) get(|v| v.x[$at]) unit(M) state($at)
                jacobian(|_| unit($at)), concat!("Lateral displacement of the ", $which, " wheelset");
            output (concat!($prefix, "yd")) get(|v| v.x[$at + 1]) unit(M_S) state($at + 1)
                jacobian(|_| unit($at + 1)), concat!("Lateral velocity of the ", $which, " wheelset");
            output (concat!($prefix, "psi")) get(|v| v.x[$at + 2]) unit(RAD) state($at + 2)
                jacobian(|_| unit($at + 2)), concat!("Yaw angle of the ", $which, " wheelset");
            output (concat!($prefix, "psid")) get(|v| v.x[$at + 3]) unit(RAD_S) state($at + 3)
                jacobian(|_| unit($at + 3)), concat!("Yaw rate of the ", $which, " wheelset");
            output (concat!($prefix, "E_diss")) get(|v| v.x[$at + 4]) unit(J) state($at + 4)
                jacobian(|_| unit($at + 4)),
                concat!("Energy dissipated by the ", $which, " wheelset's dampers");
            output (concat!($prefix, "Y"))
                get(|v| v.wheelset_outputs($($position)+).lateral_force)
                unit(FORCE) jacobian(|j| j.$($jacobian)+.lateral_force)
                uses(concat!($prefix, "e ", $prefix, "r ", $prefix, "lambda ", $prefix, "Q ",
                    $prefix, "chi ", $prefix, "creep_law ", $prefix, "mu")),
                concat!("Lateral wheel-rail force of the ", $which, " wheelset, 2*Ty");
            output (concat!($prefix, "flange_force"))
                get(|v| v.wheelset_outputs($($position)+).flange_force)
                unit(FORCE) jacobian(|j| j.$($jacobian)+.flange_force)
                uses(concat!($prefix, "flange_stiffness ", $prefix, "flange_clearance")),
                concat!("Flange force on the ", $which, " wheelset");
        )
    };
}
pub(crate) use wheelset_outputs;

/// The state derivatives of the wheelset at `$at`, eq. (3), named as the wheelset FMU's; the
/// semi-wheelbase of its frame is `$frame` + `a`.
macro_rules! wheelset_derivatives {
    ($model:ty; $prefix:literal $which:literal $at:ident $frame:literal) => {
        table::table!(@rows $model;
            derivative (concat!("der(", $prefix, "y)")) get(|v| v.derivatives_now()[$at])
                of($at) unit(M_S) jacobian(|j| j.derivatives[$at]),
                concat!("Time derivative of ", $prefix, "y");
            derivative (concat!("der(", $prefix, "yd)")) get(|v| v.derivatives_now()[$at + 1])
                of($at + 1) unit(ACCELERATION) jacobian(|j| j.derivatives[$at + 1])
                uses(concat!($prefix, "m0 ", $prefix, "e ", $prefix, "r ", $prefix, "lambda ",
                    $prefix, "Q ", $prefix, "chi ", $prefix, "creep_law ", $prefix, "mu ",
                    $prefix, "ky ", $prefix, "damper_y.* ", $prefix, "flange_stiffness ",
                    $prefix, "flange_clearance ", $frame, "a")),
                concat!("Time derivative of ", $prefix, "yd, eq. (3)");
            derivative (concat!("der(", $prefix, "psi)")) get(|v| v.derivatives_now()[$at + 2])
                of($at + 2) unit(RAD_S) jacobian(|j| j.derivatives[$at + 2]),
                concat!("Time derivative of ", $prefix, "psi");
            derivative (concat!("der(", $prefix, "psid)")) get(|v| v.derivatives_now()[$at + 3])
                of($at + 3) unit(ANGULAR_ACCELERATION) jacobian(|j| j.derivatives[$at + 3])
                uses(concat!($prefix, "I0z ", $prefix, "b ", $prefix, "e ", $prefix, "r ",
                    $prefix, "lambda ", $prefix, "Q ", $prefix, "chi ", $prefix, "creep_law ",
                    $prefix, "mu ", $prefix, "kx ", $prefix, "damper_x.*")),
                concat!("Time derivative of ", $prefix, "psid, eq. (3)");
            derivative (concat!("der(", $prefix, "E_diss)"))
                get(|v| v.derivatives_now()[$at + 4]) of($at + 4) unit(POWER)
                jacobian(|j| j.derivatives[$at + 4])
                uses(concat!($prefix, "b ", $prefix, "damper_x.* ", $prefix, "damper_y.* ",
                    $frame, "a")),
                concat!("Power dissipated by the ", $which, " wheelset's dampers");
        )
    };
}
pub(crate) use wheelset_derivatives;

/// The six event indicators of the wheelset whose first is indicator `$first`, named
/// `switching.$which.` + the wheelset FMU's names, in its order.
macro_rules! wheelset_indicators {
    ($model:ty; $which:literal $first:literal) => {
        wheelset_indicators!(@rows $model; $which $first;
            damper_y_stroke 0 (unit(M)), damper_y_rate 1 (unit(M_S)),
            damper_x_stroke 2 (unit(M)), damper_x_rate 3 (unit(M_S)),
            flange 4 (unit(M)), saturation 5 ())
    };
    (@rows $model:ty; $which:literal $first:literal;
     $($name:ident $k:literal ($($unit:tt)*)),*) => {
        table::table!(@rows $model; $(
            local (concat!("switching.", $which, ".", stringify!($name)))
                get(|v| v.switching()[$first + $k]) $($unit)* indicator($first + $k),
                concat!("Event indicator ", $k, " of the ", $which,
                    " wheelset (as the wheelset FMU's switching.", stringify!($name), ")");
        )*)
    };
}

pub(crate) use wheelset_indicators;

table::table! {
    /// The bogie's variables.
    static VARIABLES: [Values];
    from 0 { wheelset_parameters!("front." front) }
    from 10 { damper_parameters!("front." front damper_x "longitudinal") }
    from 15 { damper_parameters!("front." front damper_y "lateral") }
    from 20 { contact_parameters!("front." front) }
    from 30 { wheelset_parameters!("rear." rear) }
    from 40 { damper_parameters!("rear." rear damper_x "longitudinal") }
    from 45 { damper_parameters!("rear." rear damper_y "lateral") }
    from 50 { contact_parameters!("rear." rear) }
    from 60 { frame_body_parameters!("frame." frame) }
    from 63 { secondary_parameters!("frame." frame) }
    from 70 { start_values!("front." front_init FRONT) }
    from 74 { start_values!("rear." rear_init REAR) }
    from 78 { start_values!("frame." frame_init FRAME) }
    from 85 {
        input "front.track_y" [front_track.y] unit(M) within(ranges::LATERAL),
            "Lateral alignment of the track under the front wheelset";
        input "front.track_yd" [front_track.yd] unit(M_S) within(ranges::LATERAL_RATE), "Time rate of front.track_y";
        input "rear.track_y" [rear_track.y] unit(M) within(ranges::LATERAL),
            "Lateral alignment of the track under the rear wheelset (the front one's 2a/v \
             earlier on one alignment)";
        input "rear.track_yd" [rear_track.yd] unit(M_S) within(ranges::LATERAL_RATE), "Time rate of rear.track_y";
        input "v" [v] unit(SPEED) within(ranges::SPEED), "Forward speed of the bogie";
    }
    from 100 { wheelset_outputs!("front." "front" FRONT (Position::Front) (front)) }
    from 107 { wheelset_outputs!("rear." "rear" REAR (Position::Rear) (rear)) }
    from 114 {
        output "frame.y" get(|v| v.x[FRAME]) unit(M) state(FRAME) jacobian(|_| unit(FRAME)),
            "Lateral displacement of the frame centre";
        output "frame.yd" get(|v| v.x[FRAME + 1]) unit(M_S) state(FRAME + 1)
            jacobian(|_| unit(FRAME + 1)), "Lateral velocity of the frame centre";
        output "frame.psi" get(|v| v.x[FRAME + 2]) unit(RAD) state(FRAME + 2)
            jacobian(|_| unit(FRAME + 2)), "Yaw angle of the frame";
        output "frame.psid" get(|v| v.x[FRAME + 3]) unit(RAD_S) state(FRAME + 3)
            jacobian(|_| unit(FRAME + 3)), "Yaw rate of the frame";
        output "frame.E_diss" get(|v| v.x[FRAME + 4]) unit(J) state(FRAME + 4)
            jacobian(|_| unit(FRAME + 4)),
            "Energy dissipated in the secondary dampers";
    }
    from 140 { wheelset_derivatives!("front." "front" FRONT "frame.") }
    from 145 { wheelset_derivatives!("rear." "rear" REAR "frame.") }
    from 150 {
        derivative "der(frame.y)" get(|v| v.derivatives_now()[FRAME]) of(FRAME) unit(M_S)
            jacobian(|j| j.derivatives[FRAME]), "Time derivative of frame.y";
        derivative "der(frame.yd)" get(|v| v.derivatives_now()[FRAME + 1]) of(FRAME + 1)
            unit(ACCELERATION) jacobian(|j| j.derivatives[FRAME + 1])
            uses("frame.mass frame.a frame.ky2 frame.cy2 front.ky front.damper_y.* rear.ky rear.damper_y.*"),
            "Lateral acceleration of the frame";
        derivative "der(frame.psi)" get(|v| v.derivatives_now()[FRAME + 2]) of(FRAME + 2)
            unit(RAD_S) jacobian(|j| j.derivatives[FRAME + 2]), "Time derivative of frame.psi";
        derivative "der(frame.psid)" get(|v| v.derivatives_now()[FRAME + 3]) of(FRAME + 3)
            unit(ANGULAR_ACCELERATION) jacobian(|j| j.derivatives[FRAME + 3])
            uses("frame.yaw_inertia frame.a frame.kx2 frame.cx2 frame.b2 front.b front.kx front.ky front.damper_x.* front.damper_y.* rear.b rear.kx rear.ky rear.damper_x.* rear.damper_y.*"),
            "Yaw acceleration of the frame";
        derivative "der(frame.E_diss)" get(|v| v.derivatives_now()[FRAME + 4]) of(FRAME + 4)
            unit(POWER) jacobian(|j| j.derivatives[FRAME + 4]) uses("frame.cy2 frame.cx2 frame.b2"),
            "Power dissipated in the secondary dampers";
    }
    from 170 { wheelset_indicators!("front" 0) }
    from 176 { wheelset_indicators!("rear" 6) }
    from 190 {
        local "front.Y_rate" get(|v| v.rate_with_inputs_held(|j| j.front.lateral_force))
            unit(FORCE_RATE), "Time derivative of front.Y with the inputs held (as the wheelset FMU's Y_rate)";
        local "rear.Y_rate" get(|v| v.rate_with_inputs_held(|j| j.rear.lateral_force))
            unit(FORCE_RATE), "Time derivative of rear.Y with the inputs held (as the wheelset FMU's Y_rate)";
    }
}

/// Every variable of the bogie, in the order of `ModelVariables`.
pub fn variables() -> &'static [Variable<Values>] {
    &VARIABLES
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::model::Solver;

    /// The FMU's integration, one communication step after another as `fmi2DoStep` does it,
    /// against the model's own `Bogie::simulate` (the code of `bogie-reference`): the
    /// default bogie at 30 m/s, front y0 = 5 mm, 2 s at 1 ms, tolerance 1e-10, stop time 2 s.
    #[test]
    fn the_fmu_integrates_the_bogie_reference() {
        let mut values = Values::default();
        let mut reference = vec![];
        values
            .bogie()
            .simulate(values.x, 2.0, 1e-3, 1e-10, |_, x| reference.push(*x))
            .unwrap();
        let mut solver = Values::solver(1e-10);
        let mut t = 0.0;
        let rates = [0.0; 5];
        for (k, expected) in reference.iter().enumerate().skip(1) {
            values
                .integrate(&mut solver, &mut t, k as f64 * 1e-3, &rates, 2.0)
                .unwrap();
            for (a, b) in values.x.iter().zip(expected) {
                assert!(
                    (a - b).abs() <= 1e-10 * b.abs().max(1e-3),
                    "t = {t}: {a} vs {b}"
                );
            }
        }
        assert!(Solver::<Values>::statistics(&solver).accepted > 100);
        assert!(values.x[FRONT].abs() > 1e-5, "the bogie moved");
    }
}
