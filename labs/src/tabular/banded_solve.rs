//! Gaussian elimination inside a matrix's band, for the Bellman systems (I - gamma M) x = b.
//!
//! A gridworld numbers its cells row by row, so a move reaches only states within one map row
//! of its own index: a 400-state map has a band about 20 wide on each side, and elimination
//! inside it costs n w^2 instead of the dense LU's n^3 / 3 (measured at 400 states: 0.3 ms
//! against about 20 ms).
//! nalgebra has no banded or sparse LU, and faer's sparse LU would add more than a minute to
//! the engine's first build (a bare crate using it was still compiling after 72 s), so the 30
//! lines are here.
//!
//! Why no pivoting: for gamma < 1, I - gamma P is strictly diagonally dominant by rows (and
//! I - gamma P^T by columns), since every row of P sums to at most 1. Elimination keeps that
//! dominance in each remaining block, so no pivot is ever small and no row exchange, which
//! would widen the band, is needed. At gamma = 1 the dominance is weak, but when every state
//! can reach one whose row loses mass (a terminal state), I - P is a nonsingular M-matrix, and
//! those factor without pivoting too: every pivot stays positive.

use nalgebra::DVector;

/// A square matrix kept as its band: the diagonal, `lower` diagonals below it and `upper`
/// above, so that neither building nor solving it touches the |S|^2 entries outside.
#[derive(Debug, Clone, PartialEq)]
pub struct BandMatrix {
    n: usize,
    lower: usize,
    upper: usize,
    /// Column j holds rows j - upper ..= j + lower, contiguously, at j (lower + upper + 1).
    data: Vec<f64>,
}

impl BandMatrix {
    /// The n x n matrix whose nonzero entries are `entries` (row, column, value); an entry
    /// given twice is the sum of its values, added in the order given.
    pub fn from_entries(n: usize, entries: &[(usize, usize, f64)]) -> Self {
        let nonzero = || entries.iter().filter(|&&(_, _, v)| v != 0.0);
        let lower = nonzero().map(|&(i, j, _)| i.saturating_sub(j)).max();
        let upper = nonzero().map(|&(i, j, _)| j.saturating_sub(i)).max();
        let (lower, upper) = (lower.unwrap_or(0), upper.unwrap_or(0));
        let mut band = BandMatrix {
            n,
            lower,
            upper,
            data: vec![0.0; n * (lower + upper + 1)],
        };
        for &(i, j, v) in nonzero() {
            let at = band.index(i, j);
            band.data[at] += v;
        }
        band
    }

    /// Where entry (i, j), inside the band, is kept.
    fn index(&self, i: usize, j: usize) -> usize {
        j * (self.lower + self.upper + 1) + i + self.upper - j
    }

    fn at(&self, i: usize, j: usize) -> f64 {
        self.data[self.index(i, j)]
    }
}

/// x with a x = b, for a square `a` that is diagonally dominant (rows or columns) or a
/// nonsingular M-matrix; consumes `a`.
pub fn solve_diagonally_dominant(mut a: BandMatrix, b: &DVector<f64>) -> DVector<f64> {
    let (n, lower, upper) = (a.n, a.lower, a.upper);
    let mut x = b.clone();
    let mut factors = Vec::with_capacity(lower);
    for k in 0..n {
        let end = n.min(k + lower + 1);
        let pivot = a.at(k, k);
        factors.clear();
        factors.extend((k + 1..end).map(|i| a.at(i, k) / pivot));
        for j in k + 1..n.min(k + upper + 1) {
            let pivot_row = a.at(k, j);
            if pivot_row != 0.0 {
                // Rows k + 1 .. end of column j: inside the band, and contiguous.
                let first = a.index(k + 1, j);
                let below = &mut a.data[first..first + factors.len()];
                for (entry, factor) in below.iter_mut().zip(&factors) {
                    *entry -= factor * pivot_row;
                }
            }
        }
        let x_k = x[k];
        for (x_i, factor) in x.as_mut_slice()[k + 1..end].iter_mut().zip(&factors) {
            *x_i -= factor * x_k;
        }
    }
    for k in (0..n).rev() {
        let known: f64 = (k + 1..n.min(k + upper + 1))
            .map(|j| a.at(k, j) * x[j])
            .sum();
        x[k] = (x[k] - known) / a.at(k, k);
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    use nalgebra::DMatrix;

    fn band_of(a: &DMatrix<f64>) -> BandMatrix {
        let n = a.nrows();
        let entries: Vec<(usize, usize, f64)> = (0..n)
            .flat_map(|i| (0..n).map(move |j| (i, j)))
            .map(|(i, j)| (i, j, a[(i, j)]))
            .collect();
        BandMatrix::from_entries(n, &entries)
    }

    #[test]
    fn it_agrees_with_a_pivoting_lu_on_a_banded_dominant_system() {
        // A random row-stochastic P confined to a band of 3, and its transpose.
        let n = 40;
        let mut rng = crate::seeded_rng(5);
        let p = DMatrix::from_fn(n, n, |i, j| {
            if i.abs_diff(j) <= 3 {
                rand::Rng::random::<f64>(&mut rng)
            } else {
                0.0
            }
        });
        let sums: Vec<f64> = p.row_iter().map(|row| row.sum()).collect();
        let p = DMatrix::from_fn(n, n, |i, j| p[(i, j)] / sums[i]);
        let b = DVector::from_fn(n, |i, _| (i as f64).sin());
        for m in [p.clone(), p.transpose()] {
            let a = DMatrix::identity(n, n) - &m * 0.99;
            let banded = solve_diagonally_dominant(band_of(&a), &b);
            let dense = a.clone().lu().solve(&b).unwrap();
            assert!(
                (&banded - &dense).amax() < 1e-10,
                "{}",
                (&banded - &dense).amax()
            );
            assert!((&a * &banded - &b).amax() < 1e-12);
        }
    }
}
