//! The networks' f32 products `c = a b`, `c = c + a b` and `c = a b + bias` (and a tanh hidden
//! layer's outputs `c = tanh(a b + bias)` and its backpropagated `c = (a b) * (1 - h^2)`, with
//! its rows summed for the bias gradient), as tiles of fused multiply-adds: each entry
//! of `c` is summed from zero in order of k, one multiply-add at a time, and only then added to
//! what it starts from. That is the order gemm's blocked kernels sum in, so both give the same
//! bits, and so do this file's 256-bit and 512-bit tiles, whatever the vector width.
//!
//! gemm packs both operands into panels and dispatches through several layers on every call;
//! for a layer of 64 units on a minibatch of 256 that costs as much as the arithmetic of the
//! smaller products, and its 512-bit kernels come only with its `x86-v4` feature, whose
//! dot-product paths then sum in 16 lanes instead of 8: another run on every AVX-512
//! processor. The tiles read `a` in place when it is column-major (a layer's weights, a batch
//! of derivatives) and `b` through its strides; a transposed `a` is copied into column-major
//! order first.

use super::Scratch;
use super::linalg::Start;
use crate::kernels::SimdPath;
use std::cell::RefCell;

/// A matrix read through strides: entry (i, j) is `data[i * row_stride + j * column_stride]`.
#[derive(Clone, Copy)]
pub struct Strided<'a, T> {
    pub data: &'a [T],
    pub row_stride: usize,
    pub column_stride: usize,
}

impl<T> Strided<'_, T> {
    /// Whether every entry of a `rows x columns` matrix lies inside `data`.
    fn holds(&self, rows: usize, columns: usize) -> bool {
        rows == 0
            || columns == 0
            || (rows - 1) * self.row_stride + (columns - 1) * self.column_stride < self.data.len()
    }

    fn is_column_major(&self, rows: usize) -> bool {
        self.row_stride == 1 && self.column_stride == rows
    }

    fn transposed(self) -> Self {
        Strided {
            row_stride: self.column_stride,
            column_stride: self.row_stride,
            ..self
        }
    }
}

/// What each entry of `c` is as the tiles store it: its sum (added to its start), or the
/// tanh of that (a tanh hidden layer's outputs, taken while the tile is still in the L1 cache
/// rather than in a pass of its own over c: the same function, so the same bits).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Store {
    Sum,
    Tanh,
}

/// The tiles this processor runs for products of `rows` rows, or `None` where gemm keeps them
/// (no FMA, or rows that are not a whole number of vectors).
pub fn path_for_rows(rows: usize) -> Option<SimdPath> {
    if crate::kernels::has_avx512() && rows.is_multiple_of(16) {
        Some(SimdPath::Avx512)
    } else if crate::kernels::has_avx2_fma() && rows.is_multiple_of(8) {
        Some(SimdPath::Avx2)
    } else {
        None
    }
}

/// `c = start + a b`, with `a` `m x k`, `b` `k x n` and `c` column-major `m x n`, on this
/// processor's tiles, `a` column-major or row-major (a transposed column-major matrix). A
/// product whose rows fill no vector but whose columns do runs with each row's sums across
/// columns if `b` is column-major (an output layer of two units on a batch; see
/// `columns_in_vectors`) and transposed if it is row-major (that layer's weight gradient).
/// With `Store::Tanh` only the tiles of whole vectors of rows take the product. Returns false,
/// leaving `c` alone, where none applies (see `path_for_rows`) or k is 0.
pub fn multiply(
    (m, k, n): (usize, usize, usize),
    a: Strided<f32>,
    b: Strided<f32>,
    start: Start<f32>,
    store: Store,
    c: &mut [f32],
) -> bool {
    assert!(
        a.holds(m, k) && b.holds(k, n) && c.len() == m * n,
        "tile operands do not fit {m}x{k} * {k}x{n}"
    );
    if let Start::PerRow(values) = start {
        assert_eq!(values.len(), m, "a start per row needs {m} entries");
    }
    if k == 0 {
        return false;
    }
    if let Some(path) = path_for_rows(m) {
        let product = Product {
            m,
            k,
            n,
            b,
            start,
            epilogue: Epilogue::Store(store),
        };
        return product.run_on_any(path, a, c);
    }
    if store == Store::Tanh {
        return false;
    }
    if m == 1 && a.column_stride == 1 && b.row_stride == 1 && crate::kernels::has_avx2_fma() {
        // SAFETY: the operands fit (checked above); the processor has AVX2 and FMA, a's row is
        // contiguous and b column-major, as just checked.
        #[cfg(target_arch = "x86_64")]
        unsafe {
            dot_products::multiply((k, n), a, b, start, c)
        };
        return true;
    }
    if sums_columns_in_vectors((m, n), &b) {
        // SAFETY: the operands fit (checked above) and `sums_columns_in_vectors` checked the
        // processor, the rows and that b is column-major.
        #[cfg(target_arch = "x86_64")]
        unsafe {
            columns_in_vectors::multiply((m, k, n), a, b, start, c)
        };
        return true;
    }
    let b_transposed = b.transposed();
    let Some(path) = path_for_rows(n).filter(|_| b_transposed.is_column_major(n)) else {
        return false;
    };
    // c^T = b^T a^T sums the same products in the same order (a float product does not
    // depend on the order of its factors), so it gives c's bits.
    let transposed = Product {
        m: n,
        k,
        n: m,
        b: a.transposed(),
        start: Start::Zero,
        epilogue: Epilogue::Store(Store::Sum),
    };
    TRANSPOSED_PRODUCT.with_borrow_mut(|buffer| {
        let c_transposed = buffer.get_mut(n * m);
        transposed.run(path, b_transposed.data, c_transposed);
        for (column, c_column) in c.chunks_exact_mut(m).enumerate() {
            for (row, entry) in c_column.iter_mut().enumerate() {
                *entry = start.added_to(c_transposed[column + row * n], row, *entry);
            }
        }
    });
    true
}

