//! Equations of motion (3) of the wheelset joined to the bogie frame by springs and dampers.

use super::contact::{flange_force, flange_stiffness, saturated_creep, saturation};
use super::creep::{creep_forces, CreepForces};
use super::{unit, CreepLaw, FrameMotion, InitialState, TrackInput, WheelsetParams};
use crate::integrator::OdeSystem;

/// State vector: `[y, yd, psi, psid, e_diss]`. The dissipated energy is integrated with the
/// motion so that it has the same accuracy.
pub const STATE_LEN: usize = 5;
/// Switching functions: stroke and stroke rate of the lateral and of the longitudinal damper,
/// the flange clearance and the creep saturation.
pub const SWITCH_LEN: usize = 6;

pub const Y: usize = 0;
pub const YD: usize = 1;
pub const PSI: usize = 2;
pub const PSID: usize = 3;
pub const E_DISS: usize = 4;

/// Typical magnitudes of the states: absolute tolerances are the relative tolerance times
/// these (1 mm, 1 cm/s, 1 mrad, 10 mrad/s, 1 J).
pub const NOMINALS: [f64; STATE_LEN] = [1e-3, 1e-2, 1e-3, 1e-2, 1.0];

/// The wheelset at speed `v`, with the bogie frame moving as `frame` and the track aligned as
/// `track` (inputs held constant over an integration interval).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wheelset {
    pub params: WheelsetParams,
    pub frame: FrameMotion,
    /// Forward speed [m/s], > 0.
    pub v: f64,
    /// Lateral alignment of the track (zero: the paper's perfect track).
    pub track: TrackInput,
}

/// Strokes of one lateral and one longitudinal damper relative to the frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Strokes {
    pub lateral: f64,
    pub lateral_rate: f64,
    /// `b*(psi - frame_psi)`: the longitudinal dampers sit at lateral arm `b`.
    pub longitudinal: f64,
    pub longitudinal_rate: f64,
}

/// Everything a master reads besides the states.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outputs {
    /// Creep forces on one wheel, eq. (1).
    pub creep: CreepForces,
    /// Total lateral wheel-rail force of the wheelset, `2*Ty` [N].
    pub lateral_force: f64,
    /// Force of one longitudinal damper `Fx` [N], eq. (4).
    pub fx: f64,
    /// Force of one lateral damper `Fy` [N], eq. (4).
    pub fy: f64,
    /// Lateral force the suspension (both sides) exerts on the frame [N].
    pub frame_force_y: f64,
    /// Yaw moment the suspension exerts on the frame [N m].
    pub frame_moment_z: f64,
    /// Lateral force of the flange on the wheelset [N] (0 without flange contact).
    pub flange_force: f64,
}

impl Wheelset {
    pub fn new(params: WheelsetParams, frame: FrameMotion, v: f64) -> Self {
        Wheelset {
            params,
            frame,
            v,
            track: TrackInput::default(),
        }
    }

    /// State vector at the start of a run.
    pub fn initial_state(init: &InitialState) -> [f64; STATE_LEN] {
        [init.y0, init.yd0, init.psi0, init.psid0, 0.0]
    }

    pub fn strokes(&self, x: &[f64; STATE_LEN]) -> Strokes {
        let b = self.params.b;
        Strokes {
            lateral: x[Y] - self.frame.y,
            lateral_rate: x[YD] - self.frame.yd,
            longitudinal: b * (x[PSI] - self.frame.psi),
            longitudinal_rate: b * (x[PSID] - self.frame.psid),
        }
    }

