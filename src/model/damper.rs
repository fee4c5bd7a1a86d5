//! The general damper law of eq. (4).

use serde::{Deserialize, Serialize};

use super::sgn;

/// `base^exponent` for `base >= 0`, the exponents the paper uses (1, 2) without `powf`,
/// which costs more than the rest of the right-hand side.
fn power(base: f64, exponent: f64) -> f64 {
    if exponent == 1.0 {
        base
    } else if exponent == 2.0 {
        base * base
    } else {
        base.powf(exponent)
    }
}

/// Coefficients of eq. (4):
/// `F(x, xd) = c*xd + a*|x|^alpha * (1 + eps*sgn(x*xd)) * |xd|^beta * sgn(xd)`,
/// where `x` is the damper stroke and `xd` its rate.
///
/// The four laws of the paper are special cases: none (`c = a = 0`), linear viscous (eq. 5,
/// `a = 0`), power law (eq. 6, `c = 0`, `eps = 0`) and displacement-dependent (`eps != 0`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DamperLaw {
    /// Linear viscous coefficient `c` [N s/m].
    pub c: f64,
    /// Coefficient `a` of the nonlinear term [N (s/m)^beta / m^alpha].
    pub a: f64,
    /// Stroke exponent `alpha` [-].
    pub alpha: f64,
    /// Velocity exponent `beta` [-].
    pub beta: f64,
    /// Asymmetry `eps` between strokes away from (x*xd > 0) and towards the centre [-].
    pub eps: f64,
}

impl DamperLaw {
    /// No damper at all: eq. (3) reduces to eq. (2).
    pub const NONE: DamperLaw = DamperLaw {
        c: 0.0,
        a: 0.0,
        alpha: 0.0,
        beta: 1.0,
        eps: 0.0,
    };

    /// Linear viscous damper, eq. (5).
    pub const fn linear(c: f64) -> DamperLaw {
        DamperLaw {
            c,
            a: 0.0,
            alpha: 0.0,
            beta: 1.0,
            eps: 0.0,
        }
    }

    /// The paper's displacement-dependent characteristic (section 3): c = 500, a = 6e8,
    /// alpha = 1.1, beta = 2, eps = 1.
    pub const PAPER_DISPLACEMENT_DEPENDENT: DamperLaw = DamperLaw {
        c: 500.0,
        a: 6e8,
        alpha: 1.1,
        beta: 2.0,
        eps: 1.0,
    };

    /// Damper force for stroke `x` [m] and stroke rate `xd` [m/s], eq. (4).
    pub fn force(&self, x: f64, xd: f64) -> f64 {
        let viscous = self.c * xd;
        if self.a == 0.0 || xd == 0.0 {
            return viscous;
        }
        let asymmetry = 1.0 + self.eps * sgn(x * xd);
        if asymmetry == 0.0 {
            // eps = 1 towards the centre (the paper's law half of the time): no powers to
            // take, and they cost more than the rest of the right-hand side.
            return viscous;
        }
        // powf(0, 0) = 1, so alpha = 0 gives the pure power law of eq. (6) at any stroke.
        let shape = power(x.abs(), self.alpha) * asymmetry;
        viscous + self.a * shape * power(xd.abs(), self.beta) * sgn(xd)
    }

    /// Partial derivatives `(dF/dx, dF/dxd)` of eq. (4) on the smooth piece containing
    /// `(x, xd)`. Where the law has a kink or an infinite slope (zero stroke or zero rate,
    /// exponents at or below one) the nonlinear term contributes 0: the derivative is not
    /// defined there, and 0 keeps a Newton iteration of the master finite.
    pub fn partials(&self, x: f64, xd: f64) -> (f64, f64) {
        if self.a == 0.0 || xd == 0.0 {
            let at_rest_slope = if xd == 0.0 && self.beta == 1.0 {
                self.a * x.abs().powf(self.alpha)
            } else {
                0.0
            };
            return (0.0, self.c + at_rest_slope);
        }
        let g = 1.0 + self.eps * sgn(x * xd);
        let rate = power(xd.abs(), self.beta);
        let d_dx = if x == 0.0 || self.alpha == 0.0 {
            0.0
        } else {
            self.a * self.alpha * power(x.abs(), self.alpha - 1.0) * sgn(x) * g * rate * sgn(xd)
        };
        let d_dxd = self.c
            + self.a
                * power(x.abs(), self.alpha)
                * g
                * self.beta
                * power(xd.abs(), self.beta - 1.0);
        (d_dx, d_dxd)
    }

    /// Power `F * xd` dissipated by one damper [W]; never negative while |eps| <= 1.
    pub fn power(&self, x: f64, xd: f64) -> f64 {
        self.force(x, xd) * xd
    }

    /// Slope dF/dxd of the law at x = xd = 0, the damping seen by the linearised system.
    ///
    /// The nonlinear term is of order alpha + beta in the motion, so it enters the
    /// linearisation only when alpha = 0 and beta = 1 (and then only symmetric, eps = 0;
    /// with eps != 0 the law has a kink there and the mean slope `a` is used).
    pub fn linear_slope(&self) -> f64 {
        if self.alpha == 0.0 && self.beta == 1.0 {
            self.c + self.a
        } else {
            self.c
        }
    }
}
