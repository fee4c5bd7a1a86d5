//! The bogie frame on its own: lateral displacement `y_f` and yaw `psi_f`, joined to the
//! carbody by the secondary suspension (one spring and one damper per side in each
//! direction), and loaded by the suspension reactions of its two wheelsets. It is the model of
//! the `BogieFrame` FMU and the frame part of the monolithic [`super::bogie`], whose carbody
//! is fixed.
//!
//! Geometry (x forward, y lateral, z up): the front wheelset sits at `x = +a`, the rear one at
//! `x = -a`. A small yaw `psi_f` moves the frame at `x` by `x*psi_f`, so the frame motion at a
//! wheelset is `y_f +/- a*psi_f`, `psi_f` and their rates: the `frame_*` inputs of that
//! wheelset's eq. (3). The reaction `F`, `M` of a wheelset's primary suspension on the frame
//! (the wheelset FMU's outputs `frame_force_y`, `frame_moment_z`) acts at `x = +/-a`, so it
//! yaws the frame by `M +/- a*F` (virtual work of `F` on `y_f +/- a*psi_f`).
//!
//! The carbody's motion at the pivot above the frame centre (`y_c, yd_c, psi_c, psid_c`, the
//! inputs `carbody_*`, all zero for a fixed carbody) is the other end of the secondary
//! springs and dampers, which act on the relative motion. Their force on the carbody at the
//! pivot is `F_c = 2*ky2*(y_f - y_c) + 2*cy2*(yd_f - yd_c)`, their yaw moment
//! `M_c = 2*b2^2*(kx2*(psi_f - psi_c) + cx2*(psid_f - psid_c))`, and the frame feels the
//! opposite:
//! ```text
//! m_f  * ydd_f   = F_front + F_rear - F_c
//! I_fz * psidd_f = M_front + M_rear + a*(F_front - F_rear) - M_c
//! ```
//! `b2` is the lateral semi-spacing of the secondary springs and dampers. The secondary
//! dampers are linear, so the frame is a linear system and has no switching points. With
//! the carbody inputs zero every relative motion is the frame's own to the bit (`x - 0.0`
//! is `x`), so the fixed carbody is the special case, not a separate model.

use serde::{Deserialize, Serialize};

use super::FrameMotion;
use crate::integrator::OdeSystem;

/// Bogie frame and secondary suspension. The defaults are ASSUMPTIONS (the paper has no
/// frame): round values of the order of a passenger bogie's (frame mass of 2.6 t and yaw
/// inertia of 1.4 t m^2, semi-wheelbase 1.25 m, air-spring secondary suspension), chosen to
/// be typical, not taken from one vehicle.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FrameParams {
    /// Frame mass `m_f` [kg].
    pub mass: f64,
    /// Frame yaw moment of inertia `I_fz` [kg m^2].
    pub yaw_inertia: f64,
    /// Semi-wheelbase `a` [m]: the wheelsets sit at `+a` (front) and `-a` (rear).
    pub semi_wheelbase: f64,
    /// Secondary lateral stiffness, one per side `ky2` [N/m].
    pub ky2: f64,
    /// Secondary lateral damper, one per side `cy2` [N s/m].
    pub cy2: f64,
    /// Secondary longitudinal stiffness, one per side `kx2` [N/m]; with `b2` it gives the
    /// yaw stiffness `2*b2^2*kx2` of the frame against the carbody.
    pub kx2: f64,
    /// Secondary longitudinal (yaw) damper, one per side `cx2` [N s/m].
    pub cx2: f64,
    /// Lateral semi-spacing of the secondary springs and dampers `b2` [m].
    pub b2: f64,
}

impl Default for FrameParams {
    fn default() -> Self {
        FrameParams {
            mass: 2600.0,
            yaw_inertia: 1400.0,
            semi_wheelbase: 1.25,
            // Air spring, lateral: ~0.15 MN/m each.
            ky2: 1.5e5,
            // Secondary lateral damper: ~20 kN s/m each.
            cy2: 2.0e4,
            // Air spring, longitudinal: ~0.15 MN/m each.
            kx2: 1.5e5,
            // No yaw dampers: the anti-hunting damping is the paper's primary dampers.
            cx2: 0.0,
            b2: 1.0,
        }
    }
}