    /// Eq. (1) with the wheelset's position relative to the rails: on an irregular track the
    /// rolling-radius difference of the conicity term is `lambda*(y - track_y)`. The lateral
    /// creepage `yd/v - psi` is unchanged: relative to the rail it is
    /// `(yd - track_yd)/v - (psi - psi_rail)`, and the rail's yaw `psi_rail = track_yd/v`
    /// (the slope of the alignment along the track) cancels its lateral velocity. So
    /// `track_yd` does not enter the creep forces (it is an input for the masters' sake:
    /// the alignment generator provides the pair, and a master may interpolate with it).
    pub fn creep(&self, x: &[f64; STATE_LEN]) -> CreepForces {
        let p = &self.params;
        match p.contact.creep_law {
            CreepLaw::Linear => creep_forces(
                p.chi,
                p.q,
                p.lambda,
                p.r,
                p.e,
                self.v,
                x[Y] - self.track.y,
                x[YD],
                x[PSI],
                x[PSID],
            ),
            CreepLaw::Saturated => {
                let [tx, ty] = saturated_creep(p.chi, p.q, p.contact.mu, self.creepages(x));
                CreepForces { tx, ty }
            }
        }
    }

    /// The creepages `(xi_x, xi_y)` of eq. (1), relative to the rails.
    pub fn creepages(&self, x: &[f64; STATE_LEN]) -> [f64; 2] {
        let p = &self.params;
        [
            (p.lambda / p.r) * (x[Y] - self.track.y) + (p.e / self.v) * x[PSID],
            x[YD] / self.v - x[PSI],
        ]
    }

    /// `u` of the saturated law: the linear creep force over the friction limit `mu*Q/2`.
    fn saturation_ratio(&self, x: &[f64; STATE_LEN]) -> f64 {
        let p = &self.params;
        let [xx, xy] = self.creepages(x);
        p.chi * p.q * xx.hypot(xy) / (p.contact.mu * p.q / 2.0)
    }

    /// The flange force on the wheelset [N].
    pub fn flange(&self, x: &[f64; STATE_LEN]) -> f64 {
        let c = &self.params.contact;
        flange_force(c.flange_stiffness, c.flange_clearance, x[Y] - self.track.y)
    }

    pub fn outputs(&self, x: &[f64; STATE_LEN]) -> Outputs {
        let p = &self.params;
        let s = self.strokes(x);
        let creep = self.creep(x);
        let fy = p.damper_y.force(s.lateral, s.lateral_rate);
        let fx = p.damper_x.force(s.longitudinal, s.longitudinal_rate);
        Outputs {
            creep,
            lateral_force: 2.0 * creep.ty,
            fx,
            fy,
            // Two springs and two dampers per direction; the frame feels the reaction of
            // what they exert on the wheelset.
            frame_force_y: 2.0 * p.ky * s.lateral + 2.0 * fy,
            frame_moment_z: 2.0 * p.b * (p.kx * s.longitudinal + fx),
            flange_force: self.flange(x),
        }
    }

    /// Right-hand side of eq. (3), written with the creep forces of eq. (1) and with springs
    /// and dampers acting on the motion relative to the frame.
    pub fn derivatives(&self, x: &[f64; STATE_LEN]) -> [f64; STATE_LEN] {
        let p = &self.params;
        let s = self.strokes(x);
        let creep = self.creep(x);
        let fy = p.damper_y.force(s.lateral, s.lateral_rate);
        let fx = p.damper_x.force(s.longitudinal, s.longitudinal_rate);
        // m0*ydd = -2*Ty - 2*ky*(y - frame_y) - 2*Fy (+ the flange force, which is 0
        // without flange contact)
        let lateral = 2.0 * creep.ty + 2.0 * p.ky * s.lateral + 2.0 * fy;
        // (Without a flange, the paper's expression as it was: the same bits.)
        let ydd = if p.contact.flange_stiffness == 0.0 {
            -lateral / p.m0
        } else {
            (self.flange(x) - lateral) / p.m0
        };
        // I0z*psidd = -2*e*Tx - 2*b*(kx*b*(psi - frame_psi) + Fx)
        let psidd = -(2.0 * p.e * creep.tx + 2.0 * p.b * (p.kx * s.longitudinal + fx)) / p.i0z;
        let dissipation = 2.0 * (fy * s.lateral_rate + fx * s.longitudinal_rate);
        [x[YD], ydd, x[PSID], psidd, dissipation]
    }

