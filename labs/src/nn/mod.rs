//! Small neural networks with analytic gradients: enough for CartPole and gridworld policies,
//! written out so the backward pass can be read next to the forward one.

pub mod adam;
pub mod categorical;
pub(crate) mod exp_ln;
pub mod fma_tiles;
pub mod grad_clip;
pub mod linalg;
pub mod mlp;
pub mod schedule;
pub mod tabular_softmax;

/// A scratch buffer that grows but never shrinks, so that steps of different sizes sharing it
/// (a hidden layer's derivatives, then an output layer's) do not refill it with zeros each time
/// it grows back, and whose entries start on a cache line: a tile reads a column of 16 floats
/// in one line rather than two (on a Zen 3, a 64 x 256 by 256 x 64 weight gradient took 22.5 us
/// from an aligned batch and 27-29 us from one 16, 32 or 48 bytes further on). What it holds
/// is valid from a `get_mut` to the `get`s after it: a clone starts empty, since its own
/// allocation starts elsewhere on a line.
#[derive(Debug, Default)]
pub(crate) struct Scratch<T> {
    buffer: Vec<T>,
}

impl<T> Clone for Scratch<T> {
    fn clone(&self) -> Self {
        Scratch { buffer: Vec::new() }
    }
}

impl<T: Copy + Default> Scratch<T> {
    const LINE_BYTES: usize = 64;

    pub const fn new() -> Self {
        Scratch { buffer: Vec::new() }
    }

    /// The first `len` entries, grown if the buffer is shorter.
    pub fn get_mut(&mut self, len: usize) -> &mut [T] {
        let spare = Self::LINE_BYTES / size_of::<T>();
        if self.buffer.len() < len + spare {
            self.buffer.resize(len + spare, T::default());
        }
        let start = self.start();
        &mut self.buffer[start..start + len]
    }

    /// The first `len` entries as the last `get_mut` left them.
    pub fn get(&self, len: usize) -> &[T] {
        let start = self.start();
        &self.buffer[start..start + len]
    }

    fn start(&self) -> usize {
        let spare = Self::LINE_BYTES / size_of::<T>();
        match self.buffer.as_ptr().align_offset(Self::LINE_BYTES) {
            offset if offset < spare => offset,
            _ => 0,
        }
    }
}

/// The scalar of a network: f32 for training speed, f64 for gradient checks.
pub trait Float:
    nalgebra::RealField + Copy + Default + Send + Sync + std::iter::Sum + std::fmt::Debug + 'static
{
    fn of_f64(x: f64) -> Self;
    fn as_f64(self) -> f64;
    /// The hyperbolic tangent of every entry; f32 uses a vectorised rational approximation.
    fn tanh_in_place(values: &mut [Self]);
    /// e^x of every entry; f32 uses `exp_ln`'s vectorised polynomial, f64 libm.
    fn exp_in_place(values: &mut [Self]);
    /// ln x of every entry; f32 uses `exp_ln`'s vectorised polynomial, f64 libm.
    fn ln_in_place(values: &mut [Self]);
    /// `c = alpha * a * b + beta * c` with explicit strides (see `linalg::gemm`).
    #[allow(clippy::too_many_arguments)]
    fn raw_gemm(
        m: usize,
        k: usize,
        n: usize,
        alpha: Self,
        a: &[Self],
        rsa: isize,
        csa: isize,
        b: &[Self],
        rsb: isize,
        csb: isize,
        beta: Self,
        c: &mut [Self],
        rsc: isize,
        csc: isize,
    );
    /// `c = start + a b` (or its tanh, as `store` says) on `fma_tiles` where they run this
    /// product; false where they do not, leaving `c` alone. `c` is column-major `m x n`. Only
    /// f32 has tiles: f64 runs the gradient checks alone, where gemm's kernels are fast enough.
    fn fma_tiles(
        _shape: (usize, usize, usize),
        _a: fma_tiles::Strided<Self>,
        _b: fma_tiles::Strided<Self>,
        _start: linalg::Start<Self>,
        _store: fma_tiles::Store,
        _c: &mut [Self],
    ) -> bool {
        false
    }
    /// `c = (a b) * (1 - h^2)` and c's row sums on `fma_tiles`, where they run it; false,
    /// leaving both alone, where they do not.
    fn fma_tiles_times_tanh_derivative(
        _shape: (usize, usize, usize),
        _a: fma_tiles::Strided<Self>,
        _b: fma_tiles::Strided<Self>,
        _h: &[Self],
        _c: &mut [Self],
        _row_sums: &mut [Self],
    ) -> bool {
        false
    }
}

