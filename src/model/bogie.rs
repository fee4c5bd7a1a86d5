//! A bogie: two wheelsets of the paper (eq. 1-4) on a frame with lateral and yaw freedom,
//! joined to a carbody by the secondary suspension. One ODE, the monolithic reference against
//! which co-simulations of two wheelset units and a frame are measured. The carbody is fixed
//! (the frame model's carbody inputs held at zero) unless the `_below` methods are given its
//! motion at the pivot, as [`super::vehicle`] gives each of its two bogies.
//!
//! The frame, its geometry and its equations are those of [`super::frame`] (the model of the
//! `BogieFrame` FMU): each wheelset sees the frame motion `y_f +/- a*psi_f`, `psi_f` (and
//! rates) as the input of its eq. (3), and its reaction, the outputs `frame_force_y` and
//! `frame_moment_z` of [`Wheelset::outputs`], loads the frame at `x = +/-a`.
//! The wheelsets' eq. (3) is reused unchanged from [`Wheelset::derivatives`].

use nalgebra::{DMatrix, SMatrix};

use super::frame::{Frame, FRONT_FORCE_Y, FRONT_MOMENT_Z, REAR_FORCE_Y, REAR_MOMENT_Z};
pub use super::frame::{
    FrameParams, Position, Reaction, E_SECONDARY, FRAME_LEN, PSIDF, PSIF, YDF, YF,
};
use super::wheelset::{self, Gradient, FRAME_PSI, FRAME_PSID, FRAME_Y, FRAME_YD, NOMINALS};
use super::{FrameMotion, InitialState, TrackInput, Wheelset, WheelsetParams};
use crate::integrator::{IntegrationError, Integrator, OdeSystem};

/// The bogie's carbody does not move (the `BogieFrame` FMU takes its motion as inputs; here
/// they stay zero, which is the frame's fixed-carbody model to the bit).
pub const FIXED_CARBODY: FrameMotion = FrameMotion {
    y: 0.0,
    yd: 0.0,
    psi: 0.0,
    psid: 0.0,
};

/// Bogie states: front wheelset (5), rear wheelset (5), frame (5).
pub const BOGIE_LEN: usize = 2 * wheelset::STATE_LEN + FRAME_LEN;
/// Switching functions: the four of each wheelset (the secondary dampers are linear).
pub const BOGIE_SWITCH_LEN: usize = 2 * wheelset::SWITCH_LEN;
/// First index of each body in the bogie state vector.
pub const FRONT: usize = 0;
pub const REAR: usize = wheelset::STATE_LEN;
pub const FRAME: usize = 2 * wheelset::STATE_LEN;
/// The knowns of [`BogieGradient`] after the states: the track alignment (`y`, `yd`) under
/// the front and under the rear wheelset, then the speed (the order of the bogie FMU's
/// inputs).
pub const FRONT_TRACK_Y: usize = BOGIE_LEN;
pub const REAR_TRACK_Y: usize = BOGIE_LEN + 2;
pub const SPEED: usize = BOGIE_LEN + 4;
pub const BOGIE_KNOWNS: usize = BOGIE_LEN + 5;

/// Partial derivatives of one quantity with respect to the bogie states, the track under
/// each wheelset (`[front y, yd]`, `[rear y, yd]`) and `v`.
pub type BogieGradient = [f64; BOGIE_KNOWNS];

/// The rows of one wheelset's outputs in [`BogieJacobian`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WheelsetRows {
    /// The lateral wheel-rail force `Y = 2*Ty`.
    pub lateral_force: BogieGradient,
    pub flange_force: BogieGradient,
    /// The reactions of its primary suspension on the frame.
    pub frame_force_y: BogieGradient,
    pub frame_moment_z: BogieGradient,
}

impl Default for WheelsetRows {
    fn default() -> Self {
        WheelsetRows {
            lateral_force: [0.0; BOGIE_KNOWNS],
            flange_force: [0.0; BOGIE_KNOWNS],
            frame_force_y: [0.0; BOGIE_KNOWNS],
            frame_moment_z: [0.0; BOGIE_KNOWNS],
        }
    }
}

/// The analytical Jacobian of the bogie's right-hand side and of its wheelsets' outputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BogieJacobian {
    pub derivatives: [BogieGradient; BOGIE_LEN],
    pub front: WheelsetRows,
    pub rear: WheelsetRows,
}

/// Mechanical states (the energies left out): the size of the linearisation.
pub const MECHANICAL_LEN: usize = 12;

/// Typical magnitudes of the bogie states (wheelset nominals for both wheelsets and the frame).
pub const BOGIE_NOMINALS: [f64; BOGIE_LEN] = {
    let mut n = [0.0; BOGIE_LEN];
    let mut i = 0;
    while i < wheelset::STATE_LEN {
        n[FRONT + i] = NOMINALS[i];
        n[REAR + i] = NOMINALS[i];
        n[FRAME + i] = NOMINALS[i];
        i += 1;
    }
    n
};

