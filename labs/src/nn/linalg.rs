//! Column-major matrix products for the networks, on the `gemm` crate's blocked kernels.

use super::Float;

/// A column-major matrix stored in a slice, optionally read transposed.
#[derive(Clone, Copy)]
pub struct MatRef<'a, T> {
    pub data: &'a [T],
    pub rows: usize,
    pub cols: usize,
    pub transposed: bool,
}

impl<'a, T> MatRef<'a, T> {
    pub fn new(data: &'a [T], rows: usize, cols: usize) -> Self {
        assert_eq!(
            data.len(),
            rows * cols,
            "matrix data does not fit {rows}x{cols}"
        );
        Self {
            data,
            rows,
            cols,
            transposed: false,
        }
    }

    pub fn t(self) -> Self {
        Self {
            transposed: !self.transposed,
            ..self
        }
    }

    /// Shape as read (after the transpose, if any).
    fn shape(&self) -> (usize, usize) {
        if self.transposed {
            (self.cols, self.rows)
        } else {
            (self.rows, self.cols)
        }
    }

    /// Row and column strides as read.
    fn strides(&self) -> (isize, isize) {
        let column_stride = self.rows as isize;
        if self.transposed {
            (column_stride, 1)
        } else {
            (1, column_stride)
        }
    }
}

/// `c = alpha * a * b + beta * c`, with `c` column-major `m x n`.
pub fn gemm<T: Float>(
    alpha: T,
    a: MatRef<T>,
    b: MatRef<T>,
    beta: T,
    c: &mut [T],
    m: usize,
    n: usize,
) {
    let (am, ak) = a.shape();
    let (bk, bn) = b.shape();
    assert!(
        am == m && bn == n && ak == bk && c.len() == m * n,
        "gemm shapes: {am}x{ak} * {bk}x{bn} into {m}x{n}"
    );
    let (rsa, csa) = a.strides();
    let (rsb, csb) = b.strides();
    T::raw_gemm(
        m, ak, n, alpha, a.data, rsa, csa, b.data, rsb, csb, beta, c, 1, m as isize,
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    #[test]
    fn matches_nalgebra_with_every_transpose_and_shape() {
        // Tiny and larger dimensions, as an MLP's input, hidden and output layers have.
        for (m, k, n) in [
            (3, 5, 2),
            (2, 40, 37),
            (1, 33, 9),
            (40, 2, 19),
            (30, 3, 1),
            (20, 19, 17),
        ] {
            matches_nalgebra(m, k, n);
        }
    }

    fn matches_nalgebra(m: usize, k: usize, n: usize) {
        let a = DMatrix::<f64>::from_fn(m, k, |i, j| (i * 7 + j * 3) as f64 * 0.1 - 1.0);
        let b = DMatrix::<f64>::from_fn(k, n, |i, j| (i as f64 - j as f64) * 0.3);
        let at = a.transpose();
        let bt = b.transpose();
        let expected = &a * &b;
        let cases = [
            (
                MatRef::new(a.as_slice(), m, k),
                MatRef::new(b.as_slice(), k, n),
            ),
            (
                MatRef::new(at.as_slice(), k, m).t(),
                MatRef::new(b.as_slice(), k, n),
            ),
            (
                MatRef::new(a.as_slice(), m, k),
                MatRef::new(bt.as_slice(), n, k).t(),
            ),
            (
                MatRef::new(at.as_slice(), k, m).t(),
                MatRef::new(bt.as_slice(), n, k).t(),
            ),
        ];
        let start = DMatrix::from_fn(m, n, |i, j| (i + 2 * j) as f64 * 0.01);
        for (x, y) in cases {
            let mut c = start.as_slice().to_vec();
            gemm(2.0, x, y, 0.5, &mut c, m, n);
            let want = &expected * 2.0 + &start * 0.5;
            let error = (DMatrix::from_vec(m, n, c) - &want).amax() / want.amax().max(1.0);
            assert!(error < 1e-13, "{m}x{k} * {k}x{n}: relative error {error}");
        }
    }
}
