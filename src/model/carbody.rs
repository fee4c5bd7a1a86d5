//! The carbody on the secondary suspensions of two bogies: lateral displacement `y_c`, yaw
//! `psi_c` and roll `phi_c` of its centre of gravity, with their rates. It is the model of the
//! `CarBody` FMU, which couples to two `BogieFrame` FMUs.
//!
//! Geometry (x forward, y lateral, z up, roll `phi` about +x): the front bogie's pivot sits at
//! `x = +L`, the rear one's at `x = -L`, both a height `h2` below the centre of gravity, at
//! the level of the secondary springs. A point of the carbody there moves laterally by
//! `y_c +/- L*psi_c + h2*phi_c` (a roll `phi` moves a point at height `z` by `-z*phi`): the
//! pivot motion that each frame's `carbody_*` inputs receive, with `psi_c` and the rates.
//!
//! Each secondary suspension is the frame's ([`super::frame`]): per side one lateral and one
//! longitudinal spring and damper, at `+/-b2`. On the carbody it acts with the force
//! `F = 2*ky2*(y_f - y_p) + 2*cy2*(yd_f - yd_p)` at the pivot (`y_p` the pivot's lateral
//! motion, `y_f` the frame's) and the yaw moment `M = 2*b2^2*(kx2*(psi_f - psi_c) +
//! cx2*(psid_f - psid_c))`, the same numbers as the frame's outputs `carbody_force_y` and
//! `carbody_moment_z` from the same two motions. The carbody adds what the frame model has no
//! freedom for: one vertical spring `kz2` and damper `cz2` per side at `+/-b2`, whose strokes
//! `+/-b2*phi_c` give each bogie the roll stiffness `2*b2^2*kz2` (the frames do not roll).
//! By virtual work (the lateral force `F` acts where the motion is `y_c +/- L*psi_c +
//! h2*phi_c`):
//! ```text
//! m_c  * ydd_c   = F_front + F_rear
//! I_cz * psidd_c = M_front + M_rear + L*(F_front - F_rear)
//! I_cx * phidd_c = h2*(F_front + F_rear) - 4*b2^2*(kz2*phi_c + cz2*phid_c) + m_c*g*h2*phi_c
//! ```
//! The last term is gravity: the weight, carried by the vertical springs at the level `h2`
//! below the centre of gravity, rolls the body further by `m_c*g*h2*phi_c` (destabilising;
//! `g = 0` leaves it out). The dampers are linear: a linear system, no switching points.

use serde::{Deserialize, Serialize};

use super::frame::Position;
use super::FrameMotion;
use crate::integrator::OdeSystem;

/// Carbody and the secondary suspension of each of its bogies. Sources: the Manchester
/// benchmark's vehicle 1 (S. Iwnicki, "Manchester benchmarks for rail vehicle simulation",
/// Vehicle System Dynamics 30(3-4), 1998, pp. 295-313) for the mass, the pivot spacing, the
/// pitch inertia and the vertical secondary suspension; the lateral and longitudinal
/// secondary suspension are the `BogieFrame` defaults, so that a coupling of default FMUs is
/// consistent (both sides compute the same spring from the same parameters); the rest are
/// ASSUMPTIONS, each said where it is.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CarBodyParams {
    /// Carbody mass `m_c` [kg].
    pub mass: f64,
    /// Roll moment of inertia `I_cx` about the centre of gravity [kg m^2].
    pub roll_inertia: f64,
    /// Yaw moment of inertia `I_cz` [kg m^2].
    pub yaw_inertia: f64,
    /// Half the distance between the bogie pivots `L` [m]: front at `+L`, rear at `-L`.
    pub semi_pivot: f64,
    /// Height `h2` of the centre of gravity above the secondary springs [m] (positive: the
    /// springs below it, as in every coach): the lever of the lateral secondary force on roll.
    pub h2: f64,
    /// Secondary lateral stiffness, one per side and bogie `ky2` [N/m].
    pub ky2: f64,
    /// Secondary lateral damper, one per side and bogie `cy2` [N s/m].
    pub cy2: f64,
    /// Secondary longitudinal stiffness, one per side and bogie `kx2` [N/m]: yaw stiffness
    /// `2*b2^2*kx2` per bogie.
    pub kx2: f64,
    /// Secondary longitudinal (yaw) damper, one per side and bogie `cx2` [N s/m].
    pub cx2: f64,
    /// Secondary vertical stiffness, one per side and bogie `kz2` [N/m]: roll stiffness
    /// `2*b2^2*kz2` per bogie.
    pub kz2: f64,
    /// Secondary vertical damper, one per side and bogie `cz2` [N s/m].
    pub cz2: f64,
    /// Lateral semi-spacing of the secondary springs and dampers `b2` [m].
    pub b2: f64,
    /// Gravitational acceleration `g` [m/s^2] of the roll term `m_c*g*h2*phi_c`; 0 drops it.
    pub g: f64,
}

