//! Embedded Runge-Kutta pairs with error control, dense output and location of switching
//! points: Dormand-Prince 5(4) ([`Dopri5`]) for loose tolerances and Dormand-Prince 8(5,3)
//! ([`Dop853`]) for tight ones, both driven by one [`EmbeddedRk`], and [`Integrator`], which
//! picks one from the tolerance.
//!
//! Generic over the system: it sees a right-hand side and a vector of switching functions
//! whose sign changes mark where the right-hand side stops being smooth. A step across such a
//! point is shortened so that it ends just past the point; the next step then starts on the
//! new smooth piece, and the method keeps its order.
//!
//! A call may also end inside a step ([`EmbeddedRk::advance`] with a horizon beyond the end):
//! the step is kept, the state at the end comes from the dense output, and the next call
//! that starts where this one stopped goes on from the kept step, as CVODE's normal mode does.

mod dop853;
mod dopri5;
#[cfg(test)]
mod order_conditions;

pub use dop853::DormandPrince853;
pub use dopri5::DormandPrince54;

/// An ODE `x' = f(t, x)` with `N` states and `M` switching functions.
pub trait OdeSystem<const N: usize, const M: usize> {
    fn derivatives(&self, t: f64, x: &[f64; N]) -> [f64; N];
    /// Functions whose zeros are the points where `derivatives` is not smooth.
    fn switching(&self, t: f64, x: &[f64; N]) -> [f64; M];
    /// Whether the piece of `derivatives` after a zero of switching function `j` may start
    /// with a fractional power of the time since the point (like |x|^1.1 after a zero
    /// stroke, eq. 4): then the integrator restarts with a short step ([`AFTER_SWITCH`]).
    /// A kink of integer order (a jump in a derivative) needs no restart.
    fn starts_fractional_power(&self, _j: usize) -> bool {
        true
    }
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

/// After a switching point where the new piece starts with a fractional power
/// ([`OdeSystem::starts_fractional_power`]), the first step is this fraction of the one the
/// error control proposed at the point; it grows from there by up to the pair's `MAX_FACTOR`
/// a step. The embedded estimate of a step from such a point sees a small part of its error:
/// for s^1.1 (the |x|^1.1 of eq. 4 after a zero stroke) both solutions of Dopri5 integrate it
/// with almost the same error, and the estimate is 1/18 of the true one. It holds again for
/// steps no longer than a few times the time since the point. A first step of 3% has
/// 0.03^2.1 = 6e-4 of a full step's error there. Measured on the default case at 1e-8 (max
/// |y| error on 1 ms points against DOP853 at 1e-13) with the other rules it replaced:
/// growing from the step shortened to the point (whose error is tiny) took some ten steps
/// after every point, 168,356 evaluations for 8.3e-9 m; going on with the full step after
/// every point, 141,038 evaluations for 1.3e-7 m.
pub const AFTER_SWITCH: f64 = 0.03;

/// Upper bound on the steps of one [`EmbeddedRk::advance`] call, so that no call hangs.
pub const MAX_STEPS_PER_CALL: u64 = 1_000_000;

/// An explicit embedded Runge-Kutta pair with a continuous extension: its tableau and how it
/// estimates the error and builds the dense output from its stages.
///
/// Stage 1 is the derivative at the step's start; stages 2 to `STAGES` follow rows of
/// [`RungeKuttaPair::a`]; row `STAGES + 1` holds the weights `b_j` of the solution, and the
/// stage there is the derivative at the step's end (first stage of the next step). The rows
/// after it are the stages that only the dense output needs.
pub trait RungeKuttaPair: Copy + std::fmt::Debug + Default + PartialEq + 'static {
    const NAME: &'static str;
    /// Order of the solution that is propagated.
    const ORDER: i32;
    /// The next step is the last one times `0.9 * error^-EXPONENT`, clamped to
    /// `[MIN_FACTOR, MAX_FACTOR]`.
    const EXPONENT: f64;
    const MIN_FACTOR: f64;
    const MAX_FACTOR: f64;
    const STAGES: usize;
    const DENSE_STAGES: usize;
    /// Coefficients of its [`Dense`] output (at most [`DENSE_MAX`]).
    const DENSE_LEN: usize;
    /// Room for every stage: `STAGES + 1 + DENSE_STAGES` vectors.
    type Stages<const N: usize>: Copy + std::fmt::Debug + AsRef<[[f64; N]]> + AsMut<[[f64; N]]>;

    fn zero_stages<const N: usize>() -> Self::Stages<N>;
    /// Nodes: stage `s` is evaluated at `t + c[s] * h`.
    const NODES: &'static [f64];
    /// Lower triangle of the coefficients: row `s` has `s` entries.
    const COEFFICIENTS: &'static [&'static [f64]];
    /// The error of a step of size `h` with stages `k` (the first `STAGES + 1`), as the RMS of
    /// its components relative to `scale`.
    fn error_norm<const N: usize>(k: &[[f64; N]], h: f64, scale: &[f64; N]) -> f64;
    /// The dense output of a step from `x0` to `x1`, from all its stages.
    fn dense_coefficients<const N: usize>(
        k: &[[f64; N]],
        h: f64,
        x0: &[f64; N],
        x1: &[f64; N],
    ) -> Dense<N>;
}

