//! The whole vehicle: a carbody ([`super::carbody`]: lateral `y_c`, yaw `psi_c`, roll `phi_c`)
//! on the secondary suspensions of two bogies ([`super::bogie`]: a frame and two wheelsets
//! each), the front bogie's pivot at `x = +L`, the rear one's at `x = -L`. One ODE, the
//! monolithic reference for co-simulations of the carbody, frame and wheelset units.
//!
//! Nothing is written again: each bogie is [`Bogie::derivatives_below`] with the carbody's
//! motion at its pivot ([`CarBody::pivot`]) as the other end of its secondary suspension, and
//! the carbody is [`CarBody::derivatives`] with each frame's centre (its states `y_f, yd_f,
//! psi_f, psid_f`, the `BogieFrame` FMU's outputs) as its `front`/`rear` inputs: the
//! connections of the co-simulation made inside one right-hand side. The secondary suspension
//! has one set of parameters, the carbody's (`ky2, cy2, kx2, cx2, b2`), which
//! [`Vehicle::new`] copies into both frames, so that the frame and the carbody compute equal
//! and opposite forces, as the co-simulated units do when given the same values.
//!
//! Within a bogie the leading wheelset is the bogie model's front one (at `+a`), the trailing
//! one its rear one (at `-a`).

use nalgebra::DMatrix;

use super::bogie::{
    self, simulate_scaled, Bogie, BogieGradient, Position, BOGIE_LEN, BOGIE_NOMINALS,
    BOGIE_SWITCH_LEN, FRAME, FRONT, FRONT_TRACK_Y, REAR, REAR_TRACK_Y,
};
use super::carbody::{self, CarBody, CarBodyParams};
use super::frame::{FrameParams, CARBODY_Y, PSIDF, PSIF, YDF, YF};
use super::{wheelset, Contact, FrameMotion, TrackInput};
use crate::integrator::{IntegrationError, OdeSystem};

/// First index of each bogie's states (wheelsets and frame, [`super::bogie`]'s layout) and of
/// the carbody's in the vehicle state vector.
pub const FRONT_BOGIE: usize = 0;
pub const REAR_BOGIE: usize = BOGIE_LEN;
pub const CARBODY: usize = 2 * BOGIE_LEN;
/// Two bogies (15 each) and the carbody (7).
pub const VEHICLE_LEN: usize = 2 * BOGIE_LEN + carbody::STATE_LEN;
/// The switching functions of the four wheelsets (frames and carbody are linear).
pub const VEHICLE_SWITCH_LEN: usize = 2 * BOGIE_SWITCH_LEN;
/// First state of each wheelset.
pub const FRONT_LEAD: usize = FRONT_BOGIE + FRONT;
pub const FRONT_TRAIL: usize = FRONT_BOGIE + REAR;
pub const REAR_LEAD: usize = REAR_BOGIE + FRONT;
pub const REAR_TRAIL: usize = REAR_BOGIE + REAR;
/// First state of each frame.
pub const FRONT_FRAME: usize = FRONT_BOGIE + FRAME;
pub const REAR_FRAME: usize = REAR_BOGIE + FRAME;
/// The four wheelsets, the front bogie's leading one first.
pub const WHEELSETS: [usize; 4] = [FRONT_LEAD, FRONT_TRAIL, REAR_LEAD, REAR_TRAIL];
/// The bogies' six bodies, bogie by bogie: four mechanical states each, then an energy.
pub const BOGIE_BODIES: [usize; 6] = [
    FRONT_LEAD,
    FRONT_TRAIL,
    FRONT_FRAME,
    REAR_LEAD,
    REAR_TRAIL,
    REAR_FRAME,
];
/// The knowns of [`VehicleGradient`] after the states: the track (`y`, `yd`) under the front
/// bogie's leading and trailing wheelset, then the rear bogie's, then the speed (the order of
/// the vehicle FMU's inputs).
pub const TRACK: usize = VEHICLE_LEN;
pub const SPEED: usize = VEHICLE_LEN + 8;
pub const VEHICLE_KNOWNS: usize = VEHICLE_LEN + 9;
/// Mechanical states (the energies left out): the size of the linearisation.
pub const MECHANICAL_LEN: usize = 2 * bogie::MECHANICAL_LEN + 6;

/// Partial derivatives of one quantity by the vehicle states, the track under each wheelset
/// and `v`.
pub type VehicleGradient = [f64; VEHICLE_KNOWNS];