    /// Where eq. (4) stops being smooth: zero stroke and zero stroke rate of a damper that
    /// has a nonlinear term. Dampers without one report a constant, which never switches.
    pub fn switching(&self, x: &[f64; STATE_LEN]) -> [f64; SWITCH_LEN] {
        let s = self.strokes(x);
        let smooth_y = self.params.damper_y.a == 0.0;
        let smooth_x = self.params.damper_x.a == 0.0;
        // A constant 1 where nothing switches (computed only where something can).
        let pick = |smooth: bool, value: &dyn Fn() -> f64| if smooth { 1.0 } else { value() };
        let c = &self.params.contact;
        [
            pick(smooth_y, &|| s.lateral),
            pick(smooth_y, &|| s.lateral_rate),
            pick(smooth_x, &|| s.longitudinal),
            pick(smooth_x, &|| s.longitudinal_rate),
            // The flange's kink: |y_r| = delta.
            pick(c.flange_stiffness == 0.0, &|| {
                (x[Y] - self.track.y).abs() - c.flange_clearance
            }),
            // The end of the cubic: u = 3.
            pick(c.creep_law == CreepLaw::Linear, &|| {
                self.saturation_ratio(x) - 3.0
            }),
        ]
    }
}

/// Number of inputs, in the order of the variable table.
pub const INPUT_LEN: usize = 7;
/// What the Jacobian is taken with respect to: the five states, then the seven inputs.
pub const KNOWNS: usize = STATE_LEN + INPUT_LEN;
/// Column of each input in a [`Gradient`].
pub const FRAME_Y: usize = STATE_LEN;
pub const FRAME_YD: usize = STATE_LEN + 1;
pub const FRAME_PSI: usize = STATE_LEN + 2;
pub const FRAME_PSID: usize = STATE_LEN + 3;
pub const SPEED: usize = STATE_LEN + 4;
pub const TRACK_Y: usize = STATE_LEN + 5;
pub const TRACK_YD: usize = STATE_LEN + 6;

/// Partial derivatives of one quantity with respect to `[y, yd, psi, psid, e_diss,
/// frame_y, frame_yd, frame_psi, frame_psid, v, track_y, track_yd]`.
pub type Gradient = [f64; KNOWNS];

/// The analytical Jacobian of the right-hand side and of the outputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Jacobian {
    pub derivatives: [Gradient; STATE_LEN],
    pub tx: Gradient,
    pub ty: Gradient,
    pub fx: Gradient,
    pub fy: Gradient,
    pub frame_force_y: Gradient,
    pub frame_moment_z: Gradient,
    pub flange_force: Gradient,
}

impl Jacobian {
    /// The row of the lateral wheel-rail force of the wheelset, Y = 2*Ty.
    pub fn lateral_force(&self) -> Gradient {
        self.ty.map(|g| 2.0 * g)
    }
}

/// `sum of c * g` over `terms`, each entry summed in the order of the terms from -0.0 (as
/// `Iterator::sum`). A plain loop: `array::from_fn` over an iterator stayed a call per
/// entry, and this is most of the Jacobian's cost.
fn combine(terms: &[(f64, &Gradient)]) -> Gradient {
    let mut sum = [-0.0; KNOWNS];
    for (c, g) in terms {
        for (s, g) in sum.iter_mut().zip(g.iter()) {
            *s += c * g;
        }
    }
    sum
}