/// The whole bogie at speed `v` (on a straight, perfect track; [`BogieOnTrack`] runs it over
/// a sampled alignment, [`Bogie::derivatives_on_track`] takes the track under each wheelset).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bogie {
    /// The wheelsets at `+a` and at `-a`.
    pub front: WheelsetParams,
    pub rear: WheelsetParams,
    pub frame: FrameParams,
    /// Forward speed [m/s], > 0.
    pub v: f64,
}

impl Position {
    /// Index of the wheelset's first state.
    pub fn offset(self) -> usize {
        match self {
            Position::Front => FRONT,
            Position::Rear => REAR,
        }
    }
}

impl Bogie {
    /// Two equal wheelsets.
    pub fn new(wheelset: WheelsetParams, frame: FrameParams, v: f64) -> Bogie {
        Bogie::with_wheelsets(wheelset, wheelset, frame, v)
    }

    pub fn with_wheelsets(
        front: WheelsetParams,
        rear: WheelsetParams,
        frame: FrameParams,
        v: f64,
    ) -> Bogie {
        Bogie {
            front,
            rear,
            frame,
            v,
        }
    }

    /// The parameters of the wheelset at `at`.
    pub fn wheelset_params(&self, at: Position) -> &WheelsetParams {
        match at {
            Position::Front => &self.front,
            Position::Rear => &self.rear,
        }
    }

    /// Both wheelsets starting from `init`, the frame centred and at rest.
    pub fn initial_state(front: &InitialState, rear: &InitialState) -> [f64; BOGIE_LEN] {
        let mut x = [0.0; BOGIE_LEN];
        x[FRONT..FRONT + wheelset::STATE_LEN].copy_from_slice(&Wheelset::initial_state(front));
        x[REAR..REAR + wheelset::STATE_LEN].copy_from_slice(&Wheelset::initial_state(rear));
        x
    }

    /// The frame motion at a wheelset: `y_f +/- a*psi_f`, `psi_f` and their rates. This is
    /// what a co-simulated frame sends to the wheelset's `frame_*` inputs.
    pub fn frame_motion_at(&self, x: &[f64; BOGIE_LEN], at: Position) -> FrameMotion {
        self.bare_frame().motion_at(&Self::frame_state(x), at)
    }

    /// The frame states of the bogie state.
    fn frame_state(x: &[f64; BOGIE_LEN]) -> [f64; FRAME_LEN] {
        std::array::from_fn(|i| x[FRAME + i])
    }

    /// The frame without reactions: for what does not depend on them (its motion at the
    /// wheelsets, its energy, its Jacobian).
    fn bare_frame(&self) -> Frame {
        self.frame_below(FIXED_CARBODY)
    }

    /// The frame without reactions below a carbody moving as `carbody` at the pivot: for
    /// what depends only on the frame's states and that motion (its secondary forces on the
    /// carbody, its Jacobian).
    pub fn frame_below(&self, carbody: FrameMotion) -> Frame {
        Frame {
            params: self.frame,
            front: Reaction::default(),
            rear: Reaction::default(),
            carbody,
        }
    }

    /// The frame states of the bogie state (`y_f, yd_f, psi_f, psid_f, e_secondary`).
    pub fn frame_states(x: &[f64; BOGIE_LEN]) -> [f64; FRAME_LEN] {
        Self::frame_state(x)
    }

    /// The wheelset model at one position, with the frame motion there as its input.
    pub fn wheelset_at(&self, x: &[f64; BOGIE_LEN], at: Position) -> Wheelset {
        Wheelset::new(
            *self.wheelset_params(at),
            self.frame_motion_at(x, at),
            self.v,
        )
    }

    /// The state of one wheelset.
    pub fn wheelset_state(x: &[f64; BOGIE_LEN], at: Position) -> [f64; wheelset::STATE_LEN] {
        let o = at.offset();
        std::array::from_fn(|i| x[o + i])
    }

    fn reaction(&self, x: &[f64; BOGIE_LEN], at: Position, track: TrackInput) -> Reaction {
        let mut ws = self.wheelset_at(x, at);
        ws.track = track;
        let out = ws.outputs(&Self::wheelset_state(x, at));
        Reaction {
            force_y: out.frame_force_y,
            moment_z: out.frame_moment_z,
        }
    }

    /// Right-hand side of the bogie on a straight, perfect track.
    pub fn derivatives(&self, x: &[f64; BOGIE_LEN]) -> [f64; BOGIE_LEN] {
        self.derivatives_on_track(x, TrackInput::default(), TrackInput::default())
    }

