//! Eigenvalues of a real square matrix by the Francis double-shift QR iteration on its
//! Hessenberg form, with exceptional shifts: the fallback of [`super::linear`] where
//! nalgebra's Schur iteration, which has no exceptional shifts, stalls (the vehicle's state
//! matrix at some speeds: its two bogies give pairs of nearly equal eigenvalues). The
//! algorithm is the classical one (Francis 1961; Golub & Van Loan, "Matrix Computations",
//! section 7.5), eigenvalues only: no Schur vectors are accumulated.

use nalgebra::{Complex, DMatrix};

/// Iterations allowed per eigenvalue (or pair) before giving up.
const ITERATIONS_PER_EIGENVALUE: usize = 60;
/// Every this many iterations without deflation the shift is replaced by an exceptional
/// one, which breaks the cycles a plain Francis shift can enter.
const EXCEPTIONAL_AFTER: usize = 10;

/// The eigenvalues of `matrix` (any order), or None if the iteration does not converge.
pub fn eigenvalues(matrix: DMatrix<f64>) -> Option<Vec<Complex<f64>>> {
    let n = matrix.nrows();
    assert_eq!(n, matrix.ncols(), "a square matrix");
    if n == 0 {
        return Some(vec![]);
    }
    let mut h = matrix.hessenberg().h();
    let norm: f64 = h.iter().map(|x| x.abs()).sum();
    let mut found = Vec::with_capacity(n);
    // The active block is rows and columns low..=high; `shifted` is the sum of the
    // exceptional shifts subtracted from its diagonal so far.
    let mut high = n as isize - 1;
    let mut shifted = 0.0;
    while high >= 0 {
        let hi = high as usize;
        let mut iterations = 0;
        loop {
            let low = deflation_point(&mut h, hi, norm);
            let x = h[(hi, hi)];
            if low == hi {
                found.push(Complex::new(x + shifted, 0.0));
                high -= 1;
                break;
            }
            let y = h[(hi - 1, hi - 1)];
            let w = h[(hi, hi - 1)] * h[(hi - 1, hi)];
            if low + 1 == hi {
                found.extend(two_by_two(x, y, w, shifted));
                high -= 2;
                break;
            }
            if iterations == ITERATIONS_PER_EIGENVALUE {
                return None;
            }
            let (mut x, mut y, mut w) = (x, y, w);
            if iterations > 0 && iterations % EXCEPTIONAL_AFTER == 0 {
                shifted += x;
                for i in 0..=hi {
                    h[(i, i)] -= x;
                }
                let s = h[(hi, hi - 1)].abs() + h[(hi - 1, hi - 2)].abs();
                x = 0.75 * s;
                y = x;
                w = -0.4375 * s * s;
            }
            iterations += 1;
            double_shift_step(&mut h, low, hi, x, y, w);
        }
    }
    Some(found)
}

/// The start of the trailing unreduced block ending at `hi`: the largest `l` whose
/// subdiagonal entry h[l][l-1] is negligible (set to zero), 0 if none is.
fn deflation_point(h: &mut DMatrix<f64>, hi: usize, norm: f64) -> usize {
    let mut l = hi;
    while l >= 1 {
        let mut s = h[(l - 1, l - 1)].abs() + h[(l, l)].abs();
        if s == 0.0 {
            s = norm;
        }
        if h[(l, l - 1)].abs() <= f64::EPSILON * s {
            h[(l, l - 1)] = 0.0;
            return l;
        }
        l -= 1;
    }
    0
}

/// The eigenvalues of the trailing 2 x 2 block [[y, b], [c, x]] with w = b c, plus `shifted`.
fn two_by_two(x: f64, y: f64, w: f64, shifted: f64) -> [Complex<f64>; 2] {
    let p = 0.5 * (y - x);
    let q = p * p + w;
    let z = q.abs().sqrt();
    let centre = x + shifted;
    if q >= 0.0 {
        // Real: the larger root from the sum of like signs, the other from their product.
        let z = p + z.copysign(p);
        let first = centre + z;
        let second = if z != 0.0 { centre - w / z } else { first };
        [Complex::new(first, 0.0), Complex::new(second, 0.0)]
    } else {
        [Complex::new(centre + p, z), Complex::new(centre + p, -z)]
    }
}