/// The largest number of coefficients of a [`Dense`] output (DOP853's 7).
pub const DENSE_MAX: usize = 7;

/// The continuous solution over one step, in the nested form both pairs use:
/// `x(theta) = x0 + theta (c1 + (1-theta) (c2 + theta (c3 + (1-theta) (c4 + ...))))`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dense<const N: usize> {
    pub x0: [f64; N],
    pub c: [[f64; N]; DENSE_MAX],
    /// How many of `c` are used: 4 (order 4, Dopri5) or 7 (order 7, DOP853).
    pub len: usize,
}

impl<const N: usize> Dense<N> {
    pub fn new(x0: [f64; N], len: usize) -> Self {
        Dense {
            x0,
            c: [[0.0; N]; DENSE_MAX],
            len,
        }
    }

    /// The interpolated state at fraction `theta` of the step.
    pub fn at(&self, theta: f64) -> [f64; N] {
        // Loops over the coefficients outside, the components inside: the same sums, which
        // the compiler vectorises (as `array::from_fn` of the nested loop it did not; it is
        // called at every communication point and in every search for a switching point).
        let s = 1.0 - theta;
        let mut v = self.c[self.len - 1];
        for k in (0..self.len - 1).rev() {
            // Coefficient k + 2 (1-based) is multiplied by theta when odd, by 1-theta when even.
            let w = if k % 2 == 0 { s } else { theta };
            for (v, c) in v.iter_mut().zip(&self.c[k]) {
                *v = c + w * *v;
            }
        }
        for (v, x0) in v.iter_mut().zip(&self.x0) {
            *v = x0 + theta * *v;
        }
        v
    }
}

/// One attempted step: the new state, every stage, and the dense output once it is needed.
struct Trial<const N: usize, P: RungeKuttaPair> {
    x_new: [f64; N],
    stages: P::Stages<N>,
    error_norm: f64,
    dense: Option<Dense<N>>,
}

impl<const N: usize, P: RungeKuttaPair> Trial<N, P> {
    /// The derivative at the step's end.
    fn f_new(&self) -> [f64; N] {
        self.stages.as_ref()[P::STAGES]
    }
}

/// A step that goes beyond the end of the last call, kept so that the next call can go on
/// from it: the step from `t0` to `t1`, and where the last call stopped inside it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepAhead<const N: usize> {
    pub t0: f64,
    pub t1: f64,
    pub dense: Dense<N>,
    pub x1: [f64; N],
    /// The derivative at `t1`.
    pub f1: [f64; N],
    /// The end of the last call, `t0 < t_out < t1`, and the state it returned there.
    pub t_out: f64,
    pub x_out: [f64; N],
}

impl<const N: usize> StepAhead<N> {
    /// The state at `t` in `[t0, t1]`.
    pub fn at(&self, t: f64) -> [f64; N] {
        if t == self.t1 {
            self.x1
        } else {
            self.dense.at((t - self.t0) / (self.t1 - self.t0))
        }
    }

    /// Every number of it, for an FMU state: `t0, t1, t_out, len`, then `x0, c[..len]`, `x1`,
    /// `f1`, `x_out`.
    pub fn to_numbers(&self) -> Vec<f64> {
        let mut out = vec![self.t0, self.t1, self.t_out, self.dense.len as f64];
        out.extend(self.dense.x0);
        for c in &self.dense.c[..self.dense.len] {
            out.extend(c);
        }
        for v in [&self.x1, &self.f1, &self.x_out] {
            out.extend(v);
        }
        out
    }

    /// The inverse of [`StepAhead::to_numbers`], refusing anything it cannot have written.
    pub fn from_numbers(numbers: &[f64]) -> Result<Self, String> {
        let bad = |why: &str| Err(format!("kept integrator step: {why}"));
        if numbers.len() < 4 || !numbers.iter().all(|v| v.is_finite()) {
            return bad("too short, or not finite");
        }
        let (t0, t1, t_out, len) = (numbers[0], numbers[1], numbers[2], numbers[3]);
        let pairs = [DormandPrince54::DENSE_LEN, DormandPrince853::DENSE_LEN];
        if !pairs.iter().any(|&n| n as f64 == len) {
            return bad("the dense output has the length of neither pair");
        }
        let len = len as usize;
        if numbers.len() != 4 + N * (len + 4) {
            return bad("wrong length");
        }
        if !(t0 < t_out && t_out < t1) {
            return bad("its end point does not lie inside the step");
        }
        let vector = |k: usize| -> [f64; N] { std::array::from_fn(|i| numbers[4 + k * N + i]) };
        let mut dense = Dense::new(vector(0), len);
        for (k, c) in dense.c[..len].iter_mut().enumerate() {
            *c = vector(1 + k);
        }
        Ok(StepAhead {
            t0,
            t1,
            dense,
            x1: vector(len + 1),
            f1: vector(len + 2),
            t_out,
            x_out: vector(len + 3),
        })
    }
}