    /// Right-hand side with the track alignment under the front and the rear wheelset.
    pub fn derivatives_on_track(
        &self,
        x: &[f64; BOGIE_LEN],
        track_front: TrackInput,
        track_rear: TrackInput,
    ) -> [f64; BOGIE_LEN] {
        self.derivatives_below(x, track_front, track_rear, FIXED_CARBODY)
    }

    /// Right-hand side on the track under each wheelset, below a carbody that moves as
    /// `carbody` at the pivot (the other end of the secondary suspension).
    pub fn derivatives_below(
        &self,
        x: &[f64; BOGIE_LEN],
        track_front: TrackInput,
        track_rear: TrackInput,
        carbody: FrameMotion,
    ) -> [f64; BOGIE_LEN] {
        let mut dx = [0.0; BOGIE_LEN];
        for (at, track) in [(Position::Front, track_front), (Position::Rear, track_rear)] {
            let mut ws = self.wheelset_at(x, at);
            ws.track = track;
            let d = ws.derivatives(&Self::wheelset_state(x, at));
            dx[at.offset()..at.offset() + wheelset::STATE_LEN].copy_from_slice(&d);
        }
        let f: [f64; FRAME_LEN] = std::array::from_fn(|i| x[FRAME + i]);
        let df = Frame {
            params: self.frame,
            front: self.reaction(x, Position::Front, track_front),
            rear: self.reaction(x, Position::Rear, track_rear),
            carbody,
        }
        .derivatives(&f);
        dx[FRAME..].copy_from_slice(&df);
        dx
    }

    /// Switching functions of both wheelsets' dampers.
    pub fn switching(&self, x: &[f64; BOGIE_LEN]) -> [f64; BOGIE_SWITCH_LEN] {
        let front = self
            .wheelset_at(x, Position::Front)
            .switching(&Self::wheelset_state(x, Position::Front));
        let rear = self
            .wheelset_at(x, Position::Rear)
            .switching(&Self::wheelset_state(x, Position::Rear));
        std::array::from_fn(|i| {
            if i < wheelset::SWITCH_LEN {
                front[i]
            } else {
                rear[i - wheelset::SWITCH_LEN]
            }
        })
    }

    /// [`OdeSystem::starts_fractional_power`] for [`Bogie::switching`]: the front wheelset's
    /// functions, then the rear's.
    pub fn starts_fractional_power(&self, j: usize) -> bool {
        let (at, j) = if j < wheelset::SWITCH_LEN {
            (Position::Front, j)
        } else {
            (Position::Rear, j - wheelset::SWITCH_LEN)
        };
        wheelset::starts_fractional_power(self.wheelset_params(at), j)
    }

    /// Kinetic plus potential energy of the three bodies and all springs [J]. With no creep
    /// (`chi = 0`) this plus the three dissipated energies stays constant.
    pub fn mechanical_energy(&self, x: &[f64; BOGIE_LEN]) -> f64 {
        self.mechanical_energy_below(x, FIXED_CARBODY)
    }

    /// [`Bogie::mechanical_energy`] below a carbody moving as `carbody` at the pivot: the
    /// secondary springs stretched by the relative motion.
    pub fn mechanical_energy_below(&self, x: &[f64; BOGIE_LEN], carbody: FrameMotion) -> f64 {
        let mut energy = self
            .frame_below(carbody)
            .mechanical_energy(&Self::frame_state(x));
        for at in [Position::Front, Position::Rear] {
            let p = self.wheelset_params(at);
            let w = Self::wheelset_state(x, at);
            let s = self.wheelset_at(x, at).strokes(&w);
            // Two springs per direction: 2 * (1/2) k s^2.
            energy += 0.5 * p.m0 * w[wheelset::YD].powi(2)
                + 0.5 * p.i0z * w[wheelset::PSID].powi(2)
                + p.ky * s.lateral.powi(2)
                + p.kx * s.longitudinal.powi(2);
        }
        energy
    }

    /// Analytical Jacobian of [`Bogie::derivatives`] with respect to the bogie states, by the
    /// chain rule through each wheelset's [`Wheelset::jacobian`] (straight track).
    pub fn jacobian(&self, x: &[f64; BOGIE_LEN]) -> SMatrix<f64, BOGIE_LEN, BOGIE_LEN> {
        let full = self.jacobian_on_track(x, TrackInput::default(), TrackInput::default());
        SMatrix::from_fn(|i, k| full.derivatives[i][k])
    }

    /// The analytical Jacobian of the right-hand side and of each wheelset's outputs with
    /// respect to the bogie states and the inputs `v` and the track under each wheelset
    /// ([`BogieGradient`]), by the chain rule through each wheelset's [`Wheelset::jacobian`].
    pub fn jacobian_on_track(
        &self,
        x: &[f64; BOGIE_LEN],
        track_front: TrackInput,
        track_rear: TrackInput,
    ) -> BogieJacobian {
        self.jacobian_below(x, track_front, track_rear, FIXED_CARBODY)
    }

