//! Beyond the paper's small motions (issue 12): creep forces that saturate at the friction
//! limit, and the flange contact. Pure functions of the creepages and the lateral position;
//! the wheelset's equations choose them through its parameters.

use super::sgn;

/// The Johnson-Vermeulen cubic: `phi(u) = u - u^2/3 + u^3/27` for `u < 3`, and 1 for
/// `u >= 3`, where `u` is the linear creep force over the friction limit.
pub fn johnson_vermeulen(u: f64) -> f64 {
    if u < 3.0 {
        u - u * u / 3.0 + u * u * u / 27.0
    } else {
        1.0
    }
}

/// The factor `phi(u)/u` that scales the linear creep forces, with its derivative by `u`:
/// `1 - u/3 + u^2/27` and `-1/3 + 2u/27` below 3, `1/u` and `-1/u^2` above. Both agree at
/// `u = 3` (1/3 and -1/9), so the forces are continuously differentiable there.
pub fn saturation(u: f64) -> (f64, f64) {
    if u < 3.0 {
        (1.0 - u / 3.0 + u * u / 27.0, -1.0 / 3.0 + 2.0 * u / 27.0)
    } else {
        (1.0 / u, -1.0 / (u * u))
    }
}

/// Creep forces on one wheel [N] with the saturated law: the linear forces of eq. (1),
/// `chi*Q*xi_i`, scaled by `phi(u)/u` with `u = chi*Q*|xi| / (mu*N)`, `N = Q/2` the normal
/// load of one wheel. As `u -> 0` this is eq. (1); for `u >= 3` the resultant is `mu*N`.
/// `xi = (xi_x, xi_y)` are the creepages of eq. (1).
pub fn saturated_creep(chi: f64, q: f64, mu: f64, xi: [f64; 2]) -> [f64; 2] {
    let linear = [chi * q * xi[0], chi * q * xi[1]];
    let u = chi * q * xi[0].hypot(xi[1]) / (mu * q / 2.0);
    let (scale, _) = saturation(u);
    [linear[0] * scale, linear[1] * scale]
}

/// The lateral force of the flange on the wheelset [N]: `-k0*(|y_r| - delta)*sgn(y_r)`
/// beyond the clearance `delta`, 0 within it; `y_r = y - track_y` is the position relative
/// to the rails. `k0 = 0` is no flange.
pub fn flange_force(k0: f64, delta: f64, y_r: f64) -> f64 {
    let penetration = y_r.abs() - delta;
    if k0 == 0.0 || penetration <= 0.0 {
        0.0
    } else {
        -k0 * penetration * sgn(y_r)
    }
}

/// The derivative of [`flange_force`] by `y_r`: `-k0` in contact, 0 in the dead band.
pub fn flange_stiffness(k0: f64, delta: f64, y_r: f64) -> f64 {
    if y_r.abs() > delta {
        -k0
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CHI: f64 = 100.0;
    const Q: f64 = 75e3;
    const MU: f64 = 0.3;
    /// mu*N for one wheel.
    const LIMIT: f64 = MU * Q / 2.0;

    #[test]
    fn small_creepages_give_eq_1_up_to_the_cubics_first_order_term() {
        for xi in [[1e-7, 0.0], [0.0, -2e-7], [3e-7, 4e-7]] {
            let linear = [CHI * Q * xi[0], CHI * Q * xi[1]];
            let u = CHI * Q * f64::hypot(xi[0], xi[1]) / LIMIT;
            let t = saturated_creep(CHI, Q, MU, xi);
            for i in 0..2 {
                // T = linear*(1 - u/3 + u^2/27): the deviation is the first-order term.
                assert!(
                    (t[i] - linear[i] * (1.0 - u / 3.0)).abs() <= linear[i].abs() * u * u / 20.0
                );
                assert!((t[i] - linear[i]).abs() <= linear[i].abs() * u / 2.9);
            }
        }
        assert_eq!(saturated_creep(CHI, Q, MU, [0.0, 0.0]), [0.0, 0.0]);
    }

    #[test]
    fn beyond_u_3_the_resultant_is_exactly_the_friction_limit() {
        for xi in [[0.01, 0.0], [-0.003, 0.004], [1e-3, -5e-3]] {
            let u = CHI * Q * f64::hypot(xi[0], xi[1]) / LIMIT;
            assert!(u >= 3.0, "u = {u}");
            let t = saturated_creep(CHI, Q, MU, xi);
            assert!((t[0].hypot(t[1]) - LIMIT).abs() <= 1e-9 * LIMIT);
            // Along the creepage, opposite to nothing: the direction of eq. (1).
            assert!(t[0] * xi[0] >= 0.0 && t[1] * xi[1] >= 0.0);
        }
    }

    #[test]
    fn the_cubic_meets_the_limit_smoothly_and_its_derivative_is_right() {
        assert_eq!(johnson_vermeulen(3.0), 1.0);
        assert!((johnson_vermeulen(3.0 - 1e-9) - 1.0).abs() < 1e-12);
        let (below, slope_below) = saturation(3.0 - 1e-12);
        let (above, slope_above) = saturation(3.0);
        assert!((below - above).abs() < 1e-12 && (slope_below - slope_above).abs() < 1e-11);
        for u in [0.0, 0.5, 1.7, 2.9, 3.5, 10.0] {
            let h = 1e-6;
            let fd = (saturation(u + h).0 - saturation(u - h).0) / (2.0 * h);
            assert!((fd - saturation(u).1).abs() < 1e-8, "u = {u}");
            // phi is u * scale.
            assert!((johnson_vermeulen(u) - u * saturation(u).0).abs() < 1e-12);
        }
    }

    #[test]
    fn the_flange_pushes_back_on_both_sides_and_not_within_the_clearance() {
        let (k0, delta) = (1.823e7, 9.1e-3);
        for y in [0.0, 0.005, -0.009, 9.1e-3, -9.1e-3] {
            assert_eq!(flange_force(k0, delta, y), 0.0, "dead band at {y}");
            assert_eq!(flange_stiffness(k0, delta, y), 0.0);
        }
        assert!((flange_force(k0, delta, 0.0101) - (-k0 * 1e-3)).abs() < 1e-6);
        assert!((flange_force(k0, delta, -0.0101) - k0 * 1e-3).abs() < 1e-6);
        assert_eq!(flange_stiffness(k0, delta, 0.01), -k0);
        assert_eq!(flange_force(0.0, delta, 0.05), 0.0, "no flange");
        // Continuous at the clearance, and linear beyond it.
        let f = |y: f64| flange_force(k0, delta, y);
        assert!(f(delta + 1e-12).abs() < 1e-4);
        assert!((f(delta + 2e-3) - 2.0 * f(delta + 1e-3)).abs() < 1e-6);
    }
}