/// The track under the four wheelsets: front lead, front trail, rear lead, rear trail.
pub type Tracks = [TrackInput; 4];

/// Typical magnitudes of the vehicle states: the bogies' and the carbody's.
pub const VEHICLE_NOMINALS: [f64; VEHICLE_LEN] = {
    let mut n = [0.0; VEHICLE_LEN];
    let mut i = 0;
    while i < BOGIE_LEN {
        n[FRONT_BOGIE + i] = BOGIE_NOMINALS[i];
        n[REAR_BOGIE + i] = BOGIE_NOMINALS[i];
        i += 1;
    }
    let mut k = 0;
    while k < carbody::STATE_LEN {
        n[CARBODY + k] = carbody::NOMINALS[k];
        k += 1;
    }
    n
};

/// The rows of one wheelset's outputs in [`VehicleJacobian`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxleRows {
    pub lateral_force: VehicleGradient,
    pub flange_force: VehicleGradient,
}

/// The rows of one bogie's wheelsets.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BogieRows {
    pub lead: AxleRows,
    pub trail: AxleRows,
}

/// The analytical Jacobian of the vehicle's right-hand side and of its wheelsets' outputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VehicleJacobian {
    pub derivatives: [VehicleGradient; VEHICLE_LEN],
    pub front: BogieRows,
    pub rear: BogieRows,
}

/// The vehicle at speed `v` (on a straight, perfect track; [`Vehicle::derivatives_on_track`]
/// takes the track under each wheelset).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vehicle {
    /// The bogies at `+L` and at `-L`, both at the vehicle's speed, their frames' secondary
    /// suspension the carbody's.
    pub front: Bogie,
    pub rear: Bogie,
    pub carbody: CarBodyParams,
}

/// `frame` with the secondary suspension of `carbody` (the one set the vehicle has).
pub fn with_secondary_of(carbody: &CarBodyParams, frame: FrameParams) -> FrameParams {
    FrameParams {
        ky2: carbody.ky2,
        cy2: carbody.cy2,
        kx2: carbody.kx2,
        cx2: carbody.cx2,
        b2: carbody.b2,
        ..frame
    }
}

impl Vehicle {
    /// The two bogies under `carbody` at speed `v`, their frames' secondary suspension set to
    /// the carbody's.
    pub fn new(front: Bogie, rear: Bogie, carbody: CarBodyParams, v: f64) -> Vehicle {
        let place = |b: Bogie| Bogie {
            v,
            frame: with_secondary_of(&carbody, b.frame),
            ..b
        };
        Vehicle {
            front: place(front),
            rear: place(rear),
            carbody,
        }
    }

    pub fn v(&self) -> f64 {
        self.front.v
    }

    /// The same vehicle at speed `v`.
    pub fn at_speed(&self, v: f64) -> Vehicle {
        Vehicle::new(self.front, self.rear, self.carbody, v)
    }

    pub fn bogie(&self, at: Position) -> &Bogie {
        match at {
            Position::Front => &self.front,
            Position::Rear => &self.rear,
        }
    }

    /// First state of the bogie at `at`.
    pub fn offset(at: Position) -> usize {
        match at {
            Position::Front => FRONT_BOGIE,
            Position::Rear => REAR_BOGIE,
        }
    }

    pub fn bogie_state(x: &[f64; VEHICLE_LEN], at: Position) -> [f64; BOGIE_LEN] {
        let o = Self::offset(at);
        std::array::from_fn(|i| x[o + i])
    }

    pub fn carbody_state(x: &[f64; VEHICLE_LEN]) -> [f64; carbody::STATE_LEN] {
        std::array::from_fn(|i| x[CARBODY + i])
    }

    /// The centre of the frame of the bogie at `at`: what a `CarBody` unit's
    /// `front_frame_*`/`rear_frame_*` inputs receive.
    pub fn frame_centre(x: &[f64; VEHICLE_LEN], at: Position) -> FrameMotion {
        let o = Self::offset(at) + FRAME;
        FrameMotion {
            y: x[o + YF],
            yd: x[o + YDF],
            psi: x[o + PSIF],
            psid: x[o + PSIDF],
        }
    }

    /// The carbody model between the two frames as they are in `x`.
    pub fn carbody_between(&self, x: &[f64; VEHICLE_LEN]) -> CarBody {
        CarBody {
            params: self.carbody,
            front: Self::frame_centre(x, Position::Front),
            rear: Self::frame_centre(x, Position::Rear),
        }
    }