/// `c = (a b) * (1 - h^2)` entry by entry, with `h` column-major `m x n` like `c`: a hidden
/// layer's backpropagated derivative W^T dZ through its tanh, multiplied in as each tile stores
/// its sums instead of in a pass of its own (the same operations, so the same bits). Each row
/// of `c` is also summed over its columns into `row_sums`, in order of column from zero, as
/// the tiles store them: the bias gradient of the layer below, with the bits of a pass over
/// `c`. Returns false, leaving `c` and `row_sums` alone, where the rows do not fill the tiles'
/// vectors or k is 0.
pub fn multiply_times_tanh_derivative(
    (m, k, n): (usize, usize, usize),
    a: Strided<f32>,
    b: Strided<f32>,
    h: &[f32],
    c: &mut [f32],
    row_sums: &mut [f32],
) -> bool {
    assert!(
        a.holds(m, k) && b.holds(k, n) && c.len() == m * n && h.len() == m * n,
        "tile operands do not fit {m}x{k} * {k}x{n}"
    );
    assert_eq!(row_sums.len(), m, "a sum per row");
    let Some(path) = path_for_rows(m).filter(|_| k > 0) else {
        return false;
    };
    row_sums.fill(0.0);
    let product = Product {
        m,
        k,
        n,
        b,
        start: Start::Zero,
        epilogue: Epilogue::TanhDerivative {
            h: h.as_ptr(),
            row_sums: row_sums.as_mut_ptr(),
        },
    };
    product.run_on_any(path, a, c)
}

/// Copies the `m x k` matrix whose rows start every `row_stride` entries into `copy` in
/// column-major order, eight rows at a time: eight depths of them loaded as vectors and
/// transposed in registers, so that every read and write of a whole block is a run of eight
/// entries (W^T dZ of 64 x 64 by 64 x 256 took 25.3 us with an entry-by-entry copy, 23.4 us
/// with this one). Two such blocks of rows are stored together, so that each column's cache
/// line of 16 entries is written whole at once (a 64 x 64 copy took 0.38 us, and 0.8 us a
/// block of eight at a time).
///
/// SAFETY: m is a multiple of eight and the processor has AVX2 (as the tiles that read the
/// copy need).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn copy_row_major_to_column_major(
    data: &[f32],
    row_stride: usize,
    (m, k): (usize, usize),
    copy: &mut [f32],
) {
    use std::arch::x86_64::{_mm256_loadu_ps, _mm256_storeu_ps};
    const ROWS: usize = 8;
    const LINE: usize = 16;
    assert!(m.is_multiple_of(ROWS) && copy.len() >= m * k);
    assert!(m == 0 || k == 0 || (m - 1) * row_stride + k <= data.len());
    let whole_depths = k - k % ROWS;
    let (from, to) = (data.as_ptr(), copy.as_mut_ptr());
    for first_row in (0..m).step_by(LINE) {
        let rows_here = LINE.min(m - first_row);
        for depth in (0..whole_depths).step_by(ROWS) {
            for block in (first_row..first_row + rows_here).step_by(ROWS) {
                // SAFETY: rows block..block + 8 < m each hold k >= depth + 8 entries (asserted).
                let loaded: [_; ROWS] = std::array::from_fn(|r| unsafe {
                    _mm256_loadu_ps(from.add((block + r) * row_stride + depth))
                });
                for (offset, column) in transpose(loaded).into_iter().enumerate() {
                    // SAFETY: entries block..block + 8 of column depth + offset < k of the
                    // m x k copy (asserted to fit).
                    unsafe { _mm256_storeu_ps(to.add((depth + offset) * m + block), column) };
                }
            }
        }
        for depth in whole_depths..k {
            for row in first_row..first_row + rows_here {
                copy[depth * m + row] = data[row * row_stride + depth];
            }
        }
    }
}

thread_local! {
    /// A transposed `a`, copied column-major for the tiles to read down its columns.
    static COLUMN_MAJOR_COPY: RefCell<Scratch<f32>> = const { RefCell::new(Scratch::new()) };
    /// The entries of `c` that a product summed in depth blocks adds to: c holds the partial
    /// sums between blocks.
    static EXISTING_START: RefCell<Scratch<f32>> = const { RefCell::new(Scratch::new()) };
    /// c^T, for a product run transposed.
    static TRANSPOSED_PRODUCT: RefCell<Scratch<f32>> = const { RefCell::new(Scratch::new()) };
}

/// One product's shape and `b`, checked by `multiply`.
#[derive(Clone, Copy)]
struct Product<'a> {
    m: usize,
    k: usize,
    n: usize,
    b: Strided<'a, f32>,
    start: Start<'a, f32>,
    epilogue: Epilogue,
}

/// What a tile does with each entry's sum, once added to its start, as it stores it.
#[derive(Clone, Copy)]
enum Epilogue {
    /// Stores it, or its tanh.
    Store(Store),
    /// Multiplies it by 1 - h^2 (h laid out as c), and adds it to its row's sum (`row_sums`
    /// holds one for each of c's rows).
    TanhDerivative { h: *const f32, row_sums: *mut f32 },
}

impl Epilogue {
    /// The same, from row `row` and column `column` of a c of `m` rows on.
    fn at(self, row: usize, column: usize, m: usize) -> Self {
        match self {
            Epilogue::TanhDerivative { h, row_sums } => Epilogue::TanhDerivative {
                h: h.wrapping_add(row + column * m),
                row_sums: row_sums.wrapping_add(row),
            },
            store => store,
        }
    }
}

