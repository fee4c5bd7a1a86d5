//! The monolithic bogie FMU (`BogieHunting`): the bogie of
//! [`crate::model::bogie`] (two wheelsets on a frame) as one unit, with each wheelset's
//! parameters under `front.` and `rear.` and the frame's under `frame.`, from the same rows
//! as the wheelset and frame FMUs. The track under each wheelset is an input
//! (`front.track_y`, `rear.track_y`, ...): a master that runs the bogie over one alignment
//! feeds the rear wheelset the front one's `2a/v` later, as `bogie-reference` does.

pub mod documentation;

use serde::{Deserialize, Serialize};

use super::frame::{frame_parameters, start_state as frame_start_state, CENTRED};
use super::wheelset::{contact_parameters, wheelset_parameters};
use crate::fmi::model::{FmuModel, Integrator, ModelInfo, Variable};
use crate::fmi::table::{self, start_values, units::*};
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
    const EVENT_INDICATORS: usize = BOGIE_SWITCH_LEN;

    type Solver = Integrator<BOGIE_LEN, BOGIE_SWITCH_LEN>;
    type System = BogieOnInputs;
    type Jacobian = BogieJacobian;
    type Gradient = BogieGradient;

    super::table_and_state!(VARIABLES, x);

    fn nominals() -> &'static [f64] {
        &BOGIE_NOMINALS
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