    /// The carbody's motion at the pivot of the bogie at `at`: what that bogie's frame sees
    /// as the other end of its secondary suspension.
    pub fn pivot(&self, x: &[f64; VEHICLE_LEN], at: Position) -> FrameMotion {
        self.carbody_between(x).pivot(&Self::carbody_state(x), at)
    }

    /// The index in [`Tracks`] (and the pair of track columns) of the wheelset at `wheelset`
    /// of the bogie at `bogie`.
    pub fn axle(bogie: Position, wheelset: Position) -> usize {
        let b = match bogie {
            Position::Front => 0,
            Position::Rear => 2,
        };
        match wheelset {
            Position::Front => b,
            Position::Rear => b + 1,
        }
    }

    /// Right-hand side on a straight, perfect track.
    pub fn derivatives(&self, x: &[f64; VEHICLE_LEN]) -> [f64; VEHICLE_LEN] {
        self.derivatives_on_track(x, &Tracks::default())
    }

    /// Right-hand side with the track under each wheelset.
    pub fn derivatives_on_track(
        &self,
        x: &[f64; VEHICLE_LEN],
        tracks: &Tracks,
    ) -> [f64; VEHICLE_LEN] {
        let mut dx = [0.0; VEHICLE_LEN];
        let body = self.carbody_between(x);
        let xc = Self::carbody_state(x);
        for at in [Position::Front, Position::Rear] {
            let (lead, trail) = (
                tracks[Self::axle(at, Position::Front)],
                tracks[Self::axle(at, Position::Rear)],
            );
            let d = self.bogie(at).derivatives_below(
                &Self::bogie_state(x, at),
                lead,
                trail,
                body.pivot(&xc, at),
            );
            let o = Self::offset(at);
            dx[o..o + BOGIE_LEN].copy_from_slice(&d);
        }
        dx[CARBODY..].copy_from_slice(&body.derivatives(&xc));
        dx
    }

    /// The switching functions of the four wheelsets' dampers and contact: the front bogie's
    /// (lead, trail), then the rear one's.
    pub fn switching(&self, x: &[f64; VEHICLE_LEN]) -> [f64; VEHICLE_SWITCH_LEN] {
        let front = self.front.switching(&Self::bogie_state(x, Position::Front));
        let rear = self.rear.switching(&Self::bogie_state(x, Position::Rear));
        std::array::from_fn(|i| {
            if i < BOGIE_SWITCH_LEN {
                front[i]
            } else {
                rear[i - BOGIE_SWITCH_LEN]
            }
        })
    }

    /// [`OdeSystem::starts_fractional_power`] for [`Vehicle::switching`].
    pub fn starts_fractional_power(&self, j: usize) -> bool {
        if j < BOGIE_SWITCH_LEN {
            self.front.starts_fractional_power(j)
        } else {
            self.rear.starts_fractional_power(j - BOGIE_SWITCH_LEN)
        }
    }

    /// Kinetic and potential energy of the seven bodies and every spring, with gravity in
    /// roll [J]: each bogie's below the carbody's motion at its pivot (the secondary springs
    /// stretched by the relative motion), and the carbody's own, its model's with both frames
    /// placed at the pivots, where the secondary springs (counted with the bogies) are
    /// unstretched. With no creep this plus [`Vehicle::dissipated`] stays constant.
    pub fn mechanical_energy(&self, x: &[f64; VEHICLE_LEN]) -> f64 {
        let xc = Self::carbody_state(x);
        let body = self.carbody_between(x);
        let (front, rear) = (
            body.pivot(&xc, Position::Front),
            body.pivot(&xc, Position::Rear),
        );
        let own = CarBody {
            params: self.carbody,
            front,
            rear,
        }
        .mechanical_energy(&xc);
        own + self
            .front
            .mechanical_energy_below(&Self::bogie_state(x, Position::Front), front)
            + self
                .rear
                .mechanical_energy_below(&Self::bogie_state(x, Position::Rear), rear)
    }

    /// The energy dissipated by every damper, each counted once [J]: the four wheelsets'
    /// primary dampers and the carbody's quadrature (both secondary suspensions, which the
    /// frames' quadratures count again, and the vertical dampers).
    pub fn dissipated(x: &[f64; VEHICLE_LEN]) -> f64 {
        WHEELSETS
            .iter()
            .map(|&o| x[o + wheelset::E_DISS])
            .sum::<f64>()
            + x[CARBODY + carbody::E_DISS]
    }

