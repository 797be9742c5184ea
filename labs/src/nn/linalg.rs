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
    fn matches_nalgebra_with_every_transpose() {
        let a = DMatrix::<f64>::from_fn(3, 5, |i, j| (i * 7 + j * 3) as f64 * 0.1 - 1.0);
        let b = DMatrix::<f64>::from_fn(5, 2, |i, j| (i as f64 - j as f64) * 0.3);
        let at = a.transpose();
        let bt = b.transpose();
        let expected = &a * &b;
        let cases = [
            (
                MatRef::new(a.as_slice(), 3, 5),
                MatRef::new(b.as_slice(), 5, 2),
            ),
            (
                MatRef::new(at.as_slice(), 5, 3).t(),
                MatRef::new(b.as_slice(), 5, 2),
            ),
            (
                MatRef::new(a.as_slice(), 3, 5),
                MatRef::new(bt.as_slice(), 2, 5).t(),
            ),
            (
                MatRef::new(at.as_slice(), 5, 3).t(),
                MatRef::new(bt.as_slice(), 2, 5).t(),
            ),
        ];
        for (x, y) in cases {
            let mut c = vec![1.0; 6];
            gemm(2.0, x, y, 0.5, &mut c, 3, 2);
            let want = &expected * 2.0 + DMatrix::from_element(3, 2, 0.5);
            assert!((DMatrix::from_vec(3, 2, c) - want).amax() < 1e-12);
        }
    }
}