impl Default for CarBodyParams {
    fn default() -> Self {
        CarBodyParams {
            // Manchester benchmark vehicle 1 (Iwnicki 1998): carbody 32 t.
            mass: 32_000.0,
            // ASSUMPTION: 56.8 t m^2, the figure recalled for the benchmark coach (not
            // checked against the paper); of the order of m*(w^2 + h^2)/12 for a 3 m wide,
            // 3.5 m high box of 32 t (57 t m^2).
            roll_inertia: 56_800.0,
            // The benchmark coach's pitch inertia, 1.97e6 kg m^2 (Iwnicki 1998); yaw taken
            // equal is an ASSUMPTION (a long, slender body: both are ~m*l^2/12).
            yaw_inertia: 1.97e6,
            // Benchmark: bogie pivots 19 m apart.
            semi_pivot: 9.5,
            // ASSUMPTION: centre of gravity ~1.8 m above rail, air springs ~0.8 m: 1 m.
            h2: 1.0,
            // The BogieFrame defaults (see there): 0.15 MN/m, 20 kN s/m, 0.15 MN/m, no yaw
            // damper, b2 = 1 m.
            ky2: 1.5e5,
            cy2: 2.0e4,
            kx2: 1.5e5,
            cx2: 0.0,
            // Benchmark: secondary vertical 430 kN/m and 20 kN s/m per side.
            kz2: 4.3e5,
            cz2: 2.0e4,
            b2: 1.0,
            g: 9.81,
        }
    }
}

/// States `[y_c, yd_c, psi_c, psid_c, phi_c, phid_c, e_diss]`, the last the energy
/// dissipated in both secondary suspensions [J].
pub const STATE_LEN: usize = 7;
pub const Y: usize = 0;
pub const YD: usize = 1;
pub const PSI: usize = 2;
pub const PSID: usize = 3;
pub const PHI: usize = 4;
pub const PHID: usize = 5;
pub const E_DISS: usize = 6;
/// Typical magnitudes of the states.
pub const NOMINALS: [f64; STATE_LEN] = [1e-3, 1e-2, 1e-3, 1e-2, 1e-3, 1e-2, 1.0];

/// Inputs, in the order of the carbody FMU's table: each frame's lateral displacement,
/// velocity, yaw and yaw rate at its centre (below the pivot), front then rear.
pub const INPUT_LEN: usize = 8;
pub const FRONT_FRAME: usize = STATE_LEN;
pub const REAR_FRAME: usize = STATE_LEN + 4;
/// Partial derivatives by `[states, inputs]`.
pub type Gradient = [f64; STATE_LEN + INPUT_LEN];

/// The carbody between two frames in given motion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CarBody {
    pub params: CarBodyParams,
    /// The front and the rear frame's motion at their centres.
    pub front: FrameMotion,
    pub rear: FrameMotion,
}

/// The secondary suspension of one bogie on the carbody: lateral force at the pivot [N] and
/// yaw moment [N m] (the frame feels their opposite).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Secondary {
    pub force_y: f64,
    pub moment_z: f64,
}

/// Analytical Jacobian: rows of the state derivatives, of each pivot's motion (`y, yd, psi,
/// psid`) and of the force and moment on each frame, over `[states, inputs]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CarBodyJacobian {
    pub derivatives: [Gradient; STATE_LEN],
    pub front_pivot: [Gradient; 4],
    pub rear_pivot: [Gradient; 4],
    /// `[force_y, moment_z]` on the front frame, and on the rear one.
    pub front_frame: [Gradient; 2],
    pub rear_frame: [Gradient; 2],
}