impl Wheelset {
    /// Jacobian of eq. (3) and of the outputs by the chain rule through eq. (1) and eq. (4).
    pub fn jacobian(&self, x: &[f64; STATE_LEN]) -> Jacobian {
        let p = &self.params;
        let s = self.strokes(x);
        let chi_q = p.chi * p.q;
        let v = self.v;
        // Strokes and rates as functions of the knowns.
        let d_sy = combine(&[(1.0, &unit(Y)), (-1.0, &unit(FRAME_Y))]);
        let d_syd = combine(&[(1.0, &unit(YD)), (-1.0, &unit(FRAME_YD))]);
        let d_sx = combine(&[(p.b, &unit(PSI)), (-p.b, &unit(FRAME_PSI))]);
        let d_sxd = combine(&[(p.b, &unit(PSID)), (-p.b, &unit(FRAME_PSID))]);
        let (fy_s, fy_sd) = p.damper_y.partials(s.lateral, s.lateral_rate);
        let (fx_s, fx_sd) = p.damper_x.partials(s.longitudinal, s.longitudinal_rate);
        let fy = combine(&[(fy_s, &d_sy), (fy_sd, &d_syd)]);
        let fx = combine(&[(fx_s, &d_sx), (fx_sd, &d_sxd)]);
        // Eq. (1).
        let ty = combine(&[
            (chi_q / v, &unit(YD)),
            (-chi_q, &unit(PSI)),
            (-chi_q * x[YD] / (v * v), &unit(SPEED)),
        ]);
        let tx = combine(&[
            (chi_q * p.lambda / p.r, &unit(Y)),
            (-chi_q * p.lambda / p.r, &unit(TRACK_Y)),
            (chi_q * p.e / v, &unit(PSID)),
            (-chi_q * p.e * x[PSID] / (v * v), &unit(SPEED)),
        ]);
        let (tx, ty) = self.saturated_gradients(x, tx, ty);
        let frame_force_y = combine(&[(2.0 * p.ky, &d_sy), (2.0, &fy)]);
        let frame_moment_z = combine(&[(2.0 * p.b * p.kx, &d_sx), (2.0 * p.b, &fx)]);
        let k_flange = flange_stiffness(
            p.contact.flange_stiffness,
            p.contact.flange_clearance,
            x[Y] - self.track.y,
        );
        let flange = combine(&[(k_flange, &unit(Y)), (-k_flange, &unit(TRACK_Y))]);
        let ydd = combine(&[
            (-2.0 / p.m0, &ty),
            (-1.0 / p.m0, &frame_force_y),
            (1.0 / p.m0, &flange),
        ]);
        let psidd = combine(&[(-2.0 * p.e / p.i0z, &tx), (-1.0 / p.i0z, &frame_moment_z)]);
        // d/dt E = 2 (Fy * syd + Fx * sxd).
        let (f_y, f_x) = (
            p.damper_y.force(s.lateral, s.lateral_rate),
            p.damper_x.force(s.longitudinal, s.longitudinal_rate),
        );
        let power = combine(&[
            (2.0 * s.lateral_rate, &fy),
            (2.0 * f_y, &d_syd),
            (2.0 * s.longitudinal_rate, &fx),
            (2.0 * f_x, &d_sxd),
        ]);
        Jacobian {
            derivatives: [unit(YD), ydd, unit(PSID), psidd, power],
            tx,
            ty,
            flange_force: flange,
            fx,
            fy,
            frame_force_y,
            frame_moment_z,
        }
    }
}

impl Wheelset {
    /// The gradients of the creep forces under the saturated law, from those of eq. (1)
    /// (`linear_tx`, `linear_ty`): `T_i = L_i*g(u)`, so `dT_i = g*dL_i + L_i*g'(u)*du` with
    /// `u = |L|/(mu*N)` and `du = (L_x*dL_x + L_y*dL_y)/(|L|*mu*N)`. Unchanged under the
    /// linear law.
    fn saturated_gradients(
        &self,
        x: &[f64; STATE_LEN],
        linear_tx: Gradient,
        linear_ty: Gradient,
    ) -> (Gradient, Gradient) {
        let p = &self.params;
        if p.contact.creep_law == CreepLaw::Linear {
            return (linear_tx, linear_ty);
        }
        let [xx, xy] = self.creepages(x);
        let (lx, ly) = (p.chi * p.q * xx, p.chi * p.q * xy);
        let resultant = lx.hypot(ly);
        let limit = p.contact.mu * p.q / 2.0;
        let (g, slope) = saturation(resultant / limit);
        if resultant == 0.0 {
            // g = 1 and the second term vanishes with L.
            return (linear_tx, linear_ty);
        }
        let du = combine(&[
            (lx / (resultant * limit), &linear_tx),
            (ly / (resultant * limit), &linear_ty),
        ]);
        (
            combine(&[(g, &linear_tx), (lx * slope, &du)]),
            combine(&[(g, &linear_ty), (ly * slope, &du)]),
        )
    }
}

