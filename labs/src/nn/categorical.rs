//! The categorical policy head pi(a|s) = softmax(z(s))_a over a network's logits, and the
//! derivatives of its log-probability, entropy and KL divergence with respect to the logits.
//! Logits, log-probabilities and their gradients are column-major `n_actions x batch`.

use super::Float;
use crate::Rng;
use rand::Rng as _;

/// log softmax, column by column, shifted by the maximum for stability: z - (max + ln sum
/// e^(z - max)). The exponentials and the logarithms each take one pass over the whole batch
/// (vectorised for f32: see `Float::exp_in_place`), in `out` itself: the exponentials where the
/// log-probabilities go, each column's sum then in entry `column` (below any column not yet
/// summed), and the log-probabilities written from the last column back (above any sum not
/// yet read).
pub fn log_softmax<T: Float>(logits: &[T], n_actions: usize, out: &mut [T]) {
    assert_eq!(logits.len(), out.len(), "a log-probability for every logit");
    // CartPole's two actions and a gridworld's four as constants, so that each column's loops
    // unroll (the same operations).
    match n_actions {
        2 => log_softmax_of_columns(logits, 2, out),
        4 => log_softmax_of_columns(logits, 4, out),
        _ => log_softmax_of_columns(logits, n_actions, out),
    }
}

#[inline(always)]
fn log_softmax_of_columns<T: Float>(logits: &[T], n_actions: usize, out: &mut [T]) {
    let max_of = |z: &[T]| z.iter().copied().fold(T::min_value().unwrap(), T::max);
    for (z, shifted) in logits.chunks(n_actions).zip(out.chunks_mut(n_actions)) {
        let max = max_of(z);
        shifted.iter_mut().zip(z).for_each(|(s, &v)| *s = v - max);
    }
    T::exp_in_place(out);
    let columns = logits.len() / n_actions;
    for column in 0..columns {
        let exps = &out[column * n_actions..(column + 1) * n_actions];
        out[column] = exps.iter().fold(T::zero(), |sum, &e| sum + e);
    }
    T::ln_in_place(&mut out[..columns]);
    for column in (0..columns).rev() {
        let ln_sum = out[column];
        let z = &logits[column * n_actions..(column + 1) * n_actions];
        let log_norm = max_of(z) + ln_sum;
        out[column * n_actions..(column + 1) * n_actions]
            .iter_mut()
            .zip(z)
            .for_each(|(lp, &v)| *lp = v - log_norm);
    }
}

/// pi(a) = exp(log pi(a)) of each entry: the probabilities that the functions below take beside
/// the log-probabilities, so that a loss reading them several times a state takes each exp once.
pub fn probabilities_into<T: Float>(log_probs: &[T], probs: &mut Vec<T>) {
    probs.clear();
    probs.extend_from_slice(log_probs);
    T::exp_in_place(probs);
}

/// H(pi) = -sum_a pi(a) log pi(a) of one distribution.
pub fn entropy<T: Float>(log_probs: &[T], probs: &[T]) -> T {
    -log_probs
        .iter()
        .zip(probs)
        .map(|(&lp, &p)| p * lp)
        .sum::<T>()
}

/// KL(old || new) = sum_a old(a) (log old(a) - log new(a)) of one state's distributions.
pub fn kl<T: Float>(old_log_probs: &[T], old_probs: &[T], new_log_probs: &[T]) -> T {
    old_log_probs
        .iter()
        .zip(old_probs)
        .zip(new_log_probs)
        .map(|((&o, &p), &n)| p * (o - n))
        .sum()
}

/// The mean over states of KL(old || new), for `n_actions`-wide rows of log-probabilities (and
/// the old ones' probabilities).
pub fn mean_kl(
    old_log_probs: &[f32],
    old_probs: &[f32],
    new_log_probs: &[f32],
    n_actions: usize,
) -> f64 {
    let states = old_log_probs.len() / n_actions;
    let total: f64 = old_log_probs
        .chunks(n_actions)
        .zip(old_probs.chunks(n_actions))
        .zip(new_log_probs.chunks(n_actions))
        .map(|((old, probs), new)| f64::from(kl(old, probs, new)))
        .sum();
    total / states as f64
}

