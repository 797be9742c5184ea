//! Proximal Policy Optimization (Schulman et al. 2017): several epochs of minibatch Adam steps
//! on the same rollout, kept near the behaviour policy either by
//! the clipped surrogate L^CLIP = E[min(r A, clip(r, 1 - eps, 1 + eps) A)], or by
//! the KL penalty L = E[r A] - beta KL(pi_old || pi), beta adapted after each update:
//! halved if KL < d_targ / 1.5, doubled if KL > 1.5 d_targ.

use super::learner::Learner;
use super::losses::{Surrogate, policy_loss_and_grad, value_loss_and_grad};
use super::minibatch::{Minibatch, shuffled_minibatches};
use super::rollout::Rollout;
use super::trainer::{UpdateContext, UpdateStats};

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
    let mut stats = UpdateStats::default();
    let mut steps = 0;
    'epochs: for _ in 0..params.usize("epochs") {
        for indices in
            shuffled_minibatches(rollout.len(), params.usize("minibatch_size"), context.rng)
        {
            minibatch.gather(rollout, &indices, params.flag("norm_adv"));
            let policy =
                policy_loss_and_grad(learner, minibatch, surrogate, params.get("ent_coef"));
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

    #[test]
    fn beta_halves_below_and_doubles_above_the_target_band() {
        assert_eq!(adapt_beta(1.0, 0.001, 0.01), 0.5);
        assert_eq!(adapt_beta(1.0, 0.02, 0.01), 2.0);
        assert_eq!(adapt_beta(1.0, 0.01, 0.01), 1.0);
        assert_eq!(adapt_beta(1.0, 0.0067, 0.01), 1.0);
    }
}