impl Product<'_> {
    /// Runs the product with `a` read in place if it is column-major and copied first if it
    /// is row-major; false, and nothing run, if it is neither.
    fn run_on_any(&self, path: SimdPath, a: Strided<f32>, c: &mut [f32]) -> bool {
        if a.is_column_major(self.m) {
            self.run(path, a.data, c);
        } else if a.column_stride == 1 {
            COLUMN_MAJOR_COPY.with_borrow_mut(|buffer| {
                let copy = buffer.get_mut(self.m * self.k);
                // SAFETY: `path_for_rows` checked that the rows are whole vectors and that
                // the processor has AVX2.
                #[cfg(target_arch = "x86_64")]
                unsafe {
                    copy_row_major_to_column_major(a.data, a.row_stride, (self.m, self.k), copy)
                };
                self.run(path, copy, c);
            });
        } else {
            return false;
        }
        true
    }

    /// Runs the product with `a` column-major `m x k`, in blocks of depth where `b` is a deep
    /// row-major matrix (see `sums_in_depth_blocks`): c holds each entry's chain of
    /// multiply-adds between blocks, so the sums are those of one pass. A start of c as it is
    /// is read from a copy, since the partial sums overwrite it.
    fn run(&self, path: SimdPath, a: &[f32], c: &mut [f32]) {
        debug_assert!(a.len() >= self.m * self.k);
        let depth_block = if self.sums_in_depth_blocks() {
            DEPTH_BLOCK
        } else {
            self.k
        };
        if depth_block < self.k && matches!(self.start, Start::Existing) {
            return EXISTING_START.with_borrow_mut(|buffer| {
                let existing = buffer.get_mut(c.len());
                existing.copy_from_slice(c);
                let start = Some((existing.as_ptr(), self.m));
                self.run_blocks(path, a, (depth_block, start), c.as_mut_ptr());
            });
        }
        let c = c.as_mut_ptr();
        let start = match self.start {
            Start::Zero => None,
            Start::PerRow(values) => Some((values.as_ptr(), 0)),
            Start::Existing => Some((c.cast_const(), self.m)),
        };
        self.run_blocks(path, a, (depth_block, start), c);
    }

    /// Runs the product in blocks of `depth_block` depths into the `m x n` c at `c`, each
    /// entry added at the end to the entry at `start` (a pointer to row 0 of column 0 and a
    /// column stride), if any.
    fn run_blocks(
        &self,
        path: SimdPath,
        a: &[f32],
        (depth_block, start): (usize, Option<(*const f32, usize)>),
        c: *mut f32,
    ) {
        let whole = Operands {
            m: self.m,
            k: self.k,
            a: a.as_ptr(),
            b: self.b.data.as_ptr(),
            rsb: self.b.row_stride,
            csb: self.b.column_stride,
            start,
            epilogue: self.epilogue,
            from_partial_sums: false,
            to_partial_sums: false,
            c,
        };
        for first in (0..self.k).step_by(depth_block) {
            let depths = depth_block.min(self.k - first);
            let operands = Operands {
                k: depths,
                a: whole.a.wrapping_add(first * self.m),
                b: whole.b.wrapping_add(first * whole.rsb),
                from_partial_sums: first > 0,
                to_partial_sums: first + depths < self.k,
                ..whole
            };
            // SAFETY: `multiply` checked that `a` is column-major `m x k`, that `b`'s strides
            // stay inside it for `k x n` entries (so for this block's depths from `first`),
            // that `c` (and h, if any) holds `m x n` and a start per row m entries, as does
            // the copy of c that `start` may point to; `path_for_rows` checked that the
            // processor has the tile's instructions and that m is whole vectors of it.
            #[cfg(target_arch = "x86_64")]
            unsafe {
                match path {
                    SimdPath::Avx512 => avx512::multiply(self.n, operands),
                    SimdPath::Avx2 => avx2::multiply(self.n, operands),
                    _ => unreachable!("no tiles for {path:?}"),
                }
            }
            #[cfg(not(target_arch = "x86_64"))]
            unreachable!("no tiles for {path:?} off x86-64");
        }
    }

    /// Whether `b` is row-major with each depth's row on cache lines of its own and deep enough
    /// that a tile's depths need more lines than the L1 cache's sets they fall in hold: a
    /// weight gradient dZ H^T, whose b is the layer's inputs transposed (and whose a, dZ, lies
    /// the same way). A 32 KiB 8-way L1 holds only 8 KiB of rows 256 bytes apart; in blocks of
    /// `DEPTH_BLOCK` depths each block's rows of a and b stay in it for every tile.
    fn sums_in_depth_blocks(&self) -> bool {
        const LINE_ENTRIES: usize = 16;
        self.b.column_stride == 1 && self.b.row_stride >= LINE_ENTRIES && self.k > DEPTH_BLOCK
    }
}

/// The depths of a block of `sums_in_depth_blocks`: 64 rows of a and 64 columns of b take
/// 16 KiB each. dZ H^T of 64 x 256 by 256 x 64 on a Zen 3 took 29.2-31.0 us in one pass,
/// 24.4-26.7 us copying b column-major first, and 22.3-23.0 us in blocks of 64 depths (blocks
/// of 16 25.1-25.7 us, of 32 23.3-23.6, of 128 22.2-24.7).
const DEPTH_BLOCK: usize = 64;

/// A product's operands as the tiles read them: `a` column-major `m x k`, `b` at strides
/// (`rsb`, `csb`), `c` column-major with `m` rows, and where each entry of `c` starts from (a
/// pointer to its row 0 of column 0 and a column stride), all moved to a tile's first row and
/// column by `at`.
#[derive(Clone, Copy)]
struct Operands {
    m: usize,
    k: usize,
    a: *const f32,
    b: *const f32,
    rsb: usize,
    csb: usize,
    start: Option<(*const f32, usize)>,
    epilogue: Epilogue,
    /// The sums go on from the partial sums c holds (a depth block after the first).
    from_partial_sums: bool,
    /// The sums are stored as they are, without the start or the epilogue, for the next
    /// depth block to go on from.
    to_partial_sums: bool,
    c: *mut f32,
}

impl Operands {
    /// The operands from row `row` and column `column` of `c` on.
    fn at(self, row: usize, column: usize) -> Self {
        Operands {
            a: self.a.wrapping_add(row),
            b: self.b.wrapping_add(column * self.csb),
            start: self
                .start
                .map(|(entry, stride)| (entry.wrapping_add(row + column * stride), stride)),
            epilogue: self.epilogue.at(row, column, self.m),
            c: self.c.wrapping_add(row + column * self.m),
            ..self
        }
    }
}

/// Whether `columns_in_vectors` runs this product: rows too few for a vector, at least a
/// vector's worth of columns, and b column-major.
fn sums_columns_in_vectors((m, n): (usize, usize), b: &Strided<f32>) -> bool {
    (2..8).contains(&m) && n >= 8 && b.row_stride == 1 && crate::kernels::has_avx2_fma()
}

