//! Trust Region Policy Optimization (Schulman et al. 2015):
//! maximise the surrogate L(theta) = E[r A] subject to KL(pi_old || pi_theta) <= delta by
//! 1. the policy gradient g of L at theta_old,
//! 2. the natural direction x = F^-1 g by conjugate gradient, F the Fisher matrix (the KL's
//!    Hessian) applied as Fisher-vector products J^T F_logits J v, plus damping,
//! 3. the largest step along x that a quadratic KL model allows, sqrt(2 delta / x^T F x) x,
//! 4. a backtracking line search that accepts only if the KL holds and the surrogate improves.
//!
//! The value function is then fitted by regression, as in VPG.

use super::critic::fit_value;
use super::learner::Learner;
use super::losses::{PolicyStats, Surrogate, policy_loss_and_grad};
use super::minibatch::Minibatch;
use super::rollout::Rollout;
use super::update::{UpdateContext, UpdateStats};
use crate::nn::categorical;
use crate::params::ParamValues;

pub fn update(
    learner: &mut Learner,
    rollout: &Rollout,
    mb: &mut Minibatch,
    context: &mut UpdateContext,
) -> UpdateStats {
    let params = context.params;
    let all: Vec<usize> = (0..rollout.len()).collect();
    mb.gather(rollout, &all, params.flag("norm_adv"));
    let step = natural_step(learner, mb, params, context.ent_coef);
    let mut stats = UpdateStats {
        grad_norm: f64::from(norm(&step.gradient)),
        ..UpdateStats::default()
    };
    let accepted_length = line_search(learner, mb, &step, params, context.ent_coef);
    stats.line_search_accepted = Some(accepted_length.is_some());
    stats.step_size = Some(accepted_length.unwrap_or(0.0));
    stats.add_policy(&step.before);
    stats.value_loss = fit_value(learner, rollout, mb, context);
    stats.epochs_run = 1;
    stats
}

/// Steps 1 to 3 at the current parameters: the surrogate's gradient g, the natural direction
/// x ~ (F + damping I)^-1 g, and the step length sqrt(2 delta / x^T F x) along x.
struct NaturalStep {
    before: PolicyStats,
    gradient: Vec<f32>,
    direction: Vec<f32>,
    full_step: f64,
}

fn natural_step(
    learner: &mut Learner,
    mb: &mut Minibatch,
    params: &ParamValues,
    ent_coef: f64,
) -> NaturalStep {
    let (max_kl, damping) = (params.get("max_kl"), params.get("cg_damping") as f32);
    let before = policy_loss_and_grad(learner, mb, Surrogate::Plain, ent_coef);
    let gradient: Vec<f32> = learner.policy_grad.iter().map(|g| -g).collect();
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
    NaturalStep {
        before,
        gradient,
        direction,
        full_step,
    }
}