/// Draws an action from one distribution given by its log-probabilities.
pub fn sample<T: Float>(log_probs: &[T], rng: &mut Rng) -> usize {
    let u: f64 = rng.random();
    let mut cumulative = 0.0;
    for (a, &lp) in log_probs.iter().enumerate() {
        cumulative += lp.as_f64().exp();
        if u < cumulative {
            return a;
        }
    }
    log_probs.len() - 1
}

/// The most probable action (the first of equals).
pub fn argmax<T: Float>(log_probs: &[T]) -> usize {
    (0..log_probs.len()).fold(0, |best, a| {
        if log_probs[a] > log_probs[best] {
            a
        } else {
            best
        }
    })
}

/// Adds to `d_logits` (one state's column) the gradient of
/// `d_log_prob * log pi(action) + d_entropy * H(pi)` with respect to the logits:
/// d log pi(a) / dz_j = 1[j = a] - pi_j, and dH / dz_j = -pi_j (log pi_j + H).
pub fn accumulate_grad<T: Float>(
    log_probs: &[T],
    probs: &[T],
    action: usize,
    d_log_prob: T,
    d_entropy: T,
    d_logits: &mut [T],
) {
    let h = entropy(log_probs, probs);
    let entries = d_logits.iter_mut().zip(log_probs).zip(probs);
    for (j, ((d, &lp), &p)) in entries.enumerate() {
        let indicator = if j == action { T::one() } else { T::zero() };
        *d += d_log_prob * (indicator - p) - d_entropy * p * (lp + h);
    }
}

/// Adds to `d_logits` the gradient of `weight * KL(old || new)` with respect to the new logits:
/// d KL / dz_j = pi_new(j) - pi_old(j).
pub fn accumulate_kl_grad<T: Float>(
    old_probs: &[T],
    new_probs: &[T],
    weight: T,
    d_logits: &mut [T],
) {
    for ((d, &o), &n) in d_logits.iter_mut().zip(old_probs).zip(new_probs) {
        *d += weight * (n - o);
    }
}