/// The integrator's memory between calls: the step size it would try next, and a step it
/// took beyond the end of the last call.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EmbeddedRk<const N: usize, P: RungeKuttaPair> {
    pub tolerances: Tolerances<N>,
    /// Step size to try next; zero before the first step (then chosen automatically).
    pub next_step: f64,
    /// Largest step allowed [s].
    pub max_step: f64,
    pub stats: Statistics,
    /// See [`EmbeddedRk::advance`]; `None` after a call that ended on a step's end.
    pub ahead: Option<StepAhead<N>>,
    pub pair: P,
}

/// Dormand-Prince 5(4).
pub type Dopri5<const N: usize> = EmbeddedRk<N, DormandPrince54>;
/// Dormand-Prince 8(5,3).
pub type Dop853<const N: usize> = EmbeddedRk<N, DormandPrince853>;

/// `x + h * sum_j a_j k_j`.
///
/// Plain loops: the same sums as an iterator's `sum` (from -0.0, in order of j), but the
/// compiler left `std::array::from_fn` over a nested iterator as a call per stage (5% of a
/// study run in `perf`).
fn combine<const N: usize>(x: &[f64; N], h: f64, a: &[f64], k: &[[f64; N]]) -> [f64; N] {
    let mut out = [0.0; N];
    for i in 0..N {
        let mut sum = -0.0;
        for (a, kj) in a.iter().zip(k) {
            sum += a * kj[i];
        }
        out[i] = x[i] + h * sum;
    }
    out
}

impl<const N: usize, P: RungeKuttaPair> EmbeddedRk<N, P> {
    pub fn new(tolerances: Tolerances<N>) -> Self {
        EmbeddedRk {
            tolerances,
            next_step: 0.0,
            max_step: f64::INFINITY,
            stats: Statistics::default(),
            ahead: None,
            pair: P::default(),
        }
    }

