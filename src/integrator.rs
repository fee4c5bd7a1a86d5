//! Dormand-Prince 5(4) with error control, dense output and location of switching points.
//!
//! Generic over the system: it sees a right-hand side and a vector of switching functions
//! whose sign changes mark where the right-hand side stops being smooth. A step across such a
//! point is shortened so that it ends just past the point; the next step then starts on the
//! new smooth piece, and the method keeps its order.

/// An ODE `x' = f(t, x)` with `N` states and `M` switching functions.
pub trait OdeSystem<const N: usize, const M: usize> {
    fn derivatives(&self, t: f64, x: &[f64; N]) -> [f64; N];
    /// Functions whose zeros are the points where `derivatives` is not smooth.
    fn switching(&self, t: f64, x: &[f64; N]) -> [f64; M];
}

/// Accuracy settings: a step is accepted when the RMS over the states of
/// `err_i / (abs_tol_i + rel_tol * |x_i|)` is at most one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerances<const N: usize> {
    pub rel_tol: f64,
    pub abs_tol: [f64; N],
}

/// Why an integration stopped before the end of the interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum IntegrationError {
    /// The solution or its derivative stopped being finite at time `t`.
    NonFinite { t: f64 },
    /// The error control asked for a step below the smallest representable one at `t`.
    StepTooSmall { t: f64, h: f64 },
    /// More than [`MAX_STEPS_PER_CALL`] steps in one call, at time `t`.
    TooManySteps { t: f64 },
}

impl std::fmt::Display for IntegrationError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            IntegrationError::NonFinite { t } => {
                write!(f, "the solution stopped being finite at t = {t} s")
            }
            IntegrationError::StepTooSmall { t, h } => write!(
                f,
                "the step size fell to {h:e} s at t = {t} s without meeting the tolerance"
            ),
            IntegrationError::TooManySteps { t } => write!(
                f,
                "more than {MAX_STEPS_PER_CALL} steps in one call, stopped at t = {t} s"
            ),
        }
    }
}

/// Counters, for logging and benchmarks.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Statistics {
    pub accepted: u64,
    pub rejected: u64,
    pub switching_points: u64,
    pub evaluations: u64,
}

/// Upper bound on the steps of one [`Dopri5::integrate`] call, so that no call hangs.
pub const MAX_STEPS_PER_CALL: u64 = 1_000_000;

// Butcher tableau of Dormand & Prince (1980), the RK5(4)7M pair.
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const B1: f64 = 35.0 / 384.0;
const B3: f64 = 500.0 / 1113.0;
const B4: f64 = 125.0 / 192.0;
const B5: f64 = -2187.0 / 6784.0;
const B6: f64 = 11.0 / 84.0;
// Difference between the 5th- and the embedded 4th-order weights.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// Dense output of order 4 (Hairer, Norsett & Wanner, Solving ODEs I, section II.6).
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// One attempted step: the new state, its derivative and what the dense output needs.
struct Trial<const N: usize> {
    x_new: [f64; N],
    f_new: [f64; N],
    error_norm: f64,
    dense: [[f64; N]; 5],
}

impl<const N: usize> Trial<N> {
    /// The interpolated state at fraction `theta` of the step.
    fn interpolate(&self, theta: f64) -> [f64; N] {
        let [r1, r2, r3, r4, r5] = &self.dense;
        let s = 1.0 - theta;
        std::array::from_fn(|i| r1[i] + theta * (r2[i] + s * (r3[i] + theta * (r4[i] + s * r5[i]))))
    }
}

/// The integrator's memory between calls: the step size it would try next.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dopri5<const N: usize> {
    pub tolerances: Tolerances<N>,
    /// Step size to try next; zero before the first step (then chosen automatically).
    pub next_step: f64,
    /// Largest step allowed [s].
    pub max_step: f64,
    pub stats: Statistics,
}

fn axpy<const N: usize>(x: &[f64; N], h: f64, terms: &[(f64, &[f64; N])]) -> [f64; N] {
    std::array::from_fn(|i| x[i] + h * terms.iter().map(|(c, k)| c * k[i]).sum::<f64>())
}

impl<const N: usize> Dopri5<N> {
    pub fn new(tolerances: Tolerances<N>) -> Self {
        Dopri5 {
            tolerances,
            next_step: 0.0,
            max_step: f64::INFINITY,
            stats: Statistics::default(),
        }
    }