    /// [`Bogie::jacobian_on_track`] below a carbody moving as `carbody` at the pivot. The
    /// columns of that motion are the frame's (`Frame::jacobian` of
    /// [`Bogie::frame_below`]): the wheelsets do not see it.
    pub fn jacobian_below(
        &self,
        x: &[f64; BOGIE_LEN],
        track_front: TrackInput,
        track_rear: TrackInput,
        carbody: FrameMotion,
    ) -> BogieJacobian {
        let a = self.frame.semi_wheelbase;
        let mut jac = BogieJacobian {
            derivatives: [[0.0; BOGIE_KNOWNS]; BOGIE_LEN],
            front: WheelsetRows::default(),
            rear: WheelsetRows::default(),
        };
        // The frame's own rows (by its states), and by its inputs the reactions, which the
        // chain rule below takes through the wheelsets.
        let frame = self
            .frame_below(carbody)
            .jacobian(&Self::frame_state(x))
            .derivatives;
        for (i, row) in frame.iter().enumerate() {
            jac.derivatives[FRAME + i][FRAME..FRAME + FRAME_LEN].copy_from_slice(&row[..FRAME_LEN]);
        }
        for (at, track) in [(Position::Front, track_front), (Position::Rear, track_rear)] {
            let arm = at.sign() * a;
            let o = at.offset();
            let mut ws = self.wheelset_at(x, at);
            ws.track = track;
            let wj = ws.jacobian(&Self::wheelset_state(x, at));
            let track_column = match at {
                Position::Front => FRONT_TRACK_Y,
                Position::Rear => REAR_TRACK_Y,
            };
            // A wheelset gradient over [own states, frame inputs, v, track] as a bogie row.
            let bogie_row = |g: &Gradient| -> BogieGradient {
                let mut row = [0.0; BOGIE_KNOWNS];
                row[o..o + wheelset::STATE_LEN].copy_from_slice(&g[..wheelset::STATE_LEN]);
                // frame_y = y_f + arm*psi_f, frame_yd = yd_f + arm*psid_f.
                row[FRAME + YF] += g[FRAME_Y];
                row[FRAME + YDF] += g[FRAME_YD];
                row[FRAME + PSIF] += arm * g[FRAME_Y] + g[FRAME_PSI];
                row[FRAME + PSIDF] += arm * g[FRAME_YD] + g[FRAME_PSID];
                row[SPEED] += g[wheelset::SPEED];
                row[track_column] += g[wheelset::TRACK_Y];
                row[track_column + 1] += g[wheelset::TRACK_YD];
                row
            };
            for (i, g) in wj.derivatives.iter().enumerate() {
                let row = bogie_row(g);
                for (k, value) in row.iter().enumerate() {
                    jac.derivatives[o + i][k] += value;
                }
            }
            let force = bogie_row(&wj.frame_force_y);
            let moment = bogie_row(&wj.frame_moment_z);
            let (force_input, moment_input) = match at {
                Position::Front => (FRONT_FORCE_Y, FRONT_MOMENT_Z),
                Position::Rear => (REAR_FORCE_Y, REAR_MOMENT_Z),
            };
            for (i, row) in frame.iter().enumerate() {
                for k in 0..BOGIE_KNOWNS {
                    jac.derivatives[FRAME + i][k] +=
                        row[force_input] * force[k] + row[moment_input] * moment[k];
                }
            }
            let rows = WheelsetRows {
                lateral_force: bogie_row(&wj.lateral_force()),
                flange_force: bogie_row(&wj.flange_force),
                frame_force_y: force,
                frame_moment_z: moment,
            };
            match at {
                Position::Front => jac.front = rows,
                Position::Rear => jac.rear = rows,
            }
        }
        jac
    }

    /// State matrix of the bogie linearised about the centred position, over the twelve
    /// mechanical states `[front y, yd, psi, psid, rear y, yd, psi, psid, y_f, yd_f, psi_f,
    /// psid_f]`. The dampers enter with their slope at rest, as in [`super::linear`].
    pub fn state_matrix(&self) -> SMatrix<f64, MECHANICAL_LEN, MECHANICAL_LEN> {
        let full = self.jacobian(&[0.0; BOGIE_LEN]);
        let mechanical = mechanical_indices();
        SMatrix::from_fn(|i, j| full[(mechanical[i], mechanical[j])])
    }

    /// Largest real part of the eigenvalues of [`Bogie::state_matrix`] [1/s].
    pub fn spectral_abscissa(&self) -> f64 {
        let a = self.state_matrix();
        super::linear::largest_real_part(DMatrix::from_column_slice(
            MECHANICAL_LEN,
            MECHANICAL_LEN,
            a.as_slice(),
        ))
    }