/// `sum of coefficient * e_index`: a Jacobian row from its non-zero entries.
fn row(entries: &[(usize, f64)]) -> Gradient {
    let mut g = [0.0; STATE_LEN + INPUT_LEN];
    for &(k, value) in entries {
        g[k] += value;
    }
    g
}

/// `a*x + b*y`, entry by entry.
fn combine(a: f64, x: &Gradient, b: f64, y: &Gradient) -> Gradient {
    std::array::from_fn(|k| a * x[k] + b * y[k])
}

impl CarBody {
    fn frame(&self, at: Position) -> &FrameMotion {
        match at {
            Position::Front => &self.front,
            Position::Rear => &self.rear,
        }
    }

    /// First input column of the frame at `at`.
    fn frame_column(at: Position) -> usize {
        match at {
            Position::Front => FRONT_FRAME,
            Position::Rear => REAR_FRAME,
        }
    }

    /// The carbody's motion at the pivot at `at`, on the level of the secondary springs: what
    /// that frame's `carbody_*` inputs receive.
    pub fn pivot(&self, x: &[f64; STATE_LEN], at: Position) -> FrameMotion {
        let (arm, h) = (at.sign() * self.params.semi_pivot, self.params.h2);
        FrameMotion {
            y: x[Y] + arm * x[PSI] + h * x[PHI],
            yd: x[YD] + arm * x[PSID] + h * x[PHID],
            psi: x[PSI],
            psid: x[PSID],
        }
    }

    /// The secondary suspension at `at` on the carbody: the frame model's
    /// `carbody_force_y` and `carbody_moment_z` written for the pivot's motion.
    pub fn secondary(&self, x: &[f64; STATE_LEN], at: Position) -> Secondary {
        let p = &self.params;
        let (f, c) = (self.frame(at), self.pivot(x, at));
        Secondary {
            force_y: 2.0 * p.ky2 * (f.y - c.y) + 2.0 * p.cy2 * (f.yd - c.yd),
            moment_z: 2.0 * p.b2 * p.b2 * (p.kx2 * (f.psi - c.psi) + p.cx2 * (f.psid - c.psid)),
        }
    }

    /// `[yd, ydd, psid, psidd, phid, phidd, dissipated power]`, the equations of the module
    /// header.
    pub fn derivatives(&self, x: &[f64; STATE_LEN]) -> [f64; STATE_LEN] {
        let p = &self.params;
        let (front, rear) = (
            self.secondary(x, Position::Front),
            self.secondary(x, Position::Rear),
        );
        let b2sq = p.b2 * p.b2;
        // The sum and the difference of the lateral forces, written so that L (in the sum)
        // and h2 (in the difference) cancel exactly, as they do in the equations.
        let (f, r) = (&self.front, &self.rear);
        let sum = 2.0 * p.ky2 * (f.y + r.y - 2.0 * (x[Y] + p.h2 * x[PHI]))
            + 2.0 * p.cy2 * (f.yd + r.yd - 2.0 * (x[YD] + p.h2 * x[PHID]));
        let difference = 2.0 * p.ky2 * (f.y - r.y - 2.0 * p.semi_pivot * x[PSI])
            + 2.0 * p.cy2 * (f.yd - r.yd - 2.0 * p.semi_pivot * x[PSID]);
        let yaw = front.moment_z + rear.moment_z + p.semi_pivot * difference;
        let roll = p.h2 * sum - 4.0 * b2sq * (p.kz2 * x[PHI] + p.cz2 * x[PHID])
            + p.mass * p.g * p.h2 * x[PHI];
        [
            x[YD],
            sum / p.mass,
            x[PSID],
            yaw / p.yaw_inertia,
            x[PHID],
            roll / p.roll_inertia,
            self.dissipated_power(x),
        ]
    }

    /// Power dissipated in the dampers of both secondary suspensions [W].
    pub fn dissipated_power(&self, x: &[f64; STATE_LEN]) -> f64 {
        let p = &self.params;
        let b2sq = p.b2 * p.b2;
        let mut power = 4.0 * b2sq * p.cz2 * x[PHID] * x[PHID];
        for at in [Position::Front, Position::Rear] {
            let (f, c) = (self.frame(at), self.pivot(x, at));
            let (lateral, yaw) = (f.yd - c.yd, f.psid - c.psid);
            power += 2.0 * p.cy2 * lateral * lateral + 2.0 * b2sq * p.cx2 * yaw * yaw;
        }
        power
    }

