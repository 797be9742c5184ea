//! Column-major matrix products for the networks: on this crate's FMA tiles (`fma_tiles`)
//! where they apply, on the `gemm` crate's kernels elsewhere, the same bits either way.

use super::Float;
use super::fma_tiles::{Store, Strided};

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

    /// The matrix as read, from entry `offset` of its data on (a block of depth further in).
    fn strided_from(&self, offset: usize) -> Strided<'a, T> {
        let (row_stride, column_stride) = self.strides();
        Strided {
            data: &self.data[offset..],
            row_stride: row_stride as usize,
            column_stride: column_stride as usize,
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

/// What each entry of a product's `c` starts from before the products are added to it.
#[derive(Debug, Clone, Copy)]
pub enum Start<'a, T> {
    Zero,
    /// c as it is.
    Existing,
    /// One value for each row, such as a layer's bias.
    PerRow(&'a [T]),
}

impl<T: Float> Start<'_, T> {
    /// A product's `sum` for an entry in row `row`, added to this start (`existing`: the entry
    /// as c holds it).
    pub(crate) fn added_to(self, sum: T, row: usize, existing: T) -> T {
        match self {
            Start::Zero => sum,
            Start::Existing => sum + existing,
            Start::PerRow(values) => sum + values[row],
        }
    }
}

/// `c = a b + bias` in every column (a layer's pre-activations), with `c` column-major `m x n`.
pub fn affine<T: Float>(a: MatRef<T>, b: MatRef<T>, bias: &[T], c: &mut [T], m: usize, n: usize) {
    if !affine_on_tiles(a, b, bias, c, (m, n), Store::Sum) {
        // Entry by entry rather than a column at a time: a value head's columns are one entry
        // each, and a copy call per entry was 0.6% of a training profile.
        for (entry, &value) in c.iter_mut().zip(bias.iter().cycle()) {
            *entry = value;
        }
        gemm(T::one(), a, b, T::one(), c, m, n);
    }
}

/// `c = tanh(a b + bias)` in every column (a tanh hidden layer's outputs): on the tiles with
/// the tanh taken as they store each tile where they take the product, otherwise `affine` and
/// then the tanh of every entry; the same bits either way.
pub fn affine_tanh<T: Float>(
    a: MatRef<T>,
    b: MatRef<T>,
    bias: &[T],
    c: &mut [T],
    m: usize,
    n: usize,
) {
    if !affine_on_tiles(a, b, bias, c, (m, n), Store::Tanh) {
        affine(a, b, bias, c, m, n);
        T::tanh_in_place(c);
    }
}

/// The tiles' product from the bias (or its tanh), where they may take it (`tiles_may_take`)
/// and gemm would have summed k in one block; false, leaving `c` alone, where not.
fn affine_on_tiles<T: Float>(
    a: MatRef<T>,
    b: MatRef<T>,
    bias: &[T],
    c: &mut [T],
    (m, n): (usize, usize),
    store: Store,
) -> bool {
    assert_eq!(bias.len(), m, "a bias per row");
    let k = depth_of(&a, &b, c, m, n);
    let start = Start::PerRow(bias);
    k <= K_BLOCK
        && tiles_may_take(&a, &b, m, n)
        && T::fma_tiles(
            (m, k, n),
            a.strided_from(0),
            b.strided_from(0),
            start,
            store,
            c,
        )
}