    /// The set-up of every integrator of the project: relative tolerance `rel_tol`, absolute
    /// tolerance `rel_tol` times each state's nominal magnitude.
    pub fn scaled(rel_tol: f64, nominals: &[f64; N]) -> Self {
        Dopri5::new(Tolerances {
            rel_tol,
            abs_tol: nominals.map(|n| n * rel_tol),
        })
    }

    fn scale(&self, x: &[f64; N], x_new: &[f64; N]) -> [f64; N] {
        std::array::from_fn(|i| {
            self.tolerances.abs_tol[i] + self.tolerances.rel_tol * x[i].abs().max(x_new[i].abs())
        })
    }

    fn rms(v: &[f64; N], scale: &[f64; N]) -> f64 {
        let sum: f64 = v.iter().zip(scale).map(|(a, s)| (a / s).powi(2)).sum();
        (sum / N as f64).sqrt()
    }

    /// Initial step size after Hairer, Norsett & Wanner, Solving ODEs I, section II.4.
    fn initial_step<const M: usize, S: OdeSystem<N, M>>(
        &mut self,
        sys: &S,
        t: f64,
        x: &[f64; N],
        f0: &[f64; N],
    ) -> f64 {
        let sc = self.scale(x, x);
        let d0 = Self::rms(x, &sc);
        let d1 = Self::rms(f0, &sc);
        let h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        let x1 = axpy(x, h0, &[(1.0, f0)]);
        let f1 = sys.derivatives(t + h0, &x1);
        self.stats.evaluations += 1;
        let df: [f64; N] = std::array::from_fn(|i| f1[i] - f0[i]);
        let d2 = Self::rms(&df, &sc) / h0;
        let h1 = if d1.max(d2) <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / d1.max(d2)).powf(0.2)
        };
        let h = (100.0 * h0).min(h1);
        if h.is_finite() && h > 0.0 {
            h
        } else {
            1e-6
        }
    }

    fn attempt<const M: usize, S: OdeSystem<N, M>>(
        &mut self,
        sys: &S,
        t: f64,
        x: &[f64; N],
        k1: &[f64; N],
        h: f64,
    ) -> Trial<N> {
        let k2 = sys.derivatives(t + C2 * h, &axpy(x, h, &[(A21, k1)]));
        let k3 = sys.derivatives(t + C3 * h, &axpy(x, h, &[(A31, k1), (A32, &k2)]));
        let k4 = sys.derivatives(
            t + C4 * h,
            &axpy(x, h, &[(A41, k1), (A42, &k2), (A43, &k3)]),
        );
        let k5 = sys.derivatives(
            t + C5 * h,
            &axpy(x, h, &[(A51, k1), (A52, &k2), (A53, &k3), (A54, &k4)]),
        );
        let k6 = sys.derivatives(
            t + h,
            &axpy(
                x,
                h,
                &[(A61, k1), (A62, &k2), (A63, &k3), (A64, &k4), (A65, &k5)],
            ),
        );
        let x_new = axpy(
            x,
            h,
            &[(B1, k1), (B3, &k3), (B4, &k4), (B5, &k5), (B6, &k6)],
        );
        let k7 = sys.derivatives(t + h, &x_new);
        self.stats.evaluations += 6;
        let err: [f64; N] = std::array::from_fn(|i| {
            h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i])
        });
        let finite = x_new.iter().chain(&k7).all(|v| v.is_finite());
        let error_norm = if finite {
            Self::rms(&err, &self.scale(x, &x_new))
        } else {
            f64::INFINITY
        };
        let diff: [f64; N] = std::array::from_fn(|i| x_new[i] - x[i]);
        let bspl: [f64; N] = std::array::from_fn(|i| h * k1[i] - diff[i]);
        let dense = [
            *x,
            diff,
            bspl,
            std::array::from_fn(|i| diff[i] - h * k7[i] - bspl[i]),
            std::array::from_fn(|i| {
                h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i])
            }),
        ];
        Trial {
            x_new,
            f_new: k7,
            error_norm,
            dense,
        }
    }

    /// Fraction of the step just past the earliest sign change of a switching function, or
    /// `None` if none changes sign. Bisection on the dense output, to 1e-12 of the step.
    fn first_switch<const M: usize, S: OdeSystem<N, M>>(
        sys: &S,
        t: f64,
        h: f64,
        g0: &[f64; M],
        g1: &[f64; M],
        trial: &Trial<N>,
    ) -> Option<f64> {
        let mut earliest: Option<f64> = None;
        for j in 0..M {
            if g0[j] == 0.0 || g0[j].signum() == g1[j].signum() {
                continue;
            }
            let (mut lo, mut hi) = (0.0_f64, earliest.unwrap_or(1.0));
            let side = |theta: f64| {
                let g = sys.switching(t + theta * h, &trial.interpolate(theta))[j];
                g != 0.0 && g.signum() == g0[j].signum()
            };
            // The change may lie beyond an earlier switch already found: then skip it.
            if side(hi) {
                continue;
            }
            while hi - lo > 1e-12 {
                let mid = 0.5 * (lo + hi);
                if side(mid) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            earliest = Some(hi);
        }
        earliest
    }

    /// Advances `x` from `*t` to `t_end` (> `*t`) for the system `sys`, whose inputs stay
    /// constant over the interval. On error, `*t` and `x` hold the last accepted point.
    pub fn integrate<const M: usize, S: OdeSystem<N, M>>(
        &mut self,
        sys: &S,
        t: &mut f64,
        x: &mut [f64; N],
        t_end: f64,
    ) -> Result<(), IntegrationError> {
        let mut k1 = sys.derivatives(*t, x);
        self.stats.evaluations += 1;
        if !k1.iter().chain(x.iter()).all(|v| v.is_finite()) {
            return Err(IntegrationError::NonFinite { t: *t });
        }
        let mut g0 = sys.switching(*t, x);
        if self.next_step <= 0.0 {
            self.next_step = self.initial_step(sys, *t, x, &k1);
        }
        let mut h_proposed = self.next_step.min(self.max_step);
        let mut steps = 0u64;
        let mut last_rejected = false;
        while *t < t_end {
            steps += 1;
            if steps > MAX_STEPS_PER_CALL {
                return Err(IntegrationError::TooManySteps { t: *t });
            }
            let remaining = t_end - *t;
            // Stretch a step by up to 1% rather than leave a sliver before t_end.
            let to_end = h_proposed >= remaining * 0.99;
            let mut h = if to_end { remaining } else { h_proposed };
            // The smallest step that still moves the time: it depends on where the step
            // starts, never on how far the call is asked to go.
            let h_min = 16.0 * f64::EPSILON * t.abs().max(1e-3);
            let mut trial = self.attempt(sys, *t, x, &k1, h);
            let mut g1 = sys.switching(*t + h, &trial.x_new);
            let mut switched = false;
            if trial.error_norm.is_finite() {
                if let Some(theta) = Self::first_switch(sys, *t, h, &g0, &g1, &trial) {
                    let h_switch = theta * h;
                    if h_switch > h_min && h_switch < h * (1.0 - 1e-9) {
                        // End the step just past the switching point, so that every step
                        // sees a smooth right-hand side. The estimate comes from the dense
                        // output; if it is off, the next step finds the point again.
                        h = h_switch;
                        trial = self.attempt(sys, *t, x, &k1, h);
                        g1 = sys.switching(*t + h, &trial.x_new);
                        switched = true;
                    }
                }
            }
            // NaN counts as a failed step, hence no `> 1.0`.
            let accepted = trial.error_norm <= 1.0;
            if !accepted {
                self.stats.rejected += 1;
                let factor = if trial.error_norm.is_finite() {
                    (0.9 * trial.error_norm.powf(-0.2)).clamp(0.2, 1.0)
                } else {
                    0.1
                };
                h_proposed = h * factor;
                last_rejected = true;
                if h_proposed < h_min {
                    return Err(if trial.error_norm.is_finite() {
                        IntegrationError::StepTooSmall {
                            t: *t,
                            h: h_proposed,
                        }
                    } else {
                        IntegrationError::NonFinite { t: *t }
                    });
                }
                continue;
            }
            // Step size for the next step from this step's error (no growth after a rejection).
            let growth = (0.9 * trial.error_norm.max(1e-10).powf(-0.2)).clamp(0.2, 5.0);
            let next = (h * if last_rejected {
                growth.min(1.0)
            } else {
                growth
            })
            .min(self.max_step);
            if switched {
                self.stats.switching_points += 1;
            }
            self.stats.accepted += 1;
            last_rejected = false;
            let reached_end = to_end && !switched;
            *t = if reached_end { t_end } else { *t + h };
            *x = trial.x_new;
            k1 = trial.f_new;
            g0 = g1;
            h_proposed = next;
            if !reached_end {
                self.next_step = next;
            } else {
                // A step cut short by the end of the interval says little about the next one.
                self.next_step = self.next_step.max(next);
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Harmonic oscillator x'' = -x with a switching function that never switches.
    struct Oscillator;
    impl OdeSystem<2, 1> for Oscillator {
        fn derivatives(&self, _t: f64, x: &[f64; 2]) -> [f64; 2] {
            [x[1], -x[0]]
        }
        fn switching(&self, _t: f64, _x: &[f64; 2]) -> [f64; 1] {
            [1.0]
        }
    }

    fn tol(rel: f64) -> Tolerances<2> {
        Tolerances {
            rel_tol: rel,
            abs_tol: [rel; 2],
        }
    }

    #[test]
    fn oscillator_meets_tolerance_and_converges() {
        let mut errors = vec![];
        for rel in [1e-6, 1e-9, 1e-12] {
            let mut solver = Dopri5::new(tol(rel));
            let (mut t, mut x) = (0.0, [1.0, 0.0]);
            solver.integrate(&Oscillator, &mut t, &mut x, 10.0).unwrap();
            assert_eq!(t, 10.0);
            errors.push(((x[0] - 10f64.cos()).abs()).max((x[1] + 10f64.sin()).abs()));
        }
        assert!(errors[0] < 1e-4, "{errors:?}");
        assert!(errors[1] < 1e-7, "{errors:?}");
        assert!(errors[2] < 1e-10, "{errors:?}");
        assert!(errors[2] < errors[1] && errors[1] < errors[0]);
    }

    #[test]
    fn dense_output_is_fourth_order_accurate() {
        let mut solver = Dopri5::new(tol(1e-8));
        let x0 = [1.0, 0.0];
        let f0 = Oscillator.derivatives(0.0, &x0);
        for h in [0.2, 0.1] {
            let trial = solver.attempt(&Oscillator, 0.0, &x0, &f0, h);
            let worst = (1..10)
                .map(|i| {
                    let theta = i as f64 / 10.0;
                    (trial.interpolate(theta)[0] - (theta * h).cos()).abs()
                })
                .fold(0.0, f64::max);
            // Local error of a 4th-order interpolant: O(h^5).
            assert!(worst < 2e-3 * h.powi(5), "h = {h}: {worst:e}");
        }
    }

    /// x' = -sgn(x): a kink at x = 0, reached at t = 1 from x = 1.
    struct Kink;
    impl OdeSystem<1, 1> for Kink {
        fn derivatives(&self, _t: f64, x: &[f64; 1]) -> [f64; 1] {
            [if x[0] > 0.0 { -1.0 } else { -2.0 }]
        }
        fn switching(&self, _t: f64, x: &[f64; 1]) -> [f64; 1] {
            [x[0]]
        }
    }

    #[test]
    fn switching_point_is_located() {
        let mut solver = Dopri5::new(Tolerances {
            rel_tol: 1e-8,
            abs_tol: [1e-8],
        });
        let (mut t, mut x) = (0.0, [1.0]);
        solver.integrate(&Kink, &mut t, &mut x, 3.0).unwrap();
        // Exact: x = 1 - t until t = 1, then x = -2 (t - 1).
        assert!(
            (x[0] + 4.0).abs() < 1e-9,
            "x(3) = {}, {:?}",
            x[0],
            solver.stats
        );
        // The kink is approached by a few shortened steps, not by a cascade of rejections.
        assert!(solver.stats.switching_points >= 1, "{:?}", solver.stats);
        assert!(solver.stats.rejected <= 5, "{:?}", solver.stats);
    }

    struct Blowup;
    impl OdeSystem<1, 1> for Blowup {
        fn derivatives(&self, _t: f64, x: &[f64; 1]) -> [f64; 1] {
            [x[0] * x[0]]
        }
        fn switching(&self, _t: f64, _x: &[f64; 1]) -> [f64; 1] {
            [1.0]
        }
    }

    #[test]
    fn finite_time_blowup_is_reported_not_hidden() {
        let mut solver = Dopri5::new(Tolerances {
            rel_tol: 1e-8,
            abs_tol: [1e-8],
        });
        let (mut t, mut x) = (0.0, [1.0]);
        let result = solver.integrate(&Blowup, &mut t, &mut x, 2.0);
        assert!(result.is_err(), "{result:?}");
        assert!(t < 1.0 + 1e-6 && x[0].is_finite(), "t = {t}, x = {x:?}");
    }
}
