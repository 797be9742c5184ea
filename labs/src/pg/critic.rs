//! The critic of VPG and TRPO, fitted apart from the policy's single step: plain regression of
//! V(s) on the GAE returns, as Schulman et al. 2016 fit the baseline between policy updates.

use super::learner::Learner;
use super::losses::value_loss_and_grad;
use super::minibatch::{Minibatch, shuffled_minibatches};
use super::rollout::Rollout;
use super::update::UpdateContext;

/// Regresses V on the returns for `epochs` passes of shuffled minibatches (the run's
/// parameters) and returns the mean loss.
pub fn fit_value(
    learner: &mut Learner,
    rollout: &Rollout,
    minibatch: &mut Minibatch,
    context: &mut UpdateContext,
) -> f64 {
    let params = context.params;
    let (mut total, mut count) = (0.0, 0);
    for _ in 0..params.usize("epochs") {
        for indices in
            shuffled_minibatches(rollout.len(), params.usize("minibatch_size"), context.rng)
        {
            minibatch.gather(rollout, &indices, false);
            total += value_loss_and_grad(learner, minibatch, 1.0, None);
            learner.apply_gradients(
                context.learning_rate,
                params.get("max_grad_norm"),
                false,
                true,
            );
            count += 1;
        }
    }
    total / count.max(1) as f64
}