/// A product of a few rows on a column-major batch (an output layer's logits): eight columns
/// of `c` at a time, a row's eight sums in one vector. Eight columns of `b` are read eight
/// depths at a time and transposed in registers, so that each vector holds one depth of eight
/// columns. Each sum runs in order of k from zero and is then added to its start, as the tiles'
/// do, so it has gemm's bits (twice as fast as gemm on a 2 x 64 by 64 x 256 product).
#[cfg(target_arch = "x86_64")]
mod columns_in_vectors {
    use super::{Start, Strided, transpose};
    use std::arch::x86_64::*;

    const LANES: usize = 8;

    /// SAFETY: the operands fit `m x k`, `k x n` and `m x n` (with a start per row of m
    /// entries), b is column-major, 2 <= m < 8, and the processor has AVX2 and FMA.
    #[target_feature(enable = "avx2,fma")]
    pub unsafe fn multiply(
        shape: (usize, usize, usize),
        a: Strided<f32>,
        b: Strided<f32>,
        start: Start<f32>,
        c: &mut [f32],
    ) {
        unsafe {
            match shape.0 {
                2 => rows::<2>(shape, a, b, start, c),
                3 => rows::<3>(shape, a, b, start, c),
                4 => rows::<4>(shape, a, b, start, c),
                5 => rows::<5>(shape, a, b, start, c),
                6 => rows::<6>(shape, a, b, start, c),
                _ => rows::<7>(shape, a, b, start, c),
            }
        }
    }

    #[target_feature(enable = "avx2,fma")]
    unsafe fn rows<const M: usize>(
        (m, k, n): (usize, usize, usize),
        a: Strided<f32>,
        b: Strided<f32>,
        start: Start<f32>,
        c: &mut [f32],
    ) {
        debug_assert_eq!(m, M);
        let csb = b.column_stride;
        // SAFETY (all reads below): `multiply` checked that a holds m x k entries at its
        // strides and b k x n, column-major.
        let a_entry = |row: usize, depth: usize| unsafe {
            *a.data
                .as_ptr()
                .add(row * a.row_stride + depth * a.column_stride)
        };
        let whole_columns = n - n % LANES;
        for first in (0..whole_columns).step_by(LANES) {
            let sums = unsafe { sums_of_columns::<M>(k, a_entry, &b, first) };
            add_to_starts(sums, first, start, c);
        }
        for column in whole_columns..n {
            for row in 0..M {
                let sum = (0..k).fold(0.0f32, |sum, depth| {
                    a_entry(row, depth).mul_add(b.data[depth + column * csb], sum)
                });
                let index = row + column * M;
                c[index] = start.added_to(sum, row, c[index]);
            }
        }
    }

    /// The sums of `M` rows for the eight columns from `first` on, in order of k.
    ///
    /// SAFETY: b is column-major and holds k entries of each of the columns.
    #[target_feature(enable = "avx2,fma")]
    unsafe fn sums_of_columns<const M: usize>(
        k: usize,
        a_entry: impl Fn(usize, usize) -> f32,
        b: &Strided<f32>,
        first: usize,
    ) -> [__m256; M] {
        let columns: [*const f32; LANES] = std::array::from_fn(|lane| unsafe {
            b.data.as_ptr().add((first + lane) * b.column_stride)
        });
        let mut sums = [_mm256_setzero_ps(); M];
        let whole_depths = k - k % LANES;
        for depth in (0..whole_depths).step_by(LANES) {
            let loaded = columns.map(|column| unsafe { _mm256_loadu_ps(column.add(depth)) });
            for (offset, entries) in transpose(loaded).into_iter().enumerate() {
                for (row, sum) in sums.iter_mut().enumerate() {
                    let weight = _mm256_set1_ps(a_entry(row, depth + offset));
                    *sum = _mm256_fmadd_ps(weight, entries, *sum);
                }
            }
        }
        for depth in whole_depths..k {
            let entries = columns.map(|column| unsafe { *column.add(depth) });
            let entries = unsafe { _mm256_loadu_ps(entries.as_ptr()) };
            for (row, sum) in sums.iter_mut().enumerate() {
                *sum = _mm256_fmadd_ps(_mm256_set1_ps(a_entry(row, depth)), entries, *sum);
            }
        }
        sums
    }

    /// Writes each sum plus its start into c (column-major, M rows), from column `first` on.
    fn add_to_starts<const M: usize>(
        sums: [__m256; M],
        first: usize,
        start: Start<f32>,
        c: &mut [f32],
    ) {
        for (row, vector) in sums.into_iter().enumerate() {
            let mut lanes = [0.0f32; LANES];
            // SAFETY: `lanes` holds a vector's eight entries.
            unsafe { _mm256_storeu_ps(lanes.as_mut_ptr(), vector) };
            for (lane, sum) in lanes.into_iter().enumerate() {
                let index = row + (first + lane) * M;
                c[index] = start.added_to(sum, row, c[index]);
            }
        }
    }
}

/// A product of one row on a column-major batch (a value head's values): each column's dot
/// product with the row, eight depths to a vector (a chain of multiply-adds over the whole
/// vectors of depth, then its lanes summed in pairs, the depths left over multiplied and added
/// in order), eight columns at a time so that their chains overlap. Its own order, not the
/// tiles' (the one entry of a column would be a single chain of k multiply-adds, each waiting
/// on the one before), but the same on every processor with FMA.
#[cfg(target_arch = "x86_64")]
mod dot_products {
    use super::{Start, Strided};
    use std::arch::x86_64::*;

    const LANES: usize = 8;
    const COLUMNS: usize = 8;

    /// SAFETY: a holds its 1 x k entries contiguously, b k x n column-major, c n entries (and
    /// a start per row 1); the processor has AVX2 and FMA.
    #[target_feature(enable = "avx2,fma")]
    pub unsafe fn multiply(
        (k, n): (usize, usize),
        a: Strided<f32>,
        b: Strided<f32>,
        start: Start<f32>,
        c: &mut [f32],
    ) {
        let row = &a.data[..k];
        let column = |j: usize| &b.data[j * b.column_stride..][..k];
        let mut first = 0;
        while first + COLUMNS <= n {
            let sums = unsafe { dots::<COLUMNS>(row, std::array::from_fn(|i| column(first + i))) };
            for (i, sum) in sums.into_iter().enumerate() {
                c[first + i] = start.added_to(sum, 0, c[first + i]);
            }
            first += COLUMNS;
        }
        for (j, entry) in c.iter_mut().enumerate().take(n).skip(first) {
            let [sum] = unsafe { dots::<1>(row, [column(j)]) };
            *entry = start.added_to(sum, 0, *entry);
        }
    }

