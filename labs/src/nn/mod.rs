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
    ($t:ty, $gemm:path) => {
        impl Float for $t {
            fn of_f64(x: f64) -> Self {
                x as $t
            }
            fn as_f64(self) -> f64 {
                self as f64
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

impl_float!(f32, matrixmultiply::sgemm);
impl_float!(f64, matrixmultiply::dgemm);
