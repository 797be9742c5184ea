//! Gaussian elimination inside a matrix's band, for the discounted Bellman systems
//! (I - gamma M) x = b with gamma < 1.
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
//! would widen the band, is needed.

use nalgebra::{DMatrix, DVector};

/// The widest reach below and above the diagonal: (lower, upper).
fn bandwidths(a: &DMatrix<f64>) -> (usize, usize) {
    let (mut lower, mut upper) = (0, 0);
    for (j, column) in a.as_slice().chunks_exact(a.nrows()).enumerate() {
        if let Some(first) = column.iter().position(|&v| v != 0.0) {
            upper = upper.max(j.saturating_sub(first));
        }
        if let Some(last) = column.iter().rposition(|&v| v != 0.0) {
            lower = lower.max(last.saturating_sub(j));
        }
    }
    (lower, upper)
}

/// x with a x = b, for a square, diagonally dominant `a` (rows or columns); consumes `a`.
pub fn solve_diagonally_dominant(mut a: DMatrix<f64>, b: &DVector<f64>) -> DVector<f64> {
    let n = a.nrows();
    let (lower, upper) = bandwidths(&a);
    let mut x = b.clone();
    let mut factors = Vec::with_capacity(lower);
    // nalgebra stores columns contiguously: entry (i, j) is at j n + i.
    let data = a.as_mut_slice();
    for k in 0..n {
        let end = n.min(k + lower + 1);
        let pivot = data[k * n + k];
        factors.clear();
        factors.extend(data[k * n + k + 1..k * n + end].iter().map(|v| v / pivot));
        for j in k + 1..n.min(k + upper + 1) {
            let pivot_row = data[j * n + k];
            if pivot_row != 0.0 {
                let below = &mut data[j * n + k + 1..j * n + end];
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
            .map(|j| data[j * n + k] * x[j])
            .sum();
        x[k] = (x[k] - known) / data[k * n + k];
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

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
            let banded = solve_diagonally_dominant(a.clone(), &b);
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