/// `c = (a b) * (1 - h^2)` entry by entry (a derivative backpropagated through a tanh layer
/// whose outputs are h), with each row of c summed over its columns into `row_sums` (the bias
/// gradient of that layer), on the tiles in one pass where they take the product; false,
/// leaving `c` and `row_sums` alone, where they do not.
pub fn product_times_tanh_derivative<T: Float>(
    a: MatRef<T>,
    b: MatRef<T>,
    h: &[T],
    (c, row_sums): (&mut [T], &mut [T]),
    m: usize,
    n: usize,
) -> bool {
    let k = depth_of(&a, &b, c, m, n);
    let product = (m, k, n);
    k <= K_BLOCK
        && takes_blocked_kernels(&a, &b, m, n)
        && T::fma_tiles_times_tanh_derivative(
            product,
            a.strided_from(0),
            b.strided_from(0),
            h,
            c,
            row_sums,
        )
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
    let ak = depth_of(&a, &b, c, m, n);
    let (rsa, csa) = a.strides();
    let (rsb, csb) = b.strides();
    let blocked = takes_blocked_kernels(&a, &b, m, n);
    // The tiles sum as gemm's blocked kernels do (see `fma_tiles`), so either may run a block.
    let tiled = tiles_may_take(&a, &b, m, n)
        && alpha == T::one()
        && (beta == T::zero() || beta == T::one());
    let multiply_block = |start: usize, depth: usize, beta: T, c: &mut [T]| {
        let a_block = a.strided_from(start * csa as usize);
        let b_block = b.strided_from(start * rsb as usize);
        let on_tiles = tiled
            && T::fma_tiles(
                (m, depth, n),
                a_block,
                b_block,
                if beta == T::one() {
                    Start::Existing
                } else {
                    Start::Zero
                },
                Store::Sum,
                c,
            );
        if !on_tiles {
            T::raw_gemm(
                m,
                depth,
                n,
                alpha,
                a_block.data,
                rsa,
                csa,
                b_block.data,
                rsb,
                csb,
                beta,
                c,
                1,
                m as isize,
            );
        }
    };
    if ak <= K_BLOCK || !blocked {
        return multiply_block(0, ak, beta, c);
    }
    // gemm's blocked kernels sum k in blocks, and each block's sum is added to c: past 64 rows
    // or columns gemm sizes the blocks from the L1 cache (512 on a 32 KiB 8-way L1, 1024 on a
    // 48 KiB 12-way one, equal parts of k), and other blocks round differently. Cut here in
    // blocks of 512 from the start, as gemm cuts smaller products itself, a long k sums the
    // same way on every processor, and a seed trains the same run.
    for start in (0..ak).step_by(K_BLOCK) {
        let beta = if start == 0 { beta } else { T::one() };
        multiply_block(start, K_BLOCK.min(ak - start), beta, c);
    }
}

/// The depth k of the product `a b` into `c` (`m x n`), after checking that the shapes fit.
fn depth_of<T>(a: &MatRef<T>, b: &MatRef<T>, c: &[T], m: usize, n: usize) -> usize {
    let ((am, ak), (bk, bn)) = (a.shape(), b.shape());
    assert!(
        am == m && bn == n && ak == bk && c.len() == m * n,
        "product shapes: {am}x{ak} * {bk}x{bn} into {m}x{n}"
    );
    ak
}

/// The depth gemm sums in one block wherever it runs.
const K_BLOCK: usize = 512;

/// Whether gemm takes its blocked kernels for this product rather than one of its
/// matrix-vector or dot-product paths (gemm-common 0.19's `gemm_basic_generic`), which sum k
/// in fixed blocks of their own: outer products for k <= 2, matrix-vector products for a
/// single row or column, and dot products for at most 256 entries read along k on both sides.
fn takes_blocked_kernels<T>(a: &MatRef<T>, b: &MatRef<T>, m: usize, n: usize) -> bool {
    let dot_products = a.transposed && !b.transposed && m * n <= 256;
    m > 1 && n > 1 && !dot_products
}