/// Frame states `[y_f, yd_f, psi_f, psid_f, e_diss_secondary]`: laid out as a wheelset's
/// (the last, the energy dissipated in the secondary dampers [J]), with the same nominals.
pub use super::wheelset::{
    E_DISS as E_SECONDARY, NOMINALS as FRAME_NOMINALS, PSI as PSIF, PSID as PSIDF,
    STATE_LEN as FRAME_LEN, Y as YF, YD as YDF,
};

/// Inputs, in the order of the frame FMU's table: the reactions of the front and the rear
/// wheelset, then the carbody's motion at the pivot.
pub const FRAME_INPUT_LEN: usize = 8;
pub const FRONT_FORCE_Y: usize = FRAME_LEN;
pub const FRONT_MOMENT_Z: usize = FRAME_LEN + 1;
pub const REAR_FORCE_Y: usize = FRAME_LEN + 2;
pub const REAR_MOMENT_Z: usize = FRAME_LEN + 3;
pub const CARBODY_Y: usize = FRAME_LEN + 4;
pub const CARBODY_YD: usize = FRAME_LEN + 5;
pub const CARBODY_PSI: usize = FRAME_LEN + 6;
pub const CARBODY_PSID: usize = FRAME_LEN + 7;
/// Partial derivatives by `[states, inputs]`.
pub type FrameGradient = [f64; FRAME_LEN + FRAME_INPUT_LEN];

/// Which wheelset: the front one at `+a`, the rear one at `-a`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Position {
    Front,
    Rear,
}

impl Position {
    /// Longitudinal coordinate of the wheelset on the frame, in units of `a`.
    pub fn sign(self) -> f64 {
        match self {
            Position::Front => 1.0,
            Position::Rear => -1.0,
        }
    }
}

/// Reaction of one wheelset's primary suspension on the frame: lateral force [N] and yaw
/// moment [N m].
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Reaction {
    pub force_y: f64,
    pub moment_z: f64,
}

/// The frame under given wheelset reactions, below a carbody in given motion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    pub params: FrameParams,
    pub front: Reaction,
    pub rear: Reaction,
    /// The carbody's lateral displacement, velocity, yaw and yaw rate at the pivot above the
    /// frame centre (all zero: the fixed carbody).
    pub carbody: FrameMotion,
}

/// Analytical Jacobian of the frame: rows of the state derivatives, of the motion at each
/// wheelset (`y, yd, psi, psid` there) and of the secondary force and moment on the carbody,
/// over `[states, inputs]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameJacobian {
    pub derivatives: [FrameGradient; FRAME_LEN],
    pub front: [FrameGradient; 4],
    pub rear: [FrameGradient; 4],
    /// `[F_c, M_c]`.
    pub carbody: [FrameGradient; 2],
}

impl Frame {
    /// The frame with `params`, loaded by both wheelsets and below a moving carbody, so that
    /// every term of its equations acts: where its Jacobian is tested, and the generic point
    /// of the FMU's dependencies.
    pub fn loaded(params: FrameParams) -> Frame {
        Frame {
            params,
            front: Reaction {
                force_y: 1200.0,
                moment_z: -300.0,
            },
            rear: Reaction {
                force_y: -800.0,
                moment_z: 150.0,
            },
            carbody: FrameMotion {
                y: -0.0004,
                yd: 0.006,
                psi: 0.0003,
                psid: -0.002,
            },
        }
    }

    /// `[yd_f, ydd_f, psid_f, psidd_f, power dissipated in the secondary dampers]`, the
    /// equations of the module header.
    pub fn derivatives(&self, f: &[f64; FRAME_LEN]) -> [f64; FRAME_LEN] {
        let p = &self.params;
        let (front, rear) = (self.front, self.rear);
        let a = p.semi_wheelbase;
        let b2sq = p.b2 * p.b2;
        let r = self.relative(f);
        // Written as the fixed carbody's equations with the relative motion in place of the
        // frame's: the same operations in the same order, so zero carbody inputs give the
        // same bits.
        let lateral = front.force_y + rear.force_y - 2.0 * p.ky2 * r.y - 2.0 * p.cy2 * r.yd;
        let yaw = front.moment_z + rear.moment_z + a * (front.force_y - rear.force_y)
            - 2.0 * b2sq * (p.kx2 * r.psi + p.cx2 * r.psid);
        let power = 2.0 * p.cy2 * r.yd * r.yd + 2.0 * b2sq * p.cx2 * r.psid * r.psid;
        [
            f[YDF],
            lateral / p.mass,
            f[PSIDF],
            yaw / p.yaw_inertia,
            power,
        ]
    }