    /// The dot products of `row` with each of `columns` (each as long as `row`).
    #[target_feature(enable = "avx2,fma")]
    unsafe fn dots<const C: usize>(row: &[f32], columns: [&[f32]; C]) -> [f32; C] {
        let k = row.len();
        let whole = k - k % LANES;
        let mut sums = [_mm256_setzero_ps(); C];
        for depth in (0..whole).step_by(LANES) {
            // SAFETY: depth + 8 <= k entries of the row and of each column.
            let weights = unsafe { _mm256_loadu_ps(row.as_ptr().add(depth)) };
            for (sum, column) in sums.iter_mut().zip(&columns) {
                let entries = unsafe { _mm256_loadu_ps(column.as_ptr().add(depth)) };
                *sum = _mm256_fmadd_ps(weights, entries, *sum);
            }
        }
        std::array::from_fn(|i| {
            let halves = _mm_add_ps(
                _mm256_castps256_ps128(sums[i]),
                _mm256_extractf128_ps::<1>(sums[i]),
            );
            let pairs = _mm_add_ps(halves, _mm_movehl_ps(halves, halves));
            let lanes = _mm_add_ss(pairs, _mm_movehdup_ps(pairs));
            let total = _mm_cvtss_f32(lanes);
            (whole..k).fold(total, |sum, depth| {
                row[depth].mul_add(columns[i][depth], sum)
            })
        })
    }
}

/// The 8 x 8 transpose: vector d of the result holds entry d of each input vector.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn transpose(rows: [std::arch::x86_64::__m256; 8]) -> [std::arch::x86_64::__m256; 8] {
    use std::arch::x86_64::*;
    let [r0, r1, r2, r3, r4, r5, r6, r7] = rows;
    let (t0, t1) = (_mm256_unpacklo_ps(r0, r1), _mm256_unpackhi_ps(r0, r1));
    let (t2, t3) = (_mm256_unpacklo_ps(r2, r3), _mm256_unpackhi_ps(r2, r3));
    let (t4, t5) = (_mm256_unpacklo_ps(r4, r5), _mm256_unpackhi_ps(r4, r5));
    let (t6, t7) = (_mm256_unpacklo_ps(r6, r7), _mm256_unpackhi_ps(r6, r7));
    let s0 = _mm256_shuffle_ps::<0x44>(t0, t2);
    let s1 = _mm256_shuffle_ps::<0xEE>(t0, t2);
    let s2 = _mm256_shuffle_ps::<0x44>(t1, t3);
    let s3 = _mm256_shuffle_ps::<0xEE>(t1, t3);
    let s4 = _mm256_shuffle_ps::<0x44>(t4, t6);
    let s5 = _mm256_shuffle_ps::<0xEE>(t4, t6);
    let s6 = _mm256_shuffle_ps::<0x44>(t5, t7);
    let s7 = _mm256_shuffle_ps::<0xEE>(t5, t7);
    [
        _mm256_permute2f128_ps::<0x20>(s0, s4),
        _mm256_permute2f128_ps::<0x20>(s1, s5),
        _mm256_permute2f128_ps::<0x20>(s2, s6),
        _mm256_permute2f128_ps::<0x20>(s3, s7),
        _mm256_permute2f128_ps::<0x31>(s0, s4),
        _mm256_permute2f128_ps::<0x31>(s1, s5),
        _mm256_permute2f128_ps::<0x31>(s2, s6),
        _mm256_permute2f128_ps::<0x31>(s3, s7),
    ]
}