    /// The set-up of every integrator of the project: relative tolerance `rel_tol`, absolute
    /// tolerance `rel_tol` times each state's nominal magnitude.
    pub fn scaled(rel_tol: f64, nominals: &[f64; N]) -> Self {
        Self::new(Tolerances {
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
        let x1: [f64; N] = std::array::from_fn(|i| x[i] + h0 * f0[i]);
        let f1 = sys.derivatives(t + h0, &x1);
        self.stats.evaluations += 1;
        let df: [f64; N] = std::array::from_fn(|i| f1[i] - f0[i]);
        let d2 = Self::rms(&df, &sc) / h0;
        let h1 = if d1.max(d2) <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / d1.max(d2)).powf(1.0 / P::ORDER as f64)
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
    ) -> Trial<N, P> {
        let (c, a) = (P::NODES, P::COEFFICIENTS);
        let mut stages = P::zero_stages::<N>();
        let k = stages.as_mut();
        k[0] = *k1;
        for s in 1..P::STAGES {
            let xs = combine(x, h, a[s], &k[..s]);
            k[s] = sys.derivatives(t + c[s] * h, &xs);
        }
        let x_new = combine(x, h, a[P::STAGES], &k[..P::STAGES]);
        k[P::STAGES] = sys.derivatives(t + h, &x_new);
        self.stats.evaluations += P::STAGES as u64;
        let finite = x_new.iter().chain(&k[P::STAGES]).all(|v| v.is_finite());
        let error_norm = if finite {
            P::error_norm(&k[..=P::STAGES], h, &self.scale(x, &x_new))
        } else {
            f64::INFINITY
        };
        Trial {
            x_new,
            stages,
            error_norm,
            dense: None,
        }
    }

    /// The dense output of a step, computing the stages it needs on first use.
    fn dense<const M: usize, S: OdeSystem<N, M>>(
        &mut self,
        sys: &S,
        t: f64,
        x: &[f64; N],
        h: f64,
        trial: &mut Trial<N, P>,
    ) -> Dense<N> {
        if let Some(dense) = trial.dense {
            return dense;
        }
        let (c, a) = (P::NODES, P::COEFFICIENTS);
        let k = trial.stages.as_mut();
        for s in P::STAGES + 1..P::STAGES + 1 + P::DENSE_STAGES {
            let xs = combine(x, h, a[s], &k[..s]);
            k[s] = sys.derivatives(t + c[s] * h, &xs);
        }
        self.stats.evaluations += P::DENSE_STAGES as u64;
        let dense = P::dense_coefficients(trial.stages.as_ref(), h, x, &trial.x_new);
        trial.dense = Some(dense);
        dense
    }

    /// The factor on the step size after an accepted step with this error.
    fn growth(error_norm: f64) -> f64 {
        (0.9 * error_norm.max(1e-10).powf(-P::EXPONENT)).clamp(P::MIN_FACTOR, P::MAX_FACTOR)
    }

    /// Fraction of the step just past the earliest sign change of a switching function, and
    /// which function it is, or `None` if none changes sign. Bisection on the dense output,
    /// to 1e-12 of the step.
    fn first_switch<const M: usize, S: OdeSystem<N, M>>(
        &mut self,
        sys: &S,
        (t, x, h): (f64, &[f64; N], f64),
        g0: &[f64; M],
        g1: &[f64; M],
        trial: &mut Trial<N, P>,
    ) -> Option<(f64, usize)> {
        let changes = |j: usize| g0[j] != 0.0 && g0[j].signum() != g1[j].signum();
        if !(0..M).any(changes) {
            return None;
        }
        let dense = self.dense(sys, t, x, h, trial);
        let mut earliest: Option<(f64, usize)> = None;
        for j in (0..M).filter(|&j| changes(j)) {
            let (mut lo, mut hi) = (0.0_f64, earliest.map_or(1.0, |(theta, _)| theta));
            let side = |theta: f64| {
                let g = sys.switching(t + theta * h, &dense.at(theta))[j];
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
            earliest = Some((hi, j));
        }
        earliest
    }

    /// Advances `x` from `*t` to `t_end` (> `*t`) for the system `sys`, whose inputs stay
    /// constant over the interval, ending on a step's end (nothing kept for the next call).
    /// On error, `*t` and `x` hold the last accepted point.
    pub fn integrate<const M: usize, S: OdeSystem<N, M>>(
        &mut self,
        sys: &S,
        t: &mut f64,
        x: &mut [f64; N],
        t_end: f64,
    ) -> Result<(), IntegrationError> {
        self.ahead = None;
        self.advance(sys, t, x, t_end, t_end)
    }

    /// Advances `x` from `*t` to `t_end` (> `*t`), with steps that may reach up to `horizon`
    /// (>= `t_end`, where the system stays the same): a last step that goes past `t_end` is
    /// kept in [`EmbeddedRk::ahead`] and `x` is its dense output at `t_end`.
    ///
    /// A call that starts at the time and the state where the last one stopped inside a kept
    /// step goes on from that step: the caller says, by not clearing `ahead`, that the system
    /// has not changed in between. On error, `*t` and `x` hold the last accepted point.
    pub fn advance<const M: usize, S: OdeSystem<N, M>>(
        &mut self,
        sys: &S,
        t: &mut f64,
        x: &mut [f64; N],
        t_end: f64,
        horizon: f64,
    ) -> Result<(), IntegrationError> {
        // Whether this call goes on from the kept step: nothing was set since the last one.
        let continues = self
            .ahead
            .as_ref()
            .is_some_and(|kept| kept.t_out == *t && kept.x_out == *x);
        // Inside the kept step: its dense output, updated in place (no copy of the step).
        if continues {
            if let Some(kept) = self.ahead.as_mut().filter(|kept| t_end < kept.t1) {
                *x = kept.at(t_end);
                *t = t_end;
                kept.t_out = t_end;
                kept.x_out = *x;
                return Ok(());
            }
        }
        let mut k1 = match self.ahead.take() {
            Some(kept) if continues => {
                *t = kept.t1;
                *x = kept.x1;
                kept.f1
            }
            _ => {
                self.stats.evaluations += 1;
                sys.derivatives(*t, x)
            }
        };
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
            let reach = horizon.max(t_end) - *t;
            // Past t_end the steps are those the error control asks for, whatever the
            // communication points: only the horizon bounds them. Ending at t_end, stretch
            // a step by up to 1% rather than leave a sliver before it.
            let (mut h, mut lands) = if reach > remaining {
                if h_proposed >= reach * 0.99 {
                    (reach, Some(horizon))
                } else {
                    (h_proposed, None)
                }
            } else if h_proposed < remaining * 0.99 {
                (h_proposed, None)
            } else {
                (remaining, Some(t_end))
            };
            // The smallest step that still moves the time: it depends on where the step
            // starts, never on how far the call is asked to go.
            let h_min = 16.0 * f64::EPSILON * t.abs().max(1e-3);
            let mut trial = self.attempt(sys, *t, x, &k1, h);
            let mut g1 = sys.switching(*t + h, &trial.x_new);
            let mut switched = false;
            // After a switching point: the step the error control proposed before shortening
            // the step to it, and whether the new piece starts with a fractional power.
            let (mut unshortened, mut fractional) = (0.0, false);
            if trial.error_norm.is_finite() {
                if let Some((theta, j)) = self.first_switch(sys, (*t, x, h), &g0, &g1, &mut trial) {
                    let h_switch = theta * h;
                    if h_switch > h_min && h_switch < h * (1.0 - 1e-9) {
                        // End the step just past the switching point, so that every step
                        // sees a smooth right-hand side. The estimate comes from the dense
                        // output; if it is off, the next step finds the point again.
                        unshortened = h * Self::growth(trial.error_norm).min(1.0);
                        h = h_switch;
                        lands = None;
                        trial = self.attempt(sys, *t, x, &k1, h);
                        g1 = sys.switching(*t + h, &trial.x_new);
                        switched = true;
                        // Restart short only once past the point: a step that ends a hair
                        // before it meets it again at the start of the next.
                        fractional =
                            sys.starts_fractional_power(j) && g1[j].signum() != g0[j].signum();
                    } else if h_switch <= h_min {
                        // The step starts on the switching point, within rounding: its first
                        // stage belongs to the new piece. Taken on the old one, where the
                        // right-hand side jumps, it would be off by the jump over the whole
                        // step (b1 * h * jump), and the error estimate would not see it.
                        let past: [f64; N] = std::array::from_fn(|i| x[i] + 2.0 * h_min * k1[i]);
                        let k_new = sys.derivatives(*t, &past);
                        self.stats.evaluations += 1;
                        if k_new != k1 && k_new.iter().all(|v| v.is_finite()) {
                            k1 = k_new;
                            trial = self.attempt(sys, *t, x, &k1, h);
                            g1 = sys.switching(*t + h, &trial.x_new);
                        }
                    }
                }
            }
            // NaN counts as a failed step, hence no `> 1.0`.
            let accepted = trial.error_norm <= 1.0;
            if !accepted {
                self.stats.rejected += 1;
                let factor = if trial.error_norm.is_finite() {
                    (0.9 * trial.error_norm.powf(-P::EXPONENT)).clamp(P::MIN_FACTOR, 1.0)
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
            // A step that ends at a switching point is short by the point, not by its error:
            // the next one may be as long as the step before the point would have been,
            // except after a fractional power (AFTER_SWITCH).
            let growth = Self::growth(trial.error_norm);
            let mut next = (h * if last_rejected {
                growth.min(1.0)
            } else {
                growth
            })
            .max(unshortened);
            if fractional {
                next *= AFTER_SWITCH;
            }
            let next = next.min(self.max_step);
            if switched {
                self.stats.switching_points += 1;
            }
            self.stats.accepted += 1;
            last_rejected = false;
            let t_new = lands.unwrap_or(*t + h);
            if t_new > t_end {
                // The step went past the end: keep it, and return its dense output at t_end.
                let dense = self.dense(sys, *t, x, h, &mut trial);
                let x_out = dense.at((t_end - *t) / h);
                self.ahead = Some(StepAhead {
                    t0: *t,
                    t1: t_new,
                    dense,
                    x1: trial.x_new,
                    f1: trial.f_new(),
                    t_out: t_end,
                    x_out,
                });
                *t = t_end;
                *x = x_out;
                self.next_step = next;
                return Ok(());
            }
            *t = t_new;
            *x = trial.x_new;
            k1 = trial.f_new();
            g0 = g1;
            h_proposed = next;
            if lands != Some(t_end) {
                self.next_step = next;
            } else {
                // A step cut short by the end of the interval says little about the next one.
                self.next_step = self.next_step.max(next);
            }
        }
        Ok(())
    }
}

/// The pair for a tolerance: Dopri5 above [`Integrator::DOP853_BELOW`], DOP853 from there
/// down, where its higher order needs fewer evaluations for the same accuracy.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Integrator<const N: usize> {
    Dopri5(Dopri5<N>),
    Dop853(Dop853<N>),
}

/// Calls `$body` with `$solver` bound to the pair inside an [`Integrator`].
macro_rules! each_pair {
    ($self:expr, $solver:ident => $body:expr) => {
        match $self {
            Integrator::Dopri5($solver) => $body,
            Integrator::Dop853($solver) => $body,
        }
    };
}

impl<const N: usize> Integrator<N> {
    /// Relative tolerances from this one down are DOP853's. Measured on the default case at
    /// 1 ms communication points (`cargo bench --bench native` prints the table, with the
    /// largest error of y over the points): the kinks and the |x|^1.1 of the paper's damper
    /// law cost either pair small steps at every crossing, which the order does not shorten,
    /// so DOP853 needs as few evaluations as Dopri5 for the same error only from about 1e-11
    /// (there: 313,055 evaluations for 2.7e-11 m against Dopri5's 299,204 for 3.7e-11 m at
    /// 1e-10 and 454,697 for 5.2e-12 m at 1e-11; at 1e-12 DOP853 takes 400,583 for 1.6e-12 m,
    /// Dopri5 697,070 for 6.5e-13 m). At the default 1e-8 Dopri5 reaches 2.8e-9 m with
    /// 136,439 evaluations, DOP853 8.9e-10 m with 168,770.
    pub const DOP853_BELOW: f64 = 1e-11;

    /// [`EmbeddedRk::scaled`] with the pair for `rel_tol`.
    pub fn scaled(rel_tol: f64, nominals: &[f64; N]) -> Self {
        if rel_tol <= Self::DOP853_BELOW {
            Integrator::Dop853(Dop853::scaled(rel_tol, nominals))
        } else {
            Integrator::Dopri5(Dopri5::scaled(rel_tol, nominals))
        }
    }

    pub fn name(&self) -> &'static str {
        match self {
            Integrator::Dopri5(_) => DormandPrince54::NAME,
            Integrator::Dop853(_) => DormandPrince853::NAME,
        }
    }

    pub fn stats(&self) -> Statistics {
        each_pair!(self, s => s.stats)
    }

    pub fn next_step(&self) -> f64 {
        each_pair!(self, s => s.next_step)
    }

    pub fn stats_mut(&mut self) -> &mut Statistics {
        each_pair!(self, s => &mut s.stats)
    }

    pub fn ahead_mut(&mut self) -> Option<&mut StepAhead<N>> {
        each_pair!(self, s => s.ahead.as_mut())
    }

    /// How many coefficients the pair's dense output has.
    pub fn dense_len(&self) -> usize {
        match self {
            Integrator::Dopri5(_) => DormandPrince54::DENSE_LEN,
            Integrator::Dop853(_) => DormandPrince853::DENSE_LEN,
        }
    }

    pub fn ahead(&self) -> Option<&StepAhead<N>> {
        each_pair!(self, s => s.ahead.as_ref())
    }

    /// Continues with a step size, statistics and kept step from an FMU state.
    pub fn resume(&mut self, next_step: f64, stats: Statistics, ahead: Option<StepAhead<N>>) {
        each_pair!(self, s => {
            s.next_step = next_step;
            s.stats = stats;
            s.ahead = ahead;
        })
    }

    /// Forgets the kept step: the system changed, the next call starts afresh.
    pub fn forget_ahead(&mut self) {
        each_pair!(self, s => s.ahead = None)
    }

    /// [`EmbeddedRk::integrate`].
    pub fn integrate<const M: usize, S: OdeSystem<N, M>>(
        &mut self,
        sys: &S,
        t: &mut f64,
        x: &mut [f64; N],
        t_end: f64,
    ) -> Result<(), IntegrationError> {
        each_pair!(self, s => s.integrate(sys, t, x, t_end))
    }

    /// [`EmbeddedRk::advance`].
    pub fn advance<const M: usize, S: OdeSystem<N, M>>(
        &mut self,
        sys: &S,
        t: &mut f64,
        x: &mut [f64; N],
        t_end: f64,
        horizon: f64,
    ) -> Result<(), IntegrationError> {
        each_pair!(self, s => s.advance(sys, t, x, t_end, horizon))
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

    fn tol<const N: usize>(rel: f64) -> Tolerances<N> {
        Tolerances {
            rel_tol: rel,
            abs_tol: [rel; N],
        }
    }

    /// The worst error of x(10) against cos and -sin, at each tolerance.
    fn oscillator_errors<P: RungeKuttaPair>(tolerances: &[f64]) -> Vec<(f64, Statistics)> {
        tolerances
            .iter()
            .map(|&rel| {
                let mut solver = EmbeddedRk::<2, P>::new(tol(rel));
                let (mut t, mut x) = (0.0, [1.0, 0.0]);
                solver.integrate(&Oscillator, &mut t, &mut x, 10.0).unwrap();
                assert_eq!(t, 10.0);
                let error = (x[0] - 10f64.cos()).abs().max((x[1] + 10f64.sin()).abs());
                (error, solver.stats)
            })
            .collect()
    }

    #[test]
    fn both_pairs_meet_the_tolerance_and_converge() {
        for errors in [
            oscillator_errors::<DormandPrince54>(&[1e-6, 1e-9, 1e-12]),
            oscillator_errors::<DormandPrince853>(&[1e-6, 1e-9, 1e-12]),
        ] {
            let e: Vec<f64> = errors.iter().map(|(e, _)| *e).collect();
            assert!(e[0] < 1e-4 && e[1] < 1e-7 && e[2] < 1e-10, "{errors:?}");
            assert!(e[2] < e[1] && e[1] < e[0], "{errors:?}");
        }
    }

    /// The order shows in the work: a thousand times tighter costs 10^(3/5) = 4.0 times the
    /// steps of an order-5 method and 10^(3/8) = 2.4 times those of an order-8 one.
    #[test]
    fn the_work_grows_with_the_tolerance_as_the_order_says() {
        let growth = |errors: Vec<(f64, Statistics)>| {
            errors[1].1.accepted as f64 / errors[0].1.accepted as f64
        };
        let five = growth(oscillator_errors::<DormandPrince54>(&[1e-7, 1e-10]));
        let eight = growth(oscillator_errors::<DormandPrince853>(&[1e-7, 1e-10]));
        assert!(
            (five / 10f64.powf(0.6) - 1.0).abs() < 0.15,
            "Dopri5: {five}"
        );
        assert!(
            (eight / 10f64.powf(3.0 / 8.0) - 1.0).abs() < 0.2,
            "DOP853: {eight}"
        );
    }

    /// One step's dense output against the exact solution: its local error is O(h^(q+1)) for
    /// an interpolant of order q (4 for Dopri5, 7 for DOP853).
    fn dense_output_order<P: RungeKuttaPair>(order: i32) -> f64 {
        let mut solver = EmbeddedRk::<2, P>::new(tol(1e-8));
        let x0 = [1.0, 0.0];
        let f0 = Oscillator.derivatives(0.0, &x0);
        let worst = |solver: &mut EmbeddedRk<2, P>, h: f64| {
            let mut trial = solver.attempt(&Oscillator, 0.0, &x0, &f0, h);
            let dense = solver.dense(&Oscillator, 0.0, &x0, h, &mut trial);
            (1..10)
                .map(|i| {
                    let theta = i as f64 / 10.0;
                    (dense.at(theta)[0] - (theta * h).cos()).abs()
                })
                .fold(0.0, f64::max)
        };
        let (coarse, fine) = (worst(&mut solver, 0.4), worst(&mut solver, 0.2));
        let observed = (coarse / fine).log2();
        assert!(
            observed > order as f64 + 0.7,
            "{}: error {coarse:e} at h = 0.4, {fine:e} at 0.2: order {observed}",
            P::NAME
        );
        observed
    }

    #[test]
    fn dense_outputs_have_their_order() {
        dense_output_order::<DormandPrince54>(4);
        dense_output_order::<DormandPrince853>(7);
    }

    /// An oscillator (x0, x1) = (cos t, -sin t), and x2' = (t - 1)^1.1 from t = 1, 0 before:
    /// a right-hand side that starts with a fractional power at its switching point, as the
    /// damper law of eq. (4) after a zero stroke, while the oscillator bounds the steps.
    struct Onset;
    impl OdeSystem<3, 1> for Onset {
        fn derivatives(&self, t: f64, x: &[f64; 3]) -> [f64; 3] {
            [x[1], -x[0], (t - 1.0).max(0.0).powf(1.1)]
        }
        fn switching(&self, t: f64, _x: &[f64; 3]) -> [f64; 1] {
            [t - 1.0]
        }
    }

    /// After the switching point the first step is short (`AFTER_SWITCH`), so the embedded
    /// estimate, which sees about 1/18 of the error of a step from the point, is not trusted
    /// with a long one: the solution meets the tolerance at every point.
    #[test]
    fn a_fractional_power_after_a_switching_point_meets_the_tolerance() {
        for rel in [1e-6, 1e-8, 1e-10, 1e-12] {
            let mut solver = Integrator::scaled(rel, &[1.0; 3]);
            let points = across(&mut solver, &Onset, [1.0, 0.0, 0.0], 0.01, 3.0);
            let worst = points
                .iter()
                .enumerate()
                .map(|(k, x)| {
                    let t = (k + 1) as f64 * 0.01;
                    (x[2] - (t - 1.0).max(0.0).powf(2.1) / 2.1).abs()
                })
                .fold(0.0, f64::max);
            assert!(worst < 10.0 * rel, "{}: error {worst:e}", solver.name());
        }
    }

    /// x' = -1 while x > 0, -2 below: a kink at x = 0, reached at t = 1 from x = 1.
    struct Kink;
    impl OdeSystem<1, 1> for Kink {
        fn derivatives(&self, _t: f64, x: &[f64; 1]) -> [f64; 1] {
            [if x[0] > 0.0 { -1.0 } else { -2.0 }]
        }
        fn switching(&self, _t: f64, x: &[f64; 1]) -> [f64; 1] {
            [x[0]]
        }
    }

    fn kink_is_located<P: RungeKuttaPair>() {
        let mut solver = EmbeddedRk::<1, P>::new(tol(1e-8));
        let (mut t, mut x) = (0.0, [1.0]);
        solver.integrate(&Kink, &mut t, &mut x, 3.0).unwrap();
        // Exact: x = 1 - t until t = 1, then x = -2 (t - 1).
        let s = solver.stats;
        assert!(
            (x[0] + 4.0).abs() < 1e-9,
            "{}: x(3) = {}, {s:?}",
            P::NAME,
            x[0]
        );
        // The kink is approached by a few shortened steps, not by a cascade of rejections.
        assert!(
            s.switching_points >= 1 && s.rejected <= 5,
            "{}: {s:?}",
            P::NAME
        );
    }

    #[test]
    fn switching_point_is_located_by_both_pairs() {
        kink_is_located::<DormandPrince54>();
        kink_is_located::<DormandPrince853>();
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
        let mut solver = Integrator::scaled(1e-8, &[1.0]);
        let (mut t, mut x) = (0.0, [1.0]);
        let result = solver.integrate(&Blowup, &mut t, &mut x, 2.0);
        assert!(result.is_err(), "{result:?}");
        assert!(t < 1.0 + 1e-6 && x[0].is_finite(), "t = {t}, x = {x:?}");
    }

    /// Communication points every `dt` up to `t_end`, each call going on from the step kept
    /// by the last one; returns the states at the points and the statistics.
    fn across<const N: usize, const M: usize, S: OdeSystem<N, M>>(
        solver: &mut Integrator<N>,
        sys: &S,
        x0: [f64; N],
        dt: f64,
        t_end: f64,
    ) -> Vec<[f64; N]> {
        let (mut t, mut x) = (0.0, x0);
        let n = (t_end / dt).round() as usize;
        (1..=n)
            .map(|k| {
                solver
                    .advance(sys, &mut t, &mut x, k as f64 * dt, f64::INFINITY)
                    .unwrap();
                x
            })
            .collect()
    }

    /// Stepping across communication points meets the tolerance at every point, with far
    /// fewer steps than ending a step at each, and calls inside a kept step cost nothing.
    #[test]
    fn communication_points_inside_steps_are_interpolated() {
        for rel in [1e-5, 1e-12] {
            let mut solver = Integrator::scaled(rel, &[1.0, 1.0]);
            let points = across(&mut solver, &Oscillator, [1.0, 0.0], 1e-3, 10.0);
            let worst = points
                .iter()
                .enumerate()
                .map(|(k, x)| (x[0] - ((k + 1) as f64 * 1e-3).cos()).abs())
                .fold(0.0, f64::max);
            assert!(worst < 100.0 * rel, "{}: {worst:e}", solver.name());
            let s = solver.stats();
            assert!(s.accepted < 1000, "{}: {s:?}", solver.name());
            // Evaluations: the steps' stages and three per kept step's dense output, never one
            // per communication point.
            assert!(s.evaluations < 20 * (s.accepted + s.rejected), "{s:?}");
        }
    }

    /// A copy of the integrator taken between two calls, inside a step kept beyond the
    /// communication point (what an FMU state captures), continues exactly as the run that
    /// was never interrupted: the same states at every later point, bit for bit.
    #[test]
    fn a_copy_inside_a_kept_step_repeats_the_run() {
        // Communication points every millisecond, the first inside the first step.
        let points: Vec<f64> = (0..2000).map(|k| 0.0123 + k as f64 * 1e-3).collect();
        type Run = (Integrator<2>, f64, [f64; 2]);
        let from = |(mut s, mut t, mut x): Run, first: usize| -> (Vec<[f64; 2]>, Run) {
            let states = points[first..]
                .iter()
                .map(|&point| {
                    s.advance(&Oscillator, &mut t, &mut x, point, 5.0).unwrap();
                    x
                })
                .collect();
            (states, (s, t, x))
        };
        let start: Run = (Integrator::scaled(1e-9, &[1.0, 1.0]), 0.0, [1.0, 0.0]);
        let (uninterrupted, _) = from(start, 0);
        // The same run stopped at the 1000th point, copied there (as an FMU state copies
        // the integrator) and continued from the copy.
        let (mut s, mut t, mut x) = start;
        for &point in &points[..1000] {
            s.advance(&Oscillator, &mut t, &mut x, point, 5.0).unwrap();
        }
        let copy: Run = (s, t, x);
        assert!(
            copy.0.ahead().is_some(),
            "the copy is taken inside a kept step"
        );
        let (continued, _) = from(copy, 1000);
        assert_eq!(continued, uninterrupted[1000..]);
        // Through its numbers (a serialized FMU state) the kept step is the same.
        let kept = copy.0.ahead().unwrap();
        assert_eq!(StepAhead::from_numbers(&kept.to_numbers()), Ok(*kept));
    }

    /// The horizon bounds the kept step; a caller that moved the state starts afresh.
    #[test]
    fn the_horizon_and_a_moved_state_are_respected() {
        let mut solver = Integrator::scaled(1e-9, &[1.0, 1.0]);
        let (mut t, mut x) = (0.0, [1.0, 0.0]);
        solver
            .advance(&Oscillator, &mut t, &mut x, 0.5, 0.5004)
            .unwrap();
        assert_eq!(t, 0.5);
        assert!(solver.ahead().is_none_or(|a| a.t1 <= 0.5004));
        let mut solver = Integrator::scaled(1e-9, &[1.0, 1.0]);
        let (mut t, mut x) = (0.0, [1.0, 0.0]);
        solver
            .advance(&Oscillator, &mut t, &mut x, 0.01, f64::INFINITY)
            .unwrap();
        let before = solver.stats();
        x[0] += 1e-3;
        solver
            .advance(&Oscillator, &mut t, &mut x, 0.011, f64::INFINITY)
            .unwrap();
        assert!(solver.stats().evaluations > before.evaluations, "restarted");
        assert!((x[0] - (0.011f64.cos() + 1e-3 * 0.001f64.cos())).abs() < 1e-8);
    }

    /// The kink is located when it lies inside a kept step, and the solution is the exact one
    /// at every communication point.
    #[test]
    fn kinks_are_located_across_communication_points() {
        for rel in [1e-5, 1e-12] {
            let mut solver = Integrator::scaled(rel, &[1.0]);
            let points = across(&mut solver, &Kink, [1.0], 0.01, 3.0);
            for (k, x) in points.iter().enumerate() {
                let t = (k + 1) as f64 * 0.01;
                let exact = if t <= 1.0 { 1.0 - t } else { -2.0 * (t - 1.0) };
                assert!(
                    (x[0] - exact).abs() < 1e-9,
                    "{}: t = {t} x {} exact {exact}",
                    solver.name(),
                    x[0]
                );
            }
            assert!(solver.stats().switching_points >= 1);
        }
    }

    /// The pair follows the tolerance.
    #[test]
    fn tight_tolerances_get_the_eighth_order_pair() {
        let name = |tol| Integrator::scaled(tol, &[1.0]).name();
        assert_eq!(name(1e-12), DormandPrince853::NAME);
        assert_eq!(name(1e-11), DormandPrince853::NAME);
        assert_eq!(name(1e-10), DormandPrince54::NAME);
    }
}