    /// A bogie gradient (`[its states, its front and rear track, v]`) as a vehicle row.
    fn vehicle_row(at: Position, g: &BogieGradient) -> VehicleGradient {
        let o = Self::offset(at);
        let mut row = [0.0; VEHICLE_KNOWNS];
        row[o..o + BOGIE_LEN].copy_from_slice(&g[..BOGIE_LEN]);
        for (wheelset, column) in [
            (Position::Front, FRONT_TRACK_Y),
            (Position::Rear, REAR_TRACK_Y),
        ] {
            let track = TRACK + 2 * Self::axle(at, wheelset);
            row[track] = g[column];
            row[track + 1] = g[column + 1];
        }
        row[SPEED] = g[bogie::SPEED];
        row
    }

    /// The analytical Jacobian of [`Vehicle::derivatives_on_track`] and of the wheelsets'
    /// outputs by the vehicle states, the tracks and `v`: each bogie's
    /// [`Bogie::jacobian_below`], its frame's rows chained through the pivot's motion to the
    /// carbody's states, and the carbody's [`CarBody::jacobian`] with its frame inputs taken
    /// as the frames' states.
    pub fn jacobian_on_track(&self, x: &[f64; VEHICLE_LEN], tracks: &Tracks) -> VehicleJacobian {
        let zero = AxleRows {
            lateral_force: [0.0; VEHICLE_KNOWNS],
            flange_force: [0.0; VEHICLE_KNOWNS],
        };
        let mut jac = VehicleJacobian {
            derivatives: [[0.0; VEHICLE_KNOWNS]; VEHICLE_LEN],
            front: BogieRows {
                lead: zero,
                trail: zero,
            },
            rear: BogieRows {
                lead: zero,
                trail: zero,
            },
        };
        let body = self.carbody_between(x);
        let xc = Self::carbody_state(x);
        let cj = body.jacobian(&xc);
        for at in [Position::Front, Position::Rear] {
            let o = Self::offset(at);
            let xb = Self::bogie_state(x, at);
            let pivot = body.pivot(&xc, at);
            let bogie = self.bogie(at);
            let bj = bogie.jacobian_below(
                &xb,
                tracks[Self::axle(at, Position::Front)],
                tracks[Self::axle(at, Position::Rear)],
                pivot,
            );
            for (i, g) in bj.derivatives.iter().enumerate() {
                jac.derivatives[o + i] = Self::vehicle_row(at, g);
            }
            // The frame's rows by the pivot's motion, and that motion by the carbody's states.
            let frame = bogie
                .frame_below(pivot)
                .jacobian(&Bogie::frame_states(&xb))
                .derivatives;
            let pivot_rows = match at {
                Position::Front => &cj.front_pivot,
                Position::Rear => &cj.rear_pivot,
            };
            for (i, row) in frame.iter().enumerate() {
                for (k, pivot_row) in pivot_rows.iter().enumerate() {
                    let coefficient = row[CARBODY_Y + k];
                    for (s, entry) in pivot_row[..carbody::STATE_LEN].iter().enumerate() {
                        jac.derivatives[o + FRAME + i][CARBODY + s] += coefficient * entry;
                    }
                }
            }
            let rows = |r: &bogie::WheelsetRows| AxleRows {
                lateral_force: Self::vehicle_row(at, &r.lateral_force),
                flange_force: Self::vehicle_row(at, &r.flange_force),
            };
            let bogie_rows = BogieRows {
                lead: rows(&bj.front),
                trail: rows(&bj.rear),
            };
            match at {
                Position::Front => jac.front = bogie_rows,
                Position::Rear => jac.rear = bogie_rows,
            }
        }
        for (i, g) in cj.derivatives.iter().enumerate() {
            let row = &mut jac.derivatives[CARBODY + i];
            row[CARBODY..CARBODY + carbody::STATE_LEN].copy_from_slice(&g[..carbody::STATE_LEN]);
            for (column, frame) in [
                (carbody::FRONT_FRAME, FRONT_FRAME),
                (carbody::REAR_FRAME, REAR_FRAME),
            ] {
                for k in 0..4 {
                    row[frame + k] += g[column + k];
                }
            }
        }
        jac
    }

