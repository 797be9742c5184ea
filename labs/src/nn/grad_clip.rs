//! Global gradient-norm clipping (Pascanu et al. 2013), as `torch.nn.utils.clip_grad_norm_`:
//! if the norm over all gradients exceeds the limit, scale them all by limit / (norm + 1e-6).

use super::Float;
use super::vectorized_fn;

/// Clips in place and returns the norm before clipping.
pub fn clip_grad_norm<T: Float>(grads: &mut [&mut [T]], max_norm: f64) -> f64 {
    let norm = grads.iter().map(|g| sum_of_squares(g)).sum::<f64>().sqrt();
    if norm > max_norm {
        let scale = T::of_f64(max_norm / (norm + 1e-6));
        grads.iter_mut().for_each(|g| scale_in_place(g, scale));
    }
    norm
}

vectorized_fn! {
    /// The sum of squares in f64, accumulated in eight interleaved partial sums: a single
    /// running sum is one long dependency chain that no vector unit can shorten.
    fn sum_of_squares<T: Float>(values: &[T]) -> f64 {
        const LANES: usize = 8;
        let mut partial = [0.0f64; LANES];
        let chunks = values.chunks_exact(LANES);
        let tail: f64 = chunks.remainder().iter().map(|&g| g.as_f64() * g.as_f64()).sum();
        for chunk in chunks {
            for (sum, &g) in partial.iter_mut().zip(chunk) {
                *sum += g.as_f64() * g.as_f64();
            }
        }
        partial.iter().sum::<f64>() + tail
    }
}

vectorized_fn! {
    fn scale_in_place<T: Float>(values: &mut [T], scale: T) {
        values.iter_mut().for_each(|g| *g *= scale);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scales_all_groups_together_only_when_over_the_limit() {
        let (mut a, mut b) = (vec![3.0f64], vec![4.0f64]);
        let norm = clip_grad_norm(&mut [&mut a, &mut b], 1.0);
        assert_eq!(norm, 5.0);
        assert!(((a[0] * a[0] + b[0] * b[0]).sqrt() - 1.0).abs() < 1e-6);
        assert!((a[0] / b[0] - 0.75).abs() < 1e-12, "direction is kept");
        let mut small = vec![0.1f64, 0.2];
        clip_grad_norm(&mut [&mut small], 1.0);
        assert_eq!(small, vec![0.1, 0.2]);
    }
}
