//! The losses of one minibatch and their gradients, written onto the networks' gradient
//! buffers. The ratio is r_t = pi_theta(a_t|s_t) / pi_theta_k(a_t|s_t).

use super::learner::Learner;
use super::minibatch::Minibatch;
use crate::nn::categorical;

/// Which surrogate objective the policy maximises.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Surrogate {
    /// L = E[r_t A_t]: at r = 1 its gradient is the vanilla policy gradient E[grad log pi A].
    Plain,
    /// L^CLIP = E[min(r_t A_t, clip(r_t, 1 - eps, 1 + eps) A_t)] (PPO, Schulman et al. 2017).
    Clipped { eps: f64 },
    /// L = E[r_t A_t] - beta KL(pi_theta_k || pi_theta) (PPO's penalty variant).
    KlPenalty { beta: f64 },
}

#[derive(Debug, Clone, Copy, Default)]
pub struct PolicyStats {
    /// The policy loss (minus the surrogate, without the entropy bonus).
    pub loss: f64,
    pub entropy: f64,
    /// The low-variance estimator E[(r - 1) - log r] of KL(pi_old || pi).
    pub approx_kl: f64,
    /// Exact mean KL(pi_old || pi) over the minibatch's states.
    pub kl: f64,
    pub clip_fraction: f64,
}

/// Forward the policy on the minibatch, write the gradient of
/// `-surrogate - ent_coef * entropy` into `learner.policy_grad`, and return the statistics.
pub fn policy_loss_and_grad(
    learner: &mut Learner,
    mb: &mut Minibatch,
    surrogate: Surrogate,
    ent_coef: f64,
) -> PolicyStats {
    let (m, a) = (mb.size, learner.n_actions);
    learner.policy.forward(&mb.obs, m, &mut learner.tape);
    categorical::log_softmax(learner.tape.output(), a, &mut mb.log_probs);
    categorical::probabilities_into(&mb.log_probs, &mut mb.probs);
    mb.take_ratios(a);
    mb.d_logits.fill(0.0);
    // CartPole's two actions and a gridworld's four as constants, so that each sample's loops
    // over its actions unroll (the same operations).
    let stats = match a {
        2 => surrogate_and_logit_grads(mb, 2, surrogate, ent_coef),
        4 => surrogate_and_logit_grads(mb, 4, surrogate, ent_coef),
        _ => surrogate_and_logit_grads(mb, a, surrogate, ent_coef),
    };
    learner
        .policy
        .backward(&mut learner.tape, &mb.d_logits, &mut learner.policy_grad);
    stats
}

/// The surrogate's statistics over the minibatch, and the gradient of
/// `-surrogate - ent_coef * entropy` with respect to the logits, written into `mb.d_logits`.
#[inline(always)]
fn surrogate_and_logit_grads(
    mb: &mut Minibatch,
    a: usize,
    surrogate: Surrogate,
    ent_coef: f64,
) -> PolicyStats {
    let m = mb.size;
    let scale = 1.0 / m as f64;
    let mut stats = PolicyStats::default();
    for i in 0..m {
        let state = i * a..(i + 1) * a;
        let (lp, probs) = (&mb.log_probs[state.clone()], &mb.probs[state.clone()]);
        let (old, old_probs) = (&mb.old_log_probs[state.clone()], &mb.old_probs[state]);
        let action = mb.actions[i];
        let (log_ratio, ratio) = (mb.log_ratios[i], mb.ratios[i]);
        let advantage = f64::from(mb.advantages[i]);
        // d(-surrogate_i)/d log pi(a_i|s_i) = -r A where the unclipped term is the one in force.
        let (objective, d_log_prob) = match surrogate {
            Surrogate::Plain | Surrogate::KlPenalty { .. } => {
                (ratio * advantage, -ratio * advantage)
            }
            Surrogate::Clipped { eps } => {
                let clipped = ratio.clamp(1.0 - eps, 1.0 + eps) * advantage;
                let unclipped = ratio * advantage;
                stats.clip_fraction += f64::from(u8::from((ratio - 1.0).abs() > eps));
                if unclipped <= clipped {
                    (unclipped, -unclipped)
                } else {
                    (clipped, 0.0)
                }
            }
        };
        let kl = f64::from(categorical::kl(old, old_probs, lp));
        let d_logits = &mut mb.d_logits[i * a..(i + 1) * a];
        if let Surrogate::KlPenalty { beta } = surrogate {
            stats.loss += beta * kl * scale;
            categorical::accumulate_kl_grad(old_probs, probs, (beta * scale) as f32, d_logits);
        }
        categorical::accumulate_grad(
            lp,
            probs,
            action,
            (d_log_prob * scale) as f32,
            (-ent_coef * scale) as f32,
            d_logits,
        );
        stats.loss -= objective * scale;
        stats.entropy += f64::from(categorical::entropy(lp, probs)) * scale;
        stats.approx_kl += (ratio - 1.0 - log_ratio) * scale;
        stats.kl += kl * scale;
    }
    stats.clip_fraction *= scale;
    stats
}

/// Forward the value net, write the gradient of `vf_coef * E[(V - R)^2]` (optionally with the
/// value clipped to within `clip` of its old prediction, taking the larger loss) into
/// `learner.value_grad`, and return the unscaled loss.
pub fn value_loss_and_grad(
    learner: &mut Learner,
    mb: &mut Minibatch,
    vf_coef: f64,
    clip: Option<f64>,
) -> f64 {
    let m = mb.size;
    learner.value.forward(&mb.obs, m, &mut learner.tape);
    mb.values.copy_from_slice(learner.tape.output());
    let scale = 1.0 / m as f64;
    let mut loss = 0.0;
    for i in 0..m {
        let (v, target, old) = (
            f64::from(mb.values[i]),
            f64::from(mb.returns[i]),
            f64::from(mb.old_values[i]),
        );
        let error = v - target;
        let (sample_loss, d_v) = match clip {
            Some(eps) => {
                let clipped = old + (v - old).clamp(-eps, eps);
                let clipped_error = clipped - target;
                let inside = (v - old).abs() <= eps;
                if clipped_error * clipped_error > error * error {
                    (
                        clipped_error * clipped_error,
                        if inside { 2.0 * clipped_error } else { 0.0 },
                    )
                } else {
                    (error * error, 2.0 * error)
                }
            }
            None => (error * error, 2.0 * error),
        };
        loss += sample_loss * scale;
        mb.d_values[i] = (vf_coef * d_v * scale) as f32;
    }
    learner
        .value
        .backward(&mut learner.tape, &mb.d_values, &mut learner.value_grad);
    loss
}