    /// The vehicle whose linearisation about the centre [`Vehicle::state_matrix`] takes:
    /// linear creep and no flange at every wheelset (at the centre the saturated law's slope
    /// is the linear one and no flange touches, so the contact options drop out).
    fn without_contact_options(&self) -> Vehicle {
        let mut v = *self;
        for b in [&mut v.front, &mut v.rear] {
            b.front.contact = Contact::default();
            b.rear.contact = Contact::default();
        }
        v
    }

    /// State matrix of the vehicle linearised about the centred position, over the thirty
    /// mechanical states (each bogie's twelve, in [`Bogie::state_matrix`]'s order, then the
    /// carbody's six). The dampers enter with their slope at rest, as in [`super::linear`].
    pub fn state_matrix(&self) -> DMatrix<f64> {
        let full = self
            .without_contact_options()
            .jacobian_on_track(&[0.0; VEHICLE_LEN], &Tracks::default());
        let index = mechanical_indices();
        DMatrix::from_fn(MECHANICAL_LEN, MECHANICAL_LEN, |i, j| {
            full.derivatives[index[i]][index[j]]
        })
    }

    /// Largest real part of the eigenvalues of [`Vehicle::state_matrix`] [1/s].
    pub fn spectral_abscissa(&self) -> f64 {
        super::linear::largest_real_part(self.state_matrix())
    }

    /// Linear critical speed of the vehicle: the lowest speed at which an eigenvalue of the
    /// linearisation crosses into the right half-plane (the scan and bisection of
    /// [`super::linear::first_unstable_speed`]); infinite if stable up to the scan's top, NaN
    /// if the eigenvalues cannot be computed.
    pub fn critical_speed(&self) -> f64 {
        super::linear::first_unstable_speed(|v| self.at_speed(v).spectral_abscissa())
    }

    /// Integrates from `x0` at tolerance `rel_tol` on a straight and perfect track, calling
    /// `sample(t, x)` every `dt` from 0 to `t_end`, the steps across the samples (as the FMU).
    pub fn simulate(
        &self,
        x0: [f64; VEHICLE_LEN],
        t_end: f64,
        dt: f64,
        rel_tol: f64,
        sample: impl FnMut(f64, &[f64; VEHICLE_LEN]),
    ) -> Result<[f64; VEHICLE_LEN], IntegrationError> {
        simulate_scaled(
            self,
            &VEHICLE_NOMINALS,
            x0,
            t_end,
            dt,
            rel_tol,
            t_end,
            sample,
        )
    }
}

/// Positions of the thirty mechanical states in the vehicle state vector.
fn mechanical_indices() -> [usize; MECHANICAL_LEN] {
    let mut idx = [0; MECHANICAL_LEN];
    let mut n = 0;
    for body in BOGIE_BODIES {
        for i in 0..4 {
            idx[n] = body + i;
            n += 1;
        }
    }
    for i in 0..6 {
        idx[n] = CARBODY + i;
        n += 1;
    }
    idx
}

impl OdeSystem<VEHICLE_LEN, VEHICLE_SWITCH_LEN> for Vehicle {
    fn derivatives(&self, _t: f64, x: &[f64; VEHICLE_LEN]) -> [f64; VEHICLE_LEN] {
        Vehicle::derivatives(self, x)
    }

    fn switching(&self, _t: f64, x: &[f64; VEHICLE_LEN]) -> [f64; VEHICLE_SWITCH_LEN] {
        Vehicle::switching(self, x)
    }

    fn starts_fractional_power(&self, j: usize) -> bool {
        Vehicle::starts_fractional_power(self, j)
    }
}

/// The vehicle with the track under each wheelset held (the FMU's input ramp moves it
/// within a step): the system the FMU's integrator solves.
#[derive(Clone, Copy, Debug)]
pub struct VehicleOnTrack {
    pub vehicle: Vehicle,
    pub tracks: Tracks,
}

impl OdeSystem<VEHICLE_LEN, VEHICLE_SWITCH_LEN> for VehicleOnTrack {
    fn derivatives(&self, _t: f64, x: &[f64; VEHICLE_LEN]) -> [f64; VEHICLE_LEN] {
        self.vehicle.derivatives_on_track(x, &self.tracks)
    }

    fn switching(&self, _t: f64, x: &[f64; VEHICLE_LEN]) -> [f64; VEHICLE_SWITCH_LEN] {
        self.vehicle.switching(x)
    }

    fn starts_fractional_power(&self, j: usize) -> bool {
        self.vehicle.starts_fractional_power(j)
    }
}

#[cfg(test)]
mod tests;
