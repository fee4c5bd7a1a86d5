//! The order conditions of Runge-Kutta methods, one for each rooted tree (Butcher's theory,
//! Hairer, Norsett & Wanner, Solving ODEs I, section II.2): a method has order p when
//! `sum_i b_i Phi_i(t) = 1 / gamma(t)` for every tree `t` of at most p nodes, where the
//! elementary weight of a tree whose root has the subtrees `t_1 .. t_m` is
//! `Phi_i(t) = prod_k (A Phi(t_k))_i` and `gamma(t) = |t| prod_k gamma(t_k)`.

/// Every rooted tree up to some order, each with its elementary weights over the stages.
pub struct Trees {
    /// `(order, gamma, Phi)`, by increasing order.
    pub trees: Vec<(usize, f64, Vec<f64>)>,
}

impl Trees {
    /// The trees up to `max_order` for the tableau with rows `a` (row `s` has `s` entries).
    pub fn new(a: &[&[f64]], max_order: usize) -> Trees {
        let stages = a.len();
        let matrix = |phi: &[f64]| -> Vec<f64> {
            (0..stages)
                .map(|i| a[i].iter().zip(phi).map(|(a, p)| a * p).sum())
                .collect()
        };
        // Each tree as the list of its root's subtrees, by index, in non-increasing order, so
        // that every multiset of subtrees is generated once.
        let mut trees: Vec<(usize, f64, Vec<f64>)> = vec![(1, 1.0, vec![1.0; stages])];
        let mut a_phi: Vec<Vec<f64>> = vec![matrix(&trees[0].2)];
        for order in 2..=max_order {
            let known = trees.len();
            let mut found = vec![];
            let mut children = vec![];
            subtrees(&trees[..known], order - 1, known, &mut children, &mut found);
            for chosen in found {
                let mut phi = vec![1.0; stages];
                let mut gamma = order as f64;
                for &c in &chosen {
                    gamma *= trees[c].1;
                    for (p, q) in phi.iter_mut().zip(&a_phi[c]) {
                        *p *= q;
                    }
                }
                a_phi.push(matrix(&phi));
                trees.push((order, gamma, phi));
            }
        }
        Trees { trees }
    }

    /// How many trees of each order from 1: 1, 1, 2, 4, 9, 20, 48, 115, 286, ...
    pub fn counts(&self) -> Vec<usize> {
        let max = self.trees.last().map_or(0, |t| t.0);
        (1..=max)
            .map(|n| self.trees.iter().filter(|t| t.0 == n).count())
            .collect()
    }

    /// The highest order up to which the weights `b(theta)` satisfy every condition
    /// `sum_i b_i Phi_i = theta^|t| / gamma` (theta = 1: the order of the method).
    pub fn order(&self, b: &[f64], theta: f64) -> usize {
        let mut order = 0;
        for n in 1..=self.trees.last().map_or(0, |t| t.0) {
            let holds = self
                .trees
                .iter()
                .filter(|t| t.0 == n)
                .all(|(_, gamma, phi)| {
                    let sum: f64 = b.iter().zip(phi).map(|(b, p)| b * p).sum();
                    let size: f64 = b.iter().zip(phi).map(|(b, p)| (b * p).abs()).sum();
                    (sum - theta.powi(n as i32) / gamma).abs() <= 1e-13 * size.max(1.0)
                });
            if !holds {
                break;
            }
            order = n;
        }
        order
    }
}

/// Multisets of the trees `trees[..below]` with `nodes` nodes in all, as non-increasing index
/// lists appended to `out`.
fn subtrees(
    trees: &[(usize, f64, Vec<f64>)],
    nodes: usize,
    below: usize,
    chosen: &mut Vec<usize>,
    out: &mut Vec<Vec<usize>>,
) {
    if nodes == 0 {
        out.push(chosen.clone());
        return;
    }
    for c in (0..below).rev() {
        if trees[c].0 <= nodes {
            chosen.push(c);
            subtrees(trees, nodes - trees[c].0, c + 1, chosen, out);
            chosen.pop();
        }
    }
}

/// The row sums of `a` are the nodes `c`, as every condition above assumes.
pub fn nodes_are_row_sums(a: &[&[f64]], c: &[f64]) -> bool {
    a.iter()
        .zip(c)
        .all(|(row, c)| (row.iter().sum::<f64>() - c).abs() < 1e-14)
}

/// The dense output of pair `P` has order `order` at every theta tried, and ends the step
/// at theta = 1. It is linear in the stages: with `K` stages the unit vectors, h = 1 and the
/// step from 0 to the weights `b` it returns its weights b_j(theta), whose order the trees
/// of the tableau `a` (counted up to `depth` nodes) give.
pub fn assert_dense_output_order<P: super::RungeKuttaPair, const K: usize>(
    a: &[&[f64]],
    depth: usize,
    b: &[f64],
    order: usize,
) {
    let trees = Trees::new(a, depth);
    let units: [[f64; K]; K] =
        std::array::from_fn(|j| std::array::from_fn(|i| (i == j) as u8 as f64));
    let mut x1 = [0.0; K];
    x1[..b.len()].copy_from_slice(b);
    let dense = P::dense_coefficients(&units, 1.0, &[0.0; K], &x1);
    for theta in [0.1, 0.37, 0.5, 0.83] {
        assert_eq!(
            trees.order(&dense.at(theta), theta),
            order,
            "theta = {theta}"
        );
    }
    assert_eq!(dense.at(1.0), x1);
}

#[test]
fn the_trees_are_counted_right() {
    let trees = Trees::new(&[&[], &[0.5]], 9);
    assert_eq!(trees.counts(), [1, 1, 2, 4, 9, 20, 48, 115, 286]);
}
