//! Vanilla policy gradient (REINFORCE with a learned baseline, Williams 1992):
//! a step along g = E[grad log pi(a|s) A(s, a)] per rollout, then the baseline V is regressed
//! on the returns. Nothing keeps the new policy near the old one: with `policy_epochs` > 1 the
//! same batch is reused through the importance-sampled surrogate E[r A], unclipped, which is
//! exactly what PPO's clip (or TRPO's trust region) exists to make safe.

use super::critic::fit_value;
use super::learner::Learner;
use super::losses::{Surrogate, policy_loss_and_grad};
use super::minibatch::Minibatch;
use super::rollout::Rollout;
use super::update::{UpdateContext, UpdateStats};

pub fn update(
    learner: &mut Learner,
    rollout: &Rollout,
    minibatch: &mut Minibatch,
    context: &mut UpdateContext,
) -> UpdateStats {
    let params = context.params;
    let all: Vec<usize> = (0..rollout.len()).collect();
    minibatch.gather(rollout, &all, params.flag("norm_adv"));
    let mut stats = UpdateStats::default();
    let steps = params.usize("policy_epochs");
    for _ in 0..steps {
        let policy = policy_loss_and_grad(learner, minibatch, Surrogate::Plain, context.ent_coef);
        stats.grad_norm += learner.apply_gradients(
            context.learning_rate,
            params.get("max_grad_norm"),
            true,
            false,
        );
        stats.add_policy(&policy);
    }
    stats.average_over(steps);
    stats.value_loss = fit_value(learner, rollout, minibatch, context);
    stats.epochs_run = steps;
    stats
}