/// Step 4: tries the full step, then shrinking fractions of it, and keeps the first whose KL
/// is within delta and whose surrogate improves; returns the length of the step taken, or
/// restores the old parameters and returns None.
fn line_search(
    learner: &mut Learner,
    mb: &mut Minibatch,
    step: &NaturalStep,
    params: &ParamValues,
    ent_coef: f64,
) -> Option<f64> {
    let max_kl = params.get("max_kl");
    let old_params = learner.policy.params.clone();
    // The same objective whose gradient gave the step: the surrogate and the entropy bonus.
    let objective_before = -step.before.loss + ent_coef * step.before.entropy;
    let mut fraction = 1.0;
    for _ in 0..params.usize("line_search_steps") {
        let scale = (step.full_step * fraction) as f32;
        for ((p, &old), &d) in learner
            .policy
            .params
            .iter_mut()
            .zip(&old_params)
            .zip(&step.direction)
        {
            *p = old + scale * d;
        }
        let (objective, kl) = objective_and_kl(learner, mb, ent_coef);
        if kl <= max_kl && objective > objective_before {
            return Some(f64::from(scale) * f64::from(norm(&step.direction)));
        }
        fraction *= params.get("line_search_shrink");
    }
    learner.policy.params.copy_from_slice(&old_params);
    None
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
    learner.policy.jvp(&mut learner.tape, v, &mut jv);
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
        .backward(&mut learner.tape, &mb.d_logits, out);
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

/// The objective the natural step climbs, E[r A] + ent_coef H(pi), and the mean
/// KL(pi_old || pi), at the policy's current parameters.
fn objective_and_kl(learner: &mut Learner, mb: &mut Minibatch, ent_coef: f64) -> (f64, f64) {
    let (m, a) = (mb.size, learner.n_actions);
    learner.log_probs(&mb.obs, m, &mut mb.log_probs);
    categorical::probabilities_into(&mb.log_probs, &mut mb.probs);
    mb.take_ratios(a);
    let (mut surrogate, mut entropy) = (0.0, 0.0);
    for i in 0..m {
        let state = i * a..(i + 1) * a;
        surrogate += mb.ratios[i] * f64::from(mb.advantages[i]);
        entropy += f64::from(categorical::entropy(
            &mb.log_probs[state.clone()],
            &mb.probs[state],
        ));
    }
    let kl = categorical::mean_kl(&mb.old_log_probs, &mb.old_probs, &mb.log_probs, a);
    let objective = surrogate / m as f64 + ent_coef * (entropy / m as f64);
    (objective, kl)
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
    use crate::pg::sb3_reference::{Batch, Networks, assert_close, largest_difference, read_cases};
    use crate::pg::schema::Algorithm;
    use crate::seeded_rng;
    use serde::Deserialize;

    /// A case of `testdata/trpo_sb3.json`: sb3-contrib's `TRPO.train()` on a fixed batch.
    #[derive(Deserialize)]
    struct ReferenceCase {
        max_kl: f64,
        cg_iters: f64,
        cg_damping: f64,
        line_search_shrink: f64,
        line_search_steps: f64,
        learning_rate: f64,
        critic_updates: f64,
        adam_eps: f64,
        #[serde(flatten)]
        batch: Batch,
        surrogate_gradient: Vec<f32>,
        natural_direction: Vec<f32>,
        line_search_accepted: bool,
        value_loss: f64,
        final_parameters: Networks,
    }

    fn norm_of_difference(ours: &[f32], theirs: &[f32]) -> f32 {
        let difference: Vec<f32> = ours.iter().zip(theirs).map(|(a, b)| a - b).collect();
        norm(&difference)
    }

    #[test]
    fn the_natural_step_and_the_update_match_sb3_contrib() {
        let cases: Vec<ReferenceCase> = read_cases(include_str!("../../testdata/trpo_sb3.json"));
        assert_eq!(cases.len(), 2);
        for (c, case) in cases.iter().enumerate() {
            let settings = [
                ("max_kl", case.max_kl),
                ("cg_iters", case.cg_iters),
                ("cg_damping", case.cg_damping),
                ("line_search_shrink", case.line_search_shrink),
                ("line_search_steps", case.line_search_steps),
                ("learning_rate", case.learning_rate),
                ("adam_eps", case.adam_eps),
                ("epochs", case.critic_updates),
                ("max_grad_norm", 0.0),
                ("ent_coef", 0.0),
                ("norm_adv", 1.0),
            ];
            let (mut learner, params) = case.batch.learner(Algorithm::Trpo, &settings);
            let rollout = case.batch.rollout();
            let mut mb = Minibatch::default();
            let all: Vec<usize> = (0..rollout.len()).collect();
            mb.gather(&rollout, &all, true);
            let step = natural_step(&mut learner, &mut mb, &params, params.get("ent_coef"));
            let relative_error =
                |ours: &[f32], theirs: &[f32]| norm_of_difference(ours, theirs) / norm(theirs);
            let gradient_error = relative_error(&step.gradient, &case.surrogate_gradient);
            assert!(
                gradient_error < 1e-5,
                "case {c}: gradient off by {gradient_error}"
            );
            // sb3-contrib starts conjugate gradient from 1e-4 N(0, 1) instead of 0, so after
            // the same iterations the two directions differ by about 1e-5 of their length.
            let direction_error = relative_error(&step.direction, &case.natural_direction);
            assert!(
                direction_error < 1e-3,
                "case {c}: direction off by {direction_error}"
            );

            // natural_step leaves the parameters as they were, so the update starts from SB3's.
            let mut rng = seeded_rng(0);
            let mut context = UpdateContext {
                params: &params,
                learning_rate: case.learning_rate,
                ent_coef: params.get("ent_coef"),
                rng: &mut rng,
            };
            let stats = update(&mut learner, &rollout, &mut mb, &mut context);
            assert_eq!(stats.line_search_accepted, Some(case.line_search_accepted));
            assert_close(
                &format!("case {c} value loss"),
                stats.value_loss,
                case.value_loss,
                1e-5,
            );
            let policy_error =
                largest_difference(&learner.policy.params, &case.final_parameters.policy);
            let value_error =
                largest_difference(&learner.value.params, &case.final_parameters.value);
            assert!(
                policy_error < 1e-4,
                "case {c}: policy parameters off by {policy_error}"
            );
            assert!(
                value_error < 1e-5,
                "case {c}: value parameters off by {value_error}"
            );
        }
    }

    #[test]
    fn the_line_search_accepts_a_step_that_only_the_entropy_bonus_improves() {
        let cases: Vec<ReferenceCase> = read_cases(include_str!("../../testdata/trpo_sb3.json"));
        let settings = [("ent_coef", 0.5), ("norm_adv", 0.0)];
        let (mut learner, params) = cases[0].batch.learner(Algorithm::Trpo, &settings);
        // A confident policy, far from the entropy's maximum at the uniform one.
        learner.policy.params.iter_mut().for_each(|p| *p *= 30.0);
        let mut rollout = cases[0].batch.rollout();
        let a = rollout.n_actions;
        let mut log_probs = vec![0.0; rollout.len() * a];
        learner.log_probs(&rollout.obs, rollout.len(), &mut log_probs);
        rollout.set_log_probs(&log_probs);
        for (i, &action) in rollout.actions.iter().enumerate() {
            rollout.log_prob_taken[i] = log_probs[i * a + action];
        }
        let mut mb = Minibatch::default();
        mb.gather(&rollout, &(0..rollout.len()).collect::<Vec<_>>(), false);
        // With no advantage the surrogate is 0 everywhere: the step climbs the entropy alone.
        mb.advantages.fill(0.0);
        let step = natural_step(&mut learner, &mut mb, &params, 0.5);
        let entropy_before = step.before.entropy;
        let accepted = line_search(&mut learner, &mut mb, &step, &params, 0.5);
        assert!(
            accepted.is_some(),
            "the entropy bonus improved, so the step counts"
        );
        let after = policy_loss_and_grad(&mut learner, &mut mb, Surrogate::Plain, 0.5);
        assert!(
            after.entropy > entropy_before,
            "{} -> {}",
            entropy_before,
            after.entropy
        );
    }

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