impl OdeSystem<STATE_LEN, SWITCH_LEN> for Wheelset {
    fn derivatives(&self, _t: f64, x: &[f64; STATE_LEN]) -> [f64; STATE_LEN] {
        Wheelset::derivatives(self, x)
    }

    fn switching(&self, _t: f64, x: &[f64; STATE_LEN]) -> [f64; SWITCH_LEN] {
        Wheelset::switching(self, x)
    }

    fn starts_fractional_power(&self, j: usize) -> bool {
        starts_fractional_power(&self.params, j)
    }
}

/// Whether the right-hand side after a zero of switching function `j` (of
/// [`Wheelset::switching`]) starts with a fractional power: eq. (4) goes on as |x|^alpha
/// after a zero stroke and as |xd|^beta after a zero rate; the flange and the saturation
/// only kink.
pub fn starts_fractional_power(params: &WheelsetParams, j: usize) -> bool {
    let fractional = |exponent: f64| exponent.fract() != 0.0;
    let (y, x) = (&params.damper_y, &params.damper_x);
    match j {
        0 => fractional(y.alpha),
        1 => fractional(y.beta),
        2 => fractional(x.alpha),
        3 => fractional(x.beta),
        _ => false,
    }
}

#[cfg(test)]
mod contact_tests {
    use super::*;
    use crate::model::{Contact, CreepLaw};

    fn with_contact(saturated: bool, flange: f64) -> Wheelset {
        let params = WheelsetParams {
            contact: Contact {
                creep_law: if saturated {
                    CreepLaw::Saturated
                } else {
                    CreepLaw::Linear
                },
                mu: 0.3,
                flange_stiffness: flange,
                flange_clearance: 9.1e-3,
            },
            ..WheelsetParams::default()
        };
        Wheelset {
            track: TrackInput { y: 0.0004, yd: 0.0 },
            ..Wheelset::new(
                params,
                FrameMotion {
                    y: 0.0005,
                    yd: 0.01,
                    psi: -0.0002,
                    psid: 0.004,
                },
                70.0,
            )
        }
    }

    /// The analytical Jacobian of the right-hand side, the creep and the flange forces
    /// against central differences in every state, with saturated creep below and above the
    /// limit and the flange in contact on either side.
    #[test]
    fn the_jacobian_with_contact_matches_central_differences() {
        for (saturated, flange) in [(true, 0.0), (false, 1.823e7), (true, 1.823e7)] {
            let w = with_contact(saturated, flange);
            for x in [
                [0.002, 0.03, 0.001, 0.02, 0.0],
                [0.012, -0.05, -0.004, 0.1, 0.0],
                [-0.011, 0.2, 0.003, -0.3, 0.0],
            ] {
                let j = w.jacobian(&x);
                for k in 0..4 {
                    let h = 1e-7 * x[k].abs().max(1e-3);
                    let (mut up, mut down) = (x, x);
                    up[k] += h;
                    down[k] -= h;
                    let d = |f: &dyn Fn(&[f64; STATE_LEN]) -> f64, analytic: f64, what: &str| {
                        let numeric = (f(&up) - f(&down)) / (2.0 * h);
                        let scale = numeric.abs().max(analytic.abs()).max(1.0);
                        assert!(
                            (numeric - analytic).abs() <= 1e-5 * scale,
                            "d {what} / d x{k} at {x:?} (saturated {saturated}, flange {flange}): \
                             {analytic} analytic, {numeric} by differences"
                        );
                    };
                    d(&|x| w.creep(x).tx, j.tx[k], "Tx");
                    d(&|x| w.creep(x).ty, j.ty[k], "Ty");
                    d(&|x| w.flange(x), j.flange_force[k], "flange force");
                    d(&|x| w.derivatives(x)[YD], j.derivatives[YD][k], "ydd");
                    d(&|x| w.derivatives(x)[PSID], j.derivatives[PSID][k], "psidd");
                }
            }
        }
    }