    /// Kinetic energy of the carbody, potential energy of both secondary suspensions
    /// (stretched by the relative motion) and of gravity in roll, `-m_c*g*h2*phi_c^2/2` [J].
    /// Its rate is the power the frames deliver, `sum of F*yd_f + M*psid_f`, minus the
    /// dissipation.
    pub fn mechanical_energy(&self, x: &[f64; STATE_LEN]) -> f64 {
        let p = &self.params;
        let mut energy = 0.5 * p.mass * x[YD].powi(2)
            + 0.5 * p.yaw_inertia * x[PSID].powi(2)
            + 0.5 * p.roll_inertia * x[PHID].powi(2)
            + 2.0 * p.kz2 * (p.b2 * x[PHI]).powi(2)
            - 0.5 * p.mass * p.g * p.h2 * x[PHI].powi(2);
        for at in [Position::Front, Position::Rear] {
            let (f, c) = (self.frame(at), self.pivot(x, at));
            energy += p.ky2 * (f.y - c.y).powi(2) + p.kx2 * (p.b2 * (f.psi - c.psi)).powi(2);
        }
        energy
    }

    pub fn jacobian(&self, x: &[f64; STATE_LEN]) -> CarBodyJacobian {
        let p = &self.params;
        let (l, h, b2sq) = (p.semi_pivot, p.h2, p.b2 * p.b2);
        let pivot_rows = |at: Position| {
            let arm = at.sign() * l;
            [
                row(&[(Y, 1.0), (PSI, arm), (PHI, h)]),
                row(&[(YD, 1.0), (PSID, arm), (PHID, h)]),
                row(&[(PSI, 1.0)]),
                row(&[(PSID, 1.0)]),
            ]
        };
        let (front_pivot, rear_pivot) = (pivot_rows(Position::Front), pivot_rows(Position::Rear));
        // The relative motion frame - pivot, `[y, yd, psi, psid]`, and the secondary's force
        // and moment on the carbody.
        let on_carbody = |at: Position, pivot: &[Gradient; 4]| {
            let column = Self::frame_column(at);
            let relative: [Gradient; 4] =
                std::array::from_fn(|k| combine(1.0, &row(&[(column + k, 1.0)]), -1.0, &pivot[k]));
            let force = combine(2.0 * p.ky2, &relative[0], 2.0 * p.cy2, &relative[1]);
            let moment = combine(
                2.0 * b2sq * p.kx2,
                &relative[2],
                2.0 * b2sq * p.cx2,
                &relative[3],
            );
            (relative, force, moment)
        };
        let (front_relative, front_force, front_moment) = on_carbody(Position::Front, &front_pivot);
        let (rear_relative, rear_force, rear_moment) = on_carbody(Position::Rear, &rear_pivot);
        let sum = combine(1.0, &front_force, 1.0, &rear_force);
        let difference = combine(1.0, &front_force, -1.0, &rear_force);
        let moments = combine(1.0, &front_moment, 1.0, &rear_moment);
        let yaw = combine(1.0, &moments, l, &difference);
        let vertical = row(&[
            (PHI, -4.0 * b2sq * p.kz2 + p.mass * p.g * h),
            (PHID, -4.0 * b2sq * p.cz2),
        ]);
        let roll = combine(h, &sum, 1.0, &vertical);
        // d(2*c*s^2)/d. = 4*c*s*ds/d. for each damper stroke rate s.
        let mut power = row(&[(PHID, 8.0 * b2sq * p.cz2 * x[PHID])]);
        for (at, relative) in [
            (Position::Front, &front_relative),
            (Position::Rear, &rear_relative),
        ] {
            let (f, c) = (self.frame(at), self.pivot(x, at));
            let lateral = combine(1.0, &power, 4.0 * p.cy2 * (f.yd - c.yd), &relative[1]);
            power = combine(
                1.0,
                &lateral,
                4.0 * b2sq * p.cx2 * (f.psid - c.psid),
                &relative[3],
            );
        }
        let scaled = |g: &Gradient, s: f64| g.map(|v| v * s);
        CarBodyJacobian {
            derivatives: [
                row(&[(YD, 1.0)]),
                scaled(&sum, 1.0 / p.mass),
                row(&[(PSID, 1.0)]),
                scaled(&yaw, 1.0 / p.yaw_inertia),
                row(&[(PHID, 1.0)]),
                scaled(&roll, 1.0 / p.roll_inertia),
                power,
            ],
            front_pivot,
            rear_pivot,
            front_frame: [scaled(&front_force, -1.0), scaled(&front_moment, -1.0)],
            rear_frame: [scaled(&rear_force, -1.0), scaled(&rear_moment, -1.0)],
        }
    }
}

