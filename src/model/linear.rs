//! Linearisation about the centred position and the linear critical speed.

use nalgebra::{DMatrix, Matrix4, Schur};

use super::WheelsetParams;

/// State matrix of the linearised eq. (3) for the states `[y, yd, psi, psid]`, with the frame
/// fixed, at speed `v`. Dampers enter through their slope at rest (see
/// [`DamperLaw::linear_slope`](super::DamperLaw::linear_slope)).
pub fn state_matrix(p: &WheelsetParams, v: f64) -> Matrix4<f64> {
    let two_chi_q = 2.0 * p.chi * p.q;
    let cy = p.damper_y.linear_slope();
    let cx = p.damper_x.linear_slope();
    let b2 = p.b * p.b;
    Matrix4::new(
        0.0,
        1.0,
        0.0,
        0.0,
        -2.0 * p.ky / p.m0,
        -(two_chi_q / v + 2.0 * cy) / p.m0,
        two_chi_q / p.m0,
        0.0,
        0.0,
        0.0,
        0.0,
        1.0,
        -two_chi_q * p.e * p.lambda / (p.r * p.i0z),
        0.0,
        -2.0 * b2 * p.kx / p.i0z,
        -(two_chi_q * p.e * p.e / v + 2.0 * b2 * cx) / p.i0z,
    )
}

/// Iterations allowed to the Schur decomposition: a 4x4 matrix converges in a few dozen;
/// nalgebra's default (no limit) can loop forever on a matrix with absurd entries.
const SCHUR_MAX_ITERATIONS: usize = 10_000;

/// Largest real part of the eigenvalues of a square matrix, or NaN if they cannot be
/// computed (non-finite entries, no convergence). nalgebra's Schur form first; where it does
/// not converge, the Francis iteration with exceptional shifts of
/// [`super::eigenvalues`]: nalgebra's has none, and on the vehicle's state matrix (30 x 30,
/// whose two bogies give pairs of nearly equal eigenvalues) it stalls at some speeds of the
/// scan, at chi = 100 with yaw dampers at 12 of its 155, some not converged after 5 million
/// iterations.
pub fn largest_real_part(matrix: DMatrix<f64>) -> f64 {
    if !matrix.iter().all(|x| x.is_finite()) {
        return f64::NAN;
    }
    let largest = |values: &mut dyn Iterator<Item = f64>| values.fold(f64::NEG_INFINITY, f64::max);
    match Schur::try_new(matrix.clone(), f64::EPSILON, SCHUR_MAX_ITERATIONS) {
        Some(schur) => largest(&mut schur.complex_eigenvalues().iter().map(|l| l.re)),
        None => match super::eigenvalues::eigenvalues(matrix) {
            Some(values) => largest(&mut values.iter().map(|l| l.re)),
            None => f64::NAN,
        },
    }
}

/// Largest real part of the eigenvalues of the linearised system at speed `v` [1/s], or NaN
/// if they cannot be computed.
pub fn spectral_abscissa(p: &WheelsetParams, v: f64) -> f64 {
    let a = state_matrix(p, v);
    largest_real_part(DMatrix::from_column_slice(4, 4, a.as_slice()))
}

/// Lowest speed scanned for the critical speed [m/s].
pub const SCAN_MIN_SPEED: f64 = 0.5;
/// Highest speed scanned for the critical speed [m/s]; above it `v_crit_linear` is infinite.
pub const SCAN_MAX_SPEED: f64 = 2000.0;

/// Critical speed of the linearised system: the lowest speed at which an eigenvalue crosses
/// into the right half-plane.
pub fn critical_speed(p: &WheelsetParams) -> f64 {
    first_unstable_speed(|v| spectral_abscissa(p, v))
}

/// The lowest speed at which `spectral_abscissa(v)` turns positive: a geometric scan from
/// [`SCAN_MIN_SPEED`] and a bisection to machine precision. Infinite if it stays negative up
/// to [`SCAN_MAX_SPEED`], 0 if already positive at the lowest speed, NaN if the eigenvalues
/// cannot be computed at the ends of the scan or at any speed it looks at (a speed whose
/// eigenvalues are unknown cannot be counted as stable). Shared by the wheelset, the bogie
/// and the vehicle.
pub fn first_unstable_speed(spectral_abscissa: impl Fn(f64) -> f64) -> f64 {
    let unstable = |v: f64| {
        let sigma = spectral_abscissa(v);
        (!sigma.is_nan()).then_some(sigma > 0.0)
    };
    let (Some(at_low), Some(at_high)) = (unstable(SCAN_MIN_SPEED), unstable(SCAN_MAX_SPEED)) else {
        return f64::NAN;
    };
    if at_low {
        return 0.0;
    }
    let mut lo = SCAN_MIN_SPEED;
    let mut hi = loop {
        let next = lo * 1.05;
        if next > SCAN_MAX_SPEED {
            if at_high {
                break SCAN_MAX_SPEED;
            }
            return f64::INFINITY;
        }
        match unstable(next) {
            None => return f64::NAN,
            Some(true) => break next,
            Some(false) => lo = next,
        }
    };
    while hi - lo > 1e-13 * hi {
        let mid = 0.5 * (lo + hi);
        match unstable(mid) {
            None => return f64::NAN,
            Some(true) => hi = mid,
            Some(false) => lo = mid,
        }
    }
    0.5 * (lo + hi)
}

/// Eq. (8), first factor: the critical pulsation of the undamped wheelset [rad/s], written as
/// the paper does with `I0z = m0*e^2`.
pub fn omega_c_formula8(p: &WheelsetParams) -> f64 {
    (p.kx * p.b * p.b / (p.m0 * p.e * p.e) + p.ky / p.m0).sqrt()
}

/// Eq. (8), full form: `omega_c / sqrt(lambda/(e*r) - omega_c^4*(m0/(2*chi*Q))^2)` [m/s].
/// Infinite when the radicand is not positive (the formula then predicts no instability).
pub fn critical_speed_formula8(p: &WheelsetParams) -> f64 {
    let w = omega_c_formula8(p);
    let ratio = p.m0 / (2.0 * p.chi * p.q);
    let radicand = p.lambda / (p.e * p.r) - w.powi(4) * ratio * ratio;
    if radicand > 0.0 {
        w / radicand.sqrt()
    } else {
        f64::INFINITY
    }
}

/// Eq. (8), approximate form: `omega_c * sqrt(e*r/lambda)` [m/s].
pub fn critical_speed_formula8_approx(p: &WheelsetParams) -> f64 {
    if p.lambda > 0.0 {
        omega_c_formula8(p) * (p.e * p.r / p.lambda).sqrt()
    } else {
        f64::INFINITY
    }
}