/// Defines the tiles for one vector width: `COLUMNS` columns of `c` at a time, and as many
/// vectors of rows as the registers hold (the widest first, down to one vector), each entry a
/// chain of multiply-adds in order of k kept in a register.
macro_rules! fma_tiles {
    ($isa:ident, $features:literal, $lanes:literal, [$($vectors:literal),+],
     $zero:ident, $load:ident, $splat:ident, $fma:ident, $add:ident, $sub:ident, $mul:ident,
     $store:ident) => {
        #[cfg(target_arch = "x86_64")]
        mod $isa {
            use super::Operands;
            use std::arch::x86_64::*;

            /// Columns of `c` a tile covers: with the widest rows, 12 or 24 accumulators.
            const COLUMNS: usize = 6;

            /// SAFETY: `a` is column-major `m x k`, `b` holds `k x n` entries at its strides,
            /// `c` is column-major `m x n`, the start (if any) holds `m` rows for each of n
            /// columns at its stride, m is a multiple of the lanes, and the processor has
            /// these instructions.
            #[target_feature(enable = $features)]
            pub unsafe fn multiply(n: usize, operands: Operands) {
                let mut column = 0;
                while column + COLUMNS <= n {
                    unsafe { rows::<COLUMNS>(operands.at(0, column)) };
                    column += COLUMNS;
                }
                let rest = operands.at(0, column);
                unsafe {
                    match n - column {
                        0 => {}
                        1 => rows::<1>(rest),
                        2 => rows::<2>(rest),
                        3 => rows::<3>(rest),
                        4 => rows::<4>(rest),
                        _ => rows::<5>(rest),
                    }
                }
            }

            /// Every row of `N` columns of `c`. One or two columns (a product run transposed
            /// for an output layer's weight gradient, the last columns of a rollout's batch)
            /// take taller tiles first: with only one vector of rows, their one or two chains
            /// of multiply-adds would each wait on the one before.
            #[target_feature(enable = $features)]
            unsafe fn rows<const N: usize>(operands: Operands) {
                let mut row = 0;
                match N {
                    1 => {
                        while row + 8 * $lanes <= operands.m {
                            unsafe { tile::<8, N>(operands.at(row, 0)) };
                            row += 8 * $lanes;
                        }
                    }
                    2 => {
                        while row + 4 * $lanes <= operands.m {
                            unsafe { tile::<4, N>(operands.at(row, 0)) };
                            row += 4 * $lanes;
                        }
                    }
                    _ => {}
                }
                $(
                    while row + $vectors * $lanes <= operands.m {
                        unsafe { tile::<$vectors, N>(operands.at(row, 0)) };
                        row += $vectors * $lanes;
                    }
                )+
            }

            /// `V` vectors of rows by `N` columns of `c` from the operands' first row and
            /// column, each entry's sum added to its start (if any).
            #[target_feature(enable = $features)]
            unsafe fn tile<const V: usize, const N: usize>(operands: Operands) {
                use super::{Epilogue, Store};
                let Operands { m, k, a, b, rsb, csb, start, epilogue, c, .. } = operands;
                let mut sums = [[$zero(); V]; N];
                if operands.from_partial_sums {
                    for (column, sum) in sums.iter_mut().enumerate() {
                        for (v, s) in sum.iter_mut().enumerate() {
                            *s = unsafe { $load(c.add(column * m + v * $lanes)) };
                        }
                    }
                }
                for depth in 0..k {
                    let a_column = unsafe { a.add(depth * m) };
                    let b_row = unsafe { b.add(depth * rsb) };
                    let a_part: [_; V] =
                        std::array::from_fn(|v| unsafe { $load(a_column.add(v * $lanes)) });
                    for (column, sum) in sums.iter_mut().enumerate() {
                        let b_entry = $splat(unsafe { *b_row.add(column * csb) });
                        for (s, &a_v) in sum.iter_mut().zip(&a_part) {
                            *s = $fma(a_v, b_entry, *s);
                        }
                    }
                }
                if operands.to_partial_sums {
                    for (column, sum) in sums.iter().enumerate() {
                        for (v, &s) in sum.iter().enumerate() {
                            unsafe { $store(c.add(column * m + v * $lanes), s) };
                        }
                    }
                    return;
                }
                // The tiles run a row's columns in order, so each row's sum adds them in order.
                let mut totals = match epilogue {
                    Epilogue::TanhDerivative { row_sums, .. } => Some::<[_; V]>(
                        std::array::from_fn(|v| unsafe { $load(row_sums.add(v * $lanes)) }),
                    ),
                    Epilogue::Store(_) => None,
                };
                for (column, sum) in sums.iter().enumerate() {
                    for (v, &s) in sum.iter().enumerate() {
                        let out = unsafe { c.add(column * m + v * $lanes) };
                        let value = match start {
                            Some((entry, stride)) => {
                                $add(s, unsafe { $load(entry.add(column * stride + v * $lanes)) })
                            }
                            None => s,
                        };
                        let value = match epilogue {
                            Epilogue::TanhDerivative { h, .. } => {
                                let h = unsafe { $load(h.add(column * m + v * $lanes)) };
                                $mul(value, $sub($splat(1.0), $mul(h, h)))
                            }
                            Epilogue::Store(_) => value,
                        };
                        unsafe { $store(out, value) };
                        if let Some(totals) = &mut totals {
                            totals[v] = $add(totals[v], value);
                        }
                    }
                }
                if let (Some(totals), Epilogue::TanhDerivative { row_sums, .. }) = (totals, epilogue)
                {
                    for (v, &total) in totals.iter().enumerate() {
                        unsafe { $store(row_sums.add(v * $lanes), total) };
                    }
                }
                if let Epilogue::Store(Store::Tanh) = epilogue {
                    for column in 0..N {
                        // SAFETY: this tile's rows of the column, just stored above.
                        let entries = unsafe {
                            std::slice::from_raw_parts_mut(c.add(column * m), V * $lanes)
                        };
                        for entry in entries {
                            *entry = crate::nn::rational_tanh(*entry);
                        }
                    }
                }
            }
        }
    };
}

fma_tiles!(
    avx2,
    "avx2,fma",
    8,
    [2, 1],
    _mm256_setzero_ps,
    _mm256_loadu_ps,
    _mm256_set1_ps,
    _mm256_fmadd_ps,
    _mm256_add_ps,
    _mm256_sub_ps,
    _mm256_mul_ps,
    _mm256_storeu_ps
);
fma_tiles!(
    avx512,
    "avx512f,avx2,fma",
    16,
    [4, 2, 1],
    _mm512_setzero_ps,
    _mm512_loadu_ps,
    _mm512_set1_ps,
    _mm512_fmadd_ps,
    _mm512_add_ps,
    _mm512_sub_ps,
    _mm512_mul_ps,
    _mm512_storeu_ps
);

#[cfg(test)]
mod tests {
    use super::*;

    fn numbers(len: usize, seed: usize) -> Vec<f32> {
        (0..len)
            .map(|i| (((i * 37 + seed * 11) % 101) as f32 - 50.0) / 7.3)
            .collect()
    }

    /// An `m x k` matrix's data read column-major and row-major, as the tiles take `a`.
    fn both_layouts(data: &[f32], (m, k): (usize, usize)) -> [Strided<'_, f32>; 2] {
        [(1, m), (k, 1)].map(|(row_stride, column_stride)| Strided {
            data,
            row_stride,
            column_stride,
        })
    }

    /// Entry (i, j) of c as the tiles promise it: a chain of multiply-adds from zero in order
    /// of k, then added to c.
    fn in_order(
        a: &Strided<f32>,
        b: &Strided<f32>,
        k: usize,
        (i, j): (usize, usize),
        start: f32,
    ) -> f32 {
        (0..k).fold(0.0f32, |sum, depth| {
            let a_entry = a.data[i * a.row_stride + depth * a.column_stride];
            let b_entry = b.data[depth * b.row_stride + j * b.column_stride];
            a_entry.mul_add(b_entry, sum)
        }) + start
    }

    /// Runs the product from each of the three starts (zero, c as it is, a value per row) and
    /// checks every entry against `in_order`, bit for bit.
    fn assert_summed_in_order(
        shape: (usize, usize, usize),
        a: Strided<f32>,
        b: Strided<f32>,
        case: &str,
    ) {
        let (m, k, n) = shape;
        let (before, per_row) = (numbers(m * n, 3), numbers(m, 4));
        for start in [Start::Zero, Start::Existing, Start::PerRow(&per_row)] {
            let mut c = before.clone();
            assert!(multiply(shape, a, b, start, Store::Sum, &mut c));
            for (index, &got) in c.iter().enumerate() {
                let (i, j) = (index % m, index / m);
                let from = match start {
                    Start::Zero => 0.0,
                    Start::Existing => before[index],
                    Start::PerRow(values) => values[i],
                };
                let want = in_order(&a, &b, k, (i, j), from);
                assert_eq!(
                    got.to_bits(),
                    want.to_bits(),
                    "{m}x{k} * {k}x{n}, {case}, entry ({i}, {j}), {start:?}"
                );
            }
        }
    }