macro_rules! impl_float {
    ($t:ty, $gemm:path, $tanh:path, $exp:path, $ln:path $(, $override:item)*) => {
        impl Float for $t {
            #[inline]
            fn of_f64(x: f64) -> Self {
                x as $t
            }
            #[inline]
            fn as_f64(self) -> f64 {
                self as f64
            }
            fn tanh_in_place(values: &mut [Self]) {
                $tanh(values)
            }
            fn exp_in_place(values: &mut [Self]) {
                $exp(values)
            }
            fn ln_in_place(values: &mut [Self]) {
                $ln(values)
            }
            fn raw_gemm(
                m: usize,
                k: usize,
                n: usize,
                alpha: Self,
                a: &[Self],
                rsa: isize,
                csa: isize,
                b: &[Self],
                rsb: isize,
                csb: isize,
                beta: Self,
                c: &mut [Self],
                rsc: isize,
                csc: isize,
            ) {
                // SAFETY: `linalg::gemm` checks that every index the strides reach is in bounds.
                unsafe {
                    $gemm(
                        m,
                        k,
                        n,
                        alpha,
                        a.as_ptr(),
                        rsa,
                        csa,
                        b.as_ptr(),
                        rsb,
                        csb,
                        beta,
                        c.as_mut_ptr(),
                        rsc,
                        csc,
                    )
                }
            }
            $($override)*
        }
    };
}

impl_float!(
    f32,
    faer_sgemm,
    tanh_f32,
    exp_ln::exp_in_place_f32,
    exp_ln::ln_in_place_f32,
    fn fma_tiles(
        shape: (usize, usize, usize),
        a: fma_tiles::Strided<f32>,
        b: fma_tiles::Strided<f32>,
        start: linalg::Start<f32>,
        store: fma_tiles::Store,
        c: &mut [f32],
    ) -> bool {
        fma_tiles::multiply(shape, a, b, start, store, c)
    },
    fn fma_tiles_times_tanh_derivative(
        shape: (usize, usize, usize),
        a: fma_tiles::Strided<f32>,
        b: fma_tiles::Strided<f32>,
        h: &[f32],
        c: &mut [f32],
        row_sums: &mut [f32],
    ) -> bool {
        fma_tiles::multiply_times_tanh_derivative(shape, a, b, h, c, row_sums)
    }
);
impl_float!(f64, faer_dgemm, tanh_f64, exp_f64, ln_f64);

fn tanh_f64(values: &mut [f64]) {
    values.iter_mut().for_each(|v| *v = v.tanh());
}

fn exp_f64(values: &mut [f64]) {
    values.iter_mut().for_each(|v| *v = v.exp());
}

fn ln_f64(values: &mut [f64]) {
    values.iter_mut().for_each(|v| *v = v.ln());
}

