//! Adam (Kingma & Ba 2015) with bias correction, as PyTorch implements it:
//! m <- b1 m + (1 - b1) g; v <- b2 v + (1 - b2) g^2; p <- p - lr m_hat / (sqrt(v_hat) + eps).
//! PPO implementations use eps = 1e-5 rather than the paper's 1e-8.

use super::Float;
use super::vectorized_fn;

#[derive(Debug, Clone)]
pub struct Adam<T> {
    pub learning_rate: f64,
    pub beta1: f64,
    pub beta2: f64,
    pub eps: f64,
    first_moment: Vec<T>,
    second_moment: Vec<T>,
    steps: i32,
}

impl<T: Float> Adam<T> {
    pub fn new(num_params: usize, learning_rate: f64, eps: f64) -> Self {
        Adam {
            learning_rate,
            beta1: 0.9,
            beta2: 0.999,
            eps,
            first_moment: vec![T::zero(); num_params],
            second_moment: vec![T::zero(); num_params],
            steps: 0,
        }
    }

    /// One descent step on `params` along `grad` (the gradient of a loss to minimise).
    pub fn step(&mut self, params: &mut [T], grad: &[T]) {
        assert_eq!(params.len(), self.first_moment.len());
        assert_eq!(grad.len(), params.len());
        self.steps += 1;
        let correction1 = 1.0 - self.beta1.powi(self.steps);
        let correction2 = 1.0 - self.beta2.powi(self.steps);
        let rates = Rates {
            b1: T::of_f64(self.beta1),
            b2: T::of_f64(self.beta2),
            step_size: T::of_f64(self.learning_rate / correction1),
            sqrt_correction2: T::of_f64(correction2.sqrt()),
            eps: T::of_f64(self.eps),
        };
        let (first, second) = (&mut self.first_moment, &mut self.second_moment);
        update(params, grad, first, second, rates);
    }
}

/// One step's constants.
#[derive(Clone, Copy)]
struct Rates<T> {
    b1: T,
    b2: T,
    step_size: T,
    sqrt_correction2: T,
    eps: T,
}

vectorized_fn! {
    fn update<T: Float>(
        params: &mut [T],
        grad: &[T],
        first: &mut [T],
        second: &mut [T],
        rates: Rates<T>,
    ) {
        let Rates { b1, b2, step_size, sqrt_correction2, eps } = rates;
        let moments = first.iter_mut().zip(second);
        for ((p, &g), (m, v)) in params.iter_mut().zip(grad).zip(moments) {
            *m = b1 * *m + (T::one() - b1) * g;
            *v = b2 * *v + (T::one() - b2) * g * g;
            *p -= step_size * *m / (v.sqrt() / sqrt_correction2 + eps);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_step_moves_each_parameter_by_the_learning_rate_against_its_gradient_sign() {
        // With bias correction, m_hat = g and v_hat = g^2 on step one: the step is lr * sign(g).
        let mut adam = Adam::<f64>::new(3, 0.01, 1e-12);
        let mut params = vec![1.0, 2.0, 3.0];
        adam.step(&mut params, &[0.5, -4.0, 1e-3]);
        let moved: Vec<f64> = params
            .iter()
            .zip([1.0, 2.0, 3.0])
            .map(|(p, p0)| p - p0)
            .collect();
        for (m, want) in moved.iter().zip([-0.01, 0.01, -0.01]) {
            assert!((m - want).abs() < 1e-9, "{moved:?}");
        }
    }

    #[test]
    fn minimises_a_badly_scaled_quadratic() {
        let mut adam = Adam::<f64>::new(2, 0.05, 1e-8);
        let mut p = vec![3.0, -2.0];
        for _ in 0..2000 {
            let grad = [2.0 * p[0], 200.0 * p[1]];
            adam.step(&mut p, &grad);
        }
        assert!(p[0].abs() < 1e-2 && p[1].abs() < 1e-2, "{p:?}");
    }
}