/// Whether the tiles may take this product: where gemm would sum it in its blocked kernels'
/// order, which they share, and a single row (a value head), which gemm sums on its
/// matrix-vector path in an order of its own. This crate's kernels for one row (the tiles run
/// transposed, `fma_tiles::dot_products`) sum in theirs, the same on every processor with AVX2
/// and FMA, and gemm keeps such a row only where they do not run: a value head's weight
/// gradient took 0.82 us on them where gemm took 1.36, its forward pass about gemm's 1.7 us.
fn tiles_may_take<T>(a: &MatRef<T>, b: &MatRef<T>, m: usize, n: usize) -> bool {
    m == 1 || takes_blocked_kernels(a, b, m, n)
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

    #[test]
    fn a_long_k_is_summed_in_blocks_of_512_on_every_processor() {
        // 100 outputs a side: gemm alone would size its blocks of k from this processor's L1
        // cache (three of 367 on a 32 KiB 8-way L1, two of 550 on a 48 KiB 12-way one).
        if !crate::kernels::has_avx2_fma() {
            return;
        }
        // 64 rows run on this crate's FMA tiles, 100 on gemm's kernels.
        for m in [100, 64] {
            sums_blocks_of_512(m, 1100, 100);
        }
    }

    /// A repeatable spread of values around zero.
    fn numbers(len: usize, step: usize, modulus: usize, scale: f32) -> Vec<f32> {
        (0..len)
            .map(|i| ((i * step % modulus) as f32 - (modulus / 2) as f32) / scale)
            .collect()
    }

    fn sums_blocks_of_512(m: usize, k: usize, n: usize) {
        let (a, b) = (numbers(m * k, 37, 101, 7.0), numbers(k * n, 53, 97, 11.0));
        let start: Vec<f32> = (0..m * n).map(|i| (i % 13) as f32 * 0.37).collect();
        for (a_view, b_view) in [
            (MatRef::new(&a, m, k), MatRef::new(&b, k, n)),
            (MatRef::new(&a, k, m).t(), MatRef::new(&b, n, k).t()),
        ] {
            for beta in [0.0, 1.0] {
                let mut c = start.clone();
                gemm(1.0, a_view, b_view, beta, &mut c, m, n);
                for (index, &got) in c.iter().enumerate() {
                    let (i, j) = (index % m, index / m);
                    let blocks = (0..k).step_by(512).map(|first| {
                        (first..k.min(first + 512)).fold(0.0f32, |sum, depth| {
                            entry(&a_view, i, depth).mul_add(entry(&b_view, depth, j), sum)
                        })
                    });
                    let want = blocks.fold(beta * start[index], |total, block| block + total);
                    assert_eq!(
                        got.to_bits(),
                        want.to_bits(),
                        "{m} rows, entry ({i}, {j}), beta {beta}"
                    );
                }
            }
        }
    }

    #[test]
    fn a_bias_fused_into_the_product_gives_the_bits_of_adding_the_product_to_it() {
        // 64 rows take the tiles (the bias as their start), 2 rows gemm, a depth past 512 its
        // blocks after the bias is copied in.
        for (m, k, n) in [(64, 64, 256), (2, 64, 256), (64, 600, 9), (16, 4, 1)] {
            let (a, b) = (numbers(m * k, 37, 101, 9.0), numbers(k * n, 53, 97, 5.0));
            let bias: Vec<f32> = (0..m).map(|i| i as f32 * 0.31 - 3.0).collect();
            let (a, b) = (MatRef::new(&a, m, k), MatRef::new(&b, k, n));
            let mut fused = vec![f32::NAN; m * n];
            affine(a, b, &bias, &mut fused, m, n);
            let mut added: Vec<f32> = bias.iter().copied().cycle().take(m * n).collect();
            gemm(1.0, a, b, 1.0, &mut added, m, n);
            let bits = |values: &[f32]| values.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&fused), bits(&added), "{m}x{k} * {k}x{n}");
        }
    }

    #[test]
    fn a_tanh_layer_gives_the_bits_of_the_affine_product_then_its_tanh() {
        // 64 rows take the tiles with the tanh in their pass; one column (a single state), two
        // rows and a depth past 512 take affine and then the pass over every entry.
        for (m, k, n) in [(64, 64, 256), (64, 4, 1), (2, 64, 256), (64, 600, 9)] {
            let (a, b) = (
                numbers(m * k, 37, 101, 9.0 * k as f32),
                numbers(k * n, 53, 97, 5.0),
            );
            let bias: Vec<f32> = (0..m).map(|i| i as f32 * 0.031 - 1.0).collect();
            let (a, b) = (MatRef::new(&a, m, k), MatRef::new(&b, k, n));
            let mut fused = vec![f32::NAN; m * n];
            affine_tanh(a, b, &bias, &mut fused, m, n);
            let mut passes = vec![f32::NAN; m * n];
            affine(a, b, &bias, &mut passes, m, n);
            passes.iter_mut().for_each(|v| *v = v.tanh());
            let close = fused.iter().zip(&passes).all(|(x, y)| (x - y).abs() < 1e-6);
            assert!(close, "{m}x{k} * {k}x{n}: not tanh of the affine product");
            let mut exact = vec![f32::NAN; m * n];
            affine(a, b, &bias, &mut exact, m, n);
            f32::tanh_in_place(&mut exact);
            let bits = |values: &[f32]| values.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&fused), bits(&exact), "{m}x{k} * {k}x{n}");
        }
    }

    /// Entry (i, j) of a matrix as read.
    fn entry(matrix: &MatRef<f32>, i: usize, j: usize) -> f32 {
        if matrix.transposed {
            matrix.data[i * matrix.rows + j]
        } else {
            matrix.data[j * matrix.rows + i]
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