    #[test]
    fn every_entry_is_summed_in_order_of_k_then_added_to_its_start() {
        if path_for_rows(8).is_none() {
            return;
        }
        // 24 and 80 rows are not whole 512-bit vectors: an AVX-512 processor runs those on its
        // 256-bit tiles and the others on its 512-bit ones. Six columns fill a tile; 5, 13 and
        // 14 leave remainders; one or two columns take taller tiles; k = 1 is one product per
        // entry.
        for m in [8, 24, 64, 80] {
            for k in [1, 3, 64, 100] {
                for n in [1, 2, 5, 6, 13, 14] {
                    let (a_data, b_data) = (numbers(m * k, 1), numbers(k * n, 2));
                    let a_layouts = [(1, m), (k, 1)];
                    let b_layouts = [(1, k), (n, 1)];
                    for (row_stride, column_stride) in a_layouts {
                        for (b_rows, b_columns) in b_layouts {
                            let a = Strided {
                                data: &a_data,
                                row_stride,
                                column_stride,
                            };
                            let b = Strided {
                                data: &b_data,
                                row_stride: b_rows,
                                column_stride: b_columns,
                            };
                            let case = format!("a strides ({row_stride}, {column_stride})");
                            assert_summed_in_order((m, k, n), a, b, &case);
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn a_product_of_two_rows_and_row_major_b_runs_transposed_to_the_same_sums() {
        if path_for_rows(8).is_none() {
            return;
        }
        // An output layer's weight gradient: 1 or 2 rows, k samples, b the transposed inputs.
        for (m, k, n) in [(2, 256, 64), (1, 7, 8), (3, 100, 24)] {
            let (a_data, b_data) = (numbers(m * k, 1), numbers(n * k, 2));
            let a = Strided {
                data: &a_data,
                row_stride: 1,
                column_stride: m,
            };
            let b = Strided {
                data: &b_data,
                row_stride: n,
                column_stride: 1,
            };
            assert_summed_in_order((m, k, n), a, b, "transposed");
        }
    }

    #[test]
    fn a_deep_row_major_b_summed_in_depth_blocks_gives_the_same_sums() {
        if path_for_rows(8).is_none() {
            return;
        }
        // A hidden layer's weight gradient dZ H^T (64 units, a minibatch of 256: four whole
        // blocks), a depth that leaves a short last block, two blocks, and a b whose rows lie
        // further apart than its columns (a window of a wider matrix).
        for (m, k, n, row_stride) in [(64, 256, 64, 64), (16, 136, 70, 70), (8, 128, 16, 21)] {
            let (a_data, b_data) = (numbers(m * k, 1), numbers(k * row_stride, 2));
            let b = Strided {
                data: &b_data,
                row_stride,
                column_stride: 1,
            };
            for a in both_layouts(&a_data, (m, k)) {
                let case = format!("a strides ({}, {})", a.row_stride, a.column_stride);
                assert_summed_in_order((m, k, n), a, b, &case);
            }
        }
    }

    #[test]
    fn a_product_of_one_row_on_a_column_major_batch_sums_each_column_in_lanes_of_eight() {
        if !crate::kernels::has_avx2_fma() {
            return;
        }
        // Entry j as `dot_products` promises it: eight chains over the whole vectors of depth,
        // lanes l and l + 4 added, then those pairs ((0 + 2) + (1 + 3)), then the depths left
        // over in order, then the start.
        let in_lanes = |row: &[f32], column: &[f32], start: f32| {
            let whole = row.len() - row.len() % 8;
            let lane = |l: usize| {
                (l..whole)
                    .step_by(8)
                    .fold(0.0f32, |sum, d| row[d].mul_add(column[d], sum))
            };
            let halves: [f32; 4] = std::array::from_fn(|l| lane(l) + lane(l + 4));
            let total = (halves[0] + halves[2]) + (halves[1] + halves[3]);
            (whole..row.len()).fold(total, |sum, d| row[d].mul_add(column[d], sum)) + start
        };
        // A value head on a minibatch (eight columns at a time) and on a rollout's eight
        // environments, columns left over, depths left over, and a depth of less than a vector.
        for (k, n) in [(64, 256), (64, 8), (13, 53), (5, 9)] {
            let (a_data, b_data) = (numbers(k, 1), numbers(k * n, 2));
            let b = Strided {
                data: &b_data,
                row_stride: 1,
                column_stride: k,
            };
            let (before, bias) = (numbers(n, 3), [0.37f32]);
            for a in both_layouts(&a_data, (1, k)) {
                for start in [Start::Zero, Start::Existing, Start::PerRow(&bias)] {
                    let mut c = before.clone();
                    assert!(multiply((1, k, n), a, b, start, Store::Sum, &mut c));
                    for (j, &got) in c.iter().enumerate() {
                        let from = match start {
                            Start::Zero => 0.0,
                            Start::Existing => before[j],
                            Start::PerRow(values) => values[0],
                        };
                        let want = in_lanes(&a_data, &b_data[j * k..][..k], from);
                        assert_eq!(got.to_bits(), want.to_bits(), "1x{k} * {k}x{n}, column {j}");
                    }
                }
            }
        }
    }

    #[test]
    fn a_product_of_a_few_rows_on_a_column_major_batch_gives_the_same_sums() {
        if !crate::kernels::has_avx2_fma() {
            return;
        }
        // Output layers' logits (2 or 4 rows) on a minibatch and on a rollout's 8 environments;
        // depths that leave a remainder of eight, columns that leave some over, k = 1.
        for (m, k, n) in [(2, 64, 256), (4, 64, 8), (3, 13, 21), (7, 5, 9), (2, 1, 8)] {
            let (a_data, b_data) = (numbers(m * k, 1), numbers(k * n, 2));
            let b = Strided {
                data: &b_data,
                row_stride: 1,
                column_stride: k,
            };
            for a in both_layouts(&a_data, (m, k)) {
                let case = format!("a strides ({}, {})", a.row_stride, a.column_stride);
                assert_summed_in_order((m, k, n), a, b, &case);
            }
        }
    }

    #[test]
    fn a_product_through_the_tanh_derivative_gives_the_bits_of_the_product_then_the_passes() {
        if path_for_rows(8).is_none() {
            return;
        }
        // W^T dZ into a hidden layer of 8 or 64 units (W^T read row-major, as the backward
        // pass does, and column-major), and a deep row-major b, summed in depth blocks; h
        // within (-1, 1) like a tanh layer's outputs.
        for (m, k, n, b_rows_apart) in [
            (64, 64, 256, false),
            (8, 2, 13, false),
            (64, 3, 7, false),
            (16, 150, 20, true),
        ] {
            let (a_data, b_data) = (numbers(m * k, 1), numbers(k * n, 2));
            let h: Vec<f32> = numbers(m * n, 3).iter().map(|x| x / 8.0).collect();
            let (row_stride, column_stride) = if b_rows_apart { (n, 1) } else { (1, k) };
            let b = Strided {
                data: &b_data,
                row_stride,
                column_stride,
            };
            for (row_stride, column_stride) in [(k, 1), (1, m)] {
                let a = Strided {
                    data: &a_data,
                    row_stride,
                    column_stride,
                };
                let (mut c, mut row_sums) = (vec![f32::NAN; m * n], vec![f32::NAN; m]);
                let product = multiply_times_tanh_derivative;
                assert!(product((m, k, n), a, b, &h, &mut c, &mut row_sums));
                let mut want_sums = vec![0.0f32; m];
                for (index, &got) in c.iter().enumerate() {
                    let (i, j) = (index % m, index / m);
                    let want = in_order(&a, &b, k, (i, j), 0.0) * (1.0 - h[index] * h[index]);
                    assert_eq!(
                        got.to_bits(),
                        want.to_bits(),
                        "{m}x{k}x{n}, entry ({i}, {j})"
                    );
                    // The bias gradient's pass: each row from zero, column by column.
                    want_sums[i] += want;
                }
                let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&row_sums), bits(&want_sums), "{m}x{k}x{n}, row sums");
            }
        }
        let (a, b, h) = (numbers(2 * 4, 1), numbers(4 * 9, 2), numbers(2 * 9, 3));
        let strided = |data, rows| Strided {
            data,
            row_stride: 1,
            column_stride: rows,
        };
        let (mut c, mut row_sums) = (vec![7.0; 2 * 9], vec![7.0; 2]);
        let (a, b) = (strided(&a, 2), strided(&b, 4));
        let product = multiply_times_tanh_derivative;
        assert!(!product((2, 4, 9), a, b, &h, &mut c, &mut row_sums));
        assert_eq!((c, row_sums), (vec![7.0; 18], vec![7.0; 2]));
    }

    #[test]
    fn a_product_stored_as_its_tanh_gives_the_bits_of_the_product_then_the_tanh_pass() {
        if path_for_rows(8).is_none() {
            return;
        }
        // A hidden layer's outputs on a minibatch, the input layer's, edge tiles, and a deep
        // row-major b, summed in depth blocks; a scaled by 1/8k and the bias by 1/8 so that
        // most pre-activations are where tanh is not flat.
        for (m, k, n, b_rows_apart) in [
            (64, 64, 256, false),
            (64, 4, 256, false),
            (16, 3, 7, false),
            (8, 1, 8, false),
            (16, 150, 20, true),
        ] {
            let scaled = |len, seed, by: usize| -> Vec<f32> {
                numbers(len, seed).iter().map(|x| x / by as f32).collect()
            };
            let (a_data, b_data, bias) =
                (scaled(m * k, 1, 8 * k), numbers(k * n, 2), scaled(m, 4, 8));
            let (row_stride, column_stride) = if b_rows_apart { (n, 1) } else { (1, k) };
            let b = Strided {
                data: &b_data,
                row_stride,
                column_stride,
            };
            for a in both_layouts(&a_data, (m, k)) {
                let mut c = vec![f32::NAN; m * n];
                assert!(multiply(
                    (m, k, n),
                    a,
                    b,
                    Start::PerRow(&bias),
                    Store::Tanh,
                    &mut c
                ));
                let mut unsaturated = 0;
                for (index, &got) in c.iter().enumerate() {
                    let (i, j) = (index % m, index / m);
                    let want = crate::nn::rational_tanh(in_order(&a, &b, k, (i, j), bias[i]));
                    assert_eq!(
                        got.to_bits(),
                        want.to_bits(),
                        "{m}x{k}x{n}, entry ({i}, {j})"
                    );
                    unsaturated += usize::from(want.abs() < 0.9);
                }
                assert!(2 * unsaturated > m * n, "{m}x{k}x{n}: mostly saturated");
            }
        }
        let (a, b) = (numbers(2 * 4, 1), numbers(4 * 9, 2));
        let strided = |data, rows| Strided {
            data,
            row_stride: 1,
            column_stride: rows,
        };
        let mut c = vec![7.0; 2 * 9];
        let (a, b) = (strided(&a, 2), strided(&b, 4));
        assert!(!multiply((2, 4, 9), a, b, Start::Zero, Store::Tanh, &mut c));
        assert_eq!(c, vec![7.0; 18]);
    }

    #[test]
    fn products_with_rows_that_fill_no_vector_or_no_depth_are_left_to_gemm() {
        let (a, b) = (numbers(2 * 4, 1), numbers(4 * 3, 2));
        let mut c = vec![7.0; 2 * 3];
        let strided = |data, rows| Strided {
            data,
            row_stride: 1,
            column_stride: rows,
        };
        let empty = Strided {
            data: &[],
            row_stride: 4,
            column_stride: 1,
        };
        let mut untouched = vec![7.0; 8 * 3];
        assert!(!multiply(
            (8, 0, 3),
            empty,
            empty,
            Start::Existing,
            Store::Sum,
            &mut untouched
        ));
        assert_eq!(untouched, vec![7.0; 24]);
        assert!(!multiply(
            (2, 4, 3),
            strided(&a, 2),
            strided(&b, 4),
            Start::Existing,
            Store::Sum,
            &mut c
        ));
        assert_eq!(c, vec![7.0; 6]);
    }
}
