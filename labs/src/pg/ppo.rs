//! Proximal Policy Optimization (Schulman et al. 2017): several epochs of minibatch Adam steps
//! on the same rollout, kept near the behaviour policy either by
//! the clipped surrogate L^CLIP = E[min(r A, clip(r, 1 - eps, 1 + eps) A)], or by
//! the KL penalty L = E[r A] - beta KL(pi_old || pi), beta adapted after each update:
//! halved if KL < d_targ / 1.5, doubled if KL > 1.5 d_targ.

use super::learner::Learner;
use super::losses::{Surrogate, policy_loss_and_grad, value_loss_and_grad};
use super::minibatch::{Minibatch, shuffled_minibatches};
use super::rollout::Rollout;
use super::update::{UpdateContext, UpdateStats};

/// One PPO update on a collected rollout (the KL variant's beta is adapted by the trainer,
/// from the KL measured after the update).
pub fn update(
    learner: &mut Learner,
    rollout: &Rollout,
    minibatch: &mut Minibatch,
    context: &mut UpdateContext,
    surrogate: Surrogate,
) -> UpdateStats {
    let params = context.params;
    let clip_vloss = match surrogate {
        Surrogate::Clipped { eps } if params.flag("clip_vloss") => Some(eps),
        _ => None,
    };
    let target_kl = params.find("target_kl").unwrap_or(0.0);
    let (size, normalise) = (params.usize("minibatch_size"), params.flag("norm_adv"));
    // A minibatch of the whole rollout holds the same samples every epoch, and their order
    // changes only the rounding of its sums: it is gathered once, in the rollout's order, and
    // not shuffled (the zoo's CartPole configuration, 256 samples a rollout and a minibatch).
    let whole_rollout = size >= rollout.len();
    if whole_rollout {
        let all: Vec<usize> = (0..rollout.len()).collect();
        minibatch.gather(rollout, &all, normalise);
    }
    let mut stats = UpdateStats::default();
    let mut steps = 0;
    'epochs: for _ in 0..params.usize("epochs") {
        let minibatches: Vec<Option<Vec<usize>>> = if whole_rollout {
            vec![None]
        } else {
            let shuffled = shuffled_minibatches(rollout.len(), size, context.rng);
            shuffled.into_iter().map(Some).collect()
        };
        for indices in minibatches {
            if let Some(indices) = indices {
                minibatch.gather(rollout, &indices, normalise);
            }
            let policy = policy_loss_and_grad(learner, minibatch, surrogate, context.ent_coef);
            // Stable-Baselines3's early stop: check the KL before stepping further away.
            if target_kl > 0.0 && policy.approx_kl > 1.5 * target_kl {
                stats.stopped_early = true;
                break 'epochs;
            }
            let value_loss =
                value_loss_and_grad(learner, minibatch, params.get("vf_coef"), clip_vloss);
            stats.grad_norm += learner.apply_gradients(
                context.learning_rate,
                params.get("max_grad_norm"),
                true,
                true,
            );
            stats.add_policy(&policy);
            stats.value_loss += value_loss;
            steps += 1;
        }
        stats.epochs_run += 1;
    }
    stats.average_over(steps);
    stats
}

/// The adaptive-beta rule of PPO's penalty variant.
pub fn adapt_beta(beta: f64, kl: f64, d_targ: f64) -> f64 {
    if kl < d_targ / 1.5 {
        beta / 2.0
    } else if kl > d_targ * 1.5 {
        beta * 2.0
    } else {
        beta
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pg::sb3_reference::{Batch, Networks, assert_close, largest_difference, read_cases};
    use crate::pg::schema::Algorithm;
    use crate::seeded_rng;
    use serde::Deserialize;

    /// A case of `testdata/ppo_sb3.json`: Stable-Baselines3's `PPO.train()`, one Adam step at a time.
    #[derive(Deserialize)]
    struct ReferenceCase {
        learning_rate: f64,
        clip_eps: f64,
        ent_coef: f64,
        vf_coef: f64,
        max_grad_norm: f64,
        adam_eps: f64,
        #[serde(flatten)]
        batch: Batch,
        steps: Vec<ReferenceStep>,
        final_parameters: Networks,
    }

    #[derive(Deserialize)]
    struct ReferenceStep {
        policy_loss: f64,
        value_loss: f64,
        entropy: f64,
        approx_kl: f64,
        clip_fraction: f64,
        grad_norm: f64,
    }

    #[test]
    fn each_clipped_step_matches_stable_baselines3() {
        let cases: Vec<ReferenceCase> = read_cases(include_str!("../../testdata/ppo_sb3.json"));
        assert_eq!(cases.len(), 2);
        for (c, case) in cases.iter().enumerate() {
            let (mut learner, params) = case.batch.learner(
                Algorithm::PpoClip,
                &[
                    ("learning_rate", case.learning_rate),
                    ("clip_eps", case.clip_eps),
                    ("ent_coef", case.ent_coef),
                    ("vf_coef", case.vf_coef),
                    ("max_grad_norm", case.max_grad_norm),
                    ("adam_eps", case.adam_eps),
                    ("epochs", 1.0),
                    ("norm_adv", 1.0),
                ],
            );
            let rollout = case.batch.rollout();
            let mut minibatch = Minibatch::default();
            let mut rng = seeded_rng(0);
            for (s, expected) in case.steps.iter().enumerate() {
                let mut context = UpdateContext {
                    params: &params,
                    learning_rate: case.learning_rate,
                    ent_coef: params.get("ent_coef"),
                    rng: &mut rng,
                };
                let eps = case.clip_eps;
                let stats = update(
                    &mut learner,
                    &rollout,
                    &mut minibatch,
                    &mut context,
                    Surrogate::Clipped { eps },
                );
                let at = |what: &str| format!("case {c} step {s} {what}");
                assert_close(
                    &at("policy loss"),
                    stats.policy_loss,
                    expected.policy_loss,
                    1e-3,
                );
                assert_close(
                    &at("value loss"),
                    stats.value_loss,
                    expected.value_loss,
                    1e-5,
                );
                assert_close(&at("entropy"), stats.entropy, expected.entropy, 1e-5);
                assert_close(&at("approx KL"), stats.approx_kl, expected.approx_kl, 1e-4);
                assert_close(&at("grad norm"), stats.grad_norm, expected.grad_norm, 1e-4);
                assert_eq!(
                    stats.clip_fraction,
                    expected.clip_fraction,
                    "{}",
                    at("clip fraction")
                );
            }
            for (net, ours, theirs) in [
                (
                    "policy",
                    &learner.policy.params,
                    &case.final_parameters.policy,
                ),
                ("value", &learner.value.params, &case.final_parameters.value),
            ] {
                let worst = largest_difference(ours, theirs);
                // A wrong gradient sign or moment would move a parameter by about the
                // learning rate (1e-2 or 5e-3); float32 rounding leaves about 1e-6.
                assert!(
                    worst < 1e-5,
                    "case {c}: {net} parameters differ by up to {worst}"
                );
            }
        }
    }

    #[test]
    fn beta_halves_below_and_doubles_above_the_target_band() {
        assert_eq!(adapt_beta(1.0, 0.001, 0.01), 0.5);
        assert_eq!(adapt_beta(1.0, 0.02, 0.01), 2.0);
        assert_eq!(adapt_beta(1.0, 0.01, 0.01), 1.0);
        assert_eq!(adapt_beta(1.0, 0.0067, 0.01), 1.0);
    }
}
