//! Trust Region Policy Optimization (Schulman et al. 2015):
//! maximise the surrogate L(theta) = E[r A] subject to KL(pi_old || pi_theta) <= delta by
//! 1. the policy gradient g of L at theta_old,
//! 2. the natural direction x = F^-1 g by conjugate gradient, F the Fisher matrix (the KL's
//!    Hessian) applied as Fisher-vector products J^T F_logits J v, plus damping,
//! 3. the largest step along x that a quadratic KL model allows, sqrt(2 delta / x^T F x) x,
//! 4. a backtracking line search that accepts only if the KL holds and the surrogate improves.
//!
//! The value function is then fitted by regression, as in VPG.

use super::learner::Learner;
use super::losses::{Surrogate, policy_loss_and_grad};
use super::minibatch::{Minibatch, fit_value};
use super::rollout::Rollout;
use super::trainer::{UpdateContext, UpdateStats};
use crate::nn::categorical;

pub fn update(
    learner: &mut Learner,
    rollout: &Rollout,
    mb: &mut Minibatch,
    context: &mut UpdateContext,
) -> UpdateStats {
    let params = context.params;
    let (max_kl, damping) = (params.get("max_kl"), params.get("cg_damping") as f32);
    let all: Vec<usize> = (0..rollout.len()).collect();
    mb.gather(rollout, &all, params.flag("norm_adv"));
    let before = policy_loss_and_grad(learner, mb, Surrogate::Plain, params.get("ent_coef"));
    let gradient: Vec<f32> = learner.policy_grad.iter().map(|g| -g).collect();
    let mut stats = UpdateStats {
        grad_norm: f64::from(norm(&gradient)),
        ..UpdateStats::default()
    };

    let mut fisher =
        |v: &[f32], out: &mut Vec<f32>| fisher_vector_product(learner, mb, v, damping, out);
    let direction = conjugate_gradient(&mut fisher, &gradient, params.usize("cg_iters"));
    let mut f_direction = Vec::new();
    fisher(&direction, &mut f_direction);
    let curvature = f64::from(dot(&direction, &f_direction));
    let full_step = if curvature > 0.0 {
        (2.0 * max_kl / curvature).sqrt()
    } else {
        0.0
    };

    let old_params = learner.policy.params.clone();
    let surrogate_before = -before.loss;
    let (shrink, tries) = (
        params.get("line_search_shrink"),
        params.usize("line_search_steps"),
    );
    let mut fraction = 1.0;
    stats.line_search_accepted = Some(false);
    stats.step_size = Some(0.0);
    for _ in 0..tries {
        let scale = (full_step * fraction) as f32;
        for ((p, &old), &d) in learner
            .policy
            .params
            .iter_mut()
            .zip(&old_params)
            .zip(&direction)
        {
            *p = old + scale * d;
        }
        let (surrogate, kl) = surrogate_and_kl(learner, mb);
        if kl <= max_kl && surrogate > surrogate_before {
            stats.line_search_accepted = Some(true);
            stats.step_size = Some(f64::from(scale) * f64::from(norm(&direction)));
            break;
        }
        fraction *= shrink;
    }
    if stats.line_search_accepted == Some(false) {
        learner.policy.params.copy_from_slice(&old_params);
    }
    stats.add_policy(&before);
    stats.value_loss = fit_value(learner, rollout, mb, context);
    stats.epochs_run = 1;
    stats
}

/// (F + damping I) v, with F = (1/m) sum_i J_i^T F_logits(s_i) J_i at the taped parameters.
fn fisher_vector_product(
    learner: &mut Learner,
    mb: &mut Minibatch,
    v: &[f32],
    damping: f32,
    out: &mut Vec<f32>,
) {
    let (m, a) = (mb.size, learner.n_actions);
    let mut jv = Vec::new();
    learner.policy.jvp(&mut learner.policy_tape, v, &mut jv);
    for i in 0..m {
        let range = i * a..(i + 1) * a;
        categorical::fisher_times(
            &mb.old_log_probs[range.clone()],
            &jv[range.clone()],
            &mut mb.d_logits[range],
        );
    }
    let scale = 1.0 / m as f32;
    mb.d_logits.iter_mut().for_each(|d| *d *= scale);
    out.resize(v.len(), 0.0);
    learner
        .policy
        .backward(&mut learner.policy_tape, &mb.d_logits, out);
    out.iter_mut().zip(v).for_each(|(o, &x)| *o += damping * x);
}

/// Solves A x = b for a symmetric positive-definite A given only as products (Hestenes &
/// Stiefel 1952), starting from x = 0.
pub fn conjugate_gradient(
    product: &mut impl FnMut(&[f32], &mut Vec<f32>),
    b: &[f32],
    iterations: usize,
) -> Vec<f32> {
    let mut x = vec![0.0; b.len()];
    let mut residual = b.to_vec();
    let mut search = b.to_vec();
    let mut residual_sq = dot(&residual, &residual);
    let mut product_out = Vec::new();
    for _ in 0..iterations {
        if residual_sq < 1e-10 {
            break;
        }
        product(&search, &mut product_out);
        let alpha = residual_sq / dot(&search, &product_out);
        x.iter_mut()
            .zip(&search)
            .for_each(|(x, &p)| *x += alpha * p);
        residual
            .iter_mut()
            .zip(&product_out)
            .for_each(|(r, &ap)| *r -= alpha * ap);
        let next_sq = dot(&residual, &residual);
        let beta = next_sq / residual_sq;
        search
            .iter_mut()
            .zip(&residual)
            .for_each(|(p, &r)| *p = r + beta * *p);
        residual_sq = next_sq;
    }
    x
}

/// The surrogate E[r A] and mean KL(pi_old || pi) at the policy's current parameters.
fn surrogate_and_kl(learner: &mut Learner, mb: &mut Minibatch) -> (f64, f64) {
    let (m, a) = (mb.size, learner.n_actions);
    learner.log_probs(&mb.obs, m, &mut mb.log_probs);
    let (mut surrogate, mut kl) = (0.0, 0.0);
    for i in 0..m {
        let range = i * a..(i + 1) * a;
        let ratio = f64::from(mb.log_probs[i * a + mb.actions[i]] - mb.old_log_prob_taken[i]).exp();
        surrogate += ratio * f64::from(mb.advantages[i]);
        kl += f64::from(categorical::kl(
            &mb.old_log_probs[range.clone()],
            &mb.log_probs[range],
        ));
    }
    (surrogate / m as f64, kl / m as f64)
}

fn dot(a: &[f32], b: &[f32]) -> f32 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn norm(v: &[f32]) -> f32 {
    dot(v, v).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conjugate_gradient_solves_a_small_spd_system() {
        let a = [[4.0f32, 1.0, 0.0], [1.0, 3.0, 0.5], [0.0, 0.5, 2.0]];
        let b = [1.0f32, 2.0, 3.0];
        let mut product = |v: &[f32], out: &mut Vec<f32>| {
            out.clear();
            out.extend((0..3).map(|i| (0..3).map(|j| a[i][j] * v[j]).sum::<f32>()));
        };
        let x = conjugate_gradient(&mut product, &b, 3);
        let mut ax = Vec::new();
        product(&x, &mut ax);
        for (lhs, rhs) in ax.iter().zip(&b) {
            assert!((lhs - rhs).abs() < 1e-4, "{ax:?}");
        }
    }
}