    /// The defaults are the paper's model: the same right-hand side, bit for bit.
    #[test]
    fn the_default_contact_is_the_papers_model() {
        let paper = with_contact(false, 0.0);
        let x = [0.012, -0.05, -0.004, 0.1, 0.0];
        let linear = creep_forces(
            paper.params.chi,
            paper.params.q,
            paper.params.lambda,
            paper.params.r,
            paper.params.e,
            paper.v,
            x[Y] - paper.track.y,
            x[YD],
            x[PSI],
            x[PSID],
        );
        assert_eq!(paper.creep(&x), linear);
        assert_eq!(paper.flange(&x), 0.0);
        assert_eq!(paper.switching(&x)[4..], [1.0, 1.0]);
    }

    /// Issue 12's check: linear creep, the flange on, no dampers, chi = 100 and 70 m/s (above
    /// the linear critical speed): the motion grows until the flange holds it, and the cycle
    /// settles with an amplitude just above the clearance.
    #[test]
    fn hunting_on_the_flange_settles_just_beyond_the_clearance() {
        use crate::integrator::Dopri5;
        let mut w = with_contact(false, 1.823e7);
        w.params = w.params.with_dampers(crate::model::DamperLaw::NONE);
        w.frame = FrameMotion::default();
        w.track = TrackInput::default();
        assert!(crate::model::linear::critical_speed(&w.params) < 70.0);
        let mut solver = Dopri5::scaled(1e-8, &NOMINALS);
        let (mut t, mut x) = (0.0, [0.001, 0.0, 0.0, 0.0, 0.0]);
        let mut amplitude: f64 = 0.0;
        for k in 1..=4000 {
            solver
                .integrate(&w, &mut t, &mut x, k as f64 * 0.01)
                .unwrap();
            if t > 30.0 {
                amplitude = amplitude.max(x[Y].abs());
            }
        }
        let delta = w.params.contact.flange_clearance;
        eprintln!("hunting on the flange: amplitude {amplitude} m, clearance {delta} m");
        assert!(
            delta < amplitude && amplitude < delta + 3e-3,
            "amplitude {amplitude} m with a clearance of {delta} m"
        );
    }

    /// Samples of `(t, x)` every `dt` up to `end`, from `x0`, at tolerance 1e-10.
    fn run(w: &Wheelset, x0: [f64; STATE_LEN], dt: f64, end: f64) -> Vec<(f64, [f64; STATE_LEN])> {
        use crate::integrator::Dopri5;
        let mut solver = Dopri5::scaled(1e-10, &NOMINALS);
        let (mut t, mut x) = (0.0, x0);
        let mut samples = vec![(t, x)];
        for k in 1..=(end / dt).round() as usize {
            solver.integrate(w, &mut t, &mut x, k as f64 * dt).unwrap();
            samples.push((t, x));
        }
        samples
    }

    /// Far below saturation the saturated law is eq. (1) times phi(u)/u = 1 - u/3 + ...: with
    /// linear dampers (so that the linear-creep model is exactly linear) the two runs differ
    /// by a fraction of the motion of the order of u, and ten times the amplitude gives ten
    /// times that fraction (the cubic's first-order term, not some other error).
    #[test]
    fn far_below_saturation_the_motion_is_the_linear_one_to_first_order() {
        let mut linear = with_contact(false, 0.0);
        linear.params = linear
            .params
            .with_dampers(crate::model::DamperLaw::linear(1e4));
        linear.frame = FrameMotion::default();
        linear.track = TrackInput::default();
        let mut saturated = linear;
        saturated.params.contact.creep_law = CreepLaw::Saturated;
        let p = linear.params;
        let mut fractions = vec![];
        for y0 in [1e-5, 1e-4] {
            let x0 = [y0, 0.0, 0.0, 0.0, 0.0];
            let (a, b) = (run(&linear, x0, 1e-3, 2.0), run(&saturated, x0, 1e-3, 2.0));
            let amplitude = a.iter().fold(0.0_f64, |m, (_, x)| m.max(x[Y].abs()));
            let deviation = a.iter().zip(&b).fold(0.0_f64, |m, ((_, xa), (_, xb))| {
                m.max((xa[Y] - xb[Y]).abs())
            });
            // u at the largest creepage of the linear run.
            let u_max = a.iter().fold(0.0_f64, |m, (_, x)| {
                let [xx, xy] = linear.creepages(x);
                m.max(p.chi * p.q * xx.hypot(xy) / (p.contact.mu * p.q / 2.0))
            });
            let fraction = deviation / amplitude;
            eprintln!("y0 {y0}: u_max {u_max:.3e}, deviation / amplitude {fraction:.3e}");
            assert!(u_max < 0.1, "far below saturation: u = {u_max}");
            // The force differs by u/3 at most; over the run the motion drifts by a
            // fraction of the order of u (a slightly changed damping and frequency).
            assert!(
                fraction > 0.0 && fraction < 2.0 * u_max,
                "{fraction} vs u {u_max}"
            );
            fractions.push(fraction);
        }
        let ratio = fractions[1] / fractions[0];
        assert!(
            (ratio - 10.0).abs() < 0.5,
            "first order in the amplitude: {ratio}"
        );
    }

