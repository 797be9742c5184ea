//! Small neural networks with analytic gradients: enough for CartPole and gridworld policies,
//! written out so the backward pass can be read next to the forward one.

pub mod adam;
pub mod categorical;
pub mod grad_clip;
pub mod linalg;
pub mod mlp;
pub mod schedule;
pub mod tabular_softmax;

/// The scalar of a network: f32 for training speed, f64 for gradient checks.
pub trait Float:
    nalgebra::RealField + Copy + Default + Send + Sync + std::iter::Sum + std::fmt::Debug + 'static
{
    fn of_f64(x: f64) -> Self;
    fn as_f64(self) -> f64;
    /// The hyperbolic tangent; f32 uses a vectorisable rational approximation.
    fn fast_tanh(self) -> Self;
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
}

macro_rules! impl_float {
    ($t:ty, $gemm:path, $tanh:path) => {
        impl Float for $t {
            fn of_f64(x: f64) -> Self {
                x as $t
            }
            fn as_f64(self) -> f64 {
                self as f64
            }
            fn fast_tanh(self) -> Self {
                $tanh(self)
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
        }
    };
}

impl_float!(f32, matrixmultiply::sgemm, rational_tanh);
impl_float!(f64, matrixmultiply::dgemm, f64::tanh);

/// tanh(x) ~ x P(x^2) / Q(x^2) on [-7.9, 7.9] and +-1 beyond, with the minimax coefficients of
/// Eigen's `generic_fast_tanh_float`: within a few float32 ulps, and without libm's branches,
/// so loops over activations vectorise. (libm's tanhf took two thirds of a training step.)
fn rational_tanh(x: f32) -> f32 {
    const CLAMP: f32 = 7.905_311;
    let x = x.clamp(-CLAMP, CLAMP);
    let x2 = x * x;
    let p = x2 * -2.760_768_5e-16 + 2.000_187_9e-13;
    let p = p * x2 + -8.604_671_5e-11;
    let p = p * x2 + 5.122_297e-8;
    let p = p * x2 + 1.485_722_4e-5;
    let p = p * x2 + 6.372_619_3e-4;
    let p = p * x2 + 4.893_524_6e-3;
    let q = x2 * 1.198_258_4e-6 + 1.185_347e-4;
    let q = q * x2 + 2.268_434_6e-3;
    let q = q * x2 + 4.893_525e-3;
    x * p / q
}

#[cfg(test)]
mod tests {
    #[test]
    fn rational_tanh_is_within_float32_precision() {
        let mut worst = 0.0f64;
        for i in -200_000..=200_000 {
            let x = i as f32 * 1e-4;
            let error = (f64::from(super::rational_tanh(x)) - f64::from(x).tanh()).abs();
            worst = worst.max(error);
        }
        assert!(worst < 1e-6, "worst absolute error {worst}");
        assert!((super::rational_tanh(50.0) - 1.0).abs() < 1e-6);
        assert!((super::rational_tanh(-50.0) + 1.0).abs() < 1e-6);
    }
}