/// The Fisher information of a categorical in logit space applied to a vector:
/// F u = diag(pi) u - pi (pi . u). Writes into `out`.
pub fn fisher_times<T: Float>(log_probs: &[T], u: &[T], out: &mut [T]) {
    let mean: T = log_probs.iter().zip(u).map(|(&lp, &x)| lp.exp() * x).sum();
    for ((o, &lp), &x) in out.iter_mut().zip(log_probs).zip(u) {
        *o = lp.exp() * (x - mean);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::seeded_rng;

    fn numeric_grad(f: impl Fn(&[f64]) -> f64, z: &[f64]) -> Vec<f64> {
        (0..z.len())
            .map(|j| {
                let h = 1e-6;
                let (mut plus, mut minus) = (z.to_vec(), z.to_vec());
                plus[j] += h;
                minus[j] -= h;
                (f(&plus) - f(&minus)) / (2.0 * h)
            })
            .collect()
    }

    fn log_probs(z: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; z.len()];
        log_softmax(z, z.len(), &mut out);
        out
    }

    fn probs(log_probs: &[f64]) -> Vec<f64> {
        let mut out = Vec::new();
        probabilities_into(log_probs, &mut out);
        out
    }

    fn entropy_of(log_probs: &[f64]) -> f64 {
        entropy(log_probs, &probs(log_probs))
    }

    fn kl_of(old: &[f64], new: &[f64]) -> f64 {
        kl(old, &probs(old), new)
    }

    fn assert_close(analytic: &[f64], numeric: &[f64]) {
        for (a, n) in analytic.iter().zip(numeric) {
            let rel = (a - n).abs() / (a.abs() + n.abs()).max(1e-8);
            assert!(rel < 1e-4 || (a - n).abs() < 1e-9, "{a} vs {n}");
        }
    }

    #[test]
    fn log_prob_and_entropy_gradients_match_finite_differences() {
        let z = [0.3, -1.2, 2.0, 0.1];
        let (action, d_lp, d_h) = (2, -0.7, 0.05);
        let loss = |z: &[f64]| {
            let lp = log_probs(z);
            d_lp * lp[action] + d_h * entropy_of(&lp)
        };
        let mut analytic = vec![0.0; 4];
        let lp = log_probs(&z);
        accumulate_grad(&lp, &probs(&lp), action, d_lp, d_h, &mut analytic);
        assert_close(&analytic, &numeric_grad(loss, &z));
    }

    #[test]
    fn kl_gradient_matches_finite_differences_and_kl_is_zero_at_equality() {
        let old = log_probs(&[0.5, 0.1, -0.3]);
        let z = [1.0, -0.4, 0.2];
        let mut analytic = vec![0.0; 3];
        accumulate_kl_grad(&probs(&old), &probs(&log_probs(&z)), 2.5, &mut analytic);
        assert_close(
            &analytic,
            &numeric_grad(|z| 2.5 * kl_of(&old, &log_probs(z)), &z),
        );
        assert!(kl_of(&old, &old).abs() < 1e-15);
        assert!(kl_of(&old, &log_probs(&z)) > 0.0);
    }

    #[test]
    fn fisher_is_the_hessian_of_kl_at_equality() {
        let z = [0.2, -0.9, 0.6];
        let old = log_probs(&z);
        let u = [0.3, 1.0, -0.5];
        let mut fu = vec![0.0; 3];
        fisher_times(&old, &u, &mut fu);
        // d/dz of the KL gradient (pi_new - pi_old) along u, by finite differences.
        let h = 1e-6;
        let moved = |s: f64| -> Vec<f64> {
            let shifted: Vec<f64> = z.iter().zip(&u).map(|(a, b)| a + s * h * b).collect();
            let mut g = vec![0.0; 3];
            accumulate_kl_grad(&probs(&old), &probs(&log_probs(&shifted)), 1.0, &mut g);
            g
        };
        let (plus, minus) = (moved(1.0), moved(-1.0));
        let numeric: Vec<f64> = plus
            .iter()
            .zip(&minus)
            .map(|(p, m)| (p - m) / (2.0 * h))
            .collect();
        assert_close(&fu, &numeric);
    }

    #[test]
    fn a_batch_of_float_columns_gets_each_columns_log_softmax() {
        // Batches of 1 to 5 actions, the f32 path (polynomial exp and ln, the batch's passes
        // sharing `out`) against libm in f64, column by column.
        for n_actions in 1..=5 {
            let columns = 37;
            let logits: Vec<f32> = (0..n_actions * columns)
                .map(|i| ((i * 7919 % 4001) as f32 / 100.0) - 20.0)
                .collect();
            let mut got = vec![0.0f32; logits.len()];
            log_softmax(&logits, n_actions, &mut got);
            for (column, z) in logits.chunks(n_actions).enumerate() {
                let z64: Vec<f64> = z.iter().map(|&v| f64::from(v)).collect();
                let want = log_probs(&z64);
                for (action, &w) in want.iter().enumerate() {
                    let g = f64::from(got[column * n_actions + action]);
                    assert!(
                        (g - w).abs() < 1e-5,
                        "{n_actions} actions, column {column}, action {action}: {g} against {w}"
                    );
                }
            }
        }
        // A masked action has probability 0; large logits do not overflow.
        let mut out = [0.0f32; 4];
        log_softmax(&[f32::NEG_INFINITY, 0.0, 1000.0, 1000.0], 2, &mut out);
        let mut probs = Vec::new();
        probabilities_into(&out, &mut probs);
        assert_eq!(probs[..2], [0.0, 1.0]);
        assert!(
            probs[2..].iter().all(|p| (p - 0.5).abs() < 1e-4),
            "{probs:?}"
        );
    }

    #[test]
    fn log_softmax_is_stable_and_sampling_follows_the_probabilities() {
        let lp = log_probs(&[1000.0, 1000.0 + 2f64.ln()]);
        assert!((lp[0].exp() - 1.0 / 3.0).abs() < 1e-12 && (lp[1].exp() - 2.0 / 3.0).abs() < 1e-12);
        let mut rng = seeded_rng(0);
        let n = 30_000;
        let ones = (0..n).filter(|_| sample(&lp, &mut rng) == 1).count() as f64 / n as f64;
        assert!((ones - 2.0 / 3.0).abs() < 4.0 * (2.0 / 9.0 / n as f64).sqrt());
        assert_eq!(argmax(&lp), 1);
        assert!((entropy_of(&log_probs(&[0.0; 4])) - 4f64.ln()).abs() < 1e-12);
    }
}