    /// The frame's motion relative to the carbody at the pivot: the strokes of the secondary
    /// springs (and their rates).
    pub fn relative(&self, f: &[f64; FRAME_LEN]) -> FrameMotion {
        let c = &self.carbody;
        FrameMotion {
            y: f[YF] - c.y,
            yd: f[YDF] - c.yd,
            psi: f[PSIF] - c.psi,
            psid: f[PSIDF] - c.psid,
        }
    }

    /// The secondary suspension's lateral force on the carbody [N], at the pivot, positive
    /// along +y: `2*ky2*(y_f - y_c) + 2*cy2*(yd_f - yd_c)`.
    pub fn carbody_force_y(&self, f: &[f64; FRAME_LEN]) -> f64 {
        let (p, r) = (&self.params, self.relative(f));
        2.0 * p.ky2 * r.y + 2.0 * p.cy2 * r.yd
    }

    /// The secondary suspension's yaw moment on the carbody [N m], about the pivot, positive
    /// about +z: `2*b2^2*(kx2*(psi_f - psi_c) + cx2*(psid_f - psid_c))`.
    pub fn carbody_moment_z(&self, f: &[f64; FRAME_LEN]) -> f64 {
        let (p, r) = (&self.params, self.relative(f));
        2.0 * p.b2 * p.b2 * (p.kx2 * r.psi + p.cx2 * r.psid)
    }

    /// The frame motion at a wheelset: what that wheelset's `frame_*` inputs receive.
    pub fn motion_at(&self, f: &[f64; FRAME_LEN], at: Position) -> FrameMotion {
        let arm = at.sign() * self.params.semi_wheelbase;
        FrameMotion {
            y: f[YF] + arm * f[PSIF],
            yd: f[YDF] + arm * f[PSIDF],
            psi: f[PSIF],
            psid: f[PSIDF],
        }
    }

    /// Kinetic energy of the frame plus the potential energy of the secondary springs [J],
    /// stretched by the relative motion. Its rate is the power of the reactions minus the
    /// secondary dissipation minus the power `F_c*yd_c + M_c*psid_c` given to the moving
    /// carbody.
    pub fn mechanical_energy(&self, f: &[f64; FRAME_LEN]) -> f64 {
        let (p, r) = (&self.params, self.relative(f));
        0.5 * p.mass * f[YDF].powi(2)
            + 0.5 * p.yaw_inertia * f[PSIDF].powi(2)
            + p.ky2 * r.y.powi(2)
            + p.kx2 * (p.b2 * r.psi).powi(2)
    }

    pub fn jacobian(&self, f: &[f64; FRAME_LEN]) -> FrameJacobian {
        let p = &self.params;
        let a = p.semi_wheelbase;
        let b2sq = p.b2 * p.b2;
        let (m, i) = (p.mass, p.yaw_inertia);
        let r = self.relative(f);
        let mut d = [[0.0; FRAME_LEN + FRAME_INPUT_LEN]; FRAME_LEN];
        d[YF][YDF] = 1.0;
        d[YDF][YF] = -2.0 * p.ky2 / m;
        d[YDF][YDF] = -2.0 * p.cy2 / m;
        d[YDF][FRONT_FORCE_Y] = 1.0 / m;
        d[YDF][REAR_FORCE_Y] = 1.0 / m;
        d[PSIF][PSIDF] = 1.0;
        d[PSIDF][PSIF] = -2.0 * b2sq * p.kx2 / i;
        d[PSIDF][PSIDF] = -2.0 * b2sq * p.cx2 / i;
        d[PSIDF][FRONT_FORCE_Y] = a / i;
        d[PSIDF][FRONT_MOMENT_Z] = 1.0 / i;
        d[PSIDF][REAR_FORCE_Y] = -a / i;
        d[PSIDF][REAR_MOMENT_Z] = 1.0 / i;
        d[E_SECONDARY][YDF] = 4.0 * p.cy2 * r.yd;
        d[E_SECONDARY][PSIDF] = 4.0 * b2sq * p.cx2 * r.psid;
        // The carbody's motion enters the forces (not the kinematic rows) with the opposite
        // sign of the frame's.
        for (state, input) in [
            (YF, CARBODY_Y),
            (YDF, CARBODY_YD),
            (PSIF, CARBODY_PSI),
            (PSIDF, CARBODY_PSID),
        ] {
            for row in [YDF, PSIDF, E_SECONDARY] {
                d[row][input] = -d[row][state];
            }
        }
        let mut carbody = [[0.0; FRAME_LEN + FRAME_INPUT_LEN]; 2];
        for (row, (state, input, value)) in [
            (0, (YF, CARBODY_Y, 2.0 * p.ky2)),
            (0, (YDF, CARBODY_YD, 2.0 * p.cy2)),
            (1, (PSIF, CARBODY_PSI, 2.0 * b2sq * p.kx2)),
            (1, (PSIDF, CARBODY_PSID, 2.0 * b2sq * p.cx2)),
        ] {
            carbody[row][state] = value;
            carbody[row][input] = -value;
        }
        let motion = |sign: f64| {
            let mut rows = [[0.0; FRAME_LEN + FRAME_INPUT_LEN]; 4];
            rows[0][YF] = 1.0;
            rows[0][PSIF] = sign * a;
            rows[1][YDF] = 1.0;
            rows[1][PSIDF] = sign * a;
            rows[2][PSIF] = 1.0;
            rows[3][PSIDF] = 1.0;
            rows
        };
        FrameJacobian {
            derivatives: d,
            front: motion(1.0),
            rear: motion(-1.0),
            carbody,
        }
    }
}