/// One Francis double-shift QR step on the unreduced block low..=hi, with the shifts the
/// roots of t^2 - (x + y) t + (x y - w): Householder reflections of three rows chase the
/// bulge down the block.
fn double_shift_step(h: &mut DMatrix<f64>, low: usize, hi: usize, x: f64, y: f64, w: f64) {
    // The first column of (H - s1)(H - s2), scaled; start at the lowest row m >= low from
    // which the bulge can start without disturbing the entry above (two small subdiagonals).
    let mut m = hi - 2;
    let (mut p, mut q, mut r);
    loop {
        let z = h[(m, m)];
        let (rr, ss) = (x - z, y - z);
        p = (rr * ss - w) / h[(m + 1, m)] + h[(m, m + 1)];
        q = h[(m + 1, m + 1)] - z - rr - ss;
        r = h[(m + 2, m + 1)];
        let scale = p.abs() + q.abs() + r.abs();
        p /= scale;
        q /= scale;
        r /= scale;
        if m == low {
            break;
        }
        let u = h[(m, m - 1)].abs() * (q.abs() + r.abs());
        let v = p.abs() * (h[(m - 1, m - 1)].abs() + z.abs() + h[(m + 1, m + 1)].abs());
        if u <= f64::EPSILON * v {
            break;
        }
        m -= 1;
    }
    for i in m + 2..=hi {
        h[(i, i - 2)] = 0.0;
        if i != m + 2 {
            h[(i, i - 3)] = 0.0;
        }
    }
    for k in m..hi {
        let last = k + 1 == hi;
        let mut scale = 0.0;
        if k != m {
            p = h[(k, k - 1)];
            q = h[(k + 1, k - 1)];
            r = if last { 0.0 } else { h[(k + 2, k - 1)] };
            scale = p.abs() + q.abs() + r.abs();
            if scale != 0.0 {
                p /= scale;
                q /= scale;
                r /= scale;
            }
        }
        let s = (p * p + q * q + r * r).sqrt().copysign(p);
        if s == 0.0 {
            continue;
        }
        if k == m {
            if low != m {
                h[(k, k - 1)] = -h[(k, k - 1)];
            }
        } else {
            h[(k, k - 1)] = -s * scale;
        }
        p += s;
        let (vx, vy, vz) = (p / s, q / s, r / s);
        let (q, r) = (q / p, r / p);
        for j in k..=hi {
            let mut t = h[(k, j)] + q * h[(k + 1, j)];
            if !last {
                t += r * h[(k + 2, j)];
                h[(k + 2, j)] -= t * vz;
            }
            h[(k + 1, j)] -= t * vy;
            h[(k, j)] -= t * vx;
        }
        for i in low..=hi.min(k + 3) {
            let mut t = vx * h[(i, k)] + vy * h[(i, k + 1)];
            if !last {
                t += vz * h[(i, k + 2)];
                h[(i, k + 2)] -= t * r;
            }
            h[(i, k + 1)] -= t * q;
            h[(i, k)] -= t;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sorted(mut values: Vec<Complex<f64>>) -> Vec<Complex<f64>> {
        values.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
        values
    }

    /// A pseudo-random matrix (a linear congruential generator: the same on every platform).
    fn random(n: usize, seed: u64) -> DMatrix<f64> {
        let mut state = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
        DMatrix::from_fn(n, n, |_, _| {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        })
    }

    /// On matrices where nalgebra's Schur form converges, the same eigenvalues to 1e-10 of
    /// the matrix's size, for sizes 1 to 30.
    #[test]
    fn the_eigenvalues_are_those_of_nalgebras_schur_form() {
        for n in 1..=30 {
            for seed in 0..4 {
                let a = random(n, 100 * n as u64 + seed);
                let ours = sorted(eigenvalues(a.clone()).unwrap());
                let theirs = sorted(a.complex_eigenvalues().iter().copied().collect());
                assert_eq!(ours.len(), n);
                for (x, y) in ours.iter().zip(&theirs) {
                    assert!(
                        (x - y).norm() < 1e-10 * n as f64,
                        "n = {n}: {x} against {y}"
                    );
                }
            }
        }
    }

    /// Known spectra: a block-diagonal matrix of rotations and scalings hidden by an
    /// orthogonal similarity (so the iteration sees a full matrix), with pairs repeated
    /// exactly, the case that can stall a Francis iteration without exceptional shifts.
    #[test]
    fn known_spectra_with_repeated_pairs_are_found() {
        let pairs = [
            (-0.5, 2.0),
            (-0.5, 2.0),
            (0.1, 7.0),
            (0.1, 7.0),
            (-3.0, 0.5),
        ];
        let n = 2 * pairs.len() + 2;
        let mut d = DMatrix::zeros(n, n);
        for (k, &(re, im)) in pairs.iter().enumerate() {
            let i = 2 * k;
            d[(i, i)] = re;
            d[(i + 1, i + 1)] = re;
            d[(i, i + 1)] = im;
            d[(i + 1, i)] = -im;
        }
        d[(n - 2, n - 2)] = 4.0;
        d[(n - 1, n - 1)] = 4.0;
        let q = random(n, 7).qr().q();
        let a = &q * d * q.transpose();
        let mut expected: Vec<Complex<f64>> = pairs
            .iter()
            .flat_map(|&(re, im)| [Complex::new(re, im), Complex::new(re, -im)])
            .collect();
        expected.extend([Complex::new(4.0, 0.0), Complex::new(4.0, 0.0)]);
        let mut found = eigenvalues(a).unwrap();
        assert_eq!(found.len(), n);
        // Each expected value takes the nearest found one (repeated eigenvalues are found to
        // the square root of the rounding, so an order by value could pair them wrongly).
        for y in &expected {
            let (k, distance) = found
                .iter()
                .map(|x| (x - y).norm())
                .enumerate()
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .unwrap();
            assert!(distance < 1e-6, "{y}: nearest {}", found[k]);
            found.swap_remove(k);
        }
    }
}