table::table! {
    /// The bogie's variables.
    static VARIABLES: [Values];
    from 0 { wheelset_parameters!("front." front) }
    from 20 { contact_parameters!("front." front) }
    from 30 { wheelset_parameters!("rear." rear) }
    from 50 { contact_parameters!("rear." rear) }
    from 60 { frame_parameters!("frame." frame) }
    from 70 { start_values!("front." front_init FRONT) }
    from 74 { start_values!("rear." rear_init REAR) }
    from 78 { start_values!("frame." frame_init FRAME) }
    from 85 {
        input "front.track_y" [front_track.y] unit(M),
            "Lateral alignment of the track under the front wheelset";
        input "front.track_yd" [front_track.yd] unit(M_S), "Time rate of front.track_y";
        input "rear.track_y" [rear_track.y] unit(M),
            "Lateral alignment of the track under the rear wheelset (the front one's 2a/v \
             earlier on one alignment)";
        input "rear.track_yd" [rear_track.yd] unit(M_S), "Time rate of rear.track_y";
        input "v" [v] unit(SPEED) positive(), "Forward speed of the bogie (must be > 0)";
    }
    from 100 {
        output "front.y" get(|v| v.x[FRONT]) unit(M) state(FRONT) jacobian(|_| unit(FRONT)),
            "Lateral displacement of the front wheelset";
        output "front.yd" get(|v| v.x[FRONT + 1]) unit(M_S) state(FRONT + 1)
            jacobian(|_| unit(FRONT + 1)), "Lateral velocity of the front wheelset";
        output "front.psi" get(|v| v.x[FRONT + 2]) unit(RAD) state(FRONT + 2)
            jacobian(|_| unit(FRONT + 2)), "Yaw angle of the front wheelset";
        output "front.psid" get(|v| v.x[FRONT + 3]) unit(RAD_S) state(FRONT + 3)
            jacobian(|_| unit(FRONT + 3)), "Yaw rate of the front wheelset";
        output "front.E_diss" get(|v| v.x[FRONT + 4]) unit(J) state(FRONT + 4)
            jacobian(|_| unit(FRONT + 4)),
            "Energy dissipated by the front wheelset's dampers";
        output "front.Y" get(|v| v.wheelset_outputs(Position::Front).lateral_force)
            unit(FORCE) jacobian(|j| j.front.lateral_force)
            uses("front.e front.r front.lambda front.Q front.chi front.creep_law front.mu"),
            "Lateral wheel-rail force of the front wheelset, 2*Ty";
        output "front.flange_force" get(|v| v.wheelset_outputs(Position::Front).flange_force)
            unit(FORCE) jacobian(|j| j.front.flange_force)
            uses("front.flange_stiffness front.flange_clearance"),
            "Flange force on the front wheelset";
        output "rear.y" get(|v| v.x[REAR]) unit(M) state(REAR) jacobian(|_| unit(REAR)),
            "Lateral displacement of the rear wheelset";
        output "rear.yd" get(|v| v.x[REAR + 1]) unit(M_S) state(REAR + 1)
            jacobian(|_| unit(REAR + 1)), "Lateral velocity of the rear wheelset";
        output "rear.psi" get(|v| v.x[REAR + 2]) unit(RAD) state(REAR + 2)
            jacobian(|_| unit(REAR + 2)), "Yaw angle of the rear wheelset";
        output "rear.psid" get(|v| v.x[REAR + 3]) unit(RAD_S) state(REAR + 3)
            jacobian(|_| unit(REAR + 3)), "Yaw rate of the rear wheelset";
        output "rear.E_diss" get(|v| v.x[REAR + 4]) unit(J) state(REAR + 4)
            jacobian(|_| unit(REAR + 4)),
            "Energy dissipated by the rear wheelset's dampers";
        output "rear.Y" get(|v| v.wheelset_outputs(Position::Rear).lateral_force)
            unit(FORCE) jacobian(|j| j.rear.lateral_force)
            uses("rear.e rear.r rear.lambda rear.Q rear.chi rear.creep_law rear.mu"),
            "Lateral wheel-rail force of the rear wheelset, 2*Ty";
        output "rear.flange_force" get(|v| v.wheelset_outputs(Position::Rear).flange_force)
            unit(FORCE) jacobian(|j| j.rear.flange_force)
            uses("rear.flange_stiffness rear.flange_clearance"),
            "Flange force on the rear wheelset";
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
    from 140 {
        derivative "der(front.y)" get(|v| v.derivatives_now()[FRONT]) of(FRONT) unit(M_S)
            jacobian(|j| j.derivatives[FRONT]), "Time derivative of front.y";
        derivative "der(front.yd)" get(|v| v.derivatives_now()[FRONT + 1]) of(FRONT + 1)
            unit(ACCELERATION) jacobian(|j| j.derivatives[FRONT + 1])
            uses("front.m0 front.e front.r front.lambda front.Q front.chi front.creep_law front.mu front.ky front.damper_y.* front.flange_stiffness front.flange_clearance frame.a"),
            "Time derivative of front.yd, eq. (3)";
        derivative "der(front.psi)" get(|v| v.derivatives_now()[FRONT + 2]) of(FRONT + 2)
            unit(RAD_S) jacobian(|j| j.derivatives[FRONT + 2]), "Time derivative of front.psi";
        derivative "der(front.psid)" get(|v| v.derivatives_now()[FRONT + 3]) of(FRONT + 3)
            unit(ANGULAR_ACCELERATION) jacobian(|j| j.derivatives[FRONT + 3])
            uses("front.I0z front.b front.e front.r front.lambda front.Q front.chi front.creep_law front.mu front.kx front.damper_x.*"),
            "Time derivative of front.psid, eq. (3)";
        derivative "der(front.E_diss)" get(|v| v.derivatives_now()[FRONT + 4]) of(FRONT + 4)
            unit(POWER) jacobian(|j| j.derivatives[FRONT + 4]) uses("front.b front.damper_x.* front.damper_y.* frame.a"),
            "Power dissipated by the front wheelset's dampers";
        derivative "der(rear.y)" get(|v| v.derivatives_now()[REAR]) of(REAR) unit(M_S)
            jacobian(|j| j.derivatives[REAR]), "Time derivative of rear.y";
        derivative "der(rear.yd)" get(|v| v.derivatives_now()[REAR + 1]) of(REAR + 1)
            unit(ACCELERATION) jacobian(|j| j.derivatives[REAR + 1])
            uses("rear.m0 rear.e rear.r rear.lambda rear.Q rear.chi rear.creep_law rear.mu rear.ky rear.damper_y.* rear.flange_stiffness rear.flange_clearance frame.a"),
            "Time derivative of rear.yd, eq. (3)";
        derivative "der(rear.psi)" get(|v| v.derivatives_now()[REAR + 2]) of(REAR + 2)
            unit(RAD_S) jacobian(|j| j.derivatives[REAR + 2]), "Time derivative of rear.psi";
        derivative "der(rear.psid)" get(|v| v.derivatives_now()[REAR + 3]) of(REAR + 3)
            unit(ANGULAR_ACCELERATION) jacobian(|j| j.derivatives[REAR + 3])
            uses("rear.I0z rear.b rear.e rear.r rear.lambda rear.Q rear.chi rear.creep_law rear.mu rear.kx rear.damper_x.*"),
            "Time derivative of rear.psid, eq. (3)";
        derivative "der(rear.E_diss)" get(|v| v.derivatives_now()[REAR + 4]) of(REAR + 4)
            unit(POWER) jacobian(|j| j.derivatives[REAR + 4]) uses("rear.b rear.damper_x.* rear.damper_y.* frame.a"),
            "Power dissipated by the rear wheelset's dampers";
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
    from 170 {
        local "switching.front.damper_y_stroke" get(|v| v.bogie().switching(&v.x)[0]) unit(M) indicator(0),
            "Event indicator 0 of the front wheelset (as the wheelset FMU's switching.damper_y_stroke)";
        local "switching.front.damper_y_rate" get(|v| v.bogie().switching(&v.x)[1]) unit(M_S) indicator(1),
            "Event indicator 1 of the front wheelset (as the wheelset FMU's switching.damper_y_rate)";
        local "switching.front.damper_x_stroke" get(|v| v.bogie().switching(&v.x)[2]) unit(M) indicator(2),
            "Event indicator 2 of the front wheelset (as the wheelset FMU's switching.damper_x_stroke)";
        local "switching.front.damper_x_rate" get(|v| v.bogie().switching(&v.x)[3]) unit(M_S) indicator(3),
            "Event indicator 3 of the front wheelset (as the wheelset FMU's switching.damper_x_rate)";
        local "switching.front.flange" get(|v| v.bogie().switching(&v.x)[4]) unit(M) indicator(4),
            "Event indicator 4 of the front wheelset (as the wheelset FMU's switching.flange)";
        local "switching.front.saturation" get(|v| v.bogie().switching(&v.x)[5]) indicator(5),
            "Event indicator 5 of the front wheelset (as the wheelset FMU's switching.saturation)";
        local "switching.rear.damper_y_stroke" get(|v| v.bogie().switching(&v.x)[6]) unit(M) indicator(6),
            "Event indicator 0 of the rear wheelset (as the wheelset FMU's switching.damper_y_stroke)";
        local "switching.rear.damper_y_rate" get(|v| v.bogie().switching(&v.x)[7]) unit(M_S) indicator(7),
            "Event indicator 1 of the rear wheelset (as the wheelset FMU's switching.damper_y_rate)";
        local "switching.rear.damper_x_stroke" get(|v| v.bogie().switching(&v.x)[8]) unit(M) indicator(8),
            "Event indicator 2 of the rear wheelset (as the wheelset FMU's switching.damper_x_stroke)";
        local "switching.rear.damper_x_rate" get(|v| v.bogie().switching(&v.x)[9]) unit(M_S) indicator(9),
            "Event indicator 3 of the rear wheelset (as the wheelset FMU's switching.damper_x_rate)";
        local "switching.rear.flange" get(|v| v.bogie().switching(&v.x)[10]) unit(M) indicator(10),
            "Event indicator 4 of the rear wheelset (as the wheelset FMU's switching.flange)";
        local "switching.rear.saturation" get(|v| v.bogie().switching(&v.x)[11]) indicator(11),
            "Event indicator 5 of the rear wheelset (as the wheelset FMU's switching.saturation)";
    }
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