impl OdeSystem<STATE_LEN, 0> for CarBody {
    fn derivatives(&self, _t: f64, x: &[f64; STATE_LEN]) -> [f64; STATE_LEN] {
        CarBody::derivatives(self, x)
    }

    fn switching(&self, _t: f64, _x: &[f64; STATE_LEN]) -> [f64; 0] {
        []
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn moving() -> CarBody {
        CarBody {
            params: CarBodyParams {
                cx2: 3e4,
                ..CarBodyParams::default()
            },
            front: FrameMotion {
                y: 0.002,
                yd: -0.03,
                psi: 0.0004,
                psid: 0.01,
            },
            rear: FrameMotion {
                y: -0.001,
                yd: 0.02,
                psi: -0.0007,
                psid: -0.015,
            },
        }
    }

    const X: [f64; STATE_LEN] = [0.001, 0.02, -0.0003, 0.004, 0.0012, -0.015, 3.0];

    /// Every row of the analytical Jacobian (states and both frames' inputs) against central
    /// differences of the functions it differentiates.
    #[test]
    fn jacobian_matches_central_differences() {
        let body = moving();
        let values = |b: &CarBody, x: &[f64; STATE_LEN]| {
            let mut out = b.derivatives(x).to_vec();
            for at in [Position::Front, Position::Rear] {
                let c = b.pivot(x, at);
                let s = b.secondary(x, at);
                out.extend([c.y, c.yd, c.psi, c.psid, -s.force_y, -s.moment_z]);
            }
            out
        };
        let jac = body.jacobian(&X);
        let rows: Vec<&Gradient> = jac
            .derivatives
            .iter()
            .chain(&jac.front_pivot)
            .chain(&jac.front_frame)
            .chain(&jac.rear_pivot)
            .chain(&jac.rear_frame)
            .collect();
        for k in 0..STATE_LEN + INPUT_LEN {
            let h = 1e-7;
            let moved = |delta: f64| {
                let (mut b, mut x) = (body, X);
                if k < STATE_LEN {
                    x[k] += delta;
                } else {
                    let f = if k < REAR_FRAME {
                        &mut b.front
                    } else {
                        &mut b.rear
                    };
                    let field = match (k - STATE_LEN) % 4 {
                        0 => &mut f.y,
                        1 => &mut f.yd,
                        2 => &mut f.psi,
                        _ => &mut f.psid,
                    };
                    *field += delta;
                }
                values(&b, &x)
            };
            let (up, down) = (moved(h), moved(-h));
            for (i, row) in rows.iter().enumerate() {
                let fd = (up[i] - down[i]) / (2.0 * h);
                let scale = fd.abs().max(row[k].abs()).max(1e-3);
                assert!(
                    (row[k] - fd).abs() <= 1e-6 * scale,
                    "row {i}, column {k}: {} vs {fd}",
                    row[k]
                );
            }
        }
    }

    /// The total lateral force and yaw moment of the equations are the sums of the two
    /// suspensions' (the cancelling terms are only written apart).
    #[test]
    fn the_equations_are_the_sum_of_both_suspensions() {
        let body = moving();
        let p = body.params;
        let d = body.derivatives(&X);
        let (f, r) = (
            body.secondary(&X, Position::Front),
            body.secondary(&X, Position::Rear),
        );
        let lateral = f.force_y + r.force_y;
        let yaw = f.moment_z + r.moment_z + p.semi_pivot * (f.force_y - r.force_y);
        assert!((d[YD] * p.mass - lateral).abs() < 1e-9 * lateral.abs());
        assert!((d[PSID] * p.yaw_inertia - yaw).abs() < 1e-9 * yaw.abs());
    }
}