    /// The energy of the wheelset, its joints and the flange (on a fixed frame and a
    /// straight track) changes by the work of the creep forces less the dissipated energy:
    /// the flange stores and returns energy. Over a settled cycle the energy comes back, so
    /// the dissipated energy equals the work of the creep forces.
    #[test]
    fn with_the_flange_the_dissipated_energy_is_the_work_of_the_creep_forces() {
        const DAMPING: f64 = 2e3;
        let mut w = with_contact(true, 1.823e7);
        w.params = w
            .params
            .with_dampers(crate::model::DamperLaw::linear(DAMPING));
        w.frame = FrameMotion::default();
        w.track = TrackInput::default();
        let p = w.params;
        let energy = |x: &[f64; STATE_LEN]| {
            let beyond = (x[Y].abs() - p.contact.flange_clearance).max(0.0);
            0.5 * p.m0 * x[YD].powi(2)
                + 0.5 * p.i0z * x[PSID].powi(2)
                + p.ky * x[Y].powi(2)
                + p.kx * (p.b * x[PSI]).powi(2)
                + 0.5 * p.contact.flange_stiffness * beyond.powi(2)
        };
        let creep_power = |x: &[f64; STATE_LEN]| {
            let c = w.creep(x);
            -2.0 * c.ty * x[YD] - 2.0 * p.e * c.tx * x[PSID]
        };
        let dt = 1e-4;
        let samples = run(&w, [0.001, 0.0, 0.0, 0.0, 0.0], dt, 40.0);
        let settled: Vec<_> = samples.iter().filter(|(t, _)| *t >= 30.0).collect();
        let amplitude = settled.iter().fold(0.0_f64, |m, (_, x)| m.max(x[Y].abs()));
        assert!(
            amplitude > p.contact.flange_clearance,
            "the cycle reaches the flange: {amplitude}"
        );
        // One cycle: between the first two upward zero crossings of y after 30 s.
        let ups: Vec<usize> = (1..settled.len())
            .filter(|&k| settled[k - 1].1[Y] < 0.0 && settled[k].1[Y] >= 0.0)
            .collect();
        let cycle = &settled[ups[0]..=ups[1]];
        let work: f64 = cycle
            .windows(2)
            .map(|s| 0.5 * dt * (creep_power(&s[0].1) + creep_power(&s[1].1)))
            .sum();
        let (first, last) = (cycle[0].1, cycle[cycle.len() - 1].1);
        let dissipated = last[E_DISS] - first[E_DISS];
        let stored = energy(&last) - energy(&first);
        eprintln!(
            "one cycle: creep work {work} J, dissipated {dissipated} J, stored {stored} J, \
             amplitude {amplitude} m"
        );
        assert!(dissipated > 1.0, "the dampers work: {dissipated}");
        assert!(
            (work - dissipated - stored).abs() < 1e-6 * dissipated,
            "balance {work} = {dissipated} + {stored}"
        );
        assert!(
            (work - dissipated).abs() < 1e-3 * dissipated,
            "over a cycle {work} = {dissipated}"
        );
    }
}