    /// Integrates from `x` at tolerance `rel_tol` and calls `sample(t, x)` every `dt` from 0
    /// to `t_end` (both included), on a straight and perfect track. The integrator steps
    /// across the samples, as the FMU steps across communication points.
    pub fn simulate(
        &self,
        x0: [f64; BOGIE_LEN],
        t_end: f64,
        dt: f64,
        rel_tol: f64,
        sample: impl FnMut(f64, &[f64; BOGIE_LEN]),
    ) -> Result<[f64; BOGIE_LEN], IntegrationError> {
        simulate(self, x0, t_end, dt, rel_tol, t_end, sample)
    }
}

/// The bogie running over a sampled track alignment: the front wheelset meets the track at
/// time `t`, the rear one `2a/v` later.
#[derive(Clone, Copy, Debug)]
pub struct BogieOnTrack<'a> {
    pub bogie: Bogie,
    pub track: &'a SampledTrack,
}

impl BogieOnTrack<'_> {
    /// How long after the front wheelset the rear one passes a point of the track [s].
    pub fn delay(&self) -> f64 {
        2.0 * self.bogie.frame.semi_wheelbase / self.bogie.v
    }

    pub fn simulate(
        &self,
        x0: [f64; BOGIE_LEN],
        t_end: f64,
        dt: f64,
        rel_tol: f64,
        sample: impl FnMut(f64, &[f64; BOGIE_LEN]),
    ) -> Result<[f64; BOGIE_LEN], IntegrationError> {
        // The interpolated track has a kink at each of its samples: no step crosses a sample
        // (those of the track are the output's in every use, as in the FMU's input ramps).
        // Without samples the track is straight, and the steps go across as the FMU's do.
        let horizon = if self.track.time.is_empty() {
            t_end
        } else {
            0.0
        };
        simulate(self, x0, t_end, dt, rel_tol, horizon, sample)
    }
}

impl OdeSystem<BOGIE_LEN, BOGIE_SWITCH_LEN> for BogieOnTrack<'_> {
    fn derivatives(&self, t: f64, x: &[f64; BOGIE_LEN]) -> [f64; BOGIE_LEN] {
        self.bogie
            .derivatives_on_track(x, self.track.at(t), self.track.at(t - self.delay()))
    }

    fn switching(&self, _t: f64, x: &[f64; BOGIE_LEN]) -> [f64; BOGIE_SWITCH_LEN] {
        self.bogie.switching(x)
    }

    fn starts_fractional_power(&self, j: usize) -> bool {
        self.bogie.starts_fractional_power(j)
    }
}

/// A track alignment sampled in time at the front wheelset (`time, track_y, track_yd`, as
/// `scripts/track_irregularity.py` writes it), linearly interpolated, zero before the first
/// sample and held after the last.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SampledTrack {
    pub time: Vec<f64>,
    pub y: Vec<f64>,
    pub yd: Vec<f64>,
}

impl SampledTrack {
    pub fn at(&self, t: f64) -> TrackInput {
        let n = self.time.len();
        if n == 0 || t < self.time[0] {
            return TrackInput::default();
        }
        let k = self.time.partition_point(|&s| s <= t);
        if k >= n {
            return TrackInput {
                y: self.y[n - 1],
                yd: self.yd[n - 1],
            };
        }
        let (t0, t1) = (self.time[k - 1], self.time[k]);
        let w = (t - t0) / (t1 - t0);
        TrackInput {
            y: self.y[k - 1] + w * (self.y[k] - self.y[k - 1]),
            yd: self.yd[k - 1] + w * (self.yd[k] - self.yd[k - 1]),
        }
    }
}

/// Integrates `system` from `x0` at tolerance `rel_tol`, sampling every `dt` up to `t_end`,
/// with steps that may go past a sample up to `horizon` (0: every sample ends a step).
fn simulate<S: OdeSystem<BOGIE_LEN, BOGIE_SWITCH_LEN>>(
    system: &S,
    x0: [f64; BOGIE_LEN],
    t_end: f64,
    dt: f64,
    rel_tol: f64,
    horizon: f64,
    sample: impl FnMut(f64, &[f64; BOGIE_LEN]),
) -> Result<[f64; BOGIE_LEN], IntegrationError> {
    simulate_scaled(
        system,
        &BOGIE_NOMINALS,
        x0,
        t_end,
        dt,
        rel_tol,
        horizon,
        sample,
    )
}