impl OdeSystem<FRAME_LEN, 0> for Frame {
    fn derivatives(&self, _t: f64, x: &[f64; FRAME_LEN]) -> [f64; FRAME_LEN] {
        Frame::derivatives(self, x)
    }

    fn switching(&self, _t: f64, _x: &[f64; FRAME_LEN]) -> [f64; 0] {
        []
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrator::Dopri5;

    /// The frame below a fixed carbody as it was written before the carbody inputs existed,
    /// restated here: the reference of the bit-for-bit tests.
    struct FixedCarbody {
        params: FrameParams,
        front: Reaction,
        rear: Reaction,
    }

    impl OdeSystem<FRAME_LEN, 0> for FixedCarbody {
        fn derivatives(&self, _t: f64, f: &[f64; FRAME_LEN]) -> [f64; FRAME_LEN] {
            let p = &self.params;
            let (front, rear) = (self.front, self.rear);
            let a = p.semi_wheelbase;
            let b2sq = p.b2 * p.b2;
            let lateral = front.force_y + rear.force_y - 2.0 * p.ky2 * f[YF] - 2.0 * p.cy2 * f[YDF];
            let yaw = front.moment_z + rear.moment_z + a * (front.force_y - rear.force_y)
                - 2.0 * b2sq * (p.kx2 * f[PSIF] + p.cx2 * f[PSIDF]);
            let power = 2.0 * p.cy2 * f[YDF] * f[YDF] + 2.0 * b2sq * p.cx2 * f[PSIDF] * f[PSIDF];
            [
                f[YDF],
                lateral / p.mass,
                f[PSIDF],
                yaw / p.yaw_inertia,
                power,
            ]
        }

        fn switching(&self, _t: f64, _x: &[f64; FRAME_LEN]) -> [f64; 0] {
            []
        }
    }

    /// A small deterministic generator of test points (xorshift), spread over several
    /// decades and both signs.
    fn points(n: usize) -> impl Iterator<Item = [f64; 9]> {
        let mut seed: u64 = 0x9e37_79b9_7f4a_7c15;
        (0..n).map(move |_| {
            std::array::from_fn(|_| {
                seed ^= seed << 13;
                seed ^= seed >> 7;
                seed ^= seed << 17;
                let unit = (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
                unit * 10f64.powi((seed % 7) as i32 - 3)
            })
        })
    }

    fn params_with_yaw_damper() -> FrameParams {
        FrameParams {
            cx2: 1.2e4,
            ..FrameParams::default()
        }
    }

    /// With the carbody inputs at zero (+0.0, the default, and -0.0) the right-hand side is
    /// the fixed carbody's, bit for bit, at a thousand points.
    #[test]
    fn a_carbody_at_rest_is_the_fixed_carbody_to_the_bit() {
        let params = params_with_yaw_damper();
        for v in points(1000) {
            let x = [v[0], v[1], v[2], v[3], v[4].abs()];
            let (front, rear) = (
                Reaction {
                    force_y: 1e4 * v[5],
                    moment_z: 1e4 * v[6],
                },
                Reaction {
                    force_y: 1e4 * v[7],
                    moment_z: 1e4 * v[8],
                },
            );
            let fixed = FixedCarbody {
                params,
                front,
                rear,
            };
            for zero in [0.0, -0.0] {
                let frame = Frame {
                    params,
                    front,
                    rear,
                    carbody: FrameMotion {
                        y: zero,
                        yd: zero,
                        psi: zero,
                        psid: zero,
                    },
                };
                let (got, want) = (frame.derivatives(&x), fixed.derivatives(0.0, &x));
                assert_eq!(got.map(f64::to_bits), want.map(f64::to_bits), "{x:?}");
            }
        }
    }

    /// A run of 2 s of the frame below a carbody at rest against the fixed carbody's, by the
    /// same integrator: the same states to the bit at every sample.
    #[test]
    fn a_run_below_a_carbody_at_rest_is_the_fixed_carbody_run_to_the_bit() {
        let params = params_with_yaw_damper();
        let (front, rear) = (
            Reaction {
                force_y: 1500.0,
                moment_z: 400.0,
            },
            Reaction {
                force_y: -600.0,
                moment_z: 250.0,
            },
        );
        let frame = Frame {
            params,
            front,
            rear,
            carbody: FrameMotion::default(),
        };
        let fixed = FixedCarbody {
            params,
            front,
            rear,
        };
        let x0 = [0.002, -0.01, 0.001, 0.03, 0.0];
        let (mut a, mut b) = (
            Dopri5::scaled(1e-9, &FRAME_NOMINALS),
            Dopri5::scaled(1e-9, &FRAME_NOMINALS),
        );
        let (mut ta, mut xa, mut tb, mut xb) = (0.0, x0, 0.0, x0);
        for k in 1..=200 {
            let t = k as f64 * 0.01;
            a.integrate(&frame, &mut ta, &mut xa, t).unwrap();
            b.integrate(&fixed, &mut tb, &mut xb, t).unwrap();
            assert_eq!(xa.map(f64::to_bits), xb.map(f64::to_bits), "t = {t}");
        }
        assert!(xa[E_SECONDARY] > 0.0 && xa[YF].abs() > 1e-4, "it moved");
    }

    /// Every row of the analytical Jacobian, over the states, the reactions and the carbody's
    /// motion, against central differences.
    #[test]
    fn jacobian_matches_central_differences() {
        let frame = Frame::loaded(params_with_yaw_damper());
        let x = [0.002, 0.03, 0.001, 0.02, 5.0];
        let values = |fr: &Frame, x: &[f64; FRAME_LEN]| {
            let mut out = fr.derivatives(x).to_vec();
            for at in [Position::Front, Position::Rear] {
                let m = fr.motion_at(x, at);
                out.extend([m.y, m.yd, m.psi, m.psid]);
            }
            out.extend([fr.carbody_force_y(x), fr.carbody_moment_z(x)]);
            out
        };
        let jac = frame.jacobian(&x);
        let rows: Vec<&FrameGradient> = jac
            .derivatives
            .iter()
            .chain(&jac.front)
            .chain(&jac.rear)
            .chain(&jac.carbody)
            .collect();
        for k in 0..FRAME_LEN + FRAME_INPUT_LEN {
            let h = if (FRONT_FORCE_Y..CARBODY_Y).contains(&k) {
                1e-3
            } else {
                1e-7
            };
            let moved = |delta: f64| {
                let (mut fr, mut x) = (frame, x);
                match k {
                    _ if k < FRAME_LEN => x[k] += delta,
                    FRONT_FORCE_Y => fr.front.force_y += delta,
                    FRONT_MOMENT_Z => fr.front.moment_z += delta,
                    REAR_FORCE_Y => fr.rear.force_y += delta,
                    REAR_MOMENT_Z => fr.rear.moment_z += delta,
                    CARBODY_Y => fr.carbody.y += delta,
                    CARBODY_YD => fr.carbody.yd += delta,
                    CARBODY_PSI => fr.carbody.psi += delta,
                    _ => fr.carbody.psid += delta,
                }
                values(&fr, &x)
            };
            let (up, down) = (moved(h), moved(-h));
            for (i, row) in rows.iter().enumerate() {
                let fd = (up[i] - down[i]) / (2.0 * h);
                let scale = fd.abs().max(row[k].abs()).max(1e-6);
                assert!(
                    (row[k] - fd).abs() <= 1e-6 * scale,
                    "row {i}, column {k}: {} vs {fd}",
                    row[k]
                );
            }
        }
    }
}