/// Defines a function whose body is compiled three times, for baseline x86-64, for AVX2 with
/// FMA and for AVX-512, and run in the widest form the processor has (checked at run time): the
/// elementwise loops over activations and parameters then run 8 or 16 lanes wide instead of 4.
/// Only `mul_add` fuses, and Rust never reorders a float sum, so every form computes the same
/// bits.
macro_rules! vectorized_fn {
    (
        $(#[$meta:meta])*
        $vis:vis fn $name:ident $(<$($g:ident: $bound:path),*>)?
            ($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)? $body:block
    ) => {
        $(#[$meta])*
        $vis fn $name $(<$($g: $bound),*>)? ($($arg: $ty),*) $(-> $ret)? {
            #[inline(always)]
            fn baseline $(<$($g: $bound),*>)? ($($arg: $ty),*) $(-> $ret)? $body

            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx2,fma")]
            fn avx2 $(<$($g: $bound),*>)? ($($arg: $ty),*) $(-> $ret)? {
                baseline($($arg),*)
            }

            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx512f,avx512bw,avx512dq,avx512vl,avx2,fma")]
            fn avx512 $(<$($g: $bound),*>)? ($($arg: $ty),*) $(-> $ret)? {
                baseline($($arg),*)
            }

            #[cfg(target_arch = "x86_64")]
            if $crate::kernels::has_avx512() {
                // SAFETY: the processor has these AVX-512 subsets, AVX2 and FMA, checked just above.
                return unsafe { avx512($($arg),*) };
            }
            #[cfg(target_arch = "x86_64")]
            if $crate::kernels::has_avx2_fma() {
                // SAFETY: the processor has AVX2 and FMA, checked just above.
                return unsafe { avx2($($arg),*) };
            }
            baseline($($arg),*)
        }
    };
}
pub(crate) use vectorized_fn;

vectorized_fn! {
    fn tanh_f32(values: &mut [f32]) {
        values.iter_mut().for_each(|v| *v = rational_tanh(*v));
    }
}

/// tanh(x) ~ x P(x^2) / Q(x^2) on [-7.9, 7.9] and +-1 beyond, P cubic and Q quartic: the
/// minimax fit of `scripts/fit_tanh.py` (relative error 1.2e-7 in exact arithmetic, within six
/// float32 ulps as evaluated here, as Eigen's `generic_fast_tanh_float` of degrees 13 and 6 is),
/// without libm's branches, so loops over activations vectorise. (libm's tanhf took two thirds
/// of a training step; Eigen's nine multiply-adds a vector where these take seven, 4.9 us a
/// layer of 64 x 256 where these take 3.8 on a Zen 3.)
#[inline(always)]
fn rational_tanh(x: f32) -> f32 {
    const CLAMP: f32 = 7.905_311;
    let x = x.clamp(-CLAMP, CLAMP);
    let x2 = x * x;
    let p = x2.mul_add(1.146_021_5e-5, 2.953_365_7e-3);
    let p = p.mul_add(x2, 1.292_757_4e-1);
    let p = p.mul_add(x2, 9.999_998e-1);
    let q = x2.mul_add(2.470_607e-7, 2.390_386_2e-4);
    let q = q.mul_add(x2, 2.382_435_5e-2);
    let q = q.mul_add(x2, 4.626_077_4e-1);
    let q = q.mul_add(x2, 1.0);
    x * p / q
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_scratch_window_starts_on_a_cache_line_and_keeps_what_was_written_until_it_grows() {
        let mut scratch = super::Scratch::<f32>::new();
        for len in [5, 3, 4096, 17, 64 * 256] {
            let written: Vec<f32> = (0..len).map(|i| i as f32).collect();
            scratch.get_mut(len).copy_from_slice(&written);
            assert_eq!(scratch.get(len), &written[..]);
            assert_eq!(scratch.get(len).as_ptr() as usize % 64, 0, "length {len}");
        }
    }

    #[test]
    fn rational_tanh_is_within_six_float32_ulps_and_odd() {
        // Every 97th float from 1e-30 to 20: the linear part near 0, the curve, the clamp, and
        // the flat tail.
        let (mut worst, mut x) = (0.0f64, 1e-30f32);
        while x < 20.0 {
            let exact = f64::from(x).tanh();
            let got = super::rational_tanh(x);
            let nearest = exact as f32;
            let ulp = f64::from(f32::from_bits(nearest.to_bits() + 1) - nearest);
            worst = worst.max((f64::from(got) - exact).abs() / ulp);
            assert_eq!(super::rational_tanh(-x), -got, "tanh(-{x})");
            x = f32::from_bits(x.to_bits() + 97);
        }
        assert!(worst <= 6.0, "worst error {worst} ulps");
        assert_eq!(super::rational_tanh(0.0), 0.0);
        assert!((super::rational_tanh(50.0) - 1.0).abs() < 1e-6);
        assert!((super::rational_tanh(f32::INFINITY) - 1.0).abs() < 1e-6);
    }

    #[test]
    fn the_vectorised_tanh_loop_gives_the_same_bits_as_the_scalar_one() {
        let mut values: Vec<f32> = (0..1003).map(|i| (i as f32 - 500.0) * 0.013).collect();
        let scalar: Vec<f32> = values.iter().map(|&v| super::rational_tanh(v)).collect();
        super::tanh_f32(&mut values);
        assert_eq!(values, scalar);
    }
}

/// `c = alpha a b + beta c` in matrixmultiply's argument order, on the `gemm` crate's kernels
/// (which write `dst = alpha dst + beta lhs rhs`); they are a fifth faster than matrixmultiply
/// at these small shapes, except when each entry sums one or two products (the backward pass
/// through a 1-value or 2-logit output layer, where the tiles do not take it): there
/// matrixmultiply took 3.8 us where gemm took 11.7 us, on a batch of 256.
macro_rules! gemm_adapter {
    ($name:ident, $t:ty, $matrixmultiply:path) => {
        #[allow(clippy::too_many_arguments)]
        unsafe fn $name(
            m: usize,
            k: usize,
            n: usize,
            alpha: $t,
            a: *const $t,
            rsa: isize,
            csa: isize,
            b: *const $t,
            rsb: isize,
            csb: isize,
            beta: $t,
            c: *mut $t,
            rsc: isize,
            csc: isize,
        ) {
            if k == 2 {
                // SAFETY: forwarded unchanged from `linalg::gemm`, which checks the bounds.
                return unsafe {
                    $matrixmultiply(m, k, n, alpha, a, rsa, csa, b, rsb, csb, beta, c, rsc, csc)
                };
            }
            // SAFETY: forwarded unchanged from `linalg::gemm`, which checks the bounds.
            unsafe {
                gemm::gemm(
                    m,
                    n,
                    k,
                    c,
                    csc,
                    rsc,
                    beta != 0.0,
                    a,
                    csa,
                    rsa,
                    b,
                    csb,
                    rsb,
                    beta,
                    alpha,
                    false,
                    false,
                    false,
                    gemm::Parallelism::None,
                )
            }
        }
    };
}

gemm_adapter!(faer_sgemm, f32, matrixmultiply::sgemm);
gemm_adapter!(faer_dgemm, f64, matrixmultiply::dgemm);