/// [`simulate`] for any system of `N` states with nominals `nominals` (the vehicle's too).
#[allow(clippy::too_many_arguments)]
pub(crate) fn simulate_scaled<const N: usize, const M: usize, S: OdeSystem<N, M>>(
    system: &S,
    nominals: &[f64; N],
    x0: [f64; N],
    t_end: f64,
    dt: f64,
    rel_tol: f64,
    horizon: f64,
    mut sample: impl FnMut(f64, &[f64; N]),
) -> Result<[f64; N], IntegrationError> {
    // The FMU's integrator: the pair for the tolerance, steps across the samples.
    let mut solver = Integrator::scaled(rel_tol, nominals);
    let mut x = x0;
    let mut t = 0.0;
    sample(t, &x);
    let steps = (t_end / dt).round() as u64;
    for k in 1..=steps {
        let t_next = k as f64 * dt;
        solver.advance(system, &mut t, &mut x, t_next, horizon)?;
        sample(t, &x);
    }
    Ok(x)
}

/// Positions of the twelve mechanical states in the bogie state vector.
fn mechanical_indices() -> [usize; MECHANICAL_LEN] {
    let mut idx = [0; MECHANICAL_LEN];
    let mut n = 0;
    for body in [FRONT, REAR, FRAME] {
        for i in 0..4 {
            idx[n] = body + i;
            n += 1;
        }
    }
    idx
}

/// Linear critical speed of the bogie: the lowest speed at which an eigenvalue of the
/// linearisation crosses into the right half-plane (same scan and bisection as the single
/// wheelset's [`super::linear::critical_speed`]); infinite if stable up to the scan's top,
/// NaN if the eigenvalues cannot be computed.
pub fn critical_speed(wheelset: &WheelsetParams, frame: &FrameParams) -> f64 {
    super::linear::first_unstable_speed(|v| Bogie::new(*wheelset, *frame, v).spectral_abscissa())
}

impl OdeSystem<BOGIE_LEN, BOGIE_SWITCH_LEN> for Bogie {
    fn derivatives(&self, _t: f64, x: &[f64; BOGIE_LEN]) -> [f64; BOGIE_LEN] {
        Bogie::derivatives(self, x)
    }

    fn switching(&self, _t: f64, x: &[f64; BOGIE_LEN]) -> [f64; BOGIE_SWITCH_LEN] {
        Bogie::switching(self, x)
    }

    fn starts_fractional_power(&self, j: usize) -> bool {
        Bogie::starts_fractional_power(self, j)
    }
}

