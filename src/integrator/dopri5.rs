//! Dormand & Prince's 5(4) pair, the method of the project's loose tolerances.
//!
//! J. R. Dormand, P. J. Prince, "A family of embedded Runge-Kutta formulae", J. Comput. Appl.
//! Math. 6 (1980), the pair RK5(4)7M, with the dense output of order 4 of Hairer, Norsett &
//! Wanner, Solving ODEs I, section II.6. `tests` checks their order conditions.

use super::{Dense, RungeKuttaPair};

/// The DOPRI5 pair: 6 stages, the 7th is the derivative at the step's end (reused as the next
/// step's first); the dense output needs no more.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DormandPrince54;

/// Nodes c_i of the six stages and of stage 7 (the step's end).
const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
/// Lower triangle of the coefficients a_ij; row 7 is the weights b_j of the 5th-order solution.
const A: [&[f64]; 7] = [
    &[],
    &[1.0 / 5.0],
    &[3.0 / 40.0, 9.0 / 40.0],
    &[44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0],
    &[
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
    ],
    &[
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
    ],
    &[
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// Differences between the 5th- and the embedded 4th-order weights, over the seven stages.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];
/// The coefficient of the 4th-order dense output that is not fixed by the end points.
const D: [f64; 7] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];

impl RungeKuttaPair for DormandPrince54 {
    const NAME: &'static str = "Dormand-Prince 5(4)";
    const ORDER: i32 = 5;
    const EXPONENT: f64 = 1.0 / 5.0;
    const MIN_FACTOR: f64 = 0.2;
    const MAX_FACTOR: f64 = 5.0;
    const STAGES: usize = 6;
    const DENSE_STAGES: usize = 0;
    const DENSE_LEN: usize = 4;
    type Stages<const N: usize> = [[f64; N]; 7];

    fn zero_stages<const N: usize>() -> [[f64; N]; 7] {
        [[0.0; N]; 7]
    }

    const NODES: &'static [f64] = &C;
    const COEFFICIENTS: &'static [&'static [f64]] = &A;

    fn error_norm<const N: usize>(k: &[[f64; N]], h: f64, scale: &[f64; N]) -> f64 {
        let sum: f64 = (0..N)
            .map(|i| {
                let e: f64 = E.iter().zip(k).map(|(e, kj)| e * kj[i]).sum();
                (h * e / scale[i]).powi(2)
            })
            .sum();
        (sum / N as f64).sqrt()
    }

    fn dense_coefficients<const N: usize>(
        k: &[[f64; N]],
        h: f64,
        x0: &[f64; N],
        x1: &[f64; N],
    ) -> Dense<N> {
        let mut dense = Dense::new(*x0, Self::DENSE_LEN);
        for i in 0..N {
            let dx = x1[i] - x0[i];
            let bspl = h * k[0][i] - dx;
            dense.c[0][i] = dx;
            dense.c[1][i] = bspl;
            dense.c[2][i] = dx - h * k[6][i] - bspl;
            dense.c[3][i] = h * D.iter().zip(k).map(|(d, kj)| d * kj[i]).sum::<f64>();
        }
        dense
    }
}

#[cfg(test)]
mod tests {
    use super::super::order_conditions::{assert_dense_output_order, nodes_are_row_sums, Trees};
    use super::*;

    #[test]
    fn the_tableau_has_order_five_and_its_estimate_four() {
        assert!(nodes_are_row_sums(&A, &C));
        let trees = Trees::new(&A, 7);
        let b = A[6].to_vec();
        assert_eq!(trees.order(&b, 1.0), 5);
        let mut b7 = b.clone();
        b7.push(0.0);
        let fourth: Vec<f64> = b7.iter().zip(E).map(|(b, e)| b - e).collect();
        assert_eq!(trees.order(&fourth, 1.0), 4);
    }

    #[test]
    fn the_dense_output_has_order_four() {
        assert_dense_output_order::<DormandPrince54, 7>(&A, 6, A[6], 4);
    }
}