#[cfg(test)]
/// A frame so heavy and so stiffly held that it does not move: each wheelset of the
/// bogie must then follow the paper's wheelset on a fixed frame, integrated alone.
pub fn immovable_frame() -> FrameParams {
    FrameParams {
        mass: 1e14,
        yaw_inertia: 1e14,
        ky2: 1e14,
        kx2: 1e14,
        // Damped too, or its own (undamped) modes would sit on the imaginary axis.
        cy2: 1e14,
        cx2: 1e14,
        ..FrameParams::default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::linear;
    use crate::model::DamperLaw;

    const TIGHT: f64 = 1e-10;

    fn start(front_y0: f64, rear_y0: f64) -> [f64; BOGIE_LEN] {
        let front = InitialState {
            y0: front_y0,
            ..InitialState::default()
        };
        let rear = InitialState {
            y0: rear_y0,
            psi0: 1e-4,
            ..InitialState::default()
        };
        Bogie::initial_state(&front, &rear)
    }

    #[test]
    fn immovable_frame_gives_the_fixed_frame_wheelset() {
        let params = WheelsetParams::default();
        let bogie = Bogie::new(params, immovable_frame(), 83.33);
        let x0 = start(0.005, -0.003);
        let mut front = vec![];
        let mut rear = vec![];
        bogie
            .simulate(x0, 3.0, 0.01, TIGHT, |_, x| {
                front.push(x[FRONT]);
                rear.push(x[REAR]);
            })
            .unwrap();
        for (at, got) in [(Position::Front, &front), (Position::Rear, &rear)] {
            let alone = Wheelset::new(params, FrameMotion::default(), 83.33);
            let mut solver = crate::integrator::Dopri5::scaled(TIGHT, &NOMINALS);
            let mut x = Bogie::wheelset_state(&x0, at);
            let mut t = 0.0;
            let mut worst: f64 = 0.0;
            for (k, y) in got.iter().enumerate().skip(1) {
                solver
                    .integrate(&alone, &mut t, &mut x, k as f64 * 0.01)
                    .unwrap();
                worst = worst.max((y - x[wheelset::Y]).abs());
            }
            assert!(
                worst < 1e-8,
                "{at:?}: {worst} m from the fixed-frame wheelset"
            );
        }
        // The linearisation too: the bogie's critical speed is the single wheelset's.
        let linear_params = params.with_dampers(DamperLaw::linear(1e4));
        let alone = linear::critical_speed(&linear_params);
        let together = critical_speed(&linear_params, &immovable_frame());
        assert!(
            (together - alone).abs() < 1e-6 * alone,
            "{together} vs {alone}"
        );
    }

    /// Without creep (chi = 0) nothing feeds energy in: the kinetic and spring energies of
    /// the three bodies plus what the primary and secondary dampers dissipated stay constant.
    /// A wrong sign in any coupling term (frame motion at +/-a, reaction, moment a*F)
    /// breaks this balance.
    #[test]
    fn energy_is_conserved_without_creep() {
        let params = WheelsetParams {
            chi: 0.0,
            ..WheelsetParams::default()
        };
        let frame = FrameParams {
            cx2: 5e3,
            ..FrameParams::default()
        };
        let bogie = Bogie::new(params, frame, 83.33);
        let mut x0 = start(0.005, -0.002);
        x0[FRAME + YDF] = 0.05;
        x0[FRAME + PSIF] = 0.002;
        let energy_in = bogie.mechanical_energy(&x0);
        let mut worst: f64 = 0.0;
        let mut dissipated = 0.0;
        bogie
            .simulate(x0, 2.0, 0.01, TIGHT, |_, x| {
                dissipated = x[FRONT + wheelset::E_DISS]
                    + x[REAR + wheelset::E_DISS]
                    + x[FRAME + E_SECONDARY];
                let balance = bogie.mechanical_energy(x) + dissipated - energy_in;
                worst = worst.max(balance.abs());
            })
            .unwrap();
        assert!(dissipated > 0.1 * energy_in, "the dampers did work");
        assert!(worst < 1e-7 * energy_in, "{worst} J of {energy_in} J");
    }

    #[test]
    fn mirrored_start_gives_the_mirrored_motion() {
        let bogie = Bogie::new(WheelsetParams::default(), FrameParams::default(), 83.33);
        let x0 = start(0.005, -0.002);
        let mirrored: [f64; BOGIE_LEN] = std::array::from_fn(|i| {
            let energy = i == FRONT + 4 || i == REAR + 4 || i == FRAME + 4;
            if energy {
                x0[i]
            } else {
                -x0[i]
            }
        });
        let a = bogie.simulate(x0, 1.0, 1.0, TIGHT, |_, _| {}).unwrap();
        let b = bogie
            .simulate(mirrored, 1.0, 1.0, TIGHT, |_, _| {})
            .unwrap();
        for i in 0..BOGIE_LEN {
            let energy = i == FRONT + 4 || i == REAR + 4 || i == FRAME + 4;
            let expected = if energy { a[i] } else { -a[i] };
            assert!(
                (b[i] - expected).abs() <= 1e-9 * (1.0 + a[i].abs()),
                "state {i}"
            );
        }
    }

    #[test]
    fn jacobian_matches_finite_differences() {
        let frame = FrameParams {
            cx2: 5e3,
            ..FrameParams::default()
        };
        let bogie = Bogie::new(WheelsetParams::default(), frame, 70.0);
        // Every damper on a stroke away from its centre, away from the kinks of eq. (4).
        let x = [
            0.003, 0.04, 0.001, 0.03, 1.0, -0.002, -0.03, -0.0015, -0.02, 2.0, 0.0005, 0.01,
            -0.0002, 0.004, 0.5,
        ];
        let jac = bogie.jacobian(&x);
        for k in 0..BOGIE_LEN {
            let h = 1e-6 * BOGIE_NOMINALS[k];
            let mut plus = x;
            let mut minus = x;
            plus[k] += h;
            minus[k] -= h;
            let (fp, fm) = (bogie.derivatives(&plus), bogie.derivatives(&minus));
            for i in 0..BOGIE_LEN {
                let fd = (fp[i] - fm[i]) / (2.0 * h);
                let scale = jac.column(k).amax().max(1e-6);
                assert!(
                    (jac[(i, k)] - fd).abs() <= 1e-5 * scale,
                    "d f{i}/d x{k}: {} vs {fd}",
                    jac[(i, k)]
                );
            }
        }
    }

    /// The columns of the speed and of each wheelset's track, with different wheelsets
    /// (saturated creep and a flange in contact at the front), against central differences.
    #[test]
    fn jacobian_in_the_inputs_matches_finite_differences() {
        let mut front = WheelsetParams::default();
        front.contact.creep_law = crate::model::CreepLaw::Saturated;
        front.contact.flange_stiffness = 1.823e7;
        front.contact.flange_clearance = 1e-3;
        let rear = WheelsetParams {
            chi: 250.0,
            ..WheelsetParams::default()
        };
        let bogie = Bogie::with_wheelsets(front, rear, FrameParams::default(), 70.0);
        let x = [
            0.003, 0.04, 0.001, 0.03, 1.0, -0.002, -0.03, -0.0015, -0.02, 2.0, 0.0005, 0.01,
            -0.0002, 0.004, 0.5,
        ];
        let tracks = [0.0004, -0.02, -0.0003, 0.01];
        let f = |v: f64, t: [f64; 4]| {
            let b = Bogie { v, ..bogie };
            let (tf, tr) = (
                TrackInput { y: t[0], yd: t[1] },
                TrackInput { y: t[2], yd: t[3] },
            );
            let mut out = b.derivatives_on_track(&x, tf, tr).to_vec();
            for (at, track) in [(Position::Front, tf), (Position::Rear, tr)] {
                let mut ws = b.wheelset_at(&x, at);
                ws.track = track;
                let o = ws.outputs(&Bogie::wheelset_state(&x, at));
                out.extend([
                    o.lateral_force,
                    o.flange_force,
                    o.frame_force_y,
                    o.frame_moment_z,
                ]);
            }
            out
        };
        let jac = bogie.jacobian_on_track(
            &x,
            TrackInput {
                y: tracks[0],
                yd: tracks[1],
            },
            TrackInput {
                y: tracks[2],
                yd: tracks[3],
            },
        );
        let rows: Vec<&BogieGradient> = jac
            .derivatives
            .iter()
            .chain([&jac.front, &jac.rear].into_iter().flat_map(|r| {
                [
                    &r.lateral_force,
                    &r.flange_force,
                    &r.frame_force_y,
                    &r.frame_moment_z,
                ]
            }))
            .collect();
        for k in BOGIE_LEN..BOGIE_KNOWNS {
            let (mut vp, mut vm, mut tp, mut tm) = (70.0, 70.0, tracks, tracks);
            let h = if k == SPEED { 1e-5 } else { 1e-8 };
            if k == SPEED {
                vp += h;
                vm -= h;
            } else {
                tp[k - FRONT_TRACK_Y] += h;
                tm[k - FRONT_TRACK_Y] -= h;
            }
            let (up, down) = (f(vp, tp), f(vm, tm));
            for (i, row) in rows.iter().enumerate() {
                let fd = (up[i] - down[i]) / (2.0 * h);
                let scale = fd.abs().max(row[k].abs()).max(1e-6);
                assert!(
                    (row[k] - fd).abs() <= 1e-5 * scale,
                    "row {i}, known {k}: {} vs {fd}",
                    row[k]
                );
            }
        }
    }

    #[test]
    fn sampled_track_interpolates_linearly_and_is_zero_before_its_start() {
        let track = SampledTrack {
            time: vec![0.0, 1.0, 3.0],
            y: vec![0.0, 2e-3, -2e-3],
            yd: vec![1.0, 2.0, 3.0],
        };
        assert_eq!(track.at(-0.1), TrackInput::default());
        assert_eq!(track.at(0.5), TrackInput { y: 1e-3, yd: 1.5 });
        assert_eq!(track.at(2.0), TrackInput { y: 0.0, yd: 2.5 });
        assert_eq!(track.at(9.0), TrackInput { y: -2e-3, yd: 3.0 });
    }

    /// With linear dampers the bogie is a linear ODE: the envelope of its motion grows or
    /// decays at the rate of the rightmost eigenvalue of the state matrix. The simulated
    /// rate, from the peaks of the front wheelset's displacement, must match it on both
    /// sides of the critical speed.
    #[test]
    fn linear_critical_speed_matches_the_simulated_growth() {
        let params = WheelsetParams::default().with_dampers(DamperLaw::linear(1e4));
        let frame = FrameParams::default();
        let v_crit = critical_speed(&params, &frame);
        assert!(v_crit.is_finite() && v_crit > 10.0, "{v_crit}");
        for factor in [0.9, 1.1] {
            let bogie = Bogie::new(params, frame, factor * v_crit);
            let sigma = bogie.spectral_abscissa();
            assert_eq!(sigma > 0.0, factor > 1.0);
            let mut samples = vec![];
            bogie
                .simulate(start(1e-4, 0.0), 12.0, 2e-4, TIGHT, |t, x| {
                    samples.push((t, x[FRONT]))
                })
                .unwrap();
            // The last six seconds: the faster modes have died out by then.
            let late: Vec<_> = samples.into_iter().filter(|(t, _)| *t > 6.0).collect();
            let p = crate::model::peaks(&late);
            let (first, last) = (p[1], p[p.len() - 2]);
            let measured = (last.1 / first.1).ln() / (last.0 - first.0);
            assert!(
                (measured - sigma).abs() < 0.03 * sigma.abs() + 2e-3,
                "v = {}: simulated growth {measured} 1/s, eigenvalue {sigma} 1/s",
                factor * v_crit
            );
        }
    }
}
